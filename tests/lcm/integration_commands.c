/*
 * integration_commands.c - robot commands (robot_command_t, docs/lcm.md)
 * with the real processes on tcpq://127.0.0.1:<free port>: the LCM hub,
 * imoabc-plannerd, imoabc-sim, imoabc-goal for the goals and imoabc-goal
 * --cancel / --stop / --resume / --estop / --release for the commands.
 * This program listens: it records every wheel command the daemon
 * publishes, every robot state the simulator publishes (with the wheel
 * speeds it measured) and the daemon's acknowledgements. On an open map,
 * 500 x 500 units, the robot from (50, 250) to (450, 250) and back:
 *   1. CANCEL mid-path, at speed: acknowledged about the goal; the goal's
 *      client exits 6 (cancelled); every wheel command after the
 *      acknowledgement brakes (each no larger than the one before, within
 *      one control period's acceleration of it), the last is zero and no
 *      command for that request follows; the measured wheels never speed
 *      up again and are at zero within one control period plus the
 *      braking from the fastest wheel at the limit (plus a state period
 *      and slack for the hub), and stay there;
 *   2. STOP mid-path: the same brake and rest, the robot held still for a
 *      second; RESUME: the same goal's client reports it REACHED;
 *   3. ESTOP mid-path: the simulator's next state has its measured wheels
 *      at zero, from a speed no acceleration limit could stop in one state
 *      period; the daemon sends its one zero command before the
 *      acknowledgement and nothing after; wheel commands sent meanwhile
 *      (by this test) move nothing, a new goal is refused (exit 3,
 *      "emergency stop in force"); after RELEASE the simulator obeys wheel
 *      commands again.
 * Every process it starts it stops by PID. Skips without Java or lcm.jar.
 */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <lcm/lcm.h>

#include "lcm/lcmtest.h"

#define LCM_JAR "/usr/share/java/lcm.jar"
/* The robot and the rates as the programs run by default. */
#define CONTROL_HZ 20.0
#define STATE_HZ 50.0
#define ACCEL 60.0  /* rad/s^2, the default wheel acceleration limit */
#define SLACK_S 0.1 /* scheduling and the hub, in the stop bounds */
#define MAX_CMDS 40000
#define MAX_STATES 60000
#define MAX_SPAWNED 16

static char g_dir[512];
static char g_bin[700];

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
    pid_t pid;
    (void)unlink(log);
    pid = lt_spawn(argv, log);
    assert_true(pid > 0);
    remember(pid, 1);
    return pid;
}

static int reaped(pid_t pid, int *status)
{
    if (pid > 0 && waitpid(pid, status, WNOHANG) == pid) {
        remember(pid, 0);
        return 1;
    }
    return 0;
}

static void stop(pid_t pid)
{
    if (pid > 0) {
        remember(pid, 0);
        lt_stop(pid);
    }
}

static void dump_records(void);

static int stop_leftovers(void **state)
{
    int i;
    (void)state;
    dump_records(); /* when a failed assertion left them */
    for (i = 0; i < MAX_SPAWNED; ++i) {
        if (g_spawned[i] > 0) {
            stop(g_spawned[i]);
        }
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

/* A hub of our own: its PID, its URL into url. A port free when checked
 * may be taken before the hub binds it; the hub then logs a
 * BindException, ours a "clients" line each second. */
static pid_t start_hub(char *url, size_t len, const char *log)
{
    int k, i, status;
    for (k = 0; k < 5; ++k) {
        char p[16];
        char *argv[] = {(char *)"java", (char *)"-cp", (char *)LCM_JAR,
                        (char *)"lcm.lcm.TCPService", p, NULL};
        int port = lt_free_port();
        pid_t pid;
        snprintf(p, sizeof p, "%d", port);
        pid = spawn(argv, log);
        for (i = 0; i < 200; ++i) {
            if (file_has(log, "Exception") || reaped(pid, &status)) {
                break;
            }
            if (file_has(log, "clients") && lt_wait_port(port, 10) == 0) {
                snprintf(url, len, "tcpq://127.0.0.1:%d", port);
                return pid;
            }
            lt_sleep_ms(50);
        }
        stop(pid);
    }
    fail_msg("no tcpq hub of ours came up");
    return -1;
}

/* ---- the listener ---- */

typedef struct {
    int64_t utime, request_id;
    double w1, w2;
} cmd_t;

typedef struct {
    int64_t utime;
    double x, y, v, w, w1, w2;
} state_t;

typedef struct {
    lcm_t *lc;
    imoabc_wheel_speeds_t_subscription_t *s_wheels;
    imoabc_robot_state_t_subscription_t *s_state;
    imoabc_planner_status_t_subscription_t *s_status;
    cmd_t *cmd;
    int ncmd;
    state_t *st;
    int nst;
    int64_t map_id;
    int64_t watch_command; /* the command whose answer is awaited */
    int answered;          /* 1 acknowledged, -1 refused */
    imoabc_planner_status_t answer; /* its strings not kept */
    char answer_reason[256];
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
        s->x = m->x;
        s->y = m->y;
        s->v = m->v;
        s->w = m->w;
        s->w1 = m->w1;
        s->w2 = m->w2;
    }
}

static void on_status(const lcm_recv_buf_t *rb, const char *ch,
                      const imoabc_planner_status_t *m, void *user)
{
    rec_t *r = user;
    (void)rb;
    (void)ch;
    r->map_id = m->map_id;
    if (r->answered == 0 && m->command_id == r->watch_command &&
        (m->event == IMOABC_PLANNER_STATUS_T_EVENT_COMMAND ||
         m->event == IMOABC_PLANNER_STATUS_T_EVENT_REJECTED)) {
        r->answered = m->event == IMOABC_PLANNER_STATUS_T_EVENT_COMMAND ? 1 : -1;
        r->answer = *m;
        r->answer.channel = NULL;
        r->answer.reason = NULL;
        snprintf(r->answer_reason, sizeof r->answer_reason, "%s",
                 m->reason != NULL ? m->reason : "");
    }
}

static void rec_open(const char *url)
{
    rec_t *r = &g_rec;
    r->lc = lcm_create(url);
    assert_non_null(r->lc);
    assert_true(lcm_get_fileno(r->lc) >= 0);
    r->s_wheels = imoabc_wheel_speeds_t_subscribe(r->lc, "IMOABC_WHEEL_SPEEDS", on_wheels, r);
    r->s_state = imoabc_robot_state_t_subscribe(r->lc, "IMOABC_ROBOT_STATE", on_state, r);
    r->s_status =
        imoabc_planner_status_t_subscribe(r->lc, "IMOABC_PLANNER_STATUS", on_status, r);
    imoabc_wheel_speeds_t_subscription_set_queue_capacity(r->s_wheels, 100000);
    imoabc_robot_state_t_subscription_set_queue_capacity(r->s_state, 100000);
    imoabc_planner_status_t_subscription_set_queue_capacity(r->s_status, 100000);
    r->map_id = -1;
}

static void rec_close(void)
{
    rec_t *r = &g_rec;
    if (r->lc != NULL) {
        imoabc_wheel_speeds_t_unsubscribe(r->lc, r->s_wheels);
        imoabc_robot_state_t_unsubscribe(r->lc, r->s_state);
        imoabc_planner_status_t_unsubscribe(r->lc, r->s_status);
        lcm_destroy(r->lc);
        r->lc = NULL;
    }
}

static void spin_ms(int ms)
{
    int64_t end = lt_now_us() + (int64_t)ms * 1000;
    while (lt_now_us() < end) {
        int left = (int)((end - lt_now_us()) / 1000);
        assert_true(lcm_handle_timeout(g_rec.lc, left > 0 ? left : 1) >= 0);
    }
}

static const state_t *last_state(void)
{
    return g_rec.nst > 0 ? &g_rec.st[g_rec.nst - 1] : NULL;
}

static double wheel_peak(const state_t *s)
{
    return fmax(fabs(s->w1), fabs(s->w2));
}

/* Spin until the robot drives at more than speed map units/s, at least
 * dist from where it was; 0, or -1 after ms. */
static int wait_driving(double speed, double dist, int ms)
{
    int64_t end = lt_now_us() + (int64_t)ms * 1000;
    const state_t *s = last_state();
    double x0 = s != NULL ? s->x : 0.0, y0 = s != NULL ? s->y : 0.0;
    while (lt_now_us() < end) {
        spin_ms(20);
        s = last_state();
        if (s != NULL && fabs(s->v) > speed && hypot(s->x - x0, s->y - y0) >= dist) {
            return 0;
        }
    }
    return -1;
}

/* imoabc-goal with args after --lcm-url url (NULL-terminated, at most 8),
 * its output in log. */
static pid_t start_goal(const char *url, const char *const *args, const char *log)
{
    char exe[800];
    char *argv[12];
    int k;
    snprintf(exe, sizeof exe, "%s/imoabc-goal", g_bin);
    argv[0] = exe;
    argv[1] = (char *)"--lcm-url";
    argv[2] = (char *)(uintptr_t)url;
    for (k = 0; k < 8 && args[k] != NULL; ++k) {
        argv[3 + k] = (char *)(uintptr_t)args[k];
    }
    argv[3 + k] = NULL;
    return spawn(argv, log);
}

/* Spin until pid ends (ms at most): its exit status, -1 when it did not. */
static int wait_exit(pid_t pid, int ms)
{
    int64_t end = lt_now_us() + (int64_t)ms * 1000;
    int status;
    while (lt_now_us() < end) {
        spin_ms(20);
        if (reaped(pid, &status)) {
            return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
        }
    }
    stop(pid);
    return -1;
}

/* imoabc-goal --FLAG --command-id id: it exits 0 on the daemon's
 * acknowledgement, which the listener hears too. */
static void command(const char *url, const char *flag, int64_t id, const char *log)
{
    char ids[32];
    const char *args[4];
    pid_t pid;
    int i, rc;
    snprintf(ids, sizeof ids, "%lld", (long long)id);
    args[0] = flag;
    args[1] = "--command-id";
    args[2] = ids;
    args[3] = NULL;
    g_rec.watch_command = id;
    g_rec.answered = 0;
    pid = start_goal(url, args, log);
    rc = wait_exit(pid, 10000);
    for (i = 0; i < 50 && g_rec.answered == 0; ++i) {
        spin_ms(20);
    }
    if (rc != 0 || g_rec.answered != 1 || !file_has(log, "ACKNOWLEDGED")) {
        fail_msg("%s (command %lld): imoabc-goal exited %d, answer %d '%s' (see %s)", flag,
                 (long long)id, rc, g_rec.answered, g_rec.answer_reason, log);
    }
}

/* What a stop (CANCEL or STOP) did, from the records: the wheel commands
 * stamped after the acknowledgement brake, the last at zero and nothing
 * for the request after; the measured wheels only slow and are at rest
 * within the bound. */
typedef struct {
    int64_t request;   /* the goal's, from its wheel commands */
    double peak;       /* fastest measured wheel at the acknowledgement, rad/s */
    double rest_s;     /* acknowledgement to the first state at rest */
    double bound_s;
    int brake_cmds;    /* commands after the acknowledgement */
    double worst_step; /* largest change between two of them */
} stop_t;

static void check_stop(int c0, int s0, int64_t ack_utime, stop_t *out)
{
    const double step = ACCEL / CONTROL_HZ + 1e-6;
    const rec_t *r = &g_rec;
    double p1 = 0.0, p2 = 0.0, prev_peak = -1.0;
    int i, zero = -1, prev = -1, rest = -1;

    memset(out, 0, sizeof *out);
    out->request = -1;
    /* From the command before c0: the acknowledgement may come within a
     * control period of the moment c0 was taken. */
    for (i = c0 > 0 ? c0 - 1 : 0; i < r->ncmd; ++i) {
        const cmd_t *c = &r->cmd[i];
        if (c->utime < ack_utime) {
            prev = i;
            out->request = c->request_id;
            continue;
        }
        if (prev < 0) {
            fail_msg("no wheel command before the acknowledgement");
        }
        if (out->brake_cmds == 0) {
            p1 = r->cmd[prev].w1;
            p2 = r->cmd[prev].w2;
        }
        out->brake_cmds++;
        if (zero >= 0 || c->request_id != out->request) {
            fail_msg("wheel command (%g, %g) for request %lld after the brake reached zero",
                     c->w1, c->w2, (long long)c->request_id);
        }
        out->worst_step = fmax(out->worst_step, fmax(fabs(c->w1 - p1), fabs(c->w2 - p2)));
        if (fabs(c->w1) > fabs(p1) + 1e-9 || fabs(c->w2) > fabs(p2) + 1e-9 ||
            fabs(c->w1 - p1) > step || fabs(c->w2 - p2) > step) {
            fail_msg("wheel command (%g, %g) after (%g, %g): no brake step of at most %g rad/s",
                     c->w1, c->w2, p1, p2, step);
        }
        if (c->w1 == 0.0 && c->w2 == 0.0) {
            zero = i;
        }
        p1 = c->w1;
        p2 = c->w2;
    }
    if (zero < 0) {
        fail_msg("the brake never commanded zero (%d commands after the acknowledgement)",
                 out->brake_cmds);
    }
    for (i = s0 > 0 ? s0 - 1 : 0; i < r->nst; ++i) { /* from the state before s0, as above */
        const state_t *s = &r->st[i];
        if (s->utime <= ack_utime) {
            out->peak = wheel_peak(s);
            continue;
        }
        if (prev_peak >= 0.0 && wheel_peak(s) > prev_peak + 1e-9) {
            fail_msg("the measured wheels sped up after the acknowledgement: %g after %g rad/s",
                     wheel_peak(s), prev_peak);
        }
        prev_peak = wheel_peak(s);
        if (rest < 0 && s->w1 == 0.0 && s->w2 == 0.0) {
            rest = i;
        }
        if (rest >= 0 && (s->w1 != 0.0 || s->w2 != 0.0 || s->v != 0.0 || s->w != 0.0 ||
                          s->x != r->st[rest].x || s->y != r->st[rest].y)) {
            fail_msg("the robot moved again after it came to rest");
        }
    }
    if (rest < 0) {
        fail_msg("the robot's measured wheels never came to zero");
    }
    out->rest_s = 1e-6 * (double)(r->st[rest].utime - ack_utime);
    out->bound_s = 1.0 / CONTROL_HZ + out->peak / ACCEL + 1.0 / STATE_HZ + SLACK_S;
    if (out->rest_s > out->bound_s) {
        fail_msg("at rest %.3f s after the acknowledgement; bound %.3f s (one control period "
                 "%.3f + braking %.3f from %.2f rad/s + a state period + %.2f)",
                 out->rest_s, out->bound_s, 1.0 / CONTROL_HZ, out->peak / ACCEL, out->peak,
                 SLACK_S);
    }
}

/* Every command and state recorded, for a look after a failure:
 * integration_commands.wheels.csv and .states.csv next to this binary. */
static void dump(void)
{
    char path[700];
    FILE *o;
    int i;
    int64_t t0 = g_rec.nst > 0 ? g_rec.st[0].utime : 0;
    snprintf(path, sizeof path, "%s/integration_commands.wheels.csv", g_dir);
    o = fopen(path, "w");
    if (o != NULL) {
        fprintf(o, "t,request_id,w1,w2\n");
        for (i = 0; i < g_rec.ncmd; ++i) {
            fprintf(o, "%.4f,%lld,%.4f,%.4f\n", 1e-6 * (double)(g_rec.cmd[i].utime - t0),
                    (long long)g_rec.cmd[i].request_id, g_rec.cmd[i].w1, g_rec.cmd[i].w2);
        }
        fclose(o);
    }
    snprintf(path, sizeof path, "%s/integration_commands.states.csv", g_dir);
    o = fopen(path, "w");
    if (o != NULL) {
        fprintf(o, "t,x,y,v,w,w1,w2\n");
        for (i = 0; i < g_rec.nst; ++i) {
            const state_t *s = &g_rec.st[i];
            fprintf(o, "%.4f,%.3f,%.3f,%.3f,%.4f,%.4f,%.4f\n", 1e-6 * (double)(s->utime - t0),
                    s->x, s->y, s->v, s->w, s->w1, s->w2);
        }
        fclose(o);
    }
}

static void dump_records(void)
{
    if (g_rec.cmd != NULL && g_rec.st != NULL) {
        dump();
        free(g_rec.cmd);
        free(g_rec.st);
        g_rec.cmd = NULL;
        g_rec.st = NULL;
    }
}

typedef struct {
    char url[64], map[700], hub_log[700], pd_log[700], sim_log[700];
    pid_t hub, pd, sim;
} sys_t;

static void sys_start(sys_t *y)
{
    char pd[800], sim[800];
    FILE *f;
    int i;
    snprintf(y->map, sizeof y->map, "%s/integration_commands.map", g_dir);
    snprintf(y->hub_log, sizeof y->hub_log, "%s/integration_commands.hub.log", g_dir);
    snprintf(y->pd_log, sizeof y->pd_log, "%s/integration_commands.plannerd.log", g_dir);
    snprintf(y->sim_log, sizeof y->sim_log, "%s/integration_commands.sim.log", g_dir);
    snprintf(pd, sizeof pd, "%s/imoabc-plannerd", g_bin);
    snprintf(sim, sizeof sim, "%s/imoabc-sim", g_bin);
    f = fopen(y->map, "w");
    assert_non_null(f);
    fputs("imoabc-map 1\nname open\nsize 500 500\nresolution 10\norigin 0 0\n"
          "start 50 250\ngoal 450 250\nrect 200 400 300 450\n",
          f);
    fclose(f);
    y->hub = start_hub(y->url, sizeof y->url, y->hub_log);
    rec_open(y->url);
    {
        char *argv[] = {pd, (char *)"--lcm-url", y->url, (char *)"--status-hz", (char *)"5",
                        NULL};
        y->pd = spawn(argv, y->pd_log);
    }
    {
        char *argv[] = {sim, (char *)"--map", y->map, (char *)"--lcm-url", y->url, NULL};
        y->sim = spawn(argv, y->sim_log);
    }
    for (i = 0; i < 300 && (g_rec.map_id < 0 || g_rec.nst == 0); ++i) {
        spin_ms(50);
    }
    if (g_rec.map_id < 0 || g_rec.nst == 0) {
        fail_msg("the daemon and the simulator did not come up (see %s, %s)", y->pd_log,
                 y->sim_log);
    }
}

static void sys_stop(sys_t *y)
{
    int status = -1;
    rec_close();
    if (y->sim > 0) {
        remember(y->sim, 0);
        kill(y->sim, SIGTERM);
        if (waitpid(y->sim, &status, 0) == y->sim) {
            /* The simulator's verdict: 0, no collision. */
            assert_true(WIFEXITED(status));
            assert_int_equal(WEXITSTATUS(status), 0);
        }
    }
    stop(y->pd);
    stop(y->hub);
}

/* A goal's client towards goal "X,Y", its output in log. */
static pid_t goal_to(const sys_t *y, const char *goal, const char *timeout_s, const char *log)
{
    const char *args[] = {"--goal", goal, "--timeout", timeout_s, NULL};
    return start_goal(y->url, args, log);
}

/* Publish wheel commands (w, w) at 20 Hz for ms, as a stray sender. */
static void stray_wheels(double w, int ms)
{
    int64_t end = lt_now_us() + (int64_t)ms * 1000;
    while (lt_now_us() < end) {
        imoabc_wheel_speeds_t m;
        memset(&m, 0, sizeof m);
        m.w1 = w;
        m.w2 = w;
        assert_int_equal(imoabc_wheel_speeds_t_publish(g_rec.lc, "IMOABC_WHEEL_SPEEDS", &m), 0);
        spin_ms(50);
    }
}

static void test_commands_mid_path(void **state)
{
    char log_goal[3][700], log_cmd[700], log_refused[700];
    sys_t y;
    stop_t st;
    pid_t goal;
    int c0, s0, k, rc;
    (void)state;

    if (access(LCM_JAR, R_OK) != 0 || system("java -version >/dev/null 2>&1") != 0) {
        skip();
    }
    for (k = 0; k < 3; ++k) {
        snprintf(log_goal[k], sizeof log_goal[k], "%s/integration_commands.goal%d.log", g_dir,
                 k + 1);
    }
    snprintf(log_cmd, sizeof log_cmd, "%s/integration_commands.command.log", g_dir);
    snprintf(log_refused, sizeof log_refused, "%s/integration_commands.refused.log", g_dir);
    memset(&y, 0, sizeof y);
    g_rec.cmd = calloc(MAX_CMDS, sizeof *g_rec.cmd);
    g_rec.st = calloc(MAX_STATES, sizeof *g_rec.st);
    assert_non_null(g_rec.cmd);
    assert_non_null(g_rec.st);
    sys_start(&y);

    /* 1. CANCEL at speed. */
    goal = goal_to(&y, "450,250", "60", log_goal[0]);
    assert_int_equal(wait_driving(20.0, 30.0, 20000), 0);
    c0 = g_rec.ncmd;
    s0 = g_rec.nst;
    command(y.url, "--cancel", 9001, log_cmd);
    assert_int_equal(g_rec.answer.state, IMOABC_PLANNER_STATUS_T_STATE_IDLE);
    spin_ms(2000);
    check_stop(c0, s0, g_rec.answer.utime, &st);
    assert_true(g_rec.answer.request_id == st.request && st.request >= 0);
    print_message("cancel: from %.2f rad/s at rest %.3f s after the acknowledgement (bound "
                  "%.3f s); %d brake commands, largest step %.2f rad/s (limit %.2f)\n",
                  st.peak, st.rest_s, st.bound_s, st.brake_cmds, st.worst_step,
                  ACCEL / CONTROL_HZ);
    assert_true(st.peak > 5.0); /* it was a stop from speed */
    rc = wait_exit(goal, 5000);
    assert_int_equal(rc, 6);
    assert_true(file_has(log_goal[0], "CANCELLED"));

    /* 2. STOP, held, RESUME: the goal is reached. */
    goal = goal_to(&y, "450,250", "90", log_goal[1]);
    assert_int_equal(wait_driving(20.0, 30.0, 20000), 0);
    c0 = g_rec.ncmd;
    s0 = g_rec.nst;
    command(y.url, "--stop", 9002, log_cmd);
    assert_int_equal(g_rec.answer.state, IMOABC_PLANNER_STATUS_T_STATE_STOPPED);
    spin_ms(1500);
    check_stop(c0, s0, g_rec.answer.utime, &st);
    print_message("stop: from %.2f rad/s at rest %.3f s after the acknowledgement (bound "
                  "%.3f s), held\n", st.peak, st.rest_s, st.bound_s);
    assert_false(reaped(goal, &rc)); /* its client waits for the resume */
    command(y.url, "--resume", 9003, log_cmd);
    rc = wait_exit(goal, 60000);
    assert_int_equal(rc, 0);
    assert_true(file_has(log_goal[1], "stopped by a command"));
    assert_true(file_has(log_goal[1], "REACHED"));

    /* 3. ESTOP at speed, on the way back. */
    goal = goal_to(&y, "50,250", "60", log_goal[2]);
    assert_int_equal(wait_driving(20.0, 30.0, 30000), 0);
    c0 = g_rec.ncmd;
    s0 = g_rec.nst;
    command(y.url, "--estop", 9004, log_cmd);
    assert_int_equal(g_rec.answer.state, IMOABC_PLANNER_STATUS_T_STATE_ESTOP);
    spin_ms(500);
    {
        const int64_t ack = g_rec.answer.utime;
        int i, zero = -1, after = 0;
        double jump_dt;
        /* The simulator: the first state at zero (from shortly before the
         * acknowledgement: the simulator may act first) follows one at speed. */
        for (i = s0 > 0 ? s0 : 1; i < g_rec.nst && zero < 0; ++i) {
            if (g_rec.st[i].utime >= ack - 50000 && g_rec.st[i].w1 == 0.0 &&
                g_rec.st[i].w2 == 0.0) {
                zero = i;
            }
        }
        assert_true(zero >= 1);
        jump_dt = 1e-6 * (double)(g_rec.st[zero].utime - g_rec.st[zero - 1].utime);
        print_message("estop: measured wheels %.2f rad/s, then 0 at the next state %.1f ms "
                      "later (the limit allows %.2f rad/s less), %.1f ms from the "
                      "acknowledgement\n",
                      wheel_peak(&g_rec.st[zero - 1]), 1e3 * jump_dt, ACCEL * jump_dt,
                      1e-3 * (double)(g_rec.st[zero].utime - ack));
        assert_true(wheel_peak(&g_rec.st[zero - 1]) > ACCEL * jump_dt + 3.0);
        assert_true(fabs(1e-6 * (double)(g_rec.st[zero].utime - ack)) < SLACK_S);
        /* The daemon: its zero, before the acknowledgement; nothing after. */
        for (i = c0; i < g_rec.ncmd; ++i) {
            after += g_rec.cmd[i].utime > ack;
        }
        assert_int_equal(after, 0);
        assert_true(g_rec.ncmd > c0);
        assert_true(g_rec.cmd[g_rec.ncmd - 1].w1 == 0.0 && g_rec.cmd[g_rec.ncmd - 1].w2 == 0.0);
    }
    rc = wait_exit(goal, 5000);
    assert_int_equal(rc, 6);
    /* Nothing moves: stray wheel commands, and a new goal is refused. */
    s0 = g_rec.nst;
    stray_wheels(20.0, 1000);
    {
        const char *args[] = {"--goal", "450,250", "--timeout", "10", NULL};
        rc = wait_exit(start_goal(y.url, args, log_refused), 15000);
        assert_int_equal(rc, 3);
        assert_true(file_has(log_refused, "emergency stop in force"));
    }
    for (k = s0; k < g_rec.nst; ++k) {
        assert_true(g_rec.st[k].w1 == 0.0 && g_rec.st[k].w2 == 0.0 && g_rec.st[k].v == 0.0);
        assert_true(g_rec.st[k].x == g_rec.st[s0].x && g_rec.st[k].y == g_rec.st[s0].y);
    }
    assert_true(g_rec.nst > s0 + 40);
    assert_true(file_has(y.sim_log, "ignored a wheel command"));
    /* RELEASE: wheel commands are obeyed again. */
    command(y.url, "--release", 9005, log_cmd);
    assert_int_equal(g_rec.answer.state, IMOABC_PLANNER_STATUS_T_STATE_IDLE);
    s0 = g_rec.nst;
    stray_wheels(5.0, 600);
    assert_true(wheel_peak(last_state()) > 4.0);
    stray_wheels(0.0, 600);
    sys_stop(&y);
    dump_records();
}

int main(int argc, char **argv)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test_teardown(test_commands_mid_path, stop_leftovers),
    };
    const char *slash;
    size_t n;

    (void)argc;
    signal(SIGPIPE, SIG_IGN);
    slash = strrchr(argv[0], '/');
    n = slash != NULL ? (size_t)(slash - argv[0]) : 1;
    if (n >= sizeof g_dir) {
        return 1;
    }
    memcpy(g_dir, slash != NULL ? argv[0] : ".", n);
    g_dir[n] = '\0';
    snprintf(g_bin, sizeof g_bin, "%s/../bin", g_dir);
    return cmocka_run_group_tests_name("integration_commands", tests, NULL, NULL);
}
