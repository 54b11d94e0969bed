/*
 * test_lcm_replay.c - a recorded LCM log fed back to the daemon.
 *
 * A live session over memq:// (map, robot state, a malformed message, a plan
 * request) is recorded with LCM's file provider (file://...?mode=w) while
 * the daemon answers it. The log is then read back twice, through the file
 * provider (?speed=0) and with the eventlog reader, into fresh daemons. With
 * the same inputs and seed the replayed Pareto sets must equal the live one
 * exactly, and the malformed message must be rejected again.
 */
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>

#include <lcm/eventlog.h>
#include <lcm/lcm.h>

#include "lcm/lcmtest.h"
#include "lcm/plannerd.h"

static char g_log[PATH_MAX + 64]; /* absolute path of the log */

static void options(imoabc_plannerd_options_t *o)
{
    imoabc_plannerd_options_default(o);
    o->log = NULL;
    o->population = 20;
    o->default_iterations = 10;
    o->max_cells = 10000;
}

typedef struct {
    lcm_t *out;        /* memq: where the replaying daemon publishes */
    imoabc_plannerd_t *d;
    lt_collector_t col;
} replayer_t;

static void replayer_new(replayer_t *r)
{
    imoabc_plannerd_options_t o;
    memset(r, 0, sizeof *r);
    options(&o);
    r->out = lcm_create("memq://");
    assert_non_null(r->out);
    r->d = imoabc_plannerd_create(&o, NULL);
    assert_non_null(r->d);
    assert_int_equal(imoabc_plannerd_attach(r->d, r->out), 0);
    lt_collector_subscribe(&r->col, r->out);
}

static void replayer_free(replayer_t *r)
{
    imoabc_plannerd_detach(r->d);
    imoabc_plannerd_destroy(r->d);
    lt_collector_free(&r->col);
    lcm_destroy(r->out);
}

/* Spin the daemon until it has answered request_id. */
static void settle(imoabc_plannerd_t *d, lt_collector_t *col, int64_t request_id)
{
    int64_t end = lt_now_us() + 20000000;
    int i;
    while ((col->last_set == NULL || col->last_set->request_id != request_id) &&
           lt_now_us() < end) {
        assert_true(imoabc_plannerd_spin(d, 5) >= 0);
    }
    for (i = 0; i < 3; i++) {
        (void)imoabc_plannerd_spin(d, 0);
    }
    assert_non_null(col->last_set);
    assert_int_equal(col->last_set->request_id, request_id);
}

static void assert_sets_equal(const imoabc_pareto_set_t *a, const imoabc_pareto_set_t *b)
{
    int32_t i, k;
    assert_int_equal(a->num_paths, b->num_paths);
    assert_int_equal(a->knee_index, b->knee_index);
    assert_int_equal(a->iterations, b->iterations);
    assert_int_equal(a->evaluations, b->evaluations);
    assert_int_equal(a->map_id, b->map_id);
    assert_true(a->hypervolume == b->hypervolume);
    for (i = 0; i < a->num_paths; i++) {
        assert_int_equal(a->paths[i].num_points, b->paths[i].num_points);
        assert_true(a->paths[i].length == b->paths[i].length);
        assert_true(a->paths[i].safety == b->paths[i].safety);
        for (k = 0; k < a->paths[i].num_points; k++) {
            assert_true(a->paths[i].x[k] == b->paths[i].x[k]);
            assert_true(a->paths[i].y[k] == b->paths[i].y[k]);
        }
    }
}

/* Record the session; return the live answer (caller destroys it). */
static imoabc_pareto_set_t *record_live_session(void)
{
    char url[PATH_MAX + 128];
    lcm_t *rec;
    replayer_t live;
    lt_grid_t g;
    imoabc_plan_request_t r;
    imoabc_robot_state_t s;
    unsigned char junk[24];
    void *msgs[4];
    int lens[4], i;
    const char *chans[4] = {"IMOABC_MAP", "IMOABC_ROBOT_STATE", "IMOABC_MAP",
                            "IMOABC_PLAN_REQUEST"};
    imoabc_pareto_set_t *answer;

    snprintf(url, sizeof url, "file://%s?mode=w", g_log);
    rec = lcm_create(url);
    assert_non_null(rec);
    assert_int_equal(lt_grid_make(&g, 0), 0);
    msgs[0] = lt_encode_map(&g, 5, &lens[0]);
    memset(&s, 0, sizeof s);
    s.x = 20.0;
    s.y = 250.0;
    msgs[1] = lt_encode_state(&s, &lens[1]);
    memset(junk, 0x5a, sizeof junk);
    msgs[2] = junk;
    lens[2] = (int)sizeof junk;
    lt_request_default(&r, 31);
    r.seed = 99;
    msgs[3] = lt_encode_request(&r, &lens[3]);

    replayer_new(&live);
    for (i = 0; i < 4; i++) {
        assert_int_equal(lcm_publish(rec, chans[i], msgs[i], (unsigned)lens[i]), 0);
        assert_int_equal(lcm_publish(live.out, chans[i], msgs[i], (unsigned)lens[i]), 0);
        (void)imoabc_plannerd_spin(live.d, 0);
    }
    settle(live.d, &live.col, 31);
    assert_int_equal(live.col.rejected_by_code[IMOABC_PLANNER_STATUS_T_CODE_DECODE], 1);
    assert_true(live.col.last_set->num_paths >= 1);
    answer = imoabc_pareto_set_t_copy(live.col.last_set);
    replayer_free(&live);
    lcm_destroy(rec);
    free(msgs[0]);
    free(msgs[1]);
    free(msgs[3]);
    lt_grid_free(&g);
    return answer;
}

static void feed(const lcm_recv_buf_t *rb, const char *channel, void *user)
{
    imoabc_plannerd_inject((imoabc_plannerd_t *)user, channel, rb->data, rb->data_size);
}

static void test_replay_through_file_provider(void **state)
{
    char url[PATH_MAX + 128];
    imoabc_pareto_set_t *live = record_live_session();
    replayer_t rp;
    lcm_t *in;
    int i, rc = 1;
    (void)state;

    replayer_new(&rp);
    snprintf(url, sizeof url, "file://%s?speed=0", g_log);
    in = lcm_create(url);
    assert_non_null(in);
    lcm_subscribe(in, ".*", feed, rp.d);
    /* Bounded: four events, then end of log (-1). */
    for (i = 0; i < 100 && rc >= 0; i++) {
        rc = lcm_handle_timeout(in, 1000);
        (void)imoabc_plannerd_spin(rp.d, 0);
    }
    assert_true(rc < 0);
    settle(rp.d, &rp.col, 31);
    assert_int_equal(rp.col.rejected_by_code[IMOABC_PLANNER_STATUS_T_CODE_DECODE], 1);
    assert_sets_equal(live, rp.col.last_set);
    lcm_destroy(in);
    replayer_free(&rp);
    imoabc_pareto_set_t_destroy(live);
}

static void test_replay_with_eventlog_reader(void **state)
{
    imoabc_pareto_set_t *live = record_live_session();
    replayer_t rp;
    lcm_eventlog_t *log;
    lcm_eventlog_event_t *ev;
    int n = 0;
    (void)state;

    replayer_new(&rp);
    log = lcm_eventlog_create(g_log, "r");
    assert_non_null(log);
    while (n < 100 && (ev = lcm_eventlog_read_next_event(log)) != NULL) {
        imoabc_plannerd_inject(rp.d, ev->channel, ev->data, (size_t)ev->datalen);
        lcm_eventlog_free_event(ev);
        (void)imoabc_plannerd_spin(rp.d, 0);
        n++;
    }
    lcm_eventlog_destroy(log);
    assert_int_equal(n, 4);
    settle(rp.d, &rp.col, 31);
    assert_sets_equal(live, rp.col.last_set);
    replayer_free(&rp);
    imoabc_pareto_set_t_destroy(live);
    remove(g_log);
}

int main(int argc, char **argv)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_replay_through_file_provider),
        cmocka_unit_test(test_replay_with_eventlog_reader),
    };
    char dir[PATH_MAX], cwd[PATH_MAX / 2];
    /* The log goes next to the test binary (inside the build tree); the
     * file provider wants an absolute path. */
    (void)argc;
    if (argv[0][0] == '/') {
        snprintf(dir, sizeof dir, "%s", argv[0]);
    } else if (getcwd(cwd, sizeof cwd) != NULL) {
        snprintf(dir, sizeof dir, "%s/%s", cwd, argv[0]);
    } else {
        return 1;
    }
    *strrchr(dir, '/') = '\0';
    snprintf(g_log, sizeof g_log, "%s/test_lcm_replay.%d.lcmlog", dir, (int)getpid());
    return cmocka_run_group_tests_name("lcm_replay", tests, NULL, NULL);
}
