/*
 * fuzz/seeds.c - writes the LCM seed inputs of fuzz/corpus/lcm_msgs and
 * fuzz/corpus/plannerd (make fuzz-seeds). Valid encodings are hard to reach
 * by mutation (every message starts with an 8-byte fingerprint), so each
 * corpus starts from well-formed messages of every type, and for the daemon
 * from whole conversations: a map, then requests, robot states and
 * commands.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "lcm/lcmtest.h"
#include "lcm/wire.h"

#include "imoabc_pareto_set_t.h"
#include "imoabc_planner_params_t.h"
#include "imoabc_planner_status_t.h"
#include "imoabc_wheel_speeds_t.h"

static int put(const char *dir, const char *name, const void *a, size_t na)
{
    char path[512];
    FILE *f;
    snprintf(path, sizeof path, "%s/%s", dir, name);
    f = fopen(path, "wb");
    if (f == NULL || fwrite(a, 1, na, f) != na) {
        fprintf(stderr, "seeds: cannot write %s\n", path);
        if (f != NULL) fclose(f);
        return -1;
    }
    return fclose(f);
}

/* A message for fuzz_lcm_msgs: type byte + payload. */
static int put_msg(const char *dir, const char *name, int type, const void *p, int n)
{
    unsigned char *b = malloc((size_t)n + 1);
    int rc;
    if (b == NULL) return -1;
    b[0] = (unsigned char)type;
    memcpy(b + 1, p, (size_t)n);
    rc = put(dir, name, b, (size_t)n + 1);
    free(b);
    return rc;
}

/* A record for fuzz_plannerd: channel byte, 2-byte length, payload. */
static size_t rec(unsigned char *out, size_t at, int ch, const void *p, int n)
{
    out[at] = (unsigned char)ch;
    out[at + 1] = (unsigned char)(n & 0xff);
    out[at + 2] = (unsigned char)((n >> 8) & 0xff);
    memcpy(out + at + 3, p, (size_t)n);
    return at + 3 + (size_t)n;
}

int main(int argc, char **argv)
{
    const char *dm = argc > 2 ? argv[1] : "fuzz/corpus/lcm_msgs";
    const char *dp = argc > 2 ? argv[2] : "fuzz/corpus/plannerd";
    lt_grid_t g0, g1;
    imoabc_plan_request_t r;
    imoabc_robot_state_t s;
    imoabc_wheel_speeds_t w;
    imoabc_planner_status_t st;
    imoabc_planner_params_t par;
    imoabc_pareto_set_t set;
    imoabc_pareto_path_t pp;
    imoabc_robot_command_t cm;
    void *cmd[5];
    int lc[5], k;
    double xs[3] = {20, 250, 480}, ys[3] = {250, 450, 250};
    void *map0, *map1, *req, *req2, *state;
    int lm0, lm1, lr, lr2, ls, n, rc = 0;
    unsigned char buf[65536], *conv = malloc((size_t)65536 * 3);
    size_t at;

    if (conv == NULL || lt_grid_make(&g0, 0) != 0 || lt_grid_make(&g1, 1) != 0) {
        free(conv);
        return 1;
    }
    map0 = lt_encode_map(&g0, 1, &lm0);
    map1 = lt_encode_map(&g1, 2, &lm1);
    lt_request_default(&r, 11);
    r.max_iterations = 2;
    req = lt_encode_request(&r, &lr);
    r.request_id = 12;
    r.follow = IMOABC_PLAN_REQUEST_T_FOLLOW_KNEE;
    r.start_from_robot = 1;
    req2 = lt_encode_request(&r, &lr2);
    memset(&s, 0, sizeof s);
    s.utime = 5;
    s.x = 20;
    s.y = 250;
    state = lt_encode_state(&s, &ls);
    for (k = 0; k < 5; ++k) {
        /* CANCEL, STOP, RESUME, ESTOP, RELEASE, command ids 21.., of
         * whatever is in force; the STOP brakes at half the limit. */
        lt_command_default(&cm, (int8_t)(IMOABC_ROBOT_COMMAND_T_CANCEL + k), 21 + k, -1);
        cm.max_wheel_decel = k == 1 ? 30.0 : 0.0;
        cmd[k] = lt_encode_command(&cm, &lc[k]);
    }
    if (map0 == NULL || map1 == NULL || req == NULL || req2 == NULL || state == NULL ||
        cmd[0] == NULL || cmd[1] == NULL || cmd[2] == NULL || cmd[3] == NULL || cmd[4] == NULL) {
        rc = 1;
        goto out;
    }

    rc |= put_msg(dm, "map", IMOABC_WIRE_OCCUPANCY_MAP, map0, lm0);
    rc |= put_msg(dm, "request", IMOABC_WIRE_PLAN_REQUEST, req, lr);
    rc |= put_msg(dm, "state", IMOABC_WIRE_ROBOT_STATE, state, ls);
    rc |= put_msg(dm, "command-cancel", IMOABC_WIRE_ROBOT_COMMAND, cmd[0], lc[0]);
    rc |= put_msg(dm, "command-estop", IMOABC_WIRE_ROBOT_COMMAND, cmd[3], lc[3]);
    memset(&w, 0, sizeof w);
    w.w1 = 3.0;
    w.w2 = 45.0;
    n = imoabc_wheel_speeds_t_encode(buf, 0, (int)sizeof buf, &w);
    rc |= n > 0 ? put_msg(dm, "wheels", IMOABC_WIRE_WHEEL_SPEEDS, buf, n) : -1;
    memset(&st, 0, sizeof st);
    st.channel = (char *)"IMOABC_MAP";
    st.reason = (char *)"map accepted";
    n = imoabc_planner_status_t_encode(buf, 0, (int)sizeof buf, &st);
    rc |= n > 0 ? put_msg(dm, "status", IMOABC_WIRE_PLANNER_STATUS, buf, n) : -1;
    memset(&par, 0, sizeof par);
    par.params_id = 5;
    par.has_deadline = 1;
    par.deadline_ms = 50;
    par.has_robot_radius = 1;
    par.robot_radius = 4.6;
    par.mode = IMOABC_PLANNER_PARAMS_T_MODE_PAPER;
    n = imoabc_planner_params_t_encode(buf, 0, (int)sizeof buf, &par);
    rc |= n > 0 ? put_msg(dm, "params", IMOABC_WIRE_PLANNER_PARAMS, buf, n) : -1;
    memset(&set, 0, sizeof set);
    memset(&pp, 0, sizeof pp);
    pp.num_points = 3;
    pp.x = xs;
    pp.y = ys;
    pp.length = 700;
    pp.safety = 3;
    set.num_paths = 1;
    set.paths = &pp;
    set.knee_index = 0;
    n = imoabc_pareto_set_t_encode(buf, 0, (int)sizeof buf, &set);
    rc |= n > 0 ? put_msg(dm, "pareto", IMOABC_WIRE_PARETO_SET, buf, n) : -1;

    /* Conversations for the daemon (0 map, 1 request, 2 state, 3 other,
     * 4 command). */
    at = rec(conv, 0, 0, map0, lm0);
    at = rec(conv, at, 1, req, lr);
    rc |= put(dp, "map-request", conv, at);
    at = rec(conv, 0, 0, map0, lm0);
    at = rec(conv, at, 2, state, ls);
    at = rec(conv, at, 1, req2, lr2);
    at = rec(conv, at, 2, state, ls);
    at = rec(conv, at, 0, map1, lm1);
    at = rec(conv, at, 2, state, ls);
    rc |= put(dp, "follow-replan", conv, at);
    at = rec(conv, 0, 1, req, lr);
    at = rec(conv, at, 3, map0, lm0);
    at = rec(conv, at, 0, req, lr);
    rc |= put(dp, "wrong-channels", conv, at);
    /* Follow, cancel; follow, stop, resume; emergency stop, a refused
     * request, release. */
    at = rec(conv, 0, 0, map0, lm0);
    at = rec(conv, at, 2, state, ls);
    at = rec(conv, at, 1, req2, lr2);
    at = rec(conv, at, 2, state, ls);
    at = rec(conv, at, 4, cmd[0], lc[0]);
    at = rec(conv, at, 1, req2, lr2);
    at = rec(conv, at, 2, state, ls);
    at = rec(conv, at, 4, cmd[1], lc[1]);
    at = rec(conv, at, 2, state, ls);
    at = rec(conv, at, 4, cmd[2], lc[2]);
    at = rec(conv, at, 2, state, ls);
    at = rec(conv, at, 4, cmd[3], lc[3]);
    at = rec(conv, at, 1, req2, lr2);
    at = rec(conv, at, 4, cmd[4], lc[4]);
    at = rec(conv, at, 2, state, ls);
    rc |= put(dp, "follow-commands", conv, at);

out:
    free(map0);
    free(map1);
    free(req);
    free(req2);
    free(state);
    for (k = 0; k < 5; ++k) {
        free(cmd[k]);
    }
    free(conv);
    lt_grid_free(&g0);
    lt_grid_free(&g1);
    return rc != 0;
}
