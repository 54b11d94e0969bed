/* wire.c - allocation-free structural walk of LCM payloads (see wire.h). */
#include "lcm/wire.h"

#include <stdio.h>
#include <string.h>

#include "imoabc_occupancy_map_t.h"
#include "imoabc_pareto_set_t.h"
#include "imoabc_plan_request_t.h"
#include "imoabc_planner_params_t.h"
#include "imoabc_planner_status_t.h"
#include "imoabc_robot_command_t.h"
#include "imoabc_robot_state_t.h"
#include "imoabc_wheel_speeds_t.h"

/* A read cursor. The first failure sticks: later reads do nothing, so a
 * walk reads straight through and the caller checks ok once at the end. */
typedef struct {
    const uint8_t *p;
    size_t len;
    size_t pos;
    int ok;
    const char *why;
} cursor_t;

static void fail(cursor_t *c, const char *why)
{
    if (c->ok) {
        c->ok = 0;
        c->why = why;
    }
}

static void skip(cursor_t *c, size_t n, const char *what)
{
    if (!c->ok) {
        return;
    }
    if (n > c->len - c->pos) {
        fail(c, what);
        return;
    }
    c->pos += n;
}

static uint64_t read_u64(cursor_t *c)
{
    uint64_t v = 0;
    size_t i;
    if (!c->ok || c->len - c->pos < 8) {
        fail(c, "truncated");
        return 0;
    }
    for (i = 0; i < 8; i++) { /* big-endian, as LCM encodes */
        v = (v << 8) | c->p[c->pos + i];
    }
    c->pos += 8;
    return v;
}

static int32_t read_i32(cursor_t *c)
{
    uint32_t v = 0;
    size_t i;
    if (!c->ok || c->len - c->pos < 4) {
        fail(c, "truncated");
        return 0;
    }
    for (i = 0; i < 4; i++) {
        v = (v << 8) | c->p[c->pos + i];
    }
    c->pos += 4;
    /* Two's complement reinterpretation without implementation-defined casts. */
    if (v > 0x7fffffffu) {
        return -(int32_t)(0xffffffffu - v) - 1;
    }
    return (int32_t)v;
}

/* A count field, then count elements of elem_size bytes each. */
static int32_t read_array(cursor_t *c, size_t elem_size, const char *what)
{
    int32_t n = read_i32(c);
    if (!c->ok) {
        return 0;
    }
    if (n < 0) {
        fail(c, what);
        return 0;
    }
    if ((size_t)n > (c->len - c->pos) / elem_size) {
        fail(c, "array longer than the payload");
        return 0;
    }
    c->pos += (size_t)n * elem_size;
    return n;
}

/* LCM string: int32 length including the NUL, then the bytes. */
static void read_string(cursor_t *c)
{
    int32_t n = read_i32(c);
    if (!c->ok) {
        return;
    }
    if (n < 1 || (size_t)n > c->len - c->pos) {
        fail(c, "bad string length");
        return;
    }
    if (c->p[c->pos + (size_t)n - 1] != 0) {
        fail(c, "string not NUL-terminated");
        return;
    }
    c->pos += (size_t)n;
}

static void check_hash(cursor_t *c, int64_t expect)
{
    uint64_t h = read_u64(c);
    if (c->ok && h != (uint64_t)expect) {
        fail(c, "fingerprint of another type");
    }
}

static void walk_map(cursor_t *c)
{
    check_hash(c, __imoabc_occupancy_map_t_get_hash());
    skip(c, 8 + 8 + 4 + 4 + 8 + 8 + 8 + 8, "truncated header"); /* utime .. unit_m */
    /* A map has at least one cell; and the generated decoder copies the
     * cell bytes with memcpy into what lcm_malloc(0) returns, NULL, which
     * is undefined behaviour even for 0 bytes. */
    if (read_array(c, 1, "negative num_cells") == 0 && c->ok) {
        fail(c, "a map without cells");
    }
    (void)read_array(c, 4, "negative num_layers");
    skip(c, 8, "truncated inflation_radius");
    skip(c, 1 + 8 + 8, "truncated nadir");
    read_string(c);
}

static void walk_request(cursor_t *c)
{
    check_hash(c, __imoabc_plan_request_t_get_hash());
    /* utime, request_id, start_from_robot, start x y theta, goal x y,
     * has_goal_theta, goal_theta, max_iterations, deadline_ms, seed, follow,
     * follow_index */
    skip(c, 8 + 8 + 1 + 8 * 3 + 8 * 2 + 1 + 8 + 4 + 4 + 8 + 1 + 4, "truncated request");
}

static void walk_pareto(cursor_t *c)
{
    int32_t n, i;
    check_hash(c, __imoabc_pareto_set_t_get_hash());
    skip(c, 8 + 8 + 8 + 1 + 1, "truncated header");
    n = read_i32(c);
    if (c->ok && n < 0) {
        fail(c, "negative num_paths");
    }
    /* Each path needs at least 4 + 16 bytes: a count bounds the loop. */
    if (c->ok && (size_t)n > (c->len - c->pos) / 20) {
        fail(c, "num_paths longer than the payload");
    }
    for (i = 0; c->ok && i < n; i++) {
        int32_t m = read_i32(c);
        if (c->ok && (m < 0 || (size_t)m > (c->len - c->pos) / 16)) {
            fail(c, "bad num_points");
        }
        skip(c, (size_t)m * 16 + 16, "truncated path");
    }
    skip(c, 4 + 4 + 8 * 5 + 4 + 8 + 8, "truncated trailer");
    /* The curves: each a count, then x, y, heading, curvature (doubles) and
     * kept (int8) per sample; each needs at least its 4-byte count. */
    n = read_i32(c);
    if (c->ok && (n < 0 || (size_t)n > (c->len - c->pos) / 4)) {
        fail(c, "bad num_curves");
    }
    for (i = 0; c->ok && i < n; i++) {
        (void)read_array(c, 4 * 8 + 1, "bad num_samples");
    }
}

static void walk_wheels(cursor_t *c)
{
    check_hash(c, __imoabc_wheel_speeds_t_get_hash());
    skip(c, 8 + 8 + 8 + 8, "truncated wheel speeds");
}

static void walk_state(cursor_t *c)
{
    check_hash(c, __imoabc_robot_state_t_get_hash());
    /* utime, x, y, theta, v, w, w1, w2, collision */
    skip(c, 8 + 8 * 7 + 1, "truncated robot state");
}

static void walk_status(cursor_t *c)
{
    check_hash(c, __imoabc_planner_status_t_get_hash());
    skip(c, 8 + 1 + 1 + 4, "truncated status");
    read_string(c);
    read_string(c);
    /* request_id, map_id, iterations, num_paths, distance_to_goal,
     * messages_handled, messages_rejected, command_id */
    skip(c, 8 + 8 + 4 + 4 + 8 + 8 + 8 + 8, "truncated status");
}

static void walk_command(cursor_t *c)
{
    check_hash(c, __imoabc_robot_command_t_get_hash());
    /* utime, command_id, command, request_id, max_wheel_decel */
    skip(c, 8 + 8 + 1 + 8 + 8, "truncated robot command");
}

static void walk_params(cursor_t *c)
{
    check_hash(c, __imoabc_planner_params_t_get_hash());
    /* utime, params_id, has_deadline, deadline_ms, has_robot_radius,
     * robot_radius, has_inflation_radius, inflation_radius, mode */
    skip(c, 8 + 8 + 1 + 4 + 1 + 8 + 1 + 8 + 1, "truncated parameters");
}

imoabc_status_t imoabc_wire_check(imoabc_wire_type_t type, const void *data, size_t len,
                                  imoabc_error_t *err)
{
    cursor_t c;
    imoabc_error_reset(err, NULL);
    if ((data == NULL && len > 0) || (int)type < 0 || type >= IMOABC_WIRE_COUNT) {
        return IMOABC_ERR_INVAL;
    }
    c.p = (const uint8_t *)data;
    c.len = len;
    c.pos = 0;
    c.ok = 1;
    c.why = "";
    switch (type) {
    case IMOABC_WIRE_OCCUPANCY_MAP: walk_map(&c); break;
    case IMOABC_WIRE_PLAN_REQUEST: walk_request(&c); break;
    case IMOABC_WIRE_PARETO_SET: walk_pareto(&c); break;
    case IMOABC_WIRE_WHEEL_SPEEDS: walk_wheels(&c); break;
    case IMOABC_WIRE_ROBOT_STATE: walk_state(&c); break;
    case IMOABC_WIRE_PLANNER_STATUS: walk_status(&c); break;
    case IMOABC_WIRE_PLANNER_PARAMS: walk_params(&c); break;
    case IMOABC_WIRE_ROBOT_COMMAND: walk_command(&c); break;
    case IMOABC_WIRE_COUNT: return IMOABC_ERR_INVAL;
    }
    if (c.ok && c.pos != c.len) {
        fail(&c, "trailing bytes");
    }
    if (!c.ok) {
        return imoabc_error_fail(err, IMOABC_ERR_PARSE, NULL, 0, "%s: %s (%zu bytes)",
                                 imoabc_wire_type_name(type), c.why, len);
    }
    return IMOABC_OK;
}

const char *imoabc_wire_type_name(imoabc_wire_type_t type)
{
    switch (type) {
    case IMOABC_WIRE_OCCUPANCY_MAP: return "imoabc.occupancy_map_t";
    case IMOABC_WIRE_PLAN_REQUEST: return "imoabc.plan_request_t";
    case IMOABC_WIRE_PARETO_SET: return "imoabc.pareto_set_t";
    case IMOABC_WIRE_WHEEL_SPEEDS: return "imoabc.wheel_speeds_t";
    case IMOABC_WIRE_ROBOT_STATE: return "imoabc.robot_state_t";
    case IMOABC_WIRE_PLANNER_STATUS: return "imoabc.planner_status_t";
    case IMOABC_WIRE_PLANNER_PARAMS: return "imoabc.planner_params_t";
    case IMOABC_WIRE_ROBOT_COMMAND: return "imoabc.robot_command_t";
    case IMOABC_WIRE_COUNT: break;
    }
    return "unknown type";
}
