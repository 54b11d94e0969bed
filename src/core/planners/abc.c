/*
 * abc.c - IMO-ABC (paper Algorithm 1): hybrid initialisation, employed,
 * onlooker and scout stages, the bounded archive and the Hv record.
 * Operators are in src/core/operators/; choices the paper leaves open are
 * listed in docs/algorithm.md.
 */
#include "imoabc/abc.h"

#include <math.h>

#include "core/internal.h"
#include "core/operators/operators.h"
#include "core/progress.h"
#include "imoabc/metrics.h"

/* Scratch paths: candidate, crossing child, second child, seed spare. */
#define WORK_PATHS 4
/* RRT attempts before initialisation reports NO_PATH. */
#define RRT_ATTEMPTS 3
/* Consecutive segmentation failures after which the map is deemed one
 * where segmentation cannot succeed (a goal in a trap): RRT takes over. */
#define SEG_GIVE_UP 3
/* Fixed neighbourhood radius of the NV ablation, in cells. */
#define NV_RADIUS_CELLS 3.0

void imoabc_abc_config_default(imoabc_abc_config_t *cfg)
{
    cfg->population = 100;
    cfg->limit = 15;
    cfg->k_min = 0.1;
    cfg->k_max = 0.5;
    cfg->max_iterations = 100;
    cfg->seed = 1u;
    cfg->ablation = 0u;
    cfg->archive_capacity = 100;
    cfg->at_inverse = 0;
    cfg->rrt_step = 0.0;
    cfg->rrt_goal_bias = 0.05;
    cfg->rrt_max_nodes = 4000;
    cfg->seg_lines = 0;
    cfg->seg_tries = 30;
    cfg->vns_tries = 8;
    cfg->shorten_prob = 0.5;
    cfg->has_nadir = 0;
    cfg->nadir.length = 0.0;
    cfg->nadir.safety = 0.0;
}

static int32_t prob_ok(double p)
{
    return p >= 0.0 && p <= 1.0;
}

imoabc_status_t imoabc_abc_config_check(const imoabc_abc_config_t *cfg)
{
    if (cfg == NULL) {
        return IMOABC_ERR_INVAL;
    }
    if (cfg->population < 4 || cfg->limit < 1 || cfg->max_iterations < 1 ||
        cfg->archive_capacity < 2 || cfg->rrt_max_nodes < 2 || cfg->seg_lines < 0 ||
        cfg->seg_tries < 1 || cfg->vns_tries < 1 || !(cfg->rrt_step >= 0.0) ||
        !isfinite(cfg->rrt_step) || !prob_ok(cfg->rrt_goal_bias) ||
        !prob_ok(cfg->shorten_prob) || !prob_ok(cfg->k_min) || !prob_ok(cfg->k_max) ||
        cfg->k_min > cfg->k_max || (cfg->ablation & ~7u) != 0u) {
        return IMOABC_ERR_INVAL;
    }
    if (cfg->has_nadir && (!isfinite(cfg->nadir.length) || !isfinite(cfg->nadir.safety) ||
                           !(cfg->nadir.safety > 0.0) || !(cfg->nadir.length > 0.0))) {
        return IMOABC_ERR_INVAL;
    }
    if (cfg->population > IMOABC_MAX_POPULATION || cfg->archive_capacity > IMOABC_MAX_ARCHIVE ||
        cfg->rrt_max_nodes > IMOABC_MAX_RRT_NODES ||
        cfg->max_iterations > IMOABC_MAX_ITERATIONS || cfg->seg_lines > IMOABC_MAX_SEG_LINES) {
        return IMOABC_ERR_CAPACITY;
    }
    return IMOABC_OK;
}

/* ---- memory ------------------------------------------------------------ */

/* Summaries of each segment of a path, one block per source and work path. */
#define PATH_SEGS (IMOABC_MAX_PATH_POINTS - 1)

/* Take the planner's arrays, then its front's, from a. */
static void plan_carve(imoabc_abc_t *pl, const imoabc_abc_config_t *cfg, imoabc_arena_t *a)
{
    size_t nodes = (size_t)cfg->rrt_max_nodes + 1u;

    pl->pop = imoabc_arena_take(a, (size_t)cfg->population, sizeof(imoabc_abc_source_t),
                                IMOABC_ALIGN);
    pl->work = imoabc_arena_take(a, WORK_PATHS, sizeof(imoabc_path_t), IMOABC_ALIGN);
    pl->sums = imoabc_arena_take(a, (size_t)(cfg->population + WORK_PATHS) * PATH_SEGS,
                                 sizeof(imoabc_seg_summary_t), IMOABC_ALIGN);
    pl->nodes = imoabc_arena_take(a, nodes, sizeof(imoabc_rrt_node_t), IMOABC_ALIGN);
    pl->chain = imoabc_arena_take(a, nodes, sizeof(imoabc_point_t), IMOABC_ALIGN);
    pl->bins = imoabc_arena_take(a, IMOABC_RRT_BUCKETS * IMOABC_RRT_BUCKETS, sizeof(int32_t),
                                 IMOABC_ALIGN);
    imoabc_front_carve(&pl->front, a, cfg->archive_capacity, cfg->max_iterations);
}

static size_t plan_bytes(const imoabc_abc_config_t *cfg)
{
    imoabc_arena_t a;
    imoabc_abc_t pl;

    imoabc_arena_init(&a, NULL, 0);
    plan_carve(&pl, cfg, &a);
    return imoabc_arena_used(&a);
}

size_t imoabc_abc_size(const imoabc_abc_config_t *cfg)
{
    if (imoabc_abc_config_check(cfg) != IMOABC_OK) {
        return 0;
    }
    return plan_bytes(cfg);
}

imoabc_status_t imoabc_abc_workspace_size(const imoabc_abc_config_t *cfg, int32_t width,
                                          int32_t height, size_t *bytes)
{
    imoabc_status_t st = imoabc_abc_config_check(cfg);
    size_t g;

    if (bytes == NULL) {
        return IMOABC_ERR_INVAL;
    }
    if (st != IMOABC_OK) {
        return st;
    }
    if (width < 1 || height < 1) {
        return IMOABC_ERR_INVAL;
    }
    g = imoabc_grid_size(width, height);
    if (g == 0) {
        return IMOABC_ERR_CAPACITY;
    }
    *bytes = g + plan_bytes(cfg);
    return IMOABC_OK;
}

/* ---- helpers ------------------------------------------------------------ */

static imoabc_ops_t ops_of(imoabc_abc_t *pl)
{
    imoabc_ops_t o;
    imoabc_ops_init(&o, pl->grid, &pl->rng, pl->start, pl->goal, &pl->front.cache);
    return o;
}

/* Segment summaries of source i and of work path w. */
static imoabc_seg_summary_t *pop_sums(const imoabc_abc_t *pl, int32_t i)
{
    return pl->sums + (size_t)i * PATH_SEGS;
}

static imoabc_seg_summary_t *work_sums(const imoabc_abc_t *pl, int32_t w)
{
    return pl->sums + (size_t)(pl->cfg.population + w) * PATH_SEGS;
}

/* A path with its summaries. */
static void copy_summed(imoabc_path_t *dst, imoabc_seg_summary_t *dst_sums,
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
static imoabc_status_t evaluate(imoabc_abc_t *pl, imoabc_path_t *p, imoabc_seg_summary_t *sums)
{
    return imoabc_front_evaluate(&pl->front, pl->grid, p, sums);
}

/* Evaluate a candidate from the summaries its operators kept, and offer it. */
static imoabc_status_t evaluate_summed(imoabc_abc_t *pl, imoabc_path_t *p,
                                       const imoabc_seg_summary_t *sums)
{
    return imoabc_front_offer_summed(&pl->front, p, sums);
}

/* Normalised distance to the ideal point (eq. 3.1). */
static double fitness(const imoabc_abc_t *pl, const imoabc_objectives_t *o)
{
    const imoabc_objectives_t *id = &pl->front.ideal, *nd = &pl->front.nadir;
    double l = (o->length - id->length) / (nd->length - id->length);
    double s = (o->safety - id->safety) / (nd->safety - id->safety);
    return sqrt(l * l + s * s);
}

static imoabc_status_t make_rrt(imoabc_abc_t *pl, imoabc_path_t *out)
{
    imoabc_ops_t o = ops_of(pl);
    imoabc_status_t st = IMOABC_ERR_NO_PATH;
    int32_t a;

    for (a = 0; a < RRT_ATTEMPTS && st == IMOABC_ERR_NO_PATH; ++a) {
        st = imoabc_op_rrt(&o, pl->nodes, pl->chain, pl->bins, pl->cfg.rrt_max_nodes, pl->rrt_step,
                           pl->cfg.rrt_goal_bias, out);
    }
    return st;
}

/* Space segmentation, falling back to RRT where it cannot succeed. */
static imoabc_status_t make_seg(imoabc_abc_t *pl, imoabc_path_t *out)
{
    imoabc_ops_t o = ops_of(pl);

    if (pl->seg_failed < SEG_GIVE_UP) {
        imoabc_status_t st = imoabc_op_segmentation(&o, pl->seg_lines, pl->cfg.seg_tries, out);
        if (st == IMOABC_OK) {
            pl->seg_failed = 0;
            return st;
        }
        pl->seg_failed += 1;
    }
    return make_rrt(pl, out);
}

static imoabc_status_t make_random(imoabc_abc_t *pl, imoabc_path_t *out)
{
    imoabc_ops_t o = ops_of(pl);
    imoabc_status_t st = imoabc_op_random(&o, out);

    if (st == IMOABC_ERR_NO_PATH) {
        /* A pure random tree (no goal bias) where a random walk cannot reach. */
        st = imoabc_op_rrt(&o, pl->nodes, pl->chain, pl->bins, pl->cfg.rrt_max_nodes, pl->rrt_step, 0.0,
                           out);
    }
    return st;
}

/* One new solution by the hybrid strategy: method h_i with probability
 * AT_i / Ps (Step 4 of 3.2 spread over the population), then the
 * path-shortening of Algorithm 1 step 2. */
static imoabc_status_t make_hybrid(imoabc_abc_t *pl, int32_t use_rrt, imoabc_path_t *out)
{
    imoabc_ops_t o = ops_of(pl);
    imoabc_status_t st;

    if (pl->cfg.ablation & IMOABC_ABLATE_NH) {
        st = make_random(pl, out);
    } else {
        st = use_rrt ? make_rrt(pl, out) : make_seg(pl, out);
    }
    if (st == IMOABC_OK) {
        (void)imoabc_op_shorten(&o, out, NULL);
    }
    return st;
}

/* ---- init --------------------------------------------------------------- */

imoabc_status_t imoabc_abc_init(imoabc_abc_t *pl, const imoabc_abc_config_t *cfg,
                                const imoabc_grid_t *grid, imoabc_point_t start,
                                imoabc_point_t goal, void *buf, size_t len)
{
    imoabc_status_t st;
    imoabc_arena_t a;
    double st_len, diag;

    if (pl == NULL) {
        return IMOABC_ERR_INVAL;
    }
    /* Not initialised until this call succeeds: a failed re-init must not
     * leave the old run steppable over memory the caller may free. */
    pl->grid = NULL;
    if (cfg == NULL || grid == NULL || buf == NULL) {
        return IMOABC_ERR_INVAL;
    }
    st = imoabc_abc_config_check(cfg);
    if (st != IMOABC_OK) {
        return st;
    }
    st = imoabc_task_check(grid, start, goal, cfg->has_nadir ? &cfg->nadir : NULL);
    if (st != IMOABC_OK) {
        return st;
    }
    st_len = hypot(goal.x - start.x, goal.y - start.y);
    imoabc_arena_init(&a, buf, len);
    plan_carve(pl, cfg, &a);
    if (imoabc_arena_failed(&a)) {
        return IMOABC_ERR_NOMEM;
    }
    pl->cfg = *cfg;
    pl->start = start;
    pl->goal = goal;
    imoabc_rng_seed(&pl->rng, cfg->seed, 0x1b8ffa35u);
    imoabc_steps_start(&pl->progress);
    pl->filled = 0;
    pl->seeded = 0;
    pl->stepped = 0;
    pl->probed = 0;
    pl->rrt_made = 0;
    pl->seg_made = 0;
    pl->at_rrt = cfg->population;
    pl->at_seg = 0;
    pl->seg_failed = 0;
    pl->fitness[0] = pl->fitness[1] = 0.0;
    st = imoabc_front_setup(&pl->front, cfg->archive_capacity, cfg->max_iterations, start, goal,
                            cfg->has_nadir ? &cfg->nadir : NULL);
    if (st != IMOABC_OK) {
        return st;
    }
    diag = sqrt(imoabc_grid_world_width(grid) * imoabc_grid_world_width(grid) +
                imoabc_grid_world_height(grid) * imoabc_grid_world_height(grid));
    pl->rrt_step = cfg->rrt_step > 0.0 ? cfg->rrt_step
                                       : fmax(12.0 * grid->resolution, diag / 40.0);
    if (cfg->seg_lines > 0) {
        pl->seg_lines = cfg->seg_lines;
    } else {
        double n = floor(st_len / (3.0 * grid->resolution) + 0.5);
        n = n < 3.0 ? 3.0 : (n > 30.0 ? 30.0 : n);
        pl->seg_lines = (int32_t)n;
    }
    pl->grid = grid; /* initialised */
    return IMOABC_OK;
}

imoabc_status_t imoabc_abc_seed(imoabc_abc_t *pl, const imoabc_path_t *paths, int32_t count,
                                int32_t *accepted)
{
    int32_t i, n = 0;

    if (pl == NULL || (paths == NULL && count > 0) || count < 0 || accepted == NULL) {
        return IMOABC_ERR_INVAL;
    }
    if (pl->grid == NULL || pl->stepped) {
        return IMOABC_ERR_STATE;
    }
    /* All or nothing: a bad point refuses the call before any path is taken. */
    for (i = 0; i < count; ++i) {
        int32_t k;
        for (k = 0; k < paths[i].count && k < IMOABC_MAX_PATH_POINTS; ++k) {
            if (!isfinite(paths[i].pt[k].x) || !isfinite(paths[i].pt[k].y)) {
                return IMOABC_ERR_INVAL;
            }
        }
    }
    for (i = 0; i < count && pl->filled < pl->cfg.population; ++i) {
        imoabc_path_t *p = &pl->pop[pl->filled].path;
        imoabc_seg_summary_t *sums = pop_sums(pl, pl->filled);
        const imoabc_path_t *s = &paths[i];
        imoabc_status_t st;
        if (s->count < 2 || s->count > IMOABC_MAX_PATH_POINTS) {
            continue;
        }
        imoabc_path_copy(p, s);
        /* The robot moved or the goal changed: re-anchor the ends. */
        p->pt[0] = pl->start;
        p->pt[p->count - 1] = pl->goal;
        st = evaluate(pl, p, sums);
        if (st == IMOABC_ERR_COLLISION) {
            continue;
        }
        if (st != IMOABC_OK) {
            /* Not the path's fault (the points are finite): the paths taken
             * so far stay, and are counted. */
            pl->seeded = pl->filled;
            *accepted = n;
            return st;
        }
        pl->pop[pl->filled].trials = 0;
        pl->pop[pl->filled].updated = 0;
        pl->filled += 1;
        ++n;
    }
    pl->seeded = pl->filled;
    *accepted = n;
    return IMOABC_OK;
}

/* ---- initialisation steps ---------------------------------------------- */

/* Put a freshly generated path into the population. */
static imoabc_status_t place(imoabc_abc_t *pl, const imoabc_path_t *p)
{
    imoabc_abc_source_t *s = &pl->pop[pl->filled];
    imoabc_status_t st;

    imoabc_path_copy(&s->path, p);
    s->trials = 0;
    s->updated = 0;
    st = evaluate(pl, &s->path, pop_sums(pl, pl->filled));
    if (st != IMOABC_OK) {
        return st;
    }
    pl->filled += 1;
    return IMOABC_OK;
}

/* Eq. 3.2: the share f_a / (f_a + f_b) of the population method a gets.
 * Fitness can be infinite (a path far beyond the nadir, or a nadir very
 * near the ideal), where the quotient would be NaN: an infinite fitness
 * takes everything, two take half each, and so do two zero ones. */
static double at_share(double f_a, double f_b)
{
    if (isinf(f_a) || isinf(f_b)) {
        return isinf(f_a) && isinf(f_b) ? 0.5 : (isinf(f_a) ? 1.0 : 0.0);
    }
    if (!(f_a + f_b > 0.0)) {
        return 0.5;
    }
    return f_a / (f_a + f_b);
}

/* Step 1-3 of 3.2: one RRT and one segmentation solution, their fitness
 * (eq. 3.1) and the number of solutions each method gets (eq. 3.2). */
static imoabc_status_t probe(imoabc_abc_t *pl)
{
    imoabc_path_t *r = &pl->work[0], *s = &pl->work[1];
    imoabc_ops_t o = ops_of(pl);
    imoabc_status_t st;
    int32_t room = pl->cfg.population - pl->filled;
    int32_t seg_ok;
    double share;

    st = make_rrt(pl, r);
    if (st != IMOABC_OK) {
        return st;
    }
    (void)imoabc_op_shorten(&o, r, NULL);
    st = imoabc_op_segmentation(&o, pl->seg_lines, pl->cfg.seg_tries, s);
    seg_ok = st == IMOABC_OK;
    if (!seg_ok) {
        pl->seg_failed = SEG_GIVE_UP; /* cannot succeed here: RRT does all */
    } else {
        (void)imoabc_op_shorten(&o, s, NULL);
    }
    /* Through the cache: place() evaluates them again, as it does every
     * new source, and then finds every segment there. */
    if (imoabc_path_evaluate_cached(pl->grid, r, &pl->front.cache) != IMOABC_OK ||
        (seg_ok && imoabc_path_evaluate_cached(pl->grid, s, &pl->front.cache) != IMOABC_OK)) {
        return IMOABC_ERR_COLLISION;
    }
    if (!pl->cfg.has_nadir) {
        /* Provisional nadir for eq. 3.1 until the population is complete. */
        imoabc_front_set_nadir_from_worst(&pl->front,
                                          fmax(r->obj.length, seg_ok ? s->obj.length : 0.0),
                                          fmax(r->obj.safety, seg_ok ? s->obj.safety : 0.0));
    }
    pl->fitness[0] = fitness(pl, &r->obj);
    pl->fitness[1] = seg_ok ? fitness(pl, &s->obj) : 0.0;
    if (!seg_ok) {
        share = 1.0;
    } else if (pl->cfg.at_inverse) {
        share = at_share(pl->fitness[1], pl->fitness[0]);
    } else {
        share = at_share(pl->fitness[0], pl->fitness[1]); /* eq. 3.2 */
    }
    pl->at_rrt = (int32_t)floor(share * (double)room + 0.5);
    pl->at_seg = room - pl->at_rrt;
    pl->probed = 1;
    if (room >= 1 && pl->at_rrt > 0) {
        st = place(pl, r);
        pl->rrt_made += 1;
        if (st != IMOABC_OK) {
            return st;
        }
    }
    if (seg_ok && pl->filled < pl->cfg.population && pl->at_seg > 0) {
        st = place(pl, s);
        pl->seg_made += 1;
    }
    return st;
}

static void finish_init(imoabc_abc_t *pl)
{
    int32_t i;

    if (!pl->cfg.has_nadir) {
        /* Freeze a nadir from the initial population (no map nadir given). */
        double ml = 0.0, ms = 0.0;
        for (i = 0; i < pl->filled; ++i) {
            ml = fmax(ml, pl->pop[i].path.obj.length);
            ms = fmax(ms, pl->pop[i].path.obj.safety);
        }
        imoabc_front_set_nadir_from_worst(&pl->front, ml, ms);
    }
    imoabc_steps_search(&pl->progress, &pl->front);
}

static imoabc_status_t init_step(imoabc_abc_t *pl)
{
    imoabc_path_t *p = &pl->work[0];
    imoabc_status_t st;

    if (pl->filled < pl->cfg.population) {
        if (!(pl->cfg.ablation & IMOABC_ABLATE_NH) && !pl->probed) {
            st = probe(pl);
        } else {
            int32_t use_rrt = pl->rrt_made < pl->at_rrt || pl->seg_made >= pl->at_seg;
            st = make_hybrid(pl, use_rrt, p);
            if (st == IMOABC_OK) {
                st = place(pl, p);
                pl->rrt_made += use_rrt;
                pl->seg_made += !use_rrt;
            }
        }
        if (st == IMOABC_ERR_NO_PATH && pl->filled > 0) {
            /* One method failed for this slot; repeat a random member so the
             * population stays full (rare: the RRT node bound was hit). */
            int32_t k = (int32_t)imoabc_rng_below(&pl->rng, (uint32_t)pl->filled);
            imoabc_path_copy(p, &pl->pop[k].path);
            st = place(pl, p);
        }
        if (st != IMOABC_OK) {
            return st;
        }
    }
    if (pl->filled >= pl->cfg.population) {
        finish_init(pl);
    }
    return IMOABC_OK;
}

/* ---- the search --------------------------------------------------------- */

/* Replace source i by candidate c when c dominates it (steps 7-8). The
 * counter of non-updating iterations is settled once per iteration, in
 * count_stagnation: Lm counts iterations (paper 4.3), not failed trials. */
static void greedy_select(imoabc_abc_t *pl, int32_t i, const imoabc_path_t *c,
                          const imoabc_seg_summary_t *c_sums)
{
    imoabc_abc_source_t *s = &pl->pop[i];

    if (imoabc_dominates(&c->obj, &s->path.obj)) {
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
        /* Path-crossing with the adjacent source, then the local search. */
        if (!imoabc_op_cross(&o, &pl->pop[i].path, pop_sums(pl, i), &pl->pop[j].path,
                             pop_sums(pl, j), c, cs)) {
            copy_summed(c, cs, &pl->pop[i].path, pop_sums(pl, i));
        }
        neighbour(pl, c, cs);
        st = evaluate_summed(pl, c, cs);
        if (st != IMOABC_OK) {
            return st;
        }
        greedy_select(pl, i, c, cs);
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
        k = k >= i ? k + 1 : k; /* a solution other than i */
        if (imoabc_dominates(&pl->pop[k].path.obj, &pl->pop[i].path.obj)) {
            /* Step 16: the better of i and k becomes the current solution i. */
            copy_summed(&pl->pop[i].path, pop_sums(pl, i), &pl->pop[k].path, pop_sums(pl, k));
            pl->pop[i].updated = 1;
        }
        copy_summed(c, cs, &pl->pop[i].path, pop_sums(pl, i));
        neighbour(pl, c, cs);
        st = evaluate_summed(pl, c, cs);
        if (st != IMOABC_OK) {
            return st;
        }
        greedy_select(pl, i, c, cs);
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
            st = make_random(pl, c);
        } else {
            if (imoabc_rng_uniform(&pl->rng) >= 0.5) {
                st = cross_extremes(pl, c, cs, &crossed);
            }
            if (st == IMOABC_OK && !crossed) {
                /* Hybrid initialisation, each method with its eq. 3.2 share. */
                int32_t use_rrt = imoabc_rng_uniform(&pl->rng) *
                                      (double)(pl->at_rrt + pl->at_seg) <
                                  (double)pl->at_rrt;
                st = make_hybrid(pl, use_rrt || (pl->cfg.ablation & IMOABC_ABLATE_NH), c);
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

/* One search iteration: Algorithm 1's employed, onlooker and scout stages. */
static imoabc_status_t iterate(imoabc_abc_t *pl)
{
    imoabc_status_t st = employed_stage(pl);

    if (st == IMOABC_OK) {
        st = onlooker_stage(pl);
    }
    if (st == IMOABC_OK) {
        count_stagnation(pl);
        st = scout_stage(pl);
    }
    return st;
}

imoabc_status_t imoabc_abc_step(imoabc_abc_t *pl)
{
    imoabc_status_t st;

    if (pl == NULL) {
        return IMOABC_ERR_INVAL;
    }
    if (pl->grid == NULL) {
        return IMOABC_ERR_STATE;
    }
    pl->stepped = 1;
    st = imoabc_steps_gate(&pl->progress);
    if (st != IMOABC_OK) {
        return st;
    }
    if (pl->progress.phase == IMOABC_PHASE_INIT) {
        return imoabc_steps_init_done(&pl->progress, init_step(pl));
    }
    return imoabc_steps_iteration_done(&pl->progress, iterate(pl), &pl->front,
                                       pl->cfg.max_iterations);
}

imoabc_status_t imoabc_abc_run(imoabc_abc_t *pl)
{
    imoabc_status_t st = IMOABC_OK;
    int64_t guard;
    /* Init takes at most population steps, the search max_iterations. */
    int64_t bound = pl == NULL ? 0 : (int64_t)pl->cfg.population + pl->cfg.max_iterations + 2;

    if (pl == NULL) {
        return IMOABC_ERR_INVAL;
    }
    for (guard = 0; guard < bound && st == IMOABC_OK; ++guard) {
        st = imoabc_abc_step(pl);
    }
    return st == IMOABC_ERR_DONE ? IMOABC_OK : st;
}

imoabc_phase_t imoabc_abc_phase(const imoabc_abc_t *pl)
{
    return pl == NULL ? IMOABC_PHASE_INIT : pl->progress.phase;
}

imoabc_status_t imoabc_abc_result(imoabc_abc_t *pl, imoabc_result_t *res)
{
    if (pl == NULL || res == NULL) {
        return IMOABC_ERR_INVAL;
    }
    if (pl->grid == NULL) {
        return IMOABC_ERR_STATE;
    }
    return imoabc_front_result(&pl->front, pl->progress.iteration,
                               pl->progress.phase != IMOABC_PHASE_INIT, res);
}

imoabc_status_t imoabc_abc_progress(const imoabc_abc_t *pl, imoabc_progress_t *p)
{
    if (pl == NULL || p == NULL) {
        return IMOABC_ERR_INVAL;
    }
    if (pl->grid == NULL) {
        return IMOABC_ERR_STATE;
    }
    imoabc_steps_report(&pl->progress, &pl->front, p);
    return IMOABC_OK;
}
