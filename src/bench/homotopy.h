/*
 * bench/homotopy.h - which way round the obstacles a path goes: the
 * homotopy class of a polyline among a grid's obstacles, for the studies
 * that ask whether a front offers more than one route.
 *
 * Each obstacle (an 8-connected component of blocked cells) is stood for by
 * one anchor point inside it, with a ray from the anchor straight down
 * (towards -y) to infinity. No two rays meet (their x differ), and the
 * plane with the rays cut away is simply connected, so two paths with the
 * same ends are homotopic among the anchors exactly when they cross the
 * rays in the same order once crossings that undo each other are
 * cancelled: the reduced crossing word. A crossing of obstacle k's ray is
 * the letter k + 1 when the path crosses it moving towards +x, -(k + 1)
 * moving towards -x. Paths among the obstacles themselves are homotopic
 * only if they are homotopic among the anchors, so different words always
 * mean different routes; the grid's free space has no holes the anchors
 * miss, except where an obstacle encloses free space no path from outside
 * reaches.
 *
 * Outside the core (bench library). Nothing allocates; every array is the
 * caller's.
 */
#ifndef IMOABC_BENCH_HOMOTOPY_H
#define IMOABC_BENCH_HOMOTOPY_H

#include <stdint.h>

#include "imoabc/grid.h"
#include "imoabc/path.h"
#include "imoabc/status.h"

/* The anchors of the obstacles of a finalized grid with at least min_cells
 * blocked cells each (smaller ones, specks a route does not choose a side
 * of, get none), at most cap, into anchors (world units), their number in
 * *count. An anchor is the centre of the obstacle's first cell (lowest
 * row, then lowest column), moved right by a different fraction of a
 * thousandth of a cell for each obstacle so that no two share an x. work
 * holds 2 * width * height int32 values. Errors: INVAL (NULL, a grid not
 * finalized, min_cells < 1, cap < 0), CAPACITY (more than cap obstacles;
 * *count is then the number found). */
imoabc_status_t imoabc_bench_obstacle_anchors(const imoabc_grid_t *grid, int32_t min_cells,
                                              int32_t *work, imoabc_point_t *anchors,
                                              int32_t cap, int32_t *count);

/* The reduced crossing word of path (at least 2 points) against the rays
 * of anchors[0..n), at most cap letters, into word, its length in *len.
 * A vertex exactly on a ray's line counts once, on the side of +x.
 * Errors: INVAL (NULL, n < 0, cap < 0, fewer than 2 points, non-finite
 * points), CAPACITY (the word, reduced so far, outgrew cap). */
imoabc_status_t imoabc_bench_homotopy_word(const imoabc_path_t *path,
                                           const imoabc_point_t *anchors, int32_t n,
                                           int32_t *word, int32_t cap, int32_t *len);

#endif
