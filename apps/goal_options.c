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
#include "imoabc_robot_command_t.h"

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

/* The command flags given, into o->command: at most one, and a command
 * takes no goal. 0 to go on, else the exit status after saying why. */
static int pick_command(goal_opts_t *o, const int flags[5], int decel_given)
{
    static const char *const names[5] = {"--cancel", "--stop", "--resume", "--estop", "--release"};
    int k, n = 0;

    for (k = 0; k < 5; ++k) {
        if (flags[k]) {
            o->command = (int8_t)(IMOABC_ROBOT_COMMAND_T_CANCEL + k);
            ++n;
        }
    }
    if (n > 1) {
        fprintf(stderr, "imoabc-goal: give one of --cancel, --stop, --resume, --estop, --release\n");
        return 1;
    }
    if (n == 1 && (o->has_goal || o->map_path != NULL)) {
        fprintf(stderr, "imoabc-goal: %s sends a command, not a goal: drop --goal and --map\n",
                names[o->command - IMOABC_ROBOT_COMMAND_T_CANCEL]);
        return 1;
    }
    if (decel_given && o->command != IMOABC_ROBOT_COMMAND_T_CANCEL &&
        o->command != IMOABC_ROBOT_COMMAND_T_STOP) {
        fprintf(stderr, "imoabc-goal: --max-wheel-decel goes with --cancel or --stop\n");
        return 1;
    }
    return 0;
}

/* Returns -1 to go on, else the exit status (0 after --help). */
int parse_args(int argc, char **argv, goal_opts_t *o)
{
    imoabc_point_t goal = {0.0, 0.0};
    double deadline_ms = 0.0;
    int no_fit = 0, code, flags[5] = {0, 0, 0, 0, 0}, id_given = 0, timeout_given = 0;
    int decel_given = 0;

    memset(o, 0, sizeof *o);
    o->url = getenv("LCM_DEFAULT_URL");
    o->follow = IMOABC_PLAN_REQUEST_T_FOLLOW_KNEE;
    o->timeout_s = 120.0;
    o->check_tol_m = 0.03;
    o->fit = 1;
    o->fit_margin_m = 0.015;
    imoabc_robot_default(&o->robot);
    o->request_id = imoabc_cli_utime_now() % 1000000000;
    o->command_id = imoabc_cli_utime_now() % 1000000000;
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
                            "the request's id; with a command, the goal it is about"),
             .dflt = "derived from the clock; with a command, whatever goal is in force",
             .given = &id_given},
            {IMOABC_CLI_DOUBLE("--timeout", "S", "s", 0.001, 1e9, &o->timeout_s,
                               "give up after S seconds"),
             .dflt = "120; 5 with a command", .given = &timeout_given},
            {IMOABC_CLI_DOUBLE("--check-tolerance-m", "M", "m", 1e-9, 1e6, &o->check_tol_m,
                               "the final pose must be within M metres of the goal")},
            {IMOABC_CLI_GROUP("the body's fit:")},
            {IMOABC_CLI_FLAG("--no-fit", &no_fit,
                             "follow the requested path without the footprint check")},
            {IMOABC_CLI_DOUBLE("--fit-margin-m", "M", "m", 0.0, 1e6, &o->fit_margin_m,
                               "grow the body by M metres in the check")},
            {IMOABC_CLI_MAP_UNIT_M(&o->map_unit_m), .dflt = "0.01; 1 for ROS maps"},
            IMOABC_CLI_ROBOT_BODY(&o->robot),
            {IMOABC_CLI_GROUP("commands, sent instead of a goal (robot_command_t, docs/lcm.md):")},
            {IMOABC_CLI_FLAG("--cancel", &flags[0],
                             "cancel the goal: the daemon brakes the robot to rest and drops "
                             "the goal")},
            {IMOABC_CLI_FLAG("--stop", &flags[1],
                             "stop the goal: the robot brakes to rest and is held there, the "
                             "goal kept for --resume")},
            {IMOABC_CLI_FLAG("--resume", &flags[2],
                             "go on with the goal a --stop holds, replanned from where the "
                             "robot is")},
            {IMOABC_CLI_FLAG("--estop", &flags[3],
                             "emergency stop: the robot's wheels to zero at once, the goal "
                             "dropped, nothing driven until --release")},
            {IMOABC_CLI_FLAG("--release", &flags[4],
                             "release the emergency stop; the robot stays at rest until a new "
                             "goal")},
            {IMOABC_CLI_INT("--command-id", "N", NULL, 0, INT64_MAX, &o->command_id,
                            "the command's id, echoed in the daemon's acknowledgement"),
             .dflt = "derived from the clock"},
            {IMOABC_CLI_DOUBLE("--max-wheel-decel", "A", "rad/s^2", 0.0, 1e9,
                               &o->max_wheel_decel,
                               "with --cancel or --stop: brake no harder than A, at least a "
                               "tenth of the robot's limit; 0 = the limit"),
             .given = &decel_given},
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
            {IMOABC_CLI_CHANNEL("--command-channel", IMOABC_LCM_CH_COMMAND, &o->ch_command,
                                "robot commands, sent")},
            {IMOABC_CLI_GROUP("other:")},
            {IMOABC_CLI_FLAG("--quiet", &o->quiet, "only the result line")},
        };
        const imoabc_cli_t cli = {
            .prog = "imoabc-goal",
            .synopsis = "(--goal X,Y | --map FILE | --cancel | --stop | --resume | --estop |\n"
                        "        --release) [options]",
            .about = "Sends a goal to imoabc-plannerd and watches the robot reach it; or sends\n"
                     "a command and waits for the daemon's acknowledgement.\n",
            .epilog = "exit status: 0 reached, 2 collision, 3 planner failure, 4 timeout,\n"
                      "             5 superseded by another request, 6 cancelled or\n"
                      "             emergency-stopped by a command, 1 error;\n"
                      "  with a command: 0 acknowledged, 3 refused, 4 no answer, 1 error\n",
            IMOABC_CLI_TABLE(opts),
            .usage_status = 1,
        };
        code = imoabc_cli_run(&cli, argc, argv);
    }
    if (code >= 0) {
        return code;
    }
    code = pick_command(o, flags, decel_given);
    if (code != 0) {
        return code;
    }
    if (o->command != 0) {
        if (!id_given) {
            o->request_id = -1; /* whatever goal is in force */
        }
        if (!timeout_given) {
            o->timeout_s = 5.0;
        }
        o->fit = 0;
        return -1;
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
