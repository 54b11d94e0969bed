/*
 * imoabc-plan - plan a Pareto set of paths (length vs safety) on a map file.
 *
 * Thin: parses options, loads the map with mapio, runs the core planner
 * (IMO-ABC, or BOA* for the exact grid front) under an iteration budget and
 * an optional wall-clock deadline, then prints a summary and writes the
 * requested CSV and PNG files (apps/plan_report.c).
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "imoabc/boa.h"
#include "imoabc/imoabc.h"
#include "imoabc/mapio.h"
#include "imoabc/mopso.h"
#include "imoabc/nsga2.h"
#include "imoabc/render.h"

#include "cli.h"
#include "outputs.h"
#include "plan.h"

static const char *const algos[] = {"imoabc", "boa", "nsga2", "mopso", NULL};

/* Returns -1 to go on, else the exit code (0 after --help; else after printing the
 * reason). */
static int parse_args(int argc, char **argv, options_t *o)
{
    imoabc_point_t k_range;
    int nh = 0, nv = 0, ng = 0, inverse_at = 0, code;

    memset(o, 0, sizeof *o);
    imoabc_config_default(&o->cfg);
    o->algo = algos[0];
    o->png_width = IMOABC_RENDER_DEFAULT_WIDTH_PX;
    k_range.x = o->cfg.k_min;
    k_range.y = o->cfg.k_max;
    {
        imoabc_cli_opt_t opts[] = {
            {IMOABC_CLI_GROUP("map and task:")},
            {IMOABC_CLI_FILE("--map", &o->map,
                             "native .map, ROS map_server .yaml, or MovingAI .map; required")},
            {IMOABC_CLI_POINT("--start", "X,Y", "map units", -HUGE_VAL, HUGE_VAL, &o->start,
                              "start"),
             .dflt = "the map's own start", .given = &o->has_start},
            {IMOABC_CLI_POINT("--goal", "X,Y", "map units", -HUGE_VAL, HUGE_VAL, &o->goal,
                              "goal"),
             .dflt = "the map's own goal", .given = &o->has_goal},
            {IMOABC_CLI_FILE("--scen", &o->scen, "MovingAI scenario file giving start and goal")},
            {IMOABC_CLI_INT("--scen-index", "K", NULL, 0, 100000000, &o->scen_index,
                            "scenario line to use, from 0"),
             .given = &o->has_scen_index},
            {IMOABC_CLI_GROUP("algorithm:")},
            {IMOABC_CLI_CHOICE("--algo", "NAME", algos, &o->algo,
                               "imoabc; boa, the exact 8-connected grid front; nsga2 or mopso, "
                               "the baselines (docs/baselines.md), which use --pop, --iters, "
                               "--archive and --seed")},
            {IMOABC_CLI_INT("--pop", "N", NULL, 4, IMOABC_MAX_POPULATION, &o->cfg.population,
                            "population size Ps")},
            {IMOABC_CLI_INT("--iters", "N", NULL, 1, IMOABC_MAX_ITERATIONS,
                            &o->cfg.max_iterations, "iterations Imax")},
            {IMOABC_CLI_INT("--limit", "N", NULL, 1, 1000000, &o->cfg.limit,
                            "trials before a scout, Lm")},
            {IMOABC_CLI_POINT("--k-range", "MIN,MAX", NULL, 0.0, 1.0, &k_range,
                              "VNS proportion interval [Kmin, Kmax], MIN <= MAX")},
            {IMOABC_CLI_INT("--archive", "N", NULL, 2, IMOABC_MAX_ARCHIVE,
                            &o->cfg.archive_capacity, "bound of the non-dominated archive")},
            {IMOABC_CLI_SEED(&o->cfg.seed, "PRNG seed")},
            {IMOABC_CLI_DEADLINE_MS(&o->deadline_ms,
                                    "stop before MS of planning pass and keep the best so far "
                                    "(the first step, which finds a first path, always runs); "
                                    "0 = none")},
            {IMOABC_CLI_FLAG("--nh", &nh, "ablation: no hybrid initialisation")},
            {IMOABC_CLI_FLAG("--nv", &nv, "ablation: no VNS")},
            {IMOABC_CLI_FLAG("--ng", &ng, "ablation: no global search")},
            {IMOABC_CLI_FLAG("--inverse-at", &inverse_at,
                             "eq. 3.2 inverted (more solutions to the better method)")},
            {IMOABC_CLI_ROBOT_RADIUS(&o->robot_radius)},
            {IMOABC_CLI_GROUP("output:")},
            {IMOABC_CLI_FILE("--front-csv", &o->front_csv,
                             "one row per solution: path,length,safety,knee")},
            {IMOABC_CLI_FILE("--paths-csv", &o->paths_csv,
                             "one row per point: path,point,x,y (map units)")},
            {IMOABC_CLI_FILE("--hv-csv", &o->hv_csv,
                             "Hv after each iteration: run,iteration,hv (not for boa)")},
            {IMOABC_CLI_FILE("--png", &o->png, "render the map and the Pareto set to a PNG")},
            {IMOABC_CLI_INT("--png-width", "PX", "px", IMOABC_RENDER_MIN_WIDTH_PX,
                            IMOABC_RENDER_MAX_DIM_PX, &o->png_width, "image width")},
            {IMOABC_CLI_FLAG("--quiet", &o->quiet, "print nothing but errors")},
        };
        const imoabc_cli_t cli = {
            .prog = "imoabc-plan",
            .synopsis = "--map FILE [options]",
            .about = "Plans a set of Pareto-optimal paths trading path length against path safety\n"
                     "(summed cell cost; lower is safer) and prints a summary.\n",
            .epilog = "exit codes: 0 ok, 2 usage, 3 map unreadable, 4 map malformed, 5 start/goal\n"
                      "outside the map, 6 start/goal blocked, 7 no path found, 8 capacity,\n"
                      "9 output, 10 internal\n",
            IMOABC_CLI_TABLE(opts),
            .usage_status = EXIT_USAGE,
        };
        code = imoabc_cli_run(&cli, argc, argv);
    }
    if (code >= 0) {
        return code;
    }
    if (k_range.x > k_range.y) {
        return fail(EXIT_USAGE, "--k-range '%g,%g': MIN is above MAX", k_range.x, k_range.y);
    }
    o->cfg.k_min = k_range.x;
    o->cfg.k_max = k_range.y;
    o->cfg.ablation |= (nh ? IMOABC_ABLATE_NH : 0u) | (nv ? IMOABC_ABLATE_NV : 0u) |
                       (ng ? IMOABC_ABLATE_NG : 0u);
    o->cfg.at_inverse = inverse_at;
    if (o->map == NULL) {
        return fail(EXIT_USAGE, "--map FILE is required (see --help)");
    }
    if (o->has_scen_index && o->scen == NULL) {
        return fail(EXIT_USAGE, "--scen-index needs --scen FILE");
    }
    {
        /* Output names are checked here, before any planning or writing:
         * none may be empty, name an input, or name another output. */
        const char *outs[4] = {o->front_csv, o->paths_csv, o->hv_csv, o->png};
        static const char *const names[4] = {"--front-csv", "--paths-csv", "--hv-csv", "--png"};
        imoabc_cli_map_files_t map_files;
        int k, j;

        imoabc_cli_map_files(o->map, &map_files);
        for (k = 0; k < 4; ++k) {
            if (outs[k] == NULL) {
                continue;
            }
            if (imoabc_cli_overwrites_map(outs[k], &map_files) ||
                (o->scen != NULL && imoabc_cli_same_file(outs[k], o->scen))) {
                return fail(EXIT_USAGE, "%s %s would overwrite an input", names[k], outs[k]);
            }
            for (j = 0; j < k; ++j) {
                if (outs[j] != NULL && imoabc_cli_same_file(outs[j], outs[k])) {
                    return fail(EXIT_USAGE, "%s and %s name the same file, %s", names[j],
                                names[k], outs[k]);
                }
            }
        }
    }
    if (o->hv_csv != NULL && strcmp(o->algo, "boa") == 0) {
        return fail(EXIT_USAGE, "--hv-csv: boa records no Hv history (it is no iterative search)");
    }
    return -1;
}

static double now_ms(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec * 1e3 + (double)ts.tv_nsec / 1e6;
}

/* 1 when --deadline-ms leaves no room for another step as long as the one
 * that began at t_step (planning began at t0): every algorithm then stops
 * before the deadline rather than one step after it, as the daemon does.
 * Never without a deadline. */
static int deadline_reached(const options_t *o, double t0, double t_step)
{
    double t_end;

    if (!(o->deadline_ms > 0.0)) {
        return 0;
    }
    t_end = now_ms();
    return t_end + (t_end - t_step) - t0 >= o->deadline_ms;
}

/* The NSGA-II and MO-PSO baselines under the same budget options as
 * IMO-ABC (population, iterations, archive, seed, the map's nadir) and the
 * same deadline rule. The result points into *plan_buf (caller frees). */
static imoabc_status_t run_baseline(const options_t *o, const imoabc_grid_t *grid, double t0,
                                    unsigned char **plan_buf, imoabc_result_t *res,
                                    int *hit_deadline)
{
    static imoabc_nsga2_t ga;
    static imoabc_mopso_t ps;
    int is_ga = strcmp(o->algo, "nsga2") == 0;
    imoabc_nsga2_config_t gc;
    imoabc_mopso_config_t pc;
    imoabc_status_t st;
    size_t bytes;

    imoabc_nsga2_config_default(&gc);
    imoabc_mopso_config_default(&pc);
    gc.population = pc.population = o->cfg.population;
    gc.max_iterations = pc.max_iterations = o->cfg.max_iterations;
    gc.archive_capacity = pc.archive_capacity = o->cfg.archive_capacity;
    gc.seed = pc.seed = o->cfg.seed;
    gc.has_nadir = pc.has_nadir = o->cfg.has_nadir;
    gc.nadir = pc.nadir = o->cfg.nadir;
    bytes = is_ga ? imoabc_nsga2_size(&gc) : imoabc_mopso_size(&pc);
    *plan_buf = bytes ? malloc(bytes) : NULL;
    if (*plan_buf == NULL) {
        return IMOABC_ERR_NOMEM;
    }
    st = is_ga ? imoabc_nsga2_init(&ga, &gc, grid, o->start, o->goal, *plan_buf, bytes)
               : imoabc_mopso_init(&ps, &pc, grid, o->start, o->goal, *plan_buf, bytes);
    while (st == IMOABC_OK) {
        double t_step = now_ms();
        st = is_ga ? imoabc_nsga2_step(&ga) : imoabc_mopso_step(&ps);
        if (st == IMOABC_OK && deadline_reached(o, t0, t_step)) {
            *hit_deadline = 1;
            break;
        }
    }
    if (st == IMOABC_ERR_DONE) {
        st = IMOABC_OK;
    }
    if (st == IMOABC_OK) {
        st = is_ga ? imoabc_nsga2_result(&ga, res) : imoabc_mopso_result(&ps, res);
    }
    if (st == IMOABC_OK && res->count == 0) {
        st = IMOABC_ERR_NO_PATH; /* deadline (or swarm) before the first feasible path */
    }
    return st;
}

/* Load the map into w (w->buf to be freed by the caller, also on failure),
 * apply --robot-radius, and settle the task: start and goal from the
 * options, else the scenario, else the map; the map's nadir. Returns 0 or
 * the exit code, having said why. */
static int load_world(options_t *o, world_t *w)
{
    imoabc_map_error_t merr;
    imoabc_status_t st;
    size_t grid_bytes;
    char msg[512];

    st = imoabc_map_probe(o->map, &w->info, &merr);
    if (st != IMOABC_OK) {
        imoabc_map_error_format(&merr, msg, (int32_t)sizeof msg);
        return fail(exit_for_map(st), "%s", msg);
    }
    grid_bytes = imoabc_grid_size(w->info.width, w->info.height);
    if (grid_bytes == 0) {
        return fail(EXIT_CAPACITY, "map %s is larger than the compiled grid capacity", o->map);
    }
    w->buf = malloc(grid_bytes);
    if (w->buf == NULL) {
        return fail(EXIT_CAPACITY, "no memory for a grid of %s", o->map);
    }
    st = imoabc_grid_init(&w->grid, w->info.width, w->info.height, w->info.resolution,
                          w->info.origin_x, w->info.origin_y, w->buf, grid_bytes);
    if (st == IMOABC_OK && o->robot_radius > 0.0) {
        /* Before the load: imoabc_map_load keeps the radius and finalizes
         * the grid once, for the robot's size. */
        st = imoabc_grid_set_robot_radius(&w->grid, o->robot_radius);
        if (st != IMOABC_OK) {
            return fail(st == IMOABC_ERR_CAPACITY ? EXIT_CAPACITY : EXIT_USAGE,
                        "--robot-radius %g %s", o->robot_radius,
                        st == IMOABC_ERR_CAPACITY
                            ? "spans more cells than the compiled inflation capacity"
                            : "is invalid");
        }
    }
    if (st == IMOABC_OK) {
        st = imoabc_map_load(o->map, &w->info, &w->grid, &merr);
    } else {
        snprintf(merr.reason, sizeof merr.reason, "%s", imoabc_status_str(st));
        snprintf(merr.file, sizeof merr.file, "%s", o->map);
        merr.line = 0;
    }
    if (st != IMOABC_OK) {
        imoabc_map_error_format(&merr, msg, (int32_t)sizeof msg);
        return fail(exit_for_map(st), "%s", msg);
    }
    if (o->scen != NULL) {
        imoabc_point_t s, g;
        st = imoabc_scen_read(o->scen, o->scen_index, w->info.width, w->info.height,
                              w->info.resolution, &s, &g, &merr);
        if (st != IMOABC_OK) {
            imoabc_map_error_format(&merr, msg, (int32_t)sizeof msg);
            return fail(st == IMOABC_ERR_IO ? EXIT_MAP_READ : EXIT_MAP_PARSE, "%s", msg);
        }
        /* Scenario points count from the map's lower-left corner, which a
         * native or ROS map may place anywhere (mapio.h). */
        s.x += w->info.origin_x;
        s.y += w->info.origin_y;
        g.x += w->info.origin_x;
        g.y += w->info.origin_y;
        if (!o->has_start) {
            o->start = s;
            o->has_start = 1;
        }
        if (!o->has_goal) {
            o->goal = g;
            o->has_goal = 1;
        }
    }
    if (!o->has_start && w->info.has_start) {
        o->start = w->info.start;
        o->has_start = 1;
    }
    if (!o->has_goal && w->info.has_goal) {
        o->goal = w->info.goal;
        o->has_goal = 1;
    }
    if (!o->has_start || !o->has_goal) {
        return fail(EXIT_USAGE, "map %s names no %s: give --start and --goal (or --scen)", o->map,
                    o->has_start ? "goal" : "start");
    }
    if (o->start.x == o->goal.x && o->start.y == o->goal.y) {
        return fail(EXIT_USAGE, "start equals goal: nothing to plan");
    }
    if (w->info.has_nadir) {
        o->cfg.has_nadir = 1;
        o->cfg.nadir = w->info.nadir;
    }
    return 0;
}

/* The exact BOA* front into out; *plan_buf and *paths to be freed by the
 * caller. Returns 0 or the exit code, having said why. */
static int run_boa(const options_t *o, const world_t *w, double t0, unsigned char **plan_buf,
                   imoabc_path_t **paths, outcome_t *out)
{
    imoabc_boa_config_t bc;
    imoabc_boa_t boa;
    imoabc_boa_result_t br;
    imoabc_objectives_t ideal, nadir;
    imoabc_status_t st;
    size_t bytes;
    int32_t n = 0;

    imoabc_boa_config_default(&bc);
    bytes = imoabc_boa_size(&bc, w->info.width, w->info.height);
    *plan_buf = bytes ? malloc(bytes) : NULL;
    if (*plan_buf == NULL) {
        return fail(EXIT_CAPACITY, "no memory for BOA* on %s", o->map);
    }
    st = imoabc_boa_init(&boa, &bc, &w->grid, o->start, o->goal, *plan_buf, bytes);
    while (st == IMOABC_OK) {
        double t_step = now_ms();
        st = imoabc_boa_step(&boa);
        if (st == IMOABC_OK && deadline_reached(o, t0, t_step)) {
            out->hit_deadline = 1;
            break;
        }
    }
    if (st == IMOABC_ERR_DONE || out->hit_deadline) {
        st = imoabc_boa_result(&boa, &br);
        *paths = st == IMOABC_OK ? malloc(((size_t)br.solutions + 1) * sizeof **paths) : NULL;
        if (*paths == NULL) {
            st = IMOABC_ERR_NOMEM;
        } else {
            st = imoabc_boa_front(&boa, *paths, br.solutions + 1, &n);
            if (st == IMOABC_ERR_CAPACITY) {
                /* The search succeeded; a solution's cell chain turns more
                 * often than a path may have points. */
                return fail(EXIT_CAPACITY,
                            "%s: BOA* found a path with more turns than this build's %d "
                            "path points (IMOABC_MAX_PATH_POINTS)",
                            o->map, (int)IMOABC_MAX_PATH_POINTS);
            }
        }
        out->evaluations = br.expansions;
    }
    if (st == IMOABC_OK && n == 0) {
        st = IMOABC_ERR_NO_PATH; /* the deadline before the first solution */
    }
    if (st != IMOABC_OK) {
        say_plan_failure(o, w, st, out->hit_deadline);
        return exit_for_plan(st);
    }
    ideal.length = hypot(o->goal.x - o->start.x, o->goal.y - o->start.y);
    ideal.safety = 0.0;
    nadir = o->cfg.nadir;
    if (!o->cfg.has_nadir) {
        nadir.length = n > 0 ? 1.1 * (*paths)[n - 1].obj.length : 2.0 * ideal.length;
        nadir.safety = n > 0 ? fmax(1.0, 1.1 * (*paths)[0].obj.safety) : 1.0;
    }
    out->paths = *paths;
    out->count = n;
    out->hv = front_hv(*paths, n, ideal, nadir, &out->knee);
    out->iterations = 0;
    return 0;
}

/* IMO-ABC, step by step until done or the deadline; *plan_buf (to be freed
 * by the caller) holds the planner, and res points into it. */
static imoabc_status_t run_imoabc(const options_t *o, const world_t *w, double t0,
                                  unsigned char **plan_buf, imoabc_result_t *res,
                                  int *hit_deadline)
{
    static imoabc_t pl;
    size_t bytes = imoabc_planner_size(&o->cfg);
    imoabc_status_t st;

    *plan_buf = bytes ? malloc(bytes) : NULL;
    if (*plan_buf == NULL) {
        return IMOABC_ERR_NOMEM;
    }
    st = imoabc_planner_init(&pl, &o->cfg, &w->grid, o->start, o->goal, *plan_buf, bytes);
    while (st == IMOABC_OK) {
        double t_step = now_ms();
        st = imoabc_planner_step(&pl);
        if (st == IMOABC_OK && deadline_reached(o, t0, t_step)) {
            *hit_deadline = 1;
            break;
        }
    }
    if (st == IMOABC_ERR_DONE) {
        st = IMOABC_OK;
    }
    if (st == IMOABC_OK) {
        st = imoabc_planner_result(&pl, res);
    }
    if (st == IMOABC_OK && res->count == 0) {
        st = IMOABC_ERR_NO_PATH; /* deadline before the first path */
    }
    return st;
}

/* Plan with the chosen algorithm into out. Returns 0 or the exit code,
 * having said why; *plan_buf and *boa_paths to be freed by the caller. */
static int plan(const options_t *o, const world_t *w, unsigned char **plan_buf,
                imoabc_path_t **boa_paths, outcome_t *out)
{
    static imoabc_result_t res;
    double t0 = now_ms();
    imoabc_status_t st;
    int code;

    /* The task is checked once, as every planner's init would: each
     * algorithm then names a bad start or goal the same way. */
    st = imoabc_task_check(&w->grid, o->start, o->goal, o->cfg.has_nadir ? &o->cfg.nadir : NULL);
    if (st != IMOABC_OK) {
        say_plan_failure(o, w, st, 0);
        return exit_for_plan(st);
    }
    if (strcmp(o->algo, "boa") == 0) {
        code = run_boa(o, w, t0, plan_buf, boa_paths, out);
        out->wall_ms = now_ms() - t0;
        return code;
    }
    if (strcmp(o->algo, "nsga2") == 0 || strcmp(o->algo, "mopso") == 0) {
        st = run_baseline(o, &w->grid, t0, plan_buf, &res, &out->hit_deadline);
        if (st != IMOABC_OK) {
            say_plan_failure(o, w, st, out->hit_deadline);
            return exit_for_plan(st);
        }
    } else {
        st = run_imoabc(o, w, t0, plan_buf, &res, &out->hit_deadline);
        if (st == IMOABC_ERR_NOMEM && *plan_buf == NULL) {
            return fail(EXIT_CAPACITY, "no memory for the planner");
        }
        if (st != IMOABC_OK) {
            say_plan_failure(o, w, st, out->hit_deadline);
            return exit_for_plan(st);
        }
    }
    out->paths = res.paths;
    out->count = res.count;
    out->knee = res.knee;
    out->hv = res.hypervolume;
    out->iterations = res.iterations;
    out->evaluations = res.evaluations;
    out->hv_history = res.hv_history;
    out->wall_ms = now_ms() - t0;
    return 0;
}

int main(int argc, char **argv)
{
    options_t o;
    world_t w;
    outcome_t out;
    unsigned char *plan_buf = NULL;
    imoabc_path_t *boa_paths = NULL;
    int code = parse_args(argc, argv, &o);

    if (code >= 0) {
        return code;
    }
    memset(&w, 0, sizeof w);
    memset(&out, 0, sizeof out);
    code = load_world(&o, &w);
    if (code == 0) {
        code = check_png_size(&o, &w);
    }
    if (code == 0) {
        code = plan(&o, &w, &plan_buf, &boa_paths, &out);
    }
    if (code == 0) {
        if (!o.quiet) {
            print_summary(&o, &w, &out);
        }
        code = write_outputs(&o, &w, &out);
    }
    free(boa_paths);
    free(plan_buf);
    free(w.buf);
    return code;
}
