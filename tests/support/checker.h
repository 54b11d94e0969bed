/*
 * tests/support/checker.h - an independent collision checker for tests.
 *
 * It shares no code with src/core/world/path.c: it samples each segment densely
 * and, at every sample, looks at every cell whose closure is within eps of
 * the sample. A path the planner returns must pass it.
 */
#ifndef IMOABC_TEST_CHECKER_H
#define IMOABC_TEST_CHECKER_H

#include "imoabc/grid.h"
#include "imoabc/path.h"

/* 1 when every sample of segment a-b (spacing <= resolution / 64) lies in the
 * map and no cell whose closure touches a sample is blocked. */
int checker_segment_free(const imoabc_grid_t *grid, imoabc_point_t a, imoabc_point_t b);

/* 1 when every segment of path is free by checker_segment_free. */
int checker_path_free(const imoabc_grid_t *grid, const imoabc_path_t *path);

/* Brute-force safety: sums the cost of every cell whose interior some sample
 * of the path falls into, counting each maximal run of samples in the same
 * cell once (so a joint's cell counts once). Matches the library's rule on
 * paths that do not run along cell edges nor pass within 1/100 cell of a
 * grid vertex (samples beside a vertex may fall in a side cell). */
double checker_path_safety(const imoabc_grid_t *grid, const imoabc_path_t *path);

#endif
