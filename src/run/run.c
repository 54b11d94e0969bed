/*
 * run.c - the planner driver (see imoabc/run.h): the one loop that steps a
 * search, for every program of the project.
 */
#include "imoabc/run.h"

#include <math.h>
#include <stddef.h>

void imoabc_run_budget_default(imoabc_run_budget_t *b)
{
    if (b == NULL) {
        return;
    }
    b->max_iterations = 0;
    b->max_evaluations = 0;
    b->deadline_s = 0.0;
    b->clock = NULL;
    b->clock_user = NULL;
    b->seed_share = 0.5;
}

const char *imoabc_run_stop_str(imoabc_run_stop_t stop)
{
    switch (stop) {
    case IMOABC_RUN_DONE: return "done";
    case IMOABC_RUN_ITERATIONS: return "iterations";
    case IMOABC_RUN_EVALUATIONS: return "evaluations";
    case IMOABC_RUN_DEADLINE: return "deadline";
    case IMOABC_RUN_CALLBACK: return "callback";
    case IMOABC_RUN_ERROR: return "error";
    }
    return "?";
}

static double read_clock(const imoabc_run_budget_t *b)
{
    return b->clock != NULL ? b->clock(b->clock_user) : 0.0;
}

/* Why the run stops after a step that returned st, or -1 to go on. */
static int32_t stop_after(const imoabc_run_budget_t *b, imoabc_status_t st, int32_t cb_stop,
                          const imoabc_progress_t *p, double now, double last, double t0)
{
    if (st == IMOABC_ERR_DONE) {
        return IMOABC_RUN_DONE;
    }
    if (st != IMOABC_OK) {
        return IMOABC_RUN_ERROR;
    }
    if (cb_stop) {
        return IMOABC_RUN_CALLBACK;
    }
    if (b->max_iterations > 0 && p->iteration >= b->max_iterations) {
        return IMOABC_RUN_ITERATIONS;
    }
    if (b->max_evaluations > 0 && p->evaluations >= b->max_evaluations) {
        return IMOABC_RUN_EVALUATIONS;
    }
    if (b->clock != NULL && now + last - t0 >= b->deadline_s) {
        return IMOABC_RUN_DEADLINE;
    }
    return -1;
}

imoabc_status_t imoabc_run(imoabc_search_t *s, const imoabc_run_budget_t *b,
                           imoabc_step_fn on_step, void *user, imoabc_run_report_t *rep)
{
    imoabc_run_report_t r;
    double t0, now;
    int32_t why = -1, cut = 0;

    if (s == NULL || b == NULL || b->max_iterations < 0 || b->max_evaluations < 0 ||
        !(b->deadline_s >= 0.0) || !isfinite(b->deadline_s) || !(b->seed_share >= 0.0) ||
        !(b->seed_share <= 1.0)) {
        return IMOABC_ERR_INVAL;
    }
    r.steps = 0;
    r.last_step_s = 0.0;
    r.status = IMOABC_OK;
    t0 = now = read_clock(b);
    /* Every step does a bounded unit of work and every search ends (its
     * iteration bound, BOA*'s finite graph), so the loop ends. */
    while (why < 0) {
        double before = now;
        int32_t cb_stop = 0;
        r.status = imoabc_search_step(s);
        r.steps += 1;
        now = read_clock(b);
        r.last_step_s = now - before;
        if (!cut && r.status == IMOABC_OK && b->clock != NULL && b->deadline_s > 0.0 &&
            now - t0 >= b->seed_share * b->deadline_s) {
            /* The grid seeds' share of the deadline is spent (a no-op for
             * every other search and state). */
            cut = 1;
            r.status = imoabc_search_grid_seeds_cut(s, IMOABC_GRID_SEEDS_CUT_SHARE);
        }
        if (imoabc_search_progress(s, &r.progress) != IMOABC_OK) {
            r.progress.phase = IMOABC_PHASE_INIT;
            r.progress.iteration = 0;
            r.progress.evaluations = 0;
            r.progress.archive_count = 0;
            r.progress.error = r.status;
        }
        if (on_step != NULL && (r.status == IMOABC_OK || r.status == IMOABC_ERR_DONE)) {
            cb_stop = on_step(&r.progress, user) != 0;
        }
        why = stop_after(b, r.status, cb_stop, &r.progress, now, r.last_step_s, t0);
    }
    if (why != IMOABC_RUN_ERROR) {
        /* A run that stops while IMO-ABC's grid seeds' BOA* still runs keeps
         * what it found (a no-op otherwise). */
        imoabc_grid_seeds_info_t g;
        int32_t running = imoabc_search_grid_seeds(s, &g) == IMOABC_OK &&
                          g.state == IMOABC_GRID_SEEDS_RUNNING;
        imoabc_status_t cs = imoabc_search_grid_seeds_cut(s, IMOABC_GRID_SEEDS_CUT_STOP);
        if (cs != IMOABC_OK) {
            r.status = cs;
            why = IMOABC_RUN_ERROR;
        } else if (running && imoabc_search_progress(s, &r.progress) == IMOABC_OK) {
            /* The report counts what the cut seeded, and its time. */
            now = read_clock(b);
        }
    }
    r.stop = (imoabc_run_stop_t)why;
    r.elapsed_s = now - t0;
    if (rep != NULL) {
        *rep = r;
    }
    return r.stop == IMOABC_RUN_ERROR ? r.status : IMOABC_OK;
}
