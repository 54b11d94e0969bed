/*
 * integration_sim.c - imoabc-sim as a process over tcpq on 127.0.0.1:
 * command hygiene and the collision stop.
 *
 * Starts a tcpq hub and the simulator (both by fork/exec, both stopped by
 * PID), on a map the test writes: 500 x 500 units, a wall at x in [200, 260],
 * the robot at (100, 250) heading +x. Then, over LCM:
 *   0. the map message carries the file's frozen nadir;
 *   1. a NaN wheel command is rejected: the robot does not move;
 *   2. a command far beyond the wheel limit is clamped: the reported speed
 *      never exceeds R * max_wheel_speed (45 units/s) and the robot moves;
 *   3. driving on at 20 rad/s into the wall: the collision flag comes up
 *      with the body's front (P.x + 2 units) at the wall face x = 200, and
 *      the robot stays stopped although commands keep coming;
 *   4. on SIGTERM the simulator exits with status 2 (it collided).
 * And imoabc-goal as a process: Pareto sets whose counts lie (a huge point
 * count, a negative path count) are skipped with a note; it neither
 * crashes nor acts on them, and ends at its timeout (status 4). With the
 * daemon too: a goal whose robot another client's goal takes over says so
 * and exits 5 (superseded) at once, and the other goal is reached.
 * The simulator's command watchdog (--wheel-timeout): at rest within the
 * watchdog time and the braking after commands stop, and across a hub
 * outage. Robots of a fleet (--channel-prefix, --other-robots): two placed
 * overlapping both report the collision at once, two placed 0.5 units
 * apart never do, and one driven into another stops with its front at the
 * other's back. Moving obstacles (--moving-obstacle): a box that comes
 * onto the straight path forces a replan and the robot arrives around it
 * (P kept clear of the box, checked from the recorded states); a box
 * onto the goal fails the goal at once with the reason; a box onto a
 * robot standing still is a collision. Skips when Java or lcm.jar is
 * missing.
 */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>

#include <arpa/inet.h>
#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <netinet/in.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <lcm/lcm.h>

#include "imoabc_occupancy_map_t.h"
#include "imoabc_pareto_set_t.h"
#include "imoabc_plan_request_t.h"
#include "imoabc_planner_status_t.h"
#include "imoabc_robot_state_t.h"
#include "imoabc_wheel_speeds_t.h"

#define LCM_JAR "/usr/share/java/lcm.jar"

static char g_dir[512];   /* directory of this binary */
static char g_map[600];
static char g_log[600];

typedef struct {
    imoabc_robot_state_t last;
    int have;
    double max_v;
    int maps, map_has_nadir;
    double map_nadir_length, map_nadir_safety;
} seen_t;

static void on_map(const lcm_recv_buf_t *rbuf, const char *channel,
                   const imoabc_occupancy_map_t *m, void *user)
{
    seen_t *s = (seen_t *)user;

    (void)rbuf;
    (void)channel;
    s->maps++;
    s->map_has_nadir = m->has_nadir;
    s->map_nadir_length = m->nadir_length;
    s->map_nadir_safety = m->nadir_safety;
}

static void sleep_s(double s)
{
    struct timespec ts;

    ts.tv_sec = (time_t)s;
    ts.tv_nsec = (long)((s - (double)ts.tv_sec) * 1e9);
    nanosleep(&ts, NULL);
}

static double mono_s(void)
{
    struct timespec ts;

    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static int port_open(int port)
{
    struct sockaddr_in a;
    int fd = socket(AF_INET, SOCK_STREAM, 0), ok;

    if (fd < 0) {
        return 0;
    }
    memset(&a, 0, sizeof a);
    a.sin_family = AF_INET;
    a.sin_port = htons((uint16_t)port);
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    ok = connect(fd, (struct sockaddr *)&a, sizeof a) == 0;
    close(fd);
    return ok;
}

/* Every process a test starts, so that the teardown stops what a failed
 * assertion left running (a test that starts a server stops it). */
#define MAX_SPAWNED 16
static pid_t g_spawned[MAX_SPAWNED];

static void remember(pid_t pid, int add)
{
    int i;

    for (i = 0; i < MAX_SPAWNED; ++i) {
        if (add ? g_spawned[i] == 0 : g_spawned[i] == pid) {
            g_spawned[i] = add ? pid : 0;
            return;
        }
    }
}

static pid_t spawn(char *const argv[], const char *out_path)
{
    pid_t pid = fork();

    if (pid == 0) {
        int fd = open(out_path != NULL ? out_path : "/dev/null", O_WRONLY | O_CREAT | O_TRUNC,
                      0644);
        if (fd >= 0) {
            dup2(fd, 1);
            dup2(fd, 2);
            close(fd);
        }
        execvp(argv[0], argv);
        _exit(127);
    }
    if (pid > 0) {
        remember(pid, 1);
    }
    return pid;
}

/* 1 when pid has exited, its status in *status; a reaped PID is forgotten,
 * so that nothing later signals a number the system may have reused. */
static int reaped(pid_t pid, int *status)
{
    if (pid > 0 && waitpid(pid, status, WNOHANG) == pid) {
        remember(pid, 0);
        return 1;
    }
    return 0;
}

static int stop(pid_t pid, int sig)
{
    int status = -1, i;

    if (pid <= 0) {
        return -1;
    }
    remember(pid, 0);
    kill(pid, sig);
    for (i = 0; i < 50; ++i) {
        if (waitpid(pid, &status, WNOHANG) == pid) {
            return status;
        }
        sleep_s(0.1);
    }
    kill(pid, SIGKILL);
    waitpid(pid, &status, 0);
    return status;
}

static void on_state(const lcm_recv_buf_t *rbuf, const char *channel,
                     const imoabc_robot_state_t *m, void *user)
{
    seen_t *s = (seen_t *)user;

    (void)rbuf;
    (void)channel;
    s->last = *m;
    s->have = 1;
    s->max_v = fmax(s->max_v, fabs(m->v));
}

/* Publish (w1, w2) at 20 Hz for secs seconds while handling state; stop
 * early when until_collision and the flag is up. */
static void drive(lcm_t *lc, seen_t *s, double w1, double w2, double secs, int until_collision)
{
    double t0 = mono_s(), next = t0;

    while (mono_s() - t0 < secs) {
        if (mono_s() >= next) {
            imoabc_wheel_speeds_t m;
            memset(&m, 0, sizeof m);
            m.w1 = w1;
            m.w2 = w2;
            imoabc_wheel_speeds_t_publish(lc, "IMOABC_WHEEL_SPEEDS", &m);
            next += 0.05;
        }
        lcm_handle_timeout(lc, 10);
        if (until_collision && s->have && s->last.collision) {
            return;
        }
    }
}

static void write_map(void)
{
    FILE *f = fopen(g_map, "w");

    assert_non_null(f);
    fputs("imoabc-map 1\nname sim-test\nsize 500 500\nresolution 10\norigin 0 0\n"
          "start 100 250\ngoal 400 250\nnadir 900.5 42.25\nrect 200 0 260 500\n",
          f);
    fclose(f);
}

static int file_has(const char *path, const char *needle)
{
    char line[512];
    FILE *f = fopen(path, "r");
    int found = 0;

    if (f == NULL) {
        return 0;
    }
    while (!found && fgets(line, sizeof line, f) != NULL) {
        found = strstr(line, needle) != NULL;
    }
    fclose(f);
    return found;
}

/* Start a tcpq hub of our own on a free port; its URL into url.
 *
 * Other tests may start hubs at the same time, and a port free when
 * checked may be taken before our hub binds it. The hub then logs a
 * BindException and keeps running; a hub that listens logs a "clients"
 * line each second. Wait for one or the other; on a loss, next port. */
/* The tests that need a tcpq hub are skipped where LCM's Java hub cannot
 * run (cmocka's skip() ends the test from here). */
static void skip_without_hub(void)
{
    if (access(LCM_JAR, R_OK) != 0 || system("java -version >/dev/null 2>&1") != 0) {
        skip();
    }
}

static pid_t start_hub(char *url, size_t url_len, const char *hub_log)
{
    char port_s[16];
    char *hub_argv[6];
    pid_t hub = -1;
    int port = 0, p, i, status;

    for (p = 18300 + (int)(getpid() % 400); p < 18800 && port == 0; ++p) {
        int ours = 0;
        if (port_open(p)) {
            continue;
        }
        snprintf(port_s, sizeof port_s, "%d", p);
        hub_argv[0] = "java"; hub_argv[1] = "-cp"; hub_argv[2] = LCM_JAR;
        hub_argv[3] = "lcm.lcm.TCPService"; hub_argv[4] = port_s; hub_argv[5] = NULL;
        hub = spawn(hub_argv, hub_log);
        assert_true(hub > 0);
        for (i = 0; i < 100; ++i) {
            if (file_has(hub_log, "Exception")) {
                break;
            }
            if (reaped(hub, &status)) {
                hub = -1; /* exited: nothing to stop */
                break;
            }
            if (file_has(hub_log, "clients") && port_open(p)) {
                ours = 1;
                break;
            }
            sleep_s(0.1);
        }
        if (ours) {
            port = p;
        } else {
            stop(hub, SIGTERM);
            hub = -1;
        }
    }
    if (port == 0) {
        fail_msg("no tcpq hub of ours came up");
    }
    snprintf(url, url_len, "tcpq://127.0.0.1:%d", port);
    return hub;
}

static void test_sim_process(void **state)
{
    char url[64], sim[700], hub_log[600];
    char *sim_argv[12];
    pid_t hub, simp;
    lcm_t *lc;
    seen_t seen;
    imoabc_robot_state_t_subscription_t *sub;
    imoabc_occupancy_map_t_subscription_t *map_sub;
    int i, status;
    double x0, xs;

    (void)state;
    skip_without_hub();
    snprintf(hub_log, sizeof hub_log, "%s/integration_sim.hub.log", g_dir);
    snprintf(sim, sizeof sim, "%s/../bin/imoabc-sim", g_dir);
    assert_int_equal(access(sim, X_OK), 0);
    write_map();

    hub = start_hub(url, sizeof url, hub_log);

    sim_argv[0] = sim; sim_argv[1] = "--map"; sim_argv[2] = g_map;
    sim_argv[3] = "--lcm-url"; sim_argv[4] = url; sim_argv[5] = "--map-rate-hz";
    sim_argv[6] = "5"; sim_argv[7] = NULL;
    simp = spawn(sim_argv, g_log);
    assert_true(simp > 0);

    memset(&seen, 0, sizeof seen);
    lc = lcm_create(url);
    assert_non_null(lc);
    assert_true(lcm_get_fileno(lc) >= 0);
    sub = imoabc_robot_state_t_subscribe(lc, "IMOABC_ROBOT_STATE", on_state, &seen);
    assert_non_null(sub);
    map_sub = imoabc_occupancy_map_t_subscribe(lc, "IMOABC_MAP", on_map, &seen);
    assert_non_null(map_sub);
    for (i = 0; i < 100 && (!seen.have || seen.maps == 0); ++i) {
        lcm_handle_timeout(lc, 50);
    }
    /* 0. The map carries the file's frozen nadir, as imoabc-plan uses it. */
    assert_true(seen.maps > 0);
    assert_int_equal(seen.map_has_nadir, 1);
    assert_true(seen.map_nadir_length == 900.5 && seen.map_nadir_safety == 42.25);
    imoabc_occupancy_map_t_unsubscribe(lc, map_sub);
    if (!seen.have) {
        stop(simp, SIGTERM);
        stop(hub, SIGTERM);
        fail_msg("no robot state from the simulator");
    }
    x0 = seen.last.x;
    assert_true(fabs(x0 - 100.0) < 1e-9);

    /* 1. NaN: rejected, the robot stays put. */
    drive(lc, &seen, NAN, 1.0, 0.5, 0);
    assert_true(fabs(seen.last.x - x0) < 1e-9);
    assert_true(file_has(g_log, "rejected"));

    /* 2. Far beyond the limit: clamped to 30 rad/s, v <= 0.45 m/s = 45 u/s. */
    drive(lc, &seen, 1000.0, 1000.0, 0.4, 0);
    assert_true(seen.last.x > x0 + 1.0);
    assert_true(seen.max_v <= 45.0 + 1e-6);
    assert_true(file_has(g_log, "clamped"));

    /* 3. On into the wall at x = 200. */
    drive(lc, &seen, 20.0, 20.0, 8.0, 1);
    assert_int_equal(seen.last.collision, 1);
    /* The body's front is 2 units ahead of P (L / 2 - d). One 5 ms step at
     * up to 45 units/s moves 0.23 units. */
    assert_true(fabs(seen.last.x + 2.0 - 200.0) < 0.3);
    xs = seen.last.x;
    drive(lc, &seen, 20.0, 20.0, 0.6, 0);
    assert_true(fabs(seen.last.x - xs) < 1e-9);
    assert_true(fabs(seen.last.v) < 1e-12);
    assert_int_equal(seen.last.collision, 1);
    assert_true(file_has(g_log, "COLLISION"));

    imoabc_robot_state_t_unsubscribe(lc, sub);
    lcm_destroy(lc);

    /* 4. Clean shutdown with the verdict in the exit status. */
    status = stop(simp, SIGTERM);
    assert_true(WIFEXITED(status));
    assert_int_equal(WEXITSTATUS(status), 2);
    stop(hub, SIGTERM);
}

/* The hub again on url's port (after the test killed it), its output in a
 * fresh hub_log; -1 when it does not listen within 10 s. */
static pid_t restart_hub(const char *url, const char *hub_log)
{
    const char *colon = strrchr(url, ':');
    char port_s[16];
    char *hub_argv[6];
    pid_t hub;
    int i, status;

    assert_non_null(colon);
    snprintf(port_s, sizeof port_s, "%s", colon + 1);
    (void)unlink(hub_log);
    hub_argv[0] = "java"; hub_argv[1] = "-cp"; hub_argv[2] = LCM_JAR;
    hub_argv[3] = "lcm.lcm.TCPService"; hub_argv[4] = port_s; hub_argv[5] = NULL;
    hub = spawn(hub_argv, hub_log);
    assert_true(hub > 0);
    for (i = 0; i < 100; ++i) {
        if (file_has(hub_log, "clients") && port_open(atoi(port_s))) {
            return hub;
        }
        if (file_has(hub_log, "Exception") || reaped(hub, &status)) {
            break;
        }
        sleep_s(0.1);
    }
    stop(hub, SIGTERM);
    return -1;
}

/* Wheel commands (w, w) at 20 Hz for secs seconds while handling state;
 * returns when the last one went out. */
static double drive_straight(lcm_t *lc, double w, double secs)
{
    double t0 = mono_s(), next = t0, last = t0;

    while (mono_s() - t0 < secs) {
        if (mono_s() >= next) {
            imoabc_wheel_speeds_t m;
            memset(&m, 0, sizeof m);
            m.w1 = w;
            m.w2 = w;
            imoabc_wheel_speeds_t_publish(lc, "IMOABC_WHEEL_SPEEDS", &m);
            last = mono_s();
            next += 0.05;
        }
        lcm_handle_timeout(lc, 5);
    }
    return last;
}

/* The simulator's command watchdog (--wheel-timeout S): wheels commanded
 * to zero when no command came for S seconds, then braked at the motors'
 * acceleration (60 rad/s^2 by default).
 *   1. commands stop: the robot still moves at S / 2 and is at rest by
 *      S + its braking time (10 rad/s: 0.17 s) + 0.25 s for scheduling;
 *   2. the hub killed while the robot drives and restarted 1 s later: the
 *      robot heard nothing meanwhile, so it stopped by its watchdog; when
 *      its states come again it is at rest, having gone no farther than
 *      the distance of S and the braking (at 15 units/s: 8.5 units; 30
 *      and more without a watchdog over the 2 s the outage lasts). */
static void test_sim_watchdog(void **state)
{
    const double timeout = 0.4, w = 10.0, speed = 15.0; /* R w = 0.15 m/s = 15 units/s */
    const double brake = w / 60.0;
    char url[64], sim[700], hub_log[600], sim_log[600];
    char *sim_argv[12];
    pid_t hub, simp;
    lcm_t *lc;
    seen_t seen;
    imoabc_robot_state_t_subscription_t *sub;
    double t_last, t_stop = -1.0, x_kill, moving_mid = -1.0;
    int i;

    (void)state;
    skip_without_hub();
    snprintf(hub_log, sizeof hub_log, "%s/integration_watchdog.hub.log", g_dir);
    snprintf(sim_log, sizeof sim_log, "%s/integration_watchdog.sim.log", g_dir);
    snprintf(sim, sizeof sim, "%s/../bin/imoabc-sim", g_dir);
    assert_int_equal(access(sim, X_OK), 0);
    write_map();
    hub = start_hub(url, sizeof url, hub_log);
    sim_argv[0] = sim; sim_argv[1] = "--map"; sim_argv[2] = g_map;
    sim_argv[3] = "--lcm-url"; sim_argv[4] = url; sim_argv[5] = "--wheel-timeout";
    sim_argv[6] = "0.4"; sim_argv[7] = "--rate-hz"; sim_argv[8] = "100"; sim_argv[9] = NULL;
    simp = spawn(sim_argv, sim_log);
    assert_true(simp > 0);

    memset(&seen, 0, sizeof seen);
    lc = lcm_create(url);
    assert_non_null(lc);
    sub = imoabc_robot_state_t_subscribe(lc, "IMOABC_ROBOT_STATE", on_state, &seen);
    for (i = 0; i < 100 && !seen.have; ++i) {
        lcm_handle_timeout(lc, 50);
    }
    assert_true(seen.have);

    /* 1. Commands stop. */
    t_last = drive_straight(lc, w, 1.0);
    assert_true(seen.last.v > 0.5 * speed);
    while (mono_s() - t_last < 2.0 && t_stop < 0.0) {
        lcm_handle_timeout(lc, 5);
        if (moving_mid < 0.0 && mono_s() - t_last >= 0.5 * timeout) {
            moving_mid = seen.last.v;
        }
        if (seen.last.v == 0.0 && seen.last.w == 0.0) {
            t_stop = mono_s() - t_last;
        }
    }
    print_message("watchdog %.2f s: at rest %.3f s after the last command (braking %.3f s)\n",
                  timeout, t_stop, brake);
    assert_true(moving_mid > 0.0);
    assert_true(t_stop > 0.0);
    assert_true(t_stop <= timeout + brake + 0.25);

    /* 2. Across a hub outage. */
    (void)drive_straight(lc, w, 1.0);
    x_kill = seen.last.x;
    assert_true(seen.last.v > 0.5 * speed);
    imoabc_robot_state_t_unsubscribe(lc, sub);
    lcm_destroy(lc);
    stop(hub, SIGKILL);
    sleep_s(1.0);
    hub = restart_hub(url, hub_log);
    assert_true(hub > 0);
    lc = lcm_create(url);
    assert_non_null(lc);
    seen.have = 0;
    sub = imoabc_robot_state_t_subscribe(lc, "IMOABC_ROBOT_STATE", on_state, &seen);
    for (i = 0; i < 200 && !seen.have; ++i) {
        lcm_handle_timeout(lc, 20);
    }
    assert_true(seen.have);
    print_message("hub outage: the robot at rest %.2f units beyond where it was at the kill "
                  "(v %.3f)\n", seen.last.x - x_kill, seen.last.v);
    assert_true(seen.last.v == 0.0);
    assert_true(seen.last.x - x_kill <= speed * (timeout + brake) + 2.0);

    imoabc_robot_state_t_unsubscribe(lc, sub);
    lcm_destroy(lc);
    stop(simp, SIGTERM);
    stop(hub, SIGTERM);
}

/* Start imoabc-goal (next to this binary) on url towards goal "X,Y",
 * giving up after timeout_s; its output in log, emptied first (a log left
 * by an earlier run would be read before the child truncates it). */
static pid_t spawn_goal(const char *url, const char *goal, const char *timeout_s,
                        const char *log)
{
    char bin[700];
    char *argv[8];
    pid_t pid;

    snprintf(bin, sizeof bin, "%s/../bin/imoabc-goal", g_dir);
    assert_int_equal(access(bin, X_OK), 0);
    (void)unlink(log);
    argv[0] = bin; argv[1] = "--lcm-url"; argv[2] = (char *)(uintptr_t)url;
    argv[3] = "--goal"; argv[4] = (char *)(uintptr_t)goal; argv[5] = "--timeout";
    argv[6] = (char *)(uintptr_t)timeout_s; argv[7] = NULL;
    pid = spawn(argv, log);
    assert_true(pid > 0);
    return pid;
}

/* The requests a test's stand-in daemon has heard. */
typedef struct {
    imoabc_plan_request_t req[4];
    int n;
} requests_t;

static void on_request(const lcm_recv_buf_t *rbuf, const char *channel,
                       const imoabc_plan_request_t *m, void *user)
{
    requests_t *r = (requests_t *)user;

    (void)rbuf;
    (void)channel;
    if (r->n < 4) {
        r->req[r->n++] = *m;
    }
}

/* A test playing the daemon for one imoabc-goal on a hub: what it hears,
 * and the robot state and planner status (a map in force) it reports. */
typedef struct {
    lcm_t *lc;
    imoabc_plan_request_t_subscription_t *sub;
    requests_t heard;
    imoabc_robot_state_t rs;
    imoabc_planner_status_t st;
    pid_t goal;
} stand_in_t;

/* Connect to url and start imoabc-goal with args after its --lcm-url
 * (at most 6, NULL-terminated), its output in log; the robot stands at
 * (100, 250). */
static void stand_in_start(stand_in_t *si, const char *url, const char *const *args,
                           const char *log)
{
    char bin[700];
    char *argv[10];
    int k;

    memset(si, 0, sizeof *si);
    si->lc = lcm_create(url);
    assert_non_null(si->lc);
    si->sub = imoabc_plan_request_t_subscribe(si->lc, "IMOABC_PLAN_REQUEST", on_request,
                                              &si->heard);
    assert_non_null(si->sub);
    snprintf(bin, sizeof bin, "%s/../bin/imoabc-goal", g_dir);
    argv[0] = bin;
    argv[1] = "--lcm-url";
    argv[2] = (char *)(uintptr_t)url;
    for (k = 0; k < 6 && args[k] != NULL; ++k) {
        argv[3 + k] = (char *)(uintptr_t)args[k];
    }
    argv[3 + k] = NULL;
    (void)unlink(log);
    si->goal = spawn(argv, log);
    assert_true(si->goal > 0);
    si->rs.x = 100.0;
    si->rs.y = 250.0;
    si->st.channel = "";
    si->st.reason = "";
    si->st.request_id = -1;
    si->st.map_id = 1;
    si->st.distance_to_goal = -1.0;
}

/* Report the robot and the map in force until imoabc-goal has sent n
 * requests (8 s at most). */
static void stand_in_until_requests(stand_in_t *si, int n)
{
    int i;

    for (i = 0; i < 80 && si->heard.n < n; ++i) {
        assert_int_equal(imoabc_robot_state_t_publish(si->lc, "IMOABC_ROBOT_STATE", &si->rs), 0);
        assert_int_equal(
            imoabc_planner_status_t_publish(si->lc, "IMOABC_PLANNER_STATUS", &si->st), 0);
        (void)lcm_handle_timeout(si->lc, 100);
    }
}

static void stand_in_close(stand_in_t *si)
{
    imoabc_plan_request_t_unsubscribe(si->lc, si->sub);
    lcm_destroy(si->lc);
}

/* Answer request id with a Pareto set of one path of n points (x, y),
 * following index follow (-1: none), or with no path when n is 0. */
static void stand_in_answer(stand_in_t *si, int64_t id, double *x, double *y, int32_t n,
                            double length, int32_t follow)
{
    imoabc_pareto_path_t path;
    imoabc_pareto_set_t set;

    memset(&set, 0, sizeof set);
    memset(&path, 0, sizeof path);
    path.num_points = n;
    path.x = x;
    path.y = y;
    path.length = length;
    set.num_paths = n > 0 ? 1 : 0;
    set.paths = &path;
    set.follow_index = follow;
    set.status = n > 0 ? IMOABC_PARETO_SET_T_STATUS_DONE : IMOABC_PARETO_SET_T_STATUS_NO_PATH;
    set.request_id = id;
    assert_int_equal(imoabc_pareto_set_t_publish(si->lc, "IMOABC_PARETO_SET", &set), 0);
}

/* End a stand-in test: close si, stop imoabc-goal when it has not ended
 * by itself (done 0) and the hub, both by PID. Asserts that it ended by
 * itself, with exit code want. */
static void stand_in_expect_exit(stand_in_t *si, pid_t hub, int done, int status, int want)
{
    stand_in_close(si);
    if (!done) {
        status = stop(si->goal, SIGTERM);
    }
    stop(hub, SIGTERM);
    assert_true(done);
    assert_true(WIFEXITED(status));
    assert_int_equal(WEXITSTATUS(status), want);
}

/* Start a hub and imoabc-goal with args (see stand_in_start), its output
 * in integration_TAG.log (the path into goal_log), and report the robot
 * and the map until its first request comes. Returns the hub's PID. */
static pid_t stand_in_begin(stand_in_t *si, const char *tag, const char *const *args,
                            char *goal_log, size_t len)
{
    char url[64], hub_log[600];
    pid_t hub;

    snprintf(hub_log, sizeof hub_log, "%s/integration_%s.hub.log", g_dir, tag);
    snprintf(goal_log, len, "%s/integration_%s.log", g_dir, tag);
    hub = start_hub(url, sizeof url, hub_log);
    stand_in_start(si, url, args, goal_log);
    stand_in_until_requests(si, 1);
    assert_int_equal(si->heard.n, 1);
    return hub;
}

/* A map file text in the test directory, its path into path. */
static void write_test_map(char *path, size_t len, const char *name, const char *text)
{
    FILE *f;

    snprintf(path, len, "%s/%s", g_dir, name);
    f = fopen(path, "w");
    assert_non_null(f);
    assert_true(fputs(text, f) >= 0);
    assert_int_equal(fclose(f), 0);
}

/* With --map, imoabc-goal first asks only for a plan, checks which path
 * the body fits along, then asks the daemon to follow that path's index.
 * The second request must plan from the start the first set was planned
 * from, not from where the robot has got to meanwhile, nor from the last
 * state the client saw (the daemon planned from its own, dead-reckoned
 * pose, here (101, 250.5)): only the same start gives the same set, in
 * which the index means the path that was checked. Here the test plays
 * the daemon and moves the robot between the two requests. */
static void test_goal_follow_request_keeps_start(void **state)
{
    char goal_log[600], map[600];
    double x[2] = {101.0, 400.0}, y[2] = {250.5, 250.0};
    const char *args[5];
    stand_in_t si;
    pid_t hub;

    (void)state;
    skip_without_hub();
    write_test_map(map, sizeof map, "integration_keep.map",
                   "imoabc-map 1\nname open\nsize 500 500\nresolution 10\nstart 100 250\n"
                   "goal 400 250\n");
    args[0] = "--map"; args[1] = map; args[2] = "--timeout"; args[3] = "8"; args[4] = NULL;
    hub = stand_in_begin(&si, "keep", args, goal_log, sizeof goal_log);
    /* Plan only, as asked: one path, along which the body fits. */
    assert_int_equal(si.heard.req[0].follow, IMOABC_PLAN_REQUEST_T_FOLLOW_NONE);
    stand_in_answer(&si, si.heard.req[0].request_id, x, y, 2, 300.0, -1);
    /* Then the robot moves on. */
    si.rs.x = 130.0;
    si.rs.y = 262.0;
    stand_in_until_requests(&si, 2);
    stand_in_close(&si);
    (void)stop(si.goal, SIGTERM);
    stop(hub, SIGTERM);
    assert_int_equal(si.heard.n, 2);
    assert_true(si.heard.req[0].start_from_robot == 1);
    assert_true(si.heard.req[0].start_x == 100.0 && si.heard.req[0].start_y == 250.0);
    assert_int_equal(si.heard.req[1].follow, IMOABC_PLAN_REQUEST_T_FOLLOW_INDEX);
    assert_int_equal(si.heard.req[1].follow_index, 0);
    assert_int_equal(si.heard.req[1].seed, si.heard.req[0].seed);
    assert_true(si.heard.req[1].start_from_robot == 0);
    assert_true(si.heard.req[1].start_x == 101.0 && si.heard.req[1].start_y == 250.5);
}

/* Publish st every 100 ms, up to n times, until imoabc-goal ends (1, and
 * its wait status in *status) or not (0). */
static int goal_ends_within(stand_in_t *si, int n, int *status)
{
    int i;

    for (i = 0; i < n; ++i) {
        assert_int_equal(
            imoabc_planner_status_t_publish(si->lc, "IMOABC_PLANNER_STATUS", &si->st), 0);
        assert_int_equal(imoabc_robot_state_t_publish(si->lc, "IMOABC_ROBOT_STATE", &si->rs), 0);
        sleep_s(0.1);
        if (reaped(si->goal, status)) {
            return 1;
        }
    }
    return 0;
}

/* A status that rejects someone's bad map carries the active request's id
 * too: imoabc-goal must not take it for the refusal of its request (it
 * exited 3 while the daemon drove on). A rejection on the request channel
 * with its id is its refusal. The test plays the daemon. */
static void test_goal_ignores_others_refusals(void **state)
{
    char goal_log[600];
    const char *args[5];
    stand_in_t si;
    pid_t hub;
    int status = -1, done;

    (void)state;
    skip_without_hub();
    args[0] = "--goal"; args[1] = "400,250"; args[2] = "--timeout"; args[3] = "10";
    args[4] = NULL;
    hub = stand_in_begin(&si, "others", args, goal_log, sizeof goal_log);
    /* Under way; then someone's bad map is refused, stamped with our id. */
    si.st.request_id = si.heard.req[0].request_id;
    si.st.state = IMOABC_PLANNER_STATUS_T_STATE_FOLLOWING;
    si.st.event = IMOABC_PLANNER_STATUS_T_EVENT_PLAN_DONE;
    assert_int_equal(imoabc_planner_status_t_publish(si.lc, "IMOABC_PLANNER_STATUS", &si.st), 0);
    si.st.event = IMOABC_PLANNER_STATUS_T_EVENT_REJECTED;
    si.st.code = IMOABC_PLANNER_STATUS_T_CODE_RANGE;
    si.st.channel = "IMOABC_MAP";
    si.st.reason = "cell 0 has code 101";
    done = goal_ends_within(&si, 15, &status);
    assert_false(done); /* still watching its goal */
    /* Now its own request is refused. */
    si.st.channel = "IMOABC_PLAN_REQUEST";
    si.st.reason = "no collision-free path";
    done = goal_ends_within(&si, 30, &status);
    stand_in_expect_exit(&si, hub, done, status, 3);
    assert_true(file_has(goal_log, "refused request"));
}

/* A set that holds no path ends imoabc-goal at once with exit 3, with the
 * footprint check off too (--goal only): it used to wait out its timeout
 * and exit 4, since only rejection events counted as failures. */
static void test_goal_no_path_fails_at_once(void **state)
{
    char goal_log[600];
    const char *args[5];
    stand_in_t si;
    pid_t hub;
    int status = -1, done;

    (void)state;
    skip_without_hub();
    args[0] = "--goal"; args[1] = "400,250"; args[2] = "--timeout"; args[3] = "20";
    args[4] = NULL;
    hub = stand_in_begin(&si, "nopath", args, goal_log, sizeof goal_log);
    stand_in_answer(&si, si.heard.req[0].request_id, NULL, NULL, 0, 0.0, -1);
    done = goal_ends_within(&si, 30, &status); /* 3 s, far below the timeout */
    stand_in_expect_exit(&si, hub, done, status, 3);
    assert_true(file_has(goal_log, "found no path"));
}

/* A daemon that holds no map and refuses the one it is sent (a ROS map
 * read at the wrong unit, say) will never plan: imoabc-goal says so at
 * once, with the daemon's reason, and exits 3. It used to wait out its
 * timeout and blame "the planner never reported a map". The test plays
 * the daemon. */
static void test_goal_reports_refused_map(void **state)
{
    char goal_log[600], url[64], hub_log[600];
    const char *args[5];
    stand_in_t si;
    pid_t hub;
    int status = -1, done;

    (void)state;
    skip_without_hub();
    args[0] = "--goal"; args[1] = "400,250"; args[2] = "--timeout"; args[3] = "30";
    args[4] = NULL;
    snprintf(hub_log, sizeof hub_log, "%s/integration_refusedmap.hub.log", g_dir);
    snprintf(goal_log, sizeof goal_log, "%s/integration_refusedmap.log", g_dir);
    hub = start_hub(url, sizeof url, hub_log);
    stand_in_start(&si, url, args, goal_log);
    si.st.map_id = -1; /* no map in force */
    si.st.event = IMOABC_PLANNER_STATUS_T_EVENT_REJECTED;
    si.st.code = IMOABC_PLANNER_STATUS_T_CODE_SIZE;
    si.st.channel = "IMOABC_MAP";
    si.st.reason = "the robot radius is 92 cells, beyond the 64 a grid supports";
    done = goal_ends_within(&si, 60, &status); /* 6 s, far below the timeout */
    assert_int_equal(si.heard.n, 0);          /* nothing to plan on: no request */
    stand_in_expect_exit(&si, hub, done, status, 3);
    assert_true(file_has(goal_log, "refused the map on IMOABC_MAP"));
    assert_true(file_has(goal_log, "92 cells"));
}

/* The follow request's set differs from the one checked, and the path it
 * follows crosses a block: imoabc-goal stops the robot (a FOLLOW_NONE
 * request) and exits 3. It used to warn and let the robot drive on. */
static void test_goal_stops_unfit_follow(void **state)
{
    char goal_log[600], map[600];
    double x1[3] = {100.0, 250.0, 400.0}, y1[3] = {250.0, 400.0, 250.0};
    double x2[2] = {100.0, 400.0}, y2[2] = {250.0, 250.0};
    const char *args[5];
    stand_in_t si;
    pid_t hub;
    int status = -1, done;

    (void)state;
    skip_without_hub();
    write_test_map(map, sizeof map, "integration_unfit.map",
                   "imoabc-map 1\nname block\nsize 500 500\nresolution 10\nstart 100 250\n"
                   "goal 400 250\nrect 200 200 300 300\n");
    args[0] = "--map"; args[1] = map; args[2] = "--timeout"; args[3] = "20"; args[4] = NULL;
    hub = stand_in_begin(&si, "unfit", args, goal_log, sizeof goal_log);
    /* First set: one path over the block, which the body fits along. */
    stand_in_answer(&si, si.heard.req[0].request_id, x1, y1, 3, 2.0 * hypot(150.0, 150.0), -1);
    stand_in_until_requests(&si, 2);
    assert_int_equal(si.heard.n, 2);
    /* The follow request's set: another path, straight through the block. */
    stand_in_answer(&si, si.heard.req[1].request_id, x2, y2, 2, 300.0, 0);
    done = goal_ends_within(&si, 30, &status);
    stand_in_until_requests(&si, 3);
    stand_in_expect_exit(&si, hub, done, status, 3);
    assert_true(file_has(goal_log, "stopping the robot"));
    assert_int_equal(si.heard.n, 3);
    assert_int_equal(si.heard.req[2].follow, IMOABC_PLAN_REQUEST_T_FOLLOW_NONE);
}

/* On a ROS map (metres) the final check's 0.03 m is 0.03 map units, with
 * the footprint check off too: a robot 0.45 m from the goal has not
 * reached it, whatever the daemon says. --no-fit used to take the paper
 * maps' 0.01 m a unit, a tolerance of 3 m. */
static void test_goal_checks_ros_units(void **state)
{
    char goal_log[600], yaml[600], pgm[600];
    const char *args[6];
    stand_in_t si;
    pid_t hub;
    int status = -1, done;

    (void)state;
    skip_without_hub();
    write_test_map(yaml, sizeof yaml, "integration_ros.yaml",
                   "image: integration_ros.pgm\nresolution: 0.5\norigin: [0.0, 0.0, 0.0]\n"
                   "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n");
    write_test_map(pgm, sizeof pgm, "integration_ros.pgm",
                   "P2\n4 4\n255\n254 254 254 254\n254 254 254 254\n254 254 254 254\n"
                   "254 254 254 254\n");
    args[0] = "--map"; args[1] = yaml; args[2] = "--goal"; args[3] = "1.5,1.0";
    args[4] = "--no-fit"; args[5] = NULL;
    hub = stand_in_begin(&si, "ros", args, goal_log, sizeof goal_log);
    si.rs.y = 1.0;
    si.rs.x = 1.95; /* 0.45 m past the goal, reported before the daemon's word */
    {
        int k;
        for (k = 0; k < 5; ++k) {
            assert_int_equal(
                imoabc_robot_state_t_publish(si.lc, "IMOABC_ROBOT_STATE", &si.rs), 0);
            sleep_s(0.05);
        }
    }
    si.st.request_id = si.heard.req[0].request_id;
    si.st.state = IMOABC_PLANNER_STATUS_T_STATE_GOAL_REACHED;
    si.st.event = IMOABC_PLANNER_STATUS_T_EVENT_GOAL_REACHED;
    done = goal_ends_within(&si, 30, &status);
    stand_in_expect_exit(&si, hub, done, status, 3);
    assert_true(file_has(goal_log, "0.45 units from it"));
}

/* The hub killed and restarted while imoabc-goal waits for its answer: it
 * used to print "LCM connection lost" and exit 1 at once, though the
 * daemon and the simulator make their connections again and the robot
 * goes on. It now connects again, sends its request again (it was not
 * answered, so it may have been lost with the hub) and ends with the
 * goal reached. The test plays the daemon. */
static void test_goal_survives_hub_restart(void **state)
{
    char url[64], hub_log[600], goal_log[600];
    const char *args[5];
    stand_in_t si;
    pid_t hub;
    int status = -1, done, i;

    (void)state;
    skip_without_hub();
    snprintf(hub_log, sizeof hub_log, "%s/integration_hubgone.hub.log", g_dir);
    snprintf(goal_log, sizeof goal_log, "%s/integration_hubgone.log", g_dir);
    hub = start_hub(url, sizeof url, hub_log);
    args[0] = "--goal"; args[1] = "400,250"; args[2] = "--timeout"; args[3] = "20";
    args[4] = NULL;
    stand_in_start(&si, url, args, goal_log);
    stand_in_until_requests(&si, 1);
    assert_int_equal(si.heard.n, 1);
    /* The hub goes before any answer, and comes back 0.7 s later. */
    stand_in_close(&si);
    stop(hub, SIGKILL);
    sleep_s(0.7);
    hub = restart_hub(url, hub_log);
    assert_true(hub > 0);
    assert_false(reaped(si.goal, &status)); /* still running */
    si.lc = lcm_create(url);
    assert_non_null(si.lc);
    si.sub = imoabc_plan_request_t_subscribe(si.lc, "IMOABC_PLAN_REQUEST", on_request,
                                             &si.heard);
    assert_non_null(si.sub);
    /* The request again, under its id. */
    for (i = 0; i < 80 && si.heard.n < 2 && !reaped(si.goal, &status); ++i) {
        (void)lcm_handle_timeout(si.lc, 50);
    }
    assert_int_equal(si.heard.n, 2);
    assert_true(si.heard.req[1].request_id == si.heard.req[0].request_id);
    /* Reached: the robot there first, then the daemon's word. */
    si.rs.x = 400.0;
    for (i = 0; i < 5; ++i) {
        assert_int_equal(imoabc_robot_state_t_publish(si.lc, "IMOABC_ROBOT_STATE", &si.rs), 0);
        sleep_s(0.05);
    }
    si.st.request_id = si.heard.req[1].request_id;
    si.st.state = IMOABC_PLANNER_STATUS_T_STATE_GOAL_REACHED;
    si.st.event = IMOABC_PLANNER_STATUS_T_EVENT_GOAL_REACHED;
    done = goal_ends_within(&si, 50, &status);
    stand_in_expect_exit(&si, hub, done, status, 0);
    assert_true(file_has(goal_log, "connection made again"));
    assert_true(file_has(goal_log, "REACHED"));
}

/* Write a big-endian int32 into an encoded message. */
static void put_be32(uint8_t *at, uint32_t v)
{
    at[0] = (uint8_t)(v >> 24);
    at[1] = (uint8_t)(v >> 16);
    at[2] = (uint8_t)(v >> 8);
    at[3] = (uint8_t)v;
}

static void test_goal_skips_malformed(void **state)
{
    char url[64], hub_log[600], goal_log[600];
    double x[2] = {20.0, 480.0}, y[2] = {250.0, 250.0};
    imoabc_pareto_path_t path;
    imoabc_pareto_set_t set;
    uint8_t buf[512];
    pid_t hub, goalp;
    lcm_t *lc;
    int len, i, status;

    (void)state;
    skip_without_hub();
    snprintf(hub_log, sizeof hub_log, "%s/integration_goal.hub.log", g_dir);
    snprintf(goal_log, sizeof goal_log, "%s/integration_goal.log", g_dir);
    hub = start_hub(url, sizeof url, hub_log);
    goalp = spawn_goal(url, "480,250", "4", goal_log);
    lc = lcm_create(url);
    assert_non_null(lc);

    /* A well-formed set of one 2-point path, encoded, then made to lie:
     * fingerprint 8, utime 8, request_id 8, map_id 8, replan 1, status 1,
     * so num_paths sits at byte 34 and the path's num_points at 38. */
    memset(&set, 0, sizeof set);
    memset(&path, 0, sizeof path);
    path.num_points = 2;
    path.x = x;
    path.y = y;
    set.num_paths = 1;
    set.paths = &path;
    set.knee_index = 0;
    len = imoabc_pareto_set_t_encode(buf, 0, (int)sizeof buf, &set);
    assert_true(len > 42);
    assert_int_equal(buf[34] << 24 | buf[35] << 16 | buf[36] << 8 | buf[37], 1);
    assert_int_equal(buf[38] << 24 | buf[39] << 16 | buf[40] << 8 | buf[41], 2);
    /* The goal client connects and subscribes within its first second;
     * publish for two seconds so that it surely hears some. */
    for (i = 0; i < 20; ++i) {
        put_be32(buf + 38, 0x10000001u); /* points beyond the message */
        assert_int_equal(lcm_publish(lc, "IMOABC_PARETO_SET", buf, (unsigned)len), 0);
        put_be32(buf + 38, 2u);
        put_be32(buf + 34, 0xFFFFFFFFu); /* -1 paths */
        assert_int_equal(lcm_publish(lc, "IMOABC_PARETO_SET", buf, (unsigned)len), 0);
        put_be32(buf + 34, 1u);
        sleep_s(0.1);
    }
    lcm_destroy(lc);
    for (i = 0; i < 100 && !reaped(goalp, &status); ++i) {
        sleep_s(0.1);
    }
    if (i == 100) {
        status = stop(goalp, SIGTERM);
        stop(hub, SIGTERM);
        fail_msg("imoabc-goal did not end at its timeout");
    }
    stop(hub, SIGTERM);
    assert_true(WIFEXITED(status)); /* not killed by a signal */
    assert_int_equal(WEXITSTATUS(status), 4);
    assert_true(file_has(goal_log, "ignored a malformed imoabc.pareto_set_t"));
}

/* Two clients, one robot: goal A is under way when goal B's request comes;
 * the daemon takes B up, and A says it was superseded and exits 5 at once
 * instead of at its timeout. B reaches its goal. */
static void test_goal_superseded(void **state)
{
    char url[64], bin[600], hub_log[600], map[600], sim_log[600], pd_log[600], a_log[600];
    char b_log[600], sim[700], pd[700];
    char *argv_sim[12], *argv_pd[8];
    pid_t hub, simp, pdp, ga, gb;
    int i, status_a = -1, status_b = -1, a_done = 0, b_done = 0;
    FILE *f;

    (void)state;
    skip_without_hub();
    snprintf(bin, sizeof bin, "%s/../bin", g_dir);
    snprintf(hub_log, sizeof hub_log, "%s/integration_two.hub.log", g_dir);
    snprintf(map, sizeof map, "%s/integration_two.map", g_dir);
    snprintf(sim_log, sizeof sim_log, "%s/integration_two.sim.log", g_dir);
    snprintf(pd_log, sizeof pd_log, "%s/integration_two.plannerd.log", g_dir);
    snprintf(a_log, sizeof a_log, "%s/integration_two.a.log", g_dir);
    snprintf(b_log, sizeof b_log, "%s/integration_two.b.log", g_dir);
    snprintf(sim, sizeof sim, "%s/imoabc-sim", bin);
    snprintf(pd, sizeof pd, "%s/imoabc-plannerd", bin);
    /* A log left by an earlier run would be read before the child
     * truncates it. */
    (void)unlink(pd_log);
    f = fopen(map, "w");
    assert_non_null(f);
    fputs("imoabc-map 1\nname two-goals\nsize 500 500\nresolution 10\n"
          "start 50 250\ngoal 450 250\nrect 220 200 280 300\n",
          f);
    fclose(f);

    hub = start_hub(url, sizeof url, hub_log);
    argv_pd[0] = pd; argv_pd[1] = "--lcm-url"; argv_pd[2] = url; argv_pd[3] = NULL;
    pdp = spawn(argv_pd, pd_log);
    for (i = 0; i < 50 && !file_has(pd_log, "started"); ++i) {
        sleep_s(0.1);
    }
    argv_sim[0] = sim; argv_sim[1] = "--map"; argv_sim[2] = map; argv_sim[3] = "--lcm-url";
    argv_sim[4] = url; argv_sim[5] = NULL;
    simp = spawn(argv_sim, sim_log);
    ga = spawn_goal(url, "450,250", "60", a_log);
    /* B once A's path is being followed. */
    for (i = 0; i < 200 && !file_has(a_log, "following"); ++i) {
        sleep_s(0.1);
    }
    assert_true(file_has(a_log, "following"));
    gb = spawn_goal(url, "250,450", "60", b_log);
    for (i = 0; i < 600 && !(a_done && b_done); ++i) {
        a_done = a_done || reaped(ga, &status_a);
        b_done = b_done || reaped(gb, &status_b);
        sleep_s(0.1);
    }
    if (!a_done) {
        status_a = stop(ga, SIGTERM);
    }
    if (!b_done) {
        status_b = stop(gb, SIGTERM);
    }
    stop(simp, SIGTERM);
    stop(pdp, SIGTERM);
    stop(hub, SIGTERM);
    assert_true(a_done);
    assert_true(WIFEXITED(status_a));
    assert_int_equal(WEXITSTATUS(status_a), 5);
    assert_true(file_has(a_log, "SUPERSEDED"));
    assert_true(WIFEXITED(status_b));
    assert_int_equal(WEXITSTATUS(status_b), 0);
    assert_true(file_has(b_log, "REACHED"));
}

/* A fleet robot: imoabc-sim with --channel-prefix prefix at pose (X,Y,TH),
 * seeing the robots others (a comma list of prefixes) as obstacles; its
 * output in log. */
static pid_t spawn_fleet_sim(const char *url, const char *prefix, const char *pose,
                             const char *others, const char *log)
{
    char sim[700];
    char *argv[16];
    pid_t pid;

    snprintf(sim, sizeof sim, "%s/../bin/imoabc-sim", g_dir);
    assert_int_equal(access(sim, X_OK), 0);
    (void)unlink(log);
    argv[0] = sim; argv[1] = "--map"; argv[2] = g_map; argv[3] = "--lcm-url";
    argv[4] = (char *)(uintptr_t)url; argv[5] = "--channel-prefix";
    argv[6] = (char *)(uintptr_t)prefix; argv[7] = "--start"; argv[8] = (char *)(uintptr_t)pose;
    argv[9] = "--other-robots"; argv[10] = (char *)(uintptr_t)others; argv[11] = "--map-rate-hz";
    argv[12] = "0"; argv[13] = NULL;
    pid = spawn(argv, log);
    assert_true(pid > 0);
    return pid;
}

/* Handle LCM until every robot of seen[0..n) has reported a state with
 * its collision flag as want[i], or secs pass; 1 when all did. */
static int wait_flags(lcm_t *lc, const seen_t *seen, const int *want, int n, double secs)
{
    double t0 = mono_s();
    int i, all = 0;

    while (!all && mono_s() - t0 < secs) {
        lcm_handle_timeout(lc, 20);
        all = 1;
        for (i = 0; i < n; ++i) {
            all = all && seen[i].have && seen[i].last.collision == want[i];
        }
    }
    return all;
}

/* Two robots placed overlapping, two placed apart, all four on one hub,
 * each simulator watching the other three. The default body (0.06 x 0.045
 * m, centre d = 0.01 m behind P) is, at 1 cm a unit, a 6 x 4.5 box centred
 * 1 unit behind P. Worked out by hand:
 *   A: P (100, 250) heading 0, centre (99, 250): x in [96, 102],
 *      y in [247.75, 252.25];
 *   B: P (103.5, 250) heading pi (facing A), centre (104.5, 250):
 *      x in [101.5, 107.5]: overlaps A by 0.5 along x -> both collide;
 *   C: P (100, 150) heading 0: x in [96, 102], y in [147.75, 152.25];
 *   D: P (104.75, 150) heading pi/2, centre (104.75, 149): x in
 *      [102.5, 107], y in [146, 152]: 0.5 from C's side x = 102 -> neither.
 * (A, B and C, D are 100 units apart in y.) The overlapping pair reports
 * the collision without moving, names the other robot in its log and
 * exits 2; the pair apart keeps reporting no collision. */
static void test_fleet_overlap(void **state)
{
    static const char *const tag[4] = {"A_", "B_", "C_", "D_"};
    static const char *const pose[4] = {"100,250,0", "103.5,250,3.14159265358979",
                                        "100,150,0", "104.75,150,1.5707963267949"};
    static const char *const others[4] = {"B_,C_,D_", "A_,C_,D_", "A_,B_,D_", "A_,B_,C_"};
    const int collide[4] = {1, 1, 0, 0};
    char url[64], hub_log[600], log[4][600], ch[4][64];
    pid_t hub, sim[4];
    lcm_t *lc;
    seen_t seen[4];
    imoabc_robot_state_t_subscription_t *sub[4];
    int i, status;

    (void)state;
    skip_without_hub();
    write_map();
    snprintf(hub_log, sizeof hub_log, "%s/integration_fleet.hub.log", g_dir);
    hub = start_hub(url, sizeof url, hub_log);
    memset(seen, 0, sizeof seen);
    lc = lcm_create(url);
    assert_non_null(lc);
    for (i = 0; i < 4; ++i) {
        snprintf(log[i], sizeof log[i], "%s/integration_fleet.%c.log", g_dir, tag[i][0]);
        snprintf(ch[i], sizeof ch[i], "%sIMOABC_ROBOT_STATE", tag[i]);
        sub[i] = imoabc_robot_state_t_subscribe(lc, ch[i], on_state, &seen[i]);
        assert_non_null(sub[i]);
        sim[i] = spawn_fleet_sim(url, tag[i], pose[i], others[i], log[i]);
    }
    /* The flags as expected, and still so a second later. */
    assert_true(wait_flags(lc, seen, collide, 4, 10.0));
    sleep_s(1.0);
    for (i = 0; i < 4; ++i) {
        seen[i].have = 0;
    }
    assert_true(wait_flags(lc, seen, collide, 4, 2.0));
    /* Nobody moved: no command was sent. */
    assert_true(fabs(seen[0].last.x - 100.0) < 1e-9 && fabs(seen[1].last.x - 103.5) < 1e-9);
    assert_true(fabs(seen[2].last.x - 100.0) < 1e-9 && fabs(seen[3].last.x - 104.75) < 1e-9);
    for (i = 0; i < 4; ++i) {
        imoabc_robot_state_t_unsubscribe(lc, sub[i]);
    }
    lcm_destroy(lc);
    for (i = 0; i < 4; ++i) {
        status = stop(sim[i], SIGTERM);
        assert_true(WIFEXITED(status));
        assert_int_equal(WEXITSTATUS(status), collide[i] ? 2 : 0);
    }
    assert_true(file_has(log[0], "COLLISION: the body touches robot B_"));
    assert_true(file_has(log[1], "COLLISION: the body touches robot A_"));
    assert_false(file_has(log[2], "COLLISION"));
    assert_false(file_has(log[3], "COLLISION"));
    assert_true(file_has(log[2], "robot D_ seen at (104.75, 150.00"));
    stop(hub, SIGTERM);
}

/* A robot driven into another that stands still. A: P (100, 250) heading
 * 0, its front 2 units ahead of P (L / 2 - d); B: P (120, 250) heading 0,
 * centre (119, 250), its back at x = 116. Driven at 20 rad/s (30 units/s,
 * 0.15 units a 5 ms step) A stops at its first step that touches B, with
 * its front at 116 (P.x at 114, within 0.3); B reports the collision too,
 * without having moved. A's commands go to A_IMOABC_WHEEL_SPEEDS only: B,
 * on B_IMOABC_WHEEL_SPEEDS, hears none of them. */
static void test_fleet_drive_into_robot(void **state)
{
    char url[64], hub_log[600], log_a[600], log_b[600];
    pid_t hub, sa, sb;
    lcm_t *lc;
    seen_t seen[2];
    imoabc_robot_state_t_subscription_t *sub_a, *sub_b;
    const int both[2] = {1, 1};
    double t0, next;
    int status;

    (void)state;
    skip_without_hub();
    write_map();
    snprintf(hub_log, sizeof hub_log, "%s/integration_fleet2.hub.log", g_dir);
    snprintf(log_a, sizeof log_a, "%s/integration_fleet2.A.log", g_dir);
    snprintf(log_b, sizeof log_b, "%s/integration_fleet2.B.log", g_dir);
    hub = start_hub(url, sizeof url, hub_log);
    memset(seen, 0, sizeof seen);
    lc = lcm_create(url);
    assert_non_null(lc);
    sub_a = imoabc_robot_state_t_subscribe(lc, "A_IMOABC_ROBOT_STATE", on_state, &seen[0]);
    sub_b = imoabc_robot_state_t_subscribe(lc, "B_IMOABC_ROBOT_STATE", on_state, &seen[1]);
    sa = spawn_fleet_sim(url, "A_", "100,250,0", "B_", log_a);
    sb = spawn_fleet_sim(url, "B_", "120,250,0", "A_", log_b);
    for (t0 = mono_s(); mono_s() - t0 < 10.0 && !(seen[0].have && seen[1].have);) {
        lcm_handle_timeout(lc, 20);
    }
    assert_true(seen[0].have && seen[1].have);
    assert_int_equal(seen[0].last.collision, 0);
    assert_int_equal(seen[1].last.collision, 0);
    /* Drive A until both flags are up (8 s at most). */
    for (t0 = mono_s(), next = t0; mono_s() - t0 < 8.0 && !(seen[0].last.collision &&
                                                             seen[1].last.collision);) {
        if (mono_s() >= next) {
            imoabc_wheel_speeds_t m;
            memset(&m, 0, sizeof m);
            m.w1 = 20.0;
            m.w2 = 20.0;
            imoabc_wheel_speeds_t_publish(lc, "A_IMOABC_WHEEL_SPEEDS", &m);
            next += 0.05;
        }
        lcm_handle_timeout(lc, 10);
    }
    assert_true(wait_flags(lc, seen, both, 2, 2.0));
    print_message("A stopped at P.x = %.3f (front %.3f, B's back at 116)\n", seen[0].last.x,
                  seen[0].last.x + 2.0);
    assert_true(fabs(seen[0].last.x + 2.0 - 116.0) < 0.3);
    assert_true(fabs(seen[1].last.x - 120.0) < 1e-9);
    imoabc_robot_state_t_unsubscribe(lc, sub_a);
    imoabc_robot_state_t_unsubscribe(lc, sub_b);
    lcm_destroy(lc);
    status = stop(sa, SIGTERM);
    assert_true(WIFEXITED(status) && WEXITSTATUS(status) == 2);
    status = stop(sb, SIGTERM);
    assert_true(WIFEXITED(status) && WEXITSTATUS(status) == 2);
    assert_true(file_has(log_a, "COLLISION: the body touches robot B_"));
    assert_true(file_has(log_b, "COLLISION: the body touches robot A_"));
    stop(hub, SIGTERM);
}

/* Stop, by PID, whatever the test started and did not stop. */
static int stop_leftovers(void **state)
{
    int i;

    (void)state;
    for (i = 0; i < MAX_SPAWNED; ++i) {
        if (g_spawned[i] > 0) {
            (void)stop(g_spawned[i], SIGTERM);
        }
    }
    return 0;
}

/* Lines of path holding needle. */
static int lines_with(const char *path, const char *needle)
{
    char line[512];
    FILE *f = fopen(path, "r");
    int n = 0;

    if (f == NULL) {
        return 0;
    }
    while (fgets(line, sizeof line, f) != NULL) {
        n += strstr(line, needle) != NULL;
    }
    fclose(f);
    return n;
}

/* A log replayed straight into the daemon (file://) ends, and every
 * connection made again ends at once: the daemon recreated it in a busy
 * loop, 38 517 times in 4 s at full CPU. It now backs off (0.1, 0.2, 0.4,
 * 0.8 s ...): a handful of attempts in 1.5 s. */
static void test_plannerd_backs_off_a_lost_log(void **state)
{
    char bin[700], log[600], pd_log[600], url[700];
    char *argv_pd[4];
    lcm_t *w;
    imoabc_robot_state_t rs;
    pid_t pdp;
    int lost;

    (void)state;
    snprintf(bin, sizeof bin, "%s/../bin/imoabc-plannerd", g_dir);
    snprintf(log, sizeof log, "%s/integration_replay.lcmlog", g_dir);
    snprintf(pd_log, sizeof pd_log, "%s/integration_replay.plannerd.log", g_dir);
    snprintf(url, sizeof url, "file://%s?mode=w", log);
    (void)unlink(log);
    (void)unlink(pd_log);
    w = lcm_create(url);
    assert_non_null(w);
    memset(&rs, 0, sizeof rs);
    assert_int_equal(imoabc_robot_state_t_publish(w, "IMOABC_ROBOT_STATE", &rs), 0);
    lcm_destroy(w);
    snprintf(url, sizeof url, "file://%s?speed=0", log);
    argv_pd[0] = bin; argv_pd[1] = "--lcm-url"; argv_pd[2] = url; argv_pd[3] = NULL;
    pdp = spawn(argv_pd, pd_log);
    assert_true(pdp > 0);
    sleep_s(1.5);
    (void)stop(pdp, SIGTERM);
    lost = lines_with(pd_log, "connection lost");
    assert_true(lost >= 1);
    assert_true(lost <= 6);
}

/* ------------------------------------------------------ moving obstacles */

/* What a moving-obstacle run saw on the hub: the robot's states (the
 * nearest P came to a rectangle, computed here from the poses), the
 * daemon's replans and the map ids. */
typedef struct {
    double rx0, ry0, rx1, ry1;   /* the box's final rectangle */
    double min_dist;             /* nearest P came to it, map units */
    int states, collided, replans, map_changes;
    int64_t map_id;
    double last_x, last_y, last_v;
    double first_replan_t, last_replan_t;
} dyn_seen_t;

static double dist_to_rect(const dyn_seen_t *d, double x, double y)
{
    double dx = fmax(fmax(d->rx0 - x, 0.0), x - d->rx1);
    double dy = fmax(fmax(d->ry0 - y, 0.0), y - d->ry1);
    return hypot(dx, dy);
}

static void dyn_on_state(const lcm_recv_buf_t *rbuf, const char *channel,
                         const imoabc_robot_state_t *m, void *user)
{
    dyn_seen_t *d = (dyn_seen_t *)user;

    (void)rbuf;
    (void)channel;
    d->states++;
    d->collided = d->collided || m->collision;
    d->min_dist = fmin(d->min_dist, dist_to_rect(d, m->x, m->y));
    d->last_x = m->x;
    d->last_y = m->y;
    d->last_v = m->v;
}

static void dyn_on_status(const lcm_recv_buf_t *rbuf, const char *channel,
                          const imoabc_planner_status_t *m, void *user)
{
    dyn_seen_t *d = (dyn_seen_t *)user;

    (void)rbuf;
    (void)channel;
    if (m->event == IMOABC_PLANNER_STATUS_T_EVENT_REPLAN) {
        d->replans++;
        d->last_replan_t = mono_s();
        if (d->replans == 1) {
            d->first_replan_t = d->last_replan_t;
        }
    }
}

static void dyn_on_map(const lcm_recv_buf_t *rbuf, const char *channel,
                       const imoabc_occupancy_map_t *m, void *user)
{
    dyn_seen_t *d = (dyn_seen_t *)user;

    (void)rbuf;
    (void)channel;
    if (m->map_id != d->map_id) {
        d->map_changes++;
        d->map_id = m->map_id;
    }
}

/* Hub, daemon and simulator with one moving box (spec) on an empty
 * 500 x 500 map from (50, 250) to goal; the goal client as a process. The
 * run until the client ends (or limit_s) is recorded in *d; the client's
 * and the simulator's exit statuses are returned. */
static void run_moving(const char *tag, const char *spec, const char *goal, double limit_s,
                       dyn_seen_t *d, int *goal_status, int *sim_status, char *goal_log,
                       size_t goal_log_len)
{
    char url[64], hub_log[600], map[600], sim_log[600], pd_log[600], sim[700], pd[700];
    char *argv_sim[16], *argv_pd[8];
    imoabc_robot_state_t_subscription_t *ss;
    imoabc_planner_status_t_subscription_t *st;
    imoabc_occupancy_map_t_subscription_t *sm;
    pid_t hub, simp, pdp, gp;
    lcm_t *lc;
    double t0;
    int i, done = 0;
    FILE *f;

    snprintf(hub_log, sizeof hub_log, "%s/integration_%s.hub.log", g_dir, tag);
    snprintf(map, sizeof map, "%s/integration_%s.map", g_dir, tag);
    snprintf(sim_log, sizeof sim_log, "%s/integration_%s.sim.log", g_dir, tag);
    snprintf(pd_log, sizeof pd_log, "%s/integration_%s.plannerd.log", g_dir, tag);
    snprintf(goal_log, goal_log_len, "%s/integration_%s.goal.log", g_dir, tag);
    snprintf(sim, sizeof sim, "%s/../bin/imoabc-sim", g_dir);
    snprintf(pd, sizeof pd, "%s/../bin/imoabc-plannerd", g_dir);
    (void)unlink(pd_log);
    f = fopen(map, "w");
    assert_non_null(f);
    fputs("imoabc-map 1\nname moving\nsize 500 500\nresolution 10\nstart 50 250\n"
          "goal 450 250\n", f);
    fclose(f);

    hub = start_hub(url, sizeof url, hub_log);
    argv_pd[0] = pd; argv_pd[1] = "--lcm-url"; argv_pd[2] = url; argv_pd[3] = NULL;
    pdp = spawn(argv_pd, pd_log);
    for (i = 0; i < 50 && !file_has(pd_log, "started"); ++i) {
        sleep_s(0.1);
    }
    lc = lcm_create(url);
    assert_non_null(lc);
    ss = imoabc_robot_state_t_subscribe(lc, "IMOABC_ROBOT_STATE", dyn_on_state, d);
    st = imoabc_planner_status_t_subscribe(lc, "IMOABC_PLANNER_STATUS", dyn_on_status, d);
    sm = imoabc_occupancy_map_t_subscribe(lc, "IMOABC_MAP", dyn_on_map, d);
    argv_sim[0] = sim; argv_sim[1] = "--map"; argv_sim[2] = map; argv_sim[3] = "--lcm-url";
    argv_sim[4] = url; argv_sim[5] = "--moving-obstacle"; argv_sim[6] = (char *)(uintptr_t)spec;
    argv_sim[7] = NULL;
    simp = spawn(argv_sim, sim_log);
    gp = spawn_goal(url, goal, "60", goal_log);
    t0 = mono_s();
    while (!done && mono_s() - t0 < limit_s) {
        lcm_handle_timeout(lc, 20);
        done = reaped(gp, goal_status);
    }
    if (!done) {
        *goal_status = stop(gp, SIGTERM);
    }
    /* A moment more of states: the robot stands still after the end. */
    t0 = mono_s();
    while (mono_s() - t0 < 1.0) {
        lcm_handle_timeout(lc, 20);
    }
    *sim_status = stop(simp, SIGTERM);
    imoabc_robot_state_t_unsubscribe(lc, ss);
    imoabc_planner_status_t_unsubscribe(lc, st);
    imoabc_occupancy_map_t_unsubscribe(lc, sm);
    lcm_destroy(lc);
    stop(pdp, SIGTERM);
    stop(hub, SIGTERM);
    assert_true(done);
}

/* A 40 x 40 box comes down from (250, 450) to (250, 250) at 100 units/s,
 * 1 s after the simulator starts: onto the straight line the first plan
 * takes across the empty map, 180 units ahead of the robot (which drives
 * at most 45 units/s). The daemon must replan, the robot go around it and
 * arrive, with no collision, and P must stay clear of the box's final
 * rectangle [230, 270] x [230, 270]: farther from it than half the body's
 * width (2.25 units; nearer, the body overlaps it whatever its heading). */
static void test_moving_obstacle_replan(void **state)
{
    dyn_seen_t d;
    char goal_log[600];
    int gs = -1, ss = -1;

    (void)state;
    skip_without_hub();
    memset(&d, 0, sizeof d);
    d.rx0 = 230.0; d.ry0 = 230.0; d.rx1 = 270.0; d.ry1 = 270.0;
    d.min_dist = 1e300;
    d.map_id = -1;
    run_moving("moving", "250,450:250,250:40,40:100:1", "450,250", 90.0, &d, &gs, &ss, goal_log,
               sizeof goal_log);
    print_message("moving obstacle: %d replans, %d map ids, %d states, P came %.2f units "
                  "from the box\n", d.replans, d.map_changes, d.states, d.min_dist);
    assert_true(WIFEXITED(gs));
    assert_int_equal(WEXITSTATUS(gs), 0);
    assert_true(file_has(goal_log, "REACHED"));
    assert_true(file_has(goal_log, "(replan)"));
    assert_true(WIFEXITED(ss));
    assert_int_equal(WEXITSTATUS(ss), 0);
    assert_false(d.collided);
    assert_true(d.replans >= 1);
    /* The first map and at least one update with the box on its way. */
    assert_true(d.map_changes >= 2);
    assert_true(d.states > 100);
    assert_true(d.min_dist > 2.25);
    assert_true(hypot(d.last_x - 450.0, d.last_y - 250.0) < 3.0);
}

/* The box comes onto the goal while the robot drives there: the replan
 * cannot start (the goal is in an obstacle). The client must fail at once
 * with the daemon's reason (exit 3, not its 60 s timeout), and the robot
 * come to rest without touching anything. */
static void test_moving_obstacle_onto_goal(void **state)
{
    dyn_seen_t d;
    char goal_log[600];
    int gs = -1, ss = -1;
    double t0;

    (void)state;
    skip_without_hub();
    memset(&d, 0, sizeof d);
    d.rx0 = 430.0; d.ry0 = 230.0; d.rx1 = 470.0; d.ry1 = 270.0;
    d.min_dist = 1e300;
    d.map_id = -1;
    t0 = mono_s();
    run_moving("onto_goal", "450,50:450,250:40,40:100:1", "450,250", 30.0, &d, &gs, &ss,
               goal_log, sizeof goal_log);
    assert_true(mono_s() - t0 < 30.0);
    assert_true(WIFEXITED(gs));
    assert_int_equal(WEXITSTATUS(gs), 3);
    assert_true(file_has(goal_log, "FAILED"));
    assert_true(file_has(goal_log, "goal"));
    assert_true(WIFEXITED(ss));
    assert_int_equal(WEXITSTATUS(ss), 0);
    assert_false(d.collided);
    assert_true(d.replans >= 1);
    assert_true(fabs(d.last_v) < 1e-9);
}

/* A box driven onto a robot that stands still: a collision, as driving
 * into it would be. The robot at (100, 250) heading +x (body x in
 * [96, 102]); a 20 x 20 box from (150, 250) to (105, 250) at 50 units/s:
 * its left face reaches x = 102 at 0.8 s. */
static void test_moving_obstacle_onto_robot(void **state)
{
    char url[64], hub_log[600], sim_log[600], sim[700];
    char *argv_sim[14];
    imoabc_robot_state_t_subscription_t *sub;
    seen_t seen;
    pid_t hub, simp;
    lcm_t *lc;
    double t0;
    int status;

    (void)state;
    skip_without_hub();
    write_map();
    snprintf(hub_log, sizeof hub_log, "%s/integration_onto_robot.hub.log", g_dir);
    snprintf(sim_log, sizeof sim_log, "%s/integration_onto_robot.sim.log", g_dir);
    snprintf(sim, sizeof sim, "%s/../bin/imoabc-sim", g_dir);
    hub = start_hub(url, sizeof url, hub_log);
    lc = lcm_create(url);
    assert_non_null(lc);
    memset(&seen, 0, sizeof seen);
    sub = imoabc_robot_state_t_subscribe(lc, "IMOABC_ROBOT_STATE", on_state, &seen);
    argv_sim[0] = sim; argv_sim[1] = "--map"; argv_sim[2] = g_map; argv_sim[3] = "--lcm-url";
    argv_sim[4] = url; argv_sim[5] = "--start"; argv_sim[6] = "100,250,0";
    argv_sim[7] = "--moving-obstacle"; argv_sim[8] = "150,250:105,250:20,20:50";
    argv_sim[9] = NULL;
    simp = spawn(argv_sim, sim_log);
    t0 = mono_s();
    while (mono_s() - t0 < 5.0 && !(seen.have && seen.last.collision)) {
        lcm_handle_timeout(lc, 20);
    }
    assert_true(seen.have && seen.last.collision);
    assert_true(fabs(seen.last.x - 100.0) < 1e-9);
    status = stop(simp, SIGTERM);
    imoabc_robot_state_t_unsubscribe(lc, sub);
    lcm_destroy(lc);
    stop(hub, SIGTERM);
    assert_true(WIFEXITED(status));
    assert_int_equal(WEXITSTATUS(status), 2);
    assert_true(file_has(sim_log, "a moving obstacle came onto the body"));
}

int main(int argc, char **argv)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test_teardown(test_sim_process, stop_leftovers),
        cmocka_unit_test_teardown(test_sim_watchdog, stop_leftovers),
        cmocka_unit_test_teardown(test_goal_skips_malformed, stop_leftovers),
        cmocka_unit_test_teardown(test_goal_superseded, stop_leftovers),
        cmocka_unit_test_teardown(test_goal_follow_request_keeps_start, stop_leftovers),
        cmocka_unit_test_teardown(test_goal_ignores_others_refusals, stop_leftovers),
        cmocka_unit_test_teardown(test_goal_no_path_fails_at_once, stop_leftovers),
        cmocka_unit_test_teardown(test_goal_reports_refused_map, stop_leftovers),
        cmocka_unit_test_teardown(test_plannerd_backs_off_a_lost_log, stop_leftovers),
        cmocka_unit_test_teardown(test_goal_stops_unfit_follow, stop_leftovers),
        cmocka_unit_test_teardown(test_goal_checks_ros_units, stop_leftovers),
        cmocka_unit_test_teardown(test_goal_survives_hub_restart, stop_leftovers),
        cmocka_unit_test_teardown(test_fleet_overlap, stop_leftovers),
        cmocka_unit_test_teardown(test_fleet_drive_into_robot, stop_leftovers),
        cmocka_unit_test_teardown(test_moving_obstacle_onto_robot, stop_leftovers),
        cmocka_unit_test_teardown(test_moving_obstacle_replan, stop_leftovers),
        cmocka_unit_test_teardown(test_moving_obstacle_onto_goal, stop_leftovers),
    };
    const char *slash;
    size_t n;

    (void)argc;
    slash = strrchr(argv[0], '/');
    n = slash != NULL ? (size_t)(slash - argv[0]) : 1;
    if (n >= sizeof g_dir) {
        return 1;
    }
    memcpy(g_dir, slash != NULL ? argv[0] : ".", n);
    g_dir[n] = '\0';
    snprintf(g_map, sizeof g_map, "%s/integration_sim.map", g_dir);
    snprintf(g_log, sizeof g_log, "%s/integration_sim.sim.log", g_dir);
    return cmocka_run_group_tests_name("integration_sim", tests, NULL, NULL);
}
