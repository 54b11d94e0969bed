/*
 * apps/cli.h - what every program needs to read its command line and tell
 * time: one option table per program, strict number parsing and the two
 * clocks.
 *
 * The option table: each option is one imoabc_cli_opt_t, with its name,
 * type, metavar, unit, range, help line and the variable it sets. --help is
 * generated from the table (imoabc_cli_help), so it cannot drift from what
 * is parsed; imoabc_cli_run parses argv against it (apps/cli.c). Options
 * that describe the robot (its wheels and body, its clearance, the planning
 * deadline, the map unit) are defined once below, IMOABC_CLI_ROBOT_*, and
 * every program that has one takes that definition: the same name, unit and
 * range everywhere. So are the LCM channel options and --channel-prefix
 * (IMOABC_CLI_CHANNEL, IMOABC_CLI_CHANNEL_PREFIX, below): one mechanism for
 * the names of every program's channels.
 *
 *     imoabc_cli_opt_t opts[] = {
 *         {IMOABC_CLI_GROUP("planning:")},
 *         {IMOABC_CLI_INT("--seed", "N", NULL, 0, 2147483647, &o->seed, "PRNG seed")},
 *         {IMOABC_CLI_ROBOT_RADIUS(&o->robot_radius)},
 *     };
 *     imoabc_cli_t cli = {.prog = "imoabc-x", .synopsis = "[options]",
 *                         IMOABC_CLI_TABLE(opts), .usage_status = 2};
 *     int code = imoabc_cli_run(&cli, argc, argv);   -1: go on, else exit with it
 *
 * The variables hold their defaults before the call: --help shows them.
 * Nothing is allocated; the table and what it points to stay the caller's.
 *
 * The number parsers below return 0 and write *out when the whole string is
 * a number within [lo, hi] (finite for doubles), -1 otherwise, leaving *out
 * untouched. Decimal only: strtod would also take hexadecimal (0x14), which
 * map files refuse, so the command line refuses it too (imoabc_cli_strtod).
 */
#ifndef IMOABC_APPS_CLI_H
#define IMOABC_APPS_CLI_H

#include <errno.h>
#include <math.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "imoabc/grid.h"

/* strtod for decimal numbers only, end as strtod's: strtod also reads
 * hexadecimal (0x14), which map files refuse. */
static inline double imoabc_cli_strtod(const char *s, char **end)
{
    const char *p = s;

    while (*p == ' ' || *p == '\t') {
        p++;
    }
    if (*p == '+' || *p == '-') {
        p++;
    }
    if (p[0] == '0' && (p[1] == 'x' || p[1] == 'X')) {
        *end = (char *)(uintptr_t)s; /* no number read */
        return 0.0;
    }
    return strtod(s, end);
}

static inline int imoabc_cli_long(const char *s, long long lo, long long hi, long long *out)
{
    char *end = NULL;
    long long v;

    errno = 0;
    v = strtoll(s, &end, 10);
    if (errno != 0 || end == s || *end != '\0' || v < lo || v > hi) {
        return -1;
    }
    *out = v;
    return 0;
}

static inline int imoabc_cli_double(const char *s, double lo, double hi, double *out)
{
    char *end = NULL;
    double v;

    errno = 0;
    v = imoabc_cli_strtod(s, &end);
    if (errno != 0 || end == s || *end != '\0' || !isfinite(v) || !(v >= lo && v <= hi)) {
        return -1;
    }
    *out = v;
    return 0;
}

/* "X,Y": two finite numbers separated by one comma. */
static inline int imoabc_cli_pair(const char *s, double *x, double *y)
{
    char *end = NULL;
    double a, b;

    errno = 0;
    a = imoabc_cli_strtod(s, &end);
    if (errno != 0 || end == s || *end != ',' || !isfinite(a)) {
        return -1;
    }
    s = end + 1;
    b = imoabc_cli_strtod(s, &end);
    if (errno != 0 || end == s || *end != '\0' || !isfinite(b)) {
        return -1;
    }
    *x = a;
    *y = b;
    return 0;
}

/* Seconds on the monotonic clock: for timeouts and rates. */
static inline double imoabc_cli_mono_s(void)
{
    struct timespec ts;

    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* Wall-clock microseconds since the epoch: LCM's utime. */
static inline int64_t imoabc_cli_utime_now(void)
{
    struct timespec ts;

    clock_gettime(CLOCK_REALTIME, &ts);
    return (int64_t)ts.tv_sec * 1000000 + (int64_t)(ts.tv_nsec / 1000);
}

/* ------------------------------------------------------------ option table */

/* Most options a table may hold (apps/cli.c keeps a count per option). */
#define IMOABC_CLI_MAX_OPTS 64

typedef enum {
    IMOABC_CLI_T_HEADING = 0, /* no option: the title of the group that follows */
    IMOABC_CLI_T_FLAG,        /* no value: sets the int at dest to 1 */
    IMOABC_CLI_T_INT,         /* decimal integer in [ilo, ihi]: int32_t or int64_t at dest */
    IMOABC_CLI_T_DOUBLE,      /* decimal number in [lo, hi]: double at dest */
    IMOABC_CLI_T_STRING,      /* any text, or a non-empty one (ilo 1): const char * at dest */
    IMOABC_CLI_T_POINT,       /* "X,Y", both in [lo, hi]: imoabc_point_t at dest */
    IMOABC_CLI_T_CHOICE,      /* one of choices: the matching const char * at dest */
    IMOABC_CLI_T_CUSTOM,      /* parse() reads the value into dest */
    IMOABC_CLI_T_PREFIX,      /* --channel-prefix: an imoabc_cli_channels_t at dest */
    IMOABC_CLI_T_CHANNEL      /* an LCM channel name: const char * at dest (below) */
} imoabc_cli_type_t;

typedef struct imoabc_cli_opt imoabc_cli_opt_t;

struct imoabc_cli_opt {
    imoabc_cli_type_t type;
    const char *name;     /* "--seed"; a heading's title */
    const char *metavar;  /* "N" in "--seed N"; NULL: by type */
    const char *unit;     /* "m", "ms", "rad/s"; NULL: none */
    long long ilo, ihi;   /* INT: the range, ends included; STRING: ilo = least length */
    double lo, hi;        /* DOUBLE, POINT: the range, ends included (HUGE_VAL: open) */
    const char *const *choices; /* CHOICE: the names, NULL-terminated */
    const char *channel;  /* CHANNEL: the default name, before the prefix */
    const char *help;     /* what it does; range, unit and default are added */
    const char *dflt;     /* the default as --help tells it; NULL: the value at dest */
    void *dest;           /* what the option sets (not read for a heading) */
    size_t dest_size;     /* INT: sizeof the integer at dest, 4 or 8 */
    /* CUSTOM: read value into opt->dest; 0, or -1 with why (the reason,
     * without the option and the value) filled. */
    int (*parse)(const imoabc_cli_opt_t *opt, const char *value, char *why, size_t why_len);
    int *given;           /* NULL, or set to the number of times it was given */
    int repeat;           /* 1: may be given more than once (else an error) */
};

typedef struct {
    const char *prog;     /* "imoabc-plan", the prefix of every message */
    const char *synopsis; /* after "usage: PROG " */
    const char *about;    /* text between the usage line and the options; may be NULL */
    const char *epilog;   /* text after the options; may be NULL */
    const imoabc_cli_opt_t *opts;
    int n_opts;
    int usage_status;     /* exit status after a command-line error */
    /* Arguments that are no option (NULL args: none taken): up to max_args
     * of them are stored in args[], their number in *n_args. */
    const char *args_metavar; /* "MAP..." in --help */
    const char **args;
    int *n_args;
    int max_args;
} imoabc_cli_t;

#define IMOABC_CLI_COUNT(a) ((int)(sizeof(a) / sizeof((a)[0])))
/* .opts and .n_opts of an imoabc_cli_t, from an array of entries. */
#define IMOABC_CLI_TABLE(a) .opts = (a), .n_opts = IMOABC_CLI_COUNT(a)

/* The fields of one table entry, inside braces: {IMOABC_CLI_INT(...)}, so
 * that .dflt, .given or .repeat can follow: {IMOABC_CLI_INT(...), .dflt = "x"}. */
#define IMOABC_CLI_GROUP(title) .type = IMOABC_CLI_T_HEADING, .name = (title)
#define IMOABC_CLI_FLAG(nm, d, hl)                                                                 \
    .type = IMOABC_CLI_T_FLAG, .name = (nm), .dest = (d), .help = (hl)
#define IMOABC_CLI_INT(nm, mv, un, l, h, d, hl)                                                    \
    .type = IMOABC_CLI_T_INT, .name = (nm), .metavar = (mv), .unit = (un), .ilo = (l), .ihi = (h), \
    .dest = (d), .dest_size = sizeof *(d), .help = (hl)
#define IMOABC_CLI_DOUBLE(nm, mv, un, l, h, d, hl)                                                 \
    .type = IMOABC_CLI_T_DOUBLE, .name = (nm), .metavar = (mv), .unit = (un), .lo = (l),          \
    .hi = (h), .dest = (d), .help = (hl)
#define IMOABC_CLI_STRING(nm, mv, d, hl)                                                           \
    .type = IMOABC_CLI_T_STRING, .name = (nm), .metavar = (mv), .dest = (d), .help = (hl)
/* A file name: a string that may not be empty. */
#define IMOABC_CLI_FILE(nm, d, hl)                                                                 \
    .type = IMOABC_CLI_T_STRING, .name = (nm), .metavar = "FILE", .ilo = 1, .dest = (d),          \
    .help = (hl)
#define IMOABC_CLI_POINT(nm, mv, un, l, h, d, hl)                                                  \
    .type = IMOABC_CLI_T_POINT, .name = (nm), .metavar = (mv), .unit = (un), .lo = (l), .hi = (h), \
    .dest = (d), .help = (hl)
#define IMOABC_CLI_CHOICE(nm, mv, ch, d, hl)                                                       \
    .type = IMOABC_CLI_T_CHOICE, .name = (nm), .metavar = (mv), .choices = (ch), .dest = (d),      \
    .help = (hl)
#define IMOABC_CLI_CUSTOM(nm, mv, fn, d, hl)                                                       \
    .type = IMOABC_CLI_T_CUSTOM, .name = (nm), .metavar = (mv), .parse = (fn), .dest = (d),        \
    .help = (hl)

/* ---- the robot: one definition for imoabc-plan, the daemon, the simulator
 * and the goal client. Lengths of the body and wheels in metres from 1 nm to
 * 1 km, speeds and accelerations up to 1e6 rad/s and 1e9 rad/s^2: wide on
 * purpose, a sanity bound and no opinion on robots; imoabc_robot_check
 * still judges the robot as a whole. ---- */

/* The planning deadline's bound, ms: the LCM protocol's (a plan request's
 * deadline_ms, IMOABC_LCM_MAX_DEADLINE_MS in src/lcm/convert.h; the daemon
 * checks that the two agree). */
#define IMOABC_CLI_MAX_DEADLINE_MS 600000

/* The planner's seed: a plan request's int64, non-negative; what 0 means is
 * the program's to say in hl. IMOABC_CLI_SEED_NAMED is a seed under another
 * name and with an upper bound hi (imoabc-bench's --seed-base, the first of
 * a series of seeds); d an int64_t as for --seed. */
#define IMOABC_CLI_SEED_NAMED(nm, hi, d, hl) IMOABC_CLI_INT(nm, "N", NULL, 0, hi, d, hl)
#define IMOABC_CLI_SEED(d, hl) IMOABC_CLI_SEED_NAMED("--seed", INT64_MAX, d, hl)
/* The LCM provider of the programs on LCM. */
#define IMOABC_CLI_LCM_URL(d)                                                                      \
    IMOABC_CLI_CUSTOM("--lcm-url", "URL", imoabc_cli_read_lcm_url, d,                             \
                      "LCM provider: udpm://, tcpq://HOST:PORT, memq://, file://, mpudpm://"),    \
        .dflt = "$LCM_DEFAULT_URL, else LCM's"

#define IMOABC_CLI_ROBOT_RADIUS(d)                                                                 \
    IMOABC_CLI_DOUBLE("--robot-radius", "R", "map units", 0.0, 1e9, d,                            \
                      "clearance every path keeps from obstacles and from the map's edge; "      \
                      "0 plans for a point")
/* The safety layers over a distance (imoabc_inflation_span); each program
 * says its default with .dflt. */
#define IMOABC_CLI_INFLATION_RADIUS(d)                                                             \
    IMOABC_CLI_DOUBLE("--inflation-radius", "D", "map units", 0.0, 1e9, d,                        \
                      "spread the paper's three safety layers 0.7, 0.4, 0.1 over D beyond "     \
                      "the robot's clearance: ceil(D / resolution) layers, layer k of n "       \
                      "costing 1 - 0.9 k / n (docs/model.md); 0 = no layers")
#define IMOABC_CLI_DEADLINE_MS(d, hl)                                                              \
    IMOABC_CLI_DOUBLE("--deadline-ms", "MS", "ms", 0.0, (double)IMOABC_CLI_MAX_DEADLINE_MS, d, hl)
#define IMOABC_CLI_MAP_UNIT_M(d)                                                                   \
    IMOABC_CLI_DOUBLE("--map-unit-m", "M", "m", 1e-9, 1e6, d, "metres per map unit")
#define IMOABC_CLI_WHEEL_RADIUS(d)                                                                 \
    IMOABC_CLI_DOUBLE("--wheel-radius", "M", "m", 1e-9, 1e3, d, "wheel radius R")
#define IMOABC_CLI_TRACK_WIDTH(d)                                                                  \
    IMOABC_CLI_DOUBLE("--track-width", "M", "m", 1e-9, 1e3, d, "distance l between the wheels")
#define IMOABC_CLI_MAX_WHEEL_SPEED(d)                                                              \
    IMOABC_CLI_DOUBLE("--max-wheel-speed", "W", "rad/s", 1e-9, 1e6, d, "wheel speed limit")
#define IMOABC_CLI_MAX_WHEEL_ACCEL(d)                                                              \
    IMOABC_CLI_DOUBLE("--max-wheel-accel", "A", "rad/s^2", 1e-9, 1e9, d,                          \
                      "wheel acceleration limit")
#define IMOABC_CLI_BODY_LENGTH(d)                                                                  \
    IMOABC_CLI_DOUBLE("--body-length", "M", "m", 1e-9, 1e3, d, "body box length")
#define IMOABC_CLI_BODY_WIDTH(d)                                                                   \
    IMOABC_CLI_DOUBLE("--body-width", "M", "m", 1e-9, 1e3, d, "body box width")
#define IMOABC_CLI_CENTROID_OFFSET(d)                                                              \
    IMOABC_CLI_DOUBLE("--centroid-offset", "M", "m", 0.0, 1e3, d,                                 \
                      "d, the body's centre C behind the wheel axle's midpoint P")

/* Table entries, with braces, for the imoabc_robot_t at r: its body, and
 * its wheels and motors. */
#define IMOABC_CLI_ROBOT_BODY(r)                                                                   \
    {IMOABC_CLI_BODY_LENGTH(&(r)->body_length_m)}, {IMOABC_CLI_BODY_WIDTH(&(r)->body_width_m)},   \
    {IMOABC_CLI_CENTROID_OFFSET(&(r)->centroid_offset_m)}
#define IMOABC_CLI_ROBOT_WHEELS(r)                                                                 \
    {IMOABC_CLI_WHEEL_RADIUS(&(r)->wheel_radius_m)}, {IMOABC_CLI_TRACK_WIDTH(&(r)->track_width_m)},\
    {IMOABC_CLI_MAX_WHEEL_SPEED(&(r)->max_wheel_speed_rad_s)},                                     \
    {IMOABC_CLI_MAX_WHEEL_ACCEL(&(r)->max_wheel_accel_rad_s2)}

/* ---- LCM channels, and the prefix that lets several robots share a hub.
 *
 * Every LCM program names its channels with IMOABC_CLI_CHANNEL entries (an
 * option such as --map-channel and the default name, IMOABC_MAP) and takes
 * one IMOABC_CLI_CHANNEL_PREFIX entry, --channel-prefix P. When the parse
 * succeeds, each channel option that was not given gets P followed by its
 * default name (R1_ + IMOABC_MAP = R1_IMOABC_MAP), written into the
 * imoabc_cli_channels_t of the prefix entry; a channel option that was
 * given keeps its value as it is, prefix or not. Without P (or with P = "")
 * the defaults stay as they are. Adding a channel to a program is one table
 * entry.
 *
 * A prefix is at most IMOABC_CLI_MAX_CHANNEL_PREFIX characters of
 * [A-Za-z0-9_/-]: LCM subscribes with channel names read as POSIX extended
 * regular expressions ("^NAME$"), so '.', '*', '+', '(' ... would subscribe
 * to other channels than the name says; these characters mean themselves.
 * Any name, given or composed, is 1 to IMOABC_CLI_MAX_CHANNEL characters:
 * LCM's LCM_MAX_CHANNEL_NAME_LENGTH (lcm/lcm.h, checked in
 * apps/imoabc-plannerd.c), beyond which udpm refuses to send and drops what
 * it receives. 32 + the longest default name (31 at most, checked in
 * tests/test_cli.c) stays within it. ---- */
#define IMOABC_CLI_MAX_CHANNEL 63
#define IMOABC_CLI_MAX_CHANNEL_PREFIX 32
#define IMOABC_CLI_MAX_CHANNELS 16 /* channel entries of one table */
#define IMOABC_CLI_STR_(x) #x
#define IMOABC_CLI_STR(x) IMOABC_CLI_STR_(x)

/* What the prefix entry sets: the prefix as given (NULL or "": none) and
 * the composed names the channel variables then point to. It must outlive
 * every use of those names (a program keeps it static). */
typedef struct {
    const char *prefix;
    char names[IMOABC_CLI_MAX_CHANNELS][IMOABC_CLI_MAX_CHANNEL + 1];
} imoabc_cli_channels_t;

#define IMOABC_CLI_CHANNEL_PREFIX(c)                                                               \
    .type = IMOABC_CLI_T_PREFIX, .name = "--channel-prefix", .metavar = "P", .dest = (c),         \
    .help = "put P before every default channel name, so that several robots share one hub: "    \
            "R1_ makes IMOABC_MAP R1_IMOABC_MAP; letters, digits, _, - and /, at most "           \
            IMOABC_CLI_STR(IMOABC_CLI_MAX_CHANNEL_PREFIX) " characters; a channel option given "  \
            "names its channel in full (docs/lcm.md)",                                            \
    .dflt = "none"
/* A channel option: nm "--map-channel", base "IMOABC_MAP", d a const char **. */
#define IMOABC_CLI_CHANNEL(nm, base, d, hl)                                                        \
    .type = IMOABC_CLI_T_CHANNEL, .name = (nm), .metavar = "NAME", .channel = (base),             \
    .dest = (d), .help = (hl)

/* 0 when p is a valid prefix ("" included), else -1 with why (no option
 * name, no value) filled. */
int imoabc_cli_check_prefix(const char *p, char *why, size_t why_len);

/* prefix + base into out (out_len bytes): 0, or -1 with why filled when the
 * prefix is invalid or the name would be longer than IMOABC_CLI_MAX_CHANNEL
 * (or out_len - 1). What the parser does for each channel option; for names
 * a program makes itself (another robot's channels, say). */
int imoabc_cli_channel_name(const char *prefix, const char *base, char *out, size_t out_len,
                            char *why, size_t why_len);

/* Read argv against the table, setting what the options point to; argv[0]
 * is the program's name and is skipped (a program with subcommands passes
 * argc - 1, argv + 1 with the subcommand's own table). A value follows its
 * option as the next word (--seed 7) or after '=' (--seed=7); a word that
 * names an option (or is "--") is no value. "--" ends the options: every
 * word after it is an argument. An option given twice is an error unless
 * .repeat; a flag given twice is simply set. At the end the channel
 * options not given get their names (the prefix + the default; a composed
 * name too long is an error). Returns 0 to go on, 1 when
 * --help (or -h) was asked for (nothing more is read), -1 on an error, with
 * msg (one line, no program name) saying which option, which value and
 * what was wanted: its range and unit for a number. */
int imoabc_cli_parse(const imoabc_cli_t *cli, int argc, char **argv, char *msg, size_t msg_len);

/* Write the --help text: usage, about, the options by group with their
 * metavar, help, range, unit and default, -h/--help, the epilog. */
void imoabc_cli_help(const imoabc_cli_t *cli, FILE *f);

/* imoabc_cli_parse as a program uses it: -1 to go on; else the exit status,
 * 0 after --help was written to stdout, cli->usage_status after an error
 * told in one line on stderr ("PROG: msg"). */
int imoabc_cli_run(const imoabc_cli_t *cli, int argc, char **argv);

/* The signals of a program on LCM: SIGINT and SIGTERM call on_stop (which
 * asks the main loop to end), SIGPIPE is ignored, since writing to a hub
 * that died is a lost connection to make again, not the program's end. */
void imoabc_cli_stop_signals(void (*on_stop)(int));

/* The CUSTOM reader of --lcm-url: the value into the const char * at
 * opt->dest when it names a provider liblcm has (a typo would otherwise
 * make a program retry its connection for ever). */
int imoabc_cli_read_lcm_url(const imoabc_cli_opt_t *opt, const char *value, char *why,
                            size_t why_len);

#endif
