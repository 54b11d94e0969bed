/*
 * imoabc/mapio.h - reading maps from files (outside the core: uses stdio).
 *
 * Three formats, chosen by file name:
 *   *.map with first line "imoabc-map 1"  native text format (docs/map-format.md)
 *   *.yaml                                ROS map_server YAML + PGM (P5 or P2)
 *   *.map otherwise ("type octile")       MovingAI grid map; start/goal come
 *                                         from a .scen file (imoabc_scen_read)
 *
 * Loading is two-pass so that the caller owns all memory:
 *   imoabc_map_probe(path, &info, &err)       -- dimensions, start, goal, ...
 *   buf = caller memory of imoabc_grid_size(info.width, info.height) bytes
 *   imoabc_grid_init(&grid, info.width, info.height, info.resolution,
 *                    info.origin_x, info.origin_y, buf, len)
 *   imoabc_map_load(path, &info, &grid, &err) -- fills the cells, finalizes
 *
 * Errors name the file, the line (0 when not line-based) and the reason in
 * err (imoabc_map_error_t, the same struct as imoabc_error_t of
 * imoabc/error.h); the status says the kind: IO (cannot open/read), PARSE
 * (malformed), FORMAT (unknown format), CAPACITY (dimensions beyond the
 * caps), INVAL. err may be NULL when the caller does not want the details;
 * after a success it names the file with line 0 and an empty reason. Every
 * format, its checks and how raster maps are interpreted (nav2 thresholds,
 * the vertical flip) are described in docs/map-format.md.
 *
 * The readers use stdio and a few kilobytes of stack, never the heap.
 */
#ifndef IMOABC_MAPIO_H
#define IMOABC_MAPIO_H

#include <stdint.h>

#include "imoabc/error.h"
#include "imoabc/grid.h"
#include "imoabc/path.h"
#include "imoabc/status.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef enum {
    IMOABC_MAP_NATIVE = 1,
    IMOABC_MAP_ROS = 2,
    IMOABC_MAP_MOVINGAI = 3
} imoabc_map_format_t;

/* How ROS cells between free_thresh and occupied_thresh are treated. */
typedef enum {
    IMOABC_UNKNOWN_BLOCKED = 0, /* trinary (default): unknown is blocked */
    IMOABC_UNKNOWN_COST = 1     /* unknown is traversable at unknown_cost */
} imoabc_unknown_policy_t;

/* A map error's detail: the file it is about (for a ROS image problem, the
 * image), the 1-based line (0 when not applicable) and the reason. The name
 * is kept so that existing code compiles; it is the library's one error
 * shape, imoabc_error_t (imoabc/error.h), and new code may use either. */
typedef imoabc_error_t imoabc_map_error_t;

typedef struct {
    imoabc_map_format_t format;
    int32_t width, height;      /* cells */
    double resolution;          /* map units per cell */
    double origin_x, origin_y;  /* world position of the lower-left map corner */
    int32_t has_start, has_goal, has_nadir;
    imoabc_point_t start, goal; /* world units */
    imoabc_objectives_t nadir;  /* frozen nadir point (native maps) */
    imoabc_inflation_t inflation; /* layers to finalize with (native maps may set them) */
    char name[64];              /* map name (native "name" line or file stem,
                                   a stem shortened to fit) */

    /* Options the caller may set after imoabc_map_probe, before
     * imoabc_map_load. Probe writes their defaults (it reads nothing from
     * info, which may be uninitialised); load checks them (INVAL). */
    imoabc_unknown_policy_t unknown_policy; /* ROS: default UNKNOWN_BLOCKED */
    float unknown_cost;                     /* ROS: cost of unknown cells when allowed [0.5] */
} imoabc_map_info_t;

/* Read a map's header: format, dimensions, resolution, origin, and start,
 * goal, nadir and inflation where the format carries them. The whole file is
 * checked, so a map that probes cleanly loads cleanly. Fields the format
 * does not carry: has_* 0, inflation the paper's default, origin (0, 0);
 * MovingAI maps get resolution 1. Errors: INVAL (NULL path or info) and
 * those above. */
imoabc_status_t imoabc_map_probe(const char *path, imoabc_map_info_t *info,
                                 imoabc_map_error_t *err);

/* Fill an initialised grid (dimensions as probed) with the map's cells and
 * finalize it with info->inflation, for the robot radius the grid was given
 * (imoabc_grid_set_robot_radius before the load; the load keeps it). Errors as above, and INVAL when the
 * grid's dimensions differ from the map's, when a native or ROS grid's
 * resolution or origin differ from the file's (a MovingAI grid may use any),
 * when the options are out of range, or when info was probed from a map of
 * another format; the grid is left cleared on error. */
imoabc_status_t imoabc_map_load(const char *path, const imoabc_map_info_t *info,
                                imoabc_grid_t *grid, imoabc_map_error_t *err);

/* Read entry index (0-based, counting scenario lines) of a MovingAI .scen
 * file: start and goal in world units of the map as loaded (cell centres,
 * y flipped so that y grows upwards; origin (0, 0): add the grid's origin
 * if it differs). map_width and map_height are the map's size in cells.
 * Errors: IO, PARSE, INVAL (index beyond the file, an entry made for a map
 * of another size, index < 0, a size below 1 x 1, resolution not positive,
 * NULL). */
imoabc_status_t imoabc_scen_read(const char *path, int32_t index, int32_t map_width,
                                 int32_t map_height, double resolution, imoabc_point_t *start,
                                 imoabc_point_t *goal, imoabc_map_error_t *err);

/* The file a map is read from besides path itself, for a caller that
 * must not write over its inputs: a ROS map's image, resolved as
 * imoabc_map_load resolves it (relative to the YAML's folder), into out;
 * for the formats kept in one file, "". Reads the YAML only, not the
 * image. On error out is "". Errors: INVAL (NULL, out_len < 1), and those
 * of the YAML's reading (IO, PARSE, FORMAT); IO also when the resolved path
 * does not fit in out_len - 1 characters. */
imoabc_status_t imoabc_map_image_path(const char *path, char *out, int32_t out_len,
                                      imoabc_map_error_t *err);

/* The name of one world unit of a map of that format, for labels: "m" for
 * ROS maps (map_server maps are in metres), "cells" for MovingAI maps (read
 * at one unit a cell), "map units" for native maps, whose unit is the
 * file's own, and for anything else. A static string, never NULL. */
const char *imoabc_map_unit_name(imoabc_map_format_t format);

/* Metres per world unit of a map of that format when nothing else says:
 * 1 for ROS maps (metres), 0.01 for the others (the paper's maps are in
 * centimetres, and MovingAI maps are read at that scale, one unit a cell).
 * The LCM programs put it in the map message (occupancy_map_t.unit_m). */
double imoabc_map_default_unit_m(imoabc_map_format_t format);

/* Format an error as "file:line: reason" (or "file: reason") into out:
 * imoabc_error_format (imoabc/error.h), kept for existing callers; out_len
 * <= 0 writes nothing. */
void imoabc_map_error_format(const imoabc_map_error_t *err, char *out, int32_t out_len);

#ifdef __cplusplus
}
#endif

#endif /* IMOABC_MAPIO_H */
