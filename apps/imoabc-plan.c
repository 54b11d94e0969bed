/*
 * imoabc-plan - plan a Pareto set of paths (length vs safety) on a map file.
 *
 * Thin: parses options, loads the map with mapio, runs the chosen search
 * (IMO-ABC, the NSGA-II or MO-PSO baseline, or BOA* for the exact grid
 * front) through the driver (imoabc/run.h) under an iteration budget and an
 * optional wall-clock deadline, then prints a summary and writes the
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
#include "imoabc/run.h"
#include "imoabc/search.h"

#include "cli.h"
#include "outputs.h"

/* Longest output name, with room for the temporary suffix. */
#define OUT_NAME_MAX 4200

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
    imoabc_abc_config_t cfg;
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
    imoabc_abc_config_default(&o->cfg);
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

/* The driver's clock: seconds on the same monotonic clock. */
static double now_s(void *user)
{
    (void)user;
    return now_ms() / 1e3;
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

/* The algorithm of an --algo value. */
static imoabc_algo_t algo_of(const char *algo)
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

/* Display name of an --algo value. */
static const char *algo_label(const char *algo)
{
    return imoabc_algo_name(algo_of(algo));
}

/* The search --algo asks for: IMO-ABC as configured; the NSGA-II and
 * MO-PSO baselines under the same budget options (population, iterations,
 * archive, seed); BOA* with its defaults. All with the map's nadir. */
static void search_config(const options_t *o, imoabc_search_config_t *sc)
{
    const imoabc_abc_config_t *c = &o->cfg;

    (void)imoabc_search_config_default(sc, algo_of(o->algo));
    switch (sc->algo) {
    case IMOABC_ALGO_ABC: sc->u.abc = *c; break;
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

/* Remove the outputs of a run that failed part way: a half-written CSV
 * would read as a short result, and the files written before it belong to
 * a run that did not finish. */
static void remove_outputs(char (*written)[OUT_NAME_MAX], int n)
{
    int k;

    for (k = 0; k < n; ++k) {
        (void)remove(written[k]);
    }
}

/* The files the options ask for, all or none: each is written under a
 * temporary name beside it, and only when every one is written are they
 * renamed into place, so a failed run leaves the files that were there
 * before as they were. Returns 0 or the exit code, having said why. */
static int write_outputs(const options_t *o, const world_t *w, const outcome_t *out)
{
    char tmp[4][OUT_NAME_MAX];
    const char *final[4];
    int n = 0;
    struct {
        const char *file;
        int (*write)(const char *, const outcome_t *);
    } csv[3];
    int k;

    csv[0].file = o->front_csv;
    csv[0].write = write_front_csv;
    csv[1].file = o->paths_csv;
    csv[1].write = write_paths_csv;
    csv[2].file = o->hv_csv;
    csv[2].write = write_hv_csv;
    for (k = 0; k < 4; ++k) {
        const char *file = k < 3 ? csv[k].file : o->png;
        if (file == NULL) {
            continue;
        }
        if (snprintf(tmp[n], sizeof tmp[n], "%s.%ld.part", file, (long)getpid()) >=
            (int)sizeof tmp[n]) {
            remove_outputs(tmp, n);
            return fail(EXIT_OUTPUT, "cannot write %s: name too long (no output kept)", file);
        }
        final[n] = file;
        errno = 0;
        if (k < 3 && !csv[k].write(tmp[n], out)) {
            int why = errno != 0 ? errno : EIO;
            remove_outputs(tmp, n + 1);
            return fail(EXIT_OUTPUT, "cannot write %s: %s (no output kept)", file,
                        strerror(why));
        }
        if (k == 3) {
            char err[256], title[160];
            imoabc_status_t st;
            snprintf(title, sizeof title, "%s - %s, %d Pareto paths", w->info.name,
                     algo_label(o->algo), (int)out->count);
            st = imoabc_render_plan_png(tmp[n], &w->grid, o->start, o->goal, out->paths,
                                        out->count, out->knee, title,
                                        imoabc_map_unit_name(w->info.format), o->png_width,
                                        err, sizeof err);
            if (st != IMOABC_OK) {
                /* The PNG writer removes its own half-written file. */
                remove_outputs(tmp, n);
                return fail(st == IMOABC_ERR_IO ? EXIT_OUTPUT : EXIT_INTERNAL,
                            "cannot render %s: %s (no output kept)", file, err);
            }
        }
        ++n;
    }
    for (k = 0; k < n; ++k) {
        if (rename(tmp[k], final[k]) != 0) {
            int why = errno;
            remove_outputs(tmp + k, n - k);
            return fail(EXIT_OUTPUT, "cannot write %s: %s (%d of %d outputs kept)", final[k],
                        strerror(why), k, n);
        }
    }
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
    *plan_buf = bytes ? malloc(bytes) : NULL;
    if (*plan_buf == NULL) {
        return fail(EXIT_CAPACITY, "no memory for %s on %s", algo_label(o->algo), o->map);
    }
    imoabc_run_budget_default(&budget);
    if (o->deadline_ms > 0.0) {
        budget.clock = now_s;
        budget.deadline_s = o->deadline_ms / 1e3;
    }
    st = imoabc_search_init(&search, &sc, &w->grid, o->start, o->goal, *plan_buf, bytes);
    if (st == IMOABC_OK) {
        st = imoabc_run(&search, &budget, NULL, NULL, &rep);
        out->hit_deadline = rep.stop == IMOABC_RUN_DEADLINE;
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
        code = plan(&o, &w, &plan_buf, &out);
    }
    if (code == 0) {
        if (!o.quiet) {
            print_summary(&o, &w, &out);
        }
        code = write_outputs(&o, &w, &out);
    }
    free(plan_buf);
    free(w.buf);
    return code;
}
