/*
 * test_run.c - the planner driver (src/run/run.c) on a fake clock.
 *
 * The clock advances by a scripted duration at each read, so every
 * deadline case is worked by hand: the run starts at t0 (the first read),
 * each step's end is one more read, and the rule is "stop when another step
 * as long as the last one would end at or past t0 + deadline_s". Also: the
 * evaluation budget stops within one step of its bound, the callback stops
 * the run, a failed step stops it with its error, and every algorithm run
 * through the driver ends on the same front as stepping it by hand.
 */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <string.h>

#include "imoabc/run.h"
#include "support/searchcfg.h"
#include "support/worlds.h"

static unsigned char buf_a[1 << 23], buf_b[1 << 23];
static imoabc_search_t sa, sb; /* large: static, not on the stack */

/* ---- a fake clock ------------------------------------------------------------ */

typedef struct {
    double t;          /* now */
    const double *dt;  /* advance at each read after the first, cycling */
    int32_t n, reads;
} fake_clock_t;

static double fake_now(void *user)
{
    fake_clock_t *c = user;
    if (c->reads > 0) {
        c->t += c->dt[(c->reads - 1) % c->n];
    }
    c->reads += 1;
    return c->t;
}

/* ---- fixtures ------------------------------------------------------------------ */

static void config(imoabc_search_config_t *cfg, imoabc_algo_t algo)
{
    small_search_config(cfg, algo);
    if (algo == IMOABC_ALGO_BOA) {
        cfg->u.boa.expansions_per_step = 16; /* many steps: the budgets have room to act */
    }
}

static void start(imoabc_search_t *s, imoabc_algo_t algo, unsigned char *buf, size_t len)
{
    static imoabc_grid_t g;
    imoabc_search_config_t cfg;

    g = two_routes();
    config(&cfg, algo);
    assert_int_equal(imoabc_search_init(s, &cfg, &g, P(20, 130), P(280, 130), buf, len),
                     IMOABC_OK);
}

/* ---- the deadline rule, by hand ----------------------------------------------- */

/* Steps of 1 s, deadline 3.5 s: after step 1 (t = 1) another would end at
 * 2; after step 2 (t = 2) at 3; after step 3 (t = 3) at 4 >= 3.5: stop
 * after 3 steps, 3 s used. */
static void test_deadline_even_steps(void **state)
{
    static const double dt[] = {1.0};
    fake_clock_t c = {100.0, dt, 1, 0};
    imoabc_run_budget_t b;
    imoabc_run_report_t r;
    (void)state;

    start(&sa, IMOABC_ALGO_ABC, buf_a, sizeof buf_a);
    imoabc_run_budget_default(&b);
    b.clock = fake_now;
    b.clock_user = &c;
    b.deadline_s = 3.5;
    assert_int_equal(imoabc_run(&sa, &b, NULL, NULL, &r), IMOABC_OK);
    assert_int_equal(r.stop, IMOABC_RUN_DEADLINE);
    assert_true(r.steps == 3);
    assert_true(r.elapsed_s == 3.0);
    assert_true(r.last_step_s == 1.0);
    assert_int_equal(r.status, IMOABC_OK);
}

/* Steps of 0.5, 0.5, 2 s, deadline 3 s: after step 2 (t = 1) another of
 * 0.5 ends at 1.5 < 3, go on; step 3 takes 2 s (t = 3): another ends at
 * 5: stop. The rule looks at the last step only. Exactly at the deadline
 * counts as past: with steps of 1 s and deadline 2 s, after step 1
 * another would end at 2: stop after 1 step. */
static void test_deadline_uneven_and_exact(void **state)
{
    static const double dt1[] = {0.5, 0.5, 2.0}, dt2[] = {1.0};
    fake_clock_t c1 = {0.0, dt1, 3, 0}, c2 = {0.0, dt2, 1, 0};
    imoabc_run_budget_t b;
    imoabc_run_report_t r;
    (void)state;

    start(&sa, IMOABC_ALGO_NSGA2, buf_a, sizeof buf_a);
    imoabc_run_budget_default(&b);
    b.clock = fake_now;
    b.clock_user = &c1;
    b.deadline_s = 3.0;
    assert_int_equal(imoabc_run(&sa, &b, NULL, NULL, &r), IMOABC_OK);
    assert_int_equal(r.stop, IMOABC_RUN_DEADLINE);
    assert_true(r.steps == 3);
    assert_true(r.elapsed_s == 3.0);

    start(&sa, IMOABC_ALGO_NSGA2, buf_a, sizeof buf_a);
    b.clock_user = &c2;
    b.deadline_s = 2.0;
    assert_int_equal(imoabc_run(&sa, &b, NULL, NULL, &r), IMOABC_OK);
    assert_int_equal(r.stop, IMOABC_RUN_DEADLINE);
    assert_true(r.steps == 1);
}

/* The first step always runs, even with a deadline of 0 or a first step
 * longer than the deadline. */
static void test_first_step_always_runs(void **state)
{
    static const double dt[] = {10.0};
    fake_clock_t c = {0.0, dt, 1, 0};
    imoabc_run_budget_t b;
    imoabc_run_report_t r;
    imoabc_progress_t p;
    (void)state;

    start(&sa, IMOABC_ALGO_MOPSO, buf_a, sizeof buf_a);
    imoabc_run_budget_default(&b);
    b.clock = fake_now;
    b.clock_user = &c;
    b.deadline_s = 0.0;
    assert_int_equal(imoabc_run(&sa, &b, NULL, NULL, &r), IMOABC_OK);
    assert_int_equal(r.stop, IMOABC_RUN_DEADLINE);
    assert_true(r.steps == 1);
    assert_true(r.elapsed_s == 10.0);
    assert_int_equal(imoabc_search_progress(&sa, &p), IMOABC_OK);
    assert_true(p.evaluations >= 1);
}

/* ---- the other budgets ---------------------------------------------------------- */

/* The evaluation budget stops at the first step that reaches it: the step
 * before had fewer, and the overshoot is at most one step's evaluations. */
static void test_evaluation_budget(void **state)
{
    static const int64_t budgets[] = {1, 25, 57, 300};
    int32_t a, k;
    (void)state;

    for (a = 0; a < IMOABC_ALGO_COUNT; ++a) {
        for (k = 0; k < 4; ++k) {
            imoabc_run_budget_t b;
            imoabc_run_report_t r;
            imoabc_progress_t before;
            int64_t steps;

            /* By hand: how many steps reach the budget, and the count just before. */
            start(&sb, (imoabc_algo_t)a, buf_b, sizeof buf_b);
            memset(&before, 0, sizeof before);
            for (steps = 0; steps < 100000; ++steps) {
                imoabc_progress_t p;
                imoabc_status_t st = imoabc_search_step(&sb);
                assert_int_equal(imoabc_search_progress(&sb, &p), IMOABC_OK);
                if (st != IMOABC_OK || p.evaluations >= budgets[k]) {
                    ++steps;
                    break;
                }
                before = p;
            }
            start(&sa, (imoabc_algo_t)a, buf_a, sizeof buf_a);
            imoabc_run_budget_default(&b);
            b.max_evaluations = budgets[k];
            assert_int_equal(imoabc_run(&sa, &b, NULL, NULL, &r), IMOABC_OK);
            assert_true(r.steps == steps);
            assert_true(before.evaluations < budgets[k]);
            if (r.stop == IMOABC_RUN_EVALUATIONS) {
                assert_true(r.progress.evaluations >= budgets[k]);
            } else {
                /* The search ended before spending the budget. */
                assert_int_equal(r.stop, IMOABC_RUN_DONE);
                assert_true(r.progress.evaluations < budgets[k]);
            }
            assert_true(r.elapsed_s == 0.0); /* no clock */
        }
    }
}

/* max_iterations: IMO-ABC stops after 3 of its 10 iterations. */
static void test_iteration_budget(void **state)
{
    imoabc_run_budget_t b;
    imoabc_run_report_t r;
    imoabc_result_t res;
    (void)state;

    start(&sa, IMOABC_ALGO_ABC, buf_a, sizeof buf_a);
    imoabc_run_budget_default(&b);
    b.max_iterations = 3;
    assert_int_equal(imoabc_run(&sa, &b, NULL, NULL, &r), IMOABC_OK);
    assert_int_equal(r.stop, IMOABC_RUN_ITERATIONS);
    assert_int_equal(r.progress.iteration, 3);
    assert_int_equal(r.progress.phase, IMOABC_PHASE_SEARCH);
    assert_int_equal(imoabc_search_result(&sa, &res), IMOABC_OK);
    assert_int_equal(res.iterations, 3);
}

typedef struct {
    int32_t calls, stop_at;
    int64_t last_evaluations;
} watch_t;

static int32_t on_step(const imoabc_progress_t *p, void *user)
{
    watch_t *w = user;
    w->calls += 1;
    assert_true(p->evaluations >= w->last_evaluations); /* never backwards */
    w->last_evaluations = p->evaluations;
    return w->calls == w->stop_at;
}

/* The callback sees every step and stops the run on the step it says. */
static void test_callback_stops(void **state)
{
    imoabc_run_budget_t b;
    imoabc_run_report_t r;
    watch_t w = {0, 7, 0};
    (void)state;

    start(&sa, IMOABC_ALGO_BOA, buf_a, sizeof buf_a);
    imoabc_run_budget_default(&b);
    assert_int_equal(imoabc_run(&sa, &b, on_step, &w, &r), IMOABC_OK);
    assert_int_equal(r.stop, IMOABC_RUN_CALLBACK);
    assert_true(r.steps == 7);
    assert_int_equal(w.calls, 7);
    /* Not stopping: called once per step up to the end. */
    w.calls = 0;
    w.stop_at = -1;
    w.last_evaluations = 0;
    start(&sa, IMOABC_ALGO_ABC, buf_a, sizeof buf_a);
    assert_int_equal(imoabc_run(&sa, &b, on_step, &w, &r), IMOABC_OK);
    assert_int_equal(r.stop, IMOABC_RUN_DONE);
    assert_true(r.steps == w.calls);
}

/* ---- errors and the same fronts ------------------------------------------------- */

static void test_errors(void **state)
{
    imoabc_run_budget_t b;
    imoabc_run_report_t r;
    (void)state;

    imoabc_run_budget_default(&b);
    memset(&sa, 0, sizeof sa); /* never initialised: the step says STATE */
    assert_int_equal(imoabc_run(&sa, &b, NULL, NULL, &r), IMOABC_ERR_STATE);
    assert_int_equal(r.stop, IMOABC_RUN_ERROR);
    assert_int_equal(r.status, IMOABC_ERR_STATE);
    assert_true(r.steps == 1);
    assert_int_equal(imoabc_run(NULL, &b, NULL, NULL, &r), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_run(&sa, NULL, NULL, NULL, &r), IMOABC_ERR_INVAL);
    b.max_evaluations = -1;
    assert_int_equal(imoabc_run(&sa, &b, NULL, NULL, &r), IMOABC_ERR_INVAL);
    imoabc_run_budget_default(&b);
    b.deadline_s = NAN;
    assert_int_equal(imoabc_run(&sa, &b, NULL, NULL, &r), IMOABC_ERR_INVAL);
    assert_string_equal(imoabc_run_stop_str(IMOABC_RUN_DEADLINE), "deadline");
    assert_string_equal(imoabc_run_stop_str(IMOABC_RUN_ERROR), "error");
}

/* Every algorithm through the driver ends on the front of stepping by hand. */
static void test_same_front_as_by_hand(void **state)
{
    int32_t a, i;
    (void)state;

    for (a = 0; a < IMOABC_ALGO_COUNT; ++a) {
        imoabc_run_budget_t b;
        imoabc_run_report_t r;
        imoabc_result_t ra, rb;
        int64_t steps = 0;

        start(&sb, (imoabc_algo_t)a, buf_b, sizeof buf_b);
        while (imoabc_search_step(&sb) == IMOABC_OK && steps < 1000000) {
            ++steps;
        }
        assert_int_equal(imoabc_search_result(&sb, &rb), IMOABC_OK);
        start(&sa, (imoabc_algo_t)a, buf_a, sizeof buf_a);
        imoabc_run_budget_default(&b);
        assert_int_equal(imoabc_run(&sa, &b, NULL, NULL, &r), IMOABC_OK);
        assert_int_equal(r.stop, IMOABC_RUN_DONE);
        assert_true(r.steps == steps + 1);
        assert_int_equal(imoabc_search_result(&sa, &ra), IMOABC_OK);
        assert_int_equal(ra.count, rb.count);
        assert_true(ra.count >= 1);
        assert_true(ra.evaluations == rb.evaluations);
        assert_true(ra.hypervolume == rb.hypervolume);
        for (i = 0; i < ra.count; ++i) {
            assert_true(ra.paths[i].obj.length == rb.paths[i].obj.length);
            assert_true(ra.paths[i].obj.safety == rb.paths[i].obj.safety);
        }
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_deadline_even_steps),
        cmocka_unit_test(test_deadline_uneven_and_exact),
        cmocka_unit_test(test_first_step_always_runs),
        cmocka_unit_test(test_evaluation_budget),
        cmocka_unit_test(test_iteration_budget),
        cmocka_unit_test(test_callback_stops),
        cmocka_unit_test(test_errors),
        cmocka_unit_test(test_same_front_as_by_hand),
    };
    (void)corridor; /* the shared worlds this file does not use */
    (void)max_y;
    (void)min_y;
    return cmocka_run_group_tests(tests, NULL, NULL);
}
