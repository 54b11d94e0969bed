/*
 * imoabc-plan - plan a Pareto set of paths (length vs safety) on a map file.
 *
 * Thin: parses options, loads the map with mapio, runs the chosen search
 * (IMO-ABC, the NSGA-II or MO-PSO baseline, or BOA* for the exact grid
 * front) through the driver (imoabc/run.h) under an iteration budget, an
 * optional evaluation budget (--max-evals) and an optional wall-clock
 * deadline, optionally smooths the Pareto set into curves of a minimum
 * turning radius and filters it again on them (apps/plan_curves.c), then
 * prints a summary and writes the requested CSV and PNG files
 * (apps/plan_report.c). IMO-ABC runs with the improvement switches of
 * docs/improved.md unless --paper.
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
#include "imoabc/run.h"
#include "imoabc/search.h"

#include "cli.h"
#include "outputs.h"
#include "plan.h"

static const char *const algos[] = {"imoabc", "boa", "nsga2", "mopso", NULL};

/* Returns -1 to go on, else the exit code (0 after --help; else after printing the
 * reason). */
static int parse_args(int argc, char **argv, options_t *o)
{
    imoabc_point_t k_range;
    int nh = 0, nv = 0, ng = 0, inverse_at = 0, paper = 0, code;
    /* Which options were given: those that only some algorithms read. */
    int32_t given_limit = 0, given_k = 0, given_pop = 0, given_iters = 0, given_archive = 0,
            given_seed = 0, given_seeds = 0;

    memset(o, 0, sizeof *o);
    imoabc_abc_config_default(&o->cfg);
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
                            "population size Ps"),
             .given = &given_pop},
            {IMOABC_CLI_INT("--iters", "N", NULL, 1, IMOABC_MAX_ITERATIONS,
                            &o->cfg.max_iterations, "iterations Imax"),
             .given = &given_iters},
            {IMOABC_CLI_INT("--limit", "N", NULL, 1, 1000000, &o->cfg.limit,
                            "trials before a scout, Lm"),
             .given = &given_limit},
            {IMOABC_CLI_POINT("--k-range", "MIN,MAX", NULL, 0.0, 1.0, &k_range,
                              "VNS proportion interval [Kmin, Kmax], MIN <= MAX"),
             .given = &given_k},
            {IMOABC_CLI_INT("--archive", "N", NULL, 2, IMOABC_MAX_ARCHIVE,
                            &o->cfg.archive_capacity, "bound of the non-dominated archive"),
             .given = &given_archive},
            {IMOABC_CLI_SEED(&o->cfg.seed, "PRNG seed"), .given = &given_seed},
            {IMOABC_CLI_DEADLINE_MS(&o->deadline_ms,
                                    "stop before MS of planning pass and keep the best so far "
                                    "(the first step, which finds a first path, always runs); "
                                    "0 = none")},
            {IMOABC_CLI_INT("--max-evals", "N", NULL, 0, INT64_MAX, &o->max_evals,
                            "stop after the step that reaches N objective evaluations "
                            "(imoabc, nsga2, mopso; a step is never cut, so a run ends "
                            "within one step of N; with --iters high enough the budget "
                            "ends it; imoabc's polish starts at 4/5 of N or of --iters, "
                            "whichever comes first, not with --paper); 0 = none")},
            {IMOABC_CLI_INT("--grid-seeds", "K", NULL, 0, IMOABC_MAX_POPULATION,
                            &o->cfg.grid_seeds,
                            "imoabc: after its first path, BOA* finds the exact grid front "
                            "within bounds of its own (32768 labels, 128 points; maps up to "
                            "262144 cells) and K of its members, spread from the shortest to "
                            "the safest, join the initial population (docs/improved.md); "
                            "its time is in the wall time, its work not in the evaluations; "
                            "not with --paper; 0 = none"),
             .given = &given_seeds},
            {IMOABC_CLI_FLAG("--paper", &paper,
                             "imoabc: the paper's algorithm exactly, without the improvements "
                             "that are on by default (docs/improved.md)")},
            {IMOABC_CLI_FLAG("--nh", &nh, "ablation: no hybrid initialisation")},
            {IMOABC_CLI_FLAG("--nv", &nv, "ablation: no VNS")},
            {IMOABC_CLI_FLAG("--ng", &ng, "ablation: no global search")},
            {IMOABC_CLI_FLAG("--inverse-at", &inverse_at,
                             "eq. 3.2 inverted (more solutions to the better method)")},
            {IMOABC_CLI_ROBOT_RADIUS(&o->robot_radius)},
            {IMOABC_CLI_INFLATION_RADIUS(&o->inflation_radius),
             .dflt = "the map's layers; on a ROS map with --robot-radius R, 2 R when "
                     "that is above 3 cells",
             .given = &o->has_inflation_radius},
            {IMOABC_CLI_DOUBLE("--min-turn-radius", "R", "map units", 0.0, 1e9,
                               &o->min_turn_radius,
                               "smooth every Pareto path into straight pieces and arcs of "
                               "radius >= R, evaluate length and safety on the curves and keep "
                               "the non-dominated ones (docs/smoothing.md); 0 = polylines")},
            {IMOABC_CLI_GROUP("output:")},
            {IMOABC_CLI_FILE("--front-csv", &o->front_csv,
                             "one row per solution: path,length,safety,knee")},
            {IMOABC_CLI_FILE("--paths-csv", &o->paths_csv,
                             "one row per point: path,point,x,y (map units); with "
                             "--min-turn-radius one per curve sample, adding "
                             "heading_rad,curvature,s,kept")},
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
    o->cfg.paper = paper;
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
    {
        /* An option the chosen algorithm does not read is a usage error, not
         * a silent no-op: the run would not be the one asked for. */
        static const char *const abc_only[8] = {"--paper", "--nh", "--nv", "--ng",
                                                "--inverse-at", "--limit", "--k-range",
                                                "--grid-seeds"};
        static const char *const not_boa[4] = {"--pop", "--iters", "--archive", "--seed"};
        const int abc_given[8] = {paper,           nh,          nv,
                                  ng,              inverse_at,  given_limit != 0,
                                  given_k != 0,    given_seeds != 0};
        const int boa_given[4] = {given_pop != 0, given_iters != 0, given_archive != 0,
                                  given_seed != 0};
        int k;
        for (k = 0; k < 8 && strcmp(o->algo, "imoabc") != 0; ++k) {
            if (abc_given[k]) {
                return fail(EXIT_USAGE, "%s is an option of IMO-ABC, not of --algo %s",
                            abc_only[k], o->algo);
            }
        }
        for (k = 0; k < 4 && strcmp(o->algo, "boa") == 0; ++k) {
            if (boa_given[k]) {
                return fail(EXIT_USAGE, "%s: boa has none (its front is exact)", not_boa[k]);
            }
        }
    }
    if (paper && given_seeds && o->cfg.grid_seeds > 0) {
        return fail(EXIT_USAGE, "--grid-seeds: the paper's algorithm (--paper) starts from its "
                                "own initialisation");
    }
    if (o->max_evals > 0 && strcmp(o->algo, "boa") == 0) {
        return fail(EXIT_USAGE, "--max-evals: boa is no iterative search (its front is exact)");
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

double plan_clock_s(void *user)
{
    (void)user;
    return now_ms() / 1e3;
}

/* The algorithm of an --algo value. */
imoabc_algo_t plan_algo(const char *algo)
{
    if (strcmp(algo, "boa") == 0) {
        return IMOABC_ALGO_BOA;
    }
    if (strcmp(algo, "nsga2") == 0) {
        return IMOABC_ALGO_NSGA2;
    }
    if (strcmp(algo, "mopso") == 0) {
        return IMOABC_ALGO_MOPSO;
    }
    return IMOABC_ALGO_ABC;
}

/* The search --algo asks for: IMO-ABC as configured; the NSGA-II and
 * MO-PSO baselines under the same budget options (population, iterations,
 * archive, seed); BOA* with its defaults. All with the map's nadir. */
static void search_config(const options_t *o, imoabc_search_config_t *sc)
{
    const imoabc_abc_config_t *c = &o->cfg;

    (void)imoabc_search_config_default(sc, plan_algo(o->algo));
    switch (sc->algo) {
    case IMOABC_ALGO_ABC:
        sc->u.abc = *c;
        /* The polish (docs/improved.md) takes the last share of this budget. */
        sc->u.abc.budget_evaluations = o->max_evals;
        break;
    case IMOABC_ALGO_NSGA2:
        sc->u.nsga2.population = c->population;
        sc->u.nsga2.max_iterations = c->max_iterations;
        sc->u.nsga2.archive_capacity = c->archive_capacity;
        sc->u.nsga2.seed = c->seed;
        sc->u.nsga2.has_nadir = c->has_nadir;
        sc->u.nsga2.nadir = c->nadir;
        break;
    case IMOABC_ALGO_MOPSO:
        sc->u.mopso.population = c->population;
        sc->u.mopso.max_iterations = c->max_iterations;
        sc->u.mopso.archive_capacity = c->archive_capacity;
        sc->u.mopso.seed = c->seed;
        sc->u.mopso.has_nadir = c->has_nadir;
        sc->u.mopso.nadir = c->nadir;
        break;
    case IMOABC_ALGO_BOA:
        sc->u.boa.has_nadir = c->has_nadir;
        sc->u.boa.nadir = c->nadir;
        break;
    }
}

/* The safety layers the map is finalized with (docs/model.md): --inflation-
 * radius D spreads the paper's three over D (imoabc_inflation_span), in
 * place of the map's own; without it a ROS map (metres) for a robot of
 * radius R > 0 gets D = 2 R beyond the robot's clearance, when that is more
 * than the three cells of the paper's layers, and at most the layers this
 * build allows. Every other map keeps its own layers. Returns 0 or the exit
 * code, having said why. */
static int settle_inflation(const options_t *o, world_t *w)
{
    double res = w->info.resolution, span;
    imoabc_status_t st;

    if (o->has_inflation_radius) {
        span = o->inflation_radius;
        w->inflation_from = "--inflation-radius";
    } else if (w->info.format == IMOABC_MAP_ROS && 2.0 * o->robot_radius > 3.0 * res) {
        span = 2.0 * o->robot_radius;
        if (span > (double)IMOABC_MAX_INFLATION_LAYERS * res) {
            span = (double)IMOABC_MAX_INFLATION_LAYERS * res;
        }
        w->inflation_from = "2 x --robot-radius";
    } else {
        return 0;
    }
    st = imoabc_inflation_span(&w->info.inflation, span, res);
    if (st == IMOABC_ERR_CAPACITY) {
        return fail(EXIT_CAPACITY,
                    "--inflation-radius %g is %.0f cells at the map's resolution %g, beyond "
                    "the %d safety layers this build allows (IMOABC_MAX_INFLATION_LAYERS)",
                    span, ceil(span / res - 1e-9), res, (int)IMOABC_MAX_INFLATION_LAYERS);
    }
    if (st != IMOABC_OK) {
        return fail(EXIT_USAGE, "--inflation-radius %g is invalid", span);
    }
    w->inflation_span = span;
    return 0;
}

/* Load the map into w (w->buf to be freed by the caller, also on failure),
 * apply --robot-radius and --inflation-radius, and settle the task: start and goal from the
 * options, else the scenario, else the map; the map's nadir. Returns 0 or
 * the exit code, having said why. */
static int load_world(options_t *o, world_t *w)
{
    imoabc_map_error_t merr;
    imoabc_status_t st;
    size_t grid_bytes;
    char msg[512];
    int code;

    st = imoabc_map_probe(o->map, &w->info, &merr);
    if (st != IMOABC_OK) {
        imoabc_map_error_format(&merr, msg, (int32_t)sizeof msg);
        return fail(exit_for_map(st), "%s", msg);
    }
    code = settle_inflation(o, w);
    if (code != 0) {
        return code;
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
        (void)imoabc_error_fail(&merr, st, o->map, 0, "%s", imoabc_status_str(st));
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

/* The grid seeds' share of the wall time: the steps that were BOA*'s. */
typedef struct {
    const imoabc_search_t *search;
    int32_t steps;  /* the stage's steps seen so far */
    double last_s;  /* the clock after the previous step */
    double seeds_s; /* the time of the stage's steps */
} seed_clock_t;

static int32_t time_seed_steps(const imoabc_progress_t *p, void *user)
{
    seed_clock_t *k = user;
    imoabc_grid_seeds_info_t g;
    double now = plan_clock_s(NULL);

    (void)p;
    if (imoabc_search_grid_seeds(k->search, &g) == IMOABC_OK && g.steps > k->steps) {
        k->steps = g.steps;
        k->seeds_s += now - k->last_s;
    }
    k->last_s = now;
    return 0;
}

/* Plan with the chosen algorithm into out, through the driver: every
 * algorithm runs to its end or stops before --deadline-ms (the driver's
 * rule: no room for another step as long as the last). Returns 0 or the
 * exit code, having said why; *plan_buf (which out points into) to be
 * freed by the caller. */
static int plan(const options_t *o, const world_t *w, unsigned char **plan_buf, outcome_t *out)
{
    static imoabc_search_t search; /* large: static, not on the stack */
    static imoabc_result_t res;
    imoabc_search_config_t sc;
    imoabc_run_budget_t budget;
    imoabc_run_report_t rep;
    double t0 = now_ms();
    imoabc_status_t st;
    size_t bytes;

    /* The task is checked once, as every planner's init would: each
     * algorithm then names a bad start or goal the same way. */
    st = imoabc_task_check(&w->grid, o->start, o->goal, o->cfg.has_nadir ? &o->cfg.nadir : NULL);
    if (st != IMOABC_OK) {
        say_plan_failure(o, w, st, 0);
        return exit_for_plan(st);
    }
    search_config(o, &sc);
    bytes = imoabc_search_size(&sc, w->info.width, w->info.height);
    out->workspace_bytes = bytes;
    *plan_buf = bytes ? malloc(bytes) : NULL;
    if (*plan_buf == NULL) {
        return fail(EXIT_CAPACITY, "no memory for %s on %s", imoabc_algo_name(sc.algo), o->map);
    }
    st = imoabc_search_init(&search, &sc, &w->grid, o->start, o->goal, *plan_buf, bytes);
    if (st == IMOABC_OK) {
        seed_clock_t sk = {&search, 0, 0.0, 0.0};
        /* The deadline counts from the start of planning (t0): the task
         * check and init spend of it, the driver gets what is left. */
        imoabc_run_budget_default(&budget);
        if (o->deadline_ms > 0.0) {
            double left_ms = o->deadline_ms - (now_ms() - t0);
            budget.clock = plan_clock_s;
            budget.deadline_s = left_ms > 0.0 ? left_ms / 1e3 : 0.0;
        }
        budget.max_evaluations = o->max_evals;
        sk.last_s = plan_clock_s(NULL);
        st = imoabc_run(&search, &budget, time_seed_steps, &sk, &rep);
        /* Said whenever IMO-ABC was to be seeded, also when it could not be. */
        if (imoabc_search_grid_seeds(&search, &out->seeds) == IMOABC_OK &&
            sc.algo == IMOABC_ALGO_ABC && !sc.u.abc.paper &&
            (sc.u.abc.improve & IMOABC_IMPROVE_GRID_SEEDS) && sc.u.abc.grid_seeds > 0) {
            out->seeded = 1;
            out->seeds_ms = sk.seeds_s * 1e3;
            out->seed_max_cells = sc.u.abc.grid_seed_max_cells;
        }
        out->hit_deadline = st == IMOABC_OK && rep.stop == IMOABC_RUN_DEADLINE;
        out->hit_evals = st == IMOABC_OK && rep.stop == IMOABC_RUN_EVALUATIONS;
    }
    if (st == IMOABC_OK) {
        st = imoabc_search_result(&search, &res);
    }
    if (st == IMOABC_ERR_CAPACITY && sc.algo == IMOABC_ALGO_BOA) {
        /* The search succeeded; a solution's cell chain turns more often
         * than a path may have points. */
        return fail(EXIT_CAPACITY,
                    "%s: BOA* found a path with more turns than this build's %d "
                    "path points (IMOABC_MAX_PATH_POINTS)",
                    o->map, (int)IMOABC_MAX_PATH_POINTS);
    }
    if (st == IMOABC_OK && res.count == 0) {
        st = IMOABC_ERR_NO_PATH; /* the deadline before the first path */
    }
    if (st != IMOABC_OK) {
        say_plan_failure(o, w, st, out->hit_deadline);
        return exit_for_plan(st);
    }
    out->paths = res.paths;
    out->count = res.count;
    out->knee = res.knee;
    out->hv = res.hypervolume;
    out->iterations = res.iterations;
    out->evaluations = res.evaluations;
    /* BOA* has no iterations: no Hv record to write. */
    out->hv_history = sc.algo == IMOABC_ALGO_BOA ? NULL : res.hv_history;
    out->ideal = res.ideal;
    out->nadir = res.nadir;
    out->wall_ms = now_ms() - t0;
    return 0;
}

int main(int argc, char **argv)
{
    options_t o;
    world_t w;
    outcome_t out;
    curve_mem_t curves;
    unsigned char *plan_buf = NULL;
    int code = parse_args(argc, argv, &o);

    if (code >= 0) {
        return code;
    }
    memset(&w, 0, sizeof w);
    memset(&out, 0, sizeof out);
    memset(&curves, 0, sizeof curves);
    code = load_world(&o, &w);
    if (code == 0) {
        code = check_png_size(&o, &w);
    }
    if (code == 0) {
        code = check_outputs(&o);
    }
    if (code == 0) {
        code = plan(&o, &w, &plan_buf, &out);
    }
    if (code == 0) {
        code = plan_curves(&o, &w, &curves, &out);
    }
    if (code == 0) {
        if (!o.quiet) {
            print_summary(&o, &w, &out);
        }
        code = write_outputs(&o, &w, &out);
    }
    plan_curves_free(&curves);
    free(plan_buf);
    free(w.buf);
    return code;
}
