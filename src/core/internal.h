/*
 * core/internal.h - helpers shared by the core's modules; not installed.
 */
#ifndef IMOABC_CORE_INTERNAL_H
#define IMOABC_CORE_INTERNAL_H

#include <math.h>
#include <stddef.h>
#include <stdint.h>

#include "core/arena.h"
#include "imoabc/front.h"
#include "imoabc/grid.h"
#include "imoabc/path.h"

/* Alignment of every array carved from a caller's buffer (core/arena.h). */
#define IMOABC_ALIGN 16u

/* Grid-unit tolerance of the conservative collision test: a cell within
 * this distance of a segment counts as touched. */
#define IMOABC_TOUCH_EPS 1e-6

/* 1 when world point (x, y) lies in the map rectangle of grid.h (its
 * bounds widened by rounding slack; NaN is outside). A point that passes
 * may map to grid coordinates a hair outside [0, width] x [0, height] (far
 * from the origin, a fair part of a cell): the cell walk clamps its cell
 * indices to the map, and the fast walk declines such points. */
static inline int32_t imoabc_grid_holds(const imoabc_grid_t *g, double x, double y)
{
    return x >= g->x_lo && x <= g->x_hi && y >= g->y_lo && y <= g->y_hi;
}

/* 1 when no blocked cell's closure comes nearer than grid->margin (grid
 * units: IMOABC_TOUCH_EPS, or a robot radius's fraction of a cell) to the
 * grid-space point (gx, gy), by Euclidean distance, as the segment walk
 * measures it. Cells outside the map are blocked only for a robot of some
 * size (the map rectangle is closed). The caller checks that the point is
 * inside. */
int32_t imoabc_touch_free(const imoabc_grid_t *grid, double gx, double gy);

/* 1 when a width x height grid is within the caps (IMOABC_MAX_GRID_DIM a
 * side, IMOABC_MAX_CELLS in all). */
int32_t imoabc_grid_dims_ok(int32_t width, int32_t height);

/* Parameter interval [lo, hi] of the points m + s * n that lie in the map
 * (n not zero; an empty interval when the line misses the map). */
void imoabc_grid_line_span(const imoabc_grid_t *grid, imoabc_point_t m, imoabc_point_t n,
                           double *lo, double *hi);

/* imoabc_segment_trace by the exact cell walk alone, never the fast walk
 * (src/core/world/fast_walk.c): the reference its tests compare it with. */
imoabc_status_t imoabc_segment_trace_exact(const imoabc_grid_t *grid, imoabc_point_t a,
                                           imoabc_point_t b, imoabc_trace_t *out);

/* Take a front's arrays for this archive capacity and iteration bound
 * from a (the front's part of imoabc_front_init, for a planner that carves
 * its front from its own arena); check the arena, then imoabc_front_setup. */
void imoabc_front_carve(imoabc_front_t *f, imoabc_arena_t *a, int32_t archive_capacity,
                        int32_t max_iterations);

/* The rest of imoabc_front_init on a carved front, whose arguments the
 * caller has checked. Errors: INVAL from the archive or cache. */
imoabc_status_t imoabc_front_setup(imoabc_front_t *f, int32_t archive_capacity,
                                   int32_t max_iterations, imoabc_point_t start,
                                   imoabc_point_t goal, const imoabc_objectives_t *nadir);

/* 1 when p is a probability, in [0, 1] (NaN is not). */
static inline int32_t imoabc_prob_ok(double p)
{
    return p >= 0.0 && p <= 1.0;
}

/* No frozen nadir: the configuration default of every search. */
static inline void imoabc_nadir_unset(int32_t *has_nadir, imoabc_objectives_t *nadir)
{
    *has_nadir = 0;
    nadir->length = 0.0;
    nadir->safety = 0.0;
}

/* 1 when a configuration's nadir is usable as given: none, or finite and
 * positive in both objectives. */
static inline int32_t imoabc_nadir_config_ok(int32_t has_nadir, imoabc_objectives_t nadir)
{
    return !has_nadir || (isfinite(nadir.length) && isfinite(nadir.safety) &&
                          nadir.length > 0.0 && nadir.safety > 0.0);
}

/* The rule for an unusable state, the same for every search: INVAL when
 * the state is NULL, STATE when it holds no successful init (its grid,
 * set last by init, is NULL), else OK. */
#define IMOABC_STATE_CHECK(s) \
    ((s) == NULL ? IMOABC_ERR_INVAL : (s)->grid == NULL ? IMOABC_ERR_STATE : IMOABC_OK)

/* The checks a population planner's init makes before it takes memory, in
 * this order: INVAL (grid or buf NULL), cfg_status (its configuration's
 * check; INVAL for a NULL configuration), then imoabc_task_check with the
 * configuration's nadir (NULL: none). */
imoabc_status_t imoabc_init_check(imoabc_status_t cfg_status, const imoabc_grid_t *grid,
                                  const void *buf, imoabc_point_t start, imoabc_point_t goal,
                                  const imoabc_objectives_t *nadir);

/* Normalised hypervolume of n points against (1, 1) (see imoabc_front_hv):
 * objs is normalised in place, scratch holds n points. 0 for none. */
double imoabc_hv_normalised(imoabc_objectives_t *objs, int32_t n, imoabc_objectives_t ideal,
                            imoabc_objectives_t nadir, imoabc_objectives_t *scratch);

#endif
