/*
 * abc_polish.c - the Pareto polish of IMO-ABC (IMOABC_IMPROVE_POLISH,
 * docs/improved.md): in the last share of the run's budget, the search
 * stages give way to a pattern search on archive members. Each interior
 * waypoint of a member in turn is moved by +-step in x and in y; a move is
 * kept when the moved path is collision-free and joins the archive (so no
 * member dominates it, the polished path included); after a sweep over
 * every waypoint without a kept move the step is halved, down to a floor,
 * and the next member is taken.
 *
 * No random draw: the polish is a fixed function of the archive, so a run
 * stays deterministic per seed, and with the switch off no draw moves.
 * Anytime-safe: every candidate is offered to the archive as it is
 * evaluated, and only moves that joined it are kept, so the archive after
 * any step is a valid result. Memory: the member under polish is the work
 * path 2 of the planner's buffer (the scout's second child, unused while
 * the polish runs), its state a few fields of imoabc_abc_t.
 */
#include "imoabc/abc.h"

#include "core/operators/operators.h"
#include "core/planners/abc_internal.h"

/* First step length of a member's pattern search, in cells: a waypoint's
 * placement error after the stochastic search is about that size. */
#define POLISH_STEP_CELLS 1.0
/* The step is halved while it is at least this, in cells. */
#define POLISH_FLOOR_CELLS 0.125
/* Sweeps at one step length before it is halved even though moves are
 * still kept: a member may otherwise drift along the front for ever. */
#define POLISH_SWEEPS 4
/* Moves tried per evaluation allowed, at most: bounds a step's work when
 * most moves collide (a collision costs segment walks, not an evaluation). */
#define POLISH_TRIES_PER_EVAL 4

int32_t imoabc_abc_polishing(const imoabc_abc_t *pl)
{
    double keep = 1.0 - pl->cfg.polish_share;

    if (!(pl->cfg.improve & IMOABC_IMPROVE_POLISH) || !(pl->cfg.polish_share > 0.0)) {
        return 0;
    }
    if (pl->cfg.budget_evaluations > 0 &&
        (double)pl->front.evaluations >= keep * (double)pl->cfg.budget_evaluations) {
        return 1;
    }
    /* iteration counts the iterations done: the next is iteration + 1. */
    return (double)pl->progress.iteration >= keep * (double)pl->cfg.max_iterations;
}

/* Take the next archive member with an interior point into work path 2,
 * its segment summaries looked up through the cache (archive members carry
 * none). 0 when no member has an interior point. */
static int32_t polish_load(imoabc_abc_t *pl)
{
    imoabc_ops_t o = ops_of(pl);
    const imoabc_archive_t *ar = &pl->front.archive;
    imoabc_path_t *cur = &pl->work[2];
    imoabc_seg_summary_t *cs = work_sums(pl, 2);
    int32_t n, k;

    for (n = 0; n < ar->count; ++n) {
        const imoabc_path_t *m;
        int32_t ok = 1;
        pl->pol_next = pl->pol_next % ar->count;
        m = &ar->slots[pl->pol_next];
        pl->pol_next += 1;
        if (m->count < 3) {
            continue;
        }
        imoabc_path_copy(cur, m);
        for (k = 0; ok && k + 1 < cur->count; ++k) {
            ok = ops_seg_free_into(&o, cur->pt[k], cur->pt[k + 1], &cs[k]);
        }
        if (!ok) {
            continue; /* cannot happen for an evaluated path; never polish one */
        }
        pl->pol_active = 1;
        pl->pol_point = 1;
        pl->pol_dir = 0;
        pl->pol_moved = 0;
        pl->pol_sweeps = 0;
        pl->pol_step = POLISH_STEP_CELLS * pl->grid->resolution;
        return 1;
    }
    return 0;
}

/* Past the last move of a sweep: start the next one, halving the step
 * when the sweep kept nothing (or after POLISH_SWEEPS), and drop the
 * member below the floor. */
static void polish_advance(imoabc_abc_t *pl)
{
    if (++pl->pol_dir < 4) {
        return;
    }
    pl->pol_dir = 0;
    if (++pl->pol_point + 1 < pl->work[2].count) {
        return;
    }
    pl->pol_point = 1;
    if (!pl->pol_moved || ++pl->pol_sweeps >= POLISH_SWEEPS) {
        pl->pol_step *= 0.5;
        pl->pol_sweeps = 0;
        if (pl->pol_step < POLISH_FLOOR_CELLS * pl->grid->resolution) {
            pl->pol_active = 0;
        }
    }
    pl->pol_moved = 0;
}

/* Try the next move of the member under polish; *evaluated is 1 when the
 * moved path was free and so evaluated (and offered). */
static imoabc_status_t polish_move(imoabc_abc_t *pl, int32_t *evaluated)
{
    static const double dx[4] = {1.0, -1.0, 0.0, 0.0}, dy[4] = {0.0, 0.0, 1.0, -1.0};
    imoabc_ops_t o = ops_of(pl);
    imoabc_path_t *cur = &pl->work[2], *c = &pl->work[0];
    imoabc_seg_summary_t *cur_sums = work_sums(pl, 2), *cs = work_sums(pl, 0);
    imoabc_seg_summary_t in, out;
    int32_t i = pl->pol_point;
    imoabc_point_t a = cur->pt[i - 1], b = cur->pt[i + 1], q = cur->pt[i];

    *evaluated = 0;
    q.x += dx[pl->pol_dir] * pl->pol_step;
    q.y += dy[pl->pol_dir] * pl->pol_step;
    /* A point on a neighbour would make a zero-length segment. */
    if (ops_inside_map(&o, q) && ops_point_ok(&o, q) && ops_dist2(q, a) > 0.0 &&
        ops_dist2(q, b) > 0.0 && ops_seg_free_into(&o, a, q, &in) &&
        ops_seg_free_into(&o, q, b, &out)) {
        imoabc_status_t st;
        copy_summed(c, cs, cur, cur_sums);
        c->pt[i] = q;
        cs[i - 1] = in;
        cs[i] = out;
        st = evaluate_summed(pl, c, cs);
        if (st != IMOABC_OK) {
            return st;
        }
        *evaluated = 1;
        if (pl->front.last_inserted) {
            copy_summed(cur, cur_sums, c, cs);
            pl->pol_moved = 1;
        }
    }
    polish_advance(pl);
    return IMOABC_OK;
}

imoabc_status_t imoabc_abc_polish(imoabc_abc_t *pl, int64_t *used_out)
{
    /* About the evaluations of one search iteration (employed and
     * onlooker stages), so that a step stays as long as one. */
    int64_t budget = 2 * (int64_t)pl->cfg.population, used = 0, tries;

    for (tries = 0; tries < POLISH_TRIES_PER_EVAL * budget && used < budget; ++tries) {
        int32_t evaluated;
        imoabc_status_t st;
        if (!pl->pol_active && !polish_load(pl)) {
            break; /* no member has a waypoint to move */
        }
        st = polish_move(pl, &evaluated);
        if (st != IMOABC_OK) {
            return st;
        }
        used += evaluated;
    }
    *used_out = used;
    return IMOABC_OK;
}
