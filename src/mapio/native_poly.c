/*
 * native_poly.c - the polygons of native maps: the convexity check that
 * explains what is wrong with a polygon, and its area clipped to the map.
 */
#include <math.h>
#include <string.h>

#include "imoabc/grid.h"
#include "mapio/mapio_internal.h"

/* Why the polygon v[0..n) is not a simple convex polygon, or NULL. vertex
 * receives the 1-based vertex the problem is at (0 when global). Vertices
 * on a straight edge are allowed; *kept receives the others, in order, so
 * that the rasterizer sees a strictly convex polygon. */
const char *imoabc_mapio_polygon_problem(const imoabc_point_t *v, int32_t n, int32_t *vertex,
                                         imoabc_point_t *kept, int32_t *n_kept)
{
    double minx = v[0].x, maxx = v[0].x, miny = v[0].y, maxy = v[0].y;
    double scale, turning = 0.0;
    int32_t i, pos = 0, neg = 0, back = 0;

    *vertex = 0;
    *n_kept = 0;
    for (i = 1; i < n; i++) {
        minx = fmin(minx, v[i].x);
        maxx = fmax(maxx, v[i].x);
        miny = fmin(miny, v[i].y);
        maxy = fmax(maxy, v[i].y);
    }
    scale = fmax(maxx - minx, maxy - miny);
    for (i = 0; i < n; i++) {
        const imoabc_point_t *a = &v[i];
        const imoabc_point_t *b = &v[(i + 1) % n];
        if (fabs(a->x - b->x) <= 1e-12 * scale && fabs(a->y - b->y) <= 1e-12 * scale) {
            *vertex = i + 1;
            return "two consecutive vertices coincide (leave out a repeated closing vertex)";
        }
    }
    for (i = 0; i < n; i++) {
        const imoabc_point_t *a = &v[(i + n - 1) % n];
        const imoabc_point_t *b = &v[i];
        const imoabc_point_t *c = &v[(i + 1) % n];
        double e1x = b->x - a->x, e1y = b->y - a->y;
        double e2x = c->x - b->x, e2y = c->y - b->y;
        double cr = e1x * e2y - e1y * e2x;
        double dt = e1x * e2x + e1y * e2y;
        double tol = 1e-12 * hypot(e1x, e1y) * hypot(e2x, e2y);
        if (fabs(cr) <= tol) {
            if (dt < 0.0 && back == 0) {
                back = i + 1;
            }
            continue; /* a vertex on a straight edge: left out */
        }
        if (cr > 0.0) {
            pos++;
        } else {
            neg++;
        }
        turning += atan2(fabs(cr), dt);
        kept[(*n_kept)++] = *b;
    }
    if (pos + neg == 0) {
        return "polygon has zero area (all vertices on one line)";
    }
    if (back != 0) {
        *vertex = back;
        return "an edge doubles back on the previous one";
    }
    if (pos != 0 && neg != 0) {
        return "polygon is not convex (it turns both ways)";
    }
    /* A convex polygon turns once around; a star whose turns all have the
     * same sign turns twice or more and crosses itself. */
    if (turning > 2.0 * IMOABC_PI + 1e-6) {
        return "polygon is self-intersecting (it winds around more than once)";
    }
    return NULL;
}

/* Area of the polygon v[0..n) clipped to the rectangle [x0,x1] x [y0,y1]
 * (Sutherland-Hodgman; a convex polygon gains at most one vertex per side). */
double imoabc_mapio_clipped_area(const imoabc_point_t *v, int32_t n, double x0, double y0,
                                 double x1, double y1)
{
    imoabc_point_t a[IMOABC_MAX_POLY_VERTICES + 8];
    imoabc_point_t b[IMOABC_MAX_POLY_VERTICES + 8];
    int32_t na = n, nb, side, i;
    double area2 = 0.0;

    memcpy(a, v, (size_t)n * sizeof *v);
    for (side = 0; side < 4; side++) {
        nb = 0;
        for (i = 0; i < na && nb < IMOABC_MAX_POLY_VERTICES + 6; i++) {
            imoabc_point_t p = a[i];
            imoabc_point_t q = a[(i + 1) % na];
            /* Signed distance inside the side's half-plane. */
            double dp, dq;
            switch (side) {
            case 0: dp = p.x - x0; dq = q.x - x0; break;
            case 1: dp = x1 - p.x; dq = x1 - q.x; break;
            case 2: dp = p.y - y0; dq = q.y - y0; break;
            default: dp = y1 - p.y; dq = y1 - q.y; break;
            }
            if (dp >= 0.0) {
                b[nb++] = p;
            }
            if ((dp >= 0.0) != (dq >= 0.0)) {
                double s = dp / (dp - dq);
                b[nb].x = p.x + s * (q.x - p.x);
                b[nb].y = p.y + s * (q.y - p.y);
                nb++;
            }
        }
        if (nb < 3) {
            return 0.0;
        }
        memcpy(a, b, (size_t)nb * sizeof *b);
        na = nb;
    }
    for (i = 0; i < na; i++) {
        area2 += a[i].x * a[(i + 1) % na].y - a[(i + 1) % na].x * a[i].y;
    }
    return 0.5 * fabs(area2);
}
