/* test_rrt_index.c - the RRT's nearest-neighbour index against a brute-force
 * scan: same nearest distance for every query, whatever the tree's shape. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>

#include "core/operators/rrt_index.h"
#include "imoabc/rng.h"

#define NODES 600

static imoabc_rrt_node_t nodes[NODES];
static int32_t bins[IMOABC_RRT_BUCKETS * IMOABC_RRT_BUCKETS];

static double brute_nearest(int32_t count, imoabc_point_t q)
{
    double best = -1.0;
    int32_t i;

    for (i = 0; i < count; ++i) {
        double dx = nodes[i].x - q.x, dy = nodes[i].y - q.y;
        double dd = dx * dx + dy * dy;
        if (best < 0.0 || dd < best) {
            best = dd;
        }
    }
    return best;
}

/* After every insertion, queries from all over the map (and just outside
 * it) must find a node at the brute-force distance. */
static void check_growth(double x0, double y0, double w, double h, double cx, double cy,
                         double spread, uint64_t seed)
{
    imoabc_rrt_index_t ix;
    imoabc_rng_t rng;
    int32_t n, k;

    imoabc_rng_seed(&rng, seed, 7u);
    imoabc_rrt_index_init(&ix, bins, x0, y0, w, h);
    for (n = 0; n < NODES; ++n) {
        /* A cluster round (cx, cy) that spreads as the tree grows, as a
         * tree grown from a root does. */
        double r = spread * (double)(n + 1) / (double)NODES;
        double px = cx + (imoabc_rng_uniform(&rng) * 2.0 - 1.0) * r;
        double py = cy + (imoabc_rng_uniform(&rng) * 2.0 - 1.0) * r;
        nodes[n].x = px < x0 ? x0 : (px > x0 + w ? x0 + w : px);
        nodes[n].y = py < y0 ? y0 : (py > y0 + h ? y0 + h : py);
        nodes[n].parent = n - 1;
        imoabc_rrt_index_add(&ix, nodes, n);
        for (k = 0; k < 8; ++k) {
            imoabc_point_t q;
            double d2 = -1.0;
            int32_t bi;
            q.x = x0 - 0.05 * w + imoabc_rng_uniform(&rng) * 1.1 * w;
            q.y = y0 - 0.05 * h + imoabc_rng_uniform(&rng) * 1.1 * h;
            bi = imoabc_rrt_index_nearest(&ix, nodes, n + 1, q, &d2);
            assert_true(bi >= 0 && bi <= n);
            assert_true(d2 == brute_nearest(n + 1, q));
            {
                double dx = nodes[bi].x - q.x, dy = nodes[bi].y - q.y;
                assert_true(dx * dx + dy * dy == d2);
            }
        }
    }
}

static void test_cluster_in_a_corner(void **state)
{
    (void)state;
    check_growth(0.0, 0.0, 500.0, 500.0, 20.0, 250.0, 480.0, 1u);
}

static void test_cluster_in_the_middle(void **state)
{
    (void)state;
    check_growth(0.0, 0.0, 500.0, 500.0, 250.0, 400.0, 120.0, 2u);
}

static void test_offset_origin_and_wide_map(void **state)
{
    (void)state;
    check_growth(-30.0, 12.5, 800.0, 200.0, 100.0, 60.0, 600.0, 3u);
}

/* Points on bin edges and exactly on the map's far edges. */
static void test_bin_edges(void **state)
{
    imoabc_rrt_index_t ix;
    int32_t i, n = 0, x, y;
    double bw = 100.0 / (double)IMOABC_RRT_BUCKETS;

    (void)state;
    imoabc_rrt_index_init(&ix, bins, 0.0, 0.0, 100.0, 100.0);
    for (i = 0; i <= IMOABC_RRT_BUCKETS; i += 4) {
        nodes[n].x = (double)i * bw;
        nodes[n].y = 100.0 - (double)i * bw;
        nodes[n].parent = -1;
        imoabc_rrt_index_add(&ix, nodes, n);
        ++n;
    }
    for (i = 0; i < 40; ++i, ++n) {
        nodes[n].x = 100.0;
        nodes[n].y = (double)i * 2.5;
        nodes[n].parent = -1;
        imoabc_rrt_index_add(&ix, nodes, n);
    }
    for (y = 0; y <= 40; ++y) {
        for (x = 0; x <= 40; ++x) {
            imoabc_point_t q;
            double d2;
            q.x = (double)x * 2.5;
            q.y = (double)y * 2.5;
            (void)imoabc_rrt_index_nearest(&ix, nodes, n, q, &d2);
            assert_true(d2 == brute_nearest(n, q));
        }
    }
}

/* A hand-worked case: the nearest node is one bin across from the query's
 * bin edge while a farther one shares the query's bin. */
static void test_neighbour_bin_beats_own_bin(void **state)
{
    imoabc_rrt_index_t ix;
    imoabc_point_t q;
    double d2;
    int32_t i, bi;
    double bw = 160.0 / (double)IMOABC_RRT_BUCKETS; /* 10 units */

    (void)state;
    imoabc_rrt_index_init(&ix, bins, 0.0, 0.0, 160.0, 160.0);
    /* Filler far away, so the search uses the bins, not a linear scan. */
    for (i = 0; i < 100; ++i) {
        nodes[i].x = 150.0 + 0.05 * (double)i;
        nodes[i].y = 150.0;
        nodes[i].parent = -1;
        imoabc_rrt_index_add(&ix, nodes, i);
    }
    nodes[100].x = 5.0 * bw + 9.0; /* own bin (5, 5), 8.9 from q */
    nodes[100].y = 5.0 * bw + 5.0;
    nodes[101].x = 5.0 * bw - 0.5; /* bin (4, 5), 0.6 from q */
    nodes[101].y = 5.0 * bw + 5.0;
    for (i = 100; i < 102; ++i) {
        nodes[i].parent = -1;
        imoabc_rrt_index_add(&ix, nodes, i);
    }
    q.x = 5.0 * bw + 0.1;
    q.y = 5.0 * bw + 5.0;
    bi = imoabc_rrt_index_nearest(&ix, nodes, 102, q, &d2);
    assert_int_equal(bi, 101);
    assert_true(d2 == 0.6 * 0.6 || (d2 > 0.359999 && d2 < 0.360001));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_cluster_in_a_corner),
        cmocka_unit_test(test_cluster_in_the_middle),
        cmocka_unit_test(test_offset_origin_and_wide_map),
        cmocka_unit_test(test_bin_edges),
        cmocka_unit_test(test_neighbour_bin_beats_own_bin),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
