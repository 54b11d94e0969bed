/*
 * test_anyangle.c - the any-angle shortest path (imoabc/anyangle.h) against
 * lengths worked out by hand, every error it reports, the independent
 * collision checker, and, on random small maps, every path the planners
 * return: none may be shorter than the reference, and BOA*'s shortest
 * neither.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>

#include "imoabc/anyangle.h"
#include "imoabc/boa.h"
#include "imoabc/grid.h"
#include "imoabc/path.h"
#include "imoabc/rng.h"
#include "imoabc/search.h"
#include "support/checker.h"
#include "support/point.h"

#include "support/heapcount.h"

/* The offsets: a corner node lies 1e-4 cell off its corner on both axes,
 * so each bend costs at most 2 sqrt(2) 1e-4 cell more than the infimum. */
#define BEND_SLACK 2.9e-4

#define assert_near(a, b, tol) assert_true(fabs((double)(a) - (double)(b)) <= (tol))

static unsigned char gridbuf[1 << 20];
static imoabc_search_t search_state; /* large: static, not on the stack */

static void make_grid(imoabc_grid_t *g, int32_t w, int32_t h, double res)
{
    assert_true(imoabc_grid_size(w, h) <= sizeof gridbuf);
    assert_int_equal(imoabc_grid_init(g, w, h, res, 0.0, 0.0, gridbuf, sizeof gridbuf),
                     IMOABC_OK);
}

static void finalize(imoabc_grid_t *g)
{
    imoabc_inflation_t inf;
    imoabc_inflation_default(&inf);
    assert_int_equal(imoabc_grid_finalize(g, &inf), IMOABC_OK);
}

/* Runs the reference with a buffer of exactly the size it asks for. */
static imoabc_status_t shortest(const imoabc_grid_t *g, imoabc_point_t s, imoabc_point_t t,
                                imoabc_path_t *p, imoabc_anyangle_stats_t *st)
{
    size_t n = imoabc_anyangle_size(g->width, g->height);
    void *buf = malloc(n);
    imoabc_status_t rc;

    assert_true(n > 0);
    assert_non_null(buf);
    heapcount_calls = 0;
    heapcount_enabled = 1;
    rc = imoabc_anyangle_shortest(g, s, t, buf, n, p, st);
    heapcount_enabled = 0;
    assert_int_equal(heapcount_calls, 0); /* the caller's buffer only */
    free(buf);
    return rc;
}

static double poly_length(const imoabc_path_t *p)
{
    double l = 0.0;
    int32_t i;
    for (i = 1; i < p->count; ++i) {
        l += hypot(p->pt[i].x - p->pt[i - 1].x, p->pt[i].y - p->pt[i - 1].y);
    }
    return l;
}

/* ---- hand-worked cases ----------------------------------------------------- */

/* No obstacle: the straight line, two points, exact. */
static void test_empty_map_is_the_straight_line(void **state)
{
    imoabc_grid_t g;
    imoabc_path_t p;
    imoabc_anyangle_stats_t st;
    (void)state;

    make_grid(&g, 10, 10, 10.0);
    finalize(&g);
    assert_int_equal(shortest(&g, P(15, 15), P(85, 75), &p, &st), IMOABC_OK);
    assert_int_equal(p.count, 2);
    assert_near(p.obj.length, sqrt(70.0 * 70.0 + 60.0 * 60.0), 1e-9);
    assert_near(st.length, p.obj.length, 0.0);
    assert_near(st.lower_bound, st.length, 0.0);
    assert_int_equal(st.exact, 1);
    assert_true(checker_path_free(&g, &p));
}

/* A 40 x 40 block centred between start (20, 50) and goal (180, 50): the
 * shortest path bends at the block's two upper (or lower) corners, 20
 * units off the line: 2 * sqrt(60^2 + 20^2) + 40 = 166.4911. */
static void test_one_block_two_corner_detour(void **state)
{
    imoabc_grid_t g;
    imoabc_path_t p;
    imoabc_anyangle_stats_t st;
    const double hand = 2.0 * sqrt(60.0 * 60.0 + 20.0 * 20.0) + 40.0;
    (void)state;

    make_grid(&g, 20, 10, 10.0);
    assert_int_equal(imoabc_grid_add_rect(&g, 80, 30, 120, 70), IMOABC_OK);
    finalize(&g);
    assert_int_equal(shortest(&g, P(20, 50), P(180, 50), &p, &st), IMOABC_OK);
    assert_int_equal(p.count, 4);
    assert_true(p.obj.length >= hand);
    assert_true(p.obj.length <= hand + 2.0 * BEND_SLACK * 10.0);
    assert_near(p.obj.length, poly_length(&p), 1e-9);
    /* The bends sit a hair outside the corners (80, 70), (120, 70) or
     * their mirror images below. */
    assert_near(p.pt[1].x, 80.0, 2e-3);
    assert_near(p.pt[2].x, 120.0, 2e-3);
    assert_near(fabs(p.pt[1].y - 50.0), 20.0, 2e-3);
    assert_near(p.pt[2].y, p.pt[1].y, 1e-12);
    assert_int_equal(st.exact, 1);
    assert_true(checker_path_free(&g, &p));
}

/* A fractional robot radius (half a cell, 5 units): the block grows by a
 * rim of 5 with rounded corners, and the optimum is a curve: from the start
 * along the tangent to the circle of radius 5 about (80, 70), round it to
 * its top, along y = 75 and down the mirror image. The polyline returned
 * is no shorter (it cuts no corner of the rounded block) and the lower
 * bound no longer. */
static void test_fractional_radius_brackets_the_curve(void **state)
{
    imoabc_grid_t g;
    imoabc_path_t p;
    imoabc_anyangle_stats_t st;
    const double r = 5.0, d = sqrt(60.0 * 60.0 + 20.0 * 20.0);
    /* Angle at the corner between the start and straight up, less the
     * angle between the start and the tangent point. */
    const double arc = acos(-20.0 / d) - acos(r / d);
    const double curve = 2.0 * (sqrt(d * d - r * r) + r * arc) + 40.0;
    (void)state;

    make_grid(&g, 20, 10, 10.0);
    assert_int_equal(imoabc_grid_add_rect(&g, 80, 30, 120, 70), IMOABC_OK);
    assert_int_equal(imoabc_grid_set_robot_radius(&g, r), IMOABC_OK);
    finalize(&g);
    assert_int_equal(shortest(&g, P(20, 50), P(180, 50), &p, &st), IMOABC_OK);
    assert_int_equal(st.exact, 0);
    assert_true(p.obj.length >= curve);
    assert_true(st.lower_bound <= curve);
    /* The point robot's optimum, the same two corners. */
    assert_near(st.lower_bound, 2.0 * d + 40.0, 2.0 * BEND_SLACK * 10.0);
    /* The polyline turns at the two tangents' meeting points (80 - 5, 75)
     * and (120 + 5, 75), 5 * (2 - sqrt 2) per corner dearer at most. */
    assert_true(p.obj.length <= 2.0 * sqrt(55.0 * 55.0 + 25.0 * 25.0) + 50.0 + 0.01);
    assert_true(checker_path_free(&g, &p));
}

/* A wall across the whole map: no path. */
static void test_no_path(void **state)
{
    imoabc_grid_t g;
    imoabc_path_t p;
    (void)state;

    make_grid(&g, 20, 10, 10.0);
    assert_int_equal(imoabc_grid_add_rect(&g, 90, 0, 110, 100), IMOABC_OK);
    finalize(&g);
    p.count = 7;
    assert_int_equal(shortest(&g, P(20, 50), P(180, 50), &p, NULL), IMOABC_ERR_NO_PATH);
    assert_int_equal(p.count, 0);
}

/* Walls from alternate sides, one cell thick, every third column, each
 * leaving a one-cell gap: the path bends at both corners of every wall's
 * tip (the goal lies on the far side from the last gap), so it has
 * 2 + 2 * walls points; more than the capacity is an
 * error, not a cut path. */
static imoabc_status_t serpentine(int32_t walls, imoabc_path_t *p)
{
    imoabc_grid_t g;
    int32_t k, w = 3 * walls + 3;

    make_grid(&g, w, 6, 1.0);
    for (k = 0; k < walls; ++k) {
        double x = 3.0 * k + 2.0;
        assert_int_equal(k % 2 == 0 ? imoabc_grid_add_rect(&g, x, 0, x + 1, 5)
                                    : imoabc_grid_add_rect(&g, x, 1, x + 1, 6),
                         IMOABC_OK);
    }
    finalize(&g);
    return shortest(&g, P(0.5, 0.5), P(w - 0.5, walls % 2 ? 0.5 : 5.5), p, NULL);
}

static void test_serpentine_and_capacity(void **state)
{
    imoabc_path_t p;
    const int32_t fit = (IMOABC_MAX_PATH_POINTS - 2) / 2;
    (void)state;

    assert_int_equal(serpentine(10, &p), IMOABC_OK);
    assert_int_equal(p.count, 2 + 2 * 10);
    assert_int_equal(serpentine(fit, &p), IMOABC_OK);
    assert_int_equal(p.count, 2 + 2 * fit);
    assert_int_equal(serpentine(fit + 1, &p), IMOABC_ERR_CAPACITY);
    assert_int_equal(p.count, 0);
}

static void test_errors(void **state)
{
    imoabc_grid_t g, raw;
    imoabc_path_t p;
    imoabc_anyangle_stats_t st;
    size_t n;
    unsigned char *buf;
    static unsigned char rawbuf[1 << 16];
    (void)state;

    assert_int_equal(imoabc_anyangle_size(0, 5), 0);
    assert_int_equal(imoabc_anyangle_size(5, -1), 0);
    assert_int_equal(imoabc_anyangle_size(IMOABC_MAX_GRID_DIM + 1, 5), 0);
    make_grid(&g, 20, 10, 10.0);
    assert_int_equal(imoabc_grid_add_rect(&g, 80, 30, 120, 70), IMOABC_OK);
    finalize(&g);
    n = imoabc_anyangle_size(g.width, g.height);
    buf = malloc(n);
    assert_non_null(buf);
    memset(&st, 0x5a, sizeof st);
    assert_int_equal(imoabc_anyangle_shortest(NULL, P(20, 50), P(180, 50), buf, n, &p, &st),
                     IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_anyangle_shortest(&g, P(20, 50), P(180, 50), NULL, n, &p, &st),
                     IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_anyangle_shortest(&g, P(20, 50), P(180, 50), buf, n, NULL, &st),
                     IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_anyangle_shortest(&g, P(NAN, 50), P(180, 50), buf, n, &p, &st),
                     IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_anyangle_shortest(&g, P(20, 50), P(180, INFINITY), buf, n, &p, &st),
                     IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_anyangle_shortest(&g, P(-1, 50), P(180, 50), buf, n, &p, &st),
                     IMOABC_ERR_OUTSIDE);
    assert_int_equal(imoabc_anyangle_shortest(&g, P(20, 50), P(180, 101), buf, n, &p, &st),
                     IMOABC_ERR_OUTSIDE);
    assert_int_equal(imoabc_anyangle_shortest(&g, P(100, 50), P(180, 50), buf, n, &p, &st),
                     IMOABC_ERR_BLOCKED);
    /* On the block's edge: touching collides. */
    assert_int_equal(imoabc_anyangle_shortest(&g, P(20, 50), P(120, 50), buf, n, &p, &st),
                     IMOABC_ERR_BLOCKED);
    assert_int_equal(imoabc_anyangle_shortest(&g, P(20, 50), P(180, 50), buf, n - 1, &p, &st),
                     IMOABC_ERR_NOMEM);
    /* None of these touched the statistics. */
    {
        imoabc_anyangle_stats_t fill;
        memset(&fill, 0x5a, sizeof fill);
        assert_memory_equal(&st, &fill, sizeof st);
    }
    /* A grid not finalized. */
    assert_int_equal(imoabc_grid_init(&raw, 10, 10, 1.0, 0.0, 0.0, rawbuf, sizeof rawbuf),
                     IMOABC_OK);
    assert_int_equal(imoabc_anyangle_shortest(&raw, P(1, 1), P(8, 8), buf, n, &p, &st),
                     IMOABC_ERR_INVAL);
    /* Any alignment of the buffer works. */
    {
        unsigned char *odd = malloc(n + 1);
        assert_non_null(odd);
        assert_int_equal(imoabc_anyangle_shortest(&g, P(20, 50), P(180, 50), odd + 1, n, &p, &st),
                         IMOABC_OK);
        free(odd);
    }
    free(buf);
}

/* ---- random maps: no planner's path is shorter ----------------------------- */

/* Shortest member of one run of algo (small budget) or of BOA*'s front;
 * INFINITY when it found nothing. Every member is checked free too. */
static double planner_shortest(const imoabc_grid_t *g, imoabc_algo_t algo, uint64_t seed,
                               imoabc_point_t s, imoabc_point_t t)
{
    imoabc_search_config_t cfg;
    imoabc_result_t res;
    size_t n;
    void *buf;
    double best = INFINITY;
    int32_t i, steps;

    assert_int_equal(imoabc_search_config_default(&cfg, algo), IMOABC_OK);
    if (algo == IMOABC_ALGO_ABC) {
        cfg.u.abc.population = 30;
        cfg.u.abc.max_iterations = 20;
        cfg.u.abc.seed = seed;
    } else if (algo == IMOABC_ALGO_NSGA2) {
        cfg.u.nsga2.population = 30;
        cfg.u.nsga2.max_iterations = 20;
        cfg.u.nsga2.seed = seed;
    } else {
        cfg.u.boa.max_nodes = 200000;
        cfg.u.boa.max_open = 200000;
        cfg.u.boa.max_solutions = 256;
    }
    n = imoabc_search_size(&cfg, g->width, g->height);
    buf = malloc(n);
    assert_non_null(buf);
    if (imoabc_search_init(&search_state, &cfg, g, s, t, buf, n) == IMOABC_OK) {
        for (steps = 0; steps < 100000 && imoabc_search_step(&search_state) == IMOABC_OK;
             ++steps) {
        }
        assert_int_equal(imoabc_search_result(&search_state, &res), IMOABC_OK);
        for (i = 0; i < res.count; ++i) {
            assert_true(checker_path_free(g, &res.paths[i]));
            best = fmin(best, res.paths[i].obj.length);
        }
    }
    free(buf);
    return best;
}

static void test_random_maps_no_planner_is_shorter(void **state)
{
    imoabc_rng_t rng;
    int32_t map, compared = 0, boa_compared = 0;
    (void)state;

    imoabc_rng_seed(&rng, 19, 6);
    for (map = 0; map < 12; ++map) {
        imoabc_grid_t g;
        imoabc_path_t p;
        imoabc_anyangle_stats_t st;
        imoabc_point_t s, t;
        int32_t k, blocks = 4 + (int32_t)imoabc_rng_below(&rng, 8);
        double slack, boa;
        uint64_t seed;

        make_grid(&g, 20, 20, 10.0);
        for (k = 0; k < blocks; ++k) {
            double x = 10.0 * imoabc_rng_below(&rng, 17), y = 10.0 * imoabc_rng_below(&rng, 17);
            double w = 10.0 * (1 + imoabc_rng_below(&rng, 4)), h = 10.0 * (1 + imoabc_rng_below(&rng, 4));
            if (x < 30.0 && y < 30.0) {
                continue; /* keep the start's corner open */
            }
            if (x + w > 170.0 && y + h > 170.0) {
                continue; /* and the goal's */
            }
            assert_int_equal(imoabc_grid_add_rect(&g, x, y, x + w, y + h), IMOABC_OK);
        }
        finalize(&g);
        s = P(12.5, 12.5 + 5.0 * imoabc_rng_uniform(&rng));
        t = P(187.5, 187.5 - 5.0 * imoabc_rng_uniform(&rng));
        if (shortest(&g, s, t, &p, &st) != IMOABC_OK) {
            continue;
        }
        assert_true(checker_path_free(&g, &p));
        assert_int_equal(p.pt[0].x == s.x && p.pt[0].y == s.y, 1);
        assert_int_equal(p.pt[p.count - 1].x == t.x && p.pt[p.count - 1].y == t.y, 1);
        assert_near(p.obj.length, poly_length(&p), 1e-9);
        assert_true(p.obj.length >= hypot(t.x - s.x, t.y - s.y) - 1e-9);
        assert_int_equal(st.exact, 1);
        /* The reference may exceed the infimum by the offsets at its bends;
         * no free path is shorter than the infimum. */
        slack = BEND_SLACK * g.resolution * (p.count - 2) + 1e-9;
        boa = planner_shortest(&g, IMOABC_ALGO_BOA, 0, s, t);
        if (boa < INFINITY) {
            assert_true(p.obj.length <= boa + slack);
            boa_compared++;
        }
        for (seed = 1; seed <= 3; ++seed) {
            double a = planner_shortest(&g, IMOABC_ALGO_ABC, seed, s, t);
            double b = planner_shortest(&g, IMOABC_ALGO_NSGA2, seed, s, t);
            if (a < INFINITY) {
                assert_true(p.obj.length <= a + slack);
                compared++;
            }
            if (b < INFINITY) {
                assert_true(p.obj.length <= b + slack);
                compared++;
            }
        }
    }
    /* The comparison must not pass by comparing nothing. */
    print_message("%d maps against BOA*, %d runs of IMO-ABC and NSGA-II\n", (int)boa_compared,
                  (int)compared);
    assert_true(boa_compared >= 8);
    assert_true(compared >= 40);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_empty_map_is_the_straight_line),
        cmocka_unit_test(test_one_block_two_corner_detour),
        cmocka_unit_test(test_fractional_radius_brackets_the_curve),
        cmocka_unit_test(test_no_path),
        cmocka_unit_test(test_serpentine_and_capacity),
        cmocka_unit_test(test_errors),
        cmocka_unit_test(test_random_maps_no_planner_is_shorter),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
