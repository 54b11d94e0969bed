/* test_nsga2.c - the NSGA-II baseline end to end: one-point fronts of a
 * corridor and an open field, both routes of a two-route map, feasibility
 * by the independent checker, recomputed objectives, non-dominance,
 * determinism, anytime results, every error code, no heap during step. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <stdlib.h>

#include "imoabc/imoabc.h"
#include "imoabc/nsga2.h"
#include "support/checker.h"

#define HEAPCOUNT_WRAP_FREE
#include "support/heapcount.h"
#include "support/frontcheck.h"
#include "support/worlds.h"

/* ---- fixtures ------------------------------------------------------------ */

static unsigned char gabuf[1 << 23];
static imoabc_nsga2_t ga; /* large: static, not on the stack */

static imoabc_nsga2_config_t small_config(uint64_t seed)
{
    imoabc_nsga2_config_t c;
    imoabc_nsga2_config_default(&c);
    c.population = 40;
    c.max_iterations = 40;
    c.seed = seed;
    return c;
}

static void run(const imoabc_nsga2_config_t *cfg, const imoabc_grid_t *g, imoabc_point_t s,
                imoabc_point_t t, imoabc_result_t *res)
{
    assert_int_equal(imoabc_nsga2_init(&ga, cfg, g, s, t, gabuf, sizeof gabuf), IMOABC_OK);
    assert_int_equal(imoabc_nsga2_run(&ga), IMOABC_OK);
    assert_int_equal(imoabc_nsga2_result(&ga, res), IMOABC_OK);
}

/* ---- tests ----------------------------------------------------------------- */

static void test_corridor(void **state)
{
    imoabc_grid_t g = corridor();
    imoabc_nsga2_config_t cfg = small_config(2);
    imoabc_result_t r;
    (void)state;
    run(&cfg, &g, P(25, 45), P(275, 45), &r);
    check_front(&g, &r, P(25, 45), P(275, 45));
    assert_int_equal(r.count, 1);
    assert_true(r.paths[0].obj.length >= 250.0 - 1e-9);
    assert_true(r.paths[0].obj.length <= 250.0 * 1.001);
    /* Cell costs are rounded to multiples of 2^-20 (grid.h). */
    assert_true(fabs(r.paths[0].obj.safety - 26 * 0.4) < 1e-4);
    assert_true(fabs(checker_path_safety(&g, &r.paths[0]) - 26 * 0.4) < 1e-4);
}

static void test_open_field(void **state)
{
    imoabc_grid_t g;
    imoabc_nsga2_config_t cfg = small_config(5);
    imoabc_result_t r;
    (void)state;
    assert_int_equal(imoabc_grid_init(&g, 20, 20, 10.0, 0, 0, gridbuf, sizeof gridbuf), IMOABC_OK);
    finalize(&g);
    run(&cfg, &g, P(15, 15), P(185, 125), &r);
    check_front(&g, &r, P(15, 15), P(185, 125));
    assert_int_equal(r.count, 1);
    /* The shortcut refiner reaches the straight segment itself. */
    assert_true(fabs(r.paths[0].obj.length - hypot(170, 110)) < 1e-9);
    assert_true(r.paths[0].obj.safety == 0.0);
    assert_true(r.hypervolume > 0.999);
}

static void test_two_routes(void **state)
{
    imoabc_grid_t g = two_routes();
    imoabc_nsga2_config_t cfg = small_config(3);
    imoabc_result_t r;
    int i, over = 0, under = 0;
    (void)state;
    /* The gap over the block is narrow: a population of 100 samples it. */
    cfg.population = 100;
    cfg.max_iterations = 50;
    run(&cfg, &g, P(20, 130), P(280, 130), &r);
    check_front(&g, &r, P(20, 130), P(280, 130));
    assert_int_equal(r.iterations, 50);
    assert_int_equal(r.evaluations, 100 + 50 * 100);
    for (i = 0; i < r.count; ++i) {
        over += max_y(&r.paths[i]) > 170.0;
        under += min_y(&r.paths[i]) < 50.0;
    }
    assert_true(over >= 1);
    assert_true(under >= 1);
    /* Over is the shorter way: the shortest member goes over, the safest under. */
    assert_true(max_y(&r.paths[0]) > 170.0);
    assert_true(min_y(&r.paths[r.count - 1]) < 50.0);
    assert_true(r.paths[r.count - 1].obj.safety < r.paths[0].obj.safety);
}

static void test_rrt_init(void **state)
{
    imoabc_grid_t g = two_routes();
    imoabc_nsga2_config_t cfg = small_config(6);
    imoabc_result_t r;
    (void)state;
    cfg.init_method = IMOABC_NSGA2_INIT_RRT;
    run(&cfg, &g, P(20, 130), P(280, 130), &r);
    check_front(&g, &r, P(20, 130), P(280, 130));
}

static void test_deterministic(void **state)
{
    imoabc_grid_t g = two_routes();
    imoabc_nsga2_config_t cfg = small_config(11);
    imoabc_result_t r;
    imoabc_objectives_t first[IMOABC_MAX_ARCHIVE];
    int n, i;
    (void)state;
    run(&cfg, &g, P(20, 130), P(280, 130), &r);
    n = r.count;
    for (i = 0; i < n; ++i) {
        first[i] = r.paths[i].obj;
    }
    run(&cfg, &g, P(20, 130), P(280, 130), &r);
    assert_int_equal(r.count, n);
    for (i = 0; i < n; ++i) {
        assert_true(first[i].length == r.paths[i].obj.length);
        assert_true(first[i].safety == r.paths[i].obj.safety);
    }
}

/* Stop early, as a deadline would: the archive so far is a valid result. */
static void test_anytime(void **state)
{
    imoabc_grid_t g = two_routes();
    imoabc_nsga2_config_t cfg = small_config(8);
    imoabc_result_t r;
    int k;
    (void)state;
    assert_int_equal(imoabc_nsga2_init(&ga, &cfg, &g, P(20, 130), P(280, 130), gabuf,
                                       sizeof gabuf),
                     IMOABC_OK);
    assert_int_equal(imoabc_nsga2_result(&ga, &r), IMOABC_OK);
    assert_int_equal(r.count, 0);
    assert_int_equal(r.knee, -1);
    for (k = 0; k < 5; ++k) {
        assert_int_equal(imoabc_nsga2_step(&ga), IMOABC_OK);
    }
    assert_int_equal(imoabc_nsga2_phase(&ga), IMOABC_PHASE_INIT);
    assert_int_equal(imoabc_nsga2_result(&ga, &r), IMOABC_OK);
    assert_int_equal(r.evaluations, 5);
    check_front(&g, &r, P(20, 130), P(280, 130));
    for (k = 0; k < 40 && imoabc_nsga2_phase(&ga) == IMOABC_PHASE_INIT; ++k) {
        assert_int_equal(imoabc_nsga2_step(&ga), IMOABC_OK);
    }
    assert_int_equal(imoabc_nsga2_phase(&ga), IMOABC_PHASE_SEARCH);
    assert_int_equal(imoabc_nsga2_step(&ga), IMOABC_OK);
    assert_int_equal(imoabc_nsga2_result(&ga, &r), IMOABC_OK);
    assert_int_equal(r.iterations, 1);
    check_front(&g, &r, P(20, 130), P(280, 130));
}

static void test_no_heap_in_step(void **state)
{
    imoabc_grid_t g = two_routes();
    imoabc_nsga2_config_t cfg = small_config(9);
    imoabc_result_t r;
    imoabc_status_t st = IMOABC_OK;
    int guard;
    (void)state;
    assert_int_equal(imoabc_nsga2_init(&ga, &cfg, &g, P(20, 130), P(280, 130), gabuf,
                                       sizeof gabuf),
                     IMOABC_OK);
    heapcount_enabled = 1;
    heapcount_calls = 0;
    {
        void *volatile probe = malloc(16); /* the wrappers work: this is seen */
        free(probe);
    }
    assert_int_equal(heapcount_calls, 2);
    heapcount_calls = 0;
    for (guard = 0; guard < 1000 && st == IMOABC_OK; ++guard) {
        st = imoabc_nsga2_step(&ga);
    }
    assert_int_equal(imoabc_nsga2_result(&ga, &r), IMOABC_OK);
    heapcount_enabled = 0;
    assert_int_equal(st, IMOABC_ERR_DONE);
    assert_int_equal(heapcount_calls, 0);
    assert_int_equal(imoabc_nsga2_step(&ga), IMOABC_ERR_DONE);
    assert_int_equal(imoabc_nsga2_phase(&ga), IMOABC_PHASE_DONE);
}

static void test_config_errors(void **state)
{
    imoabc_nsga2_config_t cfg = small_config(1), bad;
    (void)state;
    assert_int_equal(imoabc_nsga2_config_check(&cfg), IMOABC_OK);
    assert_int_equal(imoabc_nsga2_config_check(NULL), IMOABC_ERR_INVAL);
    assert_true(imoabc_nsga2_size(NULL) == 0);
#define BAD(field, value, code)                                        \
    do {                                                               \
        bad = cfg;                                                     \
        bad.field = value;                                             \
        assert_int_equal(imoabc_nsga2_config_check(&bad), code);       \
        assert_true(imoabc_nsga2_size(&bad) == 0);                     \
    } while (0)
    BAD(population, 3, IMOABC_ERR_INVAL);
    BAD(max_iterations, 0, IMOABC_ERR_INVAL);
    BAD(archive_capacity, 1, IMOABC_ERR_INVAL);
    BAD(crossover_prob, 1.5, IMOABC_ERR_INVAL);
    BAD(mutation_prob, -0.1, IMOABC_ERR_INVAL);
    BAD(refine_prob, NAN, IMOABC_ERR_INVAL);
    BAD(mutation_radius_cells, 0.0, IMOABC_ERR_INVAL);
    BAD(mutation_radius_cells, INFINITY, IMOABC_ERR_INVAL);
    BAD(mutation_tries, 0, IMOABC_ERR_INVAL);
    BAD(init_method, 2, IMOABC_ERR_INVAL);
    BAD(rrt_step, -1.0, IMOABC_ERR_INVAL);
    BAD(rrt_goal_bias, 2.0, IMOABC_ERR_INVAL);
    BAD(rrt_max_nodes, 1, IMOABC_ERR_INVAL);
    BAD(population, IMOABC_MAX_POPULATION + 1, IMOABC_ERR_CAPACITY);
    BAD(archive_capacity, IMOABC_MAX_ARCHIVE + 1, IMOABC_ERR_CAPACITY);
    BAD(rrt_max_nodes, IMOABC_MAX_RRT_NODES + 1, IMOABC_ERR_CAPACITY);
    BAD(max_iterations, IMOABC_MAX_ITERATIONS + 1, IMOABC_ERR_CAPACITY);
    bad = cfg;
    bad.has_nadir = 1;
    bad.nadir.length = NAN;
    bad.nadir.safety = 10.0;
    assert_int_equal(imoabc_nsga2_config_check(&bad), IMOABC_ERR_INVAL);
    bad.nadir.length = 400.0;
    bad.nadir.safety = 0.0;
    assert_int_equal(imoabc_nsga2_config_check(&bad), IMOABC_ERR_INVAL);
#undef BAD
}

static void test_init_errors(void **state)
{
    imoabc_grid_t g = two_routes();
    imoabc_nsga2_config_t cfg = small_config(1);
    imoabc_result_t r;
    (void)state;
#define INIT(s, t, len) imoabc_nsga2_init(&ga, &cfg, &g, s, t, gabuf, len)
    assert_int_equal(INIT(P(-5, 130), P(280, 130), sizeof gabuf), IMOABC_ERR_OUTSIDE);
    assert_int_equal(INIT(P(20, 130), P(280, 300), sizeof gabuf), IMOABC_ERR_OUTSIDE);
    assert_int_equal(INIT(P(150, 100), P(280, 130), sizeof gabuf), IMOABC_ERR_BLOCKED);
    assert_int_equal(INIT(P(20, 130), P(150, 100), sizeof gabuf), IMOABC_ERR_BLOCKED);
    assert_int_equal(INIT(P(20, 130), P(20, 130), sizeof gabuf), IMOABC_ERR_INVAL);
    assert_int_equal(INIT(P(NAN, 130), P(20, 130), sizeof gabuf), IMOABC_ERR_INVAL);
    assert_int_equal(INIT(P(20, 130), P(280, 130), imoabc_nsga2_size(&cfg) - 1),
                     IMOABC_ERR_NOMEM);
    /* A failed init leaves a state that step and result refuse. */
    assert_int_equal(imoabc_nsga2_step(&ga), IMOABC_ERR_STATE);
    assert_int_equal(imoabc_nsga2_result(&ga, &r), IMOABC_ERR_STATE);
    assert_int_equal(imoabc_nsga2_run(&ga), IMOABC_ERR_STATE);
    assert_int_equal(imoabc_nsga2_init(NULL, &cfg, &g, P(20, 130), P(280, 130), gabuf, 10),
                     IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_nsga2_init(&ga, NULL, &g, P(20, 130), P(280, 130), gabuf, 10),
                     IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_nsga2_init(&ga, &cfg, &g, P(20, 130), P(280, 130), NULL, 10),
                     IMOABC_ERR_INVAL);
    cfg.population = IMOABC_MAX_POPULATION + 1;
    assert_int_equal(INIT(P(20, 130), P(280, 130), sizeof gabuf), IMOABC_ERR_CAPACITY);
    cfg = small_config(1);
    cfg.has_nadir = 1;
    cfg.nadir.length = 100.0; /* shorter than |ST| = 260 */
    cfg.nadir.safety = 10.0;
    assert_int_equal(INIT(P(20, 130), P(280, 130), sizeof gabuf), IMOABC_ERR_INVAL);
    cfg = small_config(1);
    /* A goal walled in: no path can exist. */
    assert_int_equal(imoabc_grid_add_rect(&g, 240, 100, 300, 110), IMOABC_OK);
    assert_int_equal(imoabc_grid_add_rect(&g, 240, 150, 300, 160), IMOABC_OK);
    assert_int_equal(imoabc_grid_add_rect(&g, 240, 100, 250, 160), IMOABC_OK);
    assert_int_equal(INIT(P(20, 130), P(280, 130), sizeof gabuf), IMOABC_ERR_STATE);
    finalize(&g);
    assert_int_equal(INIT(P(20, 130), P(280, 130), sizeof gabuf), IMOABC_ERR_NO_PATH);
#undef INIT
    assert_int_equal(imoabc_nsga2_step(NULL), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_nsga2_run(NULL), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_nsga2_result(NULL, &r), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_nsga2_phase(NULL), IMOABC_PHASE_INIT);
}

/* Not one initial path: an RRT of two nodes cannot reach round the block,
 * so the first step reports NO_PATH, and keeps reporting it. */
static void test_step_no_path(void **state)
{
    imoabc_grid_t g = two_routes();
    imoabc_nsga2_config_t cfg = small_config(1);
    (void)state;
    cfg.init_method = IMOABC_NSGA2_INIT_RRT;
    cfg.rrt_max_nodes = 2;
    assert_int_equal(imoabc_nsga2_init(&ga, &cfg, &g, P(20, 130), P(280, 130), gabuf,
                                       sizeof gabuf),
                     IMOABC_OK);
    assert_int_equal(imoabc_nsga2_step(&ga), IMOABC_ERR_NO_PATH);
    assert_int_equal(imoabc_nsga2_step(&ga), IMOABC_ERR_NO_PATH);
    assert_int_equal(imoabc_nsga2_run(&ga), IMOABC_ERR_NO_PATH);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_corridor),      cmocka_unit_test(test_open_field),
        cmocka_unit_test(test_two_routes),    cmocka_unit_test(test_rrt_init),
        cmocka_unit_test(test_deterministic), cmocka_unit_test(test_anytime),
        cmocka_unit_test(test_no_heap_in_step), cmocka_unit_test(test_config_errors),
        cmocka_unit_test(test_init_errors),   cmocka_unit_test(test_step_no_path),
    };
    return cmocka_run_group_tests_name("nsga2", tests, NULL, NULL);
}
