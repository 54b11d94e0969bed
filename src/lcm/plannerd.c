/* plannerd.c - the planner daemon's engine (see plannerd.h). */
#include "lcm/plannerd.h"

#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>

#include "imoabc/grid.h"
#include "imoabc/path.h"
#include "lcm/clock.h"
#include "lcm/convert.h"
#include "lcm/hub.h"
#include "lcm/plannerd_follow.h"
#include "lcm/plannerd_intake.h"

#include "imoabc_occupancy_map_t.h"
#include "imoabc_pareto_set_t.h"
#include "imoabc_planner_status_t.h"

/* Messages handled per service pass at most (bounds the loop while a
 * flood is queued). */
#define HANDLE_BURST 256

struct imoabc_plannerd {
    imoabc_plannerd_options_t o;
    imoabc_lcm_hub_t hub;

    /* Workspace: the grid for the largest map, then one planner. */
    unsigned char *ws;
    size_t ws_len;
    size_t grid_cap;      /* bytes reserved for the grid at the front of ws */
    imoabc_grid_t grid;
    int have_map;
    int64_t map_id;
    int has_nadir;
    imoabc_objectives_t nadir;
    imoabc_t planner;

    /* Requests. */
    imoabc_plan_request_t pend;  /* latest valid request not yet planned */
    int pend_valid;
    int64_t pend_recv_us;
    imoabc_plan_request_t req;   /* active goal */
    int goal_active;
    int replan_due;              /* a new map, or the robot off its path, while the
                                    goal was active */
    const char *replan_why;      /* the REPLAN event's text (a static string) */
    const char *replan_about;    /* and the channel it is about */

    imoabc_pd_follow_t follow;
    int planning;                /* inside plan_loop: its result is what comes next */
    int64_t next_status_us;

    /* Seeds for replans: the archive of the last run. */
    imoabc_path_t *seeds;
    int32_t seed_count;
    int32_t last_iterations, last_paths;

    /* Outgoing storage. */
    imoabc_pareto_path_t *out_paths;
    double *out_xy;
    size_t out_xy_cap;
    unsigned char *enc;
    size_t enc_cap;
    char reason[256];  /* the outgoing status message's copy */
    char chan[64];
    char why[256];     /* a refusal being worded, before publish_status copies it */

    imoabc_pd_intake_t in;
    imoabc_pd_log_t log;

    imoabc_plannerd_stats_t st;
};

/* The radius paths keep from obstacles, map units: the option, or the
 * circle about the reference point P that holds the body box (C lies d
 * behind P, the box is centred on C), which the body sweeps when it turns
 * on the spot about P. */
static double planning_radius(const imoabc_plannerd_t *d)
{
    const imoabc_robot_t *r = &d->o.robot;
    if (d->o.robot_radius >= 0.0) {
        return d->o.robot_radius;
    }
    return hypot(0.5 * r->body_length_m + r->centroid_offset_m, 0.5 * r->body_width_m) /
           d->o.tracker.map_unit_m;
}

void imoabc_plannerd_options_default(imoabc_plannerd_options_t *o)
{
    memset(o, 0, sizeof *o);
    o->ch_map = IMOABC_PLANNERD_CH_MAP;
    o->ch_request = IMOABC_PLANNERD_CH_REQUEST;
    o->ch_state = IMOABC_PLANNERD_CH_STATE;
    o->ch_pareto = IMOABC_PLANNERD_CH_PARETO;
    o->ch_wheels = IMOABC_PLANNERD_CH_WHEELS;
    o->ch_status = IMOABC_PLANNERD_CH_STATUS;
    o->max_cells = 4194304;
    o->population = 100;
    o->default_iterations = 100;
    o->max_iterations = 1000;
    o->default_deadline_ms = 0;
    o->replan_deadline_ms = 300;
    o->default_seed = 1;
    o->control_rate_hz = 20.0;
    o->status_rate_hz = 1.0;
    o->state_timeout_s = 0.5;
    imoabc_robot_default(&o->robot);
    o->robot_radius = -1.0;
    imoabc_tracker_config_default(&o->tracker);
    o->max_off_path_m = 0.1;
    o->log = stderr;
}

/* ------------------------------------------------------------ publishing */

static void publish_raw(imoabc_plannerd_t *d, const char *channel, const void *buf, int len)
{
    imoabc_lcm_hub_publish(&d->hub, channel, buf, len);
}

/* A planner_status_t about request request_id (-1: none). */
static void publish_status_about(imoabc_plannerd_t *d, int8_t event, int32_t code,
                                 const char *channel, const char *reason, int64_t request_id)
{
    imoabc_planner_status_t s;
    int n;

    memset(&s, 0, sizeof s);
    snprintf(d->chan, sizeof d->chan, "%s", channel != NULL ? channel : "");
    snprintf(d->reason, sizeof d->reason, "%s", reason != NULL ? reason : "");
    s.utime = imoabc_lcm_wall_us();
    s.state = d->st.state;
    s.event = event;
    s.code = code;
    s.channel = d->chan;
    s.reason = d->reason;
    s.request_id = request_id;
    s.map_id = d->have_map ? d->map_id : -1;
    s.iterations = d->last_iterations;
    s.num_paths = d->last_paths;
    s.distance_to_goal = imoabc_pd_follow_distance(&d->follow);
    s.messages_handled = d->in.handled;
    s.messages_rejected = d->in.rejected;
    n = imoabc_planner_status_t_encode(d->enc, 0, (int)d->enc_cap, &s);
    publish_raw(d, d->o.ch_status, d->enc, n);
}

/* A planner_status_t about the active or last request (d->req, whose id is
 * -1 before the first): a rejection of it, even of the first, carries its
 * id, so that its sender can tell the answer is about its request. */
static void publish_status(imoabc_plannerd_t *d, int8_t event, int32_t code,
                           const char *channel, const char *reason)
{
    publish_status_about(d, event, code, channel, reason, d->req.request_id);
}

/* Refuse a message on channel: counted, logged (rate-limited) and
 * answered with a status about request request_id. */
static void reject_about(imoabc_plannerd_t *d, const char *channel, int32_t code,
                         const char *why, int64_t request_id)
{
    d->in.rejected++;
    imoabc_pd_log(&d->log, 1, "rejected a message on %s (code %d): %s", channel, (int)code, why);
    publish_status_about(d, IMOABC_PLANNER_STATUS_T_EVENT_REJECTED, code, channel, why,
                         request_id);
}

/* Refuse a message that is not a request the daemon could read. */
static void reject(imoabc_plannerd_t *d, const char *channel, int32_t code, const char *why)
{
    reject_about(d, channel, code, why, d->req.request_id);
}

/* An empty answer, so that a requester always hears back. */
static void publish_empty_set(imoabc_plannerd_t *d, const imoabc_plan_request_t *r,
                              int8_t status, int replan)
{
    imoabc_pareto_set_t m;
    int n;

    memset(&m, 0, sizeof m);
    m.utime = imoabc_lcm_wall_us();
    m.request_id = r->request_id;
    m.map_id = d->have_map ? d->map_id : -1;
    m.replan = (int8_t)(replan ? 1 : 0);
    m.status = status;
    m.num_paths = 0;
    m.paths = d->out_paths;
    m.knee_index = -1;
    m.follow_index = -1;
    n = imoabc_pareto_set_t_encode(d->enc, 0, (int)d->enc_cap, &m);
    publish_raw(d, d->o.ch_pareto, d->enc, n);
}

/* ------------------------------------------------------------ following */

/* Stop following, if the robot is: it brakes to a stop over the next
 * control ticks. */
static void stop_following(imoabc_plannerd_t *d)
{
    if (d->follow.following) {
        imoabc_pd_follow_stop(&d->follow);
    }
}

/* The control tick, when one is due, and what it tells: the goal and the
 * status follow from it here. */
static void control_tick(imoabc_plannerd_t *d, int64_t now)
{
    double off_path_m = 0.0;

    switch (imoabc_pd_follow_tick(&d->follow, now, d->req.request_id, &off_path_m)) {
    case IMOABC_PD_TICK_COLLISION:
        d->goal_active = 0;
        d->st.state = IMOABC_PLANNER_STATUS_T_STATE_FAILED;
        imoabc_pd_log(&d->log, 0, "robot reports a collision: stopped following request %lld",
                      (long long)d->req.request_id);
        publish_status(d, IMOABC_PLANNER_STATUS_T_EVENT_REJECTED,
                       IMOABC_PLANNER_STATUS_T_CODE_RANGE, d->o.ch_state,
                       "robot reports a collision; following stopped");
        break;
    case IMOABC_PD_TICK_HOLD:
        /* Say once why the robot stopped, so that a watcher sees it. */
        imoabc_pd_log(&d->log, 0, "no fresh robot state for %g s: holding the robot still",
                      d->o.state_timeout_s);
        publish_status(d, IMOABC_PLANNER_STATUS_T_EVENT_REJECTED,
                       IMOABC_PLANNER_STATUS_T_CODE_NO_STATE, d->o.ch_state,
                       "no fresh robot state: holding the robot still");
        break;
    case IMOABC_PD_TICK_OFF_PATH:
        /* Plan again from here, unless a plan is running now: it started
         * from here, and its path is what the robot follows next. */
        if (!d->planning) {
            d->replan_due = 1;
            d->replan_why = "robot off its path: replanning from where it is";
            d->replan_about = d->o.ch_state;
        }
        imoabc_pd_log(&d->log, 0, "robot %.3f m off the path of request %lld (more than %g): %s",
                      off_path_m, (long long)d->req.request_id, d->o.max_off_path_m,
                      d->planning ? "stopped until the plan running is done" : "replanning");
        break;
    case IMOABC_PD_TICK_GOAL:
        d->goal_active = 0;
        d->st.state = IMOABC_PLANNER_STATUS_T_STATE_GOAL_REACHED;
        imoabc_pd_log(&d->log, 0, "goal of request %lld reached", (long long)d->req.request_id);
        publish_status(d, IMOABC_PLANNER_STATUS_T_EVENT_GOAL_REACHED, 0, "", "goal reached");
        break;
    default: break;
    }
}

/* ------------------------------------------------------------ planning */

/* Keep the part of a previous path ahead of the robot: the robot's
 * position, then the vertices after the segment nearest to it. */
static int32_t trim_seed(const imoabc_path_t *in, imoabc_point_t from, imoabc_point_t goal,
                         imoabc_path_t *out)
{
    int32_t i, best = 0, k;
    double best_d = HUGE_VAL;

    for (i = 0; i + 1 < in->count; i++) {
        double ax = in->pt[i].x, ay = in->pt[i].y;
        double dx = in->pt[i + 1].x - ax, dy = in->pt[i + 1].y - ay;
        double l2 = dx * dx + dy * dy, t = 0.0, ex, ey, dd;
        if (l2 > 0.0) {
            t = ((from.x - ax) * dx + (from.y - ay) * dy) / l2;
            t = t < 0.0 ? 0.0 : (t > 1.0 ? 1.0 : t);
        }
        ex = ax + t * dx - from.x;
        ey = ay + t * dy - from.y;
        dd = ex * ex + ey * ey;
        if (dd < best_d) {
            best_d = dd;
            best = i;
        }
    }
    out->pt[0] = from;
    k = 1;
    for (i = best + 1; i < in->count && k < IMOABC_MAX_PATH_POINTS; i++) {
        out->pt[k++] = in->pt[i];
    }
    out->pt[k - 1] = goal; /* the goal is the same request's goal */
    out->count = k;
    return k >= 2;
}

static int32_t status_code_of(imoabc_status_t s)
{
    switch (s) {
    case IMOABC_ERR_OUTSIDE: return IMOABC_PLANNER_STATUS_T_CODE_OUTSIDE;
    case IMOABC_ERR_BLOCKED: return IMOABC_PLANNER_STATUS_T_CODE_BLOCKED;
    case IMOABC_ERR_NO_PATH: return IMOABC_PLANNER_STATUS_T_CODE_NO_PATH;
    case IMOABC_ERR_CAPACITY:
    case IMOABC_ERR_NOMEM: return IMOABC_PLANNER_STATUS_T_CODE_SIZE;
    case IMOABC_ERR_INVAL: return IMOABC_PLANNER_STATUS_T_CODE_RANGE;
    default: return IMOABC_PLANNER_STATUS_T_CODE_INTERNAL;
    }
}

static void fail_request(imoabc_plannerd_t *d, const imoabc_plan_request_t *r, int replan,
                         int32_t code, int8_t set_status, const char *why)
{
    d->in.rejected++;
    d->st.state = IMOABC_PLANNER_STATUS_T_STATE_FAILED;
    d->goal_active = 0;
    stop_following(d);
    imoabc_pd_log(&d->log, 0, "request %lld: %s", (long long)r->request_id, why);
    publish_status(d, IMOABC_PLANNER_STATUS_T_EVENT_REJECTED, code, d->o.ch_request, why);
    publish_empty_set(d, r, set_status, replan);
}

/* A plan that cannot start. A new request is refused before it takes the
 * robot over, exactly as one that fails its checks on arrival (on_request):
 * the goal in force, if any, goes on, and only the sender is told (its id,
 * its empty set). A replan of the goal in force fails that goal. */
static void refuse_plan(imoabc_plannerd_t *d, const imoabc_plan_request_t *r, int replan,
                        int32_t code, const char *why)
{
    if (replan) {
        fail_request(d, r, replan, code, IMOABC_PARETO_SET_T_STATUS_ERROR, why);
        return;
    }
    reject_about(d, d->o.ch_request, code, why, r->request_id);
    publish_empty_set(d, r, IMOABC_PARETO_SET_T_STATUS_ERROR, 0);
}

/* d->why for a plan the planner would not start (status s): the point at
 * fault named, and one kept out only by the robot's radius told from one
 * inside an obstacle, so that the sender knows what to move. */
static void refusal_reason(imoabc_plannerd_t *d, imoabc_status_t s, imoabc_point_t start,
                           imoabc_point_t goal)
{
    int start_bad;
    imoabc_point_t p;

    if (s == IMOABC_ERR_NO_PATH) {
        /* The planner's start-up test: the two lie in free regions that no
         * collision-free path joins (a goal walled in, say). */
        snprintf(d->why, sizeof d->why,
                 "no collision-free path from (%.9g, %.9g) to (%.9g, %.9g): no free region holds both",
                 start.x, start.y, goal.x, goal.y);
        return;
    }
    if (s == IMOABC_ERR_INVAL && start.x == goal.x && start.y == goal.y) {
        snprintf(d->why, sizeof d->why, "start and goal are the same point (%.9g, %.9g)",
                 start.x, start.y);
        return;
    }
    if (s != IMOABC_ERR_OUTSIDE && s != IMOABC_ERR_BLOCKED) {
        snprintf(d->why, sizeof d->why, "cannot plan from (%.9g, %.9g) to (%.9g, %.9g): %s",
                 start.x, start.y, goal.x, goal.y, imoabc_status_str(s));
        return;
    }
    start_bad = imoabc_task_start_at_fault(&d->grid, start, s);
    p = start_bad ? start : goal;
    if (s == IMOABC_ERR_OUTSIDE) {
        snprintf(d->why, sizeof d->why, "%s (%.9g, %.9g) is outside the map [%.9g, %.9g] x [%.9g, %.9g]",
                 start_bad ? "start" : "goal", p.x, p.y, d->grid.origin_x,
                 d->grid.origin_x + imoabc_grid_world_width(&d->grid), d->grid.origin_y,
                 d->grid.origin_y + imoabc_grid_world_height(&d->grid));
    } else if (imoabc_grid_point_kind(&d->grid, p) == IMOABC_CELL_ROBOT) {
        snprintf(d->why, sizeof d->why,
                 "%s (%.9g, %.9g) is nearer %s than the robot radius (%g map units)",
                 start_bad ? "start" : "goal", p.x, p.y,
                 imoabc_grid_edge_distance(&d->grid, p) < planning_radius(d) ? "the map's edge"
                                                                              : "an obstacle",
                 planning_radius(d));
    } else {
        snprintf(d->why, sizeof d->why, "%s (%.9g, %.9g) is inside an obstacle",
                 start_bad ? "start" : "goal", p.x, p.y);
    }
}

/* Where the plan for r starts: the robot's pose for a replan or for a
 * request that asks for it (a replan without a fresh pose falls back to
 * the request's start). 0, after fail_request, when start_from_robot has
 * no fresh robot state. */
static int plan_start(imoabc_plannerd_t *d, const imoabc_plan_request_t *r, int replan,
                      imoabc_point_t *start)
{
    imoabc_pose_t pose;

    start->x = r->start_x;
    start->y = r->start_y;
    if (!replan && !r->start_from_robot) {
        return 1;
    }
    if (imoabc_pd_follow_pose(&d->follow, imoabc_lcm_mono_us(), &pose)) {
        start->x = pose.x;
        start->y = pose.y;
    } else if (r->start_from_robot) {
        refuse_plan(d, r, replan, IMOABC_PLANNER_STATUS_T_CODE_NO_STATE,
                    "start_from_robot set but no fresh robot state");
        return 0;
    }
    return 1;
}

/* Configure the planner for r (the daemon's population, the request's
 * budget and seed, the map's nadir) into *cfg and initialise it from start
 * to goal; a replan is seeded with the last Pareto set, trimmed to the new
 * start. 0, after fail_request, when it cannot start. */
static int init_planner(imoabc_plannerd_t *d, const imoabc_plan_request_t *r, int replan,
                        imoabc_point_t start, imoabc_point_t goal, imoabc_config_t *cfg)
{
    imoabc_status_t s;
    size_t need;
    int32_t i, kept = 0, accepted = 0;

    imoabc_config_default(cfg);
    cfg->population = d->o.population;
    cfg->max_iterations = r->max_iterations > 0 ? r->max_iterations : d->o.default_iterations;
    cfg->seed = r->seed != 0 ? (uint64_t)r->seed : d->o.default_seed;
    cfg->has_nadir = d->has_nadir;
    cfg->nadir = d->nadir;
    need = imoabc_planner_size(cfg);
    if (need == 0 || need > d->ws_len - d->grid_cap) {
        refuse_plan(d, r, replan, IMOABC_PLANNER_STATUS_T_CODE_SIZE,
                    "budget exceeds the planner workspace");
        return 0;
    }
    s = imoabc_planner_init(&d->planner, cfg, &d->grid, start, goal, d->ws + d->grid_cap,
                            d->ws_len - d->grid_cap);
    if (s != IMOABC_OK) {
        refusal_reason(d, s, start, goal);
        refuse_plan(d, r, replan, status_code_of(s), d->why);
        return 0;
    }
    if (replan && d->seed_count > 0) {
        /* Trim in place: seeds are the daemon's own copies. */
        for (i = 0; i < d->seed_count; i++) {
            if (trim_seed(&d->seeds[i], start, goal, &d->seeds[kept])) {
                kept++;
            }
        }
        if (kept > 0) {
            (void)imoabc_planner_seed(&d->planner, d->seeds, kept, &accepted);
        }
    }
    return 1;
}

/* The monotonic time (us) the plan must answer by, 0 for none: the
 * request's deadline, counted from its receipt; for a replan the sooner of
 * that and --replan-deadline-ms, counted from now; for a request without
 * one, the daemon's default. */
static int64_t plan_deadline_us(const imoabc_plannerd_t *d, const imoabc_plan_request_t *r,
                                int replan, int64_t recv_us)
{
    int32_t deadline_ms = replan ? d->o.replan_deadline_ms : 0;

    if (r->deadline_ms > 0) {
        deadline_ms = replan && deadline_ms > 0 && deadline_ms < r->deadline_ms ? deadline_ms
                                                                                 : r->deadline_ms;
    } else if (!replan) {
        deadline_ms = d->o.default_deadline_ms;
    }
    if (deadline_ms <= 0) {
        return 0;
    }
    return (replan ? imoabc_lcm_mono_us() : recv_us) + (int64_t)deadline_ms * 1000;
}

/* The heartbeat, when one is due. Called between planning steps too: a
 * client that watches heartbeats to tell a live daemon from a dead one
 * must not lose it during a long plan. */
static void heartbeat_tick(imoabc_plannerd_t *d, int64_t now)
{
    if (now < d->next_status_us) {
        return;
    }
    d->next_status_us = now + (int64_t)(1e6 / d->o.status_rate_hz);
    publish_status(d, IMOABC_PLANNER_STATUS_T_EVENT_HEARTBEAT, 0, "", "");
    imoabc_pd_log_window_close(&d->log, now);
}

/* The planning loop: step until the planner is done, fails, or another
 * step would end past deadline_us (0: none; *hit_deadline is then set).
 * No heap, no receiving. While a replan runs the robot keeps being driven
 * along the old path on a dead-reckoned pose, and heartbeats keep their
 * rate. Returns the last status. */
static imoabc_status_t plan_loop(imoabc_plannerd_t *d, const imoabc_config_t *cfg,
                                 int64_t deadline_us, int *hit_deadline)
{
    imoabc_status_t s = IMOABC_OK;
    int32_t steps, max_steps = cfg->population + cfg->max_iterations + 16;

    *hit_deadline = 0;
    d->planning = 1;
    if (d->o.plan_loop_hook != NULL) {
        d->o.plan_loop_hook(d->o.hook_user, 1);
    }
    for (steps = 0; steps < max_steps; steps++) {
        int64_t t_step = imoabc_lcm_mono_us(), t_end;
        s = imoabc_planner_step(&d->planner);
        if (s != IMOABC_OK) {
            break;
        }
        t_end = imoabc_lcm_mono_us();
        /* Anytime: stop when another step like this one would end past the
         * deadline, so the answer comes before it, not a step after. */
        if (deadline_us > 0 && t_end + (t_end - t_step) >= deadline_us) {
            *hit_deadline = 1;
            break;
        }
        control_tick(d, t_end);
        /* A heartbeat during the plan tells how far it has got. */
        d->last_iterations = d->planner.progress.iteration;
        d->last_paths = d->planner.front.archive.count;
        heartbeat_tick(d, t_end);
    }
    if (d->o.plan_loop_hook != NULL) {
        d->o.plan_loop_hook(d->o.hook_user, 0);
    }
    d->planning = 0;
    return s;
}

/* After a plan that found paths: follow res's path follow (-1: none), or
 * stop the robot and settle. */
static void follow_or_settle(imoabc_plannerd_t *d, const imoabc_result_t *res, int32_t follow)
{
    if (follow >= 0 &&
        imoabc_pd_follow_path(&d->follow, &res->paths[follow], imoabc_lcm_mono_us())) {
        d->st.state = IMOABC_PLANNER_STATUS_T_STATE_FOLLOWING;
        return;
    }
    stop_following(d);
    if (d->goal_active || d->st.state == IMOABC_PLANNER_STATUS_T_STATE_PLANNING) {
        d->st.state = IMOABC_PLANNER_STATUS_T_STATE_IDLE;
    }
    d->goal_active = 0;
}

/* Plan for request r (a new request, or a replan of the active one after a
 * new map) and publish the Pareto set; start following the chosen path. */
static void run_plan(imoabc_plannerd_t *d, const imoabc_plan_request_t *r, int64_t recv_us,
                     int replan)
{
    imoabc_config_t cfg;
    imoabc_point_t start, goal;
    imoabc_result_t res;
    imoabc_status_t s;
    imoabc_pareto_set_t m;
    int32_t follow = -1;
    int hit_deadline = 0, n;
    int64_t deadline_us;

    if (replan) {
        d->replan_due = 0;
    }
    if (!d->have_map) {
        refuse_plan(d, r, replan, IMOABC_PLANNER_STATUS_T_CODE_NO_MAP,
                    "no valid map received yet");
        return;
    }
    goal.x = r->goal_x;
    goal.y = r->goal_y;
    if (!plan_start(d, r, replan, &start) || !init_planner(d, r, replan, start, goal, &cfg)) {
        return;
    }
    /* The plan starts: the request takes the robot over (PLAN_STARTED
     * below tells the sender of the one it supersedes). One that only
     * plans stops any path being followed. */
    d->req = *r;
    d->goal_active = 1;
    d->replan_due = 0;
    if (!replan && r->follow == IMOABC_PLAN_REQUEST_T_FOLLOW_NONE) {
        stop_following(d);
    }
    deadline_us = plan_deadline_us(d, r, replan, recv_us);
    d->st.state = IMOABC_PLANNER_STATUS_T_STATE_PLANNING;
    publish_status(d, IMOABC_PLANNER_STATUS_T_EVENT_PLAN_STARTED, 0, d->o.ch_request,
                   replan ? "replanning" : "planning");
    s = plan_loop(d, &cfg, deadline_us, &hit_deadline);

    if (s != IMOABC_OK && s != IMOABC_ERR_DONE && s != IMOABC_ERR_NO_PATH) {
        snprintf(d->why, sizeof d->why, "planner step failed: %s", imoabc_status_str(s));
        fail_request(d, r, replan, IMOABC_PLANNER_STATUS_T_CODE_INTERNAL,
                     IMOABC_PARETO_SET_T_STATUS_ERROR, d->why);
        return;
    }
    if (imoabc_planner_result(&d->planner, &res) != IMOABC_OK) {
        fail_request(d, r, replan, IMOABC_PLANNER_STATUS_T_CODE_INTERNAL,
                     IMOABC_PARETO_SET_T_STATUS_ERROR, "planner result unavailable");
        return;
    }
    memset(&m, 0, sizeof m);
    if (imoabc_lcm_pareto_fill(&res, &m, d->out_paths, IMOABC_MAX_ARCHIVE, d->out_xy,
                               d->out_xy_cap) != IMOABC_OK) {
        fail_request(d, r, replan, IMOABC_PLANNER_STATUS_T_CODE_INTERNAL,
                     IMOABC_PARETO_SET_T_STATUS_ERROR, "result does not fit the message");
        return;
    }
    d->st.plans++;
    if (replan) {
        d->st.replans++;
    }
    d->last_iterations = res.iterations;
    d->last_paths = res.count;
    if (res.count > 0) {
        memcpy(d->seeds, res.paths, (size_t)res.count * sizeof *d->seeds);
        d->seed_count = res.count;
        /* An index means a path of the set it was chosen from; a replan's
         * set is another, so the replan follows its knee instead. */
        follow = replan && r->follow == IMOABC_PLAN_REQUEST_T_FOLLOW_INDEX
                     ? imoabc_lcm_choose_path(&res, IMOABC_PLAN_REQUEST_T_FOLLOW_KNEE, 0)
                     : imoabc_lcm_choose_path(&res, r->follow, r->follow_index);
    }
    /* While a replan ran, the old path may have ended (goal reached) or the
     * robot reported a collision: then there is nothing left to follow. */
    if (replan && !d->goal_active) {
        follow = -1;
    }
    m.utime = imoabc_lcm_wall_us();
    m.request_id = r->request_id;
    m.map_id = d->map_id;
    m.replan = (int8_t)(replan ? 1 : 0);
    m.status = res.count == 0 ? IMOABC_PARETO_SET_T_STATUS_NO_PATH
               : hit_deadline ? IMOABC_PARETO_SET_T_STATUS_DEADLINE
                              : IMOABC_PARETO_SET_T_STATUS_DONE;
    m.follow_index = follow;
    m.wall_time_ms = (double)(imoabc_lcm_mono_us() - recv_us) / 1000.0;
    n = imoabc_pareto_set_t_encode(d->enc, 0, (int)d->enc_cap, &m);
    publish_raw(d, d->o.ch_pareto, d->enc, n);

    if (res.count == 0) {
        d->goal_active = 0;
        d->st.state = IMOABC_PLANNER_STATUS_T_STATE_FAILED;
        stop_following(d);
        imoabc_pd_log(&d->log, 0, "request %lld: no path found", (long long)r->request_id);
        publish_status(d, IMOABC_PLANNER_STATUS_T_EVENT_PLAN_DONE,
                       IMOABC_PLANNER_STATUS_T_CODE_NO_PATH, d->o.ch_request, "no path found");
        return;
    }
    imoabc_pd_log(&d->log, 0, "request %lld%s: %d paths, knee %d, Hv %.4f, %d iterations, %.1f ms%s",
          (long long)r->request_id, replan ? " (replan)" : "", (int)res.count, (int)res.knee,
          res.hypervolume, (int)res.iterations, m.wall_time_ms,
          hit_deadline ? ", deadline" : "");
    follow_or_settle(d, &res, follow);
    publish_status(d, IMOABC_PLANNER_STATUS_T_EVENT_PLAN_DONE, 0, d->o.ch_request,
                   hit_deadline ? "planned (deadline)" : "planned");
}

/* ------------------------------------------------------------ receiving */

/* A map that passed the gate: load it, unless it is the one in force. */
static void on_map(imoabc_plannerd_t *d, const char *ch, const imoabc_occupancy_map_t *mp)
{
    const imoabc_occupancy_map_t m = *mp;
    imoabc_lcm_verdict_t v;
    imoabc_status_t s;
    size_t need;

    /* Senders republish the map for late joiners: the same id is the same
     * map (occupancy_map_t.lcm), so neither reload nor replan. */
    if (d->have_map && m.map_id == d->map_id) {
        return;
    }
    need = imoabc_grid_size(m.width, m.height);
    if (need == 0 || need > d->grid_cap) {
        reject(d, ch, IMOABC_PLANNER_STATUS_T_CODE_SIZE, "map exceeds the grid workspace");
        return;
    }
    s = imoabc_lcm_map_to_grid_for_robot(&m, planning_radius(d), &d->grid, d->ws, d->grid_cap);
    if (s != IMOABC_OK) {
        /* The conversion checks before it writes: a grid still finalized
         * is the map in force, untouched. */
        d->have_map = d->have_map && d->grid.finalized;
        if (s == IMOABC_ERR_CAPACITY &&
            planning_radius(d) / m.resolution > (double)IMOABC_MAX_INFLATION_LAYERS) {
            /* Too fine a map for the robot's radius in cells (grid.h), or
             * a wrong --map-unit-m: the numbers to fix it. */
            snprintf(v.reason, sizeof v.reason,
                     "map %lld not loaded: the robot radius, %g map units, is %.0f cells at its "
                     "resolution %g, beyond the %d a grid supports (is --map-unit-m right?)",
                     (long long)m.map_id, planning_radius(d), planning_radius(d) / m.resolution,
                     m.resolution, IMOABC_MAX_INFLATION_LAYERS);
        } else {
            snprintf(v.reason, sizeof v.reason, "map %lld not loaded: %s%s",
                     (long long)m.map_id, imoabc_status_str(s),
                     d->have_map ? " (the map in force stays)" : "");
        }
        reject(d, ch, status_code_of(s), v.reason);
        return;
    }
    d->have_map = 1;
    d->map_id = m.map_id;
    d->has_nadir = m.has_nadir == 1;
    d->nadir.length = m.nadir_length;
    d->nadir.safety = m.nadir_safety;
    imoabc_pd_log(&d->log, 0, "map %lld accepted: %d x %d cells at %g, %d blocked", (long long)m.map_id,
          (int)m.width, (int)m.height, m.resolution, (int)d->grid.blocked_count);
    if (d->goal_active) {
        d->replan_due = 1;
        d->replan_why = "new map while a goal is active: replanning";
        d->replan_about = d->o.ch_map;
    }
    publish_status(d, IMOABC_PLANNER_STATUS_T_EVENT_MAP_ACCEPTED, 0, ch, "map accepted");
}

/* A payload the gate refused: counted, logged and answered. A readable
 * request is answered by its own id, and gets its one (empty) set like
 * every request the daemon could read: a client may wait on the Pareto
 * channel alone. */
static void on_refused(imoabc_plannerd_t *d, const char *ch, const imoabc_pd_msg_t *msg)
{
    int64_t about = msg->about == IMOABC_PD_ABOUT_SENDER   ? msg->u.request.request_id
                    : msg->about == IMOABC_PD_ABOUT_NOBODY ? -1
                                                            : d->req.request_id;

    reject_about(d, ch, msg->verdict.code, msg->verdict.reason, about);
    if (msg->about == IMOABC_PD_ABOUT_SENDER) {
        publish_empty_set(d, &msg->u.request, IMOABC_PARETO_SET_T_STATUS_ERROR, 0);
    }
}

void imoabc_plannerd_inject(imoabc_plannerd_t *d, const char *channel, const void *data,
                            size_t len)
{
    imoabc_pd_msg_t msg;

    if (d == NULL || channel == NULL || (data == NULL && len > 0)) {
        return;
    }
    switch (imoabc_pd_intake_gate(&d->in, channel, data, len, &msg)) {
    case IMOABC_PD_MSG_MAP: on_map(d, channel, &msg.u.map); break;
    case IMOABC_PD_MSG_REQUEST:
        d->pend = msg.u.request;
        d->pend_valid = 1;
        d->pend_recv_us = imoabc_lcm_mono_us();
        break;
    case IMOABC_PD_MSG_STATE:
        imoabc_pd_follow_state(&d->follow, &msg.u.state, imoabc_lcm_mono_us());
        break;
    case IMOABC_PD_MSG_REFUSED: on_refused(d, channel, &msg); break;
    default: break;
    }
    imoabc_pd_msg_release(&msg);
}

static void raw_handler(void *user, const char *channel, const void *data, size_t len)
{
    imoabc_plannerd_inject((imoabc_plannerd_t *)user, channel, data, len);
}

/* ------------------------------------------------------------ lifecycle */

static size_t pareto_encode_bound(void)
{
    /* hash, header, count, per path (count, x, y, length, safety), trailer */
    return 8u + 26u + 4u +
           (size_t)IMOABC_MAX_ARCHIVE * (4u + 16u * (size_t)IMOABC_MAX_PATH_POINTS + 16u) +
           76u + 1024u;
}

imoabc_plannerd_t *imoabc_plannerd_create(const imoabc_plannerd_options_t *o, char *reason,
                                          size_t reason_len)
{
    imoabc_plannerd_t *d;
    imoabc_config_t cfg;
    int32_t side;
    size_t grid_bytes, plan_bytes;
    char dummy[8];

    if (reason == NULL) {
        reason = dummy;
        reason_len = sizeof dummy;
    }
    if (o == NULL || o->ch_map == NULL || o->ch_request == NULL || o->ch_state == NULL ||
        o->ch_pareto == NULL || o->ch_wheels == NULL || o->ch_status == NULL) {
        snprintf(reason, reason_len, "missing options or channel names");
        return NULL;
    }
    if (o->max_cells < 1 || o->max_cells > (int64_t)IMOABC_MAX_CELLS) {
        snprintf(reason, reason_len, "max cells must be in 1..%lld", (long long)IMOABC_MAX_CELLS);
        return NULL;
    }
    if (!(o->control_rate_hz >= 1.0 && o->control_rate_hz <= 1000.0) ||
        !(o->status_rate_hz > 0.0 && o->status_rate_hz <= 100.0) ||
        !(o->state_timeout_s > 0.0 && o->state_timeout_s <= 60.0) ||
        !(o->max_off_path_m >= 0.0 && o->max_off_path_m <= 1e6)) {
        snprintf(reason, reason_len, "rates, state timeout or off-path distance out of range");
        return NULL;
    }
    if (o->default_iterations < 1 || o->max_iterations < o->default_iterations ||
        o->default_deadline_ms < 0 || o->default_deadline_ms > IMOABC_LCM_MAX_DEADLINE_MS ||
        o->replan_deadline_ms < 0 || o->replan_deadline_ms > IMOABC_LCM_MAX_DEADLINE_MS) {
        snprintf(reason, reason_len, "iteration or deadline options out of range");
        return NULL;
    }
    imoabc_config_default(&cfg);
    cfg.population = o->population;
    cfg.max_iterations = o->max_iterations;
    if (imoabc_config_check(&cfg) != IMOABC_OK) {
        snprintf(reason, reason_len, "population %d or max iterations %d not accepted",
                 (int)o->population, (int)o->max_iterations);
        return NULL;
    }
    side = (int32_t)ceil(sqrt((double)o->max_cells));
    if (side > IMOABC_MAX_GRID_DIM) {
        side = IMOABC_MAX_GRID_DIM;
    }
    /* A square of side^2 >= max_cells cells, plus the line work space of the
     * longest edge a map may have (grid.h sizes grow with both). */
    grid_bytes = imoabc_grid_size(side, side) + imoabc_grid_size(IMOABC_MAX_GRID_DIM, 1);
    plan_bytes = imoabc_planner_size(&cfg);
    if (grid_bytes == 0 || plan_bytes == 0) {
        snprintf(reason, reason_len, "cannot size the workspace");
        return NULL;
    }
    d = (imoabc_plannerd_t *)calloc(1, sizeof *d);
    if (d == NULL) {
        snprintf(reason, reason_len, "out of memory");
        return NULL;
    }
    d->o = *o;
    imoabc_lcm_hub_init(&d->hub, raw_handler, d);
    imoabc_pd_intake_init(&d->in, &d->o);
    imoabc_pd_log_init(&d->log, d->o.log);
    d->o.tracker.dt_s = 1.0 / o->control_rate_hz;
    d->grid_cap = grid_bytes;
    d->ws_len = grid_bytes + plan_bytes;
    d->ws = (unsigned char *)malloc(d->ws_len);
    d->seeds = (imoabc_path_t *)malloc((size_t)IMOABC_MAX_ARCHIVE * sizeof *d->seeds);
    d->out_paths =
        (imoabc_pareto_path_t *)calloc((size_t)IMOABC_MAX_ARCHIVE, sizeof *d->out_paths);
    d->out_xy_cap = 2u * (size_t)IMOABC_MAX_ARCHIVE * (size_t)IMOABC_MAX_PATH_POINTS;
    d->out_xy = (double *)malloc(d->out_xy_cap * sizeof *d->out_xy);
    d->enc_cap = pareto_encode_bound();
    d->enc = (unsigned char *)malloc(d->enc_cap);
    if (d->ws == NULL || d->seeds == NULL || d->out_paths == NULL || d->out_xy == NULL ||
        d->enc == NULL) {
        snprintf(reason, reason_len, "out of memory for a %zu-byte workspace", d->ws_len);
        imoabc_plannerd_destroy(d);
        return NULL;
    }
    if (imoabc_pd_follow_init(&d->follow, &d->o, &d->hub, reason, reason_len) != 0) {
        imoabc_plannerd_destroy(d);
        return NULL;
    }
    d->map_id = -1;
    d->req.request_id = -1;
    d->st.state = IMOABC_PLANNER_STATUS_T_STATE_IDLE;
    d->next_status_us = imoabc_lcm_mono_us();
    return d;
}

void imoabc_plannerd_destroy(imoabc_plannerd_t *d)
{
    if (d == NULL) {
        return;
    }
    free(d->ws);
    free(d->seeds);
    free(d->out_paths);
    free(d->out_xy);
    free(d->enc);
    free(d);
}

int imoabc_plannerd_attach(imoabc_plannerd_t *d, lcm_t *lc)
{
    /* Maps are big: keep few queued; only the latest robot state matters. */
    const imoabc_lcm_hub_sub_t subs[3] = {
        {d != NULL ? d->o.ch_map : NULL, 2},
        {d != NULL ? d->o.ch_request : NULL, 0},
        {d != NULL ? d->o.ch_state : NULL, 1},
    };

    if (d == NULL || lc == NULL) {
        return -1;
    }
    return imoabc_lcm_hub_attach(&d->hub, lc, subs, 3);
}

void imoabc_plannerd_detach(imoabc_plannerd_t *d)
{
    if (d != NULL) {
        imoabc_lcm_hub_detach(&d->hub);
    }
}

void imoabc_plannerd_note_reconnect(imoabc_plannerd_t *d, int32_t attempt)
{
    char why[64];
    if (d == NULL) {
        return;
    }
    snprintf(why, sizeof why, "LCM connection recreated (attempt %d)", (int)attempt);
    imoabc_pd_log(&d->log, 0, "%s", why);
    publish_status(d, IMOABC_PLANNER_STATUS_T_EVENT_RECONNECTED, 0, "", why);
}

static void do_work(imoabc_plannerd_t *d)
{
    int64_t now;

    if (d->pend_valid) {
        imoabc_plan_request_t r = d->pend;
        d->pend_valid = 0;
        run_plan(d, &r, d->pend_recv_us, 0);
    } else if (d->replan_due && d->goal_active &&
               imoabc_pd_follow_pose_known(&d->follow, imoabc_lcm_mono_us())) {
        imoabc_plan_request_t r = d->req;
        publish_status(d, IMOABC_PLANNER_STATUS_T_EVENT_REPLAN, 0, d->replan_about,
                       d->replan_why);
        run_plan(d, &r, imoabc_lcm_mono_us(), 1);
    }
    now = imoabc_lcm_mono_us();
    control_tick(d, now);
    heartbeat_tick(d, now);
}

int imoabc_plannerd_spin(imoabc_plannerd_t *d, int timeout_ms)
{
    int64_t now, wake, due;
    int i, rc = 0, wait_ms;

    if (d == NULL) {
        return -1;
    }
    if (imoabc_lcm_hub_attached(&d->hub)) {
        if (imoabc_lcm_hub_lost(&d->hub)) {
            return -1;
        }
        now = imoabc_lcm_mono_us();
        wake = d->next_status_us;
        due = imoabc_pd_follow_due_us(&d->follow);
        if (due < wake) {
            wake = due;
        }
        wait_ms = (int)((wake - now) / 1000);
        if (wait_ms < 0) {
            wait_ms = 0;
        }
        if (wait_ms > timeout_ms) {
            wait_ms = timeout_ms;
        }
        rc = imoabc_lcm_hub_handle(&d->hub, wait_ms);
        /* Drain what is queued, bounded, so work is not starved by a flood
         * and a burst does not wait a whole period per message. */
        for (i = 0; rc > 0 && i < HANDLE_BURST && !d->pend_valid; i++) {
            rc = imoabc_lcm_hub_handle(&d->hub, 0);
        }
        if (rc < 0) {
            return -1;
        }
    }
    do_work(d);
    return d->hub.broken ? -1 : 0;
}

int imoabc_plannerd_stop_robot(imoabc_plannerd_t *d)
{
    int drove;

    if (d == NULL) {
        return 0;
    }
    drove = imoabc_pd_follow_driving(&d->follow);
    if (drove) {
        /* no time left to brake: the robot stops on its own limits */
        imoabc_pd_follow_halt(&d->follow, d->req.request_id);
        imoabc_pd_log(&d->log, 0, "shutting down: robot commanded to stop");
    }
    d->goal_active = 0;
    d->pend_valid = 0; /* nothing new starts while going */
    d->replan_due = 0;
    return drove;
}

void imoabc_plannerd_stats(const imoabc_plannerd_t *d, imoabc_plannerd_stats_t *s)
{
    if (d != NULL && s != NULL) {
        *s = d->st;
        s->handled = d->in.handled;
        s->rejected = d->in.rejected;
        s->wheel_msgs = d->follow.wheel_msgs;
        s->publish_errors = d->hub.publish_errors;
    }
}
