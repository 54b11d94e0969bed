/* test_moving_obstacle.c - the scripted boxes of imoabc-sim
 * (apps/moving_obstacle.h) against hand-worked cases: every bad script,
 * the motion (still before T0, on the line at SPEED, still at the end),
 * the cells a box covers (edges on cell edges, clipped at the map, a box
 * inside one cell), and the map check. imoabc-sim --moving-obstacle with a
 * bad script is test_app_cli.c. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "../apps/moving_obstacle.h"

/* A 50 x 40 grid of 10-unit cells, origin (-5, 20): x in [-5, 495],
 * y in [20, 420]. */
static imoabc_grid_t g_grid;
static unsigned char *g_buf;

static int setup(void **state)
{
    size_t n = imoabc_grid_size(50, 40);

    (void)state;
    g_buf = malloc(n);
    assert_non_null(g_buf);
    assert_int_equal(imoabc_grid_init(&g_grid, 50, 40, 10.0, -5.0, 20.0, g_buf, n), IMOABC_OK);
    return 0;
}

static int teardown(void **state)
{
    (void)state;
    free(g_buf);
    return 0;
}

static void expect_bad(const char *spec, const char *needle)
{
    imoabc_moving_box_t b;
    char why[256];

    memset(&b, 0x5a, sizeof b);
    why[0] = '\0';
    assert_int_equal(imoabc_moving_box_parse(spec, &b, why, sizeof why), -1);
    if (strstr(why, needle) == NULL) {
        fail_msg("'%s': reason '%s' lacks '%s'", spec, why, needle);
    }
    /* untouched */
    {
        imoabc_moving_box_t u;
        memset(&u, 0x5a, sizeof u);
        assert_memory_equal(&b, &u, sizeof b);
    }
}

static void test_parse_good(void **state)
{
    imoabc_moving_box_t b;
    char why[256];

    (void)state;
    assert_int_equal(imoabc_moving_box_parse("100,250:130,250:20,40:5", &b, why, sizeof why), 0);
    assert_true(b.x0 == 100.0 && b.y0 == 250.0 && b.x1 == 130.0 && b.y1 == 250.0);
    assert_true(b.w == 20.0 && b.h == 40.0 && b.speed == 5.0 && b.t0 == 0.0);
    assert_int_equal(imoabc_moving_box_parse("-1.5,2e2:3,4:0.5,0.25:12.5:3.75", &b, why,
                                             sizeof why), 0);
    assert_true(b.x0 == -1.5 && b.y0 == 200.0 && b.x1 == 3.0 && b.y1 == 4.0);
    assert_true(b.w == 0.5 && b.h == 0.25 && b.speed == 12.5 && b.t0 == 3.75);
}

static void test_parse_bad(void **state)
{
    (void)state;
    expect_bad("", "1 field");
    expect_bad("1,2:3,4:5,6", "3 fields");
    expect_bad("1,2:3,4:5,6:7:8:9", "more than 5 fields");
    expect_bad("1:3,4:5,6:7", "X0,Y0");
    expect_bad("1,2,3:3,4:5,6:7", "X0,Y0");
    expect_bad("a,2:3,4:5,6:7", "X0,Y0");
    expect_bad("1,2:3,:5,6:7", "X1,Y1");
    expect_bad("1,2:3,4:5:7", "W,H");
    expect_bad("1,2:3,4:5,6:fast", "SPEED");
    expect_bad("1,2:3,4:5,6:7:soon", "T0");
    expect_bad("1,2:3,4:5,6:7:", "T0");
    expect_bad("nan,2:3,4:5,6:7", "X0,Y0");
    expect_bad("1,2:3,4:inf,6:7", "W,H");
    expect_bad("1,2:3,4:0,6:7", "must be > 0 map units");
    expect_bad("1,2:3,4:5,-6:7", "must be > 0 map units");
    expect_bad("1,2:3,4:5,6:0", "speed 0");
    expect_bad("1,2:3,4:5,6:-2", "speed -2");
    expect_bad("1,2:3,4:5,6:7:-1", "start time -1");
}

/* From (100, 250) to (130, 290): 50 units at 10 units/s from t = 2 s:
 * at the start until 2 s, then at 3.5 s (15 units on: (109, 262)), the end from
 * 7 s on. */
static void test_motion(void **state)
{
    imoabc_moving_box_t b;
    char why[128];
    double x, y;

    (void)state;
    assert_int_equal(imoabc_moving_box_parse("100,250:130,290:20,20:10:2", &b, why, sizeof why),
                     0);
    assert_true(fabs(imoabc_moving_box_end_s(&b) - 7.0) < 1e-12);
    imoabc_moving_box_at(&b, 0.0, &x, &y);
    assert_true(x == 100.0 && y == 250.0);
    imoabc_moving_box_at(&b, 2.0, &x, &y);
    assert_true(x == 100.0 && y == 250.0);
    imoabc_moving_box_at(&b, 3.5, &x, &y);
    assert_true(fabs(x - 109.0) < 1e-9 && fabs(y - 262.0) < 1e-9);
    imoabc_moving_box_at(&b, 7.0, &x, &y);
    assert_true(x == 130.0 && y == 290.0);
    imoabc_moving_box_at(&b, 1000.0, &x, &y);
    assert_true(x == 130.0 && y == 290.0);
    /* A box that does not move is where it is at any time. */
    assert_int_equal(imoabc_moving_box_parse("10,20:10,20:2,2:1:5", &b, why, sizeof why), 0);
    assert_true(imoabc_moving_box_end_s(&b) == 5.0);
    imoabc_moving_box_at(&b, 9.0, &x, &y);
    assert_true(x == 10.0 && y == 20.0);
}

static void expect_span(const char *spec, double x, double y, int cx0, int cy0, int cx1,
                        int cy1)
{
    imoabc_moving_box_t b;
    imoabc_cell_span_t s;
    char why[128];

    assert_int_equal(imoabc_moving_box_parse(spec, &b, why, sizeof why), 0);
    imoabc_moving_box_cells(&b, x, y, &g_grid, &s);
    if (s.cx0 != cx0 || s.cy0 != cy0 || s.cx1 != cx1 || s.cy1 != cy1) {
        fail_msg("%s at (%g, %g): cells (%d..%d, %d..%d), want (%d..%d, %d..%d)", spec, x, y,
                 (int)s.cx0, (int)s.cx1, (int)s.cy0, (int)s.cy1, cx0, cx1, cy0, cy1);
    }
}

/* Cells of the grid above: cell cx spans x in [-5 + 10 cx, 5 + 10 cx),
 * cell cy spans y in [20 + 10 cy, 30 + 10 cy). */
static void test_cells(void **state)
{
    (void)state;
    /* 20 x 20 centred on (100, 250): x [90, 110] -> cells 9 ([85, 95]) to
     * 11 ([105, 115]); y [240, 260] -> cells 22 ([240, 250]) and 23
     * ([250, 260]), its edges on cell edges: 21 and 24 not taken. */
    expect_span("0,0:0,0:20,20:1", 100.0, 250.0, 9, 22, 11, 23);
    /* Moved 5 in x: x [95, 115] on cell edges -> cells 10, 11 only. */
    expect_span("0,0:0,0:20,20:1", 105.0, 250.0, 10, 22, 11, 23);
    /* A hair past an edge takes the next cell: x [95.001, 115.001]. */
    expect_span("0,0:0,0:20,20:1", 105.001, 250.0, 10, 22, 12, 23);
    /* A box inside one cell: 2 x 2 at (0, 25) -> cell (0, 0). */
    expect_span("0,0:0,0:2,2:1", 0.0, 25.0, 0, 0, 0, 0);
    /* Clipped at the map: x [-25, 15] -> cells 0..1; y [400, 440] -> 38..39. */
    expect_span("0,0:0,0:40,40:1", -5.0, 420.0, 0, 38, 1, 39);
    /* Wholly outside: empty. */
    expect_span("0,0:0,0:10,10:1", -100.0, 250.0, 0, 0, -1, -1);
    expect_span("0,0:0,0:10,10:1", 250.0, 500.0, 0, 0, -1, -1);
}

static void test_check_map(void **state)
{
    imoabc_moving_box_t b;
    char why[256];

    (void)state;
    /* Touching the map's edges is inside: x [-5, 15], y [400, 420]. */
    assert_int_equal(imoabc_moving_box_parse("5,410:485,30:20,20:1", &b, why, sizeof why), 0);
    assert_int_equal(imoabc_moving_box_check(&b, &g_grid, why, sizeof why), 0);
    assert_int_equal(imoabc_moving_box_parse("4,410:485,30:20,20:1", &b, why, sizeof why), 0);
    assert_int_equal(imoabc_moving_box_check(&b, &g_grid, why, sizeof why), -1);
    assert_non_null(strstr(why, "its start, reaches beyond the map [-5, 495] x [20, 420]"));
    assert_int_equal(imoabc_moving_box_parse("5,410:485,29:20,20:1", &b, why, sizeof why), 0);
    assert_int_equal(imoabc_moving_box_check(&b, &g_grid, why, sizeof why), -1);
    assert_non_null(strstr(why, "its end"));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_parse_good),
        cmocka_unit_test(test_parse_bad),
        cmocka_unit_test(test_motion),
        cmocka_unit_test(test_cells),
        cmocka_unit_test(test_check_map),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}
