/*
 * test_lcm_map_server.c - imoabc-map-server as a process on tcpq:// over
 * loopback: the map it publishes against cells worked out by hand, again
 * when asked, a new map when the file changes, the map in force kept when
 * the file turns bad, SIGHUP, a hub restart, and its exit codes; and the
 * map server feeding imoabc-plannerd from the bundled ROS map, whose unit
 * (metres) the daemon takes from the message. Every process it starts it
 * stops, by PID. The LCM part skips when Java or
 * lcm.jar is missing.
 */
#include <math.h>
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

#include "imoabc/mapio.h"
#include "imoabc/path.h"
#include "imoabc_occupancy_map_t.h"
#include "lcm/convert.h"
#include "lcm/lcmtest.h"
#include "support/checker.h"

#define ROS_MAP "../shared/maps/ros/smoothers_world.yaml"

static char g_dir[2048], g_server[4096], g_daemon[4096], g_params[4096], g_log[4096],
    g_map[4096];
static const char *g_jar = "/usr/share/java/lcm.jar";
/* What test_serving started, stopped by the teardown also when an
 * assertion ends the test early. */
static pid_t g_hub = -1, g_srv = -1, g_pd = -1;

/* The last map received, copied out of LCM's buffer. */
typedef struct {
    int count;
    int64_t map_id;
    int32_t width, height, num_layers;
    double resolution, unit_m;
    int8_t cells[64];
} got_t;

static void on_map(const lcm_recv_buf_t *rb, const char *ch, const imoabc_occupancy_map_t *m,
                   void *user)
{
    got_t *g = user;
    (void)rb;
    (void)ch;
    g->count++;
    g->map_id = m->map_id;
    g->width = m->width;
    g->height = m->height;
    g->num_layers = m->num_layers;
    g->resolution = m->resolution;
    g->unit_m = m->unit_m;
    memset(g->cells, 0x7f, sizeof g->cells);
    if (m->num_cells <= (int32_t)sizeof g->cells) {
        memcpy(g->cells, m->cells, (size_t)m->num_cells);
    }
}

/* A 4 x 3 native map of 1-unit cells, blocked where obstacle says: a
 * rectangle over whole cells, so its cells are 100 there and 0 elsewhere. */
static void write_map(const char *path, int x0, int y0, int x1, int y1)
{
    FILE *f = fopen(path, "w");
    assert_non_null(f);
    fprintf(f, "imoabc-map 1\nname hand\nsize 4 3\nresolution 1\ninflation none\n"
               "rect %d %d %d %d\n",
            x0, y0, x1, y1);
    assert_int_equal(fclose(f), 0);
}

/* Cells of that map, row 0 (the bottom) first. */
static void expect_cells(int8_t *want, int x0, int y0, int x1, int y1)
{
    int x, y;
    for (y = 0; y < 3; y++) {
        for (x = 0; x < 4; x++) {
            want[y * 4 + x] = (int8_t)(x >= x0 && x < x1 && y >= y0 && y < y1 ? 100 : 0);
        }
    }
}

/* Handle until n maps have arrived in all, or timeout_ms. */
static int wait_maps(lcm_t *lc, got_t *g, int n, int timeout_ms)
{
    int64_t end = lt_now_us() + (int64_t)timeout_ms * 1000;
    while (g->count < n && lt_now_us() < end) {
        if (lcm_get_fileno(lc) < 0 || lcm_handle_timeout(lc, 20) < 0) {
            return 0;
        }
    }
    return g->count >= n;
}

static int run_status(char *const argv[])
{
    int status;
    pid_t pid = lt_spawn(argv, g_log);
    if (pid <= 0 || waitpid(pid, &status, 0) != pid || !WIFEXITED(status)) {
        return -1;
    }
    return WEXITSTATUS(status);
}

/* What a user gets wrong at start: status and no server. */
static void test_command_line(void **state)
{
    char bad[4096], missing[4096];
    char *help[] = {g_server, (char *)"--help", NULL};
    char *no_map[] = {g_server, NULL};
    char *unknown[] = {g_server, (char *)"--bogus", NULL};
    char *rate[] = {g_server, (char *)"--map", g_map, (char *)"--rate-hz", (char *)"-1", NULL};
    char *unit[] = {g_server, (char *)"--map", g_map, (char *)"--map-unit-m", (char *)"0", NULL};
    char *absent[] = {g_server, (char *)"--map", missing, (char *)"--lcm-url", (char *)"memq://",
                      NULL};
    char *malformed[] = {g_server, (char *)"--map", bad, (char *)"--lcm-url", (char *)"memq://",
                         NULL};
    char *once[] = {g_server, (char *)"--map", g_map, (char *)"--lcm-url", (char *)"memq://",
                    (char *)"--once", (char *)"--quiet", NULL};
    FILE *f;
    (void)state;
    snprintf(missing, sizeof missing, "%s/no-such.map", g_dir);
    snprintf(bad, sizeof bad, "%s/bad.map", g_dir);
    f = fopen(bad, "w");
    assert_non_null(f);
    fputs("imoabc-map 1\nsize 4 3\nresolution nope\n", f);
    assert_int_equal(fclose(f), 0);
    write_map(g_map, 1, 1, 2, 2);

    assert_int_equal(run_status(help), 0);
    assert_int_equal(run_status(no_map), 2);
    assert_int_equal(run_status(unknown), 2);
    assert_int_equal(run_status(rate), 2);
    assert_int_equal(run_status(unit), 2); /* metres per map unit must be > 0 */
    assert_int_equal(run_status(absent), 3);
    assert_int_equal(run_status(malformed), 4);
    /* memq is in-process: --once publishes to nobody and ends, status 0. */
    assert_int_equal(run_status(once), 0);
    assert_int_equal(unlink(bad), 0);
}

static void test_serving(void)
{
    char url[64];
    int port, status;
    lcm_t *lc;
    imoabc_occupancy_map_t_subscription_t *sub;
    got_t got;
    int8_t want[12];
    int64_t first_id, second_id;

    port = lt_free_port();
    assert_true(port > 0);
    snprintf(url, sizeof url, "tcpq://127.0.0.1:%d", port);
    write_map(g_map, 1, 1, 2, 2);
    g_hub = lt_start_hub(g_jar, port, g_log);
    assert_true(g_hub > 0);
    lc = lcm_create(url);
    assert_non_null(lc);
    memset(&got, 0, sizeof got);
    sub = imoabc_occupancy_map_t_subscribe(lc, "IMOABC_MAP", on_map, &got);
    assert_non_null(sub);
    lt_sleep_ms(200); /* subscribed at the hub before the first publish */
    {
        char *argv[] = {g_server, (char *)"--map", g_map, (char *)"--lcm-url", url,
                        (char *)"--rate-hz", (char *)"0", (char *)"--watch-s", (char *)"0.1",
                        NULL};
        g_srv = lt_spawn(argv, g_log);
        assert_true(g_srv > 0);
    }

    /* At start: the file's cells, as worked out by hand. */
    assert_true(wait_maps(lc, &got, 1, 10000));
    expect_cells(want, 1, 1, 2, 2);
    assert_int_equal(got.width, 4);
    assert_int_equal(got.height, 3);
    assert_true(got.resolution == 1.0);
    assert_true(got.unit_m == 0.01); /* a native map: the paper maps' centimetres */
    assert_int_equal(got.num_layers, 0);
    assert_memory_equal(got.cells, want, 12);
    first_id = got.map_id;
    assert_true(first_id != 0);

    /* Asked: the same map again (same id: nothing to replan). */
    assert_int_equal(lcm_publish(lc, "IMOABC_MAP_REQUEST", "", 0), 0);
    assert_true(wait_maps(lc, &got, 2, 5000));
    assert_int_equal(got.map_id, first_id);
    /* No periodic publishing with --rate-hz 0. */
    assert_false(wait_maps(lc, &got, 3, 1200));

    /* The file changes: the new map, with another id. */
    write_map(g_map, 0, 0, 4, 1);
    assert_true(wait_maps(lc, &got, 3, 5000));
    expect_cells(want, 0, 0, 4, 1);
    assert_memory_equal(got.cells, want, 12);
    second_id = got.map_id;
    assert_true(second_id != first_id);

    /* The file turns bad: nothing is published, the server lives on and
     * still answers with the map in force. */
    {
        FILE *f = fopen(g_map, "w");
        assert_non_null(f);
        fputs("imoabc-map 1\nsize 4 3\nresolution 1\nrect 0 0 9\n", f);
        assert_int_equal(fclose(f), 0);
    }
    assert_false(wait_maps(lc, &got, 4, 1200));
    assert_int_equal(waitpid(g_srv, &status, WNOHANG), 0);
    assert_int_equal(lcm_publish(lc, "IMOABC_MAP_REQUEST", "", 0), 0);
    assert_true(wait_maps(lc, &got, 4, 5000));
    assert_int_equal(got.map_id, second_id);
    assert_memory_equal(got.cells, want, 12);

    /* Repaired, and SIGHUP: read again and published. */
    write_map(g_map, 3, 0, 4, 3);
    kill(g_srv, SIGHUP);
    assert_true(wait_maps(lc, &got, 5, 5000));
    expect_cells(want, 3, 0, 4, 3);
    assert_memory_equal(got.cells, want, 12);

    /* The hub restarts: the server reconnects and publishes on its own. */
    imoabc_occupancy_map_t_unsubscribe(lc, sub);
    lcm_destroy(lc);
    lt_stop(g_hub);
    g_hub = -1;
    lt_sleep_ms(300);
    assert_int_equal(waitpid(g_srv, &status, WNOHANG), 0);
    g_hub = lt_start_hub(g_jar, port, g_log);
    assert_true(g_hub > 0);
    lc = lcm_create(url);
    assert_non_null(lc);
    got.count = 0;
    sub = imoabc_occupancy_map_t_subscribe(lc, "IMOABC_MAP", on_map, &got);
    assert_non_null(sub);
    assert_true(wait_maps(lc, &got, 1, 10000));
    assert_memory_equal(got.cells, want, 12);

    /* SIGTERM: a clean stop. */
    kill(g_srv, SIGTERM);
    assert_int_equal(waitpid(g_srv, &status, 0), g_srv);
    g_srv = -1;
    assert_true(WIFEXITED(status) && WEXITSTATUS(status) == 0);
    imoabc_occupancy_map_t_unsubscribe(lc, sub);
    lcm_destroy(lc);
}

/* The smallest distance from p to a blocked cell of g, brute force over
 * the cells within reach (each a closed square). */
static double clearance_at(const imoabc_grid_t *g, imoabc_point_t p, double reach)
{
    const double r = g->resolution;
    const int cx0 = (int)floor((p.x - reach - g->origin_x) / r);
    const int cx1 = (int)floor((p.x + reach - g->origin_x) / r);
    const int cy0 = (int)floor((p.y - reach - g->origin_y) / r);
    const int cy1 = (int)floor((p.y + reach - g->origin_y) / r);
    int cx, cy;
    double best = reach;
    for (cy = cy0; cy <= cy1; cy++) {
        for (cx = cx0; cx <= cx1; cx++) {
            double x0 = g->origin_x + cx * r, y0 = g->origin_y + cy * r, dx, dy;
            int outside = cx < 0 || cy < 0 || cx >= g->width || cy >= g->height;
            if (!outside && !g->blocked[(size_t)cy * (size_t)g->width + (size_t)cx]) {
                continue;
            }
            dx = p.x < x0 ? x0 - p.x : (p.x > x0 + r ? p.x - x0 - r : 0.0);
            dy = p.y < y0 ? y0 - p.y : (p.y > y0 + r ? p.y - y0 - r : 0.0);
            if (hypot(dx, dy) < best) {
                best = hypot(dx, dy);
            }
        }
    }
    return best;
}

/* The map server on the bundled ROS map feeds a daemon that is told
 * nothing of units: it takes the metre from the message (at the paper
 * maps' 0.01 m a unit it would refuse the map: the robot's 0.0459 m radius
 * would be 92 cells of 5 cm). The Pareto set it plans from (3, 3) to
 * (12, 12) m is checked here on the map read from the file: ends, length
 * at least the straight line, every segment free, and every point at least
 * the default robot's clearance from every obstacle. */
static void test_feeds_daemon_from_ros(void)
{
    char url[64];
    int port, i, k;
    lcm_t *lc;
    lt_collector_t col;
    imoabc_plan_request_t req;
    imoabc_map_info_t info;
    imoabc_map_error_t merr;
    imoabc_grid_t grid;
    imoabc_robot_t robot;
    void *buf;
    size_t n;
    int len;
    int64_t end;
    double radius;

    imoabc_robot_default(&robot);
    /* The circle about P that holds the body box (docs/model.md). */
    radius = hypot(0.5 * robot.body_length_m + robot.centroid_offset_m, 0.5 * robot.body_width_m);
    assert_int_equal(imoabc_map_probe(ROS_MAP, &info, &merr), IMOABC_OK);
    n = imoabc_grid_size(info.width, info.height);
    buf = malloc(n);
    assert_non_null(buf);
    assert_int_equal(imoabc_grid_init(&grid, info.width, info.height, info.resolution,
                                      info.origin_x, info.origin_y, buf, n),
                     IMOABC_OK);
    assert_int_equal(imoabc_map_load(ROS_MAP, &info, &grid, &merr), IMOABC_OK);

    port = lt_free_port();
    assert_true(port > 0);
    snprintf(url, sizeof url, "tcpq://127.0.0.1:%d", port);
    g_hub = lt_start_hub(g_jar, port, g_log);
    assert_true(g_hub > 0);
    lc = lcm_create(url);
    assert_non_null(lc);
    memset(&col, 0, sizeof col);
    lt_collector_subscribe(&col, lc);
    {
        char *argv[] = {g_daemon, (char *)"--lcm-url", url, NULL};
        g_pd = lt_spawn(argv, g_log);
        assert_true(g_pd > 0);
    }
    lt_sleep_ms(300);
    {
        char *argv[] = {g_server, (char *)"--map", (char *)ROS_MAP, (char *)"--lcm-url", url,
                        NULL};
        g_srv = lt_spawn(argv, g_log);
        assert_true(g_srv > 0);
    }
    end = lt_now_us() + 20000000;
    while (col.map_accepted == 0 && lt_now_us() < end) {
        assert_true(lcm_handle_timeout(lc, 50) >= 0);
    }
    assert_int_equal(col.map_accepted, 1);

    lt_request_default(&req, 7);
    req.start_from_robot = 0;
    req.start_x = 3.0;
    req.start_y = 3.0;
    req.goal_x = 12.0;
    req.goal_y = 12.0;
    req.follow = IMOABC_PLAN_REQUEST_T_FOLLOW_NONE; /* plan only: no robot here */
    {
        void *enc = lt_encode_request(&req, &len);
        assert_non_null(enc);
        assert_int_equal(lcm_publish(lc, "IMOABC_PLAN_REQUEST", enc, (unsigned)len), 0);
        free(enc);
    }
    end = lt_now_us() + 30000000;
    while (col.pareto_count == 0 && lt_now_us() < end) {
        assert_true(lcm_handle_timeout(lc, 50) >= 0);
    }
    assert_int_equal(col.pareto_count, 1);
    assert_true(col.last_set->request_id == 7);
    assert_true(col.last_set->status == IMOABC_PARETO_SET_T_STATUS_DONE ||
                col.last_set->status == IMOABC_PARETO_SET_T_STATUS_DEADLINE);
    assert_true(col.last_set->num_paths >= 1);
    for (i = 0; i < col.last_set->num_paths; i++) {
        const imoabc_pareto_path_t *p = &col.last_set->paths[i];
        imoabc_path_t path;
        assert_int_equal(imoabc_lcm_path_from_msg(p, &path), IMOABC_OK);
        assert_true(fabs(p->x[0] - 3.0) < 1e-9 && fabs(p->y[0] - 3.0) < 1e-9);
        assert_true(fabs(p->x[p->num_points - 1] - 12.0) < 1e-9);
        assert_true(fabs(p->y[p->num_points - 1] - 12.0) < 1e-9);
        assert_true(p->length >= hypot(9.0, 9.0) - 1e-9);
        assert_true(checker_path_free(&grid, &path));
        for (k = 0; k + 1 < path.count; k++) {
            imoabc_point_t a = path.pt[k], b = path.pt[k + 1];
            int j, steps = (int)ceil(hypot(b.x - a.x, b.y - a.y) / 0.005) + 1;
            for (j = 0; j <= steps; j++) {
                imoabc_point_t q;
                q.x = a.x + (b.x - a.x) * j / steps;
                q.y = a.y + (b.y - a.y) * j / steps;
                assert_true(clearance_at(&grid, q, 2.0 * radius) >= radius - 1e-6);
            }
        }
    }

    /* imoabc-params against this daemon: applied (0), refused whole with
     * the numbers (3: 5 m is 100 cells of 5 cm), and with the daemon gone
     * no answer (4). */
    {
        char *ok[] = {g_params, (char *)"--lcm-url", url, (char *)"--robot-radius",
                      (char *)"0.2", (char *)"--mode", (char *)"paper", (char *)"--quiet", NULL};
        char *big[] = {g_params, (char *)"--lcm-url", url, (char *)"--robot-radius",
                       (char *)"5", NULL};
        char *none[] = {g_params, (char *)"--lcm-url", url, (char *)"--deadline-ms",
                        (char *)"10", (char *)"--timeout", (char *)"0.5", NULL};
        int params_before = col.params_applied;
        assert_int_equal(run_status(ok), 0);
        end = lt_now_us() + 5000000;
        while (col.params_applied == params_before && lt_now_us() < end) {
            assert_true(lcm_handle_timeout(lc, 50) >= 0);
        }
        assert_non_null(strstr(col.last_params_reason,
                               "applied: deadline 0 ms (0 = none), robot radius 0.2 map units, "
                               "safety layers the map's layers, the paper's IMO-ABC"));
        assert_int_equal(run_status(big), 3);
        lt_stop(g_pd);
        g_pd = -1;
        assert_int_equal(run_status(none), 4);
    }
    lt_stop(g_srv);
    g_srv = -1;
    lt_collector_free(&col);
    lcm_destroy(lc);
    lt_stop(g_hub);
    g_hub = -1;
    free(buf);
}

static int stop_started(void **state)
{
    (void)state;
    lt_stop(g_srv);
    lt_stop(g_pd);
    lt_stop(g_hub);
    g_srv = g_pd = g_hub = -1;
    return 0;
}

static void test_skip_or_run(void **state)
{
    (void)state;
    if (!lt_have_java(g_jar)) {
        fprintf(stderr, "java or %s missing: skipped\n", g_jar);
        skip();
    }
    test_serving();
}

static void test_ros_skip_or_run(void **state)
{
    (void)state;
    if (!lt_have_java(g_jar)) {
        fprintf(stderr, "java or %s missing: skipped\n", g_jar);
        skip();
    }
    test_feeds_daemon_from_ros();
}

int main(int argc, char **argv)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_command_line),
        cmocka_unit_test_teardown(test_skip_or_run, stop_started),
        cmocka_unit_test_teardown(test_ros_skip_or_run, stop_started),
    };
    char *slash;
    (void)argc;
    if (getenv("LCM_JAR") != NULL) {
        g_jar = getenv("LCM_JAR");
    }
    signal(SIGPIPE, SIG_IGN);
    snprintf(g_dir, sizeof g_dir, "%s", argv[0]);
    slash = strrchr(g_dir, '/');
    if (slash != NULL) {
        *slash = '\0';
    } else {
        snprintf(g_dir, sizeof g_dir, ".");
    }
    /* build/tests/test_lcm_map_server -> build/bin/imoabc-map-server */
    snprintf(g_server, sizeof g_server, "%s/../bin/imoabc-map-server", g_dir);
    snprintf(g_daemon, sizeof g_daemon, "%s/../bin/imoabc-plannerd", g_dir);
    snprintf(g_params, sizeof g_params, "%s/../bin/imoabc-params", g_dir);
    snprintf(g_log, sizeof g_log, "%s/test_lcm_map_server.log", g_dir);
    snprintf(g_map, sizeof g_map, "%s/map-server.map", g_dir);
    remove(g_log);
    return cmocka_run_group_tests_name("lcm_map_server", tests, NULL, NULL);
}
