/*
 * src/lcm/plannerd.h - the planner daemon's engine, independent of how the
 * process is started (apps/imoabc-plannerd.c), so that tests can run it
 * in-process over memq://.
 *
 * Channels (names are options): it subscribes to the map, plan requests,
 * robot state and robot commands (cancel, stop, resume, emergency stop,
 * release); publishes Pareto sets, wheel speeds and planner status.
 * docs/lcm.md describes the messages, channels and rates.
 *
 * Inside, one module a job: the hub link (hub.h), the receive gate every
 * message passes (plannerd_intake.h), planning (plannerd_plan.h: the only
 * caller of the planner), following and braking (plannerd_follow.h); this
 * engine (plannerd.c) runs the top loop and decides what a message or a
 * tick means for the goal in force and what status it answers with.
 *
 * Memory: imoabc_plannerd_create allocates everything once: the planning
 * workspace (a grid for the largest accepted map and one planner), the
 * outgoing message storage and encode buffers, the seed paths for
 * replans, and the tcpq receive buffer (the largest accepted payload: a
 * larger one is dropped unread, hub.h). After that the daemon's own code allocates nothing; the planning
 * loop (planner steps, clock checks, tracker steps on a dead-reckoned pose,
 * encoding) makes no heap call. LCM itself allocates when it decodes a
 * received message (outside the planning loop, which receives nothing) and
 * the memq provider copies each published message.
 *
 * Threading: single-threaded; every call on one daemon from one thread.
 */
#ifndef IMOABC_LCM_PLANNERD_H
#define IMOABC_LCM_PLANNERD_H

#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

#include <lcm/lcm.h>

#include "imoabc/kinematics.h"
#include "imoabc/abc.h"
#include "imoabc/error.h"
#include "imoabc/tracker.h"

#include "imoabc_plan_request_t.h"
#include "imoabc_robot_state_t.h"

#include "lcm/channels.h"

/* The daemon's default channels (before any --channel-prefix). */
#define IMOABC_PLANNERD_CH_MAP IMOABC_LCM_CH_MAP
#define IMOABC_PLANNERD_CH_REQUEST IMOABC_LCM_CH_PLAN_REQUEST
#define IMOABC_PLANNERD_CH_STATE IMOABC_LCM_CH_ROBOT_STATE
#define IMOABC_PLANNERD_CH_PARETO IMOABC_LCM_CH_PARETO_SET
#define IMOABC_PLANNERD_CH_WHEELS IMOABC_LCM_CH_WHEEL_SPEEDS
#define IMOABC_PLANNERD_CH_STATUS IMOABC_LCM_CH_PLANNER_STATUS
#define IMOABC_PLANNERD_CH_PARAMS IMOABC_LCM_CH_PLANNER_PARAMS
#define IMOABC_PLANNERD_CH_COMMAND IMOABC_LCM_CH_COMMAND

typedef struct {
    /* ---- channels (static strings, must outlive the daemon) ---- */
    const char *ch_map, *ch_request, *ch_state, *ch_params, *ch_command; /* subscribed */
    const char *ch_pareto, *ch_wheels, *ch_status; /* published */

    /* ---- capacity and planning budget ---- */
    int64_t max_cells;          /* largest map accepted, cells [4194304] */
    int32_t population;         /* Ps [100] */
    int32_t paper;              /* 1: the paper's IMO-ABC, without the improvement
                                   switches of docs/improved.md [0] */
    int32_t default_iterations; /* Imax when a request says 0 [100] */
    int32_t max_iterations;     /* largest Imax a request may ask for [1000] */
    int32_t default_deadline_ms;/* deadline when a request says 0; 0 = none [0] */
    int32_t replan_deadline_ms; /* budget of a replan, below state_timeout_s so that
                                   the robot is not held for want of a state
                                   while it runs (no messages are read while
                                   planning) [300] */
    uint64_t default_seed;      /* seed when a request says 0 [1] */

    /* ---- rates ---- */
    double control_rate_hz;     /* wheel speed rate while following [20] */
    double status_rate_hz;      /* heartbeat rate [1] */
    double state_timeout_s;     /* robot state older than this: command zero [0.5] */

    /* ---- robot and tracker (tracker.dt_s is set from control_rate_hz) ---- */
    imoabc_robot_t robot;
    /* Radius the planner keeps between every path and every obstacle, map
     * units; negative: the robot's own, the circle about its reference point
     * P that holds the body box (it turns on the spot about P) [-1]. 0 plans
     * for a point, as the paper does. */
    double robot_radius;
    /* The safety layers, map units: D >= 0 spreads the paper's three over D
     * beyond the robot's clearance (imoabc_inflation_span, at each map's
     * resolution) in place of the map message's layers; 0 = none. Negative:
     * the message's layers, as its sender chose them [-1]. */
    double inflation_radius;
    /* Smallest turning radius of the curves, map units: with R > 0 the
     * Pareto set is smoothed, evaluated and filtered again on its curves
     * (imoabc_smooth_set), each path of the message carries its curve, and
     * the robot follows the chosen member's curve (imoabc_tracker_set_curve).
     * 0: R from the robot when turn_radius_from_robot is 1, else the set
     * goes out as polylines, as planned, and the robot follows the
     * polyline [0]. In both planning modes (paper too): smoothing comes
     * after the search and does not change it. */
    double min_turn_radius;
    /* With min_turn_radius 0: 1 derives R from the robot and the tracker
     * (imoabc_pd_plan_turn_radius), 0 means polylines [1]. imoabc-plannerd
     * sets 0 when --min-turn-radius is given. */
    int32_t turn_radius_from_robot;
    /* tracker.map_unit_m is the metres per map unit of a map whose message
     * does not say its unit (unit_m 0); a map that says one is taken at its
     * word: the robot's radius and turning radius in map units, and the
     * tracker, follow that map's unit while it is in force. */
    imoabc_tracker_config_t tracker;
    /* 1: tracker.map_unit_m was given by the user (--map-unit-m), and a map
     * saying another unit is refused rather than silently overriding it [0]. */
    int32_t map_unit_given;
    /* A robot farther than this from the path ahead (metres: pushed, or a
     * pose that jumped across a gap in its state) is stopped and replanned
     * for from where it is, to the same goal; 0: never [0.1]. */
    double max_off_path_m;

    /* ---- diagnostics ---- */
    FILE *log;                  /* one line per event; NULL for none [stderr] */
    /* Called with 1 when the planning loop starts and 0 when it ends (tests
     * count heap calls in between). May be NULL. */
    void (*plan_loop_hook)(void *user, int entering);
    void *hook_user;
} imoabc_plannerd_options_t;

/* Daemon state. Fields are internal; tests may read the counters. */
typedef struct imoabc_plannerd imoabc_plannerd_t;

/* Defaults as above. */
void imoabc_plannerd_options_default(imoabc_plannerd_options_t *o);

/* The checks imoabc_plannerd_create makes before it allocates: channels,
 * capacity, rates, iterations and deadlines. 0, or -1 with err (may be
 * NULL; imoabc/error.h) saying why: the options are no file, so its file
 * is "" and its line 0, and imoabc_error_format gives the reason alone.
 * The population and the robot are checked by the planner and the
 * tracker, in imoabc_plannerd_create. */
int imoabc_plannerd_options_check(const imoabc_plannerd_options_t *o, imoabc_error_t *err);

/* Allocate and prepare a daemon (no LCM yet). Returns NULL when the options
 * are invalid or memory is short, with err (may be NULL) saying why as
 * imoabc_plannerd_options_check does; err is left alone on success. */
imoabc_plannerd_t *imoabc_plannerd_create(const imoabc_plannerd_options_t *o,
                                          imoabc_error_t *err);

/* Free a daemon (detach first). NULL is fine. */
void imoabc_plannerd_destroy(imoabc_plannerd_t *d);

/* Subscribe on lc (the caller keeps owning it). Returns 0, or -1 when a
 * subscription failed (the daemon is then detached). */
int imoabc_plannerd_attach(imoabc_plannerd_t *d, lcm_t *lc);

/* Unsubscribe and forget the lcm_t (before the caller destroys it). */
void imoabc_plannerd_detach(imoabc_plannerd_t *d);

/* Wait up to timeout_ms for messages, handle them, then do due work:
 * planning, wheel speeds, heartbeat. Returns >= 0 normally, -1 when the
 * LCM connection is broken (fileno -1, handle or publish error): the caller
 * should detach, destroy and recreate the lcm_t. Never calls
 * lcm_handle_timeout with a fileno of -1. Without an attached lcm_t it only
 * does due work. */
int imoabc_plannerd_spin(imoabc_plannerd_t *d, int timeout_ms);

/* Treat a payload as received on channel (replay, tests). Unknown channels
 * are ignored. */
void imoabc_plannerd_inject(imoabc_plannerd_t *d, const char *channel, const void *data,
                            size_t len);

/* Publish a status with event EVENT_RECONNECTED (the app calls it after
 * recreating the lcm_t). */
void imoabc_plannerd_note_reconnect(imoabc_plannerd_t *d, int32_t attempt);

/* Before the daemon goes away: a robot it is driving gets a zero command
 * at once (else it keeps its last arc until its own wheel timeout), and
 * following stops. Returns 1 when a command was sent, 0 when nothing was
 * being driven. The goal, a pending request and a due replan are dropped
 * either way. */
int imoabc_plannerd_stop_robot(imoabc_plannerd_t *d);

/* Counters, for tests and the benchmark. */
typedef struct {
    int64_t handled;      /* messages received */
    int64_t rejected;     /* messages rejected (any reason) */
    int64_t plans;        /* planning runs completed */
    int64_t replans;      /* of which replans (a new map, the robot off its path) */
    int64_t superseded;   /* requests answered as superseded, never planned */
    int64_t commands;     /* robot commands carried out (acknowledged) */
    int64_t wheel_msgs;   /* wheel speed messages published */
    int64_t publish_errors;
    int8_t state;         /* planner_status_t STATE_* */
} imoabc_plannerd_stats_t;

void imoabc_plannerd_stats(const imoabc_plannerd_t *d, imoabc_plannerd_stats_t *s);

#endif /* IMOABC_LCM_PLANNERD_H */
