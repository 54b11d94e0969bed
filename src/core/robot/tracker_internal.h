/*
 * core/robot/tracker_internal.h - what the two halves of the tracker
 * share: tracker.c (configuration, polylines, the control step) and
 * tracker_curve.c (curves: their checks, speed profile, projection and
 * steering). Private to src/core/robot.
 */
#ifndef IMOABC_CORE_ROBOT_TRACKER_INTERNAL_H
#define IMOABC_CORE_ROBOT_TRACKER_INTERNAL_H

#include "imoabc/tracker.h"

/* Points closer than this (metres) to their predecessor are dropped. */
#define TR_MIN_SEG_M 1e-9

/* What one control step wants, before the limits. */
typedef struct {
    double v, w;            /* body twist, m/s, rad/s */
    double alpha;           /* heading error, signed, rad */
    double cross;           /* cross-track error, m */
    double to_goal;         /* along the path, m */
    imoabc_point_t carrot;  /* pursued or reference point, metres */
} tr_want_t;

/* Curvature below this (1/m) is a straight piece. */
#define TR_STRAIGHT_1_M 1e-12

/* Projection parameter of p on segment a-b (unclamped) and its length. */
double imoabc_tr_project(imoabc_point_t a, imoabc_point_t b, imoabc_point_t p, double *len);
double imoabc_tr_dist(imoabc_point_t a, imoabc_point_t b);
imoabc_point_t imoabc_tr_lerp(imoabc_point_t a, imoabc_point_t b, double t);
double imoabc_tr_clampd(double x, double lo, double hi);

/* Speed the wheels and the turn-rate bound allow on curvature k (1/m):
 * the outer wheel v (1 + l |k| / 2) / R within its limit, v |k| within
 * max_turn_rate, and v within v_cap. */
double imoabc_tr_speed_on(const imoabc_tracker_t *tr, double k, double v_cap);
/* The speed cap: the wheel limit, or max_speed_m_s when lower. */
double imoabc_tr_v_cap_of(const imoabc_tracker_t *tr);
/* The planned deceleration: decel_m_s2, or half what the wheels can do. */
double imoabc_tr_decel_of(const imoabc_tracker_t *tr);
/* The spin's turn rate for heading error alpha (tracker.c). */
double imoabc_tr_spin_rate(const imoabc_tracker_t *tr, double alpha);
/* Within the turn-rate bound, keeping the curvature: a larger w lowers v. */
void imoabc_tr_cap_turn_rate(const imoabc_tracker_config_t *c, tr_want_t *m);

/* Steps 1-4 on a curve (tracker_curve.c). */
void imoabc_tr_curve_want(imoabc_tracker_t *tr, const imoabc_pose_t *pose, imoabc_point_t p,
                          tr_want_t *m);
/* Distance (metres) from p to the curve ahead (tracker_curve.c). */
double imoabc_tr_curve_off_path(const imoabc_tracker_t *tr, imoabc_point_t p);

#endif /* IMOABC_CORE_ROBOT_TRACKER_INTERNAL_H */
