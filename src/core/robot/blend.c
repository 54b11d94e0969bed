/*
 * blend.c - one corner blend: the arc tangent to both legs, its samples and
 * its collision check (core/robot/blend.h, docs/smoothing.md).
 */
#include "blend.h"

#include <math.h>

#define MAX_STEP_RAD (IMOABC_BLEND_PI / 8) /* largest heading change between samples */
#define GAP_CELLS 0.49                     /* bound on (tangent polygon - chord) gap, cells */

void imoabc_blend_corner(imoabc_point_t a, imoabc_point_t v, imoabc_point_t b,
                         imoabc_blend_corner_t *c)
{
    double cross, dot;

    c->v = v;
    c->len_in = sqrt((v.x - a.x) * (v.x - a.x) + (v.y - a.y) * (v.y - a.y));
    c->len_out = sqrt((b.x - v.x) * (b.x - v.x) + (b.y - v.y) * (b.y - v.y));
    c->ux_in = (v.x - a.x) / c->len_in;
    c->uy_in = (v.y - a.y) / c->len_in;
    c->ux_out = (b.x - v.x) / c->len_out;
    c->uy_out = (b.y - v.y) / c->len_out;
    cross = c->ux_in * c->uy_out - c->uy_in * c->ux_out;
    dot = c->ux_in * c->ux_out + c->uy_in * c->uy_out;
    c->phi = atan2(fabs(cross), dot);
    c->side = cross >= 0.0 ? 1.0 : -1.0;
}

int32_t imoabc_blend_room(const imoabc_blend_corner_t *c, double min_radius, double max_radius,
                          double deviation, double *t_min, double *t_want)
{
    double h = 0.5 * c->phi, t;

    if (c->phi >= IMOABC_BLEND_PI - IMOABC_BLEND_REVERSAL_RAD) {
        return 0;
    }
    /* A blend of radius r passes r (1 - cos h) / cos h inside the vertex,
     * with tangent length t = r tan h: deviation d allows t = d / tan(h / 2). */
    *t_min = min_radius * tan(h);
    t = fmin(deviation / tan(0.5 * h), fmin(c->len_in, c->len_out));
    if (max_radius > 0.0) {
        t = fmin(t, max_radius * tan(h));
    }
    *t_want = fmax(t, *t_min);
    return *t_min <= c->len_in && *t_min <= c->len_out;
}

double imoabc_blend_pieces(double r, double phi, double step, double resolution)
{
    /* The tangent polygon is r sin^2(d / 2) / cos(d / 2) outside a chord of
     * d; with d <= pi / 8, cos(d / 2) >= 0.98. */
    double gap = sqrt(fmin(1.0, GAP_CELLS * 0.98 * resolution / r));
    double m = fmax(ceil(r * phi / step), ceil(phi / MAX_STEP_RAD));

    return fmax(1.0, fmax(m, ceil(phi / (2.0 * asin(gap)))));
}

void imoabc_blend_arc(const imoabc_blend_corner_t *c, double r, int32_t m, imoabc_blend_arc_t *a)
{
    double t = r * tan(0.5 * c->phi);

    a->r = r;
    a->side = c->side;
    a->m = m;
    a->dtheta = c->phi / (double)m;
    a->theta0 = atan2(c->uy_in, c->ux_in);
    a->t1.x = c->v.x - t * c->ux_in;
    a->t1.y = c->v.y - t * c->uy_in;
    a->t2.x = c->v.x + t * c->ux_out;
    a->t2.y = c->v.y + t * c->uy_out;
    /* The centre is r along the normal of the incoming leg, on the inside. */
    a->cx = a->t1.x - c->side * r * c->uy_in;
    a->cy = a->t1.y + c->side * r * c->ux_in;
}

/* The point at heading theta0 + side * k * dtheta, rho from the centre:
 * samples are at rho = r, the tangents' corners at r / cos(dtheta / 2). */
static imoabc_point_t arc_point(const imoabc_blend_arc_t *a, double k, double rho)
{
    double th = a->theta0 + a->side * k * a->dtheta;
    imoabc_point_t q;

    q.x = a->cx + a->side * rho * sin(th);
    q.y = a->cy - a->side * rho * cos(th);
    return q;
}

imoabc_point_t imoabc_blend_sample(const imoabc_blend_arc_t *a, int32_t k)
{
    return k == 0 ? a->t1 : k == a->m ? a->t2 : arc_point(a, (double)k, a->r);
}

double imoabc_blend_heading(const imoabc_blend_arc_t *a, int32_t k)
{
    return a->theta0 + a->side * (double)k * a->dtheta;
}

static int32_t same_point(imoabc_point_t a, imoabc_point_t b)
{
    return a.x == b.x && a.y == b.y;
}

int32_t imoabc_blend_free(const imoabc_grid_t *grid, const imoabc_blend_arc_t *a,
                          imoabc_point_t lead_in, imoabc_point_t lead_out,
                          imoabc_segcache_t *cache)
{
    double rho = a->r / cos(0.5 * a->dtheta);
    imoabc_point_t prev = a->t1, x;
    int32_t k;

    if ((!same_point(lead_in, a->t1) &&
         !imoabc_segment_free_cached(grid, lead_in, a->t1, cache)) ||
        (!same_point(a->t2, lead_out) && !imoabc_segment_free(grid, a->t2, lead_out))) {
        return 0;
    }
    for (k = 1; k <= a->m; ++k) {
        if (!imoabc_segment_free_cached(grid, imoabc_blend_sample(a, k - 1),
                                        imoabc_blend_sample(a, k), cache)) {
            return 0;
        }
    }
    for (k = 1; k <= a->m; ++k) {
        x = arc_point(a, (double)k - 0.5, rho);
        if (!imoabc_segment_free(grid, prev, x)) {
            return 0;
        }
        prev = x;
    }
    return imoabc_segment_free(grid, prev, a->t2);
}
