/* test_grid.c - rasterization, inflation, distance transform, connectivity. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <stdlib.h>

#include "imoabc/front.h"
#include "imoabc/grid.h"
#include "imoabc/path.h"
#include "imoabc/rng.h"
#include "support/point.h"

static unsigned char buf[1 << 22];

static imoabc_grid_t make(int32_t w, int32_t h, double res)
{
    imoabc_grid_t g;
    assert_int_equal(imoabc_grid_init(&g, w, h, res, 0.0, 0.0, buf, sizeof buf), IMOABC_OK);
    return g;
}

static float occ(const imoabc_grid_t *g, int x, int y)
{
    return g->occupancy[y * g->width + x];
}

static void close_to(double a, double b, double tol)
{
    if (fabs(a - b) > tol) {
        fail_msg("%.9f differs from %.9f by more than %g", a, b, tol);
    }
}

static void test_init_errors(void **state)
{
    imoabc_grid_t g;
    (void)state;
    assert_int_equal(imoabc_grid_size(0, 5), 0);
    assert_int_equal(imoabc_grid_size(IMOABC_MAX_GRID_DIM + 1, 1), 0);
    assert_true(imoabc_grid_size(10, 10) > 0);
    assert_int_equal(imoabc_grid_init(NULL, 5, 5, 1.0, 0, 0, buf, sizeof buf), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_grid_init(&g, 5, 5, 0.0, 0, 0, buf, sizeof buf), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_grid_init(&g, 5, 5, NAN, 0, 0, buf, sizeof buf), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_grid_init(&g, 5, 5, 1.0, INFINITY, 0, buf, sizeof buf),
                     IMOABC_ERR_INVAL);
    /* Sizes whose lengths could overflow, and absurdly small cells. */
    assert_int_equal(imoabc_grid_init(&g, 5, 5, 1e150, 0, 0, buf, sizeof buf), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_grid_init(&g, 5, 5, 1e-12, 0, 0, buf, sizeof buf), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_grid_init(&g, 5, 5, 1.0, 0, -1e13, buf, sizeof buf), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_grid_init(&g, 5, 5, 1e9, -1e12, 1e12, buf, sizeof buf), IMOABC_OK);
    assert_int_equal(imoabc_grid_init(&g, -1, 5, 1.0, 0, 0, buf, sizeof buf), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_grid_init(&g, IMOABC_MAX_GRID_DIM + 1, 5, 1.0, 0, 0, buf, sizeof buf),
                     IMOABC_ERR_CAPACITY);
    assert_int_equal(imoabc_grid_init(&g, 5, 5, 1.0, 0, 0, buf, imoabc_grid_size(5, 5) - 1),
                     IMOABC_ERR_NOMEM);
    /* Any alignment of the caller's buffer works. */
    assert_int_equal(imoabc_grid_init(&g, 5, 5, 1.0, 0, 0, buf + 3, imoabc_grid_size(5, 5)),
                     IMOABC_OK);
}

/* Rectangle (5, 5)-(25, 12) on 10-unit cells, worked by hand:
 * x overlaps: cell 0 -> 5, cell 1 -> 10, cell 2 -> 5; y: row 0 -> 5, row 1 -> 2. */
static void test_rect_coverage(void **state)
{
    imoabc_grid_t g = make(4, 3, 10.0);
    (void)state;
    assert_int_equal(imoabc_grid_add_rect(&g, 25, 12, 5, 5), IMOABC_OK);
    close_to(occ(&g, 0, 0), 0.25, 1e-7);
    close_to(occ(&g, 1, 0), 0.50, 1e-7);
    close_to(occ(&g, 2, 0), 0.25, 1e-7);
    close_to(occ(&g, 0, 1), 0.10, 1e-7);
    close_to(occ(&g, 1, 1), 0.20, 1e-7);
    close_to(occ(&g, 2, 1), 0.10, 1e-7);
    close_to(occ(&g, 3, 0), 0.0, 0.0);
    close_to(occ(&g, 1, 2), 0.0, 0.0);
    assert_int_equal(g.blocked[0], 1);
    assert_int_equal(g.blocked[3], 0);
    assert_int_equal(g.blocked[2 * 4 + 1], 0);
    /* Overlapping obstacles saturate at 1. */
    assert_int_equal(imoabc_grid_add_rect(&g, 0, 0, 40, 30), IMOABC_OK);
    close_to(occ(&g, 1, 0), 1.0, 0.0);
    /* Outside the map or zero area: nothing, no error. */
    assert_int_equal(imoabc_grid_add_rect(&g, 100, 100, 200, 200), IMOABC_OK);
    assert_int_equal(imoabc_grid_add_rect(&g, NAN, 0, 1, 1), IMOABC_ERR_INVAL);
}

/* Triangle x + y <= 20: cell (0,0) fully covered, (1,0) and (0,1) half,
 * (1,1) touched only at its corner, so it stays free. */
static void test_polygon_coverage(void **state)
{
    imoabc_grid_t g = make(3, 3, 10.0);
    imoabc_point_t tri[3] = {{0, 0}, {20, 0}, {0, 20}};
    imoabc_point_t cw[3] = {{0, 0}, {0, 20}, {20, 0}};
    (void)state;
    assert_int_equal(imoabc_grid_add_polygon(&g, tri, 3), IMOABC_OK);
    close_to(occ(&g, 0, 0), 1.0, 1e-6);
    close_to(occ(&g, 1, 0), 0.5, 1e-6);
    close_to(occ(&g, 0, 1), 0.5, 1e-6);
    close_to(occ(&g, 1, 1), 0.0, 0.0);
    assert_int_equal(g.blocked[1 * 3 + 1], 0);
    /* Either winding gives the same coverage. */
    imoabc_grid_clear(&g);
    assert_int_equal(imoabc_grid_add_polygon(&g, cw, 3), IMOABC_OK);
    close_to(occ(&g, 1, 0), 0.5, 1e-6);
}

/* A polygon's coverage must equal a brute-force point count. */
static void test_polygon_brute_force(void **state)
{
    imoabc_grid_t g = make(6, 6, 1.0);
    imoabc_point_t hex[6] = {{1.3, 0.7}, {4.2, 0.9}, {5.6, 2.8}, {4.4, 5.1}, {1.9, 5.4}, {0.4, 3.0}};
    int cx, cy;
    (void)state;
    assert_int_equal(imoabc_grid_add_polygon(&g, hex, 6), IMOABC_OK);
    for (cy = 0; cy < 6; ++cy) {
        for (cx = 0; cx < 6; ++cx) {
            int n = 200, in = 0, i, j, k;
            for (i = 0; i < n; ++i) {
                for (j = 0; j < n; ++j) {
                    double px = cx + (i + 0.5) / n, py = cy + (j + 0.5) / n;
                    int inside = 1;
                    for (k = 0; k < 6; ++k) {
                        imoabc_point_t a = hex[k], b = hex[(k + 1) % 6];
                        if ((b.x - a.x) * (py - a.y) - (b.y - a.y) * (px - a.x) < 0) {
                            inside = 0;
                        }
                    }
                    in += inside;
                }
            }
            /* Midpoint sampling of a straight edge errs by at most one
             * sample row per edge crossing: about 4 / n of the area. */
            close_to(occ(&g, cx, cy), (double)in / (n * n), 4.0 / n);
        }
    }
}

/* A convex polygon of the full 64 vertices whose four tips, at 0, 90, 180
 * and 270 degrees, each cross one edge of the cell holding it: every clip
 * against a cell edge then adds a vertex, 68 in all. The cell's occupancy
 * is the polygon's area less the four tip triangles beyond the edges,
 * worked out from the triangles' own geometry, whichever vertex comes
 * first (the last clipped vertex used to be dropped, by up to 1e-4). */
static void test_polygon_full_clip(void **state)
{
    imoabc_point_t poly[64], rot[64];
    double area = 0.0, tips = 0.0, base = 0.499, tip = 0.5005;
    int32_t i, k;
    (void)state;
    for (i = 0; i < 64; ++i) {
        double a = 2.0 * IMOABC_PI * i / 64.0;
        double r = i % 16 == 0 ? tip : base;
        poly[i] = P(1.5 + r * cos(a), 1.5 + r * sin(a));
    }
    for (i = 0; i < 64; ++i) {
        const imoabc_point_t *p = &poly[i], *q = &poly[(i + 1) % 64];
        area += 0.5 * (p->x * q->y - q->x * p->y);
    }
    {
        /* One tip: apex (tip, 0) from the centre, edges to its neighbours at
         * +-5.625 degrees; the part beyond x = 0.5 is a triangle of height
         * tip - 0.5 whose base is where those edges cross x = 0.5. */
        double nx = base * cos(2.0 * IMOABC_PI / 64.0);
        double ny = base * sin(2.0 * IMOABC_PI / 64.0);
        double t = (tip - 0.5) / (tip - nx);
        tips = 4.0 * 0.5 * (2.0 * t * ny) * (tip - 0.5);
    }
    for (k = 0; k < 64; ++k) {
        imoabc_grid_t g = make(3, 3, 1.0);
        for (i = 0; i < 64; ++i) {
            rot[i] = poly[(i + k) % 64];
        }
        assert_int_equal(imoabc_grid_add_polygon(&g, rot, 64), IMOABC_OK);
        close_to(occ(&g, 1, 1), area - tips, 1e-7); /* occupancy is a float */
    }
}

static void test_polygon_errors(void **state)
{
    imoabc_grid_t g = make(5, 5, 1.0);
    imoabc_point_t concave[4] = {{0, 0}, {4, 0}, {1, 1}, {0, 4}};
    imoabc_point_t star[5] = {{2, 0}, {3.2, 3.6}, {0, 1.4}, {4, 1.4}, {0.8, 3.6}};
    imoabc_point_t flat[3] = {{0, 0}, {1, 1}, {2, 2}};
    imoabc_point_t repeat[4] = {{0, 0}, {1, 0}, {1, 0}, {0, 1}};
    imoabc_point_t nan3[3] = {{0, 0}, {NAN, 0}, {0, 1}};
    imoabc_point_t many[IMOABC_MAX_POLY_VERTICES + 1];
    (void)state;
    assert_int_equal(imoabc_grid_add_polygon(&g, concave, 4), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_grid_add_polygon(&g, star, 5), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_grid_add_polygon(&g, flat, 3), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_grid_add_polygon(&g, repeat, 4), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_grid_add_polygon(&g, nan3, 3), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_grid_add_polygon(&g, flat, 2), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_grid_add_polygon(&g, many, IMOABC_MAX_POLY_VERTICES + 1),
                     IMOABC_ERR_CAPACITY);
}

/* One blocked cell in a 9 x 9 grid: layers 0.7, 0.4, 0.1 at Chebyshev
 * distance 1, 2, 3 and nothing beyond. */
static void test_inflation_layers(void **state)
{
    imoabc_grid_t g = make(9, 9, 1.0);
    imoabc_inflation_t inf;
    static const double want[5] = {1.0, 0.7, 0.4, 0.1, 0.0};
    int x, y;
    (void)state;
    imoabc_inflation_default(&inf);
    assert_int_equal(imoabc_grid_set_cell(&g, 4, 4, 1.0f, 1), IMOABC_OK);
    assert_int_equal(imoabc_grid_finalize(&g, &inf), IMOABC_OK);
    for (y = 0; y < 9; ++y) {
        for (x = 0; x < 9; ++x) {
            int d = abs(x - 4) > abs(y - 4) ? abs(x - 4) : abs(y - 4);
            close_to(g.cost[y * 9 + x], want[d], 1e-6);
            /* Quantised to multiples of 2^-20 (exact sums). */
            close_to(g.cost[y * 9 + x] * 1048576.0, floor(g.cost[y * 9 + x] * 1048576.0 + 0.5),
                     0.0);
        }
    }
    /* A free cell's own occupancy wins when larger than its layer. */
    assert_int_equal(imoabc_grid_set_cell(&g, 0, 0, 0.9f, 0), IMOABC_OK);
    assert_int_equal(imoabc_grid_finalize(&g, &inf), IMOABC_OK);
    close_to(g.cost[0], 0.9, 1e-6);
}

/* imoabc_inflation_span, worked by hand: n = ceil(D / r) layers, layer k
 * 1 - 0.9 k / n. */
static void test_inflation_span(void **state)
{
    imoabc_inflation_t inf, def;
    static const double ten[10] = {0.91, 0.82, 0.73, 0.64, 0.55, 0.46, 0.37, 0.28, 0.19, 0.10};
    static const double six[6] = {0.85, 0.70, 0.55, 0.40, 0.25, 0.10};
    int k;
    (void)state;
    imoabc_inflation_default(&def);
    /* Three cells, whichever way the quotient rounds (0.15 / 0.05 is
     * 2.9999999999999996 in double): the paper's layers, bit for bit. */
    assert_int_equal(imoabc_inflation_span(&inf, 30.0, 10.0), IMOABC_OK);
    assert_memory_equal(&inf, &def, sizeof inf);
    assert_int_equal(imoabc_inflation_span(&inf, 0.15, 0.05), IMOABC_OK);
    assert_memory_equal(&inf, &def, sizeof inf);
    /* Part of a cell counts as a layer: 0.12 m at 5 cm is 3 layers too. */
    assert_int_equal(imoabc_inflation_span(&inf, 0.12, 0.05), IMOABC_OK);
    assert_memory_equal(&inf, &def, sizeof inf);
    assert_int_equal(imoabc_inflation_span(&inf, 0.5, 0.05), IMOABC_OK);
    assert_int_equal(inf.count, 10);
    for (k = 0; k < 10; ++k) {
        close_to(inf.layer_cost[k], ten[k], 1e-7);
    }
    assert_true(inf.layer_cost[10] == 0.0f);
    assert_int_equal(imoabc_inflation_span(&inf, 0.3, 0.05), IMOABC_OK);
    assert_int_equal(inf.count, 6);
    for (k = 0; k < 6; ++k) {
        close_to(inf.layer_cost[k], six[k], 1e-7);
    }
    /* One cell or less: one layer, the outermost value. */
    assert_int_equal(imoabc_inflation_span(&inf, 0.01, 0.05), IMOABC_OK);
    assert_int_equal(inf.count, 1);
    close_to(inf.layer_cost[0], 0.1, 1e-7);
    assert_int_equal(imoabc_inflation_span(&inf, 0.0, 0.05), IMOABC_OK);
    assert_int_equal(inf.count, 0);
    /* 64 layers fit, 65 do not; bad values leave inf untouched. */
    assert_int_equal(imoabc_inflation_span(&inf, 64 * 0.05, 0.05), IMOABC_OK);
    assert_int_equal(inf.count, IMOABC_MAX_INFLATION_LAYERS);
    close_to(inf.layer_cost[63], 0.1, 1e-7);
    inf = def;
    assert_int_equal(imoabc_inflation_span(&inf, 65 * 0.05, 0.05), IMOABC_ERR_CAPACITY);
    assert_int_equal(imoabc_inflation_span(&inf, -0.1, 0.05), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_inflation_span(&inf, NAN, 0.05), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_inflation_span(&inf, INFINITY, 0.05), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_inflation_span(&inf, 0.5, 0.0), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_inflation_span(NULL, 0.5, 0.05), IMOABC_ERR_INVAL);
    assert_memory_equal(&inf, &def, sizeof inf);
}

static void test_inflation_radius(void **state)
{
    imoabc_inflation_t inf;
    (void)state;
    /* 0.3 m radius on 0.1 m cells: 3 layers, decay 2 per metre. */
    assert_int_equal(imoabc_inflation_from_radius(&inf, 0.3, 2.0, 0.8, 0.1), IMOABC_OK);
    assert_int_equal(inf.count, 3);
    close_to(inf.layer_cost[0], 0.8, 1e-6);
    close_to(inf.layer_cost[1], 0.8 * exp(-0.2), 1e-6);
    close_to(inf.layer_cost[2], 0.8 * exp(-0.4), 1e-6);
    assert_int_equal(imoabc_inflation_from_radius(&inf, -1, 1, 0.5, 0.1), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_inflation_from_radius(&inf, 1, NAN, 0.5, 0.1), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_inflation_from_radius(&inf, 1, 1, 1.5, 0.1), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_inflation_from_radius(&inf, 100, 1, 0.5, 0.1), IMOABC_ERR_CAPACITY);
    inf.count = -1;
    assert_int_equal(imoabc_grid_finalize(NULL, &inf), IMOABC_ERR_INVAL);
}

/* The distance transform of a w x h grid with count random blocked cells
 * against brute force over all blocked cells. The squared distance is a
 * whole number of cells, so the transform is exact: the clearance is its
 * square root times the resolution, rounded once to float, to the bit. */
static void edt_matches_brute_force(int w, int h, double res, int count, uint64_t seed)
{
    imoabc_grid_t g = make(w, h, res);
    imoabc_inflation_t inf;
    imoabc_rng_t rng;
    int i, x, y;

    imoabc_inflation_default(&inf);
    imoabc_rng_seed(&rng, seed, 1);
    for (i = 0; i < count; ++i) {
        assert_int_equal(imoabc_grid_set_cell(&g, (int32_t)imoabc_rng_below(&rng, (uint32_t)w),
                                              (int32_t)imoabc_rng_below(&rng, (uint32_t)h), 1.0f, 1),
                         IMOABC_OK);
    }
    assert_int_equal(imoabc_grid_finalize(&g, &inf), IMOABC_OK);
    for (y = 0; y < h; ++y) {
        for (x = 0; x < w; ++x) {
            long best = -1;
            int bx, by;
            for (by = 0; by < h; ++by) {
                for (bx = 0; bx < w; ++bx) {
                    if (g.blocked[by * w + bx]) {
                        long d2 = (long)(bx - x) * (bx - x) + (long)(by - y) * (by - y);
                        best = best < 0 || d2 < best ? d2 : best;
                    }
                }
            }
            assert_true(best >= 0);
            assert_true(g.clearance[y * w + x] == (float)(sqrt((double)best) * res));
        }
    }
}

/* Dense and sparse obstacles: with one or three blocked cells most columns
 * hold none, and their cells' distances come through the rows alone. */
static void test_edt_brute_force(void **state)
{
    (void)state;
    edt_matches_brute_force(23, 17, 0.5, 30, 7);
    edt_matches_brute_force(23, 17, 0.5, 1, 8);
    edt_matches_brute_force(40, 9, 1.0, 3, 9);
    edt_matches_brute_force(7, 61, 0.25, 3, 10);
    edt_matches_brute_force(1, 33, 1.0, 2, 11);
    edt_matches_brute_force(33, 1, 1.0, 2, 12);
    /* Dense and large enough for many equal distances between parabolas. */
    edt_matches_brute_force(64, 64, 0.05, 400, 13);
    edt_matches_brute_force(50, 50, 1.0, 1200, 14);
    edt_matches_brute_force(97, 5, 0.3, 40, 15);
}

static void test_edt_empty_map(void **state)
{
    imoabc_grid_t g = make(4, 4, 1.0);
    imoabc_inflation_t inf;
    imoabc_point_t p = {2.5, 2.5};
    (void)state;
    imoabc_inflation_default(&inf);
    assert_int_equal(imoabc_grid_finalize(&g, &inf), IMOABC_OK);
    assert_true(g.clearance[5] >= IMOABC_CLEARANCE_NONE);
    assert_true(imoabc_grid_clearance_at(&g, p) >= IMOABC_CLEARANCE_NONE);

    /* A robot of one cell on a 6 x 6 map without obstacles: only the ring
     * along the edge, whose gap to the outside is 0, is closed to it. */
    {
        imoabc_grid_t r = make(6, 6, 1.0);
        int32_t x, y;
        assert_int_equal(imoabc_grid_set_robot_radius(&r, 1.0), IMOABC_OK);
        assert_int_equal(imoabc_grid_finalize(&r, &inf), IMOABC_OK);
        for (y = 0; y < 6; ++y) {
            for (x = 0; x < 6; ++x) {
                int edge = x == 0 || y == 0 || x == 5 || y == 5;
                assert_int_equal(r.blocked[y * 6 + x],
                                 edge ? (int)IMOABC_CELL_ROBOT : (int)IMOABC_CELL_FREE);
            }
        }
    }
}

/* A wall splits the map into two regions. */
static void test_components(void **state)
{
    imoabc_grid_t g = make(10, 5, 1.0);
    imoabc_inflation_t inf;
    imoabc_point_t a = {1.5, 2.5}, b = {8.5, 2.5}, c = {3.5, 0.5};
    (void)state;
    imoabc_inflation_default(&inf);
    assert_int_equal(imoabc_grid_add_rect(&g, 5, 0, 6, 5), IMOABC_OK);
    assert_int_equal(imoabc_grid_finalize(&g, &inf), IMOABC_OK);
    assert_int_equal(g.component_count, 2);
    assert_false(imoabc_grid_connected(&g, a, b));
    assert_true(imoabc_grid_connected(&g, a, c));
    /* Two cells touching only at a corner are not joined. */
    imoabc_grid_clear(&g);
    assert_int_equal(imoabc_grid_add_rect(&g, 0, 1, 1, 5), IMOABC_OK);
    assert_int_equal(imoabc_grid_add_rect(&g, 1, 0, 10, 1), IMOABC_OK);
    assert_int_equal(imoabc_grid_finalize(&g, &inf), IMOABC_OK);
    assert_int_equal(g.component_count, 2);
}

/* Components of random mazes against a flood fill written here: equal
 * labels exactly within each 4-connected region of free cells, numbered
 * 1, 2, ... in the order of each region's first cell, row by row. U-bends
 * and spirals, where two runs of a row join only further down, are common
 * at this density. */
/* 4-connected labels of the free cells by flood fill, numbered in the
 * order of their first cell (-1 blocked); returns the count. */
static int flood_labels(const imoabc_grid_t *g, int32_t *want, int32_t *stack)
{
    int w = g->width, h = g->height, i, label = 0;
    for (i = 0; i < w * h; ++i) {
        want[i] = g->blocked[i] ? -1 : 0;
    }
    for (i = 0; i < w * h; ++i) {
        int top = 0;
        if (want[i] != 0) {
            continue;
        }
        want[i] = ++label;
        stack[top++] = i;
        while (top > 0) {
            int c = stack[--top], k;
            int nb[4] = {c % w > 0 ? c - 1 : -1, c % w < w - 1 ? c + 1 : -1,
                         c >= w ? c - w : -1, c + w < w * h ? c + w : -1};
            for (k = 0; k < 4; ++k) {
                if (nb[k] >= 0 && want[nb[k]] == 0) {
                    want[nb[k]] = label;
                    stack[top++] = nb[k];
                }
            }
        }
    }
    return label;
}

static void test_components_brute_force(void **state)
{
    static int32_t want[40 * 30], stack[40 * 30];
    imoabc_inflation_t inf;
    imoabc_rng_t rng;
    int trial;
    (void)state;

    imoabc_inflation_default(&inf);
    imoabc_rng_seed(&rng, 21, 3);
    for (trial = 0; trial < 20; ++trial) {
        int w = 5 + (int)imoabc_rng_below(&rng, 36), h = 1 + (int)imoabc_rng_below(&rng, 30);
        imoabc_grid_t g = make(w, h, 1.0);
        int i, label;
        for (i = 0; i < w * h; ++i) {
            if (imoabc_rng_uniform(&rng) < 0.4) {
                assert_int_equal(imoabc_grid_set_cell(&g, i % w, i / w, 1.0f, 1), IMOABC_OK);
            }
        }
        assert_int_equal(imoabc_grid_finalize(&g, &inf), IMOABC_OK);
        label = flood_labels(&g, want, stack);
        assert_int_equal(g.component_count, label);
        for (i = 0; i < w * h; ++i) {
            assert_int_equal(g.component[i], want[i]);
        }
    }
}

/* Every layer finalize derives cell by cell, against brute force on
 * random grids of every shape, thin ones (a row, a column, 2 x 2) among
 * them, for a point and for a robot of one and a half cells: the
 * neighbour masks from the final blocked layer (outside the map blocks
 * only a robot with a size), the cost (a blocked cell 1, a free one the
 * larger of its occupancy and the layer of its Chebyshev distance to the
 * nearest blocked map cell, for a point), and the components. */
static void test_layers_brute_force(void **state)
{
    static const int shapes[6][2] = {{1, 1}, {1, 17}, {23, 1}, {2, 2}, {3, 40}, {0, 0}};
    static int32_t want[48 * 48], stack[48 * 48];
    static const int dx[9] = {0, -1, 1, 0, 0, -1, 1, -1, 1};
    static const int dy[9] = {0, 0, 0, -1, 1, -1, -1, 1, 1};
    static const uint16_t bit[9] = {IMOABC_NEAR_SELF, IMOABC_NEAR_W,  IMOABC_NEAR_E,
                                    IMOABC_NEAR_S,    IMOABC_NEAR_N,  IMOABC_NEAR_SW,
                                    IMOABC_NEAR_SE,   IMOABC_NEAR_NW, IMOABC_NEAR_NE};
    static uint8_t map_blocked[48 * 48];
    static float map_occ[48 * 48];
    imoabc_inflation_t inf;
    imoabc_rng_t rng;
    int trial;
    (void)state;

    imoabc_inflation_default(&inf);
    imoabc_rng_seed(&rng, 77, 5);
    for (trial = 0; trial < 60; ++trial) {
        int w = shapes[trial % 6][0], h = shapes[trial % 6][1], i, x, y, k;
        double radius = trial % 2 ? 1.5 : 0.0;
        double density = 0.05 + 0.4 * imoabc_rng_uniform(&rng);
        imoabc_grid_t g;
        if (w == 0) {
            w = 1 + (int)imoabc_rng_below(&rng, 48);
            h = 1 + (int)imoabc_rng_below(&rng, 48);
        }
        g = make(w, h, 1.0);
        for (i = 0; i < w * h; ++i) {
            double u = imoabc_rng_uniform(&rng);
            map_blocked[i] = u < density;
            map_occ[i] = map_blocked[i] ? 1.0f : (u < 2 * density ? 0.25f : 0.0f);
            if (map_occ[i] > 0.0f) {
                assert_int_equal(imoabc_grid_set_cell(&g, i % w, i / w, map_occ[i],
                                                      map_blocked[i]),
                                 IMOABC_OK);
            }
        }
        assert_int_equal(imoabc_grid_set_robot_radius(&g, radius), IMOABC_OK);
        assert_int_equal(imoabc_grid_finalize(&g, &inf), IMOABC_OK);
        for (y = 0; y < h; ++y) {
            for (x = 0; x < w; ++x) {
                uint16_t m = 0u;
                for (k = 0; k < 9; ++k) {
                    int nx = x + dx[k], ny = y + dy[k];
                    int in = nx >= 0 && ny >= 0 && nx < w && ny < h;
                    if (in ? g.blocked[ny * w + nx] != 0u : radius > 0.0) {
                        m = (uint16_t)(m | bit[k]);
                    }
                }
                assert_int_equal(g.near[y * w + x], m);
            }
        }
        if (radius == 0.0) {
            for (i = 0; i < w * h; ++i) {
                double c = map_occ[i];
                int d = 1 << 20, j;
                for (j = 0; j < w * h; ++j) {
                    int ddx = abs(j % w - i % w), ddy = abs(j / w - i / w);
                    int cd = ddx > ddy ? ddx : ddy;
                    if (map_blocked[j] && cd < d) {
                        d = cd;
                    }
                }
                if (map_blocked[i]) {
                    c = 1.0;
                } else if (d >= 1 && d <= inf.count && inf.layer_cost[d - 1] > c) {
                    c = inf.layer_cost[d - 1];
                }
                close_to(g.cost[i], c, 1e-6);
            }
        }
        assert_int_equal(g.component_count, flood_labels(&g, want, stack));
        for (i = 0; i < w * h; ++i) {
            assert_int_equal(g.component[i], want[i]);
        }
    }
}

static void test_point_queries(void **state)
{
    imoabc_grid_t g;
    imoabc_inflation_t inf;
    imoabc_point_t edge = {20.0, 15.0}, inside = {25.0, 15.0}, out = {-1.0, 3.0};
    imoabc_point_t top = {40.0, 30.0};
    int32_t cx, cy;
    (void)state;
    assert_int_equal(imoabc_grid_init(&g, 4, 3, 10.0, 0.0, 0.0, buf, sizeof buf), IMOABC_OK);
    imoabc_inflation_default(&inf);
    assert_int_equal(imoabc_grid_set_cell(&g, 1, 1, 1.0f, 1), IMOABC_OK);
    assert_int_equal(imoabc_grid_finalize(&g, &inf), IMOABC_OK);
    /* x = 20 is the edge between the blocked cell (1,1) and free (2,1). */
    assert_false(imoabc_grid_point_free(&g, edge));
    assert_true(imoabc_grid_point_free(&g, inside));
    assert_false(imoabc_grid_point_free(&g, out));
    assert_int_equal(imoabc_grid_cell_of(&g, out, &cx, &cy), -1);
    /* The top-right corner belongs to the last cell. */
    assert_int_equal(imoabc_grid_cell_of(&g, top, &cx, &cy), 0);
    assert_int_equal(cx, 3);
    assert_int_equal(cy, 2);
    assert_int_equal(imoabc_grid_set_cell(&g, 4, 0, 0.0f, 0), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_grid_set_cell(&g, 0, 0, 1.5f, 0), IMOABC_ERR_INVAL);
    close_to(imoabc_grid_world_width(&g), 40.0, 0.0);
    close_to(imoabc_grid_world_height(&g), 30.0, 0.0);
}

/* The map's right and top edges, computed as origin + size, are on the map
 * for every origin and resolution: (0.4 - 0.1) * 10 is 3.0000000000000004,
 * and a grid-unit test put about one combination in six off the map. The
 * edge point must map to the last cell, be free on an empty grid, and end
 * free segments and valid tasks; a point a cell beyond stays outside. */
static void test_edges_on_map(void **state)
{
    static const double origins[] = {0.0, 0.1, 0.3, -2.7, 7.7, 1234.5678, -0.35, 1e5 + 0.1};
    static const double resolutions[] = {0.1, 0.05, 0.3, 0.7, 2.5, 10.0, 0.025};
    imoabc_inflation_t inf;
    size_t io, ir;
    int32_t w, cx, cy;
    (void)state;
    imoabc_inflation_default(&inf);
    for (io = 0; io < sizeof origins / sizeof origins[0]; ++io) {
        for (ir = 0; ir < sizeof resolutions / sizeof resolutions[0]; ++ir) {
            for (w = 1; w <= 24; ++w) {
                imoabc_grid_t g;
                double ox = origins[io], oy = -origins[io], res = resolutions[ir];
                imoabc_point_t corner, mid, beyond;
                assert_int_equal(imoabc_grid_init(&g, w, w + 1, res, ox, oy, buf, sizeof buf),
                                 IMOABC_OK);
                assert_int_equal(imoabc_grid_finalize(&g, &inf), IMOABC_OK);
                corner = P(ox + imoabc_grid_world_width(&g), oy + imoabc_grid_world_height(&g));
                /* The same edge as a map file gives it: origin + size in
                 * decimal, size = cells * resolution. */
                mid = P(ox + (double)w * res, oy + 0.5 * res);
                beyond = P(corner.x + res, corner.y);
                if (imoabc_grid_cell_of(&g, corner, &cx, &cy) != 0 || cx != w - 1 ||
                    cy != w) {
                    fail_msg("origin %g res %g width %d: corner (%.17g, %.17g) not in the "
                             "last cell", ox, res, (int)w, corner.x, corner.y);
                }
                assert_true(imoabc_grid_point_free(&g, corner));
                assert_true(imoabc_grid_point_free(&g, mid));
                assert_true(imoabc_segment_free(&g, P(ox + 0.5 * res, oy + 0.5 * res), corner));
                assert_int_equal(imoabc_task_check(&g, P(ox, oy), corner, NULL), IMOABC_OK);
                assert_int_equal(imoabc_grid_cell_of(&g, beyond, &cx, &cy), -1);
                assert_false(imoabc_grid_point_free(&g, beyond));
                assert_false(imoabc_segment_free(&g, mid, beyond));
            }
        }
    }
}

/* Brute force: p (grid units) keeps more than margin from every blocked
 * cell's closed square and, for a robot of some size, from the map's edge;
 * distances are Euclidean, the segment walk's rule at a segment's ends. */
static int free_by_distance(const imoabc_grid_t *g, double gx, double gy)
{
    int32_t x, y;
    double e = g->margin;
    if (g->robot_radius > 0.0 &&
        fmin(fmin(gx, gy), fmin(g->width - gx, g->height - gy)) < e) {
        return 0;
    }
    for (y = 0; y < g->height; ++y) {
        for (x = 0; x < g->width; ++x) {
            double dx = fmax(fmax(x - gx, gx - (x + 1)), 0.0);
            double dy = fmax(fmax(y - gy, gy - (y + 1)), 0.0);
            if (g->blocked[y * g->width + x] && dx * dx + dy * dy < e * e) {
                return 0;
            }
        }
    }
    return 1;
}

/* A point is free exactly when a segment may end there. Worked by hand: a
 * robot of radius 0.4 cells, cell (4, 4) blocked; (3.7, 3.7) lies 0.42 from
 * that cell's corner, so it is free, and so are the segments that end at it
 * (the point test used to take a square of half-side 0.4, reaching the
 * corner). Then random points against the brute-force distance rule, and
 * the zero-length segment, which must agree with the point. */
static void test_point_free_is_a_disc(void **state)
{
    static const double radii[4] = {0.0, 0.4, 0.75, 1.3};
    imoabc_inflation_t inf;
    imoabc_rng_t rng;
    int r, i;
    (void)state;
    imoabc_inflation_default(&inf);
    {
        imoabc_grid_t g = make(8, 8, 1.0);
        assert_int_equal(imoabc_grid_set_cell(&g, 4, 4, 1.0f, 1), IMOABC_OK);
        assert_int_equal(imoabc_grid_set_robot_radius(&g, 0.4), IMOABC_OK);
        assert_int_equal(imoabc_grid_finalize(&g, &inf), IMOABC_OK);
        assert_true(imoabc_grid_point_free(&g, P(3.7, 3.7)));
        assert_true(imoabc_segment_free(&g, P(3.7, 3.7), P(3.7, 3.7)));
        assert_true(imoabc_segment_free(&g, P(3.7, 3.7), P(1.0, 1.0)));
        assert_int_equal(imoabc_task_check(&g, P(3.7, 3.7), P(1.0, 1.0), NULL), IMOABC_OK);
        assert_false(imoabc_grid_point_free(&g, P(3.75, 3.75))); /* 0.354 from the corner */
        assert_false(imoabc_grid_point_free(&g, P(3.65, 4.5)));  /* 0.35 from the side */
    }
    imoabc_rng_seed(&rng, 23, 9);
    for (r = 0; r < 4; ++r) {
        imoabc_grid_t g = make(16, 12, 1.0);
        for (i = 0; i < 10; ++i) {
            assert_int_equal(imoabc_grid_set_cell(&g, (int32_t)imoabc_rng_below(&rng, 16),
                                                  (int32_t)imoabc_rng_below(&rng, 12), 1.0f, 1),
                             IMOABC_OK);
        }
        assert_int_equal(imoabc_grid_set_robot_radius(&g, radii[r]), IMOABC_OK);
        assert_int_equal(imoabc_grid_finalize(&g, &inf), IMOABC_OK);
        for (i = 0; i < 20000; ++i) {
            double gx = imoabc_rng_uniform(&rng) * 16.0, gy = imoabc_rng_uniform(&rng) * 12.0;
            int want = free_by_distance(&g, gx, gy);
            if (imoabc_grid_point_free(&g, P(gx, gy)) != want ||
                imoabc_segment_free(&g, P(gx, gy), P(gx, gy)) != want) {
                fail_msg("radius %g: (%.6f, %.6f) free by distance %d, point test %d, "
                         "zero segment %d", radii[r], gx, gy, want,
                         (int)imoabc_grid_point_free(&g, P(gx, gy)),
                         (int)imoabc_segment_free(&g, P(gx, gy), P(gx, gy)));
            }
        }
    }
}

/* With a robot radius the map's edge is a wall, worked by hand on an empty
 * 12 x 12 grid of unit cells: radius 1.5 cells blocks the outermost ring
 * (gap 0 < 1) and keeps a further 0.5 from it; the edge adds no inflation
 * cost; a point robot may touch the edge. */
static void test_edge_wall(void **state)
{
    imoabc_grid_t g = make(12, 12, 1.0);
    imoabc_inflation_t inf;
    int x, y;
    (void)state;
    imoabc_inflation_default(&inf);
    close_to(imoabc_grid_edge_distance(&g, P(1.4, 6.0)), 1.4, 1e-12);
    close_to(imoabc_grid_edge_distance(&g, P(6.0, 11.25)), 0.75, 1e-12);
    close_to(imoabc_grid_edge_distance(&g, P(-0.5, 6.0)), -0.5, 1e-12);
    assert_int_equal(imoabc_grid_set_robot_radius(&g, 1.5), IMOABC_OK);
    assert_int_equal(imoabc_grid_finalize(&g, &inf), IMOABC_OK);
    for (y = 0; y < 12; ++y) {
        for (x = 0; x < 12; ++x) {
            int ring = x == 0 || y == 0 || x == 11 || y == 11;
            assert_int_equal(g.blocked[y * 12 + x], ring ? IMOABC_CELL_ROBOT : IMOABC_CELL_FREE);
            if (!ring) {
                assert_true(g.cost[y * 12 + x] == 0.0f);
            }
        }
    }
    assert_false(imoabc_grid_point_free(&g, P(1.4, 6.0)));
    assert_int_equal(imoabc_grid_point_kind(&g, P(1.4, 6.0)), IMOABC_CELL_ROBOT);
    assert_true(imoabc_grid_point_free(&g, P(1.6, 6.0)));
    assert_false(imoabc_grid_point_free(&g, P(6.0, 10.6)));
    assert_true(imoabc_grid_point_free(&g, P(6.0, 10.4)));
    /* 0.4 cells: no whole cells, the margin alone keeps 0.4 from the edge. */
    assert_int_equal(imoabc_grid_set_robot_radius(&g, 0.4), IMOABC_OK);
    assert_int_equal(imoabc_grid_finalize(&g, &inf), IMOABC_OK);
    assert_int_equal(g.blocked_count, 0);
    assert_false(imoabc_grid_point_free(&g, P(0.3, 6.0)));
    assert_true(imoabc_grid_point_free(&g, P(0.5, 6.0)));
    assert_false(imoabc_grid_point_free(&g, P(0.5, 11.7)));
    assert_false(imoabc_segment_free(&g, P(2.0, 0.3), P(9.0, 0.3)));
    assert_true(imoabc_segment_free(&g, P(2.0, 0.5), P(9.0, 0.5)));
    /* A point robot: the edge is no wall. */
    assert_int_equal(imoabc_grid_set_robot_radius(&g, 0.0), IMOABC_OK);
    assert_int_equal(imoabc_grid_finalize(&g, &inf), IMOABC_OK);
    assert_true(imoabc_grid_point_free(&g, P(0.01, 6.0)));
    assert_true(imoabc_segment_free(&g, P(2.0, 0.01), P(9.0, 0.01)));
}

/* Robot radius: brute force over random obstacles. A free cell becomes a
 * robot cell exactly when its gap to some obstacle cell (distance between
 * the nearest points of the two squares) is below floor(radius) cells, or
 * its gap to the outside of the map (whole cells between it and the edge)
 * is. */
static void test_robot_radius(void **state)
{
    static const double radii[5] = {0.4, 1.0, 1.5, 2.0, 3.7};
    imoabc_rng_t rng;
    int r, x, y, ox, oy;
    (void)state;
    imoabc_rng_seed(&rng, 17, 5);
    for (r = 0; r < 5; ++r) {
        imoabc_grid_t g = make(20, 14, 0.5);
        imoabc_inflation_t inf;
        int k = (int)floor(radii[r]), i;
        imoabc_inflation_default(&inf);
        for (i = 0; i < 6; ++i) {
            assert_int_equal(imoabc_grid_set_cell(&g, (int32_t)imoabc_rng_below(&rng, 20),
                                                  (int32_t)imoabc_rng_below(&rng, 14), 1.0f, 1),
                             IMOABC_OK);
        }
        assert_int_equal(imoabc_grid_set_robot_radius(&g, radii[r] * 0.5), IMOABC_OK);
        assert_int_equal(imoabc_grid_finalize(&g, &inf), IMOABC_OK);
        /* Finalizing twice changes nothing: robot cells are re-derived. */
        assert_int_equal(imoabc_grid_finalize(&g, &inf), IMOABC_OK);
        close_to(g.margin, radii[r] - k > 1e-6 ? radii[r] - k : 1e-6, 1e-9);
        for (y = 0; y < 14; ++y) {
            for (x = 0; x < 20; ++x) {
                int want = g.occupancy[y * 20 + x] > 0.0f ? (int)IMOABC_CELL_OBSTACLE : 0;
                int edge_gap = x < y ? x : y;
                edge_gap = 19 - x < edge_gap ? 19 - x : edge_gap;
                edge_gap = 13 - y < edge_gap ? 13 - y : edge_gap;
                if (want == 0 && edge_gap < k) {
                    want = (int)IMOABC_CELL_ROBOT;
                }
                for (oy = 0; oy < 14 && want == 0; ++oy) {
                    for (ox = 0; ox < 20 && want == 0; ++ox) {
                        double gx = abs(ox - x) > 1 ? abs(ox - x) - 1 : 0;
                        double gy = abs(oy - y) > 1 ? abs(oy - y) - 1 : 0;
                        if (g.occupancy[oy * 20 + ox] > 0.0f && (ox != x || oy != y) &&
                            (abs(ox - x) <= 1 && abs(oy - y) <= 1 ? 0.0 : hypot(gx, gy)) < k) {
                            want = (int)IMOABC_CELL_ROBOT;
                        }
                    }
                }
                assert_int_equal(g.blocked[y * 20 + x], want);
            }
        }
    }
    {
        imoabc_grid_t g = make(4, 4, 1.0);
        assert_int_equal(imoabc_grid_set_robot_radius(&g, -1.0), IMOABC_ERR_INVAL);
        assert_int_equal(imoabc_grid_set_robot_radius(&g, NAN), IMOABC_ERR_INVAL);
        assert_int_equal(imoabc_grid_set_robot_radius(&g, 1e6), IMOABC_ERR_CAPACITY);
        assert_int_equal(imoabc_grid_set_robot_radius(NULL, 1.0), IMOABC_ERR_INVAL);
    }
}

/* What blocks a point, worked by hand: obstacle cell (5, 5) of a 10 x 10
 * grid of unit cells; a robot radius of 1.5 cells makes its 8 neighbours
 * robot cells and leaves a margin of 0.5. */
static void test_point_kind(void **state)
{
    static const struct {
        double x, y;
        uint8_t point_robot, radius_1_5;
    } cases[] = {
        {5.5, 5.5, IMOABC_CELL_OBSTACLE, IMOABC_CELL_OBSTACLE}, /* in the obstacle */
        {5.0, 5.5, IMOABC_CELL_OBSTACLE, IMOABC_CELL_OBSTACLE}, /* on its edge */
        {4.5, 5.5, IMOABC_CELL_FREE, IMOABC_CELL_ROBOT},        /* in a robot cell */
        {3.7, 5.5, IMOABC_CELL_FREE, IMOABC_CELL_ROBOT},        /* margin reaches x 4.2 */
        {3.2, 5.5, IMOABC_CELL_FREE, IMOABC_CELL_FREE},         /* margin ends at x 3.7 */
        {1.5, 1.5, IMOABC_CELL_FREE, IMOABC_CELL_FREE},
        {-1.0, 0.0, IMOABC_CELL_OBSTACLE, IMOABC_CELL_OBSTACLE}, /* off the map */
    };
    imoabc_inflation_t inf;
    size_t i;
    int pass;
    (void)state;
    imoabc_inflation_default(&inf);
    for (pass = 0; pass < 2; ++pass) {
        imoabc_grid_t g = make(10, 10, 1.0);
        assert_int_equal(imoabc_grid_set_cell(&g, 5, 5, 1.0f, 1), IMOABC_OK);
        assert_int_equal(imoabc_grid_set_robot_radius(&g, pass == 0 ? 0.0 : 1.5), IMOABC_OK);
        assert_int_equal(imoabc_grid_finalize(&g, &inf), IMOABC_OK);
        for (i = 0; i < sizeof cases / sizeof cases[0]; ++i) {
            imoabc_point_t p = {cases[i].x, cases[i].y};
            uint8_t want = pass == 0 ? cases[i].point_robot : cases[i].radius_1_5;
            assert_int_equal(imoabc_grid_point_kind(&g, p), want);
            assert_int_equal(imoabc_grid_point_free(&g, p), want == IMOABC_CELL_FREE);
        }
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_init_errors),      cmocka_unit_test(test_rect_coverage),
        cmocka_unit_test(test_polygon_coverage), cmocka_unit_test(test_polygon_brute_force),
        cmocka_unit_test(test_polygon_full_clip),
        cmocka_unit_test(test_polygon_errors),   cmocka_unit_test(test_inflation_layers),
        cmocka_unit_test(test_inflation_radius), cmocka_unit_test(test_inflation_span),
        cmocka_unit_test(test_edt_brute_force),
        cmocka_unit_test(test_edt_empty_map),    cmocka_unit_test(test_components),
        cmocka_unit_test(test_components_brute_force),
        cmocka_unit_test(test_layers_brute_force),
        cmocka_unit_test(test_point_queries),
        cmocka_unit_test(test_edges_on_map),
        cmocka_unit_test(test_point_free_is_a_disc),    cmocka_unit_test(test_robot_radius),
        cmocka_unit_test(test_edge_wall),
        cmocka_unit_test(test_point_kind),
    };
    return cmocka_run_group_tests_name("grid", tests, NULL, NULL);
}
