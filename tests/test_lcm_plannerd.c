/*
 * test_lcm_plannerd.c - the planner daemon in-process over memq://:
 * request -> Pareto set, every rejection status, anytime deadline, following
 * to the goal with a replan on a new map, and no heap call in the planning
 * loop. Expectations come from the map geometry and the independent
 * collision checker (tests/support/checker.h), never from the daemon itself.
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

#include "lcm/convert.h"
#include "lcm/lcmtest.h"
#include "lcm/plannerd.h"
#include "lcm/plannerd_follow.h"
#include "support/checker.h"

#include "support/heapcount.h"

static int g_loops;
static void count_hook(void *user, int entering)
{
    (void)user;
    heapcount_enabled = entering;
    if (entering) {
        g_loops++;
    }
}

/* ---- fixture ---- */
typedef struct {
    lcm_t *lc;
    imoabc_plannerd_t *d;
    lt_collector_t col;
    lt_grid_t g;
} fx_t;

/* 1 while a following test runs again with the daemon's default curves. */
static int g_curves;

static void fx_options(imoabc_plannerd_options_t *o)
{
    imoabc_plannerd_options_default(o);
    o->log = NULL;
    o->population = 30;
    o->default_iterations = 20;
    o->max_iterations = 200;
    o->max_cells = 10000;
    /* A quick robot keeps the closed-loop test short: 1.8 m/s. */
    o->robot.max_wheel_speed_rad_s = 120.0;
    o->robot.max_wheel_accel_rad_s2 = 1000.0;
    o->control_rate_hz = 50.0;
    o->tracker.max_speed_m_s = 0.0; /* the wheel limit */
    /* Polylines, as planned: these tests check the planner's sets and the
     * polyline tracker; test_default_follows_curve runs the default, and
     * the following tests run again with it (g_curves, run_with_curves). */
    o->turn_radius_from_robot = g_curves;
}

static fx_t *fx_new(const imoabc_plannerd_options_t *o)
{
    fx_t *f = calloc(1, sizeof *f);
    imoabc_error_t why;
    assert_non_null(f);
    f->lc = lcm_create("memq://");
    assert_non_null(f->lc);
    f->d = imoabc_plannerd_create(o, &why);
    assert_non_null(f->d);
    assert_int_equal(imoabc_plannerd_attach(f->d, f->lc), 0);
    lt_collector_subscribe(&f->col, f->lc);
    assert_int_equal(lt_grid_make(&f->g, 0), 0);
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

/* len is read after buf is computed: lt_encode_* set it. */
static void pub(fx_t *f, const char *ch, void *buf, const int *len)
{
    assert_non_null(buf);
    assert_int_equal(lcm_publish(f->lc, ch, buf, (unsigned)*len), 0);
    free(buf);
}

static void pub_map(fx_t *f, const lt_grid_t *g, int64_t id)
{
    int len;
    pub(f, "IMOABC_MAP", lt_encode_map(g, id, &len), &len);
}

/* The fixture's map as message id with one field changed: decoded,
 * edited by edit(m, value), encoded again. malloc'd; *len set. */
typedef void (*map_edit_fn)(imoabc_occupancy_map_t *m, double value);

static void *encode_map_edited(fx_t *f, int64_t id, map_edit_fn edit, double value, int *len)
{
    imoabc_occupancy_map_t m;
    void *enc, *out;
    int n;
    enc = lt_encode_map(&f->g, id, &n);
    assert_true(imoabc_occupancy_map_t_decode(enc, 0, n, &m) >= 0);
    edit(&m, value);
    *len = imoabc_occupancy_map_t_encoded_size(&m);
    out = malloc((size_t)*len);
    assert_non_null(out);
    assert_int_equal(imoabc_occupancy_map_t_encode(out, 0, *len, &m), *len);
    imoabc_occupancy_map_t_decode_cleanup(&m);
    free(enc);
    return out;
}

static void edit_resolution(imoabc_occupancy_map_t *m, double v)
{
    m->resolution = v;
}

static void edit_unit(imoabc_occupancy_map_t *m, double v)
{
    m->unit_m = v;
}

/* Layers given as inflation_radius (map units) instead of layer_cost. */
static void edit_inflation_radius(imoabc_occupancy_map_t *m, double v)
{
    m->num_layers = 0;
    m->inflation_radius = v;
}

static void pub_req(fx_t *f, const imoabc_plan_request_t *r)
{
    int len;
    pub(f, "IMOABC_PLAN_REQUEST", lt_encode_request(r, &len), &len);
}

/* Spin until the collector has seen n Pareto sets (or 20 s pass). */
static void wait_sets(fx_t *f, int n)
{
    int64_t end = lt_now_us() + 20000000;
    while (f->col.pareto_count < n && lt_now_us() < end) {
        assert_true(imoabc_plannerd_spin(f->d, 5) >= 0);
    }
    /* Deliver what the last spin published (statuses after the set). */
    (void)imoabc_plannerd_spin(f->d, 0);
    (void)imoabc_plannerd_spin(f->d, 0);
    assert_int_equal(f->col.pareto_count, n);
}

/* Independent checks of one published set on grid g. */
static void check_set(const imoabc_pareto_set_t *s, const imoabc_grid_t *g, double sx,
                      double sy, double gx, double gy)
{
    int32_t i, k;
    assert_true(s->num_paths >= 1);
    assert_true(s->knee_index >= 0 && s->knee_index < s->num_paths);
    for (i = 0; i < s->num_paths; i++) {
        const imoabc_pareto_path_t *p = &s->paths[i];
        imoabc_path_t path;
        double len = 0.0;
        assert_int_equal(imoabc_lcm_path_from_msg(p, &path), IMOABC_OK);
        assert_true(fabs(p->x[0] - sx) < 1e-9 && fabs(p->y[0] - sy) < 1e-9);
        assert_true(fabs(p->x[p->num_points - 1] - gx) < 1e-9);
        assert_true(fabs(p->y[p->num_points - 1] - gy) < 1e-9);
        for (k = 0; k + 1 < p->num_points; k++) {
            len += hypot(p->x[k + 1] - p->x[k], p->y[k + 1] - p->y[k]);
        }
        assert_true(fabs(len - p->length) < 1e-6 * (1.0 + len));
        assert_true(checker_path_free(g, &path));
        /* The straight line is blocked by the wall: every path is longer. */
        assert_true(p->length > 460.0);
        if (i > 0) {
            assert_true(s->paths[i - 1].length <= p->length);
        }
    }
}

/* A daemon with map 11 that has answered request 42 with one set. */
static fx_t *fx_planned_once(imoabc_plannerd_options_t *o, imoabc_plan_request_t *r)
{
    fx_t *f;
    fx_options(o);
    f = fx_new(o);
    pub_map(f, &f->g, 11);
    lt_request_default(r, 42);
    pub_req(f, r);
    wait_sets(f, 1);
    return f;
}

static void test_request_to_pareto_set(void **state)
{
    imoabc_plannerd_options_t o;
    imoabc_plan_request_t r;
    imoabc_plannerd_stats_t st;
    fx_t *f;
    (void)state;

    f = fx_planned_once(&o, &r);
    assert_int_equal(f->col.last_set->request_id, 42);
    assert_int_equal(f->col.last_set->map_id, 11);
    assert_int_equal(f->col.last_set->status, IMOABC_PARETO_SET_T_STATUS_DONE);
    assert_int_equal(f->col.last_set->iterations, 20);
    assert_int_equal(f->col.last_set->follow_index, -1);
    assert_int_equal(f->col.last_set->replan, 0);
    assert_int_equal(f->col.last_set->num_curves, 0); /* no --min-turn-radius */
    assert_true(f->col.last_set->hypervolume >= 0.0 && f->col.last_set->hypervolume <= 1.0);
    check_set(f->col.last_set, &f->g.grid, 20.0, 250.0, 480.0, 250.0);
    assert_int_equal(f->col.map_accepted, 1);
    imoabc_plannerd_stats(f->d, &st);
    assert_int_equal(st.plans, 1);
    assert_int_equal(st.rejected, 0);
    assert_int_equal(st.state, IMOABC_PLANNER_STATUS_T_STATE_IDLE);
    /* The app announces a recreated connection through the daemon. */
    imoabc_plannerd_note_reconnect(f->d, 3);
    (void)imoabc_plannerd_spin(f->d, 0);
    assert_int_equal(f->col.reconnected, 1);
    fx_free(f);
}

/* With --min-turn-radius R the set carries curves, checked here without the
 * library: each runs from start to goal, every three samples turn no
 * tighter than R except around a kept corner, no chord on an arc is longer
 * than R / 2, every gap is free by the dense checker, the path's length is
 * the sum of its sample gaps; the set is sorted and non-dominated, its knee
 * and follow index are members. */
static void test_curves_in_pareto_set(void **state)
{
    const double R = 10.0;
    imoabc_plannerd_options_t o;
    imoabc_plan_request_t r;
    const imoabc_pareto_set_t *s;
    fx_t *f;
    int32_t i, j, k, blends = 0;
    (void)state;

    fx_options(&o);
    o.min_turn_radius = R;
    f = fx_new(&o);
    pub_map(f, &f->g, 11);
    lt_request_default(&r, 43);
    pub_req(f, &r);
    wait_sets(f, 1);
    s = f->col.last_set;
    assert_int_equal(s->status, IMOABC_PARETO_SET_T_STATUS_DONE);
    assert_true(s->num_paths >= 1);
    assert_true(s->knee_index >= 0 && s->knee_index < s->num_paths);
    assert_int_equal(s->num_curves, s->num_paths);
    for (i = 0; i < s->num_paths; i++) {
        const imoabc_pareto_path_t *p = &s->paths[i];
        const imoabc_pareto_curve_t *c = &s->curves[i];
        double len = 0.0;
        int32_t n = c->num_samples;
        assert_true(n >= 2);
        assert_true(c->x[0] == 20.0 && c->y[0] == 250.0);
        assert_true(c->x[n - 1] == 480.0 && c->y[n - 1] == 250.0);
        assert_true(p->num_points >= 2); /* the polyline it was smoothed from */
        for (k = 0; k + 1 < n; k++) {
            imoabc_point_t a = {c->x[k], c->y[k]};
            imoabc_point_t b = {c->x[k + 1], c->y[k + 1]};
            double gap = hypot(b.x - a.x, b.y - a.y);
            assert_true(checker_segment_free(&f->g.grid, a, b));
            assert_true(fabs(c->curvature[k]) <= (1.0 + 1e-9) / R);
            if (c->curvature[k] != 0.0) {
                assert_true(gap <= 0.5 * R * (1.0 + 1e-9));
                blends++;
            }
            len += gap;
        }
        for (k = 1; k + 1 < n; k++) {
            double ax = c->x[k - 1], ay = c->y[k - 1];
            double bx = c->x[k], by = c->y[k];
            double cx = c->x[k + 1], cy = c->y[k + 1];
            double cross = (bx - ax) * (cy - ay) - (by - ay) * (cx - ax);
            double rr = cross == 0.0 ? HUGE_VAL
                                     : hypot(bx - ax, by - ay) * hypot(cx - bx, cy - by) *
                                           hypot(ax - cx, ay - cy) / (2.0 * fabs(cross));
            assert_true(c->kept[k] == 0 || c->kept[k] == 1);
            assert_true(c->kept[k] == 1 || rr >= R * (1.0 - 1e-9));
        }
        assert_true(fabs(len - p->length) <= 1e-9 * len);
        if (i > 0) {
            assert_true(s->paths[i - 1].length < p->length);
        }
        for (j = 0; j < s->num_paths; j++) {
            const imoabc_pareto_path_t *q = &s->paths[j];
            assert_false(j != i && q->length <= p->length && q->safety <= p->safety &&
                         (q->length < p->length || q->safety < p->safety));
        }
    }
    assert_true(blends > 0);
    fx_free(f);

    /* The option is checked. */
    fx_options(&o);
    o.min_turn_radius = -1.0;
    assert_null(imoabc_plannerd_create(&o, NULL));
}

/* Send one request, expect an empty set with set_status and a rejection. */
/* The rejection is a status about r's own request id, even for the
 * daemon's first request (its sender matches answers by that id). */
static void expect_request_rejected(fx_t *f, const imoabc_plan_request_t *r, int32_t code,
                                    int8_t set_status)
{
    int before = f->col.rejected_by_code[code], sets = f->col.pareto_count;
    pub_req(f, r);
    wait_sets(f, sets + 1);
    assert_int_equal(f->col.last_set->status, set_status);
    assert_int_equal(f->col.last_set->num_paths, 0);
    assert_int_equal(f->col.last_set->request_id, r->request_id);
    assert_int_equal(f->col.rejected_by_code[code], before + 1);
    assert_int_equal(f->col.last_reject_request_id, r->request_id);
}

/* Publish raw bytes on a channel, spin, expect one rejection with code. */
static void expect_rejected(fx_t *f, const char *ch, void *buf, const int *len, int32_t code)
{
    int before = f->col.rejected_by_code[code], i;
    pub(f, ch, buf, len);
    for (i = 0; i < 20 && f->col.rejected_by_code[code] == before; i++) {
        (void)imoabc_plannerd_spin(f->d, 2);
    }
    assert_int_equal(f->col.rejected_by_code[code], before + 1);
}

static void test_rejections(void **state)
{
    imoabc_plannerd_options_t o;
    imoabc_plan_request_t r;
    imoabc_robot_state_t s;
    lt_grid_t trap, big;
    fx_t *f;
    int len, cells;
    unsigned char junk[40];
    size_t n;
    (void)state;

    fx_options(&o);
    f = fx_new(&o);

    /* A request before any map. */
    lt_request_default(&r, 1);
    expect_request_rejected(f, &r, IMOABC_PLANNER_STATUS_T_CODE_NO_MAP,
                            IMOABC_PARETO_SET_T_STATUS_ERROR);
    pub_map(f, &f->g, 1);
    /* Goal outside the 500 x 500 map, goal inside the wall. */
    lt_request_default(&r, 2);
    r.goal_x = 600.0;
    expect_request_rejected(f, &r, IMOABC_PLANNER_STATUS_T_CODE_OUTSIDE,
                            IMOABC_PARETO_SET_T_STATUS_ERROR);
    assert_string_equal(f->col.last_reject_reason,
                        "goal (600, 250) is outside the map [0, 500] x [0, 500]");
    lt_request_default(&r, 3);
    r.goal_x = 250.0;
    expect_request_rejected(f, &r, IMOABC_PLANNER_STATUS_T_CODE_BLOCKED,
                            IMOABC_PARETO_SET_T_STATUS_ERROR);
    assert_string_equal(f->col.last_reject_reason, "goal (250, 250) is inside an obstacle");
    /* A start 3 units right of the wall (x 200-300) is free space, but the
     * default body's radius, hypot(0.03 + 0.01, 0.0225) m = 4.59 units,
     * keeps the robot out: the reason says that, not "obstacle". */
    lt_request_default(&r, 30);
    r.start_x = 303.0;
    expect_request_rejected(f, &r, IMOABC_PLANNER_STATUS_T_CODE_BLOCKED,
                            IMOABC_PARETO_SET_T_STATUS_ERROR);
    assert_string_equal(f->col.last_reject_reason,
                        "start (303, 250) is nearer an obstacle than the robot radius "
                        "(4.58939 map units)");
    /* 2 units from the map's right edge, a wall for the body. */
    lt_request_default(&r, 31);
    r.goal_x = 498.0;
    expect_request_rejected(f, &r, IMOABC_PLANNER_STATUS_T_CODE_BLOCKED,
                            IMOABC_PARETO_SET_T_STATUS_ERROR);
    assert_string_equal(f->col.last_reject_reason,
                        "goal (498, 250) is nearer the map's edge than the robot radius "
                        "(4.58939 map units)");
    /* start_from_robot with no robot state. */
    lt_request_default(&r, 4);
    r.start_from_robot = 1;
    expect_request_rejected(f, &r, IMOABC_PLANNER_STATUS_T_CODE_NO_STATE,
                            IMOABC_PARETO_SET_T_STATUS_ERROR);

    /* Invalid but readable requests are refused before planning, by their
     * own id, and each still gets its one empty set (a client may wait on
     * the Pareto channel alone). */
    lt_request_default(&r, 5);
    r.goal_y = NAN;
    expect_request_rejected(f, &r, IMOABC_PLANNER_STATUS_T_CODE_NOT_FINITE,
                            IMOABC_PARETO_SET_T_STATUS_ERROR);
    lt_request_default(&r, 6);
    r.max_iterations = 201;
    expect_request_rejected(f, &r, IMOABC_PLANNER_STATUS_T_CODE_RANGE,
                            IMOABC_PARETO_SET_T_STATUS_ERROR);
    /* Bytes that are no plan request at all, and an oversized payload. */
    memset(junk, 0xa5, sizeof junk);
    {
        int jl = (int)sizeof junk, l8 = 8192, l20 = 20000, l12 = 12;
        void *b = malloc(sizeof junk);
        memcpy(b, junk, sizeof junk);
        expect_rejected(f, "IMOABC_PLAN_REQUEST", b, &jl,
                        IMOABC_PLANNER_STATUS_T_CODE_DECODE);
        b = calloc(1, 8192);
        expect_rejected(f, "IMOABC_PLAN_REQUEST", b, &l8, IMOABC_PLANNER_STATUS_T_CODE_SIZE);
        b = malloc(sizeof junk);
        memcpy(b, junk, sizeof junk);
        expect_rejected(f, "IMOABC_MAP", b, &jl,
                        IMOABC_PLANNER_STATUS_T_CODE_DECODE);
        b = calloc(1, 20000);
        expect_rejected(f, "IMOABC_ROBOT_STATE", b, &l20, IMOABC_PLANNER_STATUS_T_CODE_SIZE);
        b = calloc(1, 12);
        expect_rejected(f, "IMOABC_ROBOT_STATE", b, &l12, IMOABC_PLANNER_STATUS_T_CODE_DECODE);
    }
    /* A robot state with NaN. */
    memset(&s, 0, sizeof s);
    s.theta = NAN;
    expect_rejected(f, "IMOABC_ROBOT_STATE", lt_encode_state(&s, &len), &len,
                    IMOABC_PLANNER_STATUS_T_CODE_NOT_FINITE);
    s.theta = 0.0;
    s.collision = 7;
    expect_rejected(f, "IMOABC_ROBOT_STATE", lt_encode_state(&s, &len), &len,
                    IMOABC_PLANNER_STATUS_T_CODE_RANGE);

    /* A map beyond --max-cells (10000): 101 x 100 cells. */
    n = imoabc_grid_size(101, 100);
    big.buf = malloc(n);
    assert_int_equal(imoabc_grid_init(&big.grid, 101, 100, 5.0, 0, 0, big.buf, n), IMOABC_OK);
    imoabc_inflation_default(&big.inf);
    assert_int_equal(imoabc_grid_finalize(&big.grid, &big.inf), IMOABC_OK);
    expect_rejected(f, "IMOABC_MAP", lt_encode_map(&big, 9, &len), &len,
                    IMOABC_PLANNER_STATUS_T_CODE_SIZE);
    /* A map payload far beyond the capacity is refused before decoding. */
    cells = 200000;
    expect_rejected(f, "IMOABC_MAP", calloc(1, (size_t)cells), &cells,
                    IMOABC_PLANNER_STATUS_T_CODE_SIZE);
    lt_grid_free(&big);

    /* No path: the goal is free but walled in. */
    assert_int_equal(lt_grid_make(&trap, 0), 0);
    assert_int_equal(imoabc_grid_add_rect(&trap.grid, 440, 210, 500, 220), IMOABC_OK);
    assert_int_equal(imoabc_grid_add_rect(&trap.grid, 440, 280, 500, 290), IMOABC_OK);
    assert_int_equal(imoabc_grid_add_rect(&trap.grid, 440, 210, 450, 290), IMOABC_OK);
    assert_int_equal(imoabc_grid_finalize(&trap.grid, &trap.inf), IMOABC_OK);
    pub_map(f, &trap, 2);
    /* The walls close the goal's region (x 450-500, y 220-280) against the
     * map's edge: the planner's start-up test refuses it. */
    lt_request_default(&r, 7);
    expect_request_rejected(f, &r, IMOABC_PLANNER_STATUS_T_CODE_NO_PATH,
                            IMOABC_PARETO_SET_T_STATUS_ERROR);
    assert_string_equal(f->col.last_reject_reason,
                        "no collision-free path from (20, 250) to (480, 250): no free region "
                        "holds both");
    lt_grid_free(&trap);

    /* Still answers a valid request after all of that. */
    pub_map(f, &f->g, 3);
    lt_request_default(&r, 8);
    pub_req(f, &r);
    wait_sets(f, f->col.pareto_count + 1);
    check_set(f->col.last_set, &f->g.grid, 20.0, 250.0, 480.0, 250.0);
    fx_free(f);
}

/* A flood of bad messages is logged in bursts of 10 a second; the count
 * of the rest comes within about a second of the flood's end, at a
 * heartbeat, not with some later rejection. */
static void test_rejection_log_summary(void **state)
{
    imoabc_plannerd_options_t o;
    unsigned char junk[64];
    char line[256];
    fx_t *f;
    FILE *log = tmpfile();
    int i, shown = 0, summary = 0;
    int64_t end;
    (void)state;

    assert_non_null(log);
    fx_options(&o);
    o.log = log;
    o.status_rate_hz = 5.0;
    f = fx_new(&o);
    memset(junk, 0xa5, sizeof junk);
    for (i = 0; i < 25; ++i) {
        assert_int_equal(lcm_publish(f->lc, "IMOABC_PLAN_REQUEST", junk, sizeof junk), 0);
    }
    end = lt_now_us() + 5000000;
    while (lt_now_us() < end && summary == 0) {
        assert_true(imoabc_plannerd_spin(f->d, 50) >= 0);
        fflush(log);
        rewind(log);
        shown = 0;
        while (fgets(line, sizeof line, log) != NULL) {
            shown += strstr(line, "rejected a message on IMOABC_PLAN_REQUEST") != NULL;
            summary += strstr(line, "15 more rejections not logged") != NULL;
        }
        fseek(log, 0, SEEK_END);
    }
    assert_int_equal(f->col.rejected_by_code[IMOABC_PLANNER_STATUS_T_CODE_DECODE], 25);
    assert_int_equal(shown, 10);
    assert_int_equal(summary, 1);
    fx_free(f);
    fclose(log);
}

/* A map the robot cannot be planned on: at 0.05 units a cell the default
 * body's radius, 4.59 units, would span 92 cells, beyond the 64 a grid
 * supports. It is refused with the numbers, and the map in force stays:
 * the next request is planned on it. */
static void test_unloadable_map_keeps_map(void **state)
{
    imoabc_plannerd_options_t o;
    imoabc_plan_request_t r;
    fx_t *f;
    void *fine;
    int len2;
    (void)state;

    f = fx_planned_once(&o, &r);
    assert_int_equal(f->col.last_set->map_id, 11);

    fine = encode_map_edited(f, 12, edit_resolution, 0.05, &len2);
    expect_rejected(f, "IMOABC_MAP", fine, &len2, IMOABC_PLANNER_STATUS_T_CODE_SIZE);
    assert_non_null(strstr(f->col.last_reject_reason,
                           "map 12 not loaded: the robot radius, 4.58939 map units, is 92 "
                           "cells"));

    lt_request_default(&r, 43);
    pub_req(f, &r);
    wait_sets(f, 2);
    assert_int_equal(f->col.last_set->request_id, 43);
    assert_int_equal(f->col.last_set->map_id, 11);
    assert_int_equal(f->col.last_set->status, IMOABC_PARETO_SET_T_STATUS_DONE);
    check_set(f->col.last_set, &f->g.grid, 20.0, 250.0, 480.0, 250.0);
    fx_free(f);
}

static void test_deadline_returns_best_so_far(void **state)
{
    imoabc_plannerd_options_t o;
    imoabc_plan_request_t r;
    fx_t *f;
    (void)state;

    fx_options(&o);
    f = fx_new(&o);
    pub_map(f, &f->g, 1);
    lt_request_default(&r, 9);
    r.max_iterations = 200;
    r.deadline_ms = 30;
    pub_req(f, &r);
    wait_sets(f, 1);
    /* 200 iterations of 30 sources do not fit in 30 ms; whatever the machine,
     * the set is either complete or marked as cut by the deadline. */
    if (f->col.last_set->status == IMOABC_PARETO_SET_T_STATUS_DEADLINE) {
        assert_true(f->col.last_set->iterations < 200);
    } else {
        assert_int_equal(f->col.last_set->status, IMOABC_PARETO_SET_T_STATUS_DONE);
    }
    if (f->col.last_set->num_paths > 0) {
        check_set(f->col.last_set, &f->g.grid, 20.0, 250.0, 480.0, 250.0);
    }
    fx_free(f);
}

/* Heartbeats keep coming while a plan runs, with the state PLANNING: a
 * client watching them must be able to tell a long plan from a dead
 * daemon. 1000 iterations of 100 sources take over a hundred milliseconds
 * here, ten and more heartbeat periods at 100 Hz; the assertion only
 * needs one, so a faster machine passes too. */
static void test_heartbeat_while_planning(void **state)
{
    imoabc_plannerd_options_t o;
    imoabc_plan_request_t r;
    fx_t *f;
    (void)state;

    fx_options(&o);
    o.population = 100;
    o.max_iterations = 1000;
    o.status_rate_hz = 100.0;
    f = fx_new(&o);
    pub_map(f, &f->g, 1);
    lt_request_default(&r, 10);
    r.max_iterations = 1000;
    r.follow = IMOABC_PLAN_REQUEST_T_FOLLOW_NONE;
    pub_req(f, &r);
    wait_sets(f, 1);
    assert_int_equal(f->col.last_set->status, IMOABC_PARETO_SET_T_STATUS_DONE);
    assert_int_equal(f->col.last_set->iterations, 1000);
    assert_true(f->col.planning_heartbeats >= 1);
    /* They tell how far the plan has got (before, the last plan's count:
     * none here). */
    assert_true(f->col.planning_iterations_max >= 1);
    assert_true(f->col.planning_iterations_max <= 1000);
    fx_free(f);
}

/* Spin the daemon for ms milliseconds; with s, report the robot state s
 * every 20 ms meanwhile (a robot standing still). */
static void spin_for(fx_t *f, int ms, const imoabc_robot_state_t *s)
{
    int64_t end = lt_now_us() + (int64_t)ms * 1000, next = 0;
    int len;

    while (lt_now_us() < end) {
        if (s != NULL && lt_now_us() >= next) {
            next = lt_now_us() + 20000;
            pub(f, "IMOABC_ROBOT_STATE", lt_encode_state(s, &len), &len);
        }
        assert_true(imoabc_plannerd_spin(f->d, 2) >= 0);
    }
}

/* A daemon with options o follows request 77, of max_iterations (0: the
 * request default's), from a robot standing at (20, 250). */
static fx_t *fx_following_with(const imoabc_plannerd_options_t *o, imoabc_robot_state_t *s,
                               int8_t follow, int32_t follow_index, int32_t max_iterations)
{
    imoabc_plan_request_t r;
    imoabc_plannerd_stats_t st;
    fx_t *f;
    int len;

    f = fx_new(o);
    pub_map(f, &f->g, 1);
    memset(s, 0, sizeof *s);
    s->x = 20.0;
    s->y = 250.0;
    pub(f, "IMOABC_ROBOT_STATE", lt_encode_state(s, &len), &len);
    lt_request_default(&r, 77);
    r.start_from_robot = 1;
    r.follow = follow;
    r.follow_index = follow_index;
    if (max_iterations > 0) {
        r.max_iterations = max_iterations;
    }
    pub_req(f, &r);
    wait_sets(f, 1);
    imoabc_plannerd_stats(f->d, &st);
    assert_int_equal(st.state, IMOABC_PLANNER_STATUS_T_STATE_FOLLOWING);
    return f;
}

/* The same with the test's default options, into o. */
static fx_t *fx_following(imoabc_plannerd_options_t *o, imoabc_robot_state_t *s, int8_t follow,
                          int32_t follow_index)
{
    fx_options(o);
    return fx_following_with(o, s, follow, follow_index, 0);
}

/* Someone else's bad input while a goal is followed: unreadable request
 * bytes are refused naming no request (id -1), a map claiming id -1 ("no
 * map" in statuses) is refused, and a readable request that cannot start
 * (its goal inside the wall) is refused with its own id before it takes
 * the robot over, so the goal in force goes on. */
static void test_refusals_leave_the_goal(void **state)
{
    imoabc_plannerd_options_t o;
    imoabc_plan_request_t r;
    imoabc_robot_state_t s;
    imoabc_plannerd_stats_t st;
    unsigned char junk[40];
    void *enc;
    fx_t *f;
    int len, sets, wheels;
    (void)state;

    f = fx_following(&o, &s, IMOABC_PLAN_REQUEST_T_FOLLOW_KNEE, 0);
    memset(junk, 0x5a, sizeof junk);
    len = (int)sizeof junk;
    {
        unsigned char *copy = malloc(sizeof junk);
        assert_non_null(copy);
        memcpy(copy, junk, sizeof junk);
        expect_rejected(f, "IMOABC_PLAN_REQUEST", copy, &len, IMOABC_PLANNER_STATUS_T_CODE_DECODE);
    }
    assert_int_equal(f->col.last_reject_request_id, -1);
    enc = lt_encode_map(&f->g, -1, &len);
    expect_rejected(f, "IMOABC_MAP", enc, &len, IMOABC_PLANNER_STATUS_T_CODE_RANGE);
    assert_non_null(strstr(f->col.last_reject_reason, "map_id -1"));

    sets = f->col.pareto_count;
    lt_request_default(&r, 99);
    r.goal_x = 250.0; /* inside the wall x in [200, 300], y in [100, 400] */
    r.goal_y = 250.0;
    enc = lt_encode_request(&r, &len);
    expect_rejected(f, "IMOABC_PLAN_REQUEST", enc, &len, IMOABC_PLANNER_STATUS_T_CODE_BLOCKED);
    assert_int_equal(f->col.last_reject_request_id, 99);
    spin_for(f, 100, &s);
    assert_int_equal(f->col.pareto_count, sets + 1); /* request 99's empty set */
    assert_int_equal(f->col.last_set->request_id, 99);
    imoabc_plannerd_stats(f->d, &st);
    assert_int_equal(st.state, IMOABC_PLANNER_STATUS_T_STATE_FOLLOWING);
    wheels = f->col.wheels_count;
    spin_for(f, 200, &s);
    assert_true(f->col.wheels_count > wheels);
    assert_int_equal(f->col.last_wheels.request_id, 77);
    fx_free(f);
}


/* The robot reports at (x, y): the next set, the one after the first sets,
 * must be a replan that starts there. */
static void expect_replan_from(fx_t *f, imoabc_robot_state_t *s, int sets, double x, double y)
{
    s->x = x;
    s->y = y;
    spin_for(f, 60, s);
    wait_sets(f, sets + 1);
    assert_int_equal(f->col.last_set->replan, 1);
    assert_true(f->col.last_set->num_paths >= 1);
    assert_true(fabs(f->col.last_set->paths[0].x[0] - x) < 1e-9);
    assert_true(fabs(f->col.last_set->paths[0].y[0] - y) < 1e-9);
}
/* A replan starts from where the robot is. With its state gone stale the
 * daemon does not know that, so the replan waits for a fresh state, then
 * plans from it; and a goal followed by index follows the new set's knee,
 * since an index names a path of the old set. */
static void test_replan_rules(void **state)
{
    imoabc_plannerd_options_t o;
    imoabc_robot_state_t s;
    lt_grid_t g1;
    fx_t *f;
    int len, sets;
    (void)state;

    f = fx_following(&o, &s, IMOABC_PLAN_REQUEST_T_FOLLOW_INDEX, 1000); /* the last path */
    assert_true(f->col.last_set->num_paths >= 3);
    assert_int_equal(f->col.last_set->follow_index, f->col.last_set->num_paths - 1);
    sets = f->col.pareto_count;
    spin_for(f, 700, NULL); /* past --state-timeout: the state is stale */
    /* Said once, so that a watcher sees why the robot stopped. */
    assert_int_equal(f->col.rejected_by_code[IMOABC_PLANNER_STATUS_T_CODE_NO_STATE], 1);
    assert_string_equal(f->col.last_reject_reason,
                        "no fresh robot state: holding the robot still");
    assert_int_equal(lt_grid_make(&g1, 1), 0);
    pub(f, "IMOABC_MAP", lt_encode_map(&g1, 2, &len), &len);
    spin_for(f, 300, NULL);
    assert_int_equal(f->col.pareto_count, sets);
    assert_int_equal(f->col.replans, 0);
    /* The robot reports again, somewhere else. */
    expect_replan_from(f, &s, sets, 60.0, 240.0);
    assert_int_equal(f->col.replans, 1);
    assert_true(f->col.last_set->knee_index != f->col.last_set->num_paths - 1);
    assert_int_equal(f->col.last_set->follow_index, f->col.last_set->knee_index);
    lt_grid_free(&g1);
    fx_free(f);
}

/* The robot turns up far from the path it follows (here 1.5 m away, as
 * after a gap in its state during which it was carried off, or a pushed
 * robot): the daemon stops it and replans from where it is, to the same
 * goal, without a new map. It used to drive the old path from there. A
 * robot on its path is not replanned for; with the check off neither is
 * one that has left it. */
static void test_off_path_replans(void **state)
{
    imoabc_plannerd_options_t o;
    imoabc_robot_state_t s;
    imoabc_plannerd_stats_t st;
    fx_t *f;
    int sets, wheels;
    (void)state;

    f = fx_following(&o, &s, IMOABC_PLAN_REQUEST_T_FOLLOW_KNEE, 0);
    sets = f->col.pareto_count;
    spin_for(f, 200, &s); /* on its path's first point */
    assert_int_equal(f->col.replans, 0);
    assert_int_equal(f->col.pareto_count, sets);
    expect_replan_from(f, &s, sets, 60.0, 100.0);
    assert_int_equal(f->col.replans, 1);
    imoabc_plannerd_stats(f->d, &st);
    assert_int_equal(st.state, IMOABC_PLANNER_STATUS_T_STATE_FOLLOWING);
    /* Following the new path from there: no further replan. */
    spin_for(f, 200, &s);
    assert_int_equal(f->col.replans, 1);
    fx_free(f);

    /* The check off: the same jump replans nothing. */
    fx_options(&o);
    o.max_off_path_m = 0.0;
    f = fx_following_with(&o, &s, IMOABC_PLAN_REQUEST_T_FOLLOW_KNEE, 0, 0);
    wheels = f->col.wheels_count;
    s.x = 60.0;
    s.y = 100.0;
    spin_for(f, 300, &s);
    assert_int_equal(f->col.replans, 0);
    assert_int_equal(f->col.pareto_count, 1);
    assert_true(f->col.wheels_count > wheels); /* still driving the old path */
    fx_free(f);
}

/* A replan after a new map, with the robot reporting far from its old
 * path: while the replan runs (here several control ticks long), the old
 * path's off-path check stops the robot but must not ask for a second
 * replan; the one running started from the robot and is followed. It
 * asked for one, and a third set came (seen under valgrind in CI). */
static void test_one_replan_while_off_path(void **state)
{
    imoabc_plannerd_options_t o;
    imoabc_robot_state_t s;
    lt_grid_t g1;
    fx_t *f;
    int len;
    (void)state;

    fx_options(&o);
    o.max_iterations = 1000;
    /* The last, safest path, far from (60, 240); 1000 iterations, so the
     * replan runs to its 300 ms budget and control ticks fall inside. */
    f = fx_following_with(&o, &s, IMOABC_PLAN_REQUEST_T_FOLLOW_INDEX, 1000, 1000);
    assert_int_equal(lt_grid_make(&g1, 1), 0);
    s.x = 60.0;
    s.y = 240.0;
    pub(f, "IMOABC_ROBOT_STATE", lt_encode_state(&s, &len), &len);
    pub(f, "IMOABC_MAP", lt_encode_map(&g1, 2, &len), &len);
    wait_sets(f, 2);
    spin_for(f, 800, &s);
    assert_int_equal(f->col.replans, 1);
    assert_int_equal(f->col.pareto_count, 2);
    lt_grid_free(&g1);
    fx_free(f);
}

/* Stops keep to the robot's wheel acceleration (60 rad/s^2 at 50 Hz: 1.2
 * rad/s a command): when another request takes the robot over without a
 * path to follow (FOLLOW_NONE), and when the robot's state goes stale, the
 * command comes down step by step to zero. Both used to drop to zero in
 * one message. */
static void test_stops_keep_the_acceleration_limit(void **state)
{
    imoabc_plannerd_options_t o;
    imoabc_plan_request_t r;
    imoabc_robot_state_t s;
    fx_t *f;
    double step;
    int phase;
    (void)state;

    for (phase = 0; phase < 2; ++phase) {
        fx_options(&o);
        o.robot.max_wheel_accel_rad_s2 = 60.0;
        step = o.robot.max_wheel_accel_rad_s2 / o.control_rate_hz;
        f = fx_following_with(&o, &s, IMOABC_PLAN_REQUEST_T_FOLLOW_KNEE, 0, 0);
        spin_for(f, 300, &s); /* speeding up: the stand-in robot stays put */
        assert_true(fabs(f->col.last_wheels.w1) + fabs(f->col.last_wheels.w2) > 4.0 * step);
        if (phase == 0) {
            lt_request_default(&r, 91);
            r.start_from_robot = 1;
            r.follow = IMOABC_PLAN_REQUEST_T_FOLLOW_NONE;
            pub_req(f, &r);
            wait_sets(f, 2);
            spin_for(f, 800, &s);
        } else {
            spin_for(f, 1500, NULL); /* no state: stale after 0.5 s */
        }
        assert_true(f->col.last_wheels.w1 == 0.0 && f->col.last_wheels.w2 == 0.0);
        if (f->col.max_wheel_step > step + 1e-9) {
            fail_msg("phase %d: a wheel command changed by %g rad/s, more than %g", phase,
                     f->col.max_wheel_step, step);
        }
        fx_free(f);
    }
}

/* A map that puts an obstacle on the way ahead (a moving box's update)
 * while the robot speeds up along its path: the robot brakes, within the
 * wheels' acceleration, while the replan runs (1000 iterations: its 300 ms
 * deadline, control ticks between its steps), instead of driving on along
 * the old path into the box. A 20 x 20 block 40 units along the first
 * segment does that; the same block in the far corner (5, 5)-(25, 25)
 * changes nothing: the commands keep rising until the replan's path. */
static void test_brakes_for_a_blocked_path_ahead(void **state)
{
    imoabc_plannerd_options_t o;
    imoabc_robot_state_t s;
    const imoabc_pareto_path_t *p;
    lt_grid_t g1;
    fx_t *f;
    double before, after, step, dx, dy, l, cx, cy;
    int phase, len;
    (void)state;

    for (phase = 0; phase < 2; ++phase) {
        fx_options(&o);
        o.max_iterations = 1000;
        o.robot.max_wheel_accel_rad_s2 = 60.0;
        step = o.robot.max_wheel_accel_rad_s2 / o.control_rate_hz;
        f = fx_following_with(&o, &s, IMOABC_PLAN_REQUEST_T_FOLLOW_KNEE, 0, 1000);
        p = &f->col.last_set->paths[f->col.last_set->follow_index];
        dx = p->x[1] - p->x[0];
        dy = p->y[1] - p->y[0];
        l = hypot(dx, dy);
        assert_true(l > 60.0);
        /* Facing along the first segment: no turn in place, the wheels
         * speed up straight ahead (the stand-in robot stays put). */
        s.theta = atan2(dy, dx);
        spin_for(f, 300, &s);
        before = fabs(f->col.last_wheels.w1) + fabs(f->col.last_wheels.w2);
        assert_true(before > 4.0 * step);
        cx = phase == 0 ? p->x[0] + 40.0 * dx / l : 15.0;
        cy = phase == 0 ? p->y[0] + 40.0 * dy / l : 15.0;
        assert_int_equal(lt_grid_make(&g1, 0), 0);
        assert_int_equal(imoabc_grid_add_rect(&g1.grid, cx - 10.0, cy - 10.0, cx + 10.0,
                                              cy + 10.0), IMOABC_OK);
        assert_int_equal(imoabc_grid_finalize(&g1.grid, &g1.inf), IMOABC_OK);
        pub(f, "IMOABC_ROBOT_STATE", lt_encode_state(&s, &len), &len);
        pub(f, "IMOABC_MAP", lt_encode_map(&g1, 2, &len), &len);
        wait_sets(f, 2);
        after = fabs(f->col.last_wheels.w1) + fabs(f->col.last_wheels.w2);
        assert_int_equal(f->col.replans, 1);
        if (phase == 0) {
            /* Several ticks of braking in the 300 ms, none beyond the limit. */
            if (!(after < before - 2.0 * step)) {
                fail_msg("blocked ahead: wheels %g rad/s before the map, %g at the replan's "
                         "set: the robot did not brake", before, after);
            }
        } else if (!(after > before)) {
            fail_msg("blocked elsewhere: wheels %g rad/s before the map, %g at the replan's "
                     "set: the robot braked for nothing", before, after);
        }
        if (f->col.max_wheel_step > step + 1e-9) {
            fail_msg("phase %d: a wheel command changed by %g rad/s, more than %g", phase,
                     f->col.max_wheel_step, step);
        }
        lt_grid_free(&g1);
        fx_free(f);
    }
}

/* A daemon stopped while it drives the robot sends a zero command first,
 * then no more; the goal is dropped (nothing replans it). It used to go
 * without a word, and the robot kept its last arc until its own timeout. */
static void test_stop_robot_on_shutdown(void **state)
{
    imoabc_plannerd_options_t o;
    imoabc_robot_state_t s;
    fx_t *f;
    int wheels;
    (void)state;

    f = fx_following(&o, &s, IMOABC_PLAN_REQUEST_T_FOLLOW_KNEE, 0);
    spin_for(f, 100, &s); /* commands flow (the stand-in robot stays put) */
    wheels = f->col.wheels_count;
    assert_true(wheels > 0);
    assert_int_equal(imoabc_plannerd_stop_robot(f->d), 1);
    spin_for(f, 200, &s);
    assert_true(f->col.wheels_count > wheels);
    assert_true(f->col.last_wheels.w1 == 0.0 && f->col.last_wheels.w2 == 0.0);
    wheels = f->col.wheels_count;
    spin_for(f, 200, &s);
    assert_int_equal(f->col.wheels_count, wheels); /* no more after the zero */
    assert_int_equal(f->col.replans, 0);
    assert_int_equal(imoabc_plannerd_stop_robot(f->d), 0);
    assert_int_equal(imoabc_plannerd_stop_robot(NULL), 0);
    fx_free(f);
}

/* Closed loop: a stand-in robot driven by the published wheel speeds. */
/* The default daemon smooths with R from the robot and follows the knee's
 * curve: the quick robot of fx_options cruises at two thirds of its 1.8 m/s
 * wheel limit, 1.2 m/s, where the turn rate bound (3 rad/s) needs r >= 0.4
 * m and the outer wheel r >= l v / (2 (1.8 - v)) = 0.045 m: R = 40 units.
 * Every curve keeps |curvature| <= 1 / R; the robot reaches the goal in
 * free space and stops on the way at most once per kept corner of the
 * curve it follows. */
static void test_default_follows_curve(void **state)
{
    const double R = 0.4 / 0.01;
    imoabc_plannerd_options_t o;
    imoabc_plan_request_t r;
    imoabc_robot_state_t s;
    lt_robot_t bot;
    fx_t *f;
    int len, last_wheels = 0, steps, moving = 0, stops = 0, kept = 0;
    int32_t i, k, follow;
    int64_t t_prev, t_end, next_state_us = 0;
    (void)state;

    fx_options(&o);
    o.turn_radius_from_robot = 1; /* the default */
    f = fx_new(&o);
    pub_map(f, &f->g, 1);
    lt_robot_init(&bot, 20.0, 250.0, 0.0);
    lt_robot_state(&bot, &s);
    pub(f, "IMOABC_ROBOT_STATE", lt_encode_state(&s, &len), &len);
    lt_request_default(&r, 78);
    r.start_from_robot = 1;
    r.follow = IMOABC_PLAN_REQUEST_T_FOLLOW_KNEE;
    pub_req(f, &r);

    t_prev = lt_now_us();
    t_end = t_prev + 25000000;
    for (steps = 0; f->col.goal_reached == 0 && lt_now_us() < t_end && steps < 5000000;
         steps++) {
        int64_t now;
        assert_true(imoabc_plannerd_spin(f->d, 2) >= 0);
        if (f->col.wheels_count != last_wheels) {
            double v;
            last_wheels = f->col.wheels_count;
            bot.w1 = f->col.last_wheels.w1;
            bot.w2 = f->col.last_wheels.w2;
            v = 0.5 * o.robot.wheel_radius_m * (bot.w1 + bot.w2);
            if (v > 0.2) {
                moving = 1;
            } else if (moving && fabs(v) < 1e-3 &&
                       hypot(bot.pose.x - 480.0, bot.pose.y - 250.0) > 5.0) {
                stops++;
                moving = 0;
            }
        }
        now = lt_now_us();
        lt_robot_step(&bot, (double)(now - t_prev) * 1e-6);
        t_prev = now;
        {
            imoabc_point_t p = {bot.pose.x, bot.pose.y};
            assert_true(imoabc_grid_point_free(&f->g.grid, p));
        }
        if (now >= next_state_us) {
            next_state_us = now + 10000;
            lt_robot_state(&bot, &s);
            pub(f, "IMOABC_ROBOT_STATE", lt_encode_state(&s, &len), &len);
        }
    }
    assert_int_equal(f->col.goal_reached, 1);
    assert_int_equal(f->col.pareto_count, 1);
    assert_true(f->col.last_set->num_paths >= 1);
    assert_int_equal(f->col.last_set->num_curves, f->col.last_set->num_paths);
    for (i = 0; i < f->col.last_set->num_curves; i++) {
        const imoabc_pareto_curve_t *c = &f->col.last_set->curves[i];
        for (k = 0; k < c->num_samples; k++) {
            assert_true(fabs(c->curvature[k]) <= (1.0 + 1e-9) / R);
        }
    }
    follow = f->col.last_set->follow_index;
    assert_int_equal(follow, f->col.last_set->knee_index);
    for (k = 1; k + 1 < f->col.last_set->curves[follow].num_samples; k++) {
        kept += f->col.last_set->curves[follow].kept[k];
    }
    assert_true(stops <= kept);
    assert_true(hypot(bot.pose.x - 480.0, bot.pose.y - 250.0) < 5.0);
    fx_free(f);

    /* --min-turn-radius 0 (turn_radius_from_robot 0): polylines. */
    fx_options(&o);
    f = fx_planned_once(&o, &r);
    assert_int_equal(f->col.last_set->num_curves, 0);
    fx_free(f);
}

/* A following test again with the daemon's default: curves from the robot. */
static void run_with_curves(void (*test)(void **), void **state)
{
    g_curves = 1;
    test(state);
    g_curves = 0;
}

/* Back to polylines also after a failed run (cmocka leaves by longjmp). */
static int polylines_again(void **state)
{
    (void)state;
    g_curves = 0;
    return 0;
}

/* The daemon's following takes a curve the tracker holds as a curve (1),
 * one beyond IMOABC_TRACKER_MAX_SAMPLES as the member's polyline instead
 * (2), and refuses both when neither is valid (0), the path in force
 * staying. */
static void test_follow_curve_capacity(void **state)
{
    static imoabc_pd_follow_t f;
    static imoabc_sample_t samples[IMOABC_TRACKER_MAX_SAMPLES + 1];
    imoabc_plannerd_options_t o;
    imoabc_curve_t curve;
    imoabc_path_t path;
    int32_t i;
    (void)state;

    fx_options(&o);
    assert_int_equal(imoabc_pd_follow_init(&f, &o, NULL, NULL), 0);
    memset(samples, 0, sizeof samples);
    for (i = 0; i <= IMOABC_TRACKER_MAX_SAMPLES; i++) {
        samples[i].x = 20.0 + 0.1 * (double)i;
        samples[i].y = 250.0;
    }
    memset(&path, 0, sizeof path);
    path.count = 2;
    path.pt[0].x = 20.0;
    path.pt[0].y = 250.0;
    path.pt[1].x = 480.0;
    path.pt[1].y = 250.0;
    assert_int_equal(imoabc_curve_init(&curve, samples, IMOABC_TRACKER_MAX_SAMPLES + 1),
                     IMOABC_OK);
    curve.count = 10;
    assert_int_equal(imoabc_pd_follow_curve(&f, &curve, &path, 1), 1);
    assert_int_equal(f.tracker.ccount, 10);
    assert_true(imoabc_pd_follow_driving(&f));
    curve.count = IMOABC_TRACKER_MAX_SAMPLES + 1;
    assert_int_equal(imoabc_pd_follow_curve(&f, &curve, &path, 2), 2);
    assert_int_equal(f.tracker.ccount, 0);
    assert_int_equal(f.tracker.count, 2);
    path.count = 1;
    assert_int_equal(imoabc_pd_follow_curve(&f, &curve, &path, 3), 0);
    assert_int_equal(f.tracker.count, 2); /* the polyline in force stays */
}

/* Drive the stand-in robot bot with the daemon's wheel commands until the
 * goal is reached or 25 s pass, the robot reporting at 100 Hz as a
 * simulator would; each step, after the robot moved, calls each (may be
 * NULL) with the time. */
typedef void (*standin_step_fn)(fx_t *f, lt_robot_t *bot, int64_t now, void *user);

static void drive_standin(fx_t *f, lt_robot_t *bot, standin_step_fn each, void *user)
{
    imoabc_robot_state_t s;
    int len, last_wheels = f->col.wheels_count, steps;
    int64_t t_prev = lt_now_us(), t_end = t_prev + 25000000, next_state_us = 0;

    for (steps = 0; f->col.goal_reached == 0 && lt_now_us() < t_end && steps < 5000000;
         steps++) {
        int64_t now;
        assert_true(imoabc_plannerd_spin(f->d, 2) >= 0);
        if (f->col.wheels_count != last_wheels) {
            last_wheels = f->col.wheels_count;
            bot->w1 = f->col.last_wheels.w1;
            bot->w2 = f->col.last_wheels.w2;
        }
        now = lt_now_us();
        lt_robot_step(bot, (double)(now - t_prev) * 1e-6);
        t_prev = now;
        if (each != NULL) {
            each(f, bot, now, user);
        }
        if (now >= next_state_us) {
            next_state_us = now + 10000;
            lt_robot_state(bot, &s);
            pub(f, "IMOABC_ROBOT_STATE", lt_encode_state(&s, &len), &len);
        }
    }
}

/* test_follow_replan_and_reach_goal's world: the map in force changes
 * once the robot is under way. */
typedef struct {
    lt_grid_t g1;
    int replanned;
    int64_t next_map_us;
} replan_world_t;

static void replan_world_step(fx_t *f, lt_robot_t *bot, int64_t now, void *user)
{
    replan_world_t *w = (replan_world_t *)user;
    /* The robot stays in free space of the map in force. */
    {
        imoabc_point_t p = {bot->pose.x, bot->pose.y};
        assert_true(imoabc_grid_point_free(w->replanned ? &w->g1.grid : &f->g.grid, p));
    }
    /* Like the simulator, the sender republishes the map in force for
     * late joiners: the same id must not trigger a replan. */
    if (now >= w->next_map_us) {
        w->next_map_us = now + 300000;
        pub_map(f, w->replanned ? &w->g1 : &f->g, w->replanned ? 2 : 1);
    }
    /* Once under way, the map changes: a block appears near the goal. */
    if (!w->replanned && f->col.pareto_count == 1 && bot->pose.x > 40.0) {
        pub_map(f, &w->g1, 2);
        w->replanned = 1;
    }
}

static void test_follow_replan_and_reach_goal(void **state)
{
    imoabc_plannerd_options_t o;
    imoabc_plan_request_t r;
    imoabc_robot_state_t s;
    imoabc_plannerd_stats_t st;
    replan_world_t w;
    lt_robot_t bot;
    fx_t *f;
    int len, last_wheels, steps;
    (void)state;

    fx_options(&o);
    f = fx_new(&o);
    memset(&w, 0, sizeof w);
    assert_int_equal(lt_grid_make(&w.g1, 1), 0);
    pub_map(f, &f->g, 1);
    lt_robot_init(&bot, 20.0, 250.0, 0.0);
    lt_robot_state(&bot, &s);
    pub(f, "IMOABC_ROBOT_STATE", lt_encode_state(&s, &len), &len);
    lt_request_default(&r, 77);
    r.start_from_robot = 1;
    r.follow = IMOABC_PLAN_REQUEST_T_FOLLOW_KNEE;
    pub_req(f, &r);
    drive_standin(f, &bot, replan_world_step, &w);
    assert_int_equal(f->col.goal_reached, 1);
    assert_true(w.replanned);
    assert_int_equal(f->col.pareto_count, 2);
    assert_int_equal(f->col.replans, 1);
    assert_int_equal(f->col.last_set->replan, 1);
    /* The replan's PLAN_DONE came while the robot was following the old
     * path: its distance to the goal is unknown on the new path (-1), not
     * the old path's last value. */
    assert_true(f->col.plan_done_distance == -1.0);
    assert_int_equal(f->col.last_set->map_id, 2);
    assert_true(f->col.last_set->follow_index >= 0);
    assert_true(hypot(bot.pose.x - 480.0, bot.pose.y - 250.0) < 5.0);
    imoabc_plannerd_stats(f->d, &st);
    assert_int_equal(st.replans, 1);
    assert_int_equal(st.state, IMOABC_PLANNER_STATUS_T_STATE_GOAL_REACHED);
    /* After the goal, no more wheel speeds. */
    last_wheels = f->col.wheels_count;
    for (steps = 0; steps < 20; steps++) {
        (void)imoabc_plannerd_spin(f->d, 2);
    }
    assert_int_equal(f->col.wheels_count, last_wheels);
    lt_grid_free(&w.g1);
    fx_free(f);
}

/* Inputs injected (no lcm_t): the daemon's own code, planning loop and
 * tracker included, makes no heap call once created. */
static void test_no_heap_in_planning_loop(void **state)
{
    imoabc_plannerd_options_t o;
    imoabc_plannerd_t *d;
    imoabc_plan_request_t r;
    imoabc_robot_state_t s;
    imoabc_plannerd_stats_t st;
    lt_grid_t g, g1;
    void *map0, *map1, *req, *rs;
    int l0, l1, lr, ls, i;
    (void)state;

    fx_options(&o);
    o.plan_loop_hook = count_hook;
    d = imoabc_plannerd_create(&o, NULL);
    assert_non_null(d);
    assert_int_equal(lt_grid_make(&g, 0), 0);
    assert_int_equal(lt_grid_make(&g1, 1), 0);
    map0 = lt_encode_map(&g, 1, &l0);
    map1 = lt_encode_map(&g1, 2, &l1);
    lt_request_default(&r, 5);
    r.follow = IMOABC_PLAN_REQUEST_T_FOLLOW_KNEE;
    req = lt_encode_request(&r, &lr);
    memset(&s, 0, sizeof s);
    s.x = 20.0;
    s.y = 250.0;
    rs = lt_encode_state(&s, &ls);

    heapcount_calls = 0;
    g_loops = 0;
    imoabc_plannerd_inject(d, "IMOABC_MAP", map0, (size_t)l0);
    imoabc_plannerd_inject(d, "IMOABC_ROBOT_STATE", rs, (size_t)ls);
    imoabc_plannerd_inject(d, "IMOABC_PLAN_REQUEST", req, (size_t)lr);
    assert_true(imoabc_plannerd_spin(d, 0) >= 0);
    /* A new map while following: the replan is seeded and runs the loop again. */
    for (i = 0; i < 3; i++) {
        imoabc_plannerd_inject(d, "IMOABC_ROBOT_STATE", rs, (size_t)ls);
        imoabc_plannerd_inject(d, i == 1 ? "IMOABC_MAP" : "IMOABC_ROBOT_STATE",
                               i == 1 ? map1 : rs, (size_t)(i == 1 ? l1 : ls));
        assert_true(imoabc_plannerd_spin(d, 0) >= 0);
    }
    imoabc_plannerd_stats(d, &st);
    assert_int_equal(g_loops, 2);
    assert_int_equal(st.plans, 2);
    assert_int_equal(st.replans, 1);
    assert_int_equal(heapcount_calls, 0);

    free(map0);
    free(map1);
    free(req);
    free(rs);
    lt_grid_free(&g);
    lt_grid_free(&g1);
    imoabc_plannerd_destroy(d);
}

static void test_create_rejects_bad_options(void **state)
{
    imoabc_plannerd_options_t o;
    imoabc_error_t why;
    (void)state;

    fx_options(&o);
    o.max_cells = 0;
    assert_null(imoabc_plannerd_create(&o, &why));
    assert_true(strlen(why.reason) > 0);
    fx_options(&o);
    o.control_rate_hz = 0.0;
    assert_null(imoabc_plannerd_create(&o, &why));
    fx_options(&o);
    o.population = 1;
    assert_null(imoabc_plannerd_create(&o, &why));
    fx_options(&o);
    o.ch_map = NULL;
    assert_null(imoabc_plannerd_create(&o, &why));
    fx_options(&o);
    o.robot.track_width_m = -1.0;
    assert_null(imoabc_plannerd_create(&o, &why));
    fx_options(&o);
    o.inflation_radius = NAN;
    assert_null(imoabc_plannerd_create(&o, &why));
    assert_non_null(strstr(why.reason, "inflation radius"));
    o.inflation_radius = 2e9;
    assert_null(imoabc_plannerd_create(&o, &why));
    assert_null(imoabc_plannerd_create(NULL, NULL));
    assert_int_equal(imoabc_plannerd_spin(NULL, 0), -1);
    assert_int_equal(imoabc_plannerd_attach(NULL, NULL), -1);
    imoabc_plannerd_destroy(NULL);
}

/* --paper (options.paper) reaches the planner: the paper's IMO-ABC gives
 * a valid set, and not the one of the improved default for the same
 * request and seed. */
static void test_paper_option(void **state)
{
    double hv[2];
    int64_t evals[2];
    int32_t n[2], paper;
    (void)state;

    for (paper = 0; paper < 2; ++paper) {
        imoabc_plannerd_options_t o;
        imoabc_plan_request_t r;
        fx_t *f;
        fx_options(&o);
        o.paper = paper;
        f = fx_new(&o);
        pub_map(f, &f->g, 11);
        lt_request_default(&r, 42);
        pub_req(f, &r);
        wait_sets(f, 1);
        assert_int_equal(f->col.last_set->status, IMOABC_PARETO_SET_T_STATUS_DONE);
        check_set(f->col.last_set, &f->g.grid, 20.0, 250.0, 480.0, 250.0);
        hv[paper] = f->col.last_set->hypervolume;
        evals[paper] = f->col.last_set->evaluations;
        n[paper] = f->col.last_set->num_paths;
        fx_free(f);
    }
    assert_true(hv[0] != hv[1] || evals[0] != evals[1] || n[0] != n[1]);
}

/* The map of the fixture with its layers given as inflation_radius
 * (map units) instead of layer_cost. */
static void pub_map_radius(fx_t *f, int64_t id, double radius)
{
    int len;
    void *out = encode_map_edited(f, id, edit_inflation_radius, radius, &len);
    pub(f, "IMOABC_MAP", out, &len);
}

/* --inflation-radius (options.inflation_radius) reaches the grid the
 * daemon plans on: 30 units on the map's 10-unit cells is the message's own
 * three layers (the same set, bit for bit); 100 units gives a set whose
 * every safety is its path's on a grid built here with ten layers spread
 * over 100 units, and a message that says inflation_radius 100 itself gives
 * that set again; 700 units (70 layers) is refused with the numbers. */
static void test_inflation_option(void **state)
{
    static const double spans[4] = {-1.0, 30.0, 100.0, -1.0};
    double length[4], safety[4];
    int32_t n[4];
    int k, i, len;
    imoabc_plannerd_options_t o;
    imoabc_plan_request_t r;
    fx_t *f;
    (void)state;

    for (k = 0; k < 4; ++k) {
        const imoabc_pareto_set_t *s;
        fx_options(&o);
        o.robot_radius = 0.0;
        o.inflation_radius = spans[k];
        f = fx_new(&o);
        if (k == 3) {
            pub_map_radius(f, 11, 100.0);
        } else {
            pub_map(f, &f->g, 11);
        }
        lt_request_default(&r, 42);
        pub_req(f, &r);
        wait_sets(f, 1);
        s = f->col.last_set;
        assert_int_equal(s->status, IMOABC_PARETO_SET_T_STATUS_DONE);
        check_set(s, &f->g.grid, 20.0, 250.0, 480.0, 250.0);
        n[k] = s->num_paths;
        length[k] = safety[k] = 0.0;
        for (i = 0; i < s->num_paths; ++i) {
            length[k] += s->paths[i].length;
            safety[k] += s->paths[i].safety;
        }
        if (k == 2) {
            imoabc_occupancy_map_t m;
            imoabc_grid_t g;
            void *enc = lt_encode_map(&f->g, 11, &len), *buf;
            assert_true(imoabc_occupancy_map_t_decode(enc, 0, len, &m) >= 0);
            buf = malloc(imoabc_grid_size(m.width, m.height));
            assert_non_null(buf);
            assert_int_equal(imoabc_lcm_map_to_grid_inflated(&m, 0.0, 100.0, &g, buf,
                                                             imoabc_grid_size(m.width, m.height)),
                             IMOABC_OK);
            for (i = 0; i < s->num_paths; ++i) {
                imoabc_path_t path;
                assert_int_equal(imoabc_lcm_path_from_msg(&s->paths[i], &path), IMOABC_OK);
                assert_int_equal(imoabc_path_evaluate(&g, &path), IMOABC_OK);
                assert_true(path.obj.safety == s->paths[i].safety);
            }
            imoabc_occupancy_map_t_decode_cleanup(&m);
            free(buf);
            free(enc);
        }
        fx_free(f);
    }
    assert_int_equal(n[0], n[1]);
    assert_true(length[0] == length[1] && safety[0] == safety[1]);
    assert_true(safety[2] != safety[0]);
    assert_int_equal(n[3], n[2]);
    assert_true(length[3] == length[2] && safety[3] == safety[2]);

    fx_options(&o);
    o.inflation_radius = 700.0;
    f = fx_new(&o);
    {
        void *enc = lt_encode_map(&f->g, 12, &len);
        expect_rejected(f, "IMOABC_MAP", enc, &len, IMOABC_PLANNER_STATUS_T_CODE_SIZE);
    }
    assert_non_null(strstr(f->col.last_reject_reason,
                           "map 12 not loaded: --inflation-radius 700 is 70 cells at its "
                           "resolution 10, beyond the 64 layers"));
    fx_free(f);
}

/* The map's own unit (occupancy_map_t.unit_m) sizes the robot in its map
 * units. The test world's wall is x in [200, 300], y in [100, 400]; a path
 * from (20, 250) to (480, 250) that keeps clearance c from it lies at
 * y >= 400 + c (or <= 100 - c) wherever x is in [200, 300], so it is at
 * least 2 hypot(180, 150 + c) + 100 long. The default robot's clearance is
 * 0.0459 m: 4.59 units at 0.01 m a unit (bound 574.6), 15.3 units at
 * 0.003 m (bound 588.8). */
static double shortest_at_unit(const imoabc_plannerd_options_t *o, double unit_m, int64_t id)
{
    imoabc_plan_request_t r;
    void *out;
    int len2;
    double shortest;
    fx_t *f = fx_new(o);

    out = encode_map_edited(f, id, edit_unit, unit_m, &len2);
    pub(f, "IMOABC_MAP", out, &len2);
    lt_request_default(&r, 42);
    pub_req(f, &r);
    wait_sets(f, 1);
    assert_int_equal(f->col.last_set->status, IMOABC_PARETO_SET_T_STATUS_DONE);
    check_set(f->col.last_set, &f->g.grid, 20.0, 250.0, 480.0, 250.0);
    shortest = f->col.last_set->paths[0].length;
    fx_free(f);
    return shortest;
}

static void test_map_unit_from_message(void **state)
{
    const double bound_cm = 2.0 * hypot(180.0, 150.0 + 4.59) + 100.0;
    const double bound_3mm = 2.0 * hypot(180.0, 150.0 + 15.3) + 100.0;
    imoabc_plannerd_options_t o;
    double unsaid, said_cm, said_3mm;
    void *out;
    int len, len2;
    fx_t *f;
    (void)state;

    fx_options(&o);
    unsaid = shortest_at_unit(&o, 0.0, 11);
    said_cm = shortest_at_unit(&o, 0.01, 11);
    said_3mm = shortest_at_unit(&o, 0.003, 11);
    /* Not said is the daemon's own 0.01: the same plan. */
    assert_true(unsaid == said_cm);
    assert_true(said_cm >= bound_cm - 1e-9 && said_cm < bound_3mm);
    assert_true(said_3mm >= bound_3mm - 1e-9);

    /* A user's --map-unit-m that disagrees with the map's: refused with
     * both numbers, the map in force stays. */
    o.map_unit_given = 1;
    f = fx_new(&o);
    pub_map(f, &f->g, 11);
    for (len = 0; len < 20 && f->col.map_accepted == 0; len++) {
        (void)imoabc_plannerd_spin(f->d, 2);
    }
    assert_int_equal(f->col.map_accepted, 1);
    out = encode_map_edited(f, 12, edit_unit, 1.0, &len2);
    expect_rejected(f, "IMOABC_MAP", out, &len2, IMOABC_PLANNER_STATUS_T_CODE_RANGE);
    assert_non_null(strstr(f->col.last_reject_reason,
                           "map 12 not loaded: it says 1 m a map unit, the daemon was given "
                           "--map-unit-m 0.01"));
    assert_int_equal(f->col.last_status_fields.map_id, 11);
    fx_free(f);
}

/* Publish a parameters message and spin until the daemon answers it. */
static void pub_params(fx_t *f, const imoabc_planner_params_t *m, int32_t reject_code)
{
    int len = imoabc_planner_params_t_encoded_size(m), i;
    int applied = f->col.params_applied, rejected = f->col.rejected_by_code[reject_code];
    void *buf = malloc((size_t)len);
    assert_non_null(buf);
    assert_int_equal(imoabc_planner_params_t_encode(buf, 0, len, m), len);
    pub(f, "IMOABC_PLANNER_PARAMS", buf, &len);
    for (i = 0; i < 50 && f->col.params_applied == applied &&
                f->col.rejected_by_code[reject_code] == rejected;
         i++) {
        (void)imoabc_plannerd_spin(f->d, 2);
    }
    if (reject_code == IMOABC_PLANNER_STATUS_T_CODE_OK) {
        assert_int_equal(f->col.params_applied, applied + 1);
    } else {
        assert_int_equal(f->col.rejected_by_code[reject_code], rejected + 1);
        assert_int_equal(f->col.params_applied, applied);
    }
}

/* The members of the last set, as (length, safety) pairs. */
static int32_t set_members(const fx_t *f, double *out, int32_t cap)
{
    const imoabc_pareto_set_t *s = f->col.last_set;
    int32_t i;
    assert_true(s->num_paths <= cap);
    for (i = 0; i < s->num_paths; i++) {
        out[2 * i] = s->paths[i].length;
        out[2 * i + 1] = s->paths[i].safety;
    }
    return s->num_paths;
}

/* Plan request 42 on the fixture's map 11 after params m (NULL: none), with
 * a daemon made from o; the set's members into out. */
static int32_t plan_with(const imoabc_plannerd_options_t *o, const imoabc_planner_params_t *m,
                         double *out, int32_t cap, int32_t *status)
{
    imoabc_plan_request_t r;
    int32_t n;
    fx_t *f = fx_new(o);
    pub_map(f, &f->g, 11);
    if (m != NULL) {
        pub_params(f, m, IMOABC_PLANNER_STATUS_T_CODE_OK);
    }
    lt_request_default(&r, 42);
    pub_req(f, &r);
    wait_sets(f, 1);
    *status = f->col.last_set->status;
    n = set_members(f, out, cap);
    fx_free(f);
    return n;
}

/* A parameters message does what the same options at start do: the same
 * set, bit for bit, for a robot radius and for the paper's mode. The radius
 * of 15.3 units keeps the shortest path above 2 hypot(180, 165.3) + 100
 * (test_map_unit_from_message). Refusals change nothing and say why. */
static void test_params_message(void **state)
{
    enum { CAP = 2 * IMOABC_MAX_ARCHIVE };
    static double a[CAP], b[CAP];
    imoabc_plannerd_options_t o, started;
    imoabc_planner_params_t m;
    imoabc_plan_request_t r;
    int32_t na, nb, sa, sb;
    fx_t *f;
    (void)state;

    fx_options(&o);
    memset(&m, 0, sizeof m);
    m.params_id = 5;
    m.has_robot_radius = 1;
    m.robot_radius = 15.3;
    na = plan_with(&o, &m, a, CAP, &sa);
    started = o;
    started.robot_radius = 15.3;
    nb = plan_with(&started, NULL, b, CAP, &sb);
    assert_int_equal(na, nb);
    assert_int_equal(sa, sb);
    assert_memory_equal(a, b, (size_t)na * 2 * sizeof *a);
    assert_true(a[0] >= 2.0 * hypot(180.0, 150.0 + 15.3) + 100.0 - 1e-9);

    memset(&m, 0, sizeof m);
    m.params_id = 6;
    m.mode = IMOABC_PLANNER_PARAMS_T_MODE_PAPER;
    na = plan_with(&o, &m, a, CAP, &sa);
    started = o;
    started.paper = 1;
    nb = plan_with(&started, NULL, b, CAP, &sb);
    assert_int_equal(na, nb);
    assert_memory_equal(a, b, (size_t)na * 2 * sizeof *a);

    /* And back: a daemon started in the paper's mode, switched to the
     * improved one, plans as one started so (its workspace holds the grid
     * seeds the paper's mode does without). */
    memset(&m, 0, sizeof m);
    m.params_id = 12;
    m.mode = IMOABC_PLANNER_PARAMS_T_MODE_IMPROVED;
    na = plan_with(&started, &m, a, CAP, &sa);
    nb = plan_with(&o, NULL, b, CAP, &sb);
    assert_true(na > 0);
    assert_int_equal(na, nb);
    assert_int_equal(sa, sb);
    assert_memory_equal(a, b, (size_t)na * 2 * sizeof *a);

    /* Refused whole: a radius of 70 cells, and a deadline beyond the
     * protocol's; the next plan is the daemon's default one. */
    nb = plan_with(&o, NULL, b, CAP, &sb);
    f = fx_new(&o);
    pub_map(f, &f->g, 11);
    memset(&m, 0, sizeof m);
    m.params_id = 7;
    m.has_robot_radius = 1;
    m.robot_radius = 700.0;
    m.mode = IMOABC_PLANNER_PARAMS_T_MODE_PAPER;
    pub_params(f, &m, IMOABC_PLANNER_STATUS_T_CODE_SIZE);
    assert_non_null(strstr(f->col.last_reject_reason,
                           "params 7 refused: robot radius 700 map units is 70 cells at the "
                           "map's resolution 10, beyond the 64"));
    m.params_id = 8;
    m.has_robot_radius = 0;
    m.has_deadline = 1;
    m.deadline_ms = 600001;
    pub_params(f, &m, IMOABC_PLANNER_STATUS_T_CODE_RANGE);
    assert_non_null(strstr(f->col.last_reject_reason, "params 8 refused: deadline_ms 600001"));
    m.params_id = 9;
    m.has_deadline = 0;
    m.mode = 3;
    pub_params(f, &m, IMOABC_PLANNER_STATUS_T_CODE_RANGE);
    m.mode = IMOABC_PLANNER_PARAMS_T_MODE_KEEP;
    pub_params(f, &m, IMOABC_PLANNER_STATUS_T_CODE_RANGE); /* nothing to change */
    lt_request_default(&r, 42);
    pub_req(f, &r);
    wait_sets(f, 1);
    na = set_members(f, a, CAP);
    assert_int_equal(na, nb);
    assert_memory_equal(a, b, (size_t)na * 2 * sizeof *a);

    /* A deadline of 1 ms for requests that say none: the next plan stops
     * at it; a new radius while the goal is in force replans it. */
    memset(&m, 0, sizeof m);
    m.params_id = 10;
    m.has_deadline = 1;
    m.deadline_ms = 1;
    pub_params(f, &m, IMOABC_PLANNER_STATUS_T_CODE_OK);
    assert_non_null(strstr(f->col.last_params_reason, "params 10 applied: deadline 1 ms"));
    assert_int_equal(f->col.replans, 0);
    lt_request_default(&r, 43);
    r.max_iterations = 200; /* the cap of these tests */
    pub_req(f, &r);
    wait_sets(f, 2);
    assert_int_equal(f->col.last_set->status, IMOABC_PARETO_SET_T_STATUS_DEADLINE);
    fx_free(f);

    /* A new radius while a goal is followed: planned again from the robot. */
    {
        imoabc_robot_state_t rs;
        int sets;
        f = fx_following(&o, &rs, IMOABC_PLAN_REQUEST_T_FOLLOW_KNEE, 0);
        sets = f->col.pareto_count;
        memset(&m, 0, sizeof m);
        m.params_id = 11;
        m.has_robot_radius = 1;
        m.robot_radius = 0.0;
        pub_params(f, &m, IMOABC_PLANNER_STATUS_T_CODE_OK);
        spin_for(f, 60, &rs);
        wait_sets(f, sets + 1);
        assert_int_equal(f->col.last_set->replan, 1);
        assert_int_equal(f->col.replans, 1);
        /* A deadline alone does not change the world: no replan. */
        m.params_id = 12;
        m.has_robot_radius = 0;
        m.has_deadline = 1;
        m.deadline_ms = 50;
        pub_params(f, &m, IMOABC_PLANNER_STATUS_T_CODE_OK);
        spin_for(f, 200, &rs);
        assert_int_equal(f->col.pareto_count, sets + 1);
        fx_free(f);
    }
}

/* A goal heading (plan_request_t.has_goal_theta): the daemon drives a
 * stand-in robot to the goal, turns it there, and says the goal is reached
 * only when it faces the heading (within the tracker's 0.05 rad, and the
 * wheels at rest: at most a little further). South-west from an approach
 * heading east is a turn of 3 pi / 4. */
static void test_goal_heading_reached(void **state)
{
    const double want = -0.75 * IMOABC_PI;
    imoabc_plannerd_options_t o;
    imoabc_plan_request_t r;
    imoabc_robot_state_t s;
    lt_robot_t bot;
    fx_t *f;
    int len;
    (void)state;

    fx_options(&o);
    f = fx_new(&o);
    pub_map(f, &f->g, 1);
    lt_robot_init(&bot, 20.0, 250.0, 0.0);
    lt_robot_state(&bot, &s);
    pub(f, "IMOABC_ROBOT_STATE", lt_encode_state(&s, &len), &len);
    lt_request_default(&r, 78);
    r.start_from_robot = 1;
    r.follow = IMOABC_PLAN_REQUEST_T_FOLLOW_KNEE;
    r.has_goal_theta = 1;
    r.goal_theta = want;
    pub_req(f, &r);
    drive_standin(f, &bot, NULL, NULL);
    assert_int_equal(f->col.goal_reached, 1);
    assert_true(hypot(bot.pose.x - 480.0, bot.pose.y - 250.0) < 5.0);
    assert_true(fabs(imoabc_angle_wrap(bot.pose.theta_rad - want)) < 0.1);
    /* A heading that is not a number is refused at the gate. */
    lt_request_default(&r, 79);
    r.has_goal_theta = 1;
    r.goal_theta = NAN;
    expect_rejected(f, "IMOABC_PLAN_REQUEST", lt_encode_request(&r, &len), &len,
                    IMOABC_PLANNER_STATUS_T_CODE_NOT_FINITE);
    r.has_goal_theta = 2;
    r.goal_theta = 0.0;
    expect_rejected(f, "IMOABC_PLAN_REQUEST", lt_encode_request(&r, &len), &len,
                    IMOABC_PLANNER_STATUS_T_CODE_RANGE);
    fx_free(f);
}

/* The following tests with curves: the same rules hold for a curve. */
static void test_off_path_replans_curves(void **state)
{
    run_with_curves(test_off_path_replans, state);
}

static void test_one_replan_while_off_path_curves(void **state)
{
    run_with_curves(test_one_replan_while_off_path, state);
}

static void test_stops_keep_the_acceleration_limit_curves(void **state)
{
    run_with_curves(test_stops_keep_the_acceleration_limit, state);
}

static void test_follow_replan_and_reach_goal_curves(void **state)
{
    run_with_curves(test_follow_replan_and_reach_goal, state);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_request_to_pareto_set),
        cmocka_unit_test(test_curves_in_pareto_set),
        cmocka_unit_test(test_paper_option),
        cmocka_unit_test(test_inflation_option),
        cmocka_unit_test(test_map_unit_from_message),
        cmocka_unit_test(test_params_message),
        cmocka_unit_test(test_goal_heading_reached),
        cmocka_unit_test(test_rejections),
        cmocka_unit_test(test_unloadable_map_keeps_map),
        cmocka_unit_test(test_rejection_log_summary),
        cmocka_unit_test(test_deadline_returns_best_so_far),
        cmocka_unit_test(test_heartbeat_while_planning),
        cmocka_unit_test(test_refusals_leave_the_goal),
        cmocka_unit_test(test_replan_rules),
        cmocka_unit_test(test_off_path_replans),
        cmocka_unit_test(test_stop_robot_on_shutdown),
        cmocka_unit_test(test_one_replan_while_off_path),
        cmocka_unit_test(test_stops_keep_the_acceleration_limit),
        cmocka_unit_test(test_brakes_for_a_blocked_path_ahead),
        cmocka_unit_test(test_follow_replan_and_reach_goal),
        cmocka_unit_test(test_default_follows_curve),
        cmocka_unit_test(test_follow_curve_capacity),
        cmocka_unit_test_teardown(test_off_path_replans_curves, polylines_again),
        cmocka_unit_test_teardown(test_one_replan_while_off_path_curves, polylines_again),
        cmocka_unit_test_teardown(test_stops_keep_the_acceleration_limit_curves,
                                  polylines_again),
        cmocka_unit_test_teardown(test_follow_replan_and_reach_goal_curves, polylines_again),
        cmocka_unit_test(test_no_heap_in_planning_loop),
        cmocka_unit_test(test_create_rejects_bad_options),
    };
    return cmocka_run_group_tests_name("lcm_plannerd", tests, NULL, NULL);
}
