/*
 * imoabc-sim - kinematic simulator of the differential-drive robot (paper
 * 2.1) over LCM.
 *
 * It loads a map (any format mapio reads), publishes it once at start and
 * then periodically (so late joiners get it), receives wheel speeds,
 * integrates the model at a fixed step with the exact arc solution, checks
 * the box footprint against the blocked cells with libccd on every step,
 * stops the robot for good on a collision, and publishes the robot state at
 * a fixed rate, with the wheel speeds it executed (w1, w2). docs/robot.md
 * describes the model, units and rules.
 *
 * Emergency stop (robot_command_t on --command-channel): an ESTOP sets both
 * wheels to zero in the same instant, whatever the acceleration limit, a
 * state saying so goes out at once, and every wheel command is ignored
 * until a RELEASE; after the RELEASE the wheels stay at zero until the next
 * wheel command. The other commands (CANCEL, STOP, RESUME) are the
 * planner daemon's and are ignored here.
 *
 * Commands it will not execute as given:
 *   NaN or infinite wheel speeds   rejected (the previous command stays), logged
 *   beyond max_wheel_speed         both wheels scaled down alike (curvature
 *                                  kept), logged
 *   faster changes than the motors' acceleration: followed at the limit
 *   no command for --wheel-timeout seconds: the wheels are commanded to zero
 *
 * Other robots on the same hub (--other-robots P1,P2: their channel
 * prefixes) are obstacles too: it subscribes to each one's robot state
 * (P + IMOABC_ROBOT_STATE) and, on every step, checks this robot's body
 * against the body each of them had at its latest state, taken to be the
 * same box as this robot's (--body-length, --body-width, --centroid-offset).
 * A touch is a collision, as with a blocked cell: this robot stops for
 * good and says which robot it touched.
 *
 * Moving obstacles (--moving-obstacle X0,Y0:X1,Y1:W,H:SPEED[:T0], up to
 * IMOABC_SIM_MAX_MOVING): scripted boxes (moving_obstacle.h) whose cells
 * are blocked in the simulator's own grid on every step, so that the body
 * touching one is a collision as with any obstacle, and a box that comes
 * onto the robot is one too. The map goes out again when the cells the
 * boxes cover change, at most --obstacle-map-hz times a second (a map a
 * step would have the daemon replan all the time), and once more with the
 * cells where the boxes stopped; each with its contents' map_id.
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
#include "map_file.h"
#include "moving_obstacle.h"

#include "lcm/channels.h"
#include "lcm/convert.h"
#include "lcm/tcp.h"

#include "imoabc_occupancy_map_t.h"
#include "imoabc_robot_command_t.h"
#include "imoabc_robot_state_t.h"
#include "imoabc_wheel_speeds_t.h"

/* Integration steps done at once when the process fell behind wall time;
 * beyond that the simulation skips time rather than spin. */
#define SIM_MAX_CATCHUP 200

/* Other robots a simulator can watch (--other-robots). */
#define SIM_MAX_OTHERS 15

/* --channel-prefix and the names made with it. */
static imoabc_cli_channels_t g_channels;

static volatile sig_atomic_t g_stop;

static void on_signal(int sig)
{
    (void)sig;
    g_stop = 1;
}

typedef struct {
    const char *map_path;
    const char *url;
    const char *ch_map, *ch_state, *ch_wheels, *ch_command;
    double rate_hz;        /* state publishing */
    double map_rate_hz;    /* map republishing; 0 = once */
    double dt_s;           /* integration step */
    double map_unit_m;     /* 0 = by map format */
    double wheel_timeout_s;
    double max_time_s;     /* 0 = run until a signal */
    int has_start;
    imoabc_pose_t start;   /* map units, rad */
    imoabc_robot_t robot;
    int quiet;
    /* --other-robots: each other robot's prefix and state channel */
    int n_others;
    char other_prefix[SIM_MAX_OTHERS][IMOABC_CLI_MAX_CHANNEL_PREFIX + 1];
    char other_channel[SIM_MAX_OTHERS][IMOABC_CLI_MAX_CHANNEL + 1];
    /* --moving-obstacle, --obstacle-map-hz */
    int n_moving;
    imoabc_moving_box_t moving[IMOABC_SIM_MAX_MOVING];
    double obstacle_map_hz;
} sim_opts_t;

struct sim;

/* Another robot, as its latest state tells. */
typedef struct {
    struct sim *s;
    int index;                    /* into o.other_prefix, o.other_channel */
    int have;                     /* a state came */
    imoabc_pose_t pose;           /* its P, map units */
    int64_t states, bad;          /* received; not finite, ignored */
    imoabc_robot_state_t_subscription_t *sub;
} other_t;

typedef struct sim {
    sim_opts_t o;
    lcm_t *lc;
    int tcp; /* lc runs over tcpq (lcm/tcp.h) */
    imoabc_wheel_speeds_t_subscription_t *sub;
    imoabc_robot_command_t_subscription_t *cmd_sub;
    imoabc_app_map_t map; /* the file, its grid and its message */
    imoabc_collision_config_t ccfg;

    imoabc_pose_t pose;            /* P, map units */
    double cmd_w1, cmd_w2;         /* last accepted command, rad/s */
    double w1, w2;                 /* what the motors do now */
    double last_cmd_t;             /* monotonic seconds of the last accepted command */
    int have_cmd;
    int collided;
    int estop;                     /* an emergency stop is in force: wheels held at zero */
    int estop_now;                 /* one came since the last state: report at once */
    int64_t rejected, clamped, received, ignored, estops;
    double distance_mu;            /* path length driven, map units */
    other_t others[SIM_MAX_OTHERS];
    int hit_other;                 /* the other robot touched, -1 for none */
    /* Moving obstacles: the file's grid and cells as loaded (the boxes go
     * on a copy of them), the cells each box covers now, and the map
     * updates. */
    void *base_buf;                /* grid_bytes, the grid's buffer as loaded */
    imoabc_grid_t base_grid;
    int8_t *base_cells;            /* the message's cells as loaded */
    size_t grid_bytes;
    imoabc_cell_span_t span[IMOABC_SIM_MAX_MOVING];
    int map_dirty;                 /* the grid has cells the map sent has not */
    int64_t map_updates;           /* maps sent for the boxes' motion */
    int moving_done;               /* every box stands still for good */
} sim_t;

static void logf_(const sim_t *s, const char *fmt, ...)
{
    va_list ap;

    if (s->o.quiet) {
        return;
    }
    va_start(ap, fmt);
    fputs("imoabc-sim: ", stderr);
    vfprintf(stderr, fmt, ap);
    fputc('\n', stderr);
    va_end(ap);
}

static int parse_pose(const char *s, imoabc_pose_t *p)
{
    double v[3] = {0.0, 0.0, 0.0};
    int n = 0;
    const char *c = s;
    char *end = NULL;

    while (n < 3) {
        errno = 0;
        v[n] = imoabc_cli_strtod(c, &end);
        if (errno != 0 || end == c || !isfinite(v[n])) {
            return -1;
        }
        ++n;
        if (*end == '\0') {
            break;
        }
        if (*end != ',') {
            return -1;
        }
        c = end + 1;
    }
    if (n < 2 || *end != '\0') {
        return -1;
    }
    p->x = v[0];
    p->y = v[1];
    p->theta_rad = imoabc_angle_wrap(v[2]);
    return 0;
}

static int read_pose(const imoabc_cli_opt_t *opt, const char *value, char *why, size_t len)
{
    if (parse_pose(value, (imoabc_pose_t *)opt->dest) != 0) {
        snprintf(why, len, "want X,Y or X,Y,THETA, decimal numbers (map units, rad)");
        return -1;
    }
    return 0;
}

/* --other-robots P1,P2,...: the prefixes, each with its state channel. */
static int read_others(const imoabc_cli_opt_t *opt, const char *value, char *why, size_t len)
{
    sim_opts_t *o = (sim_opts_t *)opt->dest;
    const char *p = value;
    int n = 0, k;

    for (;;) {
        const char *comma = strchr(p, ',');
        size_t m = comma != NULL ? (size_t)(comma - p) : strlen(p);
        char one[IMOABC_CLI_MAX_CHANNEL_PREFIX + 2], reason[200];

        if (m == 0) {
            snprintf(why, len, "an empty prefix in the list: want P1,P2,... (every other robot "
                               "has its own --channel-prefix)");
            return -1;
        }
        if (n >= SIM_MAX_OTHERS) {
            snprintf(why, len, "more than %d robots", SIM_MAX_OTHERS);
            return -1;
        }
        if (m > IMOABC_CLI_MAX_CHANNEL_PREFIX) {
            m = IMOABC_CLI_MAX_CHANNEL_PREFIX + 1; /* too long: the check says so */
        }
        memcpy(one, p, m);
        one[m] = '\0';
        if (imoabc_cli_channel_name(one, IMOABC_LCM_CH_ROBOT_STATE, o->other_channel[n],
                                    sizeof o->other_channel[n], reason, sizeof reason) != 0) {
            snprintf(why, len, "prefix '%.*s': %s", (int)m, p, reason);
            return -1;
        }
        for (k = 0; k < n; ++k) {
            if (strcmp(o->other_prefix[k], one) == 0) {
                snprintf(why, len, "%s is named twice", one);
                return -1;
            }
        }
        memcpy(o->other_prefix[n], one, m + 1);
        ++n;
        if (comma == NULL) {
            break;
        }
        p = comma + 1;
    }
    o->n_others = n;
    return 0;
}

/* --moving-obstacle SPEC, repeatable: one more scripted box. */
static int read_moving(const imoabc_cli_opt_t *opt, const char *value, char *why, size_t len)
{
    sim_opts_t *o = (sim_opts_t *)opt->dest;

    if (o->n_moving >= IMOABC_SIM_MAX_MOVING) {
        snprintf(why, len, "more than %d moving obstacles", IMOABC_SIM_MAX_MOVING);
        return -1;
    }
    if (imoabc_moving_box_parse(value, &o->moving[o->n_moving], why, len) != 0) {
        return -1;
    }
    o->n_moving++;
    return 0;
}

/* What the table cannot say alone: --map is required, the robot must make
 * sense as a whole, and no other robot may be this one. -1 to go on, else
 * the exit status. */
static int check_opts(const sim_opts_t *o)
{
    int k;

    if (o->map_path == NULL) {
        fprintf(stderr, "imoabc-sim: --map FILE is required (see --help)\n");
        return 1;
    }
    for (k = 0; k < o->n_others; ++k) {
        if (strcmp(o->other_channel[k], o->ch_state) == 0) {
            fprintf(stderr, "imoabc-sim: --other-robots names %s, this robot's own state "
                            "channel (see --channel-prefix)\n", o->other_channel[k]);
            return 1;
        }
    }
    if (imoabc_robot_check(&o->robot) != IMOABC_OK) {
        fprintf(stderr, "imoabc-sim: robot parameters out of range\n");
        return 1;
    }
    return -1;
}

/* Returns -1 to go on, else the exit status (0 after --help). */
static int parse_args(int argc, char **argv, sim_opts_t *o)
{
    int code;

    memset(o, 0, sizeof *o);
    o->url = getenv("LCM_DEFAULT_URL");
    o->rate_hz = 50.0;
    o->map_rate_hz = 1.0;
    o->dt_s = 0.005;
    o->wheel_timeout_s = 0.5;
    o->obstacle_map_hz = 2.0;
    imoabc_robot_default(&o->robot);
    {
        imoabc_cli_opt_t opts[] = {
            {IMOABC_CLI_GROUP("map and LCM:")},
            {IMOABC_CLI_FILE("--map", &o->map_path,
                             "map to load (native .map, ROS .yaml, MovingAI .map); required")},
            {IMOABC_CLI_LCM_URL(&o->url)},
            {IMOABC_CLI_CHANNEL_PREFIX(&g_channels)},
            {IMOABC_CLI_CHANNEL("--map-channel", IMOABC_LCM_CH_MAP, &o->ch_map, "the map, sent")},
            {IMOABC_CLI_CHANNEL("--state-channel", IMOABC_LCM_CH_ROBOT_STATE, &o->ch_state,
                                "robot states, sent")},
            {IMOABC_CLI_CHANNEL("--wheels-channel", IMOABC_LCM_CH_WHEEL_SPEEDS, &o->ch_wheels,
                                "wheel speeds, received")},
            {IMOABC_CLI_CUSTOM("--other-robots", "P1,P2,...", read_others, o,
                               "the channel prefixes of the other robots on the hub, up to "
                               IMOABC_CLI_STR(SIM_MAX_OTHERS) ": their states (P + "
                               "IMOABC_ROBOT_STATE) place their bodies, of this robot's size, "
                               "as obstacles; touching one is a collision"),
             .dflt = "none"},
            {IMOABC_CLI_CHANNEL("--command-channel", IMOABC_LCM_CH_COMMAND, &o->ch_command,
                                "robot commands, received: ESTOP zeroes the wheels at once and "
                                "holds them until RELEASE")},
            {IMOABC_CLI_DOUBLE("--rate-hz", "HZ", "Hz", 0.1, 1000.0, &o->rate_hz,
                               "robot state rate")},
            {IMOABC_CLI_DOUBLE("--map-rate-hz", "HZ", "Hz", 0.0, 100.0, &o->map_rate_hz,
                               "map republish rate, 0 = only at start")},
            {IMOABC_CLI_GROUP("simulation:")},
            {IMOABC_CLI_DOUBLE("--dt", "S", "s", 1e-5, 1.0, &o->dt_s, "integration step")},
            {IMOABC_CLI_CUSTOM("--start", "X,Y[,THETA]", read_pose, &o->start,
                               "start pose of P, map units and rad"),
             .dflt = "the map's start, heading towards its goal", .given = &o->has_start},
            {IMOABC_CLI_DOUBLE("--wheel-timeout", "S", "s", 0.0, 1e6, &o->wheel_timeout_s,
                               "command watchdog: wheels to zero (braked at the motors' "
                               "limit) when no command came for S seconds")},
            {IMOABC_CLI_DOUBLE("--max-time", "S", "s", 0.0, 1e9, &o->max_time_s,
                               "exit after S seconds, 0 = never")},
            {IMOABC_CLI_CUSTOM("--moving-obstacle", "X0,Y0:X1,Y1:W,H:SPEED[:T0]", read_moving,
                               o,
                               "a W x H box (map units) centred on X0,Y0 that moves to X1,Y1 "
                               "at SPEED map units/s from T0 s after the start (0), then "
                               "stays; its cells are obstacles; up to "
                               IMOABC_CLI_STR(IMOABC_SIM_MAX_MOVING)),
             .dflt = "none", .repeat = 1},
            {IMOABC_CLI_DOUBLE("--obstacle-map-hz", "HZ", "Hz", 0.1, 100.0, &o->obstacle_map_hz,
                               "most maps a second sent when moving obstacles change their "
                               "cells (the last cells always go out)")},
            {IMOABC_CLI_GROUP("robot:")},
            {IMOABC_CLI_MAP_UNIT_M(&o->map_unit_m),
             .dflt = "by the map's format: 1 for ROS maps, else 0.01; sent in the map message"},
            IMOABC_CLI_ROBOT_WHEELS(&o->robot),
            IMOABC_CLI_ROBOT_BODY(&o->robot),
            {IMOABC_CLI_GROUP("other:")},
            {IMOABC_CLI_FLAG("--quiet", &o->quiet, "no log lines")},
        };
        const imoabc_cli_t cli = {
            .prog = "imoabc-sim",
            .synopsis = "--map FILE [options]",
            .about = "Kinematic simulator of the differential-drive robot on LCM\n"
                     "(docs/robot.md). With --other-robots it sees the other robots of a fleet\n"
                     "on the hub as obstacles (docs/lcm.md). Obeys an emergency stop\n"
                     "(robot_command_t ESTOP) at once, until a RELEASE.\n",
            IMOABC_CLI_TABLE(opts),
            .usage_status = 1,
        };
        code = imoabc_cli_run(&cli, argc, argv);
    }
    return code >= 0 ? code : check_opts(o);
}

/* The start pose: the option, else the map's start heading to its goal. */
static int choose_start(sim_t *s)
{
    if (s->o.has_start) {
        s->pose = s->o.start;
    } else if (s->map.info.has_start) {
        s->pose.x = s->map.info.start.x;
        s->pose.y = s->map.info.start.y;
        s->pose.theta_rad = s->map.info.has_goal ? atan2(s->map.info.goal.y - s->map.info.start.y,
                                                     s->map.info.goal.x - s->map.info.start.x)
                                             : 0.0;
    } else {
        fprintf(stderr, "imoabc-sim: %s has no start; give --start X,Y[,THETA]\n",
                s->o.map_path);
        return -1;
    }
    return 0;
}

static double scale_of(const sim_t *s)
{
    /* The map message carries the same (imoabc_app_map_load). */
    return s->map.msg.unit_m;
}

static void on_wheels(const lcm_recv_buf_t *rbuf, const char *channel,
                      const imoabc_wheel_speeds_t *m, void *user)
{
    sim_t *s = (sim_t *)user;
    double a = m->w1, b = m->w2, big, lim = s->o.robot.max_wheel_speed_rad_s;

    (void)rbuf;
    s->received++;
    if (s->estop) {
        s->ignored++;
        if (s->ignored == 1 || s->ignored % 100 == 0) {
            logf_(s, "ignored a wheel command on %s: emergency stop in force until RELEASE "
                     "(%lld so far)", channel, (long long)s->ignored);
        }
        return;
    }
    if (!isfinite(a) || !isfinite(b)) {
        s->rejected++;
        /* Logged like the clamps below: the first and every hundredth. */
        if (s->rejected == 1 || s->rejected % 100 == 0) {
            logf_(s, "rejected a wheel command on %s: not a finite number (%lld so far)",
                  channel, (long long)s->rejected);
        }
        return;
    }
    big = fmax(fabs(a), fabs(b));
    if (big > lim) {
        a *= lim / big;
        b *= lim / big;
        s->clamped++;
        /* One line for the first and then every hundredth, so a
         * misconfigured sender cannot flood the log. */
        if (s->clamped == 1 || s->clamped % 100 == 0) {
            logf_(s, "clamped a wheel command (%.3g, %.3g) rad/s to the limit %.3g (%lld so far)",
                  m->w1, m->w2, lim, (long long)s->clamped);
        }
    }
    s->cmd_w1 = a;
    s->cmd_w2 = b;
    s->last_cmd_t = imoabc_cli_mono_s();
    s->have_cmd = 1;
}

/* Another robot's state: where its body is now. A pose that is no finite
 * number is ignored (the last good one stays). */
static void on_other(const lcm_recv_buf_t *rbuf, const char *channel,
                     const imoabc_robot_state_t *m, void *user)
{
    other_t *r = (other_t *)user;

    (void)rbuf;
    r->states++;
    if (!isfinite(m->x) || !isfinite(m->y) || !isfinite(m->theta)) {
        r->bad++;
        if (r->bad == 1) {
            logf_(r->s, "ignored a robot state on %s: not a finite pose", channel);
        }
        return;
    }
    r->pose.x = m->x;
    r->pose.y = m->y;
    r->pose.theta_rad = m->theta;
    if (!r->have) {
        logf_(r->s, "robot %s seen at (%.2f, %.2f, %.3f rad)", r->s->o.other_prefix[r->index],
              m->x, m->y, m->theta);
    }
    r->have = 1;
}

static void disconnect_lcm(sim_t *s)
{
    int k;

    if (s->lc != NULL) {
        if (s->sub != NULL) {
            imoabc_wheel_speeds_t_unsubscribe(s->lc, s->sub);
        }
        if (s->cmd_sub != NULL) {
            imoabc_robot_command_t_unsubscribe(s->lc, s->cmd_sub);
        }
        for (k = 0; k < s->o.n_others; ++k) {
            if (s->others[k].sub != NULL) {
                imoabc_robot_state_t_unsubscribe(s->lc, s->others[k].sub);
            }
        }
        lcm_destroy(s->lc);
    }
    s->lc = NULL;
    s->sub = NULL;
    s->cmd_sub = NULL;
    for (k = 0; k < s->o.n_others; ++k) {
        s->others[k].sub = NULL;
    }
}

/* An emergency stop: the wheels to zero now, not at the motors' limit,
 * and no command obeyed until RELEASE. The command is a fixed-size type,
 * which the generated decoder reads safely; an ESTOP is obeyed whatever
 * its other fields say. */
static void on_command(const lcm_recv_buf_t *rbuf, const char *channel,
                       const imoabc_robot_command_t *m, void *user)
{
    sim_t *s = (sim_t *)user;

    (void)rbuf;
    if (m->command == IMOABC_ROBOT_COMMAND_T_ESTOP) {
        s->w1 = 0.0;
        s->w2 = 0.0;
        s->cmd_w1 = 0.0;
        s->cmd_w2 = 0.0;
        s->have_cmd = 0;
        s->estop_now = 1;
        s->estops++;
        if (!s->estop) {
            logf_(s, "EMERGENCY STOP (command %lld on %s): wheels to zero at once; wheel "
                     "commands ignored until RELEASE", (long long)m->command_id, channel);
        }
        s->estop = 1;
    } else if (m->command == IMOABC_ROBOT_COMMAND_T_RELEASE && s->estop) {
        s->estop = 0;
        logf_(s, "emergency stop released (command %lld): the wheels stay at zero until the "
                 "next wheel command", (long long)m->command_id);
    }
}

static int connect_lcm(sim_t *s)
{
    int k;

    s->lc = lcm_create(s->o.url);
    if (s->lc == NULL) {
        return -1;
    }
    s->sub = imoabc_wheel_speeds_t_subscribe(s->lc, s->o.ch_wheels, on_wheels, s);
    s->cmd_sub = imoabc_robot_command_t_subscribe(s->lc, s->o.ch_command, on_command, s);
    if (s->sub == NULL || s->cmd_sub == NULL) {
        disconnect_lcm(s);
        return -1;
    }
    /* Only the newest command matters. */
    (void)imoabc_wheel_speeds_t_subscription_set_queue_capacity(s->sub, 4);
    for (k = 0; k < s->o.n_others; ++k) {
        other_t *r = &s->others[k];
        r->s = s;
        r->index = k;
        r->sub = imoabc_robot_state_t_subscribe(s->lc, s->o.other_channel[k], on_other, r);
        if (r->sub == NULL) {
            disconnect_lcm(s);
            return -1;
        }
        /* Only the latest pose matters too. */
        (void)imoabc_robot_state_t_subscription_set_queue_capacity(r->sub, 4);
    }
    s->tcp = imoabc_lcm_tcp_attach(s->lc); /* else commands cap the state rate at 20 Hz */
    return 0;
}

static int publish_map(sim_t *s)
{
    s->map.msg.utime = imoabc_cli_utime_now();
    return imoabc_occupancy_map_t_publish(s->lc, s->o.ch_map, &s->map.msg);
}

static int publish_state(sim_t *s, double v_mu_s, double w)
{
    imoabc_robot_state_t m;

    m.utime = imoabc_cli_utime_now();
    m.x = s->pose.x;
    m.y = s->pose.y;
    m.theta = s->pose.theta_rad;
    m.v = v_mu_s;
    m.w = w;
    m.w1 = s->w1; /* what the wheels do: after the limits, the collision stop, the e-stop */
    m.w2 = s->w2;
    m.collision = (int8_t)(s->collided ? 1 : 0);
    return imoabc_robot_state_t_publish(s->lc, s->o.ch_state, &m);
}

/* Check the footprint at the current pose; returns 1 on a collision. */
static int footprint_hits(sim_t *s, double scale, imoabc_collision_result_t *r)
{
    imoabc_box_t body;

    if (imoabc_collision_footprint(&s->o.robot, &s->pose, scale, &body) != IMOABC_OK ||
        imoabc_collision_check(&s->map.grid, &body, &s->ccfg, r) != IMOABC_OK) {
        /* A body we cannot check is treated as touching: stop rather than
         * drive blind. */
        r->collides = 1;
        r->outside = 0;
        r->hit_cx = -1;
        r->hit_cy = -1;
    }
    return r->collides;
}

/* Does the body touch another robot's? The index of the first one it
 * touches, else -1. Each other robot's body is this robot's box at that
 * robot's latest pose; a pair whose bounding circles are apart is not
 * handed to libccd. A body that cannot be checked counts as touching. */
static int other_hit(sim_t *s, double scale)
{
    imoabc_box_t body, theirs;
    double reach;
    int k;

    if (s->o.n_others == 0) {
        return -1;
    }
    if (imoabc_collision_footprint(&s->o.robot, &s->pose, scale, &body) != IMOABC_OK) {
        return 0;
    }
    reach = 2.0 * hypot(body.half_length, body.half_width) + 2.0 * s->ccfg.contact_margin;
    for (k = 0; k < s->o.n_others; ++k) {
        const other_t *r = &s->others[k];
        int32_t hit = 0;

        if (!r->have) {
            continue;
        }
        if (imoabc_collision_footprint(&s->o.robot, &r->pose, scale, &theirs) != IMOABC_OK) {
            return k;
        }
        if (hypot(theirs.cx - body.cx, theirs.cy - body.cy) > reach) {
            continue;
        }
        if (imoabc_collision_boxes(&body, &theirs, &s->ccfg, &hit) != IMOABC_OK || hit) {
            return k;
        }
    }
    return -1;
}

/* The robot touched other robot k: stopped for good, and said so. */
static void collide_with_other(sim_t *s, int k)
{
    const other_t *r = &s->others[k];

    s->collided = 1;
    s->hit_other = k;
    s->w1 = 0.0;
    s->w2 = 0.0;
    logf_(s, "COLLISION: the body touches robot %s (its P at (%.2f, %.2f, %.3f rad)) at P = "
             "(%.2f, %.2f, %.3f rad); stopped", s->o.other_prefix[k], r->pose.x, r->pose.y,
          r->pose.theta_rad, s->pose.x, s->pose.y, s->pose.theta_rad);
}

/* ------------------------------------------------------ moving obstacles */

static int same_span(const imoabc_cell_span_t *a, const imoabc_cell_span_t *b)
{
    return a->cx0 == b->cx0 && a->cy0 == b->cy0 && a->cx1 == b->cx1 && a->cy1 == b->cy1;
}

/* The grid as loaded plus the cells of s->span: the grid's buffer and
 * struct are put back from the copies (its layers live in the buffer),
 * the boxes' cells blocked, and the grid finalized again. */
static void moving_rebuild(sim_t *s)
{
    int k;
    int32_t cx, cy;

    memcpy(s->map.grid_buf, s->base_buf, s->grid_bytes);
    s->map.grid = s->base_grid;
    for (k = 0; k < s->o.n_moving; ++k) {
        const imoabc_cell_span_t *c = &s->span[k];
        for (cy = c->cy0; cy <= c->cy1; ++cy) {
            for (cx = c->cx0; cx <= c->cx1; ++cx) {
                (void)imoabc_grid_set_cell(&s->map.grid, cx, cy, 1.0f, 1);
            }
        }
    }
    (void)imoabc_grid_finalize(&s->map.grid, &s->map.info.inflation);
    s->map_dirty = 1;
}

/* Copies of the grid and cells as loaded, each box checked against the
 * map, and the grid and message with the boxes where they start. -1 after
 * saying why. */
static int moving_init(sim_t *s)
{
    char why[256];
    int k;

    if (s->o.n_moving == 0) {
        return 0;
    }
    for (k = 0; k < s->o.n_moving; ++k) {
        if (imoabc_moving_box_check(&s->o.moving[k], &s->map.grid, why, sizeof why) != 0) {
            fprintf(stderr, "imoabc-sim: --moving-obstacle %d: %s\n", k + 1, why);
            return -1;
        }
    }
    s->grid_bytes = imoabc_grid_size(s->map.info.width, s->map.info.height);
    s->base_buf = malloc(s->grid_bytes);
    s->base_cells = malloc((size_t)s->map.msg.num_cells);
    if (s->base_buf == NULL || s->base_cells == NULL) {
        fprintf(stderr, "imoabc-sim: out of memory for the moving obstacles\n");
        return -1;
    }
    memcpy(s->base_buf, s->map.grid_buf, s->grid_bytes);
    s->base_grid = s->map.grid;
    memcpy(s->base_cells, s->map.msg.cells, (size_t)s->map.msg.num_cells);
    for (k = 0; k < s->o.n_moving; ++k) {
        const imoabc_moving_box_t *b = &s->o.moving[k];
        imoabc_moving_box_cells(b, b->x0, b->y0, &s->map.grid, &s->span[k]);
        logf_(s, "moving obstacle %d: %g x %g units from (%g, %g) at %g s to (%g, %g) at %g "
                 "units/s, there at %.2f s", k + 1, b->w, b->h, b->x0, b->y0, b->t0, b->x1,
              b->y1, b->speed, imoabc_moving_box_end_s(b));
    }
    moving_rebuild(s);
    return 0;
}

/* The boxes at t seconds after the start: when any covers other cells the
 * grid is rebuilt, and a box that came onto the robot is a collision. */
static void moving_update(sim_t *s, double t, double scale)
{
    imoabc_collision_result_t r;
    imoabc_cell_span_t now;
    int k, changed = 0, done = 1;

    if (s->o.n_moving == 0 || s->moving_done) {
        return;
    }
    for (k = 0; k < s->o.n_moving; ++k) {
        const imoabc_moving_box_t *b = &s->o.moving[k];
        double x, y;
        imoabc_moving_box_at(b, t, &x, &y);
        imoabc_moving_box_cells(b, x, y, &s->map.grid, &now);
        if (!same_span(&now, &s->span[k])) {
            s->span[k] = now;
            changed = 1;
        }
        done = done && t >= imoabc_moving_box_end_s(b);
    }
    s->moving_done = done;
    if (!changed) {
        return;
    }
    moving_rebuild(s);
    if (!s->collided && footprint_hits(s, scale, &r)) {
        s->collided = 1;
        s->w1 = 0.0;
        s->w2 = 0.0;
        logf_(s, "COLLISION: a moving obstacle came onto the body (cell (%d, %d)) at P = (%.2f, "
                 "%.2f, %.3f rad); stopped", (int)r.hit_cx, (int)r.hit_cy, s->pose.x, s->pose.y,
              s->pose.theta_rad);
    }
}

/* The message's cells from the file's and the boxes', with the id of its
 * contents: what the next map sent says. */
static void moving_message(sim_t *s)
{
    int32_t w = s->map.msg.width, cx, cy;
    int k;

    memcpy(s->map.msg.cells, s->base_cells, (size_t)s->map.msg.num_cells);
    for (k = 0; k < s->o.n_moving; ++k) {
        const imoabc_cell_span_t *c = &s->span[k];
        for (cy = c->cy0; cy <= c->cy1; ++cy) {
            for (cx = c->cx0; cx <= c->cx1; ++cx) {
                s->map.msg.cells[(size_t)cy * (size_t)w + (size_t)cx] = 100;
            }
        }
    }
    s->map.msg.map_id = imoabc_lcm_map_id_of(&s->map.msg);
    s->map_dirty = 0;
}

static void moving_free(sim_t *s)
{
    free(s->base_buf);
    free(s->base_cells);
    s->base_buf = NULL;
    s->base_cells = NULL;
}

/* One integration step of dt: motors follow the command within their
 * acceleration limit, the pose moves on the exact arc. Another robot may
 * come into this one while it stands still, so the other robots are
 * checked on every step, moving or not. */
static void step(sim_t *s, double now, double scale, double *v_mu_s, double *w_out)
{
    double want1 = s->cmd_w1, want2 = s->cmd_w2, v, w;
    imoabc_collision_result_t r;
    int k;

    if (!s->have_cmd || now - s->last_cmd_t > s->o.wheel_timeout_s || s->collided) {
        want1 = 0.0;
        want2 = 0.0;
    }
    if (s->collided || s->estop) {
        s->w1 = 0.0;
        s->w2 = 0.0;
    } else {
        (void)imoabc_kinematics_limit(&s->o.robot, s->w1, s->w2, want1, want2, s->o.dt_s,
                                      &s->w1, &s->w2, NULL);
    }
    (void)imoabc_kinematics_forward(&s->o.robot, s->w1, s->w2, &v, &w);
    *v_mu_s = v / scale;
    *w_out = w;
    if (s->collided || (s->w1 == 0.0 && s->w2 == 0.0)) {
        *v_mu_s = 0.0;
        *w_out = 0.0;
        if (!s->collided && (k = other_hit(s, scale)) >= 0) {
            collide_with_other(s, k);
        }
        return;
    }
    (void)imoabc_kinematics_integrate(&s->pose, v / scale, w, s->o.dt_s, &s->pose);
    s->distance_mu += fabs(v / scale) * s->o.dt_s;
    if (footprint_hits(s, scale, &r)) {
        s->collided = 1;
        s->w1 = 0.0;
        s->w2 = 0.0;
        *v_mu_s = 0.0;
        *w_out = 0.0;
        if (r.outside) {
            logf_(s, "COLLISION: the body left the map at P = (%.2f, %.2f, %.3f rad); stopped",
                  s->pose.x, s->pose.y, s->pose.theta_rad);
        } else {
            logf_(s, "COLLISION: the body touches blocked cell (%d, %d) at P = (%.2f, %.2f, "
                     "%.3f rad); stopped", (int)r.hit_cx, (int)r.hit_cy, s->pose.x, s->pose.y,
                  s->pose.theta_rad);
        }
    } else if ((k = other_hit(s, scale)) >= 0) {
        collide_with_other(s, k);
        *v_mu_s = 0.0;
        *w_out = 0.0;
    }
}

static int run(sim_t *s)
{
    double scale = scale_of(s), t0 = imoabc_cli_mono_s(), next_step, next_state, next_map, next_retry;
    double next_obstacle_map;
    double v = 0.0, w = 0.0;
    imoabc_collision_result_t r;
    int64_t steps = 0;
    int o;

    if (footprint_hits(s, scale, &r)) {
        fprintf(stderr, "imoabc-sim: the start pose (%.2f, %.2f, %.3f) puts the body %s\n",
                s->pose.x, s->pose.y, s->pose.theta_rad,
                r.outside ? "outside the map" : "on a blocked cell");
        return -1;
    }
    logf_(s, "map %s (%s): %d x %d cells of %g units, 1 unit = %g m; P starts at "
             "(%.2f, %.2f, %.3f rad)", s->o.map_path, s->map.info.name, (int)s->map.info.width,
          (int)s->map.info.height, s->map.info.resolution, scale, s->pose.x, s->pose.y,
          s->pose.theta_rad);
    logf_(s, "channels %s, %s out; %s in", s->o.ch_map, s->o.ch_state, s->o.ch_wheels);
    for (o = 0; o < s->o.n_others; ++o) {
        logf_(s, "other robot %s: its body at its states on %s is an obstacle",
              s->o.other_prefix[o], s->o.other_channel[o]);
    }
    if (connect_lcm(s) != 0) {
        fprintf(stderr, "imoabc-sim: cannot create LCM for %s\n",
                s->o.url != NULL ? s->o.url : "(default)");
        return -1;
    }
    next_step = t0 + s->o.dt_s;
    next_state = t0;
    next_map = t0;
    next_retry = t0;
    next_obstacle_map = t0;
    while (!g_stop) {
        double now = imoabc_cli_mono_s(), wait_s;
        int k, fd;

        if (s->o.max_time_s > 0.0 && now - t0 >= s->o.max_time_s) {
            break;
        }
        /* The hub may be down or restarted; a tcpq client never reconnects
         * by itself, so recreate it (at most twice a second). */
        fd = s->lc != NULL ? lcm_get_fileno(s->lc) : -1;
        if (fd < 0 && now >= next_retry) {
            disconnect_lcm(s);
            (void)connect_lcm(s);
            next_retry = now + 0.5;
            next_map = now;
            fd = s->lc != NULL ? lcm_get_fileno(s->lc) : -1;
        }
        for (k = 0; k < SIM_MAX_CATCHUP && now >= next_step; ++k) {
            moving_update(s, next_step - t0, scale);
            step(s, next_step, scale, &v, &w);
            next_step += s->o.dt_s;
            ++steps;
        }
        if (now >= next_step) {
            next_step = now + s->o.dt_s; /* fell far behind: skip, do not spin */
        }
        if (s->lc != NULL && fd >= 0 && now >= next_state) {
            if (publish_state(s, v, w) != 0) {
                disconnect_lcm(s);
            }
            next_state += 1.0 / s->o.rate_hz;
            if (next_state < now) {
                next_state = now + 1.0 / s->o.rate_hz;
            }
        }
        if (s->lc != NULL && fd >= 0 && s->map_dirty && now >= next_obstacle_map) {
            /* The boxes' cells changed since the map sent: the new map, at
             * most obstacle_map_hz a second; the next one after the motion
             * ends carries where the boxes stopped. */
            int first = s->map_updates == 0 && next_obstacle_map == t0;
            moving_message(s);
            if (!first) {
                s->map_updates++;
                logf_(s, "map update %lld: moving obstacles on new cells, map_id %lld%s",
                      (long long)s->map_updates, (long long)s->map.msg.map_id,
                      s->moving_done ? " (their final cells)" : "");
            }
            next_obstacle_map = now + 1.0 / s->o.obstacle_map_hz;
            next_map = now;
        }
        if (s->lc != NULL && fd >= 0 && now >= next_map) {
            if (publish_map(s) != 0) {
                disconnect_lcm(s);
            }
            next_map = s->o.map_rate_hz > 0.0 ? now + 1.0 / s->o.map_rate_hz : 1e300;
        }
        wait_s = fmin(next_step, next_state) - imoabc_cli_mono_s();
        if (s->lc != NULL && lcm_get_fileno(s->lc) >= 0) {
            int ms = wait_s > 0.0 ? (int)ceil(wait_s * 1000.0) : 0;
            if (s->tcp) {
                imoabc_lcm_tcp_before_read(s->lc);
            }
            if (lcm_handle_timeout(s->lc, ms) < 0) {
                disconnect_lcm(s);
            }
            if (s->estop_now) {
                /* The wheels stopped in the handler: say so with the next
                 * state, now, not at the next tick of the state rate. */
                s->estop_now = 0;
                v = 0.0;
                w = 0.0;
                next_state = imoabc_cli_mono_s();
            }
        } else if (wait_s > 0.0) {
            struct timespec ts;
            ts.tv_sec = (time_t)wait_s;
            ts.tv_nsec = (long)((wait_s - (double)ts.tv_sec) * 1e9);
            nanosleep(&ts, NULL);
        }
    }
    logf_(s, "stopped after %.1f s, %lld steps: P = (%.2f, %.2f, %.3f rad), driven %.1f units, "
             "%s, %lld commands (%lld rejected, %lld clamped, %lld ignored in %lld emergency "
             "stops)", imoabc_cli_mono_s() - t0, (long long)steps,
          s->pose.x, s->pose.y, s->pose.theta_rad, s->distance_mu,
          s->collided ? (s->hit_other >= 0 ? "COLLIDED with another robot" : "COLLIDED")
                      : "no collision",
          (long long)s->received, (long long)s->rejected, (long long)s->clamped,
          (long long)s->ignored, (long long)s->estops);
    if (s->o.n_moving > 0) {
        logf_(s, "moving obstacles: %lld map updates sent, %s", (long long)s->map_updates,
              s->moving_done ? "all at their ends" : "still moving");
    }
    return s->collided ? 2 : 0;
}

int main(int argc, char **argv)
{
    sim_t *s = calloc(1, sizeof *s);
    int rc = 1;

    if (s == NULL) {
        fprintf(stderr, "imoabc-sim: out of memory\n");
        return 1;
    }
    rc = parse_args(argc, argv, &s->o);
    if (rc >= 0) {
        free(s);
        return rc;
    }
    rc = 1;
    imoabc_cli_stop_signals(on_signal);
    imoabc_collision_config_default(&s->ccfg);
    s->hit_other = -1;
    if (imoabc_app_map_load(&s->map, "imoabc-sim", s->o.map_path, -1.0, s->o.map_unit_m) == 0 &&
        choose_start(s) == 0 && moving_init(s) == 0) {
        int r = run(s);
        rc = r < 0 ? 1 : r;
    }
    disconnect_lcm(s);
    moving_free(s);
    imoabc_app_map_free(&s->map);
    free(s);
    return rc;
}
