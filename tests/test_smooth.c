/*
 * test_smooth.c - the smoother (imoabc/smooth.h): hand-worked corners, tight
 * passages, U-turns, short legs, degenerate input, every error, and the
 * Pareto paths of the real planner on the bundled maps, all against an
 * independent checker written here:
 *   - the circumradius of every three consecutive samples is at least
 *     R (1 - CURVE_TOL), except where the middle one is a flagged kept
 *     corner; |curvature| <= 1 / R; chords on a turn are at most R / 2;
 *   - every sample gap keeps the grid's margin from every blocked cell and
 *     stays in the map, by a brute-force distance from the segment to each
 *     blocked cell's square (no traversal, no code shared with the library);
 *   - start and goal are the path's own, s is the arc length so far.
 */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>

#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "imoabc/imoabc.h"
#include "imoabc/mapio.h"
#include "imoabc/smooth.h"

#include "support/heapcount.h"

#define PI 3.14159265358979323846
/* Relative tolerance of the radius check: the samples are rounded doubles of
 * points on circles. The least circumradius seen is R (1 - 6e-14) on the
 * planners' paths and R (1 - 2.6e-11) over 100,000 random polylines (with
 * vertices on grid lines and R down to a tenth of a cell); 1e-9 leaves room
 * for other libms. */
#define CURVE_TOL 1e-9
#define CAP 200000

static unsigned char gridbuf[1 << 22];
/* The least circumradius / R seen away from kept corners, for the record. */
static double g_worst = HUGE_VAL;
static imoabc_sample_t samples[CAP];
static imoabc_seg_entry_t entries[1 << 12];

/* ---- the independent checker ------------------------------------------- */

static double pdist(double ax, double ay, double bx, double by)
{
    return sqrt((bx - ax) * (bx - ax) + (by - ay) * (by - ay));
}

/* Distance from point p to segment a-b. */
static double point_seg(double px, double py, double ax, double ay, double bx, double by)
{
    double dx = bx - ax, dy = by - ay, l2 = dx * dx + dy * dy, t;

    t = l2 > 0.0 ? ((px - ax) * dx + (py - ay) * dy) / l2 : 0.0;
    t = t < 0.0 ? 0.0 : t > 1.0 ? 1.0 : t;
    return pdist(px, py, ax + t * dx, ay + t * dy);
}

/* 1 when segment a-b meets the closed box [x0, x1] x [y0, y1] (clipping). */
static int seg_meets_box(double ax, double ay, double bx, double by, double x0, double y0,
                         double x1, double y1)
{
    double p[4], q[4], t0 = 0.0, t1 = 1.0;
    int i;

    p[0] = -(bx - ax), q[0] = ax - x0;
    p[1] = bx - ax, q[1] = x1 - ax;
    p[2] = -(by - ay), q[2] = ay - y0;
    p[3] = by - ay, q[3] = y1 - ay;
    for (i = 0; i < 4; ++i) {
        if (p[i] == 0.0) {
            if (q[i] < 0.0) {
                return 0;
            }
        } else {
            double t = q[i] / p[i];
            if (p[i] < 0.0) {
                if (t > t1) {
                    return 0;
                }
                t0 = fmax(t0, t);
            } else {
                if (t < t0) {
                    return 0;
                }
                t1 = fmin(t1, t);
            }
        }
    }
    return 1;
}

/* Distance from segment a-b to the box: 0 when they meet, else the least of
 * the ends' distances to the box and the box corners' to the segment. */
static double seg_box(double ax, double ay, double bx, double by, double x0, double y0,
                      double x1, double y1)
{
    double d, cx[4] = {x0, x1, x1, x0}, cy[4] = {y0, y0, y1, y1};
    int i;

    if (seg_meets_box(ax, ay, bx, by, x0, y0, x1, y1)) {
        return 0.0;
    }
    d = HUGE_VAL;
    for (i = 0; i < 4; ++i) {
        d = fmin(d, point_seg(cx[i], cy[i], ax, ay, bx, by));
        d = fmin(d, point_seg(ax, ay, cx[i], cy[i], cx[(i + 1) % 4], cy[(i + 1) % 4]));
        d = fmin(d, point_seg(bx, by, cx[i], cy[i], cx[(i + 1) % 4], cy[(i + 1) % 4]));
    }
    return d;
}

/* 1 when a-b lies in the map and keeps the grid's margin (robot radius
 * left over from the blocked cells) from every blocked cell: every cell of
 * the segment's box, widened by two cells, is looked at. */
static int brute_free(const imoabc_grid_t *g, double ax, double ay, double bx, double by)
{
    double res = g->resolution, keep = g->margin * res;
    double wx = g->width * res, wy = g->height * res;
    /* The map's edge, with the few ulps of slack the grid documents for the
     * rounding of origin + size (a vertex on the edge may be rounded out). */
    double sx = 4.0 * DBL_EPSILON * (fabs(g->origin_x) + wx);
    double sy = 4.0 * DBL_EPSILON * (fabs(g->origin_y) + wy);
    int32_t c0, c1, r0, r1, cx, cy;

    if (fmin(ax, bx) < g->origin_x - sx || fmax(ax, bx) > g->origin_x + wx + sx ||
        fmin(ay, by) < g->origin_y - sy || fmax(ay, by) > g->origin_y + wy + sy) {
        return 0;
    }
    c0 = (int32_t)floor((fmin(ax, bx) - g->origin_x) / res) - 2;
    c1 = (int32_t)floor((fmax(ax, bx) - g->origin_x) / res) + 2;
    r0 = (int32_t)floor((fmin(ay, by) - g->origin_y) / res) - 2;
    r1 = (int32_t)floor((fmax(ay, by) - g->origin_y) / res) + 2;
    for (cy = r0 < 0 ? 0 : r0; cy <= r1 && cy < g->height; ++cy) {
        for (cx = c0 < 0 ? 0 : c0; cx <= c1 && cx < g->width; ++cx) {
            double x0 = g->origin_x + cx * res, y0 = g->origin_y + cy * res;
            if (g->blocked[(size_t)cy * (size_t)g->width + (size_t)cx] &&
                seg_box(ax, ay, bx, by, x0, y0, x0 + res, y0 + res) <= keep) {
                return 0;
            }
        }
    }
    return 1;
}

/* Circumradius of three points; HUGE_VAL when collinear. */
static double circumradius(const imoabc_sample_t *a, const imoabc_sample_t *b,
                           const imoabc_sample_t *c)
{
    double ab = pdist(a->x, a->y, b->x, b->y), bc = pdist(b->x, b->y, c->x, c->y);
    double ca = pdist(c->x, c->y, a->x, a->y);
    double area2 = fabs((b->x - a->x) * (c->y - a->y) - (b->y - a->y) * (c->x - a->x));

    return area2 == 0.0 ? HUGE_VAL : ab * bc * ca / (2.0 * area2);
}

/* Everything the curve must satisfy for path, R and the grid. */
static void check_curve(const imoabc_grid_t *g, const imoabc_path_t *path, double R,
                        const imoabc_curve_t *c)
{
    double s = 0.0, length = 0.0;
    int32_t k, kept = 0;

    assert_true(c->count >= 2 && c->count <= c->capacity);
    assert_true(c->sample[0].x == path->pt[0].x && c->sample[0].y == path->pt[0].y);
    assert_true(c->sample[c->count - 1].x == path->pt[path->count - 1].x &&
                c->sample[c->count - 1].y == path->pt[path->count - 1].y);
    assert_true(c->sample[0].s == 0.0);
    for (k = 0; k < c->count; ++k) {
        const imoabc_sample_t *a = &c->sample[k];
        kept += (a->flags & IMOABC_SAMPLE_KEPT) != 0;
        if (k > 0 && k + 1 < c->count && !(a->flags & IMOABC_SAMPLE_KEPT) && R > 0.0) {
            double rc = circumradius(&c->sample[k - 1], a, &c->sample[k + 1]);
            g_worst = fmin(g_worst, rc / R);
            if (rc < R * (1.0 - CURVE_TOL)) {
                fail_msg("circumradius %.12g < R %.12g at sample %d (%.9g, %.9g)", rc, R, (int)k,
                         a->x, a->y);
            }
        }
        assert_true(isfinite(a->heading_rad) && fabs(a->heading_rad) <= PI + 1e-12);
        if (R > 0.0) {
            assert_true(fabs(a->curvature) <= (1.0 + 1e-12) / R);
        } else {
            assert_true(a->curvature == 0.0);
        }
        if (k + 1 < c->count) {
            const imoabc_sample_t *b = &c->sample[k + 1];
            double d = pdist(a->x, a->y, b->x, b->y);
            assert_true(d > 0.0);
            if (!brute_free(g, a->x, a->y, b->x, b->y)) {
                fail_msg("sample gap %d (%.9g, %.9g)-(%.9g, %.9g) touches a blocked cell",
                         (int)k, a->x, a->y, b->x, b->y);
            }
            if (a->curvature != 0.0) {
                assert_true(d <= 0.5 * R * (1.0 + 1e-12));
                /* The arc of the chord, as s counts it. */
                s += 2.0 / fabs(a->curvature) * asin(fmin(1.0, 0.5 * d * fabs(a->curvature)));
            } else {
                s += d;
            }
            length += d;
            assert_true(fabs(b->s - s) <= 1e-9 * (1.0 + s));
        }
    }
    assert_int_equal(kept, c->kept);
    assert_true(fabs(c->obj.length - length) <= 1e-9 * length);
    assert_true(c->obj.safety >= 0.0);
}

/* ---- worlds and helpers -------------------------------------------------- */

/* 500 x 500 units in 10-unit cells; cells given as x0, y0, x1, y1 rects. */
static imoabc_grid_t field(const double *rects, int n)
{
    imoabc_grid_t g;
    imoabc_inflation_t inf;
    int i;

    assert_int_equal(imoabc_grid_init(&g, 50, 50, 10.0, 0.0, 0.0, gridbuf, sizeof gridbuf),
                     IMOABC_OK);
    for (i = 0; i < n; ++i) {
        assert_int_equal(imoabc_grid_add_rect(&g, rects[4 * i], rects[4 * i + 1],
                                              rects[4 * i + 2], rects[4 * i + 3]),
                         IMOABC_OK);
    }
    imoabc_inflation_default(&inf);
    assert_int_equal(imoabc_grid_finalize(&g, &inf), IMOABC_OK);
    return g;
}

static imoabc_path_t make_path(const double *xy, int n)
{
    imoabc_path_t p;
    int i;

    memset(&p, 0, sizeof p);
    p.count = n;
    for (i = 0; i < n; ++i) {
        p.pt[i].x = xy[2 * i];
        p.pt[i].y = xy[2 * i + 1];
    }
    return p;
}

static imoabc_smooth_config_t config(double R, double max_radius)
{
    imoabc_smooth_config_t cfg;
    imoabc_smooth_config_default(&cfg);
    cfg.min_radius = R;
    cfg.max_radius = max_radius;
    return cfg;
}

/* Smooth into the big buffer, check, and return the status. */
static imoabc_status_t smooth(const imoabc_grid_t *g, const imoabc_smooth_config_t *cfg,
                              const imoabc_path_t *p, imoabc_curve_t *c)
{
    imoabc_status_t st;

    assert_int_equal(imoabc_curve_init(c, samples, CAP), IMOABC_OK);
    st = imoabc_smooth_path(g, cfg, p, NULL, c);
    if (st == IMOABC_OK) {
        int32_t bound;
        check_curve(g, p, cfg->min_radius, c);
        assert_int_equal(imoabc_smooth_bound(g, cfg, p, &bound), IMOABC_OK);
        assert_true(bound >= c->count);
        assert_int_equal(c->needed, c->count);
    }
    return st;
}

static void near(double a, double b, double tol)
{
    if (fabs(a - b) > tol) {
        fail_msg("%.15g != %.15g (tolerance %g)", a, b, tol);
    }
}

/* Index of the sample at (x, y), -1 when none is within 1e-9. */
static int32_t find(const imoabc_curve_t *c, double x, double y)
{
    int32_t k;
    for (k = 0; k < c->count; ++k) {
        if (pdist(c->sample[k].x, c->sample[k].y, x, y) <= 1e-9) {
            return k;
        }
    }
    return -1;
}

/* Sampled length of an arc of radius r over phi in m equal pieces. */
static double chords(double r, double phi, int m)
{
    return (double)m * 2.0 * r * sin(0.5 * phi / (double)m);
}

/* ---- hand-worked cases ---------------------------------------------------- */

/* East 200, then north 200, R = 20 and no larger radius: the arc is centred
 * at (280, 120), tangent at (280, 100) and (300, 120), R tan(45 deg) = 20
 * from the corner. Pieces: ceil(R (pi / 2) / (R / 4)) = 7 (more than the
 * 4 of the pi / 8 rule and the 2 of the half-cell rule). */
static void test_right_angle(void **state)
{
    static const double xy[] = {100, 100, 300, 100, 300, 300};
    imoabc_grid_t g = field(NULL, 0);
    imoabc_path_t p = make_path(xy, 3);
    imoabc_smooth_config_t cfg = config(20.0, 20.0);
    imoabc_curve_t c;
    int32_t k, i1, i2;
    (void)state;

    assert_int_equal(smooth(&g, &cfg, &p, &c), IMOABC_OK);
    assert_int_equal(c.blends, 1);
    assert_int_equal(c.kept, 0);
    assert_int_equal(c.shrunk, 0);
    assert_true(c.min_radius_used == 20.0);
    i1 = find(&c, 280.0, 100.0);
    i2 = find(&c, 300.0, 120.0);
    assert_int_equal(i1, 1);
    assert_int_equal(i2, 8);
    assert_int_equal(c.count, 10);
    for (k = i1; k <= i2; ++k) {
        near(pdist(c.sample[k].x, c.sample[k].y, 280.0, 120.0), 20.0, 1e-9);
        near(c.sample[k].heading_rad, 0.5 * PI * (double)(k - i1) / 7.0, 1e-12);
    }
    near(c.sample[i1].curvature, 1.0 / 20.0, 1e-15);
    near(c.obj.length, 180.0 + 180.0 + chords(20.0, 0.5 * PI, 7), 1e-9);
    near(c.sample[c.count - 1].s, 360.0 + 10.0 * PI, 1e-9);
    /* A free field costs nothing. */
    assert_true(c.obj.safety == 0.0);

    /* Default config: the radius the deviation cap (R) allows,
     * R cos 45 / (1 - cos 45) = 48.28, tangent as long, from the corner. */
    cfg = config(20.0, 0.0);
    assert_int_equal(smooth(&g, &cfg, &p, &c), IMOABC_OK);
    near(c.min_radius_used, 20.0 * cos(0.25 * PI) / (1.0 - cos(0.25 * PI)), 1e-9);
    assert_true(find(&c, 300.0 - c.min_radius_used, 100.0) == 1);
    /* The middle of the arc passes R = max_deviation inside the corner. */
    {
        double best = HUGE_VAL;
        for (k = 0; k < c.count; ++k) {
            best = fmin(best, pdist(c.sample[k].x, c.sample[k].y, 300.0, 100.0));
        }
        near(best, 20.0, 1e-9);
    }
}

/* The corner at (300.5, 109.5) lies in a cell's corner. The middles of the
 * blends lie on the bisector, r (sqrt 2 - 1) from the vertex: (286.4, 123.6)
 * for the largest (48.28), (294.6, 115.4) for R = 20. The blocked cell
 * [280, 290] x [120, 130] holds the first but lies inside the R blend's
 * circle about (280.5, 129.5): the blend must shrink. Cells [280, 300] x
 * [110, 130] hold the middles of every radius in between but no point of
 * the polyline: the corner must be kept. */
static void test_tight_passage(void **state)
{
    static const double xy[] = {105.5, 109.5, 300.5, 109.5, 300.5, 305.5};
    static const double shrink_box[] = {280, 120, 290, 130};
    static const double keep_box[] = {280, 110, 300, 130};
    imoabc_grid_t g = field(shrink_box, 1);
    imoabc_path_t p = make_path(xy, 3);
    imoabc_smooth_config_t cfg = config(20.0, 0.0);
    imoabc_curve_t c;
    (void)state;

    assert_int_equal(smooth(&g, &cfg, &p, &c), IMOABC_OK);
    assert_int_equal(c.blends, 1);
    assert_int_equal(c.shrunk, 1);
    assert_int_equal(c.kept, 0);
    assert_true(c.min_radius_used >= 20.0 && c.min_radius_used < 48.0);

    g = field(keep_box, 1);
    assert_int_equal(imoabc_path_evaluate(&g, &p), IMOABC_OK);
    assert_int_equal(smooth(&g, &cfg, &p, &c), IMOABC_OK);
    assert_int_equal(c.blends, 0);
    assert_int_equal(c.kept, 1);
    assert_int_equal(c.count, 3);
    assert_true(c.sample[1].flags & IMOABC_SAMPLE_KEPT);
    assert_true(c.sample[1].x == 300.5 && c.sample[1].y == 109.5);
    near(c.sample[1].heading_rad, 0.5 * PI, 1e-15);
    /* Kept corners only: the polyline's own objectives, bit for bit. */
    assert_true(c.obj.length == p.obj.length && c.obj.safety == p.obj.safety);

    /* R larger than any free corridor: a 3-cell corridor (y 90..120, then
     * x 250..280) bending at a right angle at (265, 105). R = 30 fits
     * (centre (235, 135), 21 from the inner wall corner (250, 120), the arc
     * 9 beyond it); R = 60 would pass (247.4, 122.6), inside the wall, and
     * so would every larger radius: the corner is kept and the curve is the
     * (free) polyline, never a path through a wall. */
    {
        static const double walls[] = {0, 0, 500, 90, 0, 120, 250, 500, 280, 90, 500, 500};
        static const double zig[] = {15, 105, 265, 105, 265, 485};
        imoabc_path_t z = make_path(zig, 3);
        g = field(walls, 3);
        cfg = config(30.0, 0.0);
        assert_int_equal(smooth(&g, &cfg, &z, &c), IMOABC_OK);
        assert_int_equal(c.blends, 1);
        cfg = config(60.0, 0.0);
        assert_int_equal(smooth(&g, &cfg, &z, &c), IMOABC_OK);
        assert_int_equal(c.kept, 1);
        assert_int_equal(c.blends, 0);
        cfg = config(200.0, 0.0);
        assert_int_equal(smooth(&g, &cfg, &z, &c), IMOABC_OK);
        assert_int_equal(c.kept, 1);
        assert_int_equal(c.blends, 0);
    }
}

/* Right turns of 90 deg at (305, 105) and (305, 145), 40 = 2 R apart: two
 * quarter circles about (285, 125) that meet at (305, 125): a half circle. */
static void test_u_turn(void **state)
{
    static const double u[] = {105, 105, 305, 105, 305, 145, 105, 145};
    static const double narrow[] = {105, 105, 305, 105, 305, 135, 105, 135};
    static const double back[] = {105, 105, 305, 105, 155, 105};
    imoabc_grid_t g = field(NULL, 0);
    imoabc_path_t p = make_path(u, 4);
    imoabc_smooth_config_t cfg = config(20.0, 20.0);
    imoabc_curve_t c;
    int32_t k, i1, i2;
    (void)state;

    assert_int_equal(smooth(&g, &cfg, &p, &c), IMOABC_OK);
    assert_int_equal(c.blends, 2);
    assert_int_equal(c.kept, 0);
    i1 = find(&c, 285.0, 105.0);
    i2 = find(&c, 285.0, 145.0);
    assert_true(i1 == 1 && i2 == c.count - 2);
    for (k = i1; k <= i2; ++k) {
        near(pdist(c.sample[k].x, c.sample[k].y, 285.0, 125.0), 20.0, 1e-9);
    }
    assert_int_equal(find(&c, 305.0, 125.0), i1 + 7);
    near(c.obj.length, 180.0 + 180.0 + 2.0 * chords(20.0, 0.5 * PI, 7), 1e-9);

    /* 30 apart: both smallest blends do not fit the middle leg; one corner
     * (the second, for equal needs) is kept, the other blended. */
    p = make_path(narrow, 4);
    assert_int_equal(smooth(&g, &cfg, &p, &c), IMOABC_OK);
    assert_int_equal(c.blends, 1);
    assert_int_equal(c.kept, 1);
    assert_true(c.sample[find(&c, 305.0, 135.0)].flags & IMOABC_SAMPLE_KEPT);

    /* A reversal cannot be blended: the robot turns in place. */
    p = make_path(back, 3);
    assert_int_equal(smooth(&g, &cfg, &p, &c), IMOABC_OK);
    assert_int_equal(c.count, 3);
    assert_int_equal(c.kept, 1);
    assert_true(c.sample[1].flags & IMOABC_SAMPLE_KEPT);
    near(c.sample[1].heading_rad, PI, 1e-15);
}

/* Legs shorter than the blend would like: the radius shrinks to what they
 * allow; shorter than R tan(phi / 2): the corner is kept. */
static void test_short_legs(void **state)
{
    static const double mid[] = {105, 105, 145, 105, 145, 145};
    static const double tiny[] = {105, 105, 120, 105, 120, 120};
    imoabc_grid_t g = field(NULL, 0);
    imoabc_path_t p = make_path(mid, 3);
    imoabc_smooth_config_t cfg = config(20.0, 0.0);
    imoabc_curve_t c;
    (void)state;

    /* 40-unit legs, the whole of each: r = 40 / tan(45 deg), the arc from
     * the start to the goal. */
    assert_int_equal(smooth(&g, &cfg, &p, &c), IMOABC_OK);
    assert_int_equal(c.blends, 1);
    near(c.min_radius_used, 40.0, 1e-9);
    assert_int_equal(c.shrunk, 0);
    assert_true(c.sample[0].curvature != 0.0);

    p = make_path(tiny, 3);
    assert_int_equal(smooth(&g, &cfg, &p, &c), IMOABC_OK);
    assert_int_equal(c.blends, 0);
    assert_int_equal(c.kept, 1);
    assert_int_equal(c.count, 3);
}

/* Straight paths come back as they are, with the path's own objectives. */
static void test_straight(void **state)
{
    static const double two[] = {105, 105, 405, 305};
    static const double three[] = {105, 105, 255, 205, 405, 305};
    static const double box[] = {300, 200, 340, 220};
    imoabc_grid_t g = field(box, 1);
    imoabc_path_t p = make_path(two, 2);
    imoabc_smooth_config_t cfg = config(20.0, 0.0);
    imoabc_curve_t c;
    (void)state;

    assert_int_equal(imoabc_path_evaluate(&g, &p), IMOABC_OK);
    assert_int_equal(smooth(&g, &cfg, &p, &c), IMOABC_OK);
    assert_int_equal(c.count, 2);
    assert_int_equal(c.blends + c.kept, 0);
    assert_true(c.obj.length == p.obj.length && c.obj.safety == p.obj.safety);
    assert_true(c.obj.safety > 0.0);
    near(c.sample[0].heading_rad, atan2(200.0, 300.0), 1e-15);
    p = make_path(three, 3);
    assert_int_equal(smooth(&g, &cfg, &p, &c), IMOABC_OK);
    assert_int_equal(c.count, 2);
}

/* Repeats, R = 0, every error and the capacity rule. */
static void test_degenerate_and_errors(void **state)
{
    static const double dup[] = {105, 105, 105, 105, 305, 105, 305, 105, 305, 305, 305, 305};
    static const double corner[] = {105, 105, 305, 105, 305, 305};
    static const double wall[] = {200, 0, 210, 200};
    imoabc_grid_t g = field(NULL, 0), blocked = field(NULL, 0), raw;
    imoabc_path_t p = make_path(dup, 6), q;
    imoabc_smooth_config_t cfg = config(20.0, 20.0), bad;
    imoabc_curve_t c, small;
    imoabc_sample_t few[4];
    int32_t n, bound;
    (void)state;

    assert_int_equal(smooth(&g, &cfg, &p, &c), IMOABC_OK);
    assert_int_equal(c.blends, 1);
    n = c.count;

    /* R = 0: the polyline, repeats written once, corners kept; its objectives
     * are the path's. */
    q = make_path(corner, 3);
    assert_int_equal(imoabc_path_evaluate(&g, &q), IMOABC_OK);
    cfg = config(0.0, 0.0);
    assert_int_equal(smooth(&g, &cfg, &p, &c), IMOABC_OK);
    assert_int_equal(c.count, 3);
    assert_int_equal(c.kept, 1);
    assert_true(c.obj.length == q.obj.length && c.obj.safety == q.obj.safety);
    assert_int_equal(imoabc_smooth_bound(&g, &cfg, &p, &bound), IMOABC_OK);
    assert_int_equal(bound, 3);

    /* Capacity: too small a buffer says how many samples are needed. */
    cfg = config(20.0, 20.0);
    assert_int_equal(imoabc_curve_init(&small, few, 4), IMOABC_OK);
    assert_int_equal(imoabc_smooth_path(&g, &cfg, &p, NULL, &small), IMOABC_ERR_CAPACITY);
    assert_int_equal(small.count, 0);
    assert_int_equal(small.needed, n);
    assert_int_equal(imoabc_curve_init(&small, samples, n - 1), IMOABC_OK);
    assert_int_equal(imoabc_smooth_path(&g, &cfg, &p, NULL, &small), IMOABC_ERR_CAPACITY);
    assert_int_equal(small.needed, n);
    assert_int_equal(imoabc_curve_init(&small, samples, n), IMOABC_OK);
    assert_int_equal(imoabc_smooth_path(&g, &cfg, &p, NULL, &small), IMOABC_OK);
    assert_int_equal(small.count, n);

    /* Bad input: INVAL. */
    assert_int_equal(imoabc_curve_init(NULL, samples, 10), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_curve_init(&c, NULL, 10), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_curve_init(&c, samples, 1), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_curve_init(&c, samples, CAP), IMOABC_OK);
    assert_int_equal(imoabc_smooth_path(NULL, &cfg, &p, NULL, &c), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_smooth_path(&g, NULL, &p, NULL, &c), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_smooth_path(&g, &cfg, NULL, NULL, &c), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_smooth_path(&g, &cfg, &p, NULL, NULL), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_smooth_bound(&g, &cfg, &p, NULL), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_smooth_config_check(NULL), IMOABC_ERR_INVAL);
    bad = cfg, bad.min_radius = -1.0;
    assert_int_equal(imoabc_smooth_path(&g, &bad, &p, NULL, &c), IMOABC_ERR_INVAL);
    bad = cfg, bad.min_radius = NAN;
    assert_int_equal(imoabc_smooth_config_check(&bad), IMOABC_ERR_INVAL);
    bad = cfg, bad.max_radius = 10.0;
    assert_int_equal(imoabc_smooth_config_check(&bad), IMOABC_ERR_INVAL);
    bad = cfg, bad.max_deviation = -1.0;
    assert_int_equal(imoabc_smooth_config_check(&bad), IMOABC_ERR_INVAL);
    bad = cfg, bad.sample_step = 10.5;
    assert_int_equal(imoabc_smooth_config_check(&bad), IMOABC_ERR_INVAL);
    bad = cfg, bad.sample_step = INFINITY;
    assert_int_equal(imoabc_smooth_config_check(&bad), IMOABC_ERR_INVAL);
    bad = config(0.0, 0.0), bad.sample_step = 1.0;
    assert_int_equal(imoabc_smooth_config_check(&bad), IMOABC_ERR_INVAL);
    bad = cfg, bad.sample_step = 10.0;
    assert_int_equal(imoabc_smooth_config_check(&bad), IMOABC_OK);
    q = make_path(corner, 1);
    assert_int_equal(imoabc_smooth_path(&g, &cfg, &q, NULL, &c), IMOABC_ERR_INVAL);
    q = make_path(corner, 3);
    q.pt[1].x = NAN;
    assert_int_equal(imoabc_smooth_path(&g, &cfg, &q, NULL, &c), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_smooth_bound(&g, &cfg, &q, &bound), IMOABC_ERR_INVAL);
    q = make_path(dup, 2); /* two equal points */
    assert_int_equal(imoabc_smooth_path(&g, &cfg, &q, NULL, &c), IMOABC_ERR_INVAL);
    q = make_path(corner, 3);
    q.count = IMOABC_MAX_PATH_POINTS + 1;
    assert_int_equal(imoabc_smooth_path(&g, &cfg, &q, NULL, &c), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_grid_init(&raw, 10, 10, 10.0, 0.0, 0.0, gridbuf, sizeof gridbuf),
                     IMOABC_OK);
    q = make_path(corner, 3);
    assert_int_equal(imoabc_smooth_path(&raw, &cfg, &q, NULL, &c), IMOABC_ERR_INVAL);
    assert_int_equal(c.count, 0);

    /* A polyline through a wall: COLLISION, nothing written. */
    blocked = field(wall, 1);
    assert_int_equal(imoabc_smooth_path(&blocked, &cfg, &q, NULL, &c), IMOABC_ERR_COLLISION);
    assert_int_equal(c.count, 0);
    /* And a point off the map. */
    g = field(NULL, 0);
    q.pt[2].y = 600.0;
    assert_int_equal(imoabc_smooth_path(&g, &cfg, &q, NULL, &c), IMOABC_ERR_COLLISION);
}

/* The radius from the robot: 0.3 m/s at 3 rad/s is 0.1 m (the wheels allow
 * 0.045 m at that speed), 10 units of 1 cm. */
static void test_radius_for_robot(void **state)
{
    imoabc_robot_t robot;
    double r;
    (void)state;

    imoabc_robot_default(&robot);
    assert_int_equal(imoabc_smooth_radius_for_robot(&robot, 0.3, 3.0, 0.01, &r), IMOABC_OK);
    near(r, 10.0, 1e-12);
    /* At 0.4 m/s the outer wheel binds: 0.5 * 0.045 * 0.4 / 0.05 = 0.18 m. */
    assert_int_equal(imoabc_smooth_radius_for_robot(&robot, 0.4, 10.0, 1.0, &r), IMOABC_OK);
    near(r, 0.18, 1e-12);
    assert_int_equal(imoabc_smooth_radius_for_robot(&robot, 0.45, 3.0, 0.01, &r),
                     IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_smooth_radius_for_robot(&robot, 0.0, 3.0, 0.01, &r),
                     IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_smooth_radius_for_robot(&robot, 0.3, NAN, 0.01, &r),
                     IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_smooth_radius_for_robot(&robot, 0.3, 3.0, 0.0, &r),
                     IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_smooth_radius_for_robot(NULL, 0.3, 3.0, 0.01, &r),
                     IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_smooth_radius_for_robot(&robot, 0.3, 3.0, 0.01, NULL),
                     IMOABC_ERR_INVAL);
    robot.track_width_m = -1.0;
    assert_int_equal(imoabc_smooth_radius_for_robot(&robot, 0.3, 3.0, 0.01, &r),
                     IMOABC_ERR_INVAL);
}

/* ---- random polylines ------------------------------------------------------ */

static uint64_t g_rng = 0x9e3779b97f4a7c15ull;

static double uniform(double lo, double hi)
{
    g_rng ^= g_rng << 13;
    g_rng ^= g_rng >> 7;
    g_rng ^= g_rng << 17;
    return lo + (hi - lo) * (double)(g_rng >> 11) * (1.0 / 9007199254740992.0);
}

/* Seeded random fields and polylines, random robot radii and configs (R
 * from a tenth of a cell to 8 cells, caps, steps): whatever the smoother returns for a free
 * polyline passes the checker, and it says COLLISION exactly when the
 * polyline collides. Some vertices are snapped to cell corners and edges,
 * where the traversal's closed-cell rule matters most. */
static void test_random_polylines(void **state)
{
    double rects[4 * 12];
    int32_t trial, ok = 0, blends = 0, kept = 0;
    (void)state;

    for (trial = 0; trial < 3000; ++trial) {
        imoabc_grid_t g;
        imoabc_path_t p;
        imoabc_smooth_config_t cfg;
        imoabc_curve_t c;
        imoabc_status_t st;
        int i, nr = (int)uniform(0.0, 12.0), n = 2 + (int)uniform(0.0, 8.0);

        for (i = 0; i < nr; ++i) {
            double x = 10.0 * floor(uniform(0.0, 48.0)), y = 10.0 * floor(uniform(0.0, 48.0));
            rects[4 * i] = x, rects[4 * i + 1] = y;
            rects[4 * i + 2] = x + 10.0 * floor(uniform(1.0, 8.0));
            rects[4 * i + 3] = y + 10.0 * floor(uniform(1.0, 8.0));
            rects[4 * i + 2] = fmin(rects[4 * i + 2], 500.0);
            rects[4 * i + 3] = fmin(rects[4 * i + 3], 500.0);
        }
        g = field(rects, nr);
        if (uniform(0.0, 1.0) < 0.3) {
            imoabc_inflation_t inf;
            imoabc_inflation_default(&inf);
            assert_int_equal(imoabc_grid_set_robot_radius(&g, uniform(0.0, 25.0)), IMOABC_OK);
            assert_int_equal(imoabc_grid_finalize(&g, &inf), IMOABC_OK);
        }
        memset(&p, 0, sizeof p);
        p.count = n;
        for (i = 0; i < n; ++i) {
            p.pt[i].x = uniform(1.0, 499.0);
            p.pt[i].y = uniform(1.0, 499.0);
            if (uniform(0.0, 1.0) < 0.2) {
                p.pt[i].x = 10.0 * floor(p.pt[i].x / 10.0);
            }
            if (uniform(0.0, 1.0) < 0.2) {
                p.pt[i].y = 10.0 * floor(p.pt[i].y / 10.0);
            }
        }
        imoabc_smooth_config_default(&cfg);
        cfg.min_radius = uniform(1.0, 80.0);
        cfg.max_radius = uniform(0.0, 1.0) < 0.3 ? cfg.min_radius * uniform(1.0, 3.0) : 0.0;
        cfg.max_deviation = uniform(0.0, 1.0) < 0.3 ? uniform(0.0, 100.0) : 0.0;
        cfg.sample_step = uniform(0.0, 1.0) < 0.3 ? uniform(0.05, 0.5) * cfg.min_radius : 0.0;
        st = smooth(&g, &cfg, &p, &c);
        if (st == IMOABC_OK) {
            ++ok;
            blends += c.blends;
            kept += c.kept;
        } else {
            assert_int_equal(st, IMOABC_ERR_COLLISION);
            assert_int_equal(imoabc_path_evaluate(&g, &p), IMOABC_ERR_COLLISION);
        }
    }
    print_message("random: %d free polylines smoothed, %d blends, %d kept corners\n", (int)ok,
                  (int)blends, (int)kept);
    assert_true(ok > 300 && blends > 300);
}

/* ---- the real planner's Pareto paths --------------------------------------- */

typedef struct {
    imoabc_map_info_t info;
    imoabc_grid_t grid;
    unsigned char *buf;
} world_t;

static int load_world(world_t *w, const char *file, double robot_radius)
{
    imoabc_map_error_t err;
    size_t n;
    FILE *fp = fopen(file, "rb");

    if (fp == NULL) {
        return 0;
    }
    (void)fclose(fp);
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
    if (robot_radius > 0.0) {
        assert_int_equal(imoabc_grid_set_robot_radius(&w->grid, robot_radius), IMOABC_OK);
        assert_int_equal(imoabc_grid_finalize(&w->grid, &w->info.inflation), IMOABC_OK);
    }
    return 1;
}

/* The first cell centre, scanning rows from one corner, with clearance. */
static imoabc_point_t clear_point(const imoabc_grid_t *g, int from_top, double clearance)
{
    int32_t r, cx, cy;
    imoabc_point_t q = {0.0, 0.0};

    for (r = 0; r < g->height * g->width; ++r) {
        cy = from_top ? g->height - 1 - r / g->width : r / g->width;
        cx = from_top ? g->width - 1 - r % g->width : r % g->width;
        q.x = g->origin_x + (cx + 0.5) * g->resolution;
        q.y = g->origin_y + (cy + 0.5) * g->resolution;
        if (imoabc_grid_point_free(g, q) && imoabc_grid_clearance_at(g, q) >= clearance) {
            return q;
        }
    }
    fail_msg("no clear point");
    return q;
}

/* Plan with IMO-ABC, smooth every Pareto path at each R, check each. */
static int32_t smooth_front(const world_t *w, imoabc_point_t start, imoabc_point_t goal,
                            const double *radii, int nr, int32_t *blends, int32_t *kept)
{
    static imoabc_abc_t pl;
    imoabc_abc_config_t cfg;
    imoabc_result_t res;
    imoabc_segcache_t cache;
    void *buf;
    size_t n;
    int32_t i, checked = 0;
    int ri;

    imoabc_abc_config_default(&cfg);
    cfg.seed = 1;
    cfg.has_nadir = w->info.has_nadir;
    cfg.nadir = w->info.nadir;
    n = imoabc_abc_size(&cfg);
    buf = malloc(n);
    assert_non_null(buf);
    assert_int_equal(imoabc_abc_init(&pl, &cfg, &w->grid, start, goal, buf, n), IMOABC_OK);
    assert_int_equal(imoabc_abc_run(&pl), IMOABC_OK);
    assert_int_equal(imoabc_abc_result(&pl, &res), IMOABC_OK);
    assert_true(res.count > 0);
    assert_int_equal(imoabc_segcache_init(&cache, entries, 1u << 12), IMOABC_OK);
    for (ri = 0; ri < nr; ++ri) {
        imoabc_smooth_config_t sc = config(radii[ri], 0.0);
        for (i = 0; i < res.count; ++i) {
            imoabc_curve_t c;
            assert_int_equal(imoabc_curve_init(&c, samples, CAP), IMOABC_OK);
            heapcount_enabled = 1;
            assert_int_equal(imoabc_smooth_path(&w->grid, &sc, &res.paths[i], &cache, &c),
                             IMOABC_OK);
            heapcount_enabled = 0;
            check_curve(&w->grid, &res.paths[i], radii[ri], &c);
            *blends += c.blends;
            *kept += c.kept;
            ++checked;
        }
    }
    assert_int_equal(heapcount_calls, 0);
    free(buf);
    return checked;
}

static void test_pareto_paths_on_maps(void **state)
{
    static const char *const maps[] = {"maps/map1.map", "maps/map2.map", "maps/map3.map",
                                       "maps/map4.map"};
    static const double radii[] = {10.0, 25.0, 60.0};
    world_t w;
    int m;
    (void)state;

    for (m = 0; m < 4; ++m) {
        int rr;
        for (rr = 0; rr < 2; ++rr) {
            int32_t blends = 0, kept = 0, n;
            assert_true(load_world(&w, maps[m], rr == 0 ? 0.0 : 4.6));
            n = smooth_front(&w, w.info.start, w.info.goal, radii, 3, &blends, &kept);
            print_message("%s robot radius %.1f: %d curves, %d blends, %d kept corners\n",
                          maps[m], rr == 0 ? 0.0 : 4.6, (int)n, (int)blends, (int)kept);
            assert_true(blends > 0);
            free(w.buf);
        }
    }
}

/* The ROS map (5 cm cells, metres), from ../shared/maps as the other tests
 * find it. */
static void test_pareto_paths_on_ros_map(void **state)
{
    static const double radii[] = {0.15, 0.4};
    world_t w;
    int32_t blends = 0, kept = 0, n;
    (void)state;

    if (!load_world(&w, "../shared/maps/ros/smoothers_world.yaml", 0.1)) {
        skip(); /* ../shared is absent */
    }
    n = smooth_front(&w, clear_point(&w.grid, 0, 0.5), clear_point(&w.grid, 1, 0.5), radii, 2,
                     &blends, &kept);
    print_message("ROS map: %d curves, %d blends, %d kept corners\n", (int)n, (int)blends,
                  (int)kept);
    print_message("least circumradius / R so far: 1 - %.3g\n", 1.0 - g_worst);
    assert_true(blends > 0);
    free(w.buf);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_right_angle),
        cmocka_unit_test(test_tight_passage),
        cmocka_unit_test(test_u_turn),
        cmocka_unit_test(test_short_legs),
        cmocka_unit_test(test_straight),
        cmocka_unit_test(test_degenerate_and_errors),
        cmocka_unit_test(test_radius_for_robot),
        cmocka_unit_test(test_random_polylines),
        cmocka_unit_test(test_pareto_paths_on_maps),
        cmocka_unit_test(test_pareto_paths_on_ros_map),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
