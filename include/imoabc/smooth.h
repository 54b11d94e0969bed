/*
 * imoabc/smooth.h - a polyline turned into a curve the robot can drive
 * without stopping: straight pieces joined by circular arcs whose radius is
 * never below a minimum R (docs/smoothing.md).
 *
 * Rule, per interior corner of the polyline (deflection phi, 0 < phi < pi):
 *   - a blend is the arc of radius r tangent to both legs; it starts
 *     t = r tan(phi / 2) before the corner and ends t after it, and its
 *     midpoint passes r (1 - cos(phi / 2)) / cos(phi / 2) inside the vertex;
 *   - r is at most what the legs allow (neighbouring blends never overlap:
 *     a leg too short for both ends' wishes is shared between them in
 *     proportion to what each would grow beyond its smallest blend; the
 *     first and last legs belong to their one corner whole), max_radius,
 *     and what keeps the arc within max_deviation of the vertex (these two
 *     caps never go below R);
 *   - the largest such r is tried first; a blend that touches an obstacle
 *     (or leaves the map) is shrunk, geometrically towards R, R itself last
 *     (at most IMOABC_SMOOTH_TRIES radii);
 *   - where no r >= R fits (the legs are too short, the corner is a
 *     reversal, or every radius touches an obstacle), the polyline corner is
 *     kept: the robot stops there and turns in place. Where two corners'
 *     smallest blends would overlap on their shared leg, the one needing
 *     more room is kept.
 * Collinear vertices (deflection below 1e-9 rad) need no blend and are not
 * written; repeated points (closer than 1e-9 cells) are written once.
 * R = 0 writes the polyline as it is (repeats once), every corner kept.
 *
 * Collision: a blend is used only when its samples' chords, the polygon of
 * its tangents at the samples, and the straight pieces leading in and out
 * are free by imoabc_segment_free with the grid's robot radius. The arc lies
 * between chords and tangents, under half a cell apart, so the arc itself is
 * free too. Every segment written is then evaluated; should one fail
 * (rounding at the traversal's tolerance), the curve written is the
 * polyline with every corner kept, which was checked first.
 *
 * Output: samples in the caller's array, start first, goal last (both as
 * given). On a blend consecutive samples are at most sample_step apart along
 * the arc (so no chord is longer than R / 2). A straight piece is one
 * segment. The objectives of the curve are those of its sample polyline, by
 * the library's traversal and joint-cell rule (imoabc_path_evaluate's, bit
 * for bit where the samples are a path's points).
 *
 * Memory and work: no allocation; the caller owns the samples
 * (imoabc_curve_init); about 2 KB of stack. Per corner at most
 * IMOABC_SMOOTH_TRIES blends are checked, each of its sample count in
 * segments, so the work is bounded by IMOABC_SMOOTH_TRIES times the samples
 * imoabc_smooth_bound gives, in segment checks.
 *
 * Units: map units for lengths, radians for angles, 1 / map unit for
 * curvature.
 */
#ifndef IMOABC_SMOOTH_H
#define IMOABC_SMOOTH_H

#include <stdint.h>

#include "imoabc/config.h"
#include "imoabc/grid.h"
#include "imoabc/kinematics.h"
#include "imoabc/path.h"
#include "imoabc/status.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Radii tried per blend, the largest allowed first, R last. */
#define IMOABC_SMOOTH_TRIES 8

/* Bits of imoabc_sample_t.flags. */
#define IMOABC_SAMPLE_KEPT 0x1u /* a kept polyline corner: the robot stops here and
                                   turns in place, from the heading it arrived with
                                   (the previous sample's) to heading_rad */

typedef struct {
    double x, y;        /* position, map units, on the curve */
    double heading_rad; /* direction of travel leaving the sample, (-pi, pi] */
    double curvature;   /* of the curve from this sample to the next, 1 / map
                           unit, positive turning left (counter-clockwise); 0 on
                           straight pieces and at the goal */
    double s;           /* distance along the curve from the start, map units
                           (arcs measured as arcs, not chords) */
    uint32_t flags;     /* IMOABC_SAMPLE_* */
} imoabc_sample_t;

/* A smoothed path: samples in caller storage, and what smoothing did. */
typedef struct {
    imoabc_sample_t *sample;  /* capacity elements, owned by the caller */
    imoabc_objectives_t obj;  /* length and safety of the sample polyline */
    double min_radius_used;   /* smallest blend radius, map units; 0 with no blend */
    int32_t capacity;
    int32_t count;            /* samples written; 0 before smoothing or after an error */
    int32_t needed;           /* samples the curve takes: count after success; after
                                 IMOABC_ERR_CAPACITY the capacity that would do
                                 (INT32_MAX: more than an int32_t counts) */
    int32_t blends;           /* corners replaced by arcs */
    int32_t shrunk;           /* blends given a smaller radius than the largest allowed,
                                 to clear an obstacle */
    int32_t kept;             /* corners kept (flagged IMOABC_SAMPLE_KEPT) */
} imoabc_curve_t;

typedef struct {
    double min_radius;    /* R, map units, >= 0 [10]: no blend is tighter; 0 writes
                             the polyline, every corner kept */
    double max_radius;    /* largest blend radius, map units, 0 or >= min_radius;
                             0: no cap but the legs and max_deviation [0] */
    double max_deviation; /* how far from the vertex a blend may pass, map units,
                             >= 0; 0 means min_radius [0]. It caps the radius at
                             max_deviation cos(h) / (1 - cos(h)), h = phi / 2,
                             but never below R: the R blend is always tried */
    double sample_step;   /* arc length between samples on a blend, map units, in
                             [0, min_radius / 2]; 0 means min_radius / 4 [0] */
} imoabc_smooth_config_t;

/* Fill cfg with the defaults above. */
void imoabc_smooth_config_default(imoabc_smooth_config_t *cfg);

/* Check a config. Errors: INVAL (NULL, non-finite, out of range). */
imoabc_status_t imoabc_smooth_config_check(const imoabc_smooth_config_t *cfg);

/* Lay a curve over caller storage of capacity samples (>= 2); count 0.
 * Errors: INVAL. */
imoabc_status_t imoabc_curve_init(imoabc_curve_t *curve, imoabc_sample_t *storage,
                                  int32_t capacity);

/* An upper bound on the samples imoabc_smooth_path writes for path: a curve
 * of this capacity never overflows. Needs no collision check.
 * Errors: INVAL as imoabc_smooth_path. */
imoabc_status_t imoabc_smooth_bound(const imoabc_grid_t *grid, const imoabc_smooth_config_t *cfg,
                                    const imoabc_path_t *path, int32_t *max_samples);

/* Smooth path into curve and evaluate the samples' objectives. The grid must
 * be finalized, with the robot radius the curve must keep. cache may be NULL;
 * with one (cleared whenever the grid changed) the blends' checks are found
 * again by the evaluation. curve->needed says how many samples the curve
 * takes, also after CAPACITY (then nothing is written and count is 0).
 * Errors: INVAL (NULL, bad config, grid not finalized, curve not laid out by
 * imoabc_curve_init, path->count < 2 or beyond IMOABC_MAX_PATH_POINTS, a
 * non-finite point, all points equal), COLLISION (the polyline itself
 * collides), CAPACITY (more samples than curve->capacity). After an error
 * curve->count is 0. */
imoabc_status_t imoabc_smooth_path(const imoabc_grid_t *grid, const imoabc_smooth_config_t *cfg,
                                   const imoabc_path_t *path, imoabc_segcache_t *cache,
                                   imoabc_curve_t *curve);

/* The smallest radius the robot drives at speed_m_s without slowing: the
 * turn rate v / r stays within max_turn_rate_rad_s and the outer wheel,
 * v (1 + l / (2 r)) / R_wheel, within max_wheel_speed. In map units
 * (map_unit_m metres per map unit). The default robot and tracker (0.3 m/s,
 * 3 rad/s) at 1 cm per unit give 10. Errors: INVAL (NULL, bad robot,
 * non-finite or non-positive arguments, a speed the wheels cannot reach). */
imoabc_status_t imoabc_smooth_radius_for_robot(const imoabc_robot_t *robot, double speed_m_s,
                                               double max_turn_rate_rad_s, double map_unit_m,
                                               double *radius);

/* ---- a Pareto set on its curves (docs/smoothing.md, "Objectives on the
 * curves") ----
 *
 * Every path of a set is smoothed with one config, its length and safety
 * are those of its curve as sampled (imoabc_curve_t.obj, the objective code
 * of the planners), and the set is filtered again: a member is dropped when
 * another member's curve dominates its curve (imoabc_dominates), or when an
 * earlier member's curve has exactly its objectives. The members left are
 * ordered by curve length, then safety, then index, so that their lengths
 * rise strictly and their safeties fall strictly, as in a planner's result.
 * With R = 0 the curves are the polylines and a planner's result comes
 * back as it was: every member, in order, with its objectives bit for bit.
 *
 * Memory: the caller owns every array; the curves share one pool of
 * samples, laid out one after the other in the order of the paths. */
typedef struct {
    /* Caller storage (imoabc_curve_set_init). */
    imoabc_curve_t *curve;     /* capacity curves: curve[i] is paths[i]'s */
    int32_t *order;            /* capacity entries: order[0..kept) the members left,
                                  as indices into paths (and curve) */
    imoabc_objectives_t *obj;  /* capacity entries: obj[k] = curve[order[k]].obj */
    int32_t capacity;          /* entries of curve, order and obj */
    imoabc_sample_t *pool;     /* pool_samples samples, shared by the curves */
    int64_t pool_samples;

    /* Results of imoabc_smooth_set. */
    int32_t count;             /* paths smoothed; after an error, the index of the
                                  path that failed */
    int32_t kept;              /* members left after the filter */
    int64_t used;              /* samples of the pool in use */
    int32_t blends, shrunk, corners_kept; /* summed over the members left */
} imoabc_curve_set_t;

/* Lay a set over caller storage: capacity (>= 1) curves, order and obj
 * entries, and a pool of pool_samples (>= 2) samples. Errors: INVAL. */
imoabc_status_t imoabc_curve_set_init(imoabc_curve_set_t *set, imoabc_curve_t *curves,
                                      int32_t *order, imoabc_objectives_t *obj,
                                      int32_t capacity, imoabc_sample_t *pool,
                                      int64_t pool_samples);

/* Samples a pool needs for imoabc_smooth_set of these paths: the sum of
 * imoabc_smooth_bound over them. Errors: INVAL as imoabc_smooth_path. */
imoabc_status_t imoabc_smooth_set_bound(const imoabc_grid_t *grid,
                                        const imoabc_smooth_config_t *cfg,
                                        const imoabc_path_t *paths, int32_t count,
                                        int64_t *samples);

/* Smooth paths[0..count) into set (imoabc_smooth_path, with cache as
 * there), then filter and order them as above. Errors: INVAL (NULL, count
 * < 1, set not laid out), CAPACITY (count beyond set->capacity, or the pool
 * too small: imoabc_smooth_set_bound gives a size that does), the errors
 * of imoabc_smooth_path (COLLISION: a path collides). After an error
 * set->kept is 0 and set->count says which path failed. */
imoabc_status_t imoabc_smooth_set(const imoabc_grid_t *grid, const imoabc_smooth_config_t *cfg,
                                  const imoabc_path_t *paths, int32_t count,
                                  imoabc_segcache_t *cache, imoabc_curve_set_t *set);

/* The filter alone, on n objectives: order[0..*kept) receives the indices
 * of the members left, ordered as above. Needs no grid. Errors: INVAL
 * (NULL, n < 0, a non-finite objective). */
imoabc_status_t imoabc_pareto_filter(const imoabc_objectives_t *obj, int32_t n, int32_t *order,
                                     int32_t *kept);

#ifdef __cplusplus
}
#endif

#endif /* IMOABC_SMOOTH_H */
