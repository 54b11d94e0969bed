/* followed.c - the path a robot was told to follow, and distances to it (followed.h). */
#include "lcm/followed.h"

#include <math.h>
#include <stddef.h>

#define TWO_PI 6.28318530717958647692

void imoabc_followed_init(imoabc_followed_t *f, double *x, double *y, double *k, int32_t cap)
{
    f->x = x;
    f->y = y;
    f->k = k;
    f->cap = cap;
    f->n = 0;
    f->kept = 0;
}

int imoabc_followed_from_set(imoabc_followed_t *f, const imoabc_pareto_set_t *m)
{
    int32_t i, s = m->follow_index;

    if (s < 0 || s >= m->num_paths) {
        return 0;
    }
    if (m->num_curves == m->num_paths) {
        const imoabc_pareto_curve_t *c = &m->curves[s];
        if (c->num_samples > f->cap) {
            return -1;
        }
        f->kept = 0;
        for (i = 0; i < c->num_samples; ++i) {
            f->x[i] = c->x[i];
            f->y[i] = c->y[i];
            f->k[i] = c->curvature[i];
            f->kept += i > 0 && i + 1 < c->num_samples && c->kept[i] != 0;
        }
        f->n = c->num_samples;
        return 1;
    }
    if (m->paths[s].num_points > f->cap) {
        return -1;
    }
    for (i = 0; i < m->paths[s].num_points; ++i) {
        f->x[i] = m->paths[s].x[i];
        f->y[i] = m->paths[s].y[i];
        f->k[i] = 0.0;
    }
    f->n = m->paths[s].num_points;
    f->kept = 0;
    return 1;
}

/* Distance from (x, y) to the arc of curvature k from a to b (the shorter
 * one, to the left of the chord's direction for k > 0), or to the chord
 * when k is 0 or too large for the chord; outside the arc's angle the
 * nearer end is as near as the arc gets. */
static double piece_distance(double ax, double ay, double bx, double by, double k, double x,
                             double y)
{
    double dx = bx - ax, dy = by - ay, l2 = dx * dx + dy * dy, c = sqrt(l2), t = 0.0;

    if (k != 0.0 && c > 0.0 && 0.5 * c * fabs(k) <= 1.0) {
        double rho = 1.0 / fabs(k), sg = k > 0.0 ? 1.0 : -1.0;
        double h = sqrt(fmax(rho * rho - 0.25 * l2, 0.0));
        double cx = 0.5 * (ax + bx) - sg * h * dy / c, cy = 0.5 * (ay + by) + sg * h * dx / c;
        double ca = atan2(ay - cy, ax - cx), cb = atan2(by - cy, bx - cx);
        double cp = atan2(y - cy, x - cx);
        double span = remainder(sg * (cb - ca), TWO_PI);
        double at = remainder(sg * (cp - ca), TWO_PI);
        if (span < 0.0) {
            span += TWO_PI;
        }
        if (at < 0.0) {
            at += TWO_PI;
        }
        if (at <= span) {
            return fabs(hypot(x - cx, y - cy) - rho);
        }
        return fmin(hypot(x - ax, y - ay), hypot(x - bx, y - by));
    }
    if (l2 > 0.0) {
        t = ((x - ax) * dx + (y - ay) * dy) / l2;
        t = t < 0.0 ? 0.0 : t > 1.0 ? 1.0 : t;
    }
    return hypot(x - (ax + t * dx), y - (ay + t * dy));
}

double imoabc_followed_distance(const imoabc_followed_t *f, double x, double y)
{
    double best = HUGE_VAL;
    int32_t i;

    if (f->n < 2) {
        return NAN;
    }
    for (i = 0; i + 1 < f->n; ++i) {
        best = fmin(best, piece_distance(f->x[i], f->y[i], f->x[i + 1], f->y[i + 1], f->k[i], x,
                                         y));
    }
    return best;
}

double imoabc_followed_length(const imoabc_followed_t *f)
{
    double len = 0.0;
    int32_t i;

    for (i = 0; i + 1 < f->n; ++i) {
        double c = hypot(f->x[i + 1] - f->x[i], f->y[i + 1] - f->y[i]);
        double h = 0.5 * c * fabs(f->k[i]);
        len += f->k[i] != 0.0 && h <= 1.0 ? 2.0 * asin(h) / fabs(f->k[i]) : c;
    }
    return len;
}
