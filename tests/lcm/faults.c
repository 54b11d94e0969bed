/*
 * faults - the whole system under injected faults (issue 23;
 * docs/reliability.md, section 9).
 *
 * Runs the real processes on tcpq://127.0.0.1:<free port>: the LCM hub
 * (lcm.lcm.TCPService), imoabc-plannerd, imoabc-sim and imoabc-goal, with
 * this program as a listener that records every wheel command the daemon
 * publishes and every robot state the simulator publishes. Then, one
 * after the other, on one small map (a block between start and goal):
 *   1. the hub killed (SIGKILL) while the robot drives and restarted 1 s
 *      later: every wheel command is within one control tick's
 *      acceleration (max wheel acceleration x (1 / control rate + the age
 *      of the robot's latest state) + a transport slack) of the wheel
 *      speeds the robot measured at the time, and within one tick of the
 *      command before it, so nothing jumps at a robot the watchdog has
 *      stopped; imoabc-goal (which makes its connection again) reports the
 *      goal reached and the robot's last pose is within its tolerance;
 *   2. the daemon killed (SIGKILL) while the robot drives: the robot is at
 *      rest within the simulator's --wheel-timeout plus its braking time
 *      (plus scheduling slack) after the last command; the daemon started
 *      again, a new goal sent then is reached;
 *   3. a flood of valid plan requests at 1 kHz, then a fresh one: it is
 *      answered within a generous bound (2 s; the figure is recorded, the
 *      bound is no timing claim);
 *   4. map payloads of 9, 64 and 256 MiB and a request of 16 MiB: each
 *      refused with CODE_SIZE, the daemon's peak resident set (VmHWM) stays
 *      under 32 MB and its VmRSS grows by less than 4 MB; a request after
 *      them is answered.
 * Also: the simulator never reports a collision (its exit status is 0).
 * Every process it starts it stops by its PID. Exit 0 when all checks pass,
 * 1 otherwise, 77 (skip) when Java or lcm.jar is missing.
 *
 * Usage: faults --bin DIR [--work DIR] [--out FILE]
 *   DIR holds imoabc-plannerd, imoabc-sim and imoabc-goal; logs and the map
 *   go to --work (default: the current directory); --out gets the figures
 *   as a Markdown table (default: stdout).
 */
#include <errno.h>
#include <math.h>
#include <signal.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <lcm/lcm.h>

#include "imoabc/kinematics.h"
#include "lcm/lcmtest.h"
#include "lcm/tcp.h"

#define MAX_CMDS 20000
#define MAX_STATES 40000
#define MAX_SPAWNED 16

/* The robot as the daemon and the simulator are run (their defaults). */
#define CONTROL_HZ 20.0
#define WHEEL_TIMEOUT_S 0.5
#define MAP_UNIT_M 0.01
/* Slack for the transport and scheduling in the wheel check: the command
 * may reach the simulator this much later than the daemon stamped it. */
#define CMD_SLACK_S 0.03
#define HWM_BOUND_KB (32L * 1024L)
#define RSS_GROWTH_KB (4L * 1024L)
#define FLOOD_BOUND_MS 2000.0

static const char *g_jar = "/usr/share/java/lcm.jar";

/* ---- processes, by PID ---- */

static pid_t g_spawned[MAX_SPAWNED];

static void remember(pid_t pid, int add)
{
    int i;
    for (i = 0; i < MAX_SPAWNED; ++i) {
        if (add ? g_spawned[i] == 0 : g_spawned[i] == pid) {
            g_spawned[i] = add ? pid : 0;
            return;
        }
    }
}

static pid_t spawn(char *const argv[], const char *log)
{
    pid_t pid = lt_spawn(argv, log);
    if (pid > 0) {
        remember(pid, 1);
    }
    return pid;
}

/* SIGTERM (lt_stop: SIGKILL after 3 s); the wait status. */
static int stop_term(pid_t pid)
{
    int status = -1, i;
    if (pid <= 0) {
        return -1;
    }
    remember(pid, 0);
    kill(pid, SIGTERM);
    for (i = 0; i < 300; ++i) {
        if (waitpid(pid, &status, WNOHANG) == pid) {
            return status;
        }
        lt_sleep_ms(10);
    }
    kill(pid, SIGKILL);
    waitpid(pid, &status, 0);
    return status;
}

static void kill_hard(pid_t pid)
{
    int status;
    if (pid <= 0) {
        return;
    }
    remember(pid, 0);
    kill(pid, SIGKILL);
    waitpid(pid, &status, 0);
}

/* 1 when pid has exited (its status in *status). */
static int exited(pid_t pid, int *status)
{
    if (pid > 0 && waitpid(pid, status, WNOHANG) == pid) {
        remember(pid, 0);
        return 1;
    }
    return 0;
}

static int file_has(const char *path, const char *needle)
{
    char line[1024];
    FILE *f = fopen(path, "r");
    int found = 0;
    if (f == NULL) {
        return 0;
    }
    while (!found && fgets(line, sizeof line, f) != NULL) {
        found = strstr(line, needle) != NULL;
    }
    fclose(f);
    return found;
}

/* A field of /proc/PID/status in kB (VmRSS, VmHWM), -1 on error. */
static long proc_kb(pid_t pid, const char *field)
{
    char path[64], line[256];
    size_t n = strlen(field);
    long kb = -1;
    FILE *f;
    snprintf(path, sizeof path, "/proc/%d/status", (int)pid);
    f = fopen(path, "r");
    if (f == NULL) {
        return -1;
    }
    while (fgets(line, sizeof line, f) != NULL) {
        if (strncmp(line, field, n) == 0 && line[n] == ':') {
            kb = strtol(line + n + 1, NULL, 10);
            break;
        }
    }
    fclose(f);
    return kb;
}

/* ---- the hub ---- */

static char g_hub_log[4600];

/* 1 when something accepts a TCP connection on 127.0.0.1:port now. */
static int port_open(int port)
{
    struct sockaddr_in a;
    int fd = socket(AF_INET, SOCK_STREAM, 0), ok;
    if (fd < 0) {
        return 0;
    }
    memset(&a, 0, sizeof a);
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    a.sin_port = htons((uint16_t)port);
    ok = connect(fd, (struct sockaddr *)&a, sizeof a) == 0;
    close(fd);
    return ok;
}

static pid_t spawn_hub(int port)
{
    char p[16];
    char *argv[] = {(char *)"java", (char *)"-cp", (char *)g_jar, (char *)"lcm.lcm.TCPService",
                    p, NULL};
    snprintf(p, sizeof p, "%d", port);
    (void)unlink(g_hub_log);
    return spawn(argv, g_hub_log);
}

/* The hub on port; its PID once it listens, else -1. Another program may
 * take the port between our check and the hub's bind: the hub then logs a
 * BindException (and keeps running), while ours logs a "clients" line
 * each second. */
static pid_t start_hub(int port)
{
    pid_t pid = spawn_hub(port);
    int i, status;
    if (pid <= 0) {
        return -1;
    }
    for (i = 0; i < 200; ++i) {
        if (file_has(g_hub_log, "Exception") || exited(pid, &status)) {
            break;
        }
        if (file_has(g_hub_log, "clients") && port_open(port)) {
            return pid;
        }
        lt_sleep_ms(50);
    }
    stop_term(pid);
    return -1;
}

/* ---- the listener: what the daemon and the simulator publish ---- */

typedef struct {
    int64_t utime, rx;
    int64_t request_id;
    double w1, w2;
} cmd_t;

typedef struct {
    int64_t utime, rx;
    double x, y, theta, v, w;
    double w1, w2; /* the wheels the simulator measured (executed) */
    int collision;
} state_t;

typedef struct {
    lcm_t *lc;
    int tcp;
    imoabc_wheel_speeds_t_subscription_t *s_wheels;
    imoabc_robot_state_t_subscription_t *s_state;
    imoabc_planner_status_t_subscription_t *s_status;
    imoabc_pareto_set_t_subscription_t *s_set;
    int64_t next_retry;
    cmd_t *cmd;
    int ncmd;
    state_t *st;
    int nst;
    int64_t statuses, size_rejects, superseded, goal_reached_events;
    int64_t daemon_map_id; /* from the latest status */
    int64_t sets;
    int64_t watch_id, watch_rx; /* a set for watch_id arrived at watch_rx (0: not yet) */
    int watch_paths;
    int64_t flood_lo, flood_hi, flood_answered, flood_last_rx;
} rec_t;

static rec_t g_rec;

static void on_wheels(const lcm_recv_buf_t *rb, const char *ch, const imoabc_wheel_speeds_t *m,
                      void *user)
{
    rec_t *r = user;
    (void)rb;
    (void)ch;
    if (r->ncmd < MAX_CMDS) {
        cmd_t *c = &r->cmd[r->ncmd++];
        c->utime = m->utime;
        c->rx = lt_now_us();
        c->request_id = m->request_id;
        c->w1 = m->w1;
        c->w2 = m->w2;
    }
}

static void on_state(const lcm_recv_buf_t *rb, const char *ch, const imoabc_robot_state_t *m,
                     void *user)
{
    rec_t *r = user;
    (void)rb;
    (void)ch;
    if (r->nst < MAX_STATES) {
        state_t *s = &r->st[r->nst++];
        s->utime = m->utime;
        s->rx = lt_now_us();
        s->x = m->x;
        s->y = m->y;
        s->theta = m->theta;
        s->v = m->v;
        s->w = m->w;
        s->w1 = m->w1;
        s->w2 = m->w2;
        s->collision = m->collision != 0;
    }
}

static void on_status(const lcm_recv_buf_t *rb, const char *ch,
                      const imoabc_planner_status_t *m, void *user)
{
    rec_t *r = user;
    (void)rb;
    (void)ch;
    r->statuses++;
    r->daemon_map_id = m->map_id;
    if (m->event == IMOABC_PLANNER_STATUS_T_EVENT_REJECTED) {
        if (m->code == IMOABC_PLANNER_STATUS_T_CODE_SIZE) {
            r->size_rejects++;
        } else if (m->code == IMOABC_PLANNER_STATUS_T_CODE_SUPERSEDED) {
            r->superseded++;
        }
    }
    if (m->event == IMOABC_PLANNER_STATUS_T_EVENT_GOAL_REACHED) {
        r->goal_reached_events++;
    }
}

static void on_set(const lcm_recv_buf_t *rb, const char *ch, const imoabc_pareto_set_t *m,
                   void *user)
{
    rec_t *r = user;
    int64_t now = lt_now_us();
    (void)rb;
    (void)ch;
    r->sets++;
    if (m->request_id == r->watch_id && r->watch_rx == 0) {
        r->watch_rx = now;
        r->watch_paths = m->num_paths;
    }
    if (m->request_id >= r->flood_lo && m->request_id < r->flood_hi) {
        r->flood_answered++;
        r->flood_last_rx = now;
    }
}

static void rec_close(rec_t *r)
{
    if (r->lc == NULL) {
        return;
    }
    imoabc_wheel_speeds_t_unsubscribe(r->lc, r->s_wheels);
    imoabc_robot_state_t_unsubscribe(r->lc, r->s_state);
    imoabc_planner_status_t_unsubscribe(r->lc, r->s_status);
    imoabc_pareto_set_t_unsubscribe(r->lc, r->s_set);
    lcm_destroy(r->lc);
    r->lc = NULL;
}

static int rec_open(rec_t *r, const char *url)
{
    r->lc = lcm_create(url);
    if (r->lc == NULL) {
        return -1;
    }
    if (lcm_get_fileno(r->lc) < 0) {
        lcm_destroy(r->lc);
        r->lc = NULL;
        return -1;
    }
    r->tcp = imoabc_lcm_tcp_attach(r->lc);
    r->s_wheels = imoabc_wheel_speeds_t_subscribe(r->lc, "IMOABC_WHEEL_SPEEDS", on_wheels, r);
    r->s_state = imoabc_robot_state_t_subscribe(r->lc, "IMOABC_ROBOT_STATE", on_state, r);
    r->s_status =
        imoabc_planner_status_t_subscribe(r->lc, "IMOABC_PLANNER_STATUS", on_status, r);
    r->s_set = imoabc_pareto_set_t_subscribe(r->lc, "IMOABC_PARETO_SET", on_set, r);
    imoabc_wheel_speeds_t_subscription_set_queue_capacity(r->s_wheels, 100000);
    imoabc_robot_state_t_subscription_set_queue_capacity(r->s_state, 100000);
    imoabc_planner_status_t_subscription_set_queue_capacity(r->s_status, 100000);
    imoabc_pareto_set_t_subscription_set_queue_capacity(r->s_set, 100000);
    return 0;
}

/* Handle what arrives for ms milliseconds; a lost connection is made again
 * (every 100 ms) meanwhile. */
static void spin(const char *url, int ms)
{
    rec_t *r = &g_rec;
    int64_t end = lt_now_us() + (int64_t)ms * 1000;
    for (;;) {
        int64_t now = lt_now_us();
        int left = (int)((end - now) / 1000);
        if (now >= end) {
            return;
        }
        if (r->lc == NULL || lcm_get_fileno(r->lc) < 0) {
            rec_close(r);
            if (now >= r->next_retry) {
                r->next_retry = now + 100000;
                if (rec_open(r, url) == 0) {
                    continue;
                }
            }
            lt_sleep_ms(left < 20 ? (left > 0 ? left : 1) : 20);
            continue;
        }
        if (r->tcp) {
            imoabc_lcm_tcp_before_read(r->lc);
        }
        if (lcm_handle_timeout(r->lc, left > 0 ? left : 1) < 0) {
            rec_close(r);
        }
    }
}

static int publish(const char *channel, const void *data, unsigned len)
{
    return g_rec.lc != NULL ? lcm_publish(g_rec.lc, channel, data, len) : -1;
}

static const state_t *last_state(void)
{
    return g_rec.nst > 0 ? &g_rec.st[g_rec.nst - 1] : NULL;
}

/* ---- the checks on what was recorded ---- */

static int g_fails;
static int g_measured_disagree;

static void fail(const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    fputs("faults: FAIL: ", stderr);
    vfprintf(stderr, fmt, ap);
    fputc('\n', stderr);
    va_end(ap);
    g_fails++;
}

/* The wheel speeds a state measures: its w1, w2. They must agree with its
 * v and w (inverse kinematics), which the simulator derives from them;
 * a disagreement is counted as a failure once. */
static void measured_wheels(const imoabc_robot_t *rb, const state_t *s, double *w1, double *w2)
{
    static int told;
    double v = s->v * MAP_UNIT_M, half = 0.5 * s->w * rb->track_width_m;
    double i1 = (v + half) / rb->wheel_radius_m, i2 = (v - half) / rb->wheel_radius_m;
    *w1 = s->w1;
    *w2 = s->w2;
    if (!told && (fabs(i1 - s->w1) > 1e-6 || fabs(i2 - s->w2) > 1e-6)) {
        told = 1;
        fprintf(stderr, "faults: FAIL: a state's measured wheels (%.6f, %.6f) rad/s disagree "
                        "with its v, w (%.6f, %.6f)\n", s->w1, s->w2, i1, i2);
        ++g_measured_disagree;
    }
}

typedef struct {
    int commands;        /* checked */
    double worst_ratio;  /* largest |cmd - measured| / its bound */
    double worst_step;   /* largest |dw| between commands one tick apart */
    int steps_checked;
    int bad_measured, bad_step;
    /* the first nonzero command after from_us */
    int first_after;     /* index, -1 when none */
    double first_dw;     /* its |cmd - measured| */
    double first_bound;
    double first_age_ms; /* age of the state it was checked against */
} wheel_check_t;

/* Every command of [c0, c1): against the robot's latest state stamped
 * before it, and against the command before it when one tick apart. */
static void check_wheels(const imoabc_robot_t *rb, int c0, int c1, int64_t from_us,
                         wheel_check_t *out)
{
    const rec_t *r = &g_rec;
    const double tick = 1.0 / CONTROL_HZ, a = rb->max_wheel_accel_rad_s2;
    int i, s = 0;
    memset(out, 0, sizeof *out);
    out->first_after = -1;
    for (i = c0; i < c1; ++i) {
        const cmd_t *c = &r->cmd[i];
        double m1, m2, age, bound, dw;
        /* The latest state stamped at or before the command (utimes are
         * the same wall clock for the daemon and the simulator). */
        while (s + 1 < r->nst && r->st[s + 1].utime <= c->utime) {
            ++s;
        }
        if (r->nst == 0 || r->st[s].utime > c->utime) {
            continue;
        }
        measured_wheels(rb, &r->st[s], &m1, &m2);
        age = 1e-6 * (double)(c->utime - r->st[s].utime);
        bound = a * (tick + age + CMD_SLACK_S) + 1e-9;
        dw = fmax(fabs(c->w1 - m1), fabs(c->w2 - m2));
        out->commands++;
        if (dw / bound > out->worst_ratio) {
            out->worst_ratio = dw / bound;
        }
        if (dw > bound) {
            out->bad_measured++;
            if (out->bad_measured <= 5) {
                fprintf(stderr,
                        "faults: command %d (%.3f, %.3f) rad/s, the robot measured (%.3f, %.3f) "
                        "%.0f ms before: |dw| %.3f > %.3f\n",
                        i, c->w1, c->w2, m1, m2, 1e3 * age, dw, bound);
            }
        }
        if (i > c0) {
            const cmd_t *p = &r->cmd[i - 1];
            double gap = 1e-6 * (double)(c->utime - p->utime);
            if (gap > 0.0 && gap <= 1.5 * tick) {
                double step = fmax(fabs(c->w1 - p->w1), fabs(c->w2 - p->w2));
                out->steps_checked++;
                out->worst_step = fmax(out->worst_step, step);
                if (step > a * tick + 1e-6) {
                    out->bad_step++;
                }
            }
        }
        if (out->first_after < 0 && c->rx >= from_us && (c->w1 != 0.0 || c->w2 != 0.0)) {
            out->first_after = i;
            out->first_dw = dw;
            out->first_bound = bound;
            out->first_age_ms = 1e3 * age;
        }
    }
}

/* ---- the scenario ---- */

typedef struct {
    char bin[4096], work[4096];
    char map[4600], pd_log[4600], sim_log[4600], goal_log[3][4600];
    char url[64];
    int port;
    pid_t hub, pd, sim;
} sys_t;

static pid_t start_daemon(sys_t *y)
{
    char exe[4200];
    char *argv[] = {exe, (char *)"--lcm-url", y->url, (char *)"--status-hz", (char *)"5", NULL};
    snprintf(exe, sizeof exe, "%s/imoabc-plannerd", y->bin);
    return spawn(argv, y->pd_log);
}

static pid_t start_goal(sys_t *y, int k, const char *goal, const char *timeout_s)
{
    char exe[4200];
    char *argv[] = {exe, (char *)"--lcm-url", y->url, (char *)"--map", y->map, (char *)"--goal",
                    (char *)goal, (char *)"--timeout", (char *)timeout_s, NULL};
    snprintf(exe, sizeof exe, "%s/imoabc-goal", y->bin);
    (void)unlink(y->goal_log[k]);
    return spawn(argv, y->goal_log[k]);
}

/* Spin until the daemon reports a map (its status carries map_id >= 0). */
static int wait_daemon_map(sys_t *y, int ms)
{
    int64_t end = lt_now_us() + (int64_t)ms * 1000;
    g_rec.daemon_map_id = -1;
    while (lt_now_us() < end) {
        spin(y->url, 50);
        if (g_rec.daemon_map_id >= 0) {
            return 0;
        }
    }
    return -1;
}

/* Spin until the robot has moved dist map units from where it is now,
 * and is moving; -1 after ms. */
static int wait_driving(sys_t *y, double dist, int ms)
{
    int64_t end = lt_now_us() + (int64_t)ms * 1000;
    const state_t *s = last_state();
    double x0 = s != NULL ? s->x : 0.0, y0 = s != NULL ? s->y : 0.0;
    while (lt_now_us() < end) {
        spin(y->url, 20);
        s = last_state();
        if (s != NULL && hypot(s->x - x0, s->y - y0) >= dist && fabs(s->v) > 5.0) {
            return 0;
        }
    }
    return -1;
}

/* Spin until goal client pid ends; its exit code, or -1 (still running
 * after ms: stopped). */
static int wait_goal(sys_t *y, pid_t pid, int ms)
{
    int64_t end = lt_now_us() + (int64_t)ms * 1000;
    int status;
    while (lt_now_us() < end) {
        spin(y->url, 50);
        if (exited(pid, &status)) {
            return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
        }
    }
    stop_term(pid);
    return -1;
}

typedef struct {
    /* 1: hub */
    double hub_outage_s;
    wheel_check_t w1;
    int goal1_rc;
    double goal1_dist;
    double cmd_before_kill;
    double first_state_v; /* of the robot, after the outage */
    /* 2: daemon */
    double wd_from_last_cmd_s, wd_from_kill_s, wd_brake_s, wd_speed_at_kill;
    int goal2_alive, goal3_rc;
    double goal3_dist;
    wheel_check_t w2;
    /* 3: flood */
    double single_ms, fresh_ms, drain_ms;
    int64_t flood_sent, flood_answered, flood_superseded;
    int fresh_paths;
    /* 4: oversized */
    long rss0, hwm0, rss1, hwm1;
    int64_t size_rejects;
    double big_ms;
    int after_big_paths;
    /* all */
    int sim_status;
    double total_s;
} figures_t;

static double dist_to(const state_t *s, double gx, double gy)
{
    return s != NULL ? hypot(s->x - gx, s->y - gy) : 1e9;
}

/* Request id, starting at (40, 150) for (260, 150), only planned. */
static int send_request(int64_t id)
{
    imoabc_plan_request_t q;
    void *buf;
    int len, rc;
    memset(&q, 0, sizeof q);
    q.utime = 1;
    q.request_id = id;
    q.start_x = 40.0;
    q.start_y = 150.0;
    q.goal_x = 260.0;
    q.goal_y = 150.0;
    q.follow = IMOABC_PLAN_REQUEST_T_FOLLOW_NONE;
    buf = lt_encode_request(&q, &len);
    if (buf == NULL) {
        return -1;
    }
    rc = publish("IMOABC_PLAN_REQUEST", buf, (unsigned)len);
    free(buf);
    return rc;
}

/* Send request id and spin until its set comes: the time in ms, -1 after
 * timeout_ms; the set's paths in *paths. */
static double ask(sys_t *y, int64_t id, int timeout_ms, int *paths)
{
    int64_t t0, end;
    g_rec.watch_id = id;
    g_rec.watch_rx = 0;
    t0 = lt_now_us();
    if (send_request(id) != 0) {
        return -1.0;
    }
    end = t0 + (int64_t)timeout_ms * 1000;
    while (lt_now_us() < end && g_rec.watch_rx == 0) {
        spin(y->url, 5);
    }
    if (g_rec.watch_rx == 0) {
        return -1.0;
    }
    *paths = g_rec.watch_paths;
    return 1e-3 * (double)(g_rec.watch_rx - t0);
}

static void case_hub(sys_t *y, const imoabc_robot_t *rb, figures_t *f)
{
    pid_t goal;
    int c0 = g_rec.ncmd, s0 = 0;
    int64_t t_back;

    printf("faults: 1. the hub killed and restarted while the robot drives\n");
    goal = start_goal(y, 0, "260,150", "40");
    if (goal <= 0 || wait_driving(y, 40.0, 20000) != 0) {
        fail("case 1: the robot did not start driving to the goal");
        stop_term(goal);
        return;
    }
    f->cmd_before_kill = g_rec.ncmd > 0 ? fmax(fabs(g_rec.cmd[g_rec.ncmd - 1].w1),
                                               fabs(g_rec.cmd[g_rec.ncmd - 1].w2))
                                        : 0.0;
    rec_close(&g_rec);
    kill_hard(y->hub);
    {
        /* The port is ours (our hub had it a moment ago), so the hub is
         * taken to be back as soon as it accepts connections, and the
         * listener connects at once: before the daemon, which needs a state
         * from the simulator first, so that it hears the first commands. */
        int64_t t_kill = lt_now_us(), end;
        int status;
        lt_sleep_ms(1000);
        y->hub = spawn_hub(y->port);
        end = lt_now_us() + 20000000;
        while (y->hub > 0 && lt_now_us() < end && g_rec.lc == NULL) {
            if (exited(y->hub, &status)) {
                y->hub = -1;
            } else if (port_open(y->port) && rec_open(&g_rec, y->url) == 0) {
                break;
            } else {
                lt_sleep_ms(5);
            }
        }
        t_back = lt_now_us();
        f->hub_outage_s = 1e-6 * (double)(t_back - t_kill);
    }
    if (y->hub <= 0 || g_rec.lc == NULL) {
        fail("case 1: the hub did not start again on port %d", y->port);
        stop_term(goal);
        return;
    }
    s0 = g_rec.nst;
    f->goal1_rc = wait_goal(y, goal, 40000);
    /* Whatever the goal client says, the daemon drives on: watch its
     * commands until the robot stands at the goal (20 s at most). */
    {
        int64_t end = lt_now_us() + 20000000;
        const state_t *s = last_state();
        while (lt_now_us() < end &&
               !(s != NULL && dist_to(s, 260.0, 150.0) <= 3.0 && s->v == 0.0 && s->w == 0.0)) {
            spin(y->url, 50);
            s = last_state();
        }
    }
    spin(y->url, 300);
    f->goal1_dist = dist_to(last_state(), 260.0, 150.0);
    check_wheels(rb, c0, g_rec.ncmd, t_back, &f->w1);
    if (f->goal1_rc != 0 || !file_has(y->goal_log[0], "REACHED")) {
        fail("case 1: imoabc-goal ended with %d, not 0 with the goal REACHED (see %s)",
             f->goal1_rc, y->goal_log[0]);
    }
    if (f->goal1_dist > 3.0) {
        fail("case 1: the robot stopped %.2f units from the goal (tolerance 3)", f->goal1_dist);
    }
    if (f->w1.first_after < 0) {
        fail("case 1: no wheel command after the hub came back");
    }
    /* The check means something only if the listener heard the robot at
     * rest after the outage, before the daemon drove it again. */
    if (g_rec.nst <= s0 || g_rec.st[s0].v != 0.0 || g_rec.st[s0].w != 0.0) {
        fail("case 1: the first state after the outage is not at rest (v %.2f)",
             g_rec.nst > s0 ? g_rec.st[s0].v : -1.0);
    } else if (f->w1.first_after >= 0 && g_rec.cmd[f->w1.first_after].utime < g_rec.st[s0].utime) {
        fail("case 1: the listener missed the first commands after the outage");
    }
    f->first_state_v = g_rec.nst > s0 ? g_rec.st[s0].v : -1.0;
    if (f->w1.bad_measured > 0 || f->w1.bad_step > 0) {
        fail("case 1: %d commands beyond a tick's acceleration from the measured wheels, %d "
             "steps beyond a tick's acceleration from the command before",
             f->w1.bad_measured, f->w1.bad_step);
    }
}

static void case_daemon(sys_t *y, const imoabc_robot_t *rb, figures_t *f)
{
    pid_t goal;
    int64_t t_kill, t_last_cmd, t_rest = 0, end;
    int c0, st0, i, status;

    printf("faults: 2. the daemon killed (SIGKILL) while the robot drives, then started again\n");
    goal = start_goal(y, 1, "40,150", "60");
    if (goal <= 0 || wait_driving(y, 40.0, 20000) != 0) {
        fail("case 2: the robot did not start driving to the second goal");
        stop_term(goal);
        return;
    }
    f->wd_speed_at_kill = last_state() != NULL ? fabs(last_state()->v) : 0.0;
    kill_hard(y->pd);
    t_kill = lt_now_us();
    y->pd = -1;
    st0 = g_rec.nst;
    /* Commands in flight may still come; the last one is what counts. The
     * robot is at rest from the first state after which every state of
     * the next 2.5 s says v = w = 0 (a corner stop does not count). */
    end = t_kill + 2500000;
    while (lt_now_us() < end) {
        spin(y->url, 20);
    }
    for (i = g_rec.nst - 1; i >= st0 && g_rec.st[i].v == 0.0 && g_rec.st[i].w == 0.0; --i) {
        t_rest = g_rec.st[i].rx;
    }
    if (g_rec.nst <= st0 || i == g_rec.nst - 1) {
        t_rest = 0; /* no state, or still moving at the end */
    }
    t_last_cmd = g_rec.ncmd > 0 ? g_rec.cmd[g_rec.ncmd - 1].rx : t_kill;
    {
        /* The braking from the fastest wheel at the kill. */
        double m1 = 0.0, m2 = 0.0;
        if (st0 > 0) {
            measured_wheels(rb, &g_rec.st[st0 - 1], &m1, &m2);
        }
        f->wd_brake_s = fmax(fabs(m1), fabs(m2)) / rb->max_wheel_accel_rad_s2;
    }
    if (t_rest == 0) {
        fail("case 2: the robot was not at rest 3 s after the daemon was killed");
    } else {
        f->wd_from_last_cmd_s = 1e-6 * (double)(t_rest - t_last_cmd);
        f->wd_from_kill_s = 1e-6 * (double)(t_rest - t_kill);
        if (f->wd_from_last_cmd_s > WHEEL_TIMEOUT_S + f->wd_brake_s + 0.3) {
            fail("case 2: at rest %.3f s after the last command; the watchdog allows %.2f s + "
                 "braking %.3f s (+ 0.3 s slack)", f->wd_from_last_cmd_s, WHEEL_TIMEOUT_S,
                 f->wd_brake_s);
        }
        if (f->wd_from_last_cmd_s < WHEEL_TIMEOUT_S - 0.05) {
            /* The last command was a stop (a corner): not the watchdog's. */
            printf("faults: note: at rest %.3f s after the last command, before the "
                   "watchdog's %.2f s\n", f->wd_from_last_cmd_s, WHEEL_TIMEOUT_S);
        }
    }
    /* The goal client outlives its daemon (it cannot know the daemon is
     * gone); it is stopped here. */
    f->goal2_alive = !exited(goal, &status);
    stop_term(goal);
    if (!f->goal2_alive) {
        fail("case 2: imoabc-goal ended when its daemon was killed");
    }
    /* The daemon again, and a new goal. */
    y->pd = start_daemon(y);
    if (y->pd <= 0 || wait_daemon_map(y, 10000) != 0) {
        fail("case 2: the restarted daemon never reported the map");
        return;
    }
    c0 = g_rec.ncmd;
    goal = start_goal(y, 2, "60,60", "40");
    f->goal3_rc = wait_goal(y, goal, 40000);
    spin(y->url, 300);
    f->goal3_dist = dist_to(last_state(), 60.0, 60.0);
    check_wheels(rb, c0, g_rec.ncmd, 0, &f->w2);
    if (f->goal3_rc != 0 || !file_has(y->goal_log[2], "REACHED")) {
        fail("case 2: the new goal: imoabc-goal ended with %d, not 0 with the goal REACHED "
             "(see %s)", f->goal3_rc, y->goal_log[2]);
    }
    if (f->goal3_dist > 3.0) {
        fail("case 2: the robot stopped %.2f units from the new goal", f->goal3_dist);
    }
    if (f->w2.bad_measured > 0 || f->w2.bad_step > 0) {
        fail("case 2: %d commands beyond a tick's acceleration from the measured wheels, %d "
             "steps", f->w2.bad_measured, f->w2.bad_step);
    }
    for (i = 0; i < g_rec.nst; ++i) {
        if (g_rec.st[i].collision) {
            fail("the simulator reported a collision");
            break;
        }
    }
}

static void case_flood(sys_t *y, figures_t *f)
{
    const int64_t base = 1000000;
    const double seconds = 2.0, rate = 1000.0;
    int64_t t0, next, id = base, end, t_flood_end;
    int paths = 0;

    printf("faults: 3. a flood of valid plan requests at 1 kHz, then a fresh one\n");
    f->single_ms = ask(y, base - 1, 10000, &paths);
    if (f->single_ms < 0.0) {
        fail("case 3: no answer to a single request");
        return;
    }
    g_rec.flood_lo = base;
    g_rec.flood_hi = base + 1000000;
    g_rec.superseded = 0;
    t0 = lt_now_us();
    next = t0;
    end = t0 + (int64_t)(seconds * 1e6);
    while (lt_now_us() < end) {
        int burst = 0;
        while (lt_now_us() >= next && burst < 20) {
            if (send_request(id) == 0) {
                ++id;
            }
            next += (int64_t)(1e6 / rate);
            ++burst;
        }
        spin(y->url, 0);
        if (g_rec.lc != NULL && next > lt_now_us() + 200) {
            struct timespec ts = {0, 200000L};
            nanosleep(&ts, NULL);
        }
    }
    t_flood_end = lt_now_us();
    f->flood_sent = id - base;
    g_rec.flood_hi = id;
    f->fresh_ms = ask(y, base - 2, 20000, &f->fresh_paths);
    /* The rest of the flood's answers (superseded ones come before). */
    end = lt_now_us() + 5000000;
    while (lt_now_us() < end && g_rec.flood_answered < f->flood_sent) {
        spin(y->url, 20);
    }
    f->flood_answered = g_rec.flood_answered;
    f->flood_superseded = g_rec.superseded;
    f->drain_ms = g_rec.flood_last_rx > 0 ? 1e-3 * (double)(g_rec.flood_last_rx - t_flood_end)
                                          : -1.0;
    if (f->fresh_ms < 0.0) {
        fail("case 3: the fresh request after the flood had no answer within 20 s");
    } else if (f->fresh_ms > FLOOD_BOUND_MS) {
        fail("case 3: the fresh request was answered after %.0f ms (bound %.0f ms)", f->fresh_ms,
             FLOOD_BOUND_MS);
    }
    if (f->fresh_paths < 1) {
        fail("case 3: the fresh request's set holds no path");
    }
}

static void case_oversized(sys_t *y, figures_t *f)
{
    const size_t mib = (size_t)1 << 20;
    size_t sizes[3] = {9 * mib, 64 * mib, 256 * mib};
    unsigned char *junk;
    int64_t t0, end;
    int k, paths = 0;

    printf("faults: 4. map payloads of 9, 64 and 256 MiB and a request of 16 MiB\n");
    f->rss0 = proc_kb(y->pd, "VmRSS");
    f->hwm0 = proc_kb(y->pd, "VmHWM");
    junk = calloc(1, sizes[2]);
    if (junk == NULL) {
        fail("case 4: no memory for the payload");
        return;
    }
    /* The first one a real map message of 3100 x 3100 cells (9.2 MiB),
     * the others zeros. */
    {
        imoabc_occupancy_map_t m;
        int8_t *cells = calloc(3100u * 3100u, 1);
        float layer = 0.0f;
        int n = -1;
        memset(&m, 0, sizeof m);
        m.width = 3100;
        m.height = 3100;
        m.resolution = 1.0;
        m.num_cells = 3100 * 3100;
        m.layer_cost = &layer;
        m.name = (char *)"oversized";
        if (cells != NULL) {
            m.cells = cells;
            n = imoabc_occupancy_map_t_encode(junk, 0, (int)sizes[2], &m);
        }
        free(cells);
        if (n <= 0) {
            fail("case 4: cannot encode the 3100 x 3100 map");
            free(junk);
            return;
        }
        sizes[0] = (size_t)n;
        memset(junk + n, 0, 64);
    }
    g_rec.size_rejects = 0;
    t0 = lt_now_us();
    for (k = 0; k < 3; ++k) {
        if (publish("IMOABC_MAP", junk, (unsigned)sizes[k]) != 0) {
            fail("case 4: publishing %zu MiB failed", sizes[k] / mib);
        }
        spin(y->url, 0);
    }
    if (publish("IMOABC_PLAN_REQUEST", junk, (unsigned)(16 * mib)) != 0) {
        fail("case 4: publishing the 16 MiB request failed");
    }
    free(junk);
    end = lt_now_us() + 30000000;
    while (lt_now_us() < end && g_rec.size_rejects < 4) {
        spin(y->url, 20);
    }
    f->big_ms = 1e-3 * (double)(lt_now_us() - t0);
    f->size_rejects = g_rec.size_rejects;
    if (ask(y, 999990, 10000, &paths) < 0.0) {
        fail("case 4: no answer to a request after the oversized payloads");
    }
    f->after_big_paths = paths;
    f->rss1 = proc_kb(y->pd, "VmRSS");
    f->hwm1 = proc_kb(y->pd, "VmHWM");
    if (f->size_rejects != 4) {
        fail("case 4: %lld of 4 oversized payloads refused with CODE_SIZE",
             (long long)f->size_rejects);
    }
    if (f->hwm1 < 0 || f->hwm1 > HWM_BOUND_KB) {
        fail("case 4: the daemon's peak resident set is %ld kB (bound %ld kB)", f->hwm1,
             HWM_BOUND_KB);
    }
    if (f->rss1 < 0 || f->rss1 - f->rss0 > RSS_GROWTH_KB) {
        fail("case 4: the daemon's resident set grew from %ld to %ld kB", f->rss0, f->rss1);
    }
}

static void report(FILE *o, const figures_t *f)
{
    const cmd_t *c1 = f->w1.first_after >= 0 ? &g_rec.cmd[f->w1.first_after] : NULL;
    fprintf(o, "| case | figure |\n|---|---|\n");
    fprintf(o, "| 1. hub killed while driving (commands of %.1f rad/s), back after | %.2f s |\n",
            f->cmd_before_kill, f->hub_outage_s);
    if (c1 != NULL) {
        fprintf(o, "| 1. first nonzero command after the hub came back | (%.2f, %.2f) rad/s, "
                   "%.2f rad/s from the measured wheels (bound %.2f: 60 rad/s^2 x (50 ms + "
                   "state age %.0f ms + %.0f ms)) |\n",
                c1->w1, c1->w2, f->w1.first_dw, f->w1.first_bound, f->w1.first_age_ms,
                1e3 * CMD_SLACK_S);
    }
    fprintf(o, "| 1. commands checked; largest step between ticks; worst / bound | %d; %.2f "
               "rad/s (limit 3.00); %.2f |\n",
            f->w1.commands, f->w1.worst_step, f->w1.worst_ratio);
    fprintf(o, "| 1. goal after the outage | imoabc-goal exit %d, robot %.2f units from it |\n",
            f->goal1_rc, f->goal1_dist);
    fprintf(o, "| 2. daemon SIGKILLed at %.1f units/s: at rest after the last command, after "
               "the kill | %.3f s, %.3f s (watchdog 0.5 s + braking %.3f s) |\n",
            f->wd_speed_at_kill, f->wd_from_last_cmd_s, f->wd_from_kill_s, f->wd_brake_s);
    fprintf(o, "| 2. new goal after the restart | imoabc-goal exit %d, robot %.2f units from "
               "it; largest step %.2f rad/s, worst / bound %.2f |\n",
            f->goal3_rc, f->goal3_dist, f->w2.worst_step, f->w2.worst_ratio);
    fprintf(o, "| 3. one request alone (default budget) | %.1f ms |\n", f->single_ms);
    fprintf(o, "| 3. flood: sent, answered, superseded | %lld in 2 s, %lld, %lld |\n",
            (long long)f->flood_sent, (long long)f->flood_answered,
            (long long)f->flood_superseded);
    fprintf(o, "| 3. fresh request after the flood answered in | %.1f ms (bound %.0f ms), %d "
               "paths |\n",
            f->fresh_ms, FLOOD_BOUND_MS, f->fresh_paths);
    fprintf(o, "| 3. last flood answer after the flood's end | %.1f ms |\n", f->drain_ms);
    fprintf(o, "| 4. refused with CODE_SIZE (9, 64, 256 MiB maps, 16 MiB request) | %lld of 4, "
               "in %.0f ms |\n",
            (long long)f->size_rejects, f->big_ms);
    fprintf(o, "| 4. daemon VmRSS before, after; VmHWM before, after | %ld kB, %ld kB; %ld kB, "
               "%ld kB (bound %ld kB) |\n",
            f->rss0, f->rss1, f->hwm0, f->hwm1, HWM_BOUND_KB);
    fprintf(o, "| simulator exit status (2 = collision) | %d |\n", f->sim_status);
    fprintf(o, "| wall time | %.1f s |\n", f->total_s);
}

/* Every command and state recorded, for a look after a failure:
 * wheels.csv and states.csv in the work directory (times in s from t0). */
static void dump(const sys_t *y, int64_t t0_wall)
{
    char path[4700];
    FILE *o;
    int i;
    snprintf(path, sizeof path, "%s/wheels.csv", y->work);
    o = fopen(path, "w");
    if (o != NULL) {
        fprintf(o, "t,rx,request_id,w1,w2\n");
        for (i = 0; i < g_rec.ncmd; ++i) {
            const cmd_t *c = &g_rec.cmd[i];
            fprintf(o, "%.4f,%.4f,%lld,%.4f,%.4f\n", 1e-6 * (double)(c->utime - t0_wall),
                    1e-6 * (double)c->rx, (long long)c->request_id, c->w1, c->w2);
        }
        fclose(o);
    }
    snprintf(path, sizeof path, "%s/states.csv", y->work);
    o = fopen(path, "w");
    if (o != NULL) {
        fprintf(o, "t,rx,x,y,theta,v,w,w1,w2,collision\n");
        for (i = 0; i < g_rec.nst; ++i) {
            const state_t *s = &g_rec.st[i];
            fprintf(o, "%.4f,%.4f,%.3f,%.3f,%.4f,%.3f,%.4f,%.4f,%.4f,%d\n",
                    1e-6 * (double)(s->utime - t0_wall), 1e-6 * (double)s->rx, s->x, s->y,
                    s->theta, s->v, s->w, s->w1, s->w2, s->collision);
        }
        fclose(o);
    }
}

int main(int argc, char **argv)
{
    sys_t y;
    figures_t f;
    imoabc_robot_t rb;
    const char *out_path = NULL;
    struct stat stt;
    int i, k;
    int64_t t_start = lt_now_us();
    FILE *mf;

    memset(&y, 0, sizeof y);
    memset(&f, 0, sizeof f);
    snprintf(y.work, sizeof y.work, ".");
    for (i = 1; i < argc; ++i) {
        if (strcmp(argv[i], "--bin") == 0 && i + 1 < argc) {
            snprintf(y.bin, sizeof y.bin, "%s", argv[++i]);
        } else if (strcmp(argv[i], "--work") == 0 && i + 1 < argc) {
            snprintf(y.work, sizeof y.work, "%s", argv[++i]);
        } else if (strcmp(argv[i], "--out") == 0 && i + 1 < argc) {
            out_path = argv[++i];
        } else {
            fprintf(stderr, "usage: faults --bin DIR [--work DIR] [--out FILE]\n");
            return 2;
        }
    }
    if (y.bin[0] == '\0') {
        fprintf(stderr, "faults: --bin DIR (the programs) is required\n");
        return 2;
    }
    if (stat(g_jar, &stt) != 0 || system("java -version >/dev/null 2>&1") != 0) {
        printf("faults: SKIP (no Java or %s)\n", g_jar);
        return 77;
    }
    signal(SIGPIPE, SIG_IGN);
    (void)mkdir(y.work, 0755);
    snprintf(y.map, sizeof y.map, "%s/faults.map", y.work);
    snprintf(y.pd_log, sizeof y.pd_log, "%s/plannerd.log", y.work);
    snprintf(y.sim_log, sizeof y.sim_log, "%s/sim.log", y.work);
    snprintf(g_hub_log, sizeof g_hub_log, "%s/hub.log", y.work);
    for (k = 0; k < 3; ++k) {
        snprintf(y.goal_log[k], sizeof y.goal_log[k], "%s/goal%d.log", y.work, k + 1);
    }
    (void)unlink(y.pd_log);
    (void)unlink(y.sim_log);
    mf = fopen(y.map, "w");
    if (mf == NULL) {
        fprintf(stderr, "faults: cannot write %s\n", y.map);
        return 1;
    }
    /* 300 x 300 units, a block between start and goal. */
    fputs("imoabc-map 1\nname faults\nsize 300 300\nresolution 10\norigin 0 0\n"
          "start 40 150\ngoal 260 150\nrect 130 110 170 190\n",
          mf);
    fclose(mf);
    imoabc_robot_default(&rb);
    g_rec.cmd = calloc(MAX_CMDS, sizeof *g_rec.cmd);
    g_rec.st = calloc(MAX_STATES, sizeof *g_rec.st);
    if (g_rec.cmd == NULL || g_rec.st == NULL) {
        return 1;
    }

    for (k = 0; k < 5 && y.hub <= 0; ++k) {
        y.port = lt_free_port();
        y.hub = y.port > 0 ? start_hub(y.port) : -1;
    }
    if (y.hub <= 0) {
        fprintf(stderr, "faults: the hub did not start\n");
        return 1;
    }
    snprintf(y.url, sizeof y.url, "tcpq://127.0.0.1:%d", y.port);
    printf("faults: hub on %s\n", y.url);
    y.pd = start_daemon(&y);
    {
        char exe[4200];
        char *argv_sim[] = {exe, (char *)"--map", y.map, (char *)"--lcm-url", y.url,
                            (char *)"--wheel-timeout", (char *)"0.5", NULL};
        snprintf(exe, sizeof exe, "%s/imoabc-sim", y.bin);
        y.sim = spawn(argv_sim, y.sim_log);
    }
    if (y.pd <= 0 || y.sim <= 0 || wait_daemon_map(&y, 15000) != 0) {
        fail("the daemon and the simulator did not come up (see %s, %s)", y.pd_log, y.sim_log);
    } else {
        case_hub(&y, &rb, &f);
        case_daemon(&y, &rb, &f);
        if (y.pd > 0) {
            case_flood(&y, &f);
            case_oversized(&y, &f);
        }
    }
    rec_close(&g_rec);
    f.sim_status = -1;
    {
        int st = stop_term(y.sim);
        f.sim_status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
        if (f.sim_status != 0) {
            fail("the simulator ended with %d (2: a collision)", f.sim_status);
        }
    }
    stop_term(y.pd);
    stop_term(y.hub);
    for (i = 0; i < MAX_SPAWNED; ++i) {
        if (g_spawned[i] > 0) {
            stop_term(g_spawned[i]);
        }
    }
    f.total_s = 1e-6 * (double)(lt_now_us() - t_start);
    dump(&y, g_rec.nst > 0 ? g_rec.st[0].utime : 0);
    {
        FILE *o = out_path != NULL ? fopen(out_path, "w") : NULL;
        report(o != NULL ? o : stdout, &f);
        if (o != NULL) {
            fclose(o);
        }
    }
    free(g_rec.cmd);
    free(g_rec.st);
    g_fails += g_measured_disagree;
    printf("faults: %s (%.1f s)\n", g_fails == 0 ? "PASS" : "FAIL", f.total_s);
    return g_fails == 0 ? 0 : 1;
}
