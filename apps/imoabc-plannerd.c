/*
 * imoabc-plannerd - the IMO-ABC planner daemon on LCM.
 *
 * Subscribes to the map, plan requests, robot state and robot commands;
 * plans with the core under each request's budget; publishes the Pareto
 * set; follows the chosen path with the tracker and publishes wheel speeds
 * at a fixed rate until the goal is reached; replans when a new map arrives
 * while a goal is active; cancels, stops, resumes and emergency-stops on
 * command, acknowledging each on its status channel.
 * When the LCM connection breaks (e.g. the tcpq hub restarts) it recreates
 * the lcm_t and its subscriptions, with backoff. docs/lcm.md has the rest.
 */
#include <errno.h>
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include <lcm/lcm.h>

#include "cli.h"
#include "lcm/convert.h"
#include "lcm/plannerd.h"

static volatile sig_atomic_t g_stop = 0; /* set by the signal handler only */

/* --channel-prefix and the channel names made with it: they outlive the
 * daemon, as its options require. */
static imoabc_cli_channels_t g_channels;

static void on_signal(int sig)
{
    (void)sig;
    g_stop = 1;
}

static void sleep_ms(int ms)
{
    struct timespec ts;
    ts.tv_sec = ms / 1000;
    ts.tv_nsec = (long)(ms % 1000) * 1000000L;
    while (nanosleep(&ts, &ts) != 0 && errno == EINTR && !g_stop) {
    }
}

/* The daemon counts whole milliseconds, as a plan request does. */
typedef char deadline_bound_is_the_protocols
    [IMOABC_CLI_MAX_DEADLINE_MS == IMOABC_LCM_MAX_DEADLINE_MS ? 1 : -1];
/* Channel names are checked against LCM's own limit. */
typedef char channel_bound_is_lcms[IMOABC_CLI_MAX_CHANNEL == LCM_MAX_CHANNEL_NAME_LENGTH ? 1 : -1];

/* Parse argv into o, *url and *quiet. Returns -1 to go on, else the exit
 * code (0 after --help, 2 for a bad option, with a one-line reason). */
static int parse_options(int argc, char **argv, imoabc_plannerd_options_t *o, const char **url,
                         int *quiet)
{
    double deadline_ms = o->default_deadline_ms, turn_radius = -1.0;
    int paper = o->paper != 0, code, unit_given = 0;
    imoabc_cli_opt_t opts[] = {
        {IMOABC_CLI_GROUP("LCM:")},
        {IMOABC_CLI_LCM_URL(url)},
        {IMOABC_CLI_CHANNEL_PREFIX(&g_channels)},
        {IMOABC_CLI_CHANNEL("--map-channel", IMOABC_PLANNERD_CH_MAP, &o->ch_map,
                            "maps, received")},
        {IMOABC_CLI_CHANNEL("--request-channel", IMOABC_PLANNERD_CH_REQUEST, &o->ch_request,
                            "plan requests, received")},
        {IMOABC_CLI_CHANNEL("--state-channel", IMOABC_PLANNERD_CH_STATE, &o->ch_state,
                            "robot states, received")},
        {IMOABC_CLI_CHANNEL("--command-channel", IMOABC_PLANNERD_CH_COMMAND, &o->ch_command,
                            "robot commands (cancel, stop, resume, emergency stop, release), "
                            "received")},
        {IMOABC_CLI_CHANNEL("--pareto-channel", IMOABC_PLANNERD_CH_PARETO, &o->ch_pareto,
                            "Pareto sets, sent")},
        {IMOABC_CLI_CHANNEL("--wheels-channel", IMOABC_PLANNERD_CH_WHEELS, &o->ch_wheels,
                            "wheel speeds, sent")},
        {IMOABC_CLI_CHANNEL("--status-channel", IMOABC_PLANNERD_CH_STATUS, &o->ch_status,
                            "planner status, sent")},
        {IMOABC_CLI_CHANNEL("--params-channel", IMOABC_PLANNERD_CH_PARAMS, &o->ch_params,
                            "parameter changes (planner_params_t), received")},
        {IMOABC_CLI_GROUP("planning:")},
        {IMOABC_CLI_INT("--max-cells", "N", "cells", 1, IMOABC_MAX_CELLS, &o->max_cells,
                        "largest map accepted")},
        {IMOABC_CLI_INT("--population", "N", NULL, 4, IMOABC_MAX_POPULATION, &o->population,
                        "population size Ps")},
        {IMOABC_CLI_FLAG("--paper", &paper,
                         "the paper's IMO-ABC exactly, without the improvements that are on "
                         "by default (docs/improved.md)")},
        {IMOABC_CLI_INT("--iterations", "N", NULL, 1, IMOABC_MAX_ITERATIONS,
                        &o->default_iterations, "Imax when a request says 0")},
        {IMOABC_CLI_INT("--max-iterations", "N", NULL, 1, IMOABC_MAX_ITERATIONS,
                        &o->max_iterations, "largest Imax a request may ask for")},
        {IMOABC_CLI_DEADLINE_MS(&deadline_ms, "deadline when a request says 0, rounded up to "
                                              "whole ms; 0 = none")},
        {IMOABC_CLI_INT("--replan-deadline-ms", "MS", "ms", 0, IMOABC_CLI_MAX_DEADLINE_MS,
                        &o->replan_deadline_ms,
                        "budget of a replan (a new map, the robot off its path)")},
        {IMOABC_CLI_SEED(&o->default_seed, "seed when a request says 0")},
        {IMOABC_CLI_GROUP("rates:")},
        {IMOABC_CLI_DOUBLE("--control-hz", "HZ", "Hz", 1.0, 1000.0, &o->control_rate_hz,
                           "wheel speed rate while following")},
        {IMOABC_CLI_DOUBLE("--status-hz", "HZ", "Hz", 0.01, 100.0, &o->status_rate_hz,
                           "heartbeat rate")},
        {IMOABC_CLI_DOUBLE("--state-timeout", "S", "s", 0.001, 60.0, &o->state_timeout_s,
                           "a robot state older than this: the robot is stopped")},
        {IMOABC_CLI_GROUP("robot:")},
        {IMOABC_CLI_MAP_UNIT_M(&o->tracker.map_unit_m), .given = &unit_given,
         .dflt = "0.01, for maps whose message does not say their unit; a map that says "
                 "another is refused"},
        IMOABC_CLI_ROBOT_WHEELS(&o->robot),
        IMOABC_CLI_ROBOT_BODY(&o->robot),
        {IMOABC_CLI_ROBOT_RADIUS(&o->robot_radius),
         .dflt = "the circle about P that holds the body"},
        {IMOABC_CLI_INFLATION_RADIUS(&o->inflation_radius),
         .dflt = "the map message's layers"},
        {IMOABC_CLI_DOUBLE("--min-turn-radius", "R", "map units", 0.0, 1e9, &turn_radius,
                           "smooth the Pareto set into arcs of radius >= R, evaluate and filter "
                           "it on the curves, send them in the set and follow the chosen curve "
                           "(docs/smoothing.md); 0 = polylines, followed with a stop at every "
                           "sharp corner"),
         .dflt = "the robot's: at --max-speed within the wheel and turn-rate limits "
                 "(0.1 m: 10 units at 1 cm)"},
        {IMOABC_CLI_GROUP("following:")},
        {IMOABC_CLI_DOUBLE("--max-speed", "V", "m/s", 0.0, 1e6, &o->tracker.max_speed_m_s,
                           "cap on the forward speed; 0 = the wheel limit")},
        {IMOABC_CLI_DOUBLE("--lookahead", "M", "m", 1e-9, 1e6, &o->tracker.lookahead_m,
                           "pure pursuit lookahead")},
        {IMOABC_CLI_DOUBLE("--goal-tolerance", "M", "m", 1e-9, 1e6,
                           &o->tracker.goal_tolerance_m, "the goal is reached this close")},
        {IMOABC_CLI_DOUBLE("--max-off-path", "M", "m", 0.0, 1e6, &o->max_off_path_m,
                           "a robot farther from its path is stopped and replanned for from "
                           "where it is; 0 = never")},
        {IMOABC_CLI_GROUP("other:")},
        {IMOABC_CLI_FLAG("--quiet", quiet, "no log lines")},
    };
    const imoabc_cli_t cli = {
        .prog = "imoabc-plannerd",
        .synopsis = "[options]",
        .about = "The IMO-ABC planner daemon on LCM: plans a Pareto set for each plan request\n"
                 "and follows the chosen path; obeys robot_command_t (CANCEL, STOP, RESUME,\n"
                 "ESTOP, RELEASE) and acknowledges each (docs/lcm.md).\n",
        IMOABC_CLI_TABLE(opts),
        .usage_status = 2,
    };
    code = imoabc_cli_run(&cli, argc, argv);
    o->default_deadline_ms = (int32_t)ceil(deadline_ms);
    o->paper = paper;
    o->map_unit_given = unit_given > 0;
    if (turn_radius >= 0.0) {
        o->min_turn_radius = turn_radius;
        o->turn_radius_from_robot = 0;
    }
    return code;
}

/* SIGINT and SIGTERM stop the daemon cleanly; SIGPIPE is ignored. */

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
    imoabc_error_t err;
    char msg[IMOABC_ERROR_TEXT_MAX];
    int quiet = 0, code;

    imoabc_plannerd_options_default(&o);
    code = parse_options(argc, argv, &o, &url, &quiet);
    if (code >= 0) {
        return code;
    }
    if (quiet) {
        o.log = NULL;
    }
    d = imoabc_plannerd_create(&o, &err);
    if (d == NULL) {
        fprintf(stderr, "imoabc-plannerd: %s\n", imoabc_error_format(&err, msg, sizeof msg));
        return 1;
    }
    imoabc_cli_stop_signals(on_signal);
    if (!quiet) {
        fprintf(stderr, "imoabc-plannerd: started, LCM %s\n", url != NULL ? url : "(default)");
        fprintf(stderr, "imoabc-plannerd: channels %s, %s, %s in; %s, %s, %s out\n", o.ch_map,
                o.ch_request, o.ch_state, o.ch_pareto, o.ch_wheels, o.ch_status);
    }
    serve(d, url, quiet);
    imoabc_plannerd_destroy(d);
    if (!quiet) {
        fprintf(stderr, "imoabc-plannerd: stopped\n");
    }
    return 0;
}
