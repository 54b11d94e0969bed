/*
 * render/plotkit.h - the steps every image of the renderer shares, once:
 * the width check, the caller's pixels and the canvas around a drawing,
 * the PNG buffer and its write, and letting the GL catch up.
 */
#ifndef IMOABC_RENDER_PLOTKIT_H
#define IMOABC_RENDER_PLOTKIT_H

#include <stddef.h>
#include <stdint.h>

#include "imoabc/render.h"
#include "render/canvas.h"

/* INVAL with err when width_px is outside what an image may be. */
imoabc_status_t imoabc_rnd_check_width(int32_t width_px, imoabc_error_t *err);

/* st (the inputs' check), or INVAL when a frame has nowhere to go. */
imoabc_status_t imoabc_rnd_frame_out(imoabc_status_t st, const void *frame, imoabc_error_t *err);

/* The caller's pixels checked for a w x h image, and a canvas of that size. */
imoabc_status_t imoabc_rnd_open_canvas(int32_t w, int32_t h, const uint8_t *rgba, size_t len,
                                       imoabc_rnd_canvas_t **cv, imoabc_error_t *err);

/* The canvas read into rgba when all went well (st), then destroyed. */
imoabc_status_t imoabc_rnd_close_canvas(imoabc_rnd_canvas_t *cv, imoabc_status_t st,
                                        uint8_t *rgba, size_t len, imoabc_error_t *err);

/* A plot's PNG, step one: its name, the inputs' check (st) and a buffer
 * for its width_px x 3/4 pixels (*rgba, *len; freed by png_finish). */
imoabc_status_t imoabc_rnd_png_start(const char *png_path, imoabc_status_t st, int32_t width_px,
                                     uint8_t **rgba, size_t *len, imoabc_error_t *err);

/* Step two: the pixels drawn (st) written to png_path; the buffer freed. */
imoabc_status_t imoabc_rnd_png_finish(const char *png_path, uint8_t *rgba, int32_t width_px,
                                      imoabc_status_t st, imoabc_error_t *err);

#endif /* IMOABC_RENDER_PLOTKIT_H */
