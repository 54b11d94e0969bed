/*
 * src/lcm/plannerd_follow.h - the planner daemon's following: the latest
 * robot state, dead reckoning, the path tracker, and the wheel commands
 * (control ticks, braking, holding, halting).
 *
 * The command always keeps to the robot's wheel speed and acceleration
 * limits: a stop brakes over as many control ticks as the limits need,
 * both wheels by one fraction (imoabc_kinematics_limit), so that the robot
 * slows along its arc (a command's CANCEL or STOP may ask for gentler
 * braking). Only a collision, an emergency stop and shutting down stop at
 * once.
 * The limits count from what the robot does: from the last command while
 * commands and states flow, and after a gap in either (a stale state, a
 * recreated link, no command sent for a state timeout) from the wheels the
 * robot's next state measures, zero until that state comes (issue 23).
 *
 * A control tick (imoabc_pd_follow_tick) drives and reports what the rest
 * of the daemon must know about (a collision, holding for want of a state,
 * the robot off its path, the goal reached); it decides nothing about the
 * goal itself and publishes nothing but wheel commands.
 *
 * Times are monotonic microseconds from the caller. Internal to the daemon;
 * allocates nothing.
 */
#ifndef IMOABC_LCM_PLANNERD_FOLLOW_H
#define IMOABC_LCM_PLANNERD_FOLLOW_H

#include <stddef.h>
#include <stdint.h>

#include "imoabc/kinematics.h"
#include "imoabc/path.h"
#include "imoabc/tracker.h"
#include "lcm/hub.h"
#include "lcm/plannerd.h"

#include "imoabc_robot_state_t.h"

/* What a control tick has to tell. */
typedef enum {
    IMOABC_PD_TICK_NONE = 0,  /* not due, braking, or a command sent */
    IMOABC_PD_TICK_COLLISION, /* the robot reports a collision: halted, following stopped */
    IMOABC_PD_TICK_HOLD,      /* no fresh state: braking to hold the robot; the first such tick */
    IMOABC_PD_TICK_OFF_PATH,  /* farther from the path than max_off_path_m: following stopped */
    IMOABC_PD_TICK_GOAL       /* goal reached and the command at zero: following ended */
} imoabc_pd_tick_t;

typedef struct {
    /* ---- set at init ---- */
    imoabc_lcm_hub_t *hub;           /* wheel commands go out through it ... */
    const char *ch_wheels;           /* ... on this channel */
    imoabc_robot_t robot;
    imoabc_tracker_config_t cfg;     /* dt_s is the control period */
    int64_t period_us;               /* control period */
    int64_t state_timeout_us;        /* a state older than this is stale */
    double max_off_path_m;           /* 0: never off the path */

    /* ---- the latest robot state ---- */
    imoabc_robot_state_t rs;
    int have_state;
    int64_t rs_us;                   /* when it arrived */

    /* ---- following ---- */
    imoabc_tracker_t tracker;
    int following;
    int holding;                     /* following, but held still for want of a fresh state */
    int braking;                     /* not following, the command not yet down to zero */
    double brake_accel;              /* wheel deceleration of a stop, rad/s^2: the
                                        robot's limit, or gentler when a command
                                        asked (imoabc_pd_follow_stop_at) */
    double cmd_w1, cmd_w2;           /* the command in force, rad/s: the last one
                                        published, or after a gap the robot's
                                        measured wheels (zero until it reports) */
    int64_t sent_us;                 /* when the last command went out while
                                        driving; 0 when not driving */
    int64_t gap_us;                  /* a gap in the link was found then: states
                                        received before it are stale; 0 none */
    int resync;                      /* the next command starts from the robot's
                                        measured wheels, not from the last sent */
    imoabc_pose_t dr_pose;           /* dead-reckoned pose (map units) */
    int64_t dr_us;                   /* and when */
    double last_dist;                /* to the goal along the path, map units; -1 unknown */
    int64_t next_control_us;
    int64_t wheel_msgs;              /* commands published */
} imoabc_pd_follow_t;

/* From the daemon's options (o->tracker.dt_s already the control period).
 * 0, or -1 with err (may be NULL; no file, line 0) saying why when the
 * tracker refuses the robot or its parameters. */
int imoabc_pd_follow_init(imoabc_pd_follow_t *f, const imoabc_plannerd_options_t *o,
                          imoabc_lcm_hub_t *hub, imoabc_error_t *err);

/* A robot state that passed the intake gate, received at now. */
void imoabc_pd_follow_state(imoabc_pd_follow_t *f, const imoabc_robot_state_t *rs, int64_t now);

/* Pose of P at now: the last robot state advanced by the command in force.
 * 0 when there is no fresh state. */
int imoabc_pd_follow_pose(imoabc_pd_follow_t *f, int64_t now, imoabc_pose_t *pose);

/* A gap in the link at now (the LCM connection recreated): the commands
 * sent meanwhile may never have reached the robot, whose own wheel timeout
 * may have stopped it. The command in force becomes zero, nothing but zero
 * goes out until a state received after now, and the command then starts
 * from the wheels that state measures. A control tick finds the same gap
 * by itself when no command went out for longer than the state timeout
 * while driving (the daemon not spinning: hub outage, a stall). */
void imoabc_pd_follow_link_gap(imoabc_pd_follow_t *f, int64_t now);

/* Whether a replan can start from where the robot is: yes with a fresh
 * state, and with none ever received (it plans from the request's start);
 * no while a robot that has reported is stale. */
int imoabc_pd_follow_pose_known(imoabc_pd_follow_t *f, int64_t now);

/* Follow path from now on; the command in force goes on smoothly. 0 when
 * the tracker refuses the path (nothing changes then). */
int imoabc_pd_follow_path(imoabc_pd_follow_t *f, const imoabc_path_t *path, int64_t now);

/* Follow curve (the smoothed member) from now on, as follow_path does. 1
 * when the tracker follows the curve; 2 when it refused it (a curve beyond
 * IMOABC_TRACKER_MAX_SAMPLES samples) and follows path, the member's
 * polyline, instead; 0 when it refuses both (nothing changes then). */
int imoabc_pd_follow_curve(imoabc_pd_follow_t *f, const imoabc_curve_t *curve,
                           const imoabc_path_t *path, int64_t now);

/* The heading the robot must end with at the goal of the path in force
 * (imoabc_tracker_set_goal_heading): has 0 for none. Call after
 * follow_path or follow_curve, which drop it. */
void imoabc_pd_follow_goal_heading(imoabc_pd_follow_t *f, int has, double theta_rad);

/* 1 when the path or curve being followed, from the piece the robot is on
 * to its end, crosses what grid (a finalized grid of the map in force,
 * with the robot's radius) blocks: a map that moved an obstacle onto the
 * way ahead. Curves are checked along the chords of their samples. 0 when
 * not following. */
int imoabc_pd_follow_blocked_ahead(const imoabc_pd_follow_t *f, const imoabc_grid_t *grid);

/* Take unit_m metres per map unit from now on (the map in force says so):
 * a path being followed is dropped and the robot brakes, since its points
 * are in the old units; the command in force stays. 0, or -1 when the
 * tracker refuses the unit (nothing changes then). */
int imoabc_pd_follow_set_unit(imoabc_pd_follow_t *f, double unit_m);

/* Stop following: the path goes, the robot brakes to a stop over the next
 * control ticks. */
void imoabc_pd_follow_stop(imoabc_pd_follow_t *f);

/* The same, braking no harder than decel rad/s^2 (0, or more than the
 * robot's limit: at the limit) until following starts again, and the
 * first brake step due at now, not at the next tick (a command's stop). */
void imoabc_pd_follow_stop_at(imoabc_pd_follow_t *f, double decel, int64_t now);

/* Stop at once (a collision, an emergency stop, shutting down): command
 * zero now, no braking.
 * request_id goes into the command. */
void imoabc_pd_follow_halt(imoabc_pd_follow_t *f, int64_t request_id);

/* The control tick, when one is due at now: one tracker step (or brake
 * step) and its command, for request_id. *off_path_m is set with OFF_PATH. */
imoabc_pd_tick_t imoabc_pd_follow_tick(imoabc_pd_follow_t *f, int64_t now, int64_t request_id,
                                       double *off_path_m);

/* 1 while commands go out (following or braking). */
int imoabc_pd_follow_driving(const imoabc_pd_follow_t *f);

/* When the next control tick is due; INT64_MAX when none is. */
int64_t imoabc_pd_follow_due_us(const imoabc_pd_follow_t *f);

/* Distance to the goal along the path, map units, for the status; -1 when
 * not following, or unknown before the tracker's first step on a path. */
double imoabc_pd_follow_distance(const imoabc_pd_follow_t *f);

#endif /* IMOABC_LCM_PLANNERD_FOLLOW_H */
