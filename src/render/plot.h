/*
 * render/plot.h - the plot frame plot.c draws and plot_hv.c uses too;
 * internal to the renderer.
 */
#ifndef IMOABC_RENDER_PLOT_H
#define IMOABC_RENDER_PLOT_H

#include <stddef.h>
#include <stdint.h>

#include "imoabc/render.h"
#include "render/canvas.h"

/* A plot's frame: the public layout and the tick choices. */
typedef struct {
    imoabc_plot_frame_t pub;
    int32_t s, margin;
    double x_step, y_step;
    int32_t x_dec, y_dec;
} frame_t;

/* Lay out a frame for width_px, the data ranges x0..x1 and y0..y1. */
void imoabc_plot_frame_layout(frame_t *F, int32_t width_px, int32_t has_title, double x0, double x1,
                              double y0, double y1);

/* Pixel x and y of data values. */
static inline double plot_fx(const frame_t *F, double v)
{
    return F->pub.box_x0_px + (v - F->pub.x_min) / (F->pub.x_max - F->pub.x_min) *
                                  (F->pub.box_x1_px - F->pub.box_x0_px);
}

static inline double plot_fy(const frame_t *F, double v)
{
    return F->pub.box_y1_px - (v - F->pub.y_min) / (F->pub.y_max - F->pub.y_min) *
                                  (F->pub.box_y1_px - F->pub.box_y0_px);
}

/* The frame: box, grid lines, ticks, axis titles and title. */
void imoabc_plot_frame_draw(imoabc_rnd_canvas_t *cv, const frame_t *F, const char *title,
                            const char *x_title, const char *y_title);

/* A legend box of rows rows inside the frame; its corner in *ex, *ey. */
void imoabc_plot_legend_box(imoabc_rnd_canvas_t *cv, const frame_t *F, int32_t rows,
                            double text_w, const double *xs, const double *ys, int32_t nmarks,
                            double *ex, double *ey);

/* A label cut to fit n bytes. */
void imoabc_plot_clip_label(char *dst, size_t n, const char *src);

#endif /* IMOABC_RENDER_PLOT_H */
