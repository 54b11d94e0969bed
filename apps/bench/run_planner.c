/*
 * apps/bench/run_planner.c - the one place imoabc-bench runs a planner: any
 * algorithm of a job (IMO-ABC and its ablations, NSGA-II, MO-PSO) through
 * the planner driver (imoabc/run.h), and BOA*'s exact front through it too.
 */
#include <math.h>
#include <stdlib.h>

#include "bench.h"
#include "../cli.h"
#include "imoabc/boa.h"
#include "imoabc/run.h"
#include "imoabc/search.h"

/* The search configuration of job j on map m: its algorithm (IMO-ABC, its
 * ablations and its improvement switches share one), its population, budget and seed, the map's
 * nadir. */
static void configure(const map_t *m, const job_t *j, imoabc_search_config_t *c)
{
    switch (j->algo) {
    case ALG_NSGA2:
        (void)imoabc_search_config_default(c, IMOABC_ALGO_NSGA2);
        c->u.nsga2.seed = j->seed;
        c->u.nsga2.max_iterations = j->iterations;
        c->u.nsga2.has_nadir = 1;
        c->u.nsga2.nadir = m->nadir;
        break;
    case ALG_MOPSO:
        (void)imoabc_search_config_default(c, IMOABC_ALGO_MOPSO);
        c->u.mopso.seed = j->seed;
        c->u.mopso.max_iterations = j->iterations;
        c->u.mopso.has_nadir = 1;
        c->u.mopso.nadir = m->nadir;
        break;
    default:
        (void)imoabc_search_config_default(c, IMOABC_ALGO_ABC);
        c->u.abc.population = j->population;
        c->u.abc.limit = j->limit;
        c->u.abc.k_min = j->k_min;
        c->u.abc.k_max = j->k_max;
        c->u.abc.max_iterations = j->iterations;
        c->u.abc.seed = j->seed;
        c->u.abc.ablation = j->algo == ALG_NH   ? IMOABC_ABLATE_NH
                            : j->algo == ALG_NV ? IMOABC_ABLATE_NV
                            : j->algo == ALG_NG ? IMOABC_ABLATE_NG
                                                : 0u;
        /* The paper's algorithm (the studies of its tables) unless a job
         * names improvement switches. */
        c->u.abc.paper = 0;
        c->u.abc.improve = j->algo == ALG_ONLOOKER   ? IMOABC_IMPROVE_ONLOOKER
                           : j->algo == ALG_ARCHIVE  ? IMOABC_IMPROVE_ARCHIVE
                           : j->algo == ALG_VARLEN   ? IMOABC_IMPROVE_VARLEN
                           : j->algo == ALG_POLISH   ? IMOABC_IMPROVE_POLISH
                           : j->algo == ALG_GRID_SEEDS ? IMOABC_IMPROVE_GRID_SEEDS
                           : j->algo == ALG_IMPROVED ? IMOABC_IMPROVE_ALL
                           : j->algo == ALG_NO_ONLOOKER
                               ? IMOABC_IMPROVE_ALL & ~IMOABC_IMPROVE_ONLOOKER
                           : j->algo == ALG_NO_ARCHIVE
                               ? IMOABC_IMPROVE_ALL & ~IMOABC_IMPROVE_ARCHIVE
                           : j->algo == ALG_NO_VARLEN
                               ? IMOABC_IMPROVE_ALL & ~IMOABC_IMPROVE_VARLEN
                           : j->algo == ALG_NO_POLISH
                               ? IMOABC_IMPROVE_ALL & ~IMOABC_IMPROVE_POLISH
                           : j->algo == ALG_NO_GRID_SEEDS
                               ? IMOABC_IMPROVE_ALL & ~IMOABC_IMPROVE_GRID_SEEDS
                               : 0u;
        /* The polish is paced by the run's evaluation budget when it has one. */
        c->u.abc.budget_evaluations = j->eval_budget > 0 ? j->eval_budget : 0;
        c->u.abc.has_nadir = 1;
        c->u.abc.nadir = m->nadir;
        break;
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

/* The driver's clock for a deadline: the monotonic one the times use. */
static double bench_clock(void *user)
{
    (void)user;
    return imoabc_cli_mono_s();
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

/* The progress callback of a traced run: one sample per step, its
 * evaluations and its time since the run's start (before init), and with
 * tr->sample_hv the archive's Hv (the result's, against the map's nadir).
 * Reading the result sorts the archive, work the run would not do: its
 * time is taken out of the samples' times (not out of a deadline, so a
 * deadline run samples no Hv). */
static int32_t trace_step(const imoabc_progress_t *p, void *user)
{
    bench_trace_t *tr = user;
    double now = imoabc_cli_mono_s();

    if (tr->count < BENCH_TRACE_MAX) {
        tr->evaluations[tr->count] = p->evaluations;
        tr->time_s[tr->count] = now - tr->t0 - tr->overhead_s;
        tr->hv[tr->count] = NAN;
        if (tr->sample_hv) {
            imoabc_result_t res;
            if (imoabc_search_result(tr->search, &res) != IMOABC_OK) {
                return 1; /* stops the run; the caller sees the stop */
            }
            tr->hv[tr->count] = res.hypervolume;
        }
        tr->count++;
    }
    tr->overhead_s += imoabc_cli_mono_s() - now;
    return 0;
}

/* Every algorithm is driven alike, by the driver (imoabc/run.h): until
 * the algorithm is done, or with an evaluation budget until the first step
 * that reaches it; the caller sets the iteration cap to where the budget
 * is expected to run out, since schedules (MO-PSO's inertia and mutation)
 * are paced by the cap. With tr, every step is sampled; with deadline_s >
 * 0, the run has that long from before its init, as the daemon counts a
 * request's deadline (init included). */
static imoabc_status_t run_planner(const map_t *m, const job_t *j, double deadline_s,
                                   bench_trace_t *tr, record_t *rec, void **work,
                                   size_t *work_len)
{
    static imoabc_search_t s; /* large: one per process (worker or study) */
    imoabc_search_config_t c;
    imoabc_run_budget_t budget;
    imoabc_run_report_t rep;
    imoabc_result_t res;
    imoabc_status_t st;
    size_t n;
    double t0;

    if (j->algo < 0 || j->algo >= ALG_COUNT) {
        return IMOABC_ERR_INVAL;
    }
    configure(m, j, &c);
    n = imoabc_search_size(&c, m->grid.width, m->grid.height);
    if (n == 0) {
        return IMOABC_ERR_INVAL;
    }
    if (ensure(work, work_len, n) != 0) {
        return IMOABC_ERR_NOMEM;
    }
    imoabc_run_budget_default(&budget);
    budget.max_evaluations = j->eval_budget > 0 ? j->eval_budget : 0;
    t0 = imoabc_cli_mono_s(); /* the time is of init and the steps */
    st = imoabc_search_init(&s, &c, &m->grid, m->info.start, m->info.goal, *work, n);
    if (st == IMOABC_OK && deadline_s > 0.0) {
        /* What init left of the deadline; 0 still runs the first step. */
        budget.clock = bench_clock;
        budget.deadline_s = fmax(0.0, deadline_s - (imoabc_cli_mono_s() - t0));
    }
    if (st == IMOABC_OK && tr != NULL) {
        imoabc_progress_t p;
        tr->search = &s;
        tr->t0 = t0;
        tr->overhead_s = 0.0;
        tr->count = 0;
        st = imoabc_search_progress(&s, &p);
        if (st == IMOABC_OK) {
            (void)trace_step(&p, tr); /* after init, before the first step */
        }
    }
    if (st == IMOABC_OK) {
        st = imoabc_run(&s, &budget, tr != NULL ? trace_step : NULL, tr, &rep);
    }
    rec->time_s = imoabc_cli_mono_s() - t0;
    if (st != IMOABC_OK) {
        return st;
    }
    st = imoabc_search_result(&s, &res);
    if (st != IMOABC_OK) {
        return st;
    }
    if (tr != NULL) {
        tr->stop = (int32_t)rep.stop;
        tr->last_step_s = rep.last_step_s;
        tr->search = NULL;
        if (rep.stop == IMOABC_RUN_CALLBACK) {
            return IMOABC_ERR_STATE; /* a result the callback could not read */
        }
    }
    return record_result(m, &res, rec);
}

imoabc_status_t bench_run_planner(const map_t *m, const job_t *j, record_t *rec, void **work,
                                  size_t *work_len)
{
    return run_planner(m, j, 0.0, NULL, rec, work, work_len);
}

imoabc_status_t bench_run_traced(const map_t *m, const job_t *j, double deadline_s,
                                 bench_trace_t *tr, record_t *rec, void **work, size_t *work_len)
{
    if (tr == NULL || !(deadline_s >= 0.0) || !isfinite(deadline_s)) {
        return IMOABC_ERR_INVAL;
    }
    return run_planner(m, j, deadline_s, tr, rec, work, work_len);
}

/* BOA*'s exact front, through the driver like every run, then read whole
 * with imoabc_boa_front (it may hold more paths than a result's archive). */
int32_t bench_boa_front(const map_t *m, imoabc_objectives_t *out, int32_t cap)
{
    imoabc_search_config_t c;
    imoabc_search_t *s = malloc(sizeof *s);
    imoabc_run_budget_t budget;
    imoabc_run_report_t rep;
    imoabc_boa_stats_t br;
    imoabc_path_t *paths = NULL;
    void *buf = NULL;
    size_t n;
    int32_t count = -1, i;
    imoabc_status_t st;

    (void)imoabc_search_config_default(&c, IMOABC_ALGO_BOA);
    n = imoabc_search_size(&c, m->grid.width, m->grid.height);
    buf = n ? malloc(n) : NULL;
    if (s == NULL || buf == NULL) {
        goto out;
    }
    imoabc_run_budget_default(&budget);
    st = imoabc_search_init(s, &c, &m->grid, m->info.start, m->info.goal, buf, n);
    if (st == IMOABC_OK) {
        st = imoabc_run(s, &budget, NULL, NULL, &rep);
    }
    if (st != IMOABC_OK || rep.stop != IMOABC_RUN_DONE ||
        imoabc_boa_stats(&s->u.boa, &br) != IMOABC_OK) {
        goto out;
    }
    paths = malloc(((size_t)br.solutions + 1) * sizeof *paths);
    if (paths == NULL ||
        imoabc_boa_front(&s->u.boa, paths, br.solutions + 1, &count) != IMOABC_OK ||
        count > cap) {
        count = -1;
        goto out;
    }
    for (i = 0; i < count; ++i) {
        out[i] = paths[i].obj;
    }
out:
    free(paths);
    free(buf);
    free(s);
    return count;
}

/* The length reference: the exact any-angle shortest path on the map's grid
 * (an upper bound only for a fractional robot radius: st->exact). */
imoabc_status_t bench_anyangle(const map_t *m, imoabc_anyangle_stats_t *st)
{
    size_t n = imoabc_anyangle_size(m->grid.width, m->grid.height);
    imoabc_path_t *p = malloc(sizeof *p);
    void *buf = n ? malloc(n) : NULL;
    imoabc_status_t rc = IMOABC_ERR_NOMEM;

    if (p != NULL && buf != NULL) {
        rc = imoabc_anyangle_shortest(&m->grid, m->info.start, m->info.goal, buf, n, p, st);
    }
    free(buf);
    free(p);
    return rc;
}
