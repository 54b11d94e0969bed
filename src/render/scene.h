/*
 * render/scene.h - the layout of a map scene, which scene_layout.c computes
 * and scene.c draws by; internal to the renderer.
 */
#ifndef IMOABC_RENDER_SCENE_H
#define IMOABC_RENDER_SCENE_H

#include <stdint.h>

#include "imoabc/render.h"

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

/* 1 when the grid has cells only a robot of its radius cannot enter. */
int32_t imoabc_scene_has_robot_cells(const imoabc_grid_t *g);

/* The layout of scene sc at width_px (checked by the caller). */
void imoabc_scene_compute_layout(const imoabc_scene_t *sc, int32_t width_px, layout_t *L);

#endif /* IMOABC_RENDER_SCENE_H */
