/*
 * imoabc/config.h - compile-time capacities of libimoabc.
 *
 * Every array the library uses has one of these bounds. Exceeding a bound at
 * run time is reported as IMOABC_ERR_CAPACITY, never silently truncated.
 * Override any of them with -D at build time; the static asserts in
 * src/core/capacity.c keep the combinations sane. They size structs the
 * library shares with its callers, so a program must use the library's
 * values: `make install` writes this header with the values the library
 * was built with, and refuses others at compile time.
 */
#ifndef IMOABC_CONFIG_H
#define IMOABC_CONFIG_H

/* Largest grid edge, in cells. Real maps reach 2000 x 2000 cells and more. */
#ifndef IMOABC_MAX_GRID_DIM
#define IMOABC_MAX_GRID_DIM 4096
#endif

/* Largest number of cells in one grid (width * height). */
#ifndef IMOABC_MAX_CELLS
#define IMOABC_MAX_CELLS (4096L * 4096L)
#endif

/* Points in one path, start and goal included. */
#ifndef IMOABC_MAX_PATH_POINTS
#define IMOABC_MAX_PATH_POINTS 128
#endif

/* Samples of one curve the tracker follows (imoabc_tracker_set_curve), start
 * and goal included; about 49 bytes each in imoabc_tracker_t. A smoothed
 * Pareto member of the bundled maps takes a few hundred at the daemon's R. */
#ifndef IMOABC_TRACKER_MAX_SAMPLES
#define IMOABC_TRACKER_MAX_SAMPLES 4096
#endif

/* Food sources (population size Ps). */
#ifndef IMOABC_MAX_POPULATION
#define IMOABC_MAX_POPULATION 256
#endif

/* Members of the bounded non-dominated archive. */
#ifndef IMOABC_MAX_ARCHIVE
#define IMOABC_MAX_ARCHIVE 256
#endif

/* Nodes of one RRT tree. */
#ifndef IMOABC_MAX_RRT_NODES
#define IMOABC_MAX_RRT_NODES 8192
#endif

/* Iterations whose hypervolume is recorded (Imax cap). */
#ifndef IMOABC_MAX_ITERATIONS
#define IMOABC_MAX_ITERATIONS 10000
#endif

/* Inflation layers around blocked cells. */
#ifndef IMOABC_MAX_INFLATION_LAYERS
#define IMOABC_MAX_INFLATION_LAYERS 64
#endif

/* Space-segmentation lines perpendicular to S-T. */
#ifndef IMOABC_MAX_SEG_LINES
#define IMOABC_MAX_SEG_LINES 64
#endif

/* Vertices of one convex polygon obstacle. */
#ifndef IMOABC_MAX_POLY_VERTICES
#define IMOABC_MAX_POLY_VERTICES 64
#endif

#endif /* IMOABC_CONFIG_H */
