/*
 * core/progress.h - the step protocol that IMO-ABC, NSGA-II and MO-PSO
 * share; internal.
 *
 * A step does one unit of work: while initialising, one initial solution;
 * afterwards one search iteration, whose archive's hypervolume is recorded.
 * A step that fails leaves its error sticky: every later step returns it.
 * After max_iterations the phase is DONE and steps return IMOABC_ERR_DONE.
 */
#ifndef IMOABC_CORE_PROGRESS_H
#define IMOABC_CORE_PROGRESS_H

#include <stdint.h>

#include "imoabc/front.h"
#include "imoabc/progress.h"

/* A planner that has not stepped yet. */
void imoabc_steps_start(imoabc_steps_t *p);

/* What a step returns before it does any work: IMOABC_ERR_DONE after the
 * last iteration, the sticky error of an earlier failed step, else
 * IMOABC_OK, and the step goes on. */
imoabc_status_t imoabc_steps_gate(const imoabc_steps_t *p);

/* Settles an initialisation step whose work returned st; returns st. */
imoabc_status_t imoabc_steps_init_done(imoabc_steps_t *p, imoabc_status_t st);

/* Ends initialisation: front records the initial population's Hv as
 * iteration 0, and the search begins. */
void imoabc_steps_search(imoabc_steps_t *p, imoabc_front_t *front);

/* Settles a search iteration whose work returned st: an error sticks and is
 * returned; else the iteration counts, front records its Hv, and the last
 * of max_iterations ends the search (IMOABC_ERR_DONE). */
imoabc_status_t imoabc_steps_iteration_done(imoabc_steps_t *p, imoabc_status_t st,
                                            imoabc_front_t *front, int32_t max_iterations);

/* The result of a population planner: its front's, with the iterations
 * done and their Hv record (recorded unless still initialising). */
imoabc_status_t imoabc_steps_result(const imoabc_steps_t *p, imoabc_front_t *front,
                                    imoabc_result_t *res);

/* The public read-out of a population planner: its steps and its front. */
void imoabc_steps_report(const imoabc_steps_t *p, const imoabc_front_t *front,
                         imoabc_progress_t *out);

#endif /* IMOABC_CORE_PROGRESS_H */
