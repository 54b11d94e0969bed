/*
 * apps/goal_options.c - imoabc-goal's command line (apps/goal_app.h): the
 * option table, and what follows from it (the goal from --map, the whole
 * ms of the deadline, the fit check only with a map).
 */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "imoabc_plan_request_t.h"

#include "cli.h"
#include "goal_app.h"
#include "lcm/channels.h"

/* --channel-prefix and the channel names made with it. */
static imoabc_cli_channels_t g_channels;

/* --follow knee | shortest | safest | INDEX */
static int read_follow(const imoabc_cli_opt_t *opt, const char *value, char *why, size_t len)
{
    goal_opts_t *o = (goal_opts_t *)opt->dest;
    long long n = 0;

    if (strcmp(value, "knee") == 0) {
        o->follow = IMOABC_PLAN_REQUEST_T_FOLLOW_KNEE;
    } else if (strcmp(value, "shortest") == 0) {
        o->follow = IMOABC_PLAN_REQUEST_T_FOLLOW_SHORTEST;
    } else if (strcmp(value, "safest") == 0) {
        o->follow = IMOABC_PLAN_REQUEST_T_FOLLOW_SAFEST;
    } else if (imoabc_cli_long(value, 0, 1000000, &n) == 0) {
        o->follow = IMOABC_PLAN_REQUEST_T_FOLLOW_INDEX;
        o->follow_index = (int32_t)n;
    } else {
        snprintf(why, len, "want knee, shortest, safest or a path index 0..1000000");
        return -1;
    }
    return 0;
}

/* Returns -1 to go on, else the exit status (0 after --help). */
int parse_args(int argc, char **argv, goal_opts_t *o)
{
    imoabc_point_t goal = {0.0, 0.0};
    double deadline_ms = 0.0;
    int no_fit = 0, code;

    memset(o, 0, sizeof *o);
    o->url = getenv("LCM_DEFAULT_URL");
    o->follow = IMOABC_PLAN_REQUEST_T_FOLLOW_KNEE;
    o->timeout_s = 120.0;
    o->check_tol_m = 0.03;
    o->fit = 1;
    o->fit_margin_m = 0.015;
    imoabc_robot_default(&o->robot);
    o->request_id = imoabc_cli_utime_now() % 1000000000;
    {
        imoabc_cli_opt_t opts[] = {
            {IMOABC_CLI_GROUP("goal:")},
            {IMOABC_CLI_POINT("--goal", "X,Y", "map units", -HUGE_VAL, HUGE_VAL, &goal, "goal"),
             .dflt = "the goal of --map", .given = &o->has_goal},
            {IMOABC_CLI_DOUBLE("--goal-heading", "TH", "rad", -10.0, 10.0, &o->goal_theta,
                               "the heading the robot ends with: it turns in place at the "
                               "goal (counter-clockwise from +x)"),
             .dflt = "any", .given = &o->has_goal_theta},
            {IMOABC_CLI_FILE("--map", &o->map_path, "take the goal from this map file")},
            {IMOABC_CLI_CUSTOM("--follow", "WHICH", read_follow, o,
                               "path to follow: knee, shortest, safest or INDEX"),
             .dflt = "knee"},
            {IMOABC_CLI_INT("--iterations", "N", NULL, 0, IMOABC_MAX_ITERATIONS, &o->iterations,
                            "Imax, 0 = the daemon's default")},
            {IMOABC_CLI_DEADLINE_MS(&deadline_ms, "planning budget, rounded up to whole ms; "
                                                  "0 = the daemon's default")},
            {IMOABC_CLI_SEED(&o->seed, "planner seed, 0 = the daemon's default")},
            {IMOABC_CLI_INT("--request-id", "N", NULL, 0, INT64_MAX, &o->request_id,
                            "the request's id"),
             .dflt = "derived from the clock"},
            {IMOABC_CLI_DOUBLE("--timeout", "S", "s", 0.001, 1e9, &o->timeout_s,
                               "give up after S seconds")},
            {IMOABC_CLI_DOUBLE("--check-tolerance-m", "M", "m", 1e-9, 1e6, &o->check_tol_m,
                               "the final pose must be within M metres of the goal")},
            {IMOABC_CLI_GROUP("the body's fit:")},
            {IMOABC_CLI_FLAG("--no-fit", &no_fit,
                             "follow the requested path without the footprint check")},
            {IMOABC_CLI_DOUBLE("--fit-margin-m", "M", "m", 0.0, 1e6, &o->fit_margin_m,
                               "grow the body by M metres in the check")},
            {IMOABC_CLI_MAP_UNIT_M(&o->map_unit_m), .dflt = "0.01; 1 for ROS maps"},
            IMOABC_CLI_ROBOT_BODY(&o->robot),
            {IMOABC_CLI_GROUP("LCM:")},
            {IMOABC_CLI_LCM_URL(&o->url)},
            {IMOABC_CLI_CHANNEL_PREFIX(&g_channels)},
            {IMOABC_CLI_CHANNEL("--request-channel", IMOABC_LCM_CH_PLAN_REQUEST, &o->ch_request,
                                "plan requests, sent")},
            {IMOABC_CLI_CHANNEL("--state-channel", IMOABC_LCM_CH_ROBOT_STATE, &o->ch_state,
                                "robot states, received")},
            {IMOABC_CLI_CHANNEL("--status-channel", IMOABC_LCM_CH_PLANNER_STATUS, &o->ch_status,
                                "planner status, received")},
            {IMOABC_CLI_CHANNEL("--pareto-channel", IMOABC_LCM_CH_PARETO_SET, &o->ch_pareto,
                                "Pareto sets, received")},
            {IMOABC_CLI_GROUP("other:")},
            {IMOABC_CLI_FLAG("--quiet", &o->quiet, "only the result line")},
        };
        const imoabc_cli_t cli = {
            .prog = "imoabc-goal",
            .synopsis = "(--goal X,Y | --map FILE) [options]",
            .about = "Sends a goal to imoabc-plannerd and watches the robot reach it.\n",
            .epilog = "exit status: 0 reached, 2 collision, 3 planner failure, 4 timeout,\n"
                      "             5 superseded by another request, 1 error\n",
            IMOABC_CLI_TABLE(opts),
            .usage_status = 1,
        };
        code = imoabc_cli_run(&cli, argc, argv);
    }
    if (code >= 0) {
        return code;
    }
    o->goal_x = goal.x;
    o->goal_y = goal.y;
    o->deadline_ms = (int32_t)ceil(deadline_ms);
    o->fit = !no_fit;
    if (o->map_path != NULL) {
        /* Probed once: a raster map's probe reads every pixel. Its format
         * gives the unit; without --goal the map must give the goal. */
        imoabc_map_info_t info;
        imoabc_map_error_t err;
        char msg[512];
        memset(&info, 0, sizeof info);
        if (imoabc_map_probe(o->map_path, &info, &err) == IMOABC_OK) {
            o->map_format = info.format;
        } else if (!o->has_goal) {
            imoabc_map_error_format(&err, msg, (int32_t)sizeof msg);
            fprintf(stderr, "imoabc-goal: %s\n", msg);
            return 1;
        }
        if (!o->has_goal) {
            if (!info.has_goal) {
                fprintf(stderr, "imoabc-goal: %s has no goal; give --goal X,Y\n", o->map_path);
                return 1;
            }
            o->goal_x = info.goal.x;
            o->goal_y = info.goal.y;
            o->has_goal = 1;
        }
    }
    if (!o->has_goal) {
        fprintf(stderr, "imoabc-goal: give --goal X,Y or --map FILE (see --help)\n");
        return 1;
    }
    if (o->map_path == NULL) {
        o->fit = 0; /* nothing to check against */
    }
    return -1;
}
