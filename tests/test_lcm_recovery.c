/*
 * test_lcm_recovery.c - the planner daemon in-process over memq:// after a
 * gap (issue 23, defects 1 and 2):
 *
 *  - after a gap in the link (the hub gone, the daemon not spinning,
 *    imoabc_plannerd_note_reconnect) or in the robot's state, no command
 *    starts from the one sent before the gap: nothing but zero goes out
 *    until a state newer than the gap arrives, and from then on each
 *    command is within one control tick's acceleration of the robot's
 *    measured wheel speeds (the first) or of the command before it;
 *  - requests queued behind a newer one are answered as superseded
 *    without being planned, and the newest is the next one planned.
 *
 * The figures compared come from the robot's limits (wheel acceleration x
 * control period), never from the daemon itself; no assertion is on wall
 * time.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>

#include <lcm/lcm.h>

#include "imoabc/kinematics.h"
#include "lcm/lcmtest.h"
#include "lcm/plannerd.h"

/* ---- every wheel command, in order ---- */
typedef struct {
    int count;
    int nonzero;          /* commands with a wheel not zero */
    double first_w1, first_w2;
    double last_w1, last_w2;
    double max_step;      /* largest change between two consecutive commands */
} wheel_log_t;

static void on_wheels(const lcm_recv_buf_t *rb, const char *ch, const imoabc_wheel_speeds_t *m,
                      void *user)
{
    wheel_log_t *w = user;
    (void)rb;
    (void)ch;
    if (w->count == 0) {
        w->first_w1 = m->w1;
        w->first_w2 = m->w2;
    } else {
        w->max_step = fmax(w->max_step, fmax(fabs(m->w1 - w->last_w1), fabs(m->w2 - w->last_w2)));
    }
    w->nonzero += m->w1 != 0.0 || m->w2 != 0.0;
    w->last_w1 = m->w1;
    w->last_w2 = m->w2;
    w->count++;
}

/* ---- fixture: a daemon on memq, a stand-in robot driven by its commands ---- */
typedef struct {
    lcm_t *lc;
    imoabc_plannerd_t *d;
    lt_collector_t col;
    lt_grid_t g;
    lt_robot_t bot;
    wheel_log_t wl;
    imoabc_wheel_speeds_t_subscription_t *s_wl;
    int robot_obeys;     /* the robot's wheels take each command (its link works) */
    int robot_reports;   /* the robot's states reach the daemon */
    int64_t t_prev, next_state_us;
    double step_limit;   /* rad/s a command may change in one control tick */
} fx_t;

static void fx_options(imoabc_plannerd_options_t *o)
{
    imoabc_plannerd_options_default(o);
    o->log = NULL;
    o->population = 30;
    o->default_iterations = 20;
    o->max_iterations = 200;
    o->max_cells = 10000;
    /* The robot of the issue: 30 rad/s, 60 rad/s^2, 20 Hz: 3 rad/s a tick. */
    o->control_rate_hz = 20.0;
    o->state_timeout_s = 0.2;
}

static void fx_link(fx_t *f)
{
    f->lc = lcm_create("memq://");
    assert_non_null(f->lc);
    assert_int_equal(imoabc_plannerd_attach(f->d, f->lc), 0);
    memset(&f->col, 0, sizeof f->col);
    lt_collector_subscribe(&f->col, f->lc);
    f->s_wl = imoabc_wheel_speeds_t_subscribe(f->lc, "IMOABC_WHEEL_SPEEDS", on_wheels, &f->wl);
    assert_non_null(f->s_wl);
}

static void fx_unlink(fx_t *f)
{
    imoabc_wheel_speeds_t_unsubscribe(f->lc, f->s_wl);
    lt_collector_free(&f->col);
    imoabc_plannerd_detach(f->d);
    lcm_destroy(f->lc);
    f->lc = NULL;
}

static fx_t *fx_new(const imoabc_plannerd_options_t *o)
{
    fx_t *f = calloc(1, sizeof *f);
    imoabc_error_t why;
    assert_non_null(f);
    f->d = imoabc_plannerd_create(o, &why);
    assert_non_null(f->d);
    fx_link(f);
    assert_int_equal(lt_grid_make(&f->g, 0), 0);
    lt_robot_init(&f->bot, 20.0, 250.0, 0.0);
    f->bot.robot = o->robot;
    f->robot_obeys = 1;
    f->robot_reports = 1;
    f->t_prev = lt_now_us();
    f->step_limit = o->robot.max_wheel_accel_rad_s2 / o->control_rate_hz;
    return f;
}

static void fx_free(fx_t *f)
{
    fx_unlink(f);
    imoabc_plannerd_destroy(f->d);
    lt_grid_free(&f->g);
    free(f);
}

static void pub(fx_t *f, const char *ch, void *buf, const int *len)
{
    assert_non_null(buf);
    assert_int_equal(lcm_publish(f->lc, ch, buf, (unsigned)*len), 0);
    free(buf);
}

static void pub_state(fx_t *f)
{
    imoabc_robot_state_t s;
    int len;
    lt_robot_state(&f->bot, &s);
    pub(f, "IMOABC_ROBOT_STATE", lt_encode_state(&s, &len), &len);
}

/* The robot's wheels move as its motors would: towards the command, within
 * their acceleration. */
static void robot_take(fx_t *f, double w1, double w2, double dt)
{
    (void)imoabc_kinematics_limit(&f->bot.robot, f->bot.w1, f->bot.w2, w1, w2, dt, &f->bot.w1,
                                  &f->bot.w2, NULL);
}

/* The closed loop for ms milliseconds: the daemon spins; the robot takes
 * its commands (when it obeys), moves, and reports at 50 Hz (when it
 * reports). */
static void run_for(fx_t *f, int ms)
{
    int64_t end = lt_now_us() + (int64_t)ms * 1000;
    while (lt_now_us() < end) {
        int64_t now;
        assert_true(imoabc_plannerd_spin(f->d, 2) >= 0);
        now = lt_now_us();
        if (f->robot_obeys && f->wl.count > 0) {
            robot_take(f, f->wl.last_w1, f->wl.last_w2, (double)(now - f->t_prev) * 1e-6);
        }
        lt_robot_step(&f->bot, (double)(now - f->t_prev) * 1e-6);
        f->t_prev = now;
        if (f->robot_reports && now >= f->next_state_us) {
            f->next_state_us = now + 20000;
            pub_state(f);
        }
    }
}

/* Forget the commands seen so far, after those still queued have come
 * in (so that one sent before is not taken for one sent after). */
static void wl_clear(fx_t *f)
{
    while (lcm_handle_timeout(f->lc, 0) > 0) {
    }
    memset(&f->wl, 0, sizeof f->wl);
}

/* A robot driving along request 77's knee path, its wheels well above one
 * tick's change (so that a command from before a gap would show). */
static fx_t *fx_driving(imoabc_plannerd_options_t *o)
{
    imoabc_plan_request_t r;
    fx_t *f;
    int len, i;

    fx_options(o);
    f = fx_new(o);
    pub(f, "IMOABC_MAP", lt_encode_map(&f->g, 1, &len), &len);
    pub_state(f);
    lt_request_default(&r, 77);
    r.start_from_robot = 1;
    r.follow = IMOABC_PLAN_REQUEST_T_FOLLOW_KNEE;
    pub(f, "IMOABC_PLAN_REQUEST", lt_encode_request(&r, &len), &len);
    for (i = 0; i < 60 && fabs(f->wl.last_w1) + fabs(f->wl.last_w2) < 6.0 * f->step_limit; i++) {
        run_for(f, 50);
    }
    assert_int_equal(f->col.pareto_count, 1);
    /* Deliver what is still queued, so that a command sent before the gap
     * is not taken for one after it. */
    while (lcm_handle_timeout(f->lc, 0) > 0) {
    }
    assert_true(fabs(f->wl.last_w1) + fabs(f->wl.last_w2) >= 6.0 * f->step_limit);
    return f;
}

/* After the gap: the robot at rest (its own wheel timeout stopped it). For
 * 300 ms no state arrives: only zero commands may go out. Then the robot
 * reports again and takes the commands: the first is within a tick of its
 * measured wheels (zero), every later one within a tick of the one before,
 * and it drives on. */
static void expect_restart_from_rest(fx_t *f, const char *what)
{
    wl_clear(f);
    f->robot_reports = 0;
    run_for(f, 300);
    if (f->wl.nonzero > 0) {
        fail_msg("%s: %d nonzero commands before a fresh state, the first (%g, %g)", what,
                 f->wl.nonzero, f->wl.first_w1, f->wl.first_w2);
    }
    wl_clear(f);
    f->robot_reports = 1;
    run_for(f, 800);
    assert_true(f->wl.count > 0);
    if (fmax(fabs(f->wl.first_w1), fabs(f->wl.first_w2)) > f->step_limit + 1e-9) {
        fail_msg("%s: the first command after the gap (%g, %g) rad/s jumps by more than %g "
                 "from the robot at rest", what, f->wl.first_w1, f->wl.first_w2, f->step_limit);
    }
    if (f->wl.max_step > f->step_limit + 1e-9) {
        fail_msg("%s: a command changed by %g rad/s, more than %g", what, f->wl.max_step,
                 f->step_limit);
    }
    assert_true(f->wl.nonzero > 0); /* a fresh state and the plan in force: it drives on */
    print_message("%s: 0 nonzero commands before the fresh state; the first after it (%.3f, "
                  "%.3f) rad/s, the largest step %.3f rad/s (limit %.3f)\n", what,
                  f->wl.first_w1, f->wl.first_w2, f->wl.max_step, f->step_limit);
}

/* The hub dies while the robot drives: the daemon's link is down for
 * 500 ms (it does not spin, as the app while it waits to reconnect), the
 * robot's wheel timeout stops it, then the app recreates the lcm_t and
 * says so. The daemon used to go on braking from its command of before,
 * 17 rad/s against a limit of 3 in the issue. */
static void test_hub_outage_restarts_from_rest(void **state)
{
    imoabc_plannerd_options_t o;
    fx_t *f;
    (void)state;

    f = fx_driving(&o);
    fx_unlink(f); /* the hub is gone */
    f->bot.w1 = 0.0;
    f->bot.w2 = 0.0;
    lt_sleep_ms(500);
    fx_link(f);
    imoabc_plannerd_note_reconnect(f->d, 1);
    f->t_prev = lt_now_us();
    expect_restart_from_rest(f, "after a hub outage");
    fx_free(f);
}

/* The same without a reconnect: the daemon did not spin for 500 ms (a
 * long map load, the machine busy), so no command reached the robot and
 * its wheel timeout stopped it; the link itself is fine. */
static void test_command_gap_restarts_from_rest(void **state)
{
    imoabc_plannerd_options_t o;
    fx_t *f;
    (void)state;

    f = fx_driving(&o);
    f->bot.w1 = 0.0;
    f->bot.w2 = 0.0;
    lt_sleep_ms(500);
    f->t_prev = lt_now_us();
    expect_restart_from_rest(f, "after the daemon stalled");
    fx_free(f);
}

/* A gap in the robot's state alone: for 500 ms neither its states nor the
 * daemon's commands get through (its radio), and it keeps its wheels
 * turning. When it reports again the daemon's command must start from
 * those measured wheels, not from the zero it braked to meanwhile. */
static void test_state_gap_restarts_from_measured(void **state)
{
    imoabc_plannerd_options_t o;
    fx_t *f;
    double m1, m2;
    (void)state;

    f = fx_driving(&o);
    f->robot_obeys = 0;
    f->robot_reports = 0;
    /* 3 ticks' change on each wheel, whatever it did the moment the
     * radio went (near a corner it may be turning slowly). */
    f->bot.w1 = 3.0 * f->step_limit;
    f->bot.w2 = 3.0 * f->step_limit;
    run_for(f, 500);
    m1 = f->bot.w1;
    m2 = f->bot.w2;
    wl_clear(f);
    f->robot_obeys = 1;
    f->robot_reports = 1;
    f->next_state_us = 0; /* it reports before the daemon's next tick */
    pub_state(f);
    run_for(f, 300);
    assert_true(f->wl.count > 0);
    if (fmax(fabs(f->wl.first_w1 - m1), fabs(f->wl.first_w2 - m2)) > f->step_limit + 1e-9) {
        fail_msg("the first command after the state gap (%g, %g) rad/s is more than %g from "
                 "the robot's measured wheels (%g, %g)", f->wl.first_w1, f->wl.first_w2,
                 f->step_limit, m1, m2);
    }
    if (f->wl.max_step > f->step_limit + 1e-9) {
        fail_msg("a command changed by %g rad/s, more than %g", f->wl.max_step, f->step_limit);
    }
    print_message("after a state gap: measured wheels (%.3f, %.3f) rad/s, the first command "
                  "(%.3f, %.3f), the largest step %.3f rad/s (limit %.3f)\n", m1, m2,
                  f->wl.first_w1, f->wl.first_w2, f->wl.max_step, f->step_limit);
    fx_free(f);
}

/* ---- defect 2: superseded requests ---- */

/* Every Pareto set, in the order published. */
#define SETS_MAX 2048
typedef struct {
    int count;
    int64_t id[SETS_MAX];
    int8_t status[SETS_MAX];
    int32_t paths[SETS_MAX];
} set_log_t;

static void on_set(const lcm_recv_buf_t *rb, const char *ch, const imoabc_pareto_set_t *m,
                   void *user)
{
    set_log_t *l = user;
    (void)rb;
    (void)ch;
    if (l->count < SETS_MAX) {
        l->id[l->count] = m->request_id;
        l->status[l->count] = m->status;
        l->paths[l->count] = m->num_paths;
    }
    l->count++;
}

/* n valid requests queued (ids 100 .. 100 + n - 1), then a fresh one (id
 * 5000), by memq (injected: by imoabc_plannerd_inject, as a replay does).
 * Each of the n gets one empty set and a status CODE_SUPERSEDED by its own
 * id, none of them is planned, and the first and only plan is the fresh
 * request's. Before, the daemon planned every queued request in full,
 * oldest first (by injection it dropped all but the last unanswered). */
static void expect_superseded(int n, int injected)
{
    imoabc_plannerd_options_t o;
    imoabc_plannerd_stats_t st;
    imoabc_plan_request_t r;
    imoabc_pareto_set_t_subscription_t *sub;
    set_log_t *log = calloc(1, sizeof *log);
    fx_t *f;
    int len, i, k, planned = -1;

    assert_non_null(log);
    fx_options(&o);
    o.status_rate_hz = 0.1; /* no heartbeat among the answers */
    f = fx_new(&o);
    sub = imoabc_pareto_set_t_subscribe(f->lc, "IMOABC_PARETO_SET", on_set, log);
    pub(f, "IMOABC_MAP", lt_encode_map(&f->g, 1, &len), &len);
    assert_true(imoabc_plannerd_spin(f->d, 0) >= 0);
    for (i = 0; i <= n; i++) {
        void *b;
        lt_request_default(&r, i < n ? 100 + i : 5000);
        r.goal_y = 250.0 + (double)(i % 7); /* a goal of their own */
        b = lt_encode_request(&r, &len);
        assert_non_null(b);
        if (injected) {
            imoabc_plannerd_inject(f->d, "IMOABC_PLAN_REQUEST", b, (size_t)len);
            free(b);
        } else {
            pub(f, "IMOABC_PLAN_REQUEST", b, &len);
        }
    }
    for (k = 0; k < 2000 && log->count < n + 1; k++) {
        assert_true(imoabc_plannerd_spin(f->d, 2) >= 0);
    }
    while (lcm_handle_timeout(f->lc, 0) > 0) {
    }
    imoabc_plannerd_stats(f->d, &st);
    if (log->count != n + 1 || st.plans != 1) {
        fail_msg("%s %d requests and a fresh one: %d sets, %lld plans (want %d sets, 1 plan)",
                 injected ? "injected" : "queued", n, log->count, (long long)st.plans, n + 1);
    }
    for (i = 0; i < log->count; i++) {
        if (log->paths[i] > 0) {
            assert_int_equal(planned, -1);
            planned = i;
            assert_int_equal(log->id[i], 5000);
            assert_int_equal(log->status[i], IMOABC_PARETO_SET_T_STATUS_DONE);
        } else {
            assert_true(log->id[i] >= 100 && log->id[i] < 100 + n);
            assert_int_equal(log->status[i], IMOABC_PARETO_SET_T_STATUS_ERROR);
        }
    }
    assert_true(planned >= 0);
    assert_int_equal(f->col.rejected_by_code[IMOABC_PLANNER_STATUS_T_CODE_SUPERSEDED], n);
    assert_int_equal(st.superseded, n);
    print_message("%s %d requests, then a fresh one: %d answered as superseded, %lld plan "
                  "(the fresh request's)\n", injected ? "injected" : "queued", n,
                  f->col.rejected_by_code[IMOABC_PLANNER_STATUS_T_CODE_SUPERSEDED],
                  (long long)st.plans);
    imoabc_pareto_set_t_unsubscribe(f->lc, sub);
    fx_free(f);
    free(log);
}

static void test_superseded_requests_not_planned(void **state)
{
    (void)state;
    expect_superseded(20, 0);
    expect_superseded(20, 1);
}

/* More than one drain burst (256 messages) queued: still one plan. */
static void test_flood_beyond_one_burst(void **state)
{
    (void)state;
    expect_superseded(600, 1);
    expect_superseded(600, 0);
}

/* A client that sends its request again (the same id) is answered once,
 * by the plan: a resend replaces the queued copy without a word. */
static void test_resend_answered_once(void **state)
{
    imoabc_plannerd_options_t o;
    imoabc_plannerd_stats_t st;
    imoabc_plan_request_t r;
    fx_t *f;
    int len, k;
    (void)state;

    fx_options(&o);
    f = fx_new(&o);
    pub(f, "IMOABC_MAP", lt_encode_map(&f->g, 1, &len), &len);
    assert_true(imoabc_plannerd_spin(f->d, 0) >= 0);
    lt_request_default(&r, 9);
    for (k = 0; k < 3; k++) {
        void *b = lt_encode_request(&r, &len);
        imoabc_plannerd_inject(f->d, "IMOABC_PLAN_REQUEST", b, (size_t)len);
        free(b);
    }
    for (k = 0; k < 200 && f->col.pareto_count < 1; k++) {
        assert_true(imoabc_plannerd_spin(f->d, 2) >= 0);
    }
    for (k = 0; k < 20; k++) {
        assert_true(imoabc_plannerd_spin(f->d, 2) >= 0);
    }
    imoabc_plannerd_stats(f->d, &st);
    assert_int_equal(f->col.pareto_count, 1);
    assert_int_equal(st.plans, 1);
    assert_int_equal(st.superseded, 0);
    assert_int_equal(f->col.last_set->request_id, 9);
    assert_true(f->col.last_set->num_paths > 0);
    fx_free(f);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_hub_outage_restarts_from_rest),
        cmocka_unit_test(test_command_gap_restarts_from_rest),
        cmocka_unit_test(test_state_gap_restarts_from_measured),
        cmocka_unit_test(test_superseded_requests_not_planned),
        cmocka_unit_test(test_flood_beyond_one_burst),
        cmocka_unit_test(test_resend_answered_once),
    };
    return cmocka_run_group_tests_name("lcm_recovery", tests, NULL, NULL);
}
