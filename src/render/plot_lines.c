/*
 * render/plot_lines.c - time series: panels of lines against a shared x
 * axis, stacked one above the other in one image, in the frame of plot.c
 * (each panel 3/4 as tall as it is wide). Used for the tracking report:
 * wheel speeds and cross-track error against time.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "imoabc/render.h"
#include "render/canvas.h"
#include "render/plot.h"
#include "render/plotkit.h"

/* Points per series kept for placing the legend. */
#define LINES_MARKS 32

static imoabc_status_t check_panel(const imoabc_line_panel_t *p, int32_t k, imoabc_error_t *err)
{
    int32_t i, j;

    if (p->series == NULL || p->n_series < 1) {
        return imoabc_error_fail(err, IMOABC_ERR_INVAL, NULL, 0, "panel %d has no series",
                                 (int)k);
    }
    if (p->n_series > IMOABC_RENDER_MAX_SERIES) {
        return imoabc_error_fail(err, IMOABC_ERR_CAPACITY, NULL, 0,
                                 "panel %d: %d series, at most %d", (int)k, (int)p->n_series,
                                 IMOABC_RENDER_MAX_SERIES);
    }
    for (i = 0; i < p->n_series; i++) {
        const imoabc_line_series_t *se = &p->series[i];
        if (se->x == NULL || se->y == NULL || se->count < 2) {
            return imoabc_error_fail(err, IMOABC_ERR_INVAL, NULL, 0,
                                     "panel %d series %d needs >= 2 points", (int)k, (int)i);
        }
        for (j = 0; j < se->count; j++) {
            if (!isfinite(se->x[j]) || !isfinite(se->y[j])) {
                return imoabc_error_fail(err, IMOABC_ERR_INVAL, NULL, 0,
                                         "panel %d series %d point %d is not finite", (int)k,
                                         (int)i, (int)j);
            }
        }
    }
    return IMOABC_OK;
}

static imoabc_status_t check_lines(const imoabc_line_panel_t *panels, int32_t n,
                                   int32_t width_px, imoabc_error_t *err)
{
    int32_t k;

    if (imoabc_rnd_check_width(width_px, err) != IMOABC_OK) {
        return IMOABC_ERR_INVAL;
    }
    if (panels == NULL || n < 1 || n > IMOABC_RENDER_MAX_PANELS) {
        return imoabc_error_fail(err, IMOABC_ERR_INVAL, NULL, 0, "1 to %d panels, not %d",
                                 IMOABC_RENDER_MAX_PANELS, (int)n);
    }
    for (k = 0; k < n; k++) {
        imoabc_status_t st = check_panel(&panels[k], k, err);
        if (st != IMOABC_OK) {
            return st;
        }
    }
    return IMOABC_OK;
}

/* The x range of every panel together (they share the time axis), the y
 * range of panel p. */
static void lines_frame(const imoabc_line_panel_t *panels, int32_t n, int32_t p,
                        int32_t width_px, frame_t *F)
{
    double x0 = HUGE_VAL, x1 = -HUGE_VAL, y0 = HUGE_VAL, y1 = -HUGE_VAL;
    int32_t k, i, j;

    for (k = 0; k < n; k++) {
        for (i = 0; i < panels[k].n_series; i++) {
            const imoabc_line_series_t *se = &panels[k].series[i];
            for (j = 0; j < se->count; j++) {
                x0 = fmin(x0, se->x[j]);
                x1 = fmax(x1, se->x[j]);
                if (k == p) {
                    y0 = fmin(y0, se->y[j]);
                    y1 = fmax(y1, se->y[j]);
                }
            }
        }
    }
    if (!(x1 > x0)) {
        x1 = x0 + 1.0;
    }
    if (!(y1 > y0)) {
        y0 -= 0.5;
        y1 += 0.5;
    }
    imoabc_plot_frame_layout(F, width_px, panels[p].title != NULL && panels[p].title[0] != '\0',
                             x0, x1, y0, y1);
}

static void draw_panel(imoabc_rnd_canvas_t *cv, const frame_t *F, const imoabc_line_panel_t *p)
{
    imoabc_rnd_rgba_t ink = imoabc_rnd_hex(0x000000u, 255);
    double s = (double)F->s, row = (double)((RND_LINE + 4) * F->s), tw = 0.0, ex, ey;
    double xs[IMOABC_RENDER_MAX_SERIES * LINES_MARKS], ys[IMOABC_RENDER_MAX_SERIES * LINES_MARKS];
    char name[40];
    int32_t i, j, m = 0;

    imoabc_plot_frame_draw(cv, F, p->title, p->x_title != NULL ? p->x_title : "",
                           p->y_title != NULL ? p->y_title : "");
    imoabc_rnd_clip(cv, F->pub.box_x0_px, F->pub.box_y0_px, F->pub.box_x1_px, F->pub.box_y1_px);
    for (i = 0; i < p->n_series; i++) {
        const imoabc_line_series_t *se = &p->series[i];
        imoabc_rnd_rgba_t c = imoabc_rnd_series_colour(i);
        for (j = 0; j + 1 < se->count; j++) {
            imoabc_rnd_segment(cv, plot_fx(F, se->x[j]), plot_fy(F, se->y[j]),
                               plot_fx(F, se->x[j + 1]), plot_fy(F, se->y[j + 1]), 1.5 * s, c);
            if ((j + 1) % IMOABC_RND_FINISH_EVERY == 0) {
                imoabc_rnd_finish(cv);
            }
        }
        for (j = 0; j < LINES_MARKS; j++) {
            int32_t q = (int32_t)((long)j * (se->count - 1) / (LINES_MARKS - 1));
            xs[m] = plot_fx(F, se->x[q]);
            ys[m++] = plot_fy(F, se->y[q]);
        }
    }
    imoabc_rnd_unclip(cv);
    for (i = 0; i < p->n_series; i++) {
        imoabc_plot_clip_label(name, sizeof name, p->series[i].name);
        tw = fmax(tw, imoabc_rnd_text_width(name, F->s));
    }
    imoabc_plot_legend_box(cv, F, p->n_series, tw, xs, ys, m, &ex, &ey);
    for (i = 0; i < p->n_series; i++) {
        double mid = ey + RND_GLYPH_CAP * s * 0.5;
        imoabc_rnd_segment(cv, ex, mid, ex + 24 * s, mid, 2 * s, imoabc_rnd_series_colour(i));
        imoabc_plot_clip_label(name, sizeof name, p->series[i].name);
        imoabc_rnd_text(cv, ex + 30 * s, ey, name, F->s, ink);
        ey += row;
    }
}

size_t imoabc_render_lines_bytes(int32_t n_panels, int32_t width_px)
{
    if (n_panels < 1 || n_panels > IMOABC_RENDER_MAX_PANELS || width_px < 1) {
        return 0;
    }
    return (size_t)width_px * (size_t)((width_px * 3) / 4) * (size_t)n_panels * 4u;
}

imoabc_status_t imoabc_render_lines_rgba(const imoabc_line_panel_t *panels, int32_t n,
                                         int32_t width_px, uint8_t *rgba, size_t len,
                                         imoabc_error_t *err)
{
    size_t panel_len;
    int32_t k;
    imoabc_status_t st = check_lines(panels, n, width_px, err);

    if (st != IMOABC_OK) {
        return st;
    }
    panel_len = imoabc_render_lines_bytes(1, width_px);
    if (rgba == NULL || len < panel_len * (size_t)n) {
        return imoabc_error_fail(err, IMOABC_ERR_INVAL, NULL, 0,
                                 "pixel buffer of %zu bytes, %zu needed", len,
                                 panel_len * (size_t)n);
    }
    for (k = 0; k < n && st == IMOABC_OK; k++) {
        frame_t F;
        imoabc_rnd_canvas_t *cv = NULL;
        uint8_t *out = rgba + panel_len * (size_t)k;
        lines_frame(panels, n, k, width_px, &F);
        st = imoabc_rnd_open_canvas(F.pub.width_px, F.pub.height_px, out, panel_len, &cv, err);
        if (st == IMOABC_OK) {
            draw_panel(cv, &F, &panels[k]);
        }
        st = imoabc_rnd_close_canvas(cv, st, out, panel_len, err);
    }
    return st;
}

imoabc_status_t imoabc_render_lines_png(const char *png_path, const imoabc_line_panel_t *panels,
                                        int32_t n, int32_t width_px, imoabc_error_t *err)
{
    size_t len;
    uint8_t *rgba;
    imoabc_status_t st = check_lines(panels, n, width_px, err);

    if (st != IMOABC_OK) {
        return st;
    }
    if (png_path == NULL) {
        return imoabc_error_fail(err, IMOABC_ERR_INVAL, NULL, 0, "no PNG path");
    }
    len = imoabc_render_lines_bytes(n, width_px);
    if (len == 0) {
        return imoabc_error_fail(err, IMOABC_ERR_INVAL, NULL, 0, "no image to draw");
    }
    rgba = (uint8_t *)malloc(len);
    if (rgba == NULL) {
        return imoabc_error_fail(err, IMOABC_ERR_NOMEM, NULL, 0, "out of memory");
    }
    st = imoabc_render_lines_rgba(panels, n, width_px, rgba, len, err);
    if (st == IMOABC_OK) {
        st = imoabc_rnd_png_write(png_path, rgba, width_px, ((width_px * 3) / 4) * n, err);
    }
    free(rgba);
    return st;
}
