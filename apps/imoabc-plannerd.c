/*
 * imoabc-plannerd - the IMO-ABC planner daemon on LCM.
 *
 * Subscribes to the map, plan requests and robot state; plans with the core
 * under each request's budget; publishes the Pareto set; follows the chosen
 * path with the tracker and publishes wheel speeds at a fixed rate until the
 * goal is reached; replans when a new map arrives while a goal is active.
 * When the LCM connection breaks (e.g. the tcpq hub restarts) it recreates
 * the lcm_t and its subscriptions, with backoff. docs/lcm.md has the rest.
 */
#include <errno.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include <lcm/lcm.h>

#include "cli.h"
#include "lcm/plannerd.h"

static volatile sig_atomic_t g_stop = 0; /* set by the signal handler only */

static void on_signal(int sig)
{
    (void)sig;
    g_stop = 1;
}

static void usage(FILE *f)
{
    fputs("usage: imoabc-plannerd [options]\n"
          "  --lcm-url URL            LCM provider (default: $LCM_DEFAULT_URL, else LCM's)\n"
          "  --map-channel NAME       [IMOABC_MAP]\n"
          "  --request-channel NAME   [IMOABC_PLAN_REQUEST]\n"
          "  --state-channel NAME     [IMOABC_ROBOT_STATE]\n"
          "  --pareto-channel NAME    [IMOABC_PARETO_SET]\n"
          "  --wheels-channel NAME    [IMOABC_WHEEL_SPEEDS]\n"
          "  --status-channel NAME    [IMOABC_PLANNER_STATUS]\n"
          "  --max-cells N            largest map accepted, cells [4194304]\n"
          "  --population N           Ps [100]\n"
          "  --iterations N           Imax when a request says 0 [100]\n"
          "  --max-iterations N       largest Imax a request may ask [1000]\n"
          "  --deadline-ms N          deadline when a request says 0; 0 = none [0]\n"
          "  --replan-deadline-ms N   budget of a replan (new map, robot off its path) [300]\n"
          "  --seed N                 seed when a request says 0 [1]\n"
          "  --control-hz HZ          wheel speed rate [20]\n"
          "  --status-hz HZ           heartbeat rate [1]\n"
          "  --state-timeout S        robot state older than this: stop [0.5]\n"
          "  --map-unit-m M           metres per map unit [0.01]\n"
          "  --wheel-radius M         R [0.015]\n"
          "  --track-width M          l [0.045]\n"
          "  --max-wheel-speed RAD_S  [30]\n"
          "  --max-wheel-accel RAD_S2 [60]\n"
          "  --robot-radius UNITS     clearance every path keeps from obstacles, map units;\n"
          "                           0 plans for a point [the circle about P holding the\n"
          "                           default robot's body: the daemon has no body options]\n"
          "  --max-speed M_S          cap on the forward speed; 0 = the wheel limit [0.3]\n"
          "  --lookahead M            pure pursuit lookahead [0.05]\n"
          "  --goal-tolerance M       [0.01]\n"
          "  --max-off-path M         a robot farther from its path is stopped and replanned\n"
          "                           for from where it is; 0 = never [0.1]\n"
          "  --quiet                  no log lines\n"
          "  --help\n",
          f);
}

static void sleep_ms(int ms)
{
    struct timespec ts;
    ts.tv_sec = ms / 1000;
    ts.tv_nsec = (long)(ms % 1000) * 1000000L;
    while (nanosleep(&ts, &ts) != 0 && errno == EINTR && !g_stop) {
    }
}

/* Parse argv into o, *url and *quiet. Returns -1 to go on, else the exit
 * code (0 after --help, 2 for a bad option, with a one-line reason). The
 * last argument is matched with "" for its value, so that an unknown option
 * there is reported as unknown and a known one as missing its value. */
static int parse_options(int argc, char **argv, imoabc_plannerd_options_t *o, const char **url,
                         int *quiet)
{
    int i;

    for (i = 1; i < argc; i++) {
        const char *a = argv[i];
        const char *v = i + 1 < argc ? argv[i + 1] : "";
        int missing = i + 1 >= argc;
        long long n = 0;
        double x = 0.0;
        int bad = 0;
        if (strcmp(a, "--help") == 0) {
            usage(stdout);
            return 0;
        }
        if (strcmp(a, "--quiet") == 0) {
            *quiet = 1;
            continue;
        }
        i++;
        if (strcmp(a, "--lcm-url") == 0) {
            *url = v;
        } else if (strcmp(a, "--map-channel") == 0) {
            o->ch_map = v;
        } else if (strcmp(a, "--request-channel") == 0) {
            o->ch_request = v;
        } else if (strcmp(a, "--state-channel") == 0) {
            o->ch_state = v;
        } else if (strcmp(a, "--pareto-channel") == 0) {
            o->ch_pareto = v;
        } else if (strcmp(a, "--wheels-channel") == 0) {
            o->ch_wheels = v;
        } else if (strcmp(a, "--status-channel") == 0) {
            o->ch_status = v;
        } else if (strcmp(a, "--max-cells") == 0) {
            bad = imoabc_cli_long(v, 1, IMOABC_MAX_CELLS, &n);
            o->max_cells = n;
        } else if (strcmp(a, "--population") == 0) {
            bad = imoabc_cli_long(v, 2, IMOABC_MAX_POPULATION, &n);
            o->population = (int32_t)n;
        } else if (strcmp(a, "--iterations") == 0) {
            bad = imoabc_cli_long(v, 1, IMOABC_MAX_ITERATIONS, &n);
            o->default_iterations = (int32_t)n;
        } else if (strcmp(a, "--max-iterations") == 0) {
            bad = imoabc_cli_long(v, 1, IMOABC_MAX_ITERATIONS, &n);
            o->max_iterations = (int32_t)n;
        } else if (strcmp(a, "--deadline-ms") == 0) {
            bad = imoabc_cli_long(v, 0, 600000, &n);
            o->default_deadline_ms = (int32_t)n;
        } else if (strcmp(a, "--replan-deadline-ms") == 0) {
            bad = imoabc_cli_long(v, 0, 600000, &n);
            o->replan_deadline_ms = (int32_t)n;
        } else if (strcmp(a, "--seed") == 0) {
            bad = imoabc_cli_long(v, 0, 0x7fffffffffffffffLL, &n);
            o->default_seed = (uint64_t)n;
        } else if (strcmp(a, "--control-hz") == 0) {
            bad = imoabc_cli_double(v, 1.0, 1000.0, &o->control_rate_hz);
        } else if (strcmp(a, "--status-hz") == 0) {
            bad = imoabc_cli_double(v, 0.01, 100.0, &o->status_rate_hz);
        } else if (strcmp(a, "--state-timeout") == 0) {
            bad = imoabc_cli_double(v, 0.001, 60.0, &o->state_timeout_s);
        } else if (strcmp(a, "--map-unit-m") == 0) {
            bad = imoabc_cli_double(v, 1e-9, 1e6, &o->tracker.map_unit_m);
        } else if (strcmp(a, "--wheel-radius") == 0) {
            bad = imoabc_cli_double(v, 1e-6, 100.0, &o->robot.wheel_radius_m);
        } else if (strcmp(a, "--track-width") == 0) {
            bad = imoabc_cli_double(v, 1e-6, 100.0, &o->robot.track_width_m);
        } else if (strcmp(a, "--max-wheel-speed") == 0) {
            bad = imoabc_cli_double(v, 1e-6, 1e6, &o->robot.max_wheel_speed_rad_s);
        } else if (strcmp(a, "--max-wheel-accel") == 0) {
            bad = imoabc_cli_double(v, 1e-6, 1e6, &o->robot.max_wheel_accel_rad_s2);
        } else if (strcmp(a, "--robot-radius") == 0) {
            bad = imoabc_cli_double(v, 0.0, 1e9, &o->robot_radius);
        } else if (strcmp(a, "--max-speed") == 0) {
            bad = imoabc_cli_double(v, 0.0, 1e6, &o->tracker.max_speed_m_s);
        } else if (strcmp(a, "--lookahead") == 0) {
            bad = imoabc_cli_double(v, 1e-9, 1e6, &o->tracker.lookahead_m);
        } else if (strcmp(a, "--goal-tolerance") == 0) {
            bad = imoabc_cli_double(v, 1e-9, 1e6, &x);
            o->tracker.goal_tolerance_m = x;
        } else if (strcmp(a, "--max-off-path") == 0) {
            bad = imoabc_cli_double(v, 0.0, 1e6, &o->max_off_path_m);
        } else {
            fprintf(stderr, "imoabc-plannerd: unknown option %s (see --help)\n", a);
            return 2;
        }
        if (missing) {
            fprintf(stderr, "imoabc-plannerd: %s needs a value (see --help)\n", a);
            return 2;
        }
        if (bad) {
            fprintf(stderr, "imoabc-plannerd: bad value '%s' for %s\n", v, a);
            return 2;
        }
    }
    return -1;
}

/* SIGINT and SIGTERM stop the daemon cleanly; SIGPIPE is ignored. */
static void install_signals(void)
{
    struct sigaction sa;

    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_signal;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, NULL);
    sigaction(SIGTERM, &sa, NULL);
    /* A hub that goes away must cost a reconnect, not the process. */
    sa.sa_handler = SIG_IGN;
    sigaction(SIGPIPE, &sa, NULL);
}

/* Serve d on LCM until a signal: create the lcm_t (again, with backoff,
 * whenever it is missing or its connection is lost) and spin it. */
static void serve(imoabc_plannerd_t *d, const char *url, int quiet)
{
    lcm_t *lc = NULL;
    int backoff_ms = 100;
    int32_t attempt = 0;

    double up_since_s = 0.0;

    while (!g_stop) {
        if (lc == NULL) {
            lc = lcm_create(url);
            /* A tcpq client created with no hub has no socket: fileno -1. */
            if (lc == NULL || lcm_get_fileno(lc) < 0 || imoabc_plannerd_attach(d, lc) != 0) {
                if (lc != NULL) {
                    lcm_destroy(lc);
                    lc = NULL;
                }
                if (!quiet) {
                    fprintf(stderr, "imoabc-plannerd: LCM not available, retry in %d ms\n",
                            backoff_ms);
                }
                attempt++;
                sleep_ms(backoff_ms);
                backoff_ms = backoff_ms * 2 > 2000 ? 2000 : backoff_ms * 2;
                continue;
            }
            if (attempt > 0) {
                /* The attempts of this outage; the next one counts anew. */
                imoabc_plannerd_note_reconnect(d, attempt);
                attempt = 0;
            }
            up_since_s = imoabc_cli_mono_s();
        }
        if (imoabc_plannerd_spin(d, 100) < 0) {
            if (g_stop) {
                break; /* the signal interrupted the wait: not a lost hub */
            }
            imoabc_plannerd_detach(d);
            lcm_destroy(lc);
            lc = NULL;
            attempt++;
            /* A connection that is lost as soon as it is made (a file://
             * log at its end, a hub that drops us) must not spin: back off
             * unless it had stayed up a while. */
            if (imoabc_cli_mono_s() - up_since_s >= 2.0) {
                backoff_ms = 100;
            }
            if (!quiet) {
                fprintf(stderr, "imoabc-plannerd: LCM connection lost; recreating it in %d ms\n",
                        backoff_ms);
            }
            sleep_ms(backoff_ms);
            backoff_ms = backoff_ms * 2 > 2000 ? 2000 : backoff_ms * 2;
        }
    }
    if (lc != NULL) {
        /* A robot being driven must not keep its last arc after we go. The
         * socket is drained a moment so that the command leaves it. */
        if (imoabc_plannerd_stop_robot(d)) {
            int k;
            for (k = 0; k < 3 && imoabc_plannerd_spin(d, 50) >= 0; ++k) {
            }
        }
        imoabc_plannerd_detach(d);
        lcm_destroy(lc);
    }
}

int main(int argc, char **argv)
{
    imoabc_plannerd_options_t o;
    imoabc_plannerd_t *d;
    const char *url = getenv("LCM_DEFAULT_URL");
    char reason[160];
    int quiet = 0, code;

    imoabc_plannerd_options_default(&o);
    code = parse_options(argc, argv, &o, &url, &quiet);
    if (code >= 0) {
        return code;
    }
    if (quiet) {
        o.log = NULL;
    }
    d = imoabc_plannerd_create(&o, reason, sizeof reason);
    if (d == NULL) {
        fprintf(stderr, "imoabc-plannerd: %s\n", reason);
        return 1;
    }
    install_signals();
    if (!quiet) {
        fprintf(stderr, "imoabc-plannerd: started, LCM %s\n", url != NULL ? url : "(default)");
    }
    serve(d, url, quiet);
    imoabc_plannerd_destroy(d);
    if (!quiet) {
        fprintf(stderr, "imoabc-plannerd: stopped\n");
    }
    return 0;
}
