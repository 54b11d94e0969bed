/* progress.c - the step protocol the population planners share. */
#include "core/progress.h"

void imoabc_steps_start(imoabc_steps_t *p)
{
    p->phase = IMOABC_PHASE_INIT;
    p->iteration = 0;
    p->failed = IMOABC_OK;
}

imoabc_status_t imoabc_steps_gate(const imoabc_steps_t *p)
{
    if (p->phase == IMOABC_PHASE_DONE) {
        return IMOABC_ERR_DONE;
    }
    return p->failed;
}

imoabc_status_t imoabc_steps_init_done(imoabc_steps_t *p, imoabc_status_t st)
{
    if (st != IMOABC_OK) {
        p->failed = st;
    }
    return st;
}

void imoabc_steps_search(imoabc_steps_t *p, imoabc_front_t *front)
{
    imoabc_front_record(front, 0);
    p->phase = IMOABC_PHASE_SEARCH;
}

imoabc_status_t imoabc_steps_iteration_done(imoabc_steps_t *p, imoabc_status_t st,
                                            imoabc_front_t *front, int32_t max_iterations)
{
    if (st != IMOABC_OK) {
        p->failed = st;
        return st;
    }
    p->iteration += 1;
    imoabc_front_record(front, p->iteration);
    if (p->iteration >= max_iterations) {
        p->phase = IMOABC_PHASE_DONE;
        return IMOABC_ERR_DONE;
    }
    return IMOABC_OK;
}

void imoabc_steps_report(const imoabc_steps_t *p, const imoabc_front_t *front,
                         imoabc_progress_t *out)
{
    out->phase = p->phase;
    out->iteration = p->iteration;
    out->evaluations = front->evaluations;
    out->archive_count = front->archive.count;
    out->error = p->failed;
}

imoabc_status_t imoabc_steps_result(const imoabc_steps_t *p, imoabc_front_t *front,
                                    imoabc_result_t *res)
{
    return imoabc_front_result(front, p->iteration, p->phase != IMOABC_PHASE_INIT, res);
}
