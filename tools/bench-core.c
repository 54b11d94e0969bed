/*
 * bench-core - the core planner's benchmark (make bench-core).
 *
 * 30 seeds on each bundled map with the paper's parameters (Ps 100,
 * 100 iterations), timed around planner init + run only (map loading is
 * not planning), all in one process. The maps take turns run by run (seed
 * 1 on every map, then seed 2, ...), and the whole sweep is repeated
 * --passes times, so a slow spell of a shared machine falls on every map
 * alike rather than on whichever map was running; the median is over all
 * passes. Then Map1 rasterized at 10, 5, 2 and 1 units a cell to show how
 * time grows with resolution, and the time to build the grid of large
 * indoor maps. Writes a Markdown section to --out.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "imoabc/imoabc.h"
#include "imoabc/mapio.h"

#include "../apps/cli.h"

#define MAX_RUNS 200
#define MAX_PASSES 5
#define MAX_MAPS 8
/* The speed target: median wall time per run, each map. */
#define TARGET_MS 20.0

/* Per-run results; times from every pass, the rest from the first (a
 * seed's front is the same in every pass). */
typedef struct {
    double ms[MAX_RUNS * MAX_PASSES];
    double hv[MAX_RUNS], kl[MAX_RUNS], ks[MAX_RUNS], size[MAX_RUNS], evals[MAX_RUNS];
    int n, n_ms;
    size_t workspace;
    int width, height;
} series_t;

/* A loaded map with its planner memory, ready for runs. */
typedef struct {
    const char *path;
    imoabc_map_info_t info;
    imoabc_grid_t grid;
    imoabc_abc_config_t cfg;
    void *gmem, *pmem;
    size_t pbytes;
    series_t *s;
} bench_map_t;

static double now_ms(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec * 1e3 + (double)ts.tv_nsec / 1e6;
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

static double quantile(const double *v, int n, double q)
{
    double s[MAX_RUNS * MAX_PASSES];
    double pos;
    int lo;
    memcpy(s, v, (size_t)n * sizeof *s);
    qsort(s, (size_t)n, sizeof *s, cmp_double);
    pos = q * (n - 1);
    lo = (int)floor(pos);
    if (lo + 1 >= n) {
        return s[n - 1];
    }
    return s[lo] + (pos - lo) * (s[lo + 1] - s[lo]);
}

static void mean_sd(const double *v, int n, double *m, double *sd)
{
    double s = 0.0, q = 0.0;
    int i;
    for (i = 0; i < n; ++i) {
        s += v[i];
    }
    *m = s / n;
    for (i = 0; i < n; ++i) {
        q += (v[i] - *m) * (v[i] - *m);
    }
    *sd = n > 1 ? sqrt(q / (n - 1)) : 0.0;
}

/* Load a map into freshly allocated grid memory. */
static int load(const char *path, imoabc_map_info_t *info, imoabc_grid_t *grid, void **mem)
{
    imoabc_map_error_t err;
    char msg[512];
    size_t n;
    if (imoabc_map_probe(path, info, &err) != IMOABC_OK) {
        imoabc_map_error_format(&err, msg, (int32_t)sizeof msg);
        fprintf(stderr, "bench-core: %s\n", msg);
        return 0;
    }
    n = imoabc_grid_size(info->width, info->height);
    *mem = malloc(n);
    if (*mem == NULL ||
        imoabc_grid_init(grid, info->width, info->height, info->resolution, info->origin_x,
                         info->origin_y, *mem, n) != IMOABC_OK ||
        imoabc_map_load(path, info, grid, &err) != IMOABC_OK) {
        fprintf(stderr, "bench-core: cannot load %s\n", path);
        return 0;
    }
    return 1;
}

static void close_map(bench_map_t *m)
{
    free(m->gmem);
    free(m->pmem);
    m->gmem = NULL;
    m->pmem = NULL;
}

static int open_map(const char *path, bench_map_t *m, series_t *s)
{
    memset(m, 0, sizeof *m);
    m->path = path;
    m->s = s;
    if (!load(path, &m->info, &m->grid, &m->gmem)) {
        close_map(m);
        return 0;
    }
    imoabc_abc_config_default(&m->cfg);
    m->cfg.paper = 1; /* docs/benchmarks.md times the paper's algorithm */
    if (m->info.has_nadir) {
        m->cfg.has_nadir = 1;
        m->cfg.nadir = m->info.nadir;
    }
    m->pbytes = imoabc_abc_size(&m->cfg);
    m->pmem = malloc(m->pbytes);
    if (imoabc_abc_workspace_size(&m->cfg, m->info.width, m->info.height, &s->workspace) !=
            IMOABC_OK ||
        m->pmem == NULL) {
        close_map(m);
        return 0;
    }
    s->width = m->info.width;
    s->height = m->info.height;
    s->n = 0;
    s->n_ms = 0;
    return 1;
}

/* One timed run of seed on map m; pass 0 also keeps the front's numbers. */
static int run_once(bench_map_t *m, int seed, int pass)
{
    imoabc_abc_t pl;
    imoabc_result_t r;
    double t0, t1;
    series_t *s = m->s;

    m->cfg.seed = (uint64_t)seed;
    t0 = now_ms();
    if (imoabc_abc_init(&pl, &m->cfg, &m->grid, m->info.start, m->info.goal, m->pmem,
                        m->pbytes) != IMOABC_OK ||
        imoabc_abc_run(&pl) != IMOABC_OK) {
        fprintf(stderr, "bench-core: %s seed %d failed\n", m->path, seed);
        return 0;
    }
    t1 = now_ms();
    s->ms[s->n_ms++] = t1 - t0;
    if (pass == 0) {
        imoabc_abc_result(&pl, &r);
        s->hv[s->n] = r.hypervolume;
        s->kl[s->n] = r.paths[r.knee].obj.length;
        s->ks[s->n] = r.paths[r.knee].obj.safety;
        s->size[s->n] = r.count;
        s->evals[s->n] = (double)r.evaluations;
        s->n++;
    }
    return 1;
}

/* Seeds 1..runs on every map, the maps taking turns run by run, passes
 * times over. */
static int run_interleaved(bench_map_t *maps, int nmaps, int runs, int passes)
{
    int p, seed, i;

    for (p = 0; p < passes; ++p) {
        for (seed = 1; seed <= runs; ++seed) {
            for (i = 0; i < nmaps; ++i) {
                if (!run_once(&maps[i], seed, p)) {
                    return 0;
                }
            }
        }
    }
    return 1;
}

/* Map1 at another resolution: the same file with its resolution line
 * replaced, written next to the output. */
static int rescaled_copy(const char *src, double res, const char *dst)
{
    FILE *in = fopen(src, "r"), *out = fopen(dst, "w");
    char line[4096];
    int ok = in != NULL && out != NULL;
    while (ok && fgets(line, sizeof line, in) != NULL) {
        if (strncmp(line, "resolution", 10) == 0) {
            fprintf(out, "resolution %g\n", res);
        } else {
            fputs(line, out);
        }
    }
    if (in != NULL) {
        fclose(in);
    }
    if (out != NULL && fclose(out) != 0) {
        ok = 0;
    }
    if (!ok) {
        fprintf(stderr, "bench-core: cannot copy %s to %s (is --work a directory?)\n", src, dst);
    }
    return ok;
}

/* One row of the main table. */
static void map_row(FILE *out, const char *path, const series_t *s)
{
    double hm, hs, lm, ls, sm, ss, am, as, em, es;
    double med = quantile(s->ms, s->n_ms, 0.5);
    char verdict[32];

    mean_sd(s->hv, s->n, &hm, &hs);
    mean_sd(s->kl, s->n, &lm, &ls);
    mean_sd(s->ks, s->n, &sm, &ss);
    mean_sd(s->size, s->n, &am, &as);
    mean_sd(s->evals, s->n, &em, &es);
    if (med <= TARGET_MS) {
        snprintf(verdict, sizeof verdict, "met");
    } else {
        snprintf(verdict, sizeof verdict, "missed (x%.2f)", med / TARGET_MS);
    }
    fprintf(out,
            "| %s | %dx%d | %.1f | %s | %.1f-%.1f | %.1f | %.4f +- %.4f | %.2f +- %.2f | %.2f +- "
            "%.2f | %.1f | %.0f | %zu |\n",
            path, s->width, s->height, med, verdict, quantile(s->ms, s->n_ms, 0.1),
            quantile(s->ms, s->n_ms, 0.9), quantile(s->ms, s->n_ms, 1.0), hm, hs, lm, ls, sm,
            ss, am, em, s->workspace);
    printf("%s: median %.1f ms, Hv %.4f\n", path, med, hm);
}

/* An indoor map of side n cells at 0.05 units a cell: walls every 100
 * cells, two cells thick, with a door in each wall span, and a block of
 * furniture in every room. */
static void indoor_map(imoabc_grid_t *g, int32_t n)
{
    int32_t x, y;

    for (y = 0; y < n; ++y) {
        for (x = 0; x < n; ++x) {
            int32_t wall = (x % 100 < 2 && y % 100 > 30) || (y % 100 < 2 && x % 100 > 30);
            int32_t furniture = x % 100 > 55 && x % 100 < 75 && y % 100 > 60 && y % 100 < 70;
            if (wall || furniture) {
                (void)imoabc_grid_set_cell(g, x, y, 1.0f, 1);
            }
        }
    }
}

/* Building a map's grid: the daemon does it for every new map message,
 * and cannot drive the robot meanwhile. */
static int finalize_study(FILE *out)
{
    static const int32_t sides[3] = {512, 1024, 2048};
    int k, r;

    fprintf(out, "\n### Map loading\n\nBuilding a grid (`imoabc_grid_finalize`: robot cells, "
                 "inflation, near masks, connectivity, the exact distance transform) for a robot "
                 "of radius 4 cells, on synthetic indoor maps at 0.05 units a cell (walls every "
                 "100 cells with doors, a piece of furniture in each room), as the daemon does "
                 "for each new map message; median of 5 builds.\n\n");
    fprintf(out, "| cells | median ms | ns a cell | grid bytes |\n|---|---|---|---|\n");
    for (k = 0; k < 3; ++k) {
        int32_t n = sides[k];
        size_t bytes = imoabc_grid_size(n, n);
        void *mem = malloc(bytes);
        imoabc_grid_t g;
        imoabc_inflation_t inf;
        double ms[5], med;
        if (mem == NULL ||
            imoabc_grid_init(&g, n, n, 0.05, 0.0, 0.0, mem, bytes) != IMOABC_OK) {
            free(mem);
            return 0;
        }
        indoor_map(&g, n);
        imoabc_inflation_default(&inf);
        for (r = 0; r < 5; ++r) {
            double t0 = now_ms();
            if (imoabc_grid_set_robot_radius(&g, 0.2) != IMOABC_OK ||
                imoabc_grid_finalize(&g, &inf) != IMOABC_OK) {
                free(mem);
                return 0;
            }
            ms[r] = now_ms() - t0;
        }
        free(mem);
        med = quantile(ms, 5, 0.5);
        fprintf(out, "| %dx%d | %.1f | %.0f | %zu |\n", (int)n, (int)n, med,
                med * 1e6 / ((double)n * (double)n), bytes);
        printf("finalize %dx%d: median %.1f ms\n", (int)n, (int)n, med);
    }
    return 1;
}

int main(int argc, char **argv)
{
    const char *paths[MAX_MAPS];
    bench_map_t maps[MAX_MAPS];
    series_t *series = calloc(MAX_MAPS, sizeof *series);
    int nmaps = 0, runs = 30, passes = 3, i, ok = 1;
    const char *out_path = NULL, *work = "build";
    FILE *out;
    static const double res[4] = {10.0, 5.0, 2.0, 1.0};

    {
        imoabc_cli_opt_t opts[] = {
            {IMOABC_CLI_GROUP("options:")},
            {IMOABC_CLI_FILE("--out", &out_path, "the Markdown section to write; required")},
            {IMOABC_CLI_INT("--runs", "N", NULL, 1, MAX_RUNS, &runs, "seeds per map")},
            {IMOABC_CLI_INT("--passes", "P", NULL, 1, MAX_PASSES, &passes,
                            "sweeps over the maps")},
            {IMOABC_CLI_STRING("--work", "DIR", &work, "directory for the scratch files"),
             .ilo = 1},
        };
        const imoabc_cli_t cli = {
            .prog = "bench-core",
            .synopsis = "--out FILE [options] MAP...",
            .about = "Times the core planner on the maps (docs/bench/core.md).\n",
            IMOABC_CLI_TABLE(opts),
            .usage_status = 2,
            .args_metavar = "MAP",
            .args = paths,
            .n_args = &nmaps,
            .max_args = MAX_MAPS,
        };
        int code = imoabc_cli_run(&cli, argc, argv);
        if (code < 0 && (out_path == NULL || nmaps == 0)) {
            fprintf(stderr, "bench-core: give --out FILE and at least one MAP (see --help)\n");
            code = 2;
        }
        if (code >= 0 || series == NULL || out_path == NULL) {
            free(series);
            return code >= 0 ? code : 2;
        }
    }
    out = fopen(out_path, "w");
    if (out == NULL) {
        fprintf(stderr, "bench-core: cannot write %s\n", out_path);
        free(series);
        return 9;
    }
    fprintf(out, "## Core planner (IMO-ABC)\n\n");
    fprintf(out,
            "`make bench-core`: %d seeds per map, Ps 100, Lm 15, [Kmin, Kmax] = [0.1, 0.5], "
            "100 iterations, one core, timed around planner init + run (map loading "
            "excluded), all maps in one process. The maps take turns run by run and the sweep "
            "is repeated %d times, so a slow spell of the shared machine falls on every map "
            "alike; times are over all %d runs of a map, the front statistics over its %d "
            "seeds (a seed gives the same front in every pass). Hv is normalised with each "
            "map's frozen nadir (Table 3 of the paper) and the ideal (|ST|, 0).\n\n",
            runs, passes, runs * passes, runs);
    fprintf(out, "The target is a median of at most %.0f ms per run on each map on one core. "
                 "The wall time `imoabc-plan` prints is one sample, not this median: one seed, "
                 "which may be a slow one, in a fresh process, whose first run also pays for "
                 "page faults and cold caches.\n\n",
            TARGET_MS);
    fprintf(out, "| map | cells | median ms | target | p10-p90 ms | max ms | Hv mean +- sd | knee length "
                 "mean +- sd | knee safety mean +- sd | archive mean | evaluations | workspace bytes |\n");
    fprintf(out, "|---|---|---|---|---|---|---|---|---|---|---|---|\n");
    for (i = 0; i < nmaps && ok; ++i) {
        ok = open_map(paths[i], &maps[i], &series[i]);
        if (!ok) {
            nmaps = i;
        }
    }
    ok = ok && run_interleaved(maps, nmaps, runs, passes);
    for (i = 0; i < nmaps; ++i) {
        if (ok) {
            map_row(out, paths[i], &series[i]);
        }
        close_map(&maps[i]);
    }
    if (!ok) {
        fclose(out);
        free(series);
        return 1;
    }
    fflush(out);
    fprintf(out, "\n### Resolution\n\nThe first map rasterized at 10, 5, 2 and 1 units a cell "
                 "(same obstacles, same start and goal, inflation layers in cells as the file "
                 "gives them), %d seeds each, the four resolutions taking turns run by run; "
                 "ratio is the median against the 10-unit median.\n\n",
            runs < 10 ? runs : 10);
    fprintf(out, "| units a cell | cells | median ms | ratio | Hv mean | workspace bytes |\n");
    fprintf(out, "|---|---|---|---|---|---|\n");
    {
        char rpath[4][1024];
        int k, opened = 0;
        for (k = 0; k < 4 && ok; ++k) {
            snprintf(rpath[k], sizeof rpath[k], "%s/bench-res-%g.map", work, res[k]);
            ok = rescaled_copy(paths[0], res[k], rpath[k]) &&
                 open_map(rpath[k], &maps[k], &series[k]);
            opened += ok;
        }
        ok = ok && run_interleaved(maps, 4, runs < 10 ? runs : 10, 1);
        for (k = 0; k < opened; ++k) {
            if (ok) {
                double hm, hs, med = quantile(series[k].ms, series[k].n_ms, 0.5);
                double base = quantile(series[0].ms, series[0].n_ms, 0.5);
                mean_sd(series[k].hv, series[k].n, &hm, &hs);
                fprintf(out, "| %g | %dx%d | %.1f | %.2f | %.4f | %zu |\n", res[k],
                        series[k].width, series[k].height, med, med / base, hm,
                        series[k].workspace);
                printf("resolution %g: median %.1f ms\n", res[k], med);
            }
            close_map(&maps[k]);
        }
    }
    ok = ok && finalize_study(out);
    fprintf(out, "\n");
    free(series);
    if (!ok) {
        fclose(out);
        return 1;
    }
    return fclose(out) == 0 ? 0 : 9;
}
