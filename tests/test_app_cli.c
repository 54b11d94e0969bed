/* test_app_cli.c - the command lines of imoabc-plannerd, imoabc-sim,
 * imoabc-goal, imoabc-render, imoabc-params (and, for --channel-prefix,
 * imoabc-map-server) as a user meets them: --help, an unknown
 * option (also as the last argument, where it used to be taken for a
 * known option missing its value), a known option missing its value, and a
 * bad value. Each gets its own one-line message and the documented exit
 * status, before any LCM connection or file is opened. And what
 * imoabc-render tells on stderr about paths that do not fit the map it
 * draws them on. (imoabc-plan has its own test, test_plan_cli.c.) */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>

#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

#include "support/textfile.h"

#ifndef IMOABC_BIN_DIR
#define IMOABC_BIN_DIR "build/bin"
#endif

#define MAX_ARGS 24

typedef struct {
    int status;      /* exit status */
    char out[16384]; /* stdout, truncated (the longest --help is under 8 KiB) */
    char err[1024];  /* stderr, truncated */
} outcome_t;

/* Read fd to its end into buf (NUL-terminated, truncated to len - 1). */
static void slurp(int fd, char *buf, size_t len)
{
    size_t used = 0;
    char sink[256];

    for (;;) {
        ssize_t n = used + 1 < len ? read(fd, buf + used, len - 1 - used)
                                   : read(fd, sink, sizeof sink);
        if (n <= 0) {
            break;
        }
        if (used + 1 < len) {
            used += (size_t)n;
        }
    }
    buf[used] = '\0';
    close(fd);
}

/* Run IMOABC_BIN_DIR/prog with the NULL-terminated args; stdin is
 * /dev/null, so nothing can wait on it. */
static void run(const char *prog, const char *const *args, outcome_t *r)
{
    char path[512];
    const char *argv[MAX_ARGS + 2];
    int out[2], err[2], status = 0, n = 0;
    pid_t pid;

    snprintf(path, sizeof path, "%s/%s", IMOABC_BIN_DIR, prog);
    argv[n++] = path;
    while (args[n - 1] != NULL && n <= MAX_ARGS) {
        argv[n] = args[n - 1];
        ++n;
    }
    argv[n] = NULL;
    assert_int_equal(pipe(out), 0);
    assert_int_equal(pipe(err), 0);
    pid = fork();
    if (pid == 0) {
        int in = open("/dev/null", O_RDONLY);
        if (in >= 0) {
            dup2(in, 0);
        }
        dup2(out[1], 1);
        dup2(err[1], 2);
        close(out[0]);
        close(err[0]);
        execv(path, (char *const *)argv);
        _exit(127);
    }
    assert_true(pid > 0);
    close(out[1]);
    close(err[1]);
    /* --help texts fit the pipe's buffer, so reading one pipe after the
     * other cannot stall the child. */
    slurp(out[0], r->out, sizeof r->out);
    slurp(err[0], r->err, sizeof r->err);
    assert_int_equal(waitpid(pid, &status, 0), pid);
    assert_true(WIFEXITED(status));
    r->status = WEXITSTATUS(status);
}

/* One line on stderr, holding want. */
static void assert_one_line(const outcome_t *r, const char *want)
{
    const char *nl = strchr(r->err, '\n');
    if (strstr(r->err, want) == NULL || nl == NULL || nl[1] != '\0') {
        fail_msg("stderr '%s' is not one line holding '%s'", r->err, want);
    }
}

/* A program's usage errors: prog, its exit status for them, a known option
 * that takes a value, a value it rejects, and an option that takes any
 * string (so only a missing value can be wrong with it). */
typedef struct {
    const char *prog;
    int usage_status;
    const char *option;
    const char *bad_value;
    const char *string_option;
} program_t;

static const program_t programs[] = {
    {"imoabc-plannerd", 2, "--population", "1", "--map-channel"},
    {"imoabc-sim", 1, "--rate-hz", "fast", "--map"},
    {"imoabc-goal", 1, "--iterations", "-5", "--map"},
    {"imoabc-render", 2, "--width", "3", "--title"},
    {"imoabc-params", 2, "--deadline-ms", "-1", "--params-channel"},
};

/* imoabc-params's own refusals, before any LCM connection: nothing to
 * change, a radius that is neither a number nor the word for the default,
 * an unknown mode, a timeout out of range. */
static void test_params_command_line(void **state)
{
    const char *none[] = {"--lcm-url", "memq://", NULL};
    const char *radius[] = {"--robot-radius", "-3", NULL};
    const char *word[] = {"--inflation-radius", "robot", NULL};
    const char *mode[] = {"--mode", "fast", NULL};
    const char *timeout[] = {"--mode", "paper", "--timeout", "0", NULL};
    outcome_t r;
    (void)state;
    run("imoabc-params", none, &r);
    assert_int_equal(r.status, 2);
    assert_one_line(&r, "nothing to change: give --deadline-ms, --robot-radius");
    run("imoabc-params", radius, &r);
    assert_int_equal(r.status, 2);
    assert_one_line(&r, "want a number of map units in 0..1e9, or \"robot\"");
    run("imoabc-params", word, &r);
    assert_int_equal(r.status, 2);
    assert_one_line(&r, "or \"map\"");
    run("imoabc-params", mode, &r);
    assert_int_equal(r.status, 2);
    assert_one_line(&r, "want one of improved or paper");
    run("imoabc-params", timeout, &r);
    assert_int_equal(r.status, 2);
    assert_one_line(&r, "--timeout");
}

static void test_help(void **state)
{
    size_t k;
    (void)state;
    for (k = 0; k < sizeof programs / sizeof programs[0]; ++k) {
        const program_t *p = &programs[k];
        const char *args[] = {"--help", NULL};
        outcome_t r;
        run(p->prog, args, &r);
        assert_int_equal(r.status, 0);
        assert_true(strncmp(r.out, "usage: ", 7) == 0);
        /* The option used below is one --help documents. */
        assert_non_null(strstr(r.out, p->option));
        assert_string_equal(r.err, "");
    }
}

static void test_unknown_option(void **state)
{
    size_t k;
    (void)state;
    for (k = 0; k < sizeof programs / sizeof programs[0]; ++k) {
        const program_t *p = &programs[k];
        const char *last[] = {"--no-such-option", NULL};
        const char *inner[] = {"--no-such-option", "1", p->option, "2", NULL};
        outcome_t r;
        run(p->prog, last, &r);
        assert_int_equal(r.status, p->usage_status);
        assert_one_line(&r, "unknown option --no-such-option");
        run(p->prog, inner, &r);
        assert_int_equal(r.status, p->usage_status);
        assert_one_line(&r, "unknown option --no-such-option");
    }
}

static void test_missing_value(void **state)
{
    size_t k;
    (void)state;
    for (k = 0; k < sizeof programs / sizeof programs[0]; ++k) {
        const program_t *p = &programs[k];
        const char *args[] = {p->string_option, NULL};
        const char *numeric[] = {p->option, NULL};
        char want[128];
        outcome_t r;
        run(p->prog, args, &r);
        assert_int_equal(r.status, p->usage_status);
        snprintf(want, sizeof want, "%s needs a value", p->string_option);
        assert_one_line(&r, want);
        /* An option whose value is checked as it is read: the missing value
         * is reported as needed (plannerd, sim, goal) or, by imoabc-render,
         * as the empty value '' next to what the option wants. */
        run(p->prog, numeric, &r);
        assert_int_equal(r.status, p->usage_status);
        assert_one_line(&r, p->option);
        if (strstr(r.err, "needs a value") == NULL) {
            assert_string_equal(p->prog, "imoabc-render");
            assert_one_line(&r, "'': want");
        }
    }
}

static void test_bad_value(void **state)
{
    size_t k;
    (void)state;
    for (k = 0; k < sizeof programs / sizeof programs[0]; ++k) {
        const program_t *p = &programs[k];
        const char *args[] = {p->option, p->bad_value, NULL};
        char quoted[64];
        outcome_t r;
        run(p->prog, args, &r);
        assert_int_equal(r.status, p->usage_status);
        /* The message names the option and shows the value it rejected. */
        snprintf(quoted, sizeof quoted, "'%s'", p->bad_value);
        assert_one_line(&r, p->option);
        assert_one_line(&r, quoted);
    }
}

/* An --lcm-url that names no LCM provider is a usage error at once, in
 * every LCM program: the daemon used to retry "provider not found" for
 * ever. A known provider is taken. */
static void test_lcm_url_checked(void **state)
{
    static const char *const bad[] = {"bogus://x", "tcpq:127.0.0.1:1", "", "udpm"};
    size_t k, b;
    (void)state;
    for (k = 0; k < sizeof programs / sizeof programs[0]; ++k) {
        const program_t *p = &programs[k];
        if (strcmp(p->prog, "imoabc-render") == 0) {
            continue; /* reads files, has no --lcm-url */
        }
        for (b = 0; b < sizeof bad / sizeof bad[0]; ++b) {
            const char *args[] = {"--lcm-url", bad[b], NULL};
            outcome_t r;
            run(p->prog, args, &r);
            assert_int_equal(r.status, p->usage_status);
            assert_one_line(&r, "--lcm-url");
            assert_one_line(&r, "PROVIDER one of udpm, tcpq, memq, file, mpudpm");
        }
    }
}

/* --channel-prefix in every LCM program: --help documents it, and a prefix
 * with a character LCM would read as a regular expression, one too long, or
 * a channel name given too long, is a usage error naming the option, the
 * value and the rule, before anything is opened. imoabc-sim's
 * --other-robots takes prefixes by the same rule and refuses its own. */
static void test_channel_prefix_checked(void **state)
{
    static const struct {
        const char *prog;
        int usage_status;
        const char *channel_option;
    } lcm_programs[] = {
        {"imoabc-plannerd", 2, "--status-channel"}, {"imoabc-sim", 1, "--state-channel"},
        {"imoabc-goal", 1, "--request-channel"},    {"imoabc-render", 2, NULL},
        {"imoabc-map-server", 2, "--map-channel"},
    };
    static const char *const too_long = "R123456789012345678901234567890123"; /* 34 */
    static const char *const name_64 =
        "C123456789012345678901234567890123456789012345678901234567890123";
    size_t k;
    outcome_t r;
    (void)state;
    for (k = 0; k < sizeof lcm_programs / sizeof lcm_programs[0]; ++k) {
        const char *help[] = {"--help", NULL};
        const char *dot[] = {"--channel-prefix", "R1.", NULL};
        const char *space[] = {"--channel-prefix", "R 1", NULL};
        const char *longer[] = {"--channel-prefix", too_long, NULL};
        const char *name[] = {lcm_programs[k].channel_option, name_64, NULL};
        run(lcm_programs[k].prog, help, &r);
        assert_int_equal(r.status, 0);
        assert_non_null(strstr(r.out, "--channel-prefix P"));
        run(lcm_programs[k].prog, dot, &r);
        assert_int_equal(r.status, lcm_programs[k].usage_status);
        assert_one_line(&r, "--channel-prefix 'R1.': character '.' at 3: a prefix takes "
                            "letters, digits, _, - and /");
        run(lcm_programs[k].prog, space, &r);
        assert_int_equal(r.status, lcm_programs[k].usage_status);
        assert_one_line(&r, "--channel-prefix 'R 1': byte 0x20 at 2");
        run(lcm_programs[k].prog, longer, &r);
        assert_int_equal(r.status, lcm_programs[k].usage_status);
        assert_one_line(&r, "34 characters, at most 32");
        if (lcm_programs[k].channel_option != NULL) {
            run(lcm_programs[k].prog, name, &r);
            assert_int_equal(r.status, lcm_programs[k].usage_status);
            assert_one_line(&r, "want a channel name of 1 to 63 characters (LCM's limit), "
                                "got 64");
        }
    }
    {
        const char *empty[] = {"--map", "maps/map1.map", "--other-robots", "R2_,,R3_", NULL};
        const char *bad[] = {"--map", "maps/map1.map", "--other-robots", "R2_,R3.", NULL};
        const char *twice[] = {"--map", "maps/map1.map", "--other-robots", "R2_,R2_", NULL};
        const char *self[] = {"--map", "maps/map1.map", "--channel-prefix", "R2_",
                              "--other-robots", "R1_,R2_", NULL};
        run("imoabc-sim", empty, &r);
        assert_int_equal(r.status, 1);
        assert_one_line(&r, "--other-robots 'R2_,,R3_': an empty prefix in the list");
        run("imoabc-sim", bad, &r);
        assert_int_equal(r.status, 1);
        assert_one_line(&r, "--other-robots 'R2_,R3.': prefix 'R3.': character '.' at 3");
        run("imoabc-sim", twice, &r);
        assert_int_equal(r.status, 1);
        assert_one_line(&r, "R2_ is named twice");
        run("imoabc-sim", self, &r);
        assert_int_equal(r.status, 1);
        assert_one_line(&r, "--other-robots names R2_IMOABC_ROBOT_STATE, this robot's own "
                            "state channel");
    }
}

/* imoabc-sim --moving-obstacle: --help documents it; a bad script, one
 * box too many, a box reaching beyond the map and a map rate out of range
 * are usage errors naming the option and the reason, before anything is
 * opened. (The script's every bad field: test_moving_obstacle.c.) */
static void test_sim_moving_obstacle_checked(void **state)
{
    const char *help[] = {"--help", NULL};
    const char *fields[] = {"--map", "maps/map1.map", "--moving-obstacle", "1,2:3,4:5,6", NULL};
    const char *speed[] = {"--map", "maps/map1.map", "--moving-obstacle", "1,2:3,4:5,6:0", NULL};
    const char *size[] = {"--map", "maps/map1.map", "--moving-obstacle", "50,50:60,60:0,6:1",
                          NULL};
    const char *late[] = {"--map", "maps/map1.map", "--moving-obstacle", "50,50:60,60:5,6:1:-2",
                          NULL};
    const char *outside[] = {"--map", "maps/map1.map", "--moving-obstacle",
                             "250,250:250,495:20,20:10", NULL};
    const char *rate[] = {"--map", "maps/map1.map", "--obstacle-map-hz", "0", NULL};
    const char *many[24];
    outcome_t r;
    int k;

    (void)state;
    run("imoabc-sim", help, &r);
    assert_int_equal(r.status, 0);
    assert_non_null(strstr(r.out, "--moving-obstacle X0,Y0:X1,Y1:W,H:SPEED[:T0]"));
    assert_non_null(strstr(r.out, "--obstacle-map-hz"));
    run("imoabc-sim", fields, &r);
    assert_int_equal(r.status, 1);
    assert_one_line(&r, "--moving-obstacle '1,2:3,4:5,6': 3 fields: want X0,Y0:X1,Y1:W,H:SPEED");
    run("imoabc-sim", speed, &r);
    assert_int_equal(r.status, 1);
    assert_one_line(&r, "speed 0: must be > 0 map units per second");
    run("imoabc-sim", size, &r);
    assert_int_equal(r.status, 1);
    assert_one_line(&r, "size 0 x 6: width and height must be > 0 map units");
    run("imoabc-sim", late, &r);
    assert_int_equal(r.status, 1);
    assert_one_line(&r, "start time -2: must be >= 0 s");
    run("imoabc-sim", outside, &r);
    assert_int_equal(r.status, 1);
    assert_one_line(&r, "imoabc-sim: --moving-obstacle 1: the 20 x 20 box centred on (250, 495), "
                        "its end, reaches beyond the map [0, 500] x [0, 500]");
    run("imoabc-sim", rate, &r);
    assert_int_equal(r.status, 1);
    assert_one_line(&r, "--obstacle-map-hz");
    many[0] = "--map";
    many[1] = "maps/map1.map";
    for (k = 0; k < 9; ++k) {
        many[2 + 2 * k] = "--moving-obstacle";
        many[3 + 2 * k] = "30,30:30,40:10,10:1";
    }
    many[20] = NULL;
    run("imoabc-sim", many, &r);
    assert_int_equal(r.status, 1);
    assert_one_line(&r, "more than 8 moving obstacles");
}

/* imoabc-render --channel-prefix: the log channels it reads are the
 * prefixed ones; --channels names them in full instead. */
static void test_render_channel_prefix(void **state)
{
    const char *prefixed[] = {"--lcm-log", "build/tests/empty.lcmlog", "--png",
                              "build/tests/never.png", "--channel-prefix", "R1_", NULL};
    const char *full[] = {"--lcm-log", "build/tests/empty.lcmlog", "--png",
                          "build/tests/never.png", "--channel-prefix", "R1_", "--channels",
                          "M,S,P", NULL};
    outcome_t r;
    (void)state;
    write_text("build/tests/empty.lcmlog", "");
    run("imoabc-render", prefixed, &r);
    assert_int_equal(r.status, 1);
    assert_one_line(&r, "no map on channel R1_IMOABC_MAP (give --map)");
    run("imoabc-render", full, &r);
    assert_int_equal(r.status, 1);
    assert_one_line(&r, "no map on channel M (give --map)");
}

/* imoabc-plannerd --inflation-radius: a negative, NaN or huge value is a
 * usage error naming the option and its range; --help documents it. */
static void test_plannerd_inflation_radius(void **state)
{
    static const char *const bad[] = {"-1", "nan", "1e10", "0.5m"};
    const char *help[] = {"--help", NULL};
    size_t k;
    outcome_t r;
    (void)state;
    run("imoabc-plannerd", help, &r);
    assert_int_equal(r.status, 0);
    assert_non_null(strstr(r.out, "--inflation-radius D"));
    for (k = 0; k < sizeof bad / sizeof bad[0]; ++k) {
        const char *args[] = {"--inflation-radius", bad[k], NULL};
        char quoted[32];
        run("imoabc-plannerd", args, &r);
        assert_int_equal(r.status, 2);
        snprintf(quoted, sizeof quoted, "--inflation-radius '%s'", bad[k]);
        assert_one_line(&r, quoted);
        assert_one_line(&r, "map units");
    }
}

/* imoabc-goal's commands: --help names them; two at once, a command with a
 * goal, --max-wheel-decel without --cancel or --stop, and a bad decel or
 * command id are usage errors (exit 1, one line) before any connection;
 * imoabc-sim and imoabc-plannerd take --command-channel. */
static void test_goal_commands(void **state)
{
    static const struct {
        const char *args[5];
        const char *want;
    } bad[] = {
        {{"--cancel", "--estop", NULL}, "give one of --cancel, --stop, --resume, --estop"},
        {{"--cancel", "--goal", "1,2", NULL}, "--cancel sends a command, not a goal"},
        {{"--map", "maps/map1.map", "--release", NULL}, "--release sends a command, not a goal"},
        {{"--resume", "--max-wheel-decel", "30", NULL}, "--max-wheel-decel goes with --cancel"},
        {{"--stop", "--max-wheel-decel", "nan", NULL}, "--max-wheel-decel 'nan'"},
        {{"--cancel", "--max-wheel-decel", "-1", NULL}, "--max-wheel-decel '-1'"},
        {{"--cancel", "--command-id", "-3", NULL}, "--command-id '-3'"},
        {{"--estop", "--command-channel", NULL}, "--command-channel needs a value"},
        /* The goal heading: a number of radians, within +-10. */
        {{"--goal", "1,2", "--goal-heading", "north", NULL}, "--goal-heading 'north'"},
        {{"--goal", "1,2", "--goal-heading", "11", NULL}, "--goal-heading '11'"},
        {{"--goal", "1,2", "--goal-heading", "nan", NULL}, "--goal-heading 'nan'"},
    };
    static const char *const progs[] = {"imoabc-goal", "imoabc-sim", "imoabc-plannerd"};
    const char *help[] = {"--help", NULL};
    size_t k;
    outcome_t r;
    (void)state;
    for (k = 0; k < sizeof progs / sizeof progs[0]; ++k) {
        run(progs[k], help, &r);
        assert_int_equal(r.status, 0);
        assert_non_null(strstr(r.out, "--command-channel NAME"));
    }
    assert_non_null(strstr(r.out, "ESTOP"));
    run("imoabc-goal", help, &r);
    assert_non_null(strstr(r.out, "--cancel"));
    assert_non_null(strstr(r.out, "--stop"));
    assert_non_null(strstr(r.out, "--resume"));
    assert_non_null(strstr(r.out, "--estop"));
    assert_non_null(strstr(r.out, "--release"));
    assert_non_null(strstr(r.out, "6 cancelled"));
    for (k = 0; k < sizeof bad / sizeof bad[0]; ++k) {
        run("imoabc-goal", bad[k].args, &r);
        assert_int_equal(r.status, 1);
        assert_one_line(&r, bad[k].want);
    }
}

/* imoabc-render: a series argument NAME= with no file is a usage error. */
static void test_render_series_without_file(void **state)
{
    const char *hv[] = {"--hv-csv", "A=", "--hv-png", "build/tests/never.png", NULL};
    const char *front[] = {"--front-csv", "B=", "--front-png", "build/tests/never.png", NULL};
    outcome_t r;
    (void)state;
    run("imoabc-render", hv, &r);
    assert_int_equal(r.status, 2);
    assert_one_line(&r, "--hv-csv 'A=': names no file");
    run("imoabc-render", front, &r);
    assert_int_equal(r.status, 2);
    assert_one_line(&r, "--front-csv 'B=': names no file");
}

/* Paths drawn on a map they do not fit are drawn, with one warning line.
 * On Map1 the row y = 485 is clear of every block (none reaches above
 * y = 460), while the straight line y = 250 runs into the block
 * 110-140 x 230-270 on its first and only segment. */
static void test_render_warns_on_infeasible_paths(void **state)
{
    char dir[] = "/tmp/imoabc-render-XXXXXX", fits[64], hits[64], png[64];
    outcome_t r;
    (void)state;
    assert_non_null(mkdtemp(dir));
    snprintf(fits, sizeof fits, "%s/fits.csv", dir);
    snprintf(hits, sizeof hits, "%s/hits.csv", dir);
    snprintf(png, sizeof png, "%s/out.png", dir);
    write_text(fits, "path,point,x,y\n0,0,20,250\n0,1,20,485\n0,2,480,485\n0,3,480,250\n");
    write_text(hits, "path,point,x,y\n0,0,20,250\n0,1,20,485\n0,2,480,485\n0,3,480,250\n"
                     "1,0,20,250\n1,1,480,250\n");
    {
        const char *args[] = {"--map", "maps/map1.map", "--paths-csv", fits, "--png", png, NULL};
        run("imoabc-render", args, &r);
        assert_int_equal(r.status, 0);
        assert_string_equal(r.err, "");
    }
    {
        const char *args[] = {"--map", "maps/map1.map", "--paths-csv", hits, "--png", png, NULL};
        run("imoabc-render", args, &r);
        assert_int_equal(r.status, 0);
        assert_one_line(&r, "warning: 1 of 2 paths are not collision-free on this map; the "
                            "first, path 1, at segment 0 (20, 250)-(480, 250); drawn as given");
    }
    assert_int_equal(unlink(fits), 0);
    assert_int_equal(unlink(hits), 0);
    assert_int_equal(unlink(png), 0);
    assert_int_equal(rmdir(dir), 0);
}

/* imoabc-render writes no image over an input (the map, the image a ROS
 * map names, a CSV) or over another of its images: each is a usage error
 * before anything is read or written, and the input is left as it was. */
static void test_render_spares_inputs(void **state)
{
    static const char *const yaml_text =
        "image: m.pgm\nresolution: 1.0\norigin: [0.0, 0.0, 0.0]\nnegate: 0\n"
        "occupied_thresh: 0.65\nfree_thresh: 0.196\n";
    static const char *const pgm_text = "P2\n2 2\n255\n254 254\n254 254\n";
    static const char *const csv_text = "path,length,safety,knee\n0,10,1,1\n";
    char dir[] = "/tmp/imoabc-render-XXXXXX", yaml[64], pgm[64], pgm_alias[80], csv[64];
    char now[256];
    outcome_t r;
    (void)state;
    assert_non_null(mkdtemp(dir));
    snprintf(yaml, sizeof yaml, "%s/m.yaml", dir);
    snprintf(pgm, sizeof pgm, "%s/m.pgm", dir);
    snprintf(pgm_alias, sizeof pgm_alias, "%s/./m.pgm", dir);
    snprintf(csv, sizeof csv, "%s/f.csv", dir);
    write_text(yaml, yaml_text);
    write_text(pgm, pgm_text);
    write_text(csv, csv_text);
    {
        const char *args[] = {"--map", yaml, "--png", pgm_alias, NULL};
        run("imoabc-render", args, &r);
        assert_int_equal(r.status, 2);
        assert_one_line(&r, "would overwrite an input");
    }
    {
        const char *args[] = {"--map", yaml, "--png", yaml, NULL};
        run("imoabc-render", args, &r);
        assert_int_equal(r.status, 2);
        assert_one_line(&r, "would overwrite an input");
    }
    {
        const char *args[] = {"--front-csv", csv, "--front-png", csv, NULL};
        run("imoabc-render", args, &r);
        assert_int_equal(r.status, 2);
        assert_one_line(&r, "--front-png");
    }
    {
        char out[80];
        const char *args[] = {"--map", yaml, "--png", out, "--front-csv", csv, "--front-png",
                              out, NULL};
        snprintf(out, sizeof out, "%s/out.png", dir);
        run("imoabc-render", args, &r);
        assert_int_equal(r.status, 2);
        assert_one_line(&r, "--png and --front-png name the same file");
        assert_int_equal(access(out, F_OK), -1);
    }
    read_text(yaml, now, sizeof now);
    assert_string_equal(now, yaml_text);
    read_text(pgm, now, sizeof now);
    assert_string_equal(now, pgm_text);
    read_text(csv, now, sizeof now);
    assert_string_equal(now, csv_text);
    assert_int_equal(unlink(yaml), 0);
    assert_int_equal(unlink(pgm), 0);
    assert_int_equal(unlink(csv), 0);
    assert_int_equal(rmdir(dir), 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_params_command_line),
        cmocka_unit_test(test_help),
        cmocka_unit_test(test_unknown_option),
        cmocka_unit_test(test_missing_value),
        cmocka_unit_test(test_bad_value),
        cmocka_unit_test(test_lcm_url_checked),
        cmocka_unit_test(test_channel_prefix_checked),
        cmocka_unit_test(test_sim_moving_obstacle_checked),
        cmocka_unit_test(test_render_channel_prefix),
        cmocka_unit_test(test_goal_commands),
        cmocka_unit_test(test_plannerd_inflation_radius),
        cmocka_unit_test(test_render_series_without_file),
        cmocka_unit_test(test_render_warns_on_infeasible_paths),
        cmocka_unit_test(test_render_spares_inputs),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
