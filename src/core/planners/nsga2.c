/*
 * nsga2.c - NSGA-II baseline after Davoodi et al. 2013 (see imoabc/nsga2.h
 * and docs/baselines.md): tournament, crossover, mutation, path refiners,
 * fast bi-objective non-dominated sorting and crowding survival.
 *
 * Core rules: no heap, no I/O, libm only; every loop has a visible bound.
 */
#include "imoabc/nsga2.h"

#include <math.h>

#include "core/internal.h"
#include "core/operators/operators.h"
#include "core/planners/baselines.h"
#include "core/progress.h"

/* RRT attempts before an initial slot is given up. */
#define NSGA2_RRT_ATTEMPTS 3

/* ---- helpers ------------------------------------------------------------- */

static imoabc_ops_t ops_of(imoabc_nsga2_t *ga)
{
    imoabc_ops_t o;
    imoabc_ops_init(&o, ga->grid, &ga->rng, ga->start, ga->goal, &ga->front.cache);
    return o;
}

/* Evaluate and offer to the archive. The operators keep paths feasible, so
 * a collision here is a bug and is reported, not hidden. */
static imoabc_status_t evaluate(imoabc_nsga2_t *ga, imoabc_path_t *p)
{
    return imoabc_front_evaluate(&ga->front, ga->grid, p, NULL);
}

static int32_t rng_below(imoabc_nsga2_t *ga, int32_t n)
{
    return (int32_t)imoabc_rng_below(&ga->rng, (uint32_t)n);
}

/* ---- init ---------------------------------------------------------------- */

imoabc_status_t imoabc_nsga2_init(imoabc_nsga2_t *ga, const imoabc_nsga2_config_t *cfg,
                                  const imoabc_grid_t *grid, imoabc_point_t start,
                                  imoabc_point_t goal, void *buf, size_t len)
{
    imoabc_status_t st;
    imoabc_arena_t a;
    double diag;

    if (ga == NULL) {
        return IMOABC_ERR_INVAL;
    }
    ga->grid = NULL; /* a failed init leaves a state that step refuses */
    if (cfg == NULL) {
        return IMOABC_ERR_INVAL; /* as imoabc_init_check would say; explicit for the analyzer */
    }
    st = imoabc_init_check(imoabc_nsga2_config_check(cfg), grid, buf, start, goal,
                           cfg->has_nadir ? &cfg->nadir : NULL);
    if (st != IMOABC_OK) {
        return st;
    }
    imoabc_arena_init(&a, buf, len);
    imoabc_nsga2_carve(ga, cfg, &a);
    if (imoabc_arena_failed(&a)) {
        return IMOABC_ERR_NOMEM;
    }
    ga->cfg = *cfg;
    ga->start = start;
    ga->goal = goal;
    imoabc_rng_seed(&ga->rng, cfg->seed, 0x6e736761u); /* a stream of its own */
    imoabc_steps_start(&ga->progress);
    ga->filled = 0;
    st = imoabc_front_setup(&ga->front, cfg->archive_capacity, cfg->max_iterations, start, goal,
                            cfg->has_nadir ? &cfg->nadir : NULL);
    if (st != IMOABC_OK) {
        return st;
    }
    diag = hypot(imoabc_grid_world_width(grid), imoabc_grid_world_height(grid));
    ga->rrt_step = cfg->rrt_step > 0.0 ? cfg->rrt_step : fmax(2.0 * grid->resolution, diag / 40.0);
    ga->grid = grid;
    return IMOABC_OK;
}

/* ---- operators ------------------------------------------------------------ */

static imoabc_status_t make_rrt(imoabc_nsga2_t *ga, double bias, imoabc_path_t *out)
{
    imoabc_ops_t o = ops_of(ga);
    imoabc_status_t st = IMOABC_ERR_NO_PATH;
    int32_t a;

    for (a = 0; a < NSGA2_RRT_ATTEMPTS && st == IMOABC_ERR_NO_PATH; ++a) {
        st = imoabc_op_rrt(&o, ga->nodes, ga->chain, ga->bins, ga->cfg.rrt_max_nodes,
                           ga->rrt_step, bias, out);
    }
    return st;
}

/* Mutation "insert": the midpoint of a random segment becomes a node (same
 * objectives) and is moved, so a straight stretch can bend round an
 * obstacle's inflation. */
static int32_t mutate_insert(imoabc_nsga2_t *ga, const imoabc_ops_t *o, imoabc_path_t *p)
{
    int32_t k, i;
    imoabc_point_t a, b;
    double r = ga->cfg.mutation_radius_cells * ga->grid->resolution;

    if (p->count + 1 > IMOABC_MAX_PATH_POINTS) {
        return 0;
    }
    k = rng_below(ga, p->count - 1); /* segment k .. k+1 */
    a = p->pt[k];
    b = p->pt[k + 1];
    for (i = p->count; i > k + 1; --i) {
        p->pt[i] = p->pt[i - 1];
    }
    p->pt[k + 1].x = 0.5 * (a.x + b.x);
    p->pt[k + 1].y = 0.5 * (a.y + b.y);
    p->count += 1;
    /* Move exactly the new node: fixed_move picks a random interior one, so
     * the move is done here with the same rule (disc, both segments free). */
    for (i = 0; i < ga->cfg.mutation_tries; ++i) {
        imoabc_point_t q = imoabc_draw_in_disc(&ga->rng, p->pt[k + 1], r);
        if (imoabc_grid_point_free(o->grid, q) && imoabc_segment_free(o->grid, a, q) &&
            imoabc_segment_free(o->grid, q, b)) {
            p->pt[k + 1] = q;
            return 1;
        }
    }
    return 1; /* the midpoint stays: still feasible, a node for later moves */
}

/* Mutation "delete": drop a random interior node when its neighbours see
 * each other. */
static int32_t mutate_delete(imoabc_nsga2_t *ga, imoabc_path_t *p)
{
    int32_t k, i;

    if (p->count < 3) {
        return 0;
    }
    k = 1 + rng_below(ga, p->count - 2);
    if (!imoabc_segment_free(ga->grid, p->pt[k - 1], p->pt[k + 1])) {
        return 0;
    }
    for (i = k; i + 1 < p->count; ++i) {
        p->pt[i] = p->pt[i + 1];
    }
    p->count -= 1;
    return 1;
}

/* Refiner "clearance": move a random interior node to the freest of a few
 * draws in its disc (highest clearance), keeping both segments free. It
 * pushes paths off obstacles, the safety counterpart of the shortcut. */
static int32_t refine_clearance(imoabc_nsga2_t *ga, imoabc_path_t *p)
{
    double r = ga->cfg.mutation_radius_cells * ga->grid->resolution;
    imoabc_point_t best;
    double best_c;
    int32_t k, t, moved = 0;

    if (p->count < 3) {
        return 0;
    }
    k = 1 + rng_below(ga, p->count - 2);
    best = p->pt[k];
    best_c = imoabc_grid_clearance_at(ga->grid, best);
    for (t = 0; t < ga->cfg.mutation_tries; ++t) {
        imoabc_point_t q = imoabc_draw_in_disc(&ga->rng, p->pt[k], r);
        double c;
        if (!imoabc_grid_point_free(ga->grid, q)) {
            continue;
        }
        c = imoabc_grid_clearance_at(ga->grid, q);
        if (c > best_c && imoabc_segment_free(ga->grid, p->pt[k - 1], q) &&
            imoabc_segment_free(ga->grid, q, p->pt[k + 1])) {
            best = q;
            best_c = c;
            moved = 1;
        }
    }
    p->pt[k] = best;
    return moved;
}

static void mutate(imoabc_nsga2_t *ga, imoabc_path_t *p)
{
    imoabc_ops_t o = ops_of(ga);
    int32_t kind = rng_below(ga, 3);

    if (kind == 0) {
        (void)imoabc_op_fixed_move(&o, p, NULL,
                                   ga->cfg.mutation_radius_cells * ga->grid->resolution,
                                   ga->cfg.mutation_tries);
    } else if (kind == 1) {
        (void)mutate_insert(ga, &o, p);
    } else {
        (void)mutate_delete(ga, p);
    }
}

static void refine(imoabc_nsga2_t *ga, imoabc_path_t *p)
{
    imoabc_ops_t o = ops_of(ga);

    if (imoabc_rng_uniform(&ga->rng) < ga->cfg.refine_prob) {
        (void)imoabc_op_shorten(&o, p, NULL);
    }
    if (imoabc_rng_uniform(&ga->rng) < ga->cfg.refine_prob) {
        (void)refine_clearance(ga, p);
    }
}

/* One initial individual: a random feasible polyline (or an RRT path), then
 * the refiners once, as every offspring gets them. */
static imoabc_status_t make_initial(imoabc_nsga2_t *ga, imoabc_path_t *out)
{
    imoabc_ops_t o = ops_of(ga);
    imoabc_status_t st;

    if (ga->cfg.init_method == IMOABC_NSGA2_INIT_RRT) {
        st = make_rrt(ga, ga->cfg.rrt_goal_bias, out);
    } else {
        st = imoabc_op_random(&o, out);
        if (st == IMOABC_ERR_NO_PATH) {
            st = make_rrt(ga, 0.0, out); /* where a random walk cannot reach */
        }
    }
    if (st == IMOABC_OK) {
        refine(ga, out);
    }
    return st;
}

/* ---- non-dominated sorting and crowding ----------------------------------- */

static int32_t lex_less(const imoabc_objectives_t *a, const imoabc_objectives_t *b)
{
    return a->length < b->length || (a->length == b->length && a->safety < b->safety);
}

/* Rank and crowding of the n pool members listed in members[]. Bi-objective
 * fast sort: in (length, safety) order a member joins the first front whose
 * last member (its safest so far) does not dominate it; fronts are then
 * contiguous in idx (stable by rank), each in length order. Crowding is the
 * NSGA-II distance within a front; ends get HUGE_VAL. O(n^2) worst case. */
static void sort_rank_crowd(imoabc_nsga2_t *ga, const int32_t *members, int32_t n)
{
    int32_t *idx = ga->idx, *tmp = ga->idx2;
    int32_t fronts = 0, i, j, f;

    for (i = 0; i < n; ++i) { /* insertion sort by (length, safety) */
        int32_t m = members[i];
        j = i;
        while (j > 0 && lex_less(&ga->pool[m].obj, &ga->pool[idx[j - 1]].obj)) {
            idx[j] = idx[j - 1];
            --j;
        }
        idx[j] = m;
    }
    /* tmp[f] = the last member of front f. */
    for (i = 0; i < n; ++i) {
        const imoabc_objectives_t *q = &ga->pool[idx[i]].obj;
        for (f = 0; f < fronts; ++f) {
            const imoabc_objectives_t *l = &ga->pool[tmp[f]].obj;
            int32_t dominated = l->safety < q->safety ||
                                (l->safety == q->safety && l->length < q->length);
            if (!dominated) {
                break;
            }
        }
        ga->rank[idx[i]] = f;
        tmp[f] = idx[i];
        if (f == fronts) {
            ++fronts;
        }
    }
    /* Stable insertion sort by rank keeps length order inside a front. */
    for (i = 1; i < n; ++i) {
        int32_t m = idx[i];
        j = i;
        while (j > 0 && ga->rank[idx[j - 1]] > ga->rank[m]) {
            idx[j] = idx[j - 1];
            --j;
        }
        idx[j] = m;
    }
    for (i = 0; i < n; i = j) {
        double dl, ds;
        int32_t a, k;
        for (j = i; j < n && ga->rank[idx[j]] == ga->rank[idx[i]]; ++j) {
        }
        a = j - 1; /* front occupies idx[i..j) */
        dl = ga->pool[idx[a]].obj.length - ga->pool[idx[i]].obj.length;
        ds = ga->pool[idx[i]].obj.safety - ga->pool[idx[a]].obj.safety;
        ga->crowd[idx[i]] = HUGE_VAL;
        ga->crowd[idx[a]] = HUGE_VAL;
        for (k = i + 1; k < a; ++k) {
            const imoabc_objectives_t *p = &ga->pool[idx[k - 1]].obj;
            const imoabc_objectives_t *q = &ga->pool[idx[k + 1]].obj;
            double c = 0.0;
            if (dl > 0.0) {
                c += (q->length - p->length) / dl;
            }
            if (ds > 0.0) {
                c += (p->safety - q->safety) / ds;
            }
            ga->crowd[idx[k]] = c;
        }
    }
}

/* Crowded comparison: lower rank, then larger crowding. */
static int32_t better(const imoabc_nsga2_t *ga, int32_t a, int32_t b)
{
    return ga->rank[a] < ga->rank[b] || (ga->rank[a] == ga->rank[b] && ga->crowd[a] > ga->crowd[b]);
}

static int32_t tournament(imoabc_nsga2_t *ga)
{
    int32_t n = ga->cfg.population;
    int32_t a = ga->parent[rng_below(ga, n)], b = ga->parent[rng_below(ga, n)];

    if (better(ga, a, b)) {
        return a;
    }
    if (better(ga, b, a)) {
        return b;
    }
    return imoabc_rng_uniform(&ga->rng) < 0.5 ? a : b;
}

/* ---- steps ----------------------------------------------------------------- */

/* Without a map nadir: 1.1 x the worst objectives of the individuals so
 * far (provisional during initialisation, frozen at its end), as IMO-ABC. */
static void nadir_from_population(imoabc_nsga2_t *ga)
{
    double ml = 0.0, ms = 0.0;
    int32_t i;

    if (ga->cfg.has_nadir) {
        return;
    }
    for (i = 0; i < ga->filled; ++i) {
        ml = fmax(ml, ga->pool[i].obj.length);
        ms = fmax(ms, ga->pool[i].obj.safety);
    }
    imoabc_front_set_nadir_from_worst(&ga->front, ml, ms);
}

static void finish_init(imoabc_nsga2_t *ga)
{
    int32_t i, n = ga->cfg.population;

    for (i = 0; i < n; ++i) {
        ga->parent[i] = i;
    }
    sort_rank_crowd(ga, ga->parent, n);
    imoabc_steps_search(&ga->progress, &ga->front);
}

static imoabc_status_t init_step(imoabc_nsga2_t *ga)
{
    imoabc_path_t *p = &ga->pool[ga->filled];
    imoabc_status_t st = make_initial(ga, p);

    if (st == IMOABC_ERR_NO_PATH && ga->filled > 0) {
        /* This slot failed (rare: the RRT bound was hit): repeat a member. */
        imoabc_path_copy(p, &ga->pool[rng_below(ga, ga->filled)]);
        st = IMOABC_OK;
    }
    if (st == IMOABC_OK) {
        st = evaluate(ga, p);
    }
    if (st != IMOABC_OK) {
        return st;
    }
    ga->filled += 1;
    nadir_from_population(ga);
    if (ga->filled >= ga->cfg.population) {
        finish_init(ga);
    }
    return IMOABC_OK;
}

/* Survival: the first population members of idx (rank, then length)
 * front by front; the front that does not fit gives its least crowded
 * members (largest distance first). */
static void survive(imoabc_nsga2_t *ga, int32_t total)
{
    int32_t n = ga->cfg.population, taken = 0, i = 0, j;

    while (i < total && taken < n) {
        int32_t a;
        for (j = i; j < total && ga->rank[ga->idx[j]] == ga->rank[ga->idx[i]]; ++j) {
        }
        if (taken + (j - i) > n) {
            /* Partial front idx[i..j): insertion sort by crowding, descending. */
            for (a = i + 1; a < j; ++a) {
                int32_t m = ga->idx[a], b = a;
                while (b > i && ga->crowd[ga->idx[b - 1]] < ga->crowd[m]) {
                    ga->idx[b] = ga->idx[b - 1];
                    --b;
                }
                ga->idx[b] = m;
            }
            j = i + (n - taken);
        }
        for (a = i; a < j; ++a) {
            ga->parent[taken++] = ga->idx[a];
        }
        i = j;
    }
}

/* One generation: population offspring into the pool slots the parents do
 * not hold, then (mu + lambda) survival over all 2N. */
static imoabc_status_t generation(imoabc_nsga2_t *ga)
{
    int32_t n = ga->cfg.population, i, made = 0;
    int32_t *slot = ga->members; /* first as flags, then as the member list */
    imoabc_ops_t o = ops_of(ga);

    for (i = 0; i < 2 * n; ++i) {
        slot[i] = 0;
    }
    for (i = 0; i < n; ++i) {
        slot[ga->parent[i]] = 1;
    }
    for (i = 0; i < 2 * n && made < n; ++i) {
        if (!slot[i]) {
            ga->idx2[made++] = i; /* free slots for the offspring */
        }
    }
    for (i = 0; i < n; ++i) {
        int32_t a = tournament(ga), b = tournament(ga);
        imoabc_path_t *c = &ga->pool[ga->idx2[i]];
        imoabc_status_t st;
        if (!(imoabc_rng_uniform(&ga->rng) < ga->cfg.crossover_prob) ||
            !imoabc_op_cross(&o, &ga->pool[a], NULL, &ga->pool[b], NULL, c, NULL)) {
            imoabc_path_copy(c, &ga->pool[a]);
        }
        if (imoabc_rng_uniform(&ga->rng) < ga->cfg.mutation_prob) {
            mutate(ga, c);
        }
        refine(ga, c);
        st = evaluate(ga, c);
        if (st != IMOABC_OK) {
            return st;
        }
    }
    for (i = 0; i < 2 * n; ++i) {
        slot[i] = i;
    }
    sort_rank_crowd(ga, slot, 2 * n);
    survive(ga, 2 * n);
    return IMOABC_OK;
}

imoabc_status_t imoabc_nsga2_step(imoabc_nsga2_t *ga)
{
    imoabc_status_t st;

    if (IMOABC_STATE_CHECK(ga) != IMOABC_OK) {
        return IMOABC_STATE_CHECK(ga);
    }
    st = imoabc_steps_gate(&ga->progress);
    if (st != IMOABC_OK) {
        return st;
    }
    if (ga->progress.phase == IMOABC_PHASE_INIT) {
        return imoabc_steps_init_done(&ga->progress, init_step(ga));
    }
    return imoabc_steps_iteration_done(&ga->progress, generation(ga), &ga->front,
                                       ga->cfg.max_iterations);
}

imoabc_status_t imoabc_nsga2_run(imoabc_nsga2_t *ga)
{
    imoabc_status_t st = IMOABC_OK;
    int64_t guard, bound;

    if (IMOABC_STATE_CHECK(ga) != IMOABC_OK) {
        return IMOABC_STATE_CHECK(ga);
    }
    /* Init takes population steps, the search max_iterations. */
    bound = (int64_t)ga->cfg.population + ga->cfg.max_iterations + 2;
    for (guard = 0; guard < bound && st == IMOABC_OK; ++guard) {
        st = imoabc_nsga2_step(ga);
    }
    return st == IMOABC_ERR_DONE ? IMOABC_OK : st;
}

imoabc_phase_t imoabc_nsga2_phase(const imoabc_nsga2_t *ga)
{
    return ga == NULL ? IMOABC_PHASE_INIT : ga->progress.phase;
}

imoabc_status_t imoabc_nsga2_result(imoabc_nsga2_t *ga, imoabc_result_t *res)
{
    if (res == NULL || IMOABC_STATE_CHECK(ga) != IMOABC_OK) {
        return res == NULL ? IMOABC_ERR_INVAL : IMOABC_STATE_CHECK(ga);
    }
    return imoabc_steps_result(&ga->progress, &ga->front, res);
}

imoabc_status_t imoabc_nsga2_progress(const imoabc_nsga2_t *ga, imoabc_progress_t *p)
{
    if (p == NULL || IMOABC_STATE_CHECK(ga) != IMOABC_OK) {
        return p == NULL ? IMOABC_ERR_INVAL : IMOABC_STATE_CHECK(ga);
    }
    imoabc_steps_report(&ga->progress, &ga->front, p);
    return IMOABC_OK;
}
