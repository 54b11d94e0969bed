/* test_planner.c - IMO-ABC end to end: feasibility, non-dominance,
 * objectives, determinism, every error code, and no heap during step. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "imoabc/imoabc.h"
#include "imoabc/run.h"
#include "support/checker.h"

#define HEAPCOUNT_WRAP_FREE
#include "support/heapcount.h"
#include "support/frontcheck.h"
#include "support/point.h"

/* ---- fixtures ------------------------------------------------------------ */

static unsigned char gridbuf[1 << 20];
static unsigned char planbuf[1 << 23];

/* 300 x 200 units at 10 units a cell, a block in the middle with a short
 * and a long way round, so the front has several members. */
static imoabc_grid_t two_routes(void)
{
    imoabc_grid_t g;
    imoabc_inflation_t inf;
    imoabc_inflation_default(&inf);
    assert_int_equal(imoabc_grid_init(&g, 30, 20, 10.0, 0.0, 0.0, gridbuf, sizeof gridbuf),
                     IMOABC_OK);
    assert_int_equal(imoabc_grid_add_rect(&g, 100, 40, 200, 170), IMOABC_OK);
    assert_int_equal(imoabc_grid_add_rect(&g, 140, 0, 160, 20), IMOABC_OK);
    assert_int_equal(imoabc_grid_finalize(&g, &inf), IMOABC_OK);
    return g;
}

static imoabc_abc_config_t small_config(uint64_t seed)
{
    imoabc_abc_config_t c;
    imoabc_abc_config_default(&c);
    c.population = 30;
    c.max_iterations = 30;
    c.seed = seed;
    return c;
}

static void run(imoabc_abc_t *pl, const imoabc_abc_config_t *cfg, const imoabc_grid_t *g,
                imoabc_point_t s, imoabc_point_t t, imoabc_result_t *res)
{
    assert_int_equal(imoabc_abc_init(pl, cfg, g, s, t, planbuf, sizeof planbuf), IMOABC_OK);
    assert_int_equal(imoabc_abc_run(pl), IMOABC_OK);
    assert_int_equal(imoabc_abc_result(pl, res), IMOABC_OK);
}

/* ---- tests ----------------------------------------------------------------- */

static void test_two_routes_front(void **state)
{
    imoabc_grid_t g = two_routes();
    imoabc_abc_config_t cfg = small_config(3);
    imoabc_abc_t pl;
    imoabc_result_t r;
    (void)state;
    run(&pl, &cfg, &g, P(20, 100), P(280, 100), &r);
    check_front(&g, &r, P(20, 100), P(280, 100));
    assert_int_equal(r.iterations, 30);
    assert_true(r.count >= 2);
    assert_true(r.evaluations > 30 * 30 * 2);
    /* The shortest way passes above the block (y up to 170 + clearance);
     * any collision-free path is at least the straight line long. */
    assert_true(r.paths[0].obj.length > 260.0);
}

/* An open field: the front is one point, the straight segment, safety 0. */
static void test_open_field(void **state)
{
    imoabc_grid_t g;
    imoabc_inflation_t inf;
    imoabc_abc_config_t cfg = small_config(5);
    imoabc_abc_t pl;
    imoabc_result_t r;
    (void)state;
    imoabc_inflation_default(&inf);
    assert_int_equal(imoabc_grid_init(&g, 20, 20, 10.0, 0, 0, gridbuf, sizeof gridbuf), IMOABC_OK);
    assert_int_equal(imoabc_grid_finalize(&g, &inf), IMOABC_OK);
    run(&pl, &cfg, &g, P(15, 15), P(185, 125), &r);
    check_front(&g, &r, P(15, 15), P(185, 125));
    assert_int_equal(r.count, 1);
    assert_true(fabs(r.paths[0].obj.length - hypot(170, 110)) < 1e-9);
    assert_true(r.paths[0].obj.safety == 0.0);
    assert_true(r.hypervolume > 0.999);
}

static void test_deterministic(void **state)
{
    imoabc_grid_t g = two_routes();
    imoabc_abc_config_t cfg = small_config(11);
    imoabc_abc_t pl;
    imoabc_result_t r;
    imoabc_objectives_t first[IMOABC_MAX_ARCHIVE];
    int n, i;
    (void)state;
    run(&pl, &cfg, &g, P(20, 100), P(280, 100), &r);
    n = r.count;
    for (i = 0; i < n; ++i) {
        first[i] = r.paths[i].obj;
    }
    run(&pl, &cfg, &g, P(20, 100), P(280, 100), &r);
    assert_int_equal(r.count, n);
    for (i = 0; i < n; ++i) {
        assert_true(first[i].length == r.paths[i].obj.length);
        assert_true(first[i].safety == r.paths[i].obj.safety);
    }
}

/* The improvement settings the tests run: the default (all), the paper's
 * algorithm, each switch alone. */
#define IMPROVE_MODES 6
static void improve_mode(imoabc_abc_config_t *c, int32_t k)
{
    static const uint32_t bits[IMPROVE_MODES] = {IMOABC_IMPROVE_ALL,      IMOABC_IMPROVE_ALL,
                                                 IMOABC_IMPROVE_ONLOOKER, IMOABC_IMPROVE_ARCHIVE,
                                                 IMOABC_IMPROVE_VARLEN,   IMOABC_IMPROVE_POLISH};
    c->improve = bits[k];
    c->paper = k == 1;
}

static void test_ablations(void **state)
{
    imoabc_grid_t g = two_routes();
    uint32_t modes[4] = {0u, IMOABC_ABLATE_NH, IMOABC_ABLATE_NV, IMOABC_ABLATE_NG};
    int m, k;
    (void)state;
    for (k = 0; k < IMPROVE_MODES; ++k) {
        for (m = 0; m < 4; ++m) {
            imoabc_abc_config_t cfg = small_config(21);
            imoabc_abc_t pl;
            imoabc_result_t r;
            cfg.ablation = modes[m];
            cfg.at_inverse = m == 3;
            improve_mode(&cfg, k);
            run(&pl, &cfg, &g, P(20, 100), P(280, 100), &r);
            check_front(&g, &r, P(20, 100), P(280, 100));
        }
    }
}

/* paper = 1 is the paper's algorithm whatever improve holds, and so is
 * improve = 0: the same front, bit for bit. */
static void test_paper_switch(void **state)
{
    imoabc_grid_t g = two_routes();
    imoabc_abc_config_t a = small_config(41), b = small_config(41);
    imoabc_abc_t pl;
    imoabc_result_t r;
    imoabc_objectives_t first[IMOABC_MAX_ARCHIVE];
    int32_t n, i;
    (void)state;
    assert_int_equal(a.improve, IMOABC_IMPROVE_ALL); /* the default */
    assert_int_equal(a.paper, 0);
    a.paper = 1;
    b.improve = 0u;
    run(&pl, &a, &g, P(20, 100), P(280, 100), &r);
    n = r.count;
    for (i = 0; i < n; ++i) {
        first[i] = r.paths[i].obj;
    }
    run(&pl, &b, &g, P(20, 100), P(280, 100), &r);
    assert_int_equal(r.count, n);
    for (i = 0; i < n; ++i) {
        assert_true(first[i].length == r.paths[i].obj.length);
        assert_true(first[i].safety == r.paths[i].obj.safety);
    }
    a.paper = 2;
    assert_int_equal(imoabc_abc_config_check(&a), IMOABC_ERR_INVAL);
    a.paper = 0;
    a.improve = IMOABC_IMPROVE_ALL + 1u;
    assert_int_equal(imoabc_abc_config_check(&a), IMOABC_ERR_INVAL);
    a.improve = IMOABC_IMPROVE_ALL;
    a.insert_prob = 0.7;
    a.delete_prob = 0.4;
    assert_int_equal(imoabc_abc_config_check(&a), IMOABC_ERR_INVAL);
    a.insert_prob = 0.2;
    a.delete_prob = 0.1;
    a.polish_share = -0.1;
    assert_int_equal(imoabc_abc_config_check(&a), IMOABC_ERR_INVAL);
    a.polish_share = 1.5;
    assert_int_equal(imoabc_abc_config_check(&a), IMOABC_ERR_INVAL);
    a.polish_share = NAN;
    assert_int_equal(imoabc_abc_config_check(&a), IMOABC_ERR_INVAL);
    a.polish_share = 0.2;
    a.budget_evaluations = -1;
    assert_int_equal(imoabc_abc_config_check(&a), IMOABC_ERR_INVAL);
    a.budget_evaluations = 0;
    assert_int_equal(imoabc_abc_config_check(&a), IMOABC_OK);
}

/* ---- the Pareto polish (IMOABC_IMPROVE_POLISH) ---------------------------- */

/* An open field of 40 x 20 cells at 10 units: no cost anywhere, so safety
 * is 0 on every path and only length decides. */
static imoabc_grid_t open_field_40x20(void)
{
    imoabc_grid_t g;
    imoabc_inflation_t inf;
    imoabc_inflation_default(&inf);
    assert_int_equal(imoabc_grid_init(&g, 40, 20, 10.0, 0.0, 0.0, gridbuf, sizeof gridbuf),
                     IMOABC_OK);
    assert_int_equal(imoabc_grid_finalize(&g, &inf), IMOABC_OK);
    return g;
}

/* Init pl on g from a to b with cfg, its population (4) seeded full with
 * copies of path. */
static void init_seeded_four(imoabc_abc_t *pl, const imoabc_abc_config_t *cfg,
                             const imoabc_grid_t *g, imoabc_point_t a, imoabc_point_t b,
                             const imoabc_path_t *path)
{
    imoabc_path_t four[4];
    int32_t accepted, i;

    for (i = 0; i < 4; ++i) {
        four[i] = *path;
    }
    assert_int_equal(imoabc_abc_init(pl, cfg, g, a, b, planbuf, sizeof planbuf), IMOABC_OK);
    assert_int_equal(imoabc_abc_seed(pl, four, 4, &accepted), IMOABC_OK);
    assert_int_equal(accepted, 4);
}

/* Worked by hand. The population is seeded full with the kinked path
 * (50, 100) - (200, 140) - (350, 100), 2 hypot(150, 40) = 310.48 long; with
 * polish_share 1 every iteration is a polish step, so nothing but the
 * polish changes the archive. The kink's waypoint is tried at +x, -x, +y,
 * -y by one cell (10 units): only -y shortens (x = 200 is the middle, and
 * +y moves away), so each sweep moves it down 10: 140, 130, 120, 110, 100.
 * The fourth kept sweep reaches the cap and halves the step; at y = 100
 * the path is the straight segment, every move lengthens it, the step
 * halves to the floor (5, 2.5, 1.25) and stops. The archive ends with one
 * member, the straight path: length 300, safety 0. */
static void test_polish_straightens_kink(void **state)
{
    imoabc_grid_t g = open_field_40x20();
    imoabc_abc_config_t cfg;
    imoabc_abc_t pl;
    imoabc_result_t r;
    imoabc_path_t kinked;
    int32_t accepted;
    (void)state;
    imoabc_abc_config_default(&cfg);
    cfg.population = 4;
    cfg.max_iterations = 10;
    cfg.polish_share = 1.0;
    kinked.count = 3;
    kinked.pt[0] = P(50, 100);
    kinked.pt[1] = P(200, 140);
    kinked.pt[2] = P(350, 100);
    init_seeded_four(&pl, &cfg, &g, P(50, 100), P(350, 100), &kinked);
    assert_int_equal(imoabc_abc_run(&pl), IMOABC_OK);
    assert_int_equal(imoabc_abc_result(&pl, &r), IMOABC_OK);
    check_front(&g, &r, P(50, 100), P(350, 100));
    assert_int_equal(r.count, 1);
    assert_int_equal(r.paths[0].count, 3);
    assert_true(fabs(r.paths[0].pt[1].x - 200.0) < 1e-12);
    assert_true(fabs(r.paths[0].pt[1].y - 100.0) < 1e-12);
    assert_true(fabs(r.paths[0].obj.length - 300.0) < 1e-9);
    assert_true(r.paths[0].obj.safety == 0.0);
    /* Without the switch the same seeding and run keep the kink: the search
     * stages would move it, so here they must not run at all. */
    cfg.improve = IMOABC_IMPROVE_ALL & ~IMOABC_IMPROVE_POLISH;
    cfg.max_iterations = 1;
    cfg.polish_share = 1.0;
    assert_int_equal(imoabc_abc_init(&pl, &cfg, &g, P(50, 100), P(350, 100), planbuf,
                                     sizeof planbuf),
                     IMOABC_OK);
    assert_int_equal(imoabc_abc_seed(&pl, &kinked, 1, &accepted), IMOABC_OK);
    assert_int_equal(imoabc_abc_result(&pl, &r), IMOABC_OK);
    assert_true(fabs(r.paths[0].obj.length - 2.0 * hypot(150.0, 40.0)) < 1e-9);
}

/* A front whose only member is the straight segment (no waypoint to move)
 * gives the polish nothing to evaluate: the search stages run instead, so
 * an evaluation budget is still spent (before, the run idled to its
 * iteration cap with evaluations standing still). The straight path stays
 * the one member: nothing is shorter, and safety is 0 everywhere. */
static void test_polish_nothing_to_move(void **state)
{
    imoabc_grid_t g = open_field_40x20();
    imoabc_abc_config_t cfg;
    imoabc_abc_t pl;
    imoabc_result_t r;
    imoabc_path_t straight;
    imoabc_progress_t p;
    int64_t seeded;
    (void)state;
    imoabc_abc_config_default(&cfg);
    cfg.population = 4;
    cfg.max_iterations = 10;
    cfg.polish_share = 1.0;
    straight.count = 2;
    straight.pt[0] = P(50, 100);
    straight.pt[1] = P(350, 100);
    init_seeded_four(&pl, &cfg, &g, P(50, 100), P(350, 100), &straight);
    assert_int_equal(imoabc_abc_progress(&pl, &p), IMOABC_OK);
    seeded = p.evaluations;
    assert_int_equal(imoabc_abc_run(&pl), IMOABC_OK);
    assert_int_equal(imoabc_abc_result(&pl, &r), IMOABC_OK);
    check_front(&g, &r, P(50, 100), P(350, 100));
    /* Ten iterations of the employed and onlooker stages: 2 x 4 each. */
    assert_true(r.evaluations >= seeded + 10 * 2 * 4);
    assert_int_equal(r.count, 1);
    assert_true(fabs(r.paths[0].obj.length - 300.0) < 1e-9);
}

/* Every archive member after every step of runs that polish half their
 * iterations passes the independent brute-force collision checker. */
static void test_polish_never_collides(void **state)
{
    imoabc_grid_t g = two_routes();
    int32_t seed, polished = 0;
    (void)state;
    for (seed = 1; seed <= 4; ++seed) {
        imoabc_abc_config_t cfg = small_config((uint64_t)seed);
        imoabc_abc_t pl;
        imoabc_status_t st = IMOABC_OK;
        cfg.polish_share = 0.5;
        assert_int_equal(imoabc_abc_init(&pl, &cfg, &g, P(20, 100), P(280, 100), planbuf,
                                         sizeof planbuf),
                         IMOABC_OK);
        while (st == IMOABC_OK) {
            imoabc_result_t r;
            int32_t i;
            st = imoabc_abc_step(&pl);
            assert_int_equal(imoabc_abc_result(&pl, &r), IMOABC_OK);
            for (i = 0; i < r.count; ++i) {
                assert_true(checker_path_free(&g, &r.paths[i]));
            }
            polished += pl.pol_step > 0.0;
        }
        assert_int_equal(st, IMOABC_ERR_DONE);
    }
    assert_true(polished >= 4 * 15); /* the polish ran: 15 of 30 iterations a run */
}

/* Under the driver's evaluation budget with the same budget in the config:
 * the polish starts once (1 - 0.2) x the budget is spent and not before,
 * no polish step spends more than 2 x population evaluations, and the run
 * ends within one step of the budget. */
static void test_polish_budget(void **state)
{
    imoabc_grid_t g = two_routes();
    imoabc_search_config_t sc;
    static imoabc_search_t s;
    imoabc_run_budget_t b;
    imoabc_run_report_t rep;
    imoabc_progress_t p;
    int64_t before = 0, prev = -1, first_polish = -1, max_step = 0;
    const int64_t budget = 3000;
    imoabc_status_t st = IMOABC_OK;
    (void)state;
    assert_int_equal(imoabc_search_config_default(&sc, IMOABC_ALGO_ABC), IMOABC_OK);
    sc.u.abc.population = 30;
    sc.u.abc.max_iterations = 1000; /* the budget, not the cap, ends the run */
    sc.u.abc.budget_evaluations = budget;
    assert_int_equal(imoabc_search_init(&s, &sc, &g, P(20, 100), P(280, 100), planbuf,
                                        sizeof planbuf),
                     IMOABC_OK);
    /* Step by hand to watch each step, then let the driver finish. */
    while (st == IMOABC_OK && first_polish < 0) {
        assert_int_equal(imoabc_search_progress(&s, &p), IMOABC_OK);
        prev = before;
        before = p.evaluations;
        st = imoabc_search_step(&s);
        if (s.u.abc.pol_step > 0.0) {
            first_polish = before;
        }
    }
    assert_int_equal(st, IMOABC_OK);
    assert_true(first_polish >= budget * 8 / 10);
    /* The step before began below that share, so it was a search iteration. */
    assert_true(prev >= 0 && prev < budget * 8 / 10);
    while (st == IMOABC_OK) {
        assert_int_equal(imoabc_search_progress(&s, &p), IMOABC_OK);
        before = p.evaluations;
        if (before >= budget) {
            break;
        }
        st = imoabc_search_step(&s);
        assert_int_equal(imoabc_search_progress(&s, &p), IMOABC_OK);
        max_step = p.evaluations - before > max_step ? p.evaluations - before : max_step;
    }
    assert_int_equal(st, IMOABC_OK);
    assert_true(max_step <= 2 * 30);
    assert_true(max_step > 0);
    assert_true(p.evaluations >= budget && p.evaluations <= budget + 2 * 30);
    /* The driver with the same budget: stops on it, within one step. */
    assert_int_equal(imoabc_search_init(&s, &sc, &g, P(20, 100), P(280, 100), planbuf,
                                        sizeof planbuf),
                     IMOABC_OK);
    imoabc_run_budget_default(&b);
    b.max_evaluations = budget;
    assert_int_equal(imoabc_run(&s, &b, NULL, NULL, &rep), IMOABC_OK);
    assert_int_equal(rep.stop, IMOABC_RUN_EVALUATIONS);
    assert_true(rep.progress.evaluations >= budget && rep.progress.evaluations <= budget + 2 * 30);
    assert_true(s.u.abc.pol_step > 0.0);
}

/* With the switch off not one draw moves: the default without POLISH, and
 * with POLISH but polish_share 0, give the same front; and with POLISH on,
 * every iteration before the polish begins (the first 80 % of 30) records
 * the same Hv and evaluations as the run without it. */
static void test_polish_off_bit_for_bit(void **state)
{
    imoabc_grid_t g = two_routes();
    imoabc_abc_config_t off = small_config(17), zero = small_config(17), on = small_config(17);
    static double hv_off[31];
    static int64_t ev_off[31];
    imoabc_abc_t pl;
    imoabc_result_t r;
    imoabc_objectives_t first[IMOABC_MAX_ARCHIVE];
    int32_t n, i, differs = 0;
    imoabc_progress_t p;
    (void)state;
    off.improve = IMOABC_IMPROVE_ALL & ~IMOABC_IMPROVE_POLISH;
    zero.polish_share = 0.0;
    assert_int_equal(imoabc_abc_init(&pl, &off, &g, P(20, 100), P(280, 100), planbuf,
                                     sizeof planbuf),
                     IMOABC_OK);
    while (imoabc_abc_step(&pl) == IMOABC_OK) {
        assert_int_equal(imoabc_abc_progress(&pl, &p), IMOABC_OK);
        if (p.phase != IMOABC_PHASE_INIT && p.iteration <= 30) {
            ev_off[p.iteration] = p.evaluations;
        }
    }
    assert_int_equal(imoabc_abc_result(&pl, &r), IMOABC_OK);
    n = r.count;
    for (i = 0; i < n; ++i) {
        first[i] = r.paths[i].obj;
    }
    for (i = 0; i <= 30; ++i) {
        hv_off[i] = r.hv_history[i];
    }
    run(&pl, &zero, &g, P(20, 100), P(280, 100), &r);
    assert_int_equal(r.count, n);
    for (i = 0; i < n; ++i) {
        assert_true(first[i].length == r.paths[i].obj.length);
        assert_true(first[i].safety == r.paths[i].obj.safety);
    }
    assert_int_equal(imoabc_abc_init(&pl, &on, &g, P(20, 100), P(280, 100), planbuf,
                                     sizeof planbuf),
                     IMOABC_OK);
    while (imoabc_abc_step(&pl) == IMOABC_OK) {
        assert_int_equal(imoabc_abc_progress(&pl, &p), IMOABC_OK);
        if (p.phase != IMOABC_PHASE_INIT && p.iteration <= 24) {
            assert_true(p.evaluations == ev_off[p.iteration]);
        }
    }
    assert_int_equal(imoabc_abc_result(&pl, &r), IMOABC_OK);
    for (i = 0; i <= 24; ++i) {
        assert_true(r.hv_history[i] == hv_off[i]);
    }
    for (i = 25; i <= 30; ++i) {
        differs += r.hv_history[i] != hv_off[i];
    }
    assert_true(differs > 0); /* and the polish did change the front after */
}

/* Candidates are evaluated from the segment summaries their operators
 * keep. After every step, each source's objectives must equal a full
 * evaluation of its points, and each kept summary a fresh trace of its
 * segment: a summary gone stale would show here. All ablations with every
 * improvement setting, and a seeded start (whose seed path has a repeated
 * point). */
static void test_sources_match_their_points(void **state)
{
    imoabc_grid_t g = two_routes();
    uint32_t modes[4] = {0u, IMOABC_ABLATE_NH, IMOABC_ABLATE_NV, IMOABC_ABLATE_NG};
    imoabc_path_t seed;
    int m, steps = 0;
    (void)state;
    seed.count = 5;
    seed.pt[0] = P(20, 100);
    seed.pt[1] = P(60, 185);
    seed.pt[2] = P(60, 185);
    seed.pt[3] = P(240, 185);
    seed.pt[4] = P(280, 100);
    for (m = 0; m < 4 * IMPROVE_MODES; ++m) {
        imoabc_abc_config_t cfg = small_config(31 + (uint64_t)m);
        imoabc_abc_t pl;
        imoabc_status_t st = IMOABC_OK;
        int32_t accepted;
        cfg.ablation = modes[m % 4];
        improve_mode(&cfg, m / 4);
        cfg.limit = 3; /* scouts early and often */
        assert_int_equal(imoabc_abc_init(&pl, &cfg, &g, P(20, 100), P(280, 100), planbuf,
                                         sizeof planbuf),
                         IMOABC_OK);
        assert_int_equal(imoabc_abc_seed(&pl, &seed, 1, &accepted), IMOABC_OK);
        assert_int_equal(accepted, 1);
        while (st == IMOABC_OK) {
            int32_t i, k;
            st = imoabc_abc_step(&pl);
            ++steps;
            for (i = 0; i < pl.filled; ++i) {
                const imoabc_path_t *src = &pl.pop[i].path;
                const imoabc_seg_summary_t *sums =
                    pl.sums + (size_t)i * (IMOABC_MAX_PATH_POINTS - 1);
                imoabc_path_t fresh = *src;
                assert_int_equal(imoabc_path_evaluate(&g, &fresh), IMOABC_OK);
                assert_true(fresh.obj.length == src->obj.length);
                assert_true(fresh.obj.safety == src->obj.safety);
                for (k = 0; k + 1 < src->count; ++k) {
                    imoabc_trace_t tr;
                    assert_int_equal(
                        imoabc_segment_trace(&g, src->pt[k], src->pt[k + 1], &tr), IMOABC_OK);
                    assert_true(sums[k].cost == tr.cost && sums[k].first_cost == tr.first_cost);
                    assert_int_equal(sums[k].first_cell, tr.first_cell);
                    assert_int_equal(sums[k].last_cell, tr.last_cell);
                }
            }
        }
        assert_int_equal(st, IMOABC_ERR_DONE);
    }
    assert_true(steps > 4 * IMPROVE_MODES * 30);
}

/* Stop early, as a deadline would: the archive so far is a valid result,
 * also inside the initialisation. */
static void test_anytime(void **state)
{
    imoabc_grid_t g = two_routes();
    imoabc_abc_config_t cfg = small_config(8);
    imoabc_abc_t pl;
    imoabc_result_t r;
    int k;
    (void)state;
    assert_int_equal(imoabc_abc_init(&pl, &cfg, &g, P(20, 100), P(280, 100), planbuf,
                                     sizeof planbuf),
                     IMOABC_OK);
    assert_int_equal(imoabc_abc_result(&pl, &r), IMOABC_OK);
    assert_int_equal(r.count, 0);
    assert_int_equal(r.knee, -1);
    for (k = 0; k < 5; ++k) {
        assert_int_equal(imoabc_abc_step(&pl), IMOABC_OK);
    }
    assert_int_equal(imoabc_abc_phase(&pl), IMOABC_PHASE_INIT);
    assert_int_equal(imoabc_abc_result(&pl, &r), IMOABC_OK);
    check_front(&g, &r, P(20, 100), P(280, 100));
    /* Inside the initialisation: 0 iterations, and the history's one entry
     * is the Hv the result reports (it once stayed 0). */
    assert_int_equal(r.iterations, 0);
    assert_true(r.hypervolume > 0.0);
    assert_true(r.hv_history[0] == r.hypervolume);
    while (imoabc_abc_phase(&pl) == IMOABC_PHASE_INIT) {
        assert_int_equal(imoabc_abc_step(&pl), IMOABC_OK);
    }
    assert_int_equal(imoabc_abc_step(&pl), IMOABC_OK);
    assert_int_equal(imoabc_abc_result(&pl, &r), IMOABC_OK);
    assert_int_equal(r.iterations, 1);
    check_front(&g, &r, P(20, 100), P(280, 100));
}

/* Two seeds on two_routes: over the block (free), and straight through it. */
static imoabc_path_t route_over(void)
{
    imoabc_path_t p;
    p.count = 4;
    p.pt[0] = P(20, 100);
    p.pt[1] = P(60, 185);
    p.pt[2] = P(240, 185);
    p.pt[3] = P(280, 100);
    return p;
}

static imoabc_path_t route_through(void)
{
    imoabc_path_t p;
    p.count = 2;
    p.pt[0] = P(20, 100);
    p.pt[1] = P(280, 100);
    return p;
}

/* Seeding with earlier paths: colliding ones are skipped. */
static void test_seed(void **state)
{
    imoabc_grid_t g = two_routes();
    imoabc_abc_config_t cfg = small_config(4);
    imoabc_abc_t pl;
    imoabc_result_t r;
    imoabc_path_t seeds[2];
    int32_t accepted = -1;
    (void)state;
    seeds[0] = route_over();
    seeds[1] = route_through();
    assert_int_equal(imoabc_abc_init(&pl, &cfg, &g, P(20, 100), P(280, 100), planbuf,
                                     sizeof planbuf),
                     IMOABC_OK);
    assert_int_equal(imoabc_abc_seed(&pl, seeds, 2, &accepted), IMOABC_OK);
    assert_int_equal(accepted, 1);
    assert_int_equal(imoabc_abc_run(&pl), IMOABC_OK);
    assert_int_equal(imoabc_abc_result(&pl, &r), IMOABC_OK);
    check_front(&g, &r, P(20, 100), P(280, 100));
    assert_int_equal(imoabc_abc_seed(&pl, seeds, 1, &accepted), IMOABC_ERR_STATE);
}

/* Seeding may come in several calls before the first step; a path with a
 * point that is not finite refuses the whole call, and nothing of it is
 * taken. */
static void test_seed_calls(void **state)
{
    imoabc_grid_t g = two_routes();
    imoabc_abc_config_t cfg = small_config(4);
    imoabc_abc_t pl;
    imoabc_path_t seeds[2];
    int32_t accepted = -1, filled;
    (void)state;
    seeds[0] = route_through();
    seeds[1] = route_over();
    assert_int_equal(imoabc_abc_init(&pl, &cfg, &g, P(20, 100), P(280, 100), planbuf,
                                     sizeof planbuf),
                     IMOABC_OK);
    assert_int_equal(imoabc_abc_seed(&pl, seeds, 1, &accepted), IMOABC_OK);
    assert_int_equal(accepted, 0);
    seeds[1].pt[2].x = NAN;
    assert_int_equal(imoabc_abc_seed(&pl, seeds + 1, 1, &accepted), IMOABC_ERR_INVAL);
    assert_int_equal(pl.filled, 0);
    seeds[1].pt[2].x = 240.0;
    accepted = -1;
    assert_int_equal(imoabc_abc_seed(&pl, seeds + 1, 1, &accepted), IMOABC_OK);
    assert_int_equal(accepted, 1);
    assert_int_equal(pl.filled, 1);
    /* After a step, seeds take the next places while the population is
     * being initialised (the grid seeds come so, gridseed.h)... */
    assert_int_equal(imoabc_abc_step(&pl), IMOABC_OK);
    assert_int_equal(imoabc_abc_phase(&pl), IMOABC_PHASE_INIT);
    filled = pl.filled;
    assert_int_equal(imoabc_abc_seed(&pl, seeds + 1, 1, &accepted), IMOABC_OK);
    assert_int_equal(accepted, 1);
    assert_int_equal(pl.filled, filled + 1);
    /* ...and not once it is complete. */
    while (imoabc_abc_phase(&pl) == IMOABC_PHASE_INIT) {
        assert_int_equal(imoabc_abc_step(&pl), IMOABC_OK);
    }
    assert_int_equal(imoabc_abc_seed(&pl, seeds + 1, 1, &accepted), IMOABC_ERR_STATE);
}

/* A failed init leaves no run behind, not the one before it: stepping
 * that one on would use memory its caller may already have freed. */
static void test_failed_init_drops_run(void **state)
{
    imoabc_grid_t g = two_routes();
    imoabc_abc_config_t cfg = small_config(4);
    imoabc_abc_t pl;
    imoabc_result_t r;
    imoabc_path_t seed;
    int32_t accepted;
    (void)state;
    memset(&pl, 0, sizeof pl);
    assert_int_equal(imoabc_abc_step(&pl), IMOABC_ERR_STATE);
    assert_int_equal(imoabc_abc_result(&pl, &r), IMOABC_ERR_STATE);
    assert_int_equal(imoabc_abc_init(&pl, &cfg, &g, P(20, 100), P(280, 100), planbuf,
                                     sizeof planbuf),
                     IMOABC_OK);
    assert_int_equal(imoabc_abc_step(&pl), IMOABC_OK);
    /* (150, 100) lies in the block between the two routes. */
    assert_int_equal(imoabc_abc_init(&pl, &cfg, &g, P(20, 100), P(150, 100), planbuf,
                                     sizeof planbuf),
                     IMOABC_ERR_BLOCKED);
    assert_int_equal(imoabc_abc_step(&pl), IMOABC_ERR_STATE);
    assert_int_equal(imoabc_abc_result(&pl, &r), IMOABC_ERR_STATE);
    seed.count = 0;
    assert_int_equal(imoabc_abc_seed(&pl, &seed, 0, &accepted), IMOABC_ERR_STATE);
    assert_int_equal(imoabc_abc_run(&pl), IMOABC_ERR_STATE);
}

static void test_no_heap_in_step(void **state)
{
    imoabc_grid_t g = two_routes();
    imoabc_abc_config_t cfg = small_config(9);
    imoabc_abc_t pl;
    imoabc_result_t r;
    imoabc_status_t st = IMOABC_OK;
    (void)state;
    assert_int_equal(imoabc_abc_init(&pl, &cfg, &g, P(20, 100), P(280, 100), planbuf,
                                     sizeof planbuf),
                     IMOABC_OK);
    /* The wrappers work: a malloc here is seen. */
    heapcount_enabled = 1;
    heapcount_calls = 0;
    {
        void *volatile probe = malloc(16); /* volatile: the pair is not elided */
        free(probe);
    }
    assert_int_equal(heapcount_calls, 2);
    heapcount_calls = 0;
    while (st == IMOABC_OK) {
        st = imoabc_abc_step(&pl);
    }
    assert_int_equal(imoabc_abc_result(&pl, &r), IMOABC_OK);
    heapcount_enabled = 0;
    assert_int_equal(st, IMOABC_ERR_DONE);
    assert_int_equal(heapcount_calls, 0);
    assert_int_equal(imoabc_abc_step(&pl), IMOABC_ERR_DONE);
}

/* Smallest distance, in map units, from p to any obstacle cell (brute force
 * over the cells, squares as regions). */
static double obstacle_distance(const imoabc_grid_t *g, imoabc_point_t p)
{
    double best = HUGE_VAL;
    int x, y;
    for (y = 0; y < g->height; ++y) {
        for (x = 0; x < g->width; ++x) {
            double x0 = x * g->resolution, x1 = x0 + g->resolution;
            double y0 = y * g->resolution, y1 = y0 + g->resolution;
            double dx = p.x < x0 ? x0 - p.x : (p.x > x1 ? p.x - x1 : 0.0);
            double dy = p.y < y0 ? y0 - p.y : (p.y > y1 ? p.y - y1 : 0.0);
            if (g->blocked[y * g->width + x] == IMOABC_CELL_OBSTACLE && hypot(dx, dy) < best) {
                best = hypot(dx, dy);
            }
        }
    }
    return best;
}

/* With a robot radius every point of every path keeps that distance from
 * every obstacle and from the map's edge, in whole cells and in the
 * fraction of one alike. The route over the block runs in a band 30 units
 * wide under the top edge: radius 13 leaves it 4. */
static void test_robot_radius(void **state)
{
    static const double radii[2] = {4.0, 13.0};
    int r;
    (void)state;
    for (r = 0; r < 2; ++r) {
        imoabc_grid_t g = two_routes();
        imoabc_inflation_t inf;
        imoabc_abc_config_t cfg = small_config(6);
        imoabc_abc_t pl;
        imoabc_result_t res;
        int i, k, n;
        imoabc_inflation_default(&inf);
        assert_int_equal(imoabc_grid_set_robot_radius(&g, radii[r]), IMOABC_OK);
        assert_int_equal(imoabc_grid_finalize(&g, &inf), IMOABC_OK);
        run(&pl, &cfg, &g, P(20, 100), P(280, 100), &res);
        check_front(&g, &res, P(20, 100), P(280, 100));
        for (i = 0; i < res.count; ++i) {
            const imoabc_path_t *p = &res.paths[i];
            for (k = 0; k + 1 < p->count; ++k) {
                for (n = 0; n <= 200; ++n) {
                    double t = n / 200.0;
                    imoabc_point_t q = P(p->pt[k].x + t * (p->pt[k + 1].x - p->pt[k].x),
                                         p->pt[k].y + t * (p->pt[k + 1].y - p->pt[k].y));
                    double edge = fmin(fmin(q.x, 300.0 - q.x), fmin(q.y, 200.0 - q.y));
                    assert_true(obstacle_distance(&g, q) >= radii[r] - 1e-6);
                    assert_true(edge >= radii[r] - 1e-6); /* the body stays on the map */
                }
            }
        }
    }
}

static void test_errors(void **state)
{
    imoabc_grid_t g = two_routes();
    imoabc_abc_config_t cfg = small_config(1), bad;
    imoabc_abc_t pl;
    imoabc_result_t r;
    size_t n;
    (void)state;
    assert_int_equal(imoabc_abc_phase(NULL), IMOABC_PHASE_INIT);
    bad = cfg;
    bad.k_min = 0.6;
    bad.k_max = 0.5;
    assert_int_equal(imoabc_abc_config_check(&bad), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_abc_size(&bad), 0);
    bad = cfg;
    bad.population = 0;
    assert_int_equal(imoabc_abc_config_check(&bad), IMOABC_ERR_INVAL);
    bad = cfg;
    bad.max_iterations = 0;
    assert_int_equal(imoabc_abc_config_check(&bad), IMOABC_ERR_INVAL);
    bad = cfg;
    bad.population = IMOABC_MAX_POPULATION + 1;
    assert_int_equal(imoabc_abc_config_check(&bad), IMOABC_ERR_CAPACITY);
    bad = cfg;
    bad.max_iterations = IMOABC_MAX_ITERATIONS + 1;
    assert_int_equal(imoabc_abc_config_check(&bad), IMOABC_ERR_CAPACITY);
    bad = cfg;
    bad.has_nadir = 1;
    bad.nadir.length = NAN;
    assert_int_equal(imoabc_abc_config_check(&bad), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_abc_workspace_size(&cfg, 30, 20, &n), IMOABC_OK);
    assert_true(n == imoabc_grid_size(30, 20) + imoabc_abc_size(&cfg));
    assert_int_equal(imoabc_abc_workspace_size(&cfg, IMOABC_MAX_GRID_DIM + 1, 2, &n),
                     IMOABC_ERR_CAPACITY);
    assert_int_equal(imoabc_abc_workspace_size(&cfg, 0, 2, &n), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_abc_workspace_size(&cfg, 3, 2, NULL), IMOABC_ERR_INVAL);

#define INIT(s, t, len) imoabc_abc_init(&pl, &cfg, &g, s, t, planbuf, len)
    assert_int_equal(INIT(P(-5, 100), P(280, 100), sizeof planbuf), IMOABC_ERR_OUTSIDE);
    assert_int_equal(INIT(P(20, 100), P(280, 300), sizeof planbuf), IMOABC_ERR_OUTSIDE);
    assert_int_equal(INIT(P(150, 100), P(280, 100), sizeof planbuf), IMOABC_ERR_BLOCKED);
    assert_int_equal(INIT(P(20, 100), P(150, 10), sizeof planbuf), IMOABC_ERR_BLOCKED);
    assert_int_equal(INIT(P(20, 100), P(20, 100), sizeof planbuf), IMOABC_ERR_INVAL);
    assert_int_equal(INIT(P(NAN, 100), P(20, 100), sizeof planbuf), IMOABC_ERR_INVAL);
    /* A nadir must lie beyond the ideal (|ST| = 260, 0) by a span one can
     * divide by: a denormal safety or a length a hair above |ST| is refused
     * (it made eq. 3.2's share NaN); one cost quantum is the least safety. */
    cfg.has_nadir = 1;
    cfg.nadir.length = 400.0;
    cfg.nadir.safety = 2.2e-310;
    assert_int_equal(INIT(P(20, 100), P(280, 100), sizeof planbuf), IMOABC_ERR_INVAL);
    cfg.nadir.length = 260.0 + 1e-8;
    cfg.nadir.safety = 10.0;
    assert_int_equal(INIT(P(20, 100), P(280, 100), sizeof planbuf), IMOABC_ERR_INVAL);
    cfg.nadir.length = 400.0;
    cfg.nadir.safety = 1.0 / IMOABC_COST_QUANTUM;
    assert_int_equal(INIT(P(20, 100), P(280, 100), sizeof planbuf), IMOABC_OK);
    assert_int_equal(imoabc_abc_run(&pl), IMOABC_OK);
    assert_int_equal(imoabc_abc_result(&pl, &r), IMOABC_OK);
    assert_true(r.count >= 1 && isfinite(r.hypervolume));
    cfg.has_nadir = 0;
    assert_int_equal(INIT(P(20, 100), P(280, 100), imoabc_abc_size(&cfg) - 1),
                     IMOABC_ERR_NOMEM);
    assert_int_equal(imoabc_abc_init(NULL, &cfg, &g, P(20, 100), P(280, 100), planbuf, 10),
                     IMOABC_ERR_INVAL);
    /* A goal walled in: different free regions, no path can exist. */
    assert_int_equal(imoabc_grid_add_rect(&g, 240, 60, 300, 70), IMOABC_OK);
    assert_int_equal(imoabc_grid_add_rect(&g, 240, 130, 300, 140), IMOABC_OK);
    assert_int_equal(imoabc_grid_add_rect(&g, 240, 60, 250, 140), IMOABC_OK);
    assert_int_equal(INIT(P(20, 100), P(280, 100), sizeof planbuf), IMOABC_ERR_STATE);
    {
        imoabc_inflation_t inf;
        imoabc_inflation_default(&inf);
        assert_int_equal(imoabc_grid_finalize(&g, &inf), IMOABC_OK);
    }
    assert_int_equal(INIT(P(20, 100), P(280, 100), sizeof planbuf), IMOABC_ERR_NO_PATH);
#undef INIT
    assert_int_equal(imoabc_abc_result(NULL, &r), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_abc_step(NULL), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_abc_run(NULL), IMOABC_ERR_INVAL);
    assert_string_equal(imoabc_status_str(IMOABC_ERR_NO_PATH), "no collision-free path found");
    assert_string_equal(imoabc_status_str((imoabc_status_t)42), "unknown status");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_two_routes_front), cmocka_unit_test(test_open_field),
        cmocka_unit_test(test_deterministic),    cmocka_unit_test(test_ablations),
        cmocka_unit_test(test_paper_switch),
        cmocka_unit_test(test_anytime),          cmocka_unit_test(test_seed),
        cmocka_unit_test(test_seed_calls),       cmocka_unit_test(test_failed_init_drops_run),
        cmocka_unit_test(test_no_heap_in_step),  cmocka_unit_test(test_robot_radius),
        cmocka_unit_test(test_errors),           cmocka_unit_test(test_sources_match_their_points),
        cmocka_unit_test(test_polish_straightens_kink), cmocka_unit_test(test_polish_never_collides),
        cmocka_unit_test(test_polish_budget),    cmocka_unit_test(test_polish_nothing_to_move),    cmocka_unit_test(test_polish_off_bit_for_bit),
    };
    return cmocka_run_group_tests_name("planner", tests, NULL, NULL);
}
