/*
 * render/scene_paths.c - a map scene's Pareto set: polylines or the curves
 * the robot drives, coloured from shortest to safest, the knee outlined on
 * top, kept corners of curves marked.
 */
#include <math.h>
#include <stdlib.h>

#include "imoabc/render.h"
#include "render/canvas.h"
#include "render/plotkit.h"
#include "render/scene.h"

imoabc_status_t imoabc_scene_check_curves(const imoabc_scene_t *sc, imoabc_error_t *err)
{
    int32_t i, k;

    for (i = 0; sc->curves != NULL && i < sc->path_count; i++) {
        const imoabc_curve_t *c = &sc->curves[i];
        if (c->count < 2 || c->sample == NULL) {
            return imoabc_error_fail(err, IMOABC_ERR_INVAL, NULL, 0,
                                     "curve %d has %d samples (needs 2 or more)", (int)i,
                                     (int)c->count);
        }
        for (k = 0; k < c->count; k++) {
            if (!isfinite(c->sample[k].x) || !isfinite(c->sample[k].y)) {
                return imoabc_error_fail(err, IMOABC_ERR_INVAL, NULL, 0,
                                         "curve %d sample %d is not finite", (int)i, (int)k);
            }
        }
    }
    return IMOABC_OK;
}

/* Points drawn for path i: its curve's samples or its own points. */
static int32_t shape_count(const imoabc_scene_t *sc, int32_t i)
{
    return sc->curves != NULL ? sc->curves[i].count : sc->paths[i].count;
}

static imoabc_point_t shape_point(const imoabc_scene_t *sc, int32_t i, int32_t k)
{
    imoabc_point_t q;
    if (sc->curves == NULL) {
        return sc->paths[i].pt[k];
    }
    q.x = sc->curves[i].sample[k].x;
    q.y = sc->curves[i].sample[k].y;
    return q;
}

static double shape_length(const imoabc_scene_t *sc, int32_t i)
{
    double len = 0.0;
    int32_t k, n = shape_count(sc, i);
    for (k = 0; k + 1 < n; k++) {
        imoabc_point_t a = shape_point(sc, i, k), b = shape_point(sc, i, k + 1);
        len += hypot(b.x - a.x, b.y - a.y);
    }
    return len;
}

static void shape_xy(const layout_t *L, const imoabc_scene_t *sc, int32_t i, double *xy)
{
    int32_t k, n = shape_count(sc, i);
    for (k = 0; k < n; k++) {
        imoabc_point_t q = shape_point(sc, i, k);
        imoabc_scene_to_px(L, sc->grid, q.x, q.y, &xy[2 * k], &xy[2 * k + 1]);
    }
}

/* Rank of every path by the length drawn (ties by index): rank 0 is the
 * shortest. Colour position t = rank / (n - 1). Quadratic, but a Pareto set
 * is a few hundred paths at most. order[rank] is the inverse. */
static void rank_paths(const imoabc_scene_t *sc, const double *len, int32_t *order)
{
    int32_t i, j;
    for (i = 0; i < sc->path_count; i++) {
        int32_t rank = 0;
        for (j = 0; j < sc->path_count; j++) {
            if (len[j] < len[i] || (j < i && len[j] == len[i])) {
                rank++;
            }
        }
        order[rank] = i;
    }
}

static double rank_t(int32_t rank, int32_t n)
{
    return n > 1 ? (double)rank / (double)(n - 1) : 0.0;
}

/* A small outlined square at every kept corner of curve i. */
static void kept_corners(imoabc_rnd_canvas_t *cv, const layout_t *L, const imoabc_scene_t *sc,
                         int32_t i, imoabc_rnd_rgba_t fill)
{
    double s = (double)L->s, px, py;
    int32_t k;
    for (k = 0; sc->curves != NULL && k < sc->curves[i].count; k++) {
        const imoabc_sample_t *q = &sc->curves[i].sample[k];
        if ((q->flags & IMOABC_SAMPLE_KEPT) == 0u) {
            continue;
        }
        imoabc_scene_to_px(L, sc->grid, q->x, q->y, &px, &py);
        imoabc_rnd_rect(cv, px - 3 * s, py - 3 * s, px + 3 * s, py + 3 * s, fill);
        imoabc_rnd_rect_outline(cv, px - 3 * s, py - 3 * s, px + 3 * s, py + 3 * s, s,
                                imoabc_rnd_hex(IMOABC_RENDER_RGB_OUTLINE, 255));
    }
}

int32_t imoabc_scene_has_kept_corners(const imoabc_scene_t *sc)
{
    int32_t i, k;
    for (i = 0; sc->curves != NULL && i < sc->path_count; i++) {
        for (k = 0; k < sc->curves[i].count; k++) {
            if ((sc->curves[i].sample[k].flags & IMOABC_SAMPLE_KEPT) != 0u) {
                return 1;
            }
        }
    }
    return 0;
}

imoabc_status_t imoabc_scene_draw_paths(imoabc_rnd_canvas_t *cv, const layout_t *L,
                                        const imoabc_scene_t *sc, double *knee_t,
                                        imoabc_error_t *err)
{
    double *len, *xy;
    int32_t *order;
    double s = (double)L->s;
    int32_t i, n = sc->path_count, most = 2;
    *knee_t = 0.0;
    if (n == 0) {
        return IMOABC_OK;
    }
    for (i = 0; i < n; i++) {
        most = shape_count(sc, i) > most ? shape_count(sc, i) : most;
    }
    len = malloc(sizeof *len * (size_t)n);
    order = calloc((size_t)n, sizeof *order); /* zeroed: every slot set */
    xy = malloc(sizeof *xy * 2 * (size_t)most);
    if (len == NULL || order == NULL || xy == NULL) {
        free(len);
        free(order);
        free(xy);
        return imoabc_error_fail(err, IMOABC_ERR_NOMEM, NULL, 0, "out of memory");
    }
    for (i = 0; i < n; i++) {
        len[i] = shape_length(sc, i);
    }
    rank_paths(sc, len, order);
    /* Safest first, so that the short paths (which hug obstacles and are
     * hardest to see) end up on top. */
    for (i = n - 1; i >= 0; i--) {
        int32_t idx = order[i];
        if (idx == sc->knee) {
            *knee_t = rank_t(i, n);
            continue;
        }
        shape_xy(L, sc, idx, xy);
        imoabc_rnd_polyline(cv, xy, shape_count(sc, idx), 1.5 * s, imoabc_rnd_ramp(rank_t(i, n)));
        kept_corners(cv, L, sc, idx, imoabc_rnd_ramp(rank_t(i, n)));
    }
    if (sc->knee >= 0) {
        shape_xy(L, sc, sc->knee, xy);
        imoabc_rnd_polyline(cv, xy, shape_count(sc, sc->knee), 5.0 * s,
                            imoabc_rnd_hex(IMOABC_RENDER_RGB_OUTLINE, 255));
        imoabc_rnd_polyline(cv, xy, shape_count(sc, sc->knee), 3.0 * s,
                            imoabc_rnd_ramp(*knee_t));
        kept_corners(cv, L, sc, sc->knee, imoabc_rnd_ramp(*knee_t));
    }
    free(len);
    free(order);
    free(xy);
    return IMOABC_OK;
}
