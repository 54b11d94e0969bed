/* test_progress.c - the step protocol the population planners share, worked
 * by hand: the gate, a failing initial step, the start of the search, three
 * search iterations and a failing one. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>

#include "core/progress.h"

#define MAX_IT 3

static unsigned char front_buf[1 << 20];

static void make_front(imoabc_front_t *f)
{
    imoabc_point_t s = {0.0, 0.0}, g = {10.0, 0.0};
    imoabc_objectives_t nadir = {20.0, 5.0};
    int32_t i;

    assert_true(imoabc_front_size(8, MAX_IT) <= sizeof front_buf);
    assert_int_equal(imoabc_front_init(f, 8, MAX_IT, s, g, &nadir, front_buf, sizeof front_buf),
                     IMOABC_OK);
    /* A mark that no Hv can be, to see which iterations were recorded. */
    for (i = 0; i <= MAX_IT; ++i) {
        f->hv_history[i] = -1.0;
    }
}

static void test_start_and_gate(void **state)
{
    imoabc_steps_t p;

    (void)state;
    imoabc_steps_start(&p);
    assert_int_equal(p.phase, IMOABC_PHASE_INIT);
    assert_int_equal(p.iteration, 0);
    assert_int_equal(imoabc_steps_gate(&p), IMOABC_OK);
    p.phase = IMOABC_PHASE_DONE;
    assert_int_equal(imoabc_steps_gate(&p), IMOABC_ERR_DONE);
}

static void test_init_failure_sticks(void **state)
{
    imoabc_steps_t p;

    (void)state;
    imoabc_steps_start(&p);
    assert_int_equal(imoabc_steps_init_done(&p, IMOABC_OK), IMOABC_OK);
    assert_int_equal(imoabc_steps_gate(&p), IMOABC_OK);
    assert_int_equal(imoabc_steps_init_done(&p, IMOABC_ERR_NO_PATH), IMOABC_ERR_NO_PATH);
    /* Every later step returns the first error, and does no work. */
    assert_int_equal(imoabc_steps_gate(&p), IMOABC_ERR_NO_PATH);
    assert_int_equal(imoabc_steps_gate(&p), IMOABC_ERR_NO_PATH);
    assert_int_equal(p.phase, IMOABC_PHASE_INIT);
}

static void test_iterations_count_record_and_end(void **state)
{
    imoabc_front_t f;
    imoabc_steps_t p;

    (void)state;
    make_front(&f);
    imoabc_steps_start(&p);
    imoabc_steps_search(&p, &f);
    assert_int_equal(p.phase, IMOABC_PHASE_SEARCH);
    assert_true(f.hv_history[0] >= 0.0); /* the initial population's Hv */
    assert_true(f.hv_history[1] < 0.0);
    assert_int_equal(imoabc_steps_iteration_done(&p, IMOABC_OK, &f, MAX_IT), IMOABC_OK);
    assert_int_equal(p.iteration, 1);
    assert_true(f.hv_history[1] >= 0.0);
    assert_true(f.hv_history[2] < 0.0);
    assert_int_equal(imoabc_steps_iteration_done(&p, IMOABC_OK, &f, MAX_IT), IMOABC_OK);
    /* The last iteration ends the search. */
    assert_int_equal(imoabc_steps_iteration_done(&p, IMOABC_OK, &f, MAX_IT),
                  IMOABC_ERR_DONE);
    assert_int_equal(p.iteration, MAX_IT);
    assert_int_equal(p.phase, IMOABC_PHASE_DONE);
    assert_true(f.hv_history[MAX_IT] >= 0.0);
    assert_int_equal(imoabc_steps_gate(&p), IMOABC_ERR_DONE);
}

static void test_iteration_failure_is_not_counted(void **state)
{
    imoabc_front_t f;
    imoabc_steps_t p;

    (void)state;
    make_front(&f);
    imoabc_steps_start(&p);
    imoabc_steps_search(&p, &f);
    assert_int_equal(imoabc_steps_iteration_done(&p, IMOABC_OK, &f, MAX_IT), IMOABC_OK);
    assert_int_equal(imoabc_steps_iteration_done(&p, IMOABC_ERR_COLLISION, &f, MAX_IT),
                  IMOABC_ERR_COLLISION);
    assert_int_equal(p.iteration, 1);
    assert_true(f.hv_history[2] < 0.0);
    assert_int_equal(p.phase, IMOABC_PHASE_SEARCH);
    assert_int_equal(imoabc_steps_gate(&p), IMOABC_ERR_COLLISION);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_start_and_gate),
        cmocka_unit_test(test_init_failure_sticks),
        cmocka_unit_test(test_iterations_count_record_and_end),
        cmocka_unit_test(test_iteration_failure_is_not_counted),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
