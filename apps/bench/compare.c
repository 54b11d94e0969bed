/*
 * apps/bench/compare.c - IMO-ABC against NSGA-II and MO-PSO (Tables 9-10):
 * knee mean and sd, running time, Hv, set coverage both ways; once at
 * equal iterations (the paper's protocol), once at equal objective
 * evaluations (each baseline may spend IMO-ABC's mean per map).
 *
 * Writes compare-runs-{iterations,evaluations}.csv,
 * compare-{knee,sc}-{iterations,evaluations}.{md,csv} and
 * compare-front-{iterations,evaluations}-MAP.png.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "bench.h"
#include "bench/stats.h"
#include "imoabc/render.h"

static int compare_tables(const bench_t *b, const job_t *jobs, const record_t *recs,
                          int32_t njobs, const algo_t *algs, int32_t nalgs, const char *tag,
                          const char *protocol)
{
    static imoabc_table_t t;
    char name[96], title[200], cell[IMOABC_TABLE_CELL];
    double x[MAX_RUNS];
    int32_t m, a, row, n;
    int rc = 0;

    imoabc_table_init(&t, 10);
    imoabc_table_head(&t, 0, "Map", IMOABC_ALIGN_LEFT);
    imoabc_table_head(&t, 1, "Algorithm", IMOABC_ALIGN_LEFT);
    imoabc_table_head(&t, 2, "Knee length", IMOABC_ALIGN_RIGHT);
    imoabc_table_head(&t, 3, "Knee safety", IMOABC_ALIGN_RIGHT);
    imoabc_table_head(&t, 4, "Time (ms)", IMOABC_ALIGN_RIGHT);
    imoabc_table_head(&t, 5, "Hv", IMOABC_ALIGN_RIGHT);
    imoabc_table_head(&t, 6, "Evaluations", IMOABC_ALIGN_RIGHT);
    imoabc_table_head(&t, 7, "Front size", IMOABC_ALIGN_RIGHT);
    imoabc_table_head(&t, 8, "Hv p vs IMO-ABC", IMOABC_ALIGN_RIGHT);
    imoabc_table_head(&t, 9, "Runs without a path", IMOABC_ALIGN_RIGHT);
    for (m = 0; m < b->nmaps; ++m) {
        for (a = 0; a < nalgs; ++a) {
            static const field_t fs[5] = {F_KNEE_L, F_KNEE_S, F_TIME_MS, F_HV, F_EVALS};
            static const int dec[5] = {2, 2, 1, 4, 0};
            int32_t k, i, empty = 0;
            double fsz = 0.0;
            imoabc_table_add_row(&t, &row);
            imoabc_table_text(&t, row, 0, b->maps[m].info.name);
            imoabc_table_text(&t, row, 1, algo_name[algs[a]]);
            for (k = 0; k < 5; ++k) {
                double mu, sd;
                n = bench_collect(jobs, recs, njobs, algs[a], m, fs[k], x);
                if (n < 1 || imoabc_bench_mean_sd(x, n, &mu, &sd) != IMOABC_OK) {
                    imoabc_table_text(&t, row, 2 + k, "n/a");
                    continue;
                }
                if (fs[k] == F_EVALS) {
                    imoabc_table_num(&t, row, 2 + k, mu, 0);
                } else {
                    bench_fmt_pm(cell, sizeof cell, mu, sd, dec[k]);
                    imoabc_table_text(&t, row, 2 + k, cell);
                }
            }
            for (i = 0, n = 0; i < njobs; ++i) {
                if (jobs[i].algo == algs[a] && jobs[i].map == m) {
                    fsz += recs[i].count;
                    empty += recs[i].count == 0;
                    n++;
                }
            }
            imoabc_table_num(&t, row, 7, n > 0 ? fsz / n : NAN, 1);
            imoabc_table_num(&t, row, 9, empty, 0);
            /* Rank-sum test of this algorithm's Hv against IMO-ABC's. */
            if (algs[a] != ALG_IMOABC) {
                double y[MAX_RUNS];
                imoabc_ranksum_t w;
                int32_t nx = bench_collect(jobs, recs, njobs, ALG_IMOABC, m, F_HV, x);
                int32_t ny = bench_collect(jobs, recs, njobs, algs[a], m, F_HV, y);
                if (imoabc_bench_ranksum(x, nx, y, ny, &w) == IMOABC_OK) {
                    imoabc_table_num(&t, row, 8, w.p_two_sided, 4);
                }
            }
        }
    }
    snprintf(name, sizeof name, "compare-knee-%s", tag);
    snprintf(title, sizeof title, "Knee point, time and Hv (Table 9), %s, %d runs", protocol,
             (int)b->runs);
    if (bench_write_table(b, &t, name, title) != 0) {
        return EXIT_OUTPUT;
    }

    /* Set coverage (Table 10): IMO-ABC against each baseline, both ways. */
    imoabc_table_init(&t, 1 + 2 * (nalgs - 1));
    imoabc_table_head(&t, 0, "Map", IMOABC_ALIGN_LEFT);
    for (a = 1; a < nalgs; ++a) {
        snprintf(cell, sizeof cell, "SC(IMO-ABC, %s)", algo_name[algs[a]]);
        imoabc_table_head(&t, 2 * a - 1, cell, IMOABC_ALIGN_RIGHT);
        snprintf(cell, sizeof cell, "SC(%s, IMO-ABC)", algo_name[algs[a]]);
        imoabc_table_head(&t, 2 * a, cell, IMOABC_ALIGN_RIGHT);
    }
    {
        double sum[2 * ALG_COUNT];
        memset(sum, 0, sizeof sum);
        for (m = 0; m < b->nmaps; ++m) {
            imoabc_table_add_row(&t, &row);
            imoabc_table_text(&t, row, 0, b->maps[m].info.name);
            for (a = 1; a < nalgs; ++a) {
                double s1 = bench_mean_sc(jobs, recs, njobs, ALG_IMOABC, algs[a], m, b->runs);
                double s2 = bench_mean_sc(jobs, recs, njobs, algs[a], ALG_IMOABC, m, b->runs);
                imoabc_table_num(&t, row, 2 * a - 1, s1, 4);
                imoabc_table_num(&t, row, 2 * a, s2, 4);
                sum[2 * a - 1] += s1;
                sum[2 * a] += s2;
            }
        }
        imoabc_table_add_row(&t, &row);
        imoabc_table_text(&t, row, 0, "Average");
        for (a = 1; a < 2 * nalgs - 1; ++a) {
            imoabc_table_num(&t, row, a, sum[a] / (double)b->nmaps, 4);
        }
    }
    snprintf(name, sizeof name, "compare-sc-%s", tag);
    snprintf(title, sizeof title, "Set coverage (Table 10), %s, runs paired by seed", protocol);
    if (bench_write_table(b, &t, name, title) != 0) {
        rc = EXIT_OUTPUT;
    }
    return rc;
}

/* Front plot per map: seed-base run of each algorithm, ideal and nadir. */
static int compare_plots(const bench_t *b, const job_t *jobs, const record_t *recs,
                         int32_t njobs, const algo_t *algs, int32_t nalgs, const char *tag)
{
    int32_t m, a;

    for (m = 0; m < b->nmaps; ++m) {
        imoabc_front_series_t s[ALG_COUNT];
        char path[1024], title[128], msg[IMOABC_ERROR_TEXT_MAX];
        imoabc_error_t err;
        int32_t n = 0;
        imoabc_status_t st;
        for (a = 0; a < nalgs; ++a) {
            const record_t *r = bench_find_record(jobs, recs, njobs, algs[a], m, 0);
            int32_t k = -1;
            if (r == NULL || r->count < 1) {
                continue;
            }
            if (imoabc_knee(r->front, r->count, b->maps[m].ideal, b->maps[m].nadir, &k) !=
                IMOABC_OK) {
                k = -1;
            }
            s[n].name = algo_name[algs[a]];
            s[n].pts = r->front;
            s[n].count = r->count;
            s[n].knee = k;
            n++;
        }
        if (n == 0) {
            continue;
        }
        snprintf(path, sizeof path, "%s/compare-front-%s-%s.png", b->out, tag,
                 b->maps[m].info.name);
        snprintf(title, sizeof title, "%s: final fronts, seed %llu", b->maps[m].info.name,
                 (unsigned long long)b->seed_base);
        st = imoabc_render_front_png(path, s, n, &b->maps[m].ideal, &b->maps[m].nadir, title,
                                     imoabc_map_unit_name(b->maps[m].info.format), PNG_WIDTH,
                                     &err);
        if (st != IMOABC_OK) {
            fprintf(stderr, "imoabc-bench: %s: %s\n", path,
                    imoabc_error_format(&err, msg, sizeof msg));
            return EXIT_OUTPUT;
        }
    }
    return 0;
}

int bench_study_compare(const bench_t *b)
{
    algo_t algs[ALG_COUNT];
    int32_t nalgs = bench_compared(algs), njobs = 0, i, m;
    job_t *jobs = bench_make_jobs(b, algs, nalgs, &njobs);
    record_t *recs = NULL, *recs2 = NULL;
    int64_t budget[MAX_MAPS];
    int rc;

    if (jobs == NULL || bench_run_all(b, jobs, njobs, &recs, "compare, equal iterations") != 0) {
        free(jobs);
        return EXIT_RUN;
    }
    rc = bench_write_runs_csv(b, "compare-runs-iterations", jobs, recs, njobs) == 0 ? 0 : EXIT_OUTPUT;
    if (rc == 0) {
        rc = compare_tables(b, jobs, recs, njobs, algs, nalgs, "iterations",
                            "equal iterations (the paper's protocol)");
    }
    if (rc == 0) {
        rc = compare_plots(b, jobs, recs, njobs, algs, nalgs, "iterations");
    }
    /* Equal evaluations: each baseline run may spend as many objective
     * evaluations as IMO-ABC spent on average on that map; IMO-ABC's own
     * runs are the same as above. */
    for (m = 0; m < b->nmaps; ++m) {
        double x[MAX_RUNS];
        int32_t n = bench_collect(jobs, recs, njobs, ALG_IMOABC, m, F_EVALS, x);
        budget[m] = (int64_t)llround(bench_mean_of(x, n));
    }
    if (rc == 0) {
        job_t *j2 = malloc((size_t)njobs * sizeof *j2);
        if (j2 == NULL) {
            rc = EXIT_RUN;
        } else {
            memcpy(j2, jobs, (size_t)njobs * sizeof *j2);
            for (i = 0; i < njobs; ++i) {
                if (j2[i].algo != ALG_IMOABC) {
                    /* Iteration cap: where the budget runs out at this
                     * algorithm's own rate of evaluations per iteration,
                     * measured on the equal-iteration runs (rounded up, so
                     * the budget, not the cap, ends the run). */
                    double x[MAX_RUNS], rate;
                    int32_t n = bench_collect(jobs, recs, njobs, j2[i].algo, j2[i].map, F_EVALS, x);
                    rate = bench_mean_of(x, n) / (double)b->iters;
                    j2[i].eval_budget = budget[j2[i].map];
                    j2[i].iterations = b->iters;
                    if (rate > 0.0) {
                        double it = ceil((double)budget[j2[i].map] / rate) + 1.0;
                        j2[i].iterations = it > (double)IMOABC_MAX_ITERATIONS
                                               ? IMOABC_MAX_ITERATIONS
                                               : (int32_t)it;
                    }
                }
            }
            if (bench_run_all(b, j2, njobs, &recs2, "compare, equal evaluations") != 0) {
                rc = EXIT_RUN;
            }
            if (rc == 0) {
                rc = bench_write_runs_csv(b, "compare-runs-evaluations", j2, recs2, njobs) == 0
                         ? 0
                         : EXIT_OUTPUT;
            }
            if (rc == 0) {
                rc = compare_tables(b, j2, recs2, njobs, algs, nalgs, "evaluations",
                                    "equal objective evaluations (IMO-ABC's mean per map)");
            }
            if (rc == 0) {
                rc = compare_plots(b, j2, recs2, njobs, algs, nalgs, "evaluations");
            }
            bench_free_records(recs2, njobs);
            free(j2);
        }
    }
    bench_free_records(recs, njobs);
    free(jobs);
    return rc;
}
