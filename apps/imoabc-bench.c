/*
 * imoabc-bench - the experiments of Yu et al. 2023 (section 4) on our maps.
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
#define _DEFAULT_SOURCE /* MAP_ANONYMOUS */
#include <errno.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <signal.h>
#include <sys/mman.h>
#if defined(__linux__)
#include <sys/prctl.h>
#endif
#include <sys/stat.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "bench/stats.h"
#include "bench/table.h"
#include "imoabc/boa.h"
#include "imoabc/imoabc.h"
#include "imoabc/mapio.h"
#include "imoabc/mopso.h"
#include "imoabc/nsga2.h"
#include "imoabc/render.h"

enum { EXIT_USAGE = 2, EXIT_MAP = 3, EXIT_RUN = 4, EXIT_OUTPUT = 5 };

#define MAX_MAPS 8
#define MAX_RUNS 200
#define MAX_HIST 1001          /* Hv history entries kept per run (iterations + 1) */
#define PNG_WIDTH 1000

/* ---------------------------------------------------------------- setup */

typedef enum {
    ALG_IMOABC = 0,
    ALG_NH,
    ALG_NV,
    ALG_NG,
    ALG_NSGA2,
    ALG_MOPSO,
    ALG_COUNT
} algo_t;

static const char *const algo_name[ALG_COUNT] = {"IMO-ABC",    "IMO-ABC-NH", "IMO-ABC-NV",
                                                 "IMO-ABC-NG", "NSGA-II",    "MO-PSO"};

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
    int32_t population, limit, iterations;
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

static double now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static void job_default(job_t *j, algo_t a, int32_t map, int32_t run, const bench_t *b)
{
    memset(j, 0, sizeof *j);
    j->algo = a;
    j->map = map;
    j->run = run;
    j->seed = b->seed_base + (uint64_t)run;
    j->population = 100;
    j->limit = 15;
    j->k_min = 0.1;
    j->k_max = 0.5;
    j->iterations = b->iters;
}

/* Hv of a front against the map's ideal and frozen nadir, reference (1, 1). */
static imoabc_status_t front_hv(const imoabc_objectives_t *pts, int32_t n,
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

/* Fill rec from a finished planner-shaped result. */
static imoabc_status_t record_result(const map_t *m, const imoabc_result_t *res, record_t *rec)
{
    int32_t i;
    imoabc_status_t st;

    if (res->count > IMOABC_MAX_ARCHIVE) {
        return IMOABC_ERR_CAPACITY;
    }
    rec->count = res->count;
    for (i = 0; i < res->count; ++i) {
        rec->front[i] = res->paths[i].obj;
    }
    rec->iterations = res->iterations;
    rec->evaluations = res->evaluations;
    rec->knee.length = NAN;
    rec->knee.safety = NAN;
    if (res->count > 0) {
        int32_t k;
        /* Recomputed from the front, against the map's nadir, so every
         * algorithm's knee is chosen by the same rule. */
        st = imoabc_knee(rec->front, rec->count, m->ideal, m->nadir, &k);
        if (st != IMOABC_OK) {
            return st;
        }
        rec->knee = rec->front[k];
    }
    st = front_hv(rec->front, rec->count, m->ideal, m->nadir, &rec->hv);
    if (st != IMOABC_OK) {
        return st;
    }
    rec->hist_count = 0;
    if (res->hv_history != NULL) {
        int32_t n = res->iterations + 1;
        rec->hist_count = n < MAX_HIST ? n : MAX_HIST;
        for (i = 0; i < rec->hist_count; ++i) {
            rec->hist[i] = res->hv_history[i];
        }
    }
    return IMOABC_OK;
}

/* Grow *buf to at least n bytes. */
static int ensure(void **buf, size_t *len, size_t n)
{
    void *p;

    if (n <= *len) {
        return 0;
    }
    p = realloc(*buf, n);
    if (p == NULL) {
        return -1;
    }
    *buf = p;
    *len = n;
    return 0;
}

/* One worker runs one job at a time: one state of whichever algorithm.
 * Large, so static (one per worker process). */
typedef union {
    imoabc_t abc;
    imoabc_nsga2_t nsga2;
    imoabc_mopso_t mopso;
} state_t;

typedef union {
    imoabc_config_t abc;
    imoabc_nsga2_config_t nsga2;
    imoabc_mopso_config_t mopso;
} config_t;

/* Which of the unions' members algorithm a uses. */
typedef enum { KIND_ABC, KIND_NSGA2, KIND_MOPSO } kind_t;

static kind_t kind_of(algo_t a)
{
    return a == ALG_NSGA2 ? KIND_NSGA2 : a == ALG_MOPSO ? KIND_MOPSO : KIND_ABC;
}

/* The configuration of job j on map m; the step cap (one step per initial
 * solution, then one per iteration) into *cap. */
static void configure(kind_t k, const map_t *m, const job_t *j, config_t *c, int32_t *cap)
{
    switch (k) {
    case KIND_ABC:
        imoabc_config_default(&c->abc);
        c->abc.population = j->population;
        c->abc.limit = j->limit;
        c->abc.k_min = j->k_min;
        c->abc.k_max = j->k_max;
        c->abc.max_iterations = j->iterations;
        c->abc.seed = j->seed;
        c->abc.ablation = j->algo == ALG_NH   ? IMOABC_ABLATE_NH
                          : j->algo == ALG_NV ? IMOABC_ABLATE_NV
                          : j->algo == ALG_NG ? IMOABC_ABLATE_NG
                                              : 0u;
        c->abc.has_nadir = 1;
        c->abc.nadir = m->nadir;
        *cap = c->abc.population + c->abc.max_iterations + 2;
        break;
    case KIND_NSGA2:
        imoabc_nsga2_config_default(&c->nsga2);
        c->nsga2.seed = j->seed;
        c->nsga2.max_iterations = j->iterations;
        c->nsga2.has_nadir = 1;
        c->nsga2.nadir = m->nadir;
        *cap = c->nsga2.population + c->nsga2.max_iterations + 2;
        break;
    case KIND_MOPSO:
        imoabc_mopso_config_default(&c->mopso);
        c->mopso.seed = j->seed;
        c->mopso.max_iterations = j->iterations;
        c->mopso.has_nadir = 1;
        c->mopso.nadir = m->nadir;
        *cap = c->mopso.population + c->mopso.max_iterations + 2;
        break;
    }
}

static size_t state_size(kind_t k, const config_t *c)
{
    switch (k) {
    case KIND_NSGA2:
        return imoabc_nsga2_size(&c->nsga2);
    case KIND_MOPSO:
        return imoabc_mopso_size(&c->mopso);
    default:
        return imoabc_planner_size(&c->abc);
    }
}

static imoabc_status_t state_init(kind_t k, state_t *s, const config_t *c, const map_t *m,
                                  void *buf, size_t n)
{
    const imoabc_grid_t *g = &m->grid;
    imoabc_point_t start = m->info.start, goal = m->info.goal;

    switch (k) {
    case KIND_NSGA2:
        return imoabc_nsga2_init(&s->nsga2, &c->nsga2, g, start, goal, buf, n);
    case KIND_MOPSO:
        return imoabc_mopso_init(&s->mopso, &c->mopso, g, start, goal, buf, n);
    default:
        return imoabc_planner_init(&s->abc, &c->abc, g, start, goal, buf, n);
    }
}

static imoabc_status_t state_step(kind_t k, state_t *s)
{
    switch (k) {
    case KIND_NSGA2:
        return imoabc_nsga2_step(&s->nsga2);
    case KIND_MOPSO:
        return imoabc_mopso_step(&s->mopso);
    default:
        return imoabc_planner_step(&s->abc);
    }
}

static imoabc_status_t state_result(kind_t k, state_t *s, imoabc_result_t *res)
{
    switch (k) {
    case KIND_NSGA2:
        return imoabc_nsga2_result(&s->nsga2, res);
    case KIND_MOPSO:
        return imoabc_mopso_result(&s->mopso, res);
    default:
        return imoabc_planner_result(&s->abc, res);
    }
}

/* Every algorithm is driven alike: init, then steps until the planner is
 * done (or the step cap). With an evaluation budget the run stops at the
 * first step that reaches it; the caller sets the iteration cap to where
 * the budget is expected to run out, since schedules (MO-PSO's inertia and
 * mutation) are paced by the cap. */
static imoabc_status_t run_planner(const map_t *m, const job_t *j, record_t *rec, void **work,
                                   size_t *work_len)
{
    static state_t s;
    config_t c;
    imoabc_result_t res;
    imoabc_status_t st;
    kind_t k = kind_of(j->algo);
    size_t n;
    int32_t guard, cap = 0;
    double t0;

    if (j->algo < 0 || j->algo >= ALG_COUNT) {
        return IMOABC_ERR_INVAL;
    }
    configure(k, m, j, &c, &cap);
    n = state_size(k, &c);
    if (n == 0) {
        return IMOABC_ERR_INVAL;
    }
    if (ensure(work, work_len, n) != 0) {
        return IMOABC_ERR_NOMEM;
    }
    t0 = now_s();
    st = state_init(k, &s, &c, m, *work, n);
    for (guard = 0; st == IMOABC_OK && guard < cap; ++guard) {
        st = state_step(k, &s);
        if (st == IMOABC_OK && j->eval_budget > 0) {
            imoabc_status_t q = state_result(k, &s, &res);
            if (q != IMOABC_OK) {
                return q;
            }
            if (res.evaluations >= j->eval_budget) {
                break;
            }
        }
    }
    rec->time_s = now_s() - t0;
    if (st != IMOABC_ERR_DONE && st != IMOABC_OK) {
        return st;
    }
    st = state_result(k, &s, &res);
    if (st != IMOABC_OK) {
        return st;
    }
    return record_result(m, &res, rec);
}

static void worker(const bench_t *b, const job_t *jobs, int32_t njobs, record_t *recs,
                   int32_t w, int32_t nw)
{
    void *work = NULL;
    size_t work_len = 0;
    int32_t i;

    for (i = w; i < njobs; i += nw) {
        imoabc_status_t st;
        memset(&recs[i], 0, sizeof recs[i]);
        st = run_planner(&b->maps[jobs[i].map], &jobs[i], &recs[i], &work, &work_len);
        recs[i].status = (int32_t)st;
        recs[i].done = 1;
    }
    free(work);
}

/* Run every job, results in recs[i] for jobs[i]. Returns 0 when all ran. */
static int run_all(const bench_t *b, const job_t *jobs, int32_t njobs, record_t **out,
                   const char *what)
{
    size_t bytes = (size_t)njobs * sizeof(record_t);
    record_t *recs;
    pid_t pid[64];
    int32_t nw = b->jobs, w, i, bad = 0;
    double t0 = now_s();

    *out = NULL;
    if (njobs < 1) {
        return -1;
    }
    recs = mmap(NULL, bytes, PROT_READ | PROT_WRITE, MAP_SHARED | MAP_ANONYMOUS, -1, 0);
    if (recs == MAP_FAILED) {
        fprintf(stderr, "imoabc-bench: cannot map %zu bytes: %s\n", bytes, strerror(errno));
        return -1;
    }
    if (nw > njobs) {
        nw = njobs;
    }
    if (nw <= 1) {
        worker(b, jobs, njobs, recs, 0, 1);
    } else {
        pid_t parent = getpid();
        fflush(NULL);
        for (w = 0; w < nw; ++w) {
            pid[w] = fork();
            if (pid[w] == 0) {
#if defined(__linux__)
                /* A worker ends with its parent, killed by PID or not: its
                 * results could go nowhere, and it would hold a core. */
                (void)prctl(PR_SET_PDEATHSIG, SIGTERM);
#endif
                if (getppid() != parent) {
                    _exit(1); /* the parent went before the line above */
                }
                worker(b, jobs, njobs, recs, w, nw);
                _exit(0);
            }
            if (pid[w] < 0) {
                fprintf(stderr, "imoabc-bench: fork: %s\n", strerror(errno));
                bad = 1;
                break;
            }
        }
        /* Wait for exactly the workers started here, by PID. */
        for (i = 0; i < w; ++i) {
            int status = 0;
            if (waitpid(pid[i], &status, 0) != pid[i] || !WIFEXITED(status) ||
                WEXITSTATUS(status) != 0) {
                bad = 1;
            }
        }
    }
    for (i = 0; i < njobs && !bad; ++i) {
        if (!recs[i].done) {
            bad = 1;
        } else if (recs[i].status != IMOABC_OK) {
            fprintf(stderr, "imoabc-bench: %s on %s seed %llu: %s\n",
                    algo_name[jobs[i].algo], b->maps[jobs[i].map].info.name,
                    (unsigned long long)jobs[i].seed,
                    imoabc_status_str((imoabc_status_t)recs[i].status));
            bad = 1;
        }
    }
    if (bad) {
        munmap(recs, bytes);
        return -1;
    }
    if (!b->quiet) {
        fprintf(stderr, "imoabc-bench: %s: %d runs in %.1f s on %d worker(s)\n", what,
                (int)njobs, now_s() - t0, (int)(nw < 1 ? 1 : nw));
    }
    *out = recs;
    return 0;
}

static void free_records(record_t *recs, int32_t njobs)
{
    if (recs != NULL) {
        munmap(recs, (size_t)njobs * sizeof(record_t));
    }
}

/* ---------------------------------------------------------------- helpers */

static int write_table(const bench_t *b, const imoabc_table_t *t, const char *name,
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

/* The cell text "mean ± sd". */
static void fmt_pm(char *buf, size_t len, double mean, double sd, int decimals)
{
    snprintf(buf, len, "%.*f ± %.*f", decimals, mean, decimals, sd);
}

/* Collect one field of the records of algorithm a on map m (runs in order). */
typedef enum { F_HV, F_KNEE_L, F_KNEE_S, F_TIME_MS, F_EVALS } field_t;

static int32_t collect(const job_t *jobs, const record_t *recs, int32_t njobs, algo_t a,
                       int32_t m, field_t f, double *out)
{
    int32_t i, n = 0;

    for (i = 0; i < njobs && n < MAX_RUNS; ++i) {
        if (jobs[i].algo != a || jobs[i].map != m) {
            continue;
        }
        /* A run that found no path has no knee; its Hv counts as 0. */
        if ((f == F_KNEE_L || f == F_KNEE_S) && recs[i].count == 0) {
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
        }
        n++;
    }
    return n;
}

static const record_t *find_record(const job_t *jobs, const record_t *recs, int32_t njobs,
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

static double mean_of(const double *x, int32_t n)
{
    double mu = NAN, sd;
    if (n > 0 && imoabc_bench_mean_sd(x, n, &mu, &sd) != IMOABC_OK) {
        mu = NAN;
    }
    return mu;
}

/* Per-run raw results, one CSV row per run: everything else is computed
 * from these, so a reader can redo any table. */
static int write_runs_csv(const bench_t *b, const char *name, const job_t *jobs,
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

/* Jobs for algorithms algs[0..nalgs) x maps x runs, paper defaults. */
static job_t *make_jobs(const bench_t *b, const algo_t *algs, int32_t nalgs, int32_t *njobs)
{
    job_t *jobs;
    int32_t a, m, r, n = 0;

    jobs = calloc((size_t)nalgs * (size_t)b->nmaps * (size_t)b->runs, sizeof *jobs);
    if (jobs == NULL) {
        return NULL;
    }
    for (m = 0; m < b->nmaps; ++m) {
        for (a = 0; a < nalgs; ++a) {
            for (r = 0; r < b->runs; ++r) {
                job_default(&jobs[n++], algs[a], m, r, b);
            }
        }
    }
    *njobs = n;
    return jobs;
}

/* ---------------------------------------------------------------- ablation */

static int study_ablation(const bench_t *b)
{
    static const algo_t algs[4] = {ALG_IMOABC, ALG_NH, ALG_NV, ALG_NG};
    static const char *const file[4] = {"", "ablation-nh", "ablation-nv", "ablation-ng"};
    static const char *const what[4] = {"", "hybrid initialisation (Table 6)",
                                        "variable-neighbourhood search (Table 7)",
                                        "global search (Table 8)"};
    static imoabc_table_t t;
    double x[MAX_RUNS], y[MAX_RUNS];
    int32_t njobs = 0, v, m;
    job_t *jobs = make_jobs(b, algs, 4, &njobs);
    record_t *recs = NULL;
    int rc = 0;

    if (jobs == NULL || run_all(b, jobs, njobs, &recs, "ablation") != 0) {
        free(jobs);
        return EXIT_RUN;
    }
    rc = write_runs_csv(b, "ablation-runs", jobs, recs, njobs);
    for (v = 1; v < 4 && rc == 0; ++v) {
        double sum[6] = {0, 0, 0, 0, 0, 0};
        char title[160];
        int32_t row, c;
        imoabc_table_init(&t, 10);
        imoabc_table_head(&t, 0, "Map", IMOABC_ALIGN_LEFT);
        imoabc_table_head(&t, 1, "Best Hv", IMOABC_ALIGN_RIGHT);
        imoabc_table_head(&t, 2, "IMO-ABC Hv", IMOABC_ALIGN_RIGHT);
        snprintf(title, sizeof title, "%s Hv", algo_name[algs[v]]);
        imoabc_table_head(&t, 3, title, IMOABC_ALIGN_RIGHT);
        imoabc_table_head(&t, 4, "RPI IMO-ABC", IMOABC_ALIGN_RIGHT);
        imoabc_table_head(&t, 5, "RPI variant", IMOABC_ALIGN_RIGHT);
        imoabc_table_head(&t, 6, "sd IMO-ABC", IMOABC_ALIGN_RIGHT);
        imoabc_table_head(&t, 7, "sd variant", IMOABC_ALIGN_RIGHT);
        imoabc_table_head(&t, 8, "U (IMO-ABC)", IMOABC_ALIGN_RIGHT);
        imoabc_table_head(&t, 9, "p (rank-sum)", IMOABC_ALIGN_RIGHT);
        for (m = 0; m < b->nmaps; ++m) {
            double ma, sa, mb, sb, best, ra, rb;
            imoabc_ranksum_t w;
            int32_t na = collect(jobs, recs, njobs, ALG_IMOABC, m, F_HV, x);
            int32_t nb = collect(jobs, recs, njobs, algs[v], m, F_HV, y);
            if (imoabc_bench_mean_sd(x, na, &ma, &sa) != IMOABC_OK ||
                imoabc_bench_mean_sd(y, nb, &mb, &sb) != IMOABC_OK ||
                imoabc_bench_ranksum(x, na, y, nb, &w) != IMOABC_OK) {
                rc = EXIT_RUN;
                break;
            }
            best = ma > mb ? ma : mb;
            if (best <= 0.0 || imoabc_rpi(best, ma, &ra) != IMOABC_OK ||
                imoabc_rpi(best, mb, &rb) != IMOABC_OK) {
                ra = NAN;
                rb = NAN;
            }
            imoabc_table_add_row(&t, &row);
            imoabc_table_text(&t, row, 0, b->maps[m].info.name);
            imoabc_table_num(&t, row, 1, best, 4);
            imoabc_table_num(&t, row, 2, ma, 4);
            imoabc_table_num(&t, row, 3, mb, 4);
            imoabc_table_num(&t, row, 4, ra, 2);
            imoabc_table_num(&t, row, 5, rb, 2);
            imoabc_table_num(&t, row, 6, sa, 4);
            imoabc_table_num(&t, row, 7, sb, 4);
            imoabc_table_num(&t, row, 8, w.u_a, 1);
            imoabc_table_num(&t, row, 9, w.p_two_sided, 4);
            sum[0] += best;
            sum[1] += ma;
            sum[2] += mb;
            sum[3] += ra;
            sum[4] += rb;
        }
        if (rc != 0) {
            break;
        }
        imoabc_table_add_row(&t, &row);
        imoabc_table_text(&t, row, 0, "Mean");
        for (c = 0; c < 5; ++c) {
            imoabc_table_num(&t, row, c + 1, sum[c] / (double)b->nmaps, c < 3 ? 4 : 2);
        }
        snprintf(title, sizeof title, "IMO-ABC against %s: without %s, %d runs", algo_name[algs[v]],
                 what[v], (int)b->runs);
        rc = write_table(b, &t, file[v], title) == 0 ? 0 : EXIT_OUTPUT;
    }
    free_records(recs, njobs);
    free(jobs);
    return rc;
}

/* ---------------------------------------------------------------- compare */

static int n_compared(algo_t *algs)
{
    algs[0] = ALG_IMOABC;
    algs[1] = ALG_NSGA2;
    algs[2] = ALG_MOPSO;
    return 3;
}

/* Mean SC(A, B) over runs paired by index (run r of A against run r of B). */
static double mean_sc(const job_t *jobs, const record_t *recs, int32_t njobs, algo_t a,
                      algo_t bb, int32_t m, int32_t runs)
{
    double sum = 0.0;
    int32_t r, n = 0;

    for (r = 0; r < runs; ++r) {
        const record_t *ra = find_record(jobs, recs, njobs, a, m, r);
        const record_t *rb = find_record(jobs, recs, njobs, bb, m, r);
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
                n = collect(jobs, recs, njobs, algs[a], m, fs[k], x);
                if (n < 1 || imoabc_bench_mean_sd(x, n, &mu, &sd) != IMOABC_OK) {
                    imoabc_table_text(&t, row, 2 + k, "n/a");
                    continue;
                }
                if (fs[k] == F_EVALS) {
                    imoabc_table_num(&t, row, 2 + k, mu, 0);
                } else {
                    fmt_pm(cell, sizeof cell, mu, sd, dec[k]);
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
                int32_t nx = collect(jobs, recs, njobs, ALG_IMOABC, m, F_HV, x);
                int32_t ny = collect(jobs, recs, njobs, algs[a], m, F_HV, y);
                if (imoabc_bench_ranksum(x, nx, y, ny, &w) == IMOABC_OK) {
                    imoabc_table_num(&t, row, 8, w.p_two_sided, 4);
                }
            }
        }
    }
    snprintf(name, sizeof name, "compare-knee-%s", tag);
    snprintf(title, sizeof title, "Knee point, time and Hv (Table 9), %s, %d runs", protocol,
             (int)b->runs);
    if (write_table(b, &t, name, title) != 0) {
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
                double s1 = mean_sc(jobs, recs, njobs, ALG_IMOABC, algs[a], m, b->runs);
                double s2 = mean_sc(jobs, recs, njobs, algs[a], ALG_IMOABC, m, b->runs);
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
    if (write_table(b, &t, name, title) != 0) {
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
        char path[1024], title[128], err[256];
        int32_t n = 0;
        imoabc_status_t st;
        for (a = 0; a < nalgs; ++a) {
            const record_t *r = find_record(jobs, recs, njobs, algs[a], m, 0);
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
                                     err, sizeof err);
        if (st != IMOABC_OK) {
            fprintf(stderr, "imoabc-bench: %s: %s\n", path, err);
            return EXIT_OUTPUT;
        }
    }
    return 0;
}

static int study_compare(const bench_t *b)
{
    algo_t algs[ALG_COUNT];
    int32_t nalgs = n_compared(algs), njobs = 0, i, m;
    job_t *jobs = make_jobs(b, algs, nalgs, &njobs);
    record_t *recs = NULL, *recs2 = NULL;
    int64_t budget[MAX_MAPS];
    int rc;

    if (jobs == NULL || run_all(b, jobs, njobs, &recs, "compare, equal iterations") != 0) {
        free(jobs);
        return EXIT_RUN;
    }
    rc = write_runs_csv(b, "compare-runs-iterations", jobs, recs, njobs) == 0 ? 0 : EXIT_OUTPUT;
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
        int32_t n = collect(jobs, recs, njobs, ALG_IMOABC, m, F_EVALS, x);
        budget[m] = (int64_t)llround(mean_of(x, n));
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
                    int32_t n = collect(jobs, recs, njobs, j2[i].algo, j2[i].map, F_EVALS, x);
                    rate = mean_of(x, n) / (double)b->iters;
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
            if (run_all(b, j2, njobs, &recs2, "compare, equal evaluations") != 0) {
                rc = EXIT_RUN;
            }
            if (rc == 0) {
                rc = write_runs_csv(b, "compare-runs-evaluations", j2, recs2, njobs) == 0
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
            free_records(recs2, njobs);
            free(j2);
        }
    }
    free_records(recs, njobs);
    free(jobs);
    return rc;
}

/* ---------------------------------------------------------------- convergence */

/* The BOA* front of a map (exact on the 8-connected cell graph, polylines
 * re-evaluated). Writes up to cap objectives; returns the count or -1. */
static int32_t boa_front(const map_t *m, imoabc_objectives_t *out, int32_t cap)
{
    imoabc_boa_config_t bc;
    imoabc_boa_t *boa = malloc(sizeof *boa);
    imoabc_boa_result_t br;
    imoabc_path_t *paths = NULL;
    void *buf = NULL;
    size_t n;
    int32_t count = -1, i;
    imoabc_status_t st;

    imoabc_boa_config_default(&bc);
    n = imoabc_boa_size(&bc, m->grid.width, m->grid.height);
    buf = n ? malloc(n) : NULL;
    if (boa == NULL || buf == NULL) {
        goto out;
    }
    st = imoabc_boa_init(boa, &bc, &m->grid, m->info.start, m->info.goal, buf, n);
    if (st == IMOABC_OK) {
        st = imoabc_boa_run(boa);
    }
    if (st != IMOABC_ERR_DONE || imoabc_boa_result(boa, &br) != IMOABC_OK) {
        goto out;
    }
    paths = malloc(((size_t)br.solutions + 1) * sizeof *paths);
    if (paths == NULL ||
        imoabc_boa_front(boa, paths, br.solutions + 1, &count) != IMOABC_OK || count > cap) {
        count = -1;
        goto out;
    }
    for (i = 0; i < count; ++i) {
        out[i] = paths[i].obj;
    }
out:
    free(paths);
    free(buf);
    free(boa);
    return count;
}

#define MAX_BOA 4096

/* The runs of one convergence study, as its helpers read them. */
typedef struct {
    const bench_t *b;
    const job_t *jobs;
    const record_t *recs;
    int32_t njobs;
    algo_t algs[ALG_COUNT];
    int32_t nalgs;
} convergence_t;

/* Map m's Hv per iteration: hvs[a][r * len + it] for algorithm a, run r
 * (a run that stopped early keeps its last value), and in t one row per
 * iteration with each algorithm's mean and sd over the runs. hv is
 * scratch of b->runs values. EXIT_RUN when memory runs out (the hvs
 * allocated so far are set, the others NULL). */
static int convergence_series(const convergence_t *c, int32_t m, int32_t len,
                              imoabc_table_t *t, double **hvs, double *hv)
{
    const bench_t *b = c->b;
    int32_t a, r, it, row;

    imoabc_table_init(t, 1 + 2 * c->nalgs);
    imoabc_table_head(t, 0, "Iteration", IMOABC_ALIGN_RIGHT);
    for (a = 0; a < c->nalgs; ++a) {
        char h[IMOABC_TABLE_CELL];
        snprintf(h, sizeof h, "%s mean", algo_name[c->algs[a]]);
        imoabc_table_head(t, 1 + 2 * a, h, IMOABC_ALIGN_RIGHT);
        snprintf(h, sizeof h, "%s sd", algo_name[c->algs[a]]);
        imoabc_table_head(t, 2 + 2 * a, h, IMOABC_ALIGN_RIGHT);
    }
    for (it = 0; it < len; ++it) {
        imoabc_table_add_row(t, &row);
        imoabc_table_num(t, row, 0, it, 0);
    }
    for (a = 0; a < c->nalgs; ++a) {
        hvs[a] = malloc((size_t)b->runs * (size_t)len * sizeof(double));
        if (hvs[a] == NULL) {
            return EXIT_RUN;
        }
        for (r = 0; r < b->runs; ++r) {
            const record_t *rr = find_record(c->jobs, c->recs, c->njobs, c->algs[a], m, r);
            for (it = 0; it < len; ++it) {
                int32_t k = rr == NULL || rr->hist_count == 0
                                ? -1
                                : (it < rr->hist_count ? it : rr->hist_count - 1);
                hvs[a][r * len + it] = k < 0 ? 0.0 : rr->hist[k];
            }
        }
        for (it = 0; it < len; ++it) {
            double mu, sd;
            for (r = 0; r < b->runs; ++r) {
                hv[r] = hvs[a][r * len + it];
            }
            if (imoabc_bench_mean_sd(hv, b->runs, &mu, &sd) == IMOABC_OK) {
                imoabc_table_num(t, it, 1 + 2 * a, mu, 4);
                imoabc_table_num(t, it, 2 + 2 * a, sd, 4);
            }
        }
    }
    return 0;
}

/* Write t to path as CSV; EXIT_OUTPUT when it cannot. */
static int write_csv(const imoabc_table_t *t, const char *path)
{
    FILE *f = fopen(path, "w");
    int rc = 0;

    if (f == NULL || imoabc_table_csv(t, f) != IMOABC_OK) {
        rc = EXIT_OUTPUT;
    }
    if (f != NULL && fclose(f) != 0) {
        rc = EXIT_OUTPUT;
    }
    return rc;
}

/* The Markdown of a convergence table: only the rows of the marked
 * iterations (0, 1, 2, 5, 10, ... below len), under title. */
static int write_marked_markdown(const imoabc_table_t *t, int32_t len, const char *title,
                                 const char *path)
{
    static const int32_t marks[] = {0, 1, 2, 5, 10, 20, 50, 100, 200, 500, 1000};
    static imoabc_table_t tm;
    int32_t k, c, rw;
    FILE *f;
    int rc = 0;

    imoabc_table_init(&tm, t->cols);
    for (c = 0; c < t->cols; ++c) {
        imoabc_table_head(&tm, c, t->head[c], t->align[c]);
    }
    for (k = 0; k < (int32_t)(sizeof marks / sizeof marks[0]) && marks[k] < len; ++k) {
        imoabc_table_add_row(&tm, &rw);
        for (c = 0; c < t->cols; ++c) {
            imoabc_table_text(&tm, rw, c, t->cell[marks[k]][c]);
        }
    }
    f = fopen(path, "w");
    if (f == NULL || fprintf(f, "### %s\n\n", title) < 0 ||
        imoabc_table_markdown(&tm, f) != IMOABC_OK) {
        rc = EXIT_OUTPUT;
    }
    if (f != NULL && fclose(f) != 0) {
        rc = EXIT_OUTPUT;
    }
    return rc;
}

/* Map m's convergence files: convergence-<map>.csv (every iteration), .md
 * (the marked ones) and .png (the curves). */
static int convergence_map(const convergence_t *c, int32_t m, double *hv)
{
    const bench_t *b = c->b;
    static imoabc_table_t t;
    imoabc_hv_series_t s[ALG_COUNT];
    double *hvs[ALG_COUNT] = {NULL};
    int32_t a, len = b->iters + 1;
    char name[96], title[160], path[1024], err[256];
    int rc;

    if (len > MAX_HIST || len > IMOABC_TABLE_MAX_ROWS) {
        len = MAX_HIST < IMOABC_TABLE_MAX_ROWS ? MAX_HIST : IMOABC_TABLE_MAX_ROWS;
    }
    rc = convergence_series(c, m, len, &t, hvs, hv);
    snprintf(name, sizeof name, "convergence-%s", b->maps[m].info.name);
    snprintf(title, sizeof title, "%s: mean Hv per iteration over %d runs (Figure 15)",
             b->maps[m].info.name, (int)b->runs);
    if (rc == 0) {
        snprintf(path, sizeof path, "%s/%s.csv", b->out, name);
        rc = write_csv(&t, path);
    }
    if (rc == 0) {
        snprintf(path, sizeof path, "%s/%s.md", b->out, name);
        rc = write_marked_markdown(&t, len, title, path);
    }
    if (rc == 0 && len >= 2) {
        for (a = 0; a < c->nalgs; ++a) {
            s[a].name = algo_name[c->algs[a]];
            s[a].hv = hvs[a];
            s[a].runs = b->runs;
            s[a].iterations = len;
        }
        snprintf(path, sizeof path, "%s/%s.png", b->out, name);
        if (imoabc_render_hv_png(path, s, c->nalgs, title, PNG_WIDTH, err, sizeof err) !=
            IMOABC_OK) {
            fprintf(stderr, "imoabc-bench: %s: %s\n", path, err);
            rc = EXIT_OUTPUT;
        }
    }
    if (rc == 0 && !b->quiet) {
        fprintf(stderr, "imoabc-bench: wrote %s/%s.md, .csv and .png\n", b->out, name);
    }
    for (a = 0; a < c->nalgs; ++a) {
        free(hvs[a]);
    }
    return rc;
}

/* Final mean Hv as a ratio of the BOA* front's Hv (same ideal and nadir),
 * per map and algorithm: convergence-boa-ratio. */
static int convergence_boa_ratio(const convergence_t *c)
{
    const bench_t *b = c->b;
    static imoabc_table_t t;
    static imoabc_objectives_t boa[MAX_BOA];
    int32_t a, m, row;

    imoabc_table_init(&t, 3 + c->nalgs);
    imoabc_table_head(&t, 0, "Map", IMOABC_ALIGN_LEFT);
    imoabc_table_head(&t, 1, "BOA* points", IMOABC_ALIGN_RIGHT);
    imoabc_table_head(&t, 2, "BOA* Hv", IMOABC_ALIGN_RIGHT);
    for (a = 0; a < c->nalgs; ++a) {
        char h[IMOABC_TABLE_CELL];
        snprintf(h, sizeof h, "%s / BOA*", algo_name[c->algs[a]]);
        imoabc_table_head(&t, 3 + a, h, IMOABC_ALIGN_RIGHT);
    }
    for (m = 0; m < b->nmaps; ++m) {
        double hb;
        int32_t nb = boa_front(&b->maps[m], boa, MAX_BOA);
        if (nb < 1 ||
            front_hv(boa, nb, b->maps[m].ideal, b->maps[m].nadir, &hb) != IMOABC_OK) {
            fprintf(stderr, "imoabc-bench: BOA* failed on %s\n", b->maps[m].info.name);
            return EXIT_RUN;
        }
        imoabc_table_add_row(&t, &row);
        imoabc_table_text(&t, row, 0, b->maps[m].info.name);
        imoabc_table_num(&t, row, 1, nb, 0);
        imoabc_table_num(&t, row, 2, hb, 4);
        for (a = 0; a < c->nalgs; ++a) {
            double x[MAX_RUNS];
            int32_t n = collect(c->jobs, c->recs, c->njobs, c->algs[a], m, F_HV, x);
            imoabc_table_num(&t, row, 3 + a, hb > 0.0 ? mean_of(x, n) / hb : NAN, 4);
        }
    }
    return write_table(b, &t, "convergence-boa-ratio",
                       "Final mean Hv as a ratio of the BOA* front's Hv") == 0
               ? 0
               : EXIT_OUTPUT;
}

/* Figure 15: Hv per iteration of IMO-ABC, the baselines and the ablations
 * on every map, and the final Hv against BOA*'s. */
static int study_convergence(const bench_t *b)
{
    convergence_t c;
    job_t *jobs;
    record_t *recs = NULL;
    double *hv;
    int32_t m;
    int rc = 0;

    c.b = b;
    c.nalgs = n_compared(c.algs);
    /* The ablations too: their curves show where each part acts. */
    c.algs[c.nalgs++] = ALG_NH;
    c.algs[c.nalgs++] = ALG_NV;
    c.algs[c.nalgs++] = ALG_NG;
    jobs = make_jobs(b, c.algs, c.nalgs, &c.njobs);
    if (jobs == NULL || run_all(b, jobs, c.njobs, &recs, "convergence") != 0) {
        free(jobs);
        return EXIT_RUN;
    }
    c.jobs = jobs;
    c.recs = recs;
    hv = malloc((size_t)b->runs * sizeof *hv);
    if (hv == NULL) {
        rc = EXIT_RUN;
    }
    for (m = 0; m < b->nmaps && rc == 0; ++m) {
        rc = convergence_map(&c, m, hv);
    }
    if (rc == 0) {
        rc = convergence_boa_ratio(&c);
    }
    free(hv);
    free_records(recs, c.njobs);
    free(jobs);
    return rc;
}

/* ---------------------------------------------------------------- taguchi */

/* Table 4's levels and Table 5's orthogonal array L16(4^3). */
static const int32_t tg_ps[4] = {50, 100, 150, 200};
static const int32_t tg_lm[4] = {5, 10, 15, 20};
static const double tg_k[4][2] = {{1.0, 1.0}, {0.1, 0.9}, {0.6, 0.9}, {0.1, 0.5}};
static const int32_t tg_l16[16][3] = {{1, 1, 1}, {1, 2, 2}, {1, 3, 3}, {1, 4, 4},
                                      {2, 1, 2}, {2, 2, 1}, {2, 3, 4}, {2, 4, 3},
                                      {3, 1, 3}, {3, 2, 4}, {3, 3, 1}, {3, 4, 2},
                                      {4, 1, 4}, {4, 2, 3}, {4, 3, 2}, {4, 4, 1}};
static const double tg_paper_hv[16] = {0.8741, 0.8749, 0.8752, 0.8764, 0.8836, 0.8940,
                                       0.9027, 0.8909, 0.8787, 0.8821, 0.8805, 0.8849,
                                       0.8764, 0.8836, 0.8877, 0.8856};

static int study_taguchi(const bench_t *b)
{
    static imoabc_table_t t;
    int32_t njobs = 16 * b->nmaps * b->runs, e, m, r, n = 0, row, f, l;
    job_t *jobs = calloc((size_t)njobs, sizeof *jobs);
    record_t *recs = NULL;
    double y[16], effect[3 * 4], delta[3];
    int32_t best[3];
    int rc = 0;

    if (jobs == NULL) {
        return EXIT_RUN;
    }
    for (e = 0; e < 16; ++e) {
        for (m = 0; m < b->nmaps; ++m) {
            for (r = 0; r < b->runs; ++r) {
                job_t *j = &jobs[n++];
                job_default(j, ALG_IMOABC, m, r, b);
                j->population = tg_ps[tg_l16[e][0] - 1];
                j->limit = tg_lm[tg_l16[e][1] - 1];
                j->k_min = tg_k[tg_l16[e][2] - 1][0];
                j->k_max = tg_k[tg_l16[e][2] - 1][1];
            }
        }
    }
    if (run_all(b, jobs, njobs, &recs, "taguchi") != 0) {
        free(jobs);
        return EXIT_RUN;
    }
    rc = write_runs_csv(b, "taguchi-runs", jobs, recs, njobs) == 0 ? 0 : EXIT_OUTPUT;

    imoabc_table_init(&t, 6 + b->nmaps);
    imoabc_table_head(&t, 0, "Exp.", IMOABC_ALIGN_RIGHT);
    imoabc_table_head(&t, 1, "Ps", IMOABC_ALIGN_RIGHT);
    imoabc_table_head(&t, 2, "Lm", IMOABC_ALIGN_RIGHT);
    imoabc_table_head(&t, 3, "[Kmin, Kmax]", IMOABC_ALIGN_RIGHT);
    imoabc_table_head(&t, 4, "mean Hv", IMOABC_ALIGN_RIGHT);
    imoabc_table_head(&t, 5, "paper (Table 5)", IMOABC_ALIGN_RIGHT);
    for (m = 0; m < b->nmaps; ++m) {
        imoabc_table_head(&t, 6 + m, b->maps[m].info.name, IMOABC_ALIGN_RIGHT);
    }
    for (e = 0; e < 16; ++e) {
        char k[32];
        double all = 0.0;
        imoabc_table_add_row(&t, &row);
        imoabc_table_num(&t, row, 0, e + 1, 0);
        imoabc_table_num(&t, row, 1, tg_ps[tg_l16[e][0] - 1], 0);
        imoabc_table_num(&t, row, 2, tg_lm[tg_l16[e][1] - 1], 0);
        snprintf(k, sizeof k, "[%.1f, %.1f]", tg_k[tg_l16[e][2] - 1][0],
                 tg_k[tg_l16[e][2] - 1][1]);
        imoabc_table_text(&t, row, 3, k);
        for (m = 0; m < b->nmaps; ++m) {
            double s = 0.0;
            for (r = 0; r < b->runs; ++r) {
                s += recs[(e * b->nmaps + m) * b->runs + r].hv;
            }
            imoabc_table_num(&t, row, 6 + m, s / b->runs, 4);
            all += s;
        }
        y[e] = all / (double)(b->nmaps * b->runs);
        imoabc_table_num(&t, row, 4, y[e], 4);
        imoabc_table_num(&t, row, 5, tg_paper_hv[e], 4);
    }
    if (rc == 0 && write_table(b, &t, "taguchi-l16",
                               "Taguchi L16(4^3): mean Hv over all maps and runs (Table 5)") !=
                       0) {
        rc = EXIT_OUTPUT;
    }

    /* Main effects, ours and the paper's (from Table 5's responses). */
    if (rc == 0) {
        static const char *const fname[3] = {"Ps", "Lm", "[Kmin, Kmax]"};
        double peff[3 * 4], pdelta[3];
        int32_t pbest[3];
        if (imoabc_bench_taguchi_effects(&tg_l16[0][0], y, 16, 3, 4, effect, delta, best) !=
                IMOABC_OK ||
            imoabc_bench_taguchi_effects(&tg_l16[0][0], tg_paper_hv, 16, 3, 4, peff, pdelta,
                                         pbest) != IMOABC_OK) {
            rc = EXIT_RUN;
        } else {
            imoabc_table_init(&t, 9);
            imoabc_table_head(&t, 0, "Factor", IMOABC_ALIGN_LEFT);
            imoabc_table_head(&t, 1, "Source", IMOABC_ALIGN_LEFT);
            for (l = 0; l < 4; ++l) {
                char h[16];
                snprintf(h, sizeof h, "Level %d", (int)(l + 1));
                imoabc_table_head(&t, 2 + l, h, IMOABC_ALIGN_RIGHT);
            }
            imoabc_table_head(&t, 6, "Delta", IMOABC_ALIGN_RIGHT);
            imoabc_table_head(&t, 7, "Best level", IMOABC_ALIGN_RIGHT);
            imoabc_table_head(&t, 8, "Best value", IMOABC_ALIGN_RIGHT);
            for (f = 0; f < 3; ++f) {
                int32_t src;
                for (src = 0; src < 2; ++src) {
                    const double *ef = src == 0 ? effect : peff;
                    int32_t bl = src == 0 ? best[f] : pbest[f];
                    char v[32];
                    imoabc_table_add_row(&t, &row);
                    imoabc_table_text(&t, row, 0, fname[f]);
                    imoabc_table_text(&t, row, 1, src == 0 ? "ours" : "paper");
                    for (l = 0; l < 4; ++l) {
                        imoabc_table_num(&t, row, 2 + l, ef[f * 4 + l], 4);
                    }
                    imoabc_table_num(&t, row, 6, src == 0 ? delta[f] : pdelta[f], 4);
                    imoabc_table_num(&t, row, 7, bl, 0);
                    if (f == 0) {
                        snprintf(v, sizeof v, "%d", (int)tg_ps[bl - 1]);
                    } else if (f == 1) {
                        snprintf(v, sizeof v, "%d", (int)tg_lm[bl - 1]);
                    } else {
                        snprintf(v, sizeof v, "[%.1f, %.1f]", tg_k[bl - 1][0], tg_k[bl - 1][1]);
                    }
                    imoabc_table_text(&t, row, 8, v);
                }
            }
            if (write_table(b, &t, "taguchi-effects",
                            "Taguchi main effects: mean Hv per factor level (Figure 8)") != 0) {
                rc = EXIT_OUTPUT;
            }
        }
    }
    free_records(recs, njobs);
    free(jobs);
    return rc;
}

/* ---------------------------------------------------------------- nadir */

/* The nadir study's union: final fronts of every algorithm and BOA*. */
#define UNION_CAP (ALG_COUNT * MAX_RUNS * IMOABC_MAX_ARCHIVE + MAX_BOA)

typedef struct {
    imoabc_objectives_t p;
    int32_t src; /* algo_t, or ALG_COUNT for BOA* */
} upoint_t;

static int cmp_upoint(const void *a, const void *b)
{
    const upoint_t *x = a, *y = b;
    if (x->p.length != y->p.length) {
        return x->p.length < y->p.length ? -1 : 1;
    }
    if (x->p.safety != y->p.safety) {
        return x->p.safety < y->p.safety ? -1 : 1;
    }
    return x->src - y->src;
}

/* The nadir of the non-dominated points of u[0..n) (sorted in place by
 * length, then safety; a point is kept when it is strictly safer than
 * every shorter kept point): the longest length and the worst safety among
 * them, and which source each came from. Returns how many were kept. */
static int32_t union_nadir(upoint_t *u, int32_t n, imoabc_objectives_t *dn, int32_t *src_l,
                           int32_t *src_s)
{
    double best_s = INFINITY;
    int32_t i, k = 0;

    dn->length = -INFINITY;
    dn->safety = -INFINITY;
    qsort(u, (size_t)n, sizeof *u, cmp_upoint);
    for (i = 0; i < n; ++i) {
        if (u[i].p.safety < best_s) {
            best_s = u[i].p.safety;
            k++;
            if (u[i].p.length > dn->length) {
                dn->length = u[i].p.length;
                *src_l = u[i].src;
            }
            if (u[i].p.safety > dn->safety) {
                dn->safety = u[i].p.safety;
                *src_s = u[i].src;
            }
        }
    }
    return k;
}

/* Mean Hv of IMO-ABC's final fronts on map m against ideal and nadir (0
 * without runs); -1 when a front's Hv cannot be computed. */
static int mean_imoabc_hv(const job_t *jobs, const record_t *recs, int32_t njobs, int32_t m,
                          imoabc_objectives_t ideal, imoabc_objectives_t nadir, double *mean)
{
    int32_t i, cnt = 0;
    double sum = 0.0;

    for (i = 0; i < njobs; ++i) {
        double h;
        if (jobs[i].map != m || jobs[i].algo != ALG_IMOABC) {
            continue;
        }
        if (front_hv(recs[i].front, recs[i].count, ideal, nadir, &h) != IMOABC_OK) {
            return -1;
        }
        sum += h;
        cnt++;
    }
    *mean = cnt > 0 ? sum / cnt : 0.0;
    return 0;
}

/* The nadir derived from the union of every final front (all algorithms
 * and BOA*) against each map's frozen one, with IMO-ABC's and BOA*'s Hv
 * under both. */
static int study_nadir(const bench_t *b)
{
    algo_t algs[ALG_COUNT];
    int32_t nalgs = n_compared(algs), njobs = 0, m, i, row;
    job_t *jobs;
    record_t *recs = NULL;
    upoint_t *u = malloc(UNION_CAP * sizeof *u);
    static imoabc_objectives_t boa[MAX_BOA];
    static imoabc_table_t t;
    int rc = 0;

    algs[nalgs++] = ALG_NH;
    algs[nalgs++] = ALG_NV;
    algs[nalgs++] = ALG_NG;
    jobs = make_jobs(b, algs, nalgs, &njobs);
    if (u == NULL || jobs == NULL || run_all(b, jobs, njobs, &recs, "nadir") != 0) {
        free(u);
        free(jobs);
        return EXIT_RUN;
    }
    imoabc_table_init(&t, 11);
    imoabc_table_head(&t, 0, "Map", IMOABC_ALIGN_LEFT);
    imoabc_table_head(&t, 1, "frozen nadir (Table 3)", IMOABC_ALIGN_RIGHT);
    imoabc_table_head(&t, 2, "derived nadir", IMOABC_ALIGN_RIGHT);
    imoabc_table_head(&t, 3, "length from", IMOABC_ALIGN_LEFT);
    imoabc_table_head(&t, 4, "safety from", IMOABC_ALIGN_LEFT);
    imoabc_table_head(&t, 5, "union points", IMOABC_ALIGN_RIGHT);
    imoabc_table_head(&t, 6, "non-dominated", IMOABC_ALIGN_RIGHT);
    imoabc_table_head(&t, 7, "IMO-ABC Hv, frozen", IMOABC_ALIGN_RIGHT);
    imoabc_table_head(&t, 8, "IMO-ABC Hv, derived", IMOABC_ALIGN_RIGHT);
    imoabc_table_head(&t, 9, "BOA* Hv, frozen", IMOABC_ALIGN_RIGHT);
    imoabc_table_head(&t, 10, "BOA* Hv, derived", IMOABC_ALIGN_RIGHT);
    for (m = 0; m < b->nmaps && rc == 0; ++m) {
        int32_t n = 0, k, nb, src_l = -1, src_s = -1;
        double hv_f = 0.0, hv_d = 0.0, hb_f = 0.0, hb_d = 0.0;
        imoabc_objectives_t dn;
        char cell[IMOABC_TABLE_CELL];
        const map_t *mp = &b->maps[m];
        for (i = 0; i < njobs; ++i) {
            int32_t q;
            if (jobs[i].map != m) {
                continue;
            }
            for (q = 0; q < recs[i].count && n < UNION_CAP; ++q) {
                u[n].p = recs[i].front[q];
                u[n].src = (int32_t)jobs[i].algo;
                n++;
            }
        }
        nb = boa_front(mp, boa, MAX_BOA);
        if (nb < 1) {
            fprintf(stderr, "imoabc-bench: BOA* failed on %s\n", mp->info.name);
            rc = EXIT_RUN;
            break;
        }
        for (i = 0; i < nb && n < UNION_CAP; ++i) {
            u[n].p = boa[i];
            u[n].src = ALG_COUNT;
            n++;
        }
        k = union_nadir(u, n, &dn, &src_l, &src_s);
        if (mean_imoabc_hv(jobs, recs, njobs, m, mp->ideal, mp->nadir, &hv_f) != 0 ||
            mean_imoabc_hv(jobs, recs, njobs, m, mp->ideal, dn, &hv_d) != 0) {
            rc = EXIT_RUN;
        }
        if (front_hv(boa, nb, mp->ideal, mp->nadir, &hb_f) != IMOABC_OK ||
            front_hv(boa, nb, mp->ideal, dn, &hb_d) != IMOABC_OK) {
            hb_f = NAN;
            hb_d = NAN;
        }
        imoabc_table_add_row(&t, &row);
        imoabc_table_text(&t, row, 0, mp->info.name);
        snprintf(cell, sizeof cell, "(%.2f, %.2f)", mp->nadir.length, mp->nadir.safety);
        imoabc_table_text(&t, row, 1, cell);
        snprintf(cell, sizeof cell, "(%.2f, %.2f)", dn.length, dn.safety);
        imoabc_table_text(&t, row, 2, cell);
        imoabc_table_text(&t, row, 3, src_l == ALG_COUNT ? "BOA*" : algo_name[src_l]);
        imoabc_table_text(&t, row, 4, src_s == ALG_COUNT ? "BOA*" : algo_name[src_s]);
        imoabc_table_num(&t, row, 5, n, 0);
        imoabc_table_num(&t, row, 6, k, 0);
        imoabc_table_num(&t, row, 7, hv_f, 4);
        imoabc_table_num(&t, row, 8, hv_d, 4);
        imoabc_table_num(&t, row, 9, hb_f, 4);
        imoabc_table_num(&t, row, 10, hb_d, 4);
    }
    if (rc == 0 && write_table(b, &t, "nadir",
                               "Nadir points: frozen in the map files against derived from the "
                               "union of all final fronts") != 0) {
        rc = EXIT_OUTPUT;
    }
    free_records(recs, njobs);
    free(jobs);
    free(u);
    return rc;
}

/* ---------------------------------------------------------------- main */

static void usage(FILE *f)
{
    fprintf(f,
            "usage: imoabc-bench STUDY [options] [MAP...]\n"
            "\n"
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
            "  all           every study\n"
            "options:\n"
            "  --runs N        runs per algorithm and map (default 30, at most %d)\n"
            "  --iters N       iterations per run (default 100, at most %d)\n"
            "  --seed-base N   seed of the first run (default 1)\n"
            "  --jobs N        worker processes (default 2, at most 64)\n"
            "  --out DIR       output directory (default docs/experiments)\n"
            "  --quiet         no progress messages\n"
            "  --help          this text\n"
            "exit codes: 0 ok, 2 usage, 3 map unreadable or malformed, 4 a run failed,\n"
            "5 an output file could not be written\n",
            MAX_RUNS, MAX_HIST - 1);
}

static int parse_int(const char *s, long lo, long hi, long *out)
{
    char *end;
    long v;

    errno = 0;
    v = strtol(s, &end, 10);
    if (errno != 0 || end == s || *end != '\0' || v < lo || v > hi) {
        return -1;
    }
    *out = v;
    return 0;
}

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

int main(int argc, char **argv)
{
    static bench_t b;
    static const char *const default_maps[] = {"maps/map1.map", "maps/map2.map",
                                               "maps/map3.map", "maps/map4.map"};
    const char *study;
    const char *map_paths[MAX_MAPS];
    int32_t nmaps = 0, i;
    int rc = 0;
    double t0 = now_s();

    b.runs = 30;
    b.jobs = 2;
    b.iters = 100;
    b.seed_base = 1;
    b.out = "docs/experiments";
    if (argc < 2) {
        usage(stderr);
        return EXIT_USAGE;
    }
    study = argv[1];
    if (strcmp(study, "--help") == 0 || strcmp(study, "-h") == 0) {
        usage(stdout);
        return 0;
    }
    if (strcmp(study, "ablation") != 0 && strcmp(study, "compare") != 0 &&
        strcmp(study, "convergence") != 0 && strcmp(study, "taguchi") != 0 &&
        strcmp(study, "nadir") != 0 && strcmp(study, "all") != 0) {
        fprintf(stderr, "imoabc-bench: unknown study '%s' (try --help)\n", study);
        return EXIT_USAGE;
    }
    for (i = 2; i < argc; ++i) {
        long v;
        const char *a = argv[i];
        int has_val = i + 1 < argc;
        if (strcmp(a, "--help") == 0) {
            usage(stdout);
            return 0;
        } else if (strcmp(a, "--quiet") == 0) {
            b.quiet = 1;
        } else if (strcmp(a, "--runs") == 0 && has_val) {
            if (parse_int(argv[++i], 1, MAX_RUNS, &v) != 0) {
                fprintf(stderr, "imoabc-bench: --runs needs 1..%d\n", MAX_RUNS);
                return EXIT_USAGE;
            }
            b.runs = (int32_t)v;
        } else if (strcmp(a, "--iters") == 0 && has_val) {
            if (parse_int(argv[++i], 1, MAX_HIST - 1, &v) != 0) {
                fprintf(stderr, "imoabc-bench: --iters needs 1..%d\n", MAX_HIST - 1);
                return EXIT_USAGE;
            }
            b.iters = (int32_t)v;
        } else if (strcmp(a, "--jobs") == 0 && has_val) {
            if (parse_int(argv[++i], 1, 64, &v) != 0) {
                fprintf(stderr, "imoabc-bench: --jobs needs 1..64\n");
                return EXIT_USAGE;
            }
            b.jobs = (int32_t)v;
        } else if (strcmp(a, "--seed-base") == 0 && has_val) {
            if (parse_int(argv[++i], 0, 1000000000L, &v) != 0) {
                fprintf(stderr, "imoabc-bench: --seed-base needs 0..1000000000\n");
                return EXIT_USAGE;
            }
            b.seed_base = (uint64_t)v;
        } else if (strcmp(a, "--out") == 0 && has_val) {
            b.out = argv[++i];
        } else if (a[0] == '-') {
            fprintf(stderr, "imoabc-bench: unknown option or missing value: %s\n", a);
            return EXIT_USAGE;
        } else if (nmaps < MAX_MAPS) {
            map_paths[nmaps++] = a;
        } else {
            fprintf(stderr, "imoabc-bench: at most %d maps\n", MAX_MAPS);
            return EXIT_USAGE;
        }
    }
    if (nmaps == 0) {
        for (i = 0; i < 4; ++i) {
            map_paths[nmaps++] = default_maps[i];
        }
    }
    for (i = 0; i < nmaps; ++i) {
        if (load_map(&b.maps[i], map_paths[i]) != 0) {
            rc = EXIT_MAP;
            break;
        }
        b.nmaps++;
    }
    for (i = 0; rc == 0 && i < b.nmaps; ++i) {
        /* A map's name is part of its output files (convergence-NAME.md)
         * and labels its rows: two of one name would overwrite each other. */
        int32_t j;
        for (j = 0; j < i; ++j) {
            if (strcmp(b.maps[i].info.name, b.maps[j].info.name) == 0) {
                fprintf(stderr, "imoabc-bench: %s and %s are both named '%s': their outputs "
                                "would overwrite each other (give one a 'name' line)\n",
                        b.maps[j].path, b.maps[i].path, b.maps[i].info.name);
                rc = EXIT_USAGE;
                break;
            }
        }
    }
    if (rc == 0 && mkdir(b.out, 0777) != 0 && errno != EEXIST) {
        fprintf(stderr, "imoabc-bench: cannot create %s: %s\n", b.out, strerror(errno));
        rc = EXIT_OUTPUT;
    }
    if (rc == 0) {
        struct stat sb;
        if (stat(b.out, &sb) != 0 || !S_ISDIR(sb.st_mode)) {
            fprintf(stderr, "imoabc-bench: --out %s is not a directory\n", b.out);
            rc = EXIT_OUTPUT;
        }
    }
    if (rc == 0 && (strcmp(study, "ablation") == 0 || strcmp(study, "all") == 0)) {
        rc = study_ablation(&b);
    }
    if (rc == 0 && (strcmp(study, "compare") == 0 || strcmp(study, "all") == 0)) {
        rc = study_compare(&b);
    }
    if (rc == 0 && (strcmp(study, "convergence") == 0 || strcmp(study, "all") == 0)) {
        rc = study_convergence(&b);
    }
    if (rc == 0 && (strcmp(study, "taguchi") == 0 || strcmp(study, "all") == 0)) {
        rc = study_taguchi(&b);
    }
    if (rc == 0 && (strcmp(study, "nadir") == 0 || strcmp(study, "all") == 0)) {
        rc = study_nadir(&b);
    }
    for (i = 0; i < b.nmaps; ++i) {
        free(b.maps[i].grid_buf);
    }
    if (rc == 0 && !b.quiet) {
        fprintf(stderr, "imoabc-bench: %s done in %.1f s\n", study, now_s() - t0);
    }
    return rc;
}
