/*
 * fuzz/fuzz_plannerd.c - every LCM message handler of the planner daemon
 * (src/lcm/plannerd.c: map, plan request, robot state, robot command, and
 * a channel it does not serve), through imoabc_plannerd_inject: wire check,
 * decode, validation and planning on what passed.
 *
 * Input: up to 24 records of [channel byte][length, 2 bytes LE][payload].
 * The daemon runs on memq:// with a small budget; after each record it
 * spins once. Every Pareto set it publishes for the map this target knows
 * it accepted must consist of paths that pass the independent checker
 * (tests/support/checker.c), and every wheel command must lie within the
 * robot's speed limit. One daemon per input, so inputs do not interact.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <lcm/lcm.h>

#include "fuzz.h"
#include "imoabc/grid.h"
#include "lcm/convert.h"
#include "lcm/plannerd.h"
#include "lcm/wire.h"
#include "support/checker.h"

#include "imoabc_occupancy_map_t.h"
#include "imoabc_pareto_set_t.h"
#include "imoabc_wheel_speeds_t.h"

#define MAX_RECORDS 24
#define MAX_CELLS 4096

typedef struct {
    imoabc_grid_t grid;
    unsigned char *buf;
    size_t cap;
    int have;
    int64_t map_id;
    double max_wheel;
    long sets_checked;
} watch_t;

/* Channel bytes 0..4 (modulo 5); 3 is a channel the daemon does not serve. */
static const char *const k_channels[5] = {IMOABC_PLANNERD_CH_MAP, IMOABC_PLANNERD_CH_REQUEST,
                                          IMOABC_PLANNERD_CH_STATE, "IMOABC_SOMETHING_ELSE",
                                          IMOABC_PLANNERD_CH_COMMAND};

static void on_set(const lcm_recv_buf_t *rbuf, const char *ch, void *user)
{
    watch_t *w = (watch_t *)user;
    imoabc_pareto_set_t s;
    int32_t i;
    (void)ch;
    /* What the daemon sends must itself be well formed. */
    FUZZ_CHECK(imoabc_wire_check(IMOABC_WIRE_PARETO_SET, rbuf->data, rbuf->data_size, NULL) ==
               IMOABC_OK);
    FUZZ_CHECK(imoabc_pareto_set_t_decode(rbuf->data, 0, (int)rbuf->data_size, &s) >= 0);
    FUZZ_CHECK(s.status >= IMOABC_PARETO_SET_T_STATUS_DONE &&
               s.status <= IMOABC_PARETO_SET_T_STATUS_ERROR);
    FUZZ_CHECK(s.num_paths == 0 ? s.knee_index == -1
                                : (s.knee_index >= 0 && s.knee_index < s.num_paths));
    if (w->have && s.map_id == w->map_id) {
        for (i = 0; i < s.num_paths; i++) {
            imoabc_path_t p;
            FUZZ_CHECK(imoabc_lcm_path_from_msg(&s.paths[i], &p) == IMOABC_OK);
            FUZZ_CHECK(checker_path_free(&w->grid, &p));
        }
        w->sets_checked++;
    }
    imoabc_pareto_set_t_decode_cleanup(&s);
}

static void on_wheels(const lcm_recv_buf_t *rbuf, const char *ch, void *user)
{
    watch_t *w = (watch_t *)user;
    imoabc_wheel_speeds_t m;
    (void)ch;
    FUZZ_CHECK(imoabc_wheel_speeds_t_decode(rbuf->data, 0, (int)rbuf->data_size, &m) >= 0);
    FUZZ_CHECK(isfinite(m.w1) && isfinite(m.w2));
    FUZZ_CHECK(fabs(m.w1) <= w->max_wheel * (1.0 + 1e-9));
    FUZZ_CHECK(fabs(m.w2) <= w->max_wheel * (1.0 + 1e-9));
}

/* Follow the daemon's map: a map it did not reject under a new id is the one
 * it now plans on. Our copy is built by the same conversion, but the paths
 * are judged by the independent checker. */
static void adopt_map(watch_t *w, const uint8_t *p, size_t n)
{
    imoabc_occupancy_map_t m;
    imoabc_lcm_verdict_t v;
    if (imoabc_wire_check(IMOABC_WIRE_OCCUPANCY_MAP, p, n, NULL) != IMOABC_OK) return;
    if (imoabc_occupancy_map_t_decode(p, 0, (int)n, &m) < 0) return;
    if (imoabc_lcm_map_check(&m, MAX_CELLS, &v) == IMOABC_OK && !(w->have && m.map_id == w->map_id)) {
        w->have = imoabc_lcm_map_to_grid(&m, &w->grid, w->buf, w->cap) == IMOABC_OK;
        w->map_id = m.map_id;
    }
    imoabc_occupancy_map_t_decode_cleanup(&m);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    imoabc_plannerd_options_t o;
    imoabc_plannerd_t *d;
    imoabc_plannerd_stats_t st;
    lcm_subscription_t *s1, *s2;
    watch_t w;
    lcm_t *lc;
    size_t at = 0;
    int r, k;

    memset(&w, 0, sizeof w);
    w.cap = imoabc_grid_size(64, 64);
    w.buf = malloc(w.cap);
    lc = lcm_create("memq://");
    if (w.buf == NULL || lc == NULL) {
        free(w.buf);
        if (lc != NULL) lcm_destroy(lc);
        return 0;
    }
    imoabc_plannerd_options_default(&o);
    o.log = NULL;
    o.population = 8;
    o.default_iterations = 2;
    o.max_iterations = 3;
    o.max_cells = MAX_CELLS;
    o.default_deadline_ms = 50;
    o.replan_deadline_ms = 50;
    w.max_wheel = o.robot.max_wheel_speed_rad_s;
    d = imoabc_plannerd_create(&o, NULL);
    FUZZ_CHECK(d != NULL);
    FUZZ_CHECK(imoabc_plannerd_attach(d, lc) == 0);
    s1 = lcm_subscribe(lc, IMOABC_PLANNERD_CH_PARETO, on_set, &w);
    s2 = lcm_subscribe(lc, IMOABC_PLANNERD_CH_WHEELS, on_wheels, &w);

    for (r = 0; r < MAX_RECORDS && at + 3 <= size; r++) {
        int ch = data[at] % 5;
        size_t n = (size_t)data[at + 1] | ((size_t)data[at + 2] << 8);
        int64_t rejected_before;
        const uint8_t *p = data + at + 3;
        at += 3;
        if (n > size - at) n = size - at;
        imoabc_plannerd_stats(d, &st);
        rejected_before = st.rejected;
        imoabc_plannerd_inject(d, k_channels[ch], p, n);
        imoabc_plannerd_stats(d, &st);
        if (ch == 0 && st.rejected == rejected_before) adopt_map(&w, p, n);
        at += n;
        FUZZ_CHECK(imoabc_plannerd_spin(d, 0) >= 0);
    }
    /* Deliver what was published (bounded). */
    for (k = 0; k < 8; k++) FUZZ_CHECK(imoabc_plannerd_spin(d, 0) >= 0);
    imoabc_plannerd_stats(d, &st);
    FUZZ_CHECK(st.rejected <= st.handled);
    FUZZ_CHECK(st.publish_errors == 0);

    lcm_unsubscribe(lc, s1);
    lcm_unsubscribe(lc, s2);
    imoabc_plannerd_detach(d);
    imoabc_plannerd_destroy(d);
    lcm_destroy(lc);
    free(w.buf);
    return 0;
}
