/*
 * abc.c - IMO-ABC (paper Algorithm 1): configuration, memory, the hybrid
 * initialisation, the step protocol and the result; the employed, onlooker
 * and scout stages are in abc_search.c.
 * Operators are in src/core/operators/; choices the paper leaves open are
 * listed in docs/algorithm.md.
 */
#include "imoabc/abc.h"

#include <math.h>

#include "core/internal.h"
#include "core/operators/operators.h"
#include "core/planners/abc_internal.h"
#include "core/progress.h"

/* RRT attempts before initialisation reports NO_PATH. */
#define RRT_ATTEMPTS 3
/* Consecutive segmentation failures after which the map is deemed one
 * where segmentation cannot succeed (a goal in a trap): RRT takes over. */
#define SEG_GIVE_UP 3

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
    cfg->paper = 0;
    cfg->improve = IMOABC_IMPROVE_ALL;
    cfg->cross_archive = 0.5;
    cfg->insert_prob = 0.2;
    cfg->delete_prob = 0.1;
    cfg->polish_share = 0.2;
    cfg->budget_evaluations = 0;
    cfg->grid_seeds = 20;
    cfg->grid_seed_labels = 32768;
    cfg->grid_seed_solutions = 128;
    cfg->grid_seed_max_cells = 262144;
    imoabc_nadir_unset(&cfg->has_nadir, &cfg->nadir);
}

imoabc_status_t imoabc_abc_config_check(const imoabc_abc_config_t *cfg)
{
    if (cfg == NULL) {
        return IMOABC_ERR_INVAL;
    }
    if (cfg->population < 4 || cfg->limit < 1 || cfg->max_iterations < 1 ||
        cfg->archive_capacity < 2 || cfg->rrt_max_nodes < 2 || cfg->seg_lines < 0 ||
        cfg->seg_tries < 1 || cfg->vns_tries < 1 || !(cfg->rrt_step >= 0.0) ||
        !isfinite(cfg->rrt_step) || !imoabc_prob_ok(cfg->rrt_goal_bias) ||
        !imoabc_prob_ok(cfg->shorten_prob) || !imoabc_prob_ok(cfg->k_min) || !imoabc_prob_ok(cfg->k_max) ||
        cfg->k_min > cfg->k_max || (cfg->ablation & ~7u) != 0u || cfg->paper < 0 ||
        cfg->paper > 1 || (cfg->improve & ~IMOABC_IMPROVE_ALL) != 0u ||
        !imoabc_prob_ok(cfg->cross_archive) || !imoabc_prob_ok(cfg->insert_prob) ||
        !imoabc_prob_ok(cfg->delete_prob) || !(cfg->insert_prob + cfg->delete_prob <= 1.0) ||
        !imoabc_prob_ok(cfg->polish_share) || cfg->budget_evaluations < 0 ||
        cfg->grid_seeds < 0 || cfg->grid_seed_labels < 1 || cfg->grid_seed_solutions < 1 ||
        cfg->grid_seed_max_cells < 0) {
        return IMOABC_ERR_INVAL;
    }
    if (!imoabc_nadir_config_ok(cfg->has_nadir, cfg->nadir)) {
        return IMOABC_ERR_INVAL;
    }
    if (cfg->population > IMOABC_MAX_POPULATION || cfg->archive_capacity > IMOABC_MAX_ARCHIVE ||
        cfg->rrt_max_nodes > IMOABC_MAX_RRT_NODES ||
        cfg->max_iterations > IMOABC_MAX_ITERATIONS || cfg->seg_lines > IMOABC_MAX_SEG_LINES ||
        cfg->grid_seeds > IMOABC_MAX_POPULATION) {
        return IMOABC_ERR_CAPACITY;
    }
    return IMOABC_OK;
}

/* ---- memory ------------------------------------------------------------ */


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

imoabc_status_t imoabc_abc_make_random(imoabc_abc_t *pl, imoabc_path_t *out)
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

imoabc_status_t imoabc_abc_make_hybrid(imoabc_abc_t *pl, int32_t use_rrt, imoabc_path_t *out)
{
    imoabc_ops_t o = ops_of(pl);
    imoabc_status_t st;

    if (pl->cfg.ablation & IMOABC_ABLATE_NH) {
        st = imoabc_abc_make_random(pl, out);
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
    if (cfg == NULL) {
        return IMOABC_ERR_INVAL; /* as imoabc_init_check would say; explicit for the analyzer */
    }
    st = imoabc_init_check(imoabc_abc_config_check(cfg), grid, buf, start, goal,
                           cfg->has_nadir ? &cfg->nadir : NULL);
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
    if (cfg->paper) {
        pl->cfg.improve = 0u; /* the search reads only pl->cfg.improve */
    }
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
    pl->rescued = 0;
    pl->fitness[0] = pl->fitness[1] = 0.0;
    pl->pol_active = 0;
    pl->pol_next = 0;
    pl->pol_point = pl->pol_dir = pl->pol_moved = pl->pol_sweeps = 0;
    pl->pol_step = 0.0;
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
    if (pl->grid == NULL || pl->progress.phase != IMOABC_PHASE_INIT ||
        pl->filled >= pl->cfg.population ||
        (pl->progress.failed != IMOABC_OK &&
         !(pl->progress.failed == IMOABC_ERR_NO_PATH && pl->filled == 0))) {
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
            pl->seeded += n;
            *accepted = n;
            return st;
        }
        pl->pop[pl->filled].trials = 0;
        pl->pop[pl->filled].updated = 0;
        pl->filled += 1;
        ++n;
    }
    pl->seeded += n;
    *accepted = n;
    if (n > 0 && pl->progress.failed == IMOABC_ERR_NO_PATH) {
        /* The sampling found no path and the seeds did: the run goes on. */
        pl->progress.failed = IMOABC_OK;
        pl->rescued = 1;
    }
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
        if (pl->rescued) {
            st = IMOABC_ERR_NO_PATH; /* the sampling failed once: repeat a seed below */
        } else if (!(pl->cfg.ablation & IMOABC_ABLATE_NH) && !pl->probed) {
            st = probe(pl);
        } else {
            int32_t use_rrt = pl->rrt_made < pl->at_rrt || pl->seg_made >= pl->at_seg;
            st = imoabc_abc_make_hybrid(pl, use_rrt, p);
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

imoabc_status_t imoabc_abc_step(imoabc_abc_t *pl)
{
    imoabc_status_t st;

    if (IMOABC_STATE_CHECK(pl) != IMOABC_OK) {
        return IMOABC_STATE_CHECK(pl);
    }
    pl->stepped = 1;
    st = imoabc_steps_gate(&pl->progress);
    if (st != IMOABC_OK) {
        return st;
    }
    if (pl->progress.phase == IMOABC_PHASE_INIT) {
        return imoabc_steps_init_done(&pl->progress, init_step(pl));
    }
    return imoabc_steps_iteration_done(&pl->progress, imoabc_abc_iterate(pl), &pl->front,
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
    if (res == NULL || IMOABC_STATE_CHECK(pl) != IMOABC_OK) {
        return res == NULL ? IMOABC_ERR_INVAL : IMOABC_STATE_CHECK(pl);
    }
    return imoabc_steps_result(&pl->progress, &pl->front, res);
}

imoabc_status_t imoabc_abc_progress(const imoabc_abc_t *pl, imoabc_progress_t *p)
{
    if (p == NULL || IMOABC_STATE_CHECK(pl) != IMOABC_OK) {
        return p == NULL ? IMOABC_ERR_INVAL : IMOABC_STATE_CHECK(pl);
    }
    imoabc_steps_report(&pl->progress, &pl->front, p);
    return IMOABC_OK;
}
