/*
 * core/internal.h - helpers shared by the core's modules; not installed.
 */
#ifndef IMOABC_CORE_INTERNAL_H
#define IMOABC_CORE_INTERNAL_H

#include <stddef.h>
#include <stdint.h>

#include "imoabc/grid.h"
#include "imoabc/path.h"

/* Alignment of every array carved from a caller's buffer. */
#define IMOABC_ALIGN 16u

/* Grid-unit tolerance of the conservative collision test: a cell within
 * this distance of a segment counts as touched. */
#define IMOABC_TOUCH_EPS 1e-6

static inline unsigned char *imoabc_align_ptr(void *p)
{
    uintptr_t u = (uintptr_t)p;
    u = (u + (IMOABC_ALIGN - 1u)) & ~(uintptr_t)(IMOABC_ALIGN - 1u);
    return (unsigned char *)u;
}

static inline size_t imoabc_align_size(size_t n)
{
    return (n + (IMOABC_ALIGN - 1u)) & ~(size_t)(IMOABC_ALIGN - 1u);
}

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

/* imoabc_segment_trace by the exact cell walk alone, never the fast walk
 * (src/core/fast_walk.c): the reference its tests compare it with. */
imoabc_status_t imoabc_segment_trace_exact(const imoabc_grid_t *grid, imoabc_point_t a,
                                           imoabc_point_t b, imoabc_trace_t *out);

#endif
