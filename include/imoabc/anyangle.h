/*
 * imoabc/anyangle.h - the exact any-angle shortest path on the grid model:
 * the reference for the length end of every front, as BOA* (boa.h) is the
 * reference for the 8-connected grid front.
 *
 * What it computes: the shortest polyline from start to goal that
 * imoabc_segment_free (path.h) accepts segment by segment, i.e. under the
 * very collision rule the planners use. Such a path bends only at convex
 * corners of the blocked region (a grid corner with exactly one of its four
 * cells blocked), so the search is Dijkstra over a visibility graph whose
 * nodes are the start, the goal and those corners, each pushed off its
 * blocked cell along both axes by an offset (below), since touching a
 * blocked cell collides. An edge is a segment imoabc_segment_free accepts;
 * a segment is tested only when it would shorten a node's distance.
 *
 * Exactness (docs/model.md, "Planning for the robot's size"):
 *   - grid->margin is the point robot's tolerance (a point robot, or a
 *     robot radius of whole cells, whose configuration-space cells are
 *     blocked cells like any other): the offset is 1e-4 cell and the length
 *     is the optimum to within 2 sqrt(2) 1e-4 cell (about 2.9e-4 cell) per
 *     corner the path turns at. stats->exact = 1, lower_bound = length.
 *   - a fractional robot radius leaves a margin m > 0 of a cell that
 *     segments keep from blocked cells by Euclidean distance, so the
 *     configuration-space obstacles have rounded corners and the optimum is
 *     a curve no polyline reaches. The corners are pushed off by m + 1e-4
 *     along both axes (the two tangents' meeting point), the path returned
 *     is feasible and its length an upper bound (stats->exact = 0); the
 *     same search with the point robot's tolerance on the same blocked
 *     cells gives stats->lower_bound (to within the offsets above), since
 *     every segment free with margin m is free with the smaller tolerance.
 *
 * Use:
 *   size_t n = imoabc_anyangle_size(grid.width, grid.height);
 *   void *buf = ... n bytes, any alignment, owned by the caller ...
 *   st = imoabc_anyangle_shortest(&grid, start, goal, buf, n, &path, &stats);
 *   -- path: the shortest polyline, evaluated (path.obj) by path.h
 *
 * Cost: O(N^2) distance updates and at most as many segment tests, N the
 * nodes (at most (width + 1) (height + 1) + 2): meant for maps up to a few
 * hundred cells a side, as tests and the bench use it. One call, no step
 * protocol: it is a reference, not something a robot plans with.
 *
 * Memory: nothing is allocated; buf holds the graph (about 29 bytes a grid
 * corner) and is free again when the call returns. The grid is read only.
 */
#ifndef IMOABC_ANYANGLE_H
#define IMOABC_ANYANGLE_H

#include <stddef.h>
#include <stdint.h>

#include "imoabc/grid.h"
#include "imoabc/path.h"
#include "imoabc/status.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Offset (grid cells) of a graph node from its corner, on both axes; for a
 * fractional robot radius, beyond the margin. */
#define IMOABC_ANYANGLE_OFFSET 1e-4

typedef struct {
    double length;      /* map units: the length of the path returned */
    double lower_bound; /* map units: no free polyline is shorter (to within the
                           offsets); equal to length when exact */
    int32_t exact;      /* 1: length is the optimum (point-robot margin); 0: an
                           upper bound (a fractional robot radius) */
    int32_t nodes;      /* graph nodes, start and goal included */
    int64_t segment_tests; /* imoabc_segment_free calls, both searches */
} imoabc_anyangle_stats_t;

/* Bytes of the buffer imoabc_anyangle_shortest needs for a grid of
 * width x height cells; 0 when a side is below 1 or above
 * IMOABC_MAX_GRID_DIM. */
size_t imoabc_anyangle_size(int32_t width, int32_t height);

/* The shortest free polyline from start to goal (world units) into *path,
 * evaluated, and what it is (stats, may be NULL).
 * Errors: INVAL (NULL grid, buf or path, a grid not finalized, non-finite
 * points), OUTSIDE (start or goal off the map), BLOCKED (start or goal not
 * free: in or too near a blocked cell), NOMEM (len below
 * imoabc_anyangle_size), NO_PATH (no free polyline joins them),
 * CAPACITY (the shortest path has more than IMOABC_MAX_PATH_POINTS points).
 * On error path->count is 0 and *stats is left unchanged. */
imoabc_status_t imoabc_anyangle_shortest(const imoabc_grid_t *grid, imoabc_point_t start,
                                         imoabc_point_t goal, void *buf, size_t len,
                                         imoabc_path_t *path, imoabc_anyangle_stats_t *stats);

#ifdef __cplusplus
}
#endif

#endif /* IMOABC_ANYANGLE_H */
