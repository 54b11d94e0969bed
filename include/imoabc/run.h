/*
 * imoabc/run.h - the planner driver: runs any search of imoabc/search.h
 * under a budget, and says why it stopped. Part of libimoabc, not of the
 * freestanding core: it calls the caller's clock and callback, nothing else.
 *
 * Use:
 *   imoabc_run_budget_t b;
 *   imoabc_run_budget_default(&b);            -- no limits: the algorithm's own end
 *   b.deadline_s = 0.5; b.clock = my_clock;   -- a clock in seconds, monotonic
 *   imoabc_run_report_t rep;
 *   st = imoabc_run(&search, &b, on_step, user, &rep);
 *   imoabc_search_result(&search, &res);      -- the best so far, whatever stopped it
 *
 * The driver steps the search (imoabc_search_step) until one of these,
 * tested after every step in this order:
 *   ERROR        the step failed (rep.status holds why; imoabc_run returns it)
 *   DONE         the algorithm finished (its own max_iterations, BOA*'s front)
 *   CALLBACK     the callback, given the progress after the step, returned
 *                nonzero
 *   ITERATIONS   max_iterations iterations are done (0: no such limit)
 *   EVALUATIONS  max_evaluations objective evaluations are done (0: none);
 *                a step is never cut, so a run ends within one step of it
 *   DEADLINE     another step as long as the last one would end at or past
 *                deadline_s seconds after imoabc_run began (never without a
 *                clock). The first step always runs.
 * With a deadline, IMO-ABC's grid seeds get seed_share of it: after the
 * first step past that share the driver ends their BOA* and seeds what it
 * found (imoabc_search_grid_seeds_cut); so does a run that stops for any
 * other reason but an error while BOA* runs (up to grid_seeds + 1
 * evaluations after the stop, in rep's progress and elapsed time), a run
 * whose sampling found no path included. Such a run is not cut at the
 * share: BOA* is then its only chance.
 * The callback runs after every step that did not fail, the last one
 * included, before these tests. So a run that stopped early still has a
 * result: the archive of the steps that ran.
 *
 * For BOA*, iterations stay 0 (max_iterations never applies) and
 * evaluations count expanded labels, its unit of work.
 *
 * Ownership: the driver keeps nothing; the search, budget and report belong
 * to the caller, user is passed through untouched. Errors: INVAL (NULL
 * search or budget, a negative limit, a negative, infinite or NaN
 * deadline, a seed_share outside [0, 1]; then no step runs and rep is left as it was), a step's error
 * (then rep.stop is ERROR), STATE for a search that was not initialised.
 */
#ifndef IMOABC_RUN_H
#define IMOABC_RUN_H

#include <stdint.h>

#include "imoabc/progress.h"
#include "imoabc/search.h"
#include "imoabc/status.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Seconds on a monotonic clock of the caller's (any origin). */
typedef double (*imoabc_clock_fn)(void *clock_user);

/* Called after every step with the progress; nonzero stops the run. */
typedef int32_t (*imoabc_step_fn)(const imoabc_progress_t *p, void *user);

typedef struct {
    int32_t max_iterations;  /* stop after this many iterations; 0 = the algorithm's own [0] */
    int64_t max_evaluations; /* stop once this many evaluations are done; 0 = none [0] */
    double deadline_s;       /* seconds from the start of the run, read on clock [0] */
    imoabc_clock_fn clock;   /* NULL = no deadline [NULL] */
    void *clock_user;        /* passed to clock [NULL] */
    double seed_share;       /* IMO-ABC's grid seeds (gridseed.h): once this share of
                                deadline_s, in [0, 1], has passed, a BOA* still running is
                                cut short and what it found seeded, so that it never takes
                                a short deadline whole [0.5] */
} imoabc_run_budget_t;

typedef enum {
    IMOABC_RUN_DONE = 0,
    IMOABC_RUN_ITERATIONS = 1,
    IMOABC_RUN_EVALUATIONS = 2,
    IMOABC_RUN_DEADLINE = 3,
    IMOABC_RUN_CALLBACK = 4,
    IMOABC_RUN_ERROR = 5
} imoabc_run_stop_t;

typedef struct {
    imoabc_run_stop_t stop;     /* why the run stopped */
    imoabc_status_t status;     /* the last step's status (OK, DONE or the error) */
    int64_t steps;              /* steps taken */
    double elapsed_s;           /* clock time from start to the end of the last step;
                                   0 without a clock */
    double last_step_s;         /* clock time from the end of the step before (after
                                   its callback) to the end of the last step: one
                                   step and one callback, what the next would cost;
                                   0 without a clock */
    imoabc_progress_t progress; /* after the last step */
} imoabc_run_report_t;

/* No limits: the algorithm's own end, no deadline. */
void imoabc_run_budget_default(imoabc_run_budget_t *b);

/* A short name of a stop reason ("done", "iterations", "evaluations",
 * "deadline", "callback", "error"); never NULL. */
const char *imoabc_run_stop_str(imoabc_run_stop_t stop);

/* Run s (initialised by imoabc_search_init) under b, calling on_step (may
 * be NULL) after every step; the report goes to rep (may be NULL). Returns
 * OK when the run stopped for any reason but an error (see above). */
imoabc_status_t imoabc_run(imoabc_search_t *s, const imoabc_run_budget_t *b,
                           imoabc_step_fn on_step, void *user, imoabc_run_report_t *rep);

#ifdef __cplusplus
}
#endif

#endif /* IMOABC_RUN_H */
