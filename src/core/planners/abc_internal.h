/*
 * core/planners/abc_internal.h - what abc.c (initialisation, steps) and
 * abc_search.c (the search stages) of IMO-ABC share; internal.
 */
#ifndef IMOABC_CORE_ABC_INTERNAL_H
#define IMOABC_CORE_ABC_INTERNAL_H

#include "core/operators/operators.h"
#include "imoabc/abc.h"
#include "imoabc/front.h"

/* Scratch paths: candidate, crossing child, second child, seed spare. */
#define WORK_PATHS 4

/* Summaries of each segment of a path, one block per source and work path. */
#define PATH_SEGS (IMOABC_MAX_PATH_POINTS - 1)

static inline imoabc_ops_t ops_of(imoabc_abc_t *pl)
{
    imoabc_ops_t o;
    imoabc_ops_init(&o, pl->grid, &pl->rng, pl->start, pl->goal, &pl->front.cache);
    return o;
}

/* Segment summaries of source i and of work path w. */
static inline imoabc_seg_summary_t *pop_sums(const imoabc_abc_t *pl, int32_t i)
{
    return pl->sums + (size_t)i * PATH_SEGS;
}

static inline imoabc_seg_summary_t *work_sums(const imoabc_abc_t *pl, int32_t w)
{
    return pl->sums + (size_t)(pl->cfg.population + w) * PATH_SEGS;
}

/* A path with its summaries. */
static inline void copy_summed(imoabc_path_t *dst, imoabc_seg_summary_t *dst_sums,
                        const imoabc_path_t *src, const imoabc_seg_summary_t *src_sums)
{
    int32_t k;

    imoabc_path_copy(dst, src);
    for (k = 0; k + 1 < src->count; ++k) {
        dst_sums[k] = src_sums[k];
    }
}

/* Evaluate a new path (its segments traced, through the cache), keep its
 * summaries in sums and offer it to the archive. Operators keep paths
 * feasible, so a collision here would be a bug: it is reported, not hidden. */
static inline imoabc_status_t evaluate(imoabc_abc_t *pl, imoabc_path_t *p, imoabc_seg_summary_t *sums)
{
    return imoabc_front_evaluate(&pl->front, pl->grid, p, sums);
}

/* Evaluate a candidate from the summaries its operators kept, and offer it. */
static inline imoabc_status_t evaluate_summed(imoabc_abc_t *pl, imoabc_path_t *p,
                                       const imoabc_seg_summary_t *sums)
{
    return imoabc_front_offer_summed(&pl->front, p, sums);
}

/* A random path (the NH ablation), by a pure random tree where a random
 * walk cannot reach. */
imoabc_status_t imoabc_abc_make_random(imoabc_abc_t *pl, imoabc_path_t *out);

/* One new solution by the hybrid strategy: method h_i with probability
 * AT_i / Ps (Step 4 of 3.2 spread over the population), then the
 * path-shortening of Algorithm 1 step 2. */
imoabc_status_t imoabc_abc_make_hybrid(imoabc_abc_t *pl, int32_t use_rrt, imoabc_path_t *out);

/* POLISH (abc_polish.c): 1 when the run is in the last polish_share of its
 * budget, where an iteration is a polish step instead of the search stages. */
int32_t imoabc_abc_polishing(const imoabc_abc_t *pl);

/* One polish step: moves on archive members for up to 2 x population
 * evaluations, the number spent in *used (0 when no member has a waypoint
 * or every move is blocked). Errors: an evaluation's (a bug, as in the
 * stages). */
imoabc_status_t imoabc_abc_polish(imoabc_abc_t *pl, int64_t *used);

/* One search iteration: Algorithm 1's employed, onlooker and scout stages. */
imoabc_status_t imoabc_abc_iterate(imoabc_abc_t *pl);

#endif /* IMOABC_CORE_ABC_INTERNAL_H */
