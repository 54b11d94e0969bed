/*
 * apps/goal_app.h - what the three files of imoabc-goal share:
 * apps/imoabc-goal.c talks to the daemon and watches the robot,
 * apps/goal_options.c reads the command line, apps/goal_fit.c checks
 * which path of a Pareto set the robot's body fits along. Program-local:
 * nothing here is installed.
 */
#ifndef IMOABC_APPS_GOAL_APP_H
#define IMOABC_APPS_GOAL_APP_H

#include <stdint.h>

#include "imoabc/collision.h"
#include "imoabc/grid.h"
#include "imoabc/kinematics.h"
#include "imoabc/mapio.h"

#include "imoabc_pareto_set_t.h"
#include "imoabc_robot_state_t.h"

typedef struct {
    const char *url, *map_path;
    const char *ch_request, *ch_state, *ch_status, *ch_pareto, *ch_command;
    int has_goal;
    double goal_x, goal_y;
    int has_goal_theta;  /* --goal-heading given */
    double goal_theta;   /* rad */
    int8_t follow;
    int32_t follow_index, iterations, deadline_ms;
    int64_t seed, request_id;
    /* A command to send instead of a goal (robot_command_t CANCEL ..
     * RELEASE; 0: none, send the goal): its id, and for CANCEL and STOP the
     * gentlest braking asked for (0: the robot's limit). request_id is then
     * the goal it is about, -1 for whatever is in force. */
    int8_t command;
    int64_t command_id;
    double max_wheel_decel;
    double timeout_s;
    double check_tol_m;  /* the final pose must be this close, metres */
    int fit;             /* choose a path the body fits along */
    double fit_margin_m; /* body growth in the fit check, metres */
    double map_unit_m;   /* 0: by map format */
    imoabc_map_format_t map_format; /* of --map, as probed once; 0 when unknown */
    imoabc_robot_t robot;
    int quiet;
} goal_opts_t;

typedef struct {
    goal_opts_t o;
    int have_state, have_map, sent, acked, done, result, no_map;
    /* While the daemon holds no map: how often it refused one, and why
     * the last time (a map it cannot use never arrives otherwise). */
    int map_refusals;
    char map_refused[256];
    imoabc_robot_state_t rs;
    double sent_t, driven, max_cross;
    double start_x, start_y, start_theta; /* the first request's start */
    double last_x, last_y;
    int64_t states, malformed;
    /* Fitting: phase 0 plans only, phase 1 follows the chosen index. */
    int phase, chosen, need_follow;
    int need_stop; /* a path the body does not fit is being followed: stop it */
    int stopped;   /* a STOP command holds our goal (until a RESUME) */
    double chosen_length;
    imoabc_grid_t grid;
    void *grid_buf;
    double scale;
} goal_t;

/* apps/goal_options.c: argv into o. Returns -1 to go on, else the exit
 * status (0 after --help). */
int parse_args(int argc, char **argv, goal_opts_t *o);

/* apps/goal_fit.c: the map for the footprint check into g->grid (0, or -1
 * after saying why); metres per map unit; 1 when the body fits along p
 * (the sweep's verdict in *r); the path to follow, -1 when the body fits
 * along none. */
int load_grid(goal_t *g);
double unit_scale(const goal_opts_t *o);
int path_fits(const goal_t *g, const imoabc_pareto_path_t *p, imoabc_sweep_result_t *r);
int32_t choose_fitting(goal_t *g, const imoabc_pareto_set_t *m);

/* apps/imoabc-goal.c: one line on stdout ("imoabc-goal: ..."); with
 * --quiet only the verdict (REACHED, FAILED, CANCELLED, ACKNOWLEDGED). */
#ifdef __GNUC__
void say(const goal_t *g, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
#endif
void say(const goal_t *g, const char *fmt, ...);

#endif
