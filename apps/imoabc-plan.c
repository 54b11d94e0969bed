/*
 * imoabc-plan - plan a Pareto set of paths (length vs safety) on a map file.
 *
 * Thin: parses options, loads the map with mapio, runs the core planner
 * (IMO-ABC, or BOA* for the exact grid front) under an iteration budget and
 * an optional wall-clock deadline, then prints a summary and writes the
 * requested CSV and PNG files.
 */
#include <errno.h>
#include <stdarg.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "imoabc/boa.h"
#include "imoabc/imoabc.h"
#include "imoabc/mapio.h"
#include "imoabc/mopso.h"
#include "imoabc/nsga2.h"
#include "imoabc/render.h"

#include "cli.h"
#include "outputs.h"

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
    imoabc_point_t start, goal;
    double deadline_ms;
    imoabc_config_t cfg;
} options_t;

static void usage(FILE *f)
{
    fprintf(f,
            "usage: imoabc-plan --map FILE [options]\n"
            "\n"
            "Plans a set of Pareto-optimal paths trading path length against path safety\n"
            "(summed cell cost; lower is safer) and prints a summary.\n"
            "\n"
            "map and task:\n"
            "  --map FILE          native .map, ROS map_server .yaml, or MovingAI .map\n"
            "  --start X,Y         start in map units (default: the map's own start)\n"
            "  --goal X,Y          goal in map units (default: the map's own goal)\n"
            "  --scen FILE         MovingAI scenario file giving start and goal\n"
            "  --scen-index K      scenario line to use, from 0 (default 0)\n"
            "algorithm:\n"
            "  --algo NAME         imoabc (default), boa (exact 8-connected grid front),\n"
            "                      nsga2 or mopso (baselines, docs/baselines.md; they use\n"
            "                      --pop, --iters, --archive and --seed)\n"
            "  --pop N             population size Ps, 4..%d (default 100)\n"
            "  --iters N           iterations Imax, 1..%d (default 100)\n"
            "  --limit N           trials before a scout, Lm (default 15)\n"
            "  --k-range MIN,MAX   VNS proportion interval [Kmin, Kmax] (default 0.1,0.5)\n"
            "  --archive N         bound of the non-dominated archive, 2..%d (default 100)\n"
            "  --seed N            PRNG seed (default 1)\n"
            "  --deadline-ms T     stop before T ms of planning pass; keep the best so far\n"
            "                      (the first step, which finds a first path, always runs)\n"
            "  --nh | --nv | --ng  ablations: no hybrid init / no VNS / no global search\n"
            "  --inverse-at        eq. 3.2 inverted (more solutions to the better method)\n"
            "  --robot-radius R    keep every path R map units from every obstacle and\n"
            "                      from the map's edge\n"
            "                      (default 0: a point robot, as the paper plans)\n"
            "output:\n"
            "  --front-csv FILE    one row per solution: path,length,safety,knee\n"
            "  --paths-csv FILE    one row per point: path,point,x,y (map units)\n"
            "  --hv-csv FILE       Hv after each iteration: run,iteration,hv (not for boa)\n"
            "  --png FILE          render the map and the Pareto set to a PNG\n"
            "  --png-width PX      image width (default %d)\n"
            "  --quiet             print nothing but errors\n"
            "  --help              this text\n"
            "\n"
            "exit codes: 0 ok, 2 usage, 3 map unreadable, 4 map malformed, 5 start/goal\n"
            "outside the map, 6 start/goal blocked, 7 no path found, 8 capacity, 9 output, 10 internal\n",
            (int)IMOABC_MAX_POPULATION, (int)IMOABC_MAX_ITERATIONS, (int)IMOABC_MAX_ARCHIVE,
            IMOABC_RENDER_DEFAULT_WIDTH_PX);
}

#ifdef __GNUC__
static int fail(int code, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
#endif

/* One line on stderr naming the problem; returns the exit code. */
static int fail(int code, const char *fmt, ...)
{
    va_list ap;

    fprintf(stderr, "imoabc-plan: ");
    va_start(ap, fmt);
    vfprintf(stderr, fmt, ap);
    va_end(ap);
    fputc('\n', stderr);
    return code;
}

/* Returns 0 on success, else an exit code (after printing the reason). */
static int parse_args(int argc, char **argv, options_t *o)
{
    int i;
    memset(o, 0, sizeof *o);
    imoabc_config_default(&o->cfg);
    o->algo = "imoabc";
    o->png_width = IMOABC_RENDER_DEFAULT_WIDTH_PX;
    o->deadline_ms = -1.0;
    for (i = 1; i < argc; ++i) {
        const char *a = argv[i];
        const char *v = i + 1 < argc ? argv[i + 1] : NULL;
        long long n;
        double x, y;
#define NEED_VALUE()                                                          \
    do {                                                                      \
        if (v == NULL) {                                                      \
            return fail(EXIT_USAGE, "option %s needs a value", a);      \
        }                                                                     \
        ++i;                                                                  \
    } while (0)
        if (strcmp(a, "--help") == 0 || strcmp(a, "-h") == 0) {
            usage(stdout);
            exit(0);
        } else if (strcmp(a, "--map") == 0) {
            NEED_VALUE();
            if (o->map != NULL) {
                return fail(EXIT_USAGE, "--map given twice ('%s', then '%s')", o->map, v);
            }
            if (v[0] == '\0') {
                return fail(EXIT_USAGE, "--map wants a file name, got ''");
            }
            o->map = v;
        } else if (strcmp(a, "--start") == 0 || strcmp(a, "--goal") == 0) {
            NEED_VALUE();
            if (imoabc_cli_pair(v, &x, &y) != 0) {
                return fail(EXIT_USAGE, "%s wants X,Y in map units, got '%s'", a, v);
            }
            if (a[2] == 's') {
                o->has_start = 1;
                o->start.x = x;
                o->start.y = y;
            } else {
                o->has_goal = 1;
                o->goal.x = x;
                o->goal.y = y;
            }
        } else if (strcmp(a, "--scen") == 0) {
            NEED_VALUE();
            if (o->scen != NULL) {
                return fail(EXIT_USAGE, "--scen given twice ('%s', then '%s')", o->scen, v);
            }
            o->scen = v;
        } else if (strcmp(a, "--scen-index") == 0) {
            NEED_VALUE();
            if (imoabc_cli_long(v, 0, 100000000L, &n) != 0) {
                return fail(EXIT_USAGE, "--scen-index wants an integer in [0, 100000000], got '%s'", v);
            }
            o->scen_index = (int)n;
            o->has_scen_index = 1;
        } else if (strcmp(a, "--algo") == 0) {
            NEED_VALUE();
            if (strcmp(v, "imoabc") != 0 && strcmp(v, "boa") != 0 && strcmp(v, "nsga2") != 0 &&
                strcmp(v, "mopso") != 0) {
                return fail(EXIT_USAGE, "--algo wants imoabc, boa, nsga2 or mopso, got '%s'", v);
            }
            o->algo = v;
        } else if (strcmp(a, "--pop") == 0) {
            NEED_VALUE();
            if (imoabc_cli_long(v, 4, IMOABC_MAX_POPULATION, &n) != 0) {
                return fail(EXIT_USAGE, "--pop wants an integer in [4, %d], got '%s'",
                            (int)IMOABC_MAX_POPULATION, v);
            }
            o->cfg.population = (int32_t)n;
        } else if (strcmp(a, "--iters") == 0) {
            NEED_VALUE();
            if (imoabc_cli_long(v, 1, IMOABC_MAX_ITERATIONS, &n) != 0) {
                return fail(EXIT_USAGE, "--iters wants an integer in [1, %d], got '%s'",
                            (int)IMOABC_MAX_ITERATIONS, v);
            }
            o->cfg.max_iterations = (int32_t)n;
        } else if (strcmp(a, "--limit") == 0) {
            NEED_VALUE();
            if (imoabc_cli_long(v, 1, 1000000L, &n) != 0) {
                return fail(EXIT_USAGE, "--limit wants an integer in [1, 1000000], got '%s'", v);
            }
            o->cfg.limit = (int32_t)n;
        } else if (strcmp(a, "--archive") == 0) {
            NEED_VALUE();
            if (imoabc_cli_long(v, 2, IMOABC_MAX_ARCHIVE, &n) != 0) {
                return fail(EXIT_USAGE, "--archive wants an integer in [2, %d], got '%s'",
                            (int)IMOABC_MAX_ARCHIVE, v);
            }
            o->cfg.archive_capacity = (int32_t)n;
        } else if (strcmp(a, "--k-range") == 0) {
            NEED_VALUE();
            if (imoabc_cli_pair(v, &x, &y) != 0 || x < 0.0 || y > 1.0 || x > y) {
                return fail(EXIT_USAGE, "--k-range wants MIN,MAX with 0 <= MIN <= MAX <= 1, got '%s'", v);
            }
            o->cfg.k_min = x;
            o->cfg.k_max = y;
        } else if (strcmp(a, "--seed") == 0) {
            NEED_VALUE();
            if (imoabc_cli_long(v, 0, 2147483647L, &n) != 0) {
                return fail(EXIT_USAGE, "--seed wants an integer in [0, 2147483647], got '%s'", v);
            }
            o->cfg.seed = (uint64_t)n;
        } else if (strcmp(a, "--deadline-ms") == 0) {
            NEED_VALUE();
            if (imoabc_cli_double(v, -HUGE_VAL, HUGE_VAL, &x) != 0 || x <= 0.0 || x > 86400000.0) {
                return fail(EXIT_USAGE, "--deadline-ms wants ms in (0, 86400000] (a day), got '%s'", v);
            }
            o->deadline_ms = x;
        } else if (strcmp(a, "--robot-radius") == 0) {
            NEED_VALUE();
            if (imoabc_cli_double(v, -HUGE_VAL, HUGE_VAL, &x) != 0 || x < 0.0) {
                return fail(EXIT_USAGE, "--robot-radius wants map units >= 0, got '%s'", v);
            }
            o->robot_radius = x;
        } else if (strcmp(a, "--nh") == 0) {
            o->cfg.ablation |= IMOABC_ABLATE_NH;
        } else if (strcmp(a, "--nv") == 0) {
            o->cfg.ablation |= IMOABC_ABLATE_NV;
        } else if (strcmp(a, "--ng") == 0) {
            o->cfg.ablation |= IMOABC_ABLATE_NG;
        } else if (strcmp(a, "--inverse-at") == 0) {
            o->cfg.at_inverse = 1;
        } else if (strcmp(a, "--front-csv") == 0) {
            NEED_VALUE();
            o->front_csv = v;
        } else if (strcmp(a, "--paths-csv") == 0) {
            NEED_VALUE();
            o->paths_csv = v;
        } else if (strcmp(a, "--hv-csv") == 0) {
            NEED_VALUE();
            o->hv_csv = v;
        } else if (strcmp(a, "--png") == 0) {
            NEED_VALUE();
            o->png = v;
        } else if (strcmp(a, "--png-width") == 0) {
            NEED_VALUE();
            if (imoabc_cli_long(v, IMOABC_RENDER_MIN_WIDTH_PX, IMOABC_RENDER_MAX_DIM_PX, &n) != 0) {
                return fail(EXIT_USAGE, "--png-width wants pixels in [320, 8192], got '%s'", v);
            }
            o->png_width = (int)n;
        } else if (strcmp(a, "--quiet") == 0) {
            o->quiet = 1;
        } else {
            return fail(EXIT_USAGE, "unknown option '%s' (see --help)", a);
        }
#undef NEED_VALUE
    }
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
            if (outs[k][0] == '\0') {
                return fail(EXIT_USAGE, "%s wants a file name, got ''", names[k]);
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
    return 0;
}

static int exit_for_map(imoabc_status_t st)
{
    switch (st) {
    case IMOABC_ERR_IO: return EXIT_MAP_READ;
    case IMOABC_ERR_CAPACITY: return EXIT_CAPACITY;
    case IMOABC_ERR_NOMEM: return EXIT_CAPACITY;
    default: return EXIT_MAP_PARSE;
    }
}

static int exit_for_plan(imoabc_status_t st)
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

/* What the output stage needs, from whichever algorithm ran. */
typedef struct {
    const imoabc_path_t *paths;
    const double *hv_history; /* iterations + 1 entries, NULL for BOA* */
    int32_t count, knee, iterations;
    int64_t evaluations;
    double hv, wall_ms;
    int hit_deadline;
} outcome_t;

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
    FILE *f = fopen(file, "w");
    int32_t i, k;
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

/* Normalised Hv of an arbitrary front (BOA* has no planner to ask). */
static double front_hv(const imoabc_path_t *p, int32_t n, imoabc_objectives_t ideal,
                       imoabc_objectives_t nadir, int32_t *knee)
{
    static imoabc_objectives_t objs[IMOABC_MAX_ARCHIVE * 16], scratch[IMOABC_MAX_ARCHIVE * 16];
    imoabc_objectives_t ref = {1.0, 1.0};
    double hv = 0.0;
    int32_t i;
    if (n > (int32_t)(sizeof objs / sizeof objs[0])) {
        n = (int32_t)(sizeof objs / sizeof objs[0]);
    }
    for (i = 0; i < n; ++i) {
        objs[i] = p[i].obj;
    }
    *knee = -1;
    if (n > 0 && imoabc_knee(objs, n, ideal, nadir, knee) != IMOABC_OK) {
        *knee = 0;
    }
    if (n == 0 || imoabc_normalize(objs, n, ideal, nadir, objs) != IMOABC_OK ||
        imoabc_hypervolume(objs, n, ref, scratch, &hv) != IMOABC_OK) {
        return 0.0;
    }
    return hv;
}

/* Display name of an --algo value. */
static const char *algo_label(const char *algo)
{
    if (strcmp(algo, "boa") == 0) {
        return "BOA*";
    }
    if (strcmp(algo, "nsga2") == 0) {
        return "NSGA-II";
    }
    if (strcmp(algo, "mopso") == 0) {
        return "MO-PSO";
    }
    return "IMO-ABC";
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

/* The map, the task and the grid a run plans on; buf holds the grid. */
typedef struct {
    imoabc_map_info_t info;
    imoabc_grid_t grid;
    unsigned char *buf;
} world_t;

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
    if (o->robot_radius > 0.0) {
        /* Re-derive the layers for the robot's size. */
        st = imoabc_grid_set_robot_radius(&w->grid, o->robot_radius);
        if (st == IMOABC_OK) {
            st = imoabc_grid_finalize(&w->grid, &w->info.inflation);
        }
        if (st != IMOABC_OK) {
            return fail(st == IMOABC_ERR_CAPACITY ? EXIT_CAPACITY : EXIT_USAGE,
                        "--robot-radius %g %s", o->robot_radius,
                        st == IMOABC_ERR_CAPACITY
                            ? "spans more cells than the compiled inflation capacity"
                            : "is invalid");
        }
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

/* The one-line error for a planner that failed with st. */
static void say_plan_failure(const options_t *o, const world_t *w, imoabc_status_t st,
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
        fprintf(stderr, "imoabc-plan: %s: %s found no collision-free path from (%.15g, %.15g) to "
                "(%.15g, %.15g)%s\n", o->map, algo_label(o->algo), o->start.x, o->start.y,
                o->goal.x, o->goal.y, why);
    } else if (st == IMOABC_ERR_INVAL && o->start.x == o->goal.x && o->start.y == o->goal.y) {
        fprintf(stderr, "imoabc-plan: %s: start and goal are the same point (%.15g, %.15g)\n",
                o->map, o->start.x, o->start.y);
    } else {
        fprintf(stderr, "imoabc-plan: %s: %s\n", o->map, imoabc_status_str(st));
    }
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

/* The summary on stdout. */
static void print_summary(const options_t *o, const world_t *w, const outcome_t *out)
{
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
           o->goal.x, o->goal.y, algo_label(o->algo));
    printf("solutions   %d\n", (int)out->count);
    if (out->count > 0) {
        printf("shortest    length %.2f  safety %.2f\n", out->paths[0].obj.length,
               out->paths[0].obj.safety);
        printf("knee        length %.2f  safety %.2f\n", out->paths[out->knee].obj.length,
               out->paths[out->knee].obj.safety);
        printf("safest      length %.2f  safety %.2f\n", out->paths[out->count - 1].obj.length,
               out->paths[out->count - 1].obj.safety);
    }
    printf("Hv          %.4f%s\n", out->hv,
           o->cfg.has_nadir ? "" : " (nadir frozen from this run)");
    if (strcmp(o->algo, "boa") == 0) {
        printf("expansions  %lld\n", (long long)out->evaluations);
    } else {
        printf("iterations  %d\nevaluations %lld\n", (int)out->iterations,
               (long long)out->evaluations);
    }
    printf("wall time   %.2f ms%s\n", out->wall_ms,
           out->hit_deadline ? " (deadline reached)" : "");
}

/* The files the options ask for, all or none (outputs.h): every name is
 * checked and a temporary made beside each before anything is written;
 * only when every one is written are they renamed into place, so a failed
 * run leaves the files that were there before as they were. Returns 0 or
 * the exit code, having said why. */
static int write_outputs(const options_t *o, const world_t *w, const outcome_t *out)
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
            char err[256], title[160];
            imoabc_status_t st;
            snprintf(title, sizeof title, "%s - %s, %d Pareto paths", w->info.name,
                     algo_label(o->algo), (int)out->count);
            st = imoabc_render_plan_png(tmp, &w->grid, o->start, o->goal, out->paths,
                                        out->count, out->knee, title,
                                        imoabc_map_unit_name(w->info.format), o->png_width,
                                        err, sizeof err);
            if (st != IMOABC_OK) {
                imoabc_out_abort(&set);
                return fail(st == IMOABC_ERR_IO ? EXIT_OUTPUT : EXIT_INTERNAL,
                            "cannot render %s: %s (no output kept)", files[k], err);
            }
        }
    }
    if (imoabc_out_commit(&set) != 0) {
        return fail(EXIT_OUTPUT, "%s", set.why);
    }
    return 0;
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

/* A --png image this map cannot have (a tall map drawn wide would exceed
 * the renderer's height bound) is a usage error found before planning, not
 * an internal one after it. */
static int check_png_size(const options_t *o, const world_t *w)
{
    imoabc_scene_t sc;
    imoabc_scene_layout_t layout;
    char err[256];

    if (o->png == NULL) {
        return 0;
    }
    imoabc_scene_init(&sc, &w->grid);
    sc.title = "the title"; /* the layout depends on whether there is one */
    sc.has_start = sc.has_goal = 1;
    sc.start = o->start;
    sc.goal = o->goal;
    if (imoabc_render_scene_layout(&sc, o->png_width, &layout, err, sizeof err) != IMOABC_OK) {
        return fail(EXIT_USAGE, "--png-width %d: %s", (int)o->png_width, err);
    }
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

    if (code != 0) {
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
