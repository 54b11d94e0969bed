/* test_collision.c - box footprint collision (libccd) against hand-worked
 * cases, an independent separating-axis test, and a heap-call count. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "imoabc/collision.h"
#include "imoabc/grid.h"
#include "imoabc/kinematics.h"
#include "imoabc/rng.h"


/* ---- heap-call counting ----------------------------------------------
 * libccd is a shared library, so -Wl,--wrap would not see its calls; the
 * test defines malloc itself (glibc lets a program interpose it) and counts
 * while armed. Under AddressSanitizer the sanitizer owns malloc, so the
 * count is skipped there. */
#if defined(__GLIBC__) && !defined(__SANITIZE_ADDRESS__)
#define COUNT_HEAP 1
extern void *__libc_malloc(size_t n);
extern void *__libc_calloc(size_t n, size_t m);
extern void *__libc_realloc(void *p, size_t n);
extern void __libc_free(void *p);
static volatile int heap_armed;
static volatile long heap_calls;
void *malloc(size_t n);
void *calloc(size_t n, size_t m);
void *realloc(void *p, size_t n);
void free(void *p);
void *malloc(size_t n)
{
    if (heap_armed) heap_calls++;
    return __libc_malloc(n);
}
void *calloc(size_t n, size_t m)
{
    if (heap_armed) heap_calls++;
    return __libc_calloc(n, m);
}
void *realloc(void *p, size_t n)
{
    if (heap_armed) heap_calls++;
    return __libc_realloc(p, n);
}
void free(void *p)
{
    if (heap_armed && p != NULL) heap_calls++;
    __libc_free(p);
}
#else
#define COUNT_HEAP 0
#endif

/* ---- an independent separating-axis test -----------------------------
 * For two convex polygons, the largest gap between their projections over
 * the four edge normals is positive exactly when they are separated. */
static void corners(const imoabc_box_t *b, double *x, double *y)
{
    double ux = cos(b->theta_rad), uy = sin(b->theta_rad);
    const double sl[4] = {1, -1, -1, 1}, sw[4] = {1, 1, -1, -1};
    int k;

    for (k = 0; k < 4; ++k) {
        x[k] = b->cx + sl[k] * b->half_length * ux - sw[k] * b->half_width * uy;
        y[k] = b->cy + sl[k] * b->half_length * uy + sw[k] * b->half_width * ux;
    }
}

static double sat_gap(const imoabc_box_t *a, const imoabc_box_t *b)
{
    double ax[4], ay[4], bx[4], by[4], worst = -1e300;
    const imoabc_box_t *boxes[2];
    int i, k;

    boxes[0] = a;
    boxes[1] = b;
    corners(a, ax, ay);
    corners(b, bx, by);
    for (i = 0; i < 4; ++i) {
        double th = boxes[i / 2]->theta_rad + (i % 2) * IMOABC_PI / 2.0;
        double nx = cos(th), ny = sin(th);
        double amin = 1e300, amax = -1e300, bmin = 1e300, bmax = -1e300;
        for (k = 0; k < 4; ++k) {
            double pa = ax[k] * nx + ay[k] * ny, pb = bx[k] * nx + by[k] * ny;
            amin = fmin(amin, pa); amax = fmax(amax, pa);
            bmin = fmin(bmin, pb); bmax = fmax(bmax, pb);
        }
        worst = fmax(worst, fmax(bmin - amax, amin - bmax));
    }
    return worst;
}

static imoabc_box_t box(double cx, double cy, double th, double hl, double hw)
{
    imoabc_box_t b;

    b.cx = cx;
    b.cy = cy;
    b.theta_rad = th;
    b.half_length = hl;
    b.half_width = hw;
    return b;
}

static int32_t hit_of(imoabc_box_t a, imoabc_box_t b)
{
    imoabc_collision_config_t cfg;
    int32_t hit = -1;

    imoabc_collision_config_default(&cfg);
    assert_int_equal(imoabc_collision_boxes(&a, &b, &cfg, &hit), IMOABC_OK);
    return hit;
}

/* Hand-worked pairs: unit squares (half edge 0.5) side by side. */
static void test_boxes_hand_worked(void **state)
{
    imoabc_box_t a = box(0.0, 0.0, 0.0, 0.5, 0.5);

    (void)state;
    /* Separated by 0.001. */
    assert_int_equal(hit_of(a, box(1.001, 0.0, 0.0, 0.5, 0.5)), 0);
    /* Touching along an edge, and at a corner: closures count. */
    assert_int_equal(hit_of(a, box(1.0, 0.0, 0.0, 0.5, 0.5)), 1);
    assert_int_equal(hit_of(a, box(1.0, 1.0, 0.0, 0.5, 0.5)), 1);
    /* Overlapping by 0.25, and one inside the other. */
    assert_int_equal(hit_of(a, box(0.75, 0.3, 0.0, 0.5, 0.5)), 1);
    assert_int_equal(hit_of(a, box(0.1, 0.1, 0.0, 0.1, 0.1)), 1);
    /* Rotated 45 deg: a square of half edge 0.5 has its vertex at
     * 0.5 sqrt(2) = 0.70711 from its centre. Against a's right edge x = 0.5:
     * centre at 1.2 leaves a gap of 1.2 - 0.70711 - 0.5 = -0.00711 (overlap),
     * centre at 1.21 a gap of +0.00289. */
    assert_int_equal(hit_of(a, box(1.2, 0.0, IMOABC_PI / 4.0, 0.5, 0.5)), 1);
    assert_int_equal(hit_of(a, box(1.21, 0.0, IMOABC_PI / 4.0, 0.5, 0.5)), 0);
    /* A thin bar (half edges 2 x 0.1) at -45 deg passing a's corner
     * (0.5, 0.5): its centre line is s from the corner along (1, 1)/sqrt2,
     * so it clears the corner for s > 0.1 and overlaps for s < 0.1. */
    assert_int_equal(hit_of(a, box(0.5 + 0.11 / sqrt(2.0), 0.5 + 0.11 / sqrt(2.0), -IMOABC_PI / 4.0,
                                   2.0, 0.1)), 0);
    assert_int_equal(hit_of(a, box(0.5 + 0.09 / sqrt(2.0), 0.5 + 0.09 / sqrt(2.0), -IMOABC_PI / 4.0,
                                   2.0, 0.1)), 1);
}

/* Random pairs: libccd agrees with the separating-axis test wherever the
 * gap is not within a hair of zero (where the margin decides). */
static void test_boxes_vs_sat(void **state)
{
    imoabc_rng_t rng;
    int i, agree = 0, skipped = 0;

    (void)state;
    imoabc_rng_seed(&rng, 2023u, 7u);
    for (i = 0; i < 5000; ++i) {
        imoabc_box_t a = box(0.0, 0.0, 2.0 * IMOABC_PI * imoabc_rng_uniform(&rng),
                             0.1 + 3.0 * imoabc_rng_uniform(&rng),
                             0.1 + 3.0 * imoabc_rng_uniform(&rng));
        imoabc_box_t b = box(-6.0 + 12.0 * imoabc_rng_uniform(&rng),
                             -6.0 + 12.0 * imoabc_rng_uniform(&rng),
                             2.0 * IMOABC_PI * imoabc_rng_uniform(&rng),
                             0.1 + 3.0 * imoabc_rng_uniform(&rng),
                             0.1 + 3.0 * imoabc_rng_uniform(&rng));
        double gap = sat_gap(&a, &b);
        if (fabs(gap) < 1e-4) {
            ++skipped;
            continue;
        }
        assert_int_equal(hit_of(a, b), gap < 0.0 ? 1 : 0);
        ++agree;
    }
    assert_true(agree > 4900);
    (void)skipped;
}

/* A 10 x 10 grid of 10-unit cells with cell (5, 5) blocked: [50, 60]^2. */
static unsigned char grid_buf[1 << 16];

static imoabc_grid_t make_grid(void)
{
    imoabc_grid_t g;
    size_t n = imoabc_grid_size(10, 10);

    assert_true(n > 0 && n <= sizeof grid_buf);
    assert_int_equal(imoabc_grid_init(&g, 10, 10, 10.0, 0.0, 0.0, grid_buf, sizeof grid_buf),
                     IMOABC_OK);
    assert_int_equal(imoabc_grid_set_cell(&g, 5, 5, 1.0f, 1), IMOABC_OK);
    return g;
}

static void check(const imoabc_grid_t *g, imoabc_box_t b, imoabc_collision_result_t *r)
{
    imoabc_collision_config_t cfg;

    imoabc_collision_config_default(&cfg);
    assert_int_equal(imoabc_collision_check(g, &b, &cfg, r), IMOABC_OK);
}

static void test_grid_cases(void **state)
{
    imoabc_grid_t g = make_grid();
    imoabc_collision_result_t r;

    (void)state;
    /* Free space. */
    check(&g, box(20.0, 20.0, 0.3, 4.0, 3.0), &r);
    assert_int_equal(r.collides, 0);
    assert_int_equal(r.outside, 0);
    /* Left of the cell by 0.5 units: free; touching its left edge: hit. */
    check(&g, box(45.5, 55.0, 0.0, 4.0, 3.0), &r);
    assert_int_equal(r.collides, 0);
    check(&g, box(46.0, 55.0, 0.0, 4.0, 3.0), &r);
    assert_int_equal(r.collides, 1);
    assert_int_equal(r.hit_cx, 5);
    assert_int_equal(r.hit_cy, 5);
    assert_int_equal(r.outside, 0);
    /* Diagonal approach to the cell's corner (50, 50). An axis-aligned
     * square of half edge 3 reaches 3 sqrt 2 = 4.243 along the diagonal:
     * centre (46.9, 46.9) is 4.384 from the corner (free), (47, 47) exactly
     * 4.243 (touching: a hit). Rotated 45 deg it shows the corner a flat
     * edge 3 from its centre: centre (47.8, 47.8) is 3.111 away (free),
     * (47.9, 47.9) 2.970 (overlap). */
    check(&g, box(46.9, 46.9, 0.0, 3.0, 3.0), &r);
    assert_int_equal(r.collides, 0);
    check(&g, box(47.0, 47.0, 0.0, 3.0, 3.0), &r);
    assert_int_equal(r.collides, 1);
    check(&g, box(47.8, 47.8, IMOABC_PI / 4.0, 3.0, 3.0), &r);
    assert_int_equal(r.collides, 0);
    check(&g, box(47.9, 47.9, IMOABC_PI / 4.0, 3.0, 3.0), &r);
    assert_int_equal(r.collides, 1);
    /* Leaving the map: outside, a collision; touching the map edge is fine. */
    check(&g, box(2.0, 50.0, 0.0, 3.0, 1.0), &r);
    assert_int_equal(r.outside, 1);
    assert_int_equal(r.collides, 1);
    check(&g, box(3.0, 50.0, 0.0, 3.0, 1.0), &r);
    assert_int_equal(r.collides, 0);
    /* Wholly outside the map. */
    check(&g, box(-50.0, -50.0, 0.0, 3.0, 1.0), &r);
    assert_int_equal(r.outside, 1);
    /* Far beyond any long: its cell range used to be converted unclamped
     * (undefined behaviour); it is outside like any other. */
    check(&g, box(1e300, -1e300, 0.0, 3.0, 1.0), &r);
    assert_int_equal(r.outside, 1);
    assert_int_equal(r.collides, 1);
    assert_int_equal(r.cells_checked, 0);
}

/* The footprint of the default robot: C is d behind P, the box is
 * body_length x body_width. With 1 map unit = 1 cm, d = 1 unit. */
static void test_footprint(void **state)
{
    imoabc_robot_t rb;
    imoabc_pose_t p = {100.0, 50.0, IMOABC_PI / 2.0};
    imoabc_box_t b;

    (void)state;
    imoabc_robot_default(&rb);
    assert_int_equal(imoabc_collision_footprint(&rb, &p, 0.01, &b), IMOABC_OK);
    assert_true(fabs(b.cx - 100.0) < 1e-12);
    assert_true(fabs(b.cy - (50.0 - rb.centroid_offset_m / 0.01)) < 1e-12);
    assert_true(fabs(b.half_length - rb.body_length_m / 0.02) < 1e-12);
    assert_true(fabs(b.half_width - rb.body_width_m / 0.02) < 1e-12);
    assert_int_equal(imoabc_collision_footprint(&rb, &p, 0.0, &b), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_collision_footprint(NULL, &p, 0.01, &b), IMOABC_ERR_INVAL);
    p.theta_rad = NAN;
    assert_int_equal(imoabc_collision_footprint(&rb, &p, 0.01, &b), IMOABC_ERR_INVAL);
}

/* The independent check on a grid: random bodies over a random grid agree
 * with the separating-axis test applied to every blocked cell. */
static void test_grid_vs_sat(void **state)
{
    imoabc_grid_t g;
    imoabc_rng_t rng;
    int i, x, y, checked = 0;

    (void)state;
    assert_int_equal(imoabc_grid_init(&g, 10, 10, 10.0, 0.0, 0.0, grid_buf, sizeof grid_buf),
                     IMOABC_OK);
    imoabc_rng_seed(&rng, 99u, 1u);
    for (i = 0; i < 15; ++i) {
        assert_int_equal(imoabc_grid_set_cell(&g, (int32_t)imoabc_rng_below(&rng, 10),
                                              (int32_t)imoabc_rng_below(&rng, 10), 1.0f, 1),
                         IMOABC_OK);
    }
    for (i = 0; i < 3000; ++i) {
        imoabc_box_t b = box(10.0 + 80.0 * imoabc_rng_uniform(&rng),
                             10.0 + 80.0 * imoabc_rng_uniform(&rng),
                             2.0 * IMOABC_PI * imoabc_rng_uniform(&rng),
                             1.0 + 6.0 * imoabc_rng_uniform(&rng),
                             1.0 + 4.0 * imoabc_rng_uniform(&rng));
        imoabc_collision_result_t r;
        double worst = 1e300;
        int ambiguous = 0;
        for (y = 0; y < 10; ++y) {
            for (x = 0; x < 10; ++x) {
                imoabc_box_t c;
                double gap;
                if (!g.blocked[y * 10 + x]) continue;
                c = box(x * 10.0 + 5.0, y * 10.0 + 5.0, 0.0, 5.0, 5.0);
                gap = sat_gap(&b, &c);
                worst = fmin(worst, gap);
                if (fabs(gap) < 1e-4) ambiguous = 1;
            }
        }
        if (ambiguous) continue;
        check(&g, b, &r);
        if (r.outside) continue;
        assert_int_equal(r.collides, worst < 0.0 ? 1 : 0);
        ++checked;
    }
    assert_true(checked > 2500);
}

static void test_errors(void **state)
{
    imoabc_grid_t g = make_grid(), empty;
    imoabc_collision_config_t cfg, bad;
    imoabc_collision_result_t r;
    imoabc_box_t b = box(20.0, 20.0, 0.0, 2.0, 2.0), nb;
    int32_t hit;

    (void)state;
    imoabc_collision_config_default(&cfg);
    assert_int_equal(imoabc_collision_check(NULL, &b, &cfg, &r), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_collision_check(&g, NULL, &cfg, &r), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_collision_check(&g, &b, NULL, &r), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_collision_check(&g, &b, &cfg, NULL), IMOABC_ERR_INVAL);
    memset(&empty, 0, sizeof empty);
    assert_int_equal(imoabc_collision_check(&empty, &b, &cfg, &r), IMOABC_ERR_INVAL);
    nb = b; nb.half_width = 0.0;
    assert_int_equal(imoabc_collision_check(&g, &nb, &cfg, &r), IMOABC_ERR_INVAL);
    nb = b; nb.cx = NAN;
    assert_int_equal(imoabc_collision_boxes(&nb, &b, &cfg, &hit), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_collision_boxes(&b, &b, &cfg, NULL), IMOABC_ERR_INVAL);
    bad = cfg; bad.max_iterations = 0;
    assert_int_equal(imoabc_collision_boxes(&b, &b, &bad, &hit), IMOABC_ERR_INVAL);
    bad = cfg; bad.contact_margin = -1.0;
    assert_int_equal(imoabc_collision_check(&g, &b, &bad, &r), IMOABC_ERR_INVAL);
    /* CAPACITY: a body whose bounding box spans more candidate cells than
     * the bound (on a grid big enough to hold them). */
    {
        static unsigned char big_buf[8u << 20];
        imoabc_grid_t big;
        size_t n = imoabc_grid_size(300, 300);
        assert_true(n > 0 && n <= sizeof big_buf);
        assert_int_equal(imoabc_grid_init(&big, 300, 300, 1.0, 0.0, 0.0, big_buf, n), IMOABC_OK);
        nb = box(150.0, 150.0, 0.0, 140.0, 140.0);
        assert_int_equal(imoabc_collision_check(&big, &nb, &cfg, &r), IMOABC_ERR_CAPACITY);
        nb = box(150.0, 150.0, 0.0, 100.0, 100.0);
        assert_int_equal(imoabc_collision_check(&big, &nb, &cfg, &r), IMOABC_OK);
    }
}

/* No heap call in the checking loop (libccd's GJK intersect included). */
static void test_no_allocation(void **state)
{
    imoabc_grid_t g = make_grid();
    imoabc_collision_result_t r;
    imoabc_collision_config_t cfg;
    int i;

    (void)state;
    if (!COUNT_HEAP) {
        skip();
    }
    imoabc_collision_config_default(&cfg);
#if COUNT_HEAP
    {
        /* The counter itself works: one malloc and one free. */
        void *volatile probe;
        heap_calls = 0;
        heap_armed = 1;
        probe = malloc(16);
        free(probe);
        heap_armed = 0;
        assert_int_equal(heap_calls, 2);
    }
    heap_calls = 0;
    heap_armed = 1;
#endif
    for (i = 0; i < 200; ++i) {
        imoabc_box_t b = box(40.0 + 0.1 * i, 47.0, 0.01 * i, 4.0, 3.0);
        if (imoabc_collision_check(&g, &b, &cfg, &r) != IMOABC_OK) {
            break;
        }
    }
#if COUNT_HEAP
    heap_armed = 0;
    assert_int_equal(heap_calls, 0);
#endif
    assert_int_equal(i, 200);
}

/* Sweeps along straight segments, hand-worked with the default robot at
 * 1 unit = 1 cm: body 6 x 4.5 units, C 1 unit behind P, so the body spans
 * 2.25 units either side of a segment. Cell (5, 5) is [50, 60]^2. */
static void test_sweep_straight(void **state)
{
    imoabc_grid_t g = make_grid();
    imoabc_robot_t rb;
    imoabc_collision_config_t cfg;
    imoabc_sweep_result_t r;
    imoabc_path_t p;

    (void)state;
    imoabc_robot_default(&rb);
    imoabc_collision_config_default(&cfg);
    memset(&p, 0, sizeof p);
    p.count = 2;
    p.pt[0].x = 10.0; p.pt[0].y = 45.0;
    p.pt[1].x = 90.0; p.pt[1].y = 45.0;
    /* Top edge at 47.25: free. */
    assert_int_equal(imoabc_collision_sweep(&g, &rb, &p, 0.0, 0.01, 0.0, &cfg, &r), IMOABC_OK);
    assert_int_equal(r.collides, 0);
    /* Poses every 2.25 units (the half width) over 80 units, both ends. */
    assert_int_equal(r.poses_checked, 37);
    /* Grown by 3 units the top edge is at 50.25: a hit on segment 0, with P
     * where the grown body first reaches x = 50: P.x + 2 + 3 >= 50. */
    assert_int_equal(imoabc_collision_sweep(&g, &rb, &p, 0.0, 0.01, 3.0, &cfg, &r), IMOABC_OK);
    assert_int_equal(r.collides, 1);
    assert_int_equal(r.segment, 0);
    assert_int_equal(r.turning, 0);
    assert_true(r.pose.x >= 45.0 - 1e-9 && r.pose.x <= 45.0 + 2.5 + 1e-9);
    /* At y = 48 the body reaches 50.25 with no margin. */
    p.pt[0].y = 48.0;
    p.pt[1].y = 48.0;
    assert_int_equal(imoabc_collision_sweep(&g, &rb, &p, NAN, 0.01, 0.0, &cfg, &r), IMOABC_OK);
    assert_int_equal(r.collides, 1);
    /* A start heading facing away: the first turn (180 deg on the spot at
     * (10, 48)) is checked too and is free. */
    assert_int_equal(imoabc_collision_sweep(&g, &rb, &p, 3.0, 0.01, 0.0, &cfg, &r), IMOABC_OK);
    assert_int_equal(r.turning, 0);
    assert_int_equal(r.segment, 0);
}

/* Whole sweeps (segment, turn on the spot, segment) near the blocked cell,
 * against an independent brute force: the test's separating-axis check of
 * the body every 0.05 units along the segments and every 0.05 deg in turns. */
static double brute_sweep_gap(const imoabc_robot_t *rb, const imoabc_path_t *p,
                              const imoabc_box_t *cell)
{
    double worst = 1e300, prev = NAN;
    int i, k;

    for (i = 0; i + 1 < p->count; ++i) {
        double ax = p->pt[i].x, ay = p->pt[i].y, bx = p->pt[i + 1].x, by = p->pt[i + 1].y;
        double th = atan2(by - ay, bx - ax), len = hypot(bx - ax, by - ay);
        int n = (int)ceil(len / 0.05);
        if (!isnan(prev)) {
            double d = remainder(th - prev, 2.0 * IMOABC_PI);
            int m = (int)ceil(fabs(d) / (0.05 * IMOABC_PI / 180.0));
            for (k = 0; k <= m; ++k) {
                imoabc_pose_t pp = {ax, ay, prev + d * k / (m > 0 ? m : 1)};
                imoabc_box_t b;
                assert_int_equal(imoabc_collision_footprint(rb, &pp, 0.01, &b), IMOABC_OK);
                worst = fmin(worst, sat_gap(&b, cell));
            }
        }
        for (k = 0; k <= n; ++k) {
            imoabc_pose_t pp = {ax + (bx - ax) * k / n, ay + (by - ay) * k / n, th};
            imoabc_box_t b;
            assert_int_equal(imoabc_collision_footprint(rb, &pp, 0.01, &b), IMOABC_OK);
            worst = fmin(worst, sat_gap(&b, cell));
        }
        prev = th;
    }
    return worst;
}

static void test_sweep_vs_brute_force(void **state)
{
    imoabc_grid_t g = make_grid();
    imoabc_robot_t rb;
    imoabc_collision_config_t cfg;
    imoabc_rng_t rng;
    imoabc_box_t cell = box(55.0, 55.0, 0.0, 5.0, 5.0);
    int i, checked = 0, hits = 0, turn_hits = 0;

    (void)state;
    imoabc_robot_default(&rb);
    imoabc_collision_config_default(&cfg);
    imoabc_rng_seed(&rng, 5u, 3u);
    for (i = 0; i < 300; ++i) {
        imoabc_path_t p;
        imoabc_sweep_result_t r;
        double vx = 35.0 + 30.0 * imoabc_rng_uniform(&rng);
        double vy = 35.0 + 30.0 * imoabc_rng_uniform(&rng);
        double a = 2.0 * IMOABC_PI * imoabc_rng_uniform(&rng), b = 2.0 * IMOABC_PI * imoabc_rng_uniform(&rng);
        double worst;
        memset(&p, 0, sizeof p);
        p.count = 3;
        p.pt[0].x = vx - 15.0 * cos(a); p.pt[0].y = vy - 15.0 * sin(a);
        p.pt[1].x = vx;                 p.pt[1].y = vy;
        p.pt[2].x = vx + 15.0 * cos(b); p.pt[2].y = vy + 15.0 * sin(b);
        assert_int_equal(imoabc_collision_sweep(&g, &rb, &p, NAN, 0.01, 0.0, &cfg, &r),
                         IMOABC_OK);
        worst = brute_sweep_gap(&rb, &p, &cell);
        /* Within 0.1 units of contact the sweep's sampling (2.25 units
         * along, 3 deg around) may see the contact or not. */
        if (fabs(worst) < 0.1) continue;
        if (worst > 0.0 && r.collides) {
            /* The sweep samples a subset of the brute force's poses, so it
             * can never find a collision the brute force misses. */
            fail_msg("sweep reports a collision the brute force does not (case %d)", i);
        }
        if (worst < 0.0 && !r.collides) {
            /* Translation along the body's own axis leaves no gaps between
             * samples, and 3-degree turn steps leave at most 4.6 (1 -
             * cos 1.5 deg) = 0.002 units: a deeper overlap is never missed. */
            fail_msg("sweep misses an overlap of %g units (case %d)", -worst, i);
        }
        hits += r.collides;
        turn_hits += r.collides && r.turning;
        ++checked;
    }
    print_message("sweeps: %d checked, %d collide, %d of them in a turn\n", checked, hits,
                  turn_hits);
    assert_true(checked > 200);
    assert_true(hits > 20 && hits < checked - 20);
    assert_true(turn_hits > 0);
}

/* A path whose points are all equal: the robot stays put, and that one
 * pose is checked, inside the blocked cell [50, 60]^2 and away from it. It
 * was once passed unchecked (no segment of positive length). */
static void test_sweep_standing(void **state)
{
    imoabc_grid_t g = make_grid();
    imoabc_robot_t rb;
    imoabc_collision_config_t cfg;
    imoabc_sweep_result_t r;
    imoabc_path_t p;

    (void)state;
    imoabc_robot_default(&rb);
    imoabc_collision_config_default(&cfg);
    memset(&p, 0, sizeof p);
    p.count = 3;
    p.pt[0].x = p.pt[1].x = p.pt[2].x = 55.0;
    p.pt[0].y = p.pt[1].y = p.pt[2].y = 55.0;
    assert_int_equal(imoabc_collision_sweep(&g, &rb, &p, 0.0, 0.01, 0.0, &cfg, &r), IMOABC_OK);
    assert_int_equal(r.collides, 1);
    assert_int_equal(r.poses_checked, 1);
    p.pt[0].x = p.pt[1].x = p.pt[2].x = 20.0;
    assert_int_equal(imoabc_collision_sweep(&g, &rb, &p, 1.0, 0.01, 0.0, &cfg, &r), IMOABC_OK);
    assert_int_equal(r.collides, 0);
    assert_int_equal(r.poses_checked, 1);
    /* Without a start heading there is no pose to check. */
    assert_int_equal(imoabc_collision_sweep(&g, &rb, &p, NAN, 0.01, 0.0, &cfg, &r),
                     IMOABC_ERR_INVAL);
}

static void test_sweep_errors(void **state)
{
    imoabc_grid_t g = make_grid();
    imoabc_robot_t rb, bad;
    imoabc_collision_config_t cfg;
    imoabc_sweep_result_t r;
    imoabc_path_t p;

    (void)state;
    imoabc_robot_default(&rb);
    imoabc_collision_config_default(&cfg);
    memset(&p, 0, sizeof p);
    p.count = 2;
    p.pt[0].x = 10.0; p.pt[0].y = 20.0;
    p.pt[1].x = 90.0; p.pt[1].y = 20.0;
    assert_int_equal(imoabc_collision_sweep(NULL, &rb, &p, 0.0, 0.01, 0.0, &cfg, &r),
                     IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_collision_sweep(&g, &rb, &p, 0.0, 0.01, -1.0, &cfg, &r),
                     IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_collision_sweep(&g, &rb, &p, 0.0, 0.0, 0.0, &cfg, &r),
                     IMOABC_ERR_INVAL);
    bad = rb; bad.body_width_m = -1.0;
    assert_int_equal(imoabc_collision_sweep(&g, &bad, &p, 0.0, 0.01, 0.0, &cfg, &r),
                     IMOABC_ERR_INVAL);
    p.count = 1;
    assert_int_equal(imoabc_collision_sweep(&g, &rb, &p, 0.0, 0.01, 0.0, &cfg, &r),
                     IMOABC_ERR_INVAL);
    p.count = 2;
    p.pt[1].x = NAN;
    assert_int_equal(imoabc_collision_sweep(&g, &rb, &p, 0.0, 0.01, 0.0, &cfg, &r),
                     IMOABC_ERR_INVAL);
    /* CAPACITY: a 1e9-unit segment needs more poses than the bound. */
    p.pt[1].x = 1e9;
    assert_int_equal(imoabc_collision_sweep(&g, &rb, &p, 0.0, 0.01, 0.0, &cfg, &r),
                     IMOABC_ERR_CAPACITY);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_boxes_hand_worked),
        cmocka_unit_test(test_boxes_vs_sat),
        cmocka_unit_test(test_grid_cases),
        cmocka_unit_test(test_footprint),
        cmocka_unit_test(test_grid_vs_sat),
        cmocka_unit_test(test_errors),
        cmocka_unit_test(test_no_allocation),
        cmocka_unit_test(test_sweep_straight),
        cmocka_unit_test(test_sweep_vs_brute_force),
        cmocka_unit_test(test_sweep_standing),
        cmocka_unit_test(test_sweep_errors),
    };

    return cmocka_run_group_tests_name("collision", tests, NULL, NULL);
}
