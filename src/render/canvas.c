/*
 * render/canvas.c - OSMesa canvas and drawing primitives.
 *
 * OSMesa renders into a buffer we allocate (bottom row first). Drawing goes
 * to a 4x multisample framebuffer object and is resolved into that buffer
 * with glBlitFramebuffer, which gives smooth edges that are identical from
 * run to run (llvmpipe is deterministic). Geometry is sent with the
 * compatibility profile's immediate mode: images have at most a few
 * thousand primitives, and it keeps the module free of shader code.
 * Every GL call goes through the table render/gl.h loads from libOSMesa at
 * the first canvas, so a program that draws nothing never loads Mesa.
 */
#include <GL/gl.h>
#include <GL/glext.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "imoabc/render.h"
#include "render/canvas.h"
#include "render/gl.h"

#define MSAA_SAMPLES 4

struct imoabc_rnd_canvas {
    int32_t width, height;
    const imoabc_rnd_gl_t *gl; /* libOSMesa, loaded at the first canvas */
    OSMesaContext ctx;
    uint8_t *buf;                   /* OSMesa colour buffer, width * height * 4, bottom row first */
    GLuint fbo, colour_rb;          /* multisample target */
    GLuint resolve_fbo, resolve_rb; /* single-sample copy the samples resolve into */
    int32_t msaa;                   /* 1 when drawing into the multisample FBO */
};

imoabc_status_t imoabc_rnd_canvas_create(imoabc_rnd_canvas_t **out, int32_t width, int32_t height,
                                         imoabc_error_t *err)
{
    imoabc_rnd_canvas_t *cv;
    const imoabc_rnd_gl_t *gl;
    GLint max_w = 0, max_h = 0, max_rb = 0, max_samples = 0;
    imoabc_rnd_rgba_t bg = imoabc_rnd_hex(IMOABC_RENDER_RGB_BACKGROUND, 255);

    if (out == NULL) {
        return imoabc_error_fail(err, IMOABC_ERR_INVAL, NULL, 0, "internal: no canvas pointer");
    }
    *out = NULL;
    if (width < 1 || height < 1 || width > IMOABC_RENDER_MAX_DIM_PX ||
        height > IMOABC_RENDER_MAX_DIM_PX) {
        return imoabc_error_fail(err, IMOABC_ERR_INVAL, NULL, 0, "image size %dx%d outside 1..%d",
                                 (int)width, (int)height, IMOABC_RENDER_MAX_DIM_PX);
    }
    gl = imoabc_rnd_gl(err);
    if (gl == NULL) {
        return IMOABC_ERR_STATE;
    }
    cv = calloc(1, sizeof *cv);
    if (cv == NULL) {
        return imoabc_error_fail(err, IMOABC_ERR_NOMEM, NULL, 0, "out of memory");
    }
    cv->gl = gl;
    cv->width = width;
    cv->height = height;
    cv->buf = calloc((size_t)width * (size_t)height, 4);
    if (cv->buf == NULL) {
        free(cv);
        return imoabc_error_fail(err, IMOABC_ERR_NOMEM, NULL, 0, "out of memory for a %dx%d image",
                                 (int)width, (int)height);
    }
    /* No depth or stencil: images are painted back to front. */
    cv->ctx = cv->gl->OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, NULL);
    if (cv->ctx == NULL) {
        imoabc_rnd_canvas_destroy(cv);
        return imoabc_error_fail(err, IMOABC_ERR_STATE, NULL, 0,
                                 "OSMesa could not create a GL context");
    }
    if (!cv->gl->OSMesaMakeCurrent(cv->ctx, cv->buf, GL_UNSIGNED_BYTE, width, height)) {
        imoabc_rnd_canvas_destroy(cv);
        return imoabc_error_fail(err, IMOABC_ERR_STATE, NULL, 0,
                                 "OSMesa could not bind a %dx%d buffer", (int)width, (int)height);
    }
    cv->gl->OSMesaGetIntegerv(OSMESA_MAX_WIDTH, &max_w);
    cv->gl->OSMesaGetIntegerv(OSMESA_MAX_HEIGHT, &max_h);
    if (width > max_w || height > max_h) {
        imoabc_rnd_canvas_destroy(cv);
        return imoabc_error_fail(err, IMOABC_ERR_INVAL, NULL, 0,
                                 "image %dx%d larger than OSMesa allows (%dx%d)", (int)width,
                                 (int)height, (int)max_w, (int)max_h);
    }
    cv->gl->glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &max_rb);
    cv->gl->glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
    if (max_samples >= MSAA_SAMPLES && width <= max_rb && height <= max_rb) {
        cv->gl->glGenRenderbuffers(1, &cv->colour_rb);
        cv->gl->glBindRenderbuffer(GL_RENDERBUFFER, cv->colour_rb);
        cv->gl->glRenderbufferStorageMultisample(GL_RENDERBUFFER, MSAA_SAMPLES, GL_RGBA8, width, height);
        cv->gl->glGenFramebuffers(1, &cv->fbo);
        cv->gl->glBindFramebuffer(GL_FRAMEBUFFER, cv->fbo);
        cv->gl->glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER,
                                  cv->colour_rb);
        if (cv->gl->glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE) {
            cv->msaa = 1;
        }
        /* Resolving straight into OSMesa's own framebuffer left it
         * untouched here, so the samples resolve into an FBO of ours and
         * are read back with glReadPixels. */
        cv->gl->glGenRenderbuffers(1, &cv->resolve_rb);
        cv->gl->glBindRenderbuffer(GL_RENDERBUFFER, cv->resolve_rb);
        cv->gl->glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
        cv->gl->glGenFramebuffers(1, &cv->resolve_fbo);
        cv->gl->glBindFramebuffer(GL_FRAMEBUFFER, cv->resolve_fbo);
        cv->gl->glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER,
                                  cv->resolve_rb);
        if (cv->gl->glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
            cv->msaa = 0;
        }
        /* Without multisampling, draw straight into the OSMesa buffer. */
        cv->gl->glBindFramebuffer(GL_FRAMEBUFFER, cv->msaa ? cv->fbo : 0);
    }
    cv->gl->glViewport(0, 0, width, height);
    cv->gl->glMatrixMode(GL_PROJECTION);
    cv->gl->glLoadIdentity();
    cv->gl->glOrtho(0.0, (double)width, (double)height, 0.0, -1.0, 1.0);
    cv->gl->glMatrixMode(GL_MODELVIEW);
    cv->gl->glLoadIdentity();
    cv->gl->glDisable(GL_DEPTH_TEST);
    cv->gl->glDisable(GL_CULL_FACE);
    cv->gl->glEnable(GL_BLEND);
    cv->gl->glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    cv->gl->glClearColor((float)bg.r / 255.0f, (float)bg.g / 255.0f, (float)bg.b / 255.0f, 1.0f);
    cv->gl->glClear(GL_COLOR_BUFFER_BIT);
    if (cv->gl->glGetError() != GL_NO_ERROR) {
        imoabc_rnd_canvas_destroy(cv);
        return imoabc_error_fail(err, IMOABC_ERR_STATE, NULL, 0,
                                 "OpenGL error while setting up a %dx%d canvas", (int)width,
                                 (int)height);
    }
    *out = cv;
    return IMOABC_OK;
}

imoabc_status_t imoabc_rnd_check_pixels(const uint8_t *rgba, size_t len, int32_t width,
                                        int32_t height, imoabc_error_t *err)
{
    if (rgba == NULL) {
        return imoabc_error_fail(err, IMOABC_ERR_INVAL, NULL, 0, "no pixel buffer");
    }
    if (len < (size_t)width * (size_t)height * 4) {
        return imoabc_error_fail(err, IMOABC_ERR_NOMEM, NULL, 0,
                                 "pixel buffer of %zu bytes too small for %dx%d", len, (int)width,
                                 (int)height);
    }
    return IMOABC_OK;
}

imoabc_status_t imoabc_rnd_canvas_read(imoabc_rnd_canvas_t *cv, uint8_t *rgba, size_t len,
                                       imoabc_error_t *err)
{
    size_t row = (size_t)cv->width * 4;
    int32_t y;
    imoabc_status_t st = imoabc_rnd_check_pixels(rgba, len, cv->width, cv->height, err);
    if (st != IMOABC_OK) {
        return st;
    }
    if (cv->msaa) {
        cv->gl->glBindFramebuffer(GL_READ_FRAMEBUFFER, cv->fbo);
        cv->gl->glBindFramebuffer(GL_DRAW_FRAMEBUFFER, cv->resolve_fbo);
        cv->gl->glBlitFramebuffer(0, 0, cv->width, cv->height, 0, 0, cv->width, cv->height,
                          GL_COLOR_BUFFER_BIT, GL_NEAREST);
        cv->gl->glBindFramebuffer(GL_READ_FRAMEBUFFER, cv->resolve_fbo);
        cv->gl->glPixelStorei(GL_PACK_ALIGNMENT, 1);
        cv->gl->glReadPixels(0, 0, cv->width, cv->height, GL_RGBA, GL_UNSIGNED_BYTE, cv->buf);
        cv->gl->glBindFramebuffer(GL_FRAMEBUFFER, cv->fbo);
    }
    cv->gl->glFinish();
    if (cv->gl->glGetError() != GL_NO_ERROR) {
        return imoabc_error_fail(err, IMOABC_ERR_STATE, NULL, 0, "OpenGL error while rendering");
    }
    /* OSMesa's buffer starts with the bottom row; images start at the top. */
    for (y = 0; y < cv->height; y++) {
        memcpy(rgba + (size_t)y * row, cv->buf + (size_t)(cv->height - 1 - y) * row, row);
    }
    for (y = 0; y < cv->height; y++) {
        int32_t x;
        for (x = 0; x < cv->width; x++) {
            rgba[(size_t)y * row + (size_t)x * 4 + 3] = 255;
        }
    }
    return IMOABC_OK;
}

void imoabc_rnd_canvas_destroy(imoabc_rnd_canvas_t *cv)
{
    if (cv == NULL) {
        return;
    }
    if (cv->ctx != NULL) {
        if (cv->fbo != 0) {
            cv->gl->glBindFramebuffer(GL_FRAMEBUFFER, 0);
            cv->gl->glDeleteFramebuffers(1, &cv->fbo);
        }
        if (cv->resolve_fbo != 0) {
            cv->gl->glDeleteFramebuffers(1, &cv->resolve_fbo);
        }
        if (cv->colour_rb != 0) {
            cv->gl->glDeleteRenderbuffers(1, &cv->colour_rb);
        }
        if (cv->resolve_rb != 0) {
            cv->gl->glDeleteRenderbuffers(1, &cv->resolve_rb);
        }
        cv->gl->OSMesaDestroyContext(cv->ctx);
    }
    free(cv->buf);
    free(cv);
}

void imoabc_rnd_clip(imoabc_rnd_canvas_t *cv, double x0, double y0, double x1, double y1)
{
    /* GL's scissor box counts rows from the bottom. */
    GLint ix0 = (GLint)floor(x0), ix1 = (GLint)ceil(x1);
    GLint iy0 = (GLint)floor((double)cv->height - y1), iy1 = (GLint)ceil((double)cv->height - y0);
    cv->gl->glScissor(ix0, iy0, ix1 - ix0, iy1 - iy0);
    cv->gl->glEnable(GL_SCISSOR_TEST);
}

void imoabc_rnd_unclip(imoabc_rnd_canvas_t *cv)
{
    cv->gl->glDisable(GL_SCISSOR_TEST);
}

static void colour(const imoabc_rnd_canvas_t *cv, imoabc_rnd_rgba_t c)
{
    cv->gl->glColor4ub(c.r, c.g, c.b, c.a);
}

void imoabc_rnd_rect(imoabc_rnd_canvas_t *cv, double x0, double y0, double x1, double y1,
                     imoabc_rnd_rgba_t c)
{
    colour(cv, c);
    cv->gl->glBegin(GL_TRIANGLE_STRIP);
    cv->gl->glVertex2d(x0, y0);
    cv->gl->glVertex2d(x1, y0);
    cv->gl->glVertex2d(x0, y1);
    cv->gl->glVertex2d(x1, y1);
    cv->gl->glEnd();
}

void imoabc_rnd_rect_outline(imoabc_rnd_canvas_t *cv, double x0, double y0, double x1, double y1,
                             double width, imoabc_rnd_rgba_t c)
{
    imoabc_rnd_rect(cv, x0, y0, x1, y0 + width, c);
    imoabc_rnd_rect(cv, x0, y1 - width, x1, y1, c);
    imoabc_rnd_rect(cv, x0, y0 + width, x0 + width, y1 - width, c);
    imoabc_rnd_rect(cv, x1 - width, y0 + width, x1, y1 - width, c);
}

void imoabc_rnd_disc(imoabc_rnd_canvas_t *cv, double cx, double cy, double r, imoabc_rnd_rgba_t c)
{
    /* Enough sides that the polygon's error stays under a tenth of a pixel. */
    int32_t sides = (int32_t)ceil(IMOABC_PI / acos(1.0 - fmin(0.1 / fmax(r, 0.1), 1.0)));
    int32_t i;
    if (sides < 8) {
        sides = 8;
    }
    if (sides > 256) {
        sides = 256;
    }
    colour(cv, c);
    cv->gl->glBegin(GL_TRIANGLE_FAN);
    cv->gl->glVertex2d(cx, cy);
    for (i = 0; i <= sides; i++) {
        double a = 2.0 * IMOABC_PI * (double)i / (double)sides;
        cv->gl->glVertex2d(cx + r * cos(a), cy + r * sin(a));
    }
    cv->gl->glEnd();
}

void imoabc_rnd_convex(imoabc_rnd_canvas_t *cv, const double *xy, int32_t n, imoabc_rnd_rgba_t c)
{
    int32_t i;
    if (n < 3 || n > 64) {
        return;
    }
    colour(cv, c);
    cv->gl->glBegin(GL_TRIANGLE_FAN);
    for (i = 0; i < n; i++) {
        cv->gl->glVertex2d(xy[2 * i], xy[2 * i + 1]);
    }
    cv->gl->glEnd();
}

void imoabc_rnd_segment(imoabc_rnd_canvas_t *cv, double x0, double y0, double x1, double y1,
                        double width, imoabc_rnd_rgba_t c)
{
    double dx = x1 - x0, dy = y1 - y0;
    double len = sqrt(dx * dx + dy * dy);
    double nx, ny;
    if (!(len > 0.0)) {
        return;
    }
    nx = -dy / len * width * 0.5;
    ny = dx / len * width * 0.5;
    colour(cv, c);
    cv->gl->glBegin(GL_TRIANGLE_STRIP);
    cv->gl->glVertex2d(x0 + nx, y0 + ny);
    cv->gl->glVertex2d(x0 - nx, y0 - ny);
    cv->gl->glVertex2d(x1 + nx, y1 + ny);
    cv->gl->glVertex2d(x1 - nx, y1 - ny);
    cv->gl->glEnd();
}

void imoabc_rnd_polyline(imoabc_rnd_canvas_t *cv, const double *xy, int32_t n, double width,
                         imoabc_rnd_rgba_t c)
{
    int32_t i;
    for (i = 0; i + 1 < n; i++) {
        imoabc_rnd_segment(cv, xy[2 * i], xy[2 * i + 1], xy[2 * i + 2], xy[2 * i + 3], width, c);
    }
    for (i = 0; i < n; i++) {
        imoabc_rnd_disc(cv, xy[2 * i], xy[2 * i + 1], width * 0.5, c);
    }
}

void imoabc_rnd_band(imoabc_rnd_canvas_t *cv, const double *x, const double *lo, const double *hi,
                     int32_t n, imoabc_rnd_rgba_t c)
{
    int32_t i;
    colour(cv, c);
    cv->gl->glBegin(GL_TRIANGLE_STRIP);
    for (i = 0; i < n; i++) {
        cv->gl->glVertex2d(x[i], lo[i]);
        cv->gl->glVertex2d(x[i], hi[i]);
    }
    cv->gl->glEnd();
}

imoabc_status_t imoabc_rnd_image(imoabc_rnd_canvas_t *cv, const uint8_t *rgb, int32_t w, int32_t h,
                                 double x0, double y0, double x1, double y1, imoabc_error_t *err)
{
    GLuint tex = 0;
    GLint max_tex = 0;
    cv->gl->glGetIntegerv(GL_MAX_TEXTURE_SIZE, &max_tex);
    if (w < 1 || h < 1 || w > max_tex || h > max_tex) {
        return imoabc_error_fail(err, IMOABC_ERR_STATE, NULL, 0,
                                 "map of %dx%d cells exceeds the GL texture limit %d", (int)w,
                                 (int)h, (int)max_tex);
    }
    cv->gl->glGenTextures(1, &tex);
    cv->gl->glBindTexture(GL_TEXTURE_2D, tex);
    cv->gl->glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    cv->gl->glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    cv->gl->glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    cv->gl->glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    cv->gl->glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    cv->gl->glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB8, w, h, 0, GL_RGB, GL_UNSIGNED_BYTE, rgb);
    cv->gl->glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    cv->gl->glEnable(GL_TEXTURE_2D);
    cv->gl->glColor4ub(255, 255, 255, 255);
    /* Texel row 0 is the map's bottom row: it goes to the image's y1. */
    cv->gl->glBegin(GL_TRIANGLE_STRIP);
    cv->gl->glTexCoord2d(0.0, 1.0);
    cv->gl->glVertex2d(x0, y0);
    cv->gl->glTexCoord2d(1.0, 1.0);
    cv->gl->glVertex2d(x1, y0);
    cv->gl->glTexCoord2d(0.0, 0.0);
    cv->gl->glVertex2d(x0, y1);
    cv->gl->glTexCoord2d(1.0, 0.0);
    cv->gl->glVertex2d(x1, y1);
    cv->gl->glEnd();
    cv->gl->glDisable(GL_TEXTURE_2D);
    cv->gl->glDeleteTextures(1, &tex);
    if (cv->gl->glGetError() != GL_NO_ERROR) {
        return imoabc_error_fail(err, IMOABC_ERR_STATE, NULL, 0,
                                 "OpenGL refused a %dx%d map texture", (int)w, (int)h);
    }
    return IMOABC_OK;
}

/* Each ink pixel of a glyph becomes one square; with integer positions and
 * scale the squares cover whole pixels, so text stays crisp under MSAA. */
static void text_impl(const imoabc_rnd_canvas_t *cv, double x, double y, const char *s, int32_t scale, imoabc_rnd_rgba_t c,
                      int32_t up)
{
    int32_t i, row, col;
    double ox = floor(x + 0.5), oy = floor(y + 0.5), sc = (double)scale;
    colour(cv, c);
    cv->gl->glBegin(GL_QUADS);
    for (i = 0; i < IMOABC_RENDER_MAX_LABEL && s[i] != '\0'; i++) {
        const char *const *rows = imoabc_rnd_glyph(s[i]);
        for (row = 0; row < RND_GLYPH_H; row++) {
            if (rows[row] == NULL) {
                continue;
            }
            for (col = 0; col < RND_GLYPH_W && rows[row][col] != '\0'; col++) {
                double u = (double)(i * RND_ADVANCE + col) * sc, v = (double)row * sc;
                if (rows[row][col] != '#') {
                    continue;
                }
                if (up) {
                    /* Rotated 90 degrees counter-clockwise around (ox, oy). */
                    cv->gl->glVertex2d(ox + v, oy - u);
                    cv->gl->glVertex2d(ox + v + sc, oy - u);
                    cv->gl->glVertex2d(ox + v + sc, oy - u - sc);
                    cv->gl->glVertex2d(ox + v, oy - u - sc);
                } else {
                    cv->gl->glVertex2d(ox + u, oy + v);
                    cv->gl->glVertex2d(ox + u + sc, oy + v);
                    cv->gl->glVertex2d(ox + u + sc, oy + v + sc);
                    cv->gl->glVertex2d(ox + u, oy + v + sc);
                }
            }
        }
    }
    cv->gl->glEnd();
}

void imoabc_rnd_text(imoabc_rnd_canvas_t *cv, double x, double y, const char *s, int32_t scale,
                     imoabc_rnd_rgba_t c)
{
    if (s != NULL) {
        text_impl(cv, x, y, s, scale, c, 0);
    }
}

void imoabc_rnd_text_up(imoabc_rnd_canvas_t *cv, double x, double y, const char *s, int32_t scale,
                        imoabc_rnd_rgba_t c)
{
    if (s != NULL) {
        text_impl(cv, x, y, s, scale, c, 1);
    }
}

void imoabc_rnd_title(imoabc_rnd_canvas_t *cv, double x, double y, const char *s, int32_t scale,
                      double max_w, imoabc_rnd_rgba_t c)
{
    char buf[IMOABC_RENDER_MAX_LABEL + 4];
    size_t n;
    if (s == NULL) {
        return;
    }
    if (imoabc_rnd_text_width(s, scale) > max_w && scale > 1) {
        scale /= 2;
    }
    (void)snprintf(buf, sizeof buf, "%.*s", IMOABC_RENDER_MAX_LABEL, s);
    n = strlen(buf);
    /* Cut characters until it fits; bounded by the label length. */
    while (n > 3 && imoabc_rnd_text_width(buf, scale) > max_w) {
        n--;
        buf[n - 3] = '.';
        buf[n - 2] = '.';
        buf[n - 1] = '.';
        buf[n] = '\0';
    }
    imoabc_rnd_text(cv, x, y, buf, scale, c);
}

double imoabc_rnd_text_width(const char *s, int32_t scale)
{
    size_t n;
    if (s == NULL) {
        return 0.0;
    }
    n = strlen(s);
    if (n > IMOABC_RENDER_MAX_LABEL) {
        n = IMOABC_RENDER_MAX_LABEL;
    }
    if (n == 0) {
        return 0.0;
    }
    return (double)((int32_t)n * RND_ADVANCE - 1) * (double)scale;
}

void imoabc_rnd_finish(imoabc_rnd_canvas_t *cv)
{
    cv->gl->glFinish();
}
