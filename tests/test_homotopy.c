/* test_homotopy.c - the homotopy classes of the studies (bench/homotopy.h):
 * obstacle anchors on hand-drawn grids, and crossing words of paths whose
 * classes are worked out by hand (above or below an obstacle, a detour
 * that comes back, a loop round it), and every error. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <string.h>

#include "bench/homotopy.h"

static unsigned char buf[1 << 16];
static int32_t work[2 * 20 * 20];

/* A w x h grid of unit cells with the given cells blocked, finalized. */
static imoabc_grid_t grid_with(int32_t w, int32_t h, const int32_t (*cells)[2], int32_t n)
{
    imoabc_grid_t g;
    imoabc_inflation_t inf;
    int32_t i;

    assert_int_equal(imoabc_grid_init(&g, w, h, 1.0, 0.0, 0.0, buf, sizeof buf), IMOABC_OK);
    for (i = 0; i < n; ++i) {
        assert_int_equal(imoabc_grid_set_cell(&g, cells[i][0], cells[i][1], 1.0f, 1), IMOABC_OK);
    }
    imoabc_inflation_default(&inf);
    assert_int_equal(imoabc_grid_finalize(&g, &inf), IMOABC_OK);
    return g;
}

static imoabc_path_t path_of(const double (*pts)[2], int32_t n)
{
    imoabc_path_t p;
    int32_t i;

    memset(&p, 0, sizeof p);
    p.count = n;
    for (i = 0; i < n; ++i) {
        p.pt[i].x = pts[i][0];
        p.pt[i].y = pts[i][1];
    }
    return p;
}

/* Three obstacles: a 2 x 2 block, a diagonal pair (8-connected, one
 * obstacle) and a single cell; with min_cells 2 the single cell has no
 * anchor. Anchors sit in each obstacle's first cell, in that order. */
static void test_anchors(void **state)
{
    static const int32_t cells[][2] = {{4, 4}, {5, 4}, {4, 5}, {5, 5}, /* block */
                                       {1, 8}, {2, 9},                 /* diagonal */
                                       {8, 1}};                        /* speck */
    imoabc_grid_t g = grid_with(10, 10, cells, 7);
    imoabc_point_t a[4];
    int32_t n = -1;
    (void)state;

    assert_int_equal(imoabc_bench_obstacle_anchors(&g, 1, work, a, 4, &n), IMOABC_OK);
    assert_int_equal(n, 3);
    /* Row-major order of first cells: the speck (8, 1), the block (4, 4),
     * the diagonal pair (1, 8). */
    assert_true(fabs(a[0].x - 8.5) < 1e-3 && a[0].y == 1.5);
    assert_true(fabs(a[1].x - 4.5) < 1e-3 && a[1].y == 4.5);
    assert_true(fabs(a[2].x - 1.5) < 1e-3 && a[2].y == 8.5);
    assert_true(a[0].x != 8.5 && a[1].x != a[0].x - 4.0);

    assert_int_equal(imoabc_bench_obstacle_anchors(&g, 2, work, a, 4, &n), IMOABC_OK);
    assert_int_equal(n, 2);
    assert_true(fabs(a[0].x - 4.5) < 1e-3 && fabs(a[1].x - 1.5) < 1e-3);
    assert_int_equal(imoabc_bench_obstacle_anchors(&g, 5, work, a, 4, &n), IMOABC_OK);
    assert_int_equal(n, 0);

    assert_int_equal(imoabc_bench_obstacle_anchors(&g, 1, work, a, 2, &n), IMOABC_ERR_CAPACITY);
    assert_int_equal(n, 3);
    assert_int_equal(imoabc_bench_obstacle_anchors(NULL, 1, work, a, 4, &n), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_bench_obstacle_anchors(&g, 0, work, a, 4, &n), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_bench_obstacle_anchors(&g, 1, NULL, a, 4, &n), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_bench_obstacle_anchors(&g, 1, work, a, -1, &n), IMOABC_ERR_INVAL);
    g.finalized = 0;
    assert_int_equal(imoabc_bench_obstacle_anchors(&g, 1, work, a, 4, &n), IMOABC_ERR_INVAL);
}

static void word_of(const double (*pts)[2], int32_t n, const imoabc_point_t *a, int32_t na,
                    int32_t *w, int32_t *len)
{
    imoabc_path_t p = path_of(pts, n);
    assert_int_equal(imoabc_bench_homotopy_word(&p, a, na, w, 16, len), IMOABC_OK);
}

/* One obstacle, its anchor at (4.5, 4.5), its ray going down. From (1, 5)
 * to (9, 5): over the top crosses nothing (the word is empty); underneath
 * crosses the ray left to right (+1); a detour under the ray and back
 * (+1 then -1) before going over the top cancels to the empty word; a
 * loop round the obstacle before going over crosses it right to left
 * once (-1), a third class. */
static void test_words_one_obstacle(void **state)
{
    static const double over[][2] = {{1, 5}, {5, 8}, {9, 5}};
    static const double over2[][2] = {{1, 5}, {2, 7}, {4, 9}, {7, 8}, {9, 5}};
    static const double under[][2] = {{1, 5}, {5, 2}, {9, 5}};
    static const double back[][2] = {{1, 5}, {6, 2}, {3, 2}, {3, 8}, {9, 5}};
    static const double loop[][2] = {{1, 5}, {5, 8}, {8, 5}, {5, 2}, {3, 3}, {4, 8}, {9, 5}};
    imoabc_point_t a = {4.5005, 4.5};
    int32_t w[16], len = -1;
    (void)state;

    word_of(over, 3, &a, 1, w, &len);
    assert_int_equal(len, 0);
    word_of(over2, 5, &a, 1, w, &len);
    assert_int_equal(len, 0);
    word_of(under, 3, &a, 1, w, &len);
    assert_int_equal(len, 1);
    assert_int_equal(w[0], 1);
    word_of(back, 5, &a, 1, w, &len);
    assert_int_equal(len, 0);
    word_of(loop, 7, &a, 1, w, &len);
    assert_int_equal(len, 1);
    assert_int_equal(w[0], -1);
}

/* Two obstacles side by side, anchors at x 3 and 6, y 5. A path under the
 * first and over the second reads +1; under both +1 +2; one segment from
 * (0, 0) to (9, 4) passes under both anchors and crosses ray 1 first. */
static void test_words_two_obstacles(void **state)
{
    static const double mixed[][2] = {{0, 5}, {3, 1}, {4.5, 5}, {6, 8}, {9, 5}};
    static const double both[][2] = {{0, 0}, {9, 4}};
    static const double reverse[][2] = {{9, 4}, {0, 0}};
    imoabc_point_t a[2] = {{3.0005, 5}, {6.001, 5}};
    int32_t w[16], len = -1;
    (void)state;

    word_of(mixed, 5, a, 2, w, &len);
    assert_int_equal(len, 1);
    assert_int_equal(w[0], 1);
    word_of(both, 2, a, 2, w, &len);
    assert_int_equal(len, 2);
    assert_int_equal(w[0], 1);
    assert_int_equal(w[1], 2);
    word_of(reverse, 2, a, 2, w, &len);
    assert_int_equal(len, 2);
    assert_int_equal(w[0], -2);
    assert_int_equal(w[1], -1);
}

static void test_word_errors(void **state)
{
    static const double zig[][2] = {{0, 0}, {9, 0}, {0, 1}, {9, 1}};
    static const double one[][2] = {{0, 0}};
    imoabc_point_t a = {4.5, 5};
    imoabc_path_t p = path_of(zig, 4);
    int32_t w[4], len = -1;
    (void)state;

    /* +1, -1 cancels; the last +1 needs one letter. */
    assert_int_equal(imoabc_bench_homotopy_word(&p, &a, 1, w, 1, &len), IMOABC_OK);
    assert_int_equal(len, 1);
    assert_int_equal(imoabc_bench_homotopy_word(&p, &a, 1, w, 0, &len), IMOABC_ERR_CAPACITY);
    assert_int_equal(imoabc_bench_homotopy_word(NULL, &a, 1, w, 4, &len), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_bench_homotopy_word(&p, NULL, 1, w, 4, &len), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_bench_homotopy_word(&p, &a, -1, w, 4, &len), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_bench_homotopy_word(&p, &a, 1, w, 4, NULL), IMOABC_ERR_INVAL);
    p = path_of(one, 1);
    assert_int_equal(imoabc_bench_homotopy_word(&p, &a, 1, w, 4, &len), IMOABC_ERR_INVAL);
    p = path_of(zig, 4);
    p.pt[2].x = NAN;
    assert_int_equal(imoabc_bench_homotopy_word(&p, &a, 1, w, 4, &len), IMOABC_ERR_INVAL);
    /* No anchors: every path reads the empty word. */
    p = path_of(zig, 4);
    assert_int_equal(imoabc_bench_homotopy_word(&p, NULL, 0, w, 4, &len), IMOABC_OK);
    assert_int_equal(len, 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_anchors),
        cmocka_unit_test(test_words_one_obstacle),
        cmocka_unit_test(test_words_two_obstacles),
        cmocka_unit_test(test_word_errors),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
