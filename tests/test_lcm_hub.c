/*
 * test_lcm_hub.c - imoabc-plannerd as a process on tcpq:// over loopback,
 * through a restart of the hub.
 *
 * The daemon starts before any hub exists (it must keep retrying), then the
 * hub (lcm.lcm.TCPService from lcm.jar) starts on a free port of 127.0.0.1.
 * A request is answered; the hub is stopped and started again; the daemon
 * must recreate its lcm_t and answer a new request without being restarted.
 * Two daemons of a fleet on one hub, --channel-prefix A_ and B_: each
 * answers only the requests on its own channel, on its own channels.
 * Every process this test starts it stops, by PID. Skips when Java or
 * lcm.jar is missing.
 */
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>

#include <lcm/lcm.h>

#include "lcm/lcmtest.h"
#include "support/textfile.h"

static char g_plannerd[4096];
static char g_logfile[4096];
static const char *g_jar = "/usr/share/java/lcm.jar";

static pid_t start_hub(int port)
{
    pid_t pid = lt_start_hub(g_jar, port, g_logfile);
    assert_true(pid > 0);
    return pid;
}

/* Publish map (once per call) and request until the answer arrives. */
static int ask(const char *url, int64_t request_id, int send_map, int timeout_ms)
{
    lcm_t *lc = lcm_create(url);
    lt_collector_t col;
    lt_grid_t g;
    imoabc_plan_request_t r;
    void *map, *req;
    int lmap, lreq, ok = 0;
    int64_t end = lt_now_us() + (int64_t)timeout_ms * 1000, next = 0;

    assert_non_null(lc);
    assert_true(lcm_get_fileno(lc) >= 0);
    memset(&col, 0, sizeof col);
    lt_collector_subscribe(&col, lc);
    assert_int_equal(lt_grid_make(&g, 0), 0);
    map = lt_encode_map(&g, 1, &lmap);
    lt_request_default(&r, request_id);
    req = lt_encode_request(&r, &lreq);
    while (!ok && lt_now_us() < end) {
        int64_t now = lt_now_us();
        /* The daemon may not be subscribed yet: the hub forwards only to
         * subscribers, so keep asking. */
        if (now >= next) {
            next = now + 700000;
            if (send_map) {
                assert_int_equal(lcm_publish(lc, "IMOABC_MAP", map, (unsigned)lmap), 0);
            }
            assert_int_equal(lcm_publish(lc, "IMOABC_PLAN_REQUEST", req, (unsigned)lreq), 0);
        }
        assert_true(lcm_get_fileno(lc) >= 0); /* never handle on fileno -1 */
        assert_true(lcm_handle_timeout(lc, 50) >= 0);
        ok = col.last_set != NULL && col.last_set->request_id == request_id &&
             col.last_set->num_paths > 0;
    }
    free(map);
    free(req);
    lt_grid_free(&g);
    lt_collector_free(&col);
    lcm_destroy(lc);
    return ok;
}

static void test_daemon_survives_hub_restart(void **state)
{
    char url[64];
    int port;
    pid_t hub, daemon;
    int status;
    (void)state;

    port = lt_free_port();
    assert_true(port > 0);
    snprintf(url, sizeof url, "tcpq://127.0.0.1:%d", port);
    {
        char *argv[] = {g_plannerd, (char *)"--lcm-url", url, (char *)"--population",
                        (char *)"20", (char *)"--iterations", (char *)"10", NULL};
        daemon = lt_spawn(argv, g_logfile);
        assert_true(daemon > 0);
    }
    lt_sleep_ms(300); /* the daemon retries while there is no hub */
    assert_int_equal(waitpid(daemon, &status, WNOHANG), 0);
    hub = start_hub(port);

    assert_true(ask(url, 1, 1, 20000));

    /* Restart the hub: every client loses its connection. */
    lt_stop(hub);
    lt_sleep_ms(300);
    assert_int_equal(waitpid(daemon, &status, WNOHANG), 0); /* still alive */
    hub = start_hub(port);
    /* The map was kept across the reconnect: only a request is sent. */
    assert_true(ask(url, 2, 0, 20000));

    /* SIGTERM ends the daemon cleanly, with status 0. */
    kill(daemon, SIGTERM);
    {
        int i, reaped = 0;
        for (i = 0; i < 300 && !reaped; i++) {
            reaped = waitpid(daemon, &status, WNOHANG) == daemon;
            if (!reaped) {
                lt_sleep_ms(10);
            }
        }
        if (!reaped) {
            lt_stop(daemon);
        }
        assert_true(reaped);
        assert_true(WIFEXITED(status) && WEXITSTATUS(status) == 0);
    }
    lt_stop(hub);
}

/* One message may not grow the daemon (issue 23, defect 3): payloads of
 * 64 MiB on the map channel and 16 MiB on the request channel, far beyond
 * what --max-cells 10000 accepts, are refused with CODE_SIZE and the
 * daemon's resident set stays within 8 MiB of what it was. liblcm's tcpq
 * receive took each whole payload into a buffer it keeps (RSS up by the
 * largest payload, for good) before the daemon could look at its size. */
static void test_oversized_payload_bounded(void)
{
    char url[64];
    const unsigned big_map = 64u << 20, big_req = 16u << 20;
    int port, i;
    pid_t hub, daemon;
    long rss0, rss1;
    lcm_t *lc;
    lt_collector_t col;
    void *junk;

    port = lt_free_port();
    assert_true(port > 0);
    snprintf(url, sizeof url, "tcpq://127.0.0.1:%d", port);
    hub = start_hub(port);
    {
        char *argv[] = {g_plannerd, (char *)"--lcm-url", url, (char *)"--population",
                        (char *)"20", (char *)"--iterations", (char *)"10", (char *)"--max-cells",
                        (char *)"10000", NULL};
        daemon = lt_spawn(argv, g_logfile);
        assert_true(daemon > 0);
    }
    assert_true(ask(url, 1, 1, 20000));
    rss0 = lt_rss_kb(daemon);
    lc = lcm_create(url);
    assert_non_null(lc);
    memset(&col, 0, sizeof col);
    lt_collector_subscribe(&col, lc);
    junk = calloc(1, big_map);
    assert_non_null(junk);
    assert_int_equal(lcm_publish(lc, "IMOABC_MAP", junk, big_map), 0);
    assert_int_equal(lcm_publish(lc, "IMOABC_PLAN_REQUEST", junk, big_req), 0);
    free(junk);
    for (i = 0; i < 600 && col.rejected_by_code[IMOABC_PLANNER_STATUS_T_CODE_SIZE] < 2; i++) {
        assert_true(lcm_handle_timeout(lc, 50) >= 0);
    }
    assert_int_equal(col.rejected_by_code[IMOABC_PLANNER_STATUS_T_CODE_SIZE], 2);
    lt_collector_free(&col);
    lcm_destroy(lc);
    assert_true(ask(url, 2, 0, 20000)); /* and it goes on */
    rss1 = lt_rss_kb(daemon);
    fprintf(stderr, "oversized payloads: daemon RSS %ld kB before, %ld kB after\n", rss0, rss1);
    lt_stop(daemon);
    lt_stop(hub);
    assert_true(rss0 > 0 && rss1 > 0);
    if (rss1 - rss0 > 8 * 1024) {
        fail_msg("daemon RSS grew from %ld to %ld kB on payloads it refused", rss0, rss1);
    }
}

/* What one fleet daemon's channels carry, as a client of that robot sees
 * them: sets and statuses about its own request (want), and about others. */
typedef struct {
    const char *prefix;
    int64_t want;
    int sets, sets_other, statuses, statuses_other;
} fleet_seen_t;

static void on_fleet_set(const lcm_recv_buf_t *rb, const char *ch, const imoabc_pareto_set_t *m,
                         void *user)
{
    fleet_seen_t *f = (fleet_seen_t *)user;
    (void)rb;
    (void)ch;
    if (m->request_id == f->want && m->num_paths > 0) {
        f->sets++;
    } else {
        f->sets_other++;
    }
}

/* A status is about this robot's request (or none yet, -1), and any
 * channel it names is one of this robot's. */
static void on_fleet_status(const lcm_recv_buf_t *rb, const char *ch,
                            const imoabc_planner_status_t *m, void *user)
{
    fleet_seen_t *f = (fleet_seen_t *)user;
    (void)rb;
    (void)ch;
    f->statuses++;
    if ((m->request_id != -1 && m->request_id != f->want) ||
        (m->channel[0] != '\0' && strncmp(m->channel, f->prefix, strlen(f->prefix)) != 0)) {
        f->statuses_other++;
    }
}

static void on_plain(const lcm_recv_buf_t *rb, const char *ch, void *user)
{
    (void)rb;
    (void)ch;
    (*(int *)user)++;
}

/* Two daemons, A_ and B_, on one hub. The map goes to both map channels,
 * request 11 to A_IMOABC_PLAN_REQUEST only and 22 to B_'s. A answers 11
 * on A_IMOABC_PARETO_SET and never 22; B the other way round; their
 * statuses name only their own channels and requests, and nothing at all
 * appears on the unprefixed channels. */
static void test_two_prefixed_daemons(void)
{
    static const char *const tags[2] = {"A_", "B_"};
    char url[64], log[2][4200], text[8192], ch[4][64], want[256];
    pid_t hub, daemon[2];
    lcm_t *lc;
    fleet_seen_t seen[2];
    imoabc_pareto_set_t_subscription_t *s_set[2];
    imoabc_planner_status_t_subscription_t *s_status[2];
    lcm_subscription_t *s_plain;
    lt_grid_t g;
    imoabc_plan_request_t r;
    void *map, *req[2];
    int lmap, lreq[2], plain = 0, i;
    int64_t end, next = 0, quiet_until = 0;

    {
        int port = lt_free_port();
        assert_true(port > 0);
        hub = start_hub(port);
        snprintf(url, sizeof url, "tcpq://127.0.0.1:%d", port);
    }
    for (i = 0; i < 2; i++) {
        char *argv[] = {g_plannerd, (char *)"--lcm-url", url, (char *)"--channel-prefix",
                        (char *)(uintptr_t)tags[i], (char *)"--population", (char *)"20",
                        (char *)"--iterations", (char *)"10", NULL};
        snprintf(log[i], sizeof log[i], "%s.%s", g_logfile, tags[i]);
        remove(log[i]);
        daemon[i] = lt_spawn(argv, log[i]);
        assert_true(daemon[i] > 0);
    }
    lc = lcm_create(url);
    assert_non_null(lc);
    assert_true(lcm_get_fileno(lc) >= 0);
    memset(seen, 0, sizeof seen);
    for (i = 0; i < 2; i++) {
        seen[i].prefix = tags[i];
        seen[i].want = i == 0 ? 11 : 22;
        snprintf(ch[2 * i], sizeof ch[2 * i], "%sIMOABC_PARETO_SET", tags[i]);
        snprintf(ch[2 * i + 1], sizeof ch[2 * i + 1], "%sIMOABC_PLANNER_STATUS", tags[i]);
        s_set[i] = imoabc_pareto_set_t_subscribe(lc, ch[2 * i], on_fleet_set, &seen[i]);
        s_status[i] = imoabc_planner_status_t_subscribe(lc, ch[2 * i + 1], on_fleet_status,
                                                        &seen[i]);
        imoabc_planner_status_t_subscription_set_queue_capacity(s_status[i], 10000);
    }
    s_plain = lcm_subscribe(lc, "IMOABC_.*", on_plain, &plain);
    assert_int_equal(lt_grid_make(&g, 0), 0);
    map = lt_encode_map(&g, 1, &lmap);
    for (i = 0; i < 2; i++) {
        lt_request_default(&r, seen[i].want);
        req[i] = lt_encode_request(&r, &lreq[i]);
    }
    /* Ask until both answered (the daemons may not be subscribed yet), then
     * listen 1.5 s more for anything either should not send. */
    end = lt_now_us() + 20000000;
    while (lt_now_us() < end && (quiet_until == 0 || lt_now_us() < quiet_until)) {
        int64_t now = lt_now_us();
        if (quiet_until == 0 && now >= next) {
            next = now + 700000;
            for (i = 0; i < 2; i++) {
                char mch[64], rch[64];
                snprintf(mch, sizeof mch, "%sIMOABC_MAP", tags[i]);
                snprintf(rch, sizeof rch, "%sIMOABC_PLAN_REQUEST", tags[i]);
                if (seen[i].sets == 0) {
                    assert_int_equal(lcm_publish(lc, mch, map, (unsigned)lmap), 0);
                    assert_int_equal(lcm_publish(lc, rch, req[i], (unsigned)lreq[i]), 0);
                }
            }
        }
        assert_true(lcm_get_fileno(lc) >= 0);
        assert_true(lcm_handle_timeout(lc, 50) >= 0);
        if (quiet_until == 0 && seen[0].sets > 0 && seen[1].sets > 0) {
            quiet_until = lt_now_us() + 1500000;
        }
    }
    for (i = 0; i < 2; i++) {
        imoabc_pareto_set_t_unsubscribe(lc, s_set[i]);
        imoabc_planner_status_t_unsubscribe(lc, s_status[i]);
        free(req[i]);
    }
    lcm_unsubscribe(lc, s_plain);
    lcm_destroy(lc);
    free(map);
    lt_grid_free(&g);
    lt_stop(daemon[0]);
    lt_stop(daemon[1]);
    lt_stop(hub);
    fprintf(stderr, "fleet: A_ %d set(s) for 11, %d other, %d statuses; B_ %d for 22, %d other, "
                    "%d statuses; %d on plain channels\n", seen[0].sets, seen[0].sets_other,
            seen[0].statuses, seen[1].sets, seen[1].sets_other, seen[1].statuses, plain);
    for (i = 0; i < 2; i++) {
        assert_true(seen[i].sets >= 1);
        assert_int_equal(seen[i].sets_other, 0);
        assert_true(seen[i].statuses >= 1);
        assert_int_equal(seen[i].statuses_other, 0);
        /* The daemon says which channels it took. */
        read_text(log[i], text, sizeof text);
        snprintf(want, sizeof want,
                 "channels %sIMOABC_MAP, %sIMOABC_PLAN_REQUEST, %sIMOABC_ROBOT_STATE in; "
                 "%sIMOABC_PARETO_SET, %sIMOABC_WHEEL_SPEEDS, %sIMOABC_PLANNER_STATUS out",
                 tags[i], tags[i], tags[i], tags[i], tags[i], tags[i]);
        if (strstr(text, want) == NULL) {
            fail_msg("the log of daemon %s does not say '%s':\n%s", tags[i], want, text);
        }
    }
    assert_int_equal(plain, 0);
}

/* Run the daemon with args; return its exit status (or -1). */
static int run_status(char *const argv[])
{
    int status;
    pid_t pid = lt_spawn(argv, g_logfile);
    if (pid <= 0 || waitpid(pid, &status, 0) != pid || !WIFEXITED(status)) {
        return -1;
    }
    return WEXITSTATUS(status);
}

/* Bad command lines get a message and status 2, never a start. */
static void test_command_line(void **state)
{
    char *help[] = {g_plannerd, (char *)"--help", NULL};
    char *unknown[] = {g_plannerd, (char *)"--bogus", NULL};
    char *missing[] = {g_plannerd, (char *)"--max-cells", NULL};
    char *negative[] = {g_plannerd, (char *)"--max-cells", (char *)"-5", NULL};
    char *junk[] = {g_plannerd, (char *)"--control-hz", (char *)"20x", NULL};
    char *nan[] = {g_plannerd, (char *)"--wheel-radius", (char *)"nan", NULL};
    char *range[] = {g_plannerd, (char *)"--population", (char *)"100000", NULL};
    char *prefix[] = {g_plannerd, (char *)"--channel-prefix", (char *)"R1.", NULL};
    char *channel[] = {g_plannerd, (char *)"--map-channel", (char *)"", NULL};
    /* Options that parse but that the daemon refuses as a whole: status 1. */
    char *combo[] = {g_plannerd, (char *)"--iterations", (char *)"50", (char *)"--max-iterations",
                     (char *)"10", NULL};
    (void)state;
    assert_int_equal(run_status(help), 0);
    assert_int_equal(run_status(unknown), 2);
    assert_int_equal(run_status(missing), 2);
    assert_int_equal(run_status(negative), 2);
    assert_int_equal(run_status(junk), 2);
    assert_int_equal(run_status(nan), 2);
    assert_int_equal(run_status(range), 2);
    assert_int_equal(run_status(prefix), 2);
    assert_int_equal(run_status(channel), 2);
    assert_int_equal(run_status(combo), 1);
}

static void test_skip_or_run(void **state)
{
    if (!lt_have_java(g_jar)) {
        fprintf(stderr, "java or %s missing: skipped\n", g_jar);
        skip();
    }
    test_daemon_survives_hub_restart(state);
    test_oversized_payload_bounded();
    test_two_prefixed_daemons();
}

int main(int argc, char **argv)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_command_line),
        cmocka_unit_test(test_skip_or_run),
    };
    char dir[2048];
    char *slash;
    (void)argc;
    if (getenv("LCM_JAR") != NULL) {
        g_jar = getenv("LCM_JAR");
    }
    signal(SIGPIPE, SIG_IGN);
    snprintf(dir, sizeof dir, "%s", argv[0]);
    slash = strrchr(dir, '/');
    if (slash != NULL) {
        *slash = '\0';
    } else {
        snprintf(dir, sizeof dir, ".");
    }
    /* build/tests/test_lcm_hub -> build/bin/imoabc-plannerd */
    snprintf(g_plannerd, sizeof g_plannerd, "%s/../bin/imoabc-plannerd", dir);
    snprintf(g_logfile, sizeof g_logfile, "%s/test_lcm_hub.log", dir);
    remove(g_logfile);
    return cmocka_run_group_tests_name("lcm_hub", tests, NULL, NULL);
}
