/*
 * render/plot_hv.c - hypervolume convergence over iterations, in the frame
 * of plot.c: the mean of each series with a band of one standard deviation.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "imoabc/render.h"
#include "render/canvas.h"
#include "render/plot.h"
#include "render/plotkit.h"

static imoabc_status_t check_hv(const imoabc_hv_series_t *series, int32_t n, int32_t width_px,
                                imoabc_error_t *err)
{
    int32_t i;
    long k, total;
    if (imoabc_rnd_check_width(width_px, err) != IMOABC_OK) {
        return IMOABC_ERR_INVAL;
    }
    if (series == NULL || n < 1) {
        return imoabc_error_fail(err, IMOABC_ERR_INVAL, NULL, 0, "no hypervolume series to plot");
    }
    if (n > IMOABC_RENDER_MAX_SERIES) {
        return imoabc_error_fail(err, IMOABC_ERR_CAPACITY, NULL, 0,
                                 "%d series, at most %d per plot", (int)n,
                                 IMOABC_RENDER_MAX_SERIES);
    }
    for (i = 0; i < n; i++) {
        if (series[i].hv == NULL || series[i].runs < 1 || series[i].iterations < 2) {
            return imoabc_error_fail(err, IMOABC_ERR_INVAL, NULL, 0,
                                     "series %d needs >= 1 run of >= 2 iterations", (int)i);
        }
        total = (long)series[i].runs * (long)series[i].iterations;
        for (k = 0; k < total; k++) {
            double v = series[i].hv[k];
            if (!(v >= 0.0 && v <= 1.0)) {
                return imoabc_error_fail(err, IMOABC_ERR_INVAL, NULL, 0,
                                         "series %d value %ld: Hv %g outside [0, 1]", (int)i, k, v);
            }
        }
    }
    return IMOABC_OK;
}

/* Mean and standard deviation over runs at iteration it. */
static void hv_stats(const imoabc_hv_series_t *se, int32_t it, double *mean, double *sd)
{
    double sum = 0.0, sq = 0.0, m;
    int32_t r;
    for (r = 0; r < se->runs; r++) {
        sum += se->hv[(long)r * se->iterations + it];
    }
    m = sum / (double)se->runs;
    for (r = 0; r < se->runs; r++) {
        double d = se->hv[(long)r * se->iterations + it] - m;
        sq += d * d;
    }
    *mean = m;
    *sd = se->runs > 1 ? sqrt(sq / (double)(se->runs - 1)) : 0.0;
}

static void hv_frame(const imoabc_hv_series_t *series, int32_t n, const char *title,
                     int32_t width_px, frame_t *F)
{
    double lo = 1.0, hi = 0.0, m, sd;
    int32_t i, it, max_it = 2;
    for (i = 0; i < n; i++) {
        if (series[i].iterations > max_it) {
            max_it = series[i].iterations;
        }
        for (it = 0; it < series[i].iterations; it++) {
            hv_stats(&series[i], it, &m, &sd);
            lo = fmin(lo, fmax(0.0, m - sd));
            hi = fmax(hi, fmin(1.0, m + sd));
        }
    }
    imoabc_plot_frame_layout(F, width_px, title != NULL && title[0] != '\0', 0.0,
                             (double)(max_it - 1), lo, hi);
    /* Hv lives in [0, 1]: never label beyond it. */
    if (F->pub.y_min < 0.0) {
        F->pub.y_min = 0.0;
    }
    if (F->pub.y_max > 1.0) {
        F->pub.y_max = 1.0;
    }
}

imoabc_status_t imoabc_render_hv_frame(const imoabc_hv_series_t *series, int32_t n,
                                       int32_t width_px, imoabc_plot_frame_t *frame,
                                       imoabc_error_t *err)
{
    frame_t F;
    imoabc_status_t st =
        imoabc_rnd_frame_out(check_hv(series, n, width_px, err), frame, err);
    if (st != IMOABC_OK) {
        return st;
    }
    hv_frame(series, n, "t", width_px, &F);
    *frame = F.pub;
    return IMOABC_OK;
}

/* A convergence series' legend text: its (clipped) name and how many runs
 * its band is over. */
static void hv_label(char *dst, size_t n, const imoabc_hv_series_t *se)
{
    char name[40];

    imoabc_plot_clip_label(name, sizeof name, se->name);
    (void)snprintf(dst, n, "%s (%d run%s)", name, (int)se->runs, se->runs == 1 ? "" : "s");
}

static imoabc_status_t draw_hv(imoabc_rnd_canvas_t *cv, const frame_t *F,
                               const imoabc_hv_series_t *series, int32_t n, const char *title,
                               imoabc_error_t *err)
{
    imoabc_rnd_rgba_t ink = imoabc_rnd_hex(0x000000u, 255);
    double s = (double)F->s, row = (double)((RND_LINE + 4) * F->s), ex, ey, tw = 0.0, mid;
    char label[64];
    int32_t i, it;
    imoabc_plot_frame_draw(cv, F, title, "iteration", "hypervolume (normalised)");
    for (i = 0; i < n; i++) {
        const imoabc_hv_series_t *se = &series[i];
        int32_t m = se->iterations;
        double *x = malloc(sizeof *x * (size_t)m * 3), *lo, *hi;
        if (x == NULL) {
            return imoabc_error_fail(err, IMOABC_ERR_NOMEM, NULL, 0, "out of memory");
        }
        lo = x + m;
        hi = lo + m;
        for (it = 0; it < m; it++) {
            double mean, sd;
            hv_stats(se, it, &mean, &sd);
            x[it] = plot_fx(F, (double)it);
            lo[it] = plot_fy(F, fmax(0.0, mean - sd));
            hi[it] = plot_fy(F, fmin(1.0, mean + sd));
        }
        if (se->runs > 1) {
            imoabc_rnd_rgba_t c = imoabc_rnd_series_colour(i);
            c.a = 64;
            imoabc_rnd_band(cv, x, lo, hi, m, c);
        }
        for (it = 0; it + 1 < m; it++) {
            double m0, m1, sd;
            hv_stats(se, it, &m0, &sd);
            hv_stats(se, it + 1, &m1, &sd);
            imoabc_rnd_segment(cv, x[it], plot_fy(F, m0), x[it + 1], plot_fy(F, m1), 2.0 * s,
                               imoabc_rnd_series_colour(i));
            imoabc_rnd_disc(cv, x[it + 1], plot_fy(F, m1), s, imoabc_rnd_series_colour(i));
        }
        free(x);
    }
    for (i = 0; i < n; i++) {
        hv_label(label, sizeof label, &series[i]);
        tw = fmax(tw, imoabc_rnd_text_width(label, F->s));
    }
    tw = fmax(tw, imoabc_rnd_text_width("band: mean +/- 1 sd", F->s));
    {
        /* Convergence curves rise to the upper left: prefer the lower right. */
        double xs[IMOABC_RENDER_MAX_SERIES * 16] = {0}, ys[IMOABC_RENDER_MAX_SERIES * 16] = {0};
        int32_t k = 0, m;
        for (i = 0; i < n; i++) {
            const imoabc_hv_series_t *se = &series[i];
            for (m = 0; m < 16; m++) {
                double mean, sd;
                it = (int32_t)((long)m * (se->iterations - 1) / 15);
                hv_stats(se, it, &mean, &sd);
                xs[k] = plot_fx(F, (double)it);
                ys[k++] = plot_fy(F, mean);
            }
        }
        imoabc_plot_legend_box(cv, F, n + 1, tw, xs, ys, k, &ex, &ey);
    }
    for (i = 0; i < n; i++) {
        imoabc_rnd_rgba_t band = imoabc_rnd_series_colour(i);
        mid = ey + RND_GLYPH_CAP * s * 0.5;
        band.a = 64;
        imoabc_rnd_rect(cv, ex, mid - 4 * s, ex + 24 * s, mid + 4 * s, band);
        imoabc_rnd_segment(cv, ex, mid, ex + 24 * s, mid, 2 * s, imoabc_rnd_series_colour(i));
        hv_label(label, sizeof label, &series[i]);
        imoabc_rnd_text(cv, ex + 30 * s, ey, label, F->s, ink);
        ey += row;
    }
    imoabc_rnd_text(cv, ex, ey, "band: mean +/- 1 sd", F->s, imoabc_rnd_hex(0x555555u, 255));
    return IMOABC_OK;
}

imoabc_status_t imoabc_render_hv_rgba(const imoabc_hv_series_t *series, int32_t n,
                                      const char *title, int32_t width_px, uint8_t *rgba,
                                      size_t len, imoabc_error_t *err)
{
    frame_t F;
    imoabc_rnd_canvas_t *cv = NULL;
    imoabc_status_t st = check_hv(series, n, width_px, err);
    if (st != IMOABC_OK) {
        return st;
    }
    hv_frame(series, n, title, width_px, &F);
    st = imoabc_rnd_open_canvas(F.pub.width_px, F.pub.height_px, rgba, len, &cv, err);
    if (st == IMOABC_OK) {
        st = draw_hv(cv, &F, series, n, title, err);
    }
    return imoabc_rnd_close_canvas(cv, st, rgba, len, err);
}

imoabc_status_t imoabc_render_hv_png(const char *png_path, const imoabc_hv_series_t *series,
                                     int32_t n, const char *title, int32_t width_px,
                                     imoabc_error_t *err)
{
    size_t len = 0;
    uint8_t *rgba;
    imoabc_status_t st = imoabc_rnd_png_start(
        png_path, check_hv(series, n, width_px, err), width_px, &rgba, &len, err);
    if (st != IMOABC_OK) {
        return st;
    }
    st = imoabc_render_hv_rgba(series, n, title, width_px, rgba, len, err);
    return imoabc_rnd_png_finish(png_path, rgba, width_px, st, err);
}
