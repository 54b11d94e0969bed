/*
 * imoabc-render - PNG images from the files the other programs write.
 *
 *   map image    a map (--map, or the map in an LCM log) with the Pareto set
 *                of --paths-csv / --front-csv or of the log's last Pareto
 *                set, and the log's robot trajectory with its footprint;
 *   front plot   one or more fronts (--front-csv, repeatable) in objective
 *                space with the ideal and nadir points;
 *   Hv plot      hypervolume convergence (--hv-csv, repeatable).
 *
 * Works without a display (OSMesa). Exit status: 0 done, 1 an input or
 * output failed, 2 bad command line. See docs/rendering.md. The inputs are
 * read by apps/render_input.c.
 */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "imoabc/grid.h"
#include "imoabc/kinematics.h"
#include "imoabc/mapio.h"
#include "imoabc/render.h"
#include "cli.h"
#include "lcm/channels.h"
#include "outputs.h"
#include "render_app.h"

static int parse_pair(const char *s, double *a, double *b, double *c, int32_t *n)
{
    char *end;
    double v[3];
    int32_t k = 0;
    const char *p = s;
    for (k = 0; k < 3; k++) {
        errno = 0;
        v[k] = imoabc_cli_strtod(p, &end);
        if (end == p || errno != 0 || !isfinite(v[k])) {
            return 0;
        }
        if (*end == '\0') {
            k++;
            break;
        }
        if (*end != ',') {
            return 0;
        }
        p = end + 1;
    }
    if (k < 2 || (c == NULL && k > 2) || *end != '\0') {
        return 0;
    }
    *a = v[0];
    *b = v[1];
    if (c != NULL) {
        *c = k > 2 ? v[2] : 0.0;
    }
    if (n != NULL) {
        *n = k;
    }
    return 1;
}

/* NAME=FILE or FILE (then the name is the file's stem). */
static named_file_t named(const char *arg, char *stem_buf, size_t n)
{
    named_file_t f;
    const char *eq = strchr(arg, '=');
    if (eq != NULL && eq != arg) {
        size_t len = (size_t)(eq - arg);
        if (len >= n) {
            len = n - 1;
        }
        memcpy(stem_buf, arg, len);
        stem_buf[len] = '\0';
        f.name = stem_buf;
        f.path = eq + 1;
    } else {
        const char *base = strrchr(arg, '/'), *dot;
        size_t len;
        base = base != NULL ? base + 1 : arg;
        dot = strrchr(base, '.');
        len = dot != NULL && dot != base ? (size_t)(dot - base) : strlen(base);
        if (len >= n) {
            len = n - 1;
        }
        memcpy(stem_buf, base, len);
        stem_buf[len] = '\0';
        f.name = stem_buf;
        f.path = arg;
    }
    return f;
}

static char front_names[IMOABC_RENDER_MAX_SERIES][64];
static char hv_names[IMOABC_RENDER_MAX_SERIES][64];
static char ch_buf[256];
/* --channel-prefix and the log channels made with it. */
static imoabc_cli_channels_t g_channels;

/* No output may name an input or another output: a PNG written over the
 * map, a CSV or the log would destroy it. */
static int check_outputs(const options_t *o)
{
    const char *outs[5] = {o->png, o->front_png, o->hv_png, o->tracking_png, o->tracking_csv};
    static const char *const names[5] = {"--png", "--front-png", "--hv-png", "--tracking-png",
                                         "--tracking-csv"};
    const char *ins[2 + 2 * IMOABC_RENDER_MAX_SERIES];
    imoabc_cli_map_files_t map_files;
    int32_t n_ins = 0, k, j;

    imoabc_cli_map_files(o->map_path, &map_files);
    ins[n_ins++] = o->paths_csv;
    ins[n_ins++] = o->lcm_log;
    for (k = 0; k < o->n_fronts; k++) {
        ins[n_ins++] = o->fronts[k].path;
    }
    for (k = 0; k < o->n_hvs; k++) {
        ins[n_ins++] = o->hvs[k].path;
    }
    for (k = 0; k < 5; k++) {
        int overwrites;
        if (outs[k] == NULL) {
            continue;
        }
        if (outs[k][0] == '\0') {
            fprintf(stderr, PROG ": %s wants a file name, got ''\n", names[k]);
            return -1;
        }
        overwrites = imoabc_cli_overwrites_map(outs[k], &map_files);
        for (j = 0; j < n_ins && !overwrites; j++) {
            overwrites = ins[j] != NULL && imoabc_cli_same_file(outs[k], ins[j]);
        }
        if (overwrites) {
            fprintf(stderr, PROG ": %s %s would overwrite an input\n", names[k], outs[k]);
            return -1;
        }
        for (j = 0; j < k; j++) {
            if (outs[j] != NULL && imoabc_cli_same_file(outs[j], outs[k])) {
                fprintf(stderr, PROG ": %s and %s name the same file, %s\n", names[j], names[k],
                        outs[k]);
                return -1;
            }
        }
    }
    return 0;
}

/* --front-csv and --hv-csv [NAME=]FILE, each given up to
 * IMOABC_RENDER_MAX_SERIES times. */
static int read_series(const imoabc_cli_opt_t *opt, const char *value, char *why, size_t len)
{
    options_t *o = (options_t *)opt->dest;
    int front = opt->name[2] == 'f';
    int32_t *n = front ? &o->n_fronts : &o->n_hvs;
    named_file_t *f;

    if (*n >= IMOABC_RENDER_MAX_SERIES) {
        snprintf(why, len, "at most %d %s files", IMOABC_RENDER_MAX_SERIES, opt->name);
        return -1;
    }
    f = front ? &o->fronts[*n] : &o->hvs[*n];
    *f = named(value, front ? front_names[*n] : hv_names[*n], sizeof front_names[0]);
    if (f->path[0] == '\0') {
        snprintf(why, len, "names no file");
        return -1;
    }
    (*n)++;
    return 0;
}

/* --ideal and --nadir LENGTH,SAFETY */
static int read_objectives(const imoabc_cli_opt_t *opt, const char *value, char *why, size_t len)
{
    imoabc_objectives_t v;

    if (!parse_pair(value, &v.length, &v.safety, NULL, NULL)) {
        snprintf(why, len, "want LENGTH,SAFETY, two decimal numbers");
        return -1;
    }
    *(imoabc_objectives_t *)opt->dest = v;
    return 0;
}

/* --footprint LENGTH,WIDTH[,OFFSET], map units */
static int read_footprint(const imoabc_cli_opt_t *opt, const char *value, char *why, size_t len)
{
    options_t *o = (options_t *)opt->dest;
    double length = 0.0, width = 0.0, offset = 0.0;
    int32_t k = 0;

    /* Read into locals: a refused value leaves the options as they were. */
    if (!parse_pair(value, &length, &width, &offset, &k) || !(length > 0.0) || !(width > 0.0)) {
        snprintf(why, len, "want LENGTH,WIDTH[,OFFSET], LENGTH and WIDTH > 0");
        return -1;
    }
    o->fp_length = length;
    o->fp_width = width;
    o->fp_offset = offset;
    return 0;
}

/* --channels MAP,STATE,PARETO */
static int read_channels(const imoabc_cli_opt_t *opt, const char *value, char *why, size_t len)
{
    options_t *o = (options_t *)opt->dest;
    char *c1, *c2;

    (void)snprintf(ch_buf, sizeof ch_buf, "%s", value);
    c1 = strchr(ch_buf, ',');
    c2 = c1 != NULL ? strchr(c1 + 1, ',') : NULL;
    if (c1 == NULL || c2 == NULL || strchr(c2 + 1, ',') != NULL) {
        snprintf(why, len, "want MAP,STATE,PARETO");
        return -1;
    }
    *c1 = *c2 = '\0';
    o->ch_map = ch_buf;
    o->ch_state = c1 + 1;
    o->ch_pareto = c2 + 1;
    return 0;
}

/* Returns -1 to go on, else the exit status (0 after --help). */
static int parse_args(int argc, char **argv, options_t *o)
{
    static const char *const sets[] = {"first", "last", NULL};
    const char *set = sets[0];
    int code, channels_given = 0;

    memset(o, 0, sizeof *o);
    o->width_px = IMOABC_RENDER_DEFAULT_WIDTH_PX;
    o->ch_map = IMOABC_LCM_CH_MAP;
    o->ch_state = IMOABC_LCM_CH_ROBOT_STATE;
    o->ch_pareto = IMOABC_LCM_CH_PARETO_SET;
    {
        imoabc_cli_opt_t opts[] = {
            {IMOABC_CLI_GROUP("inputs:")},
            {IMOABC_CLI_FILE("--map", &o->map_path, "map: native .map, ROS .yaml, MovingAI .map")},
            {IMOABC_CLI_FILE("--paths-csv", &o->paths_csv,
                             "Pareto set paths (imoabc-plan --paths-csv)")},
            {IMOABC_CLI_CUSTOM("--front-csv", "[NAME=]FILE", read_series, o,
                               "a front (imoabc-plan --front-csv), one series per file; the "
                               "first one gives the map image its objectives and knee"),
             .repeat = 1},
            {IMOABC_CLI_CUSTOM("--hv-csv", "[NAME=]FILE", read_series, o,
                               "Hv histories, header run,iteration,hv"),
             .repeat = 1},
            {IMOABC_CLI_FILE("--lcm-log", &o->lcm_log,
                             "LCM log of a run: map, a Pareto set, trajectory")},
            {IMOABC_CLI_GROUP("outputs (at least one):")},
            {IMOABC_CLI_FILE("--png", &o->png, "map image (map, Pareto set, trajectory)")},
            {IMOABC_CLI_FILE("--front-png", &o->front_png, "front plot of the --front-csv files")},
            {IMOABC_CLI_FILE("--hv-png", &o->hv_png, "convergence plot of the --hv-csv files")},
            {IMOABC_CLI_FILE("--tracking-png", &o->tracking_png,
                             "tracking plot of the --lcm-log: the wheel speeds the robot "
                             "measured, and its distance from the path it was told to follow, "
                             "against time")},
            {IMOABC_CLI_FILE("--tracking-csv", &o->tracking_csv,
                             "the same as CSV: t_s, w1_rad_s, w2_rad_s and cross_track_mm "
                             "(cross_track_units when the unit is not known to be metric)")},
            {IMOABC_CLI_GROUP("options:")},
            {IMOABC_CLI_INT("--width", "PX", "px", IMOABC_RENDER_MIN_WIDTH_PX,
                            IMOABC_RENDER_MAX_DIM_PX, &o->width_px, "image width")},
            {IMOABC_CLI_STRING("--title", "TEXT", &o->title, "title"),
             .dflt = "the map's name"},
            {IMOABC_CLI_CUSTOM("--ideal", "L,S", read_objectives, &o->ideal, "ideal point"),
             .dflt = "(|ST|, 0) from the map's start, goal", .given = &o->has_ideal},
            {IMOABC_CLI_CUSTOM("--nadir", "L,S", read_objectives, &o->nadir, "nadir point"),
             .dflt = "the map's frozen nadir", .given = &o->has_nadir},
            {IMOABC_CLI_MAP_UNIT_M(&o->map_unit_m),
             .dflt = "what a log's map message says, else by the map's format: 1 for ROS "
                     "maps, else 0.01"},
            {IMOABC_CLI_CUSTOM("--footprint", "L,W[,OFF]", read_footprint, o,
                               "footprint box, map units, centre OFF ahead of the pose"),
             .dflt = "the default robot's body", .given = &o->has_footprint},
            {IMOABC_CLI_FLAG("--no-footprint", &o->no_footprint,
                             "draw the trajectory without boxes")},
            {IMOABC_CLI_CHOICE("--pareto-set", "WHICH", sets, &set,
                               "which of the log's Pareto sets to draw: first, the plan from "
                               "the start; later ones are replans")},
            {IMOABC_CLI_CHANNEL_PREFIX(&g_channels)},
            {IMOABC_CLI_CUSTOM("--channels", "MAP,STATE,PARETO", read_channels, o,
                               "log channels, in full"),
             .dflt = IMOABC_LCM_CH_MAP "," IMOABC_LCM_CH_ROBOT_STATE "," IMOABC_LCM_CH_PARETO_SET
                     " after the prefix", .given = &channels_given},
        };
        const imoabc_cli_t cli = {
            .prog = PROG,
            .synopsis = "[inputs] [outputs] [options]",
            .about = "PNG images from the files the other programs write (docs/rendering.md).\n"
                     "--map-unit-m scales the robot's footprint; 1 also labels the images in m.\n",
            IMOABC_CLI_TABLE(opts),
            .usage_status = 2,
        };
        code = imoabc_cli_run(&cli, argc, argv);
    }
    if (code >= 0) {
        return code;
    }
    if (!channels_given && g_channels.prefix != NULL && g_channels.prefix[0] != '\0') {
        /* One robot of a fleet: its channels in the log (apps/cli.h). */
        const char *base[3] = {IMOABC_LCM_CH_MAP, IMOABC_LCM_CH_ROBOT_STATE,
                               IMOABC_LCM_CH_PARETO_SET};
        const char **dest[3] = {&o->ch_map, &o->ch_state, &o->ch_pareto};
        char why[256];
        int k;
        for (k = 0; k < 3; ++k) {
            if (imoabc_cli_channel_name(g_channels.prefix, base[k], g_channels.names[k],
                                        sizeof g_channels.names[k], why, sizeof why) != 0) {
                fprintf(stderr, PROG ": --channel-prefix '%s': %s\n", g_channels.prefix, why);
                return 2;
            }
            *dest[k] = g_channels.names[k];
        }
    }
    o->last_set = strcmp(set, "last") == 0;
    if (o->png == NULL && o->front_png == NULL && o->hv_png == NULL && o->tracking_png == NULL &&
        o->tracking_csv == NULL) {
        fprintf(stderr, PROG ": nothing to do: give --png, --front-png, --hv-png, --tracking-png "
                             "or --tracking-csv\n");
        return 2;
    }
    if ((o->tracking_png != NULL || o->tracking_csv != NULL) && o->lcm_log == NULL) {
        fprintf(stderr, PROG ": --tracking-png and --tracking-csv need --lcm-log\n");
        return 2;
    }
    if (o->png != NULL && o->map_path == NULL && o->lcm_log == NULL) {
        fprintf(stderr, PROG ": --png needs --map or --lcm-log\n");
        return 2;
    }
    if (o->front_png != NULL && o->n_fronts == 0) {
        fprintf(stderr, PROG ": --front-png needs at least one --front-csv\n");
        return 2;
    }
    if (o->hv_png != NULL && o->n_hvs == 0) {
        fprintf(stderr, PROG ": --hv-png needs at least one --hv-csv\n");
        return 2;
    }
    return check_outputs(o) != 0 ? 2 : -1;
}

/* What one world unit is, for the images' labels. A --map-unit-m of 1 says
 * metres; any other value leaves the map's own unit; without the option the
 * map's format decides (a ROS map is in metres). */
static const char *units_of(const options_t *o, const state_t *s)
{
    const double said = o->map_unit_m > 0.0 ? o->map_unit_m : s->map_unit_m;

    /* 1 says metres; another value only scales the footprint. */
    if (said == 1.0) {
        return "m";
    }
    return s->has_info ? imoabc_map_unit_name(s->info.format) : "map units";
}

/* Metres per world unit: --map-unit-m, else what the log's map message
 * says, else by the map file's format. */
static double unit_m_of(const options_t *o, const state_t *s)
{
    if (o->map_unit_m > 0.0) {
        return o->map_unit_m;
    }
    if (s->map_unit_m > 0.0) {
        return s->map_unit_m;
    }
    return imoabc_map_default_unit_m(s->has_info ? s->info.format : IMOABC_MAP_NATIVE);
}

static const char *title_of(const options_t *o, const state_t *s, const char *what, char *buf,
                            size_t n)
{
    if (o->title != NULL) {
        return o->title;
    }
    if (s->map_name[0] != '\0') {
        (void)snprintf(buf, n, "%s - %s", s->map_name, what);
    } else {
        (void)snprintf(buf, n, "%s", what);
    }
    return buf;
}

/* Paths drawn on a map they do not fit: from another map, a log replayed
 * against the wrong file, or hand-edited points. They are drawn as given,
 * and one warning line says how many and where the first one fails. */
static void warn_infeasible_paths(const state_t *s)
{
    int32_t i, k, bad = 0, first = -1, seg = -1;

    for (i = 0; i < s->n_paths; i++) {
        const imoabc_path_t *p = &s->paths[i];
        for (k = 0; k + 1 < p->count; k++) {
            if (!imoabc_segment_free(&s->grid, p->pt[k], p->pt[k + 1])) {
                break;
            }
        }
        if (k + 1 < p->count) {
            if (bad++ == 0) {
                first = i;
                seg = k;
            }
        }
    }
    if (bad > 0) {
        const imoabc_point_t *a = &s->paths[first].pt[seg], *b = a + 1;
        fprintf(stderr,
                PROG ": warning: %d of %d paths are not collision-free on this map; the "
                     "first, path %d, at segment %d (%g, %g)-(%g, %g); drawn as given\n",
                (int)bad, (int)s->n_paths, (int)first, (int)seg, a->x, a->y, b->x, b->y);
    }
}

static int write_map_png(const options_t *o, state_t *s, const char *file)
{
    imoabc_scene_t sc;
    imoabc_robot_t robot;
    imoabc_error_t err;
    char msg[IMOABC_ERROR_TEXT_MAX], title[160];
    const double unit_m = unit_m_of(o, s);
    imoabc_status_t st;
    warn_infeasible_paths(s);
    imoabc_scene_init(&sc, &s->grid);
    sc.has_start = s->has_start;
    sc.has_goal = s->has_goal;
    sc.start = s->start;
    sc.goal = s->goal;
    if (s->n_poses > 0 && !s->has_start) {
        sc.has_start = 1;
        sc.start.x = s->poses[0].x;
        sc.start.y = s->poses[0].y;
    }
    if (s->n_paths > 0 && !sc.has_start) {
        sc.has_start = 1;
        sc.start = s->paths[0].pt[0];
    }
    if (s->n_paths > 0 && !s->has_goal) {
        sc.has_goal = 1;
        sc.goal = s->paths[0].pt[s->paths[0].count - 1];
    }
    sc.paths = s->paths;
    sc.path_count = s->n_paths;
    sc.knee = s->knee;
    sc.poses = s->poses;
    sc.pose_count = (int32_t)s->n_poses;
    if (s->n_poses > 0 && !o->no_footprint) {
        if (o->has_footprint) {
            sc.footprint_length = o->fp_length;
            sc.footprint_width = o->fp_width;
            sc.footprint_offset = o->fp_offset;
        } else {
            /* The default robot's body, centred on C, d behind P. */
            imoabc_robot_default(&robot);
            sc.footprint_length = robot.body_length_m / unit_m;
            sc.footprint_width = robot.body_width_m / unit_m;
            sc.footprint_offset = -robot.centroid_offset_m / unit_m;
        }
    }
    sc.title = title_of(o, s, s->n_poses > 0 ? "robot run" : "Pareto set", title, sizeof title);
    sc.units = units_of(o, s);
    st = imoabc_render_scene_png(file, &sc, o->width_px, &err);
    if (st != IMOABC_OK) {
        fprintf(stderr, PROG ": %s: %s\n", o->png, imoabc_error_format(&err, msg, sizeof msg));
        return -1;
    }
    return 0;
}

static int write_front_png(const options_t *o, state_t *s, const char *file)
{
    imoabc_front_series_t se[IMOABC_RENDER_MAX_SERIES];
    imoabc_objectives_t ideal, nadir;
    const imoabc_objectives_t *pi = NULL, *pn = NULL;
    imoabc_error_t err;
    char msg[IMOABC_ERROR_TEXT_MAX], title[160];
    int32_t i;
    for (i = 0; i < o->n_fronts; i++) {
        se[i].name = o->fronts[i].name;
        se[i].pts = s->front[i];
        se[i].count = s->front_n[i];
        se[i].knee = s->front_knee[i];
        if (se[i].count == 0) {
            fprintf(stderr, PROG ": %s: empty front, nothing to plot\n", o->fronts[i].path);
            return -1;
        }
    }
    if (o->has_ideal) {
        ideal = o->ideal;
        pi = &ideal;
    } else if (s->has_start && s->has_goal) {
        ideal.length = hypot(s->goal.x - s->start.x, s->goal.y - s->start.y);
        ideal.safety = 0.0;
        pi = &ideal;
    } else if (s->log_has_set) {
        ideal = s->log_ideal;
        pi = &ideal;
    }
    if (o->has_nadir) {
        nadir = o->nadir;
        pn = &nadir;
    } else if (s->map_has_nadir) {
        nadir = s->map_nadir;
        pn = &nadir;
    } else if (s->log_has_set) {
        nadir = s->log_nadir;
        pn = &nadir;
    }
    if (imoabc_render_front_png(file, se, o->n_fronts, pi, pn,
                                title_of(o, s, "Pareto front", title, sizeof title),
                                units_of(o, s), o->width_px, &err) != IMOABC_OK) {
        fprintf(stderr, PROG ": %s: %s\n", o->front_png,
                imoabc_error_format(&err, msg, sizeof msg));
        return -1;
    }
    return 0;
}

static int write_hv_png(const options_t *o, state_t *s, const char *file)
{
    imoabc_hv_series_t se[IMOABC_RENDER_MAX_SERIES];
    imoabc_error_t err;
    char msg[IMOABC_ERROR_TEXT_MAX], title[160];
    int32_t i;
    for (i = 0; i < o->n_hvs; i++) {
        se[i].name = o->hvs[i].name;
        se[i].hv = s->hv[i];
        se[i].runs = s->hv_runs[i];
        se[i].iterations = s->hv_its[i];
        if (se[i].iterations < 2) {
            /* The input's fault, not the image's: a run stopped in its
             * initialisation (imoabc-plan --deadline-ms) records one Hv. */
            fprintf(stderr, PROG ": %s: a convergence plot needs at least 2 iterations a run; "
                            "this history has %d\n", o->hvs[i].path, (int)se[i].iterations);
            return -1;
        }
    }
    if (imoabc_render_hv_png(file, se, o->n_hvs,
                             title_of(o, s, "Hv convergence", title, sizeof title), o->width_px,
                             &err) != IMOABC_OK) {
        fprintf(stderr, PROG ": %s: %s\n", o->hv_png, imoabc_error_format(&err, msg, sizeof msg));
        return -1;
    }
    return 0;
}

/* Whether the log's distances can be told in mm: a unit said by the map
 * message or --map-unit-m, or a ROS map (metres). */
static int tracking_metric(const options_t *o, const state_t *s)
{
    return o->map_unit_m > 0.0 || s->map_unit_m > 0.0 ||
           (s->has_info && s->info.format == IMOABC_MAP_ROS);
}

/* One robot state's cross-track error in the tracking outputs' unit. */
static double tracking_xte(const options_t *o, const state_t *s, double d)
{
    if (!isfinite(d)) {
        return 0.0; /* before the first path: no distance, drawn at 0 */
    }
    return tracking_metric(o, s) ? d * unit_m_of(o, s) * 1000.0 : d;
}

static int write_tracking_csv(const options_t *o, const state_t *s, const char *file)
{
    FILE *f = fopen(file, "w");
    long i;
    int bad;

    if (f == NULL) {
        fprintf(stderr, PROG ": cannot write %s\n", o->tracking_csv);
        return 1;
    }
    fprintf(f, "t_s,w1_rad_s,w2_rad_s,%s\n",
            tracking_metric(o, s) ? "cross_track_mm" : "cross_track_units");
    for (i = 0; i < s->n_trk; ++i) {
        const double *r = s->trk + 4 * i;
        fprintf(f, "%.6f,%.6f,%.6f,%.6f\n", r[0], r[1], r[2], tracking_xte(o, s, r[3]));
    }
    bad = ferror(f);
    if (fclose(f) != 0 || bad) {
        fprintf(stderr, PROG ": cannot write %s\n", o->tracking_csv);
        return 1;
    }
    return 0;
}

/* Wheel speeds and cross-track error against time, from the log's robot
 * states (their measured w1, w2) and the path each was told to follow. The
 * distance is in mm when the unit is known to be metric (a map message that
 * says it, --map-unit-m, a ROS map), else in map units. */
static int write_tracking_png(const options_t *o, const state_t *s, const char *file)
{
    const int metric = tracking_metric(o, s);
    char title[160];
    double *buf;
    long i, n = s->n_trk;
    imoabc_error_t err;
    char msg[IMOABC_ERROR_TEXT_MAX];
    int rc = 0;

    if (n < 2) {
        fprintf(stderr, PROG ": %s: --tracking-png: fewer than two robot states in the log\n",
                o->lcm_log);
        return 1;
    }
    buf = malloc(sizeof *buf * 4u * (size_t)n);
    if (buf == NULL) {
        fprintf(stderr, PROG ": out of memory\n");
        return 1;
    }
    for (i = 0; i < n; ++i) {
        const double *r = s->trk + 4 * i;
        buf[i] = r[0];
        buf[n + i] = r[1];
        buf[2 * n + i] = r[2];
        buf[3 * n + i] = tracking_xte(o, s, r[3]);
    }
    {
        imoabc_line_series_t wheels[2] = {{"w1 (right wheel)", buf, buf + n, (int32_t)n},
                                          {"w2 (left wheel)", buf, buf + 2 * n, (int32_t)n}};
        imoabc_line_series_t xte[1] = {{"distance from the path followed", buf, buf + 3 * n,
                                        (int32_t)n}};
        imoabc_line_panel_t panels[2] = {
            {title_of(o, s, "tracking", title, sizeof title), "time (s)",
             "measured wheel speed (rad/s)", wheels, 2},
            {NULL, "time (s)", metric ? "cross-track error (mm)" : "cross-track error (map units)",
             xte, 1}};
        if (imoabc_render_lines_png(file, panels, 2, o->width_px, &err) != IMOABC_OK) {
            fprintf(stderr, PROG ": %s: %s\n", o->tracking_png,
                    imoabc_error_format(&err, msg, sizeof msg));
            rc = 1;
        }
    }
    free(buf);
    return rc;
}

/* The images, all or none (outputs.h): every name checked and a temporary
 * made beside each before any is drawn, all renamed into place at the end;
 * a failure leaves the files that were there as they were. */
static int write_outputs(const options_t *o, state_t *s)
{
    static imoabc_out_set_t set;
    const char *const files[5] = {o->png, o->front_png, o->hv_png, o->tracking_png,
                                  o->tracking_csv};
    int rc = 0;

    if (imoabc_out_begin(&set, files, 5) != 0) {
        fprintf(stderr, PROG ": %s (no image written)\n", set.why);
        return 1;
    }
    if (o->png != NULL && write_map_png(o, s, imoabc_out_tmp(&set, 0)) != 0) {
        rc = 1;
    }
    if (rc == 0 && o->front_png != NULL && write_front_png(o, s, imoabc_out_tmp(&set, 1)) != 0) {
        rc = 1;
    }
    if (rc == 0 && o->hv_png != NULL && write_hv_png(o, s, imoabc_out_tmp(&set, 2)) != 0) {
        rc = 1;
    }
    if (rc == 0 && o->tracking_png != NULL &&
        write_tracking_png(o, s, imoabc_out_tmp(&set, 3)) != 0) {
        rc = 1;
    }
    if (rc == 0 && o->tracking_csv != NULL &&
        write_tracking_csv(o, s, imoabc_out_tmp(&set, 4)) != 0) {
        rc = 1;
    }
    if (rc != 0) {
        imoabc_out_abort(&set);
        return 1;
    }
    if (imoabc_out_commit(&set) != 0) {
        fprintf(stderr, PROG ": %s\n", set.why);
        return 1;
    }
    return 0;
}

int main(int argc, char **argv)
{
    options_t o;
    static state_t s;
    int rc = 0;
    rc = parse_args(argc, argv, &o);
    if (rc >= 0) {
        return rc;
    }
    rc = 0;
    memset(&s, 0, sizeof s);
    s.knee = -1;
    s.paths = malloc(sizeof *s.paths * MAX_PATHS);
    if (s.paths == NULL) {
        fprintf(stderr, PROG ": out of memory\n");
        return 1;
    }
    if (o.map_path != NULL && load_map(&o, &s) != 0) {
        rc = 1;
    }
    if (rc == 0 && o.lcm_log != NULL && read_log(&o, &s) != 0) {
        rc = 1;
    }
    if (rc == 0 && read_csvs(&o, &s) != 0) {
        rc = 1;
    }
    if (rc == 0) {
        rc = write_outputs(&o, &s);
    }
    state_free(&s);
    return rc;
}
