/* test_path.c - segment traversal, collision and the two objectives. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>

#include "imoabc/grid.h"
#include "imoabc/path.h"
#include "imoabc/rng.h"
#include "support/checker.h"
#include "support/point.h"

static unsigned char buf[1 << 20];
static imoabc_seg_entry_t entries[64];

/* A w x h grid of unit cells, no inflation, explicit costs via occupancy. */
static imoabc_grid_t unit_grid(int32_t w, int32_t h)
{
    imoabc_grid_t g;
    assert_int_equal(imoabc_grid_init(&g, w, h, 1.0, 0.0, 0.0, buf, sizeof buf), IMOABC_OK);
    return g;
}

static void finalize_plain(imoabc_grid_t *g)
{
    imoabc_inflation_t none;
    imoabc_inflation_default(&none);
    none.count = 0;
    assert_int_equal(imoabc_grid_finalize(g, &none), IMOABC_OK);
}

static void close_to(double a, double b, double tol)
{
    if (fabs(a - b) > tol) {
        fail_msg("%.9f differs from %.9f by more than %g", a, b, tol);
    }
}

/* Cell (x, y) gets cost c = 0.1 * (x + 1) + 0.01 * (y + 1) through its
 * occupancy, so every crossed cell is identifiable in a sum. */
static void label_costs(imoabc_grid_t *g)
{
    int x, y;
    for (y = 0; y < g->height; ++y) {
        for (x = 0; x < g->width; ++x) {
            assert_int_equal(imoabc_grid_set_cell(g, x, y, (float)(0.1 * (x + 1) + 0.01 * (y + 1)), 0),
                             IMOABC_OK);
        }
    }
}

static double lc(const imoabc_grid_t *g, int x, int y)
{
    return g->cost[y * g->width + x];
}

/* A horizontal segment from (0.5, 1.5) to (3.5, 1.5) crosses cells
 * (0..3, 1). */
static void test_horizontal(void **state)
{
    imoabc_grid_t g = unit_grid(5, 3);
    imoabc_trace_t tr;
    (void)state;
    label_costs(&g);
    finalize_plain(&g);
    assert_int_equal(imoabc_segment_trace(&g, P(0.5, 1.5), P(3.5, 1.5), &tr), IMOABC_OK);
    assert_false(tr.collides);
    assert_int_equal(tr.cells, 4);
    close_to(tr.cost, lc(&g, 0, 1) + lc(&g, 1, 1) + lc(&g, 2, 1) + lc(&g, 3, 1), 1e-12);
    assert_int_equal(tr.first_cell, 1 * 5 + 0);
    assert_int_equal(tr.last_cell, 1 * 5 + 3);
    /* Reversed: same cells, same cost. */
    assert_int_equal(imoabc_segment_trace(&g, P(3.5, 1.5), P(0.5, 1.5), &tr), IMOABC_OK);
    assert_int_equal(tr.cells, 4);
    assert_int_equal(tr.first_cell, 1 * 5 + 3);
}

/* A diagonal through a grid vertex crosses (0,0), (1,1), (2,2) only; the
 * side cells at the vertex are touched, not crossed. */
static void test_diagonal_through_vertex(void **state)
{
    imoabc_grid_t g = unit_grid(3, 3);
    imoabc_trace_t tr;
    (void)state;
    label_costs(&g);
    finalize_plain(&g);
    assert_int_equal(imoabc_segment_trace(&g, P(0.5, 0.5), P(2.5, 2.5), &tr), IMOABC_OK);
    assert_false(tr.collides);
    assert_int_equal(tr.cells, 3);
    close_to(tr.cost, lc(&g, 0, 0) + lc(&g, 1, 1) + lc(&g, 2, 2), 1e-12);
    /* Now block a side cell: the touched vertex makes it a collision. */
    assert_int_equal(imoabc_grid_set_cell(&g, 1, 0, 1.0f, 1), IMOABC_OK);
    finalize_plain(&g);
    assert_int_equal(imoabc_segment_trace(&g, P(0.5, 0.5), P(2.5, 2.5), &tr), IMOABC_OK);
    assert_true(tr.collides);
    assert_false(imoabc_segment_free(&g, P(2.5, 2.5), P(0.5, 0.5)));
}

/* Two diagonal blocked cells leave no gap: slipping between them collides. */
static void test_no_slip_between_diagonals(void **state)
{
    imoabc_grid_t g = unit_grid(2, 2);
    (void)state;
    assert_int_equal(imoabc_grid_set_cell(&g, 1, 0, 1.0f, 1), IMOABC_OK);
    assert_int_equal(imoabc_grid_set_cell(&g, 0, 1, 1.0f, 1), IMOABC_OK);
    finalize_plain(&g);
    assert_false(imoabc_segment_free(&g, P(0.5, 0.5), P(1.5, 1.5)));
    /* Passing a hair beside the vertex still touches within eps. */
    assert_false(imoabc_segment_free(&g, P(0.5, 0.5 + 1e-9), P(1.5, 1.5 + 1e-9)));
    /* A segment staying inside the free cell is fine. */
    assert_true(imoabc_segment_free(&g, P(0.2, 0.2), P(0.8, 0.8)));
}

/* Along the grid line y = 1 the segment crosses no interior: it pays the
 * worse of the two rows it separates. */
static void test_along_edge(void **state)
{
    imoabc_grid_t g = unit_grid(4, 2);
    imoabc_trace_t tr;
    int x;
    double want = 0.0;
    (void)state;
    for (x = 0; x < 4; ++x) {
        assert_int_equal(imoabc_grid_set_cell(&g, x, 0, x % 2 ? 0.4f : 0.1f, 0), IMOABC_OK);
        assert_int_equal(imoabc_grid_set_cell(&g, x, 1, x % 2 ? 0.2f : 0.3f, 0), IMOABC_OK);
    }
    finalize_plain(&g);
    for (x = 0; x < 4; ++x) {
        double a = g.cost[x], b = g.cost[4 + x];
        want += a > b ? a : b;
    }
    assert_int_equal(imoabc_segment_trace(&g, P(0.0, 1.0), P(4.0, 1.0), &tr), IMOABC_OK);
    assert_false(tr.collides);
    close_to(tr.cost, want, 1e-12);
    /* Along the map's own border there is only one side. */
    assert_int_equal(imoabc_segment_trace(&g, P(0.0, 0.0), P(4.0, 0.0), &tr), IMOABC_OK);
    close_to(tr.cost, g.cost[0] + g.cost[1] + g.cost[2] + g.cost[3], 1e-12);
    /* A blocked cell below the line makes the edge-running segment collide. */
    assert_int_equal(imoabc_grid_set_cell(&g, 2, 0, 1.0f, 1), IMOABC_OK);
    finalize_plain(&g);
    assert_false(imoabc_segment_free(&g, P(0.0, 1.0), P(4.0, 1.0)));
}

static void test_outside_and_degenerate(void **state)
{
    imoabc_grid_t g = unit_grid(3, 3);
    imoabc_trace_t tr;
    (void)state;
    finalize_plain(&g);
    assert_false(imoabc_segment_free(&g, P(0.5, 0.5), P(3.5, 0.5)));
    assert_false(imoabc_segment_free(&g, P(-0.1, 0.5), P(1.5, 0.5)));
    /* The closed map rectangle: its border is inside. */
    assert_true(imoabc_segment_free(&g, P(0.0, 0.0), P(3.0, 3.0)));
    assert_true(imoabc_segment_free(&g, P(1.5, 1.5), P(1.5, 1.5)));
    assert_int_equal(imoabc_segment_trace(&g, P(NAN, 0), P(1, 1), &tr), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_segment_trace(NULL, P(0, 0), P(1, 1), &tr), IMOABC_ERR_INVAL);
    g.finalized = 0;
    assert_int_equal(imoabc_segment_trace(&g, P(0, 0), P(1, 1), &tr), IMOABC_ERR_INVAL);
}

/* The joint's cell counts once: S -> (2.5, 0.5) -> T crosses
 * (0,0) (1,0) (2,0) then (2,0) (2,1) (2,2); safety is five cells. */
static void test_joint_rule(void **state)
{
    imoabc_grid_t g = unit_grid(3, 3);
    imoabc_path_t p;
    (void)state;
    label_costs(&g);
    finalize_plain(&g);
    p.count = 3;
    p.pt[0] = P(0.5, 0.5);
    p.pt[1] = P(2.5, 0.5);
    p.pt[2] = P(2.5, 2.5);
    assert_int_equal(imoabc_path_evaluate(&g, &p), IMOABC_OK);
    close_to(p.obj.length, 4.0, 1e-12);
    close_to(p.obj.safety, lc(&g, 0, 0) + lc(&g, 1, 0) + lc(&g, 2, 0) + lc(&g, 2, 1) + lc(&g, 2, 2),
             1e-12);
    /* The same from the segments' summaries. */
    {
        imoabc_seg_summary_t sums[IMOABC_MAX_PATH_POINTS - 1];
        imoabc_path_t q = p;
        assert_int_equal(imoabc_path_evaluate_summed(&g, &q, NULL, sums), IMOABC_OK);
        assert_int_equal(sums[0].first_cell, 0);
        assert_int_equal(sums[0].last_cell, 2);
        assert_int_equal(sums[1].first_cell, 2); /* the joint's cell, counted once */
        assert_int_equal(sums[1].last_cell, 8);
        close_to(sums[1].first_cost, lc(&g, 2, 0), 0.0);
        q.obj.safety = -1.0;
        imoabc_path_objectives(&q, sums);
        assert_true(q.obj.safety == p.obj.safety && q.obj.length == p.obj.length);
    }
    /* A joint on a cell edge separates two different cells: no discount. */
    p.pt[1] = P(2.0, 0.5);
    p.pt[2] = P(2.0, 0.5 + 1e-3);
    p.count = 2;
    assert_int_equal(imoabc_path_evaluate(&g, &p), IMOABC_OK);
    close_to(p.obj.safety, lc(&g, 0, 0) + lc(&g, 1, 0), 1e-12);
}

static void test_evaluate_errors(void **state)
{
    imoabc_grid_t g = unit_grid(3, 3);
    imoabc_path_t p;
    (void)state;
    assert_int_equal(imoabc_grid_set_cell(&g, 1, 1, 1.0f, 1), IMOABC_OK);
    finalize_plain(&g);
    p.count = 1;
    p.pt[0] = P(0.5, 0.5);
    assert_int_equal(imoabc_path_evaluate(&g, &p), IMOABC_ERR_INVAL);
    p.count = IMOABC_MAX_PATH_POINTS + 1;
    assert_int_equal(imoabc_path_evaluate(&g, &p), IMOABC_ERR_INVAL);
    p.count = 2;
    p.pt[1] = P(2.5, 2.5);
    p.obj.length = -1.0;
    assert_int_equal(imoabc_path_evaluate(&g, &p), IMOABC_ERR_COLLISION);
    close_to(p.obj.length, -1.0, 0.0); /* untouched on error */
    p.pt[1] = P(NAN, 2.5);
    assert_int_equal(imoabc_path_evaluate(&g, &p), IMOABC_ERR_INVAL);
    {
        /* A colliding or bad segment has no summary, and leaves *out alone. */
        imoabc_seg_summary_t s, sums[IMOABC_MAX_PATH_POINTS - 1];
        s.cost = 7.0;
        s.first_cell = 99;
        assert_int_equal(imoabc_segment_summary(&g, P(0.5, 0.5), P(2.5, 2.5), NULL, &s), 0);
        assert_int_equal(imoabc_segment_summary(&g, P(0.5, 0.5), P(NAN, 2.5), NULL, &s), 0);
        assert_int_equal(imoabc_segment_summary(&g, P(0.5, 0.5), P(0.5, 2.5), NULL, NULL), 0);
        assert_true(s.cost == 7.0 && s.first_cell == 99);
        assert_int_equal(imoabc_segment_summary(&g, P(0.5, 0.5), P(0.5, 2.5), NULL, &s), 1);
        assert_int_equal(s.first_cell, 0);
        assert_int_equal(s.last_cell, 6);
        p.pt[1] = P(0.5, 2.5);
        assert_int_equal(imoabc_path_evaluate_summed(&g, &p, NULL, NULL), IMOABC_ERR_INVAL);
        p.pt[1] = P(2.5, 2.5);
        assert_int_equal(imoabc_path_evaluate_summed(&g, &p, NULL, sums), IMOABC_ERR_COLLISION);
    }
    assert_int_equal(imoabc_segcache_init(NULL, entries, 64), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_segcache_init(NULL, entries, 63), IMOABC_ERR_INVAL);
}

/* 1 when the segment passes within margin (cells) of a grid vertex; the
 * sampling checker cannot resolve such tiny corner clips. */
static int near_vertex(imoabc_point_t a, imoabc_point_t b, double margin)
{
    double len = hypot(b.x - a.x, b.y - a.y);
    int n = (int)ceil(len * 4096.0) + 1, i;
    for (i = 0; i <= n; ++i) {
        double t = (double)i / n, x = a.x + t * (b.x - a.x), y = a.y + t * (b.y - a.y);
        if (fabs(x - floor(x + 0.5)) < margin && fabs(y - floor(y + 0.5)) < margin) {
            return 1;
        }
    }
    return 0;
}

static int near_line(imoabc_point_t p, double margin)
{
    return fabs(p.x - floor(p.x + 0.5)) < margin || fabs(p.y - floor(p.y + 0.5)) < margin;
}

/* Random grids and segments against the independent dense-sampling checker:
 * the library never calls free what the checker sees touching an obstacle,
 * and its cost equals the checker's brute-force sum. */
static void test_against_checker(void **state)
{
    imoabc_grid_t g = unit_grid(16, 12);
    imoabc_inflation_t inf;
    imoabc_rng_t rng;
    imoabc_segcache_t cache;
    int trial, free_count = 0, agree = 0, compared = 0, collided_hits = 0;
    (void)state;
    imoabc_rng_seed(&rng, 42, 3);
    imoabc_inflation_default(&inf);
    assert_int_equal(imoabc_segcache_init(&cache, entries, 64), IMOABC_OK);
    for (trial = 0; trial < 40; ++trial) {
        int k, s;
        imoabc_grid_clear(&g);
        for (k = 0; k < 12; ++k) {
            assert_int_equal(imoabc_grid_set_cell(&g, (int32_t)imoabc_rng_below(&rng, 16),
                                                  (int32_t)imoabc_rng_below(&rng, 12), 1.0f, 1),
                             IMOABC_OK);
        }
        assert_int_equal(imoabc_grid_finalize(&g, &inf), IMOABC_OK);
        assert_int_equal(imoabc_segcache_init(&cache, entries, 64), IMOABC_OK);
        for (s = 0; s < 60; ++s) {
            imoabc_path_t p, q;
            int lib, chk;
            p.count = 2 + (int32_t)imoabc_rng_below(&rng, 3);
            for (k = 0; k < p.count; ++k) {
                /* Some points snapped to cell edges to exercise degenerate cases. */
                double x = imoabc_rng_uniform(&rng) * 16.0, y = imoabc_rng_uniform(&rng) * 12.0;
                if (imoabc_rng_below(&rng, 4) == 0) {
                    x = floor(x);
                }
                p.pt[k] = P(x, y);
            }
            lib = imoabc_path_evaluate(&g, &p) == IMOABC_OK;
            chk = checker_path_free(&g, &p);
            if (lib) {
                ++free_count;
                assert_true(chk); /* conservative: never less strict */
                q = p;
                assert_int_equal(imoabc_path_evaluate_cached(&g, &q, &cache), IMOABC_OK);
                assert_true(q.obj.safety == p.obj.safety); /* bit-equal */
                assert_int_equal(imoabc_path_evaluate_cached(&g, &q, &cache), IMOABC_OK);
                assert_true(q.obj.safety == p.obj.safety);
                close_to(p.obj.length, imoabc_path_length(&p), 0.0);
                {
                    /* Summaries, through the cache or not, give the same. */
                    imoabc_seg_summary_t sums[IMOABC_MAX_PATH_POINTS - 1], one;
                    assert_int_equal(imoabc_path_evaluate_summed(&g, &q, &cache, sums),
                                     IMOABC_OK);
                    assert_true(q.obj.safety == p.obj.safety);
                    for (k = 0; k + 1 < p.count; ++k) {
                        assert_int_equal(
                            imoabc_segment_summary(&g, p.pt[k], p.pt[k + 1], NULL, &one), 1);
                        assert_true(one.cost == sums[k].cost &&
                                    one.first_cost == sums[k].first_cost &&
                                    one.first_cell == sums[k].first_cell &&
                                    one.last_cell == sums[k].last_cell);
                    }
                    q.obj.safety = -1.0;
                    imoabc_path_objectives(&q, sums);
                    assert_true(q.obj.safety == p.obj.safety && q.obj.length == p.obj.length);
                }
                {
                    int ok = 1;
                    for (k = 0; k + 1 < p.count; ++k) {
                        if (near_vertex(p.pt[k], p.pt[k + 1], 0.01)) {
                            ok = 0;
                        }
                        /* Points within 1/100 cell of a grid line leave
                         * slivers below the checker's sampling step. */
                        if (near_line(p.pt[k], 0.01) || near_line(p.pt[k + 1], 0.01)) {
                            ok = 0;
                        }
                        /* Axis-parallel segments on grid lines follow the
                         * edge rule, which the checker does not model. */
                        if (p.pt[k].x == p.pt[k + 1].x && p.pt[k].x == floor(p.pt[k].x)) {
                            ok = 0;
                        }
                    }
                    if (ok) {
                        ++compared;
                        close_to(p.obj.safety, checker_path_safety(&g, &p), 1e-9);
                    }
                }
            }
            for (k = 0; k + 1 < p.count; ++k) {
                /* Every segment's verdict, asked twice through the cache
                 * (the second time a hit, collided or free), is the walk's. */
                imoabc_trace_t tr;
                int64_t hits;
                assert_int_equal(imoabc_segment_trace(&g, p.pt[k], p.pt[k + 1], &tr), IMOABC_OK);
                assert_int_equal(imoabc_segment_free_cached(&g, p.pt[k], p.pt[k + 1], &cache),
                                 !tr.collides);
                hits = cache.hits;
                assert_int_equal(imoabc_segment_free_cached(&g, p.pt[k], p.pt[k + 1], &cache),
                                 !tr.collides);
                assert_true(cache.hits == hits + 1); /* a collided segment is kept too */
                collided_hits += tr.collides;
            }
            if (!lib) {
                q = p;
                assert_int_equal(imoabc_path_evaluate_cached(&g, &q, &cache),
                                 IMOABC_ERR_COLLISION);
                assert_int_equal(imoabc_path_evaluate_cached(&g, &q, &cache),
                                 IMOABC_ERR_COLLISION);
            }
            agree += lib == chk;
        }
    }
    assert_true(collided_hits > 100);
    /* Enough cases were exercised, and the checker rarely sees a touch the
     * library misses in the other direction (only eps-scale grazes). */
    assert_true(free_count > 200);
    assert_true(compared > 150);
    assert_true(agree > 40 * 60 * 95 / 100);
    assert_true(cache.hits > 0);
}

/* The clearance march proves a segment free a disc at a time, from the
 * float clearance of the cells it passes. On a 256 x 256 map with one
 * blocked cell, (0, 0), a disc about cell (k, k) reaches (k - 1) sqrt 2 to
 * the blocked cell's corner; the float's rounding up (up to 1e-5 of a cell
 * here) used to let it reach past the corner, and a segment from (k, k)
 * that ended just inside the blocked cell was called free. For every k,
 * the segment to where that disc would reach along the diagonal must
 * collide whenever its end lies inside the blocked cell, and
 * segment_free must agree with the cell walk. Both ends are also tried
 * the other way round, and the segment a tolerance long at the corner. */
static void test_march_keeps_float_rounding(void **state)
{
    static unsigned char big[1 << 22];
    imoabc_grid_t g;
    imoabc_inflation_t none;
    imoabc_trace_t tr;
    int32_t k, inside = 0;

    (void)state;
    assert_true(imoabc_grid_size(256, 256) <= sizeof big);
    assert_int_equal(imoabc_grid_init(&g, 256, 256, 1.0, 0.0, 0.0, big, sizeof big), IMOABC_OK);
    assert_int_equal(imoabc_grid_set_cell(&g, 0, 0, 1.0f, 1), IMOABC_OK);
    imoabc_inflation_default(&none);
    none.count = 0;
    assert_int_equal(imoabc_grid_finalize(&g, &none), IMOABC_OK);
    for (k = 2; k < 256; ++k) {
        double r = (double)g.clearance[k * 256 + k] - 1.41421356237309515 - g.margin;
        double s = r * (1.0 - 1e-15) / sqrt(2.0);
        imoabc_point_t a = P((double)k, (double)k), b = P((double)k - s, (double)k - s);
        assert_int_equal(imoabc_segment_trace(&g, a, b, &tr), IMOABC_OK);
        assert_int_equal(imoabc_segment_free(&g, a, b), !tr.collides);
        if (b.x < 1.0) {
            inside += 1;
            assert_int_equal(tr.collides, 1);
            assert_int_equal(imoabc_segment_free(&g, a, b), 0);
            assert_int_equal(imoabc_segment_free(&g, b, a), 0);
        }
    }
    assert_true(inside > 0);
    /* Shorter than the tolerance, ending on the blocked cell's corner
     * region: it touches what its end touches, either way round. */
    assert_int_equal(imoabc_segment_free(&g, P(1.0000012, 1.0000012), P(1.0000005, 1.0000005)), 0);
    assert_int_equal(imoabc_segment_free(&g, P(1.0000005, 1.0000005), P(1.0000012, 1.0000012)), 0);
}

/* A robot of radius 0.5 cell (no whole cells, margin 0.5): a segment may
 * pass an obstacle at 0.6 but not at 0.4; radius 1.5 also blocks the ring of
 * cells round the obstacle. */
static void test_robot_margin(void **state)
{
    imoabc_grid_t g = unit_grid(9, 9);
    imoabc_inflation_t inf;
    (void)state;
    imoabc_inflation_default(&inf);
    assert_int_equal(imoabc_grid_set_cell(&g, 4, 4, 1.0f, 1), IMOABC_OK);
    assert_int_equal(imoabc_grid_set_robot_radius(&g, 0.5), IMOABC_OK);
    assert_int_equal(imoabc_grid_finalize(&g, &inf), IMOABC_OK);
    assert_false(imoabc_segment_free(&g, P(0.5, 3.6), P(8.5, 3.6)));
    assert_true(imoabc_segment_free(&g, P(0.5, 3.4), P(8.5, 3.4)));
    assert_false(imoabc_segment_free(&g, P(5.4, 0.5), P(5.4, 8.5)));
    assert_true(imoabc_segment_free(&g, P(5.6, 0.5), P(5.6, 8.5)));
    /* Past the corner (5, 5) at 0.45 along the diagonal: too close. */
    assert_false(imoabc_segment_free(&g, P(5.0 + 0.45 * 0.70710678118654752 - 2.0, 5.0 + 0.45 * 0.70710678118654752 + 2.0),
                                     P(5.0 + 0.45 * 0.70710678118654752 + 2.0, 5.0 + 0.45 * 0.70710678118654752 - 2.0)));
    assert_true(imoabc_segment_free(&g, P(5.0 + 0.55 * 0.70710678118654752 - 2.0, 5.0 + 0.55 * 0.70710678118654752 + 2.0),
                                    P(5.0 + 0.55 * 0.70710678118654752 + 2.0, 5.0 + 0.55 * 0.70710678118654752 - 2.0)));
    assert_false(imoabc_grid_point_free(&g, P(3.7, 4.5)));
    assert_true(imoabc_grid_point_free(&g, P(3.4, 4.5)));
    /* 1.5 cells: the eight neighbours are robot cells, then 0.5 margin. */
    assert_int_equal(imoabc_grid_set_robot_radius(&g, 1.5), IMOABC_OK);
    assert_int_equal(imoabc_grid_finalize(&g, &inf), IMOABC_OK);
    assert_int_equal(g.blocked[3 * 9 + 3], IMOABC_CELL_ROBOT);
    assert_int_equal(g.blocked[4 * 9 + 4], IMOABC_CELL_OBSTACLE);
    assert_int_equal(g.blocked[2 * 9 + 4], IMOABC_CELL_FREE);
    /* The map's edge is a wall for the robot: its outermost ring of cells
     * is blocked too, so the segments start 1.5 from the edge. */
    assert_false(imoabc_segment_free(&g, P(1.5, 2.6), P(7.5, 2.6)));
    assert_true(imoabc_segment_free(&g, P(1.5, 2.4), P(7.5, 2.4)));
    assert_false(imoabc_segment_free(&g, P(0.5, 2.4), P(8.5, 2.4)));
    /* Back to a point robot: the ring is free again. */
    assert_int_equal(imoabc_grid_set_robot_radius(&g, 0.0), IMOABC_OK);
    assert_int_equal(imoabc_grid_finalize(&g, &inf), IMOABC_OK);
    assert_int_equal(g.blocked[3 * 9 + 3], IMOABC_CELL_FREE);
    assert_true(imoabc_segment_free(&g, P(0.5, 3.6), P(8.5, 3.6)));
}

static void test_dominance(void **state)
{
    imoabc_objectives_t a = {1.0, 2.0}, b = {1.0, 3.0}, c = {0.5, 4.0};
    (void)state;
    assert_true(imoabc_dominates(&a, &b));
    assert_false(imoabc_dominates(&b, &a));
    assert_false(imoabc_dominates(&a, &a));
    assert_false(imoabc_dominates(&a, &c));
    assert_false(imoabc_dominates(&c, &a));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_horizontal),
        cmocka_unit_test(test_diagonal_through_vertex),
        cmocka_unit_test(test_no_slip_between_diagonals),
        cmocka_unit_test(test_along_edge),
        cmocka_unit_test(test_outside_and_degenerate),
        cmocka_unit_test(test_joint_rule),
        cmocka_unit_test(test_evaluate_errors),
        cmocka_unit_test(test_against_checker),
        cmocka_unit_test(test_robot_margin),
        cmocka_unit_test(test_march_keeps_float_rounding),
        cmocka_unit_test(test_dominance),
    };
    return cmocka_run_group_tests_name("path", tests, NULL, NULL);
}
