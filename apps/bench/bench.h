/*
 * apps/bench/bench.h - what the studies of imoabc-bench share: the
 * algorithms, the maps, the jobs (one run each) and their records, and the
 * helpers that run jobs and write tables.
 *
 * main.c reads the command line and runs studies from bench_studies[];
 * each study (ablation.c, compare.c, convergence.c, taguchi.c, nadir.c,
 * improve.c, anytime.c)
 * makes its jobs, runs them with bench_run_all (jobs.c, worker processes)
 * and writes its tables (results.c); the anytime study, which measures
 * wall time, runs its jobs one at a time in the parent instead. Every
 * planner run goes through bench_run_planner, bench_run_traced and
 * bench_boa_front (run_planner.c), the one place that calls a planner.
 *
 * A study returns 0 or one of the exit codes below.
 */
#ifndef IMOABC_APPS_BENCH_H
#define IMOABC_APPS_BENCH_H

#include <stddef.h>
#include <stdint.h>

#include "bench/table.h"
#include "imoabc/imoabc.h"
#include "imoabc/mapio.h"

enum { EXIT_USAGE = 2, EXIT_MAP = 3, EXIT_RUN = 4, EXIT_OUTPUT = 5 };

#define MAX_MAPS 8
#define MAX_RUNS 200
#define BENCH_MAX_JOBS 64      /* worker processes, --jobs */
#define BENCH_MAX_SEED_BASE 1000000000 /* --seed-base */
#define MAX_HIST 1001          /* Hv history entries kept per run (iterations + 1) */
#define MAX_BOA 4096           /* points of a BOA* front */
#define PNG_WIDTH 1000

typedef enum {
    ALG_IMOABC = 0,
    ALG_NH,
    ALG_NV,
    ALG_NG,
    ALG_NSGA2,
    ALG_MOPSO,
    ALG_ONLOOKER, /* IMO-ABC with one improvement switch each (docs/improved.md) */
    ALG_ARCHIVE,
    ALG_VARLEN,
    ALG_IMPROVED, /* IMO-ABC with every improvement switch (the default) */
    ALG_NO_ONLOOKER, /* every switch but one */
    ALG_NO_ARCHIVE,
    ALG_NO_VARLEN,
    ALG_POLISH,    /* the polish alone */
    ALG_NO_POLISH, /* every switch but the polish */
    ALG_GRID_SEEDS,    /* the grid seeds alone */
    ALG_NO_GRID_SEEDS, /* every switch but the grid seeds */
    ALG_COUNT
} algo_t;

extern const char *const algo_name[ALG_COUNT];

typedef struct {
    const char *path;
    imoabc_map_info_t info;
    imoabc_grid_t grid;
    void *grid_buf;
    imoabc_objectives_t ideal, nadir; /* ideal (|ST|, 0); nadir frozen in the file */
} map_t;

typedef struct {
    int32_t runs, jobs, iters, quiet;
    uint64_t seed_base;
    const char *out;
    int32_t nmaps;
    map_t maps[MAX_MAPS];
} bench_t;

/* One run to do. */
typedef struct {
    algo_t algo;
    int32_t map;
    int32_t run;           /* 0-based run index; seed = seed_base + run */
    uint64_t seed;
    int32_t population, limit, iterations; /* population, limit, k: IMO-ABC's; the
                                            * baselines run their defaults */
    double k_min, k_max;
    int64_t eval_budget;   /* > 0: stop once this many evaluations are done */
} job_t;

/* What one run leaves behind, in a shared mapping written by a worker. */
typedef struct {
    int32_t done;          /* 1 when the worker finished this job */
    int32_t status;        /* imoabc_status_t of the run (OK or the failure) */
    double hv;             /* normalised Hv of the final front, map nadir */
    double time_s;         /* init + iterations, wall clock */
    int64_t evaluations;
    int32_t iterations;
    imoabc_objectives_t knee;
    int32_t count;
    imoabc_objectives_t front[IMOABC_MAX_ARCHIVE];
    int32_t hist_count;    /* entries of hist (iterations + 1, or MAX_HIST) */
    double hist[MAX_HIST];
} record_t;

/* The samples of one traced run (bench_run_traced): after init, then one
 * per step of the driver, at most BENCH_TRACE_MAX (an IMO-ABC run of
 * MAX_HIST - 1 iterations takes population + iterations steps). */
#define BENCH_TRACE_MAX 2048
typedef struct {
    int32_t sample_hv;     /* in: 1 to read the archive's Hv at every sample */
    int32_t count;         /* out: samples */
    int64_t evaluations[BENCH_TRACE_MAX];
    double time_s[BENCH_TRACE_MAX]; /* from before init, the sampling's own time
                                     * taken out */
    double hv[BENCH_TRACE_MAX];     /* normalised Hv of the archive, map nadir;
                                     * NaN without sample_hv */
    int32_t stop;          /* imoabc_run_stop_t of the run */
    double last_step_s;    /* the driver's last step (one step and its callback) */
    /* The run's own, while it runs. */
    imoabc_search_t *search;
    double t0, overhead_s;
} bench_trace_t;

/* A study: its name on the command line and its body. */
typedef struct {
    const char *name;
    int (*run)(const bench_t *b);
} bench_study_t;

int bench_study_ablation(const bench_t *b);
int bench_study_compare(const bench_t *b);
int bench_study_convergence(const bench_t *b);
int bench_study_taguchi(const bench_t *b);
int bench_study_nadir(const bench_t *b);
int bench_study_improve(const bench_t *b);
int bench_study_anytime(const bench_t *b);

/* run_planner.c: run job j on map m into rec (front, knee, Hv, history,
 * time); *work / *work_len is the worker's buffer, grown as needed. */
imoabc_status_t bench_run_planner(const map_t *m, const job_t *j, record_t *rec, void **work,
                                  size_t *work_len);
/* As bench_run_planner, every step sampled into *tr (its sample_hv set by
 * the caller); deadline_s > 0: a wall-clock deadline counted from before
 * init, as the daemon counts a request's, applied by the driver. INVAL
 * for a NULL tr or a negative or non-finite deadline. */
imoabc_status_t bench_run_traced(const map_t *m, const job_t *j, double deadline_s,
                                 bench_trace_t *tr, record_t *rec, void **work, size_t *work_len);
/* The BOA* front of a map (exact on the 8-connected cell graph, polylines
 * re-evaluated). Writes up to cap objectives; returns the count or -1. */
int32_t bench_boa_front(const map_t *m, imoabc_objectives_t *out, int32_t cap);
/* The any-angle shortest path of a map (imoabc/anyangle.h) into *st;
 * the library's status. */
imoabc_status_t bench_anyangle(const map_t *m, imoabc_anyangle_stats_t *st);

/* jobs.c */
/* IMO-ABC and the baselines it is compared with, into algs; their count. */
int32_t bench_compared(algo_t *algs);
void bench_job_default(job_t *j, algo_t a, int32_t map, int32_t run, const bench_t *b);
/* Jobs for algorithms algs[0..nalgs) x maps x runs, paper defaults. */
job_t *bench_make_jobs(const bench_t *b, const algo_t *algs, int32_t nalgs, int32_t *njobs);
/* Run every job, results in (*out)[i] for jobs[i]. Returns 0 when all ran. */
int bench_run_all(const bench_t *b, const job_t *jobs, int32_t njobs, record_t **out,
                  const char *what);
void bench_free_records(record_t *recs, int32_t njobs);

/* results.c */
/* F_SHORTEST: the length of the front's shortest member (runs that found
 * no path are left out, as for the knee). */
typedef enum { F_HV, F_KNEE_L, F_KNEE_S, F_TIME_MS, F_EVALS, F_SHORTEST } field_t;

/* Hv of a front against ideal and nadir, reference (1, 1). */
imoabc_status_t bench_front_hv(const imoabc_objectives_t *pts, int32_t n,
                               imoabc_objectives_t ideal, imoabc_objectives_t nadir, double *hv);
/* One field of the records of algorithm a on map m (runs in order); count. */
int32_t bench_collect(const job_t *jobs, const record_t *recs, int32_t njobs, algo_t a,
                      int32_t m, field_t f, double *out);
const record_t *bench_find_record(const job_t *jobs, const record_t *recs, int32_t njobs,
                                  algo_t a, int32_t m, int32_t run);
double bench_mean_of(const double *x, int32_t n);
/* Mean set coverage SC(a, bb) on map m over runs 0..runs-1, paired by
 * seed; NaN when a run is missing. */
double bench_mean_sc(const job_t *jobs, const record_t *recs, int32_t njobs, algo_t a,
                     algo_t bb, int32_t m, int32_t runs);
/* The cell text "mean ± sd". */
void bench_fmt_pm(char *buf, size_t len, double mean, double sd, int decimals);
/* t as --out/name.md and .csv; -1 (reported) when they cannot be written. */
int bench_write_table(const bench_t *b, const imoabc_table_t *t, const char *name,
                      const char *title);
/* Per-run raw results as --out/name.csv; -1 (reported) on failure. */
int bench_write_runs_csv(const bench_t *b, const char *name, const job_t *jobs,
                         const record_t *recs, int32_t njobs);

#endif
