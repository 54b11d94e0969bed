/*
 * bench-smooth - what smoothing a Pareto set costs next to planning it
 * (make bench-smooth; docs/smoothing.md).
 *
 * For each map and seed 1..--runs: IMO-ABC with the paper's parameters is
 * timed around init + run (as bench-core times it); then every member of the
 * front is smoothed, evaluated on its curve and the set filtered again
 * (imoabc_smooth_set with a fresh segment cache per set, the cache's
 * clearing included), the whole set --repeat times, and the set's time is
 * the median of those. Reported per map and radius: the median over seeds
 * of the planning time, of the set's smoothing time and of their ratio,
 * with the members left after the filter, the samples written and the
 * blends and kept corners per set. Writes a Markdown section to --out (stdout without it).
 *
 *   bench-smooth [--runs N] [--repeat K] [--out FILE] MAP...
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "imoabc/imoabc.h"
#include "imoabc/mapio.h"

#define MAX_RUNS 200
#define MAX_REPEAT 200
#define CAPACITY 100000
#define CACHE_ENTRIES 4096u

static const double radii[] = {10.0, 25.0};
#define RADII ((int)(sizeof radii / sizeof radii[0]))

static imoabc_sample_t g_samples[CAPACITY];
static imoabc_seg_entry_t g_entries[CACHE_ENTRIES];
static imoabc_curve_t g_curves[IMOABC_MAX_ARCHIVE];
static int32_t g_order[IMOABC_MAX_ARCHIVE];
static imoabc_objectives_t g_obj[IMOABC_MAX_ARCHIVE];

static double now_ms(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec * 1e3 + (double)ts.tv_nsec * 1e-6;
}

/* A whole decimal number in [lo, hi], else -1. */
static int parse_int(const char *s, int lo, int hi)
{
    char *end;
    long v = strtol(s, &end, 10);
    return end != s && *end == '\0' && v >= lo && v <= hi ? (int)v : -1;
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

static double median(double *v, int n)
{
    qsort(v, (size_t)n, sizeof *v, cmp_double);
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

/* Smooth res at radius R as the programs do (imoabc_smooth_set: every
 * member smoothed, evaluated on its curve, the set filtered again); the
 * samples, blends and kept corners of all members and the members left are
 * added up. 0 on any error. */
static int smooth_set(const imoabc_grid_t *g, const imoabc_result_t *res, double R,
                      long *samples, long *blends, long *kept, long *left)
{
    imoabc_segcache_t cache;
    imoabc_smooth_config_t cfg;
    imoabc_curve_set_t set;
    int32_t i;

    imoabc_smooth_config_default(&cfg);
    cfg.min_radius = R;
    if (imoabc_segcache_init(&cache, g_entries, CACHE_ENTRIES) != IMOABC_OK ||
        imoabc_curve_set_init(&set, g_curves, g_order, g_obj, IMOABC_MAX_ARCHIVE, g_samples,
                              CAPACITY) != IMOABC_OK ||
        imoabc_smooth_set(g, &cfg, res->paths, res->count, &cache, &set) != IMOABC_OK) {
        return 0;
    }
    for (i = 0; i < set.count; ++i) {
        *blends += g_curves[i].blends;
        *kept += g_curves[i].kept;
    }
    *samples += (long)set.used;
    *left += set.kept;
    return 1;
}

static int bench_map(const char *file, int runs, int repeat, FILE *out)
{
    static imoabc_abc_t pl;
    static double plan_ms[MAX_RUNS], set_ms[RADII][MAX_RUNS], ratio[RADII][MAX_RUNS];
    static double rep[MAX_REPEAT];
    imoabc_map_info_t info;
    imoabc_map_error_t err;
    imoabc_grid_t grid;
    imoabc_abc_config_t cfg;
    long samples[RADII] = {0}, blends[RADII] = {0}, kept[RADII] = {0}, left[RADII] = {0};
    long members = 0;
    unsigned char *gbuf;
    void *pbuf;
    size_t n;
    int s, r, k;

    if (imoabc_map_probe(file, &info, &err) != IMOABC_OK) {
        fprintf(stderr, "bench-smooth: %s: %s\n", file, err.reason);
        return 0;
    }
    n = imoabc_grid_size(info.width, info.height);
    gbuf = malloc(n);
    imoabc_abc_config_default(&cfg);
    cfg.paper = 1; /* docs/smoothing.md smooths the paper's fronts */
    pbuf = malloc(imoabc_abc_size(&cfg));
    if (gbuf == NULL || pbuf == NULL ||
        imoabc_grid_init(&grid, info.width, info.height, info.resolution, info.origin_x,
                         info.origin_y, gbuf, n) != IMOABC_OK ||
        imoabc_map_load(file, &info, &grid, &err) != IMOABC_OK || !info.has_start ||
        !info.has_goal) {
        fprintf(stderr, "bench-smooth: %s: cannot load (or no start and goal)\n", file);
        free(gbuf);
        free(pbuf);
        return 0;
    }
    for (s = 0; s < runs; ++s) {
        imoabc_result_t res;
        double t0;
        cfg.seed = (uint64_t)s + 1;
        cfg.has_nadir = info.has_nadir;
        cfg.nadir = info.nadir;
        t0 = now_ms();
        if (imoabc_abc_init(&pl, &cfg, &grid, info.start, info.goal, pbuf,
                                imoabc_abc_size(&cfg)) != IMOABC_OK ||
            imoabc_abc_run(&pl) != IMOABC_OK) {
            fprintf(stderr, "bench-smooth: %s: planning failed\n", file);
            return 0;
        }
        plan_ms[s] = now_ms() - t0;
        if (imoabc_abc_result(&pl, &res) != IMOABC_OK) {
            return 0;
        }
        members += res.count;
        for (r = 0; r < RADII; ++r) {
            for (k = 0; k < repeat; ++k) {
                long a = 0, b = 0, c = 0, d = 0;
                t0 = now_ms();
                if (!smooth_set(&grid, &res, radii[r], &a, &b, &c, &d)) {
                    fprintf(stderr, "bench-smooth: %s: smoothing failed\n", file);
                    return 0;
                }
                rep[k] = now_ms() - t0;
                if (k == 0) {
                    samples[r] += a;
                    blends[r] += b;
                    kept[r] += c;
                    left[r] += d;
                }
            }
            set_ms[r][s] = median(rep, repeat);
            ratio[r][s] = set_ms[r][s] / plan_ms[s];
        }
    }
    for (r = 0; r < RADII; ++r) {
        double p = median(plan_ms, runs);
        fprintf(out, "| %s | %.0f | %.1f | %.1f | %.2f | %.3f | %.1f %% | %.0f | %.1f | %.1f |\n",
                info.name, radii[r], (double)members / runs, (double)left[r] / runs, p,
                median(set_ms[r], runs), 100.0 * median(ratio[r], runs),
                (double)samples[r] / runs, (double)blends[r] / runs, (double)kept[r] / runs);
    }
    free(gbuf);
    free(pbuf);
    return 1;
}

int main(int argc, char **argv)
{
    int runs = 30, repeat = 21, i, ok = 1;
    const char *outfile = NULL;
    FILE *out = stdout;

    for (i = 1; i < argc && strncmp(argv[i], "--", 2) == 0; i += 2) {
        if (i + 1 >= argc) {
            fprintf(stderr, "bench-smooth: %s needs a value\n", argv[i]);
            return 2;
        }
        if (strcmp(argv[i], "--runs") == 0) {
            runs = parse_int(argv[i + 1], 1, MAX_RUNS);
        } else if (strcmp(argv[i], "--repeat") == 0) {
            repeat = parse_int(argv[i + 1], 1, MAX_REPEAT);
        } else if (strcmp(argv[i], "--out") == 0) {
            outfile = argv[i + 1];
        } else {
            fprintf(stderr, "bench-smooth: unknown option %s\n", argv[i]);
            return 2;
        }
    }
    if (runs < 1 || runs > MAX_RUNS || repeat < 1 || repeat > MAX_REPEAT || i >= argc) {
        fprintf(stderr, "usage: bench-smooth [--runs 1..%d] [--repeat 1..%d] [--out FILE] "
                        "MAP...\n", MAX_RUNS, MAX_REPEAT);
        return 2;
    }
    if (outfile != NULL && (out = fopen(outfile, "w")) == NULL) {
        fprintf(stderr, "bench-smooth: cannot write %s\n", outfile);
        return 1;
    }
    fprintf(out, "## Smoothing (bench-smooth)\n\n");
    fprintf(out, "IMO-ABC, paper parameters, seeds 1..%d; each Pareto set smoothed, evaluated "
                 "on its curves and filtered again (imoabc_smooth_set) %d times (median), "
                 "default smoothing config but R. Medians over seeds; members, left (after "
                 "the filter), samples, blends and kept corners are means per set.\n\n",
            runs, repeat);
    fprintf(out, "| map | R | members | left | plan ms | smooth ms / set | smooth / plan | "
                 "samples / set | blends / set | kept / set |\n");
    fprintf(out, "|---|---|---|---|---|---|---|---|---|---|\n");
    for (; i < argc; ++i) {
        ok = bench_map(argv[i], runs, repeat, out) && ok;
    }
    if (out != stdout) {
        fclose(out);
    }
    return ok ? 0 : 1;
}
