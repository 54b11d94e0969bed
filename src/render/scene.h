/*
 * render/scene.h - the layout of a map scene, which scene_layout.c computes
 * and scene.c draws by; internal to the renderer.
 */
#ifndef IMOABC_RENDER_SCENE_H
#define IMOABC_RENDER_SCENE_H

#include <stdint.h>

#include <stddef.h>

#include "imoabc/render.h"
#include "render/canvas.h"

/* Legend text is at most this many characters wide (labels are short). */
#define LEGEND_CHARS 18
#define MAX_TICKS 64

typedef struct {
    imoabc_scene_layout_t pub;
    int32_t s;           /* text scale */
    int32_t margin;      /* px */
    int32_t top;         /* y of the map's top edge */
    double map_w, map_h; /* px */
    double legend_x0, legend_y0, legend_w;
    double x_step, y_step; /* tick steps, map units */
    int32_t x_dec, y_dec;
} layout_t;

/* World point (x, y) -> image pixel (*px, *py) in layout L. */
static inline void imoabc_scene_to_px(const layout_t *L, const imoabc_grid_t *g, double x,
                                      double y, double *px, double *py)
{
    double wh = (double)g->height * g->resolution;
    *px = L->pub.map_x0_px + (x - g->origin_x) * L->pub.px_per_unit;
    *py = L->pub.map_y0_px + (g->origin_y + wh - y) * L->pub.px_per_unit;
}

/* 1 when the grid has cells only a robot of its radius cannot enter. */
int32_t imoabc_scene_has_robot_cells(const imoabc_grid_t *g);
/* 1 when a curve of the scene keeps a polyline corner (the robot stops and
 * turns in place there; the legend then says what the marks mean). */
int32_t imoabc_scene_has_kept_corners(const imoabc_scene_t *sc);

/* The layout of scene sc at width_px (checked by the caller). */
void imoabc_scene_compute_layout(const imoabc_scene_t *sc, int32_t width_px, layout_t *L);

/* The Pareto set of sc (its curves, when it has them), safest first, the
 * knee last and outlined; *knee_t is the knee's place on the colour ramp
 * (scene_paths.c). Errors: NOMEM. */
imoabc_status_t imoabc_scene_draw_paths(imoabc_rnd_canvas_t *cv, const layout_t *L,
                                        const imoabc_scene_t *sc, double *knee_t,
                                        imoabc_error_t *err);

/* INVAL, with the reason, for curves that cannot be drawn (scene_paths.c). */
imoabc_status_t imoabc_scene_check_curves(const imoabc_scene_t *sc, imoabc_error_t *err);

#endif /* IMOABC_RENDER_SCENE_H */
