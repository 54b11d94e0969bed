/*
 * apps/bench/results.c - what the studies read from their records (Hv,
 * fields by algorithm and map, means) and the files they write (tables as
 * Markdown and CSV, per-run CSV).
 */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "bench.h"
#include "bench/stats.h"

imoabc_status_t bench_front_hv(const imoabc_objectives_t *pts, int32_t n,
                               imoabc_objectives_t ideal, imoabc_objectives_t nadir, double *hv)
{
    imoabc_objectives_t norm[IMOABC_MAX_ARCHIVE + 4096], scratch[IMOABC_MAX_ARCHIVE + 4096];
    imoabc_objectives_t ref = {1.0, 1.0};
    imoabc_status_t st;

    if (n > (int32_t)(sizeof norm / sizeof norm[0])) {
        return IMOABC_ERR_CAPACITY;
    }
    if (n == 0) {
        *hv = 0.0;
        return IMOABC_OK;
    }
    st = imoabc_normalize(pts, n, ideal, nadir, norm);
    if (st == IMOABC_OK) {
        st = imoabc_hypervolume(norm, n, ref, scratch, hv);
    }
    return st;
}

int32_t bench_collect(const job_t *jobs, const record_t *recs, int32_t njobs, algo_t a,
                      int32_t m, field_t f, double *out)
{
    int32_t i, n = 0;

    for (i = 0; i < njobs && n < MAX_RUNS; ++i) {
        if (jobs[i].algo != a || jobs[i].map != m) {
            continue;
        }
        /* A run that found no path has no knee; its Hv counts as 0. */
        if ((f == F_KNEE_L || f == F_KNEE_S || f == F_SHORTEST) && recs[i].count == 0) {
            continue;
        }
        switch (f) {
        case F_HV:
            out[n] = recs[i].hv;
            break;
        case F_KNEE_L:
            out[n] = recs[i].knee.length;
            break;
        case F_KNEE_S:
            out[n] = recs[i].knee.safety;
            break;
        case F_TIME_MS:
            out[n] = 1000.0 * recs[i].time_s;
            break;
        case F_EVALS:
            out[n] = (double)recs[i].evaluations;
            break;
        case F_SHORTEST: {
            int32_t k;
            out[n] = recs[i].front[0].length;
            for (k = 1; k < recs[i].count; ++k) {
                out[n] = fmin(out[n], recs[i].front[k].length);
            }
            break;
        }
        }
        n++;
    }
    return n;
}

const record_t *bench_find_record(const job_t *jobs, const record_t *recs, int32_t njobs,
                                  algo_t a, int32_t m, int32_t run)
{
    int32_t i;

    for (i = 0; i < njobs; ++i) {
        if (jobs[i].algo == a && jobs[i].map == m && jobs[i].run == run) {
            return &recs[i];
        }
    }
    return NULL;
}

double bench_mean_of(const double *x, int32_t n)
{
    double mu = NAN, sd;
    if (n > 0 && imoabc_bench_mean_sd(x, n, &mu, &sd) != IMOABC_OK) {
        mu = NAN;
    }
    return mu;
}

void bench_fmt_pm(char *buf, size_t len, double mean, double sd, int decimals)
{
    snprintf(buf, len, "%.*f ± %.*f", decimals, mean, decimals, sd);
}

int bench_write_table(const bench_t *b, const imoabc_table_t *t, const char *name,
                      const char *title)
{
    imoabc_status_t st;

    errno = 0;
    st = imoabc_table_write_files(t, b->out, name, title);
    if (st != IMOABC_OK) {
        /* errno tells a failed write from a failed open; the status alone
         * says IO, whose text is about reading. */
        fprintf(stderr, "imoabc-bench: cannot write %s/%s.md or %s/%s.csv: %s\n", b->out, name,
                b->out, name, errno != 0 ? strerror(errno) : imoabc_status_str(st));
        return -1;
    }
    if (!b->quiet) {
        fprintf(stderr, "imoabc-bench: wrote %s/%s.md and .csv\n", b->out, name);
    }
    return 0;
}

/* One CSV row per run: everything else is computed from these, so a reader
 * can redo any table. */
int bench_write_runs_csv(const bench_t *b, const char *name, const job_t *jobs,
                         const record_t *recs, int32_t njobs)
{
    char path[1024];
    FILE *f;
    int32_t i;
    int ok;

    snprintf(path, sizeof path, "%s/%s.csv", b->out, name);
    f = fopen(path, "w");
    if (f == NULL) {
        fprintf(stderr, "imoabc-bench: cannot write %s: %s\n", path, strerror(errno));
        return -1;
    }
    ok = fprintf(f, "map,algorithm,seed,population,limit,k_min,k_max,iterations,evaluations,"
                    "front_size,hv,knee_length,knee_safety,time_ms\n") >= 0;
    for (i = 0; i < njobs && ok; ++i) {
        const job_t *j = &jobs[i];
        const record_t *r = &recs[i];
        ok = fprintf(f, "%s,%s,%llu,%d,%d,%.2f,%.2f,%d,%lld,%d,%.6f,%.4f,%.4f,%.2f\n",
                     b->maps[j->map].info.name, algo_name[j->algo],
                     (unsigned long long)j->seed, (int)j->population, (int)j->limit, j->k_min,
                     j->k_max, (int)r->iterations, (long long)r->evaluations, (int)r->count,
                     r->hv, r->knee.length, r->knee.safety, 1000.0 * r->time_s) >= 0;
    }
    if (fclose(f) != 0 || !ok) {
        fprintf(stderr, "imoabc-bench: cannot write %s\n", path);
        return -1;
    }
    return 0;
}

double bench_mean_sc(const job_t *jobs, const record_t *recs, int32_t njobs, algo_t a,
                     algo_t bb, int32_t m, int32_t runs)
{
    double sum = 0.0;
    int32_t r, n = 0;

    for (r = 0; r < runs; ++r) {
        const record_t *ra = bench_find_record(jobs, recs, njobs, a, m, r);
        const record_t *rb = bench_find_record(jobs, recs, njobs, bb, m, r);
        double sc;
        if (ra == NULL || rb == NULL ||
            imoabc_set_coverage(ra->front, ra->count, rb->front, rb->count, &sc) != IMOABC_OK) {
            return NAN;
        }
        sum += sc;
        n++;
    }
    return n > 0 ? sum / (double)n : NAN;
}
