/*
 * test_lcm_flood.c - robustness: thousands of random and malformed payloads
 * on every channel the daemon listens to (random bytes, mutated, truncated,
 * extended and count-corrupted encodings of real messages), over memq:// and
 * by direct injection; then the daemon must still answer a valid request.
 * Run it under make SAN=1 to have ASan/UBSan watch every decode.
 */
#include <stdlib.h>
#include <string.h>

#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>

#include <lcm/lcm.h>

#include "imoabc/rng.h"
#include "lcm/convert.h"
#include "lcm/lcmtest.h"
#include "lcm/plannerd.h"
#include "support/checker.h"

#define PER_CHANNEL 3000

static const char *const k_channels[] = {"IMOABC_MAP", "IMOABC_PLAN_REQUEST",
                                         "IMOABC_ROBOT_STATE"};

/* One malformed (or, by chance, valid) payload derived from a real one. */
static unsigned char *make_payload(imoabc_rng_t *rng, const unsigned char *valid, int vlen,
                                   int *len)
{
    uint32_t kind = imoabc_rng_below(rng, 6);
    unsigned char *b;
    int n, i;

    switch (kind) {
    case 0: /* random bytes */
        n = (int)imoabc_rng_below(rng, 600);
        b = malloc((size_t)n + 1);
        for (i = 0; i < n; i++) {
            b[i] = (unsigned char)imoabc_rng_u32(rng);
        }
        break;
    case 1: /* the right fingerprint, then random bytes */
        n = 8 + (int)imoabc_rng_below(rng, 200);
        b = malloc((size_t)n);
        memcpy(b, valid, 8);
        for (i = 8; i < n; i++) {
            b[i] = (unsigned char)imoabc_rng_u32(rng);
        }
        break;
    case 2: /* truncated */
        n = (int)imoabc_rng_below(rng, (uint32_t)vlen);
        b = malloc((size_t)n + 1);
        memcpy(b, valid, (size_t)n);
        break;
    case 3: /* extended with garbage */
        n = vlen + 1 + (int)imoabc_rng_below(rng, 64);
        b = malloc((size_t)n);
        memcpy(b, valid, (size_t)vlen);
        for (i = vlen; i < n; i++) {
            b[i] = (unsigned char)imoabc_rng_u32(rng);
        }
        break;
    case 4: /* a few random bytes flipped (may land in a count or a double) */
        n = vlen;
        b = malloc((size_t)n);
        memcpy(b, valid, (size_t)n);
        for (i = 0; i < 1 + (int)imoabc_rng_below(rng, 4); i++) {
            b[8 + imoabc_rng_below(rng, (uint32_t)(n - 8))] ^=
                (unsigned char)(1u + imoabc_rng_below(rng, 255));
        }
        break;
    default: { /* a 4-byte field after the fingerprint set to an extreme */
        static const uint32_t extremes[] = {0x7fffffffu, 0x80000000u, 0xffffffffu, 0u,
                                            0x7ff80000u, 0x00010000u, 0x7ff00000u};
        uint32_t v = extremes[imoabc_rng_below(rng, 7)];
        int off;
        n = vlen;
        b = malloc((size_t)n);
        memcpy(b, valid, (size_t)n);
        off = 8 + (int)imoabc_rng_below(rng, (uint32_t)(n - 12));
        b[off] = (unsigned char)(v >> 24);
        b[off + 1] = (unsigned char)(v >> 16);
        b[off + 2] = (unsigned char)(v >> 8);
        b[off + 3] = (unsigned char)v;
        break;
    }
    }
    *len = n;
    return b;
}

typedef struct {
    void *map, *req, *state;
    int lmap, lreq, lstate;
    lt_grid_t g;
} valid_t;

static void valid_make(valid_t *v)
{
    imoabc_plan_request_t r;
    imoabc_robot_state_t s;
    assert_int_equal(lt_grid_make(&v->g, 0), 0);
    v->map = lt_encode_map(&v->g, 1, &v->lmap);
    lt_request_default(&r, 1000);
    r.max_iterations = 5;
    v->req = lt_encode_request(&r, &v->lreq);
    memset(&s, 0, sizeof s);
    s.x = 20.0;
    s.y = 250.0;
    v->state = lt_encode_state(&s, &v->lstate);
    assert_non_null(v->map);
    assert_non_null(v->req);
    assert_non_null(v->state);
}

static void valid_free(valid_t *v)
{
    free(v->map);
    free(v->req);
    free(v->state);
    lt_grid_free(&v->g);
}

static void options(imoabc_plannerd_options_t *o)
{
    imoabc_plannerd_options_default(o);
    o->log = NULL;
    o->population = 10;
    o->default_iterations = 5;
    o->max_iterations = 10;
    o->max_cells = 4096;
    o->default_deadline_ms = 200; /* a chance-valid request costs little */
}

static const unsigned char *valid_for(const valid_t *v, int c, int *len)
{
    if (c == 0) {
        *len = v->lmap;
        return v->map;
    }
    if (c == 1) {
        *len = v->lreq;
        return v->req;
    }
    *len = v->lstate;
    return v->state;
}

/* The final check: a valid map and request get a checked Pareto set. */
static void expect_answer(lcm_t *lc, imoabc_plannerd_t *d, lt_collector_t *col,
                          const valid_t *v)
{
    imoabc_plan_request_t r;
    int len, i, before = col->pareto_count;
    void *req;
    int64_t end;

    /* A fresh map id: a mutated map may have been accepted under id 1. */
    req = lt_encode_map(&v->g, 999, &len);
    assert_int_equal(lcm_publish(lc, "IMOABC_MAP", req, (unsigned)len), 0);
    free(req);
    lt_request_default(&r, 4242);
    r.max_iterations = 10;
    req = lt_encode_request(&r, &len);
    assert_int_equal(lcm_publish(lc, "IMOABC_PLAN_REQUEST", req, (unsigned)len), 0);
    free(req);
    end = lt_now_us() + 20000000;
    while ((col->last_set == NULL || col->last_set->request_id != 4242) && lt_now_us() < end) {
        assert_true(imoabc_plannerd_spin(d, 5) >= 0);
    }
    assert_true(col->pareto_count > before);
    assert_int_equal(col->last_set->request_id, 4242);
    assert_true(col->last_set->num_paths >= 1);
    for (i = 0; i < col->last_set->num_paths; i++) {
        imoabc_path_t p;
        assert_int_equal(imoabc_lcm_path_from_msg(&col->last_set->paths[i], &p), IMOABC_OK);
        assert_true(checker_path_free(&v->g.grid, &p));
    }
}

static void test_flood_over_memq(void **state)
{
    imoabc_plannerd_options_t o;
    imoabc_plannerd_t *d;
    imoabc_plannerd_stats_t st;
    lt_collector_t col;
    imoabc_rng_t rng;
    valid_t v;
    lcm_t *lc;
    int c, k, sent = 0;
    (void)state;

    options(&o);
    valid_make(&v);
    lc = lcm_create("memq://");
    assert_non_null(lc);
    d = imoabc_plannerd_create(&o, NULL);
    assert_non_null(d);
    assert_int_equal(imoabc_plannerd_attach(d, lc), 0);
    memset(&col, 0, sizeof col);
    lt_collector_subscribe(&col, lc);
    imoabc_rng_seed(&rng, 20260101u, 1u);

    for (k = 0; k < PER_CHANNEL; k++) {
        for (c = 0; c < 3; c++) {
            int vlen, len;
            const unsigned char *valid = valid_for(&v, c, &vlen);
            unsigned char *b = make_payload(&rng, valid, vlen, &len);
            assert_int_equal(lcm_publish(lc, k_channels[c], b, (unsigned)len), 0);
            free(b);
            sent++;
            /* One message at a time: memq queues are short by design. */
            assert_true(imoabc_plannerd_spin(d, 0) >= 0);
        }
    }
    imoabc_plannerd_stats(d, &st);
    assert_int_equal(st.handled, sent);
    /* Most of them are malformed, and every rejection was answered. */
    assert_true(st.rejected > sent / 2);
    assert_true(col.rejected_by_code[IMOABC_PLANNER_STATUS_T_CODE_DECODE] > sent / 4);
    expect_answer(lc, d, &col, &v);

    imoabc_plannerd_detach(d);
    imoabc_plannerd_destroy(d);
    lt_collector_free(&col);
    lcm_destroy(lc);
    valid_free(&v);
}

/* Injection skips the transport: many more payloads, then the same answer. */
static void test_flood_injected(void **state)
{
    imoabc_plannerd_options_t o;
    imoabc_plannerd_t *d;
    imoabc_plannerd_stats_t st;
    lt_collector_t col;
    imoabc_rng_t rng;
    valid_t v;
    lcm_t *lc;
    int c, k;
    (void)state;

    options(&o);
    valid_make(&v);
    d = imoabc_plannerd_create(&o, NULL);
    assert_non_null(d);
    imoabc_rng_seed(&rng, 77u, 3u);
    for (k = 0; k < 4 * PER_CHANNEL; k++) {
        for (c = 0; c < 3; c++) {
            int vlen, len;
            const unsigned char *valid = valid_for(&v, c, &vlen);
            unsigned char *b = make_payload(&rng, valid, vlen, &len);
            imoabc_plannerd_inject(d, k_channels[c], b, (size_t)len);
            free(b);
        }
        if (k % 16 == 0) {
            assert_true(imoabc_plannerd_spin(d, 0) >= 0);
        }
    }
    /* Unknown channels and NULL data are ignored, not counted. */
    imoabc_plannerd_inject(d, "SOMETHING_ELSE", v.map, (size_t)v.lmap);
    imoabc_plannerd_inject(d, "IMOABC_MAP", NULL, 5);
    imoabc_plannerd_inject(NULL, "IMOABC_MAP", v.map, (size_t)v.lmap);
    imoabc_plannerd_stats(d, &st);
    assert_int_equal(st.handled, 4 * PER_CHANNEL * 3);

    lc = lcm_create("memq://");
    assert_non_null(lc);
    assert_int_equal(imoabc_plannerd_attach(d, lc), 0);
    memset(&col, 0, sizeof col);
    lt_collector_subscribe(&col, lc);
    expect_answer(lc, d, &col, &v);
    imoabc_plannerd_detach(d);
    imoabc_plannerd_destroy(d);
    lt_collector_free(&col);
    lcm_destroy(lc);
    valid_free(&v);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_flood_over_memq),
        cmocka_unit_test(test_flood_injected),
    };
    return cmocka_run_group_tests_name("lcm_flood", tests, NULL, NULL);
}
