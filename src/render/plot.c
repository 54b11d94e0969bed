/*
 * render/plot.c - line and scatter plots: the Pareto front in objective
 * space here, hypervolume convergence over iterations in plot_hv.c.
 *
 * Both share one frame: a box with ticks on round numbers (1, 2, 5 x 10^k),
 * light grid lines, axis titles, an optional title and a legend inside the
 * box. Plots are 3/4 as tall as they are wide.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "imoabc/render.h"
#include "render/canvas.h"
#include "render/plot.h"
#include "render/plotkit.h"

#define MAX_TICKS 64


static int32_t text_scale(int32_t width_px)
{
    int32_t s = width_px / 500;
    return s < 1 ? 1 : s > 4 ? 4 : s;
}

static double label_width(double lo, double hi, double step, int32_t dec, int32_t s)
{
    char buf[64];
    double w = 0.0;
    double k0;
    int32_t k, n = imoabc_rnd_ticks(lo, hi, step, MAX_TICKS, &k0);
    for (k = 0; k < n; k++) {
        (void)snprintf(buf, sizeof buf, "%.*f", (int)dec, (k0 + (double)k) * step);
        w = fmax(w, imoabc_rnd_text_width(buf, s));
    }
    return w;
}

/* Fix the value ranges (widened to round numbers) and the box. */
/* Fix the value ranges (widened to round numbers) and the box. The x axis
 * gets the most ticks (6 down to 2) whose labels do not crowd each other. */
void imoabc_plot_frame_layout(frame_t *F, int32_t width_px, int32_t has_title, double x0, double x1,
                              double y0, double y1)
{
    int32_t s = text_scale(width_px), target, count;
    double left, bottom, top, a, b;
    memset(F, 0, sizeof *F);
    F->s = s;
    F->margin = 8 * s;
    F->pub.width_px = width_px;
    F->pub.height_px = (width_px * 3) / 4;
    imoabc_rnd_nice_range(&y0, &y1, 6, &F->y_step, &F->y_dec);
    F->pub.y_min = y0;
    F->pub.y_max = y1;
    top = (double)F->margin + (has_title ? (double)(RND_GLYPH_CAP * 2 * s + F->margin) : 0.0);
    /* Room for the upright axis title, the tick labels and the ticks. */
    left = (double)F->margin + (double)(RND_GLYPH_H * s) + (double)(6 * s) +
           label_width(y0, y1, F->y_step, F->y_dec, s) + (double)(7 * s);
    bottom = (double)(7 * s + RND_GLYPH_CAP * s + 8 * s + RND_GLYPH_H * s) + (double)F->margin;
    F->pub.box_x0_px = ceil(left);
    F->pub.box_y0_px = ceil(top);
    F->pub.box_y1_px = floor((double)F->pub.height_px - bottom);
    for (target = 6; target >= 2; target--) {
        a = x0;
        b = x1;
        imoabc_rnd_nice_range(&a, &b, target, &F->x_step, &F->x_dec);
        /* Half a tick label of room on the right for the last x label. */
        F->pub.box_x1_px = floor((double)width_px - (double)F->margin -
                                 0.5 * label_width(b, b, F->x_step, F->x_dec, s));
        count = (int32_t)floor((b - a) / F->x_step + 0.5) + 1;
        if ((double)count * (label_width(a, b, F->x_step, F->x_dec, s) + 4.0 * RND_ADVANCE * s) <=
            F->pub.box_x1_px - F->pub.box_x0_px + label_width(a, b, F->x_step, F->x_dec, s)) {
            break;
        }
    }
    F->pub.x_min = a;
    F->pub.x_max = b;
}

void imoabc_plot_frame_draw(imoabc_rnd_canvas_t *cv, const frame_t *F, const char *title,
                            const char *x_title, const char *y_title)
{
    imoabc_rnd_rgba_t ink = imoabc_rnd_hex(0x000000u, 255), grid = imoabc_rnd_hex(0xE6E6E6u, 255);
    double s = (double)F->s, x0 = F->pub.box_x0_px, y0 = F->pub.box_y0_px;
    double x1 = F->pub.box_x1_px, y1 = F->pub.box_y1_px, p, w;
    char buf[64];
    double k0;
    int32_t k, n;
    n = imoabc_rnd_ticks(F->pub.x_min, F->pub.x_max, F->x_step, MAX_TICKS, &k0);
    for (k = 0; k < n; k++) {
        double v = (k0 + (double)k) * F->x_step;
        p = plot_fx(F, v);
        imoabc_rnd_rect(cv, p - s * 0.5, y0, p + s * 0.5, y1, grid);
        imoabc_rnd_rect(cv, p - s * 0.5, y1, p + s * 0.5, y1 + 5 * s, ink);
        (void)snprintf(buf, sizeof buf, "%.*f", (int)F->x_dec, v);
        imoabc_rnd_text(cv, p - imoabc_rnd_text_width(buf, F->s) * 0.5, y1 + 7 * s, buf, F->s, ink);
    }
    n = imoabc_rnd_ticks(F->pub.y_min, F->pub.y_max, F->y_step, MAX_TICKS, &k0);
    for (k = 0; k < n; k++) {
        double v = (k0 + (double)k) * F->y_step;
        p = plot_fy(F, v);
        imoabc_rnd_rect(cv, x0, p - s * 0.5, x1, p + s * 0.5, grid);
        imoabc_rnd_rect(cv, x0 - 5 * s, p - s * 0.5, x0, p + s * 0.5, ink);
        (void)snprintf(buf, sizeof buf, "%.*f", (int)F->y_dec, v);
        imoabc_rnd_text(cv, x0 - 7 * s - imoabc_rnd_text_width(buf, F->s),
                        p - RND_GLYPH_CAP * s * 0.5, buf, F->s, ink);
    }
    imoabc_rnd_rect_outline(cv, x0 - s, y0 - s, x1 + s, y1 + s, s, ink);
    w = imoabc_rnd_text_width(x_title, F->s);
    imoabc_rnd_text(cv, (x0 + x1) * 0.5 - w * 0.5, y1 + 7 * s + RND_GLYPH_CAP * s + 8 * s, x_title,
                    F->s, ink);
    w = imoabc_rnd_text_width(y_title, F->s);
    imoabc_rnd_text_up(cv, (double)F->margin, (y0 + y1) * 0.5 + w * 0.5, y_title, F->s, ink);
    if (title != NULL && title[0] != '\0') {
        imoabc_rnd_title(cv, x0, (double)F->margin, title, 2 * F->s,
                         (double)F->pub.width_px - x0 - (double)F->margin, ink);
    }
}

/* Marker shapes cycle so that series differ without colour too. */
static void marker(imoabc_rnd_canvas_t *cv, int32_t shape, double x, double y, double r,
                   imoabc_rnd_rgba_t c)
{
    imoabc_rnd_rgba_t edge = imoabc_rnd_mix(c, imoabc_rnd_hex(0x000000u, 255), 0.55);
    double e = r + fmax(1.0, r * 0.3);
    switch (shape % 4) {
    case 0:
        imoabc_rnd_disc(cv, x, y, e, edge);
        imoabc_rnd_disc(cv, x, y, r, c);
        break;
    case 1:
        imoabc_rnd_rect(cv, x - e * 0.85, y - e * 0.85, x + e * 0.85, y + e * 0.85, edge);
        imoabc_rnd_rect(cv, x - r * 0.85, y - r * 0.85, x + r * 0.85, y + r * 0.85, c);
        break;
    case 2: {
        double o[6] = {x, y - e * 1.2, x + e * 1.05, y + e * 0.7, x - e * 1.05, y + e * 0.7};
        double i[6] = {x, y - r * 1.2, x + r * 1.05, y + r * 0.7, x - r * 1.05, y + r * 0.7};
        imoabc_rnd_convex(cv, o, 3, edge);
        imoabc_rnd_convex(cv, i, 3, c);
        break;
    }
    default: {
        double o[8] = {x, y - e * 1.2, x + e * 1.2, y, x, y + e * 1.2, x - e * 1.2, y};
        double i[8] = {x, y - r * 1.2, x + r * 1.2, y, x, y + r * 1.2, x - r * 1.2, y};
        imoabc_rnd_convex(cv, o, 4, edge);
        imoabc_rnd_convex(cv, i, 4, c);
        break;
    }
    }
}

static void cross(imoabc_rnd_canvas_t *cv, double x, double y, double r, double w, int32_t diagonal,
                  imoabc_rnd_rgba_t c)
{
    if (diagonal) {
        imoabc_rnd_segment(cv, x - r, y - r, x + r, y + r, w, c);
        imoabc_rnd_segment(cv, x - r, y + r, x + r, y - r, w, c);
    } else {
        imoabc_rnd_segment(cv, x - r, y, x + r, y, w, c);
        imoabc_rnd_segment(cv, x, y - r, x, y + r, w, c);
    }
}

/* Legend placement: the corner of the plot box (top-right, bottom-right,
 * top-left, bottom-left, in that order of preference) that covers the
 * fewest of the marks in xs/ys (image px). Writes the top-left of the first
 * entry's text row. */
void imoabc_plot_legend_box(imoabc_rnd_canvas_t *cv, const frame_t *F, int32_t rows,
                            double text_w, const double *xs, const double *ys, int32_t nmarks,
                            double *ex, double *ey)
{
    double s = (double)F->s, row = (double)((RND_LINE + 4) * F->s);
    double w = 24 * s + 6 * s + text_w + 12 * s, h = (double)rows * row + 8 * s;
    double bx0 = 0.0, by0 = 0.0, pad = 10 * s;
    int32_t corner, best = -1, k;
    for (corner = 0; corner < 4; corner++) {
        double x0 = corner < 2 ? F->pub.box_x1_px - 6 * s - w : F->pub.box_x0_px + 6 * s;
        double y0 = (corner % 2 == 0) ? F->pub.box_y0_px + 6 * s : F->pub.box_y1_px - 6 * s - h;
        int32_t covered = 0;
        for (k = 0; k < nmarks; k++) {
            if (xs[k] > x0 - pad && xs[k] < x0 + w + pad && ys[k] > y0 - pad &&
                ys[k] < y0 + h + pad) {
                covered++;
            }
        }
        if (best < 0 || covered < best) {
            best = covered;
            bx0 = x0;
            by0 = y0;
        }
    }
    imoabc_rnd_rect(cv, bx0, by0, bx0 + w, by0 + h, imoabc_rnd_hex(0xFFFFFFu, 235));
    imoabc_rnd_rect_outline(cv, bx0, by0, bx0 + w, by0 + h, s, imoabc_rnd_hex(0x888888u, 255));
    *ex = bx0 + 6 * s;
    *ey = by0 + 6 * s;
}

void imoabc_plot_clip_label(char *dst, size_t n, const char *src)
{
    size_t len = src != NULL ? strlen(src) : 0;
    if (src == NULL) {
        (void)snprintf(dst, n, "?");
    } else if (len > 32) {
        (void)snprintf(dst, n, "%.29s...", src);
    } else {
        (void)snprintf(dst, n, "%s", src);
    }
}

/* ------------------------------------------------------------------ fronts */

/* Finite and within the plot's range of values. */
static int plottable(const imoabc_objectives_t *o)
{
    return fabs(o->length) <= IMOABC_RENDER_MAX_VALUE &&
           fabs(o->safety) <= IMOABC_RENDER_MAX_VALUE; /* false for NaN */
}

static imoabc_status_t check_front(const imoabc_front_series_t *series, int32_t n,
                                   const imoabc_objectives_t *ideal,
                                   const imoabc_objectives_t *nadir, int32_t width_px,
                                   imoabc_error_t *err)
{
    int32_t i, j;
    if (imoabc_rnd_check_width(width_px, err) != IMOABC_OK) {
        return IMOABC_ERR_INVAL;
    }
    if (series == NULL || n < 1) {
        return imoabc_error_fail(err, IMOABC_ERR_INVAL, NULL, 0, "no front to plot");
    }
    if (n > IMOABC_RENDER_MAX_SERIES) {
        return imoabc_error_fail(err, IMOABC_ERR_CAPACITY, NULL, 0,
                                 "%d fronts, at most %d per plot", (int)n,
                                 IMOABC_RENDER_MAX_SERIES);
    }
    for (i = 0; i < n; i++) {
        if (series[i].pts == NULL || series[i].count < 1) {
            return imoabc_error_fail(err, IMOABC_ERR_INVAL, NULL, 0, "front %d (%s) is empty",
                                     (int)i, series[i].name != NULL ? series[i].name : "unnamed");
        }
        if (series[i].knee < -1 || series[i].knee >= series[i].count) {
            return imoabc_error_fail(err, IMOABC_ERR_INVAL, NULL, 0,
                                     "front %d: knee %d is not a point index", (int)i,
                                     (int)series[i].knee);
        }
        for (j = 0; j < series[i].count; j++) {
            if (!plottable(&series[i].pts[j])) {
                return imoabc_error_fail(err, IMOABC_ERR_INVAL, NULL, 0,
                                         "front %d point %d is not a finite value within +-%g",
                                         (int)i, (int)j, IMOABC_RENDER_MAX_VALUE);
            }
        }
    }
    if ((ideal != NULL && !plottable(ideal)) || (nadir != NULL && !plottable(nadir))) {
        return imoabc_error_fail(err, IMOABC_ERR_INVAL, NULL, 0,
                                 "ideal or nadir point is not a finite value within +-%g",
                                 IMOABC_RENDER_MAX_VALUE);
    }
    return IMOABC_OK;
}

static void front_frame(const imoabc_front_series_t *series, int32_t n,
                        const imoabc_objectives_t *ideal, const imoabc_objectives_t *nadir,
                        const char *title, int32_t width_px, frame_t *F)
{
    double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY, px, py;
    int32_t i, j;
    for (i = 0; i < n; i++) {
        for (j = 0; j < series[i].count; j++) {
            x0 = fmin(x0, series[i].pts[j].length);
            x1 = fmax(x1, series[i].pts[j].length);
            y0 = fmin(y0, series[i].pts[j].safety);
            y1 = fmax(y1, series[i].pts[j].safety);
        }
    }
    /* The axes fit the fronts. The ideal and nadir points are often far
     * from them (the ideal length is the straight line through the
     * obstacles); when outside they are drawn on the frame, in the direction
     * where they lie, and the legend gives their values. */
    (void)ideal;
    (void)nadir;
    /* A little air so that no marker sits on the frame. */
    px = (x1 - x0) * 0.04;
    py = (y1 - y0) * 0.04;
    /* Objectives are non-negative: the axes start at 0, not below. */
    imoabc_plot_frame_layout(F, width_px, title != NULL && title[0] != '\0',
                             x0 >= 0.0 ? fmax(0.0, x0 - px) : x0 - px, x1 + px,
                             y0 >= 0.0 ? fmax(0.0, y0 - py) : y0 - py, y1 + py);
}

static double clampd(double v, double lo, double hi)
{
    return v < lo ? lo : v > hi ? hi : v;
}

/* Image position of a reference point, clamped to the plot box; *inside is
 * 0 when it had to be moved. */
static void ref_px(const frame_t *F, const imoabc_objectives_t *p, double *x, double *y,
                   int32_t *inside)
{
    double l = clampd(p->length, F->pub.x_min, F->pub.x_max);
    double sf = clampd(p->safety, F->pub.y_min, F->pub.y_max);
    *inside = l == p->length && sf == p->safety;
    *x = plot_fx(F, l);
    *y = plot_fy(F, sf);
}

static int cmp_length(const void *a, const void *b)
{
    const imoabc_objectives_t *p = a, *q = b;
    if (p->length != q->length) {
        return p->length < q->length ? -1 : 1;
    }
    return p->safety < q->safety ? -1 : p->safety > q->safety ? 1 : 0;
}

imoabc_status_t imoabc_render_front_frame(const imoabc_front_series_t *series, int32_t n,
                                          const imoabc_objectives_t *ideal,
                                          const imoabc_objectives_t *nadir, int32_t width_px,
                                          imoabc_plot_frame_t *frame, imoabc_error_t *err)
{
    frame_t F;
    imoabc_status_t st = imoabc_rnd_frame_out(
        check_front(series, n, ideal, nadir, width_px, err), frame, err);
    if (st != IMOABC_OK) {
        return st;
    }
    /* The frame does not depend on the title's text, only on whether there
     * is one; callers asking for geometry get the titled layout. */
    front_frame(series, n, ideal, nadir, "t", width_px, &F);
    *frame = F.pub;
    return IMOABC_OK;
}

static imoabc_status_t draw_front(imoabc_rnd_canvas_t *cv, const frame_t *F,
                                  const imoabc_front_series_t *series, int32_t n,
                                  const imoabc_objectives_t *ideal,
                                  const imoabc_objectives_t *nadir, const char *title,
                                  const char *length_units, imoabc_error_t *err)
{
    imoabc_rnd_rgba_t ink = imoabc_rnd_hex(0x000000u, 255), grey = imoabc_rnd_hex(0x8C8C8Cu, 255);
    double s = (double)F->s, row = (double)((RND_LINE + 4) * F->s), ex, ey, tw = 0.0, mid;
    double ix, iy;
    char name[48], ideal_label[96], nadir_label[96], x_title[48];
    int32_t i, j, rows = n, any_knee = 0, in;
    (void)snprintf(x_title, sizeof x_title, "length (%.24s)",
                   length_units != NULL && length_units[0] != '\0' ? length_units : "map units");
    imoabc_plot_frame_draw(cv, F, title, x_title, "safety (summed cell cost)");
    for (i = 0; i < n; i++) {
        const imoabc_front_series_t *se = &series[i];
        imoabc_rnd_rgba_t c = imoabc_rnd_series_colour(i);
        imoabc_objectives_t *sorted = malloc(sizeof *sorted * (size_t)se->count);
        if (sorted == NULL) {
            return imoabc_error_fail(err, IMOABC_ERR_NOMEM, NULL, 0, "out of memory");
        }
        memcpy(sorted, se->pts, sizeof *sorted * (size_t)se->count);
        qsort(sorted, (size_t)se->count, sizeof *sorted, cmp_length);
        /* A thin staircase-free line through the front in length order shows
         * its shape; the markers are the solutions. */
        for (j = 0; j + 1 < se->count; j++) {
            imoabc_rnd_segment(cv, plot_fx(F, sorted[j].length), plot_fy(F, sorted[j].safety),
                               plot_fx(F, sorted[j + 1].length),
                               plot_fy(F, sorted[j + 1].safety), s,
                               imoabc_rnd_mix(c, imoabc_rnd_hex(0xFFFFFFu, 255), 0.35));
        }
        free(sorted);
        for (j = 0; j < se->count; j++) {
            marker(cv, i, plot_fx(F, se->pts[j].length), plot_fy(F, se->pts[j].safety), 3.0 * s, c);
        }
    }
    /* Knees last, as black rings over every series. */
    for (i = 0; i < n; i++) {
        const imoabc_front_series_t *se = &series[i];
        if (se->knee >= 0) {
            double x = plot_fx(F, se->pts[se->knee].length);
            double y = plot_fy(F, se->pts[se->knee].safety);
            imoabc_rnd_disc(cv, x, y, 9.0 * s, ink);
            imoabc_rnd_disc(cv, x, y, 7.5 * s, imoabc_rnd_hex(0xFFFFFFu, 255));
            marker(cv, i, x, y, 4.0 * s, imoabc_rnd_series_colour(i));
            any_knee = 1;
        }
    }
    if (ideal != NULL) {
        ref_px(F, ideal, &ix, &iy, &in);
        cross(cv, ix, iy, 6 * s, 2 * s, 1, in ? ink : grey);
        rows++;
    }
    if (nadir != NULL) {
        ref_px(F, nadir, &ix, &iy, &in);
        cross(cv, ix, iy, 7 * s, 2 * s, 0, in ? ink : grey);
        rows++;
    }
    rows += any_knee;
    for (i = 0; i < n; i++) {
        imoabc_plot_clip_label(name, sizeof name, series[i].name);
        tw = fmax(tw, imoabc_rnd_text_width(name, F->s));
    }
    if (any_knee) {
        tw = fmax(tw, imoabc_rnd_text_width("knee", F->s));
    }
    if (ideal != NULL) {
        ref_px(F, ideal, &ix, &iy, &in);
        (void)snprintf(ideal_label, sizeof ideal_label, "ideal %.1f, %.2f%s", ideal->length,
                       ideal->safety, in ? "" : " (off scale)");
        tw = fmax(tw, imoabc_rnd_text_width(ideal_label, F->s));
    }
    if (nadir != NULL) {
        ref_px(F, nadir, &ix, &iy, &in);
        (void)snprintf(nadir_label, sizeof nadir_label, "nadir %.1f, %.2f%s", nadir->length,
                       nadir->safety, in ? "" : " (off scale)");
        tw = fmax(tw, imoabc_rnd_text_width(nadir_label, F->s));
    }
    {
        int32_t total = 2, k = 0;
        double *xs, *ys;
        for (i = 0; i < n; i++) {
            total += series[i].count;
        }
        xs = malloc(sizeof *xs * (size_t)total * 2);
        if (xs == NULL) {
            return imoabc_error_fail(err, IMOABC_ERR_NOMEM, NULL, 0, "out of memory");
        }
        ys = xs + total;
        for (i = 0; i < n; i++) {
            for (j = 0; j < series[i].count; j++, k++) {
                xs[k] = plot_fx(F, series[i].pts[j].length);
                ys[k] = plot_fy(F, series[i].pts[j].safety);
            }
        }
        if (ideal != NULL) {
            ref_px(F, ideal, &xs[k], &ys[k], &in);
            k++;
        }
        if (nadir != NULL) {
            ref_px(F, nadir, &xs[k], &ys[k], &in);
            k++;
        }
        imoabc_plot_legend_box(cv, F, rows, tw, xs, ys, k, &ex, &ey);
        free(xs);
    }
    for (i = 0; i < n; i++) {
        mid = ey + RND_GLYPH_CAP * s * 0.5;
        imoabc_plot_clip_label(name, sizeof name, series[i].name);
        imoabc_rnd_segment(
            cv, ex, mid, ex + 24 * s, mid, s,
            imoabc_rnd_mix(imoabc_rnd_series_colour(i), imoabc_rnd_hex(0xFFFFFFu, 255), 0.35));
        marker(cv, i, ex + 12 * s, mid, 3.0 * s, imoabc_rnd_series_colour(i));
        imoabc_rnd_text(cv, ex + 30 * s, ey, name, F->s, ink);
        ey += row;
    }
    if (any_knee) {
        mid = ey + RND_GLYPH_CAP * s * 0.5;
        imoabc_rnd_disc(cv, ex + 12 * s, mid, 6.0 * s, ink);
        imoabc_rnd_disc(cv, ex + 12 * s, mid, 4.5 * s, imoabc_rnd_hex(0xFFFFFFu, 255));
        imoabc_rnd_text(cv, ex + 30 * s, ey, "knee", F->s, ink);
        ey += row;
    }
    if (ideal != NULL) {
        cross(cv, ex + 12 * s, ey + RND_GLYPH_CAP * s * 0.5, 4 * s, 2 * s, 1, ink);
        imoabc_rnd_text(cv, ex + 30 * s, ey, ideal_label, F->s, ink);
        ey += row;
    }
    if (nadir != NULL) {
        cross(cv, ex + 12 * s, ey + RND_GLYPH_CAP * s * 0.5, 5 * s, 2 * s, 0, ink);
        imoabc_rnd_text(cv, ex + 30 * s, ey, nadir_label, F->s, ink);
    }
    return IMOABC_OK;
}

imoabc_status_t imoabc_render_front_rgba(const imoabc_front_series_t *series, int32_t n,
                                         const imoabc_objectives_t *ideal,
                                         const imoabc_objectives_t *nadir, const char *title,
                                         const char *length_units, int32_t width_px,
                                         uint8_t *rgba, size_t len, imoabc_error_t *err)
{
    frame_t F;
    imoabc_rnd_canvas_t *cv = NULL;
    imoabc_status_t st = check_front(series, n, ideal, nadir, width_px, err);
    if (st != IMOABC_OK) {
        return st;
    }
    front_frame(series, n, ideal, nadir, title, width_px, &F);
    st = imoabc_rnd_open_canvas(F.pub.width_px, F.pub.height_px, rgba, len, &cv, err);
    if (st == IMOABC_OK) {
        st = draw_front(cv, &F, series, n, ideal, nadir, title, length_units, err);
    }
    return imoabc_rnd_close_canvas(cv, st, rgba, len, err);
}

imoabc_status_t imoabc_render_front_png(const char *png_path, const imoabc_front_series_t *series,
                                        int32_t n, const imoabc_objectives_t *ideal,
                                        const imoabc_objectives_t *nadir, const char *title,
                                        const char *length_units, int32_t width_px,
                                        imoabc_error_t *err)
{
    size_t len = 0;
    uint8_t *rgba;
    imoabc_status_t st = imoabc_rnd_png_start(
        png_path, check_front(series, n, ideal, nadir, width_px, err), width_px, &rgba,
        &len, err);
    if (st != IMOABC_OK) {
        return st;
    }
    st = imoabc_render_front_rgba(series, n, ideal, nadir, title, length_units, width_px, rgba,
                                  len, err);
    return imoabc_rnd_png_finish(png_path, rgba, width_px, st, err);
}
