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
 * Curves (imoabc_tracker_set_curve): the robot follows a sampled curve,
 * the samples of imoabc_smooth_path (straight pieces and circular arcs,
 * kept corners flagged IMOABC_SAMPLE_KEPT), without stopping except at a
 * kept corner and at the goal. Once per period:
 *   1. progress: P is projected onto the current piece (the chord, or the
 *      arc of the piece's curvature through its two samples); pieces P has
 *      passed are left behind, but a stop sample (kept, or the goal) is
 *      passed only once P is within goal_tolerance of it along the curve.
 *   2. errors: e_y, the signed distance of P from the piece (positive to
 *      its left), and e_th = theta - theta_r, theta_r the curve's tangent at
 *      the projection.
 *   3. steering: curvature k = k_p cos(e_th) / (1 - k_r e_y) (feed-forward,
 *      k_p the curve's curvature preview_time_s * v ahead, never past a
 *      stop, k_r the curvature at P, the denominator at least 1/2) - e_y / L^2 - 2 sin(e_th) / L
 *      (feedback, at most 2 / L, L = track_length_m: critically damped in
 *      distance, the error decays over a few L), w = k v. |e_th| >
 *      turn_in_place_rad starts a turn in place, as does a kept corner
 *      reached; it ends when |e_th| < turn_exit_rad.
 *   4. speed: each piece has the speed the wheels and the turn rate allow
 *      on its curvature, v_k = min(v_cap, R w_max / (1 + l |k| / 2),
 *      max_turn_rate / |k|); a backward pass over the samples lowers each
 *      so that the robot can slow with decel_m_s2 to the next piece's, and
 *      to 0 at a stop sample: v <= sqrt(v_next^2 + 2 a s), s the distance
 *      to the piece's end, never below min_speed_m_s before a stop.
 *   5. limits and goal as for polylines (imoabc_kinematics_limit).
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
#include "imoabc/smooth.h"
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
    double track_length_m;    /* curves: L, the distance over which the feedback
                                 brings cross-track and heading errors back,
                                 > 0 [0.1] */
    double preview_time_s;    /* curves: the curvature fed forward is the curve's
                                 v * this ahead of P (never past a stop), for
                                 the time the wheels' acceleration and the link
                                 take to follow a change, >= 0 [0.05] */
    double heading_tolerance_rad; /* a goal heading (set_goal_heading) is reached
                                     within this, in (0, turn_exit_rad] [0.05] */
} imoabc_tracker_config_t;

/* One control step's result. */
typedef struct {
    double w1_rad_s;            /* right wheel command, within the robot's limits */
    double w2_rad_s;            /* left wheel command */
    double v_m_s;               /* the body twist of that command */
    double w_rad_s;
    int32_t goal_reached;       /* 1 once P came within goal_tolerance of the goal,
                                   and turned to the goal heading when one is set */
    int32_t turning_in_place;   /* 1 during a turn in place */
    int32_t limited;            /* 1 when a speed or acceleration limit acted */
    int32_t segment;            /* index of the segment being followed (0-based);
                                   on a curve, of the piece from sample segment
                                   to segment + 1 of the curve as stored (repeated
                                   samples dropped) */
    double heading_error_rad;   /* alpha, signed, to the carrot */
    double cross_track_m;       /* signed distance of P from the current segment,
                                   positive to the segment's left, metres; on a
                                   curve, from the piece (chord or arc) */
    double off_path_m;          /* distance of P from the nearest point of the path
                                   ahead (the current segment and the rest),
                                   metres; 0 without a path. A robot moved far
                                   from it (pushed, or a pose jump after a gap)
                                   wants a new path, not this one */
    double distance_to_goal_m;  /* along the remaining path, metres */
    imoabc_point_t carrot;      /* the pursued point, map units; on a curve, the
                                   projection of P (the reference point) */
} imoabc_tracker_output_t;

/* One piece of a curve as the tracker keeps it (metres): from this sample
 * to the next, of curvature k_1_m (1/m, 0 straight) and length len_m (the
 * arc's). Internal. */
typedef struct {
    double x, y;                /* the sample, metres */
    double k_1_m;               /* curvature of the piece that starts here */
    double len_m;               /* length of that piece along the curve */
    double s_m;                 /* distance from the start along the curve */
    double v_max_m_s;           /* speed allowed on arrival here (speed profile) */
} imoabc_tracker_piece_t;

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
    int32_t has_heading;                         /* a goal heading is set ... */
    double goal_heading_rad;                     /* ... this one ... */
    int32_t heading_done;                        /* ... and was reached */
    /* A curve (imoabc_tracker_set_curve); ccount 0 when following a path. */
    int32_t ccount;                                       /* samples */
    imoabc_tracker_piece_t piece[IMOABC_TRACKER_MAX_SAMPLES];
    uint8_t cstop[IMOABC_TRACKER_MAX_SAMPLES];            /* 1: kept corner or goal */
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

/* Follow a sampled curve (map units, start first): the samples of
 * imoabc_smooth_path, or any that obey its rules. Read are x, y, curvature
 * (of the piece to the next sample, 1 / map unit, positive left) and flags
 * (IMOABC_SAMPLE_KEPT: stop and turn in place there); heading_rad and s
 * are derived again from them (an arc is the one of its curvature through
 * its two samples, the shorter one). Samples closer than 1e-9 m to their
 * predecessor are dropped (their KEPT flag passes to it). The current
 * wheel command is kept, as by set_path. Capacity: IMOABC_TRACKER_MAX_SAMPLES
 * samples. Errors: INVAL (NULL, non-finite value, count < 2, fewer than two
 * distinct samples, a piece whose curvature no circle through its two
 * samples has: |k| chord > 2), CAPACITY (count beyond
 * IMOABC_TRACKER_MAX_SAMPLES), STATE (not initialised); a curve refused
 * leaves the path or curve in force. */
imoabc_status_t imoabc_tracker_set_curve(imoabc_tracker_t *tr, const imoabc_sample_t *sample,
                                         int32_t count);

/* The heading the robot must have at the goal (radians, counter-clockwise
 * from +x), for the path or curve in force: once P is at the goal the robot
 * turns in place, within the turn rate and wheel limits, until its heading
 * is within heading_tolerance_rad of it, and only then reports
 * goal_reached. has 0 drops it. set_path, set_curve and clear drop it too:
 * call this after them. Errors: INVAL (NULL, non-finite heading), STATE
 * (not initialised). */
imoabc_status_t imoabc_tracker_set_goal_heading(imoabc_tracker_t *tr, int32_t has,
                                                double heading_rad);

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
