/*
 * apps/plan_report.c - what imoabc-plan tells and writes (apps/plan.h): the
 * summary, the one-line reasons and exit codes of failures, and the CSV and
 * PNG outputs, written all or none.
 */
#include <errno.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "imoabc/render.h"

#include "outputs.h"
#include "plan.h"

/* One line on stderr naming the problem; returns the exit code. */
int fail(int code, const char *fmt, ...)
{
    va_list ap;

    fprintf(stderr, "imoabc-plan: ");
    va_start(ap, fmt);
    vfprintf(stderr, fmt, ap);
    va_end(ap);
    fputc('\n', stderr);
    return code;
}

int exit_for_map(imoabc_status_t st)
{
    switch (st) {
    case IMOABC_ERR_IO: return EXIT_MAP_READ;
    case IMOABC_ERR_CAPACITY: return EXIT_CAPACITY;
    case IMOABC_ERR_NOMEM: return EXIT_CAPACITY;
    default: return EXIT_MAP_PARSE;
    }
}

int exit_for_plan(imoabc_status_t st)
{
    switch (st) {
    case IMOABC_ERR_OUTSIDE: return EXIT_OUTSIDE;
    case IMOABC_ERR_BLOCKED: return EXIT_BLOCKED;
    case IMOABC_ERR_NO_PATH: return EXIT_NO_PATH;
    case IMOABC_ERR_CAPACITY: return EXIT_CAPACITY;
    case IMOABC_ERR_NOMEM: return EXIT_CAPACITY;
    case IMOABC_ERR_INVAL: return EXIT_USAGE;
    default: return EXIT_INTERNAL;
    }
}

/* How the grid seeds' BOA* ended, as the summary's tail ("" for its whole
 * front). */
static const char *seeds_end(const imoabc_grid_seeds_info_t *g)
{
    if (g->state != IMOABC_GRID_SEEDS_DONE) {
        return "; the run stopped before BOA* ended";
    }
    if (g->ended == IMOABC_ERR_DONE) {
        return "";
    }
    if (g->ended == IMOABC_ERR_NO_PATH) {
        return "; BOA* found no path on the cell graph";
    }
    if (g->ended == IMOABC_OK && !g->cut) {
        return "; the population was full before BOA* ran";
    }
    if (g->ended != IMOABC_OK && g->ended != IMOABC_ERR_CAPACITY) {
        return "; BOA* failed";
    }
    if (g->cut == IMOABC_GRID_SEEDS_CUT_SHARE && g->steps == 0) {
        return "; half the deadline had passed before BOA* began: unseeded";
    }
    if (g->cut == IMOABC_GRID_SEEDS_CUT_STOP && g->steps == 0) {
        return "; the run stopped before BOA* began: unseeded";
    }
    /* Stopped at a bound, or cut at the seeds' share of the deadline. */
    if (g->front > 0) {
        return "; BOA* stopped early: the short end of its front";
    }
    return g->safest ? "; BOA* stopped before its first solution"
                     : "; BOA* stopped before its first solution: unseeded";
}

/* Display name of an --algo value (the PNG's title). */
static const char *algo_name_of(const char *algo)
{
    return imoabc_algo_name(plan_algo(algo));
}

/* Display name of the algorithm that runs: the --algo value's, and for
 * IMO-ABC which variant (the paper's or the improved default, and the
 * ablations), so that a summary says what produced its numbers. */
static const char *algo_label(const options_t *o, char *buf, size_t len)
{
    const imoabc_abc_config_t *c = &o->cfg;

    if (plan_algo(o->algo) != IMOABC_ALGO_ABC) {
        return algo_name_of(o->algo);
    }
    (void)snprintf(buf, len, "IMO-ABC (%s%s%s%s%s)", c->paper ? "the paper's" : "improved",
                   (c->ablation & IMOABC_ABLATE_NH) != 0u ? ", no hybrid initialisation" : "",
                   (c->ablation & IMOABC_ABLATE_NV) != 0u ? ", no VNS" : "",
                   (c->ablation & IMOABC_ABLATE_NG) != 0u ? ", no global search" : "",
                   c->at_inverse ? ", eq. 3.2 inverted" : "");
    return buf;
}

/* The one-line error for a planner that failed with st. */
void say_plan_failure(const options_t *o, const world_t *w, imoabc_status_t st,
                      int hit_deadline)
{
    if (st == IMOABC_ERR_OUTSIDE || st == IMOABC_ERR_BLOCKED) {
        const imoabc_grid_t *g = &w->grid;
        int s_bad = imoabc_task_start_at_fault(g, o->start, st);
        imoabc_point_t bad = s_bad ? o->start : o->goal;
        const char *which = s_bad ? "start" : "goal";
        if (st == IMOABC_ERR_OUTSIDE) {
            /* The bounds too: a ROS map's origin is rarely (0, 0). */
            fprintf(stderr, "imoabc-plan: %s: %s (%.15g, %.15g) is outside the map "
                    "[%.15g, %.15g] x [%.15g, %.15g]\n", o->map, which, bad.x, bad.y, g->origin_x,
                    g->origin_x + imoabc_grid_world_width(g), g->origin_y,
                    g->origin_y + imoabc_grid_world_height(g));
        } else if (imoabc_grid_point_kind(g, bad) == IMOABC_CELL_ROBOT) {
            fprintf(stderr, "imoabc-plan: %s: %s (%.15g, %.15g) is nearer %s than "
                    "--robot-radius %g\n", o->map, which, bad.x, bad.y,
                    imoabc_grid_edge_distance(g, bad) < o->robot_radius ? "the map's edge"
                                                                         : "an obstacle",
                    o->robot_radius);
        } else {
            fprintf(stderr, "imoabc-plan: %s: %s (%.15g, %.15g) is inside an obstacle\n", o->map,
                    which, bad.x, bad.y);
        }
    } else if (st == IMOABC_ERR_NO_PATH) {
        /* Why: start and goal in free regions that no path joins (a goal
         * walled in: none exists), or the deadline; else the search found
         * none in its budget. */
        const char *why = !imoabc_grid_connected(&w->grid, o->start, o->goal)
                              ? ": no free region holds both"
                          : hit_deadline ? " before the deadline"
                          : strcmp(o->algo, "boa") == 0
                              ? " on its graph of cell centres (8-connected, no corner cutting); "
                                "a free path may still exist off that graph"
                              : " within its budget; a path may still exist (try more --iters, "
                                "--pop or another --seed)";
        char label[128];
        fprintf(stderr, "imoabc-plan: %s: %s found no collision-free path from (%.15g, %.15g) to "
                "(%.15g, %.15g)%s\n", o->map, algo_label(o, label, sizeof label), o->start.x, o->start.y,
                o->goal.x, o->goal.y, why);
    } else if (st == IMOABC_ERR_INVAL && o->start.x == o->goal.x && o->start.y == o->goal.y) {
        fprintf(stderr, "imoabc-plan: %s: start and goal are the same point (%.15g, %.15g)\n",
                o->map, o->start.x, o->start.y);
    } else {
        fprintf(stderr, "imoabc-plan: %s: %s\n", o->map, imoabc_status_str(st));
    }
}

static int write_front_csv(const char *file, const outcome_t *r)
{
    FILE *f = fopen(file, "w");
    int32_t i;
    if (f == NULL) {
        return 0;
    }
    fprintf(f, "path,length,safety,knee\n");
    for (i = 0; i < r->count; ++i) {
        fprintf(f, "%d,%.17g,%.17g,%d\n", (int)i, r->paths[i].obj.length, r->paths[i].obj.safety,
                i == r->knee ? 1 : 0);
    }
    return fclose(f) == 0;
}

static int write_paths_csv(const char *file, const outcome_t *r)
{
    FILE *f;
    int32_t i, k;
    if (r->curves != NULL) {
        return write_curves_csv(file, r);
    }
    f = fopen(file, "w");
    if (f == NULL) {
        return 0;
    }
    fprintf(f, "path,point,x,y\n");
    for (i = 0; i < r->count; ++i) {
        for (k = 0; k < r->paths[i].count; ++k) {
            fprintf(f, "%d,%d,%.17g,%.17g\n", (int)i, (int)k, r->paths[i].pt[k].x,
                    r->paths[i].pt[k].y);
        }
    }
    return fclose(f) == 0;
}

static int write_hv_csv(const char *file, const outcome_t *r)
{
    FILE *f = fopen(file, "w");
    int32_t i;
    if (f == NULL) {
        return 0;
    }
    fprintf(f, "run,iteration,hv\n");
    for (i = 0; r->hv_history != NULL && i <= r->iterations; ++i) {
        fprintf(f, "0,%d,%.17g\n", (int)i, r->hv_history[i]);
    }
    return fclose(f) == 0;
}

/* The summary on stdout. */
void print_summary(const options_t *o, const world_t *w, const outcome_t *out)
{
    char label[128];

    /* In the map's own unit: metres for ROS maps; a MovingAI map is
     * measured in its cells. */
    if (w->info.format == IMOABC_MAP_MOVINGAI) {
        printf("map         %s (%s, %d x %d cells)\n", o->map, w->info.name,
               (int)w->info.width, (int)w->info.height);
    } else {
        printf("map         %s (%s, %d x %d cells of %g %s)\n", o->map, w->info.name,
               (int)w->info.width, (int)w->info.height, w->info.resolution,
               imoabc_map_unit_name(w->info.format));
    }
    printf("task        (%.15g, %.15g) -> (%.15g, %.15g), algorithm %s\n", o->start.x, o->start.y,
           o->goal.x, o->goal.y, algo_label(o, label, sizeof label));
    if (w->inflation_from != NULL) {
        printf("safety      %d layers over %g %s (%s)\n", (int)w->info.inflation.count,
               w->inflation_span, imoabc_map_unit_name(w->info.format), w->inflation_from);
    }
    printf("solutions   %d\n", (int)out->count);
    if (out->count > 0) {
        printf("shortest    length %.2f  safety %.2f\n", out->paths[0].obj.length,
               out->paths[0].obj.safety);
        printf("knee        length %.2f  safety %.2f\n", out->paths[out->knee].obj.length,
               out->paths[out->knee].obj.safety);
        printf("safest      length %.2f  safety %.2f\n", out->paths[out->count - 1].obj.length,
               out->paths[out->count - 1].obj.safety);
    }
    printf("Hv          %.4f%s%s\n", out->hv, out->curves != NULL ? " (of the curves)" : "",
           o->cfg.has_nadir ? "" : " (nadir frozen from this run)");
    if (strcmp(o->algo, "boa") == 0) {
        printf("expansions  %lld\n", (long long)out->evaluations);
    } else {
        printf("iterations  %d\nevaluations %lld%s\n", (int)out->iterations,
               (long long)out->evaluations, out->hit_evals ? " (--max-evals reached)" : "");
    }
    if (out->seeded && out->seeds.state == IMOABC_GRID_SEEDS_OFF) {
        if (out->seeds.ended != IMOABC_OK) {
            printf("grid seeds  none: BOA* refused the task (%s)\n",
                   imoabc_status_str(out->seeds.ended));
        } else {
            printf("grid seeds  none: the map's %lld cells are more than the %d they are used "
                   "on\n",
                   (long long)w->info.width * w->info.height, (int)out->seed_max_cells);
        }
    } else if (out->seeded) {
        const imoabc_grid_seeds_info_t *g = &out->seeds;
        printf("grid seeds  %d of BOA*'s %d members%s, %d kept (%.2f ms, %lld labels)%s\n",
               (int)(g->taken - g->safest), (int)g->front,
               g->safest ? " and the safest cell path" : "", (int)g->accepted, out->seeds_ms,
               (long long)g->expansions, seeds_end(g));
    }
    printf("wall time   %.2f ms%s\n", out->wall_ms,
           out->hit_deadline ? " (deadline reached)" : "");
    print_curves_summary(o, out);
    /* What the library was given to plan in: the caller-owned buffers. */
    printf("memory      workspace %zu bytes, grid %zu bytes", out->workspace_bytes,
           imoabc_grid_size(w->info.width, w->info.height));
    if (out->seeded && out->seeds.bytes > 0) {
        printf(" (the workspace holds the grid seeds' %zu)", out->seeds.bytes);
    }
    printf("\n");
}

/* Every output the options name, checked before planning (outputs.h): a
 * name that cannot be written is said at once, not after the work. */
int check_outputs(const options_t *o)
{
    const char *const files[4] = {o->front_csv, o->paths_csv, o->hv_csv, o->png};
    char why[sizeof ((imoabc_out_set_t *)0)->why];

    if (imoabc_out_check(files, 4, why, sizeof why) != 0) {
        return fail(EXIT_OUTPUT, "%s (no output kept)", why);
    }
    /* A PNG needs OSMesa, which is loaded only now: missing, it is an
     * output that cannot be written, said before the work. */
    if (o->png != NULL) {
        imoabc_error_t err;
        if (imoabc_render_available(&err) != IMOABC_OK) {
            return fail(EXIT_OUTPUT, "cannot write %s: %s (no output kept)", o->png,
                        err.reason);
        }
    }
    return 0;
}

/* The files the options ask for, all or none (outputs.h): every name is
 * checked and a temporary made beside each before anything is written;
 * only when every one is written are they renamed into place, so a failed
 * run leaves the files that were there before as they were. Returns 0 or
 * the exit code, having said why. */
int write_outputs(const options_t *o, const world_t *w, const outcome_t *out)
{
    static imoabc_out_set_t set;
    const char *const files[4] = {o->front_csv, o->paths_csv, o->hv_csv, o->png};
    int (*const write_csv[3])(const char *, const outcome_t *) = {write_front_csv,
                                                                  write_paths_csv, write_hv_csv};
    int k;

    if (imoabc_out_begin(&set, files, 4) != 0) {
        return fail(EXIT_OUTPUT, "%s (no output kept)", set.why);
    }
    for (k = 0; k < 4; ++k) {
        const char *tmp = imoabc_out_tmp(&set, k);
        if (tmp == NULL) {
            continue;
        }
        errno = 0;
        if (k < 3 && !write_csv[k](tmp, out)) {
            int why = errno != 0 ? errno : EIO;
            imoabc_out_abort(&set);
            return fail(EXIT_OUTPUT, "cannot write %s: %s (no output kept)", files[k],
                        strerror(why));
        }
        if (k == 3) {
            imoabc_error_t err;
            char msg[IMOABC_ERROR_TEXT_MAX], title[160];
            imoabc_scene_t sc;
            imoabc_status_t st;
            if (out->curves != NULL) {
                snprintf(title, sizeof title, "%s - %s, %d Pareto curves, R %g", w->info.name,
                         algo_name_of(o->algo), (int)out->count, o->min_turn_radius);
            } else {
                snprintf(title, sizeof title, "%s - %s, %d Pareto paths", w->info.name,
                         algo_name_of(o->algo), (int)out->count);
            }
            imoabc_scene_init(&sc, &w->grid);
            sc.has_start = sc.has_goal = 1;
            sc.start = o->start;
            sc.goal = o->goal;
            sc.paths = out->paths;
            sc.path_count = out->count;
            sc.knee = out->knee;
            sc.curves = out->curves;
            sc.title = title;
            sc.units = imoabc_map_unit_name(w->info.format);
            st = imoabc_render_scene_png(tmp, &sc, o->png_width, &err);
            if (st != IMOABC_OK) {
                imoabc_out_abort(&set);
                return fail(st == IMOABC_ERR_IO ? EXIT_OUTPUT : EXIT_INTERNAL,
                            "cannot render %s: %s (no output kept)", files[k],
                            imoabc_error_format(&err, msg, sizeof msg));
            }
        }
    }
    if (imoabc_out_commit(&set) != 0) {
        return fail(EXIT_OUTPUT, "%s", set.why);
    }
    return 0;
}

/* A --png image this map cannot have (a tall map drawn wide would exceed
 * the renderer's height bound) is a usage error found before planning, not
 * an internal one after it. */
int check_png_size(const options_t *o, const world_t *w)
{
    imoabc_scene_t sc;
    imoabc_scene_layout_t layout;
    imoabc_error_t err;
    char msg[IMOABC_ERROR_TEXT_MAX];

    if (o->png == NULL) {
        return 0;
    }
    imoabc_scene_init(&sc, &w->grid);
    sc.title = "the title"; /* the layout depends on whether there is one */
    sc.has_start = sc.has_goal = 1;
    sc.start = o->start;
    sc.goal = o->goal;
    if (imoabc_render_scene_layout(&sc, o->png_width, &layout, &err) != IMOABC_OK) {
        return fail(EXIT_USAGE, "--png-width %d: %s", (int)o->png_width,
                    imoabc_error_format(&err, msg, sizeof msg));
    }
    return 0;
}
