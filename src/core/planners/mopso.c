/*
 * mopso.c - MO-PSO baseline after Zhang, Gong and Zhang 2013 (see
 * imoabc/mopso.h and docs/baselines.md): particles on the space-segmentation
 * lines, constrained dominance, self-adaptive mutation, an external archive
 * and crowding-based leader selection.
 *
 * Core rules: no heap, no I/O, libm only; every loop has a visible bound.
 */
#include "imoabc/mopso.h"

#include <math.h>

#include "core/internal.h"
#include "core/operators/operators.h"
#include "core/planners/baselines.h"
#include "core/progress.h"

/* Feasible placements tried on the S-T lines before the map is taken for
 * one where no S-T frame path exists (a trap). */
#define MOPSO_FRAME_PROBES 3
#define MOPSO_RRT_ATTEMPTS 3

/* ---- helpers ------------------------------------------------------------- */

static double uni(imoabc_mopso_t *ps)
{
    return imoabc_rng_uniform(&ps->rng);
}

static imoabc_point_t line_point(const imoabc_mopso_t *ps, int32_t k, double s)
{
    imoabc_point_t p;
    p.x = ps->mid[k].x + s * ps->nrm.x;
    p.y = ps->mid[k].y + s * ps->nrm.y;
    return p;
}

/* The path of a position vector: S, P1 .. Pn, T (never shortened, so the
 * points map back to the lines). */
static void build_path(const imoabc_mopso_t *ps, const double *x, imoabc_path_t *p)
{
    int32_t k;

    p->count = ps->lines + 2;
    p->pt[0] = ps->start;
    for (k = 0; k < ps->lines; ++k) {
        p->pt[k + 1] = line_point(ps, k, x[k]);
    }
    p->pt[ps->lines + 1] = ps->goal;
}

/* Evaluate position x into obj / viol (violation = blocked segments); a
 * feasible path is offered to the archive. */
static imoabc_status_t evaluate(imoabc_mopso_t *ps, const double *x, imoabc_objectives_t *obj,
                                double *viol)
{
    imoabc_path_t *p = ps->work;
    imoabc_status_t st;
    int32_t k, blocked = 0;

    build_path(ps, x, p);
    st = imoabc_front_evaluate(&ps->front, ps->grid, p, NULL);
    if (st == IMOABC_OK) {
        *obj = p->obj;
        *viol = 0.0;
        return IMOABC_OK;
    }
    if (st != IMOABC_ERR_COLLISION) {
        return st;
    }
    for (k = 0; k + 1 < p->count; ++k) {
        blocked += !imoabc_segment_free(ps->grid, p->pt[k], p->pt[k + 1]);
    }
    *viol = (double)(blocked > 0 ? blocked : 1);
    obj->length = HUGE_VAL;
    obj->safety = HUGE_VAL;
    return IMOABC_OK;
}

/* Constrained dominance (Deb): feasible beats infeasible, fewer blocked
 * segments beat more, Pareto dominance between feasible ones. */
static int32_t cdominates(const imoabc_objectives_t *a, double va, const imoabc_objectives_t *b,
                          double vb)
{
    if (va <= 0.0 && vb > 0.0) {
        return 1;
    }
    if (va > 0.0) {
        return vb > 0.0 && va < vb;
    }
    return imoabc_dominates(a, b);
}

/* ---- the lines --------------------------------------------------------- */

/* n lines at S + t (T - S), t evenly spaced strictly inside (t0, t1). Lines
 * that miss the map (possible only beyond S-T) get an empty span and are
 * clamped to the nearest map point by their span [lo, lo]. */
static void lay_lines(imoabc_mopso_t *ps, int32_t n, double t0, double t1)
{
    double dx = ps->goal.x - ps->start.x, dy = ps->goal.y - ps->start.y;
    int32_t k;

    ps->lines = n;
    for (k = 0; k < n; ++k) {
        double t = t0 + (t1 - t0) * (double)(k + 1) / (double)(n + 1);
        ps->mid[k].x = ps->start.x + t * dx;
        ps->mid[k].y = ps->start.y + t * dy;
        imoabc_grid_line_span(ps->grid, ps->mid[k], ps->nrm, &ps->lo[k], &ps->hi[k]);
        if (!(ps->hi[k] >= ps->lo[k])) {
            ps->hi[k] = ps->lo[k] = 0.0;
        }
    }
}

/* Depth-first feasible placement, one point per line, resampling a line up
 * to seg_tries times and then backing up one line. Returns 1 on success. */
static int32_t place_feasible(imoabc_mopso_t *ps, double *x)
{
    int32_t used[IMOABC_MAX_SEG_LINES];
    int32_t n = ps->lines, tries = ps->cfg.seg_tries, k = 0, budget;

    used[0] = 0;
    for (budget = tries * n * 4; budget > 0 && k < n; --budget) {
        imoabc_point_t prev = k == 0 ? ps->start : line_point(ps, k - 1, x[k - 1]);
        imoabc_point_t p;
        double s;
        if (used[k] >= tries) {
            used[k] = 0; /* the line backed up to keeps its own count */
            k = k > 0 ? k - 1 : 0;
            continue;
        }
        ++used[k];
        s = ps->lo[k] + uni(ps) * (ps->hi[k] - ps->lo[k]);
        p = line_point(ps, k, s);
        if (!imoabc_grid_point_free(ps->grid, p) || !imoabc_segment_free(ps->grid, prev, p)) {
            continue;
        }
        if (k == n - 1 && !imoabc_segment_free(ps->grid, p, ps->goal)) {
            continue;
        }
        x[k] = s;
        ++k;
        if (k < n) {
            used[k] = 0;
        }
    }
    return k == n;
}

static int32_t auto_lines(const imoabc_mopso_t *ps, double span_units)
{
    double n;

    if (ps->cfg.seg_lines > 0) {
        return ps->cfg.seg_lines;
    }
    n = floor(span_units / (ps->cfg.line_spacing_cells * ps->grid->resolution) + 0.5);
    n = n < 3.0 ? 3.0 : (n > 30.0 ? 30.0 : n);
    return (int32_t)n;
}

/* Lay n lines over (t0, t1) and look for a feasible placement; while none
 * is found and the line count is automatic, refine (1.5 x the lines, up
 * to `refinements` times): coarse lines cannot bend round a corner. */
static int32_t try_frame(imoabc_mopso_t *ps, int32_t n, double t0, double t1, int32_t refinements)
{
    double *probe = ps->x; /* particle 0's slot: rewritten by its init */
    int32_t r, a;

    for (r = 0; r <= refinements; ++r) {
        lay_lines(ps, n, t0, t1);
        for (a = 0; a < MOPSO_FRAME_PROBES; ++a) {
            if (place_feasible(ps, probe)) {
                return 1;
            }
        }
        if (ps->cfg.seg_lines > 0 || n >= IMOABC_MAX_SEG_LINES) {
            break;
        }
        n = n + n / 2 + 1 > IMOABC_MAX_SEG_LINES ? IMOABC_MAX_SEG_LINES : n + n / 2 + 1;
    }
    return 0;
}

/* The paper's frame (lines between S and T) unless no feasible placement is
 * found there even with finer lines; then lines over the S-T extent of one
 * RRT path, two line spacings beyond it on each side (inside the map), so
 * that a trap opening away from the start can be entered from behind the
 * goal. When that frame too has no feasible placement, it is kept and the
 * mutation repairs the particles. */
static imoabc_status_t lay_frame(imoabc_mopso_t *ps)
{
    double dx = ps->goal.x - ps->start.x, dy = ps->goal.y - ps->start.y;
    double len = hypot(dx, dy), tmin = 0.0, tmax = 1.0, pad, lo = HUGE_VAL, hi = -HUGE_VAL;
    imoabc_ops_t o;
    imoabc_status_t st = IMOABC_ERR_NO_PATH;
    int32_t a, k, n;

    ps->nrm.x = -dy / len;
    ps->nrm.y = dx / len;
    ps->extended = 0;
    if (try_frame(ps, auto_lines(ps, len), 0.0, 1.0, 1)) {
        return IMOABC_OK;
    }
    imoabc_ops_init(&o, ps->grid, &ps->rng, ps->start, ps->goal, &ps->front.cache);
    for (a = 0; a < MOPSO_RRT_ATTEMPTS && st == IMOABC_ERR_NO_PATH; ++a) {
        st = imoabc_op_rrt(&o, ps->nodes, ps->chain, ps->bins, ps->cfg.rrt_max_nodes,
                           ps->rrt_step, ps->cfg.rrt_goal_bias, ps->work);
    }
    if (st != IMOABC_OK) {
        return st;
    }
    for (k = 0; k < ps->work->count; ++k) {
        double t = ((ps->work->pt[k].x - ps->start.x) * dx +
                    (ps->work->pt[k].y - ps->start.y) * dy) / (len * len);
        tmin = fmin(tmin, t);
        tmax = fmax(tmax, t);
    }
    for (k = 0; k < 4; ++k) { /* the map corners' S-T extent bounds the lines */
        double cx = ps->grid->origin_x + (k & 1 ? o.world_w : 0.0);
        double cy = ps->grid->origin_y + (k & 2 ? o.world_h : 0.0);
        double t = ((cx - ps->start.x) * dx + (cy - ps->start.y) * dy) / (len * len);
        lo = fmin(lo, t);
        hi = fmax(hi, t);
    }
    n = auto_lines(ps, (tmax - tmin) * len);
    pad = 2.0 * (tmax - tmin) / (double)(n + 1);
    ps->extended = 1;
    (void)try_frame(ps, n, fmax(tmin - pad, lo), fmin(tmax + pad, hi), 4);
    return IMOABC_OK;
}

/* ---- init ---------------------------------------------------------------- */

imoabc_status_t imoabc_mopso_init(imoabc_mopso_t *ps, const imoabc_mopso_config_t *cfg,
                                  const imoabc_grid_t *grid, imoabc_point_t start,
                                  imoabc_point_t goal, void *buf, size_t len)
{
    imoabc_status_t st;
    imoabc_arena_t a;
    double diag;

    if (ps == NULL) {
        return IMOABC_ERR_INVAL;
    }
    ps->grid = NULL; /* a failed init leaves a state that step refuses */
    if (cfg == NULL) {
        return IMOABC_ERR_INVAL; /* as imoabc_init_check would say; explicit for the analyzer */
    }
    st = imoabc_init_check(imoabc_mopso_config_check(cfg), grid, buf, start, goal,
                           cfg->has_nadir ? &cfg->nadir : NULL);
    if (st != IMOABC_OK) {
        return st;
    }
    imoabc_arena_init(&a, buf, len);
    imoabc_mopso_carve(ps, cfg, &a);
    if (imoabc_arena_failed(&a)) {
        return IMOABC_ERR_NOMEM;
    }
    ps->cfg = *cfg;
    ps->start = start;
    ps->goal = goal;
    imoabc_rng_seed(&ps->rng, cfg->seed, 0x6d6f70736fu); /* a stream of its own */
    imoabc_steps_start(&ps->progress);
    ps->filled = 0;
    ps->framed = 0;
    ps->extended = 0;
    ps->lines = 0;
    st = imoabc_front_setup(&ps->front, cfg->archive_capacity, cfg->max_iterations, start, goal,
                            cfg->has_nadir ? &cfg->nadir : NULL);
    if (st != IMOABC_OK) {
        return st;
    }
    diag = hypot(imoabc_grid_world_width(grid), imoabc_grid_world_height(grid));
    ps->rrt_step = cfg->rrt_step > 0.0 ? cfg->rrt_step : fmax(2.0 * grid->resolution, diag / 40.0);
    ps->grid = grid;
    return IMOABC_OK;
}

/* ---- steps ----------------------------------------------------------------- */

/* Without a map nadir: 1.1 x the worst objectives of the feasible
 * particles so far (provisional during initialisation, frozen at its end),
 * as IMO-ABC does from its population; 2 |ST| and safety 1 while none is
 * feasible. */
static void nadir_from_swarm(imoabc_mopso_t *ps)
{
    double ml = 0.0, ms = 0.0;
    int32_t i;

    if (ps->cfg.has_nadir) {
        return;
    }
    for (i = 0; i < ps->filled; ++i) {
        if (ps->viol[i] <= 0.0) {
            ml = fmax(ml, ps->obj[i].length);
            ms = fmax(ms, ps->obj[i].safety);
        }
    }
    if (ml <= 0.0) {
        ml = 2.0 * ps->front.ideal.length;
    }
    imoabc_front_set_nadir_from_worst(&ps->front, ml, ms);
}

static void finish_init(imoabc_mopso_t *ps)
{
    imoabc_steps_search(&ps->progress, &ps->front);
}

static imoabc_status_t init_step(imoabc_mopso_t *ps)
{
    int32_t i = ps->filled, n, k;
    double *x, *v, *pb;
    imoabc_status_t st;

    if (!ps->framed) {
        st = lay_frame(ps);
        if (st != IMOABC_OK) {
            return st;
        }
        ps->framed = 1;
    }
    n = ps->lines;
    x = ps->x + (size_t)i * IMOABC_MAX_SEG_LINES;
    v = ps->v + (size_t)i * IMOABC_MAX_SEG_LINES;
    pb = ps->pb + (size_t)i * IMOABC_MAX_SEG_LINES;
    if (!ps->cfg.init_feasible || !place_feasible(ps, x)) {
        for (k = 0; k < n; ++k) {
            x[k] = ps->lo[k] + uni(ps) * (ps->hi[k] - ps->lo[k]);
        }
    }
    for (k = 0; k < n; ++k) {
        v[k] = 0.0;
        pb[k] = x[k];
    }
    st = evaluate(ps, x, &ps->obj[i], &ps->viol[i]);
    if (st != IMOABC_OK) {
        return st;
    }
    ps->pb_obj[i] = ps->obj[i];
    ps->pb_viol[i] = ps->viol[i];
    ps->filled += 1;
    nadir_from_swarm(ps);
    if (ps->filled >= ps->cfg.population) {
        finish_init(ps);
    }
    return IMOABC_OK;
}

/* The leader pool of one iteration: the archive as it was when the
 * iteration began (the swarm moves synchronously; the archive changes as
 * particles are evaluated), each member's line offsets and its crowding
 * distance. Members sorted by length are also sorted by safety,
 * descending. */
static void leader_pool(imoabc_mopso_t *ps)
{
    int32_t n = ps->front.archive.count, i, j, k;
    int32_t *idx = ps->lead_idx;
    double dl, ds;

    ps->leaders = n;
    for (i = 0; i < n; ++i) {
        const imoabc_path_t *p = &ps->front.archive.slots[i];
        double *g = ps->lead_pos + (size_t)i * IMOABC_MAX_SEG_LINES;
        for (k = 0; k < ps->lines; ++k) {
            g[k] = (p->pt[k + 1].x - ps->mid[k].x) * ps->nrm.x +
                   (p->pt[k + 1].y - ps->mid[k].y) * ps->nrm.y;
        }
    }

    for (i = 0; i < n; ++i) {
        int32_t m = i;
        j = i;
        while (j > 0 && ps->front.archive.slots[idx[j - 1]].obj.length > ps->front.archive.slots[m].obj.length) {
            idx[j] = idx[j - 1];
            --j;
        }
        idx[j] = m;
    }
    if (n == 0) {
        return;
    }
    dl = ps->front.archive.slots[idx[n - 1]].obj.length - ps->front.archive.slots[idx[0]].obj.length;
    ds = ps->front.archive.slots[idx[0]].obj.safety - ps->front.archive.slots[idx[n - 1]].obj.safety;
    ps->lead_crowd[idx[0]] = HUGE_VAL;
    ps->lead_crowd[idx[n - 1]] = HUGE_VAL;
    for (i = 1; i + 1 < n; ++i) {
        const imoabc_objectives_t *p = &ps->front.archive.slots[idx[i - 1]].obj;
        const imoabc_objectives_t *q = &ps->front.archive.slots[idx[i + 1]].obj;
        double c = 0.0;
        if (dl > 0.0) {
            c += (q->length - p->length) / dl;
        }
        if (ds > 0.0) {
            c += fabs(p->safety - q->safety) / ds;
        }
        ps->lead_crowd[idx[i]] = c;
    }
}

/* The leader's position into g: the less crowded of two random archive
 * members, read back from its points; without a feasible path yet, the
 * personal best with the smallest violation. */
static const double *choose_leader(imoabc_mopso_t *ps, int32_t best_infeasible)
{
    int32_t n = ps->leaders;

    if (n > 0) {
        int32_t a = (int32_t)imoabc_rng_below(&ps->rng, (uint32_t)n);
        int32_t b = (int32_t)imoabc_rng_below(&ps->rng, (uint32_t)n);
        if (ps->lead_crowd[b] > ps->lead_crowd[a]) {
            a = b;
        }
        return ps->lead_pos + (size_t)a * IMOABC_MAX_SEG_LINES;
    }
    return ps->pb + (size_t)best_infeasible * IMOABC_MAX_SEG_LINES;
}

static double clamp_line(const imoabc_mopso_t *ps, int32_t k, double s, double *v)
{
    if (s < ps->lo[k]) {
        *v = 0.0;
        return ps->lo[k];
    }
    if (s > ps->hi[k]) {
        *v = 0.0;
        return ps->hi[k];
    }
    return s;
}

/* Self-adaptive mutation: the points at either end of a blocked segment
 * are re-drawn on their lines (each with repair_prob), so the more blocked
 * a path, the more it changes; a feasible particle gets a random step on
 * one line with a probability and size that shrink over the run. */
static void mutate(imoabc_mopso_t *ps, double *x, double *v, double progress, int32_t was_blocked)
{
    int32_t n = ps->lines, k, blocked = 0;
    imoabc_point_t prev = ps->start;
    int32_t redraw[IMOABC_MAX_SEG_LINES + 1];

    for (k = 0; k < n; ++k) {
        redraw[k] = 0;
    }
    /* Only a particle whose last path was blocked is checked segment by
     * segment: for the others the check would cost a second traversal of
     * every segment per iteration, and a newly blocked one is caught at its
     * next iteration. */
    for (k = 0; was_blocked && k <= n; ++k) {
        imoabc_point_t p = k < n ? line_point(ps, k, x[k]) : ps->goal;
        if (!imoabc_segment_free(ps->grid, prev, p)) {
            ++blocked;
            if (k > 0) {
                redraw[k - 1] = 1;
            }
            if (k < n) {
                redraw[k] = 1;
            }
        }
        prev = p;
    }
    if (blocked > 0) {
        for (k = 0; k < n; ++k) {
            if (redraw[k] && uni(ps) < ps->cfg.repair_prob) {
                x[k] = ps->lo[k] + uni(ps) * (ps->hi[k] - ps->lo[k]);
                v[k] = 0.0;
            }
        }
        return;
    }
    if (uni(ps) < ps->cfg.mutation_prob * (1.0 - progress)) {
        double span;
        k = (int32_t)imoabc_rng_below(&ps->rng, (uint32_t)n);
        span = ps->hi[k] - ps->lo[k];
        x[k] += (2.0 * uni(ps) - 1.0) * ps->cfg.mutation_scale * span * (1.0 - progress);
        x[k] = clamp_line(ps, k, x[k], &v[k]);
    }
}

static imoabc_status_t iterate(imoabc_mopso_t *ps)
{
    int32_t np = ps->cfg.population, n = ps->lines, i, k, best_inf = 0;
    double progress = (double)ps->progress.iteration / (double)ps->cfg.max_iterations;
    double w = ps->cfg.w_start + (ps->cfg.w_end - ps->cfg.w_start) *
                                     (double)(ps->progress.iteration + 1) / (double)ps->cfg.max_iterations;

    leader_pool(ps);
    for (i = 1; i < np; ++i) {
        if (ps->pb_viol[i] < ps->pb_viol[best_inf]) {
            best_inf = i;
        }
    }
    for (i = 0; i < np; ++i) {
        double *x = ps->x + (size_t)i * IMOABC_MAX_SEG_LINES;
        double *v = ps->v + (size_t)i * IMOABC_MAX_SEG_LINES;
        double *pb = ps->pb + (size_t)i * IMOABC_MAX_SEG_LINES;
        const double *g = choose_leader(ps, best_inf);
        imoabc_status_t st;
        for (k = 0; k < n; ++k) {
            double vmax = ps->cfg.vmax_frac * (ps->hi[k] - ps->lo[k]);
            double r1 = uni(ps), r2 = uni(ps);
            v[k] = w * v[k] + ps->cfg.c1 * r1 * (pb[k] - x[k]) + ps->cfg.c2 * r2 * (g[k] - x[k]);
            v[k] = v[k] > vmax ? vmax : (v[k] < -vmax ? -vmax : v[k]);
            x[k] = clamp_line(ps, k, x[k] + v[k], &v[k]);
        }
        mutate(ps, x, v, progress, ps->viol[i] > 0.0);
        st = evaluate(ps, x, &ps->obj[i], &ps->viol[i]);
        if (st != IMOABC_OK) {
            return st;
        }
        /* Personal best: replaced when dominated, by a coin when neither
         * dominates the other. */
        if (cdominates(&ps->obj[i], ps->viol[i], &ps->pb_obj[i], ps->pb_viol[i]) ||
            (!cdominates(&ps->pb_obj[i], ps->pb_viol[i], &ps->obj[i], ps->viol[i]) &&
             uni(ps) < 0.5)) {
            for (k = 0; k < n; ++k) {
                pb[k] = x[k];
            }
            ps->pb_obj[i] = ps->obj[i];
            ps->pb_viol[i] = ps->viol[i];
        }
    }
    return IMOABC_OK;
}

imoabc_status_t imoabc_mopso_step(imoabc_mopso_t *ps)
{
    imoabc_status_t st;

    if (IMOABC_STATE_CHECK(ps) != IMOABC_OK) {
        return IMOABC_STATE_CHECK(ps);
    }
    st = imoabc_steps_gate(&ps->progress);
    if (st != IMOABC_OK) {
        return st;
    }
    if (ps->progress.phase == IMOABC_PHASE_INIT) {
        return imoabc_steps_init_done(&ps->progress, init_step(ps));
    }
    return imoabc_steps_iteration_done(&ps->progress, iterate(ps), &ps->front,
                                       ps->cfg.max_iterations);
}

imoabc_status_t imoabc_mopso_run(imoabc_mopso_t *ps)
{
    imoabc_status_t st = IMOABC_OK;
    int64_t guard, bound;

    if (IMOABC_STATE_CHECK(ps) != IMOABC_OK) {
        return IMOABC_STATE_CHECK(ps);
    }
    bound = (int64_t)ps->cfg.population + ps->cfg.max_iterations + 2;
    for (guard = 0; guard < bound && st == IMOABC_OK; ++guard) {
        st = imoabc_mopso_step(ps);
    }
    return st == IMOABC_ERR_DONE ? IMOABC_OK : st;
}

imoabc_phase_t imoabc_mopso_phase(const imoabc_mopso_t *ps)
{
    return ps == NULL ? IMOABC_PHASE_INIT : ps->progress.phase;
}

imoabc_status_t imoabc_mopso_result(imoabc_mopso_t *ps, imoabc_result_t *res)
{
    if (res == NULL || IMOABC_STATE_CHECK(ps) != IMOABC_OK) {
        return res == NULL ? IMOABC_ERR_INVAL : IMOABC_STATE_CHECK(ps);
    }
    return imoabc_steps_result(&ps->progress, &ps->front, res);
}

imoabc_status_t imoabc_mopso_progress(const imoabc_mopso_t *ps, imoabc_progress_t *p)
{
    if (p == NULL || IMOABC_STATE_CHECK(ps) != IMOABC_OK) {
        return p == NULL ? IMOABC_ERR_INVAL : IMOABC_STATE_CHECK(ps);
    }
    imoabc_steps_report(&ps->progress, &ps->front, p);
    return IMOABC_OK;
}
