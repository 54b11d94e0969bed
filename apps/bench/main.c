/*
 * apps/bench/main.c - imoabc-bench, the experiments of Yu et al. 2023
 * (section 4) on our maps: the command line, the maps, and the table of
 * studies (one file each in apps/bench/).
 *
 *   imoabc-bench STUDY [--runs N] [--out DIR] [--jobs N] [--iters N]
 *                      [--seed-base N] [--quiet] [MAP...]
 *
 * STUDY is one of
 *   ablation     IMO-ABC against IMO-ABC-NH, -NV, -NG (Tables 6-8): mean Hv,
 *                RPI, Wilcoxon rank-sum test per pair
 *   compare      IMO-ABC against NSGA-II and MO-PSO (Tables 9-10): knee mean
 *                and sd, running time, Hv, set coverage both ways; once at
 *                equal iterations, once at equal objective evaluations
 *   convergence  Hv per iteration (Figure 15) and the final Hv as a ratio of
 *                the exact BOA* front's Hv
 *   taguchi      the L16(4^3) study of Ps, Lm and [Kmin, Kmax] (Tables 4-5)
 *   nadir        the nadir point derived from the union of all final fronts
 *                against the frozen one in each map file
 *   improve      the improvement switches of IMO-ABC, each alone and all
 *                together, against the paper's IMO-ABC, NSGA-II and MO-PSO at
 *                equal evaluations (docs/improved.md), and every front's
 *                shortest member against the any-angle optimum
 *   anytime      the archive's Hv against evaluations and wall time of the
 *                default and the paper's IMO-ABC, NSGA-II and MO-PSO, and the
 *                default under a 5 ms deadline against NSGA-II's full run
 *                (one process, runs one at a time: --jobs is not used)
 *   all          every study above, in that order
 * MAP... defaults to maps/map1.map .. maps/map4.map (run from the repository
 * root). Each study writes Markdown and CSV (and PNG plots) into --out
 * (default docs/experiments).
 *
 * Runs: seeds seed-base .. seed-base + runs - 1 (default 1..30) for every
 * algorithm and map. --jobs N forks N worker processes (default 2); worker
 * w runs jobs w, w + N, ... and writes each result into its slot of a shared
 * mapping, so the tables depend only on the seeds, never on scheduling
 * (running times excepted).
 *
 * A program, not the library: it allocates, forks and writes files.
 * Exit codes: 0 ok, 2 usage, 3 map unreadable or malformed, 4 a run failed,
 * 5 an output file could not be written.
 */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/types.h>

#include "bench.h"
#include "../cli.h"

/* The studies, in the order "all" runs them. */
static const bench_study_t studies[] = {
    {"ablation", bench_study_ablation},       {"compare", bench_study_compare},
    {"convergence", bench_study_convergence}, {"taguchi", bench_study_taguchi},
    {"nadir", bench_study_nadir},         {"improve", bench_study_improve},
    {"anytime", bench_study_anytime},
};
#define NSTUDIES ((int32_t)(sizeof studies / sizeof studies[0]))

static int load_map(map_t *m, const char *path)
{
    imoabc_map_error_t err;
    imoabc_status_t st;
    size_t n;
    char msg[512];

    memset(m, 0, sizeof *m);
    m->path = path;
    st = imoabc_map_probe(path, &m->info, &err);
    if (st == IMOABC_OK) {
        n = imoabc_grid_size(m->info.width, m->info.height);
        m->grid_buf = n ? malloc(n) : NULL;
        if (m->grid_buf == NULL) {
            fprintf(stderr, "imoabc-bench: %s: no memory for the grid\n", path);
            return -1;
        }
        st = imoabc_grid_init(&m->grid, m->info.width, m->info.height, m->info.resolution,
                              m->info.origin_x, m->info.origin_y, m->grid_buf, n);
        if (st == IMOABC_OK) {
            st = imoabc_map_load(path, &m->info, &m->grid, &err);
        } else {
            fprintf(stderr, "imoabc-bench: %s: %s\n", path, imoabc_status_str(st));
            return -1;
        }
    }
    if (st != IMOABC_OK) {
        imoabc_map_error_format(&err, msg, (int32_t)sizeof msg);
        fprintf(stderr, "imoabc-bench: %s\n", msg);
        return -1;
    }
    if (!m->info.has_start || !m->info.has_goal || !m->info.has_nadir) {
        fprintf(stderr, "imoabc-bench: %s: the map must name start, goal and nadir (a native "
                        "map's start, goal and nadir lines)\n", path);
        return -1;
    }
    if (strchr(m->info.name, '/') != NULL) {
        /* The name is part of output file names (convergence-NAME.md). */
        fprintf(stderr, "imoabc-bench: %s: the map's name '%s' holds a '/' and cannot name an "
                        "output file\n", path, m->info.name);
        return -1;
    }
    m->ideal.length = hypot(m->info.goal.x - m->info.start.x, m->info.goal.y - m->info.start.y);
    m->ideal.safety = 0.0;
    m->nadir = m->info.nadir;
    return 0;
}

/* The study named name, or "all" (*all set); NULL when neither. */
static const bench_study_t *find_study(const char *name, int *all)
{
    int32_t i;

    *all = strcmp(name, "all") == 0;
    for (i = 0; i < NSTUDIES; ++i) {
        if (strcmp(name, studies[i].name) == 0) {
            return &studies[i];
        }
    }
    return *all ? &studies[0] : NULL;
}

static const char bench_about[] =
    "The experiments of the paper's section 4 on the given maps (default\n"
    "maps/map1.map .. maps/map4.map); tables as Markdown and CSV, plots as PNG.\n"
    "Each map must give start, goal and a frozen nadir (native maps' start, goal\n"
    "and nadir lines), as the paper's Table 3 does for its maps.\n"
    "\n"
    "studies:\n"
    "  ablation      IMO-ABC against -NH, -NV, -NG: mean Hv, RPI, rank-sum test\n"
    "  compare       IMO-ABC against NSGA-II and MO-PSO: knee, time, Hv, set\n"
    "                coverage; equal iterations and equal evaluations\n"
    "  convergence   Hv per iteration; final Hv as a ratio of BOA*'s\n"
    "  taguchi       L16(4^3) study of Ps, Lm, [Kmin, Kmax]\n"
    "  nadir         nadir derived from all final fronts against the frozen one\n"
    "  improve       IMO-ABC's improvement switches, alone and together, against\n"
    "                the paper's IMO-ABC, NSGA-II and MO-PSO at equal evaluations;\n"
    "                shortest members against the any-angle optimum\n"
    "  anytime       Hv against evaluations and wall time (default and paper's\n"
    "                IMO-ABC, NSGA-II, MO-PSO); the default at a 5 ms deadline\n"
    "                against NSGA-II's full run; runs one at a time in this\n"
    "                process, so --jobs is not used\n"
    "  all           every study\n";

static const char bench_epilog[] =
    "Run r (0-based) of every algorithm on every map uses seed seed-base + r.\n"
    "exit codes: 0 ok, 2 usage, 3 map unreadable or malformed, 4 a run failed,\n"
    "5 an output file could not be written\n";

/* The options and maps after the study (argv[1], skipped as the table's
 * argv[0]), into b and paths[0..*npaths); -1 to go on, else the exit code
 * (0 after --help). With help set, only --help is written, to help, and 0
 * returned. */
static int parse_args(int argc, char **argv, bench_t *b, const char **paths, int32_t *npaths,
                      FILE *help)
{
    int32_t runs = b->runs, iters = b->iters, jobs = b->jobs;
    int64_t seed_base = (int64_t)b->seed_base;
    int quiet = b->quiet, n = 0, rc;
    imoabc_cli_opt_t opts[] = {
        {IMOABC_CLI_GROUP("options:")},
        {IMOABC_CLI_INT("--runs", "N", NULL, 1, MAX_RUNS, &runs,
                        "runs per algorithm and map")},
        {IMOABC_CLI_INT("--iters", "N", NULL, 1, MAX_HIST - 1, &iters, "iterations per run")},
        {IMOABC_CLI_SEED_NAMED("--seed-base", BENCH_MAX_SEED_BASE, &seed_base,
                               "seed of the first run")},
        {IMOABC_CLI_INT("--jobs", "N", NULL, 1, BENCH_MAX_JOBS, &jobs, "worker processes")},
        {IMOABC_CLI_STRING("--out", "DIR", &b->out, "output directory"), .ilo = 1},
        {IMOABC_CLI_FLAG("--quiet", &quiet, "no progress messages")},
    };
    const imoabc_cli_t cli = {.prog = "imoabc-bench", .synopsis = "STUDY [options] [MAP...]",
                              .about = bench_about, .epilog = bench_epilog,
                              IMOABC_CLI_TABLE(opts), .usage_status = EXIT_USAGE,
                              .args_metavar = "MAP...", .args = paths, .n_args = &n,
                              .max_args = MAX_MAPS};

    if (help != NULL) {
        imoabc_cli_help(&cli, help);
        return 0;
    }
    rc = imoabc_cli_run(&cli, argc - 1, argv + 1);
    b->runs = runs;
    b->iters = iters;
    b->jobs = jobs;
    b->seed_base = (uint64_t)seed_base;
    b->quiet = quiet;
    *npaths = (int32_t)n;
    return rc;
}

/* Load the maps, refuse two of one name, make --out: 0 or the exit code. */
static int prepare(bench_t *b, const char *const *paths, int32_t npaths)
{
    int32_t i;
    int rc = 0;

    for (i = 0; i < npaths; ++i) {
        if (load_map(&b->maps[i], paths[i]) != 0) {
            rc = EXIT_MAP;
            break;
        }
        b->nmaps++;
    }
    for (i = 0; rc == 0 && i < b->nmaps; ++i) {
        /* A map's name is part of its output files (convergence-NAME.md)
         * and labels its rows: two of one name would overwrite each other. */
        int32_t j;
        for (j = 0; j < i; ++j) {
            if (strcmp(b->maps[i].info.name, b->maps[j].info.name) == 0) {
                fprintf(stderr, "imoabc-bench: %s and %s are both named '%s': their outputs "
                                "would overwrite each other (give one a 'name' line)\n",
                        b->maps[j].path, b->maps[i].path, b->maps[i].info.name);
                rc = EXIT_USAGE;
                break;
            }
        }
    }
    if (rc == 0 && mkdir(b->out, 0777) != 0 && errno != EEXIST) {
        fprintf(stderr, "imoabc-bench: cannot create %s: %s\n", b->out, strerror(errno));
        rc = EXIT_OUTPUT;
    }
    if (rc == 0) {
        struct stat sb;
        if (stat(b->out, &sb) != 0 || !S_ISDIR(sb.st_mode)) {
            fprintf(stderr, "imoabc-bench: --out %s is not a directory\n", b->out);
            rc = EXIT_OUTPUT;
        }
    }
    return rc;
}

int main(int argc, char **argv)
{
    static bench_t b;
    static const char *const default_maps[] = {"maps/map1.map", "maps/map2.map",
                                               "maps/map3.map", "maps/map4.map"};
    const char *study;
    const bench_study_t *chosen;
    const char *map_paths[MAX_MAPS];
    int32_t nmaps = 0, i;
    int rc = 0, all = 0;
    double t0 = imoabc_cli_mono_s();

    b.runs = 30;
    b.jobs = 2;
    b.iters = 100;
    b.seed_base = 1;
    b.out = "docs/experiments";
    if (argc < 2) {
        (void)parse_args(argc, argv, &b, map_paths, &nmaps, stderr);
        return EXIT_USAGE;
    }
    study = argv[1];
    if (strcmp(study, "--help") == 0 || strcmp(study, "-h") == 0) {
        return parse_args(argc, argv, &b, map_paths, &nmaps, stdout);
    }
    chosen = find_study(study, &all);
    if (chosen == NULL) {
        fprintf(stderr, "imoabc-bench: unknown study '%s' (try --help)\n", study);
        return EXIT_USAGE;
    }
    rc = parse_args(argc, argv, &b, map_paths, &nmaps, NULL);
    if (rc >= 0) {
        return rc;
    }
    if (nmaps == 0) {
        for (i = 0; i < 4; ++i) {
            map_paths[nmaps++] = default_maps[i];
        }
    }
    rc = prepare(&b, map_paths, nmaps);
    /* One study, or every study from the first on ("all"). */
    for (; rc == 0 && chosen < studies + NSTUDIES; ++chosen) {
        rc = chosen->run(&b);
        if (!all) {
            break;
        }
    }
    for (i = 0; i < b.nmaps; ++i) {
        free(b.maps[i].grid_buf);
    }
    if (rc == 0 && !b.quiet) {
        fprintf(stderr, "imoabc-bench: %s done in %.1f s\n", study, imoabc_cli_mono_s() - t0);
    }
    return rc;
}
