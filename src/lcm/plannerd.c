/* plannerd.c - the planner daemon's engine (plannerd.h): its top loop, and
 * what follows from each message and tick - the goal in force, the
 * statuses, the requests waiting, the robot commands (cancel, stop and
 * resume, emergency stop and release; docs/lcm.md, robot_command_t). The jobs it drives are modules of their
 * own: the hub link (hub.c), the receive gate (plannerd_intake.c),
 * planning (plannerd_plan.c), following and braking (plannerd_follow.c);
 * its state is plannerd_engine.h, creating and stopping it plannerd_life.c. */
#include "lcm/plannerd.h"

#include <string.h>

#include "lcm/clock.h"
#include "lcm/convert.h"
#include "lcm/hub.h"
#include "lcm/plannerd_follow.h"
#include "lcm/plannerd_intake.h"
#include "lcm/plannerd_engine.h"
#include "lcm/plannerd_plan.h"

#include "imoabc_occupancy_map_t.h"
#include "imoabc_pareto_set_t.h"
#include "imoabc_planner_status_t.h"
#include "imoabc_robot_command_t.h"

/* A service pass drains what is queued before it plans, so that a request
 * replaced by a newer one is answered as superseded and never planned: at
 * most DRAIN_MAX messages (a flood that never pauses still has its newest
 * request planned after each DRAIN_MAX), with the due control tick and
 * heartbeat after every HANDLE_BURST of them. */
#define HANDLE_BURST 256
#define DRAIN_MAX 65536

/* ------------------------------------------------------------ statuses */

/* A planner_status_t about request request_id and command command_id
 * (each -1: none). */
static void publish_status_cmd(imoabc_plannerd_t *d, int8_t event, int32_t code,
                               const char *channel, const char *reason, int64_t request_id,
                               int64_t command_id)
{
    imoabc_planner_status_t s;
    int n;

    memset(&s, 0, sizeof s);
    snprintf(d->chan, sizeof d->chan, "%s", channel != NULL ? channel : "");
    snprintf(d->reason, sizeof d->reason, "%s", reason != NULL ? reason : "");
    s.utime = imoabc_lcm_wall_us();
    s.state = d->state;
    s.event = event;
    s.code = code;
    s.channel = d->chan;
    s.reason = d->reason;
    s.request_id = request_id;
    s.map_id = imoabc_pd_plan_map_id(&d->plan);
    s.iterations = d->plan.iterations;
    s.num_paths = d->plan.paths;
    s.distance_to_goal = imoabc_pd_follow_distance(&d->follow);
    s.messages_handled = d->in.handled;
    s.messages_rejected = d->in.rejected;
    s.command_id = command_id;
    n = imoabc_planner_status_t_encode(d->enc, 0, (int)sizeof d->enc, &s);
    imoabc_lcm_hub_publish(&d->hub, d->o.ch_status, d->enc, n);
}

/* A planner_status_t about request request_id (-1: none), no command. */
static void publish_status_about(imoabc_plannerd_t *d, int8_t event, int32_t code,
                                 const char *channel, const char *reason, int64_t request_id)
{
    publish_status_cmd(d, event, code, channel, reason, request_id, -1);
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
 * answered with a status about request request_id and command command_id. */
static void reject_cmd(imoabc_plannerd_t *d, const char *channel, int32_t code, const char *why,
                       int64_t request_id, int64_t command_id)
{
    imoabc_pd_intake_refused(&d->in);
    imoabc_pd_log(&d->log, 1, "rejected a message on %s (code %d): %s", channel, (int)code, why);
    publish_status_cmd(d, IMOABC_PLANNER_STATUS_T_EVENT_REJECTED, code, channel, why, request_id,
                       command_id);
}

static void reject_about(imoabc_plannerd_t *d, const char *channel, int32_t code,
                         const char *why, int64_t request_id)
{
    reject_cmd(d, channel, code, why, request_id, -1);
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
        d->state = IMOABC_PLANNER_STATUS_T_STATE_FAILED;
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
        if (!d->plan.planning) {
            d->replan_due = 1;
            d->replan_why = "robot off its path: replanning from where it is";
            d->replan_about = d->o.ch_state;
        }
        imoabc_pd_log(&d->log, 0, "robot %.3f m off the path of request %lld (more than %g): %s",
                      off_path_m, (long long)d->req.request_id, d->o.max_off_path_m,
                      d->plan.planning ? "stopped until the plan running is done" : "replanning");
        break;
    case IMOABC_PD_TICK_GOAL:
        d->goal_active = 0;
        d->state = IMOABC_PLANNER_STATUS_T_STATE_GOAL_REACHED;
        imoabc_pd_log(&d->log, 0, "goal of request %lld reached", (long long)d->req.request_id);
        publish_status(d, IMOABC_PLANNER_STATUS_T_EVENT_GOAL_REACHED, 0, "", "goal reached");
        break;
    default: break;
    }
}

/* ------------------------------------------------------------ planning */

static void fail_request(imoabc_plannerd_t *d, const imoabc_plan_request_t *r, int replan,
                         int32_t code, int8_t set_status, const char *why)
{
    imoabc_pd_intake_refused(&d->in);
    d->state = IMOABC_PLANNER_STATUS_T_STATE_FAILED;
    d->goal_active = 0;
    stop_following(d);
    imoabc_pd_log(&d->log, 0, "request %lld: %s", (long long)r->request_id, why);
    publish_status(d, IMOABC_PLANNER_STATUS_T_EVENT_REJECTED, code, d->o.ch_request, why);
    imoabc_pd_plan_publish_empty(&d->plan, r, set_status, replan);
}

/* A plan that cannot start. A new request is refused before it takes the
 * robot over, exactly as one that fails its checks on arrival (the gate):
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
    imoabc_pd_plan_publish_empty(&d->plan, r, IMOABC_PARETO_SET_T_STATUS_ERROR, 0);
}

/* Where the plan for r starts: the robot's pose for a replan or for a
 * request that asks for it (a replan without a fresh pose falls back to
 * the request's start). 0, after refuse_plan, when start_from_robot has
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

/* Between two planner steps: the robot is driven, heartbeats go out. */
static void plan_drive(void *user, int64_t now)
{
    control_tick((imoabc_plannerd_t *)user, now);
}

static void plan_beat(void *user, int64_t now)
{
    heartbeat_tick((imoabc_plannerd_t *)user, now);
}

/* After a plan that found paths: follow the result's path follow (-1:
 * none), or stop the robot and settle. */
static void follow_or_settle(imoabc_plannerd_t *d, int32_t follow)
{
    int ok = 0;

    if (follow >= 0 && d->plan.curves_sent) {
        /* The member's curve, what the robot drives without stopping but
         * at kept corners; its polyline if the tracker cannot hold it. */
        ok = imoabc_pd_follow_curve(&d->follow, &d->plan.sent_curves[follow],
                                    &d->plan.res.paths[follow], imoabc_lcm_mono_us());
        if (ok == 2) {
            imoabc_pd_log(&d->log, 0,
                          "path %d: its curve has %d samples, more than the tracker holds "
                          "(%d); following its polyline",
                          (int)follow, (int)d->plan.sent_curves[follow].count,
                          (int)IMOABC_TRACKER_MAX_SAMPLES);
        }
    } else if (follow >= 0) {
        ok = imoabc_pd_follow_path(&d->follow, &d->plan.res.paths[follow], imoabc_lcm_mono_us());
    }
    if (ok) {
        /* The request's heading holds for whatever path serves it. */
        imoabc_pd_follow_goal_heading(&d->follow, d->req.has_goal_theta == 1, d->req.goal_theta);
        d->state = IMOABC_PLANNER_STATUS_T_STATE_FOLLOWING;
        return;
    }
    stop_following(d);
    if (d->goal_active || d->state == IMOABC_PLANNER_STATUS_T_STATE_PLANNING) {
        d->state = IMOABC_PLANNER_STATUS_T_STATE_IDLE;
    }
    d->goal_active = 0;
}

/* Plan for request r (a new request, or a replan of the active one after a
 * new map or with the robot off its path) and publish the Pareto set;
 * start following the chosen path. */
static void run_plan(imoabc_plannerd_t *d, const imoabc_plan_request_t *r, int64_t recv_us,
                     int replan)
{
    const imoabc_pd_plan_hooks_t hooks = {plan_drive, plan_beat, d};
    const imoabc_result_t *res = &d->plan.res;
    imoabc_point_t start, goal;
    imoabc_status_t s;
    int32_t follow = -1, code;
    int hit_deadline = 0;
    int8_t set_status;
    int64_t deadline_us;
    double wall_ms;

    if (replan) {
        d->replan_due = 0;
    }
    if (d->estop) {
        char why[128];
        snprintf(why, sizeof why, "emergency stop in force (command %lld): RELEASE it first",
                 (long long)d->estop_command_id);
        refuse_plan(d, r, replan, IMOABC_PLANNER_STATUS_T_CODE_ESTOP, why);
        return;
    }
    if (!d->plan.have_map) {
        refuse_plan(d, r, replan, IMOABC_PLANNER_STATUS_T_CODE_NO_MAP,
                    "no valid map received yet");
        return;
    }
    goal.x = r->goal_x;
    goal.y = r->goal_y;
    if (!plan_start(d, r, replan, &start)) {
        return;
    }
    code = imoabc_pd_plan_begin(&d->plan, r, replan, start, goal);
    if (code != 0) {
        refuse_plan(d, r, replan, code, d->plan.why);
        return;
    }
    /* The plan starts: the request takes the robot over (PLAN_STARTED
     * below tells the sender of the one it supersedes). One that only
     * plans stops any path being followed. */
    d->req = *r;
    d->goal_active = 1;
    d->paused = 0; /* a goal a STOP held is superseded */
    d->replan_due = 0;
    if (!replan && r->follow == IMOABC_PLAN_REQUEST_T_FOLLOW_NONE) {
        stop_following(d);
    }
    deadline_us = imoabc_pd_plan_deadline_us(&d->plan, r, replan, recv_us);
    d->state = IMOABC_PLANNER_STATUS_T_STATE_PLANNING;
    publish_status(d, IMOABC_PLANNER_STATUS_T_EVENT_PLAN_STARTED, 0, d->o.ch_request,
                   replan ? "replanning" : "planning");
    s = imoabc_pd_plan_run(&d->plan, deadline_us, &hooks, &hit_deadline);
    code = imoabc_pd_plan_result(&d->plan, s);
    if (code != 0) {
        fail_request(d, r, replan, code, IMOABC_PARETO_SET_T_STATUS_ERROR, d->plan.why);
        return;
    }
    d->plans++;
    if (replan) {
        d->replans++;
    }
    if (res->count > 0) {
        /* An index means a path of the set it was chosen from; a replan's
         * set is another, so the replan follows its knee instead. */
        follow = replan && r->follow == IMOABC_PLAN_REQUEST_T_FOLLOW_INDEX
                     ? imoabc_lcm_choose_path(res, IMOABC_PLAN_REQUEST_T_FOLLOW_KNEE, 0)
                     : imoabc_lcm_choose_path(res, r->follow, r->follow_index);
    }
    /* While a replan ran, the old path may have ended (goal reached) or the
     * robot reported a collision: then there is nothing left to follow. */
    if (replan && !d->goal_active) {
        follow = -1;
    }
    set_status = res->count == 0 ? IMOABC_PARETO_SET_T_STATUS_NO_PATH
                 : hit_deadline  ? IMOABC_PARETO_SET_T_STATUS_DEADLINE
                                 : IMOABC_PARETO_SET_T_STATUS_DONE;
    wall_ms = imoabc_pd_plan_publish_set(&d->plan, r, replan, set_status, follow, recv_us);

    if (res->count == 0) {
        d->goal_active = 0;
        d->state = IMOABC_PLANNER_STATUS_T_STATE_FAILED;
        stop_following(d);
        imoabc_pd_log(&d->log, 0, "request %lld: no path found", (long long)r->request_id);
        publish_status(d, IMOABC_PLANNER_STATUS_T_EVENT_PLAN_DONE,
                       IMOABC_PLANNER_STATUS_T_CODE_NO_PATH, d->o.ch_request, "no path found");
        return;
    }
    imoabc_pd_log(&d->log, 0,
                  "request %lld%s: %d paths, knee %d, Hv %.4f, %d iterations, %.1f ms%s%s",
                  (long long)r->request_id, replan ? " (replan)" : "", (int)res->count,
                  (int)res->knee, res->hypervolume, (int)res->iterations, wall_ms,
                  hit_deadline ? ", deadline" : "", imoabc_pd_plan_curve_note(&d->plan));
    follow_or_settle(d, follow);
    publish_status(d, IMOABC_PLANNER_STATUS_T_EVENT_PLAN_DONE, 0, d->o.ch_request,
                   hit_deadline ? "planned (deadline)" : "planned");
}

/* ------------------------------------------------------------ receiving */

/* A map that passed the gate: loaded unless it is the one in force; with
 * a goal active, the goal is planned again on it. */
static void on_map(imoabc_plannerd_t *d, const char *ch, const imoabc_occupancy_map_t *m)
{
    imoabc_lcm_verdict_t v;
    int loaded = imoabc_pd_plan_map(&d->plan, m, &v);

    if (loaded < 0) {
        reject_about(d, ch, v.code, v.err.reason, d->req.request_id);
        return;
    }
    if (loaded == 0) {
        return;
    }
    if (imoabc_pd_follow_set_unit(&d->follow, d->plan.unit_m) != 0) {
        imoabc_pd_log(&d->log, 0, "the tracker refused %g m a map unit", d->plan.unit_m);
    }
    imoabc_pd_log(&d->log, 0,
                  "map %lld accepted: %d x %d cells at %g, %d blocked; 1 unit = %g m%s, robot "
                  "radius %g units",
                  (long long)m->map_id, (int)m->width, (int)m->height, m->resolution,
                  (int)d->plan.grid.blocked_count, d->plan.unit_m,
                  m->unit_m > 0.0 ? " (the map's)" : "", d->plan.radius);
    /* An obstacle moved onto the way ahead: the robot must not drive on
     * into it while the replan runs (up to --replan-deadline-ms, with
     * control ticks between its steps). It brakes within its wheels'
     * limits, and the replan's path takes over from there. */
    if (d->goal_active && imoabc_pd_follow_blocked_ahead(&d->follow, &d->plan.grid)) {
        imoabc_pd_log(&d->log, 0, "map %lld blocks the path ahead: braking until the replan "
                      "gives a new one", (long long)m->map_id);
        stop_following(d);
    }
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
    int64_t about = msg->about == IMOABC_PD_ABOUT_SENDER    ? msg->u.request.request_id
                    : msg->about == IMOABC_PD_ABOUT_COMMAND ? msg->u.command.request_id
                    : msg->about == IMOABC_PD_ABOUT_NOBODY  ? -1
                                                             : d->req.request_id;
    int64_t command = msg->about == IMOABC_PD_ABOUT_COMMAND ? msg->u.command.command_id : -1;

    reject_cmd(d, ch, msg->verdict.code, msg->verdict.err.reason, about, command);
    if (msg->about == IMOABC_PD_ABOUT_SENDER) {
        imoabc_pd_plan_publish_empty(&d->plan, &msg->u.request, IMOABC_PARETO_SET_T_STATUS_ERROR,
                                     0);
    }
}

/* Parameters in force from now on (imoabc_pd_plan_set_params), answered
 * on the status channel either way; a changed world replans a goal in
 * force, as a new map does. */
static void apply_params(imoabc_plannerd_t *d, const imoabc_planner_params_t *m)
{
    imoabc_lcm_verdict_t v;
    char what[192], why[256];
    int changed;

    imoabc_error_reset(&v.err, NULL);
    changed = imoabc_pd_plan_set_params(&d->plan, m, &v, what, sizeof what);
    if (changed < 0) {
        reject_about(d, d->o.ch_params, v.code, v.err.reason, d->req.request_id);
        return;
    }
    snprintf(why, sizeof why, "params %lld applied: %s", (long long)m->params_id, what);
    imoabc_pd_log(&d->log, 0, "%s", why);
    if (changed && d->goal_active) {
        d->replan_due = 1;
        d->replan_why = "new parameters while a goal is active: replanning";
        d->replan_about = d->o.ch_params;
    }
    publish_status(d, IMOABC_PLANNER_STATUS_T_EVENT_PARAMS, 0, d->o.ch_params, why);
}

/* Parameters that passed the gate: applied now, or, should a plan be
 * running (a message handled between its steps), as soon as it ends; a
 * newer message waiting replaces an older one, which is answered. */
static void on_params(imoabc_plannerd_t *d, const imoabc_planner_params_t *m)
{
    if (!d->plan.planning) {
        apply_params(d, m);
        return;
    }
    if (d->pend_params_valid) {
        char why[96];
        snprintf(why, sizeof why, "params %lld superseded by params %lld before they applied",
                 (long long)d->pend_params.params_id, (long long)m->params_id);
        reject_about(d, d->o.ch_params, IMOABC_PLANNER_STATUS_T_CODE_SUPERSEDED, why,
                     d->req.request_id);
    }
    d->pend_params = *m;
    d->pend_params_valid = 1;
}

/* A request that passed the gate waits for the next service pass; one
 * waiting already is answered as superseded (its own id, its one empty
 * set), unplanned: only the newest matters. The same id sent again
 * replaces its copy without a word: it is still answered once. */
static void on_request(imoabc_plannerd_t *d, const imoabc_plan_request_t *r)
{
    if (d->pend_valid && d->pend.request_id != r->request_id) {
        char why[96];
        snprintf(why, sizeof why, "superseded by request %lld before it was planned",
                 (long long)r->request_id);
        d->superseded++;
        reject_about(d, d->o.ch_request, IMOABC_PLANNER_STATUS_T_CODE_SUPERSEDED, why,
                     d->pend.request_id);
        imoabc_pd_plan_publish_empty(&d->plan, &d->pend, IMOABC_PARETO_SET_T_STATUS_ERROR, 0);
    }
    d->pend = *r;
    d->pend_valid = 1;
    d->pend_recv_us = imoabc_lcm_mono_us();
}

/* ------------------------------------------------------------ commands */

/* Whether command c names request id (>= 0): its own id, or -1, whatever
 * is in force. */
static int names(const imoabc_robot_command_t *c, int64_t id)
{
    return id >= 0 && (c->request_id == -1 || c->request_id == id);
}

/* The goal in force: the active one, or the one a STOP holds; -1 none. */
static int64_t in_force(const imoabc_plannerd_t *d)
{
    return d->goal_active || d->paused ? d->req.request_id : -1;
}

/* What the wheels do now, for an acknowledgement. */
static const char *wheels_now(const imoabc_plannerd_t *d)
{
    return imoabc_pd_follow_driving(&d->follow) ? "braking to rest"
                                                 : "no wheel command goes out";
}

/* Acknowledge command c (EVENT_COMMAND about request about, on the
 * command channel) with what was done. A command carried out is
 * remembered, so that a repeat under its id (a sender resending until it
 * hears the acknowledgement) is acknowledged again but not carried out
 * again; repeat 1 says it is one. */
static void ack_command(imoabc_plannerd_t *d, const imoabc_robot_command_t *c, int64_t about,
                        const char *what, int repeat)
{
    char why[256];

    snprintf(why, sizeof why, "%s (command %lld): %s%s", imoabc_lcm_command_name(c->command),
             (long long)c->command_id, repeat ? "repeated, carried out once already: " : "",
             what);
    if (!repeat) {
        d->commands++;
        d->done_cmd[d->done_next].id = c->command_id;
        d->done_cmd[d->done_next].command = c->command;
        d->done_cmd[d->done_next].about = about;
        d->done_next = (d->done_next + 1) % IMOABC_PD_CMD_MEMORY;
    }
    /* Rate-limited as rejections are (a flood of commands must not drown
     * the log), but for an emergency stop. */
    imoabc_pd_log(&d->log, c->command != IMOABC_ROBOT_COMMAND_T_ESTOP, "%s", why);
    publish_status_cmd(d, IMOABC_PLANNER_STATUS_T_EVENT_COMMAND, 0, d->o.ch_command, why, about,
                       c->command_id);
}

static void refuse_command(imoabc_plannerd_t *d, const imoabc_robot_command_t *c, int32_t code,
                           const char *why)
{
    reject_cmd(d, d->o.ch_command, code, why, c->request_id, c->command_id);
}

/* A command that names a request: the goal in force or one waiting to be
 * planned, else it is refused (CODE_NOT_ACTIVE) and nothing changes. 1
 * when c may go on. */
static int target_known(imoabc_plannerd_t *d, const imoabc_robot_command_t *c)
{
    int64_t now_id = in_force(d);
    char why[200];

    if (c->request_id == -1 || c->request_id == now_id ||
        (d->pend_valid && d->pend.request_id == c->request_id)) {
        return 1;
    }
    if (now_id >= 0) {
        snprintf(why, sizeof why, "request %lld is not in force (request %lld is); nothing done",
                 (long long)c->request_id, (long long)now_id);
    } else {
        snprintf(why, sizeof why, "request %lld is not in force (no goal is); nothing done",
                 (long long)c->request_id);
    }
    refuse_command(d, c, IMOABC_PLANNER_STATUS_T_CODE_NOT_ACTIVE, why);
    return 0;
}

/* A request waiting to be planned that c names is never planned: it is
 * answered with CODE_CANCELLED and its one empty set (a stop must not be
 * undone by a request sent before it). Its id, or -1 when none waited. */
static int64_t cancel_waiting(imoabc_plannerd_t *d, const imoabc_robot_command_t *c, int any)
{
    char why[128];
    int64_t id;

    if (!d->pend_valid || !(any || names(c, d->pend.request_id))) {
        return -1;
    }
    id = d->pend.request_id;
    d->pend_valid = 0;
    snprintf(why, sizeof why, "cancelled by command %lld (%s) before it was planned",
             (long long)c->command_id, imoabc_lcm_command_name(c->command));
    reject_cmd(d, d->o.ch_request, IMOABC_PLANNER_STATUS_T_CODE_CANCELLED, why, id,
               c->command_id);
    imoabc_pd_plan_publish_empty(&d->plan, &d->pend, IMOABC_PARETO_SET_T_STATUS_ERROR, 0);
    return id;
}

/* CANCEL: the goal in force (and a request waiting) dropped, the robot
 * braked to rest within its acceleration limit (or the command's gentler
 * one); nothing replans it. */
static void cmd_cancel(imoabc_plannerd_t *d, const imoabc_robot_command_t *c)
{
    int64_t goal = in_force(d), waiting;
    char what[200];

    if (!target_known(d, c)) {
        return;
    }
    waiting = cancel_waiting(d, c, 0);
    if (names(c, goal)) {
        d->goal_active = 0;
        d->paused = 0;
        d->replan_due = 0;
        imoabc_pd_follow_stop_at(&d->follow, c->max_wheel_decel, imoabc_lcm_mono_us());
        if (!d->estop) {
            d->state = IMOABC_PLANNER_STATUS_T_STATE_IDLE;
        }
        snprintf(what, sizeof what, "request %lld cancelled; %s", (long long)goal,
                 wheels_now(d));
        ack_command(d, c, goal, what, 0);
    } else if (waiting >= 0) {
        snprintf(what, sizeof what, "request %lld cancelled before it was planned; %s",
                 (long long)waiting, wheels_now(d));
        ack_command(d, c, waiting, what, 0);
    } else {
        snprintf(what, sizeof what, "no goal to cancel; %s", wheels_now(d));
        ack_command(d, c, -1, what, 0);
    }
}

/* STOP: the active goal held, the robot braked to rest and kept there
 * until RESUME (or a new request); a request waiting is dropped. */
static void cmd_stop(imoabc_plannerd_t *d, const imoabc_robot_command_t *c)
{
    int64_t waiting;
    char what[200];

    if (!target_known(d, c)) {
        return;
    }
    waiting = cancel_waiting(d, c, 0);
    if (d->goal_active && names(c, d->req.request_id)) {
        d->goal_active = 0;
        d->paused = 1;
        d->replan_due = 0;
        imoabc_pd_follow_stop_at(&d->follow, c->max_wheel_decel, imoabc_lcm_mono_us());
        d->state = IMOABC_PLANNER_STATUS_T_STATE_STOPPED;
        snprintf(what, sizeof what, "request %lld stopped: %s, held until RESUME",
                 (long long)d->req.request_id, wheels_now(d));
        ack_command(d, c, d->req.request_id, what, 0);
    } else if (d->paused && names(c, d->req.request_id)) {
        snprintf(what, sizeof what, "request %lld is stopped already; %s",
                 (long long)d->req.request_id, wheels_now(d));
        ack_command(d, c, d->req.request_id, what, 0);
    } else if (waiting >= 0) {
        snprintf(what, sizeof what, "request %lld cancelled before it was planned; %s",
                 (long long)waiting, wheels_now(d));
        ack_command(d, c, waiting, what, 0);
    } else {
        snprintf(what, sizeof what, "no goal to stop; %s", wheels_now(d));
        ack_command(d, c, -1, what, 0);
    }
}

/* RESUME: the goal a STOP holds goes on, planned again from where the
 * robot is (it braked along its path, and the world may have changed). */
static void cmd_resume(imoabc_plannerd_t *d, const imoabc_robot_command_t *c)
{
    char why[200];

    if (d->estop) {
        snprintf(why, sizeof why, "emergency stop in force (command %lld): RELEASE it, then "
                                  "send a new goal", (long long)d->estop_command_id);
        refuse_command(d, c, IMOABC_PLANNER_STATUS_T_CODE_ESTOP, why);
        return;
    }
    if (!d->paused) {
        refuse_command(d, c, IMOABC_PLANNER_STATUS_T_CODE_NOT_ACTIVE,
                       "no stopped goal to resume; nothing done");
        return;
    }
    if (c->request_id != -1 && c->request_id != d->req.request_id) {
        snprintf(why, sizeof why, "request %lld is not the stopped goal (request %lld is); "
                                  "nothing done",
                 (long long)c->request_id, (long long)d->req.request_id);
        refuse_command(d, c, IMOABC_PLANNER_STATUS_T_CODE_NOT_ACTIVE, why);
        return;
    }
    d->paused = 0;
    d->goal_active = 1;
    d->replan_due = 1;
    d->replan_why = "resumed: replanning from where the robot is";
    d->replan_about = d->o.ch_command;
    d->state = IMOABC_PLANNER_STATUS_T_STATE_PLANNING;
    snprintf(why, sizeof why, "request %lld resumed: replanning from where the robot is",
             (long long)d->req.request_id);
    ack_command(d, c, d->req.request_id, why, 0);
}

/* ESTOP: whatever its other fields say. A robot being driven gets a zero
 * command at once (its own emergency stop, which the simulator obeys,
 * stops it at once too), then no command until RELEASE; the goal and any
 * request waiting are dropped, and no request is planned meanwhile. */
static void cmd_estop(imoabc_plannerd_t *d, const imoabc_robot_command_t *c)
{
    int64_t goal = in_force(d), waiting;
    int drove = imoabc_pd_follow_driving(&d->follow), was = d->estop;
    char what[200];

    if (drove) {
        imoabc_pd_follow_halt(&d->follow, d->req.request_id);
    }
    waiting = cancel_waiting(d, c, 1);
    d->goal_active = 0;
    d->paused = 0;
    d->replan_due = 0;
    d->estop = 1;
    d->estop_command_id = c->command_id;
    d->state = IMOABC_PLANNER_STATUS_T_STATE_ESTOP;
    if (goal >= 0) {
        snprintf(what, sizeof what, "%s; request %lld dropped; no wheel command until RELEASE",
                 drove ? "wheels commanded to zero at once" : "the robot was not driven",
                 (long long)goal);
    } else if (waiting >= 0) {
        snprintf(what, sizeof what, "request %lld cancelled before it was planned; %s; no wheel "
                                    "command until RELEASE",
                 (long long)waiting,
                 drove ? "wheels commanded to zero at once" : "the robot was not driven");
    } else {
        snprintf(what, sizeof what, "%s%s; no wheel command until RELEASE",
                 was ? "in force already; " : "",
                 drove ? "wheels commanded to zero at once" : "no goal");
    }
    ack_command(d, c, goal >= 0 ? goal : waiting, what, 0);
}

/* RELEASE: the emergency stop ends; nothing moves until a new goal. */
static void cmd_release(imoabc_plannerd_t *d, const imoabc_robot_command_t *c)
{
    if (!d->estop) {
        ack_command(d, c, -1, "no emergency stop in force", 0);
        return;
    }
    d->estop = 0;
    d->state = IMOABC_PLANNER_STATUS_T_STATE_IDLE;
    ack_command(d, c, -1, "emergency stop released; the robot stays at rest until a new goal", 0);
}

/* A command that passed the gate. */
static void on_command(imoabc_plannerd_t *d, const imoabc_robot_command_t *c)
{
    int k;

    for (k = 0; c->command != IMOABC_ROBOT_COMMAND_T_ESTOP && k < IMOABC_PD_CMD_MEMORY; ++k) {
        if (d->done_cmd[k].command == c->command && d->done_cmd[k].id == c->command_id) {
            ack_command(d, c, d->done_cmd[k].about, "nothing done again", 1);
            return;
        }
    }
    switch (c->command) {
    case IMOABC_ROBOT_COMMAND_T_CANCEL: cmd_cancel(d, c); break;
    case IMOABC_ROBOT_COMMAND_T_STOP: cmd_stop(d, c); break;
    case IMOABC_ROBOT_COMMAND_T_RESUME: cmd_resume(d, c); break;
    case IMOABC_ROBOT_COMMAND_T_ESTOP: cmd_estop(d, c); break;
    default: cmd_release(d, c); break; /* the gate let nothing else through */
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
    case IMOABC_PD_MSG_REQUEST: on_request(d, &msg.u.request); break;
    case IMOABC_PD_MSG_PARAMS: on_params(d, &msg.u.params); break;
    case IMOABC_PD_MSG_STATE:
        imoabc_pd_follow_state(&d->follow, &msg.u.state, imoabc_lcm_mono_us());
        break;
    case IMOABC_PD_MSG_COMMAND: on_command(d, &msg.u.command); break;
    case IMOABC_PD_MSG_REFUSED: on_refused(d, channel, &msg); break;
    default: break;
    }
    imoabc_pd_msg_release(&msg);
}

void imoabc_plannerd_note_reconnect(imoabc_plannerd_t *d, int32_t attempt)
{
    char why[64];
    if (d == NULL) {
        return;
    }
    snprintf(why, sizeof why, "LCM connection recreated (attempt %d)", (int)attempt);
    imoabc_pd_follow_link_gap(&d->follow, imoabc_lcm_mono_us());
    imoabc_pd_log(&d->log, 0, "%s", why);
    publish_status(d, IMOABC_PLANNER_STATUS_T_EVENT_RECONNECTED, 0, "", why);
}

void imoabc_pd_engine_oversized(imoabc_plannerd_t *d, const char *channel, size_t len)
{
    imoabc_pd_msg_t msg;

    if (imoabc_pd_intake_gate(&d->in, channel, NULL, len, &msg) == IMOABC_PD_MSG_REFUSED) {
        on_refused(d, channel, &msg);
    }
    imoabc_pd_msg_release(&msg);
}

/* ------------------------------------------------------------ top loop */

/* Due work: the latest request, else a due replan (once the robot's place
 * is known), then the control tick and the heartbeat. */
static void do_work(imoabc_plannerd_t *d)
{
    int64_t now;

    if (d->pend_params_valid) {
        d->pend_params_valid = 0;
        apply_params(d, &d->pend_params);
    }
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
        for (i = 1; rc > 0 && i < DRAIN_MAX; i++) {
            if (i % HANDLE_BURST == 0) {
                now = imoabc_lcm_mono_us();
                control_tick(d, now);
                heartbeat_tick(d, now);
            }
            rc = imoabc_lcm_hub_handle(&d->hub, 0);
        }
        if (rc < 0) {
            return -1;
        }
    }
    do_work(d);
    return d->hub.broken ? -1 : 0;
}
