/*
 * test_search.c - the one search interface (imoabc/search.h) over the four
 * algorithms: it runs each to the same result as the algorithm's own
 * functions, its progress read-out agrees with the result, and an unusable
 * state gets the same answer from all four: INVAL for NULL, STATE for a
 * zeroed state or one whose init failed.
 */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "imoabc/search.h"
#include "support/searchcfg.h"
#include "support/worlds.h"

static unsigned char buf_a[1 << 23], buf_b[1 << 23];
static imoabc_search_t sa, sb; /* large: static, not on the stack */

/* Small budgets, so the test stays quick; BOA* with small pools. */
static void config(imoabc_search_config_t *cfg, imoabc_algo_t algo)
{
    small_search_config(cfg, algo);
}

static void same_result(const imoabc_result_t *a, const imoabc_result_t *b)
{
    int32_t i, k;

    assert_int_equal(a->count, b->count);
    assert_int_equal(a->knee, b->knee);
    assert_int_equal(a->iterations, b->iterations);
    assert_true(a->evaluations == b->evaluations);
    assert_true(a->hypervolume == b->hypervolume);
    for (i = 0; i < a->count; ++i) {
        assert_int_equal(a->paths[i].count, b->paths[i].count);
        for (k = 0; k < a->paths[i].count; ++k) {
            assert_true(a->paths[i].pt[k].x == b->paths[i].pt[k].x);
            assert_true(a->paths[i].pt[k].y == b->paths[i].pt[k].y);
        }
        assert_true(a->paths[i].obj.length == b->paths[i].obj.length);
        assert_true(a->paths[i].obj.safety == b->paths[i].obj.safety);
    }
}

/* The algorithm's own functions, on sb's storage. */
static void run_direct(const imoabc_search_config_t *cfg, const imoabc_grid_t *g,
                       imoabc_point_t s, imoabc_point_t t, imoabc_result_t *res)
{
    switch (cfg->algo) {
    case IMOABC_ALGO_ABC: {
        /* IMO-ABC's own functions and, after its first step, its grid
         * seeds' (gridseed.h), in the buffer after IMO-ABC's. */
        size_t own = imoabc_abc_size(&cfg->u.abc);
        imoabc_status_t st = IMOABC_OK;
        int32_t guard, seeding = 0;
        assert_int_equal(imoabc_abc_init(&sb.u.abc, &cfg->u.abc, g, s, t, buf_b, own), IMOABC_OK);
        assert_int_equal(imoabc_grid_seeds_init(&sb.seeds, &cfg->u.abc, g, s, t, buf_b + own,
                                                sizeof buf_b - own),
                         IMOABC_OK);
        for (guard = 0; guard < 100000 && st == IMOABC_OK; ++guard) {
            int32_t mine = imoabc_grid_seeds_step(&sb.seeds, &sb.u.abc, &st);
            seeding += mine;
            if (!mine) {
                st = imoabc_abc_step(&sb.u.abc);
            }
        }
        assert_int_equal(st, IMOABC_ERR_DONE);
        assert_true(seeding > 0); /* the default seeds from the grid front */
        assert_int_equal(imoabc_abc_result(&sb.u.abc, res), IMOABC_OK);
        break;
    }
    case IMOABC_ALGO_NSGA2:
        assert_int_equal(
            imoabc_nsga2_init(&sb.u.nsga2, &cfg->u.nsga2, g, s, t, buf_b, sizeof buf_b),
            IMOABC_OK);
        assert_int_equal(imoabc_nsga2_run(&sb.u.nsga2), IMOABC_OK);
        assert_int_equal(imoabc_nsga2_result(&sb.u.nsga2, res), IMOABC_OK);
        break;
    case IMOABC_ALGO_MOPSO:
        assert_int_equal(
            imoabc_mopso_init(&sb.u.mopso, &cfg->u.mopso, g, s, t, buf_b, sizeof buf_b),
            IMOABC_OK);
        assert_int_equal(imoabc_mopso_run(&sb.u.mopso), IMOABC_OK);
        assert_int_equal(imoabc_mopso_result(&sb.u.mopso, res), IMOABC_OK);
        break;
    case IMOABC_ALGO_BOA:
        assert_int_equal(imoabc_boa_init(&sb.u.boa, &cfg->u.boa, g, s, t, buf_b, sizeof buf_b),
                         IMOABC_OK);
        assert_int_equal(imoabc_boa_run(&sb.u.boa), IMOABC_ERR_DONE);
        assert_int_equal(imoabc_boa_result(&sb.u.boa, res), IMOABC_OK);
        break;
    }
}

static void test_search_runs_as_the_algorithm_does(void **state)
{
    imoabc_grid_t g = two_routes();
    imoabc_point_t s = P(20, 130), t = P(280, 130);
    int32_t a;
    (void)state;

    for (a = 0; a < IMOABC_ALGO_COUNT; ++a) {
        imoabc_search_config_t cfg;
        imoabc_result_t ra, rb;
        imoabc_progress_t p;
        imoabc_status_t st = IMOABC_OK;
        int32_t guard;
        size_t n;

        config(&cfg, (imoabc_algo_t)a);
        n = imoabc_search_size(&cfg, g.width, g.height);
        assert_true(n > 0 && n <= sizeof buf_a);
        assert_int_equal(imoabc_search_init(&sa, &cfg, &g, s, t, buf_a, n), IMOABC_OK);
        assert_int_equal(imoabc_search_progress(&sa, &p), IMOABC_OK);
        assert_int_equal(p.phase, IMOABC_PHASE_INIT);
        assert_true(p.evaluations == 0);
        for (guard = 0; guard < 100000 && st == IMOABC_OK; ++guard) {
            st = imoabc_search_step(&sa);
        }
        assert_int_equal(st, IMOABC_ERR_DONE);
        assert_int_equal(imoabc_search_step(&sa), IMOABC_ERR_DONE); /* and stays so */
        assert_int_equal(imoabc_search_result(&sa, &ra), IMOABC_OK);
        assert_int_equal(imoabc_search_progress(&sa, &p), IMOABC_OK);
        assert_int_equal(p.phase, IMOABC_PHASE_DONE);
        assert_int_equal(p.error, IMOABC_OK);
        assert_int_equal(p.iteration, ra.iterations);
        assert_true(p.evaluations == ra.evaluations);
        assert_true(ra.count >= 1 && ra.knee >= 0 && ra.knee < ra.count);
        assert_true(ra.hypervolume >= 0.0 && ra.hypervolume <= 1.0);
        assert_true(ra.hv_history[ra.iterations] == ra.hypervolume);
        if (a != IMOABC_ALGO_BOA) {
            assert_int_equal(p.archive_count, ra.count);
        }
        run_direct(&cfg, &g, s, t, &rb);
        same_result(&ra, &rb);
    }
}

/* BOA*'s result is its re-evaluated front, as imoabc_boa_front gives it. */
static void test_boa_result_is_its_front(void **state)
{
    static imoabc_path_t paths[256];
    imoabc_grid_t g = two_routes();
    imoabc_search_config_t cfg;
    imoabc_result_t r;
    int32_t count, i;
    (void)state;

    config(&cfg, IMOABC_ALGO_BOA);
    assert_int_equal(imoabc_search_init(&sa, &cfg, &g, P(20, 130), P(280, 130), buf_a,
                                        sizeof buf_a),
                     IMOABC_OK);
    while (imoabc_search_step(&sa) == IMOABC_OK) {
    }
    assert_int_equal(imoabc_search_result(&sa, &r), IMOABC_OK);
    assert_int_equal(imoabc_boa_front(&sa.u.boa, paths, 256, &count), IMOABC_OK);
    assert_int_equal(r.count, count);
    assert_true(count >= 2); /* over and under the block */
    for (i = 0; i < count; ++i) {
        assert_true(r.paths[i].obj.length == paths[i].obj.length);
        assert_true(r.paths[i].obj.safety == paths[i].obj.safety);
        assert_true(r.paths[i].obj.length <= r.nadir.length);
        assert_true(r.paths[i].obj.safety <= r.nadir.safety);
    }
    assert_true(fabs(r.ideal.length - 260.0) < 1e-9);
}

/* One rule for an unusable state, for every algorithm. */
static void test_unusable_state(void **state)
{
    imoabc_grid_t g = two_routes();
    int32_t a;
    (void)state;

    for (a = 0; a < IMOABC_ALGO_COUNT; ++a) {
        imoabc_search_config_t cfg;
        imoabc_result_t r;
        imoabc_progress_t p;
        size_t n;

        config(&cfg, (imoabc_algo_t)a);
        n = imoabc_search_size(&cfg, g.width, g.height);
        /* Zeroed. */
        memset(&sa, 0, sizeof sa);
        sa.algo = (imoabc_algo_t)a;
        assert_int_equal(imoabc_search_step(&sa), IMOABC_ERR_STATE);
        assert_int_equal(imoabc_search_result(&sa, &r), IMOABC_ERR_STATE);
        assert_int_equal(imoabc_search_progress(&sa, &p), IMOABC_ERR_STATE);
        /* A failed init after a good one. */
        assert_int_equal(imoabc_search_init(&sa, &cfg, &g, P(20, 130), P(280, 130), buf_a, n),
                         IMOABC_OK);
        assert_int_equal(imoabc_search_init(&sa, &cfg, &g, P(20, 130), P(280, 130), buf_a, n - 1),
                         IMOABC_ERR_NOMEM);
        assert_int_equal(imoabc_search_step(&sa), IMOABC_ERR_STATE);
        assert_int_equal(imoabc_search_result(&sa, &r), IMOABC_ERR_STATE);
        assert_int_equal(imoabc_search_progress(&sa, &p), IMOABC_ERR_STATE);
        /* A failed init on bad arguments drops the earlier run too. */
        assert_int_equal(imoabc_search_init(&sa, &cfg, &g, P(20, 130), P(280, 130), buf_a, n),
                         IMOABC_OK);
        assert_int_equal(imoabc_search_init(&sa, &cfg, &g, P(20, 130), P(280, 130), NULL, n),
                         IMOABC_ERR_INVAL);
        assert_int_equal(imoabc_search_step(&sa), IMOABC_ERR_STATE);
        /* NULL. */
        assert_int_equal(imoabc_search_init(NULL, &cfg, &g, P(20, 130), P(280, 130), buf_a, n),
                         IMOABC_ERR_INVAL);
        assert_int_equal(imoabc_search_init(&sa, &cfg, &g, P(20, 130), P(280, 130), buf_a, n),
                         IMOABC_OK);
        assert_int_equal(imoabc_search_result(&sa, NULL), IMOABC_ERR_INVAL);
        assert_int_equal(imoabc_search_progress(&sa, NULL), IMOABC_ERR_INVAL);
    }
    assert_int_equal(imoabc_search_step(NULL), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_search_result(NULL, NULL), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_search_progress(NULL, NULL), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_search_config_default(NULL, IMOABC_ALGO_ABC), IMOABC_ERR_INVAL);
    assert_true(imoabc_search_size(NULL, 10, 10) == 0);
}

static void test_names_and_bad_tags(void **state)
{
    imoabc_search_config_t cfg;
    (void)state;

    assert_string_equal(imoabc_algo_name(IMOABC_ALGO_ABC), "IMO-ABC");
    assert_string_equal(imoabc_algo_name(IMOABC_ALGO_NSGA2), "NSGA-II");
    assert_string_equal(imoabc_algo_name(IMOABC_ALGO_MOPSO), "MO-PSO");
    assert_string_equal(imoabc_algo_name(IMOABC_ALGO_BOA), "BOA*");
    assert_string_equal(imoabc_algo_name((imoabc_algo_t)7), "?");
    assert_int_equal(imoabc_search_config_default(&cfg, (imoabc_algo_t)7), IMOABC_ERR_INVAL);
    assert_true(imoabc_search_size(&cfg, 10, 10) == 0);
    sa.algo = (imoabc_algo_t)7;
    assert_int_equal(imoabc_search_step(&sa), IMOABC_ERR_INVAL);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_search_runs_as_the_algorithm_does),
        cmocka_unit_test(test_boa_result_is_its_front),
        cmocka_unit_test(test_unusable_state),
        cmocka_unit_test(test_names_and_bad_tags),
    };
    (void)corridor; /* the shared worlds this file does not use */
    (void)max_y;
    (void)min_y;
    return cmocka_run_group_tests(tests, NULL, NULL);
}
