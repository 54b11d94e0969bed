/* TCP_QUICKACK is a Linux extension outside POSIX. */
#define _DEFAULT_SOURCE 1
/*
 * bench_lcm.c - benchmark of imoabc-plannerd over tcpq on loopback (make
 * bench-lcm): latency from a plan request to the Pareto set message, and
 * the daemon's resident memory across many requests, and the answer time
 * of a request sent after a flood of valid requests (issue 23: every
 * queued request was planned in full before it).
 *
 * It starts a hub (lcm.lcm.TCPService) and the daemon as processes on a free
 * port of 127.0.0.1, publishes the map once, then sends requests one at a
 * time and times each answer on the client's monotonic clock. Both
 * processes are stopped by PID at the end. Results go to a Markdown file.
 *
 * usage: bench-lcm --plannerd PATH --map FILE --out FILE
 *                  [--latency-requests N] [--memory-requests N]
 *                  [--memory-iterations N] [--flood-requests N] [--flood-rate HZ]
 *                  [--large-side N]
 *
 * --large-side N (200..2000, default 1000, 0 = none) adds a map of N x N
 * cells: the time the daemon takes to accept it and to plan on it.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/utsname.h>
#include <time.h>
#include <unistd.h>

#include <netinet/in.h>
#include <netinet/tcp.h>
#include <sys/socket.h>

#include <lcm/lcm.h>

#include "imoabc/mapio.h"
#include "lcm/convert.h"
#include "lcmtest.h"

typedef struct {
    int64_t want;
    int64_t sets;     /* every set received */
    int64_t nonempty; /* of which with paths */
    int got;
    int paths;
    int iterations;
    double daemon_ms;
} waiter_t;

static void on_set(const lcm_recv_buf_t *rb, const char *ch, const imoabc_pareto_set_t *m,
                   void *user)
{
    waiter_t *w = user;
    (void)rb;
    (void)ch;
    w->sets++;
    w->nonempty += m->num_paths > 0;
    if (m->request_id == w->want) {
        w->got = 1;
        w->paths = m->num_paths;
        w->iterations = m->iterations;
        w->daemon_ms = m->wall_time_ms;
    }
}

/* The daemon's verdict on a map: accepted, or rejected with its reason. */
typedef struct {
    int accepted, rejected;
    char reason[160];
} map_watch_t;

static void on_status(const lcm_recv_buf_t *rb, const char *ch, const imoabc_planner_status_t *m,
                      void *user)
{
    map_watch_t *mw = user;
    (void)rb;
    (void)ch;
    if (m->event == IMOABC_PLANNER_STATUS_T_EVENT_MAP_ACCEPTED) {
        mw->accepted++;
    } else if (m->event == IMOABC_PLANNER_STATUS_T_EVENT_REJECTED &&
               strcmp(m->channel, "IMOABC_MAP") == 0) {
        mw->rejected++;
        snprintf(mw->reason, sizeof mw->reason, "%s", m->reason);
    }
}

/* A building of side x side cells at 5 cm, as a robot's map server would
 * send it, in the daemon's map units (its --map-unit-m, 1 cm by default,
 * as the bundled maps are), so one cell is 5 units: outer walls, inner walls two cells thick every 100 cells with a
 * door of 16 cells in each room's wall, and a piece of furniture (a 10 x 6
 * cell block) in each room. The message's cells array is filled (0 free,
 * 100 blocked); the caller frees the returned encoding. */
static void *large_map(int side, int *len)
{
    imoabc_occupancy_map_t mm;
    int8_t *cells = malloc((size_t)side * (size_t)side);
    void *buf;
    int x, y;

    if (cells == NULL) {
        return NULL;
    }
    for (y = 0; y < side; y++) {
        for (x = 0; x < side; x++) {
            int wall = x % 100 < 2 || y % 100 < 2 || x >= side - 2 || y >= side - 2;
            int door = (x % 100 < 2 && y % 100 >= 42 && y % 100 < 58) ||
                       (y % 100 < 2 && x % 100 >= 42 && x % 100 < 58);
            int edge = x < 2 || y < 2 || x >= side - 2 || y >= side - 2;
            int furniture = x % 100 >= 20 && x % 100 < 30 && y % 100 >= 70 && y % 100 < 76;
            cells[(size_t)y * (size_t)side + (size_t)x] =
                (int8_t)(((wall && (!door || edge)) || furniture) ? 100 : 0);
        }
    }
    memset(&mm, 0, sizeof mm);
    mm.map_id = 1000;
    mm.width = side;
    mm.height = side;
    mm.resolution = 5.0;
    mm.num_cells = side * side;
    mm.cells = cells;
    mm.inflation_radius = 50.0; /* 0.5 m: ten cells of safety layers */
    mm.name = (char *)"bench-lcm building";
    *len = imoabc_occupancy_map_t_encoded_size(&mm);
    buf = malloc((size_t)*len);
    if (buf != NULL && imoabc_occupancy_map_t_encode(buf, 0, *len, &mm) != *len) {
        free(buf);
        buf = NULL;
    }
    free(cells);
    return buf;
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return x < y ? -1 : (x > y ? 1 : 0);
}

/* Nearest-rank percentile of sorted v[0..n). */
static double pct(const double *v, int n, double p)
{
    int k = (int)(p / 100.0 * n + 0.999999) - 1;
    if (k < 0) {
        k = 0;
    }
    if (k >= n) {
        k = n - 1;
    }
    return v[k];
}

/* One request; returns the latency in ms or -1 on timeout. */
static double one_request(lcm_t *lc, waiter_t *w, const imoabc_plan_request_t *r,
                          const void *map, int lmap)
{
    unsigned char buf[256];
    int n = imoabc_plan_request_t_encode(buf, 0, sizeof buf, r), tries = 0;
    int64_t t0 = lt_now_us(), resend = t0 + 2000000, end = t0 + 120000000;

    w->want = r->request_id;
    w->got = 0;
    lcm_publish(lc, "IMOABC_PLAN_REQUEST", buf, (unsigned)n);
    while (!w->got && lt_now_us() < end) {
        int one = 1;
        if (lcm_get_fileno(lc) < 0) {
            return -1.0;
        }
#ifdef TCP_QUICKACK
        /* As the daemon does: ACK the hub at once (see src/lcm/plannerd.c). */
        (void)setsockopt(lcm_get_fileno(lc), IPPROTO_TCP, TCP_QUICKACK, &one, sizeof one);
#endif
        if (lcm_handle_timeout(lc, 20) < 0) {
            return -1.0;
        }
        /* Only while the daemon is still connecting (first request). */
        if (r->request_id == 0 && lt_now_us() > resend && tries < 10) {
            lcm_publish(lc, "IMOABC_MAP", map, (unsigned)lmap);
            lcm_publish(lc, "IMOABC_PLAN_REQUEST", buf, (unsigned)n);
            resend = lt_now_us() + 2000000;
            tries++;
            t0 = lt_now_us();
        }
    }
    return w->got ? (double)(lt_now_us() - t0) / 1000.0 : -1.0;
}

static void cpu_model(char *out, size_t len)
{
    FILE *f = fopen("/proc/cpuinfo", "r");
    char line[256];
    snprintf(out, len, "unknown CPU");
    if (f == NULL) {
        return;
    }
    while (fgets(line, sizeof line, f) != NULL) {
        if (strncmp(line, "model name", 10) == 0) {
            char *c = strchr(line, ':');
            if (c != NULL) {
                snprintf(out, len, "%s", c + 2);
                out[strcspn(out, "\n")] = '\0';
            }
            break;
        }
    }
    fclose(f);
}

int main(int argc, char **argv)
{
    const char *plannerd = NULL, *map_path = NULL, *out_path = NULL;
    const char *jar = getenv("LCM_JAR") != NULL ? getenv("LCM_JAR") : "/usr/share/java/lcm.jar";
    int n_lat = 200, n_mem = 1000, mem_iters = 0, i, lmap = 0, port, failures = 0;
    int n_flood = 5000, large_side = 1000, large_len = 0;
    double large_accept_ms = -1.0, large_plan_ms = -1.0;
    int large_paths = 0;
    map_watch_t mw;
    double flood_hz = 1000.0, flood_ms = -1.0, flood_send_s = 0.0;
    int64_t flood_sets = 0, flood_planned = 0;
    imoabc_map_info_t info;
    imoabc_map_error_t err;
    imoabc_grid_t grid;
    imoabc_occupancy_map_t mm;
    void *gbuf, *map = NULL;
    int8_t *cells;
    float layers[IMOABC_MAX_INFLATION_LAYERS];
    char url[64], portstr[16], msg[512], cpu[128];
    pid_t hub, daemon;
    lcm_t *lc;
    waiter_t w;
    imoabc_plan_request_t r;
    double *lat, sum = 0.0, daemon_sum = 0.0;
    long rss_first = -1, rss_lat = -1, rss_end = -1, mark_kb[16];
    int mark_at[16], n_marks = 0, k;
    int paths_min = 1 << 30, paths_max = 0, iters = 0;
    FILE *out;
    struct utsname un;
    time_t now = time(NULL);
    char when[64];

    for (i = 1; i + 1 < argc; i += 2) {
        if (strcmp(argv[i], "--plannerd") == 0) {
            plannerd = argv[i + 1];
        } else if (strcmp(argv[i], "--map") == 0) {
            map_path = argv[i + 1];
        } else if (strcmp(argv[i], "--out") == 0) {
            out_path = argv[i + 1];
        } else if (strcmp(argv[i], "--latency-requests") == 0) {
            n_lat = atoi(argv[i + 1]);
        } else if (strcmp(argv[i], "--memory-requests") == 0) {
            n_mem = atoi(argv[i + 1]);
        } else if (strcmp(argv[i], "--memory-iterations") == 0) {
            mem_iters = atoi(argv[i + 1]);
        } else if (strcmp(argv[i], "--flood-requests") == 0) {
            n_flood = atoi(argv[i + 1]);
        } else if (strcmp(argv[i], "--flood-rate") == 0) {
            flood_hz = atof(argv[i + 1]);
        } else if (strcmp(argv[i], "--large-side") == 0) {
            large_side = atoi(argv[i + 1]);
        }
    }
    if (plannerd == NULL || map_path == NULL || out_path == NULL || n_lat < 1 ||
        n_mem < n_lat || mem_iters < 0 || n_flood < 0 || !(flood_hz > 0.0) ||
        (large_side != 0 && (large_side < 200 || large_side > 2000))) {
        fprintf(stderr, "usage: bench-lcm --plannerd PATH --map FILE --out FILE "
                        "[--latency-requests N] [--memory-requests N] "
                        "[--memory-iterations N] [--flood-requests N] [--flood-rate HZ] "
                        "[--large-side N (200..2000, 0 = none)]\n");
        return 2;
    }

    /* The map, as the daemon will receive it. */
    memset(&info, 0, sizeof info);
    if (imoabc_map_probe(map_path, &info, &err) != IMOABC_OK) {
        imoabc_map_error_format(&err, msg, (int32_t)sizeof msg);
        fprintf(stderr, "bench-lcm: %s\n", msg);
        return 1;
    }
    gbuf = malloc(imoabc_grid_size(info.width, info.height));
    cells = malloc((size_t)info.width * (size_t)info.height);
    if (gbuf == NULL || cells == NULL ||
        imoabc_grid_init(&grid, info.width, info.height, info.resolution, info.origin_x,
                         info.origin_y, gbuf, imoabc_grid_size(info.width, info.height)) !=
            IMOABC_OK ||
        imoabc_map_load(map_path, &info, &grid, &err) != IMOABC_OK ||
        imoabc_lcm_map_from_grid(&grid, &info.inflation, 1, 1, info.name, &mm, cells,
                                 (size_t)info.width * (size_t)info.height,
                                 layers) != IMOABC_OK) {
        fprintf(stderr, "bench-lcm: cannot load %s\n", map_path);
        return 1;
    }
    mm.has_nadir = (int8_t)(info.has_nadir ? 1 : 0);
    mm.nadir_length = info.nadir.length;
    mm.nadir_safety = info.nadir.safety;
    lmap = imoabc_occupancy_map_t_encoded_size(&mm);
    map = malloc((size_t)lmap);
    if (map == NULL || imoabc_occupancy_map_t_encode(map, 0, lmap, &mm) != lmap ||
        !info.has_start || !info.has_goal) {
        fprintf(stderr, "bench-lcm: %s needs a start and a goal\n", map_path);
        return 1;
    }

    port = lt_free_port();
    snprintf(url, sizeof url, "tcpq://127.0.0.1:%d", port);
    snprintf(portstr, sizeof portstr, "%d", port);
    {
        char *hub_argv[] = {(char *)"java", (char *)"-cp", (char *)jar,
                            (char *)"lcm.lcm.TCPService", portstr, NULL};
        hub = lt_spawn(hub_argv, "/dev/null");
    }
    if (hub <= 0 || lt_wait_port(port, 20000) != 0) {
        fprintf(stderr, "bench-lcm: the LCM hub did not start\n");
        lt_stop(hub);
        return 1;
    }
    {
        char *d_argv[] = {(char *)plannerd, (char *)"--lcm-url", url, (char *)"--quiet", NULL};
        daemon = lt_spawn(d_argv, NULL);
    }
    lc = lcm_create(url);
    if (daemon <= 0 || lc == NULL || lcm_get_fileno(lc) < 0) {
        fprintf(stderr, "bench-lcm: cannot connect to the hub\n");
        lt_stop(daemon);
        lt_stop(hub);
        return 1;
    }
    {
        /* As the daemon does: no Nagle delay on the tcpq socket. */
        int one = 1;
        (void)setsockopt(lcm_get_fileno(lc), IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
    }
    memset(&w, 0, sizeof w);
    memset(&mw, 0, sizeof mw);
    imoabc_pareto_set_t_subscribe(lc, "IMOABC_PARETO_SET", on_set, &w);
    imoabc_planner_status_t_subscribe(lc, "IMOABC_PLANNER_STATUS", on_status, &mw);
    lt_sleep_ms(500); /* let the daemon connect and subscribe */
    lcm_publish(lc, "IMOABC_MAP", map, (unsigned)lmap);

    /* Warm-up request 0 (also waits for the daemon to be subscribed). */
    memset(&r, 0, sizeof r);
    r.start_x = info.start.x;
    r.start_y = info.start.y;
    r.goal_x = info.goal.x;
    r.goal_y = info.goal.y;
    r.follow = IMOABC_PLAN_REQUEST_T_FOLLOW_NONE;
    r.request_id = 0;
    if (one_request(lc, &w, &r, map, lmap) < 0) {
        fprintf(stderr, "bench-lcm: no answer from the daemon\n");
        lt_stop(daemon);
        lt_stop(hub);
        return 1;
    }
    rss_first = lt_rss_kb(daemon);

    lat = malloc((size_t)n_lat * sizeof *lat);
    for (i = 0; i < n_lat; i++) {
        r.request_id = 1 + i;
        r.seed = 1 + i; /* different runs, same budget (daemon default) */
        r.utime = i;
        lat[i] = one_request(lc, &w, &r, map, lmap);
        if (getenv("BENCH_LCM_VERBOSE") != NULL) {
            fprintf(stderr, "request %d: %.1f ms (daemon %.1f ms)\n", i + 1, lat[i], w.daemon_ms);
        }
        if (lat[i] < 0) {
            failures++;
            lat[i] = 1e9;
        } else {
            sum += lat[i];
            daemon_sum += w.daemon_ms;
            paths_min = w.paths < paths_min ? w.paths : paths_min;
            paths_max = w.paths > paths_max ? w.paths : paths_max;
            iters = w.iterations;
        }
    }
    rss_lat = lt_rss_kb(daemon);
    /* The rest of the memory run; optionally with a smaller budget. */
    r.max_iterations = mem_iters;
    n_marks = 0;
    for (i = n_lat; i < n_mem; i++) {
        r.request_id = 1 + i;
        r.seed = 1 + i;
        if (one_request(lc, &w, &r, map, lmap) < 0) {
            failures++;
        }
        if ((i + 1) % 200 == 0 && i + 1 < n_mem && n_marks < 16) {
            mark_at[n_marks] = i + 2;
            mark_kb[n_marks++] = lt_rss_kb(daemon);
        }
    }
    rss_end = lt_rss_kb(daemon);
    /* The flood: n_flood valid requests at flood_hz, answers not awaited
     * (but read, so that the socket drains), then one fresh request, timed
     * as above. The daemon's default budget, as for the latency. */
    r.max_iterations = 0;
    if (n_flood > 0) {
        int64_t t0 = lt_now_us(), sets0 = w.sets, planned0 = w.nonempty;
        unsigned char buf[256];
        w.want = -2;
        for (i = 0; i < n_flood; i++) {
            int64_t due = t0 + (int64_t)((double)i * 1e6 / flood_hz);
            int n;
            r.request_id = 100000 + i;
            r.seed = 1 + i;
            n = imoabc_plan_request_t_encode(buf, 0, sizeof buf, &r);
            while (lt_now_us() < due) {
                if (lcm_handle_timeout(lc, 0) == 0) {
                    struct timespec ts = {0, 100000};
                    nanosleep(&ts, NULL);
                }
            }
            lcm_publish(lc, "IMOABC_PLAN_REQUEST", buf, (unsigned)n);
        }
        flood_send_s = (double)(lt_now_us() - t0) * 1e-6;
        r.request_id = 100000 + n_flood;
        flood_ms = one_request(lc, &w, &r, map, lmap);
        if (flood_ms < 0) {
            failures++;
        }
        flood_sets = w.sets - sets0;
        flood_planned = w.nonempty - planned0;
    }
    /* A large map: from its publish to the daemon's MAP_ACCEPTED (decode,
     * checks, grid and its layers), then one request on it, timed as
     * above, from a room near one corner to a room near the other. */
    if (large_side > 0) {
        void *big = large_map(large_side, &large_len);
        int64_t t0, end;
        if (big == NULL) {
            fprintf(stderr, "bench-lcm: out of memory for the %d x %d map\n", large_side,
                    large_side);
            failures++;
        } else {
            int accepted0 = mw.accepted;
            t0 = lt_now_us();
            end = t0 + 60000000;
            lcm_publish(lc, "IMOABC_MAP", big, (unsigned)large_len);
            while (mw.accepted == accepted0 && mw.rejected == 0 && lt_now_us() < end) {
                if (lcm_handle_timeout(lc, 20) < 0) {
                    break;
                }
            }
            if (mw.accepted > accepted0) {
                large_accept_ms = (double)(lt_now_us() - t0) / 1000.0;
                r.request_id = 200000;
                r.seed = 1;
                r.start_x = 250.0;
                r.start_y = 250.0;
                r.goal_x = (double)large_side * 5.0 - 250.0;
                r.goal_y = (double)large_side * 5.0 - 250.0;
                large_plan_ms = one_request(lc, &w, &r, big, large_len);
                large_paths = w.paths;
            }
            if (large_plan_ms < 0) {
                fprintf(stderr, "bench-lcm: the %d x %d map: %s\n", large_side, large_side,
                        mw.rejected ? mw.reason : "no answer");
                failures++;
            }
            free(big);
        }
    }
    lcm_destroy(lc);
    lt_stop(daemon);
    lt_stop(hub);

    qsort(lat, (size_t)n_lat, sizeof *lat, cmp_double);
    out = fopen(out_path, "w");
    if (out == NULL) {
        fprintf(stderr, "bench-lcm: cannot write %s\n", out_path);
        return 1;
    }
    uname(&un);
    cpu_model(cpu, sizeof cpu);
    strftime(when, sizeof when, "%Y-%m-%d %H:%M UTC", gmtime(&now));
    fprintf(out,
            "## LCM: imoabc-plannerd (make bench-lcm)\n\n"
            "Generated by `tests/lcm/bench_lcm.c` on %s: %s, %ld cores, %s.\n"
            "Hub and daemon are separate processes on `tcpq://127.0.0.1` (loopback).\n\n"
            "### Latency: plan request to Pareto set message\n\n"
            "Map `%s` (%d x %d cells), start (%g, %g), goal (%g, %g), the daemon's default\n"
            "budget (Ps = 100, Imax = 100, no deadline), a different seed per request,\n"
            "one request at a time, timed on the client from publish to receipt.\n\n"
            "| requests | median ms | p99 ms | min ms | max ms | mean ms | daemon-side mean ms |\n"
            "|---:|---:|---:|---:|---:|---:|---:|\n"
            "| %d | %.1f | %.1f | %.1f | %.1f | %.1f | %.1f |\n\n"
            "Paths per set: %d to %d; iterations per run: %d. Unanswered requests: %d.\n\n"
            "### Memory: resident set of the daemon\n\n"
            "| after request | VmRSS kB |\n|---:|---:|\n"
            "| 1 (warm-up) | %ld |\n| %d | %ld |\n",
            when, cpu, sysconf(_SC_NPROCESSORS_ONLN), un.sysname, map_path,
            (int)info.width, (int)info.height, info.start.x, info.start.y, info.goal.x,
            info.goal.y, n_lat, pct(lat, n_lat, 50.0), pct(lat, n_lat, 99.0), lat[0],
            lat[n_lat - 1], sum / (n_lat - failures > 0 ? n_lat - failures : 1),
            daemon_sum / (n_lat - failures > 0 ? n_lat - failures : 1), paths_min, paths_max,
            iters, failures, rss_first, n_lat + 1, rss_lat);
    for (k = 0; k < n_marks; k++) {
        fprintf(out, "| %d | %ld |\n", mark_at[k], mark_kb[k]);
    }
    fprintf(out,
            "| %d | %ld |\n\n"
            "Requests %d..%d used Imax = %s. The daemon allocates its workspace once at\n"
            "start (`--max-cells` 4194304 by default: a large virtual reservation of which\n"
            "only the pages a map touches become resident); the table shows whether the\n"
            "resident set grows with the number of requests.\n",
            n_mem + 1, rss_end, n_lat + 2, n_mem + 1,
            mem_iters > 0 ? "the value given by --memory-iterations" : "the default");
    if (mem_iters > 0) {
        fprintf(out, "(--memory-iterations %d.)\n", mem_iters);
    }
    if (n_flood > 0) {
        fprintf(out,
                "\n### After a flood: the answer to a fresh request\n\n"
                "%d valid requests sent at %g Hz (in %.1f s, answers not awaited), then one\n"
                "more, timed from its publish to its Pareto set. Requests queued behind a newer\n"
                "one are answered as superseded (an empty set), never planned.\n\n"
                "| flood requests | rate Hz | fresh request answered after ms | sets received | "
                "of which planned |\n|---:|---:|---:|---:|---:|\n"
                "| %d | %g | %.1f | %lld | %lld |\n",
                n_flood, flood_hz, flood_send_s, n_flood, flood_hz, flood_ms,
                (long long)flood_sets, (long long)flood_planned);
    }
    if (large_side > 0) {
        fprintf(out,
                "\n### A large map: accept and plan\n\n"
                "A building of %d x %d cells at 5 cm (%g m square: walls every 5 m with a\n"
                "door in each, a piece of furniture in each room, safety layers over 0.5 m),\n"
                "%d bytes as a message. Accept: from its publish to the daemon's\n"
                "`EVENT_MAP_ACCEPTED` (decode, checks, the grid with its layers for the\n"
                "robot). Plan: a request from (2.5 m, 2.5 m) to the opposite corner's room,\n"
                "publish to Pareto set, the daemon's default budget.\n\n"
                "| cells | message bytes | accept ms | plan ms | accept + plan ms | paths |\n"
                "|---:|---:|---:|---:|---:|---:|\n"
                "| %d x %d | %d | %.1f | %.1f | %.1f | %d |\n",
                large_side, large_side, (double)large_side * 0.05, large_len, large_side,
                large_side, large_len, large_accept_ms, large_plan_ms,
                large_accept_ms + large_plan_ms, large_paths);
    }
    fclose(out);
    printf("bench-lcm: median %.1f ms, p99 %.1f ms over %d requests; RSS %ld -> %ld -> %ld kB; "
           "after a flood of %d: %.1f ms (%lld sets, %lld planned); written to %s\n",
           pct(lat, n_lat, 50.0), pct(lat, n_lat, 99.0), n_lat, rss_first, rss_lat, rss_end,
           n_flood, flood_ms, (long long)flood_sets, (long long)flood_planned, out_path);
    free(lat);
    free(map);
    free(cells);
    free(gbuf);
    return failures == 0 ? 0 : 1;
}
