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

#define PROG "imoabc-render"
#define MAX_FRONT_POINTS 4096
#define MAX_PATHS 1024
#define MAX_HV_VALUES (1L << 20) /* runs x iterations per file, 8 MiB */
#define MAX_POSES 2000000L
#define MAX_LOG_EVENTS 100000000L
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
    const char *png, *front_png, *hv_png;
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
    int32_t log_has_set;
    imoabc_objectives_t log_ideal, log_nadir;
} state_t;

/* Each returns 0, or nonzero after a line on stderr saying what failed. */
int load_map(const options_t *o, state_t *s);  /* --map */
int read_log(const options_t *o, state_t *s);  /* --lcm-log: map, states, a Pareto set */
int read_csvs(const options_t *o, state_t *s); /* --front-csv, --hv-csv, --paths-csv */
void state_free(state_t *s);

#endif
