/*
 * apps/bench/jobs.c - the jobs of a study and the worker processes that run
 * them. --jobs N forks N workers; worker w runs jobs w, w + N, ... and
 * writes each result into its slot of a shared mapping, so the tables
 * depend only on the seeds, never on scheduling (running times excepted).
 */
#define _DEFAULT_SOURCE /* MAP_ANONYMOUS */
#include <errno.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/mman.h>
#if defined(__linux__)
#include <sys/prctl.h>
#endif
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include "bench.h"
#include "../cli.h"

const char *const algo_name[ALG_COUNT] = {
    "IMO-ABC",          "IMO-ABC-NH",      "IMO-ABC-NV",     "IMO-ABC-NG",
    "NSGA-II",          "MO-PSO",          "IMO-ABC+onlooker", "IMO-ABC+archive",
    "IMO-ABC+varlen",   "IMO-ABC+all",     "IMO-ABC+all-onlooker", "IMO-ABC+all-archive",
    "IMO-ABC+all-varlen", "IMO-ABC+polish", "IMO-ABC+all-polish",
    "IMO-ABC+gridseeds", "IMO-ABC+all-gridseeds"};

int32_t bench_compared(algo_t *algs)
{
    algs[0] = ALG_IMOABC;
    algs[1] = ALG_NSGA2;
    algs[2] = ALG_MOPSO;
    return 3;
}

void bench_job_default(job_t *j, algo_t a, int32_t map, int32_t run, const bench_t *b)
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

job_t *bench_make_jobs(const bench_t *b, const algo_t *algs, int32_t nalgs, int32_t *njobs)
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
                bench_job_default(&jobs[n++], algs[a], m, r, b);
            }
        }
    }
    *njobs = n;
    return jobs;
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
        st = bench_run_planner(&b->maps[jobs[i].map], &jobs[i], &recs[i], &work, &work_len);
        recs[i].status = (int32_t)st;
        recs[i].done = 1;
    }
    free(work);
}

/* Fork nw workers over the jobs and wait for them; 0 when every one
 * started and exited cleanly. */
static int run_workers(const bench_t *b, const job_t *jobs, int32_t njobs, record_t *recs,
                       int32_t nw)
{
    pid_t pid[BENCH_MAX_JOBS];
    pid_t parent = getpid();
    int32_t w, i;
    int bad = 0;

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
    return bad;
}

int bench_run_all(const bench_t *b, const job_t *jobs, int32_t njobs, record_t **out,
                  const char *what)
{
    size_t bytes = (size_t)njobs * sizeof(record_t);
    record_t *recs;
    int32_t nw = b->jobs, i;
    int bad = 0;
    double t0 = imoabc_cli_mono_s();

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
        bad = run_workers(b, jobs, njobs, recs, nw);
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
                (int)njobs, imoabc_cli_mono_s() - t0, (int)(nw < 1 ? 1 : nw));
    }
    *out = recs;
    return 0;
}

void bench_free_records(record_t *recs, int32_t njobs)
{
    if (recs != NULL) {
        munmap(recs, (size_t)njobs * sizeof(record_t));
    }
}
