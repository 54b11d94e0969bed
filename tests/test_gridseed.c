/*
 * test_gridseed.c - IMO-ABC's grid seeds (imoabc/gridseed.h) through the
 * search interface: BOA*'s front, found apart with BOA*'s own functions,
 * is what the stage reports and seeds; its ends are covered by the run's
 * front; the stage costs no evaluation and any step may be the last; it
 * is off where the configuration says so, and the run is then IMO-ABC's
 * own, bit for bit; bounds and a full population end it cleanly.
 */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <string.h>

#include "imoabc/run.h"
#include "imoabc/search.h"
#include "support/worlds.h"

static unsigned char buf[1 << 23], boabuf[1 << 23];
static imoabc_search_t srch, other; /* large: static, not on the stack */
static imoabc_boa_t boa;

static const imoabc_point_t START = {20.0, 130.0}, GOAL = {280.0, 130.0};

static void abc_config(imoabc_search_config_t *c)
{
    assert_int_equal(imoabc_search_config_default(c, IMOABC_ALGO_ABC), IMOABC_OK);
    c->u.abc.population = 30;
    c->u.abc.max_iterations = 20;
    c->u.abc.seed = 3;
}

static imoabc_status_t run_all(imoabc_search_t *s)
{
    imoabc_status_t st = IMOABC_OK;
    int32_t guard;

    for (guard = 0; guard < 100000 && st == IMOABC_OK; ++guard) {
        st = imoabc_search_step(s);
    }
    return st;
}

/* One complete run of c on g from START to GOAL: what its seeds did and
 * its front. */
static void seeded_run(const imoabc_search_config_t *c, const imoabc_grid_t *g,
                       imoabc_grid_seeds_info_t *info, imoabc_result_t *res)
{
    assert_int_equal(imoabc_search_init(&srch, c, g, START, GOAL, buf, sizeof buf), IMOABC_OK);
    assert_int_equal(run_all(&srch), IMOABC_ERR_DONE);
    assert_int_equal(imoabc_search_grid_seeds(&srch, info), IMOABC_OK);
    assert_int_equal(info->state, IMOABC_GRID_SEEDS_DONE);
    assert_int_equal(imoabc_search_result(&srch, res), IMOABC_OK);
    assert_true(res->count >= 1);
}

/* BOA*'s front on g with the stage's bounds, by BOA*'s own functions. */
static int32_t boa_front(const imoabc_grid_t *g, const imoabc_abc_config_t *cfg)
{
    imoabc_boa_config_t bc;
    imoabc_boa_stats_t stats;

    assert_int_equal(imoabc_grid_seeds_boa_config(cfg, &bc), IMOABC_OK);
    assert_int_equal(bc.max_nodes, cfg->grid_seed_labels);
    assert_int_equal(bc.max_solutions, cfg->grid_seed_solutions);
    assert_int_equal(imoabc_boa_init(&boa, &bc, g, START, GOAL, boabuf, sizeof boabuf),
                     IMOABC_OK);
    assert_int_equal(imoabc_boa_run(&boa), IMOABC_ERR_DONE);
    assert_int_equal(imoabc_boa_stats(&boa, &stats), IMOABC_OK);
    return stats.solutions;
}

/* Some member of res is at least as good as p in both objectives. */
static int covered(const imoabc_result_t *res, const imoabc_objectives_t *p)
{
    int32_t i;

    for (i = 0; i < res->count; ++i) {
        if (res->paths[i].obj.length <= p->length + 1e-9 &&
            res->paths[i].obj.safety <= p->safety + 1e-9) {
            return 1;
        }
    }
    return 0;
}

/* The default seeds: the stage reports BOA*'s front as BOA* finds it apart,
 * offers min(grid_seeds, front) of it, and the run's front covers the
 * shortest and the safest grid path (both routes around the block). */
static void test_seeds_are_the_grid_front(void **state)
{
    imoabc_grid_t g = two_routes();
    imoabc_search_config_t c;
    imoabc_grid_seeds_info_t info;
    imoabc_result_t res;
    imoabc_path_t shortest, safest;
    int32_t n, want;
    (void)state;

    abc_config(&c);
    n = boa_front(&g, &c.u.abc);
    assert_true(n >= 2);
    assert_int_equal(imoabc_boa_solution_path(&boa, 0, &shortest), IMOABC_OK);
    assert_int_equal(imoabc_boa_solution_path(&boa, n - 1, &safest), IMOABC_OK);
    assert_true(max_y(&shortest) > 170.0); /* over the block */
    assert_true(min_y(&safest) < 50.0);    /* under it */

    assert_true(imoabc_search_size(&c, g.width, g.height) ==
                imoabc_abc_size(&c.u.abc) + imoabc_grid_seeds_size(&c.u.abc, g.width, g.height));
    seeded_run(&c, &g, &info, &res);
    want = c.u.abc.grid_seeds < n ? c.u.abc.grid_seeds : n;
    assert_int_equal(info.ended, IMOABC_ERR_DONE);
    assert_int_equal(info.front, n);
    assert_int_equal(info.taken, want);
    assert_int_equal(info.accepted, want);
    assert_true(info.steps >= 1);
    assert_true(info.bytes == imoabc_grid_seeds_size(&c.u.abc, g.width, g.height));
    assert_int_equal(srch.u.abc.seeded, want);
    assert_true(covered(&res, &shortest.obj));
    assert_true(covered(&res, &safest.obj));
}

/* A sampling that cannot find a path (an RRT of two nodes cannot go round
 * the block) fails the run without seeds; with them the run is rescued:
 * it completes, and its front covers both grid paths. */
static void test_seeds_rescue_a_failed_sampling(void **state)
{
    imoabc_grid_t g = two_routes();
    imoabc_search_config_t c;
    imoabc_grid_seeds_info_t info;
    imoabc_result_t res;
    imoabc_path_t shortest, safest;
    int32_t n;
    (void)state;

    abc_config(&c);
    c.u.abc.rrt_max_nodes = 2;
    c.u.abc.grid_seeds = 0;
    assert_int_equal(imoabc_search_init(&srch, &c, &g, START, GOAL, buf, sizeof buf), IMOABC_OK);
    assert_int_equal(run_all(&srch), IMOABC_ERR_NO_PATH);

    abc_config(&c);
    c.u.abc.rrt_max_nodes = 2;
    /* No cut while BOA* is the run's only chance. */
    assert_int_equal(imoabc_search_init(&srch, &c, &g, START, GOAL, buf, sizeof buf), IMOABC_OK);
    assert_int_equal(imoabc_search_step(&srch), IMOABC_OK);
    assert_int_equal(imoabc_grid_seeds_can_rescue(&srch.seeds, &srch.u.abc), 1);
    assert_int_equal(imoabc_search_grid_seeds_cut(&srch, IMOABC_GRID_SEEDS_CUT_SHARE), IMOABC_OK);
    assert_int_equal(imoabc_search_grid_seeds(&srch, &info), IMOABC_OK);
    assert_int_equal(info.state, IMOABC_GRID_SEEDS_RUNNING);
    assert_int_equal(info.cut, 0);
    assert_int_equal(imoabc_search_grid_seeds_cut(&srch, 3), IMOABC_ERR_INVAL);
    /* But a stop keeps what BOA* found, also here: run BOA* through its
     * heuristic (two steps), then stop. */
    assert_int_equal(imoabc_search_step(&srch), IMOABC_OK);
    assert_int_equal(imoabc_search_step(&srch), IMOABC_OK);
    assert_int_equal(imoabc_search_grid_seeds_cut(&srch, IMOABC_GRID_SEEDS_CUT_STOP), IMOABC_OK);
    assert_int_equal(imoabc_search_grid_seeds(&srch, &info), IMOABC_OK);
    assert_int_equal(info.cut, IMOABC_GRID_SEEDS_CUT_STOP);
    assert_true(info.accepted >= 1); /* the safest path at least */
    assert_int_equal(srch.u.abc.rescued, 1);
    assert_int_equal(run_all(&srch), IMOABC_ERR_DONE);
    n = boa_front(&g, &c.u.abc);
    assert_int_equal(imoabc_boa_solution_path(&boa, 0, &shortest), IMOABC_OK);
    assert_int_equal(imoabc_boa_solution_path(&boa, n - 1, &safest), IMOABC_OK);
    seeded_run(&c, &g, &info, &res);
    assert_int_equal(info.accepted, c.u.abc.grid_seeds < n ? c.u.abc.grid_seeds : n);
    assert_int_equal(srch.u.abc.rescued, 1);
    assert_true(res.iterations == c.u.abc.max_iterations);
    assert_true(covered(&res, &shortest.obj));
    assert_true(covered(&res, &safest.obj));

    /* BOA* stopped at its bound before its first solution: the safest
     * cell path of its heuristic alone rescues the run. */
    c.u.abc.grid_seed_labels = 1;
    seeded_run(&c, &g, &info, &res);
    assert_int_equal(info.front, 0);
    assert_int_equal(info.safest, 1);
    assert_int_equal(info.accepted, 1);
    assert_true(covered(&res, &safest.obj));
}

/* A clock that moves one second a reading. */
static double tick(void *user)
{
    double *t = user;
    *t += 1.0;
    return *t;
}

/* Cut short: after the first step and some BOA* steps that found part of
 * the front, the cut seeds that part (the shortest member among it) and
 * the run goes on; a cut before BOA* began seeds nothing. The driver cuts
 * once its seed share of a deadline has passed. */
static void test_cut_seeds_what_was_found(void **state)
{
    imoabc_grid_t g = two_routes();
    imoabc_search_config_t c;
    imoabc_grid_seeds_info_t info;
    imoabc_run_budget_t b;
    imoabc_run_report_t rep;
    imoabc_result_t res;
    imoabc_path_t shortest;
    double t = 0.0;
    int32_t guard;
    (void)state;

    abc_config(&c);
    (void)boa_front(&g, &c.u.abc);
    assert_int_equal(imoabc_boa_solution_path(&boa, 0, &shortest), IMOABC_OK);
    assert_int_equal(imoabc_search_init(&srch, &c, &g, START, GOAL, buf, sizeof buf), IMOABC_OK);
    srch.seeds.boa.cfg.expansions_per_step = 1; /* internal: one label a step */
    assert_int_equal(imoabc_search_step(&srch), IMOABC_OK);
    for (guard = 0; guard < 100000; ++guard) {
        assert_int_equal(imoabc_search_step(&srch), IMOABC_OK);
        assert_int_equal(imoabc_search_grid_seeds(&srch, &info), IMOABC_OK);
        assert_int_equal(info.state, IMOABC_GRID_SEEDS_RUNNING);
        if (info.front >= 1) {
            break;
        }
    }
    assert_int_equal(imoabc_search_grid_seeds_cut(&srch, IMOABC_GRID_SEEDS_CUT_SHARE), IMOABC_OK);
    assert_int_equal(imoabc_search_grid_seeds(&srch, &info), IMOABC_OK);
    assert_int_equal(info.state, IMOABC_GRID_SEEDS_DONE);
    assert_int_equal(info.cut, IMOABC_GRID_SEEDS_CUT_SHARE);
    /* The front found so far and, its safe end missing, the safest path. */
    assert_int_equal(info.safest, 1);
    assert_true(info.front >= 1 && info.taken == info.front + 1);
    assert_int_equal(info.accepted, info.taken);
    assert_int_equal(run_all(&srch), IMOABC_ERR_DONE);
    assert_int_equal(imoabc_search_result(&srch, &res), IMOABC_OK);
    assert_true(covered(&res, &shortest.obj));

    /* The driver: a share of 0 cuts right after the first step, before any
     * BOA* step; the run then goes on to its deadline. */
    assert_int_equal(imoabc_search_init(&srch, &c, &g, START, GOAL, buf, sizeof buf), IMOABC_OK);
    imoabc_run_budget_default(&b);
    assert_true(b.seed_share == 0.5);
    b.clock = tick;
    b.clock_user = &t;
    b.deadline_s = 20.0;
    b.seed_share = 0.0;
    assert_int_equal(imoabc_run(&srch, &b, NULL, NULL, &rep), IMOABC_OK);
    assert_int_equal(rep.stop, IMOABC_RUN_DEADLINE);
    assert_int_equal(imoabc_search_grid_seeds(&srch, &info), IMOABC_OK);
    assert_int_equal(info.cut, IMOABC_GRID_SEEDS_CUT_SHARE);
    assert_int_equal(info.steps, 0);
    assert_int_equal(info.taken, 0);
    assert_true(rep.steps >= 10);

    /* A run that stops while BOA* runs keeps what it found: here BOA* has
     * its heuristic (the safest cell path) and no solution yet when the
     * deadline comes, and a share of 1 never cut it before. */
    t = 0.0;
    assert_int_equal(imoabc_search_init(&srch, &c, &g, START, GOAL, buf, sizeof buf), IMOABC_OK);
    b.deadline_s = 3.5;
    b.seed_share = 1.0;
    assert_int_equal(imoabc_run(&srch, &b, NULL, NULL, &rep), IMOABC_OK);
    assert_int_equal(rep.stop, IMOABC_RUN_DEADLINE);
    assert_int_equal(imoabc_search_grid_seeds(&srch, &info), IMOABC_OK);
    assert_int_equal(info.cut, IMOABC_GRID_SEEDS_CUT_STOP);
    assert_int_equal(info.steps, 2); /* BOA*'s cell arrays, its heuristic */
    assert_int_equal(info.front, 0);
    assert_int_equal(info.safest, 1);
    assert_int_equal(info.accepted, 1);
    assert_int_equal(imoabc_search_result(&srch, &res), IMOABC_OK);
    assert_true(res.count >= 2);
    assert_int_equal(rep.progress.archive_count, res.count); /* the report after the cut */

    /* A share outside [0, 1] is refused. */
    b.seed_share = 1.5;
    assert_int_equal(imoabc_run(&srch, &b, NULL, NULL, &rep), IMOABC_ERR_INVAL);
    b.seed_share = NAN;
    assert_int_equal(imoabc_run(&srch, &b, NULL, NULL, &rep), IMOABC_ERR_INVAL);
}

/* The corridor's front is the one point worked out by hand (worlds.h):
 * the straight line, length 250, safety 26 x 0.4. BOA*'s one solution is
 * that line (its cells collinear, merged), and the run keeps it. */
static void test_corridor_seed_is_the_optimum(void **state)
{
    imoabc_grid_t g = corridor();
    imoabc_search_config_t c;
    imoabc_grid_seeds_info_t info;
    imoabc_result_t res;
    (void)state;

    abc_config(&c);
    assert_int_equal(imoabc_search_init(&srch, &c, &g, P(25, 45), P(275, 45), buf, sizeof buf),
                     IMOABC_OK);
    assert_int_equal(run_all(&srch), IMOABC_ERR_DONE);
    assert_int_equal(imoabc_search_grid_seeds(&srch, &info), IMOABC_OK);
    assert_int_equal(info.front, 1);
    assert_int_equal(info.accepted, 1);
    assert_int_equal(imoabc_search_result(&srch, &res), IMOABC_OK);
    assert_int_equal(res.count, 1);
    assert_true(fabs(res.paths[0].obj.length - 250.0) < 1e-9);
    assert_true(fabs(res.paths[0].obj.safety - 26 * 0.4) < 1e-5); /* costs are floats */
}

/* BOA*'s steps evaluate nothing and the run has its first path before
 * them: stopped in the middle of the stage, it has a result. */
static void test_stage_is_anytime(void **state)
{
    imoabc_grid_t g = two_routes();
    imoabc_search_config_t c;
    imoabc_grid_seeds_info_t info;
    imoabc_progress_t p0, p;
    imoabc_result_t res;
    int32_t steps = 0;
    (void)state;

    abc_config(&c);
    assert_int_equal(imoabc_search_init(&srch, &c, &g, START, GOAL, buf, sizeof buf), IMOABC_OK);
    assert_int_equal(imoabc_search_step(&srch), IMOABC_OK); /* IMO-ABC's first path */
    assert_int_equal(imoabc_search_progress(&srch, &p0), IMOABC_OK);
    assert_true(p0.evaluations > 0);
    for (;;) {
        assert_int_equal(imoabc_search_step(&srch), IMOABC_OK);
        assert_int_equal(imoabc_search_grid_seeds(&srch, &info), IMOABC_OK);
        if (info.state != IMOABC_GRID_SEEDS_RUNNING) {
            break;
        }
        steps += 1;
        assert_int_equal(imoabc_search_progress(&srch, &p), IMOABC_OK);
        assert_true(p.evaluations == p0.evaluations);
        assert_int_equal(imoabc_search_result(&srch, &res), IMOABC_OK);
        assert_true(res.count >= 1);
        assert_true(steps < 10000);
    }
    assert_true(steps >= 2); /* BOA*'s cell arrays, its heuristic, its search */
    assert_int_equal(info.steps, steps + 1);
    assert_int_equal(imoabc_search_progress(&srch, &p), IMOABC_OK);
    assert_true(p.evaluations == p0.evaluations + info.accepted); /* one evaluation a seed */
}

/* Off by each of the configuration's ways: the search is IMO-ABC's own
 * functions on the same buffer size, bit for bit. */
static void test_off_is_imoabc_alone(void **state)
{
    imoabc_grid_t g = two_routes();
    int32_t way;
    (void)state;

    for (way = 0; way < 4; ++way) {
        imoabc_search_config_t c;
        imoabc_grid_seeds_info_t info;
        imoabc_result_t a, b;
        int32_t i;
        abc_config(&c);
        switch (way) {
        case 0: c.u.abc.paper = 1; break;
        case 1: c.u.abc.improve &= ~IMOABC_IMPROVE_GRID_SEEDS; break;
        case 2: c.u.abc.grid_seeds = 0; break;
        default: c.u.abc.grid_seed_max_cells = g.width * g.height - 1; break;
        }
        assert_int_equal(imoabc_grid_seeds_used(&c.u.abc, g.width, g.height), 0);
        assert_true(imoabc_search_size(&c, g.width, g.height) == imoabc_abc_size(&c.u.abc));
        assert_int_equal(imoabc_search_init(&srch, &c, &g, START, GOAL, buf, sizeof buf),
                         IMOABC_OK);
        assert_int_equal(run_all(&srch), IMOABC_ERR_DONE);
        assert_int_equal(imoabc_search_grid_seeds(&srch, &info), IMOABC_OK);
        assert_int_equal(info.state, IMOABC_GRID_SEEDS_OFF);
        assert_int_equal(info.taken, 0);
        assert_int_equal(imoabc_search_result(&srch, &a), IMOABC_OK);
        assert_int_equal(imoabc_abc_init(&other.u.abc, &c.u.abc, &g, START, GOAL, boabuf,
                                         sizeof boabuf),
                         IMOABC_OK);
        assert_int_equal(imoabc_abc_run(&other.u.abc), IMOABC_OK);
        assert_int_equal(imoabc_abc_result(&other.u.abc, &b), IMOABC_OK);
        assert_int_equal(a.count, b.count);
        assert_true(a.evaluations == b.evaluations);
        for (i = 0; i < a.count; ++i) {
            assert_true(a.paths[i].obj.length == b.paths[i].obj.length);
            assert_true(a.paths[i].obj.safety == b.paths[i].obj.safety);
        }
    }
}

/* A bound BOA* meets first keeps the shortest part of its front, and the
 * safest cell path joins it; one met before any solution leaves the safest
 * path alone; a population the caller filled leaves BOA* unrun. Each run
 * completes with a front. */
static void test_bounds_and_full_population(void **state)
{
    imoabc_grid_t g = two_routes();
    imoabc_search_config_t c;
    imoabc_grid_seeds_info_t info;
    imoabc_result_t res;
    imoabc_path_t mine[30];
    int32_t n, i, acc;
    (void)state;

    abc_config(&c);
    n = boa_front(&g, &c.u.abc);
    c.u.abc.grid_seed_solutions = 1;
    seeded_run(&c, &g, &info, &res);
    assert_true(n > 1);
    assert_int_equal(info.ended, IMOABC_ERR_CAPACITY);
    assert_int_equal(info.front, 1);
    assert_int_equal(info.safest, 1);
    assert_int_equal(info.taken, 2);

    abc_config(&c);
    c.u.abc.grid_seed_labels = 1;
    seeded_run(&c, &g, &info, &res);
    assert_int_equal(info.ended, IMOABC_ERR_CAPACITY);
    assert_int_equal(info.front, 0);
    assert_int_equal(info.taken, 1);
    assert_int_equal(info.safest, 1);

    abc_config(&c);
    assert_int_equal(imoabc_search_init(&srch, &c, &g, START, GOAL, buf, sizeof buf), IMOABC_OK);
    for (i = 0; i < 30; ++i) {
        mine[i].count = 4; /* down, under the block, up */
        mine[i].pt[0] = START;
        mine[i].pt[1] = P(20.0, 10.0 + 0.1 * i);
        mine[i].pt[2] = P(280.0, 10.0 + 0.1 * i);
        mine[i].pt[3] = GOAL;
    }
    assert_int_equal(imoabc_abc_seed(&srch.u.abc, mine, 30, &acc), IMOABC_OK);
    assert_int_equal(acc, 30);
    assert_int_equal(run_all(&srch), IMOABC_ERR_DONE);
    assert_int_equal(imoabc_search_grid_seeds(&srch, &info), IMOABC_OK);
    assert_int_equal(info.state, IMOABC_GRID_SEEDS_DONE);
    assert_int_equal(info.steps, 0);
    assert_int_equal(info.taken, 0);
}

/* A buffer one byte short of imoabc_search_size is refused, and leaves no
 * run behind. */
static void test_short_buffer(void **state)
{
    imoabc_grid_t g = two_routes();
    imoabc_search_config_t c;
    imoabc_result_t res;
    size_t n;
    (void)state;

    abc_config(&c);
    n = imoabc_search_size(&c, g.width, g.height);
    assert_true(n > imoabc_abc_size(&c.u.abc));
    assert_int_equal(imoabc_search_init(&srch, &c, &g, START, GOAL, buf, n - 1),
                     IMOABC_ERR_NOMEM);
    assert_int_equal(imoabc_search_step(&srch), IMOABC_ERR_STATE);
    assert_int_equal(imoabc_search_result(&srch, &res), IMOABC_ERR_STATE);
    assert_int_equal(imoabc_search_init(&srch, &c, &g, START, GOAL, buf, n), IMOABC_OK);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_seeds_are_the_grid_front),
        cmocka_unit_test(test_seeds_rescue_a_failed_sampling),
        cmocka_unit_test(test_cut_seeds_what_was_found),
        cmocka_unit_test(test_corridor_seed_is_the_optimum),
        cmocka_unit_test(test_stage_is_anytime),
        cmocka_unit_test(test_off_is_imoabc_alone),
        cmocka_unit_test(test_bounds_and_full_population),
        cmocka_unit_test(test_short_buffer),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
