/*
 * abc_search.c - IMO-ABC's search iteration (paper Algorithm 1, steps
 * 5-16): the employed stage (neighbourhood search and greedy selection),
 * the onlooker stage (crossing with a chosen source), the counters of
 * non-updating iterations and the scout stage (global search, eq. 3.4).
 * The improvement switches (cfg.improve, docs/improved.md) act in
 * neighbour, greedy_select, employed_stage and onlooker_stage, and the
 * polish (abc_polish.c) takes over in imoabc_abc_iterate; with improve = 0
 * every draw and every choice is the paper's.
 */
#include "imoabc/abc.h"

#include <math.h>

#include "core/internal.h"
#include "core/operators/operators.h"
#include "core/planners/abc_internal.h"

/* Fixed neighbourhood radius of the NV ablation, in cells. */
#define NV_RADIUS_CELLS 3.0

/* Replace source i by candidate c when c dominates it (steps 7-8). The
 * counter of non-updating iterations is settled once per iteration, in
 * count_stagnation: Lm counts iterations (paper 4.3), not failed trials. */
static void greedy_select(imoabc_abc_t *pl, int32_t i, const imoabc_path_t *c,
                          const imoabc_seg_summary_t *c_sums)
{
    imoabc_abc_source_t *s = &pl->pop[i];

    /* ARCHIVE: a candidate that has just joined the archive (it was offered
     * when evaluated) is a new trade-off, kept although it does not beat
     * its own source, unless the source dominates it. */
    if (imoabc_dominates(&c->obj, &s->path.obj) ||
        ((pl->cfg.improve & IMOABC_IMPROVE_ARCHIVE) && pl->front.last_inserted &&
         !imoabc_dominates(&s->path.obj, &c->obj))) {
        copy_summed(&s->path, pop_sums(pl, i), c, c_sums);
        s->updated = 1;
    }
}

/* Step 10: one more non-updating iteration for every source that neither
 * stage improved. */
static void count_stagnation(imoabc_abc_t *pl)
{
    int32_t i;

    for (i = 0; i < pl->cfg.population; ++i) {
        imoabc_abc_source_t *s = &pl->pop[i];
        s->trials = s->updated ? 0 : s->trials + 1;
        s->updated = 0;
    }
}

/* Neighbourhood search of steps 6-12 on candidate c (in place), keeping
 * its summaries. */
static void neighbour(imoabc_abc_t *pl, imoabc_path_t *c, imoabc_seg_summary_t *c_sums)
{
    imoabc_ops_t o = ops_of(pl);

    if (pl->cfg.ablation & IMOABC_ABLATE_NV) {
        (void)imoabc_op_fixed_move(&o, c, c_sums, NV_RADIUS_CELLS * pl->grid->resolution,
                                   pl->cfg.vns_tries);
    } else {
        /* eq. 3.3 with Ic counted from 1 to Imax. */
        double kl = pl->cfg.k_min + (pl->cfg.k_max - pl->cfg.k_min) *
                                        (double)(pl->progress.iteration + 1) /
                                        (double)pl->cfg.max_iterations;
        (void)imoabc_op_vns(&o, c, c_sums, kl, pl->cfg.vns_tries, pl->cfg.shorten_prob);
    }
    if (pl->cfg.improve & IMOABC_IMPROVE_VARLEN) {
        /* A waypoint more or one fewer, then the safe string-pull. */
        double u = imoabc_rng_uniform(&pl->rng);
        if (u < pl->cfg.insert_prob) {
            (void)imoabc_op_insert(&o, c, c_sums, pl->cfg.vns_tries);
        } else if (u < pl->cfg.insert_prob + pl->cfg.delete_prob) {
            (void)imoabc_op_delete(&o, c, c_sums);
        }
        (void)imoabc_op_string_pull(&o, c, c_sums);
    }
}

/* The local search of candidate c for source i, its evaluation and the
 * greedy selection (Algorithm 1 steps 6-8), as both stages end. */
static imoabc_status_t search_and_select(imoabc_abc_t *pl, int32_t i, imoabc_path_t *c,
                                         imoabc_seg_summary_t *cs)
{
    imoabc_status_t st;

    neighbour(pl, c, cs);
    st = evaluate_summed(pl, c, cs);
    if (st == IMOABC_OK) {
        greedy_select(pl, i, c, cs);
    }
    return st;
}

static imoabc_status_t employed_stage(imoabc_abc_t *pl)
{
    imoabc_ops_t o = ops_of(pl);
    int32_t i, n = pl->cfg.population;

    for (i = 0; i < n; ++i) {
        imoabc_path_t *c = &pl->work[0];
        imoabc_seg_summary_t *cs = work_sums(pl, 0);
        int32_t j = (i + 1) % n;
        imoabc_status_t st;
        int32_t crossed;
        /* Path-crossing with the adjacent source (ARCHIVE: at times with a
         * random archive member), then the local search. */
        if ((pl->cfg.improve & IMOABC_IMPROVE_ARCHIVE) && pl->front.archive.count > 0 &&
            imoabc_rng_uniform(&pl->rng) < pl->cfg.cross_archive) {
            const imoabc_archive_t *ar = &pl->front.archive;
            crossed = imoabc_op_cross_resummed(
                &o, &pl->pop[i].path, &ar->slots[imoabc_rng_below(&pl->rng, (uint32_t)ar->count)],
                c, cs);
        } else {
            crossed = imoabc_op_cross(&o, &pl->pop[i].path, pop_sums(pl, i), &pl->pop[j].path,
                                      pop_sums(pl, j), c, cs);
        }
        if (!crossed) {
            copy_summed(c, cs, &pl->pop[i].path, pop_sums(pl, i));
        }
        st = search_and_select(pl, i, c, cs);
        if (st != IMOABC_OK) {
            return st;
        }
    }
    return IMOABC_OK;
}

static imoabc_status_t onlooker_stage(imoabc_abc_t *pl)
{
    int32_t i, n = pl->cfg.population;

    for (i = 0; i < n; ++i) {
        imoabc_path_t *c = &pl->work[0];
        imoabc_seg_summary_t *cs = work_sums(pl, 0);
        imoabc_status_t st;
        int32_t k = (int32_t)imoabc_rng_below(&pl->rng, (uint32_t)(n - 1));
        int32_t s = i;
        k = k >= i ? k + 1 : k; /* a solution other than i */
        if (imoabc_dominates(&pl->pop[k].path.obj, &pl->pop[i].path.obj)) {
            if (pl->cfg.improve & IMOABC_IMPROVE_ONLOOKER) {
                s = k; /* the better source gets the trial; i stays as it is */
            } else {
                /* Step 16: the better of i and k becomes the current solution i. */
                copy_summed(&pl->pop[i].path, pop_sums(pl, i), &pl->pop[k].path,
                            pop_sums(pl, k));
                pl->pop[i].updated = 1;
            }
        }
        copy_summed(c, cs, &pl->pop[s].path, pop_sums(pl, s));
        st = search_and_select(pl, s, c, cs);
        if (st != IMOABC_OK) {
            return st;
        }
    }
    return IMOABC_OK;
}

/* Global search (3.6, eq. 3.4): cross the archive's longest and least safe
 * members both ways, offer both children, and keep the better by dominance
 * in out, with its summaries in out_sums. *crossed is 0 when the archive
 * has no two extremes or they cannot be crossed. A child that does not
 * evaluate is a bug, reported as evaluate's status. */
static imoabc_status_t cross_extremes(imoabc_abc_t *pl, imoabc_path_t *out,
                                      imoabc_seg_summary_t *out_sums, int32_t *crossed)
{
    imoabc_ops_t o = ops_of(pl);
    imoabc_path_t *c2 = &pl->work[2];
    imoabc_seg_summary_t *c2_sums = work_sums(pl, 2);
    imoabc_status_t st = IMOABC_OK;
    int32_t lm, sm, ok1, ok2;

    const imoabc_archive_t *ar = &pl->front.archive;

    *crossed = 0;
    if (ar->count < 2 || imoabc_archive_extremes(ar, &lm, &sm) != IMOABC_OK || lm == sm) {
        return IMOABC_OK;
    }
    ok1 = imoabc_op_cross(&o, &ar->slots[lm], NULL, &ar->slots[sm], NULL, out, NULL);
    ok2 = imoabc_op_cross(&o, &ar->slots[sm], NULL, &ar->slots[lm], NULL, c2, NULL);
    /* Both children are offered, as every evaluated candidate is: the one
     * not kept may still be non-dominated. (Crossing read the archive's
     * members; it is only changed after both children exist.) */
    if (ok1) {
        st = evaluate(pl, out, out_sums);
    }
    if (ok2 && st == IMOABC_OK) {
        st = evaluate(pl, c2, c2_sums);
    }
    if (st != IMOABC_OK) {
        return st;
    }
    if (ok2 && (!ok1 || imoabc_dominates(&c2->obj, &out->obj) ||
                (!imoabc_dominates(&out->obj, &c2->obj) && imoabc_rng_uniform(&pl->rng) < 0.5))) {
        copy_summed(out, out_sums, c2, c2_sums);
    }
    *crossed = ok1 || ok2;
    return IMOABC_OK;
}

static imoabc_status_t scout_stage(imoabc_abc_t *pl)
{
    int32_t i, n = pl->cfg.population;

    for (i = 0; i < n; ++i) {
        imoabc_path_t *c = &pl->work[1];
        imoabc_seg_summary_t *cs = work_sums(pl, 1);
        imoabc_status_t st = IMOABC_OK;
        int32_t crossed = 0;
        if (pl->pop[i].trials < pl->cfg.limit) {
            continue;
        }
        if (pl->cfg.ablation & IMOABC_ABLATE_NG) {
            st = pl->rescued ? IMOABC_ERR_NO_PATH : imoabc_abc_make_random(pl, c);
        } else {
            if (imoabc_rng_uniform(&pl->rng) >= 0.5) {
                st = cross_extremes(pl, c, cs, &crossed);
            }
            if (st == IMOABC_OK && !crossed && pl->rescued) {
                /* The sampling found no path in this run: do not ask it
                 * again; the source stays and is tried later. */
                st = IMOABC_ERR_NO_PATH;
            } else if (st == IMOABC_OK && !crossed) {
                /* Hybrid initialisation, each method with its eq. 3.2 share. */
                int32_t use_rrt = imoabc_rng_uniform(&pl->rng) *
                                      (double)(pl->at_rrt + pl->at_seg) <
                                  (double)pl->at_rrt;
                st = imoabc_abc_make_hybrid(pl, use_rrt || (pl->cfg.ablation & IMOABC_ABLATE_NH),
                                            c);
            }
        }
        if (st == IMOABC_ERR_NO_PATH) {
            pl->pop[i].trials = 0; /* keep the old source; try again later */
            continue;
        }
        if (st != IMOABC_OK) {
            return st;
        }
        pl->pop[i].trials = 0;
        if (crossed) {
            /* Evaluated, counted and offered when it was made. */
            copy_summed(&pl->pop[i].path, pop_sums(pl, i), c, cs);
        } else {
            imoabc_path_copy(&pl->pop[i].path, c);
            st = evaluate(pl, &pl->pop[i].path, pop_sums(pl, i));
        }
        if (st != IMOABC_OK) {
            return st;
        }
    }
    return IMOABC_OK;
}

imoabc_status_t imoabc_abc_iterate(imoabc_abc_t *pl)
{
    imoabc_status_t st;

    if (imoabc_abc_polishing(pl)) {
        int64_t used = 0;
        st = imoabc_abc_polish(pl, &used); /* the last share of the budget */
        if (st != IMOABC_OK || used > 0) {
            return st;
        }
        /* A polish step with nothing to evaluate (no member with a
         * waypoint, every move blocked) would leave an evaluation budget
         * unspent for good: the search stages run instead. The member
         * under polish is let go, since the scout may use its work path. */
        pl->pol_active = 0;
    }
    st = employed_stage(pl);

    if (st == IMOABC_OK) {
        st = onlooker_stage(pl);
    }
    if (st == IMOABC_OK) {
        count_stagnation(pl);
        st = scout_stage(pl);
    }
    return st;
}
