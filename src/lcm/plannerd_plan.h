/*
 * src/lcm/plannerd_plan.h - the planner daemon's planning: the map in
 * force (a grid in the workspace), the planner on the rest of it, the
 * seeds of replans, and the Pareto sets it publishes.
 *
 * This module is the daemon's only user of the planner: the search
 * interface (imoabc/search.h: _size, _init, _result), IMO-ABC's _seed for
 * replans, and the driver (imoabc/run.h), which steps the search under
 * the deadline and calls the drive and heartbeat hooks between steps.
 *
 * One plan, in the engine's order: imoabc_pd_plan_begin (configure,
 * initialise, seed a replan), imoabc_pd_plan_run (the planning loop),
 * imoabc_pd_plan_result (the result, in the outgoing message and as the
 * next replan's seeds), imoabc_pd_plan_publish_set. A refusal comes back
 * as a planner_status_t CODE_* with its reason in p->why; the engine
 * answers it. The module decides nothing about goals and following.
 *
 * Memory: imoabc_pd_plan_init allocates the workspace (a grid for the
 * largest accepted map, then one planner), the seeds and the outgoing
 * message storage once; nothing afterwards, and the planning loop makes no
 * heap call. Internal to the daemon (src/lcm/plannerd*.c).
 */
#ifndef IMOABC_LCM_PLANNERD_PLAN_H
#define IMOABC_LCM_PLANNERD_PLAN_H

#include <stddef.h>
#include <stdint.h>

#include "imoabc/grid.h"
#include "imoabc/path.h"
#include "imoabc/abc.h"
#include "lcm/convert.h"
#include "lcm/hub.h"
#include "imoabc/search.h"
#include "imoabc/smooth.h"
#include "lcm/plannerd.h"

#include "imoabc_planner_params_t.h"
#include "imoabc_occupancy_map_t.h"
#include "imoabc_pareto_set_t.h"
#include "imoabc_plan_request_t.h"

/* What the planning loop calls between two planner steps, at now: drive
 * (the control tick, before the progress read-out is updated) and beat
 * (the heartbeat, after). Either may be NULL. */
typedef struct {
    void (*drive)(void *user, int64_t now);
    void (*beat)(void *user, int64_t now);
    void *user;
} imoabc_pd_plan_hooks_t;

typedef struct {
    /* ---- set at init ---- */
    imoabc_lcm_hub_t *hub;           /* Pareto sets go out through it ... */
    const char *ch_pareto;           /* ... on this channel */
    int32_t population;
    int32_t default_iterations;
    uint64_t default_seed;
    int32_t replan_deadline_ms;
    imoabc_plannerd_options_t o;     /* a copy, the parameters in force: paper,
                                        default_deadline_ms and inflation_radius (< 0:
                                        the map's layers) are read from it, and radii
                                        derived again per map unit */
    double radius;                   /* kept from obstacles, map units (planning_radius),
                                        at unit_m */
    double unit_m;                   /* metres per map unit of the map in force, or
                                        of the options' before any map */
    void (*loop_hook)(void *user, int entering);
    void *hook_user;

    /* ---- the workspace: the grid at the front, then the planner ---- */
    unsigned char *ws;
    size_t ws_len;
    size_t grid_cap;                 /* bytes reserved for the grid */
    imoabc_grid_t grid;
    int have_map;
    int64_t map_id;
    int has_nadir;
    imoabc_inflation_t map_layers;   /* the map in force's own layers ... */
    double map_inflation_radius;     /* ... or its inflation_radius, when > 0 */
    imoabc_objectives_t nadir;
    imoabc_search_t search;          /* IMO-ABC, run by the driver (imoabc/run.h) */
    int planning;                    /* inside imoabc_pd_plan_run */

    /* ---- seeds for replans: the archive of the last run ---- */
    imoabc_path_t *seeds;
    int32_t seed_count;

    /* ---- read-out for the status: the last (or running) plan ---- */
    int32_t iterations, paths;

    /* ---- outgoing: the last result as a message, its storage ---- */
    imoabc_result_t res;
    imoabc_pareto_set_t set;
    imoabc_pareto_path_t *out_paths;
    double *out_xy;
    size_t out_xy_cap;
    unsigned char *enc;
    size_t enc_cap;
    char why[256];                   /* the reason of the last refusal */

    /* ---- curves (min_turn_radius > 0; allocated at init, else NULL) ---- */
    double min_turn_radius;          /* R, map units at unit_m; 0: polylines only */
    imoabc_curve_t *curves;          /* IMOABC_MAX_ARCHIVE: one per planned member */
    imoabc_curve_t *sent_curves;     /* IMOABC_MAX_ARCHIVE: res.paths[i]'s curve */
    int32_t *curve_order;            /* IMOABC_MAX_ARCHIVE */
    imoabc_objectives_t *curve_obj;  /* 3 IMOABC_MAX_ARCHIVE: the filter's, then Hv's */
    imoabc_path_t *curve_paths;      /* IMOABC_MAX_ARCHIVE: the members left */
    imoabc_sample_t *pool;           /* IMOABC_PD_CURVE_SAMPLES, shared by the curves */
    imoabc_seg_entry_t *curve_cache; /* IMOABC_SEG_CACHE_ENTRIES */
    double *out_samples;             /* 4 IMOABC_PD_CURVE_SAMPLES: the message's */
    imoabc_pareto_curve_t *out_curves; /* IMOABC_MAX_ARCHIVE: the message's */
    int8_t *out_kept;                /* IMOABC_PD_CURVE_SAMPLES */
    int curves_sent;                 /* the last result went out with curves */
    imoabc_status_t curve_status;    /* why not, when it did not (OK otherwise) */
    int32_t planned;                 /* members before the filter */
    int64_t finish_us;               /* the last result's own time (smoothing, the
                                        message): kept from the next deadline */
    char curve_note[128];            /* imoabc_pd_plan_curve_note's */
} imoabc_pd_plan_t;

/* Samples the curves of one Pareto set may take together in the daemon
 * (about 48 bytes each in the pool, 33 in the message); a set that needs
 * more goes out as polylines, and the log says so. The planners' fronts on
 * the bundled maps take at most a few tens of thousands at R = 10. */
#ifndef IMOABC_PD_CURVE_SAMPLES
#define IMOABC_PD_CURVE_SAMPLES 131072
#endif

/* The smallest turning radius of the curves for these options, map units:
 * min_turn_radius when > 0; else, with turn_radius_from_robot, the radius
 * the robot drives at its cruise speed without slowing
 * (imoabc_smooth_radius_for_robot at the tracker's max_speed_m_s, or two
 * thirds of the wheel limit when that is 0 or beyond it, and the tracker's
 * max_turn_rate_rad_s: 10 units for the default robot at 1 cm a unit, 0.1
 * on a map in metres); else 0 (polylines). -1 when it cannot be derived
 * (a robot the check refuses). */
double imoabc_pd_plan_turn_radius(const imoabc_plannerd_options_t *o);

/* Apply a checked parameters message (imoabc_lcm_params_check) now:
 * between plans, never while one runs. With a map in force a new robot or
 * inflation radius finalizes its grid again (as a fresh load of the same
 * map with those options would); radii that the map cannot hold refuse the
 * whole message and nothing changes. The new values also hold for the maps
 * that follow. Returns 1 when the world the planner sees changed (replan a
 * goal in force), 0 when only the budget or mode did, -1 refused (v says
 * why). what (what_len bytes) says what is now in force, for the log. */
int imoabc_pd_plan_set_params(imoabc_pd_plan_t *p, const imoabc_planner_params_t *m,
                              imoabc_lcm_verdict_t *v, char *what, size_t what_len);

/* The radius paths keep from obstacles for these options, map units. */
double imoabc_pd_plan_radius(const imoabc_plannerd_options_t *o);

/* Check the planner's options and allocate. 0, or -1 with err (may be
 * NULL; no file, line 0) saying why (then imoabc_pd_plan_free what is
 * there). */
int imoabc_pd_plan_init(imoabc_pd_plan_t *p, const imoabc_plannerd_options_t *o,
                        imoabc_lcm_hub_t *hub, imoabc_error_t *err);

/* Free what init allocated; the struct may then be zeroed or dropped. */
void imoabc_pd_plan_free(imoabc_pd_plan_t *p);

/* A map that passed the intake gate. Returns 1 loaded (the map in force
 * now), 0 the map in force already (the same id: nothing done), -1
 * refused: v says why (the map in force, if any, stays). */
int imoabc_pd_plan_map(imoabc_pd_plan_t *p, const imoabc_occupancy_map_t *m,
                       imoabc_lcm_verdict_t *v);

/* The id of the map in force, -1 for none. */
int64_t imoabc_pd_plan_map_id(const imoabc_pd_plan_t *p);

/* Configure the planner for r (the daemon's population, the request's
 * budget and seed, the map's nadir) and initialise it from start to goal;
 * a replan is seeded with the last Pareto set, trimmed to the new start.
 * 0 when it is ready to run; else a CODE_*, with p->why. */
int32_t imoabc_pd_plan_begin(imoabc_pd_plan_t *p, const imoabc_plan_request_t *r, int replan,
                             imoabc_point_t start, imoabc_point_t goal);

/* The monotonic time (us) a plan for r received at recv_us must answer
 * by, 0 for none. */
int64_t imoabc_pd_plan_deadline_us(const imoabc_pd_plan_t *p, const imoabc_plan_request_t *r,
                                   int replan, int64_t recv_us);

/* The planning loop, run by the driver: step until the planner is done,
 * fails, or another step would end past deadline_us (0: no deadline) less
 * what the result after it will take (the last result's time, 1.25 x, at
 * most half the time left), so that the answer, curves and all, comes by
 * the deadline;
 * *hit_deadline is set when the deadline stopped it. h is called after
 * every step that succeeded (also the last). No heap, no receiving.
 * Returns the last planner status (OK when the deadline stopped it,
 * IMOABC_ERR_DONE when the planner finished, else its error). */
imoabc_status_t imoabc_pd_plan_run(imoabc_pd_plan_t *p, int64_t deadline_us,
                                   const imoabc_pd_plan_hooks_t *h, int *hit_deadline);

/* After the loop ended with s: the result in p->res and in the outgoing
 * message, its paths the seeds of the next replan. With min_turn_radius >
 * 0, p->res is then the set filtered on its curves (imoabc_smooth_set: the
 * members left, with their curves' objectives, knee and Hv) and each path
 * of the message carries its curve; the seeds stay the planner's. 0, else
 * CODE_INTERNAL with p->why. */
int32_t imoabc_pd_plan_result(imoabc_pd_plan_t *p, imoabc_status_t s);

/* What the last result did with curves, for the log line: "" without
 * smoothing, else ", curves R r: k of n non-dominated" or why the
 * polylines went out instead. Points into p. */
const char *imoabc_pd_plan_curve_note(imoabc_pd_plan_t *p);

/* Publish the result as r's Pareto set with status and follow_index
 * follow; wall_time_ms (returned) counts from recv_us. */
double imoabc_pd_plan_publish_set(imoabc_pd_plan_t *p, const imoabc_plan_request_t *r,
                                  int replan, int8_t status, int32_t follow, int64_t recv_us);

/* An empty Pareto set for r, so that a requester always hears back. */
void imoabc_pd_plan_publish_empty(imoabc_pd_plan_t *p, const imoabc_plan_request_t *r,
                                  int8_t status, int replan);

#endif /* IMOABC_LCM_PLANNERD_PLAN_H */
