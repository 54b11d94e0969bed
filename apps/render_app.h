/*
 * apps/render_app.h - what the two files of imoabc-render share:
 * apps/imoabc-render.c reads the options and draws the images;
 * apps/render_input.c loads what they are drawn from (the map, the LCM
 * log, the CSV files) into a state_t. Program-local: nothing here is
 * installed.
 */
#ifndef IMOABC_APPS_RENDER_APP_H
#define IMOABC_APPS_RENDER_APP_H

#include <stddef.h>
#include <stdint.h>

#include "imoabc/config.h"
#include "imoabc/grid.h"
#include "imoabc/kinematics.h"
#include "imoabc/mapio.h"
#include "imoabc/render.h"
#include "lcm/followed.h"

#define PROG "imoabc-render"
#define MAX_FRONT_POINTS 4096
#define MAX_PATHS 1024
#define MAX_HV_VALUES (1L << 20) /* runs x iterations per file, 8 MiB */
#define MAX_POSES 2000000L
#define MAX_LOG_EVENTS 100000000L
#define MAX_FOLLOWED_POINTS 65536 /* samples of the curve (or points) one set follows */
/* The largest payload read: a map of IMOABC_MAX_CELLS cells and its fields. */
#define LOG_MAX_PAYLOAD ((size_t)IMOABC_MAX_CELLS + ((size_t)1 << 20))

typedef struct {
    const char *name;
    const char *path;
} named_file_t;

typedef struct {
    const char *map_path, *paths_csv, *lcm_log;
    named_file_t fronts[IMOABC_RENDER_MAX_SERIES];
    int32_t n_fronts;
    named_file_t hvs[IMOABC_RENDER_MAX_SERIES];
    int32_t n_hvs;
    const char *png, *front_png, *hv_png, *tracking_png, *tracking_csv;
    const char *title;
    int32_t width_px;
    int has_ideal, has_nadir;
    imoabc_objectives_t ideal, nadir;
    double map_unit_m;          /* 0 = by map format */
    int has_footprint, no_footprint;
    double fp_length, fp_width, fp_offset;
    const char *ch_map, *ch_state, *ch_pareto;
    int32_t last_set;           /* 1: the log's last Pareto set, 0: its first */
} options_t;

/* Everything loaded, owned here and freed in state_free. */
typedef struct {
    imoabc_grid_t grid;
    void *grid_buf;
    int32_t has_grid;
    imoabc_map_info_t info;
    int32_t has_info;
    char map_name[64];
    double map_unit_m;          /* metres per unit the log's map message says; 0 = not said */
    int32_t has_start, has_goal, map_has_nadir;
    imoabc_point_t start, goal;
    imoabc_objectives_t map_nadir;
    imoabc_path_t *paths;
    int32_t n_paths, knee;
    imoabc_objectives_t *front[IMOABC_RENDER_MAX_SERIES];
    int32_t front_n[IMOABC_RENDER_MAX_SERIES], front_knee[IMOABC_RENDER_MAX_SERIES];
    double *hv[IMOABC_RENDER_MAX_SERIES];
    int32_t hv_runs[IMOABC_RENDER_MAX_SERIES], hv_its[IMOABC_RENDER_MAX_SERIES];
    imoabc_pose_t *poses;
    long n_poses, cap_poses;
    /* --tracking-png: per robot state, its time (s, from the log's first
     * state), the wheel speeds it measured (rad/s) and its distance from
     * the path it was then told to follow (world units; NaN before one). */
    double *trk;                /* 4 per state: t, w1, w2, distance */
    long n_trk;
    int64_t trk_t0_us;
    imoabc_followed_t followed; /* the member the latest set names */
    double *followed_buf;       /* its x, y, k: 3 * MAX_FOLLOWED_POINTS */
    /* Events of the log that do not decode as their channel's message, or
     * that hold values out of range: skipped, counted, the first named. */
    long malformed;
    char first_malformed[256];
    int32_t log_has_set;
    imoabc_objectives_t log_ideal, log_nadir;
} state_t;

/* Each returns 0, or nonzero after a line on stderr saying what failed. */
int load_map(const options_t *o, state_t *s);  /* --map */
int read_log(const options_t *o, state_t *s);  /* --lcm-log: map, states, a Pareto set */
int read_csvs(const options_t *o, state_t *s); /* --front-csv, --hv-csv, --paths-csv */
void state_free(state_t *s);

#endif
