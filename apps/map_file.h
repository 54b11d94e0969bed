/*
 * apps/map_file.h - a map file as the LCM programs use it: loaded into a
 * grid (any format mapio reads) and turned into the occupancy_map_t message
 * that carries it. imoabc-sim and imoabc-map-server publish that message;
 * the simulator also checks its robot against the grid. Program-local:
 * nothing here is installed.
 *
 * Memory: the grid's buffer and the message's cells are allocated here and
 * freed by imoabc_app_map_free; the message points into the struct.
 */
#ifndef IMOABC_APPS_MAP_FILE_H
#define IMOABC_APPS_MAP_FILE_H

#include <stdint.h>

#include "imoabc/grid.h"
#include "imoabc/mapio.h"

#include "imoabc_occupancy_map_t.h"

typedef struct {
    imoabc_map_info_t info;
    imoabc_grid_t grid;        /* finalized with info.inflation */
    void *grid_buf;
    int8_t *cells;             /* width * height, the message's cells */
    float layers[IMOABC_MAX_INFLATION_LAYERS];
    imoabc_occupancy_map_t msg; /* map_id from its contents (imoabc_lcm_map_id_of) */
} imoabc_app_map_t;

/* Load path into m (zeroed first). inflation_span >= 0 spreads the paper's
 * three layers over that many map units (imoabc_inflation_span, as
 * --inflation-radius does); < 0 keeps the file's own layers. The map
 * file's frozen nadir travels in the message, and its unit: unit_m metres per
 * map unit when > 0 (--map-unit-m), else imoabc_map_default_unit_m of its
 * format. Returns 0, or after printing
 * "prog: reason" on stderr the exit code imoabc-plan gives for the same
 * failure: 3 the file cannot be read, 4 it is malformed or unsupported,
 * 8 beyond the build's capacities or out of memory, 2 an inflation span
 * the map cannot hold. After a failure m holds nothing to free. */
int imoabc_app_map_load(imoabc_app_map_t *m, const char *prog, const char *path,
                        double inflation_span, double unit_m);

/* Put src in dst's place: dst's map is freed, src's moved in with the
 * message's pointers following it (its layers and name live in the
 * struct); src is left empty. */
void imoabc_app_map_move(imoabc_app_map_t *dst, imoabc_app_map_t *src);

/* Free what imoabc_app_map_load allocated; m is zeroed. NULL is fine. */
void imoabc_app_map_free(imoabc_app_map_t *m);

#endif /* IMOABC_APPS_MAP_FILE_H */
