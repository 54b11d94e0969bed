/* test_operators.c - the operators' random draws, against their expected
 * distributions (bounds of about seven standard deviations: a fixed seed
 * makes the test deterministic, the width keeps it honest). */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>

#include "core/operators/operators.h"

#define DRAWS 40000

/* Uniform on the disc: inside it, a quarter of the points within half the
 * radius (area), a quarter in each quadrant, centred. A sampler uniform in
 * the radius would put half of them within r / 2. */
static void test_disc_is_uniform(void **state)
{
    imoabc_rng_t rng;
    imoabc_point_t c;
    const double r = 3.0;
    int32_t i, inner = 0, quad[4] = {0, 0, 0, 0};
    double sx = 0.0, sy = 0.0;

    (void)state;
    imoabc_rng_seed(&rng, 42u, 1u);
    c.x = 10.0;
    c.y = -5.0;
    for (i = 0; i < DRAWS; ++i) {
        imoabc_point_t q = imoabc_draw_in_disc(&rng, c, r);
        double dx = q.x - c.x, dy = q.y - c.y;
        double d = sqrt(dx * dx + dy * dy);
        assert_true(d <= r * (1.0 + 1e-12));
        inner += d < 0.5 * r;
        quad[(dx >= 0.0 ? 1 : 0) + (dy >= 0.0 ? 2 : 0)] += 1;
        sx += dx;
        sy += dy;
    }
    assert_true(fabs((double)inner / DRAWS - 0.25) < 0.015);
    for (i = 0; i < 4; ++i) {
        assert_true(fabs((double)quad[i] / DRAWS - 0.25) < 0.015);
    }
    /* The mean of one coordinate has sd r / (2 sqrt(N)) = 0.0075. */
    assert_true(fabs(sx / DRAWS) < 0.05 && fabs(sy / DRAWS) < 0.05);
}

static void test_disc_of_radius_zero(void **state)
{
    imoabc_rng_t rng;
    imoabc_point_t c, q;

    (void)state;
    imoabc_rng_seed(&rng, 1u, 1u);
    c.x = 2.5;
    c.y = 7.0;
    q = imoabc_draw_in_disc(&rng, c, 0.0);
    assert_true(q.x == c.x && q.y == c.y);
}

/* ---- segment summaries --------------------------------------------------
 * The operators that change a path keep the summaries of its segments. The
 * expectations are computed independently of that bookkeeping: every
 * segment of the result is traced again, and the path is evaluated from
 * scratch. */

static unsigned char gridbuf[1 << 20];
static imoabc_seg_entry_t entries[256];

/* 200 x 200 units, 10 a cell, with a scatter of 4 x 4-cell blocks. */
static imoabc_grid_t blocks_world(void)
{
    imoabc_grid_t g;
    imoabc_inflation_t inf;
    assert_int_equal(imoabc_grid_init(&g, 20, 20, 10.0, 0.0, 0.0, gridbuf, sizeof gridbuf),
                     IMOABC_OK);
    assert_int_equal(imoabc_grid_add_rect(&g, 40, 40, 80, 80), IMOABC_OK);
    assert_int_equal(imoabc_grid_add_rect(&g, 120, 30, 160, 70), IMOABC_OK);
    assert_int_equal(imoabc_grid_add_rect(&g, 60, 120, 100, 160), IMOABC_OK);
    assert_int_equal(imoabc_grid_add_rect(&g, 130, 120, 150, 180), IMOABC_OK);
    imoabc_inflation_default(&inf);
    assert_int_equal(imoabc_grid_finalize(&g, &inf), IMOABC_OK);
    return g;
}

static imoabc_ops_t ops_on(const imoabc_grid_t *g, imoabc_rng_t *rng, imoabc_segcache_t *cache)
{
    imoabc_ops_t o;
    o.grid = g;
    o.rng = rng;
    o.start.x = 10.0;
    o.start.y = 10.0;
    o.goal.x = 190.0;
    o.goal.y = 190.0;
    o.world_w = 200.0;
    o.world_h = 200.0;
    o.x0 = 0.0;
    o.y0 = 0.0;
    o.cache = cache;
    return o;
}

/* Operators on g drawing from rng, seeded with seed, through a cleared cache. */
static imoabc_ops_t seeded_ops(const imoabc_grid_t *g, imoabc_rng_t *rng, imoabc_segcache_t *cache,
                               uint64_t seed)
{
    assert_int_equal(imoabc_segcache_init(cache, entries, 256), IMOABC_OK);
    imoabc_rng_seed(rng, seed, 1u);
    return ops_on(g, rng, cache);
}

/* Summaries for every segment a path can have. */
typedef imoabc_seg_summary_t sums_t[IMOABC_MAX_PATH_POINTS - 1];

/* Every summary equals a fresh trace of its segment, and the objectives
 * from the summaries equal a full evaluation, bit for bit. */
static void assert_summaries_match(const imoabc_grid_t *g, const imoabc_path_t *p,
                                   const imoabc_seg_summary_t *sums)
{
    imoabc_path_t q = *p, r = *p;
    int32_t k;

    for (k = 0; k + 1 < p->count; ++k) {
        imoabc_trace_t tr;
        assert_int_equal(imoabc_segment_trace(g, p->pt[k], p->pt[k + 1], &tr), IMOABC_OK);
        assert_false(tr.collides);
        assert_true(sums[k].cost == tr.cost);
        assert_true(sums[k].first_cost == tr.first_cost);
        assert_int_equal(sums[k].first_cell, tr.first_cell);
        assert_int_equal(sums[k].last_cell, tr.last_cell);
    }
    assert_int_equal(imoabc_path_evaluate(g, &q), IMOABC_OK);
    imoabc_path_objectives(&r, sums);
    assert_true(r.obj.length == q.obj.length);
    assert_true(r.obj.safety == q.obj.safety);
}

static void assert_same_path(const imoabc_path_t *a, const imoabc_path_t *b)
{
    int32_t k;
    assert_int_equal(a->count, b->count);
    for (k = 0; k < a->count; ++k) {
        assert_true(a->pt[k].x == b->pt[k].x && a->pt[k].y == b->pt[k].y);
    }
}

/* An RRT path of the blocks world with its summaries. */
static void rrt_path(const imoabc_ops_t *o, imoabc_path_t *p, imoabc_seg_summary_t *sums)
{
    static imoabc_rrt_node_t nodes[513];
    static imoabc_point_t chain[513];
    static int32_t bins[IMOABC_RRT_BUCKETS * IMOABC_RRT_BUCKETS];
    assert_int_equal(imoabc_op_rrt(o, nodes, chain, bins, 512, 30.0, 0.05, p), IMOABC_OK);
    assert_int_equal(imoabc_path_evaluate_summed(o->grid, p, o->cache, sums), IMOABC_OK);
}

/* Local search, shortening and the fixed move, many rounds on one path:
 * the summaries stay right, and twin generators without summaries (checked
 * through the cache instead) make exactly the same paths. */
static void test_local_operators_keep_summaries(void **state)
{
    imoabc_grid_t g = blocks_world();
    imoabc_rng_t rng, twin;
    imoabc_segcache_t cache;
    imoabc_ops_t o, t;
    imoabc_path_t p, q;
    static sums_t sums;
    int32_t round, moved = 0, shortened = 0;

    (void)state;
    o = seeded_ops(&g, &rng, &cache, 7u);
    rrt_path(&o, &p, sums);
    assert_true(p.count >= 3);
    q = p;
    twin = rng;
    t = ops_on(&g, &twin, &cache);
    for (round = 0; round < 300; ++round) {
        int32_t kind = round % 3, a, b, before = p.count;
        if (kind == 0) {
            a = imoabc_op_vns(&o, &p, sums, 0.5, 8, 0.5);
            b = imoabc_op_vns(&t, &q, NULL, 0.5, 8, 0.5);
        } else if (kind == 1) {
            a = imoabc_op_shorten(&o, &p, sums);
            b = imoabc_op_shorten(&t, &q, NULL);
        } else {
            a = imoabc_op_fixed_move(&o, &p, sums, 30.0, 8);
            b = imoabc_op_fixed_move(&t, &q, NULL, 30.0, 8);
        }
        moved += kind != 1 && a > 0;
        shortened += p.count < before; /* by shortening, alone or in the search */
        assert_int_equal(a, b);
        assert_same_path(&p, &q);
        assert_summaries_match(&g, &p, sums);
        if (round % 25 == 24) {
            /* Shortened down by now: start over from a fresh RRT path. */
            rrt_path(&o, &p, sums);
            q = p;
            twin = rng;
        }
    }
    assert_true(moved > 100);
    assert_true(shortened > 20);
}

/* Rounds of crossing two fresh RRT paths, against a twin crossing without
 * summaries: the same child, and its summaries right. resummed: the
 * crossing with a partner without summaries (an archive member), whose
 * child's summaries are looked up afterwards. */
static void cross_rounds(uint64_t seed, int resummed)
{
    imoabc_grid_t g = blocks_world();
    imoabc_rng_t rng, twin;
    imoabc_segcache_t cache;
    imoabc_ops_t o, t;
    imoabc_path_t a, b, child, twin_child;
    static sums_t as, bs, cs;
    int32_t round, crossed = 0;

    o = seeded_ops(&g, &rng, &cache, seed);
    for (round = 0; round < 60; ++round) {
        int32_t x, y;
        rrt_path(&o, &a, as);
        rrt_path(&o, &b, bs);
        twin = rng;
        t = ops_on(&g, &twin, &cache);
        x = resummed ? imoabc_op_cross_resummed(&o, &a, &b, &child, cs)
                     : imoabc_op_cross(&o, &a, as, &b, bs, &child, cs);
        y = imoabc_op_cross(&t, &a, NULL, &b, NULL, &twin_child, NULL);
        assert_int_equal(x, y);
        if (x) {
            ++crossed;
            assert_same_path(&child, &twin_child);
            assert_summaries_match(&g, &child, cs);
        }
    }
    assert_true(crossed > 30);
}

/* Crossing: the child's summaries are its parents' plus the joint's. */
static void test_cross_keeps_summaries(void **state)
{
    (void)state;
    cross_rounds(11u, 0);
}

/* A parent with a repeated point (a seeded path may have one) loses it in
 * the child, which shifts the child's segments against the parent's: the
 * summaries must still be those of the child. */
static void test_cross_with_repeated_point(void **state)
{
    imoabc_grid_t g = blocks_world();
    imoabc_rng_t rng;
    imoabc_segcache_t cache;
    imoabc_ops_t o;
    imoabc_path_t a, b, child;
    static sums_t as, bs, cs;
    int32_t round, crossed = 0;

    (void)state;
    o = seeded_ops(&g, &rng, &cache, 3u);
    /* a: (10,10) (20,100) (20,100) (40,190) (190,190); b: (10,10) (10,190)
     * (190,190). Cut at a's second (20,100), the child repeats it, and
     * loses it: its segment 1 is the joint, not a's zero-length segment. */
    a.count = 5;
    a.pt[0] = o.start;
    a.pt[1].x = 20.0;
    a.pt[1].y = 100.0;
    a.pt[2] = a.pt[1];
    a.pt[3].x = 40.0;
    a.pt[3].y = 190.0;
    a.pt[4] = o.goal;
    b.count = 3;
    b.pt[0] = o.start;
    b.pt[1].x = 10.0;
    b.pt[1].y = 190.0;
    b.pt[2] = o.goal;
    assert_int_equal(imoabc_path_evaluate_summed(&g, &a, &cache, as), IMOABC_OK);
    assert_int_equal(imoabc_path_evaluate_summed(&g, &b, &cache, bs), IMOABC_OK);
    for (round = 0; round < 40; ++round) {
        if (imoabc_op_cross(&o, &a, as, &b, bs, &child, cs)) {
            assert_summaries_match(&g, &child, cs);
            crossed += 1;
        }
    }
    /* Each round cuts a at one of its three interior points. */
    assert_true(crossed == 40);
}

/* Insertion, deletion and the safe string-pull (IMOABC_IMPROVE_VARLEN),
 * many rounds on one path: the path stays free, its summaries right, its
 * ends fixed; an insertion adds one point and a deletion removes one; the
 * string-pull never makes a path longer or less safe. */
static void test_varlen_operators(void **state)
{
    imoabc_grid_t g = blocks_world();
    imoabc_rng_t rng;
    imoabc_segcache_t cache;
    imoabc_ops_t o;
    imoabc_path_t p;
    static sums_t sums;
    int32_t round, inserted = 0, deleted = 0, pulled = 0;

    (void)state;
    o = seeded_ops(&g, &rng, &cache, 23u);
    rrt_path(&o, &p, sums);
    for (round = 0; round < 600; ++round) {
        int32_t kind = round % 3, before = p.count, r;
        imoabc_path_t old = p;
        assert_int_equal(imoabc_path_evaluate(&g, &old), IMOABC_OK);
        if (kind == 0) {
            r = imoabc_op_insert(&o, &p, sums, 8);
            assert_int_equal(p.count, before + r);
            inserted += r;
        } else if (kind == 1) {
            r = imoabc_op_delete(&o, &p, sums);
            assert_int_equal(p.count, before - r);
            deleted += r;
        } else {
            imoabc_path_t now;
            r = imoabc_op_string_pull(&o, &p, sums);
            assert_int_equal(p.count, before - r);
            now = p;
            assert_int_equal(imoabc_path_evaluate(&g, &now), IMOABC_OK);
            assert_true(now.obj.safety <= old.obj.safety);
            assert_true(now.obj.length <= old.obj.length * (1.0 + 1e-12));
            pulled += r;
        }
        assert_true(p.pt[0].x == o.start.x && p.pt[0].y == o.start.y);
        assert_true(p.pt[p.count - 1].x == o.goal.x && p.pt[p.count - 1].y == o.goal.y);
        assert_summaries_match(&g, &p, sums);
        if (round % 60 == 59) {
            rrt_path(&o, &p, sums);
        }
    }
    assert_true(inserted > 50);
    assert_true(deleted > 20);
    assert_true(pulled > 5);
}

/* Crossing with a partner without summaries (an archive member). */
static void test_cross_resummed(void **state)
{
    (void)state;
    cross_rounds(29u, 1);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_disc_is_uniform),
        cmocka_unit_test(test_disc_of_radius_zero),
        cmocka_unit_test(test_local_operators_keep_summaries),
        cmocka_unit_test(test_cross_keeps_summaries),
        cmocka_unit_test(test_cross_with_repeated_point),
        cmocka_unit_test(test_varlen_operators),
        cmocka_unit_test(test_cross_resummed),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
