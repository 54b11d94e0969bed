/*
 * render/scene_layout.c - where a scene's parts go: the map's size in
 * pixels, the axis ticks on round numbers that fit their labels, and the
 * legend beside the map (see scene.c, which draws them).
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "imoabc/render.h"
#include "render/canvas.h"
#include "render/scene.h"

static double ticks_label_width(double lo, double hi, double step, int32_t dec, int32_t s)
{
    char buf[64];
    double w = 0.0, v, k0;
    int32_t k, n = imoabc_rnd_ticks(lo, hi, step, MAX_TICKS, &k0);
    for (k = 0; k < n; k++) {
        v = (k0 + (double)k) * step;
        (void)snprintf(buf, sizeof buf, "%.*f", (int)dec, v);
        w = fmax(w, imoabc_rnd_text_width(buf, s));
    }
    return w;
}

/* How far right of its tick an x label of width w reaches, less the inset
 * of the legend's contents (4 s) and a gap of 2 s: the legend box may start
 * here, its contents then clear the label. */
static double x_label_reach(double w, int32_t s)
{
    return w * 0.5 - 2.0 * (double)s;
}

/* Ticks for a map axis: the map's own extent is kept (a map is not padded
 * to round numbers); ticks sit on the round values inside it. */
static void axis_ticks(double lo, double hi, int32_t target, double *step, int32_t *dec)
{
    double a = lo, b = hi;
    imoabc_rnd_nice_range(&a, &b, target, step, dec);
}

/* 1 when some cell is blocked only by the robot's radius (the legend then
 * has a swatch for them). */
int32_t imoabc_scene_has_robot_cells(const imoabc_grid_t *g)
{
    size_t n = (size_t)g->width * (size_t)g->height, i;

    for (i = 0; i < n; i++) {
        if (g->blocked[i] == IMOABC_CELL_ROBOT) {
            return 1;
        }
    }
    return 0;
}

/* The most ticks (target 5 down to 2) whose labels, each label_room px
 * along the axis, fit length_px without crowding. When not even two fit (a
 * map a few pixels thin along this axis), the step doubles until at most
 * one tick is left: one label rather than labels on top of each other. */
static void fit_ticks(double lo, double hi, double length_px, int32_t s, int32_t vertical,
                      double *step, int32_t *dec)
{
    int32_t target, guard;
    for (target = 5; target >= 2; target--) {
        double room, n;
        axis_ticks(lo, hi, target, step, dec);
        room = vertical ? (double)(RND_GLYPH_CAP * s)
                        : ticks_label_width(lo, hi, *step, *dec, s);
        n = floor((hi - lo) / *step + 1e-9) + 1.0;
        if (n * (room + 3.0 * RND_ADVANCE * s) <= length_px + room) {
            return;
        }
    }
    for (guard = 0; guard < 64 && *step <= hi - lo; guard++) {
        *step *= 2.0;
    }
}

void imoabc_scene_compute_layout(const imoabc_scene_t *sc, int32_t width_px, layout_t *L)
{
    const imoabc_grid_t *g = sc->grid;
    double ww = (double)g->width * g->resolution, wh = (double)g->height * g->resolution;
    double left, right, bottom, avail_w, ppu, legend_h;
    int32_t s = width_px / 500, rows;
    if (s < 1) {
        s = 1;
    }
    if (s > 4) {
        s = 4;
    }
    memset(L, 0, sizeof *L);
    L->s = s;
    L->margin = 8 * s;
    L->top = L->margin;
    if (sc->title != NULL && sc->title[0] != '\0') {
        L->top += RND_GLYPH_CAP * 2 * s + L->margin;
    }
    axis_ticks(g->origin_y, g->origin_y + wh, 5, &L->y_step, &L->y_dec);
    left = L->margin + ticks_label_width(g->origin_y, g->origin_y + wh, L->y_step, L->y_dec, s) +
           6 * s;
    left = ceil(left);
    L->legend_w = (double)(LEGEND_CHARS * RND_ADVANCE * s + 30 * s);
    right = L->legend_w + 2 * L->margin;
    {
        /* An x label is centred on its tick, so the last one may reach past
         * the map's right edge by half its width: room for the widest. */
        double step;
        int32_t dec;
        axis_ticks(g->origin_x, g->origin_x + ww, 5, &step, &dec);
        right += ceil(fmax(0.0, x_label_reach(
                                    ticks_label_width(g->origin_x, g->origin_x + ww, step, dec, s),
                                    s) -
                                    L->margin));
    }
    bottom = 4 * s + 3 * s + RND_GLYPH_CAP * s + L->margin;
    avail_w = (double)width_px - left - right;
    ppu = avail_w / ww;
    /* Very tall maps would make very tall images: cap at twice the width. */
    if (wh * ppu > 2.0 * avail_w) {
        ppu = 2.0 * avail_w / wh;
    }
    /* Whole pixels a cell when cells are at least a pixel, so that every
     * cell edge and the map's border fall on pixel edges (crisp cells). */
    if (ppu * g->resolution >= 1.0) {
        ppu = floor(ppu * g->resolution) / g->resolution;
    }
    L->map_w = ww * ppu;
    L->map_h = wh * ppu;
    fit_ticks(g->origin_x, g->origin_x + ww, L->map_w, s, 0, &L->x_step, &L->x_dec);
    /* Fewer y ticks never widen the labels, so the left margin holds. */
    fit_ticks(g->origin_y, g->origin_y + wh, L->map_h, s, 1, &L->y_step, &L->y_dec);
    L->pub.map_x0_px = left;
    L->pub.map_y0_px = (double)L->top;
    L->pub.px_per_unit = ppu;
    L->legend_x0 = left + L->map_w + L->margin;
    {
        /* The legend starts clear of the last x label. */
        char buf[64];
        double k0, v;
        int32_t n = imoabc_rnd_ticks(g->origin_x, g->origin_x + ww, L->x_step, MAX_TICKS, &k0);
        if (n > 0) {
            v = (k0 + (double)(n - 1)) * L->x_step;
            (void)snprintf(buf, sizeof buf, "%.*f", (int)L->x_dec, v);
            L->legend_x0 = fmax(L->legend_x0,
                                ceil(left + (v - g->origin_x) * ppu +
                                     x_label_reach(imoabc_rnd_text_width(buf, s), s)));
        }
    }
    L->legend_y0 = (double)L->top;
    rows = 13 + (sc->pose_count > 0 ? 2 : 0) + imoabc_scene_has_robot_cells(g) +
           imoabc_scene_has_kept_corners(sc);
    legend_h = (double)(rows * (RND_LINE + 4) * s);
    L->pub.width_px = width_px;
    L->pub.height_px = (int32_t)ceil((double)L->top + fmax(L->map_h, legend_h) + bottom);
}
