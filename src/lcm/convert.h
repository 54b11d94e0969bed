/*
 * src/lcm/convert.h - validation of decoded LCM messages and conversion
 * between them and the core's types.
 *
 * Every message is checked before use: counts against arrays, NaN and
 * infinity, ranges, and sizes against the receiver's capacity. A check
 * never allocates; it fills a verdict with a planner_status_t CODE_* and a
 * one-line reason (an imoabc_error_t, imoabc/error.h). Conversions write into storage the caller owns, so the
 * daemon can build and encode outgoing messages without the heap.
 *
 * Cell codes of occupancy_map_t (as ROS nav_msgs/OccupancyGrid):
 *   -1 unknown (blocked), 0..99 traversable with occupancy code / 100,
 *   100 blocked.
 */
#ifndef IMOABC_LCM_CONVERT_H
#define IMOABC_LCM_CONVERT_H

#include <stddef.h>
#include <stdint.h>

#include "imoabc/grid.h"
#include "imoabc/path.h"
#include "imoabc/abc.h"
#include "imoabc/error.h"
#include "imoabc/smooth.h"
#include "imoabc/status.h"

#include "imoabc_occupancy_map_t.h"
#include "imoabc_pareto_set_t.h"
#include "imoabc_plan_request_t.h"
#include "imoabc_planner_params_t.h"
#include "imoabc_robot_command_t.h"
#include "imoabc_robot_state_t.h"

#define IMOABC_LCM_CELL_UNKNOWN ((int8_t)-1)
#define IMOABC_LCM_CELL_BLOCKED ((int8_t)100)

/* A CANCEL or STOP may ask to brake more gently than the robot can, down
 * to this fraction of its wheel acceleration limit: no stop takes more than
 * ten times its shortest braking. */
#define IMOABC_LCM_MIN_DECEL_FRACTION 0.1

/* Largest deadline a request may ask for, ms (ten minutes). */
#define IMOABC_LCM_MAX_DEADLINE_MS 600000

/* The outcome of a check: code is a planner_status_t CODE_* (0 = accepted;
 * not an imoabc_status_t), err the detail in the library's one error shape
 * (imoabc/error.h): err.reason says why in one line, file is "" and line 0
 * (a message is no file). Accepted: err.reason is "". */
typedef struct {
    int32_t code;
    imoabc_error_t err;
} imoabc_lcm_verdict_t;

/* Check a decoded map: 1 <= width, height <= IMOABC_MAX_GRID_DIM,
 * width * height <= max_cells (SIZE otherwise), num_cells == width * height,
 * finite resolution > 0 and origin, unit_m 0 or in [1e-9, 1e6], cell codes in -1..100, 0..
 * IMOABC_MAX_INFLATION_LAYERS layers each in [0, 1], a finite inflation_radius
 * >= 0 that is 0 when layers are given and needs at most
 * IMOABC_MAX_INFLATION_LAYERS layers at the resolution, a finite nadir when
 * has_nadir is 1. Returns OK when the map is acceptable, INVAL otherwise
 * (v says why); INVAL also for NULL arguments. */
imoabc_status_t imoabc_lcm_map_check(const imoabc_occupancy_map_t *m, int64_t max_cells,
                                     imoabc_lcm_verdict_t *v);

/* Build a finalized grid from a checked map over buf (len bytes, at least
 * imoabc_grid_size(width, height)). Errors: INVAL, CAPACITY, NOMEM as
 * imoabc_grid_init; INVAL for bad cell codes. */
imoabc_status_t imoabc_lcm_map_to_grid(const imoabc_occupancy_map_t *m, imoabc_grid_t *grid,
                                       void *buf, size_t len);

/* The same, for a robot of radius robot_radius (map units): see
 * imoabc_grid_set_robot_radius. 0 gives imoabc_lcm_map_to_grid. */
imoabc_status_t imoabc_lcm_map_to_grid_for_robot(const imoabc_occupancy_map_t *m,
                                                 double robot_radius, imoabc_grid_t *grid,
                                                 void *buf, size_t len);

/* The same, with the safety layers spread over inflation_radius (map
 * units, imoabc_inflation_span at the message's resolution) in place of
 * the message's own; a negative inflation_radius keeps the message's:
 * its layer_cost, or its own inflation_radius when that is > 0 (as every
 * conversion here does).
 * Errors as above; CAPACITY also when the span needs more layers than a
 * grid supports (checked before the grid is touched). */
imoabc_status_t imoabc_lcm_map_to_grid_inflated(const imoabc_occupancy_map_t *m,
                                                double robot_radius, double inflation_radius,
                                                imoabc_grid_t *grid, void *buf, size_t len);

/* Fill a map message from a finalized grid and the inflation it was
 * finalized with: blocked cells 100, others round(100 * occupancy) capped
 * at 99. cells holds cells_cap bytes, layers IMOABC_MAX_INFLATION_LAYERS
 * floats; out's arrays point into them and out->name at the static string
 * name (may be NULL for ""); unit_m is 0 (not said), for the caller to set.
 * Errors: INVAL, CAPACITY (cells_cap too small). */
imoabc_status_t imoabc_lcm_map_from_grid(const imoabc_grid_t *grid,
                                         const imoabc_inflation_t *inf, int64_t utime,
                                         int64_t map_id, const char *name,
                                         imoabc_occupancy_map_t *out, int8_t *cells,
                                         size_t cells_cap, float *layers);

/* An id for map m made from what the planner reads of it: size,
 * resolution, origin, cells, inflation layers or radius, unit_m when said, and nadir (not
 * utime, name or map_id). Two messages of the same map get the same id, a different map
 * (almost surely) another: a publisher that restarts with another map is
 * then not taken for a repeat of the old one. In [0, 2^62). */
int64_t imoabc_lcm_map_id_of(const imoabc_occupancy_map_t *m);

/* Check a plan request: finite poses and goal, start_from_robot and
 * has_goal_theta 0 or 1, a finite goal_theta when it is 1,
 * follow in FOLLOW_KNEE..FOLLOW_NONE, follow_index >= 0 with FOLLOW_INDEX,
 * 0 <= max_iterations <= max_iterations_cap, 0 <= deadline_ms <=
 * IMOABC_LCM_MAX_DEADLINE_MS. Returns OK or INVAL (v says why). */
imoabc_status_t imoabc_lcm_request_check(const imoabc_plan_request_t *r,
                                         int32_t max_iterations_cap,
                                         imoabc_lcm_verdict_t *v);

/* Check a robot state: finite fields (the measured wheels w1, w2 too),
 * collision 0 or 1. OK or INVAL. */
imoabc_status_t imoabc_lcm_state_check(const imoabc_robot_state_t *s, imoabc_lcm_verdict_t *v);

/* Check a parameters message on its own: every has_ flag 0 or 1, finite
 * numbers, 0 <= deadline_ms <= IMOABC_LCM_MAX_DEADLINE_MS, |radii| <=
 * 1e9 map units, mode MODE_KEEP..MODE_PAPER, and at least one change.
 * Whether the radii fit the map in force is the daemon's to tell. OK or
 * INVAL (v says why). */
imoabc_status_t imoabc_lcm_params_check(const imoabc_planner_params_t *p,
                                        imoabc_lcm_verdict_t *v);
/* Check a robot command: command one of CANCEL..RELEASE (RANGE otherwise).
 * An ESTOP is accepted whatever its other fields say: an emergency stop is
 * never refused for a detail. Any other command needs command_id >= 0,
 * request_id >= -1 (RANGE), a finite (NOT_FINITE) max_wheel_decel >= 0
 * (RANGE), and for CANCEL and STOP one that is 0 or at least
 * IMOABC_LCM_MIN_DECEL_FRACTION of max_wheel_accel, the robot's limit
 * (RANGE; a larger one is no error: the robot brakes at its limit). OK or
 * INVAL (v says why). */
imoabc_status_t imoabc_lcm_command_check(const imoabc_robot_command_t *c, double max_wheel_accel,
                                         imoabc_lcm_verdict_t *v);

/* "CANCEL", "STOP", "RESUME", "ESTOP", "RELEASE", or "unknown". */
const char *imoabc_lcm_command_name(int8_t command);

/* Fill the path part of a Pareto set from a planner result: num_paths,
 * paths, knee_index, hypervolume, ideal/nadir, iterations, evaluations.
 * The other fields are the caller's. paths holds paths_cap entries, xy holds
 * xy_cap doubles (2 per point of every path). Errors: INVAL, CAPACITY. */
imoabc_status_t imoabc_lcm_pareto_fill(const imoabc_result_t *res, imoabc_pareto_set_t *out,
                                       imoabc_pareto_path_t *paths, int32_t paths_cap,
                                       double *xy, size_t xy_cap);

/* Give a filled Pareto set (imoabc_lcm_pareto_fill) its curves: curve i
 * of the message (out_curves, out->num_paths entries) gets curves[i]'s
 * samples. buf holds buf_cap doubles (4 per sample of every curve: x, y,
 * heading, curvature), kept kept_cap bytes (1 per sample). Without this
 * call the set has no curves. Errors: INVAL (NULL, a curve of fewer than 2
 * samples), CAPACITY (buf or kept too short; the set then has no curves). */
imoabc_status_t imoabc_lcm_pareto_curves(imoabc_pareto_set_t *out, const imoabc_curve_t *curves,
                                         imoabc_pareto_curve_t *out_curves, double *buf,
                                         size_t buf_cap, int8_t *kept, size_t kept_cap);

/* Convert one Pareto path back into a core path (objectives copied, not
 * recomputed). Errors: INVAL (NULL, fewer than 2 points, non-finite),
 * CAPACITY (more than IMOABC_MAX_PATH_POINTS points). */
imoabc_status_t imoabc_lcm_path_from_msg(const imoabc_pareto_path_t *p, imoabc_path_t *out);

/* Which member a request asks to follow: an index into res's paths, or -1
 * (FOLLOW_NONE or an empty set). FOLLOW_INDEX beyond the set clamps to the
 * last member. "Safest" is the lowest safety, ties to the shorter. */
int32_t imoabc_lcm_choose_path(const imoabc_result_t *res, int8_t follow, int32_t follow_index);

#endif /* IMOABC_LCM_CONVERT_H */
