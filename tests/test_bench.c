/* test_bench.c - the statistics and table writers of imoabc-bench: the
 * rank-sum test against hand-worked values and a brute-force enumeration,
 * Taguchi main effects of a fixed input, Markdown and CSV against fixed
 * text, and every error code; then the program itself on one bundled map:
 * exit codes, and the same tables with one worker as with two. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>

#include <dirent.h>
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "bench/stats.h"
#include "bench/table.h"

static void near(double got, double want, double tol)
{
    if (!(fabs(got - want) <= tol)) {
        fail_msg("got %.12g, want %.12g (tol %g)", got, want, tol);
    }
}

/* ---- mean and sd ------------------------------------------------------- */

static void test_mean_sd(void **state)
{
    const double x[8] = {2, 4, 4, 4, 5, 5, 7, 9};
    const double one[1] = {3.5};
    const double bad[2] = {1.0, NAN};
    double m, s;
    (void)state;

    assert_int_equal(imoabc_bench_mean_sd(x, 8, &m, &s), IMOABC_OK);
    near(m, 5.0, 1e-15);
    /* Squared deviations sum to 32; sample variance 32 / 7. */
    near(s, sqrt(32.0 / 7.0), 1e-14);
    assert_int_equal(imoabc_bench_mean_sd(one, 1, &m, &s), IMOABC_OK);
    near(m, 3.5, 0.0);
    near(s, 0.0, 0.0);
    assert_int_equal(imoabc_bench_mean_sd(NULL, 2, &m, &s), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_bench_mean_sd(x, 0, &m, &s), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_bench_mean_sd(x, 2, NULL, &s), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_bench_mean_sd(x, 2, &m, NULL), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_bench_mean_sd(bad, 2, &m, &s), IMOABC_ERR_INVAL);
}

/* ---- rank-sum ---------------------------------------------------------- */

static void test_ranksum_exact_separated(void **state)
{
    const double a[3] = {1, 2, 3}, b[3] = {4, 5, 6};
    imoabc_ranksum_t w;
    (void)state;

    /* U = 0 is one of C(6, 3) = 20 equally likely splits: p = 2 / 20. */
    assert_int_equal(imoabc_bench_ranksum(a, 3, b, 3, &w), IMOABC_OK);
    assert_int_equal(w.method, IMOABC_RANKSUM_EXACT);
    assert_int_equal(w.ties, 0);
    near(w.rank_sum_a, 6.0, 0.0);
    near(w.u_a, 0.0, 0.0);
    near(w.p_two_sided, 0.1, 1e-15);
    /* Swapped: U = 9, the same two-sided p. */
    assert_int_equal(imoabc_bench_ranksum(b, 3, a, 3, &w), IMOABC_OK);
    near(w.u_a, 9.0, 0.0);
    near(w.p_two_sided, 0.1, 1e-15);
}

static void test_ranksum_exact_interleaved(void **state)
{
    const double a[3] = {1, 3, 5}, b[3] = {2, 4, 6};
    imoabc_ranksum_t w;
    (void)state;

    /* Ranks 1 + 3 + 5 = 9, U = 3. The counts of U = 0..9 for 3 and 3 are
     * 1 1 2 3 3 3 3 2 1 1 (sum 20): P(U <= 3) = 7/20, p = 0.7. */
    assert_int_equal(imoabc_bench_ranksum(a, 3, b, 3, &w), IMOABC_OK);
    near(w.rank_sum_a, 9.0, 0.0);
    near(w.u_a, 3.0, 0.0);
    near(w.p_two_sided, 0.7, 1e-15);
    /* A centred U gives p = 1 (capped). a = {1, 4}, b = {2, 3}: U = 2 = mu. */
    {
        const double c[2] = {1, 4}, d[2] = {2, 3};
        assert_int_equal(imoabc_bench_ranksum(c, 2, d, 2, &w), IMOABC_OK);
        near(w.u_a, 2.0, 0.0);
        near(w.p_two_sided, 1.0, 0.0);
    }
}

/* Independent check of the exact distribution: enumerate every split of
 * the ranks 1..m+n into a set of m (a bitmask walk) and count U. */
static double brute_p(int32_t m, int32_t n, double u_obs)
{
    int32_t N = m + n;
    uint32_t mask;
    double lo = 0.0, hi = 0.0, total = 0.0;

    for (mask = 0; mask < (1u << N); ++mask) {
        int32_t k, cnt = 0;
        double rs = 0.0, u;
        for (k = 0; k < N; ++k) {
            if (mask & (1u << k)) {
                cnt++;
                rs += (double)(k + 1);
            }
        }
        if (cnt != m) {
            continue;
        }
        u = rs - 0.5 * m * (m + 1);
        total += 1.0;
        lo += u <= u_obs + 1e-9;
        hi += u >= u_obs - 1e-9;
    }
    lo /= total;
    hi /= total;
    return fmin(1.0, 2.0 * fmin(lo, hi));
}

static void test_ranksum_exact_brute(void **state)
{
    /* Fixed values, no ties, several sizes and overlaps. */
    const double a[7] = {0.91, 0.87, 0.95, 0.90, 0.93, 0.88, 0.97};
    const double b[8] = {0.86, 0.89, 0.85, 0.92, 0.84, 0.94, 0.83, 0.96};
    int32_t m, n;
    (void)state;

    for (m = 1; m <= 7; ++m) {
        for (n = 1; n <= 8; ++n) {
            imoabc_ranksum_t w;
            assert_int_equal(imoabc_bench_ranksum(a, m, b, n, &w), IMOABC_OK);
            assert_int_equal(w.method, IMOABC_RANKSUM_EXACT);
            near(w.p_two_sided, brute_p(m, n, w.u_a), 1e-12);
        }
    }
}

static void test_ranksum_exact_large(void **state)
{
    double a[30], b[30];
    imoabc_ranksum_t w;
    int32_t i;
    (void)state;

    /* Complete separation of 30 and 30: p = 2 / C(60, 30). */
    for (i = 0; i < 30; ++i) {
        a[i] = 100.0 + i;
        b[i] = (double)i;
    }
    assert_int_equal(imoabc_bench_ranksum(a, 30, b, 30, &w), IMOABC_OK);
    assert_int_equal(w.method, IMOABC_RANKSUM_EXACT);
    near(w.u_a, 900.0, 0.0);
    /* C(60, 30) = 118264581564861424. */
    near(w.p_two_sided / (2.0 / 118264581564861424.0), 1.0, 1e-9);
}

static void test_ranksum_normal_ties(void **state)
{
    const double a[4] = {1, 2, 2, 3}, b[4] = {2, 3, 4, 5};
    imoabc_ranksum_t w;
    double var, z;
    (void)state;

    /* Pooled: 1a 2a 2a 2b 3a 3b 4b 5b; ranks 1, 3 3 3, 5.5 5.5, 7, 8.
     * Rank sum of a = 1 + 3 + 3 + 5.5 = 12.5, U = 12.5 - 10 = 2.5, mu = 8.
     * Ties: a run of 3 (27 - 3 = 24) and of 2 (8 - 2 = 6), 30 in all;
     * var = 16 / 12 (9 - 30 / 56); z = (2.5 - 8 + 0.5) / sqrt(var). */
    assert_int_equal(imoabc_bench_ranksum(a, 4, b, 4, &w), IMOABC_OK);
    assert_int_equal(w.method, IMOABC_RANKSUM_NORMAL);
    assert_int_equal(w.ties, 1);
    near(w.rank_sum_a, 12.5, 0.0);
    near(w.u_a, 2.5, 0.0);
    var = 16.0 / 12.0 * (9.0 - 30.0 / 56.0);
    z = -5.0 / sqrt(var);
    near(w.z, z, 1e-12);
    near(w.z, -1.488351, 1e-6);
    near(w.p_two_sided, erfc(fabs(z) / sqrt(2.0)), 1e-12);
    /* 2 (1 - Phi(1.48835)) = 0.13666, from a normal table. */
    near(w.p_two_sided, 0.13666, 5e-5);
}

static void test_ranksum_normal_large(void **state)
{
    double a[50], b[50];
    imoabc_ranksum_t w;
    double var, z;
    int32_t i;
    (void)state;

    /* 50 and 50 without ties is beyond the exact bound: a takes the even
     * ranks 2, 4, ..., 100 (sum 2550), U = 2550 - 1275 = 1275, mu = 1250,
     * var = 2500 / 12 * 101, z = (25 - 0.5) / sqrt(var). */
    for (i = 0; i < 50; ++i) {
        a[i] = 2.0 * i + 1.0;
        b[i] = 2.0 * i;
    }
    assert_int_equal(imoabc_bench_ranksum(a, 50, b, 50, &w), IMOABC_OK);
    assert_int_equal(w.method, IMOABC_RANKSUM_NORMAL);
    near(w.u_a, 1275.0, 0.0);
    var = 2500.0 / 12.0 * 101.0;
    z = 24.5 / sqrt(var);
    near(w.z, z, 1e-12);
    near(w.p_two_sided, erfc(z / sqrt(2.0)), 1e-12);
}

static void test_ranksum_all_tied(void **state)
{
    const double a[2] = {1, 1}, b[3] = {1, 1, 1};
    imoabc_ranksum_t w;
    (void)state;

    assert_int_equal(imoabc_bench_ranksum(a, 2, b, 3, &w), IMOABC_OK);
    assert_int_equal(w.method, IMOABC_RANKSUM_NORMAL);
    near(w.u_a, 3.0, 0.0); /* rank 3 each: 6 - 3 */
    near(w.p_two_sided, 1.0, 0.0);
}

static void test_ranksum_errors(void **state)
{
    static double big[IMOABC_BENCH_MAX_SAMPLE + 1];
    const double a[2] = {1, 2}, nan2[2] = {1, NAN}, inf2[2] = {INFINITY, 0};
    imoabc_ranksum_t w;
    (void)state;

    assert_int_equal(imoabc_bench_ranksum(NULL, 2, a, 2, &w), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_bench_ranksum(a, 2, NULL, 2, &w), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_bench_ranksum(a, 2, a, 2, NULL), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_bench_ranksum(a, 0, a, 2, &w), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_bench_ranksum(a, 2, a, -1, &w), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_bench_ranksum(nan2, 2, a, 2, &w), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_bench_ranksum(a, 2, inf2, 2, &w), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_bench_ranksum(big, IMOABC_BENCH_MAX_SAMPLE + 1, a, 2, &w),
                     IMOABC_ERR_CAPACITY);
    assert_int_equal(imoabc_bench_ranksum(a, 2, big, IMOABC_BENCH_MAX_SAMPLE + 1, &w),
                     IMOABC_ERR_CAPACITY);
}

/* ---- Taguchi ----------------------------------------------------------- */

/* The paper's Table 5: L16(4^3) and its average Hv responses. */
static const int32_t l16[16 * 3] = {1, 1, 1, 1, 2, 2, 1, 3, 3, 1, 4, 4, 2, 1, 2, 2,
                                    2, 1, 2, 3, 4, 2, 4, 3, 3, 1, 3, 3, 2, 4, 3, 3,
                                    1, 3, 4, 2, 4, 1, 4, 4, 2, 3, 4, 3, 2, 4, 4, 1};
static const double l16_hv[16] = {0.8741, 0.8749, 0.8752, 0.8764, 0.8836, 0.8940,
                                  0.9027, 0.8909, 0.8787, 0.8821, 0.8805, 0.8849,
                                  0.8764, 0.8836, 0.8877, 0.8856};

static void test_taguchi_paper(void **state)
{
    double e[12], d[3];
    int32_t best[3];
    /* By hand from Table 5: each level's four rows summed and divided by 4.
     * Ps:  (0.8741+0.8749+0.8752+0.8764)/4 = 0.87515, rows 5-8: 0.8928,
     *      rows 9-12: 0.88155, rows 13-16: 0.883325.
     * Lm:  rows 1,5,9,13: 0.8782; 2,6,10,14: 0.88365; 3,7,11,15: 0.886525;
     *      4,8,12,16: 0.88445.
     * K:   rows 1,6,11,16: 0.88355; 2,5,12,15: 0.882775; 3,8,9,14: 0.8821;
     *      4,7,10,13: 0.8844. */
    const double want[12] = {0.87515, 0.8928,   0.88155, 0.883325, 0.8782, 0.88365,
                             0.886525, 0.88445, 0.88355, 0.882775, 0.8821, 0.8844};
    int32_t i;
    (void)state;

    assert_int_equal(imoabc_bench_taguchi_effects(l16, l16_hv, 16, 3, 4, e, d, best), IMOABC_OK);
    for (i = 0; i < 12; ++i) {
        near(e[i], want[i], 1e-12);
    }
    near(d[0], 0.8928 - 0.87515, 1e-12);
    near(d[1], 0.886525 - 0.8782, 1e-12);
    near(d[2], 0.8844 - 0.8821, 1e-12);
    /* The paper's choice: Ps = 100 (level 2), Lm = 15 (3), [0.1, 0.5] (4). */
    assert_int_equal(best[0], 2);
    assert_int_equal(best[1], 3);
    assert_int_equal(best[2], 4);
}

static void test_taguchi_small_and_errors(void **state)
{
    const int32_t l4[8] = {1, 1, 1, 2, 2, 1, 2, 2};
    const double y[4] = {1, 2, 3, 4}, ynan[4] = {1, NAN, 3, 4};
    const int32_t bad_level[8] = {1, 1, 1, 3, 2, 1, 2, 2};
    const int32_t unused[8] = {1, 1, 1, 1, 2, 1, 2, 1};
    const int32_t tie[4] = {1, 2, 1, 2};
    const double ytie[4] = {5, 5, 5, 5};
    double e[4], d[2];
    int32_t best[2];
    (void)state;

    assert_int_equal(imoabc_bench_taguchi_effects(l4, y, 4, 2, 2, e, d, best), IMOABC_OK);
    near(e[0], 1.5, 0.0);
    near(e[1], 3.5, 0.0);
    near(e[2], 2.0, 0.0);
    near(e[3], 3.0, 0.0);
    near(d[0], 2.0, 0.0);
    near(d[1], 1.0, 0.0);
    assert_int_equal(best[0], 2);
    assert_int_equal(best[1], 2);
    /* delta and best are optional. */
    assert_int_equal(imoabc_bench_taguchi_effects(l4, y, 4, 2, 2, e, NULL, NULL), IMOABC_OK);
    /* A tie goes to the lower level. */
    assert_int_equal(imoabc_bench_taguchi_effects(tie, ytie, 4, 1, 2, e, d, best), IMOABC_OK);
    assert_int_equal(best[0], 1);

    assert_int_equal(imoabc_bench_taguchi_effects(NULL, y, 4, 2, 2, e, d, best),
                     IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_bench_taguchi_effects(l4, NULL, 4, 2, 2, e, d, best),
                     IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_bench_taguchi_effects(l4, y, 4, 2, 2, NULL, d, best),
                     IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_bench_taguchi_effects(l4, y, 0, 2, 2, e, d, best),
                     IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_bench_taguchi_effects(l4, y, 4, 0, 2, e, d, best),
                     IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_bench_taguchi_effects(l4, y, 4, 2, 0, e, d, best),
                     IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_bench_taguchi_effects(bad_level, y, 4, 2, 2, e, d, best),
                     IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_bench_taguchi_effects(unused, y, 4, 2, 2, e, d, best),
                     IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_bench_taguchi_effects(l4, ynan, 4, 2, 2, e, d, best),
                     IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_bench_taguchi_effects(l4, y, 1, IMOABC_BENCH_MAX_FACTORS + 1, 2, e,
                                                  d, best),
                     IMOABC_ERR_CAPACITY);
    assert_int_equal(imoabc_bench_taguchi_effects(l4, y, 4, 2, IMOABC_BENCH_MAX_LEVELS + 1, e,
                                                  d, best),
                     IMOABC_ERR_CAPACITY);
}

/* ---- tables ------------------------------------------------------------ */

static imoabc_table_t tab;

/* The whole contents of a stream, read back from the start. */
static void slurp(FILE *f, char *buf, size_t len)
{
    size_t n;
    rewind(f);
    n = fread(buf, 1, len - 1, f);
    buf[n] = '\0';
}

static void fill_sample(void)
{
    int32_t r;
    assert_int_equal(imoabc_table_init(&tab, 3), IMOABC_OK);
    assert_int_equal(imoabc_table_head(&tab, 0, "Map", IMOABC_ALIGN_LEFT), IMOABC_OK);
    assert_int_equal(imoabc_table_head(&tab, 1, "Hv", IMOABC_ALIGN_RIGHT), IMOABC_OK);
    assert_int_equal(imoabc_table_head(&tab, 2, "note", IMOABC_ALIGN_LEFT), IMOABC_OK);
    assert_int_equal(imoabc_table_add_row(&tab, &r), IMOABC_OK);
    assert_int_equal(r, 0);
    assert_int_equal(imoabc_table_text(&tab, 0, 0, "Map1"), IMOABC_OK);
    assert_int_equal(imoabc_table_num(&tab, 0, 1, 0.90449, 4), IMOABC_OK);
    assert_int_equal(imoabc_table_text(&tab, 0, 2, "a|b"), IMOABC_OK);
    assert_int_equal(imoabc_table_add_row(&tab, &r), IMOABC_OK);
    assert_int_equal(r, 1);
    assert_int_equal(imoabc_table_text(&tab, 1, 0, "Mean"), IMOABC_OK);
    assert_int_equal(imoabc_table_num(&tab, 1, 1, -0.00001, 2), IMOABC_OK);
    assert_int_equal(imoabc_table_text(&tab, 1, 2, "x, \"y\""), IMOABC_OK);
}

static void test_table_markdown_csv(void **state)
{
    char buf[1024];
    FILE *f;
    (void)state;

    fill_sample();
    f = tmpfile();
    assert_non_null(f);
    assert_int_equal(imoabc_table_markdown(&tab, f), IMOABC_OK);
    slurp(f, buf, sizeof buf);
    assert_string_equal(buf, "| Map | Hv | note |\n"
                             "|---|---:|---|\n"
                             "| Map1 | 0.9045 | a\\|b |\n"
                             "| Mean | 0.00 | x, \"y\" |\n");
    fclose(f);

    f = tmpfile();
    assert_non_null(f);
    assert_int_equal(imoabc_table_csv(&tab, f), IMOABC_OK);
    slurp(f, buf, sizeof buf);
    assert_string_equal(buf, "Map,Hv,note\n"
                             "Map1,0.9045,a|b\n"
                             "Mean,0.00,\"x, \"\"y\"\"\"\n");
    fclose(f);
}

static void test_table_numbers(void **state)
{
    int32_t r;
    (void)state;

    assert_int_equal(imoabc_table_init(&tab, 1), IMOABC_OK);
    assert_int_equal(imoabc_table_add_row(&tab, &r), IMOABC_OK);
    assert_int_equal(imoabc_table_num(&tab, 0, 0, NAN, 2), IMOABC_OK);
    assert_string_equal(tab.cell[0][0], "n/a");
    assert_int_equal(imoabc_table_num(&tab, 0, 0, INFINITY, 2), IMOABC_OK);
    assert_string_equal(tab.cell[0][0], "n/a");
    assert_int_equal(imoabc_table_num(&tab, 0, 0, -1.005, 1), IMOABC_OK);
    assert_string_equal(tab.cell[0][0], "-1.0");
    assert_int_equal(imoabc_table_num(&tab, 0, 0, -0.0, 0), IMOABC_OK);
    assert_string_equal(tab.cell[0][0], "0");
    assert_int_equal(imoabc_table_num(&tab, 0, 0, 484.775, 0), IMOABC_OK);
    assert_string_equal(tab.cell[0][0], "485");
    assert_int_equal(imoabc_table_num(&tab, 0, 0, 1e60, 0), IMOABC_ERR_CAPACITY);
    assert_int_equal(imoabc_table_num(&tab, 0, 0, 1.0, 13), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_table_num(&tab, 0, 0, 1.0, -1), IMOABC_ERR_INVAL);
}

static void test_table_errors(void **state)
{
    char longtext[IMOABC_TABLE_CELL + 1];
    int32_t r, i;
    FILE *f, *ro;
    (void)state;

    memset(longtext, 'x', IMOABC_TABLE_CELL);
    longtext[IMOABC_TABLE_CELL] = '\0';
    assert_int_equal(imoabc_table_init(NULL, 2), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_table_init(&tab, 0), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_table_init(&tab, IMOABC_TABLE_MAX_COLS + 1), IMOABC_ERR_CAPACITY);
    assert_int_equal(imoabc_table_init(&tab, 2), IMOABC_OK);
    assert_int_equal(imoabc_table_head(&tab, 2, "x", IMOABC_ALIGN_LEFT), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_table_head(&tab, 0, NULL, IMOABC_ALIGN_LEFT), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_table_head(&tab, 0, "x", (imoabc_align_t)7), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_table_head(&tab, 0, longtext, IMOABC_ALIGN_LEFT),
                     IMOABC_ERR_CAPACITY);
    /* One character less fits exactly. */
    longtext[IMOABC_TABLE_CELL - 1] = '\0';
    assert_int_equal(imoabc_table_head(&tab, 0, longtext, IMOABC_ALIGN_LEFT), IMOABC_OK);
    assert_int_equal(imoabc_table_add_row(NULL, &r), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_table_add_row(&tab, NULL), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_table_text(&tab, 0, 0, "x"), IMOABC_ERR_INVAL); /* no row yet */
    for (i = 0; i < IMOABC_TABLE_MAX_ROWS; ++i) {
        assert_int_equal(imoabc_table_add_row(&tab, &r), IMOABC_OK);
    }
    assert_int_equal(imoabc_table_add_row(&tab, &r), IMOABC_ERR_CAPACITY);
    assert_int_equal(imoabc_table_text(&tab, 0, 2, "x"), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_table_text(&tab, -1, 0, "x"), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_table_num(NULL, 0, 0, 1.0, 1), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_table_markdown(NULL, stdout), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_table_markdown(&tab, NULL), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_table_csv(NULL, stdout), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_table_csv(&tab, NULL), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_table_write_files(NULL, ".", "x", NULL), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_table_write_files(&tab, NULL, "x", NULL), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_table_write_files(&tab, ".", NULL, NULL), IMOABC_ERR_INVAL);

    /* A stream open for reading only: every write fails, reported as IO. */
    f = tmpfile();
    assert_non_null(f);
    ro = fdopen(dup(fileno(f)), "r");
    assert_non_null(ro);
    assert_int_equal(imoabc_table_markdown(&tab, ro), IMOABC_ERR_IO);
    assert_int_equal(imoabc_table_csv(&tab, ro), IMOABC_ERR_IO);
    fclose(ro);
    fclose(f);
}

static void test_table_files(void **state)
{
    char dir[512], path[640], buf[512], longdir[1100];
    FILE *f;
    (void)state;

    /* A directory of this process's own, removed again. */
    snprintf(dir, sizeof dir, IMOABC_TEST_WORK "/test_bench_out_%ld", (long)getpid());
    assert_int_equal(mkdir(dir, 0700), 0);
    fill_sample();
    assert_int_equal(imoabc_table_write_files(&tab, dir, "t", "Title"), IMOABC_OK);
    snprintf(path, sizeof path, "%s/t.md", dir);
    f = fopen(path, "r");
    assert_non_null(f);
    slurp(f, buf, sizeof buf);
    fclose(f);
    assert_string_equal(buf, "### Title\n\n"
                             "| Map | Hv | note |\n"
                             "|---|---:|---|\n"
                             "| Map1 | 0.9045 | a\\|b |\n"
                             "| Mean | 0.00 | x, \"y\" |\n");
    assert_int_equal(remove(path), 0);
    snprintf(path, sizeof path, "%s/t.csv", dir);
    f = fopen(path, "r");
    assert_non_null(f);
    slurp(f, buf, sizeof buf);
    fclose(f);
    assert_string_equal(buf, "Map,Hv,note\nMap1,0.9045,a|b\nMean,0.00,\"x, \"\"y\"\"\"\n");
    assert_int_equal(remove(path), 0);
    assert_int_equal(rmdir(dir), 0);

    /* A directory that does not exist (we just removed it). */
    assert_int_equal(imoabc_table_write_files(&tab, dir, "t", NULL), IMOABC_ERR_IO);
    memset(longdir, 'd', sizeof longdir - 1);
    longdir[sizeof longdir - 1] = '\0';
    assert_int_equal(imoabc_table_write_files(&tab, longdir, "t", NULL), IMOABC_ERR_CAPACITY);
}

/* ---- the program ------------------------------------------------------- */

#ifndef IMOABC_BENCH_BIN
#define IMOABC_BENCH_BIN "build/bin/imoabc-bench"
#endif

/* Run the bench with argv (NULL-terminated), output silenced; its exit
 * code, or -1. The child is waited for by its PID. */
/* Start the bench with argv, its stderr silenced; its PID. */
static pid_t spawn_bench(const char *const *args)
{
    pid_t pid;

    fflush(NULL);
    pid = fork();
    if (pid == 0) {
        FILE *devnull = freopen("/dev/null", "w", stderr);
        (void)devnull;
        execv(IMOABC_BENCH_BIN, (char *const *)args);
        _exit(127);
    }
    return pid;
}

static int run_bench(const char *const *args)
{
    pid_t pid = spawn_bench(args);
    int status = 0;

    if (pid < 0 || waitpid(pid, &status, 0) != pid || !WIFEXITED(status)) {
        return -1;
    }
    return WEXITSTATUS(status);
}

static int file_text(const char *path, char *buf, size_t len)
{
    FILE *f = fopen(path, "r");
    if (f == NULL) {
        return -1;
    }
    slurp(f, buf, len);
    fclose(f);
    return 0;
}

static void remove_outputs(const char *dir)
{
    static const char *const names[] = {"ablation-nh.md", "ablation-nh.csv", "ablation-nv.md",
                                        "ablation-nv.csv", "ablation-ng.md", "ablation-ng.csv",
                                        "ablation-runs.csv"};
    char path[640];
    size_t i;
    for (i = 0; i < sizeof names / sizeof names[0]; ++i) {
        snprintf(path, sizeof path, "%s/%s", dir, names[i]);
        remove(path);
    }
    rmdir(dir);
}

/* imoabc-bench improve measures the shortest members against the any-angle
 * optimum: on a map worked by hand (a 40 x 40 block between start and goal,
 * the shortest path bends at two of its corners, 2 sqrt(60^2 + 20^2) + 40 =
 * 166.49), and no planner's shortest below it. */
static void test_improve_length(void **state)
{
    static char text[16384];
    char dir[512], map[544], path[640];
    const char *line, *row;
    struct stat st;
    FILE *f;
    int k;
    (void)state;

    if (stat(IMOABC_BENCH_BIN, &st) != 0) {
        skip();
    }
    snprintf(dir, sizeof dir, IMOABC_TEST_WORK "/test_bench_len_%ld", (long)getpid());
    snprintf(map, sizeof map, IMOABC_TEST_WORK "/test_bench_len_%ld.map", (long)getpid());
    f = fopen(map, "w");
    assert_non_null(f);
    fputs("imoabc-map 1\nname Block\nsize 200 100\nresolution 10\nstart 20 50\n"
          "goal 180 50\nnadir 400 40\nrect 80 30 120 70\n",
          f);
    fclose(f);
    {
        const char *args[] = {IMOABC_BENCH_BIN, "improve", "--runs", "2", "--jobs", "2",
                              "--quiet", "--out", dir, map, NULL};
        assert_int_equal(run_bench(args), 0);
    }
    snprintf(path, sizeof path, "%s/improve-length.md", dir);
    assert_int_equal(file_text(path, text, sizeof text), 0);
    assert_non_null(strstr(text, "| Block | any-angle optimum | 166.49 | 1.0000 | 1.0000 | "
                                 "1.0000 | 1 / 1 |"));
    /* BOA*'s shortest runs through cell centres: longer. */
    row = strstr(text, "| Block | BOA* (grid front) | ");
    assert_non_null(row);
    assert_true(strtod(row + strlen("| Block | BOA* (grid front) | "), NULL) > 166.49);
    /* Every algorithm's row (from IMO-ABC's on): the fifth cell is the
     * min ratio, never below 1; every run found a path. */
    line = strstr(text, "| Block | IMO-ABC |");
    assert_non_null(line);
    for (k = 0; line != NULL && k < 20; ++k) {
        const char *c = line;
        int i;
        for (i = 0; i < 4 && c != NULL; ++i) {
            c = strchr(c + 1, '|'); /* the cell bars after the first */
        }
        assert_non_null(c);
        assert_true(strtod(c + 1, NULL) >= 1.0);
        c = strchr(line, '\n');
        assert_non_null(strstr(line, "| 2 / 2 |"));
        assert_true(strstr(line, "| 2 / 2 |") < c);
        line = strstr(line, "\n| Block | ");
        line = line != NULL ? line + 1 : NULL;
    }
    assert_int_equal(k, 14); /* the study's fourteen algorithms */
    {
        static const char *const names[] = {"improve-length.md", "improve-length.csv",
                                            "improve-hv.md",     "improve-hv.csv",
                                            "improve-sc.md",     "improve-sc.csv",
                                            "improve-runs.csv"};
        size_t i;
        for (i = 0; i < sizeof names / sizeof names[0]; ++i) {
            snprintf(path, sizeof path, "%s/%s", dir, names[i]);
            assert_int_equal(remove(path), 0);
        }
        rmdir(dir);
        remove(map);
    }
}

/* Cell k (0-based) of CSV line `line`, NULL past its end. */
static const char *csv_cell(const char *line, int k)
{
    const char *c = line;

    for (; k > 0 && c != NULL; --k) {
        const char *e = strpbrk(c, ",\n");
        c = e != NULL && *e == ',' ? e + 1 : NULL;
    }
    return c;
}

/* The numbers of CSV line `line` (after `skip` cells) into v; count. */
static int csv_numbers(const char *line, int skip, double *v, int cap)
{
    const char *c = csv_cell(line, skip);
    int n = 0;

    while (c != NULL && *c != '\n' && *c != '\0' && n < cap) {
        char *end;
        v[n++] = strtod(c, &end);
        c = *end == ',' ? end + 1 : NULL;
    }
    return n;
}

/* imoabc-bench anytime on a small map (a block between start and goal),
 * two seeds of ITERS iterations: every output file; the Hv curves on the
 * evaluation and time grids never fall (the archive only improves: on this
 * map it never fills, so no member is ever dropped for crowding) and end
 * on the runs' final Hv; one sample after init and one per step (NSGA-II
 * and MO-PSO: a step per member of the initial population of 100, then a
 * step per iteration); the paper's IMO-ABC finds, sampled, the Hv the
 * ablation study's unsampled run of the same seed finds; the deadline runs
 * stop within a step of 5 ms. */
#define ITERS 300
#define ITERS_S "300"
static void test_anytime(void **state)
{
    static char text[1 << 16], abl[1 << 16];
    static const char *const outs[] = {
        "anytime-runs.csv",           "anytime-curves.md",         "anytime-curves.csv",
        "anytime-deadline.md",        "anytime-deadline.csv",      "anytime-Block-evaluations.csv",
        "anytime-Block-evaluations.png", "anytime-Block-time.csv", "anytime-Block-time.png"};
    static const char *const grids[2] = {"anytime-Block-evaluations.csv",
                                         "anytime-Block-time.csv"};
    char dir[512], map[544], path[640];
    const char *line;
    double final_hv[4][2], paper_hv[2];
    struct stat st;
    size_t i;
    int g, rows, a, r;
    FILE *f;
    (void)state;

    if (stat(IMOABC_BENCH_BIN, &st) != 0) {
        skip();
    }
    snprintf(dir, sizeof dir, IMOABC_TEST_WORK "/test_bench_any_%ld", (long)getpid());
    snprintf(map, sizeof map, IMOABC_TEST_WORK "/test_bench_any_%ld.map", (long)getpid());
    f = fopen(map, "w");
    assert_non_null(f);
    fputs("imoabc-map 1\nname Block\nsize 200 100\nresolution 10\nstart 20 50\n"
          "goal 180 50\nnadir 400 40\nrect 80 30 120 70\n",
          f);
    fclose(f);
    {
        const char *args[] = {IMOABC_BENCH_BIN, "anytime", "--runs", "2", "--iters", ITERS_S,
                              "--quiet", "--out", dir, map, NULL};
        const char *ab[] = {IMOABC_BENCH_BIN, "ablation", "--runs", "2", "--iters", ITERS_S,
                            "--quiet", "--out", dir, map, NULL};
        assert_int_equal(run_bench(args), 0);
        assert_int_equal(run_bench(ab), 0);
    }
    for (i = 0; i < sizeof outs / sizeof outs[0]; ++i) {
        snprintf(path, sizeof path, "%s/%s", dir, outs[i]);
        assert_int_equal(stat(path, &st), 0);
        assert_true(st.st_size > 0);
    }

    /* The runs: four algorithms of two seeds, then the two deadline runs. */
    snprintf(path, sizeof path, "%s/anytime-runs.csv", dir);
    assert_int_equal(file_text(path, text, sizeof text), 0);
    line = "map,algorithm,seed,deadline_ms,status,hv,evaluations,iterations,time_ms,"
           "last_step_ms,stop,samples,hv_decreases,hv_max_drop\n";
    assert_memory_equal(text, line, strlen(line));
    line = text + strlen(line);
    for (a = 0; a < 5; ++a) {
        static const char *const names[5] = {"IMO-ABC+all", "IMO-ABC", "NSGA-II", "MO-PSO",
                                             "IMO-ABC+all"};
        for (r = 0; r < 2; ++r) {
            char want[64], stop[16];
            double v[5]; /* hv, evaluations, iterations, time_ms, last_step_ms */
            int samples;
            snprintf(want, sizeof want, "Block,%s,%d,%d,0,", names[a], r + 1, a < 4 ? 0 : 5);
            assert_memory_equal(line, want, strlen(want));
            assert_int_equal(csv_numbers(line, 5, v, 5), 5);
            assert_int_equal(sscanf(csv_cell(line, 10), "%15[a-z],%d", stop, &samples), 2);
            if (a < 4) {
                final_hv[a][r] = v[0];
                assert_string_equal(stop, "done");
                assert_int_equal((int)v[2], ITERS); /* every iteration */
                if (a >= 2) {
                    assert_int_equal(samples, 1 + 100 + ITERS);
                } else {
                    /* IMO-ABC's init may place two members in one step. */
                    assert_in_range(samples, 1 + 50 + ITERS, 1 + 100 + ITERS);
                }
                if (a == 1) {
                    paper_hv[r] = v[0];
                }
            } else {
                /* ITERS iterations take longer than 5 ms: the deadline
                 * stops the run, within a step of it (and 1 ms of slack
                 * for the time read after the driver returned). */
                assert_string_equal(stop, "deadline");
                assert_true(v[2] < ITERS);
                assert_true(v[4] > 0.0);
                if (!(v[3] <= 5.0 + v[4] + 1.0)) {
                    fail_msg("deadline run %d took %g ms, last step %g ms", r, v[3], v[4]);
                }
            }
            line = strchr(line, '\n');
            assert_non_null(line);
            line++;
        }
    }
    assert_int_equal(*line, '\0');

    /* Sampling changes nothing: the ablation study's unsampled paper
     * IMO-ABC runs of the same seeds end on the same Hv. */
    snprintf(path, sizeof path, "%s/ablation-runs.csv", dir);
    assert_int_equal(file_text(path, abl, sizeof abl), 0);
    for (r = 0; r < 2; ++r) {
        char want[64];
        double v[16];
        snprintf(want, sizeof want, "\nBlock,IMO-ABC,%d,", r + 1);
        line = strstr(abl, want);
        assert_non_null(line);
        assert_int_equal(csv_numbers(line + 1, 3, v, 11), 11);
        near(v[7], paper_hv[r], 1e-6); /* hv is the 11th column */
    }

    /* The grids: a header, 201 rows, x from 0 rising, every Hv column never
     * falling; the last evaluation row is every run finished, so each
     * column holds the median (of two: the mean) of the final Hv. */
    for (g = 0; g < 2; ++g) {
        double prev[9] = {0}, v[9];
        int k;
        snprintf(path, sizeof path, "%s/%s", dir, grids[g]);
        assert_int_equal(file_text(path, text, sizeof text), 0);
        line = g == 0 ? "Evaluations," : "Time (ms),";
        assert_memory_equal(text, line, strlen(line));
        line = strchr(text, '\n');
        assert_non_null(strstr(text, "IMO-ABC+all median,IMO-ABC+all mean,IMO-ABC median,"
                                     "IMO-ABC mean,NSGA-II median,NSGA-II mean,MO-PSO median,"
                                     "MO-PSO mean\n"));
        rows = 0;
        while (line != NULL && line[1] != '\0') {
            line++;
            assert_int_equal(csv_numbers(line, 0, v, 9), 9);
            if (rows == 0) {
                near(v[0], 0.0, 0.0);
            } else {
                assert_true(v[0] > prev[0]);
                for (k = 1; k < 9; ++k) {
                    if (v[k] < prev[k]) {
                        fail_msg("%s row %d column %d falls: %g after %g", grids[g], rows, k,
                                 v[k], prev[k]);
                    }
                }
            }
            memcpy(prev, v, sizeof v);
            rows++;
            line = strchr(line, '\n');
        }
        assert_int_equal(rows, 201);
        if (g == 0) {
            for (a = 0; a < 4; ++a) {
                double mean = 0.5 * (final_hv[a][0] + final_hv[a][1]);
                near(prev[1 + 2 * a], mean, 1e-4); /* the median of two */
                near(prev[2 + 2 * a], mean, 1e-4);
            }
        }
    }

    /* The criterion's table: one row, a verdict. */
    snprintf(path, sizeof path, "%s/anytime-deadline.md", dir);
    assert_int_equal(file_text(path, text, sizeof text), 0);
    assert_non_null(strstr(text, "| Map | default at 5 ms: Hv |"));
    line = strstr(text, "\n| Block |");
    assert_non_null(line);
    assert_true(strstr(line, "| yes (") != NULL || strstr(line, "| no (") != NULL);

    for (i = 0; i < sizeof outs / sizeof outs[0]; ++i) {
        snprintf(path, sizeof path, "%s/%s", dir, outs[i]);
        assert_int_equal(remove(path), 0);
    }
    remove_outputs(dir);
    remove(map);
}

static void test_program(void **state)
{
    static char one[4096], two[4096];
    char d1[64], d2[64], p1[160], p2[160];
    const char *map = "maps/map1.map";
    struct stat st;
    (void)state;

    if (stat(IMOABC_BENCH_BIN, &st) != 0 || stat(map, &st) != 0) {
        skip(); /* run from the repository root after make */
    }
    snprintf(d1, sizeof d1, "test_bench_j1_%ld", (long)getpid());
    snprintf(d2, sizeof d2, "test_bench_j2_%ld", (long)getpid());
    {
        const char *a1[] = {IMOABC_BENCH_BIN, "ablation", "--runs", "2", "--iters", "10",
                            "--jobs", "1", "--quiet", "--out", d1, map, NULL};
        const char *a2[] = {IMOABC_BENCH_BIN, "ablation", "--runs", "2", "--iters", "10",
                            "--jobs", "2", "--quiet", "--out", d2, map, NULL};
        assert_int_equal(run_bench(a1), 0);
        assert_int_equal(run_bench(a2), 0);
    }
    /* Same seeds, other scheduling: the same tables, byte for byte. */
    snprintf(p1, sizeof p1, "%s/ablation-nv.md", d1);
    snprintf(p2, sizeof p2, "%s/ablation-nv.md", d2);
    assert_int_equal(file_text(p1, one, sizeof one), 0);
    assert_int_equal(file_text(p2, two, sizeof two), 0);
    assert_string_equal(one, two);
    assert_non_null(strstr(one, "| Map | Best Hv | IMO-ABC Hv | IMO-ABC-NV Hv |"));
    assert_non_null(strstr(one, "| Map1 |"));
    snprintf(p1, sizeof p1, "%s/ablation-nh.csv", d1);
    snprintf(p2, sizeof p2, "%s/ablation-nh.csv", d2);
    assert_int_equal(file_text(p1, one, sizeof one), 0);
    assert_int_equal(file_text(p2, two, sizeof two), 0);
    assert_string_equal(one, two);
    remove_outputs(d1);
    remove_outputs(d2);

    /* Exit codes: usage 2, map 3, output 5. */
    {
        const char *none[] = {IMOABC_BENCH_BIN, NULL};
        const char *bad_study[] = {IMOABC_BENCH_BIN, "tables", NULL};
        const char *bad_runs[] = {IMOABC_BENCH_BIN, "ablation", "--runs", "0", NULL};
        const char *bad_jobs[] = {IMOABC_BENCH_BIN, "taguchi", "--jobs", "x", NULL};
        const char *bad_opt[] = {IMOABC_BENCH_BIN, "nadir", "--fast", NULL};
        const char *no_map[] = {IMOABC_BENCH_BIN, "ablation", "--quiet", "no-such.map", NULL};
        const char *bad_out[] = {IMOABC_BENCH_BIN, "ablation", "--runs", "1", "--iters", "1",
                                 "--quiet", "--out", "no-such-dir/sub", map, NULL};
        assert_int_equal(run_bench(none), 2);
        assert_int_equal(run_bench(bad_study), 2);
        assert_int_equal(run_bench(bad_runs), 2);
        assert_int_equal(run_bench(bad_jobs), 2);
        assert_int_equal(run_bench(bad_opt), 2);
        assert_int_equal(run_bench(no_map), 3);
        assert_int_equal(run_bench(bad_out), 5);
    }
    /* --out naming a file, not a directory: 5 before any run; a map whose
     * name cannot be part of a file name: 3. */
    {
        char file[64], slash_map[64];
        FILE *f;
        const char *out_file[] = {IMOABC_BENCH_BIN, "ablation", "--runs", "1", "--iters", "1",
                                  "--quiet", "--out", file, map, NULL};
        const char *slashed[] = {IMOABC_BENCH_BIN, "convergence", "--runs", "1", "--iters", "1",
                                 "--quiet", "--out", "no-such-dir", slash_map, NULL};
        snprintf(file, sizeof file, "test_bench_file_%ld", (long)getpid());
        snprintf(slash_map, sizeof slash_map, "test_bench_slash_%ld.map", (long)getpid());
        f = fopen(file, "w");
        assert_non_null(f);
        fclose(f);
        f = fopen(slash_map, "w");
        assert_non_null(f);
        fputs("imoabc-map 1\nname a/b\nsize 100 100\nresolution 10\nstart 15 15\n"
              "goal 85 85\nnadir 200 10\n",
              f);
        fclose(f);
        assert_int_equal(run_bench(out_file), 5);
        assert_int_equal(run_bench(slashed), 3);
        remove(file);
        remove(slash_map);
    }
    /* Two maps of one name (the file stem without a name line): their
     * outputs would overwrite each other, so usage, 2, before any run or
     * file (no --out directory is made). */
    {
        char da[64], db[64], ma[96], mb[96], out[64];
        FILE *f;
        const char *twins[] = {IMOABC_BENCH_BIN, "convergence", "--runs", "1", "--iters", "1",
                               "--quiet", "--out", out, ma, mb, NULL};
        snprintf(da, sizeof da, "test_bench_a_%ld", (long)getpid());
        snprintf(db, sizeof db, "test_bench_b_%ld", (long)getpid());
        snprintf(ma, sizeof ma, "%s/room.map", da);
        snprintf(mb, sizeof mb, "%s/room.map", db);
        snprintf(out, sizeof out, "test_bench_twins_%ld", (long)getpid());
        assert_int_equal(mkdir(da, 0777), 0);
        assert_int_equal(mkdir(db, 0777), 0);
        f = fopen(ma, "w");
        assert_non_null(f);
        fputs("imoabc-map 1\nsize 100 100\nresolution 10\nstart 15 15\ngoal 85 85\n"
              "nadir 200 10\n",
              f);
        fclose(f);
        f = fopen(mb, "w");
        assert_non_null(f);
        fputs("imoabc-map 1\nsize 100 100\nresolution 10\nstart 15 85\ngoal 85 15\n"
              "nadir 200 10\n",
              f);
        fclose(f);
        assert_int_equal(run_bench(twins), 2);
        assert_int_equal(access(out, F_OK), -1);
        remove(ma);
        remove(mb);
        rmdir(da);
        rmdir(db);
    }
}

/* Run the bench with argv, its stdout and stderr into the file path; its
 * exit code, or -1. */
static int run_bench_into(const char *const *args, const char *path)
{
    pid_t pid;
    int status = 0;

    fflush(NULL);
    pid = fork();
    if (pid == 0) {
        if (freopen(path, "w", stdout) == NULL || dup2(fileno(stdout), 2) < 0) {
            _exit(126);
        }
        execv(IMOABC_BENCH_BIN, (char *const *)args);
        _exit(127);
    }
    if (pid < 0 || waitpid(pid, &status, 0) != pid || !WIFEXITED(status)) {
        return -1;
    }
    return WEXITSTATUS(status);
}

/* The command line is read with the option table (apps/cli.h): --opt=value
 * as --opt value, a value out of range refused with usage, 2, naming the
 * option and its range, and --help written from the table. */
static void test_program_options(void **state)
{
    static char one[4096], two[4096], said[8192];
    char d1[64], d2[64], p1[160], p2[160], said_path[64];
    const char *map = "maps/map1.map";
    struct stat st;
    (void)state;

    if (stat(IMOABC_BENCH_BIN, &st) != 0 || stat(map, &st) != 0) {
        skip(); /* run from the repository root after make */
    }
    snprintf(d1, sizeof d1, "test_bench_eq1_%ld", (long)getpid());
    snprintf(d2, sizeof d2, "test_bench_eq2_%ld", (long)getpid());
    snprintf(said_path, sizeof said_path, "test_bench_log_%ld", (long)getpid());
    {
        char out_eq[80];
        const char *spaced[] = {IMOABC_BENCH_BIN, "ablation", "--runs", "2", "--iters", "5",
                                "--seed-base", "7", "--jobs", "1", "--quiet", "--out", d1, map,
                                NULL};
        const char *joined[] = {IMOABC_BENCH_BIN, "ablation", map, "--runs=2", "--iters=5",
                                "--seed-base=7", "--jobs=1", "--quiet", out_eq, NULL};
        snprintf(out_eq, sizeof out_eq, "--out=%s", d2);
        assert_int_equal(run_bench(spaced), 0);
        assert_int_equal(run_bench(joined), 0);
    }
    /* The same options either way: the same tables, byte for byte. */
    snprintf(p1, sizeof p1, "%s/ablation-nh.csv", d1);
    snprintf(p2, sizeof p2, "%s/ablation-nh.csv", d2);
    assert_int_equal(file_text(p1, one, sizeof one), 0);
    assert_int_equal(file_text(p2, two, sizeof two), 0);
    assert_string_equal(one, two);
    remove_outputs(d1);
    remove_outputs(d2);
    assert_int_equal(access(d2, F_OK), -1);

    /* Out of range, either spelling: usage, naming the option and range. */
    {
        const char *runs_hi[] = {IMOABC_BENCH_BIN, "ablation", "--runs=201", map, NULL};
        const char *iters_hi[] = {IMOABC_BENCH_BIN, "compare", "--iters", "1001", NULL};
        const char *jobs_lo[] = {IMOABC_BENCH_BIN, "taguchi", "--jobs=0", NULL};
        const char *seed_hi[] = {IMOABC_BENCH_BIN, "nadir", "--seed-base=1000000001", NULL};
        const char *seed_neg[] = {IMOABC_BENCH_BIN, "nadir", "--seed-base", "-1", NULL};
        assert_int_equal(run_bench_into(runs_hi, said_path), 2);
        assert_int_equal(file_text(said_path, said, sizeof said), 0);
        assert_non_null(strstr(said, "--runs"));
        assert_non_null(strstr(said, "1..200"));
        assert_int_equal(run_bench_into(iters_hi, said_path), 2);
        assert_int_equal(file_text(said_path, said, sizeof said), 0);
        assert_non_null(strstr(said, "--iters"));
        assert_non_null(strstr(said, "1..1000"));
        assert_int_equal(run_bench_into(jobs_lo, said_path), 2);
        assert_int_equal(file_text(said_path, said, sizeof said), 0);
        assert_non_null(strstr(said, "--jobs"));
        assert_non_null(strstr(said, "1..64"));
        assert_int_equal(run_bench_into(seed_hi, said_path), 2);
        assert_int_equal(file_text(said_path, said, sizeof said), 0);
        assert_non_null(strstr(said, "--seed-base"));
        assert_non_null(strstr(said, "0..1000000000"));
        assert_int_equal(run_bench_into(seed_neg, said_path), 2);
        assert_int_equal(file_text(said_path, said, sizeof said), 0);
        assert_non_null(strstr(said, "--seed-base"));
    }
    /* --help, after the study or in its place: every option, its range
     * and default, from the table; status 0. */
    {
        const char *help[] = {IMOABC_BENCH_BIN, "--help", NULL};
        const char *study_help[] = {IMOABC_BENCH_BIN, "compare", "--help", NULL};
        assert_int_equal(run_bench_into(help, said_path), 0);
        assert_int_equal(file_text(said_path, said, sizeof said), 0);
        assert_non_null(strstr(said, "usage: imoabc-bench STUDY [options] [MAP...]"));
        assert_non_null(strstr(said, "--runs N"));
        assert_non_null(strstr(said, "(1..200) [30]"));
        assert_non_null(strstr(said, "--seed-base N"));
        assert_non_null(strstr(said, "--out DIR"));
        assert_non_null(strstr(said, "--quiet"));
        assert_int_equal(run_bench_into(study_help, said_path), 0);
        assert_int_equal(file_text(said_path, one, sizeof one), 0);
        assert_non_null(strstr(one, "--jobs N"));
    }
    remove(said_path);
}

static void nap_ms(long ms)
{
    struct timespec ts;
    ts.tv_sec = ms / 1000;
    ts.tv_nsec = (ms % 1000) * 1000000L;
    (void)nanosleep(&ts, NULL);
}

/* Parent PID and state letter of process pid from /proc; 0 when it is gone. */
static int proc_stat(long pid, long *ppid, char *state)
{
    char path[64], line[512];
    const char *close_paren;
    FILE *f;
    int ok = 0;

    snprintf(path, sizeof path, "/proc/%ld/stat", pid);
    f = fopen(path, "r");
    if (f == NULL) {
        return 0;
    }
    if (fgets(line, sizeof line, f) != NULL && (close_paren = strrchr(line, ')')) != NULL) {
        ok = sscanf(close_paren + 2, "%c %ld", state, ppid) == 2;
    }
    fclose(f);
    return ok;
}

/* Workers end with their parent when it is killed by its PID alone (no
 * process-group signal, as a supervisor sends): they used to go on, owned
 * by init, each holding a core with nowhere to report. */
static void test_workers_end_with_parent(void **state)
{
    char out[64];
    pid_t pid, workers[8];
    int nworkers = 0, i, alive;
    struct stat st;
    const char *args[] = {IMOABC_BENCH_BIN, "taguchi", "--runs", "30", "--jobs", "2", "--quiet",
                          "--out", out, "maps/map1.map", NULL};
    (void)state;
    if (stat(IMOABC_BENCH_BIN, &st) != 0) {
        skip();
    }
    snprintf(out, sizeof out, "test_bench_orphans_%ld", (long)getpid());
    pid = spawn_bench(args);
    assert_true(pid > 0);
    /* Find its workers: the processes whose parent it is. */
    for (i = 0; i < 100 && nworkers < 2; ++i) {
        DIR *proc = opendir("/proc");
        struct dirent *e;
        nap_ms(20);
        nworkers = 0;
        assert_non_null(proc);
        while ((e = readdir(proc)) != NULL && nworkers < 8) {
            long ppid = 0, child = atol(e->d_name);
            char state_c = 0;
            if (child > 0 && proc_stat(child, &ppid, &state_c) && ppid == (long)pid) {
                workers[nworkers++] = (pid_t)child;
            }
        }
        closedir(proc);
    }
    assert_int_equal(nworkers, 2);
    assert_int_equal(kill(pid, SIGKILL), 0);
    assert_int_equal(waitpid(pid, NULL, 0), pid);
    for (i = 0, alive = 1; i < 100 && alive; ++i) {
        int k;
        nap_ms(20);
        alive = 0;
        for (k = 0; k < nworkers; ++k) {
            long ppid = 0;
            char state_c = 0;
            /* Gone, or a zombie nobody has reaped yet: ended either way. */
            alive += proc_stat((long)workers[k], &ppid, &state_c) && state_c != 'Z';
        }
    }
    if (alive) {
        for (i = 0; i < nworkers; ++i) {
            (void)kill(workers[i], SIGKILL);
        }
        fail_msg("%d worker(s) outlived their parent", alive);
    }
    rmdir(out);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_mean_sd),
        cmocka_unit_test(test_ranksum_exact_separated),
        cmocka_unit_test(test_ranksum_exact_interleaved),
        cmocka_unit_test(test_ranksum_exact_brute),
        cmocka_unit_test(test_ranksum_exact_large),
        cmocka_unit_test(test_ranksum_normal_ties),
        cmocka_unit_test(test_ranksum_normal_large),
        cmocka_unit_test(test_ranksum_all_tied),
        cmocka_unit_test(test_ranksum_errors),
        cmocka_unit_test(test_taguchi_paper),
        cmocka_unit_test(test_taguchi_small_and_errors),
        cmocka_unit_test(test_table_markdown_csv),
        cmocka_unit_test(test_table_numbers),
        cmocka_unit_test(test_table_errors),
        cmocka_unit_test(test_table_files),
        cmocka_unit_test(test_program),
        cmocka_unit_test(test_improve_length),
        cmocka_unit_test(test_anytime),
        cmocka_unit_test(test_program_options),
        cmocka_unit_test(test_workers_end_with_parent),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
