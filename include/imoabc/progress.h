/*
 * imoabc/progress.h - how far a search has got, the same read-out for
 * every algorithm of the core (IMO-ABC, NSGA-II, MO-PSO, BOA*).
 *
 * Use:
 *   imoabc_progress_t p;
 *   imoabc_nsga2_progress(&ga, &p);   -- or imoabc_search_progress(&s, &p)
 *   if (p.phase == IMOABC_PHASE_DONE || p.evaluations >= budget) ...
 *
 * Each algorithm's _progress copies the numbers out of its state, which the
 * caller owns; nothing points into the state. Errors of every _progress:
 * INVAL (a NULL argument), STATE (a zeroed state or one whose init failed).
 */
#ifndef IMOABC_PROGRESS_H
#define IMOABC_PROGRESS_H

#include <stdint.h>

#include "imoabc/status.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef enum {
    IMOABC_PHASE_INIT = 0,   /* preparing: the initial population, or BOA*'s
                                per-cell arrays and heuristic */
    IMOABC_PHASE_SEARCH = 1, /* iterating (BOA*: expanding labels) */
    IMOABC_PHASE_DONE = 2    /* max_iterations reached (BOA*: front complete,
                                or no path exists) */
} imoabc_phase_t;

typedef struct {
    imoabc_phase_t phase;
    int32_t iteration;     /* search iterations completed (BOA*: 0) */
    int64_t evaluations;   /* objective evaluations of whole paths so far
                              (BOA*: labels expanded, its unit of work) */
    int32_t archive_count; /* non-dominated paths held (BOA*: solutions found) */
    imoabc_status_t error; /* the error that stopped the search for good
                              (sticky), else IMOABC_OK */
} imoabc_progress_t;

/* The step bookkeeping of the population planners, inside their states.
 * Internal: read it through the algorithm's _progress. */
typedef struct {
    imoabc_phase_t phase;
    int32_t iteration;      /* search iterations done */
    imoabc_status_t failed; /* sticky error of a failed step */
} imoabc_steps_t;

#ifdef __cplusplus
}
#endif

#endif /* IMOABC_PROGRESS_H */
