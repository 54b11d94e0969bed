/*
 * render/plotkit.c - the steps every image shares (see plotkit.h).
 */
#include <stdlib.h>

#include "render/plotkit.h"

imoabc_status_t imoabc_rnd_check_width(int32_t width_px, imoabc_error_t *err)
{
    if (width_px < IMOABC_RENDER_MIN_WIDTH_PX || width_px > IMOABC_RENDER_MAX_DIM_PX) {
        return imoabc_error_fail(err, IMOABC_ERR_INVAL, NULL, 0, "image width %d px outside %d..%d",
                                 (int)width_px, IMOABC_RENDER_MIN_WIDTH_PX,
                                 IMOABC_RENDER_MAX_DIM_PX);
    }
    return IMOABC_OK;
}

imoabc_status_t imoabc_rnd_frame_out(imoabc_status_t st, const void *frame, imoabc_error_t *err)
{
    if (st == IMOABC_OK && frame == NULL) {
        return imoabc_error_fail(err, IMOABC_ERR_INVAL, NULL, 0, "no frame output");
    }
    return st;
}

imoabc_status_t imoabc_rnd_open_canvas(int32_t w, int32_t h, const uint8_t *rgba, size_t len,
                                       imoabc_rnd_canvas_t **cv, imoabc_error_t *err)
{
    imoabc_status_t st = imoabc_rnd_check_pixels(rgba, len, w, h, err);
    if (st != IMOABC_OK) {
        return st;
    }
    return imoabc_rnd_canvas_create(cv, w, h, err);
}

imoabc_status_t imoabc_rnd_close_canvas(imoabc_rnd_canvas_t *cv, imoabc_status_t st,
                                        uint8_t *rgba, size_t len, imoabc_error_t *err)
{
    if (st == IMOABC_OK) {
        st = imoabc_rnd_canvas_read(cv, rgba, len, err);
    }
    imoabc_rnd_canvas_destroy(cv);
    return st;
}

imoabc_status_t imoabc_rnd_png_start(const char *png_path, imoabc_status_t st, int32_t width_px,
                                     uint8_t **rgba, size_t *len, imoabc_error_t *err)
{
    *rgba = NULL;
    if (png_path == NULL || png_path[0] == '\0') {
        return imoabc_error_fail(err, IMOABC_ERR_INVAL, NULL, 0, "no PNG file name");
    }
    if (st != IMOABC_OK) {
        return st;
    }
    *len = (size_t)width_px * (size_t)((width_px * 3) / 4) * 4;
    *rgba = malloc(*len);
    if (*rgba == NULL) {
        return imoabc_error_fail(err, IMOABC_ERR_NOMEM, NULL, 0, "out of memory");
    }
    return IMOABC_OK;
}

imoabc_status_t imoabc_rnd_png_finish(const char *png_path, uint8_t *rgba, int32_t width_px,
                                      imoabc_status_t st, imoabc_error_t *err)
{
    if (st == IMOABC_OK) {
        st = imoabc_rnd_png_write(png_path, rgba, width_px, (width_px * 3) / 4, err);
    }
    free(rgba);
    return st;
}
