/* test_bench_pairs.c - the pairs study program (tools/bench-pairs.c) run as
 * make experiments-pairs runs it: on an open MovingAI map every pair's
 * any-angle optimum is the straight line between its ends (worked out
 * here from the CSV's own ends), every front is one route, and every Hv
 * lies in [0, 1]; then each bad input's exit code. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "support/runprog.h"

#ifndef IMOABC_PAIRS_BIN
#define IMOABC_PAIRS_BIN "build/bin/bench-pairs"
#endif
#ifndef IMOABC_TEST_WORK
#define IMOABC_TEST_WORK "build/tests"
#endif

#define WORK IMOABC_TEST_WORK "/pairs"

/* A w x h MovingAI map, every cell c. */
static void write_map(const char *path, int w, int h, char c)
{
    FILE *f = fopen(path, "w");
    int x, y;

    assert_non_null(f);
    fprintf(f, "type octile\nheight %d\nwidth %d\nmap\n", h, w);
    for (y = 0; y < h; ++y) {
        for (x = 0; x < w; ++x) {
            fputc(c, f);
        }
        fputc('\n', f);
    }
    assert_int_equal(fclose(f), 0);
}

static int run(const char *const *args)
{
    return run_program(args, NULL, WORK "/err.txt", 0);
}

static void test_open_map(void **state)
{
    const char *args[] = {IMOABC_PAIRS_BIN, "--out", WORK "/open.md", "--pairs", "4",
                          "--runs", "1", "--min-span", "0.5", WORK "/open.map", NULL};
    char line[1024], name[64], boa[32];
    FILE *f;
    int rows = 0;
    (void)state;

    write_map(WORK "/open.map", 40, 30, '.');
    assert_int_equal(run(args), 0);
    f = fopen(WORK "/open.csv", "r");
    assert_non_null(f);
    assert_non_null(fgets(line, sizeof line, f)); /* header */
    while (fgets(line, sizeof line, f) != NULL) {
        int pair, classes, multi;
        double sx, sy, gx, gy, opt, hv_d, hv_n, ratio, evals;
        assert_int_equal(sscanf(line, "%63[^,],%d,%lf,%lf,%lf,%lf,%lf,%lf,%lf,%31[^,],%d,%lf,%d,%lf",
                                name, &pair, &sx, &sy, &gx, &gy, &opt, &hv_d, &hv_n, boa,
                                &classes, &ratio, &multi, &evals),
                         14);
        assert_string_equal(name, "open");
        assert_int_equal(pair, rows);
        /* Cell centres, at least half the diagonal (50) apart. */
        assert_true(fabs(sx - floor(sx) - 0.5) < 1e-9 && fabs(gy - floor(gy) - 0.5) < 1e-9);
        assert_true(hypot(gx - sx, gy - sy) >= 25.0);
        assert_true(fabs(opt - hypot(gx - sx, gy - sy)) < 1e-6 * opt);
        assert_true(hv_d >= 0.0 && hv_d <= 1.0 && hv_n >= 0.0 && hv_n <= 1.0);
        assert_true(strcmp(boa, "none") != 0);
        /* No obstacle: one route. */
        assert_int_equal(classes, 1);
        assert_int_equal(multi, 0);
        assert_true(ratio >= 1.0 - 1e-9 && ratio < 1.01);
        assert_true(evals > 1000.0);
        ++rows;
    }
    fclose(f);
    assert_int_equal(rows, 4);
}

static void test_bad_input(void **state)
{
    const char *no_out[] = {IMOABC_PAIRS_BIN, WORK "/open.map", NULL};
    const char *not_md[] = {IMOABC_PAIRS_BIN, "--out", WORK "/x.txt", WORK "/open.map", NULL};
    const char *zero[] = {IMOABC_PAIRS_BIN, "--out", WORK "/x.md", "--pairs", "0",
                          WORK "/open.map", NULL};
    const char *span[] = {IMOABC_PAIRS_BIN, "--out", WORK "/x.md", "--min-span", "2",
                          WORK "/open.map", NULL};
    const char *unknown[] = {IMOABC_PAIRS_BIN, "--out", WORK "/x.md", "--fast",
                             WORK "/open.map", NULL};
    const char *seeds[] = {IMOABC_PAIRS_BIN, "--out", WORK "/x.md", "--grid-seeds", "101",
                           WORK "/open.map", NULL};
    const char *word[] = {IMOABC_PAIRS_BIN, "--out", WORK "/x.md", "--min-span", "far",
                          WORK "/open.map", NULL};
    const char *missing[] = {IMOABC_PAIRS_BIN, "--out", WORK "/x.md", WORK "/none.map", NULL};
    const char *blocked[] = {IMOABC_PAIRS_BIN, "--out", WORK "/x.md", WORK "/blocked.map", NULL};
    const char *nodir[] = {IMOABC_PAIRS_BIN, "--out", WORK "/no/such/x.md", WORK "/open.map",
                           NULL};
    (void)state;

    write_map(WORK "/open.map", 20, 20, '.');
    write_map(WORK "/blocked.map", 20, 20, '@');
    assert_int_equal(run(no_out), 2);
    assert_int_equal(run(not_md), 2);
    assert_int_equal(run(zero), 2);
    assert_int_equal(run(span), 2);
    assert_int_equal(run(unknown), 2);
    assert_int_equal(run(seeds), 2);
    assert_int_equal(run(word), 2);
    assert_int_equal(run(missing), 3);
    assert_int_equal(run(blocked), 3);
    assert_int_equal(run(nodir), 5);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_open_map),
        cmocka_unit_test(test_bad_input),
    };
    if (system("mkdir -p " WORK) != 0) {
        return 1;
    }
    return cmocka_run_group_tests(tests, NULL, NULL);
}
