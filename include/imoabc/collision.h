/*
 * imoabc/collision.h - footprint collision of the box-shaped robot body
 * against the blocked cells of a grid (outside the core: uses libccd).
 *
 * The body is an oriented rectangle centred on the centroid C (paper 2.1-2.2).
 * Each blocked cell is an axis-aligned square. Both are handed to libccd as
 * prisms of equal height around z = 0, so they intersect in 3-D exactly when
 * the rectangles intersect in 2-D. Only ccdGJKIntersect is called: it makes
 * no heap allocation, and it runs with a finite max_iterations.
 *
 * Rule: closures count, as for path segments (SPEC "Paths"): a body that
 * touches a blocked cell collides. It is implemented by growing every cell
 * by contact_margin map units, so that exact contact is an overlap of
 * contact_margin and not a case left to rounding. A body closer than
 * contact_margin to a cell is therefore also reported. The body must stay
 * inside the map rectangle (touching its outer edge is allowed); leaving it
 * is a collision too.
 *
 * Candidate cells: those the body's axis-aligned bounding box (grown by the
 * margin) overlaps; at most IMOABC_COLLISION_MAX_CELLS of them.
 *
 * Units: map units throughout, like the grid.
 */
#ifndef IMOABC_COLLISION_H
#define IMOABC_COLLISION_H

#include <stdint.h>

#include "imoabc/grid.h"
#include "imoabc/kinematics.h"
#include "imoabc/path.h"
#include "imoabc/status.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Bound on the candidate cells of one query (a body 256 cells on a side). */
#ifndef IMOABC_COLLISION_MAX_CELLS
#define IMOABC_COLLISION_MAX_CELLS 65536L
#endif

typedef struct {
    double contact_margin;         /* map units, >= 0 [1e-6] */
    uint32_t max_iterations;       /* GJK iterations per pair, >= 1 [100]; boxes
                                      converge in a handful */
} imoabc_collision_config_t;

/* An oriented rectangle: centre, heading of its length axis, half edges. */
typedef struct {
    double cx, cy;         /* map units */
    double theta_rad;
    double half_length;    /* along theta, map units, > 0 */
    double half_width;     /* across theta, map units, > 0 */
} imoabc_box_t;

typedef struct {
    int32_t collides;        /* 1 when the body touches a blocked cell or leaves the map */
    int32_t outside;         /* 1 when it leaves the map rectangle */
    int32_t cells_checked;   /* blocked candidate cells handed to libccd */
    int32_t hit_cx, hit_cy;  /* first blocked cell found touching, -1 when none */
} imoabc_collision_result_t;

void imoabc_collision_config_default(imoabc_collision_config_t *cfg);

/* The body of robot r whose reference point P has pose p (map units), with
 * map_unit_m metres per map unit. Errors: INVAL. */
imoabc_status_t imoabc_collision_footprint(const imoabc_robot_t *r, const imoabc_pose_t *p,
                                           double map_unit_m, imoabc_box_t *out);

/* Do two boxes intersect (closed, with the margin)? *hit = 1 or 0.
 * Errors: INVAL (NULL, non-finite, half edges <= 0, bad config). */
imoabc_status_t imoabc_collision_boxes(const imoabc_box_t *a, const imoabc_box_t *b,
                                       const imoabc_collision_config_t *cfg, int32_t *hit);

/* Check a body against the grid's blocked cells and the map edge. The grid
 * need not be finalized (only its blocked layer is read).
 * Errors: INVAL (NULL, bad box or config, grid without cells), CAPACITY
 * (more than IMOABC_COLLISION_MAX_CELLS candidate cells). */
imoabc_status_t imoabc_collision_check(const imoabc_grid_t *grid, const imoabc_box_t *body,
                                       const imoabc_collision_config_t *cfg,
                                       imoabc_collision_result_t *out);

/* What a footprint sweep along a path found. */
typedef struct {
    int32_t collides;       /* 1 when some sampled body pose collides */
    int32_t segment;        /* the segment (or, while turning, the vertex) of the
                               first collision; -1 when none */
    int32_t turning;        /* 1 when it happened while turning on a vertex */
    imoabc_pose_t pose;     /* pose of P at the first collision, map units */
    int32_t poses_checked;
} imoabc_sweep_result_t;

/* Sweep the body of robot r along path the way the tracker drives it (pose
 * of P on each segment with the segment's heading; at each vertex, and at
 * the start from start_theta_rad when it is finite, a turn on the spot
 * from the incoming to the outgoing heading the short way). The body is
 * grown by margin map units on every side, for the tracker's deviation from
 * the polyline. Poses are sampled at most min(half width, resolution / 4)
 * apart along segments and 3 degrees apart in turns, and at most
 * IMOABC_COLLISION_MAX_SWEEP poses are checked in all.
 * A path whose points are all equal is the robot staying put: its one pose
 * is checked at start_theta_rad.
 * Errors: INVAL (NULL, bad robot, config, scale or margin, path with fewer
 * than 2 or more than IMOABC_MAX_PATH_POINTS points or non-finite ones, all
 * points equal without a finite start_theta_rad), CAPACITY (more poses than
 * IMOABC_COLLISION_MAX_SWEEP would be needed). */
#ifndef IMOABC_COLLISION_MAX_SWEEP
#define IMOABC_COLLISION_MAX_SWEEP 1000000L
#endif
imoabc_status_t imoabc_collision_sweep(const imoabc_grid_t *grid, const imoabc_robot_t *r,
                                       const imoabc_path_t *path, double start_theta_rad,
                                       double map_unit_m, double margin,
                                       const imoabc_collision_config_t *cfg,
                                       imoabc_sweep_result_t *out);

#ifdef __cplusplus
}
#endif

#endif /* IMOABC_COLLISION_H */
