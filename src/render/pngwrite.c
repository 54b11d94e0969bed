/*
 * render/pngwrite.c - 8-bit RGB PNG output through libpng.
 *
 * Only IHDR, IDAT and IEND are written (no time or text chunks) with fixed
 * compression settings, so equal pixels give equal files.
 */
#include <errno.h>
#include <png.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "render/canvas.h"

/* libpng reports errors by longjmp; everything the handler path touches
 * after setjmp lives in this struct, which is not modified after setjmp
 * except through volatile-free pointers set before it. */
typedef struct {
    FILE *fp;
    png_structp png;
    png_infop info;
    uint8_t *row;
    struct stat opened; /* the file written, as opened */
    int regular;        /* it was a regular file: a failed write may remove it */
} png_job_t;

/* A half-written image is removed, but only the regular file this call
 * opened: never a device, a FIFO, or a file that took its name since. */
static void remove_written(const png_job_t *job, const char *path)
{
    struct stat now;
    if (job->regular && lstat(path, &now) == 0 && S_ISREG(now.st_mode) &&
        now.st_dev == job->opened.st_dev && now.st_ino == job->opened.st_ino) {
        (void)remove(path);
    }
}

static void png_quiet_warning(png_structp png, png_const_charp msg)
{
    (void)png;
    (void)msg;
}

/* libpng's default error handler prints "libpng error: ..." on stderr
 * before it jumps; the caller's message says it in one line instead. */
static void png_quiet_error(png_structp png, png_const_charp msg)
{
    (void)msg;
    png_longjmp(png, 1);
}

static imoabc_status_t write_rows(png_job_t *job, const uint8_t *rgba, int32_t width,
                                  int32_t height)
{
    int32_t y, x;
    if (setjmp(png_jmpbuf(job->png))) {
        return IMOABC_ERR_IO;
    }
    png_init_io(job->png, job->fp);
    png_set_IHDR(job->png, job->info, (png_uint_32)width, (png_uint_32)height, 8,
                 PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
                 PNG_FILTER_TYPE_DEFAULT);
    png_set_compression_level(job->png, 6);
    png_write_info(job->png, job->info);
    for (y = 0; y < height; y++) {
        const uint8_t *src = rgba + (size_t)y * (size_t)width * 4;
        for (x = 0; x < width; x++) {
            job->row[3 * x] = src[4 * x];
            job->row[3 * x + 1] = src[4 * x + 1];
            job->row[3 * x + 2] = src[4 * x + 2];
        }
        png_write_row(job->png, job->row);
    }
    png_write_end(job->png, NULL);
    return IMOABC_OK;
}

imoabc_status_t imoabc_rnd_png_write(const char *path, const uint8_t *rgba, int32_t width,
                                     int32_t height, imoabc_error_t *err)
{
    png_job_t job;
    imoabc_status_t st;
    if (path == NULL || path[0] == '\0' || rgba == NULL || width < 1 || height < 1) {
        return imoabc_error_fail(err, IMOABC_ERR_INVAL, NULL, 0,
                                 "PNG output: no file name or empty image");
    }
    memset(&job, 0, sizeof job);
    job.row = malloc((size_t)width * 3);
    if (job.row == NULL) {
        return imoabc_error_fail(err, IMOABC_ERR_NOMEM, NULL, 0, "out of memory");
    }
    job.fp = fopen(path, "wb");
    if (job.fp == NULL) {
        free(job.row);
        return imoabc_error_fail(err, IMOABC_ERR_IO, path, 0, "cannot open for writing");
    }
    job.regular = fstat(fileno(job.fp), &job.opened) == 0 && S_ISREG(job.opened.st_mode);
    job.png = png_create_write_struct(PNG_LIBPNG_VER_STRING, NULL, png_quiet_error,
                                      png_quiet_warning);
    if (job.png != NULL) {
        job.info = png_create_info_struct(job.png);
    }
    if (job.png == NULL || job.info == NULL) {
        png_destroy_write_struct(&job.png, NULL);
        fclose(job.fp);
        free(job.row);
        remove_written(&job, path);
        return imoabc_error_fail(err, IMOABC_ERR_NOMEM, NULL, 0, "out of memory in libpng");
    }
    errno = 0;
    st = write_rows(&job, rgba, width, height);
    png_destroy_write_struct(&job.png, &job.info);
    if (fclose(job.fp) != 0 && st == IMOABC_OK) {
        st = IMOABC_ERR_IO;
    }
    free(job.row);
    if (st != IMOABC_OK) {
        int why = errno != 0 ? errno : EIO;
        remove_written(&job, path);
        (void)imoabc_error_fail(err, st, path, 0, "write failed: %s", strerror(why));
    }
    return st;
}
