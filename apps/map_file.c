/*
 * apps/map_file.c - a map file loaded for the LCM programs (map_file.h).
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "lcm/convert.h"
#include "map_file.h"

/* The exit code imoabc-plan gives for a map reading failure (apps/plan.h). */
static int exit_code_of(imoabc_status_t st)
{
    switch (st) {
    case IMOABC_ERR_IO:
        return 3;
    case IMOABC_ERR_CAPACITY:
    case IMOABC_ERR_NOMEM:
        return 8;
    default:
        return 4;
    }
}

/* Say why on stderr, free what m holds, return code. */
static int fail(imoabc_app_map_t *m, int code, const char *prog, const char *why)
{
    imoabc_app_map_free(m);
    fprintf(stderr, "%s: %s\n", prog, why);
    return code;
}

int imoabc_app_map_load(imoabc_app_map_t *m, const char *prog, const char *path,
                        double inflation_span, double unit_m)
{
    imoabc_map_error_t err;
    char msg[512];
    size_t n, cells;
    imoabc_status_t st;

    memset(m, 0, sizeof *m);
    st = imoabc_map_probe(path, &m->info, &err);
    if (st != IMOABC_OK) {
        imoabc_map_error_format(&err, msg, (int32_t)sizeof msg);
        return fail(m, exit_code_of(st), prog, msg);
    }
    if (inflation_span >= 0.0) {
        st = imoabc_inflation_span(&m->info.inflation, inflation_span, m->info.resolution);
        if (st != IMOABC_OK) {
            (void)snprintf(msg, sizeof msg,
                           "--inflation-radius %g needs more than the %d safety layers this "
                           "build allows at the map's resolution %g",
                           inflation_span, (int)IMOABC_MAX_INFLATION_LAYERS, m->info.resolution);
            return fail(m, 2, prog, msg);
        }
    }
    n = imoabc_grid_size(m->info.width, m->info.height);
    cells = (size_t)m->info.width * (size_t)m->info.height;
    if (n == 0) {
        (void)snprintf(msg, sizeof msg, "%s: map of %d x %d cells exceeds this build's capacity",
                       path, (int)m->info.width, (int)m->info.height);
        return fail(m, 8, prog, msg);
    }
    m->grid_buf = malloc(n);
    m->cells = malloc(cells);
    if (m->grid_buf == NULL || m->cells == NULL) {
        (void)snprintf(msg, sizeof msg, "%s: out of memory for the map", path);
        return fail(m, 8, prog, msg);
    }
    st = imoabc_grid_init(&m->grid, m->info.width, m->info.height, m->info.resolution,
                          m->info.origin_x, m->info.origin_y, m->grid_buf, n);
    if (st == IMOABC_OK) {
        st = imoabc_map_load(path, &m->info, &m->grid, &err);
    } else {
        (void)imoabc_error_fail(&err, st, path, 0, "%s", imoabc_status_str(st));
    }
    if (st != IMOABC_OK) {
        imoabc_map_error_format(&err, msg, (int32_t)sizeof msg);
        return fail(m, exit_code_of(st), prog, msg);
    }
    /* The message points at the cells, the layers and the name in m
     * (imoabc_app_map_move keeps that so). */
    st = imoabc_lcm_map_from_grid(&m->grid, &m->info.inflation, imoabc_cli_utime_now(), 1,
                                  m->info.name, &m->msg, m->cells, cells, m->layers);
    if (st != IMOABC_OK) {
        (void)snprintf(msg, sizeof msg, "%s: cannot build the map message: %s", path,
                       imoabc_status_str(st));
        return fail(m, 10, prog, msg);
    }
    /* The map file's frozen nadir travels with the map, so that the daemon
     * normalises (Hv, knee) as imoabc-plan does on the same file. */
    if (m->info.has_nadir) {
        m->msg.has_nadir = 1;
        m->msg.nadir_length = m->info.nadir.length;
        m->msg.nadir_safety = m->info.nadir.safety;
    }
    /* The receiver sizes the robot in this map's units from it. */
    m->msg.unit_m = unit_m > 0.0 ? unit_m : imoabc_map_default_unit_m(m->info.format);
    /* The id follows the contents: a restarted sender, or a file changed
     * back, must not look like another map than the one in force. */
    m->msg.map_id = imoabc_lcm_map_id_of(&m->msg);
    return 0;
}

void imoabc_app_map_move(imoabc_app_map_t *dst, imoabc_app_map_t *src)
{
    imoabc_app_map_free(dst);
    *dst = *src;
    dst->msg.cells = dst->cells;
    dst->msg.layer_cost = dst->layers;
    dst->msg.name = dst->info.name;
    memset(src, 0, sizeof *src);
}

void imoabc_app_map_free(imoabc_app_map_t *m)
{
    if (m == NULL) {
        return;
    }
    free(m->grid_buf);
    free(m->cells);
    memset(m, 0, sizeof *m);
}
