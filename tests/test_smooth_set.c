/*
 * test_smooth_set.c - a Pareto set evaluated on its curves and filtered again
 * (imoabc_smooth_set, imoabc_pareto_filter in imoabc/smooth.h), against
 * expectations computed here:
 *   - the filter against a brute-force one written out from the rule (a
 *     member goes when another dominates it or equals it and comes first;
 *     the rest by length, safety, index), on seeded random sets with ties;
 *   - a hand-worked set of two paths where the smoothed one comes to
 *     dominate the other, whose corner must be kept;
 *   - R = 0 gives the planner's result back bit for bit;
 *   - on the planner's fronts of Map1-4 at R = 10 and 25: every curve's
 *     length is the sum of its sample gaps, every member left is dominated
 *     by no curve of the set, every member dropped by one, no heap used.
 */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "imoabc/imoabc.h"
#include "imoabc/mapio.h"
#include "imoabc/smooth.h"

#include "support/heapcount.h"
#include "support/point.h"

#define PI 3.14159265358979323846
#define POOL 400000
#define SET_CAP IMOABC_MAX_ARCHIVE

static unsigned char gridbuf[1 << 22];
static imoabc_sample_t pool[POOL];
static imoabc_curve_t curves[SET_CAP];
static int32_t order[SET_CAP];
static imoabc_objectives_t objs[SET_CAP];
static imoabc_seg_entry_t entries[1 << 12];

static void near(double a, double b, double tol)
{
    if (fabs(a - b) > tol) {
        fail_msg("%.15g != %.15g (tolerance %g)", a, b, tol);
    }
}

/* ---- the filter against brute force ---------------------------------- */

/* 1 when b is worse than or equal to a in both and worse in one. */
static int brute_dominates(imoabc_objectives_t a, imoabc_objectives_t b)
{
    int no_worse = !(a.length > b.length) && !(a.safety > b.safety);
    int better = a.length < b.length || a.safety < b.safety;
    return no_worse && better;
}

static uint64_t g_rng = 0x2545f4914f6cdd1dull;

static int32_t rnd(int32_t n)
{
    g_rng ^= g_rng << 13;
    g_rng ^= g_rng >> 7;
    g_rng ^= g_rng << 17;
    return (int32_t)(g_rng % (uint64_t)n);
}

static void test_filter_brute_force(void **state)
{
    imoabc_objectives_t o[40];
    int32_t ord[40], kept, trial;
    (void)state;

    for (trial = 0; trial < 2000; ++trial) {
        int32_t n = rnd(40), i, j, expect = 0, last = -1;
        int alive[40];
        /* Few distinct values: many ties and exact duplicates. */
        for (i = 0; i < n; ++i) {
            o[i].length = 100.0 + (double)rnd(12);
            o[i].safety = (double)rnd(9) * 0.5;
        }
        assert_int_equal(imoabc_pareto_filter(o, n, ord, &kept), IMOABC_OK);
        for (i = 0; i < n; ++i) {
            alive[i] = 1;
            for (j = 0; j < n; ++j) {
                if (j != i && (brute_dominates(o[j], o[i]) ||
                               (j < i && o[j].length == o[i].length &&
                                o[j].safety == o[i].safety))) {
                    alive[i] = 0;
                }
            }
            expect += alive[i];
        }
        assert_int_equal(kept, expect);
        /* The survivors, each once, lengths rising and safeties falling
         * strictly (ties are impossible among them). */
        for (i = 0; i < kept; ++i) {
            assert_true(ord[i] >= 0 && ord[i] < n && alive[ord[i]]);
            alive[ord[i]] = 0;
            if (last >= 0) {
                assert_true(o[ord[i]].length > o[last].length);
                assert_true(o[ord[i]].safety < o[last].safety);
            }
            last = ord[i];
        }
    }
    /* Errors; an empty set is none. */
    o[0].length = 1.0;
    o[0].safety = NAN;
    assert_int_equal(imoabc_pareto_filter(o, 1, ord, &kept), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_pareto_filter(NULL, 1, ord, &kept), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_pareto_filter(o, -1, ord, &kept), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_pareto_filter(o, 0, ord, &kept), IMOABC_OK);
    assert_int_equal(kept, 0);
}

/* ---- a hand-worked set -------------------------------------------------- */

/* The three-point path a -> v -> b. */
static imoabc_path_t corner_path(imoabc_point_t a, imoabc_point_t v, imoabc_point_t b)
{
    imoabc_path_t p;

    memset(&p, 0, sizeof p);
    p.count = 3;
    p.pt[0] = a;
    p.pt[1] = v;
    p.pt[2] = b;
    return p;
}

/* 500 x 500 units of 10-unit cells, one blocked cell [110, 120] x [280, 290].
 * From (100, 100) to (300, 300):
 *   B over (105, 295): 2 sqrt(5^2 + 195^2) = 390.13 long, passing 5 units
 *     from the cell, so through its inflation layers (safety > 0). Its
 *     corner cannot be blended: the bisector runs through the cell's corner
 *     (110, 290), 7.07 from the vertex, and the smallest blend (R = 20,
 *     half deflection h = 43.53 deg) reaches 20 (1 / cos h - 1) = 7.57 in.
 *   A over (300, 100): 400 long, far from the cell, safety 0.
 * As polylines B is shorter, A safer: both on the front. Smoothed (default
 * caps): A's right angle takes r = R cos 45 / (1 - cos 45) = 48.28,
 * tangent 48.28 from the corner, in m = ceil(r (pi / 2) / (R / 4)) = 16
 * pieces, so A is 2 (200 - 48.28) + 16 * 2 r sin(pi / 64) = 379.5 long and
 * still costs 0: it dominates B, which keeps its corner and its 390.13. */
static void test_hand_worked_set(void **state)
{
    imoabc_path_t paths[2];
    imoabc_grid_t g;
    imoabc_inflation_t inf;
    imoabc_smooth_config_t cfg;
    imoabc_curve_set_t set;
    double r = 20.0 * cos(PI / 4) / (1.0 - cos(PI / 4)), len_b = 2.0 * sqrt(25.0 + 195.0 * 195.0);
    int64_t bound;
    (void)state;

    assert_int_equal(imoabc_grid_init(&g, 50, 50, 10.0, 0.0, 0.0, gridbuf, sizeof gridbuf),
                     IMOABC_OK);
    assert_int_equal(imoabc_grid_add_rect(&g, 110, 280, 120, 290), IMOABC_OK);
    imoabc_inflation_default(&inf);
    assert_int_equal(imoabc_grid_finalize(&g, &inf), IMOABC_OK);
    paths[0] = corner_path(P(100, 100), P(105, 295), P(300, 300));
    paths[1] = corner_path(P(100, 100), P(300, 100), P(300, 300));
    assert_int_equal(imoabc_path_evaluate(&g, &paths[0]), IMOABC_OK);
    assert_int_equal(imoabc_path_evaluate(&g, &paths[1]), IMOABC_OK);
    near(paths[0].obj.length, len_b, 1e-9);
    assert_true(paths[0].obj.safety > 0.0);
    assert_true(paths[1].obj.length == 400.0 && paths[1].obj.safety == 0.0);

    imoabc_smooth_config_default(&cfg);
    cfg.min_radius = 20.0;
    assert_int_equal(imoabc_curve_set_init(&set, curves, order, objs, SET_CAP, pool, POOL),
                     IMOABC_OK);
    assert_int_equal(imoabc_smooth_set(&g, &cfg, paths, 2, NULL, &set), IMOABC_OK);
    assert_int_equal(set.count, 2);
    /* B: its corner kept, its objectives the polyline's. */
    assert_int_equal(curves[0].kept, 1);
    assert_int_equal(curves[0].blends, 0);
    assert_int_equal(curves[0].count, 3);
    assert_true(curves[0].obj.length == paths[0].obj.length);
    assert_true(curves[0].obj.safety == paths[0].obj.safety);
    /* A: one blend of 16 pieces (m + 3 samples), length by hand. */
    assert_int_equal(curves[1].blends, 1);
    assert_int_equal(curves[1].count, 16 + 3);
    near(curves[1].min_radius_used, r, 1e-9);
    near(curves[1].obj.length, 2.0 * (200.0 - r) + 16.0 * 2.0 * r * sin(PI / 64.0), 1e-9);
    assert_true(curves[1].obj.safety == 0.0);
    assert_true(curves[1].obj.length < len_b);
    /* So A alone is left. */
    assert_int_equal(set.kept, 1);
    assert_int_equal(order[0], 1);
    assert_true(objs[0].length == curves[1].obj.length && objs[0].safety == 0.0);
    assert_int_equal(set.blends, 1);
    assert_int_equal(set.corners_kept, 0);
    /* The pool holds both curves back to back. */
    assert_int_equal(set.used, 3 + 19);
    assert_true(curves[0].sample == pool && curves[1].sample == pool + 3);
    assert_int_equal(imoabc_smooth_set_bound(&g, &cfg, paths, 2, &bound), IMOABC_OK);
    assert_true(bound >= set.used);

    /* A pool too small, a set too small, bad input, a colliding path. */
    assert_int_equal(imoabc_curve_set_init(&set, curves, order, objs, SET_CAP, pool, 10),
                     IMOABC_OK);
    assert_int_equal(imoabc_smooth_set(&g, &cfg, paths, 2, NULL, &set), IMOABC_ERR_CAPACITY);
    assert_int_equal(set.count, 1);
    assert_int_equal(set.kept, 0);
    assert_int_equal(imoabc_curve_set_init(&set, curves, order, objs, 1, pool, POOL), IMOABC_OK);
    assert_int_equal(imoabc_smooth_set(&g, &cfg, paths, 2, NULL, &set), IMOABC_ERR_CAPACITY);
    assert_int_equal(imoabc_curve_set_init(&set, curves, order, objs, 0, pool, POOL),
                     IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_curve_set_init(&set, curves, order, NULL, 2, pool, POOL),
                     IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_curve_set_init(&set, curves, order, objs, SET_CAP, pool, POOL),
                     IMOABC_OK);
    assert_int_equal(imoabc_smooth_set(&g, &cfg, paths, 0, NULL, &set), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_smooth_set(&g, &cfg, NULL, 2, NULL, &set), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_smooth_set(&g, &cfg, paths, 2, NULL, NULL), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_smooth_set_bound(&g, &cfg, paths, 0, &bound), IMOABC_ERR_INVAL);
    paths[1].pt[1].x = 115.0; /* through the cell */
    paths[1].pt[1].y = 285.0;
    assert_int_equal(imoabc_smooth_set(&g, &cfg, paths, 2, NULL, &set), IMOABC_ERR_COLLISION);
    assert_int_equal(set.count, 1);
    assert_int_equal(set.kept, 0);
}

/* ---- the planner's fronts ------------------------------------------------ */

typedef struct {
    imoabc_map_info_t info;
    imoabc_grid_t grid;
    unsigned char *buf;
} world_t;

static void load_world(world_t *w, const char *file)
{
    imoabc_map_error_t err;
    size_t n;

    memset(w, 0, sizeof *w);
    assert_int_equal(imoabc_map_probe(file, &w->info, &err), IMOABC_OK);
    n = imoabc_grid_size(w->info.width, w->info.height);
    w->buf = malloc(n);
    assert_non_null(w->buf);
    assert_int_equal(imoabc_grid_init(&w->grid, w->info.width, w->info.height,
                                      w->info.resolution, w->info.origin_x, w->info.origin_y,
                                      w->buf, n),
                     IMOABC_OK);
    assert_int_equal(imoabc_map_load(file, &w->info, &w->grid, &err), IMOABC_OK);
}

/* Check a smoothed set against its input, from the curves' samples. */
static int32_t check_set(const imoabc_curve_set_t *set, const imoabc_path_t *paths,
                         int32_t count)
{
    int32_t i, j, k;
    int left[SET_CAP];

    assert_int_equal(set->count, count);
    for (i = 0; i < count; ++i) {
        const imoabc_curve_t *c = &set->curve[i];
        double len = 0.0;
        left[i] = 0;
        assert_true(c->sample[0].x == paths[i].pt[0].x && c->sample[0].y == paths[i].pt[0].y);
        for (k = 0; k + 1 < c->count; ++k) {
            len += hypot(c->sample[k + 1].x - c->sample[k].x, c->sample[k + 1].y - c->sample[k].y);
        }
        near(c->obj.length, len, 1e-9 * len);
    }
    for (k = 0; k < set->kept; ++k) {
        left[set->order[k]] = 1;
        assert_true(set->obj[k].length == set->curve[set->order[k]].obj.length);
        assert_true(set->obj[k].safety == set->curve[set->order[k]].obj.safety);
        if (k > 0) {
            assert_true(set->obj[k].length > set->obj[k - 1].length);
        }
    }
    for (i = 0; i < count; ++i) {
        int beaten = 0;
        for (j = 0; j < count; ++j) {
            beaten |= j != i && brute_dominates(set->curve[j].obj, set->curve[i].obj);
        }
        if (left[i]) {
            assert_false(beaten);
        } else {
            int same = 0;
            for (j = 0; j < i; ++j) {
                same |= set->curve[j].obj.length == set->curve[i].obj.length &&
                        set->curve[j].obj.safety == set->curve[i].obj.safety;
            }
            assert_true(beaten || same);
        }
    }
    return count - set->kept;
}

static void test_planner_fronts(void **state)
{
    static const char *const maps[] = {"maps/map1.map", "maps/map2.map", "maps/map3.map",
                                       "maps/map4.map"};
    static const double radii[] = {0.0, 10.0, 25.0};
    static imoabc_abc_t pl;
    int32_t dropped[3] = {0, 0, 0}, members = 0;
    int m, ri;
    (void)state;

    for (m = 0; m < 4; ++m) {
        world_t w;
        imoabc_abc_config_t cfg;
        imoabc_result_t res;
        imoabc_segcache_t cache;
        void *buf;
        size_t n;

        load_world(&w, maps[m]);
        imoabc_abc_config_default(&cfg);
        cfg.seed = 1;
        cfg.has_nadir = w.info.has_nadir;
        cfg.nadir = w.info.nadir;
        n = imoabc_abc_size(&cfg);
        buf = malloc(n);
        assert_non_null(buf);
        assert_int_equal(imoabc_abc_init(&pl, &cfg, &w.grid, w.info.start, w.info.goal, buf, n),
                         IMOABC_OK);
        assert_int_equal(imoabc_abc_run(&pl), IMOABC_OK);
        assert_int_equal(imoabc_abc_result(&pl, &res), IMOABC_OK);
        members += res.count;
        for (ri = 0; ri < 3; ++ri) {
            imoabc_smooth_config_t sc;
            imoabc_curve_set_t set;
            int64_t bound;
            int32_t k;
            imoabc_smooth_config_default(&sc);
            sc.min_radius = radii[ri];
            assert_int_equal(imoabc_segcache_init(&cache, entries, 1u << 12), IMOABC_OK);
            assert_int_equal(imoabc_smooth_set_bound(&w.grid, &sc, res.paths, res.count, &bound),
                             IMOABC_OK);
            assert_true(bound <= POOL);
            assert_int_equal(
                imoabc_curve_set_init(&set, curves, order, objs, SET_CAP, pool, POOL),
                IMOABC_OK);
            heapcount_enabled = 1;
            assert_int_equal(imoabc_smooth_set(&w.grid, &sc, res.paths, res.count, &cache, &set),
                             IMOABC_OK);
            heapcount_enabled = 0;
            assert_true(set.used <= bound);
            dropped[ri] += check_set(&set, res.paths, res.count);
            if (radii[ri] == 0.0) {
                /* The polylines: the result as it was, bit for bit. */
                assert_int_equal(set.kept, res.count);
                for (k = 0; k < res.count; ++k) {
                    assert_int_equal(order[k], k);
                    assert_true(objs[k].length == res.paths[k].obj.length);
                    assert_true(objs[k].safety == res.paths[k].obj.safety);
                }
                assert_int_equal(set.blends, 0);
            } else {
                assert_true(set.blends > 0);
            }
        }
        free(buf);
        free(w.buf);
    }
    assert_int_equal(heapcount_calls, 0);
    print_message("Map1-4, seed 1: %d members; dropped after smoothing: R 0: %d, R 10: %d, "
                  "R 25: %d\n",
                  (int)members, (int)dropped[0], (int)dropped[1], (int)dropped[2]);
    assert_int_equal(dropped[0], 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_filter_brute_force),
        cmocka_unit_test(test_hand_worked_set),
        cmocka_unit_test(test_planner_fronts),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
