/*
 * render/canvas.h - private to src/render: an off-screen OSMesa canvas with
 * 4x multisampling, the drawing primitives the images are made of, the
 * embedded bitmap font, colour helpers, axis ticks and the PNG writer.
 *
 * Coordinates are image pixels, x right, y down, pixel edges at integers,
 * so a rectangle from (x, y) to (x + 1, y + 1) covers exactly one pixel.
 */
#ifndef IMOABC_RENDER_CANVAS_H
#define IMOABC_RENDER_CANVAS_H

#include <stddef.h>
#include <stdint.h>

#include "imoabc/error.h"
#include "imoabc/status.h"

/* A colour with alpha, 0..255 each. */
typedef struct {
    uint8_t r, g, b, a;
} imoabc_rnd_rgba_t;

/* Opaque canvas (GL context, multisample framebuffer, pixel buffer). */
typedef struct imoabc_rnd_canvas imoabc_rnd_canvas_t;

/* Font metrics in font pixels; multiply by the text scale. */
#define RND_GLYPH_W 5
#define RND_GLYPH_H 9   /* rows, descender included */
#define RND_GLYPH_CAP 7 /* rows above the baseline */
#define RND_ADVANCE 6   /* glyph plus one column of space */
#define RND_LINE 11     /* baseline to baseline */

/* A caller's pixel buffer for a width x height RGBA image: INVAL when NULL,
 * NOMEM when shorter than 4 * width * height bytes (err says which). */
imoabc_status_t imoabc_rnd_check_pixels(const uint8_t *rgba, size_t len, int32_t width,
                                        int32_t height, imoabc_error_t *err);

imoabc_rnd_rgba_t imoabc_rnd_hex(uint32_t rgb, uint8_t alpha);
/* Perceptual ramp used for the trade-off, t in [0, 1]. */
imoabc_rnd_rgba_t imoabc_rnd_ramp(double t);
/* Qualitative colour of series i (colour-blind safe set). */
imoabc_rnd_rgba_t imoabc_rnd_series_colour(int32_t i);
imoabc_rnd_rgba_t imoabc_rnd_mix(imoabc_rnd_rgba_t a, imoabc_rnd_rgba_t b, double t);

/* Create a width x height canvas cleared to the background colour.
 * Errors: INVAL (size), NOMEM, STATE (OSMesa/GL failure). */
imoabc_status_t imoabc_rnd_canvas_create(imoabc_rnd_canvas_t **out, int32_t width, int32_t height,
                                         imoabc_error_t *err);
/* Resolve the samples and copy the image, top row first, into rgba. */
imoabc_status_t imoabc_rnd_canvas_read(imoabc_rnd_canvas_t *cv, uint8_t *rgba, size_t len,
                                       imoabc_error_t *err);
void imoabc_rnd_canvas_destroy(imoabc_rnd_canvas_t *cv);
/* Waits until the GL has drawn what it was given. Mesa queues every
 * primitive of a long drawing until then (a trajectory of 300 000 poses
 * held some 190 MB); a drawing of many primitives calls this every
 * IMOABC_RND_FINISH_EVERY of them, so memory stays bounded. */
#define IMOABC_RND_FINISH_EVERY 1024
void imoabc_rnd_finish(imoabc_rnd_canvas_t *cv);

/* Restrict drawing to a rectangle (image px), or lift the restriction. */
void imoabc_rnd_clip(imoabc_rnd_canvas_t *cv, double x0, double y0, double x1, double y1);
void imoabc_rnd_unclip(imoabc_rnd_canvas_t *cv);

/* Filled shapes. */
void imoabc_rnd_rect(imoabc_rnd_canvas_t *cv, double x0, double y0, double x1, double y1,
                     imoabc_rnd_rgba_t c);
void imoabc_rnd_rect_outline(imoabc_rnd_canvas_t *cv, double x0, double y0, double x1, double y1,
                             double width, imoabc_rnd_rgba_t c);
void imoabc_rnd_disc(imoabc_rnd_canvas_t *cv, double cx, double cy, double r, imoabc_rnd_rgba_t c);
/* Convex polygon, n <= 64 vertices (xy interleaved). */
void imoabc_rnd_convex(imoabc_rnd_canvas_t *cv, const double *xy, int32_t n, imoabc_rnd_rgba_t c);
/* A thick segment with square ends. */
void imoabc_rnd_segment(imoabc_rnd_canvas_t *cv, double x0, double y0, double x1, double y1,
                        double width, imoabc_rnd_rgba_t c);
/* A thick polyline with round joins and ends (opaque colours only: overlaps
 * would blend twice). xy interleaved, n points. */
void imoabc_rnd_polyline(imoabc_rnd_canvas_t *cv, const double *xy, int32_t n, double width,
                         imoabc_rnd_rgba_t c);
/* A band between two curves over the same x: x[i], lo[i], hi[i] (image px),
 * drawn as one strip so that translucent colours blend once. */
void imoabc_rnd_band(imoabc_rnd_canvas_t *cv, const double *x, const double *lo, const double *hi,
                     int32_t n, imoabc_rnd_rgba_t c);
/* An image of w x h texels (RGB, row 0 at the bottom) stretched over a
 * rectangle, nearest-neighbour. Errors: STATE when GL refuses the size. */
imoabc_status_t imoabc_rnd_image(imoabc_rnd_canvas_t *cv, const uint8_t *rgb, int32_t w, int32_t h,
                                 double x0, double y0, double x1, double y1, imoabc_error_t *err);

/* Text at integer scale. (x, y) is the top-left of the text box; rotated
 * text runs upwards (for y-axis labels) with (x, y) its bottom-left. */
void imoabc_rnd_text(imoabc_rnd_canvas_t *cv, double x, double y, const char *s, int32_t scale,
                     imoabc_rnd_rgba_t c);
void imoabc_rnd_text_up(imoabc_rnd_canvas_t *cv, double x, double y, const char *s, int32_t scale,
                        imoabc_rnd_rgba_t c);
/* A title in at most max_w pixels: at scale when it fits, else at half
 * scale (at least 1), else cut with "..." at that scale. */
void imoabc_rnd_title(imoabc_rnd_canvas_t *cv, double x, double y, const char *s, int32_t scale,
                      double max_w, imoabc_rnd_rgba_t c);
/* Width in pixels of s at scale (characters beyond IMOABC_RENDER_MAX_LABEL
 * are not drawn). */
double imoabc_rnd_text_width(const char *s, int32_t scale);
/* The font's rows for character ch (NULL rows are blank); unknown
 * characters draw as '?'. */
const char *const *imoabc_rnd_glyph(char ch);

/* "Nice" axis ticks: step 1, 2 or 5 x 10^k giving about target ticks over
 * [lo, hi]; lo and hi are widened to multiples of the step. Writes the
 * decimals the labels need. */
void imoabc_rnd_nice_range(double *lo, double *hi, int32_t target, double *step, int32_t *decimals);

/* The ticks of step inside [lo, hi] (within 1e-9 steps): how many, at most
 * max, and the first one's index k0 (tick i is at (k0 + i) * step). k0 is
 * a double: a map far from its origin (a UTM one) has multiples beyond any
 * int. 0 ticks for a step that is not positive and finite. */
int32_t imoabc_rnd_ticks(double lo, double hi, double step, int32_t max, double *k0);

/* Write rgba (top row first) as 8-bit RGB PNG. Errors: INVAL, IO. */
imoabc_status_t imoabc_rnd_png_write(const char *path, const uint8_t *rgba, int32_t width,
                                     int32_t height, imoabc_error_t *err);

#endif /* IMOABC_RENDER_CANVAS_H */
