/*
 * test_lcm_commands.c - robot_command_t in the planner daemon, in-process
 * over memq:// (docs/lcm.md, "robot_command_t"): CANCEL, STOP and RESUME,
 * ESTOP and RELEASE while a goal is followed, each acknowledged with an
 * EVENT_COMMAND that names the command and the request; the wheel commands
 * after a cancel or a stop only brake (each no larger than the one before,
 * within the wheel acceleration of one control period, or of the gentler
 * braking asked for), reach zero and then stop; after an emergency stop one
 * zero command and nothing more; refused commands (an unknown command, a
 * NaN or out-of-range field, a request that is not in force, RESUME with
 * nothing stopped) with their code, reason and ids while the goal goes on;
 * commands to an idle daemon; a request waiting to be planned that a
 * command cancels. The stand-in robot stands still and reports its state,
 * as in test_lcm_plannerd.c. Expectations come from the robot's limits,
 * never from the daemon. A late repeat of a command is not carried out again.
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

#include "lcm/lcmtest.h"
#include "lcm/plannerd.h"

#define ACCEL 60.0   /* rad/s^2, the robot's wheel acceleration limit here */
#define CONTROL 50.0 /* Hz */

typedef struct {
    lcm_t *lc;
    imoabc_plannerd_t *d;
    lt_collector_t col;
    lt_grid_t g;
    imoabc_robot_state_t s; /* the stand-in robot, at the request's start */
    int base;               /* wheels_count when col.wheel_hist_n was set to 0 */
} fx_t;

static void fx_options(imoabc_plannerd_options_t *o)
{
    imoabc_plannerd_options_default(o);
    o->log = NULL;
    o->population = 30;
    o->default_iterations = 20;
    o->max_iterations = 200;
    o->max_cells = 10000;
    o->robot.max_wheel_speed_rad_s = 120.0;
    o->robot.max_wheel_accel_rad_s2 = ACCEL;
    o->control_rate_hz = CONTROL;
    o->tracker.max_speed_m_s = 0.0;
    o->turn_radius_from_robot = 0; /* polylines: quicker, and what is followed does not matter */
}

static void pub(fx_t *f, const char *ch, void *buf, const int *len)
{
    assert_non_null(buf);
    assert_int_equal(lcm_publish(f->lc, ch, buf, (unsigned)*len), 0);
    free(buf);
}

static void pub_state(fx_t *f)
{
    int len;
    pub(f, "IMOABC_ROBOT_STATE", lt_encode_state(&f->s, &len), &len);
}

static void pub_req(fx_t *f, const imoabc_plan_request_t *r)
{
    int len;
    pub(f, "IMOABC_PLAN_REQUEST", lt_encode_request(r, &len), &len);
}

static void pub_command(fx_t *f, const imoabc_robot_command_t *c)
{
    int len;
    pub(f, "IMOABC_COMMAND", lt_encode_command(c, &len), &len);
}

/* Spin for ms, the robot reporting every 20 ms. */
static void spin_for(fx_t *f, int ms)
{
    int64_t end = lt_now_us() + (int64_t)ms * 1000, next = 0;

    while (lt_now_us() < end) {
        if (lt_now_us() >= next) {
            next = lt_now_us() + 20000;
            pub_state(f);
        }
        assert_true(imoabc_plannerd_spin(f->d, 2) >= 0);
    }
}

/* Spin until the collector has seen n Pareto sets (5 s at most). */
static void wait_sets(fx_t *f, int n)
{
    int64_t end = lt_now_us() + 5000000;
    while (f->col.pareto_count < n && lt_now_us() < end) {
        assert_true(imoabc_plannerd_spin(f->d, 5) >= 0);
    }
    (void)imoabc_plannerd_spin(f->d, 0);
    (void)imoabc_plannerd_spin(f->d, 0);
    assert_int_equal(f->col.pareto_count, n);
}

static int8_t daemon_state(const fx_t *f)
{
    imoabc_plannerd_stats_t st;
    imoabc_plannerd_stats(f->d, &st);
    return st.state;
}

/* A daemon with map 1 and the robot at (20, 250); with follow >= 0 it
 * follows request 77 (FOLLOW_* follow) and has spun 300 ms, the command
 * speeding up meanwhile (the stand-in robot does not move: it turns in
 * place towards its path, at the tracker's 3 rad/s, 4.5 rad/s a wheel). */
static fx_t *fx_new(int follow)
{
    imoabc_plannerd_options_t o;
    imoabc_error_t why;
    fx_t *f = calloc(1, sizeof *f);
    int len;

    assert_non_null(f);
    fx_options(&o);
    f->lc = lcm_create("memq://");
    assert_non_null(f->lc);
    f->d = imoabc_plannerd_create(&o, &why);
    assert_non_null(f->d);
    assert_int_equal(imoabc_plannerd_attach(f->d, f->lc), 0);
    lt_collector_subscribe(&f->col, f->lc);
    assert_int_equal(lt_grid_make(&f->g, 0), 0);
    pub(f, "IMOABC_MAP", lt_encode_map(&f->g, 1, &len), &len);
    f->s.x = 20.0;
    f->s.y = 250.0;
    pub_state(f);
    spin_for(f, 20);
    if (follow >= 0) {
        imoabc_plan_request_t r;
        lt_request_default(&r, 77);
        r.start_from_robot = 1;
        r.follow = (int8_t)follow;
        pub_req(f, &r);
        wait_sets(f, 1);
        assert_int_equal(daemon_state(f), IMOABC_PLANNER_STATUS_T_STATE_FOLLOWING);
        spin_for(f, 300);
        assert_true(fmax(fabs(f->col.last_wheels.w1), fabs(f->col.last_wheels.w2)) >
                    3.0 * ACCEL / CONTROL);
    }
    return f;
}

static void fx_free(fx_t *f)
{
    imoabc_plannerd_detach(f->d);
    imoabc_plannerd_destroy(f->d);
    lt_collector_free(&f->col);
    lcm_destroy(f->lc);
    lt_grid_free(&f->g);
    free(f);
}

/* Keep the wheel commands from the last one on. */
static void record_wheels(fx_t *f)
{
    assert_true(f->col.wheels_count > 0);
    f->base = f->col.wheels_count - 1;
    f->col.wheel_hist[0] = f->col.last_wheels;
    f->col.wheel_hist_n = 1;
}

/* Send c and spin until its answer: an acknowledgement about request
 * about, the daemon then in state. */
static void expect_ack(fx_t *f, const imoabc_robot_command_t *c, int64_t about, int8_t state)
{
    int before = f->col.commands, i;

    pub_command(f, c);
    for (i = 0; i < 100 && f->col.commands == before; i++) {
        assert_true(imoabc_plannerd_spin(f->d, 2) >= 0);
    }
    assert_int_equal(f->col.commands, before + 1);
    assert_int_equal(f->col.last_command.event, IMOABC_PLANNER_STATUS_T_EVENT_COMMAND);
    assert_int_equal(f->col.last_command.code, 0);
    assert_true(f->col.last_command.command_id == c->command_id);
    assert_true(f->col.last_command.request_id == about);
    assert_int_equal(f->col.last_command.state, state);
}

/* Send c and spin until its refusal with code, which names c's ids. */
static void expect_refused(fx_t *f, const imoabc_robot_command_t *c, int32_t code)
{
    int before = f->col.rejected_by_code[code], acks = f->col.commands, i;

    pub_command(f, c);
    for (i = 0; i < 100 && f->col.rejected_by_code[code] == before; i++) {
        assert_true(imoabc_plannerd_spin(f->d, 2) >= 0);
    }
    assert_int_equal(f->col.rejected_by_code[code], before + 1);
    assert_true(f->col.last_reject_command_id == c->command_id);
    assert_true(f->col.last_reject_request_id == c->request_id);
    assert_int_equal(f->col.commands, acks); /* nothing carried out */
}

/* The wheel commands after the last acknowledgement: a brake. Each is no
 * larger than the one before in either wheel and within decel / CONTROL
 * of it; they reach (0, 0) within as many commands as braking from the
 * largest needs (and one), all for request id; then none. The first goes
 * out at once, within the spin that handled the command. */
static void check_brake(const fx_t *f, double decel, int64_t id)
{
    const double step = decel / CONTROL + 1e-9;
    int i = f->col.wheels_at_command - f->base, k, zero = -1;
    double p1, p2, peak;

    assert_true(i >= 1); /* the command in force before the stop was kept */
    assert_true(f->col.wheel_hist_n > i);
    p1 = f->col.wheel_hist[i - 1].w1;
    p2 = f->col.wheel_hist[i - 1].w2;
    peak = fmax(fabs(p1), fabs(p2));
    for (k = i; k < f->col.wheel_hist_n; k++) {
        const imoabc_wheel_speeds_t *w = &f->col.wheel_hist[k];
        if (zero >= 0) {
            fail_msg("wheel command %d (%g, %g) after the brake reached zero at %d", k, w->w1,
                     w->w2, zero);
        }
        assert_true(w->request_id == id);
        if (fabs(w->w1) > fabs(p1) + 1e-12 || fabs(w->w2) > fabs(p2) + 1e-12 ||
            fabs(w->w1 - p1) > step || fabs(w->w2 - p2) > step) {
            fail_msg("wheel command %d (%g, %g) after (%g, %g): no brake step of at most %g", k,
                     w->w1, w->w2, p1, p2, step);
        }
        if (w->w1 == 0.0 && w->w2 == 0.0) {
            zero = k;
        }
        p1 = w->w1;
        p2 = w->w2;
    }
    assert_true(zero >= 0);
    assert_true(zero - i + 1 <= (int)ceil(peak / (decel / CONTROL)) + 1);
}

/* CANCEL mid-path: acknowledged about the goal, the robot braked to rest
 * at the wheel limit (at a gentler rate when the command asks), nothing
 * after; the goal is gone: a new map replans nothing. Sent again under its
 * id, it is acknowledged again and not carried out again. */
static void test_cancel(void **state)
{
    imoabc_robot_command_t c;
    lt_grid_t g1;
    int sets, wheels, len, phase;
    (void)state;

    for (phase = 0; phase < 2; ++phase) {
        const double decel = phase == 0 ? ACCEL : 0.5 * ACCEL;
        fx_t *f = fx_new(IMOABC_PLAN_REQUEST_T_FOLLOW_KNEE);
        record_wheels(f);
        lt_command_default(&c, IMOABC_ROBOT_COMMAND_T_CANCEL, 5, -1);
        c.max_wheel_decel = phase == 0 ? 0.0 : decel;
        expect_ack(f, &c, 77, IMOABC_PLANNER_STATUS_T_STATE_IDLE);
        assert_non_null(strstr(f->col.last_command_reason,
                               "CANCEL (command 5): request 77 cancelled; braking to rest"));
        /* The first brake step went out in the spin that handled the command:
         * the next delivers it. */
        assert_true(imoabc_plannerd_spin(f->d, 0) >= 0);
        assert_true(f->col.wheels_count > f->col.wheels_at_command);
        spin_for(f, 800);
        check_brake(f, decel, 77);
        assert_true(f->col.last_wheels.w1 == 0.0 && f->col.last_wheels.w2 == 0.0);

        /* The goal is gone: a new map replans nothing, and no command goes out. */
        sets = f->col.pareto_count;
        wheels = f->col.wheels_count;
        assert_int_equal(lt_grid_make(&g1, 1), 0);
        pub(f, "IMOABC_MAP", lt_encode_map(&g1, 2, &len), &len);
        spin_for(f, 400);
        lt_grid_free(&g1);
        assert_int_equal(f->col.map_accepted, 2);
        assert_int_equal(f->col.pareto_count, sets);
        assert_int_equal(f->col.replans, 0);
        assert_int_equal(f->col.wheels_count, wheels);

        /* The same command again (a sender resending): acknowledged, not redone. */
        expect_ack(f, &c, 77, IMOABC_PLANNER_STATUS_T_STATE_IDLE);
        assert_non_null(strstr(f->col.last_command_reason, "repeated"));
        {
            imoabc_plannerd_stats_t st;
            imoabc_plannerd_stats(f->d, &st);
            assert_int_equal(st.commands, 1);
        }
        fx_free(f);
    }
}

/* STOP holds the goal: the robot brakes to rest and stays; a new map
 * replans nothing meanwhile; RESUME replans from where the robot is and
 * drives on with the same request. */
static void test_stop_resume(void **state)
{
    imoabc_robot_command_t c;
    lt_grid_t g1;
    fx_t *f;
    int sets, wheels, len;
    (void)state;

    f = fx_new(IMOABC_PLAN_REQUEST_T_FOLLOW_KNEE);
    record_wheels(f);
    lt_command_default(&c, IMOABC_ROBOT_COMMAND_T_STOP, 10, 77);
    expect_ack(f, &c, 77, IMOABC_PLANNER_STATUS_T_STATE_STOPPED);
    assert_non_null(strstr(f->col.last_command_reason, "held until RESUME"));
    spin_for(f, 800);
    check_brake(f, ACCEL, 77);
    sets = f->col.pareto_count;
    wheels = f->col.wheels_count;
    assert_int_equal(lt_grid_make(&g1, 1), 0);
    pub(f, "IMOABC_MAP", lt_encode_map(&g1, 2, &len), &len);
    spin_for(f, 400);
    assert_int_equal(f->col.pareto_count, sets);
    assert_int_equal(f->col.wheels_count, wheels);
    assert_int_equal(daemon_state(f), IMOABC_PLANNER_STATUS_T_STATE_STOPPED);
    /* STOP again: stopped already. */
    lt_command_default(&c, IMOABC_ROBOT_COMMAND_T_STOP, 11, -1);
    expect_ack(f, &c, 77, IMOABC_PLANNER_STATUS_T_STATE_STOPPED);
    assert_non_null(strstr(f->col.last_command_reason, "stopped already"));

    /* RESUME naming another request: refused, still stopped. */
    lt_command_default(&c, IMOABC_ROBOT_COMMAND_T_RESUME, 12, 78);
    expect_refused(f, &c, IMOABC_PLANNER_STATUS_T_CODE_NOT_ACTIVE);
    assert_string_equal(f->col.last_reject_reason,
                        "request 78 is not the stopped goal (request 77 is); nothing done");
    lt_command_default(&c, IMOABC_ROBOT_COMMAND_T_RESUME, 13, -1);
    expect_ack(f, &c, 77, IMOABC_PLANNER_STATUS_T_STATE_PLANNING);
    wait_sets(f, sets + 1);
    assert_int_equal(f->col.last_set->request_id, 77);
    assert_int_equal(f->col.last_set->replan, 1);
    assert_true(f->col.last_set->follow_index >= 0);
    assert_true(fabs(f->col.last_set->paths[0].x[0] - 20.0) < 1e-9);
    assert_int_equal(f->col.replans, 1);
    assert_int_equal(daemon_state(f), IMOABC_PLANNER_STATUS_T_STATE_FOLLOWING);
    spin_for(f, 200);
    assert_true(f->col.wheels_count > wheels);
    assert_true(f->col.last_wheels.request_id == 77);
    assert_true(f->col.last_wheels.w1 != 0.0 || f->col.last_wheels.w2 != 0.0);
    /* Nothing is stopped now. */
    lt_command_default(&c, IMOABC_ROBOT_COMMAND_T_RESUME, 14, -1);
    expect_refused(f, &c, IMOABC_PLANNER_STATUS_T_CODE_NOT_ACTIVE);
    assert_string_equal(f->col.last_reject_reason, "no stopped goal to resume; nothing done");
    lt_grid_free(&g1);
    fx_free(f);
}

/* ESTOP mid-path, with fields no other command could have: obeyed. One
 * zero command at once, whatever the acceleration limit, then none; no
 * request is planned and RESUME is refused until RELEASE; after it the
 * robot stays at rest until a new goal, which is then followed. */
static void test_estop(void **state)
{
    imoabc_robot_command_t c;
    imoabc_plan_request_t r;
    fx_t *f;
    int wheels, sets, z;
    (void)state;

    f = fx_new(IMOABC_PLAN_REQUEST_T_FOLLOW_KNEE);
    record_wheels(f);
    lt_command_default(&c, IMOABC_ROBOT_COMMAND_T_ESTOP, 20, 12345);
    c.max_wheel_decel = NAN;
    expect_ack(f, &c, 77, IMOABC_PLANNER_STATUS_T_STATE_ESTOP);
    assert_non_null(strstr(f->col.last_command_reason, "wheels commanded to zero at once"));
    spin_for(f, 500);
    /* The command before it, then zero (sent before the acknowledgement),
     * then nothing. */
    z = f->col.wheels_at_command - f->base - 1;
    assert_true(z >= 1);
    assert_int_equal(f->col.wheel_hist_n, z + 1);
    assert_true(fmax(fabs(f->col.wheel_hist[z - 1].w1), fabs(f->col.wheel_hist[z - 1].w2)) >
                2.0 * ACCEL / CONTROL); /* beyond one brake step */
    assert_true(f->col.wheel_hist[z].w1 == 0.0 && f->col.wheel_hist[z].w2 == 0.0);
    assert_true(f->col.wheel_hist[z].request_id == 77);

    /* Nothing starts meanwhile. */
    sets = f->col.pareto_count;
    lt_request_default(&r, 78);
    r.start_from_robot = 1;
    r.follow = IMOABC_PLAN_REQUEST_T_FOLLOW_KNEE;
    pub_req(f, &r);
    wait_sets(f, sets + 1);
    assert_int_equal(f->col.last_set->request_id, 78);
    assert_int_equal(f->col.last_set->num_paths, 0);
    assert_int_equal(f->col.rejected_by_code[IMOABC_PLANNER_STATUS_T_CODE_ESTOP], 1);
    assert_string_equal(f->col.last_reject_reason,
                        "emergency stop in force (command 20): RELEASE it first");
    lt_command_default(&c, IMOABC_ROBOT_COMMAND_T_RESUME, 21, -1);
    expect_refused(f, &c, IMOABC_PLANNER_STATUS_T_CODE_ESTOP);
    lt_command_default(&c, IMOABC_ROBOT_COMMAND_T_CANCEL, 22, -1);
    expect_ack(f, &c, -1, IMOABC_PLANNER_STATUS_T_STATE_ESTOP);
    assert_non_null(strstr(f->col.last_command_reason, "no goal to cancel"));
    spin_for(f, 200);
    assert_int_equal(f->col.wheel_hist_n, z + 1);

    /* RELEASE: at rest until a new goal. */
    lt_command_default(&c, IMOABC_ROBOT_COMMAND_T_RELEASE, 23, -1);
    expect_ack(f, &c, -1, IMOABC_PLANNER_STATUS_T_STATE_IDLE);
    spin_for(f, 300);
    assert_int_equal(f->col.wheel_hist_n, z + 1);
    wheels = f->col.wheels_count;
    lt_request_default(&r, 79);
    r.start_from_robot = 1;
    r.follow = IMOABC_PLAN_REQUEST_T_FOLLOW_KNEE;
    pub_req(f, &r);
    wait_sets(f, sets + 2);
    assert_true(f->col.last_set->num_paths > 0);
    spin_for(f, 200);
    assert_int_equal(daemon_state(f), IMOABC_PLANNER_STATUS_T_STATE_FOLLOWING);
    assert_true(f->col.wheels_count > wheels);
    assert_true(f->col.last_wheels.request_id == 79);

    /* A late repeat of the RELEASE does not release a newer emergency stop. */
    lt_command_default(&c, IMOABC_ROBOT_COMMAND_T_ESTOP, 24, -1);
    expect_ack(f, &c, 79, IMOABC_PLANNER_STATUS_T_STATE_ESTOP);
    lt_command_default(&c, IMOABC_ROBOT_COMMAND_T_RELEASE, 23, -1);
    expect_ack(f, &c, -1, IMOABC_PLANNER_STATUS_T_STATE_ESTOP);
    assert_non_null(strstr(f->col.last_command_reason, "repeated, carried out once already"));
    assert_int_equal(daemon_state(f), IMOABC_PLANNER_STATUS_T_STATE_ESTOP);
    fx_free(f);
}

/* Bad commands while a goal is followed: each refused with its code, a
 * reason and the ids it named; the goal goes on. */
static void test_bad_commands(void **state)
{
    imoabc_robot_command_t c;
    unsigned char junk[41], *copy;
    fx_t *f;
    int len, wheels;
    (void)state;

    f = fx_new(IMOABC_PLAN_REQUEST_T_FOLLOW_KNEE);
    lt_command_default(&c, 0, 30, -1); /* a zeroed command is no command */
    expect_refused(f, &c, IMOABC_PLANNER_STATUS_T_CODE_RANGE);
    assert_string_equal(f->col.last_reject_reason,
                        "command 0 unknown: CANCEL 1, STOP 2, RESUME 3, ESTOP 4, RELEASE 5");
    lt_command_default(&c, 9, 31, -1);
    expect_refused(f, &c, IMOABC_PLANNER_STATUS_T_CODE_RANGE);
    lt_command_default(&c, IMOABC_ROBOT_COMMAND_T_CANCEL, 32, -1);
    c.max_wheel_decel = NAN;
    expect_refused(f, &c, IMOABC_PLANNER_STATUS_T_CODE_NOT_FINITE);
    assert_string_equal(f->col.last_reject_reason, "max_wheel_decel is not finite");
    c.command_id = 33;
    c.max_wheel_decel = INFINITY;
    expect_refused(f, &c, IMOABC_PLANNER_STATUS_T_CODE_NOT_FINITE);
    lt_command_default(&c, IMOABC_ROBOT_COMMAND_T_STOP, 34, -1);
    c.max_wheel_decel = -1.0;
    expect_refused(f, &c, IMOABC_PLANNER_STATUS_T_CODE_RANGE);
    c.command_id = 35;
    c.max_wheel_decel = 1.0; /* below a tenth of 60 rad/s^2 */
    expect_refused(f, &c, IMOABC_PLANNER_STATUS_T_CODE_RANGE);
    assert_non_null(strstr(f->col.last_reject_reason, "below 6, a tenth"));
    lt_command_default(&c, IMOABC_ROBOT_COMMAND_T_CANCEL, -1, -1);
    expect_refused(f, &c, IMOABC_PLANNER_STATUS_T_CODE_RANGE);
    assert_string_equal(f->col.last_reject_reason, "command_id -1: must be >= 0");
    lt_command_default(&c, IMOABC_ROBOT_COMMAND_T_CANCEL, 36, -7);
    expect_refused(f, &c, IMOABC_PLANNER_STATUS_T_CODE_RANGE);
    /* A request that is not in force: nothing happens to the one that is. */
    lt_command_default(&c, IMOABC_ROBOT_COMMAND_T_CANCEL, 37, 12345);
    expect_refused(f, &c, IMOABC_PLANNER_STATUS_T_CODE_NOT_ACTIVE);
    assert_string_equal(f->col.last_reject_reason,
                        "request 12345 is not in force (request 77 is); nothing done");
    c.command = IMOABC_ROBOT_COMMAND_T_STOP;
    c.command_id = 38;
    expect_refused(f, &c, IMOABC_PLANNER_STATUS_T_CODE_NOT_ACTIVE);
    lt_command_default(&c, IMOABC_ROBOT_COMMAND_T_RESUME, 39, -1);
    expect_refused(f, &c, IMOABC_PLANNER_STATUS_T_CODE_NOT_ACTIVE);
    /* Bytes that are no command name no request and no command. */
    memset(junk, 0x5a, sizeof junk);
    copy = malloc(sizeof junk);
    assert_non_null(copy);
    memcpy(copy, junk, sizeof junk);
    len = (int)sizeof junk;
    {
        int before = f->col.rejected_by_code[IMOABC_PLANNER_STATUS_T_CODE_DECODE], i;
        pub(f, "IMOABC_COMMAND", copy, &len);
        for (i = 0; i < 50 && f->col.rejected_by_code[IMOABC_PLANNER_STATUS_T_CODE_DECODE] ==
                                  before; i++) {
            assert_true(imoabc_plannerd_spin(f->d, 2) >= 0);
        }
        assert_int_equal(f->col.rejected_by_code[IMOABC_PLANNER_STATUS_T_CODE_DECODE],
                         before + 1);
        assert_true(f->col.last_reject_request_id == -1);
        assert_true(f->col.last_reject_command_id == -1);
    }
    /* A command one byte short, and one far too long. */
    lt_command_default(&c, IMOABC_ROBOT_COMMAND_T_CANCEL, 40, -1);
    {
        unsigned char *enc = lt_encode_command(&c, &len);
        int before = f->col.rejected_by_code[IMOABC_PLANNER_STATUS_T_CODE_DECODE], i;
        assert_non_null(enc);
        len -= 1;
        pub(f, "IMOABC_COMMAND", enc, &len);
        for (i = 0; i < 50 && f->col.rejected_by_code[IMOABC_PLANNER_STATUS_T_CODE_DECODE] ==
                                  before; i++) {
            assert_true(imoabc_plannerd_spin(f->d, 2) >= 0);
        }
        assert_int_equal(f->col.rejected_by_code[IMOABC_PLANNER_STATUS_T_CODE_DECODE],
                         before + 1);
        enc = calloc(1, 5000);
        assert_non_null(enc);
        len = 5000;
        before = f->col.rejected_by_code[IMOABC_PLANNER_STATUS_T_CODE_SIZE];
        pub(f, "IMOABC_COMMAND", enc, &len);
        for (i = 0; i < 50 && f->col.rejected_by_code[IMOABC_PLANNER_STATUS_T_CODE_SIZE] == before;
             i++) {
            assert_true(imoabc_plannerd_spin(f->d, 2) >= 0);
        }
        assert_int_equal(f->col.rejected_by_code[IMOABC_PLANNER_STATUS_T_CODE_SIZE], before + 1);
        assert_string_equal(f->col.last_reject_reason, "oversized robot command");
    }
    /* The goal went on through all of it. */
    assert_int_equal(f->col.commands, 0);
    assert_int_equal(daemon_state(f), IMOABC_PLANNER_STATUS_T_STATE_FOLLOWING);
    wheels = f->col.wheels_count;
    spin_for(f, 200);
    assert_true(f->col.wheels_count > wheels);
    assert_true(f->col.last_wheels.request_id == 77);
    assert_true(f->col.last_wheels.w1 != 0.0 || f->col.last_wheels.w2 != 0.0);
    fx_free(f);
}

/* Commands to a daemon with a map and no goal: CANCEL and STOP of
 * whatever is in force are acknowledged (there is nothing to do), one
 * naming a request is refused, RESUME too; RELEASE without an emergency
 * stop is acknowledged; an ESTOP latches. No wheel command goes out. */
static void test_commands_when_idle(void **state)
{
    imoabc_robot_command_t c;
    fx_t *f;
    (void)state;

    f = fx_new(-1);
    lt_command_default(&c, IMOABC_ROBOT_COMMAND_T_CANCEL, 50, -1);
    expect_ack(f, &c, -1, IMOABC_PLANNER_STATUS_T_STATE_IDLE);
    assert_string_equal(f->col.last_command_reason,
                        "CANCEL (command 50): no goal to cancel; no wheel command goes out");
    lt_command_default(&c, IMOABC_ROBOT_COMMAND_T_STOP, 51, -1);
    expect_ack(f, &c, -1, IMOABC_PLANNER_STATUS_T_STATE_IDLE);
    lt_command_default(&c, IMOABC_ROBOT_COMMAND_T_CANCEL, 52, 5);
    expect_refused(f, &c, IMOABC_PLANNER_STATUS_T_CODE_NOT_ACTIVE);
    assert_string_equal(f->col.last_reject_reason,
                        "request 5 is not in force (no goal is); nothing done");
    lt_command_default(&c, IMOABC_ROBOT_COMMAND_T_RESUME, 53, -1);
    expect_refused(f, &c, IMOABC_PLANNER_STATUS_T_CODE_NOT_ACTIVE);
    lt_command_default(&c, IMOABC_ROBOT_COMMAND_T_RELEASE, 54, -1);
    expect_ack(f, &c, -1, IMOABC_PLANNER_STATUS_T_STATE_IDLE);
    assert_string_equal(f->col.last_command_reason,
                        "RELEASE (command 54): no emergency stop in force");
    lt_command_default(&c, IMOABC_ROBOT_COMMAND_T_ESTOP, 55, -1);
    expect_ack(f, &c, -1, IMOABC_PLANNER_STATUS_T_STATE_ESTOP);
    spin_for(f, 1100); /* a heartbeat says so too */
    assert_int_equal(f->col.last_status_fields.state, IMOABC_PLANNER_STATUS_T_STATE_ESTOP);
    lt_command_default(&c, IMOABC_ROBOT_COMMAND_T_RELEASE, 56, -1);
    expect_ack(f, &c, -1, IMOABC_PLANNER_STATUS_T_STATE_IDLE);
    assert_int_equal(f->col.wheels_count, 0);
    fx_free(f);
}

/* A request waiting to be planned when a command names it (or names
 * whatever is in force) is never planned: CODE_CANCELLED about it, with
 * the command's id, and its one empty set; the acknowledgement is about
 * it. An ESTOP cancels one whatever it names. */
static void test_command_cancels_waiting_request(void **state)
{
    static const int8_t kinds[3] = {IMOABC_ROBOT_COMMAND_T_CANCEL, IMOABC_ROBOT_COMMAND_T_STOP,
                                    IMOABC_ROBOT_COMMAND_T_ESTOP};
    imoabc_robot_command_t c;
    imoabc_plan_request_t r;
    imoabc_plannerd_stats_t st;
    fx_t *f;
    int k, i;
    (void)state;

    for (k = 0; k < 3; ++k) {
        f = fx_new(-1);
        lt_request_default(&r, 42);
        r.follow = IMOABC_PLAN_REQUEST_T_FOLLOW_KNEE;
        pub_req(f, &r); /* both wait in the queue: one spin drains them */
        lt_command_default(&c, kinds[k], 60, k == 1 ? 42 : -1);
        pub_command(f, &c);
        for (i = 0; i < 100 && f->col.commands == 0; i++) {
            assert_true(imoabc_plannerd_spin(f->d, 2) >= 0);
        }
        wait_sets(f, 1);
        assert_int_equal(f->col.commands, 1);
        assert_true(f->col.last_command.request_id == 42);
        assert_int_equal(f->col.rejected_by_code[IMOABC_PLANNER_STATUS_T_CODE_CANCELLED], 1);
        assert_true(f->col.last_reject_request_id == 42);
        assert_true(f->col.last_reject_command_id == 60);
        assert_int_equal(f->col.last_set->request_id, 42);
        assert_int_equal(f->col.last_set->num_paths, 0);
        spin_for(f, 100);
        imoabc_plannerd_stats(f->d, &st);
        assert_int_equal(st.plans, 0);
        assert_int_equal(f->col.wheels_count, 0);
        fx_free(f);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_cancel),
        cmocka_unit_test(test_stop_resume),
        cmocka_unit_test(test_estop),
        cmocka_unit_test(test_bad_commands),
        cmocka_unit_test(test_commands_when_idle),
        cmocka_unit_test(test_command_cancels_waiting_request),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
