/*
 * apps/bench/run_planner.c - the one place imoabc-bench runs a planner: any
 * algorithm of a job (IMO-ABC and its ablations, NSGA-II, MO-PSO) through
 * one loop, and BOA*'s exact front. When the planners gain a common driver,
 * this file is the one to switch to it.
 */
#include <math.h>
#include <stdlib.h>

#include "bench.h"
#include "../cli.h"
#include "imoabc/boa.h"
#include "imoabc/mopso.h"
#include "imoabc/nsga2.h"

/* One worker runs one job at a time: one state of whichever algorithm.
 * Large, so static (one per worker process). */
typedef union {
    imoabc_abc_t abc;
    imoabc_nsga2_t nsga2;
    imoabc_mopso_t mopso;
} state_t;

typedef union {
    imoabc_abc_config_t abc;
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
        imoabc_abc_config_default(&c->abc);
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
        return imoabc_abc_size(&c->abc);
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
        return imoabc_abc_init(&s->abc, &c->abc, g, start, goal, buf, n);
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
        return imoabc_abc_step(&s->abc);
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
        return imoabc_abc_result(&s->abc, res);
    }
}

/* Fill rec from a finished planner's result. */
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
    st = bench_front_hv(rec->front, rec->count, m->ideal, m->nadir, &rec->hv);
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

/* Every algorithm is driven alike: init, then steps until the planner is
 * done (or the step cap). With an evaluation budget the run stops at the
 * first step that reaches it; the caller sets the iteration cap to where
 * the budget is expected to run out, since schedules (MO-PSO's inertia and
 * mutation) are paced by the cap. */
imoabc_status_t bench_run_planner(const map_t *m, const job_t *j, record_t *rec, void **work,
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
    t0 = imoabc_cli_mono_s();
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
    rec->time_s = imoabc_cli_mono_s() - t0;
    if (st != IMOABC_ERR_DONE && st != IMOABC_OK) {
        return st;
    }
    st = state_result(k, &s, &res);
    if (st != IMOABC_OK) {
        return st;
    }
    return record_result(m, &res, rec);
}

int32_t bench_boa_front(const map_t *m, imoabc_objectives_t *out, int32_t cap)
{
    imoabc_boa_config_t bc;
    imoabc_boa_t *boa = malloc(sizeof *boa);
    imoabc_boa_stats_t br;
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
    if (st != IMOABC_ERR_DONE || imoabc_boa_stats(boa, &br) != IMOABC_OK) {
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
