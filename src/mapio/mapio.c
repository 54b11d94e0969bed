/*
 * mapio.c - the public entry points: choose the reader by file name and
 * first line, keep the caller's options, finalize the grid after loading.
 */
#include <math.h>
#include <string.h>

#include "mapio/mapio_internal.h"

/* Options the caller may set; anything out of range falls back to these. */
#define MAPIO_DEFAULT_UNKNOWN_COST 0.5f

static imoabc_status_t detect_format(const char *path, imoabc_map_format_t *fmt,
                                     imoabc_map_error_t *err)
{
    imoabc_mapio_reader_t r;
    imoabc_mapio_tokens_t t;
    imoabc_status_t st;
    int rc;

    if (imoabc_mapio_has_suffix(path, ".yaml") || imoabc_mapio_has_suffix(path, ".yml")) {
        *fmt = IMOABC_MAP_ROS;
        return IMOABC_OK;
    }
    st = imoabc_mapio_open(&r, path, err); /* missing, a folder, a FIFO: that first */
    if (st != IMOABC_OK) {
        return st;
    }
    if (!imoabc_mapio_has_suffix(path, ".map")) {
        imoabc_mapio_close(&r);
        return imoabc_error_fail(err, IMOABC_ERR_FORMAT, path, 0,
                                 "unknown map format: the name must end in .map (native or "
                                 "MovingAI), .yaml or .yml (ROS map_server)");
    }
    rc = imoabc_mapio_read_line(&r, err);
    imoabc_mapio_close(&r);
    if (rc < 0) {
        return (imoabc_status_t)rc;
    }
    if (rc == 0) {
        return imoabc_error_fail(err, IMOABC_ERR_FORMAT, path, 1,
                                 "empty file: expected 'imoabc-map 1' or 'type octile'");
    }
    if (strncmp(r.buf, "type ", 5) == 0 || strncmp(r.buf, "type\t", 5) == 0) {
        *fmt = IMOABC_MAP_MOVINGAI;
        return IMOABC_OK;
    }
    imoabc_mapio_tokenize(r.buf, &t);
    if (t.count >= 1 && strcmp(t.tok[0], "imoabc-map") == 0) {
        if (t.count == 2 && strcmp(t.tok[1], "1") == 0) {
            *fmt = IMOABC_MAP_NATIVE;
            return IMOABC_OK;
        }
        return imoabc_error_fail(err, IMOABC_ERR_FORMAT, path, 1,
                                 "unsupported native map version line; this library reads "
                                 "'imoabc-map 1'");
    }
    return imoabc_error_fail(err, IMOABC_ERR_FORMAT, path, 1,
                             "first line is neither 'imoabc-map 1' (native) nor "
                             "'type ...' (MovingAI)");
}

static int options_valid(const imoabc_map_info_t *info)
{
    if (info->unknown_policy != IMOABC_UNKNOWN_BLOCKED &&
        info->unknown_policy != IMOABC_UNKNOWN_COST) {
        return 0;
    }
    return isfinite(info->unknown_cost) && info->unknown_cost >= 0.0f &&
           info->unknown_cost <= 1.0f;
}

imoabc_status_t imoabc_map_probe(const char *path, imoabc_map_info_t *info,
                                 imoabc_map_error_t *err)
{
    imoabc_map_format_t fmt = IMOABC_MAP_NATIVE;
    imoabc_status_t st;

    if (path == NULL || info == NULL) {
        return imoabc_error_fail(err, IMOABC_ERR_INVAL, IMOABC_MAPIO_SHOWN(path), 0,
                                 "probe needs a path and an info struct");
    }
    imoabc_error_reset(err, path);

    /* Probe writes every field, options included (their defaults): it never
     * reads the caller's struct, which may be uninitialised. Options are
     * set between probe and load. */
    memset(info, 0, sizeof *info);
    info->unknown_policy = IMOABC_UNKNOWN_BLOCKED;
    info->unknown_cost = MAPIO_DEFAULT_UNKNOWN_COST;
    info->resolution = 1.0;
    imoabc_inflation_default(&info->inflation);
    imoabc_mapio_stem(path, info->name, sizeof info->name);

    st = detect_format(path, &fmt, err);
    if (st != IMOABC_OK) {
        return st;
    }
    info->format = fmt;
    switch (fmt) {
    case IMOABC_MAP_NATIVE:
        return imoabc_mapio_native_probe(path, info, err);
    case IMOABC_MAP_ROS:
        return imoabc_mapio_ros_probe(path, info, err);
    case IMOABC_MAP_MOVINGAI:
        return imoabc_mapio_movingai_probe(path, info, err);
    }
    return imoabc_error_fail(err, IMOABC_ERR_FORMAT, path, 0, "unknown map format");
}

imoabc_status_t imoabc_map_load(const char *path, const imoabc_map_info_t *info,
                                imoabc_grid_t *grid, imoabc_map_error_t *err)
{
    imoabc_map_format_t fmt = IMOABC_MAP_NATIVE;
    imoabc_status_t st;

    if (path == NULL || info == NULL || grid == NULL) {
        return imoabc_error_fail(err, IMOABC_ERR_INVAL, IMOABC_MAPIO_SHOWN(path), 0,
                                 "load needs a path, the probed info and a grid");
    }
    imoabc_error_reset(err, path);
    if (grid->occupancy == NULL || grid->blocked == NULL || grid->width < 1 ||
        grid->height < 1) {
        return imoabc_error_fail(err, IMOABC_ERR_INVAL, path, 0,
                                 "grid is not initialised (call imoabc_grid_init first)");
    }
    imoabc_grid_clear(grid);
    if (!options_valid(info)) {
        return imoabc_error_fail(err, IMOABC_ERR_INVAL, path, 0,
                                 "unknown_policy must be BLOCKED or COST and unknown_cost "
                                 "a number in [0, 1]");
    }
    st = detect_format(path, &fmt, err);
    if (st != IMOABC_OK) {
        return st;
    }
    if (fmt != info->format) {
        return imoabc_error_fail(err, IMOABC_ERR_INVAL, path, 0,
                                 "info was probed from a map of another format");
    }
    switch (fmt) {
    case IMOABC_MAP_NATIVE:
        st = imoabc_mapio_native_load(path, info, grid, err);
        break;
    case IMOABC_MAP_ROS:
        st = imoabc_mapio_ros_load(path, info, grid, err);
        break;
    case IMOABC_MAP_MOVINGAI:
        st = imoabc_mapio_movingai_load(path, info, grid, err);
        break;
    default:
        st = imoabc_error_fail(err, IMOABC_ERR_FORMAT, path, 0, "unknown map format");
        break;
    }
    if (st == IMOABC_OK) {
        st = imoabc_grid_finalize(grid, &info->inflation);
        if (st != IMOABC_OK) {
            (void)imoabc_error_fail(err, st, path, 0,
                                    "the grid rejected the inflation layers (%s)",
                                    imoabc_status_str(st));
        }
    }
    if (st != IMOABC_OK) {
        imoabc_grid_clear(grid);
    }
    return st;
}

imoabc_status_t imoabc_map_image_path(const char *path, char *out, int32_t out_len,
                                      imoabc_map_error_t *err)
{
    imoabc_map_format_t fmt = IMOABC_MAP_NATIVE;
    imoabc_status_t st;

    if (path == NULL || out == NULL || out_len < 1) {
        return imoabc_error_fail(err, IMOABC_ERR_INVAL, IMOABC_MAPIO_SHOWN(path), 0,
                                 "image path needs a path and room for the answer");
    }
    imoabc_error_reset(err, path);
    out[0] = '\0';
    st = detect_format(path, &fmt, err);
    if (st != IMOABC_OK || fmt != IMOABC_MAP_ROS) {
        return st;
    }
    st = imoabc_mapio_ros_image(path, out, (size_t)out_len, err);
    if (st != IMOABC_OK) {
        out[0] = '\0';
    }
    return st;
}

const char *imoabc_map_unit_name(imoabc_map_format_t format)
{
    switch (format) {
    case IMOABC_MAP_ROS:
        return "m";
    case IMOABC_MAP_MOVINGAI:
        return "cells";
    case IMOABC_MAP_NATIVE:
    default:
        return "map units";
    }
}

double imoabc_map_default_unit_m(imoabc_map_format_t format)
{
    return format == IMOABC_MAP_ROS ? 1.0 : 0.01;
}

void imoabc_map_error_format(const imoabc_map_error_t *err, char *out, int32_t out_len)
{
    if (out_len > 0) {
        (void)imoabc_error_format(err, out, (size_t)out_len);
    }
}
