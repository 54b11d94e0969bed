/*
 * tests/lcm/lcmtest.h - shared helpers of the LCM tests and benchmark:
 * small hand-built maps, message encoding into malloc'd buffers, a
 * collector of what the daemon publishes, a kinematic stand-in robot, and
 * starting / stopping helper processes by PID on a free loopback port.
 */
#ifndef IMOABC_TEST_LCMTEST_H
#define IMOABC_TEST_LCMTEST_H

#include <stddef.h>
#include <stdint.h>
#include <sys/types.h>

#include <lcm/lcm.h>

#include "imoabc/grid.h"
#include "imoabc/kinematics.h"

#include "imoabc_occupancy_map_t.h"
#include "imoabc_pareto_set_t.h"
#include "imoabc_plan_request_t.h"
#include "imoabc_planner_status_t.h"
#include "imoabc_robot_command_t.h"
#include "imoabc_robot_state_t.h"
#include "imoabc_wheel_speeds_t.h"

/* A grid with its own buffer. */
typedef struct {
    imoabc_grid_t grid;
    imoabc_inflation_t inf;
    void *buf;
} lt_grid_t;

/* The paper's world in miniature: 50 x 50 cells of 10 units, a wall
 * x in [200, 300], y in [100, 400] between start (20, 250) and goal
 * (480, 250). variant 1 adds a block x in [350, 420], y in [200, 300]
 * (a changed map for replanning). */
int lt_grid_make(lt_grid_t *g, int variant);
void lt_grid_free(lt_grid_t *g);

/* Encoded messages, malloc'd; *len set. */
void *lt_encode_map(const lt_grid_t *g, int64_t map_id, int *len);
void *lt_encode_request(const imoabc_plan_request_t *r, int *len);
void *lt_encode_state(const imoabc_robot_state_t *s, int *len);
void *lt_encode_command(const imoabc_robot_command_t *c, int *len);
/* A command of kind (robot_command_t CANCEL ..) with id, about request
 * (-1: whatever is in force), braking at the robot's limit. */
void lt_command_default(imoabc_robot_command_t *c, int8_t kind, int64_t id, int64_t request);
void lt_request_default(imoabc_plan_request_t *r, int64_t id);

/* Wheel commands a collector keeps, from when wheel_hist_n was last set to 0. */
#define LT_WHEEL_HIST 4096

/* Everything the daemon publishes, as seen by a subscriber. */
typedef struct {
    int pareto_count;
    imoabc_pareto_set_t *last_set;   /* deep copy, NULL before the first */
    int status_count;
    int rejected_by_code[16];        /* EVENT_REJECTED counts per CODE_* */
    int goal_reached;
    int reconnected;
    int map_accepted;
    int params_applied;              /* EVENT_PARAMS */
    char last_params_reason[256];    /* reason of the last EVENT_PARAMS */
    int replans;
    int planning_heartbeats;         /* EVENT_HEARTBEAT with STATE_PLANNING */
    int planning_iterations_max;     /* the most iterations one of them gave */
    double plan_done_distance;       /* distance_to_goal of the last EVENT_PLAN_DONE */
    imoabc_planner_status_t last_status_fields; /* strings not kept */
    char last_reject_reason[256];    /* reason of the last EVENT_REJECTED */
    int64_t last_reject_request_id;  /* and the request it was about */
    int64_t last_reject_command_id;  /* and the command (-1: none) */
    int commands;                    /* EVENT_COMMAND statuses */
    imoabc_planner_status_t last_command; /* the last of them, strings not kept */
    char last_command_reason[256];
    int wheels_at_command;           /* wheels_count when it came */
    int wheel_hist_n;                /* wheel commands kept in wheel_hist */
    imoabc_wheel_speeds_t wheel_hist[LT_WHEEL_HIST];
    int wheels_count;
    imoabc_wheel_speeds_t last_wheels;
    double max_wheel_step;           /* largest change of a wheel between two commands */
    lcm_t *lc;
    imoabc_pareto_set_t_subscription_t *s_set;
    imoabc_planner_status_t_subscription_t *s_status;
    imoabc_wheel_speeds_t_subscription_t *s_wheels;
} lt_collector_t;

/* Subscribe (c must be zeroed or freed before). */
void lt_collector_subscribe(lt_collector_t *c, lcm_t *lc);
/* Unsubscribe and drop the last set; call before destroying the lcm_t. */
void lt_collector_free(lt_collector_t *c);

/* A stand-in robot: integrates the last wheel command (rate-free) with the
 * kinematics and reports its state. Units: pose in map units. */
typedef struct {
    imoabc_robot_t robot;
    double map_unit_m;
    imoabc_pose_t pose;
    double w1, w2;
} lt_robot_t;

void lt_robot_init(lt_robot_t *r, double x, double y, double theta);
void lt_robot_step(lt_robot_t *r, double dt_s);
void lt_robot_state(const lt_robot_t *r, imoabc_robot_state_t *s);

/* Monotonic time, microseconds. */
int64_t lt_now_us(void);

/* A TCP port on 127.0.0.1 that was free a moment ago. */
int lt_free_port(void);

/* fork + execvp; returns the child's PID or -1. stdout/stderr of the child
 * go to log_path when not NULL (appended). */
pid_t lt_spawn(char *const argv[], const char *log_path);

/* SIGTERM, wait up to 3 s, then SIGKILL; reaps the child. */
void lt_stop(pid_t pid);

/* Wait until something accepts TCP connections on 127.0.0.1:port. */
int lt_wait_port(int port, int timeout_ms);

/* Sleep, restarting after signals. */
void lt_sleep_ms(int ms);

/* Resident set size of a process, kB (from /proc), -1 on error. */
long lt_rss_kb(pid_t pid);

/* 1 when jar exists and java is on PATH: what the tcpq hub needs. */
int lt_have_java(const char *jar);

/* The LCM hub (lcm.lcm.TCPService from jar) on port; it binds every
 * interface, the tests talk to it on 127.0.0.1 only. Its output is
 * appended to log_path (NULL: none). Returns its PID once it accepts
 * connections (within 20 s), else -1 with the hub stopped. */
pid_t lt_start_hub(const char *jar, int port, const char *log_path);

#endif
