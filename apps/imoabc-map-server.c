/*
 * imoabc-map-server - publishes a map file on the LCM map channel, as ROS's
 * map_server publishes a map on /map (docs/lcm.md, "imoabc-map-server").
 *
 * It loads the map (native, ROS YAML + PGM, MovingAI), publishes it at
 * start, and again:
 *   - every 1 / --rate-hz seconds, so that a daemon started later gets it
 *     (LCM has no latched topics; 0 = never);
 *   - when the file, or a ROS map's image, changes (polled every --watch-s
 *     seconds: size, modification time, inode): it is read again, and only
 *     a map that loads is published; a file that does not load is reported
 *     once and the map in force stays in force;
 *   - when asked: any message on --request-channel, or SIGHUP (which also
 *     reads the file again).
 * The message's map_id follows its contents, so a republished unchanged
 * map is the same map to the daemon (no replanning). A hub that goes away
 * is reconnected to twice a second, and the map published on reconnecting.
 *
 * Exit: 0 after SIGINT/SIGTERM (or --once), 1 LCM cannot be set up, 2 bad
 * options, and imoabc-plan's codes for a map that does not load at start:
 * 3 unreadable, 4 malformed, 8 beyond the build's capacities.
 */
#include <math.h>
#include <signal.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>

#include <lcm/lcm.h>

#include "cli.h"
#include "lcm/channels.h"
#include "lcm/tcp.h"
#include "map_file.h"

#include "imoabc_occupancy_map_t.h"

/* Longest image path a ROS map's YAML may name that is watched. */
#define MAP_PATH_MAX 4096

static volatile sig_atomic_t g_stop, g_reload;

/* --channel-prefix and the channel names made with it. */
static imoabc_cli_channels_t g_channels;

static void on_stop(int sig)
{
    (void)sig;
    g_stop = 1;
}

static void on_hup(int sig)
{
    (void)sig;
    g_reload = 1;
}

typedef struct {
    const char *map_path, *url, *ch_map, *ch_request;
    double rate_hz, watch_s, inflation_radius, max_time_s, map_unit_m;
    int has_inflation_radius, once, quiet;
} server_opts_t;

/* What identifies a file's version without reading it. */
typedef struct {
    int exists;
    long long size, mtime_ns, inode;
} stamp_t;

typedef struct {
    server_opts_t o;
    imoabc_app_map_t map;
    char image[MAP_PATH_MAX]; /* a ROS map's image, "" for one-file formats */
    stamp_t stamp_map, stamp_image;
    lcm_t *lc;
    lcm_subscription_t *sub;
    int tcp;
    int asked;       /* a request arrived since the last publish */
    int failed_once; /* the file in its current version did not load */
    long long published;
} server_t;

static void logf_(const server_t *s, const char *fmt, ...)
{
    va_list ap;

    if (s->o.quiet) {
        return;
    }
    va_start(ap, fmt);
    fputs("imoabc-map-server: ", stderr);
    vfprintf(stderr, fmt, ap);
    fputc('\n', stderr);
    va_end(ap);
}

static stamp_t stamp_of(const char *path)
{
    stamp_t t;
    struct stat st;

    memset(&t, 0, sizeof t);
    if (path[0] != '\0' && stat(path, &st) == 0) {
        t.exists = 1;
        t.size = (long long)st.st_size;
        t.mtime_ns = (long long)st.st_mtim.tv_sec * 1000000000LL + (long long)st.st_mtim.tv_nsec;
        t.inode = (long long)st.st_ino;
    }
    return t;
}

static int same_stamp(stamp_t a, stamp_t b)
{
    return a.exists == b.exists && a.size == b.size && a.mtime_ns == b.mtime_ns &&
           a.inode == b.inode;
}

static int parse_args(int argc, char **argv, server_opts_t *o)
{
    int code;

    memset(o, 0, sizeof *o);
    o->url = getenv("LCM_DEFAULT_URL");
    o->rate_hz = 1.0;
    o->watch_s = 0.5;
    {
        imoabc_cli_opt_t opts[] = {
            {IMOABC_CLI_GROUP("map:")},
            {IMOABC_CLI_FILE("--map", &o->map_path,
                             "map to publish (native .map, ROS .yaml, MovingAI .map); required")},
            {IMOABC_CLI_INFLATION_RADIUS(&o->inflation_radius),
             .dflt = "the map file's own layers", .given = &o->has_inflation_radius},
            {IMOABC_CLI_MAP_UNIT_M(&o->map_unit_m),
             .dflt = "by the map's format: 1 for ROS maps, else 0.01; sent in the message"},
            {IMOABC_CLI_GROUP("LCM:")},
            {IMOABC_CLI_LCM_URL(&o->url)},
            {IMOABC_CLI_CHANNEL_PREFIX(&g_channels)},
            {IMOABC_CLI_CHANNEL("--map-channel", IMOABC_LCM_CH_MAP, &o->ch_map, "the map, sent")},
            {IMOABC_CLI_CHANNEL("--request-channel", IMOABC_LCM_CH_MAP_REQUEST, &o->ch_request,
                                "any message here asks for the map again")},
            {IMOABC_CLI_DOUBLE("--rate-hz", "HZ", "Hz", 0.0, 100.0, &o->rate_hz,
                               "republish rate for late joiners, 0 = only at start, on a "
                               "change and when asked")},
            {IMOABC_CLI_DOUBLE("--watch-s", "S", "s", 0.0, 3600.0, &o->watch_s,
                               "how often the file is checked for changes, 0 = never")},
            {IMOABC_CLI_FLAG("--once", &o->once, "publish once and exit")},
            {IMOABC_CLI_DOUBLE("--max-time", "S", "s", 0.0, 1e9, &o->max_time_s,
                               "exit after S seconds, 0 = never")},
            {IMOABC_CLI_GROUP("other:")},
            {IMOABC_CLI_FLAG("--quiet", &o->quiet, "no log lines")},
        };
        const imoabc_cli_t cli = {
            .prog = "imoabc-map-server",
            .synopsis = "--map FILE [options]",
            .about = "Publishes a map file on LCM, at start, periodically, when the file\n"
                     "changes and when asked, like ROS's map_server (docs/lcm.md).\n"
                     "SIGHUP reads the file again and publishes it.\n",
            IMOABC_CLI_TABLE(opts),
            .usage_status = 2,
        };
        code = imoabc_cli_run(&cli, argc, argv);
    }
    if (code < 0 && o->map_path == NULL) {
        fprintf(stderr, "imoabc-map-server: --map FILE is required (see --help)\n");
        return 2;
    }
    return code;
}

/* Read the file (and note its version) into s->map; on failure the map in
 * force stays. Returns 0 or the exit code of imoabc_app_map_load. */
static int load(server_t *s)
{
    imoabc_app_map_t fresh;
    imoabc_map_error_t err;
    char image[MAP_PATH_MAX];
    stamp_t sm, si;
    int rc;

    if (imoabc_map_image_path(s->o.map_path, image, (int32_t)sizeof image, &err) != IMOABC_OK) {
        image[0] = '\0';
    }
    sm = stamp_of(s->o.map_path);
    si = stamp_of(image);
    rc = imoabc_app_map_load(&fresh, "imoabc-map-server", s->o.map_path,
                             s->o.has_inflation_radius ? s->o.inflation_radius : -1.0,
                             s->o.map_unit_m);
    /* The version tried is remembered either way: a file that fails is
     * not read again until it changes. */
    s->stamp_map = sm;
    s->stamp_image = si;
    memcpy(s->image, image, sizeof image);
    if (rc != 0) {
        return rc;
    }
    imoabc_app_map_move(&s->map, &fresh);
    logf_(s, "map %s (%s): %d x %d cells of %g, 1 unit = %g m, id %lld", s->o.map_path,
          s->map.info.name, (int)s->map.info.width, (int)s->map.info.height,
          s->map.info.resolution, s->map.msg.unit_m, (long long)s->map.msg.map_id);
    return 0;
}

static void on_request(const lcm_recv_buf_t *rb, const char *channel, void *user)
{
    server_t *s = user;
    (void)rb;
    (void)channel;
    s->asked = 1;
}

static void disconnect(server_t *s)
{
    if (s->lc != NULL) {
        if (s->sub != NULL) {
            lcm_unsubscribe(s->lc, s->sub);
        }
        lcm_destroy(s->lc);
    }
    s->lc = NULL;
    s->sub = NULL;
}

static int connect_lcm(server_t *s)
{
    s->lc = lcm_create(s->o.url);
    if (s->lc == NULL) {
        return -1;
    }
    s->sub = lcm_subscribe(s->lc, s->o.ch_request, on_request, s);
    if (s->sub == NULL) {
        disconnect(s);
        return -1;
    }
    /* A burst of requests is one request. */
    (void)lcm_subscription_set_queue_capacity(s->sub, 1);
    s->tcp = imoabc_lcm_tcp_attach(s->lc);
    return 0;
}

static int publish(server_t *s, const char *why)
{
    s->map.msg.utime = imoabc_cli_utime_now();
    if (imoabc_occupancy_map_t_publish(s->lc, s->o.ch_map, &s->map.msg) != 0) {
        return -1;
    }
    s->published++;
    logf_(s, "published map id %lld on %s (%s)", (long long)s->map.msg.map_id, s->o.ch_map, why);
    return 0;
}

/* The file changed since it was last read (or SIGHUP asked): read it again.
 * 1 when a new map is in force, 0 when nothing changed or it failed. */
static int reload_if_changed(server_t *s, int forced)
{
    if (!forced && same_stamp(stamp_of(s->o.map_path), s->stamp_map) &&
        same_stamp(stamp_of(s->image), s->stamp_image)) {
        return 0;
    }
    if (load(s) != 0) {
        logf_(s, "%s does not load (above); the map in force (id %lld) stays", s->o.map_path,
              (long long)s->map.msg.map_id);
        return 0;
    }
    return 1;
}

static int serve(server_t *s)
{
    double t0 = imoabc_cli_mono_s(), next_map = t0, next_watch = t0, next_retry = t0;
    const char *pending = "start"; /* why the next publish is due, NULL: none yet */

    while (!g_stop) {
        double now = imoabc_cli_mono_s(), wait_s;
        int fd;

        if (s->o.max_time_s > 0.0 && now - t0 >= s->o.max_time_s) {
            break;
        }
        fd = s->lc != NULL ? lcm_get_fileno(s->lc) : -1;
        if (fd < 0 && now >= next_retry) {
            /* A tcpq client never reconnects by itself. */
            disconnect(s);
            if (connect_lcm(s) == 0 && lcm_get_fileno(s->lc) >= 0 && pending == NULL) {
                pending = "reconnected";
            }
            next_retry = now + 0.5;
        }
        if (g_reload) {
            g_reload = 0;
            pending = reload_if_changed(s, 1) ? "SIGHUP, read again" : "SIGHUP";
        }
        if (s->o.watch_s > 0.0 && now >= next_watch) {
            if (reload_if_changed(s, 0)) {
                pending = "the file changed";
            }
            next_watch = now + s->o.watch_s;
        }
        if (pending == NULL && s->asked) {
            pending = "asked";
        }
        if (pending == NULL && s->o.rate_hz > 0.0 && now >= next_map) {
            pending = "periodic";
        }
        if (pending != NULL && s->lc != NULL && lcm_get_fileno(s->lc) >= 0) {
            s->asked = 0;
            if (publish(s, pending) != 0) {
                disconnect(s); /* published again once reconnected */
            } else {
                pending = NULL;
                if (s->o.once) {
                    break;
                }
            }
            next_map = s->o.rate_hz > 0.0 ? now + 1.0 / s->o.rate_hz : 1e300;
        }
        wait_s = 0.5;
        if (s->o.rate_hz > 0.0) {
            wait_s = fmin(wait_s, next_map - imoabc_cli_mono_s());
        }
        if (s->o.watch_s > 0.0) {
            wait_s = fmin(wait_s, next_watch - imoabc_cli_mono_s());
        }
        if (s->lc != NULL && lcm_get_fileno(s->lc) >= 0) {
            int ms = wait_s > 0.0 ? (int)ceil(wait_s * 1000.0) : 0;
            if (s->tcp) {
                imoabc_lcm_tcp_before_read(s->lc);
            }
            if (lcm_handle_timeout(s->lc, ms) < 0) {
                disconnect(s);
            }
        } else if (wait_s > 0.0) {
            struct timespec ts;
            ts.tv_sec = (time_t)wait_s;
            ts.tv_nsec = (long)((wait_s - (double)ts.tv_sec) * 1e9);
            nanosleep(&ts, NULL);
        }
    }
    logf_(s, "stopped after %.1f s, %lld publishes", imoabc_cli_mono_s() - t0, s->published);
    return 0;
}

int main(int argc, char **argv)
{
    server_t *s = calloc(1, sizeof *s);
    struct sigaction sa;
    int rc;

    if (s == NULL) {
        fprintf(stderr, "imoabc-map-server: out of memory\n");
        return 1;
    }
    rc = parse_args(argc, argv, &s->o);
    if (rc >= 0) {
        free(s);
        return rc;
    }
    imoabc_cli_stop_signals(on_stop);
    memset(&sa, 0, sizeof sa);
    sigemptyset(&sa.sa_mask);
    sa.sa_handler = on_hup;
    (void)sigaction(SIGHUP, &sa, NULL);
    rc = load(s);
    if (rc == 0) {
        if (connect_lcm(s) != 0) {
            fprintf(stderr, "imoabc-map-server: cannot create LCM for %s\n",
                    s->o.url != NULL ? s->o.url : "(default)");
            rc = 1;
        } else {
            rc = serve(s);
        }
    }
    disconnect(s);
    imoabc_app_map_free(&s->map);
    free(s);
    return rc;
}
