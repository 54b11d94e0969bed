/*
 * tests/support/worlds.h - the small worlds the baseline planners' tests
 * share, with their fronts worked out by hand, and helpers to tell which
 * way a path went.
 *
 * Include after <cmocka.h>, in the one file of a test that uses it: the
 * worlds live in its static gridbuf.
 */
#ifndef IMOABC_TEST_WORLDS_H
#define IMOABC_TEST_WORLDS_H

#include <math.h>

#include "imoabc/grid.h"
#include "imoabc/path.h"
#include "support/point.h"

static unsigned char gridbuf[1 << 20];

static void finalize(imoabc_grid_t *g)
{
    imoabc_inflation_t inf;
    imoabc_inflation_default(&inf);
    assert_int_equal(imoabc_grid_finalize(g, &inf), IMOABC_OK);
}

/* 300 x 90 units, walls below y = 30 and above y = 60: a 3-cell corridor
 * whose middle row (y 40..50) costs 0.4 and its sides 0.7. From (25, 45)
 * to (275, 45) the straight line crosses 26 cells of the middle row; any
 * other path is longer and crosses at least as many cells, none cheaper:
 * the front is the one point (250, 26 * 0.4). */
static imoabc_grid_t corridor(void)
{
    imoabc_grid_t g;
    assert_int_equal(imoabc_grid_init(&g, 30, 9, 10.0, 0.0, 0.0, gridbuf, sizeof gridbuf),
                     IMOABC_OK);
    assert_int_equal(imoabc_grid_add_rect(&g, 0, 0, 300, 30), IMOABC_OK);
    assert_int_equal(imoabc_grid_add_rect(&g, 0, 60, 300, 90), IMOABC_OK);
    finalize(&g);
    return g;
}

/* 300 x 200 units, one block from y = 50 to y = 170 across x 100..200.
 * Start and goal at y = 130: the short way is over the block through a
 * 3-cell gap (inflation cost all the way), the long way under it, where
 * the rows below y = 20 are more than 3 cells from the block and cost 0.
 * Both are on the front: over is the shortest, under the safest. */
static imoabc_grid_t two_routes(void)
{
    imoabc_grid_t g;
    assert_int_equal(imoabc_grid_init(&g, 30, 20, 10.0, 0.0, 0.0, gridbuf, sizeof gridbuf),
                     IMOABC_OK);
    assert_int_equal(imoabc_grid_add_rect(&g, 100, 50, 200, 170), IMOABC_OK);
    finalize(&g);
    return g;
}

static double max_y(const imoabc_path_t *p)
{
    double m = -HUGE_VAL;
    int i;
    for (i = 0; i < p->count; ++i) {
        m = fmax(m, p->pt[i].y);
    }
    return m;
}

static double min_y(const imoabc_path_t *p)
{
    double m = HUGE_VAL;
    int i;
    for (i = 0; i < p->count; ++i) {
        m = fmin(m, p->pt[i].y);
    }
    return m;
}

#endif
