/*
 * apps/plan.h - what the two files of imoabc-plan share: apps/imoabc-plan.c
 * reads the options, loads the map and plans; apps/plan_report.c tells
 * the user (the summary, one line per failure, the exit codes) and writes
 * the CSV and PNG files. Program-local: nothing here is installed.
 */
#ifndef IMOABC_APPS_PLAN_H
#define IMOABC_APPS_PLAN_H

#include <stdint.h>

#include "imoabc/imoabc.h"
#include "imoabc/mapio.h"
#include "imoabc/search.h"
#include "imoabc/smooth.h"

/* Exit codes: one per kind of failure, so scripts can tell them apart. */
enum {
    EXIT_USAGE = 2,      /* bad or missing option, start equals goal */
    EXIT_MAP_READ = 3,   /* map or scenario file cannot be read */
    EXIT_MAP_PARSE = 4,  /* map or scenario file is malformed or unsupported */
    EXIT_OUTSIDE = 5,    /* start or goal outside the map */
    EXIT_BLOCKED = 6,    /* start or goal in an obstacle */
    EXIT_NO_PATH = 7,    /* no collision-free path exists / was found */
    EXIT_CAPACITY = 8,   /* map or run beyond the compiled capacities, or no memory */
    EXIT_OUTPUT = 9,     /* an output file cannot be written */
    EXIT_INTERNAL = 10   /* anything else: a bug, please report */
};

typedef struct {
    const char *map, *scen, *front_csv, *paths_csv, *hv_csv, *png, *algo;
    int has_start, has_goal, scen_index, has_scen_index, png_width, quiet;
    double robot_radius;
    double inflation_radius; /* --inflation-radius, when has_inflation_radius */
    int has_inflation_radius;
    double min_turn_radius; /* --min-turn-radius: 0 = the polylines */
    imoabc_point_t start, goal;
    double deadline_ms;
    int64_t max_evals; /* --max-evals, 0 = none */
    imoabc_abc_config_t cfg;
} options_t;


/* What the output stage needs, from whichever algorithm ran. */
typedef struct {
    const imoabc_path_t *paths;
    const double *hv_history; /* iterations + 1 entries, NULL for BOA* */
    int32_t count, knee, iterations;
    int64_t evaluations;
    double hv, wall_ms;
    int hit_deadline;
    imoabc_objectives_t ideal, nadir; /* the planner's normalisation */
    /* With --min-turn-radius R > 0 (apps/plan_curves.c): paths are the
     * members left after the curves were filtered, each with its curve's
     * objectives, curves[i] what the robot drives for paths[i]; knee and hv
     * are the curves'. NULL: the polylines as planned. */
    const imoabc_curve_t *curves;
    int32_t planned;                /* members before smoothing */
    int32_t blends, shrunk, corners_kept; /* over the members left */
    int64_t samples;                /* samples of the members left */
    double polyline_hv, smooth_ms;
    int hit_evals; /* the run ended at the --max-evals budget */
    size_t workspace_bytes; /* the search's buffer (imoabc_search_size) */
    int seeded;             /* IMO-ABC's grid seeds were used: seeds holds what they did */
    imoabc_grid_seeds_info_t seeds;
    double seeds_ms;        /* the wall time of their BOA* steps */
    int32_t seed_max_cells; /* the largest map they are used on */
} outcome_t;

/* What plan_curves allocates; plan_curves_free releases it. */
typedef struct {
    imoabc_sample_t *pool;
    imoabc_curve_t *curve, *drawn;
    int32_t *order;
    imoabc_objectives_t *obj;
    imoabc_path_t *paths;
    imoabc_seg_entry_t *entries;
} curve_mem_t;

/* The map, the task and the grid a run plans on; buf holds the grid.
 * inflation_from names what spread the safety layers over inflation_span
 * map units (--inflation-radius, or the robot radius on a ROS map); NULL:
 * the map's own layers. */
typedef struct {
    imoabc_map_info_t info;
    const char *inflation_from;
    double inflation_span;
    imoabc_grid_t grid;
    unsigned char *buf;
} world_t;

#ifdef __GNUC__
int fail(int code, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
#endif
/* One line on stderr naming the problem; returns the exit code. */
int fail(int code, const char *fmt, ...);

/* The exit code for a map that failed to load, a planner that failed. */
int exit_for_map(imoabc_status_t st);
int exit_for_plan(imoabc_status_t st);

/* The driver's clock (imoabc/run.h): seconds on the monotonic clock the
 * wall times use; user is unused (imoabc-plan.c). */
double plan_clock_s(void *user);

/* The search an --algo value names (imoabc-plan.c). */
imoabc_algo_t plan_algo(const char *algo);

/* The one-line error on stderr for a planner that failed with st. */
void say_plan_failure(const options_t *o, const world_t *w, imoabc_status_t st,
                      int hit_deadline);

/* A --png image this map cannot have, told before planning. Returns 0 or
 * the exit code, having said why. */
int check_png_size(const options_t *o, const world_t *w);

/* --min-turn-radius R > 0: smooth out's Pareto set on w's grid, evaluate
 * it on the curves and filter it again (imoabc_smooth_set); out then
 * describes the curves (see outcome_t). Nothing happens for R = 0. Returns
 * 0 or the exit code, having said why (apps/plan_curves.c). */
int plan_curves(const options_t *o, const world_t *w, curve_mem_t *mem, outcome_t *out);
void plan_curves_free(curve_mem_t *mem);

/* The summary lines of the curves, when there are any. */
void print_curves_summary(const options_t *o, const outcome_t *out);

/* Write the curves as samples: path,point,x,y,heading_rad,curvature,s,kept.
 * 1 on success, 0 with errno. */
int write_curves_csv(const char *file, const outcome_t *r);


/* The summary on stdout. */
void print_summary(const options_t *o, const world_t *w, const outcome_t *out);

/* Every output name checked before planning; 0 or the exit code, said. */
int check_outputs(const options_t *o);

/* The files the options ask for, all or none. Returns 0 or the exit code,
 * having said why. */
int write_outputs(const options_t *o, const world_t *w, const outcome_t *out);

#endif
