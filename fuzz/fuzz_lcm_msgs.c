/*
 * fuzz/fuzz_lcm_msgs.c - every LCM message type through the receivers'
 * first line of defence (src/lcm): the structural wire check, then the
 * generated decoder only on what passed (the decoders trust counts), then
 * the validation and conversion a receiver applies:
 *   occupancy_map_t   map_check, map_to_grid  (daemon, render)
 *   plan_request_t    request_check                     (daemon)
 *   pareto_set_t      path_from_msg per path            (render, goal tool)
 *   wheel_speeds_t    decode and the kinematic limit    (simulator)
 *   robot_state_t     state_check                       (daemon)
 *   planner_status_t  decode                            (goal tool)
 *   robot_command_t   command_check                     (daemon; the simulator
 *                     decodes it and acts on ESTOP and RELEASE alone)
 * A payload that passes the wire check must decode and re-encode to the
 * same bytes. The simulator's handler itself lives in apps/imoabc-sim.c and
 * is not reached here; its logic (finite check, scale to the limit) is.
 * Input: one type byte, then the payload.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "fuzz.h"
#include "imoabc/grid.h"
#include "imoabc/kinematics.h"
#include "lcm/convert.h"
#include "lcm/wire.h"

#include "imoabc_occupancy_map_t.h"
#include "imoabc_pareto_set_t.h"
#include "imoabc_plan_request_t.h"
#include "imoabc_planner_params_t.h"
#include "imoabc_planner_status_t.h"
#include "imoabc_robot_command_t.h"
#include "imoabc_robot_state_t.h"
#include "imoabc_wheel_speeds_t.h"

#define MAX_CELLS 16384

/* Re-encoding gives the same bytes. A string with a NUL inside its declared
 * length (LCM strings carry a length and a NUL) decodes to its first part,
 * so for types with strings the re-encoding may only be shorter. */
#define ROUNDTRIP(T, msg, data, size) ROUNDTRIP_(T, (msg), (data), (size), 0)
#define ROUNDTRIP_STR(T, msg, data, size) ROUNDTRIP_(T, (msg), (data), (size), 1)
#define ROUNDTRIP_(T, msg, data, size, has_str) \
    do { \
        int need_ = T##_encoded_size((msg)); \
        unsigned char *re_; \
        FUZZ_CHECK(need_ == (int)(size) || ((has_str) && need_ < (int)(size))); \
        if (need_ != (int)(size)) break; \
        re_ = malloc((size_t)need_ + 1); \
        if (re_ != NULL) { \
            FUZZ_CHECK(T##_encode(re_, 0, need_, (msg)) == need_); \
            FUZZ_CHECK(memcmp(re_, (data), (size)) == 0); \
            free(re_); \
        } \
    } while (0)

static void check_map(const uint8_t *p, size_t n)
{
    imoabc_occupancy_map_t m;
    imoabc_lcm_verdict_t v;
    imoabc_status_t s;
    FUZZ_CHECK(imoabc_occupancy_map_t_decode(p, 0, (int)n, &m) >= 0);
    ROUNDTRIP_STR(imoabc_occupancy_map_t, &m, p, n);
    s = imoabc_lcm_map_check(&m, MAX_CELLS, &v);
    FUZZ_CHECK(s == IMOABC_OK || s == IMOABC_ERR_INVAL);
    FUZZ_CHECK(memchr(v.err.reason, '\0', sizeof v.err.reason) != NULL);
    if (s == IMOABC_OK) {
        size_t cap = imoabc_grid_size(m.width, m.height);
        void *buf = malloc(cap);
        imoabc_grid_t g;
        FUZZ_CHECK(v.code == 0);
        if (buf != NULL) {
            s = imoabc_lcm_map_to_grid(&m, &g, buf, cap);
            FUZZ_CHECK(s == IMOABC_OK);
            FUZZ_CHECK(g.finalized && g.width == m.width && g.height == m.height);
            /* Too small a buffer is refused, not overrun. */
            FUZZ_CHECK(imoabc_lcm_map_to_grid(&m, &g, buf, cap - 1) != IMOABC_OK);
        }
        free(buf);
    } else {
        FUZZ_CHECK(v.code > 0);
    }
    imoabc_occupancy_map_t_decode_cleanup(&m);
}

static void check_set(const uint8_t *p, size_t n)
{
    imoabc_pareto_set_t m;
    int32_t i;
    FUZZ_CHECK(imoabc_pareto_set_t_decode(p, 0, (int)n, &m) >= 0);
    ROUNDTRIP(imoabc_pareto_set_t, &m, p, n);
    for (i = 0; i < m.num_paths; i++) {
        imoabc_path_t path;
        imoabc_status_t s = imoabc_lcm_path_from_msg(&m.paths[i], &path);
        FUZZ_CHECK(s == IMOABC_OK || s == IMOABC_ERR_INVAL || s == IMOABC_ERR_CAPACITY);
        if (s == IMOABC_OK) {
            FUZZ_CHECK(path.count >= 2 && path.count <= IMOABC_MAX_PATH_POINTS);
        }
    }
    imoabc_pareto_set_t_decode_cleanup(&m);
}

static void check_wheels(const uint8_t *p, size_t n)
{
    imoabc_wheel_speeds_t m;
    imoabc_robot_t robot;
    double w1, w2;
    int32_t limited;
    imoabc_status_t s;
    FUZZ_CHECK(imoabc_wheel_speeds_t_decode(p, 0, (int)n, &m) >= 0);
    ROUNDTRIP(imoabc_wheel_speeds_t, &m, p, n);
    imoabc_robot_default(&robot);
    s = imoabc_kinematics_limit(&robot, 0.0, 0.0, m.w1, m.w2, 0.05, &w1, &w2, &limited);
    if (isfinite(m.w1) && isfinite(m.w2)) {
        FUZZ_CHECK(s == IMOABC_OK);
        FUZZ_CHECK(fabs(w1) <= robot.max_wheel_speed_rad_s * (1.0 + 1e-12));
        FUZZ_CHECK(fabs(w2) <= robot.max_wheel_speed_rad_s * (1.0 + 1e-12));
    } else {
        FUZZ_CHECK(s == IMOABC_ERR_INVAL);
    }
    imoabc_wheel_speeds_t_decode_cleanup(&m);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    imoabc_wire_type_t t;
    imoabc_lcm_verdict_t v;
    imoabc_status_t s;
    imoabc_error_t err;
    const uint8_t *p = data + 1;
    size_t n;

    if (size < 1) return 0;
    t = (imoabc_wire_type_t)(data[0] % (IMOABC_WIRE_COUNT + 1)); /* one unknown type too */
    n = size - 1;
    s = imoabc_wire_check(t, p, n, &err);
    FUZZ_CHECK(s == IMOABC_OK || s == IMOABC_ERR_PARSE || s == IMOABC_ERR_INVAL);
    FUZZ_CHECK(memchr(err.reason, '\0', sizeof err.reason) != NULL);
    if (t == IMOABC_WIRE_COUNT) FUZZ_CHECK(s == IMOABC_ERR_INVAL);
    if (s != IMOABC_OK) return 0;
    switch (t) {
    case IMOABC_WIRE_OCCUPANCY_MAP: check_map(p, n); break;
    case IMOABC_WIRE_PARETO_SET: check_set(p, n); break;
    case IMOABC_WIRE_WHEEL_SPEEDS: check_wheels(p, n); break;
    case IMOABC_WIRE_PLAN_REQUEST: {
        imoabc_plan_request_t m;
        FUZZ_CHECK(imoabc_plan_request_t_decode(p, 0, (int)n, &m) >= 0);
        ROUNDTRIP(imoabc_plan_request_t, &m, p, n);
        s = imoabc_lcm_request_check(&m, 1000, &v);
        FUZZ_CHECK(s == IMOABC_OK || s == IMOABC_ERR_INVAL);
        if (s == IMOABC_OK) FUZZ_CHECK(isfinite(m.goal_x) && isfinite(m.goal_y));
        imoabc_plan_request_t_decode_cleanup(&m);
        break;
    }
    case IMOABC_WIRE_ROBOT_STATE: {
        imoabc_robot_state_t m;
        FUZZ_CHECK(imoabc_robot_state_t_decode(p, 0, (int)n, &m) >= 0);
        ROUNDTRIP(imoabc_robot_state_t, &m, p, n);
        s = imoabc_lcm_state_check(&m, &v);
        FUZZ_CHECK(s == IMOABC_OK || s == IMOABC_ERR_INVAL);
        if (s == IMOABC_OK) FUZZ_CHECK(isfinite(m.x) && isfinite(m.y) && isfinite(m.theta));
        if (s == IMOABC_OK) FUZZ_CHECK(isfinite(m.w1) && isfinite(m.w2));
        imoabc_robot_state_t_decode_cleanup(&m);
        break;
    }
    case IMOABC_WIRE_PLANNER_PARAMS: {
        imoabc_planner_params_t m;
        FUZZ_CHECK(imoabc_planner_params_t_decode(p, 0, (int)n, &m) >= 0);
        ROUNDTRIP(imoabc_planner_params_t, &m, p, n);
        s = imoabc_lcm_params_check(&m, &v);
        FUZZ_CHECK(s == IMOABC_OK || s == IMOABC_ERR_INVAL);
        if (s == IMOABC_OK) {
            FUZZ_CHECK(isfinite(m.robot_radius) && isfinite(m.inflation_radius));
            FUZZ_CHECK(m.deadline_ms >= 0 || !m.has_deadline);
        }
        imoabc_planner_params_t_decode_cleanup(&m);
        break;
    }
    case IMOABC_WIRE_ROBOT_COMMAND: {
        imoabc_robot_command_t m;
        FUZZ_CHECK(imoabc_robot_command_t_decode(p, 0, (int)n, &m) >= 0);
        ROUNDTRIP(imoabc_robot_command_t, &m, p, n);
        s = imoabc_lcm_command_check(&m, 60.0, &v);
        FUZZ_CHECK(s == IMOABC_OK || s == IMOABC_ERR_INVAL);
        FUZZ_CHECK(memchr(v.err.reason, '\0', sizeof v.err.reason) != NULL);
        /* An emergency stop is never refused; nothing else out of range passes. */
        if (m.command == IMOABC_ROBOT_COMMAND_T_ESTOP) FUZZ_CHECK(s == IMOABC_OK);
        if (s == IMOABC_OK && m.command != IMOABC_ROBOT_COMMAND_T_ESTOP) {
            FUZZ_CHECK(m.command >= IMOABC_ROBOT_COMMAND_T_CANCEL &&
                       m.command <= IMOABC_ROBOT_COMMAND_T_RELEASE);
            FUZZ_CHECK(m.command_id >= 0 && m.request_id >= -1);
            FUZZ_CHECK(isfinite(m.max_wheel_decel) && m.max_wheel_decel >= 0.0);
        }
        FUZZ_CHECK(s == IMOABC_OK ? v.code == 0 : v.code > 0);
        imoabc_robot_command_t_decode_cleanup(&m);
        break;
    }
    case IMOABC_WIRE_PLANNER_STATUS: {
        imoabc_planner_status_t m;
        FUZZ_CHECK(imoabc_planner_status_t_decode(p, 0, (int)n, &m) >= 0);
        ROUNDTRIP_STR(imoabc_planner_status_t, &m, p, n);
        imoabc_planner_status_t_decode_cleanup(&m);
        break;
    }
    default: break;
    }
    return 0;
}
