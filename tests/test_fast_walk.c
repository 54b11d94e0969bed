/*
 * test_fast_walk.c - the fast walk gives the exact cell walk's answer, bit
 * for bit, or declines; and it answers for the segments it is meant for.
 *
 * The reference is imoabc_segment_trace_exact, the cell walk alone, which
 * test_path.c checks against hand-worked cases and a dense-sampling checker.
 */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <string.h>

#include "core/world/fast_walk.h"
#include "core/internal.h"
#include "imoabc/grid.h"
#include "imoabc/path.h"
#include "imoabc/rng.h"
#include "support/point.h"

static unsigned char buf[1 << 20];

/* How the segments of one kind fared. */
typedef struct {
    int32_t tried;    /* segments with both ends on the map */
    int32_t answered; /* ... that the fast walk answered */
    int32_t collided; /* ... of those, colliding ones */
} tally_t;

/* A w x h grid of cells of size res whose corner is at (ox, oy): random
 * blocked cells (about one in eight, in small clusters), random occupancy
 * elsewhere, the default inflation layers, and a robot of radius robot. */
static imoabc_grid_t random_grid(int32_t w, int32_t h, double res, double ox, double oy,
                                 double robot, uint64_t seed)
{
    imoabc_grid_t g;
    imoabc_inflation_t inf;
    imoabc_rng_t rng;
    int32_t x, y, k;

    imoabc_rng_seed(&rng, seed, 7u);
    assert_int_equal(imoabc_grid_init(&g, w, h, res, ox, oy, buf, sizeof buf), IMOABC_OK);
    for (y = 0; y < h; ++y) {
        for (x = 0; x < w; ++x) {
            float occ = imoabc_rng_uniform(&rng) < 0.3 ? (float)imoabc_rng_uniform(&rng) : 0.0f;
            assert_int_equal(imoabc_grid_set_cell(&g, x, y, occ, 0), IMOABC_OK);
        }
    }
    for (k = 0; k < w * h / 32; ++k) {
        int32_t bx = (int32_t)imoabc_rng_below(&rng, (uint32_t)(w - 1));
        int32_t by = (int32_t)imoabc_rng_below(&rng, (uint32_t)(h - 1));
        assert_int_equal(imoabc_grid_set_cell(&g, bx, by, 1.0f, 1), IMOABC_OK);
        if (imoabc_rng_uniform(&rng) < 0.5) {
            assert_int_equal(imoabc_grid_set_cell(&g, bx + 1, by + 1, 1.0f, 1), IMOABC_OK);
        }
    }
    assert_int_equal(imoabc_grid_set_robot_radius(&g, robot), IMOABC_OK);
    imoabc_inflation_default(&inf);
    assert_int_equal(imoabc_grid_finalize(&g, &inf), IMOABC_OK);
    return g;
}

static imoabc_point_t world_of(const imoabc_grid_t *g, double gx, double gy)
{
    return P(g->origin_x + gx * g->resolution, g->origin_y + gy * g->resolution);
}

/* The fast walk's answer for segment a-b (world units), when it gives one,
 * and imoabc_segment_trace's must be the cell walk's, bit for bit. */
static void check_walks(const imoabc_grid_t *g, imoabc_point_t a, imoabc_point_t b,
                        const imoabc_trace_t *exact, tally_t *t)
{
    imoabc_trace_t fast, traced;
    double inv = g->inv_resolution;

    assert_int_equal(imoabc_segment_trace(g, a, b, &traced), IMOABC_OK);
    assert_int_equal(traced.collides, exact->collides);
    assert_true(traced.cost == exact->cost);
    assert_true(traced.first_cost == exact->first_cost);
    assert_int_equal(traced.cells, exact->cells);
    assert_int_equal(traced.first_cell, exact->first_cell);
    assert_int_equal(traced.last_cell, exact->last_cell);
    if (!imoabc_grid_holds(g, a.x, a.y) || !imoabc_grid_holds(g, b.x, b.y)) {
        return;
    }
    t->tried += 1;
    memset(&fast, 0, sizeof fast);
    fast.first_cell = -1;
    fast.last_cell = -1;
    if (!imoabc_fast_walk(g, (a.x - g->origin_x) * inv, (a.y - g->origin_y) * inv,
                          (b.x - g->origin_x) * inv, (b.y - g->origin_y) * inv, &fast)) {
        return;
    }
    t->answered += 1;
    t->collided += fast.collides;
    if (fast.collides != exact->collides) {
        fail_msg("(%.17g, %.17g)-(%.17g, %.17g): fast walk says %s, cell walk %s", a.x, a.y,
                 b.x, b.y, fast.collides ? "collides" : "free",
                 exact->collides ? "collides" : "free");
    }
    if (!exact->collides) {
        assert_true(fast.cost == exact->cost);
        assert_true(fast.first_cost == exact->first_cost);
        assert_int_equal(fast.cells, exact->cells);
        assert_int_equal(fast.first_cell, exact->first_cell);
        assert_int_equal(fast.last_cell, exact->last_cell);
    }
}

/* check_walks, and segment_free and the point test agree with the cell
 * walk too. */
static void check_segment(const imoabc_grid_t *g, imoabc_point_t a, imoabc_point_t b,
                          tally_t *t)
{
    imoabc_trace_t exact;

    assert_int_equal(imoabc_segment_trace_exact(g, a, b, &exact), IMOABC_OK);
    assert_int_equal(imoabc_segment_free(g, a, b), !exact.collides);
    /* Both walks test a segment's ends by the point rule (the local search
     * relies on it, and tests no drawn point on its own). */
    if (imoabc_grid_holds(g, a.x, a.y) && imoabc_grid_holds(g, b.x, b.y) &&
        (!imoabc_grid_point_free(g, a) || !imoabc_grid_point_free(g, b))) {
        assert_int_equal(exact.collides, 1);
    }
    check_walks(g, a, b, &exact, t);
}

/* A grid coordinate in [0, n]: uniform (kind 0), on a grid line (1), or a
 * hair from one (2). */
static double coord(imoabc_rng_t *rng, int32_t n, int32_t kind)
{
    double v = imoabc_rng_uniform(rng) * (double)n;
    double hair = (imoabc_rng_uniform(rng) < 0.5 ? -1.0 : 1.0) *
                  pow(10.0, -4.0 - 4.0 * imoabc_rng_uniform(rng));

    if (kind == 1) {
        return floor(v); /* a grid line (a corner when both are) */
    }
    if (kind == 2) {
        v = floor(v) + hair;
        return v < 0.0 ? -v : (v > (double)n ? 2.0 * (double)n - v : v);
    }
    return v;
}

/* Segments of every kind on grid g: uniform ends; ends on grid lines or
 * corners; ends a hair from grid lines; segments through a grid corner, exactly or
 * by a hair; nearly axis-parallel ones; short ones; each `per_kind` times. */
static void sweep(const imoabc_grid_t *g, uint64_t seed, int32_t per_kind, tally_t *by_kind)
{
    imoabc_rng_t rng;
    int32_t i, kind;

    imoabc_rng_seed(&rng, seed, 11u);
    for (kind = 0; kind < 6; ++kind) {
        for (i = 0; i < per_kind; ++i) {
            double ax, ay, bx, by;
            if (kind <= 2) {
                /* The start of this kind on one axis or both (on a line,
                 * or at a corner); the end too, or uniform. */
                int32_t end_kind = imoabc_rng_uniform(&rng) < 0.5 ? kind : 0;
                int32_t both = imoabc_rng_uniform(&rng) < 0.5;
                ax = coord(&rng, g->width, kind);
                ay = coord(&rng, g->height, both ? kind : 0);
                bx = coord(&rng, g->width, both ? end_kind : 0);
                by = coord(&rng, g->height, end_kind);
            } else if (kind == 3) {
                /* Through corner (vx, vy), or a hair beside it. */
                double vx = floor(imoabc_rng_uniform(&rng) * (double)(g->width - 2)) + 1.0;
                double vy = floor(imoabc_rng_uniform(&rng) * (double)(g->height - 2)) + 1.0;
                double th = 2.0 * IMOABC_PI * imoabc_rng_uniform(&rng);
                double u = 0.2 + 3.0 * imoabc_rng_uniform(&rng);
                double w = 0.2 + 3.0 * imoabc_rng_uniform(&rng);
                double off = imoabc_rng_uniform(&rng) < 0.5 ? 0.0 : coord(&rng, 1, 2) * 0.5;
                ax = vx - u * cos(th) + off;
                ay = vy - u * sin(th);
                bx = vx + w * cos(th) + off;
                by = vy + w * sin(th);
            } else if (kind == 4) {
                /* Nearly parallel to an axis: a drift of up to 1/32 of a
                 * cell across it, either side of the fast walk's bound. */
                double drift = (imoabc_rng_uniform(&rng) - 0.5) / 16.0;
                ax = coord(&rng, g->width, 0);
                ay = coord(&rng, g->height, 0);
                if (imoabc_rng_uniform(&rng) < 0.5) {
                    bx = coord(&rng, g->width, 0);
                    by = ay + drift;
                } else {
                    bx = ax + drift;
                    by = coord(&rng, g->height, 0);
                }
            } else {
                /* Short: within a cell or two. */
                ax = coord(&rng, g->width, 0);
                ay = coord(&rng, g->height, 0);
                bx = ax + 2.0 * (imoabc_rng_uniform(&rng) - 0.5);
                by = ay + 2.0 * (imoabc_rng_uniform(&rng) - 0.5);
            }
            check_segment(g, world_of(g, ax, ay), world_of(g, bx, by), &by_kind[kind]);
        }
    }
}

/* A point robot on a grid of unit cells, and on cells of 0.5 map units
 * offset from the origin: the walks agree on every kind, and the fast walk
 * answers nearly every segment it is meant for. */
static void test_agrees_point_robot(void **state)
{
    static const double res[2] = {1.0, 0.5};
    int32_t r;

    (void)state;
    for (r = 0; r < 2; ++r) {
        imoabc_grid_t g = random_grid(40, 30, res[r], r == 0 ? 0.0 : -3.25, r == 0 ? 0.0 : 2.5,
                                      0.0, 5u + (uint64_t)r);
        tally_t t[6];
        memset(t, 0, sizeof t);
        sweep(&g, 100u + (uint64_t)r, 4000, t);
        /* Uniform ends and ends on grid lines: the fast walk's own cases. */
        assert_true(t[0].answered >= t[0].tried * 9 / 10);
        assert_true(t[1].answered >= t[1].tried / 2);
        assert_true(t[0].collided > 0 && t[0].collided < t[0].answered);
        assert_true(t[1].collided > 0 && t[1].collided < t[1].answered);
        /* Short segments are diagonal too, mostly; a drift across an axis
         * of 1/64 of a cell or more is within the fast walk's range. */
        assert_true(t[5].answered >= t[5].tried / 2);
        assert_true(t[4].answered > 0 && t[4].answered < t[4].tried);
    }
}

/* A robot radius of whole cells keeps the margin at the tolerance: the
 * fast walk still answers, and agrees, beside the configuration-space cells
 * and the map's edge, which is a wall for such a robot. */
static void test_agrees_whole_cell_robot(void **state)
{
    imoabc_grid_t g = random_grid(36, 36, 1.0, 0.0, 0.0, 2.0, 9u);
    tally_t t[6];

    (void)state;
    assert_true(g.margin <= IMOABC_TOUCH_EPS);
    memset(t, 0, sizeof t);
    sweep(&g, 200u, 4000, t);
    assert_true(t[0].answered >= t[0].tried * 9 / 10);
    assert_true(t[1].collided > 0);
}

/* Far from the origin the map's bounds keep a rounding slack that is a
 * fair part of a cell (imoabc_grid_holds): an end may lie just past the far
 * edge, where the cell walk clamps it to the edge cells. The fast walk
 * must decline such ends rather than step off the map (it used to, and
 * read past the grid's arrays). Ends are drawn over the bounds with their
 * slack, and on them exactly. */
static void test_far_origin(void **state)
{
    static const struct {
        int32_t w, h;
        double res, ox, oy, robot;
    } maps[3] = {
        {16, 16, 1e-3, 1e7, 1e7, 0.0},
        {64, 64, 1.0, 1e10, -1e10, 1e-7},
        {32, 32, 1e-3, 1e12, 1e12, 0.0},
    };
    imoabc_rng_t rng;
    int32_t m, i;

    (void)state;
    imoabc_rng_seed(&rng, 17u, 3u);
    for (m = 0; m < 3; ++m) {
        imoabc_grid_t g = random_grid(maps[m].w, maps[m].h, maps[m].res, maps[m].ox, maps[m].oy,
                                      maps[m].robot, 21u + (uint64_t)m);
        tally_t t;
        memset(&t, 0, sizeof t);
        for (i = 0; i < 20000; ++i) {
            double e[4];
            imoabc_point_t a, b;
            imoabc_trace_t exact;
            int32_t j;
            for (j = 0; j < 4; ++j) {
                double lo = j % 2 == 0 ? g.x_lo : g.y_lo, hi = j % 2 == 0 ? g.x_hi : g.y_hi;
                double u = imoabc_rng_uniform(&rng);
                e[j] = u < 0.2 ? hi : (u < 0.3 ? lo : lo + (hi - lo) * imoabc_rng_uniform(&rng));
            }
            a = P(e[0], e[1]);
            b = P(e[2], e[3]);
            assert_int_equal(imoabc_segment_trace_exact(&g, a, b, &exact), IMOABC_OK);
            check_walks(&g, a, b, &exact, &t);
        }
        assert_true(t.answered > 0);
    }
}

/* A robot radius with a fraction of a cell widens the margin: the touch
 * test then looks past the visited cells, so the fast walk declines, and
 * the trace is the cell walk's. */
static void test_declines_wide_margin(void **state)
{
    imoabc_grid_t g = random_grid(30, 30, 1.0, 0.0, 0.0, 1.5, 13u);
    tally_t t[6];
    int32_t k;

    (void)state;
    assert_true(g.margin > IMOABC_TOUCH_EPS);
    memset(t, 0, sizeof t);
    sweep(&g, 300u, 500, t);
    for (k = 0; k < 6; ++k) {
        assert_int_equal(t[k].answered, 0);
    }
}

/* A trace as the cell walk starts one. */
static imoabc_trace_t fresh_trace(void)
{
    imoabc_trace_t tr;
    memset(&tr, 0, sizeof tr);
    tr.first_cell = -1;
    tr.last_cell = -1;
    return tr;
}

/* The fast walk answers segment (ax, ay)-(bx, by) (grid units) as free,
 * crossing this many cells at this cost, with this first cell (and its
 * cost) and last cell. */
static void expect_free(const imoabc_grid_t *g, double ax, double ay, double bx, double by,
                        int32_t cells, double cost, int32_t first, double first_cost,
                        int32_t last)
{
    imoabc_trace_t tr = fresh_trace();
    assert_int_equal(imoabc_fast_walk(g, ax, ay, bx, by, &tr), 1);
    assert_int_equal(tr.collides, 0);
    assert_int_equal(tr.cells, cells);
    assert_true(tr.cost == cost);
    assert_int_equal(tr.first_cell, first);
    assert_true(tr.first_cost == first_cost);
    assert_int_equal(tr.last_cell, last);
}

/* The fast walk answers the segment as colliding (answer 1), or declines
 * it (0). */
static void expect_answer(const imoabc_grid_t *g, double ax, double ay, double bx, double by,
                          int32_t answer)
{
    imoabc_trace_t tr = fresh_trace();
    assert_int_equal(imoabc_fast_walk(g, ax, ay, bx, by, &tr), answer);
    if (answer) {
        assert_int_equal(tr.collides, 1);
    }
}

/* Hand-worked cases on a 4 x 4 grid of unit cells, costs labelled by
 * cell. */
static void test_hand_cases(void **state)
{
    imoabc_grid_t g;
    imoabc_inflation_t none;
    imoabc_trace_t tr;
    int32_t x, y;

    (void)state;
    assert_int_equal(imoabc_grid_init(&g, 4, 4, 1.0, 0.0, 0.0, buf, sizeof buf), IMOABC_OK);
    for (y = 0; y < 4; ++y) {
        for (x = 0; x < 4; ++x) {
            float c = (float)(0.0625 * (double)(4 * y + x + 1)); /* exact in float */
            assert_int_equal(imoabc_grid_set_cell(&g, x, y, c, 0), IMOABC_OK);
        }
    }
    /* Two blocked cells meeting at the corner (1, 1): (1, 0) and (0, 1). */
    assert_int_equal(imoabc_grid_set_cell(&g, 1, 0, 1.0f, 1), IMOABC_OK);
    assert_int_equal(imoabc_grid_set_cell(&g, 0, 1, 1.0f, 1), IMOABC_OK);
    imoabc_inflation_default(&none);
    none.count = 0;
    assert_int_equal(imoabc_grid_finalize(&g, &none), IMOABC_OK);

    /* Between the two diagonal blocks, exactly through their shared corner:
     * the crossings tie, so the fast walk declines; the cell walk finds the
     * touch. */
    expect_answer(&g, 0.5, 0.5, 1.5, 1.5, 0);
    assert_int_equal(imoabc_segment_trace(&g, P(0.5, 0.5), P(1.5, 1.5), &tr), IMOABC_OK);
    assert_int_equal(tr.collides, 1);

    /* From the corner (1, 1) itself, away from the blocks: the corner
     * touches them, so the segment collides, by the fast walk too; so does
     * one from (1, 1.5), on the line x = 1 beside the block (0, 1). */
    expect_answer(&g, 1.0, 1.0, 2.5, 3.5, 1);
    expect_answer(&g, 1.0, 1.5, 3.5, 3.25, 1);

    /* From the free corner (2, 2) to (3.5, 2.75): cells (2, 2) and (3, 2)
     * (the line x = 3 is crossed at y = 2.5), costs 11/16 and 12/16. */
    expect_free(&g, 2.0, 2.0, 3.5, 2.75, 2, 0.6875 + 0.75, 10, 0.6875, 11);

    /* Down and left from (3.5, 3.25) to the corner (2, 2): cells (3, 3),
     * (3, 2) (y = 3 at x = 3.3), (2, 2) (x = 3 at y = 2.83); the corner is
     * free of blocks. */
    expect_free(&g, 3.5, 3.25, 2.0, 2.0, 3, 1.0 + 0.75 + 0.6875, 15, 1.0, 10);

    /* From (2, 2.5), on the line x = 2 between free cells, to (3.5, 3.1):
     * cells (2, 2), (3, 2) (x = 3 at y = 2.9), (3, 3) (y = 3 at x = 3.25). */
    expect_free(&g, 2.0, 2.5, 3.5, 3.1, 3, 0.6875 + 0.75 + 1.0, 10, 0.6875, 15);

    /* Axis-parallel, and an end a hair from a line: declined. */
    expect_answer(&g, 2.5, 2.5, 3.5, 2.5, 0);
    expect_answer(&g, 2.0000001, 2.5, 3.5, 3.25, 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_agrees_point_robot),
        cmocka_unit_test(test_agrees_whole_cell_robot),
        cmocka_unit_test(test_declines_wide_margin),
        cmocka_unit_test(test_far_origin),
        cmocka_unit_test(test_hand_cases),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
