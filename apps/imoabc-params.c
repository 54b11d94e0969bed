/*
 * imoabc-params - changes the planner daemon's parameters while it runs
 * (docs/lcm.md, "planner_params_t"): the default deadline, the robot radius
 * paths keep from obstacles, the radius the safety layers spread over and
 * the planner mode. It sends one planner_params_t and waits for the
 * daemon's answer on the status channel, which names the message's id.
 *
 * Exit: 0 the daemon applied it, 3 the daemon refused it (its reason on
 * stderr), 4 no answer within --timeout, 1 LCM cannot be set up, 2 bad
 * options.
 */
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <lcm/lcm.h>

#include "cli.h"
#include "lcm/channels.h"

#include "imoabc_planner_params_t.h"
#include "imoabc_planner_status_t.h"

typedef struct {
    const char *url, *ch_params, *ch_status, *mode;
    double deadline_ms, robot_radius, inflation_radius, timeout_s;
    int has_deadline, has_robot_radius, has_inflation_radius, quiet;
    int64_t id;
} opts_t;

typedef struct {
    const opts_t *o;
    char tag[48];     /* "params N " as the daemon's reason starts */
    int answered;     /* 1 applied, 2 refused */
    char reason[512];
} wait_t;

static volatile sig_atomic_t g_stop;
static imoabc_cli_channels_t g_channels; /* the names --channel-prefix makes */

static void on_stop(int sig)
{
    (void)sig;
    g_stop = 1;
}

/* A radius, or a word for the default: "robot" (the robot's own circle)
 * for --robot-radius, "map" (the map message's layers) for
 * --inflation-radius; both are sent as -1. */
static int read_radius(const imoabc_cli_opt_t *opt, const char *value, char *why, size_t why_len)
{
    const char *word = strcmp(opt->name, "--robot-radius") == 0 ? "robot" : "map";
    char *end;
    double r;

    if (strcmp(value, word) == 0) {
        *(double *)opt->dest = -1.0;
        return 0;
    }
    r = strtod(value, &end);
    if (end == value || *end != '\0' || !isfinite(r) || r < 0.0 || r > 1e9) {
        (void)snprintf(why, why_len, "want a number of map units in 0..1e9, or \"%s\"", word);
        return -1;
    }
    *(double *)opt->dest = r;
    return 0;
}

static int parse(int argc, char **argv, opts_t *o)
{
    static const char *const modes[] = {"improved", "paper", NULL};
    int code;
    imoabc_cli_opt_t opts[] = {
        {IMOABC_CLI_GROUP("parameters (at least one):")},
        {IMOABC_CLI_DEADLINE_MS(&o->deadline_ms,
                                "the deadline of a request that says 0, rounded up to whole "
                                "ms; 0 = none"),
         .given = &o->has_deadline, .dflt = "unchanged"},
        {IMOABC_CLI_CUSTOM("--robot-radius", "R|robot", read_radius, &o->robot_radius,
                           "clearance every path keeps from obstacles, map units of the map "
                           "in force; robot = the robot's own circle about P"),
         .given = &o->has_robot_radius, .dflt = "unchanged"},
        {IMOABC_CLI_CUSTOM("--inflation-radius", "D|map", read_radius, &o->inflation_radius,
                           "spread the safety layers over D map units; map = the map "
                           "message's own layers"),
         .given = &o->has_inflation_radius, .dflt = "unchanged"},
        {IMOABC_CLI_CHOICE("--mode", "MODE", modes, &o->mode,
                           "the improved IMO-ABC or the paper's exactly"),
         .dflt = "unchanged"},
        {IMOABC_CLI_GROUP("LCM:")},
        {IMOABC_CLI_LCM_URL(&o->url)},
        {IMOABC_CLI_CHANNEL_PREFIX(&g_channels)},
        {IMOABC_CLI_CHANNEL("--params-channel", IMOABC_LCM_CH_PLANNER_PARAMS, &o->ch_params,
                            "parameters, sent")},
        {IMOABC_CLI_CHANNEL("--status-channel", IMOABC_LCM_CH_PLANNER_STATUS, &o->ch_status,
                            "the daemon's answer, received")},
        {IMOABC_CLI_INT("--id", "N", NULL, 0, INT64_MAX, &o->id,
                        "the message's params_id, named in the answer"),
         .dflt = "the time in microseconds"},
        {IMOABC_CLI_DOUBLE("--timeout", "S", "s", 0.01, 3600.0, &o->timeout_s,
                           "give up when no answer came by then")},
        {IMOABC_CLI_GROUP("other:")},
        {IMOABC_CLI_FLAG("--quiet", &o->quiet, "nothing on stdout")},
    };
    const imoabc_cli_t cli = {
        .prog = "imoabc-params",
        .synopsis = "[parameters] [options]",
        .about = "Changes the parameters of a running imoabc-plannerd (docs/lcm.md) and waits\n"
                 "for its answer. The daemon checks the whole message and applies it between\n"
                 "plans, or refuses it whole; a goal in force is planned again when the\n"
                 "robot or inflation radius changed. Exit: 0 applied, 3 refused, 4 no answer.\n",
        IMOABC_CLI_TABLE(opts),
        .usage_status = 2,
    };

    code = imoabc_cli_run(&cli, argc, argv);
    if (code < 0 && !o->has_deadline && !o->has_robot_radius && !o->has_inflation_radius &&
        o->mode == NULL) {
        fprintf(stderr, "imoabc-params: nothing to change: give --deadline-ms, --robot-radius, "
                        "--inflation-radius or --mode (see --help)\n");
        return 2;
    }
    return code;
}

static void on_status(const lcm_recv_buf_t *rb, const char *channel,
                      const imoabc_planner_status_t *m, void *user)
{
    wait_t *w = (wait_t *)user;
    (void)rb;
    (void)channel;
    if (w->answered || m->channel == NULL || m->reason == NULL ||
        strcmp(m->channel, w->o->ch_params) != 0 || strncmp(m->reason, w->tag, strlen(w->tag)) != 0) {
        return;
    }
    if (m->event == IMOABC_PLANNER_STATUS_T_EVENT_PARAMS) {
        w->answered = 1;
    } else if (m->event == IMOABC_PLANNER_STATUS_T_EVENT_REJECTED) {
        w->answered = 2;
    } else {
        return;
    }
    (void)snprintf(w->reason, sizeof w->reason, "%s", m->reason);
}

int main(int argc, char **argv)
{
    opts_t o;
    wait_t w;
    imoabc_planner_params_t msg;
    imoabc_planner_status_t_subscription_t *sub;
    lcm_t *lc;
    double end;
    int code;

    memset(&o, 0, sizeof o);
    o.url = getenv("LCM_DEFAULT_URL");
    o.timeout_s = 5.0;
    o.id = -1;
    code = parse(argc, argv, &o);
    if (code >= 0) {
        return code;
    }
    memset(&msg, 0, sizeof msg);
    msg.utime = imoabc_cli_utime_now();
    msg.params_id = o.id >= 0 ? o.id : msg.utime;
    msg.has_deadline = (int8_t)(o.has_deadline > 0);
    msg.deadline_ms = (int32_t)ceil(o.deadline_ms);
    msg.has_robot_radius = (int8_t)(o.has_robot_radius > 0);
    msg.robot_radius = o.robot_radius;
    msg.has_inflation_radius = (int8_t)(o.has_inflation_radius > 0);
    msg.inflation_radius = o.inflation_radius;
    msg.mode = o.mode == NULL                     ? IMOABC_PLANNER_PARAMS_T_MODE_KEEP
               : strcmp(o.mode, "paper") == 0 ? IMOABC_PLANNER_PARAMS_T_MODE_PAPER
                                                  : IMOABC_PLANNER_PARAMS_T_MODE_IMPROVED;

    imoabc_cli_stop_signals(on_stop);
    lc = lcm_create(o.url);
    if (lc == NULL || lcm_get_fileno(lc) < 0) {
        fprintf(stderr, "imoabc-params: cannot connect to LCM (%s)\n",
                o.url != NULL ? o.url : "LCM's default URL");
        if (lc != NULL) {
            lcm_destroy(lc);
        }
        return 1;
    }
    memset(&w, 0, sizeof w);
    w.o = &o;
    (void)snprintf(w.tag, sizeof w.tag, "params %lld ", (long long)msg.params_id);
    sub = imoabc_planner_status_t_subscribe(lc, o.ch_status, on_status, &w);
    if (sub == NULL || imoabc_planner_params_t_publish(lc, o.ch_params, &msg) != 0) {
        fprintf(stderr, "imoabc-params: cannot subscribe or publish on LCM\n");
        if (sub != NULL) {
            imoabc_planner_status_t_unsubscribe(lc, sub);
        }
        lcm_destroy(lc);
        return 1;
    }
    end = imoabc_cli_mono_s() + o.timeout_s;
    while (!w.answered && !g_stop && imoabc_cli_mono_s() < end) {
        if (lcm_handle_timeout(lc, 50) < 0) {
            break;
        }
    }
    imoabc_planner_status_t_unsubscribe(lc, sub);
    lcm_destroy(lc);
    if (w.answered == 1) {
        if (!o.quiet) {
            printf("%s\n", w.reason);
        }
        return 0;
    }
    if (w.answered == 2) {
        fprintf(stderr, "imoabc-params: the daemon refused it: %s\n", w.reason);
        return 3;
    }
    fprintf(stderr,
            "imoabc-params: no answer on %s within %g s (is imoabc-plannerd running on this "
            "URL, listening on %s?)\n",
            o.ch_status, o.timeout_s, o.ch_params);
    return 4;
}
