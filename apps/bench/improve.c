/*
 * apps/bench/improve.c - the improvement switches of IMO-ABC (issue 19,
 * docs/improved.md): the paper's IMO-ABC, each switch alone (the polish
 * and the grid seeds included), all switches together, all but one, NSGA-II and MO-PSO,
 * every one at an equal budget of objective evaluations (IMPROVE_EVALS a
 * run): Hv with Wilcoxon rank-sum tests against the paper's IMO-ABC and
 * against all switches, and set coverage of all
 * switches against NSGA-II, MO-PSO and the paper's IMO-ABC.
 *
 * Every algorithm's iteration cap is set where the budget runs out at its
 * own rate of evaluations per iteration, measured by a pilot of the first
 * PILOT_RUNS seeds at --iters iterations (rounded up, so that the budget,
 * not the cap, ends the run; IMO-ABC's K_L schedule is paced by the cap).
 *
 * The length end of every front is measured against its optimum: the exact
 * any-angle shortest path (imoabc/anyangle.h), each run's shortest member
 * as a ratio to it, and BOA*'s shortest (the grid front) beside them.
 *
 * Writes improve-runs.csv, improve-hv.{md,csv}, improve-sc.{md,csv} and
 * improve-length.{md,csv}.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "bench.h"
#include "bench/stats.h"

/* Objective evaluations of every run. */
#define IMPROVE_EVALS 20000
/* Seeds of the pilot that measures each algorithm's evaluations per iteration. */
#define PILOT_RUNS 5

static const algo_t algs[] = {ALG_IMOABC,        ALG_ONLOOKER,   ALG_ARCHIVE,    ALG_VARLEN,
                              ALG_POLISH,        ALG_GRID_SEEDS, ALG_IMPROVED,   ALG_NO_ONLOOKER,
                              ALG_NO_ARCHIVE,    ALG_NO_VARLEN,  ALG_NO_POLISH,  ALG_NO_GRID_SEEDS,
                              ALG_NSGA2,         ALG_MOPSO};
#define NALGS ((int32_t)(sizeof algs / sizeof algs[0]))

/* Iteration caps per algorithm and map, from a pilot at b->iters iterations. */
static int pilot_caps(const bench_t *b, int32_t caps[][MAX_MAPS])
{
    static bench_t pb;
    record_t *recs = NULL;
    int32_t njobs = 0, a, m;
    job_t *jobs;

    pb = *b;
    pb.runs = b->runs < PILOT_RUNS ? b->runs : PILOT_RUNS;
    jobs = bench_make_jobs(&pb, algs, NALGS, &njobs);
    if (jobs == NULL || bench_run_all(&pb, jobs, njobs, &recs, "improve, pilot") != 0) {
        free(jobs);
        return -1;
    }
    for (a = 0; a < NALGS; ++a) {
        for (m = 0; m < b->nmaps; ++m) {
            double x[MAX_RUNS], rate, it;
            int32_t n = bench_collect(jobs, recs, njobs, algs[a], m, F_EVALS, x);
            rate = bench_mean_of(x, n) / (double)b->iters;
            it = rate > 0.0 ? ceil((double)IMPROVE_EVALS / rate) + 1.0 : (double)b->iters;
            it = fmin(it, fmin((double)IMOABC_MAX_ITERATIONS, (double)(MAX_HIST - 1)));
            caps[a][m] = (int32_t)it;
        }
    }
    bench_free_records(recs, njobs);
    free(jobs);
    return 0;
}

/* A p-value in cell: 4 decimals, or two digits with an exponent below 0.001
 * (where 4 decimals would show 0.0000). */
static void p_cell(imoabc_table_t *t, int32_t row, int32_t col, double p)
{
    char cell[IMOABC_TABLE_CELL];

    if (isnan(p)) {
        imoabc_table_text(t, row, col, "n/a");
    } else if (p < 0.001) {
        snprintf(cell, sizeof cell, "%.1e", p);
        imoabc_table_text(t, row, col, cell);
    } else {
        imoabc_table_num(t, row, col, p, 4);
    }
}

/* Two-sided rank-sum p of algorithm x against y on map m; NaN on failure. */
static double hv_p(const job_t *jobs, const record_t *recs, int32_t njobs, algo_t x, algo_t y,
                   int32_t m)
{
    double u[MAX_RUNS], v[MAX_RUNS];
    imoabc_ranksum_t w;
    int32_t nu = bench_collect(jobs, recs, njobs, x, m, F_HV, u);
    int32_t nv = bench_collect(jobs, recs, njobs, y, m, F_HV, v);

    if (x == y || imoabc_bench_ranksum(u, nu, v, nv, &w) != IMOABC_OK) {
        return NAN;
    }
    return w.p_two_sided;
}

static int hv_table(const bench_t *b, const job_t *jobs, const record_t *recs, int32_t njobs)
{
    static imoabc_table_t t;
    static const field_t fs[4] = {F_HV, F_EVALS, F_TIME_MS, F_KNEE_L};
    char cell[IMOABC_TABLE_CELL], title[200];
    double x[MAX_RUNS];
    int32_t m, a, row;

    imoabc_table_init(&t, 9);
    imoabc_table_head(&t, 0, "Map", IMOABC_ALIGN_LEFT);
    imoabc_table_head(&t, 1, "Algorithm", IMOABC_ALIGN_LEFT);
    imoabc_table_head(&t, 2, "Hv", IMOABC_ALIGN_RIGHT);
    imoabc_table_head(&t, 3, "Evaluations", IMOABC_ALIGN_RIGHT);
    imoabc_table_head(&t, 4, "Time (ms)", IMOABC_ALIGN_RIGHT);
    imoabc_table_head(&t, 5, "Front size", IMOABC_ALIGN_RIGHT);
    imoabc_table_head(&t, 6, "Hv - paper's", IMOABC_ALIGN_RIGHT);
    imoabc_table_head(&t, 7, "p vs paper's IMO-ABC", IMOABC_ALIGN_RIGHT);
    imoabc_table_head(&t, 8, "p vs IMO-ABC+all", IMOABC_ALIGN_RIGHT);
    for (m = 0; m < b->nmaps; ++m) {
        int32_t np = bench_collect(jobs, recs, njobs, ALG_IMOABC, m, F_HV, x);
        double paper = bench_mean_of(x, np);
        for (a = 0; a < NALGS; ++a) {
            double mu[4], sd[4], fsz = 0.0;
            int32_t k, i, n = 0, ok = 1;
            for (k = 0; k < 4 && ok; ++k) {
                int32_t nk = bench_collect(jobs, recs, njobs, algs[a], m, fs[k], x);
                ok = nk > 0 && imoabc_bench_mean_sd(x, nk, &mu[k], &sd[k]) == IMOABC_OK;
            }
            if (!ok) {
                return EXIT_RUN;
            }
            for (i = 0; i < njobs; ++i) {
                if (jobs[i].algo == algs[a] && jobs[i].map == m) {
                    fsz += recs[i].count;
                    n++;
                }
            }
            imoabc_table_add_row(&t, &row);
            imoabc_table_text(&t, row, 0, b->maps[m].info.name);
            imoabc_table_text(&t, row, 1, algo_name[algs[a]]);
            bench_fmt_pm(cell, sizeof cell, mu[0], sd[0], 4);
            imoabc_table_text(&t, row, 2, cell);
            imoabc_table_num(&t, row, 3, mu[1], 0);
            imoabc_table_num(&t, row, 4, mu[2], 1);
            imoabc_table_num(&t, row, 5, n > 0 ? fsz / n : NAN, 1);
            imoabc_table_num(&t, row, 6, mu[0] - paper, 4);
            p_cell(&t, row, 7, hv_p(jobs, recs, njobs, algs[a], ALG_IMOABC, m));
            p_cell(&t, row, 8, hv_p(jobs, recs, njobs, algs[a], ALG_IMPROVED, m));
        }
    }
    snprintf(title, sizeof title,
             "Hv of the improvement switches at %d evaluations a run, %d runs (two-sided "
             "rank-sum p)",
             IMPROVE_EVALS, (int)b->runs);
    return bench_write_table(b, &t, "improve-hv", title) == 0 ? 0 : EXIT_OUTPUT;
}

static int sc_table(const bench_t *b, const job_t *jobs, const record_t *recs, int32_t njobs)
{
    static const algo_t other[3] = {ALG_NSGA2, ALG_MOPSO, ALG_IMOABC};
    static const char *const oname[3] = {"NSGA-II", "MO-PSO", "paper"};
    static imoabc_table_t t;
    char cell[IMOABC_TABLE_CELL], title[200];
    int32_t m, o, row;

    imoabc_table_init(&t, 7);
    imoabc_table_head(&t, 0, "Map", IMOABC_ALIGN_LEFT);
    for (o = 0; o < 3; ++o) {
        snprintf(cell, sizeof cell, "SC(all, %s)", oname[o]);
        imoabc_table_head(&t, 1 + 2 * o, cell, IMOABC_ALIGN_RIGHT);
        snprintf(cell, sizeof cell, "SC(%s, all)", oname[o]);
        imoabc_table_head(&t, 2 + 2 * o, cell, IMOABC_ALIGN_RIGHT);
    }
    for (m = 0; m < b->nmaps; ++m) {
        imoabc_table_add_row(&t, &row);
        imoabc_table_text(&t, row, 0, b->maps[m].info.name);
        for (o = 0; o < 3; ++o) {
            imoabc_table_num(&t, row, 1 + 2 * o,
                             bench_mean_sc(jobs, recs, njobs, ALG_IMPROVED, other[o], m, b->runs),
                             4);
            imoabc_table_num(&t, row, 2 + 2 * o,
                             bench_mean_sc(jobs, recs, njobs, other[o], ALG_IMPROVED, m, b->runs),
                             4);
        }
    }
    snprintf(title, sizeof title,
             "Set coverage of IMO-ABC+all (all) at %d evaluations a run, runs paired by seed",
             IMPROVE_EVALS);
    return bench_write_table(b, &t, "improve-sc", title) == 0 ? 0 : EXIT_OUTPUT;
}

/* One row of the length table: what, mean shortest, ratio mean, min and
 * max (a min below 1 would say the reference is wrong). */
static void length_row(imoabc_table_t *t, const char *map, const char *what, const double *x,
                       int32_t n, double opt, int32_t runs)
{
    char cell[IMOABC_TABLE_CELL];
    double sum = 0.0, mx = 0.0, mn = INFINITY;
    int32_t i, row;

    for (i = 0; i < n; ++i) {
        sum += x[i];
        mx = fmax(mx, x[i]);
        mn = fmin(mn, x[i]);
    }
    imoabc_table_add_row(t, &row);
    imoabc_table_text(t, row, 0, map);
    imoabc_table_text(t, row, 1, what);
    imoabc_table_num(t, row, 2, n > 0 ? sum / n : NAN, 2);
    imoabc_table_num(t, row, 3, n > 0 && opt > 0.0 ? sum / n / opt : NAN, 4);
    imoabc_table_num(t, row, 4, n > 0 && opt > 0.0 ? mn / opt : NAN, 4);
    imoabc_table_num(t, row, 5, n > 0 && opt > 0.0 ? mx / opt : NAN, 4);
    snprintf(cell, sizeof cell, "%d / %d", (int)n, (int)runs);
    imoabc_table_text(t, row, 6, cell);
}

/* The length end of the fronts against the any-angle optimum. */
static int length_table(const bench_t *b, const job_t *jobs, const record_t *recs, int32_t njobs)
{
    static imoabc_table_t t;
    static imoabc_objectives_t boa[MAX_BOA];
    char title[240], what[80];
    double x[MAX_RUNS];
    int32_t m, a, i;

    imoabc_table_init(&t, 7);
    imoabc_table_head(&t, 0, "Map", IMOABC_ALIGN_LEFT);
    imoabc_table_head(&t, 1, "Algorithm", IMOABC_ALIGN_LEFT);
    imoabc_table_head(&t, 2, "Shortest (mean)", IMOABC_ALIGN_RIGHT);
    imoabc_table_head(&t, 3, "/ optimum, mean", IMOABC_ALIGN_RIGHT);
    imoabc_table_head(&t, 4, "/ optimum, min", IMOABC_ALIGN_RIGHT);
    imoabc_table_head(&t, 5, "/ optimum, max", IMOABC_ALIGN_RIGHT);
    imoabc_table_head(&t, 6, "Runs with a path", IMOABC_ALIGN_RIGHT);
    for (m = 0; m < b->nmaps; ++m) {
        imoabc_anyangle_stats_t st;
        const char *name = b->maps[m].info.name;
        int32_t nb;
        double opt = NAN;

        if (bench_anyangle(&b->maps[m], &st) == IMOABC_OK) {
            opt = st.length;
        }
        /* An upper bound only (a fractional robot radius): say so. */
        snprintf(what, sizeof what, "any-angle optimum%s",
                 isnan(opt) ? " (none)" : st.exact ? "" : " (upper bound)");
        length_row(&t, name, what, &opt, isnan(opt) ? 0 : 1, opt, 1);
        nb = bench_boa_front(&b->maps[m], boa, MAX_BOA);
        for (i = 1; i < nb; ++i) {
            boa[0].length = fmin(boa[0].length, boa[i].length);
        }
        length_row(&t, name, "BOA* (grid front)", &boa[0].length, nb > 0 ? 1 : 0, opt, 1);
        for (a = 0; a < NALGS; ++a) {
            int32_t n = bench_collect(jobs, recs, njobs, algs[a], m, F_SHORTEST, x);
            length_row(&t, name, algo_name[algs[a]], x, n, opt, b->runs);
        }
    }
    snprintf(title, sizeof title,
             "Shortest member of each front against the any-angle optimum at %d evaluations "
             "a run, %d runs (ratios over the runs that found a path)",
             IMPROVE_EVALS, (int)b->runs);
    return bench_write_table(b, &t, "improve-length", title) == 0 ? 0 : EXIT_OUTPUT;
}

int bench_study_improve(const bench_t *b)
{
    static int32_t caps[NALGS][MAX_MAPS];
    record_t *recs = NULL;
    int32_t njobs = 0, i, a;
    job_t *jobs;
    int rc;

    if (pilot_caps(b, caps) != 0) {
        return EXIT_RUN;
    }
    jobs = bench_make_jobs(b, algs, NALGS, &njobs);
    if (jobs == NULL) {
        return EXIT_RUN;
    }
    for (i = 0; i < njobs; ++i) {
        a = 0;
        while (a + 1 < NALGS && algs[a] != jobs[i].algo) {
            ++a;
        }
        jobs[i].eval_budget = IMPROVE_EVALS;
        jobs[i].iterations = caps[a][jobs[i].map];
    }
    if (bench_run_all(b, jobs, njobs, &recs, "improve, equal evaluations") != 0) {
        free(jobs);
        return EXIT_RUN;
    }
    rc = bench_write_runs_csv(b, "improve-runs", jobs, recs, njobs) == 0 ? 0 : EXIT_OUTPUT;
    if (rc == 0) {
        rc = hv_table(b, jobs, recs, njobs);
    }
    if (rc == 0) {
        rc = sc_table(b, jobs, recs, njobs);
    }
    if (rc == 0) {
        rc = length_table(b, jobs, recs, njobs);
    }
    bench_free_records(recs, njobs);
    free(jobs);
    return rc;
}
