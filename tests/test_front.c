/* test_front.c - the front the three population planners share: every way
 * in counts its evaluations and offers what is feasible, worked by hand on
 * a 10 x 10 grid of unit cells with one obstacle cell, (5, 5), and the
 * paper's layers 0.7, 0.4, 0.1 around it. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>

#include "imoabc/front.h"
#include "imoabc/grid.h"
#include "imoabc/path.h"
#include "support/point.h"

static unsigned char grid_buf[1 << 16];
static unsigned char front_buf[1 << 20];

/* Layer 3 (Chebyshev distance 3) holds 0.1, kept as a multiple of 2^-20. */
#define LAYER3 (104858.0 / 1048576.0)

static void make(imoabc_grid_t *g, imoabc_front_t *f)
{
    imoabc_inflation_t inf;
    imoabc_objectives_t nadir = {40.0, 10.0};

    assert_int_equal(imoabc_grid_init(g, 10, 10, 1.0, 0.0, 0.0, grid_buf, sizeof grid_buf),
                     IMOABC_OK);
    assert_int_equal(imoabc_grid_set_cell(g, 5, 5, 1.0f, 1), IMOABC_OK);
    imoabc_inflation_default(&inf);
    assert_int_equal(imoabc_grid_finalize(g, &inf), IMOABC_OK);
    assert_true(imoabc_front_size(8, 4) <= sizeof front_buf);
    assert_int_equal(imoabc_front_init(f, 8, 4, P(0.5, 0.5), P(9.5, 0.5), &nadir, front_buf,
                                       sizeof front_buf),
                     IMOABC_OK);
}

static imoabc_path_t line(double y)
{
    imoabc_path_t p;

    p.count = 2;
    p.pt[0] = P(0.5, y);
    p.pt[1] = P(9.5, y);
    p.obj.length = -1.0;
    p.obj.safety = -1.0;
    return p;
}

/* Row y = 2.5 crosses cells x = 0..9 of row 2; cells 2..8 are at Chebyshev
 * distance 3 from (5, 5), so its safety is 7 x 0.1 and its length 9. Row
 * 0.5 is at distance 5: safety 0, and it dominates row 2.5. */
static void test_every_way_in_counts(void **state)
{
    static imoabc_seg_summary_t sums[IMOABC_MAX_PATH_POINTS];
    imoabc_grid_t g;
    imoabc_front_t f;
    imoabc_path_t near = line(2.5), far = line(0.5), summed, wall;
    (void)state;
    make(&g, &f);

    assert_int_equal(imoabc_front_evaluate(&f, &g, &near, NULL), IMOABC_OK);
    assert_true(near.obj.length == 9.0);
    assert_true(fabs(near.obj.safety - 7.0 * LAYER3) < 1e-12);
    assert_int_equal(f.evaluations, 1);
    assert_int_equal(f.archive.count, 1);

    /* From summaries: the objectives are summed from them, not taken from
     * the path, and it is counted like a traced evaluation. */
    assert_int_equal(imoabc_path_evaluate_summed(&g, &far, NULL, sums), IMOABC_OK);
    summed = line(0.5);
    assert_int_equal(imoabc_front_offer_summed(&f, &summed, sums), IMOABC_OK);
    assert_true(summed.obj.length == 9.0 && summed.obj.safety == 0.0);
    assert_int_equal(f.evaluations, 2);
    assert_int_equal(f.archive.count, 1); /* it dominates row 2.5 */
    assert_true(f.archive.slots[0].obj.safety == 0.0);

    /* A dominated candidate is counted and not kept. */
    near = line(2.5);
    assert_int_equal(imoabc_front_evaluate(&f, &g, &near, NULL), IMOABC_OK);
    assert_int_equal(f.evaluations, 3);
    assert_int_equal(f.archive.count, 1);

    /* Through the obstacle: counted, reported, and the archive keeps what
     * it had. */
    wall = line(5.5);
    assert_int_equal(imoabc_front_evaluate(&f, &g, &wall, NULL), IMOABC_ERR_COLLISION);
    assert_int_equal(f.evaluations, 4);
    assert_int_equal(f.archive.count, 1);

    /* A re-offer of a path already counted is not counted again. */
    assert_int_equal(imoabc_front_offer(&f, &summed), IMOABC_OK);
    assert_int_equal(f.evaluations, 4);
    assert_int_equal(f.archive.count, 1);
}

/* Which point a refused task is about, against imoabc_task_check's own
 * status: off the map (x 12) and inside the obstacle cell (5, 5), each as
 * start and as goal. */
static void test_point_at_fault(void **state)
{
    imoabc_grid_t g;
    imoabc_front_t f;
    const imoabc_point_t free_pt = P(0.5, 0.5), off = P(12.0, 0.5), in = P(5.5, 5.5);
    (void)state;
    make(&g, &f);
    assert_int_equal(imoabc_task_check(&g, off, free_pt, NULL), IMOABC_ERR_OUTSIDE);
    assert_int_equal(imoabc_task_start_at_fault(&g, off, IMOABC_ERR_OUTSIDE), 1);
    assert_int_equal(imoabc_task_check(&g, free_pt, off, NULL), IMOABC_ERR_OUTSIDE);
    assert_int_equal(imoabc_task_start_at_fault(&g, free_pt, IMOABC_ERR_OUTSIDE), 0);
    assert_int_equal(imoabc_task_check(&g, in, free_pt, NULL), IMOABC_ERR_BLOCKED);
    assert_int_equal(imoabc_task_start_at_fault(&g, in, IMOABC_ERR_BLOCKED), 1);
    assert_int_equal(imoabc_task_check(&g, free_pt, in, NULL), IMOABC_ERR_BLOCKED);
    assert_int_equal(imoabc_task_start_at_fault(&g, free_pt, IMOABC_ERR_BLOCKED), 0);
}

/* A front's ideal is |ST|: a start or goal that is not finite, or whose
 * distance overflows, is INVAL as status.h says of NaN arguments; the
 * other bad arguments keep their own codes. */
static void test_init_errors(void **state)
{
    imoabc_front_t f;
    imoabc_objectives_t nadir = {40.0, 10.0};
    size_t n = imoabc_front_size(8, 4);
    (void)state;
    assert_int_equal(imoabc_front_init(&f, 8, 4, P(NAN, 0.5), P(9.5, 0.5), &nadir, front_buf, n),
                     IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_front_init(&f, 8, 4, P(0.5, 0.5), P(9.5, INFINITY), &nadir,
                                       front_buf, n),
                     IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_front_init(&f, 8, 4, P(-1e308, 0.0), P(1e308, 0.0), &nadir,
                                       front_buf, n),
                     IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_front_init(&f, 1, 4, P(0.5, 0.5), P(9.5, 0.5), &nadir, front_buf, n),
                     IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_front_init(&f, IMOABC_MAX_ARCHIVE + 1, 4, P(0.5, 0.5), P(9.5, 0.5),
                                       &nadir, front_buf, sizeof front_buf),
                     IMOABC_ERR_CAPACITY);
    assert_int_equal(imoabc_front_init(&f, 8, 4, P(0.5, 0.5), P(9.5, 0.5), &nadir, front_buf,
                                       n - 1),
                     IMOABC_ERR_NOMEM);
    assert_int_equal(imoabc_front_init(&f, 8, 4, P(0.5, 0.5), P(9.5, 0.5), &nadir, front_buf, n),
                     IMOABC_OK);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_every_way_in_counts),
        cmocka_unit_test(test_point_at_fault),
        cmocka_unit_test(test_init_errors),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
