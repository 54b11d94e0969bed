/*
 * apps/cli.c - the option table of apps/cli.h: parsing argv against it and
 * writing --help from it. No heap; messages go to the caller's buffer.
 */
#include "cli.h"

#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <signal.h>
#include <stdio.h>
#include <string.h>

#define HELP_WIDTH 79     /* --help lines are wrapped before this column */
#define HELP_COLUMN_MAX 30 /* help text starts at most this far right */

#ifdef __GNUC__
static void say(char *buf, size_t len, const char *fmt, ...) __attribute__((format(printf, 3, 4)));
#endif

static void say(char *buf, size_t len, const char *fmt, ...)
{
    va_list ap;

    if (buf == NULL || len == 0) {
        return;
    }
    va_start(ap, fmt);
    (void)vsnprintf(buf, len, fmt, ap);
    va_end(ap);
}

static const char *metavar_of(const imoabc_cli_opt_t *o)
{
    if (o->metavar != NULL) {
        return o->metavar;
    }
    switch (o->type) {
    case IMOABC_CLI_T_INT: return "N";
    case IMOABC_CLI_T_DOUBLE: return "X";
    case IMOABC_CLI_T_POINT: return "X,Y";
    case IMOABC_CLI_T_FLAG:
    case IMOABC_CLI_T_HEADING: return NULL;
    default: return "VALUE";
    }
}

/* "LO..HI UNIT", "at least LO UNIT", or "" when the number is unbounded. */
static void range_text(const imoabc_cli_opt_t *o, char *buf, size_t len)
{
    const char *unit = o->unit != NULL ? o->unit : "";
    const char *sp = o->unit != NULL ? " " : "";

    buf[0] = '\0';
    if (o->type == IMOABC_CLI_T_INT) {
        say(buf, len, "%lld..%lld%s%s", o->ilo, o->ihi, sp, unit);
    } else if (o->type == IMOABC_CLI_T_DOUBLE || o->type == IMOABC_CLI_T_POINT) {
        if (isfinite(o->lo) && isfinite(o->hi)) {
            say(buf, len, "%.10g..%.10g%s%s", o->lo, o->hi, sp, unit);
        } else if (isfinite(o->lo)) {
            say(buf, len, "at least %.10g%s%s", o->lo, sp, unit);
        } else if (isfinite(o->hi)) {
            say(buf, len, "at most %.10g%s%s", o->hi, sp, unit);
        } else if (o->unit != NULL) {
            say(buf, len, "%s", unit);
        }
    } else if (o->type == IMOABC_CLI_T_CHOICE) {
        size_t used = 0;
        int k;
        for (k = 0; o->choices[k] != NULL && used + 1 < len; ++k) {
            int n = snprintf(buf + used, len - used, "%s%s", k > 0 ? "|" : "", o->choices[k]);
            if (n < 0) {
                break;
            }
            used += (size_t)n;
        }
    }
}

static long long read_int(const imoabc_cli_opt_t *o)
{
    if (o->dest_size == sizeof(int32_t)) {
        int32_t v;
        memcpy(&v, o->dest, sizeof v);
        return v;
    } else {
        int64_t v;
        memcpy(&v, o->dest, sizeof v);
        return v;
    }
}

/* The default as --help tells it; "" for none. prefixed: the table has a
 * --channel-prefix, which goes before a channel's default name. */
static void default_text(const imoabc_cli_opt_t *o, int prefixed, char *buf, size_t len)
{
    buf[0] = '\0';
    if (o->dflt != NULL) {
        say(buf, len, "%s", o->dflt);
        return;
    }
    if (o->type == IMOABC_CLI_T_CHANNEL) {
        say(buf, len, "%s%s", o->channel, prefixed ? " after the prefix" : "");
        return;
    }
    if (o->dest == NULL) {
        return;
    }
    switch (o->type) {
    case IMOABC_CLI_T_INT: say(buf, len, "%lld", read_int(o)); break;
    case IMOABC_CLI_T_DOUBLE: say(buf, len, "%.10g", *(const double *)o->dest); break;
    case IMOABC_CLI_T_POINT: {
        const imoabc_point_t *p = (const imoabc_point_t *)o->dest;
        say(buf, len, "%.10g,%.10g", p->x, p->y);
        break;
    }
    case IMOABC_CLI_T_STRING:
    case IMOABC_CLI_T_CHOICE: {
        const char *s = *(const char *const *)o->dest;
        if (s != NULL) {
            say(buf, len, "%s", s);
        }
        break;
    }
    default: break;
    }
}

/* ------------------------------------------------------------------ help */

/* Write text from column col, wrapped before HELP_WIDTH; the first line
 * continues where the cursor is (at column at). */
static void wrap(FILE *f, const char *text, int at, int col)
{
    const char *p = text;

    while (*p != '\0') {
        const char *w = p;
        int n;
        while (*w != '\0' && *w != ' ') {
            w++;
        }
        n = (int)(w - p);
        if (at > col && at + 1 + n > HELP_WIDTH) {
            fprintf(f, "\n%*s", col, "");
            at = col;
        } else if (at > col) {
            fputc(' ', f);
            at++;
        }
        fprintf(f, "%.*s", n, p);
        at += n;
        p = *w == ' ' ? w + 1 : w;
    }
    fputc('\n', f);
}

static int label_width(const imoabc_cli_opt_t *o)
{
    const char *mv = metavar_of(o);
    return 2 + (int)strlen(o->name) + (mv != NULL ? 1 + (int)strlen(mv) : 0);
}

void imoabc_cli_help(const imoabc_cli_t *cli, FILE *f)
{
    int col = 12, k, prefixed = 0;

    for (k = 0; k < cli->n_opts; ++k) {
        const imoabc_cli_opt_t *o = &cli->opts[k];
        int w = label_width(o) + 2;
        prefixed = prefixed || o->type == IMOABC_CLI_T_PREFIX;
        if (o->type != IMOABC_CLI_T_HEADING && w > col && w <= HELP_COLUMN_MAX) {
            col = w;
        }
    }
    fprintf(f, "usage: %s %s\n", cli->prog, cli->synopsis);
    if (cli->about != NULL) {
        fprintf(f, "\n%s", cli->about);
    }
    for (k = 0; k < cli->n_opts; ++k) {
        const imoabc_cli_opt_t *o = &cli->opts[k];
        const char *mv = metavar_of(o);
        char text[1024], range[160], dflt[160];
        int at;

        if (o->type == IMOABC_CLI_T_HEADING) {
            fprintf(f, "\n%s\n", o->name);
            continue;
        }
        range_text(o, range, sizeof range);
        default_text(o, prefixed, dflt, sizeof dflt);
        say(text, sizeof text, "%s%s%s%s%s%s%s%s", o->help != NULL ? o->help : "",
            range[0] != '\0' ? " (" : "", range, range[0] != '\0' ? ")" : "",
            dflt[0] != '\0' ? " [" : "", dflt, dflt[0] != '\0' ? "]" : "",
            o->repeat ? "; repeatable" : "");
        at = fprintf(f, "  %s%s%s", o->name, mv != NULL ? " " : "", mv != NULL ? mv : "");
        if (at + 2 > col) {
            fprintf(f, "\n%*s", col, "");
        } else {
            fprintf(f, "%*s", col - at, "");
        }
        wrap(f, text, col, col);
    }
    fprintf(f, "  -h, --help%*sthis text\n", col - 12 > 1 ? col - 12 : 1, "");
    if (cli->epilog != NULL) {
        fprintf(f, "\n%s", cli->epilog);
    }
}

/* --------------------------------------------------------------- parsing */

static const imoabc_cli_opt_t *find(const imoabc_cli_t *cli, const char *name, size_t n)
{
    int k;

    for (k = 0; k < cli->n_opts; ++k) {
        const imoabc_cli_opt_t *o = &cli->opts[k];
        if (o->type != IMOABC_CLI_T_HEADING && strlen(o->name) == n &&
            strncmp(o->name, name, n) == 0) {
            return o;
        }
    }
    return NULL;
}

static int is_help(const char *a)
{
    return strcmp(a, "--help") == 0 || strcmp(a, "-h") == 0;
}

/* A word that names an option of the table: then it is no value. */
static int names_option(const imoabc_cli_t *cli, const char *a)
{
    const char *eq;

    if (a[0] != '-' || a[1] != '-') {
        return is_help(a);
    }
    if (a[2] == '\0') {
        return 1; /* "--" ends the options: no value either */
    }
    eq = strchr(a, '=');
    return is_help(a) || find(cli, a, eq != NULL ? (size_t)(eq - a) : strlen(a)) != NULL;
}

/* Set what o points to from value; 0, or -1 with why filled. */
static int store(const imoabc_cli_opt_t *o, const char *value, char *why, size_t len)
{
    char range[160];

    range_text(o, range, sizeof range);
    switch (o->type) {
    case IMOABC_CLI_T_INT: {
        char *end = NULL;
        long long v;
        errno = 0;
        v = strtoll(value, &end, 10);
        if (end == value || *end != '\0') {
            say(why, len, "not an integer (want %s)", range);
            return -1;
        }
        if (errno == ERANGE || v < o->ilo || v > o->ihi) {
            say(why, len, "out of range %s", range);
            return -1;
        }
        if (o->dest_size == sizeof(int32_t)) {
            int32_t t = (int32_t)v;
            memcpy(o->dest, &t, sizeof t);
        } else {
            int64_t t = (int64_t)v;
            memcpy(o->dest, &t, sizeof t);
        }
        return 0;
    }
    case IMOABC_CLI_T_DOUBLE: {
        double v;
        if (imoabc_cli_double(value, -HUGE_VAL, HUGE_VAL, &v) != 0) {
            say(why, len, "not a finite decimal number (want %s)", range);
            return -1;
        }
        if (!(v >= o->lo && v <= o->hi)) {
            say(why, len, "out of range %s", range);
            return -1;
        }
        *(double *)o->dest = v;
        return 0;
    }
    case IMOABC_CLI_T_POINT: {
        double x, y;
        if (imoabc_cli_pair(value, &x, &y) != 0) {
            say(why, len, "want %s, two decimal numbers", metavar_of(o));
            return -1;
        }
        if (!(x >= o->lo && x <= o->hi && y >= o->lo && y <= o->hi)) {
            say(why, len, "out of range %s", range);
            return -1;
        }
        ((imoabc_point_t *)o->dest)->x = x;
        ((imoabc_point_t *)o->dest)->y = y;
        return 0;
    }
    case IMOABC_CLI_T_STRING:
        if ((long long)strlen(value) < o->ilo) {
            say(why, len, "want %s, got nothing", metavar_of(o));
            return -1;
        }
        *(const char **)o->dest = value;
        return 0;
    case IMOABC_CLI_T_CHOICE: {
        int k;
        for (k = 0; o->choices[k] != NULL; ++k) {
            if (strcmp(value, o->choices[k]) == 0) {
                *(const char **)o->dest = o->choices[k];
                return 0;
            }
        }
        say(why, len, "want one of ");
        for (k = 0; o->choices[k] != NULL; ++k) {
            size_t used = strlen(why);
            say(why + used, len - used, "%s%s", k == 0 ? "" : o->choices[k + 1] ? ", " : " or ",
                o->choices[k]);
        }
        return -1;
    }
    case IMOABC_CLI_T_PREFIX:
        if (imoabc_cli_check_prefix(value, why, len) != 0) {
            return -1;
        }
        ((imoabc_cli_channels_t *)o->dest)->prefix = value;
        return 0;
    case IMOABC_CLI_T_CHANNEL: {
        size_t n = strlen(value);
        if (n < 1 || n > IMOABC_CLI_MAX_CHANNEL) {
            say(why, len, "want a channel name of 1 to %d characters (LCM's limit), got %zu",
                IMOABC_CLI_MAX_CHANNEL, n);
            return -1;
        }
        *(const char **)o->dest = value;
        return 0;
    }
    case IMOABC_CLI_T_CUSTOM:
        why[0] = '\0';
        if (o->parse(o, value, why, len) != 0) {
            if (why[0] == '\0') {
                say(why, len, "want %s", metavar_of(o));
            }
            return -1;
        }
        return 0;
    default:
        say(why, len, "option of no known type");
        return -1;
    }
}

/* After a parse: each channel option not given gets the prefix and its
 * default name (apps/cli.h). 0, or -1 with msg filled. */
static int resolve_channels(const imoabc_cli_t *cli, const int *count, char *msg, size_t msg_len)
{
    imoabc_cli_channels_t *chans = NULL;
    const char *prefix = "";
    int k, used = 0;

    for (k = 0; k < cli->n_opts; ++k) {
        if (cli->opts[k].type == IMOABC_CLI_T_PREFIX) {
            if (chans != NULL) {
                say(msg, msg_len, "option table with two channel prefixes");
                return -1;
            }
            chans = (imoabc_cli_channels_t *)cli->opts[k].dest;
        }
    }
    if (chans != NULL && chans->prefix != NULL) {
        prefix = chans->prefix;
    }
    for (k = 0; k < cli->n_opts; ++k) {
        const imoabc_cli_opt_t *o = &cli->opts[k];
        char why[256];

        if (o->type != IMOABC_CLI_T_CHANNEL || count[k] > 0) {
            continue;
        }
        if (prefix[0] == '\0') {
            *(const char **)o->dest = o->channel;
            continue;
        }
        if (used >= IMOABC_CLI_MAX_CHANNELS) {
            say(msg, msg_len, "option table with more than %d channels", IMOABC_CLI_MAX_CHANNELS);
            return -1;
        }
        if (imoabc_cli_channel_name(prefix, o->channel, chans->names[used],
                                    sizeof chans->names[used], why, sizeof why) != 0) {
            say(msg, msg_len, "--channel-prefix '%s': %s", prefix, why);
            return -1;
        }
        *(const char **)o->dest = chans->names[used++];
    }
    return 0;
}

int imoabc_cli_parse(const imoabc_cli_t *cli, int argc, char **argv, char *msg, size_t msg_len)
{
    int count[IMOABC_CLI_MAX_OPTS];
    const char *first[IMOABC_CLI_MAX_OPTS];
    int i, k, n_args = 0, after_dashes = 0;

    if (cli->n_opts > IMOABC_CLI_MAX_OPTS) {
        say(msg, msg_len, "option table of %d entries, at most %d", cli->n_opts,
            IMOABC_CLI_MAX_OPTS);
        return -1;
    }
    for (k = 0; k < cli->n_opts; ++k) {
        count[k] = 0;
        first[k] = NULL;
        if (cli->opts[k].given != NULL) {
            *cli->opts[k].given = 0;
        }
    }
    for (i = 1; i < argc; ++i) {
        const char *a = argv[i], *eq, *value;
        const imoabc_cli_opt_t *o;
        char why[256];

        if (!after_dashes && strcmp(a, "--") == 0) {
            after_dashes = 1; /* what follows are arguments, even "-x" */
            continue;
        }
        if (!after_dashes && is_help(a)) {
            return 1;
        }
        if (after_dashes || a[0] != '-' || a[1] == '\0') {
            if (cli->args == NULL) {
                say(msg, msg_len, "unexpected argument '%s' (see --help)", a);
                return -1;
            }
            if (n_args >= cli->max_args) {
                say(msg, msg_len, "more than %d %s (see --help)", cli->max_args,
                    cli->args_metavar);
                return -1;
            }
            cli->args[n_args++] = a;
            *cli->n_args = n_args;
            continue;
        }
        eq = a[1] == '-' ? strchr(a, '=') : NULL;
        o = a[1] == '-' ? find(cli, a, eq != NULL ? (size_t)(eq - a) : strlen(a)) : NULL;
        if (o == NULL) {
            say(msg, msg_len, "unknown option %.*s (see --help)",
                eq != NULL ? (int)(eq - a) : (int)strlen(a), a);
            return -1;
        }
        k = (int)(o - cli->opts);
        if (o->type == IMOABC_CLI_T_FLAG) {
            if (eq != NULL) {
                say(msg, msg_len, "%s takes no value, got '%s'", o->name, eq + 1);
                return -1;
            }
            *(int *)o->dest = 1;
        } else {
            if (eq != NULL) {
                value = eq + 1;
            } else if (i + 1 < argc && !names_option(cli, argv[i + 1])) {
                value = argv[++i];
            } else {
                say(msg, msg_len, "%s needs a value: %s %s (see --help)", o->name, o->name,
                    metavar_of(o));
                return -1;
            }
            if (count[k] > 0 && !o->repeat) {
                say(msg, msg_len, "%s given twice ('%s', then '%s')", o->name, first[k], value);
                return -1;
            }
            if (store(o, value, why, sizeof why) != 0) {
                say(msg, msg_len, "%s '%s': %s", o->name, value, why);
                return -1;
            }
            if (first[k] == NULL) {
                first[k] = value;
            }
        }
        count[k]++;
        if (o->given != NULL) {
            *o->given = count[k];
        }
    }
    if (cli->n_args != NULL) {
        *cli->n_args = n_args;
    }
    return resolve_channels(cli, count, msg, msg_len);
}

int imoabc_cli_run(const imoabc_cli_t *cli, int argc, char **argv)
{
    char msg[512];
    int r = imoabc_cli_parse(cli, argc, argv, msg, sizeof msg);

    if (r == 1) {
        imoabc_cli_help(cli, stdout);
        return 0;
    }
    if (r < 0) {
        fprintf(stderr, "%s: %s\n", cli->prog, msg);
        return cli->usage_status;
    }
    return -1;
}

int imoabc_cli_read_lcm_url(const imoabc_cli_opt_t *opt, const char *value, char *why,
                            size_t why_len)
{
    static const char *const providers[] = {"udpm", "tcpq", "memq", "file", "mpudpm"};
    const char *sep = strstr(value, "://");
    size_t k, n = sep != NULL ? (size_t)(sep - value) : 0;

    for (k = 0; sep != NULL && k < sizeof providers / sizeof providers[0]; ++k) {
        if (strlen(providers[k]) == n && strncmp(value, providers[k], n) == 0) {
            *(const char **)opt->dest = value;
            return 0;
        }
    }
    (void)snprintf(why, why_len,
                   "want PROVIDER://..., PROVIDER one of udpm, tcpq, memq, file, mpudpm");
    return -1;
}

/* The characters a prefix may hold: none of them means anything to a POSIX
 * extended regular expression outside brackets. */
static int prefix_char(char c)
{
    return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') ||
           c == '_' || c == '-' || c == '/';
}

int imoabc_cli_check_prefix(const char *p, char *why, size_t why_len)
{
    size_t n = strlen(p), i;

    if (n > IMOABC_CLI_MAX_CHANNEL_PREFIX) {
        say(why, why_len, "%zu characters, at most %d (every channel name must stay within "
                          "LCM's %d)", n, IMOABC_CLI_MAX_CHANNEL_PREFIX, IMOABC_CLI_MAX_CHANNEL);
        return -1;
    }
    for (i = 0; i < n; ++i) {
        unsigned char c = (unsigned char)p[i];
        if (!prefix_char(p[i])) {
            if (c > 32 && c < 127) {
                say(why, why_len, "character '%c' at %zu: a prefix takes letters, digits, _, - "
                                  "and / (LCM reads channel names as regular expressions)",
                    p[i], i + 1);
            } else {
                say(why, why_len, "byte 0x%02x at %zu: a prefix takes letters, digits, _, - "
                                  "and /", (unsigned)c, i + 1);
            }
            return -1;
        }
    }
    return 0;
}

int imoabc_cli_channel_name(const char *prefix, const char *base, char *out, size_t out_len,
                            char *why, size_t why_len)
{
    size_t np, nb;

    if (prefix == NULL) {
        prefix = "";
    }
    if (imoabc_cli_check_prefix(prefix, why, why_len) != 0) {
        return -1;
    }
    np = strlen(prefix);
    nb = strlen(base);
    if (nb == 0 || np + nb > IMOABC_CLI_MAX_CHANNEL || np + nb >= out_len) {
        say(why, why_len, "%s%s would be a channel name of %zu characters, want 1 to %d",
            prefix, base, np + nb,
            out_len - 1 < IMOABC_CLI_MAX_CHANNEL ? (int)(out_len - 1) : IMOABC_CLI_MAX_CHANNEL);
        return -1;
    }
    memcpy(out, prefix, np);
    memcpy(out + np, base, nb + 1);
    return 0;
}

void imoabc_cli_stop_signals(void (*on_stop)(int))
{
    struct sigaction sa;

    memset(&sa, 0, sizeof sa);
    sigemptyset(&sa.sa_mask);
    sa.sa_handler = on_stop;
    (void)sigaction(SIGINT, &sa, NULL);
    (void)sigaction(SIGTERM, &sa, NULL);
    sa.sa_handler = SIG_IGN;
    (void)sigaction(SIGPIPE, &sa, NULL);
}
