/*
 * imoabc/grid.h - the rasterized environment model (paper 2.2).
 *
 * World coordinates are map units, x right, y up. Cell (cx, cy) covers
 * [origin_x + cx*res, origin_x + (cx+1)*res) x [origin_y + cy*res, ...);
 * row 0 is the bottom row, index = cy * width + cx.
 *
 * Per cell the grid keeps:
 *   occupancy  fraction of the cell's area covered by obstacles, in [0, 1];
 *   blocked    non-zero when the cell may not be entered: IMOABC_CELL_OBSTACLE,
 *              or IMOABC_CELL_ROBOT for the cells a robot of the radius set
 *              with imoabc_grid_set_robot_radius cannot enter;
 *   cost       max(occupancy, inflation layer value) for free cells, 1 for
 *              blocked cells, rounded to a multiple of 2^-20 so that sums are
 *              exact: the safety objective sums these;
 *   clearance  Euclidean distance in map units from the cell centre to the
 *              centre of the nearest blocked cell (exact distance transform);
 *              IMOABC_CLEARANCE_NONE when the map has no blocked cell;
 *   component  label (1, 2, ...) of the 4-connected region of free cells the
 *              cell belongs to, -1 for blocked cells.
 *
 * Memory: the caller provides one buffer of imoabc_grid_size(w, h) bytes and
 * keeps it alive as long as the grid; the grid never allocates. Building a
 * grid: imoabc_grid_init, then any number of add_rect / add_polygon /
 * set_cell, then imoabc_grid_finalize, which derives cost and clearance.
 * Queries (traversal, planning) require a finalized grid.
 */
#ifndef IMOABC_GRID_H
#define IMOABC_GRID_H

#include <stddef.h>
#include <stdint.h>

#include "imoabc/config.h"
#include "imoabc/status.h"

#ifdef __cplusplus
extern "C" {
#endif

/* pi, the one definition every module and program uses. */
#define IMOABC_PI 3.14159265358979323846

/* Accepted cell sizes and origins, map units: wide enough for any map a
 * robot uses (micrometres to kilometres per cell), narrow enough that no
 * length, area or squared distance can overflow. */
#define IMOABC_MIN_RESOLUTION 1e-9
#define IMOABC_MAX_RESOLUTION 1e9
#define IMOABC_MAX_ORIGIN 1e12

/* Clearance reported when there is no blocked cell at all. */
#define IMOABC_CLEARANCE_NONE 1.0e30f

/* Bits of grid->near: the cell itself and its neighbours by compass
 * direction (north = +y). */
#define IMOABC_NEAR_SELF 0x001u
#define IMOABC_NEAR_W 0x002u
#define IMOABC_NEAR_E 0x004u
#define IMOABC_NEAR_S 0x008u
#define IMOABC_NEAR_N 0x010u
#define IMOABC_NEAR_SW 0x020u
#define IMOABC_NEAR_SE 0x040u
#define IMOABC_NEAR_NW 0x080u
#define IMOABC_NEAR_NE 0x100u

/* Values of grid->blocked: free, an obstacle, or blocked only because the
 * robot's body would touch an obstacle (imoabc_grid_set_robot_radius). */
#define IMOABC_CELL_FREE 0u
#define IMOABC_CELL_OBSTACLE 1u
#define IMOABC_CELL_ROBOT 2u

/* Cell costs are multiples of 1 / IMOABC_COST_QUANTUM (exact sums). */
#define IMOABC_COST_QUANTUM 1048576.0

/* A cell counts as blocked once an obstacle covers more than this fraction. */
#define IMOABC_BLOCK_EPS 1e-9

typedef struct {
    double x;
    double y;
} imoabc_point_t;

/* Inflation layers: free cells at Chebyshev distance k (1..count) from a
 * blocked cell get the value layer_cost[k-1]. Paper default: 0.7, 0.4, 0.1. */
typedef struct {
    int32_t count;
    float layer_cost[IMOABC_MAX_INFLATION_LAYERS];
} imoabc_inflation_t;

typedef struct {
    /* Geometry (read-only after init). */
    int32_t width;       /* cells */
    int32_t height;      /* cells */
    double resolution;   /* map units per cell edge, > 0 */
    double origin_x;     /* world x of the lower-left corner of cell (0, 0) */
    double origin_y;     /* world y of the lower-left corner of cell (0, 0) */

    /* Per-cell layers, each width*height long, inside the caller's buffer. */
    float *occupancy;
    uint8_t *blocked;
    float *cost;
    float *clearance;
    int32_t *component;

    /* Internals. */
    int64_t *lines;      /* the distance transform's per-line work arrays */
    uint16_t *near;      /* IMOABC_NEAR_* bits: which of the cell and its 8
                            neighbours are blocked; traversal needs the exact
                            touch test only where this is not 0 */
    int32_t finalized;   /* 1 after imoabc_grid_finalize */
    double inv_resolution; /* 1 / resolution: world to grid is one product */
    double x_lo, x_hi;   /* the map rectangle in world units, widened by the */
    double y_lo, y_hi;   /* rounding of origin + size (imoabc_grid_cell_of) */
    double robot_radius; /* map units, see imoabc_grid_set_robot_radius [0] */
    double margin;       /* grid units a segment keeps from blocked cells */
    int32_t blocked_count;
    int32_t component_count;
} imoabc_grid_t;

/* The paper's three layers 0.7, 0.4, 0.1. */
void imoabc_inflation_default(imoabc_inflation_t *inf);

/* Layers given in map units, as costmap inflation is configured on robots:
 * cells within radius (map units) of a blocked cell get
 * peak * exp(-decay * (k - 1) * resolution) at Chebyshev distance k cells.
 * decay is per map unit, >= 0. Errors: INVAL for non-finite or negative
 * values, CAPACITY when radius needs more than IMOABC_MAX_INFLATION_LAYERS. */
imoabc_status_t imoabc_inflation_from_radius(imoabc_inflation_t *inf, double radius,
                                             double decay, double peak,
                                             double resolution);

/* The paper's three layers stretched over a distance, the rule of
 * --inflation-radius (docs/model.md, "Inflation layers and cost"): span D
 * (map units, >= 0) at this resolution gives n = ceil(D / resolution)
 * layers (a hair of 1e-9 cell below a whole number counts as it), and the
 * layer at Chebyshev distance k cells (1..n) the value 1 - 0.9 k / n: the
 * line through the paper's 0.7, 0.4, 0.1 at a third, two thirds and all of
 * the span, so that the outermost layer is always 0.1 and D = 3 cells is
 * imoabc_inflation_default bit for bit. D = 0 gives no layers. Errors:
 * INVAL (NULL, non-finite or negative D, resolution not > 0), CAPACITY
 * (more than IMOABC_MAX_INFLATION_LAYERS layers). inf is untouched on
 * error. */
imoabc_status_t imoabc_inflation_span(imoabc_inflation_t *inf, double span, double resolution);

/* Bytes a w x h grid needs; 0 when the dimensions are invalid or exceed the
 * compile-time capacities. */
size_t imoabc_grid_size(int32_t width, int32_t height);

/* Lay a grid over buf (at least imoabc_grid_size(w, h) bytes, any alignment).
 * All cells start free. Errors: INVAL (bad dims, resolution outside
 * [IMOABC_MIN_RESOLUTION, IMOABC_MAX_RESOLUTION], |origin| above
 * IMOABC_MAX_ORIGIN, non-finite, NULL), CAPACITY (dims beyond caps), NOMEM (len too small). */
imoabc_status_t imoabc_grid_init(imoabc_grid_t *grid, int32_t width, int32_t height,
                                 double resolution, double origin_x, double origin_y,
                                 void *buf, size_t len);

/* Mark all cells free again and un-finalize. */
void imoabc_grid_clear(imoabc_grid_t *grid);

/* Add an axis-aligned rectangle obstacle (world units, any corner order).
 * Occupancy gains the exact covered fraction of each cell (clamped at 1 where
 * obstacles overlap); cells covered more than IMOABC_BLOCK_EPS become blocked.
 * Parts outside the map are ignored. Errors: INVAL (non-finite). */
imoabc_status_t imoabc_grid_add_rect(imoabc_grid_t *grid, double x0, double y0,
                                     double x1, double y1);

/* Add a convex polygon obstacle (world units, either winding, no repeated
 * closing vertex). Same rules as add_rect. Errors: INVAL (fewer than 3
 * vertices, non-finite, not convex, zero area), CAPACITY (more than
 * IMOABC_MAX_POLY_VERTICES). */
imoabc_status_t imoabc_grid_add_polygon(imoabc_grid_t *grid, const imoabc_point_t *vertices,
                                        int32_t count);

/* Set one cell directly (raster imports). occupancy in [0, 1].
 * Errors: INVAL (cell outside the grid, occupancy out of range). */
imoabc_status_t imoabc_grid_set_cell(imoabc_grid_t *grid, int32_t cx, int32_t cy,
                                     float occupancy, int32_t blocked);

/* Plan for a robot of this radius (map units; the radius of the circle
 * about the robot's reference point that holds its footprint). 0 plans for
 * a point, as the paper does. At the next finalize, free cells nearer than
 * floor(radius / resolution) cells to an obstacle are blocked
 * (IMOABC_CELL_ROBOT: configuration-space obstacles), and segments keep the
 * remaining fraction of a cell from every blocked cell, so every point of a
 * feasible path is at least radius from every obstacle cell. Inflation
 * layers then start at the enlarged obstacles, as costmaps inflate beyond
 * the robot's footprint. Errors: INVAL (negative, non-finite), CAPACITY
 * (more than IMOABC_MAX_INFLATION_LAYERS cells). */
imoabc_status_t imoabc_grid_set_robot_radius(imoabc_grid_t *grid, double radius);

/* Derive inflation cost and clearance. Call after the last change; may be
 * called again after more changes. Errors: INVAL (NULL, bad layer values). */
imoabc_status_t imoabc_grid_finalize(imoabc_grid_t *grid, const imoabc_inflation_t *inf);

/* The queries below run in the planner's inner loops and check nothing of
 * their arguments: grid must be an initialised grid (finalized, for the
 * ones that read costs, blocking or clearance) and the out pointers valid. */

/* World point -> cell. Returns 0 and writes the cell when the point is inside
 * the map rectangle [origin, origin + size] (the top and right edges belong
 * to the last cell); returns -1 otherwise. The rectangle's bounds allow for
 * rounding: a point computed as origin_x + imoabc_grid_world_width(grid), or
 * read from a file as origin + size, is inside, within 4 units in the last
 * place of |origin| + size. Every test of the library that asks whether a
 * point is on the map uses this rectangle. */
int32_t imoabc_grid_cell_of(const imoabc_grid_t *grid, imoabc_point_t p, int32_t *cx,
                            int32_t *cy);

/* 1 when p is inside the map and its cell (and, for points on cell edges or
 * corners, every cell whose closure holds p) is free. */
int32_t imoabc_grid_point_free(const imoabc_grid_t *grid, imoabc_point_t p);

/* What keeps p from being free, for telling a user: IMOABC_CELL_FREE when
 * imoabc_grid_point_free(p); IMOABC_CELL_OBSTACLE when p lies in or on an
 * obstacle cell, or outside the map; else IMOABC_CELL_ROBOT: only the robot
 * radius (imoabc_grid_set_robot_radius) keeps p out, from an obstacle or
 * from the map's edge (imoabc_grid_edge_distance tells which). */
uint8_t imoabc_grid_point_kind(const imoabc_grid_t *grid, imoabc_point_t p);

/* Distance (map units) from p to the nearest edge of the map rectangle;
 * negative outside. With a robot radius the edge is a wall: a point nearer
 * it than the radius is not free (IMOABC_CELL_ROBOT). */
double imoabc_grid_edge_distance(const imoabc_grid_t *grid, imoabc_point_t p);

/* Clearance (map units) at p's cell; 0 outside the map or in a blocked cell. */
double imoabc_grid_clearance_at(const imoabc_grid_t *grid, imoabc_point_t p);

/* 1 when a and b lie in the same 4-connected region of free cells. A
 * collision-free path between them can exist only then (every feasible
 * segment crosses cells that share edges). Requires a finalized grid. */
int32_t imoabc_grid_connected(const imoabc_grid_t *grid, imoabc_point_t a, imoabc_point_t b);

/* Map width and height in map units. */
double imoabc_grid_world_width(const imoabc_grid_t *grid);
double imoabc_grid_world_height(const imoabc_grid_t *grid);

#ifdef __cplusplus
}
#endif

#endif /* IMOABC_GRID_H */
