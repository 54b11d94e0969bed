/* test_cli.c - the option table of apps/cli.h against hand-worked command
 * lines: both forms of a value, each type's checks and messages (the option,
 * the value, the range and the unit), a missing value, an unknown option, an
 * option given twice, "--", arguments, and --help as generated from the
 * table; LCM channel options and --channel-prefix: the names they resolve
 * to, a given channel over the prefix, bad prefixes and names, and every
 * default channel name within LCM's limit under the longest prefix. The
 * programs' own command lines are test_app_cli.c and test_plan_cli.c. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../apps/cli.h"
#include "lcm/channels.h"

#define MAX_WORDS 12

static const char *const k_algos[] = {"abc", "nsga2", "boa", NULL};

/* What a table sets; each test starts from the defaults of fresh(). */
typedef struct {
    int32_t seed;
    int64_t big;
    double radius, deadline;
    imoabc_point_t start;
    const char *out, *map, *algo;
    int quiet, seed_given, tag_given;
    const char *tag;
    const char *args[3];
    int n_args;
} vars_t;

static vars_t g;

static void fresh(void)
{
    memset(&g, 0, sizeof g);
    g.seed = 1;
    g.big = 5;
    g.radius = 0.0;
    g.deadline = 0.0;
    g.out = "out.csv";
    g.algo = k_algos[0];
}

/* The table every test parses against: one option of each type. */
static int parse_with(int with_args, char *msg, size_t len, const char *const *words)
{
    imoabc_cli_opt_t opts[] = {
        {IMOABC_CLI_GROUP("test:")},
        {IMOABC_CLI_INT("--seed", "N", NULL, 0, 1000, &g.seed, "seed"), .given = &g.seed_given},
        {IMOABC_CLI_INT("--big", "N", "items", -3, 5000000000LL, &g.big, "a 64-bit count")},
        {IMOABC_CLI_ROBOT_RADIUS(&g.radius)},
        {IMOABC_CLI_DEADLINE_MS(&g.deadline, "budget")},
        {IMOABC_CLI_POINT("--start", "X,Y", "map units", -10.0, 10.0, &g.start, "start")},
        {IMOABC_CLI_STRING("--out", "FILE", &g.out, "output, may be empty")},
        {IMOABC_CLI_FILE("--map", &g.map, "map file")},
        {IMOABC_CLI_CHOICE("--algo", "NAME", k_algos, &g.algo, "planner")},
        {IMOABC_CLI_FLAG("--quiet", &g.quiet, "say less")},
        {IMOABC_CLI_STRING("--tag", "T", &g.tag, "a tag"), .repeat = 1, .given = &g.tag_given},
    };
    imoabc_cli_t cli = {.prog = "test", .synopsis = "[options]", IMOABC_CLI_TABLE(opts),
                        .usage_status = 2};
    char *argv[MAX_WORDS + 1];
    int argc = 0;

    argv[argc++] = (char *)(uintptr_t) "test";
    while (words[argc - 1] != NULL) {
        assert_true(argc < MAX_WORDS);
        argv[argc] = (char *)(uintptr_t)words[argc - 1];
        argc++;
    }
    argv[argc] = NULL;
    if (with_args) {
        cli.args_metavar = "ARG...";
        cli.args = g.args;
        cli.n_args = &g.n_args;
        cli.max_args = 3;
    }
    msg[0] = '\0';
    return imoabc_cli_parse(&cli, argc, argv, msg, len);
}

/* Parse the NULL-terminated words; the return value, msg holds why. */
static char g_msg[512];
#define PARSE(...) parse_with(0, g_msg, sizeof g_msg, (const char *const[]){__VA_ARGS__, NULL})
#define PARSE_ARGS(...)                                                                          \
    parse_with(1, g_msg, sizeof g_msg, (const char *const[]){__VA_ARGS__, NULL})

static void expect_error(int r, const char *msg)
{
    assert_int_equal(r, -1);
    assert_string_equal(g_msg, msg);
}

static void test_both_forms(void **state)
{
    (void)state;
    fresh();
    assert_int_equal(PARSE("--seed", "7"), 0);
    assert_int_equal(g.seed, 7);
    assert_int_equal(g.seed_given, 1);
    fresh();
    assert_int_equal(PARSE("--seed=8"), 0);
    assert_int_equal(g.seed, 8);
    fresh();
    assert_int_equal(PARSE("--robot-radius=4.6", "--deadline-ms", "5", "--start=-1.5,2"), 0);
    assert_true(g.radius == 4.6);
    assert_true(g.deadline == 5.0);
    assert_true(g.start.x == -1.5 && g.start.y == 2.0);
    /* Only the first '=' splits: the rest is the value. */
    fresh();
    assert_int_equal(PARSE("--out=a=b.csv"), 0);
    assert_string_equal(g.out, "a=b.csv");
    /* An empty value after '=' is a value: allowed for a string... */
    fresh();
    assert_int_equal(PARSE("--out="), 0);
    assert_string_equal(g.out, "");
    /* ... not for a file name. */
    fresh();
    expect_error(PARSE("--map="), "--map '': want FILE, got nothing");
    /* A negative number is a value, not an option. */
    fresh();
    assert_int_equal(PARSE("--big", "-3", "--start", "-10,10"), 0);
    assert_true(g.big == -3);
    assert_true(g.start.x == -10.0 && g.start.y == 10.0);
    /* 64-bit integers beyond int32_t. */
    fresh();
    assert_int_equal(PARSE("--big", "5000000000"), 0);
    assert_true(g.big == 5000000000LL);
    /* Untouched options keep their defaults. */
    assert_int_equal(g.seed, 1);
    assert_int_equal(g.seed_given, 0);
    assert_string_equal(g.algo, "abc");
    assert_int_equal(g.quiet, 0);
}

static void test_out_of_range(void **state)
{
    (void)state;
    /* The ends are in range... */
    fresh();
    assert_int_equal(PARSE("--seed", "0", "--deadline-ms", "600000", "--robot-radius", "0"), 0);
    assert_int_equal(g.seed, 0);
    fresh();
    assert_int_equal(PARSE("--seed", "1000"), 0);
    assert_int_equal(g.seed, 1000);
    /* ... one past them is not; the message says range and unit, and the
     * variable keeps its default. */
    fresh();
    expect_error(PARSE("--seed", "1001"), "--seed '1001': out of range 0..1000");
    assert_int_equal(g.seed, 1);
    fresh();
    expect_error(PARSE("--seed=-1"), "--seed '-1': out of range 0..1000");
    fresh();
    expect_error(PARSE("--big", "-4"), "--big '-4': out of range -3..5000000000 items");
    fresh();
    expect_error(PARSE("--big", "99999999999999999999"),
                 "--big '99999999999999999999': out of range -3..5000000000 items");
    fresh();
    expect_error(PARSE("--robot-radius", "-0.5"),
                 "--robot-radius '-0.5': out of range 0..1000000000 map units");
    assert_true(g.radius == 0.0);
    fresh();
    expect_error(PARSE("--deadline-ms=600000.5"),
                 "--deadline-ms '600000.5': out of range 0..600000 ms");
    fresh();
    expect_error(PARSE("--start", "0,10.5"), "--start '0,10.5': out of range -10..10 map units");
    assert_true(g.start.x == 0.0 && g.start.y == 0.0);
}

static void test_not_a_number(void **state)
{
    (void)state;
    fresh();
    expect_error(PARSE("--seed", "7x"), "--seed '7x': not an integer (want 0..1000)");
    fresh();
    expect_error(PARSE("--seed", "2.0"), "--seed '2.0': not an integer (want 0..1000)");
    fresh();
    expect_error(PARSE("--robot-radius", "0x10"),
                 "--robot-radius '0x10': not a finite decimal number "
                 "(want 0..1000000000 map units)");
    fresh();
    expect_error(PARSE("--robot-radius", "nan"),
                 "--robot-radius 'nan': not a finite decimal number "
                 "(want 0..1000000000 map units)");
    fresh();
    expect_error(PARSE("--deadline-ms", "inf"),
                 "--deadline-ms 'inf': not a finite decimal number (want 0..600000 ms)");
    fresh();
    expect_error(PARSE("--start", "1"), "--start '1': want X,Y, two decimal numbers");
    fresh();
    expect_error(PARSE("--start", "1,2,3"), "--start '1,2,3': want X,Y, two decimal numbers");
    fresh();
    expect_error(PARSE("--algo", "rrt"), "--algo 'rrt': want one of abc, nsga2 or boa");
    fresh();
    assert_int_equal(PARSE("--algo=boa"), 0);
    assert_ptr_equal(g.algo, k_algos[2]);
    fresh();
    expect_error(PARSE("--quiet=1"), "--quiet takes no value, got '1'");
}

static void test_missing_value(void **state)
{
    (void)state;
    /* At the end of the line. */
    fresh();
    expect_error(PARSE("--seed"), "--seed needs a value: --seed N (see --help)");
    /* Followed by another option, in either form, or by --help. */
    fresh();
    expect_error(PARSE("--robot-radius", "--seed", "3"),
                 "--robot-radius needs a value: --robot-radius R (see --help)");
    fresh();
    expect_error(PARSE("--map", "--seed=3"), "--map needs a value: --map FILE (see --help)");
    fresh();
    expect_error(PARSE("--map", "--help"), "--map needs a value: --map FILE (see --help)");
    fresh();
    expect_error(PARSE("--map", "--"), "--map needs a value: --map FILE (see --help)");
    /* A word that only looks like an option is a value. */
    fresh();
    assert_int_equal(PARSE("--out", "--not-an-option"), 0);
    assert_string_equal(g.out, "--not-an-option");
}

static void test_unknown_option(void **state)
{
    (void)state;
    fresh();
    expect_error(PARSE("--seeds", "3"), "unknown option --seeds (see --help)");
    fresh();
    expect_error(PARSE("--seeds=3"), "unknown option --seeds (see --help)");
    /* A prefix of an option is no abbreviation. */
    fresh();
    expect_error(PARSE("--se", "3"), "unknown option --se (see --help)");
    /* Single-dash words other than -h are no options of the table. */
    fresh();
    expect_error(PARSE("-s"), "unknown option -s (see --help)");
    /* Also as the last word, and after good ones, which were read. */
    fresh();
    expect_error(PARSE("--seed", "4", "--bogus"), "unknown option --bogus (see --help)");
    assert_int_equal(g.seed, 4);
    /* A word without a dash, when the program takes no arguments. */
    fresh();
    expect_error(PARSE("map1.map"), "unexpected argument 'map1.map' (see --help)");
}

static void test_repeated_option(void **state)
{
    (void)state;
    fresh();
    expect_error(PARSE("--seed", "3", "--seed=4"), "--seed given twice ('3', then '4')");
    /* Also when the second value is the same, and when it is bad. */
    fresh();
    expect_error(PARSE("--robot-radius", "1", "--robot-radius", "1"),
                 "--robot-radius given twice ('1', then '1')");
    /* .repeat: every value is read, the last stays, given counts them. */
    fresh();
    assert_int_equal(PARSE("--tag", "a", "--tag=b", "--tag", "c"), 0);
    assert_string_equal(g.tag, "c");
    assert_int_equal(g.tag_given, 3);
    /* A flag given twice is set, no error. */
    fresh();
    assert_int_equal(PARSE("--quiet", "--quiet"), 0);
    assert_int_equal(g.quiet, 1);
}

static void test_arguments_and_dashes(void **state)
{
    (void)state;
    fresh();
    assert_int_equal(PARSE_ARGS("a.map", "--seed", "2", "b.map"), 0);
    assert_int_equal(g.n_args, 2);
    assert_string_equal(g.args[0], "a.map");
    assert_string_equal(g.args[1], "b.map");
    assert_int_equal(g.seed, 2);
    /* "-" is an argument (standard input, by custom). */
    fresh();
    assert_int_equal(PARSE_ARGS("-"), 0);
    assert_int_equal(g.n_args, 1);
    assert_string_equal(g.args[0], "-");
    /* "--" ends the options: what follows are arguments, even "--seed"
     * and "--help"; "--" itself is none. */
    fresh();
    assert_int_equal(PARSE_ARGS("--seed", "5", "--", "--seed", "--help"), 0);
    assert_int_equal(g.seed, 5);
    assert_int_equal(g.seed_given, 1);
    assert_int_equal(g.n_args, 2);
    assert_string_equal(g.args[0], "--seed");
    assert_string_equal(g.args[1], "--help");
    /* A second "--" is an argument. */
    fresh();
    assert_int_equal(PARSE_ARGS("--", "--"), 0);
    assert_int_equal(g.n_args, 1);
    assert_string_equal(g.args[0], "--");
    /* Nothing after it: no arguments. */
    fresh();
    assert_int_equal(PARSE_ARGS("--"), 0);
    assert_int_equal(g.n_args, 0);
    /* More than max_args. */
    fresh();
    expect_error(PARSE_ARGS("a", "b", "c", "d"), "more than 3 ARG... (see --help)");
    /* Without arguments taken, a word after "--" is still unexpected. */
    fresh();
    expect_error(PARSE("--", "x"), "unexpected argument 'x' (see --help)");
    fresh();
    assert_int_equal(PARSE("--"), 0);
}

static void test_help_asked(void **state)
{
    (void)state;
    /* --help or -h anywhere before "--" wins, and nothing after it is read. */
    fresh();
    assert_int_equal(PARSE("--seed", "3", "--help", "--bogus"), 1);
    assert_int_equal(g.seed, 3);
    fresh();
    assert_int_equal(PARSE("-h"), 1);
    /* An error before it is reported first. */
    fresh();
    expect_error(PARSE("--bogus", "--help"), "unknown option --bogus (see --help)");
}

/* --help from the table: every option with metavar, range, unit, default. */
static void test_help_text(void **state)
{
    imoabc_cli_opt_t opts[] = {
        {IMOABC_CLI_GROUP("robot:")},
        {IMOABC_CLI_ROBOT_RADIUS(&g.radius)},
        {IMOABC_CLI_DEADLINE_MS(&g.deadline, "planning budget, 0 = none")},
        {IMOABC_CLI_GROUP("other:")},
        {IMOABC_CLI_INT("--seed", "N", NULL, 0, 1000, &g.seed, "seed")},
        {IMOABC_CLI_CHOICE("--algo", "NAME", k_algos, &g.algo, "planner")},
        {IMOABC_CLI_FILE("--map", &g.map, "map file"), .dflt = "none"},
        {IMOABC_CLI_FLAG("--quiet", &g.quiet, "say less")},
    };
    const imoabc_cli_t cli = {.prog = "test", .synopsis = "[options]",
                              .about = "A test.\n", IMOABC_CLI_TABLE(opts),
                              .epilog = "The end.\n", .usage_status = 2};
    char text[4096];
    size_t n;
    FILE *f = tmpfile();

    (void)state;
    fresh();
    g.radius = 4.6;
    assert_non_null(f);
    imoabc_cli_help(&cli, f);
    rewind(f);
    n = fread(text, 1, sizeof text - 1, f);
    text[n] = '\0';
    fclose(f);
    assert_string_equal(text,
                        "usage: test [options]\n"
                        "\n"
                        "A test.\n"
                        "\n"
                        "robot:\n"
                        "  --robot-radius R  clearance every path keeps from obstacles and "
                        "from the\n"
                        "                    map's edge; 0 plans for a point (0..1000000000 "
                        "map units)\n"
                        "                    [4.6]\n"
                        "  --deadline-ms MS  planning budget, 0 = none (0..600000 ms) [0]\n"
                        "\n"
                        "other:\n"
                        "  --seed N          seed (0..1000) [1]\n"
                        "  --algo NAME       planner (abc|nsga2|boa) [abc]\n"
                        "  --map FILE        map file [none]\n"
                        "  --quiet           say less\n"
                        "  -h, --help        this text\n"
                        "\n"
                        "The end.\n");
}

/* imoabc_cli_run: the exit status after an error is the table's. */
static void test_run_status(void **state)
{
    imoabc_cli_opt_t opts[] = {
        {IMOABC_CLI_INT("--seed", "N", NULL, 0, 1000, &g.seed, "seed")},
    };
    imoabc_cli_t cli = {.prog = "test", .synopsis = "", IMOABC_CLI_TABLE(opts),
                        .usage_status = 7};
    char *ok[] = {(char *)(uintptr_t) "test", (char *)(uintptr_t) "--seed=9", NULL};
    char *bad[] = {(char *)(uintptr_t) "test", (char *)(uintptr_t) "--seed=x", NULL};

    (void)state;
    fresh();
    assert_int_equal(imoabc_cli_run(&cli, 2, ok), -1);
    assert_int_equal(g.seed, 9);
    assert_int_equal(imoabc_cli_run(&cli, 2, bad), 7);
    cli.usage_status = 2;
    assert_int_equal(imoabc_cli_run(&cli, 2, bad), 2);
}

/* A program with subcommands (imoabc-bench STUDY [options] [MAP...])
 * parses what follows the subcommand with that subcommand's table:
 * argc - 1, argv + 1, so the subcommand is the skipped argv[0]. */
static void test_subcommand(void **state)
{
    int32_t runs = 30;
    const char *maps[4];
    int n_maps = 0;
    imoabc_cli_opt_t opts[] = {
        {IMOABC_CLI_INT("--runs", "N", NULL, 1, 1000, &runs, "runs per map")},
    };
    const imoabc_cli_t cli = {.prog = "imoabc-bench compare", .synopsis = "[options] [MAP...]",
                              IMOABC_CLI_TABLE(opts), .usage_status = 2,
                              .args_metavar = "MAP...", .args = maps, .n_args = &n_maps,
                              .max_args = 4};
    char *argv[] = {(char *)(uintptr_t) "imoabc-bench", (char *)(uintptr_t) "compare",
                    (char *)(uintptr_t) "a.map", (char *)(uintptr_t) "--runs=3",
                    (char *)(uintptr_t) "b.map", NULL};
    char msg[256];

    (void)state;
    assert_int_equal(imoabc_cli_parse(&cli, 5 - 1, argv + 1, msg, sizeof msg), 0);
    assert_int_equal(runs, 3);
    assert_int_equal(n_maps, 2);
    assert_string_equal(maps[0], "a.map");
    assert_string_equal(maps[1], "b.map");
}

/* ------------------------------------------------- channels and prefix */

static imoabc_cli_channels_t g_chans;
static const char *g_ch_map, *g_ch_state;
static const char *g_other;

/* A program with two channels, a prefix, and a plain string option. */
static int parse_channels(const char *const *words)
{
    imoabc_cli_opt_t opts[] = {
        {IMOABC_CLI_GROUP("LCM:")},
        {IMOABC_CLI_CHANNEL_PREFIX(&g_chans)},
        {IMOABC_CLI_CHANNEL("--map-channel", IMOABC_LCM_CH_MAP, &g_ch_map, "maps")},
        {IMOABC_CLI_CHANNEL("--state-channel", IMOABC_LCM_CH_ROBOT_STATE, &g_ch_state,
                            "states")},
        {IMOABC_CLI_STRING("--other", "S", &g_other, "not a channel")},
    };
    imoabc_cli_t cli = {.prog = "test", .synopsis = "[options]", IMOABC_CLI_TABLE(opts),
                        .usage_status = 2};
    char *argv[MAX_WORDS + 1];
    int argc = 0;

    memset(&g_chans, 0, sizeof g_chans);
    g_ch_map = g_ch_state = g_other = NULL;
    argv[argc++] = (char *)(uintptr_t) "test";
    while (words[argc - 1] != NULL) {
        assert_true(argc < MAX_WORDS);
        argv[argc] = (char *)(uintptr_t)words[argc - 1];
        argc++;
    }
    argv[argc] = NULL;
    return imoabc_cli_parse(&cli, argc, argv, g_msg, sizeof g_msg);
}
#define PARSE_CH(...) parse_channels((const char *const[]){__VA_ARGS__, NULL})

/* 32 characters: the longest prefix taken. */
#define PREFIX_32 "ABCDEFGHIJKLMNOPQRSTUVWXYZ012345"

static void test_channels_resolved(void **state)
{
    (void)state;
    /* No prefix: the default names. */
    assert_int_equal(PARSE_CH("--other", "x"), 0);
    assert_string_equal(g_ch_map, "IMOABC_MAP");
    assert_string_equal(g_ch_state, "IMOABC_ROBOT_STATE");
    /* The prefix goes before every default name. */
    assert_int_equal(PARSE_CH("--channel-prefix", "R1_"), 0);
    assert_string_equal(g_ch_map, "R1_IMOABC_MAP");
    assert_string_equal(g_ch_state, "R1_IMOABC_ROBOT_STATE");
    assert_int_equal(PARSE_CH("--channel-prefix=fleet/robot-2/"), 0);
    assert_string_equal(g_ch_map, "fleet/robot-2/IMOABC_MAP");
    /* A channel given wins over the prefix, in either order; the others
     * still take it. */
    assert_int_equal(PARSE_CH("--channel-prefix", "R1_", "--map-channel", "IMOABC_MAP"), 0);
    assert_string_equal(g_ch_map, "IMOABC_MAP");
    assert_string_equal(g_ch_state, "R1_IMOABC_ROBOT_STATE");
    assert_int_equal(PARSE_CH("--state-channel", "MINE", "--channel-prefix", "R2_"), 0);
    assert_string_equal(g_ch_map, "R2_IMOABC_MAP");
    assert_string_equal(g_ch_state, "MINE");
    /* An empty prefix is none. */
    assert_int_equal(PARSE_CH("--channel-prefix="), 0);
    assert_string_equal(g_ch_map, "IMOABC_MAP");
    /* The longest prefix: 32 + 18 = 50 characters. */
    assert_int_equal(PARSE_CH("--channel-prefix", PREFIX_32), 0);
    assert_string_equal(g_ch_state, PREFIX_32 "IMOABC_ROBOT_STATE");
    assert_int_equal(strlen(g_ch_state), 50);
    /* The names are in the table's storage, apart from each other. */
    assert_ptr_equal(g_ch_map, g_chans.names[0]);
    assert_ptr_equal(g_ch_state, g_chans.names[1]);
}

static void test_channels_refused(void **state)
{
    (void)state;
    assert_int_equal(PARSE_CH("--channel-prefix", "R1."), -1);
    assert_string_equal(g_msg, "--channel-prefix 'R1.': character '.' at 3: a prefix takes "
                               "letters, digits, _, - and / (LCM reads channel names as "
                               "regular expressions)");
    assert_int_equal(PARSE_CH("--channel-prefix", "R*"), -1);
    assert_string_equal(g_msg, "--channel-prefix 'R*': character '*' at 2: a prefix takes "
                               "letters, digits, _, - and / (LCM reads channel names as "
                               "regular expressions)");
    assert_int_equal(PARSE_CH("--channel-prefix", "my robot"), -1);
    assert_string_equal(g_msg, "--channel-prefix 'my robot': byte 0x20 at 3: a prefix takes "
                               "letters, digits, _, - and /");
    assert_int_equal(PARSE_CH("--channel-prefix", PREFIX_32 "6"), -1);
    assert_string_equal(g_msg, "--channel-prefix '" PREFIX_32 "6': 33 characters, at most 32 "
                               "(every channel name must stay within LCM's 63)");
    /* A channel name given: 1 to 63 characters. */
    assert_int_equal(PARSE_CH("--map-channel", ""), -1);
    assert_string_equal(g_msg, "--map-channel '': want a channel name of 1 to 63 characters "
                               "(LCM's limit), got 0");
    assert_int_equal(PARSE_CH("--map-channel", PREFIX_32 PREFIX_32), -1);
    assert_string_equal(g_msg, "--map-channel '" PREFIX_32 PREFIX_32 "': want a channel name "
                               "of 1 to 63 characters (LCM's limit), got 64");
    assert_int_equal(PARSE_CH("--map-channel", PREFIX_32 "ABCDEFGHIJKLMNOPQRSTUVWXYZ01234"), 0);
    assert_int_equal(strlen(g_ch_map), 63);
    assert_int_equal(PARSE_CH("--channel-prefix"), -1);
    assert_string_equal(g_msg, "--channel-prefix needs a value: --channel-prefix P (see --help)");
    assert_int_equal(PARSE_CH("--channel-prefix", "A_", "--channel-prefix", "B_"), -1);
    assert_string_equal(g_msg, "--channel-prefix given twice ('A_', then 'B_')");
}

/* imoabc_cli_channel_name alone, as a program uses it for names of its own;
 * and every default channel name of src/lcm/channels.h fits LCM's limit
 * under the longest prefix. */
static void test_channel_name(void **state)
{
    static const char *const all[] = {IMOABC_LCM_CHANNELS};
    char out[IMOABC_CLI_MAX_CHANNEL + 1], small[8], why[256];
    size_t k;

    (void)state;
    assert_int_equal(imoabc_cli_channel_name("R3_", "IMOABC_ROBOT_STATE", out, sizeof out, why,
                                             sizeof why), 0);
    assert_string_equal(out, "R3_IMOABC_ROBOT_STATE");
    assert_int_equal(imoabc_cli_channel_name(NULL, "X", out, sizeof out, why, sizeof why), 0);
    assert_string_equal(out, "X");
    assert_int_equal(imoabc_cli_channel_name("R3_", "IMOABC_MAP", small, sizeof small, why,
                                             sizeof why), -1);
    assert_string_equal(why, "R3_IMOABC_MAP would be a channel name of 13 characters, want 1 to 7");
    assert_int_equal(imoabc_cli_channel_name(PREFIX_32, PREFIX_32, out, sizeof out, why,
                                             sizeof why), -1);
    assert_string_equal(why, PREFIX_32 PREFIX_32 " would be a channel name of 64 characters, "
                             "want 1 to 63");
    assert_int_equal(imoabc_cli_channel_name("a.b", "X", out, sizeof out, why, sizeof why), -1);
    assert_int_equal(imoabc_cli_check_prefix("", why, sizeof why), 0);
    assert_int_equal(imoabc_cli_check_prefix("Robot-7/arm_", why, sizeof why), 0);
    assert_int_equal(imoabc_cli_check_prefix("a+", why, sizeof why), -1);
    for (k = 0; k < sizeof all / sizeof all[0]; ++k) {
        assert_true(strlen(all[k]) <= IMOABC_LCM_CHANNEL_BASE_MAX);
        assert_int_equal(imoabc_cli_channel_name(PREFIX_32, all[k], out, sizeof out, why,
                                                 sizeof why), 0);
    }
    assert_true(IMOABC_CLI_MAX_CHANNEL_PREFIX + IMOABC_LCM_CHANNEL_BASE_MAX <=
                IMOABC_CLI_MAX_CHANNEL);
}

/* --help: the prefix and what each channel is by default. */
static void test_channels_help(void **state)
{
    imoabc_cli_opt_t opts[] = {
        {IMOABC_CLI_CHANNEL_PREFIX(&g_chans)},
        {IMOABC_CLI_CHANNEL("--map-channel", "IMOABC_MAP", &g_ch_map, "maps")},
    };
    const imoabc_cli_opt_t plain[] = {
        {IMOABC_CLI_CHANNEL("--map-channel", "IMOABC_MAP", &g_ch_map, "maps")},
    };
    const imoabc_cli_t cli = {.prog = "t", .synopsis = "", IMOABC_CLI_TABLE(opts)};
    const imoabc_cli_t cli_plain = {.prog = "t", .synopsis = "", IMOABC_CLI_TABLE(plain)};
    char text[4096];
    size_t n;
    FILE *f = tmpfile();

    (void)state;
    assert_non_null(f);
    imoabc_cli_help(&cli, f);
    imoabc_cli_help(&cli_plain, f);
    rewind(f);
    n = fread(text, 1, sizeof text - 1, f);
    text[n] = '\0';
    fclose(f);
    assert_string_equal(text,
                        "usage: t \n"
                        "  --channel-prefix P  put P before every default channel name, so "
                        "that several\n"
                        "                      robots share one hub: R1_ makes IMOABC_MAP "
                        "R1_IMOABC_MAP;\n"
                        "                      letters, digits, _, - and /, at most 32 "
                        "characters; a\n"
                        "                      channel option given names its channel in full\n"
                        "                      (docs/lcm.md) [none]\n"
                        "  --map-channel NAME  maps [IMOABC_MAP after the prefix]\n"
                        "  -h, --help          this text\n"
                        "usage: t \n"
                        "  --map-channel NAME  maps [IMOABC_MAP]\n"
                        "  -h, --help          this text\n");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_both_forms),
        cmocka_unit_test(test_out_of_range),
        cmocka_unit_test(test_not_a_number),
        cmocka_unit_test(test_missing_value),
        cmocka_unit_test(test_unknown_option),
        cmocka_unit_test(test_repeated_option),
        cmocka_unit_test(test_arguments_and_dashes),
        cmocka_unit_test(test_help_asked),
        cmocka_unit_test(test_help_text),
        cmocka_unit_test(test_run_status),
        cmocka_unit_test(test_subcommand),
        cmocka_unit_test(test_channels_resolved),
        cmocka_unit_test(test_channels_refused),
        cmocka_unit_test(test_channel_name),
        cmocka_unit_test(test_channels_help),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
