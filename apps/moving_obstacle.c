/*
 * apps/moving_obstacle.c - scripted moving boxes (moving_obstacle.h).
 */
#include "moving_obstacle.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "cli.h"

/* A box edge within this fraction of a cell of a cell edge is on it: the
 * sums origin + k * resolution of a script written in cells must not take
 * the next cell for a rounding error. */
#define EDGE_EPS 1e-9

/* Read "A,B" into a, b: two finite decimal numbers, nothing else. */
static int read_pair(const char *s, size_t n, double *a, double *b)
{
    char buf[128], *end = NULL;

    if (n == 0 || n >= sizeof buf) {
        return -1;
    }
    memcpy(buf, s, n);
    buf[n] = '\0';
    errno = 0;
    *a = imoabc_cli_strtod(buf, &end);
    if (errno != 0 || end == buf || *end != ',' || !isfinite(*a)) {
        return -1;
    }
    s = end + 1;
    *b = imoabc_cli_strtod(s, &end);
    if (errno != 0 || end == s || *end != '\0' || !isfinite(*b)) {
        return -1;
    }
    return 0;
}

static int read_one(const char *s, size_t n, double *a)
{
    char buf[64], *end = NULL;

    if (n == 0 || n >= sizeof buf) {
        return -1;
    }
    memcpy(buf, s, n);
    buf[n] = '\0';
    errno = 0;
    *a = imoabc_cli_strtod(buf, &end);
    return errno != 0 || end == buf || *end != '\0' || !isfinite(*a) ? -1 : 0;
}

int imoabc_moving_box_parse(const char *spec, imoabc_moving_box_t *b, char *why, size_t len)
{
    static const char *const what[5] = {"X0,Y0 (start centre)", "X1,Y1 (end centre)",
                                        "W,H (size)", "SPEED", "T0 (start time)"};
    const char *field[5], *p;
    size_t flen[5];
    imoabc_moving_box_t t;
    int n = 0, k, bad;

    if (spec == NULL || b == NULL) {
        snprintf(why, len, "no script");
        return -1;
    }
    p = spec;
    for (;;) {
        const char *colon = strchr(p, ':');
        if (n == 5) {
            snprintf(why, len, "more than 5 fields: want X0,Y0:X1,Y1:W,H:SPEED[:T0]");
            return -1;
        }
        field[n] = p;
        flen[n] = colon != NULL ? (size_t)(colon - p) : strlen(p);
        ++n;
        if (colon == NULL) {
            break;
        }
        p = colon + 1;
    }
    if (n < 4) {
        snprintf(why, len, "%d field%s: want X0,Y0:X1,Y1:W,H:SPEED[:T0] (map units, map units "
                           "per second, seconds)", n, n == 1 ? "" : "s");
        return -1;
    }
    memset(&t, 0, sizeof t);
    for (k = 0; k < n; ++k) {
        switch (k) {
        case 0: bad = read_pair(field[k], flen[k], &t.x0, &t.y0); break;
        case 1: bad = read_pair(field[k], flen[k], &t.x1, &t.y1); break;
        case 2: bad = read_pair(field[k], flen[k], &t.w, &t.h); break;
        case 3: bad = read_one(field[k], flen[k], &t.speed); break;
        default: bad = read_one(field[k], flen[k], &t.t0); break;
        }
        if (bad) {
            snprintf(why, len, "%s '%.*s': want %s of finite decimal numbers", what[k],
                     (int)(flen[k] > 64 ? 64 : flen[k]), field[k],
                     k < 3 ? "two, a comma between," : "one");
            return -1;
        }
    }
    if (!(t.w > 0.0 && t.h > 0.0)) {
        snprintf(why, len, "size %g x %g: width and height must be > 0 map units", t.w, t.h);
        return -1;
    }
    if (!(t.speed > 0.0)) {
        snprintf(why, len, "speed %g: must be > 0 map units per second", t.speed);
        return -1;
    }
    if (t.t0 < 0.0) {
        snprintf(why, len, "start time %g: must be >= 0 s after the simulator starts", t.t0);
        return -1;
    }
    *b = t;
    return 0;
}

int imoabc_moving_box_check(const imoabc_moving_box_t *b, const imoabc_grid_t *g, char *why,
                            size_t len)
{
    const double xlo = g->origin_x, ylo = g->origin_y;
    const double xhi = xlo + g->resolution * g->width, yhi = ylo + g->resolution * g->height;
    int k;

    for (k = 0; k < 2; ++k) {
        double x = k == 0 ? b->x0 : b->x1, y = k == 0 ? b->y0 : b->y1;
        if (x - 0.5 * b->w < xlo || x + 0.5 * b->w > xhi || y - 0.5 * b->h < ylo ||
            y + 0.5 * b->h > yhi) {
            snprintf(why, len, "the %g x %g box centred on (%g, %g), its %s, reaches beyond the "
                               "map [%g, %g] x [%g, %g]", b->w, b->h, x, y,
                     k == 0 ? "start" : "end", xlo, xhi, ylo, yhi);
            return -1;
        }
    }
    return 0;
}

double imoabc_moving_box_end_s(const imoabc_moving_box_t *b)
{
    return b->t0 + hypot(b->x1 - b->x0, b->y1 - b->y0) / b->speed;
}

void imoabc_moving_box_at(const imoabc_moving_box_t *b, double t, double *x, double *y)
{
    double d = hypot(b->x1 - b->x0, b->y1 - b->y0), f;

    if (t <= b->t0 || d == 0.0) {
        f = t <= b->t0 ? 0.0 : 1.0;
    } else {
        f = (t - b->t0) * b->speed / d;
        if (f > 1.0) {
            f = 1.0;
        }
    }
    /* At f = 1 exactly the end, not a sum that rounds beside it. */
    *x = f >= 1.0 ? b->x1 : b->x0 + f * (b->x1 - b->x0);
    *y = f >= 1.0 ? b->y1 : b->y0 + f * (b->y1 - b->y0);
}

/* Cells [lo, hi] of n that the span [a, b] (grid units) covers with a
 * positive length; hi < lo when none. */
static void span_of(double a, double b, int32_t n, int32_t *lo, int32_t *hi)
{
    double l = floor(a + EDGE_EPS), h = ceil(b - EDGE_EPS) - 1.0;

    if (h < l) {
        h = l; /* thinner than the tolerance, inside one cell */
    }
    if (l < 0.0) {
        l = 0.0;
    }
    if (h > (double)n - 1.0) {
        h = (double)n - 1.0;
    }
    if (h < l) {
        *lo = 0;
        *hi = -1;
        return;
    }
    *lo = (int32_t)l;
    *hi = (int32_t)h;
}

void imoabc_moving_box_cells(const imoabc_moving_box_t *b, double x, double y,
                             const imoabc_grid_t *g, imoabc_cell_span_t *s)
{
    const double inv = 1.0 / g->resolution;

    span_of((x - 0.5 * b->w - g->origin_x) * inv, (x + 0.5 * b->w - g->origin_x) * inv, g->width,
            &s->cx0, &s->cx1);
    span_of((y - 0.5 * b->h - g->origin_y) * inv, (y + 0.5 * b->h - g->origin_y) * inv, g->height,
            &s->cy0, &s->cy1);
    if (s->cx1 < s->cx0 || s->cy1 < s->cy0) {
        s->cx0 = s->cy0 = 0;
        s->cx1 = s->cy1 = -1;
    }
}
