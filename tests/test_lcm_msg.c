/*
 * test_lcm_msg.c - the LCM glue: structural payload checks (src/lcm/wire.c)
 * and message validation / conversion (src/lcm/convert.c), against
 * hand-worked cases.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>

#include "lcm/convert.h"
#include "lcm/wire.h"
#include "lcm/lcmtest.h"

#include "imoabc_planner_status_t.h"

/* A 3 x 2 map, bottom row first: [0 50 100 / -1 0 0]. */
static int8_t g_cells[6] = {0, 50, 100, -1, 0, 0};
static float g_layers[2] = {0.7f, 0.4f};

static void small_map(imoabc_occupancy_map_t *m)
{
    memset(m, 0, sizeof *m);
    m->utime = 5;
    m->map_id = 3;
    m->width = 3;
    m->height = 2;
    m->resolution = 10.0;
    m->origin_x = -5.0;
    m->origin_y = 2.0;
    m->num_cells = 6;
    m->cells = g_cells;
    m->num_layers = 0;
    m->layer_cost = g_layers;
    m->name = (char *)"small";
}

static unsigned char *encode_map(const imoabc_occupancy_map_t *m, int *len)
{
    unsigned char *b;
    *len = imoabc_occupancy_map_t_encoded_size(m);
    b = malloc((size_t)*len);
    assert_non_null(b);
    assert_int_equal(imoabc_occupancy_map_t_encode(b, 0, *len, m), *len);
    return b;
}

/* Big-endian int32 at offset off. */
static void put_i32(unsigned char *b, size_t off, int32_t v)
{
    uint32_t u = (uint32_t)v;
    b[off] = (unsigned char)(u >> 24);
    b[off + 1] = (unsigned char)(u >> 16);
    b[off + 2] = (unsigned char)(u >> 8);
    b[off + 3] = (unsigned char)u;
}

/* Offset of num_cells in an encoded map: hash 8, utime 8, map_id 8,
 * width 4, height 4, resolution 8, origin 16, unit_m 8. */
#define MAP_NUM_CELLS_OFF 64

static void test_wire_accepts_valid_and_every_prefix_fails(void **state)
{
    imoabc_occupancy_map_t m;
    int len, k;
    unsigned char *b;
    imoabc_error_t why;
    (void)state;

    small_map(&m);
    b = encode_map(&m, &len);
    assert_int_equal(imoabc_wire_check(IMOABC_WIRE_OCCUPANCY_MAP, b, (size_t)len, &why),
                     IMOABC_OK);
    assert_string_equal(why.reason, "");
    for (k = 0; k < len; k++) {
        assert_int_equal(imoabc_wire_check(IMOABC_WIRE_OCCUPANCY_MAP, b, (size_t)k, &why),
                         IMOABC_ERR_PARSE);
    }
    /* The same bytes are not another type (fingerprint). */
    assert_int_equal(imoabc_wire_check(IMOABC_WIRE_PLAN_REQUEST, b, (size_t)len, &why),
                     IMOABC_ERR_PARSE);
    assert_non_null(strstr(why.reason, "fingerprint"));
    free(b);
}

static void test_wire_rejects_bad_counts_and_strings(void **state)
{
    imoabc_occupancy_map_t m;
    int len;
    unsigned char *b, *c;
    imoabc_error_t why;
    (void)state;

    small_map(&m);
    b = encode_map(&m, &len);
    /* Negative count: the generated decoder would memcpy a wrapped size. */
    put_i32(b, MAP_NUM_CELLS_OFF, -5);
    assert_int_equal(imoabc_wire_check(IMOABC_WIRE_OCCUPANCY_MAP, b, (size_t)len, &why),
                     IMOABC_ERR_PARSE);
    assert_non_null(strstr(why.reason, "negative"));
    /* A count longer than the payload. */
    put_i32(b, MAP_NUM_CELLS_OFF, 1 << 30);
    assert_int_equal(imoabc_wire_check(IMOABC_WIRE_OCCUPANCY_MAP, b, (size_t)len, &why),
                     IMOABC_ERR_PARSE);
    put_i32(b, MAP_NUM_CELLS_OFF, 6);
    /* No cells at all: the six cell bytes cut out, num_cells 0. The decoder
     * would memcpy into the NULL that lcm_malloc(0) gives. */
    c = malloc((size_t)len);
    assert_non_null(c);
    memcpy(c, b, MAP_NUM_CELLS_OFF + 4);
    memcpy(c + MAP_NUM_CELLS_OFF + 4, b + MAP_NUM_CELLS_OFF + 4 + 6,
           (size_t)len - (MAP_NUM_CELLS_OFF + 4 + 6));
    put_i32(c, MAP_NUM_CELLS_OFF, 0);
    assert_int_equal(imoabc_wire_check(IMOABC_WIRE_OCCUPANCY_MAP, c, (size_t)len - 6, &why),
                     IMOABC_ERR_PARSE);
    assert_non_null(strstr(why.reason, "without cells"));
    free(c);
    /* The name is the last field: "small" = length 6 then 6 bytes. Drop its NUL. */
    b[len - 1] = 'x';
    assert_int_equal(imoabc_wire_check(IMOABC_WIRE_OCCUPANCY_MAP, b, (size_t)len, &why),
                     IMOABC_ERR_PARSE);
    assert_non_null(strstr(why.reason, "NUL"));
    b[len - 1] = 0;
    put_i32(b, (size_t)len - 10, 0); /* string length 0 */
    assert_int_equal(imoabc_wire_check(IMOABC_WIRE_OCCUPANCY_MAP, b, (size_t)len, &why),
                     IMOABC_ERR_PARSE);
    put_i32(b, (size_t)len - 10, 6);
    /* A trailing byte. */
    c = malloc((size_t)len + 1);
    assert_non_null(c);
    memcpy(c, b, (size_t)len);
    c[len] = 0;
    assert_int_equal(imoabc_wire_check(IMOABC_WIRE_OCCUPANCY_MAP, c, (size_t)len + 1, &why),
                     IMOABC_ERR_PARSE);
    assert_non_null(strstr(why.reason, "trailing"));
    assert_int_equal(imoabc_wire_check(IMOABC_WIRE_OCCUPANCY_MAP, b, (size_t)len, NULL),
                     IMOABC_OK);
    free(c);
    free(b);
}

static void test_wire_every_type_and_bad_args(void **state)
{
    imoabc_plan_request_t r;
    imoabc_robot_state_t s;
    imoabc_wheel_speeds_t w;
    imoabc_robot_command_t c;
    imoabc_error_t why;
    imoabc_planner_status_t st;
    imoabc_pareto_set_t ps;
    imoabc_pareto_path_t pp[2];
    double xs[3] = {0, 1, 2}, ys[3] = {0, 1, 0};
    unsigned char buf[1024];
    int n;
    (void)state;

    lt_request_default(&r, 1);
    n = imoabc_plan_request_t_encode(buf, 0, sizeof buf, &r);
    assert_int_equal(imoabc_wire_check(IMOABC_WIRE_PLAN_REQUEST, buf, (size_t)n, NULL),
                     IMOABC_OK);
    memset(&s, 0, sizeof s);
    n = imoabc_robot_state_t_encode(buf, 0, sizeof buf, &s);
    assert_int_equal(imoabc_wire_check(IMOABC_WIRE_ROBOT_STATE, buf, (size_t)n, NULL),
                     IMOABC_OK);
    assert_int_equal(imoabc_wire_check(IMOABC_WIRE_ROBOT_STATE, buf, (size_t)n - 1, NULL),
                     IMOABC_ERR_PARSE);
    /* The state's fixed part: hash 8, utime 8, x y theta v w w1 w2 8 each, collision 1. */
    assert_int_equal(n, 8 + 8 + 7 * 8 + 1);
    memset(&w, 0, sizeof w);
    n = imoabc_wheel_speeds_t_encode(buf, 0, sizeof buf, &w);
    assert_int_equal(imoabc_wire_check(IMOABC_WIRE_WHEEL_SPEEDS, buf, (size_t)n, NULL),
                     IMOABC_OK);
    lt_command_default(&c, IMOABC_ROBOT_COMMAND_T_CANCEL, 1, -1);
    n = imoabc_robot_command_t_encode(buf, 0, sizeof buf, &c);
    assert_int_equal(n, 8 + 8 + 8 + 1 + 8 + 8);
    assert_int_equal(imoabc_wire_check(IMOABC_WIRE_ROBOT_COMMAND, buf, (size_t)n, NULL),
                     IMOABC_OK);
    assert_int_equal(imoabc_wire_check(IMOABC_WIRE_ROBOT_COMMAND, buf, (size_t)n - 1, &why),
                     IMOABC_ERR_PARSE);
    assert_string_equal(why.reason, "imoabc.robot_command_t: truncated robot command (40 bytes)");
    assert_int_equal(imoabc_wire_check(IMOABC_WIRE_ROBOT_COMMAND, buf, (size_t)n + 1, &why),
                     IMOABC_ERR_PARSE);
    assert_non_null(strstr(why.reason, "trailing"));
    /* A wheel command is no robot command: the fingerprint tells. */
    assert_int_equal(imoabc_wire_check(IMOABC_WIRE_WHEEL_SPEEDS, buf, (size_t)n, &why),
                     IMOABC_ERR_PARSE);
    assert_non_null(strstr(why.reason, "fingerprint"));
    assert_string_equal(imoabc_wire_type_name(IMOABC_WIRE_ROBOT_COMMAND), "imoabc.robot_command_t");
    memset(&st, 0, sizeof st);
    st.channel = (char *)"X";
    st.reason = (char *)"";
    n = imoabc_planner_status_t_encode(buf, 0, sizeof buf, &st);
    assert_int_equal(imoabc_wire_check(IMOABC_WIRE_PLANNER_STATUS, buf, (size_t)n, NULL),
                     IMOABC_OK);
    memset(&ps, 0, sizeof ps);
    memset(pp, 0, sizeof pp);
    pp[0].num_points = 3;
    pp[0].x = xs;
    pp[0].y = ys;
    pp[1].num_points = 2;
    pp[1].x = xs;
    pp[1].y = ys;
    ps.num_paths = 2;
    ps.paths = pp;
    n = imoabc_pareto_set_t_encode(buf, 0, sizeof buf, &ps);
    assert_true(n > 0);
    assert_int_equal(imoabc_wire_check(IMOABC_WIRE_PARETO_SET, buf, (size_t)n, NULL),
                     IMOABC_OK);
    /* num_points of the first path (after hash 8, header 26, num_paths 4) negative. */
    put_i32(buf, 38, -1);
    assert_int_equal(imoabc_wire_check(IMOABC_WIRE_PARETO_SET, buf, (size_t)n, NULL),
                     IMOABC_ERR_PARSE);
    put_i32(buf, 34, -1); /* num_paths */
    assert_int_equal(imoabc_wire_check(IMOABC_WIRE_PARETO_SET, buf, (size_t)n, NULL),
                     IMOABC_ERR_PARSE);

    assert_int_equal(imoabc_wire_check(IMOABC_WIRE_PLAN_REQUEST, NULL, 4, NULL),
                     IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_wire_check(IMOABC_WIRE_COUNT, buf, 4, NULL), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_wire_check(IMOABC_WIRE_PLAN_REQUEST, NULL, 0, NULL),
                     IMOABC_ERR_PARSE);
    assert_string_equal(imoabc_wire_type_name(IMOABC_WIRE_PARETO_SET), "imoabc.pareto_set_t");
    assert_string_equal(imoabc_wire_type_name(IMOABC_WIRE_COUNT), "unknown type");
}

static void expect_map_code(const imoabc_occupancy_map_t *m, int64_t cap, int32_t code)
{
    imoabc_lcm_verdict_t v;
    imoabc_status_t s = imoabc_lcm_map_check(m, cap, &v);
    assert_int_equal(v.code, code);
    assert_int_equal(s, code == 0 ? IMOABC_OK : IMOABC_ERR_INVAL);
    if (code != 0) {
        assert_true(strlen(v.err.reason) > 0);
    }
}

static void test_map_check(void **state)
{
    imoabc_occupancy_map_t m;
    int8_t bad[6];
    float lay[IMOABC_MAX_INFLATION_LAYERS + 1];
    imoabc_lcm_verdict_t v;
    (void)state;

    small_map(&m);
    expect_map_code(&m, 6, IMOABC_PLANNER_STATUS_T_CODE_OK);
    expect_map_code(&m, 5, IMOABC_PLANNER_STATUS_T_CODE_SIZE); /* over capacity */
    m.width = 0;
    expect_map_code(&m, 6, IMOABC_PLANNER_STATUS_T_CODE_RANGE);
    small_map(&m);
    m.width = IMOABC_MAX_GRID_DIM + 1;
    m.height = 1;
    expect_map_code(&m, (int64_t)IMOABC_MAX_CELLS, IMOABC_PLANNER_STATUS_T_CODE_SIZE);
    small_map(&m);
    m.num_cells = 5;
    expect_map_code(&m, 6, IMOABC_PLANNER_STATUS_T_CODE_SIZE);
    small_map(&m);
    m.resolution = NAN;
    expect_map_code(&m, 6, IMOABC_PLANNER_STATUS_T_CODE_NOT_FINITE);
    m.resolution = 10.0;
    m.origin_y = INFINITY;
    expect_map_code(&m, 6, IMOABC_PLANNER_STATUS_T_CODE_NOT_FINITE);
    small_map(&m);
    m.resolution = -1.0;
    expect_map_code(&m, 6, IMOABC_PLANNER_STATUS_T_CODE_RANGE);
    /* unit_m: 0 (not said) or metres per map unit in [1e-9, 1e6]. */
    small_map(&m);
    m.unit_m = 1.0;
    expect_map_code(&m, 6, IMOABC_PLANNER_STATUS_T_CODE_OK);
    m.unit_m = 1e-9;
    expect_map_code(&m, 6, IMOABC_PLANNER_STATUS_T_CODE_OK);
    m.unit_m = NAN;
    expect_map_code(&m, 6, IMOABC_PLANNER_STATUS_T_CODE_NOT_FINITE);
    m.unit_m = -0.01;
    expect_map_code(&m, 6, IMOABC_PLANNER_STATUS_T_CODE_RANGE);
    m.unit_m = 0.5e-9;
    expect_map_code(&m, 6, IMOABC_PLANNER_STATUS_T_CODE_RANGE);
    m.unit_m = 2e6;
    expect_map_code(&m, 6, IMOABC_PLANNER_STATUS_T_CODE_RANGE);
    small_map(&m);
    memcpy(bad, g_cells, sizeof bad);
    bad[4] = 101;
    m.cells = bad;
    expect_map_code(&m, 6, IMOABC_PLANNER_STATUS_T_CODE_RANGE);
    bad[4] = -2;
    expect_map_code(&m, 6, IMOABC_PLANNER_STATUS_T_CODE_RANGE);
    small_map(&m);
    memset(lay, 0, sizeof lay);
    m.layer_cost = lay;
    m.num_layers = IMOABC_MAX_INFLATION_LAYERS + 1;
    expect_map_code(&m, 6, IMOABC_PLANNER_STATUS_T_CODE_SIZE);
    m.num_layers = -1;
    expect_map_code(&m, 6, IMOABC_PLANNER_STATUS_T_CODE_SIZE);
    m.num_layers = 2;
    lay[1] = NAN;
    expect_map_code(&m, 6, IMOABC_PLANNER_STATUS_T_CODE_NOT_FINITE);
    lay[1] = 1.5f;
    expect_map_code(&m, 6, IMOABC_PLANNER_STATUS_T_CODE_RANGE);
    /* inflation_radius: finite, >= 0, not with layers, at most 64 layers
     * (640 units at 10 a cell). */
    small_map(&m);
    m.inflation_radius = 640.0;
    expect_map_code(&m, 6, IMOABC_PLANNER_STATUS_T_CODE_OK);
    m.inflation_radius = 640.5;
    expect_map_code(&m, 6, IMOABC_PLANNER_STATUS_T_CODE_SIZE);
    m.inflation_radius = NAN;
    expect_map_code(&m, 6, IMOABC_PLANNER_STATUS_T_CODE_NOT_FINITE);
    m.inflation_radius = INFINITY;
    expect_map_code(&m, 6, IMOABC_PLANNER_STATUS_T_CODE_NOT_FINITE);
    m.inflation_radius = -1.0;
    expect_map_code(&m, 6, IMOABC_PLANNER_STATUS_T_CODE_RANGE);
    m.inflation_radius = 20.0;
    m.num_layers = 1;
    expect_map_code(&m, 6, IMOABC_PLANNER_STATUS_T_CODE_RANGE);
    small_map(&m);
    m.has_nadir = 2;
    expect_map_code(&m, 6, IMOABC_PLANNER_STATUS_T_CODE_RANGE);
    m.has_nadir = 1;
    m.nadir_length = NAN;
    expect_map_code(&m, 6, IMOABC_PLANNER_STATUS_T_CODE_NOT_FINITE);
    m.nadir_length = 100.0;
    m.nadir_safety = 0.0;
    expect_map_code(&m, 6, IMOABC_PLANNER_STATUS_T_CODE_RANGE);
    m.nadir_safety = 2.2e-310; /* positive, but no span to normalise by */
    expect_map_code(&m, 6, IMOABC_PLANNER_STATUS_T_CODE_RANGE);
    m.nadir_safety = 4.0;
    expect_map_code(&m, 6, IMOABC_PLANNER_STATUS_T_CODE_OK);
    assert_int_equal(imoabc_lcm_map_check(&m, 6, NULL), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_lcm_map_check(NULL, 6, &v), IMOABC_ERR_INVAL);
    assert_int_equal(v.code, IMOABC_PLANNER_STATUS_T_CODE_INTERNAL);
}

static void test_map_to_grid_hand_worked(void **state)
{
    imoabc_occupancy_map_t m;
    imoabc_grid_t g;
    size_t n = imoabc_grid_size(3, 2);
    void *buf = malloc(n);
    int8_t bad[6];
    (void)state;

    assert_non_null(buf);
    small_map(&m);
    assert_int_equal(imoabc_lcm_map_to_grid(&m, &g, buf, n), IMOABC_OK);
    assert_int_equal(g.width, 3);
    assert_int_equal(g.height, 2);
    assert_true(g.origin_x == -5.0 && g.origin_y == 2.0 && g.resolution == 10.0);
    /* index cy*3 + cx: (2,0) is 100 -> blocked, (0,1) is -1 -> blocked. */
    assert_int_equal(g.blocked[0], 0);
    assert_int_equal(g.blocked[1], 0);
    assert_int_equal(g.blocked[2], 1);
    assert_int_equal(g.blocked[3], 1);
    assert_int_equal(g.blocked[4], 0);
    assert_int_equal(g.blocked_count, 2);
    assert_float_equal(g.occupancy[1], 0.5f, 1e-6f);
    /* No layers: a free cell's cost is its occupancy; a blocked cell's 1. */
    assert_float_equal(g.cost[0], 0.0f, 1e-6f);
    assert_float_equal(g.cost[1], 0.5f, 1e-6f);
    assert_float_equal(g.cost[2], 1.0f, 1e-6f);
    /* One layer 0.7: cell (1,0) is next to both blocked cells: max(0.5, 0.7). */
    m.num_layers = 1;
    assert_int_equal(imoabc_lcm_map_to_grid(&m, &g, buf, n), IMOABC_OK);
    assert_float_equal(g.cost[1], 0.7f, 1e-6f);
    assert_float_equal(g.cost[5], 0.7f, 1e-6f);

    /* The layers in map units: 20 at 10 a cell is 2 layers, 0.55 and 0.1.
     * (1,0) is next to the blocked cells: max(0.5, 0.55); (0,0) too. */
    m.num_layers = 0;
    m.inflation_radius = 20.0;
    assert_int_equal(imoabc_lcm_map_to_grid(&m, &g, buf, n), IMOABC_OK);
    assert_float_equal(g.cost[0], 0.55f, 1e-6f);
    assert_float_equal(g.cost[1], 0.55f, 1e-6f);
    assert_float_equal(g.cost[5], 0.55f, 1e-6f);
    /* The receiver's own radius wins over the message's: 10 is 1 layer, 0.1. */
    assert_int_equal(imoabc_lcm_map_to_grid_inflated(&m, 0.0, 10.0, &g, buf, n), IMOABC_OK);
    assert_float_equal(g.cost[0], 0.1f, 1e-6f);
    assert_float_equal(g.cost[1], 0.5f, 1e-6f);
    /* Too many layers: refused before the grid is touched (it stays as is). */
    assert_int_equal(imoabc_lcm_map_to_grid_inflated(&m, 0.0, 650.0, &g, buf, n),
                     IMOABC_ERR_CAPACITY);
    assert_true(g.finalized == 1);
    assert_float_equal(g.cost[0], 0.1f, 1e-6f);
    assert_int_equal(imoabc_lcm_map_to_grid_inflated(&m, 0.0, NAN, &g, buf, n),
                     IMOABC_ERR_INVAL);
    m.inflation_radius = 0.0;
    m.num_layers = 1;

    assert_int_equal(imoabc_lcm_map_to_grid(&m, &g, buf, n - 1), IMOABC_ERR_NOMEM);
    m.num_layers = IMOABC_MAX_INFLATION_LAYERS + 1;
    assert_int_equal(imoabc_lcm_map_to_grid(&m, &g, buf, n), IMOABC_ERR_CAPACITY);
    small_map(&m);
    memcpy(bad, g_cells, sizeof bad);
    bad[5] = 120;
    m.cells = bad;
    assert_int_equal(imoabc_lcm_map_to_grid(&m, &g, buf, n), IMOABC_ERR_INVAL);
    m.num_cells = 5;
    assert_int_equal(imoabc_lcm_map_to_grid(&m, &g, buf, n), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_lcm_map_to_grid(NULL, &g, buf, n), IMOABC_ERR_INVAL);
    small_map(&m);
    m.resolution = 0.0; /* unchecked map: the grid refuses it */
    assert_int_equal(imoabc_lcm_map_to_grid(&m, &g, buf, n), IMOABC_ERR_INVAL);
    free(buf);
}

static void test_map_round_trip(void **state)
{
    lt_grid_t a;
    imoabc_occupancy_map_t m;
    imoabc_grid_t b;
    size_t n = 2500, i;
    int8_t *cells = malloc(n);
    float layers[IMOABC_MAX_INFLATION_LAYERS];
    void *buf = malloc(imoabc_grid_size(50, 50));
    (void)state;

    assert_non_null(cells);
    assert_non_null(buf);
    assert_int_equal(lt_grid_make(&a, 1), 0);
    assert_int_equal(imoabc_lcm_map_from_grid(&a.grid, &a.inf, 9, 4, "m", &m, cells, n - 1,
                                              layers),
                     IMOABC_ERR_CAPACITY);
    assert_int_equal(imoabc_lcm_map_from_grid(&a.grid, &a.inf, 9, 4, "m", &m, cells, n, layers),
                     IMOABC_OK);
    assert_int_equal(m.num_layers, 3);
    assert_float_equal(m.layer_cost[0], 0.7f, 1e-6f);
    /* The wall x in [200, 300] covers cells 20..29 exactly. */
    assert_int_equal(m.cells[25 * 50 + 20], 100);
    assert_int_equal(m.cells[25 * 50 + 19], 0);
    assert_int_equal(imoabc_lcm_map_to_grid(&m, &b, buf, imoabc_grid_size(50, 50)), IMOABC_OK);
    for (i = 0; i < n; i++) {
        assert_int_equal(b.blocked[i], a.grid.blocked[i]);
        assert_float_equal(b.cost[i], a.grid.cost[i], 1e-6f);
    }
    assert_int_equal(imoabc_lcm_map_from_grid(NULL, &a.inf, 0, 0, NULL, &m, cells, n, layers),
                     IMOABC_ERR_INVAL);
    lt_grid_free(&a);
    free(buf);
    free(cells);
}

static void expect_req_code(const imoabc_plan_request_t *r, int32_t code)
{
    imoabc_lcm_verdict_t v;
    imoabc_status_t s = imoabc_lcm_request_check(r, 500, &v);
    assert_int_equal(v.code, code);
    assert_int_equal(s, code == 0 ? IMOABC_OK : IMOABC_ERR_INVAL);
}

static void test_request_and_state_check(void **state)
{
    imoabc_plan_request_t r;
    imoabc_robot_state_t s;
    imoabc_lcm_verdict_t v;
    (void)state;

    lt_request_default(&r, 1);
    expect_req_code(&r, 0);
    r.goal_x = NAN;
    expect_req_code(&r, IMOABC_PLANNER_STATUS_T_CODE_NOT_FINITE);
    lt_request_default(&r, 1);
    r.start_theta = INFINITY;
    expect_req_code(&r, IMOABC_PLANNER_STATUS_T_CODE_NOT_FINITE);
    r.start_from_robot = 1; /* the start pose is then unused */
    expect_req_code(&r, 0);
    r.start_from_robot = 2;
    expect_req_code(&r, IMOABC_PLANNER_STATUS_T_CODE_RANGE);
    lt_request_default(&r, 1);
    r.follow = 5;
    expect_req_code(&r, IMOABC_PLANNER_STATUS_T_CODE_RANGE);
    r.follow = -1;
    expect_req_code(&r, IMOABC_PLANNER_STATUS_T_CODE_RANGE);
    r.follow = IMOABC_PLAN_REQUEST_T_FOLLOW_INDEX;
    r.follow_index = -1;
    expect_req_code(&r, IMOABC_PLANNER_STATUS_T_CODE_RANGE);
    lt_request_default(&r, 1);
    r.max_iterations = 501;
    expect_req_code(&r, IMOABC_PLANNER_STATUS_T_CODE_RANGE);
    r.max_iterations = 500;
    expect_req_code(&r, 0);
    r.max_iterations = -1;
    expect_req_code(&r, IMOABC_PLANNER_STATUS_T_CODE_RANGE);
    lt_request_default(&r, 1);
    r.deadline_ms = -1;
    expect_req_code(&r, IMOABC_PLANNER_STATUS_T_CODE_RANGE);
    r.deadline_ms = IMOABC_LCM_MAX_DEADLINE_MS + 1;
    expect_req_code(&r, IMOABC_PLANNER_STATUS_T_CODE_RANGE);
    assert_int_equal(imoabc_lcm_request_check(&r, 500, NULL), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_lcm_request_check(NULL, 500, &v), IMOABC_ERR_INVAL);

    memset(&s, 0, sizeof s);
    assert_int_equal(imoabc_lcm_state_check(&s, &v), IMOABC_OK);
    s.w = NAN;
    assert_int_equal(imoabc_lcm_state_check(&s, &v), IMOABC_ERR_INVAL);
    assert_int_equal(v.code, IMOABC_PLANNER_STATUS_T_CODE_NOT_FINITE);
    s.w = 0.0;
    s.w2 = INFINITY; /* the measured wheels are checked too */
    assert_int_equal(imoabc_lcm_state_check(&s, &v), IMOABC_ERR_INVAL);
    assert_int_equal(v.code, IMOABC_PLANNER_STATUS_T_CODE_NOT_FINITE);
    assert_string_equal(v.err.reason, "robot state's measured wheel speeds are not finite");
    s.w2 = -3.5;
    s.w1 = NAN;
    assert_int_equal(imoabc_lcm_state_check(&s, &v), IMOABC_ERR_INVAL);
    s.w1 = 12.0;
    assert_int_equal(imoabc_lcm_state_check(&s, &v), IMOABC_OK);
    s.collision = 3;
    assert_int_equal(imoabc_lcm_state_check(&s, &v), IMOABC_ERR_INVAL);
    assert_int_equal(v.code, IMOABC_PLANNER_STATUS_T_CODE_RANGE);
    assert_int_equal(imoabc_lcm_state_check(NULL, &v), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_lcm_state_check(&s, NULL), IMOABC_ERR_INVAL);
}

static void expect_cmd_code(const imoabc_robot_command_t *c, int32_t code, const char *why)
{
    imoabc_lcm_verdict_t v;
    imoabc_status_t s = imoabc_lcm_command_check(c, 60.0, &v);
    assert_int_equal(v.code, code);
    assert_int_equal(s, code == 0 ? IMOABC_OK : IMOABC_ERR_INVAL);
    if (why != NULL) {
        assert_string_equal(v.err.reason, why);
    }
}

/* Every rule of imoabc_lcm_command_check (convert.h), at a limit of 60
 * rad/s^2: a tenth is 6. */
static void test_command_check(void **state)
{
    imoabc_robot_command_t c;
    imoabc_lcm_verdict_t v;
    int8_t k;
    (void)state;

    for (k = IMOABC_ROBOT_COMMAND_T_CANCEL; k <= IMOABC_ROBOT_COMMAND_T_RELEASE; ++k) {
        lt_command_default(&c, k, 0, -1);
        expect_cmd_code(&c, 0, "");
        c.request_id = 9;
        expect_cmd_code(&c, 0, NULL);
    }
    lt_command_default(&c, 0, 1, -1);
    expect_cmd_code(&c, IMOABC_PLANNER_STATUS_T_CODE_RANGE,
                    "command 0 unknown: CANCEL 1, STOP 2, RESUME 3, ESTOP 4, RELEASE 5");
    c.command = 6;
    expect_cmd_code(&c, IMOABC_PLANNER_STATUS_T_CODE_RANGE, NULL);
    c.command = -4;
    expect_cmd_code(&c, IMOABC_PLANNER_STATUS_T_CODE_RANGE, NULL);
    lt_command_default(&c, IMOABC_ROBOT_COMMAND_T_STOP, -1, -1);
    expect_cmd_code(&c, IMOABC_PLANNER_STATUS_T_CODE_RANGE, "command_id -1: must be >= 0");
    lt_command_default(&c, IMOABC_ROBOT_COMMAND_T_RESUME, 1, -2);
    expect_cmd_code(&c, IMOABC_PLANNER_STATUS_T_CODE_RANGE,
                    "request_id -2: must be a request's id (>= 0), or -1 for whatever is in "
                    "force");
    lt_command_default(&c, IMOABC_ROBOT_COMMAND_T_CANCEL, 1, -1);
    c.max_wheel_decel = NAN;
    expect_cmd_code(&c, IMOABC_PLANNER_STATUS_T_CODE_NOT_FINITE, "max_wheel_decel is not finite");
    c.max_wheel_decel = -INFINITY;
    expect_cmd_code(&c, IMOABC_PLANNER_STATUS_T_CODE_NOT_FINITE, NULL);
    c.max_wheel_decel = -0.5;
    expect_cmd_code(&c, IMOABC_PLANNER_STATUS_T_CODE_RANGE,
                    "max_wheel_decel -0.5 rad/s^2: must be >= 0 (0 = the robot's limit, 60)");
    c.max_wheel_decel = 5.9;
    expect_cmd_code(&c, IMOABC_PLANNER_STATUS_T_CODE_RANGE,
                    "max_wheel_decel 5.9 rad/s^2 is below 6, a tenth of the robot's wheel "
                    "acceleration limit 60: a stop may take at most ten times its shortest "
                    "braking");
    c.max_wheel_decel = 6.0;
    expect_cmd_code(&c, 0, NULL);
    c.max_wheel_decel = 1e6; /* harder than the robot can: it brakes at its limit */
    expect_cmd_code(&c, 0, NULL);
    /* Only CANCEL and STOP brake; the others take any decel >= 0. */
    c.command = IMOABC_ROBOT_COMMAND_T_RELEASE;
    c.max_wheel_decel = 1.0;
    expect_cmd_code(&c, 0, NULL);
    /* An emergency stop is never refused for a detail. */
    lt_command_default(&c, IMOABC_ROBOT_COMMAND_T_ESTOP, -5, -9);
    c.max_wheel_decel = NAN;
    expect_cmd_code(&c, 0, "");
    assert_int_equal(imoabc_lcm_command_check(&c, 60.0, NULL), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_lcm_command_check(NULL, 60.0, &v), IMOABC_ERR_INVAL);
    assert_string_equal(imoabc_lcm_command_name(IMOABC_ROBOT_COMMAND_T_CANCEL), "CANCEL");
    assert_string_equal(imoabc_lcm_command_name(IMOABC_ROBOT_COMMAND_T_RELEASE), "RELEASE");
    assert_string_equal(imoabc_lcm_command_name(0), "unknown");
}

/* Three hand-made members: (10, 5) (12, 2) (20, 2). */
static void three_paths(imoabc_path_t p[3], imoabc_result_t *res)
{
    int i;
    memset(p, 0, 3 * sizeof *p);
    for (i = 0; i < 3; i++) {
        p[i].count = 2 + i;
        p[i].pt[0].x = 0.0;
        p[i].pt[0].y = 0.0;
        p[i].pt[1].x = 1.0 + i;
        p[i].pt[1].y = 2.0;
        p[i].pt[p[i].count - 1].x = 9.0;
        p[i].pt[p[i].count - 1].y = 9.0;
    }
    p[0].obj.length = 10.0;
    p[0].obj.safety = 5.0;
    p[1].obj.length = 12.0;
    p[1].obj.safety = 2.0;
    p[2].obj.length = 20.0;
    p[2].obj.safety = 2.0;
    memset(res, 0, sizeof *res);
    res->paths = p;
    res->count = 3;
    res->knee = 1;
    res->hypervolume = 0.5;
    res->iterations = 7;
    res->evaluations = 99;
    res->ideal.length = 9.0;
    res->nadir.length = 30.0;
    res->nadir.safety = 6.0;
}

static void test_pareto_fill_and_choose(void **state)
{
    imoabc_path_t p[3], back;
    imoabc_result_t res;
    imoabc_pareto_set_t out, *dec;
    imoabc_pareto_path_t pp[3];
    double xy[18];
    unsigned char buf[2048];
    int n, i;
    (void)state;

    three_paths(p, &res);
    memset(&out, 0, sizeof out);
    assert_int_equal(imoabc_lcm_pareto_fill(&res, &out, pp, 2, xy, 18), IMOABC_ERR_CAPACITY);
    assert_int_equal(imoabc_lcm_pareto_fill(&res, &out, pp, 3, xy, 17), IMOABC_ERR_CAPACITY);
    assert_int_equal(imoabc_lcm_pareto_fill(NULL, &out, pp, 3, xy, 18), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_lcm_pareto_fill(&res, &out, pp, 3, xy, 18), IMOABC_OK);
    assert_int_equal(out.num_paths, 3);
    assert_int_equal(out.knee_index, 1);
    assert_int_equal(out.paths[2].num_points, 4);
    assert_true(out.paths[2].x[3] == 9.0 && out.paths[1].y[1] == 2.0);
    assert_true(out.nadir_length == 30.0 && out.iterations == 7 && out.evaluations == 99);

    /* Through the wire and back. */
    n = imoabc_pareto_set_t_encode(buf, 0, sizeof buf, &out);
    assert_true(n > 0);
    dec = calloc(1, sizeof *dec);
    assert_non_null(dec);
    assert_int_equal(imoabc_pareto_set_t_decode(buf, 0, n, dec), n);
    for (i = 0; i < 3; i++) {
        assert_int_equal(imoabc_lcm_path_from_msg(&dec->paths[i], &back), IMOABC_OK);
        assert_int_equal(back.count, p[i].count);
        assert_true(back.pt[1].x == p[i].pt[1].x && back.obj.safety == p[i].obj.safety);
    }
    dec->paths[0].x[1] = NAN;
    assert_int_equal(imoabc_lcm_path_from_msg(&dec->paths[0], &back), IMOABC_ERR_INVAL);
    dec->paths[0].num_points = 1;
    assert_int_equal(imoabc_lcm_path_from_msg(&dec->paths[0], &back), IMOABC_ERR_INVAL);
    dec->paths[0].num_points = IMOABC_MAX_PATH_POINTS + 1;
    assert_int_equal(imoabc_lcm_path_from_msg(&dec->paths[0], &back), IMOABC_ERR_CAPACITY);
    dec->paths[0].num_points = 2;
    imoabc_pareto_set_t_decode_cleanup(dec);
    free(dec);

    assert_int_equal(imoabc_lcm_choose_path(&res, IMOABC_PLAN_REQUEST_T_FOLLOW_KNEE, 0), 1);
    assert_int_equal(imoabc_lcm_choose_path(&res, IMOABC_PLAN_REQUEST_T_FOLLOW_SHORTEST, 0), 0);
    /* Safety ties (12, 2) and (20, 2): the shorter wins. */
    assert_int_equal(imoabc_lcm_choose_path(&res, IMOABC_PLAN_REQUEST_T_FOLLOW_SAFEST, 0), 1);
    assert_int_equal(imoabc_lcm_choose_path(&res, IMOABC_PLAN_REQUEST_T_FOLLOW_INDEX, 2), 2);
    assert_int_equal(imoabc_lcm_choose_path(&res, IMOABC_PLAN_REQUEST_T_FOLLOW_INDEX, 50), 2);
    assert_int_equal(imoabc_lcm_choose_path(&res, IMOABC_PLAN_REQUEST_T_FOLLOW_NONE, 0), -1);
    res.count = 0;
    assert_int_equal(imoabc_lcm_choose_path(&res, IMOABC_PLAN_REQUEST_T_FOLLOW_KNEE, 0), -1);
}

/* Curves in a Pareto set: curve i gets curve i's samples (x, y, heading,
 * curvature, kept), through the wire and back; too small a buffer leaves
 * the set without curves; the wire check follows the curves. */
static void test_pareto_curves(void **state)
{
    imoabc_path_t p[3];
    imoabc_result_t res;
    imoabc_pareto_set_t out, *dec;
    imoabc_pareto_path_t pp[3];
    imoabc_pareto_curve_t pc[3];
    imoabc_curve_t c[3];
    imoabc_sample_t smp[3][4];
    double xy[18], buf[4 * 9];
    int8_t kept[9];
    unsigned char enc[4096];
    int n, i, k;
    (void)state;

    three_paths(p, &res);
    memset(&out, 0, sizeof out);
    memset(smp, 0, sizeof smp);
    assert_int_equal(imoabc_lcm_pareto_fill(&res, &out, pp, 3, xy, 18), IMOABC_OK);
    assert_int_equal(out.num_curves, 0); /* none unless given */
    for (i = 0; i < 3; i++) {
        assert_int_equal(imoabc_curve_init(&c[i], smp[i], 4), IMOABC_OK);
        c[i].count = 2 + (i == 2 ? 1 : 0); /* 2, 2, 3 samples: 7 in all */
        for (k = 0; k < c[i].count; k++) {
            smp[i][k].x = 10.0 * i + k;
            smp[i][k].y = -1.0 * k;
            smp[i][k].heading_rad = 0.25 * k;
            smp[i][k].curvature = k == 0 ? 0.1 : 0.0;
            smp[i][k].flags = k == 1 ? IMOABC_SAMPLE_KEPT : 0u;
        }
    }
    assert_int_equal(imoabc_lcm_pareto_curves(&out, c, pc, buf, 4 * 6, kept, 9),
                     IMOABC_ERR_CAPACITY);
    assert_int_equal(out.num_curves, 0);
    assert_int_equal(imoabc_lcm_pareto_curves(&out, c, pc, buf, 4 * 9, kept, 6),
                     IMOABC_ERR_CAPACITY);
    assert_int_equal(imoabc_lcm_pareto_curves(NULL, c, pc, buf, 4 * 9, kept, 9),
                     IMOABC_ERR_INVAL);
    c[1].count = 1;
    assert_int_equal(imoabc_lcm_pareto_curves(&out, c, pc, buf, 4 * 9, kept, 9),
                     IMOABC_ERR_INVAL);
    c[1].count = 2;
    assert_int_equal(imoabc_lcm_pareto_curves(&out, c, pc, buf, 4 * 9, kept, 9), IMOABC_OK);
    assert_int_equal(out.num_curves, 3);
    assert_int_equal(out.curves[2].num_samples, 3);

    n = imoabc_pareto_set_t_encode(enc, 0, sizeof enc, &out);
    assert_true(n > 0);
    assert_int_equal(imoabc_wire_check(IMOABC_WIRE_PARETO_SET, enc, (size_t)n, NULL),
                     IMOABC_OK);
    assert_int_equal(imoabc_wire_check(IMOABC_WIRE_PARETO_SET, enc, (size_t)n - 1, NULL),
                     IMOABC_ERR_PARSE);
    dec = calloc(1, sizeof *dec);
    assert_non_null(dec);
    assert_int_equal(imoabc_pareto_set_t_decode(enc, 0, n, dec), n);
    assert_int_equal(dec->num_curves, 3);
    for (i = 0; i < 3; i++) {
        const imoabc_pareto_curve_t *q = &dec->curves[i];
        assert_int_equal(q->num_samples, c[i].count);
        assert_int_equal(dec->paths[i].num_points, p[i].count); /* the polylines stay */
        for (k = 0; k < q->num_samples; k++) {
            assert_true(q->x[k] == smp[i][k].x && q->y[k] == smp[i][k].y);
            assert_true(q->heading[k] == smp[i][k].heading_rad);
            assert_true(q->curvature[k] == smp[i][k].curvature);
            assert_int_equal(q->kept[k], k == 1 ? 1 : 0);
        }
    }
    imoabc_pareto_set_t_decode_cleanup(dec);
    free(dec);
    /* The first curve's num_samples: the last curve is 4 + 3 * 33 bytes,
     * the one before 4 + 2 * 33, the first before them. */
    k = n - (4 + 3 * 33) - 2 * (4 + 2 * 33);
    put_i32(enc, (size_t)k, 100000);
    assert_int_equal(imoabc_wire_check(IMOABC_WIRE_PARETO_SET, enc, (size_t)n, NULL),
                     IMOABC_ERR_PARSE);
    put_i32(enc, (size_t)k, -1);
    assert_int_equal(imoabc_wire_check(IMOABC_WIRE_PARETO_SET, enc, (size_t)n, NULL),
                     IMOABC_ERR_PARSE);
    put_i32(enc, (size_t)k, 2);
    assert_int_equal(imoabc_wire_check(IMOABC_WIRE_PARETO_SET, enc, (size_t)n, NULL),
                     IMOABC_OK);
    put_i32(enc, (size_t)(k - 4), -1); /* num_curves */
    assert_int_equal(imoabc_wire_check(IMOABC_WIRE_PARETO_SET, enc, (size_t)n, NULL),
                     IMOABC_ERR_PARSE);
}

/* The id of a map follows what the planner reads of it: the same map
 * under another utime, name or map_id keeps its id; one cell, the
 * resolution, the origin, a layer or the nadir changed gives another. */
/* The parameters gate, each refusal by its code and its id in the reason. */
static void expect_params(const imoabc_planner_params_t *p, int32_t code)
{
    imoabc_lcm_verdict_t v;
    imoabc_status_t st = imoabc_lcm_params_check(p, &v);
    assert_int_equal(st, code == IMOABC_PLANNER_STATUS_T_CODE_OK ? IMOABC_OK : IMOABC_ERR_INVAL);
    assert_int_equal(v.code, code);
    if (code != IMOABC_PLANNER_STATUS_T_CODE_OK) {
        assert_non_null(strstr(v.err.reason, "params 3 refused: "));
    }
}

static void test_params_check(void **state)
{
    imoabc_planner_params_t p;
    (void)state;
    memset(&p, 0, sizeof p);
    p.params_id = 3;
    expect_params(&p, IMOABC_PLANNER_STATUS_T_CODE_RANGE); /* nothing to change */
    p.mode = IMOABC_PLANNER_PARAMS_T_MODE_IMPROVED;
    expect_params(&p, IMOABC_PLANNER_STATUS_T_CODE_OK);
    p.mode = IMOABC_PLANNER_PARAMS_T_MODE_PAPER + 1;
    expect_params(&p, IMOABC_PLANNER_STATUS_T_CODE_RANGE);
    p.mode = -1;
    expect_params(&p, IMOABC_PLANNER_STATUS_T_CODE_RANGE);
    p.mode = IMOABC_PLANNER_PARAMS_T_MODE_KEEP;
    p.has_deadline = 1;
    p.deadline_ms = 0;
    expect_params(&p, IMOABC_PLANNER_STATUS_T_CODE_OK);
    p.deadline_ms = 600000;
    expect_params(&p, IMOABC_PLANNER_STATUS_T_CODE_OK);
    p.deadline_ms = 600001;
    expect_params(&p, IMOABC_PLANNER_STATUS_T_CODE_RANGE);
    p.deadline_ms = -1;
    expect_params(&p, IMOABC_PLANNER_STATUS_T_CODE_RANGE);
    p.has_deadline = 2;
    p.deadline_ms = 10;
    expect_params(&p, IMOABC_PLANNER_STATUS_T_CODE_RANGE);
    p.has_deadline = 0;
    p.has_robot_radius = 1;
    p.robot_radius = -1.0; /* the robot's own */
    expect_params(&p, IMOABC_PLANNER_STATUS_T_CODE_OK);
    p.robot_radius = 2e9;
    expect_params(&p, IMOABC_PLANNER_STATUS_T_CODE_RANGE);
    p.robot_radius = NAN;
    expect_params(&p, IMOABC_PLANNER_STATUS_T_CODE_NOT_FINITE);
    /* Not finite is refused even in a field not set: no NaN gets through. */
    p.has_robot_radius = 0;
    p.has_inflation_radius = 1;
    p.inflation_radius = 30.0;
    expect_params(&p, IMOABC_PLANNER_STATUS_T_CODE_NOT_FINITE);
    p.robot_radius = 0.0;
    expect_params(&p, IMOABC_PLANNER_STATUS_T_CODE_OK);
    p.inflation_radius = -INFINITY;
    expect_params(&p, IMOABC_PLANNER_STATUS_T_CODE_NOT_FINITE);
}

/* The wire check of a parameters message: exact size, its fingerprint. */
static void test_params_wire(void **state)
{
    imoabc_planner_params_t p;
    imoabc_error_t err;
    unsigned char buf[128];
    int n;
    (void)state;
    memset(&p, 0, sizeof p);
    p.mode = 1;
    n = imoabc_planner_params_t_encode(buf, 0, (int)sizeof buf, &p);
    assert_int_equal(n, 8 + 8 + 8 + 1 + 4 + 1 + 8 + 1 + 8 + 1);
    assert_int_equal(imoabc_wire_check(IMOABC_WIRE_PLANNER_PARAMS, buf, (size_t)n, &err),
                     IMOABC_OK);
    assert_int_equal(imoabc_wire_check(IMOABC_WIRE_PLANNER_PARAMS, buf, (size_t)n - 1, &err),
                     IMOABC_ERR_PARSE);
    assert_int_equal(imoabc_wire_check(IMOABC_WIRE_PLAN_REQUEST, buf, (size_t)n, &err),
                     IMOABC_ERR_PARSE);
    buf[n] = 0;
    assert_int_equal(imoabc_wire_check(IMOABC_WIRE_PLANNER_PARAMS, buf, (size_t)n + 1, &err),
                     IMOABC_ERR_PARSE);
}

static void test_map_id_of(void **state)
{
    imoabc_occupancy_map_t a, b;
    int8_t cells[6];
    int64_t id;
    (void)state;
    small_map(&a);
    id = imoabc_lcm_map_id_of(&a);
    assert_true(id >= 0);
    small_map(&b);
    b.utime = 99;
    b.map_id = 7;
    b.name = (char *)"other";
    assert_true(imoabc_lcm_map_id_of(&b) == id);
    memcpy(cells, g_cells, sizeof cells);
    cells[4] = 1;
    b.cells = cells;
    assert_true(imoabc_lcm_map_id_of(&b) != id);
    small_map(&b);
    b.resolution = 5.0;
    assert_true(imoabc_lcm_map_id_of(&b) != id);
    small_map(&b);
    b.origin_y = 2.5;
    assert_true(imoabc_lcm_map_id_of(&b) != id);
    small_map(&b);
    b.num_layers = 1;
    assert_true(imoabc_lcm_map_id_of(&b) != id);
    small_map(&b);
    b.inflation_radius = 20.0;
    assert_true(imoabc_lcm_map_id_of(&b) != id);
    /* The same cells in metres are another world; unit_m 0 says nothing. */
    small_map(&b);
    b.unit_m = 1.0;
    assert_true(imoabc_lcm_map_id_of(&b) != id);
    b.unit_m = 0.01;
    assert_true(imoabc_lcm_map_id_of(&b) != id);
    small_map(&b);
    b.has_nadir = 1;
    b.nadir_length = 500.0;
    b.nadir_safety = 10.0;
    assert_true(imoabc_lcm_map_id_of(&b) != id);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_map_id_of),
        cmocka_unit_test(test_params_check),
        cmocka_unit_test(test_params_wire),
        cmocka_unit_test(test_wire_accepts_valid_and_every_prefix_fails),
        cmocka_unit_test(test_wire_rejects_bad_counts_and_strings),
        cmocka_unit_test(test_wire_every_type_and_bad_args),
        cmocka_unit_test(test_map_check),
        cmocka_unit_test(test_map_to_grid_hand_worked),
        cmocka_unit_test(test_map_round_trip),
        cmocka_unit_test(test_request_and_state_check),
        cmocka_unit_test(test_command_check),
        cmocka_unit_test(test_pareto_fill_and_choose),
        cmocka_unit_test(test_pareto_curves),
    };
    return cmocka_run_group_tests_name("lcm_msg", tests, NULL, NULL);
}
