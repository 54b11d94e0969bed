/*
 * imoabc/kinematics.h - the differential-drive robot of paper section 2.1.
 *
 * Frames and names:
 *   P   the motion reference point, midway between the two drive wheels;
 *       the robot's pose (x, y, theta) is the pose of P (eq. 2.1).
 *   C   the centroid, the centre of the box-shaped body, a distance d behind
 *       P along the heading: x_C = x_P - d cos(theta), y_C = y_P - d sin(theta)
 *       (eq. 2.2). Its velocity follows eq. 2.3.
 *   w1  right wheel speed, w2 left wheel speed, rad/s; R wheel radius,
 *       l track width (distance between the wheels' contact points):
 *         v = R (w1 + w2) / 2,   w = R (w1 - w2) / l.
 *       The paper's eq. 2.4 prints w = R (w1 - w2) / 2, which drops the track
 *       width; that is only right for l = 2 and is dimensionally wrong, so we
 *       use the standard form (docs/robot.md).
 *
 * Units: the robot model is in SI (metres, seconds, radians). The functions
 * below never mix lengths of different units: a pose handed to
 * imoabc_kinematics_integrate moves by v * dt in whatever length unit v is
 * given in. Programs that work in map units convert with a "metres per map
 * unit" scale (docs/robot.md); the paper's maps use 1 map unit = 1 cm.
 *
 * Core module: no allocation, no I/O, libm only. All functions are pure.
 */
#ifndef IMOABC_KINEMATICS_H
#define IMOABC_KINEMATICS_H

#include <stdint.h>

#include "imoabc/status.h"

#ifdef __cplusplus
extern "C" {
#endif

/* A planar pose: position in the caller's length unit, heading in radians,
 * counter-clockwise from +x, kept in (-pi, pi]. */
typedef struct {
    double x;
    double y;
    double theta_rad;
} imoabc_pose_t;

/* Robot parameters. Defaults (imoabc_robot_default) suit the paper's maps at
 * 1 map unit = 1 cm, where a cell is 10 cm and the paper takes the robot to
 * be about one cell in size. */
typedef struct {
    double wheel_radius_m;          /* R, > 0 [0.015] */
    double track_width_m;           /* l, > 0 [0.045] */
    double centroid_offset_m;       /* d >= 0: C lies d behind P [0.01] */
    double body_length_m;           /* box edge along the heading, centred on C [0.06] */
    double body_width_m;            /* box edge across the heading [0.045] */
    double max_wheel_speed_rad_s;   /* |w1|, |w2| limit, > 0 [30] (0.45 m/s) */
    double max_wheel_accel_rad_s2;  /* |dw1/dt|, |dw2/dt| limit, > 0 [60] */
} imoabc_robot_t;

/* Fill r with the defaults above. r must not be NULL. */
void imoabc_robot_default(imoabc_robot_t *r);

/* Check every field is finite and in range. Errors: INVAL. */
imoabc_status_t imoabc_robot_check(const imoabc_robot_t *r);

/* Wheels -> body twist: v (m/s), w (rad/s) from w1 (right), w2 (left) in
 * rad/s. Errors: INVAL (NULL, invalid robot, non-finite speeds, or finite
 * ones whose result is beyond a double; the outputs are then untouched). */
imoabc_status_t imoabc_kinematics_forward(const imoabc_robot_t *r, double w1_rad_s,
                                          double w2_rad_s, double *v_m_s, double *w_rad_s);

/* Body twist -> wheels: the inverse of imoabc_kinematics_forward. No limit
 * is applied here (see imoabc_kinematics_limit). Errors: INVAL. */
imoabc_status_t imoabc_kinematics_inverse(const imoabc_robot_t *r, double v_m_s,
                                          double w_rad_s, double *w1_rad_s, double *w2_rad_s);

/* Bring a wheel command within the robot's limits, given the command in
 * force during the previous step of dt_s seconds:
 *   1. speed: when either wheel exceeds max_wheel_speed, both are scaled by
 *      the same factor, so the path curvature w / v is kept;
 *   2. acceleration: the command moves from the previous one towards the
 *      request by the largest common fraction that keeps both wheels' change
 *      within max_wheel_accel * dt_s.
 * Writes the limited command; *limited is set to 1 when anything changed
 * (limited may be NULL). Errors: INVAL (NULL outputs, non-finite, dt_s <= 0). */
imoabc_status_t imoabc_kinematics_limit(const imoabc_robot_t *r, double prev_w1_rad_s,
                                        double prev_w2_rad_s, double want_w1_rad_s,
                                        double want_w2_rad_s, double dt_s, double *w1_rad_s,
                                        double *w2_rad_s, int32_t *limited);

/* Advance pose P by one step of dt_s seconds at constant (v, w). Exact for
 * constant speeds: the robot moves on the circular arc of radius v / w (a
 * straight line when w = 0), with no Euler error; the formula stays
 * accurate as w -> 0. v is in the pose's length unit per second.
 * in and out may alias. Errors: INVAL (NULL, non-finite, dt_s < 0, or a
 * resulting pose beyond a double; out is then untouched). */
imoabc_status_t imoabc_kinematics_integrate(const imoabc_pose_t *in, double v, double w_rad_s,
                                            double dt_s, imoabc_pose_t *out);

/* Centroid pose C of a robot whose reference point P is at p (eq. 2.2); the
 * heading is shared. d is given in the pose's length unit.
 * Errors: INVAL (NULL, non-finite, d < 0). */
imoabc_status_t imoabc_kinematics_centroid(const imoabc_pose_t *p, double d, imoabc_pose_t *c);

/* Centroid velocity (eq. 2.3): x_C' = v cos(theta) + d w sin(theta),
 * y_C' = v sin(theta) - d w cos(theta). Errors: INVAL. */
imoabc_status_t imoabc_kinematics_centroid_velocity(double theta_rad, double v, double w_rad_s,
                                                    double d, double *vx, double *vy);

/* theta wrapped into (-pi, pi]; non-finite input is returned unchanged. */
double imoabc_angle_wrap(double theta_rad);

#ifdef __cplusplus
}
#endif

#endif /* IMOABC_KINEMATICS_H */
