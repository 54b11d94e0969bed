/*
 * capacity.c - compile-time checks of the capacities in imoabc/config.h.
 *
 * C99 has no _Static_assert; a typedef of an array whose size is negative
 * when the condition is false stops the build with the condition's name.
 * Each line states an assumption the core's code relies on.
 */
#include "imoabc/archive.h"
#include "imoabc/config.h"
#include "imoabc/front.h"
#include "imoabc/grid.h"
#include "imoabc/path.h"
#include "imoabc/abc.h"

#define IMOABC_STATIC_ASSERT(name, cond) typedef char imoabc_static_assert_##name[(cond) ? 1 : -1]

/* Cell indices are computed as int32 (cy * width + cx). */
IMOABC_STATIC_ASSERT(cells_fit_int32, IMOABC_MAX_CELLS <= 2147483647L);
/* A grid of the largest edge in both directions may be capped by MAX_CELLS,
 * never the other way round: every edge up to MAX_GRID_DIM is usable. */
IMOABC_STATIC_ASSERT(dim_fits_cells, (long)IMOABC_MAX_GRID_DIM <= IMOABC_MAX_CELLS);
IMOABC_STATIC_ASSERT(dim_positive, IMOABC_MAX_GRID_DIM >= 1);
/* The squared vertical distances of the distance transform, at most
 * (MAX_GRID_DIM - 1)^2, are integers exact in float (up to 2^24). */
IMOABC_STATIC_ASSERT(edt_exact_in_float, ((long)IMOABC_MAX_GRID_DIM - 1L) *
                                                 ((long)IMOABC_MAX_GRID_DIM - 1L) <=
                                             16777216L);
/* A space-segmentation path (start, one point a line, goal) fits a path. */
IMOABC_STATIC_ASSERT(seg_lines_fit_path, IMOABC_MAX_SEG_LINES + 2 <= IMOABC_MAX_PATH_POINTS);
/* Paths need a start, an interior point and a goal to be crossed. */
IMOABC_STATIC_ASSERT(path_points, IMOABC_MAX_PATH_POINTS >= 3);
/* The tracker follows any path as a curve (start, goal) and counts its
 * samples in int32. */
IMOABC_STATIC_ASSERT(tracker_samples, IMOABC_TRACKER_MAX_SAMPLES >= 2 &&
                                          IMOABC_TRACKER_MAX_SAMPLES < 16777216L);
/* The archive keeps both extremes when it prunes. */
IMOABC_STATIC_ASSERT(archive_capacity, IMOABC_MAX_ARCHIVE >= 2);
/* Crossing needs a partner: Ps >= 4 is the smallest accepted population. */
IMOABC_STATIC_ASSERT(population, IMOABC_MAX_POPULATION >= 4);
IMOABC_STATIC_ASSERT(rrt_nodes, IMOABC_MAX_RRT_NODES >= 2 && IMOABC_MAX_RRT_NODES < 268435456L);
IMOABC_STATIC_ASSERT(iterations, IMOABC_MAX_ITERATIONS >= 1);
/* Chebyshev distances up to MAX_INFLATION_LAYERS + 1 are exact in float. */
IMOABC_STATIC_ASSERT(inflation_layers, IMOABC_MAX_INFLATION_LAYERS >= 3 &&
                                           IMOABC_MAX_INFLATION_LAYERS < 65536);
/* The segment cache is indexed by masking a hash. */
IMOABC_STATIC_ASSERT(seg_cache_pow2,
                     (IMOABC_SEG_CACHE_ENTRIES & (IMOABC_SEG_CACHE_ENTRIES - 1u)) == 0u);
IMOABC_STATIC_ASSERT(polygon_vertices, IMOABC_MAX_POLY_VERTICES >= 3);
