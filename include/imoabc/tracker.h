/*
 * imoabc/tracker.h - path following for the differential-drive robot:
 * pure pursuit with corner stops, turn in place, a final approach and wheel
 * speed and acceleration limits.
 *
 * Control law, once per fixed period dt_s:
 *   1. progress: the reference point P is projected onto the current path
 *      segment; segments P has passed are left behind.
 *   2. carrot: the point a lookahead distance L_d further along the path
 *      (L_d = max(lookahead_m, |v| lookahead_time_s), so it grows with speed),
 *      but never beyond the next "stop" vertex: a corner sharper than
 *      corner_angle_rad, or the goal. A stop vertex counts as reached within
 *      goal_tolerance; then the next segment begins. Gentle corners are
 *      rounded by the pursuit, sharp ones are driven to and turned on the
 *      spot, so the robot never cuts a sharp corner of the planned path.
 *   3. heading error alpha to the carrot. |alpha| > turn_in_place_rad starts
 *      a turn in place (v = 0, w1 = -w2), held until |alpha| < turn_exit_rad.
 *      Otherwise pure pursuit: curvature k = 2 sin(alpha) / dist(P, carrot),
 *      w = k v. Both ways |w| <= max_turn_rate_rad_s; in pursuit a larger w
 *      lowers v instead, so the curvature is kept.
 *   4. speed: v = the wheel limit (or max_speed_m_s), reduced so that the
 *      robot can stop at the next stop vertex with decel_m_s2
 *      (v <= sqrt(2 a s), s = remaining distance along the path), never
 *      below min_speed_m_s so the robot does arrive.
 *   5. limits: imoabc_kinematics_limit (speed first, keeping the curvature,
 *      then acceleration from the previous command).
 *   6. goal: once P is within goal_tolerance of the goal on the last
 *      segment, the tracker commands zero (still rate limited) and reports
 *      goal_reached until a new path is set.
 *
 * Units: the path and the pose are in map units, like every world position
 * in imoabc; map_unit_m (metres per map unit) converts them to the robot
 * model's SI units. Speeds and tolerances in the config are SI.
 *
 * Core module: no allocation, no I/O, libm only. The caller owns the
 * tracker; set_path copies the path, so the caller's copy may go away.
 */
#ifndef IMOABC_TRACKER_H
#define IMOABC_TRACKER_H

#include <stdint.h>

#include "imoabc/config.h"
#include "imoabc/kinematics.h"
#include "imoabc/path.h"
#include "imoabc/status.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct {
    double dt_s;              /* control period, > 0 [0.05] (20 Hz) */
    double map_unit_m;        /* metres per map unit, > 0 [0.01]: the paper's maps */
    double lookahead_m;       /* smallest L_d, > 0 [0.05] */
    double lookahead_time_s;  /* L_d grows to |v| * this, >= 0 [0.3] */
    double goal_tolerance_m;  /* goal and stop-vertex radius, > 0 [0.01] */
    double corner_angle_rad;  /* corners sharper than this are stop vertices, in
                                 [0, pi]; 0 makes every vertex one [0.35] */
    double turn_in_place_rad; /* heading error that starts a turn in place,
                                 in (0, pi] [0.6] */
    double turn_exit_rad;     /* heading error that ends it, in (0, turn_in_place] [0.15] */
    double turn_gain_1_s;     /* w = gain * alpha while turning in place, > 0 [4] */
    double max_turn_rate_rad_s; /* |w| bound, > 0 [3]: with the latency of a
                                   networked loop (tens of ms) a faster turn
                                   overshoots the heading */
    double max_speed_m_s;     /* cap on v; 0 means the wheel limit R * max_wheel_speed
                                 [0.3]: two thirds of the default robot's 0.45,
                                 leaving the wheels room to steer */
    double min_speed_m_s;     /* creep speed of the final approach, >= 0 and at
                                 most a non-zero max_speed_m_s [0.02] */
    double decel_m_s2;        /* planned deceleration; 0 means half of what the
                                 wheels can do, R * max_wheel_accel / 2 [0] */
} imoabc_tracker_config_t;

/* One control step's result. */
typedef struct {
    double w1_rad_s;            /* right wheel command, within the robot's limits */
    double w2_rad_s;            /* left wheel command */
    double v_m_s;               /* the body twist of that command */
    double w_rad_s;
    int32_t goal_reached;       /* 1 once P came within goal_tolerance of the goal */
    int32_t turning_in_place;   /* 1 during a turn in place */
    int32_t limited;            /* 1 when a speed or acceleration limit acted */
    int32_t segment;            /* index of the segment being followed (0-based) */
    double heading_error_rad;   /* alpha, signed, to the carrot */
    double cross_track_m;       /* signed distance of P from the current segment,
                                   positive to the segment's left */
    double off_path_m;          /* distance of P from the nearest point of the path
                                   ahead (the current segment and the rest),
                                   metres; 0 without a path. A robot moved far
                                   from it (pushed, or a pose jump after a gap)
                                   wants a new path, not this one */
    double distance_to_goal_m;  /* along the remaining path, metres */
    imoabc_point_t carrot;      /* the pursued point, map units */
} imoabc_tracker_output_t;

/* Tracker state; the fields are internal. */
typedef struct {
    imoabc_tracker_config_t cfg;
    imoabc_robot_t robot;
    int32_t count;                               /* points of the path, 0 when none */
    imoabc_point_t pt[IMOABC_MAX_PATH_POINTS];   /* metres */
    uint8_t stop[IMOABC_MAX_PATH_POINTS];        /* 1: a stop vertex (the goal is one) */
    int32_t segment;
    int32_t turning;
    int32_t reached;
    double w1_rad_s, w2_rad_s;                   /* the command in force */
    int32_t initialized;
} imoabc_tracker_t;

/* Fill cfg with the defaults above. */
void imoabc_tracker_config_default(imoabc_tracker_config_t *cfg);

/* Check a config. Errors: INVAL (NULL, non-finite, out of range). */
imoabc_status_t imoabc_tracker_config_check(const imoabc_tracker_config_t *cfg);

/* Prepare a tracker with no path (update then commands zero). The config
 * and the robot are copied. Errors: INVAL (bad config or robot, NULL). */
imoabc_status_t imoabc_tracker_init(imoabc_tracker_t *tr, const imoabc_tracker_config_t *cfg,
                                    const imoabc_robot_t *robot);

/* Follow path (map units, start first). Points closer than 1e-9 m to their
 * predecessor are dropped; the path must keep at least two distinct points.
 * The current wheel command is kept, so a new path mid-run is joined
 * smoothly. Errors: INVAL (NULL, non-finite point, in map units or in
 * metres, count < 2 or beyond IMOABC_MAX_PATH_POINTS, all points equal),
 * STATE (not initialised); a path refused leaves the one in force. */
imoabc_status_t imoabc_tracker_set_path(imoabc_tracker_t *tr, const imoabc_path_t *path);

/* Drop the path and command zero from now on (rate limited). */
imoabc_status_t imoabc_tracker_clear(imoabc_tracker_t *tr);

/* Tell the tracker what command the robot is actually executing (e.g. after
 * the robot stopped on its own); the next step's rate limit starts from it.
 * Errors: INVAL (non-finite), STATE (not initialised). */
imoabc_status_t imoabc_tracker_set_command(imoabc_tracker_t *tr, double w1_rad_s,
                                           double w2_rad_s);

/* One control step from the pose of P (map units, radians). Without a path
 * the command decays to zero and out->goal_reached is 0.
 * Errors: INVAL (NULL, non-finite pose), STATE (not initialised). */
imoabc_status_t imoabc_tracker_update(imoabc_tracker_t *tr, const imoabc_pose_t *pose,
                                      imoabc_tracker_output_t *out);

#ifdef __cplusplus
}
#endif

#endif /* IMOABC_TRACKER_H */
