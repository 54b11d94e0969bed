/*
 * imoabc-goal - send a goal to imoabc-plannerd and watch it being reached.
 *
 * It waits until the robot reports its state (the request starts from the
 * robot's pose) and the daemon's status shows it holds a map, sends a
 * plan_request_t (resent only while the daemon
 * answers "no map yet"), prints the Pareto set it gets back, and then watches
 * the planner status and the robot state until the goal is reached, the
 * robot collides, the planner fails, or the timeout passes.
 *
 * Fitting the body (with --map, unless --no-fit): the planner plans for a
 * point and only keeps paths off blocked cells, so a path may pass closer
 * to an obstacle than half the robot's width. The first request then only
 * plans (FOLLOW_NONE); every path of the set is swept with the robot's
 * footprint (imoabc_collision_sweep, grown by --fit-margin-m for the
 * tracker's deviation), the requested one is kept if it fits, else the
 * fitting path nearest the ideal point (the knee rule, eq. 3.1), and a
 * second request with the same seed and the first one's start (not the
 * robot's pose at that moment) asks the daemon to follow that index. The
 * planner is deterministic for a seed, map and start, so without a deadline
 * the second set equals the first; the followed path is checked again all
 * the same.
 *
 * A lost LCM connection (the tcpq hub restarted) is made again, twice a
 * second, until the timeout; a request not answered yet is sent again.
 *
 * A command (--cancel, --stop, --resume, --estop, --release) is sent
 * instead of a goal (robot_command_t on --command-channel), again every
 * half second until the daemon answers under its id: an acknowledgement
 * (EVENT_COMMAND, exit 0) or a refusal (exit 3); no answer within the
 * timeout, 5 s by default, exits 4. Watching a goal, a command that ends it
 * (CANCEL, ESTOP) exits 6; a STOP is reported and the goal watched on
 * until a RESUME.
 *
 * Exit status: 0 goal reached, 2 collision, 3 planner failure, 4 timeout
 * (also when the connection, once lost, never came back), 5 superseded
 * (the daemon took up another client's request), 1 usage error or no LCM
 * connection at start. The demo (apps/lcm-demo.sh) and the integration
 * test rely on it.
 */
#include <errno.h>
#include <stdarg.h>
#include <math.h>
#include <signal.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include <lcm/lcm.h>

#include "imoabc/collision.h"
#include "imoabc/grid.h"
#include "imoabc/kinematics.h"
#include "imoabc/mapio.h"
#include "cli.h"
#include "goal_app.h"
#include "lcm/convert.h"
#include "lcm/wire.h"

#include "imoabc_pareto_set_t.h"
#include "imoabc_plan_request_t.h"
#include "imoabc_planner_status_t.h"
#include "imoabc_robot_command_t.h"
#include "imoabc_robot_state_t.h"

static volatile sig_atomic_t g_stop;

static void on_signal(int sig)
{
    (void)sig;
    g_stop = 1;
}

void say(const goal_t *g, const char *fmt, ...)
{
    va_list ap;

    /* The verdict is printed even when quiet. */
    if (g->o.quiet && strncmp(fmt, "REACHED", 7) != 0 && strncmp(fmt, "FAILED", 6) != 0 &&
        strncmp(fmt, "CANCELLED", 9) != 0 && strncmp(fmt, "ACKNOWLEDGED", 12) != 0) {
        return;
    }
    va_start(ap, fmt);
    fputs("imoabc-goal: ", stdout);
    vfprintf(stdout, fmt, ap);
    fputc('\n', stdout);
    fflush(stdout);
    va_end(ap);
}

static void on_state(const lcm_recv_buf_t *rbuf, const char *channel,
                     const imoabc_robot_state_t *m, void *user)
{
    goal_t *g = (goal_t *)user;

    (void)rbuf;
    (void)channel;
    if (!isfinite(m->x) || !isfinite(m->y) || !isfinite(m->theta)) {
        return;
    }
    if (g->have_state && g->sent) {
        g->driven += hypot(m->x - g->last_x, m->y - g->last_y);
    }
    g->last_x = m->x;
    g->last_y = m->y;
    g->rs = *m;
    g->have_state = 1;
    g->states++;
    if (m->collision && g->sent && !g->done) {
        g->done = 1;
        g->result = 2;
        say(g, "FAILED: the robot collided at (%.2f, %.2f, %.3f rad)", m->x, m->y, m->theta);
    }
}

/* In command mode: the daemon's answer to our command, under its id. */
static void on_command_answer(goal_t *g, const imoabc_planner_status_t *m)
{
    const char *why = m->reason != NULL ? m->reason : "";

    if (g->done || m->command_id != g->o.command_id) {
        return;
    }
    if (m->event == IMOABC_PLANNER_STATUS_T_EVENT_COMMAND) {
        g->done = 1;
        g->result = 0;
        say(g, "ACKNOWLEDGED: %s", why);
    } else if (m->event == IMOABC_PLANNER_STATUS_T_EVENT_REJECTED) {
        g->done = 1;
        g->result = 3;
        say(g, "FAILED: the planner refused command %lld: %s (code %d)",
            (long long)g->o.command_id, why, (int)m->code);
    }
}

/* Watching our goal: a command about it. 1 when m was one. */
static int on_goal_command(goal_t *g, const imoabc_planner_status_t *m)
{
    const char *why = m->reason != NULL ? m->reason : "";

    if (m->event == IMOABC_PLANNER_STATUS_T_EVENT_REJECTED &&
        m->code == IMOABC_PLANNER_STATUS_T_CODE_CANCELLED) {
        g->done = 1;
        g->result = 6;
        say(g, "CANCELLED: request %lld %s", (long long)m->request_id, why);
        return 1;
    }
    if (m->event != IMOABC_PLANNER_STATUS_T_EVENT_COMMAND) {
        return 0;
    }
    if (m->state == IMOABC_PLANNER_STATUS_T_STATE_STOPPED) {
        if (!g->stopped) {
            say(g, "stopped by a command: %s; waiting for a RESUME", why);
        }
        g->stopped = 1;
    } else if (m->state == IMOABC_PLANNER_STATUS_T_STATE_PLANNING ||
               m->state == IMOABC_PLANNER_STATUS_T_STATE_FOLLOWING) {
        if (g->stopped) {
            say(g, "resumed by a command: %s", why);
        }
        g->stopped = 0;
    } else {
        /* Idle, or an emergency stop: the goal is gone. */
        g->done = 1;
        g->result = 6;
        say(g, "CANCELLED: %s", why);
    }
    return 1;
}

static void on_status(const lcm_recv_buf_t *rbuf, const char *channel,
                      const imoabc_planner_status_t *m, void *user)
{
    goal_t *g = (goal_t *)user;

    (void)rbuf;
    (void)channel;
    if (g->o.command != 0) {
        on_command_answer(g, m);
        return;
    }
    if (m->map_id >= 0) {
        g->have_map = 1; /* the daemon holds a map: a request can be served */
    }
    /* The daemon refused a map and holds none: nothing will be planned
     * until a map it can use arrives. Said at once, with the daemon's
     * reason, once it has refused twice (the sender republishes; a map
     * replaced by a good one in between is no failure). */
    if (!g->have_map && !g->done && m->event == IMOABC_PLANNER_STATUS_T_EVENT_REJECTED &&
        m->channel != NULL && strcmp(m->channel, g->o.ch_request) != 0 &&
        strcmp(m->channel, g->o.ch_state) != 0) {
        g->map_refusals++;
        (void)snprintf(g->map_refused, sizeof g->map_refused, "%s",
                       m->reason != NULL ? m->reason : "");
        if (g->map_refusals >= 2) {
            g->done = 1;
            g->result = 3;
            say(g, "FAILED: the planner refused the map on %s: %s (code %d)", m->channel,
                g->map_refused, (int)m->code);
            return;
        }
    }
    /* A request rejected for want of a map may not carry its id yet. */
    if (g->sent && !g->done && m->event == IMOABC_PLANNER_STATUS_T_EVENT_REJECTED &&
        m->code == IMOABC_PLANNER_STATUS_T_CODE_NO_MAP &&
        (m->request_id == g->o.request_id || m->request_id == -1)) {
        g->no_map = 1; /* resend once the daemon has the map */
        return;
    }
    /* Another client's request took the robot over once ours was under
     * way: ours will never finish, so say so rather than wait it out. */
    if (g->sent && !g->done && g->acked && m->request_id != g->o.request_id &&
        m->request_id >= 0 && m->event == IMOABC_PLANNER_STATUS_T_EVENT_PLAN_STARTED) {
        g->done = 1;
        g->result = 5;
        say(g, "SUPERSEDED: the planner took up request %lld in place of ours (%lld)",
            (long long)m->request_id, (long long)g->o.request_id);
        return;
    }
    if (!g->sent || g->done || m->request_id != g->o.request_id) {
        return;
    }
    /* A newer request came before ours was planned: ours never will be. */
    if (m->event == IMOABC_PLANNER_STATUS_T_EVENT_REJECTED &&
        m->code == IMOABC_PLANNER_STATUS_T_CODE_SUPERSEDED) {
        g->done = 1;
        g->result = 5;
        say(g, "SUPERSEDED: %s", m->reason != NULL ? m->reason : "");
        return;
    }
    if (on_goal_command(g, m)) {
        return;
    }
    if (m->state == IMOABC_PLANNER_STATUS_T_STATE_GOAL_REACHED && (g->phase == 1 || !g->o.fit)) {
        g->done = 1;
        g->result = 0;
        return;
    }
    /* Failures are taken from rejection events only: a heartbeat may still
     * carry the state of an earlier attempt of this request. And only from
     * those about the request channel: the rejection of someone's bad map
     * or state message carries the active request's id too, and the
     * daemon goes on with our goal. (The robot's own collision is seen in
     * its state.) */
    if (m->event == IMOABC_PLANNER_STATUS_T_EVENT_REJECTED &&
        (m->channel == NULL || strcmp(m->channel, g->o.ch_request) == 0)) {
        g->done = 1;
        g->result = g->rs.collision ? 2 : 3;
        say(g, "FAILED: the planner refused request %lld: %s (code %d)",
            (long long)m->request_id, m->reason != NULL ? m->reason : "", (int)m->code);
        return;
    }
    if (!g->acked) {
        g->acked = 1;
    }
}

static void on_pareto(const lcm_recv_buf_t *rbuf, const char *channel,
                      const imoabc_pareto_set_t *m, void *user)
{
    goal_t *g = (goal_t *)user;

    (void)rbuf;
    (void)channel;
    if (!g->sent || m->request_id != g->o.request_id) {
        return;
    }
    g->acked = 1;
    if (m->status == IMOABC_PARETO_SET_T_STATUS_ERROR) {
        return; /* the status message says why */
    }
    if (m->status == IMOABC_PARETO_SET_T_STATUS_NO_PATH || m->num_paths == 0) {
        g->done = 1;
        g->result = 3;
        say(g, "FAILED: the planner found no path for request %lld (%d iterations)",
            (long long)m->request_id, (int)m->iterations);
        return;
    }
    if (g->o.fit && g->phase == 0) {
        say(g, "Pareto set: %d paths, Hv %.4f, %d iterations in %.0f ms; checking which the "
               "body fits along", (int)m->num_paths, m->hypervolume, (int)m->iterations,
            m->wall_time_ms);
        g->chosen = m->num_paths > 0 ? choose_fitting(g, m) : -1;
        if (g->chosen < 0) {
            g->done = 1;
            g->result = 3;
            say(g, "FAILED: the body (%.3f x %.3f m, margin %.1f units) fits along none of the "
                   "%d paths", g->o.robot.body_length_m, g->o.robot.body_width_m,
                g->o.fit_margin_m / g->scale, (int)m->num_paths);
            return;
        }
        g->chosen_length = m->paths[g->chosen].length;
        /* The start the daemon planned from (the robot as it saw it): the
         * follow request must plan from the same point to get this set. */
        g->start_x = m->paths[0].x[0];
        g->start_y = m->paths[0].y[0];
        g->need_follow = 1;
        return;
    }
    if (g->o.fit && m->follow_index >= 0 && m->follow_index < m->num_paths &&
        fabs(m->paths[m->follow_index].length - g->chosen_length) > 1e-6) {
        imoabc_sweep_result_t r;
        if (!path_fits(g, &m->paths[m->follow_index], &r)) {
            /* Not the path checked, and one the body does not fit along:
             * stop the robot rather than let it drive there. */
            g->need_stop = 1;
            g->done = 1;
            g->result = 3;
            say(g, "FAILED: the daemon's second run differs and the body does not fit along "
                   "its path #%d; stopping the robot", (int)m->follow_index);
            return;
        }
    }
    if (m->follow_index >= 0 && m->follow_index < m->num_paths) {
        const imoabc_pareto_path_t *p = &m->paths[m->follow_index];
        say(g, "Pareto set%s: %d paths, Hv %.4f, %d iterations in %.0f ms; following #%d "
               "(length %.2f, safety %.2f, %d points)", m->replan ? " (replan)" : "",
            (int)m->num_paths, m->hypervolume, (int)m->iterations, m->wall_time_ms,
            (int)m->follow_index, p->length, p->safety, (int)p->num_points);
    } else {
        say(g, "Pareto set: %d paths, nothing to follow (status %d)", (int)m->num_paths,
            (int)m->status);
    }
}

/* The generated decoders trust the counts inside a message (src/lcm/wire.h):
 * a negative string length or a huge point count would make them read past
 * the buffer. So each payload is checked before it is decoded, as the
 * daemon does, and a malformed one is skipped with a note. Returns 1 when
 * the payload may be decoded. */
static int well_formed(goal_t *g, imoabc_wire_type_t type, const lcm_recv_buf_t *rbuf,
                       const char *channel)
{
    imoabc_error_t why;

    if (imoabc_wire_check(type, rbuf->data, (size_t)rbuf->data_size, &why) == IMOABC_OK) {
        return 1;
    }
    if (g->malformed++ < 3) { /* a flood must not drown the log */
        say(g, "ignored a malformed %s on %s: %s", imoabc_wire_type_name(type), channel,
            why.reason);
    }
    return 0;
}

static void on_state_raw(const lcm_recv_buf_t *rbuf, const char *channel, void *user)
{
    imoabc_robot_state_t m;

    if (well_formed((goal_t *)user, IMOABC_WIRE_ROBOT_STATE, rbuf, channel) &&
        imoabc_robot_state_t_decode(rbuf->data, 0, (int)rbuf->data_size, &m) >= 0) {
        on_state(rbuf, channel, &m, user);
        imoabc_robot_state_t_decode_cleanup(&m);
    }
}

static void on_status_raw(const lcm_recv_buf_t *rbuf, const char *channel, void *user)
{
    imoabc_planner_status_t m;

    if (well_formed((goal_t *)user, IMOABC_WIRE_PLANNER_STATUS, rbuf, channel) &&
        imoabc_planner_status_t_decode(rbuf->data, 0, (int)rbuf->data_size, &m) >= 0) {
        on_status(rbuf, channel, &m, user);
        imoabc_planner_status_t_decode_cleanup(&m);
    }
}

static void on_pareto_raw(const lcm_recv_buf_t *rbuf, const char *channel, void *user)
{
    imoabc_pareto_set_t m;

    if (well_formed((goal_t *)user, IMOABC_WIRE_PARETO_SET, rbuf, channel) &&
        imoabc_pareto_set_t_decode(rbuf->data, 0, (int)rbuf->data_size, &m) >= 0) {
        on_pareto(rbuf, channel, &m, user);
        imoabc_pareto_set_t_decode_cleanup(&m);
    }
}

static int send_request(goal_t *g, lcm_t *lc)
{
    imoabc_plan_request_t r;

    memset(&r, 0, sizeof r);
    r.utime = imoabc_cli_utime_now();
    r.request_id = g->o.request_id;
    if (g->o.fit && g->phase == 1) {
        /* The second run plans from the first run's start, not from where
         * the robot is now: the robot may have moved since (the first
         * request stopped any path it was on, and it brakes), and only the
         * same start gives the same set, in which the index chosen is the
         * path whose fit was checked. */
        r.start_from_robot = 0;
        r.start_x = g->start_x;
        r.start_y = g->start_y;
        r.start_theta = g->start_theta;
    } else {
        r.start_from_robot = 1;
        r.start_x = g->rs.x;
        r.start_y = g->rs.y;
        r.start_theta = g->rs.theta;
        g->start_x = g->rs.x;
        g->start_y = g->rs.y;
        g->start_theta = g->rs.theta;
    }
    r.goal_x = g->o.goal_x;
    r.goal_y = g->o.goal_y;
    r.has_goal_theta = (int8_t)(g->o.has_goal_theta > 0);
    r.goal_theta = g->o.goal_theta;
    r.max_iterations = g->o.iterations;
    r.deadline_ms = g->o.deadline_ms;
    r.seed = g->o.seed;
    if (g->o.fit && g->phase == 0) {
        r.follow = IMOABC_PLAN_REQUEST_T_FOLLOW_NONE;
    } else if (g->o.fit) {
        r.follow = IMOABC_PLAN_REQUEST_T_FOLLOW_INDEX;
        r.follow_index = g->chosen;
    } else {
        r.follow = g->o.follow;
        r.follow_index = g->o.follow_index;
    }
    g->sent = 1;
    g->sent_t = imoabc_cli_mono_s();
    g->no_map = 0;
    return imoabc_plan_request_t_publish(lc, g->o.ch_request, &r);
}

/* Stop the robot: a request that only plans (FOLLOW_NONE) stops the path
 * being followed as soon as its plan starts; one iteration suffices. */
static int send_stop(goal_t *g, lcm_t *lc)
{
    imoabc_plan_request_t r;

    memset(&r, 0, sizeof r);
    r.utime = imoabc_cli_utime_now();
    r.request_id = g->o.request_id + 1;
    r.start_from_robot = 1;
    r.start_x = g->rs.x;
    r.start_y = g->rs.y;
    r.start_theta = g->rs.theta;
    r.goal_x = g->o.goal_x;
    r.goal_y = g->o.goal_y;
    r.max_iterations = 1;
    r.seed = g->o.seed;
    r.follow = IMOABC_PLAN_REQUEST_T_FOLLOW_NONE;
    return imoabc_plan_request_t_publish(lc, g->o.ch_request, &r);
}

static int send_command(goal_t *g, lcm_t *lc)
{
    imoabc_robot_command_t c;

    memset(&c, 0, sizeof c);
    c.utime = imoabc_cli_utime_now();
    c.command_id = g->o.command_id;
    c.command = g->o.command;
    c.request_id = g->o.request_id;
    c.max_wheel_decel = g->o.max_wheel_decel;
    return imoabc_robot_command_t_publish(lc, g->o.ch_command, &c);
}

/* The connection to the bus and the three subscriptions on it. */
typedef struct {
    lcm_t *lc;
    lcm_subscription_t *state, *status, *pareto;
} goal_link_t;

static void link_close(goal_link_t *k)
{
    if (k->lc != NULL) {
        if (k->state != NULL) lcm_unsubscribe(k->lc, k->state);
        if (k->status != NULL) lcm_unsubscribe(k->lc, k->status);
        if (k->pareto != NULL) lcm_unsubscribe(k->lc, k->pareto);
        lcm_destroy(k->lc);
    }
    memset(k, 0, sizeof *k);
}

/* Connect and subscribe: 0, or -1 with nothing left open. With tcpq and no
 * hub, lcm_create succeeds but the fileno is -1: that counts as a failure. */
static int link_open(goal_link_t *k, goal_t *g)
{
    memset(k, 0, sizeof *k);
    k->lc = lcm_create(g->o.url);
    if (k->lc == NULL || lcm_get_fileno(k->lc) < 0) {
        link_close(k);
        return -1;
    }
    k->state = lcm_subscribe(k->lc, g->o.ch_state, on_state_raw, g);
    k->status = lcm_subscribe(k->lc, g->o.ch_status, on_status_raw, g);
    k->pareto = lcm_subscribe(k->lc, g->o.ch_pareto, on_pareto_raw, g);
    if (k->state == NULL || k->status == NULL || k->pareto == NULL) {
        link_close(k);
        return -1;
    }
    return 0;
}

/* Command mode: send the command, again every half second until the
 * daemon answers under its id (making the connection again when lost),
 * up to the timeout. The exit status. */
static int run_command(goal_t *g, goal_link_t *k)
{
    const char *name = imoabc_lcm_command_name(g->o.command);
    double t0 = imoabc_cli_mono_s(), next_send = t0, next_retry = t0;
    int sends = 0;

    g->result = 4;
    while (!g_stop && !g->done) {
        double now = imoabc_cli_mono_s();

        if (now - t0 > g->o.timeout_s) {
            say(g, "FAILED: no answer to %s (command %lld) on %s within %g s (%s)", name,
                (long long)g->o.command_id, g->o.ch_status, g->o.timeout_s,
                k->lc == NULL ? "the LCM connection was lost and not made again"
                : g->o.command == IMOABC_ROBOT_COMMAND_T_ESTOP ||
                        g->o.command == IMOABC_ROBOT_COMMAND_T_RELEASE
                    ? "is the planner running? the robot obeys ESTOP and RELEASE without it"
                    : "is the planner running?");
            break;
        }
        if (k->lc == NULL) {
            if (now < next_retry || link_open(k, g) != 0) {
                struct timespec ts = {0, 50000000L};
                next_retry = now >= next_retry ? now + 0.5 : next_retry;
                nanosleep(&ts, NULL);
                continue;
            }
            next_send = now;
        }
        if (now >= next_send) {
            if (send_command(g, k->lc) != 0) {
                link_close(k);
                next_retry = now + 0.1;
                continue;
            }
            if (sends++ == 0 && g->o.request_id >= 0) {
                say(g, "%s (command %lld) sent on %s, about request %lld", name,
                    (long long)g->o.command_id, g->o.ch_command, (long long)g->o.request_id);
            } else if (sends == 1) {
                say(g, "%s (command %lld) sent on %s, about whatever goal is in force", name,
                    (long long)g->o.command_id, g->o.ch_command);
            }
            next_send = now + 0.5;
        }
        if (lcm_get_fileno(k->lc) < 0 || lcm_handle_timeout(k->lc, 50) < 0) {
            link_close(k);
            next_retry = imoabc_cli_mono_s() + 0.1;
        }
    }
    return g->result;
}

int main(int argc, char **argv)
{
    goal_t g;
    goal_link_t k;
    double t0, dist, next_retry = 0.0;
    int resends = 0, lost = 0, lost_resends = 0;

    memset(&g, 0, sizeof g);
    {
        int code = parse_args(argc, argv, &g.o);
        if (code >= 0) {
            return code;
        }
    }
    g.scale = unit_scale(&g.o);
    if (g.o.fit && load_grid(&g) != 0) {
        free(g.grid_buf);
        return 1;
    }
    imoabc_cli_stop_signals(on_signal);

    if (link_open(&k, &g) != 0) {
        fprintf(stderr, "imoabc-goal: cannot connect LCM %s\n",
                g.o.url != NULL ? g.o.url : "(default)");
        free(g.grid_buf);
        return 1;
    }

    if (g.o.command != 0) {
        int rc = run_command(&g, &k);
        link_close(&k);
        free(g.grid_buf);
        return rc;
    }
    t0 = imoabc_cli_mono_s();
    g.result = 4;
    while (!g_stop && !g.done) {
        double now = imoabc_cli_mono_s();

        if (now - t0 > g.o.timeout_s) {
            say(&g, "FAILED: timeout after %.0f s (%s)", g.o.timeout_s,
                k.lc == NULL  ? "the LCM connection was lost and not made again"
                : !g.have_state ? "no robot state seen"
                : !g.have_map && g.map_refusals > 0 ? g.map_refused
                : !g.have_map ? "the planner never reported a map"
                : !g.acked    ? "the planner never answered"
                : g.stopped   ? "the goal was stopped by a command and not resumed"
                              : "the goal was not reached");
            break;
        }
        /* A tcpq client never reconnects by itself (the hub restarted, say):
         * make the connection again, twice a second, until the timeout. The
         * daemon keeps the goal across the gap, so watching goes on; a
         * request not answered yet may have been lost with the hub, so it
         * is sent again under its id (a newer copy replaces a queued one). */
        if (k.lc == NULL) {
            if (now < next_retry) {
                struct timespec ts = {0, 50000000L};
                nanosleep(&ts, NULL);
                continue;
            }
            next_retry = now + 0.5;
            if (link_open(&k, &g) != 0) {
                continue;
            }
            say(&g, "LCM connection made again (%d lost so far)", lost);
            lost_resends = 0;
            if (g.sent && !g.acked && !g.done) {
                g.sent_t = now - 1.0; /* send it again now, below */
            }
        }
        /* Unanswered after a reconnect: again each second (the daemon may
         * make its own connection later than we did, and a request
         * published before it did is lost), at most 10 times; the daemon
         * answers a resend under a known id once. */
        if (lost > 0 && g.sent && !g.acked && !g.done && !g.need_follow &&
            now - g.sent_t >= 1.0 && lost_resends < 10) {
            ++lost_resends;
            if (send_request(&g, k.lc) != 0) {
                ++lost;
                link_close(&k);
                continue;
            }
            say(&g, "request %lld sent again (no answer since the connection was lost)",
                (long long)g.o.request_id);
        }
        /* Send once the robot has reported (the request starts from it) and
         * the daemon has a map. */
        if (g.have_state && g.have_map &&
            (!g.sent || (g.no_map && now - g.sent_t > 0.5 && resends < 100))) {
            int first = !g.sent;
            if (g.sent) {
                ++resends;
            }
            if (send_request(&g, k.lc) != 0) {
                ++lost;
                say(&g, "publishing the request failed: LCM connection lost, reconnecting");
                link_close(&k);
                continue;
            }
            if (first) {
                say(&g, "request %lld: from the robot at (%.2f, %.2f) to (%.2f, %.2f)",
                    (long long)g.o.request_id, g.rs.x, g.rs.y, g.o.goal_x, g.o.goal_y);
            }
        }
        if (g.need_follow) {
            /* Phase 1: follow the chosen path, under a new request id. */
            g.need_follow = 0;
            g.phase = 1;
            g.o.request_id += 1;
            g.acked = 0;
            say(&g, "request %lld: follow path #%d", (long long)g.o.request_id, (int)g.chosen);
            if (send_request(&g, k.lc) != 0) {
                ++lost;
                say(&g, "publishing the request failed: LCM connection lost, reconnecting");
                link_close(&k);
                continue;
            }
        }
        if (lcm_get_fileno(k.lc) < 0 || lcm_handle_timeout(k.lc, 100) < 0) {
            ++lost;
            say(&g, "LCM connection lost: reconnecting");
            link_close(&k);
            next_retry = imoabc_cli_mono_s() + 0.1;
        }
    }
    if (g.need_stop && k.lc != NULL) {
        int n;
        if (send_stop(&g, k.lc) != 0) {
            fprintf(stderr, "imoabc-goal: publishing the stop request failed\n");
        }
        /* Keep the connection a moment: closed at once, the request may
         * never leave it. */
        for (n = 0; n < 5 && lcm_get_fileno(k.lc) >= 0 && lcm_handle_timeout(k.lc, 100) >= 0;
             ++n) {
        }
    } else if (g.need_stop) {
        fprintf(stderr, "imoabc-goal: no LCM connection to send the stop request on\n");
    }
    dist = hypot(g.rs.x - g.o.goal_x, g.rs.y - g.o.goal_y);
    if (g.done && g.result == 0) {
        /* The daemon turns to within 0.05 rad (the tracker's tolerance);
         * the wheels' braking may carry it a little further. */
        double heading_err = fabs(atan2(sin(g.rs.theta - g.o.goal_theta),
                                        cos(g.rs.theta - g.o.goal_theta)));
        if (dist > g.o.check_tol_m / g.scale) {
            say(&g, "FAILED: the planner reports the goal reached, but the robot is %.2f units "
                    "from it", dist);
            g.result = 3;
        } else if (g.o.has_goal_theta && heading_err > 0.1) {
            say(&g, "FAILED: the planner reports the goal reached, but the robot faces %.3f rad, "
                    "%.3f rad from the goal heading %.3f (more than 0.1)",
                g.rs.theta, heading_err, g.o.goal_theta);
            g.result = 3;
        } else {
            say(&g, "REACHED the goal in %.1f s: robot at (%.2f, %.2f), %.2f units from the "
                    "goal, drove %.1f units, no collision", imoabc_cli_mono_s() - g.sent_t, g.rs.x, g.rs.y,
                dist, g.driven);
        }
    }
    link_close(&k);
    free(g.grid_buf);
    return g.result;
}
