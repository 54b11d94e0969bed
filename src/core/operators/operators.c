/*
 * operators.c - initialisation methods and path operators of IMO-ABC
 * (paper 3.2-3.5). Choices the paper leaves open are in docs/algorithm.md.
 */
#include "core/operators/operators.h"

#include <math.h>

#include "core/internal.h"
#include "core/operators/rrt_index.h"

void imoabc_path_copy(imoabc_path_t *dst, const imoabc_path_t *src)
{
    int32_t i;

    dst->count = src->count;
    for (i = 0; i < src->count; ++i) {
        dst->pt[i] = src->pt[i];
    }
    dst->obj = src->obj;
}

static double dist2(imoabc_point_t a, imoabc_point_t b)
{
    double dx = a.x - b.x, dy = a.y - b.y;
    return dx * dx + dy * dy;
}

static imoabc_point_t random_point(const imoabc_ops_t *ops)
{
    imoabc_point_t p;
    p.x = ops->x0 + imoabc_rng_uniform(ops->rng) * ops->world_w;
    p.y = ops->y0 + imoabc_rng_uniform(ops->rng) * ops->world_h;
    return p;
}

static int32_t seg_free(const imoabc_ops_t *ops, imoabc_point_t a, imoabc_point_t b)
{
    return imoabc_segment_free(ops->grid, a, b);
}

/* A segment that becomes part of a candidate path: checked through the
 * segment cache, so the candidate's evaluation finds its cost there. */
static int32_t path_seg_free(const imoabc_ops_t *ops, imoabc_point_t a, imoabc_point_t b)
{
    return imoabc_segment_free_cached(ops->grid, a, b, ops->cache);
}

/* The same check for an operator that keeps its path's segment summaries
 * (sum != NULL): the walk that proves the segment free also gives its
 * summary. Shortening and crossing test the same pairs of points again and
 * again while their paths stay unchanged, so they go through the cache. */
static int32_t seg_free_into(const imoabc_ops_t *ops, imoabc_point_t a, imoabc_point_t b,
                             imoabc_seg_summary_t *sum)
{
    return sum != NULL ? imoabc_segment_summary(ops->grid, a, b, ops->cache, sum)
                       : path_seg_free(ops, a, b);
}

/* For a point the local search has just drawn: no segment to it was ever
 * walked, so with summaries the cache is skipped, lookup and store. */
static int32_t drawn_seg_free(const imoabc_ops_t *ops, imoabc_point_t a, imoabc_point_t b,
                              imoabc_seg_summary_t *sum)
{
    return sum != NULL ? imoabc_segment_summary(ops->grid, a, b, NULL, sum)
                       : path_seg_free(ops, a, b);
}

/* A new point must be free before any segment to it can be: this O(1) test
 * rejects most bad draws without walking a segment's cells. */
static int32_t point_ok(const imoabc_ops_t *ops, imoabc_point_t p)
{
    return imoabc_grid_point_free(ops->grid, p);
}

/* Remove points that repeat their predecessor exactly: zero-length segments
 * carry nothing and would confuse crossing. The last point keeps the goal's
 * coordinates because a dropped repeat has the same ones. */
static void drop_repeats(imoabc_path_t *p)
{
    int32_t i, m = 1;

    for (i = 1; i < p->count; ++i) {
        if (p->pt[i].x != p->pt[m - 1].x || p->pt[i].y != p->pt[m - 1].y) {
            p->pt[m++] = p->pt[i];
        }
    }
    p->count = m;
}

/* ---- RRT --------------------------------------------------------------- */

/* Greedy line-of-sight reduction of the raw polyline raw[0..n) into out:
 * from each kept point jump to the farthest raw point it sees. Consecutive
 * raw points see each other (they are tree edges), so this always advances.
 * Used only when a raw RRT path does not fit IMOABC_MAX_PATH_POINTS. */
static int32_t reduce_raw(const imoabc_ops_t *ops, const imoabc_point_t *raw, int32_t n,
                          imoabc_path_t *out)
{
    int32_t i = 0;

    out->count = 0;
    out->pt[out->count++] = raw[0];
    while (i < n - 1) {
        int32_t j;
        for (j = n - 1; j > i + 1; --j) {
            if (seg_free(ops, raw[i], raw[j])) {
                break;
            }
        }
        if (out->count >= IMOABC_MAX_PATH_POINTS) {
            return 0;
        }
        out->pt[out->count++] = raw[j];
        i = j;
    }
    return 1;
}

/* Chain from the root to node leaf, then the goal, into chain[]; returns
 * its length (the tree depth bounds the walk). */
static int32_t tree_chain(const imoabc_ops_t *ops, const imoabc_rrt_node_t *nodes,
                          int32_t count, int32_t leaf, imoabc_point_t *chain)
{
    int32_t depth = 0, k = leaf, i;

    while (k >= 0 && depth < count) {
        ++depth;
        k = nodes[k].parent;
    }
    k = leaf;
    for (i = depth - 1; i >= 0; --i) {
        chain[i].x = nodes[k].x;
        chain[i].y = nodes[k].y;
        k = nodes[k].parent;
    }
    chain[depth] = ops->goal;
    return depth + 1;
}

imoabc_status_t imoabc_op_rrt(const imoabc_ops_t *ops, imoabc_rrt_node_t *nodes,
                              imoabc_point_t *chain, int32_t *bins, int32_t max_nodes,
                              double step, double goal_bias, imoabc_path_t *out)
{
    imoabc_rrt_index_t ix;
    int32_t count = 1;
    int32_t draws;
    /* A draw whose extension collides adds no node; bound the draws too. */
    int32_t max_draws = max_nodes * 8;

    imoabc_rrt_index_init(&ix, bins, ops->x0, ops->y0, ops->world_w, ops->world_h);
    nodes[0].x = ops->start.x;
    nodes[0].y = ops->start.y;
    nodes[0].parent = -1;
    imoabc_rrt_index_add(&ix, nodes, 0);
    for (draws = 0; draws < max_draws && count < max_nodes; ++draws) {
        imoabc_point_t q = imoabc_rng_uniform(ops->rng) < goal_bias ? ops->goal
                                                                    : random_point(ops);
        imoabc_point_t near, nw;
        double d2, d;
        int32_t bi = imoabc_rrt_index_nearest(&ix, nodes, count, q, &d2), n, i;

        d = sqrt(d2);
        if (d <= 1e-12) {
            continue;
        }
        near.x = nodes[bi].x;
        near.y = nodes[bi].y;
        nw = q;
        if (d > step) {
            nw.x = near.x + (q.x - near.x) * (step / d);
            nw.y = near.y + (q.y - near.y) * (step / d);
        }
        if (!point_ok(ops, nw) || !seg_free(ops, near, nw)) {
            continue; /* the paper: regenerate the random point */
        }
        nodes[count].x = nw.x;
        nodes[count].y = nw.y;
        nodes[count].parent = bi;
        imoabc_rrt_index_add(&ix, nodes, count);
        ++count;
        if (!(dist2(nw, ops->goal) < step * step && seg_free(ops, nw, ops->goal))) {
            continue;
        }
        n = tree_chain(ops, nodes, count, count - 1, chain);
        if (n <= IMOABC_MAX_PATH_POINTS) {
            out->count = n;
            for (i = 0; i < n; ++i) {
                out->pt[i] = chain[i];
            }
        } else if (!reduce_raw(ops, chain, n, out)) {
            return IMOABC_ERR_CAPACITY;
        }
        drop_repeats(out);
        return IMOABC_OK;
    }
    return IMOABC_ERR_NO_PATH;
}

/* ---- space segmentation ------------------------------------------------- */

/* Parameter interval [lo, hi] of the points m + s * n inside the map. */
static void line_span(const imoabc_ops_t *ops, imoabc_point_t m, imoabc_point_t n, double *lo,
                      double *hi)
{
    double a = -HUGE_VAL, b = HUGE_VAL;

    if (fabs(n.x) > 1e-12) {
        double s0 = (ops->x0 - m.x) / n.x, s1 = (ops->x0 + ops->world_w - m.x) / n.x;
        a = fmax(a, fmin(s0, s1));
        b = fmin(b, fmax(s0, s1));
    }
    if (fabs(n.y) > 1e-12) {
        double s0 = (ops->y0 - m.y) / n.y, s1 = (ops->y0 + ops->world_h - m.y) / n.y;
        a = fmax(a, fmin(s0, s1));
        b = fmin(b, fmax(s0, s1));
    }
    *lo = a;
    *hi = b;
}

imoabc_status_t imoabc_op_segmentation(const imoabc_ops_t *ops, int32_t lines, int32_t tries,
                                       imoabc_path_t *out)
{
    imoabc_point_t mid[IMOABC_MAX_SEG_LINES], pts[IMOABC_MAX_SEG_LINES], nrm;
    double lo[IMOABC_MAX_SEG_LINES], hi[IMOABC_MAX_SEG_LINES];
    int32_t used[IMOABC_MAX_SEG_LINES];
    double dx = ops->goal.x - ops->start.x, dy = ops->goal.y - ops->start.y;
    double len = sqrt(dx * dx + dy * dy);
    int32_t k, budget;

    if (lines < 1 || lines > IMOABC_MAX_SEG_LINES || lines + 2 > IMOABC_MAX_PATH_POINTS ||
        tries < 1 || !(len > 0.0)) {
        return IMOABC_ERR_INVAL;
    }
    nrm.x = -dy / len;
    nrm.y = dx / len;
    for (k = 0; k < lines; ++k) {
        double f = (double)(k + 1) / (double)(lines + 1);
        mid[k].x = ops->start.x + f * dx;
        mid[k].y = ops->start.y + f * dy;
        line_span(ops, mid[k], nrm, &lo[k], &hi[k]);
        used[k] = 0;
    }
    /* Depth-first placement with an explicit level counter: when a line has
     * spent its tries, go back one line and resample that one. */
    k = 0;
    for (budget = tries * lines * 4; budget > 0 && k < lines; --budget) {
        imoabc_point_t prev = k == 0 ? ops->start : pts[k - 1];
        imoabc_point_t p;
        double s;

        if (used[k] >= tries) {
            used[k] = 0;
            k = k > 0 ? k - 1 : 0;
            continue;
        }
        ++used[k];
        s = lo[k] + imoabc_rng_uniform(ops->rng) * (hi[k] - lo[k]);
        p.x = mid[k].x + s * nrm.x;
        p.y = mid[k].y + s * nrm.y;
        if (!point_ok(ops, p) || !path_seg_free(ops, prev, p)) {
            continue;
        }
        if (k == lines - 1 && !path_seg_free(ops, p, ops->goal)) {
            continue;
        }
        pts[k] = p;
        ++k;
        if (k < lines) {
            used[k] = 0;
        }
    }
    if (k < lines) {
        return IMOABC_ERR_NO_PATH;
    }
    out->count = 0;
    out->pt[out->count++] = ops->start;
    for (k = 0; k < lines; ++k) {
        out->pt[out->count++] = pts[k];
    }
    out->pt[out->count++] = ops->goal;
    drop_repeats(out);
    return IMOABC_OK;
}

/* ---- random path (ablations) ------------------------------------------- */

#define RANDOM_RESTARTS 20
#define RANDOM_TRIES 50

imoabc_status_t imoabc_op_random(const imoabc_ops_t *ops, imoabc_path_t *out)
{
    int32_t restart;

    for (restart = 0; restart < RANDOM_RESTARTS; ++restart) {
        int32_t n;
        out->count = 1;
        out->pt[0] = ops->start;
        for (n = 0; n < IMOABC_MAX_PATH_POINTS - 1; ++n) {
            imoabc_point_t cur = out->pt[out->count - 1];
            int32_t t;
            if (path_seg_free(ops, cur, ops->goal)) {
                out->pt[out->count++] = ops->goal;
                drop_repeats(out);
                return IMOABC_OK;
            }
            if (out->count >= IMOABC_MAX_PATH_POINTS - 1) {
                break;
            }
            for (t = 0; t < RANDOM_TRIES; ++t) {
                imoabc_point_t q = random_point(ops);
                if (point_ok(ops, q) && path_seg_free(ops, cur, q)) {
                    out->pt[out->count++] = q;
                    break;
                }
            }
            if (t == RANDOM_TRIES) {
                break;
            }
        }
    }
    return IMOABC_ERR_NO_PATH;
}

/* ---- path-shortening ---------------------------------------------------- */

int32_t imoabc_op_shorten(const imoabc_ops_t *ops, imoabc_path_t *path,
                          imoabc_seg_summary_t *sums)
{
    imoabc_seg_summary_t joined;
    int32_t i, j, k, m;

    if (path->count < 3) {
        return 0;
    }
    i = (int32_t)imoabc_rng_below(ops->rng, (uint32_t)(path->count - 2));
    j = i + 2 + (int32_t)imoabc_rng_below(ops->rng, (uint32_t)(path->count - i - 2));
    if (!seg_free_into(ops, path->pt[i], path->pt[j], sums != NULL ? &joined : NULL)) {
        return 0;
    }
    if (sums != NULL) {
        /* Segment i now joins points i and j; segments j.. follow it. */
        sums[i] = joined;
        for (k = j; k + 1 < path->count; ++k) {
            sums[i + 1 + (k - j)] = sums[k];
        }
    }
    m = i + 1;
    for (k = j; k < path->count; ++k) {
        path->pt[m++] = path->pt[k];
    }
    path->count = m;
    return 1;
}

/* ---- path-crossing ------------------------------------------------------ */

/* Summaries of a crossing child: a's segments up to the cut, the joint, and
 * b's segments from its cut point on. A parent with repeated points loses
 * them in the child (drop_repeats), which shifts its segments; that child's
 * segments are traced again instead (they are free: they are a parent's). */
static int32_t cross_sums(const imoabc_ops_t *ops, const imoabc_path_t *child, int32_t cut_a,
                          const imoabc_seg_summary_t *as, int32_t cut_b, const imoabc_path_t *b,
                          const imoabc_seg_summary_t *bs, const imoabc_seg_summary_t *joint,
                          imoabc_seg_summary_t *cs)
{
    int32_t i, ok = 1;

    if (child->count == cut_a + 1 + (b->count - cut_b)) {
        for (i = 0; i < cut_a; ++i) {
            cs[i] = as[i];
        }
        cs[cut_a] = *joint;
        for (i = cut_b; i + 1 < b->count; ++i) {
            cs[cut_a + 1 + (i - cut_b)] = bs[i];
        }
        return 1;
    }
    for (i = 0; i + 1 < child->count && ok; ++i) {
        ok = imoabc_segment_summary(ops->grid, child->pt[i], child->pt[i + 1], ops->cache, &cs[i]);
    }
    return ok;
}

int32_t imoabc_op_cross(const imoabc_ops_t *ops, const imoabc_path_t *a,
                        const imoabc_seg_summary_t *as, const imoabc_path_t *b,
                        const imoabc_seg_summary_t *bs, imoabc_path_t *child,
                        imoabc_seg_summary_t *cs)
{
    imoabc_seg_summary_t joint;
    int32_t summed = as != NULL && bs != NULL && cs != NULL;
    int32_t perm[IMOABC_MAX_PATH_POINTS], order[IMOABC_MAX_PATH_POINTS];
    double d2[IMOABC_MAX_PATH_POINTS];
    int32_t na = a->count - 2, nb = b->count - 2, i, r;

    if (na < 1 || nb < 1) {
        return 0;
    }
    for (i = 0; i < na; ++i) {
        perm[i] = i + 1;
    }
    /* Points of a in random order: "another point is randomly selected". */
    for (i = na - 1; i > 0; --i) {
        int32_t j = (int32_t)imoabc_rng_below(ops->rng, (uint32_t)(i + 1));
        int32_t t = perm[i];
        perm[i] = perm[j];
        perm[j] = t;
    }
    for (r = 0; r < na; ++r) {
        imoabc_point_t p = a->pt[perm[r]];
        int32_t k;
        /* b's interior points by distance to p, nearest first (insertion sort). */
        for (i = 0; i < nb; ++i) {
            int32_t j = i;
            double d = dist2(p, b->pt[i + 1]);
            while (j > 0 && d2[j - 1] > d) {
                d2[j] = d2[j - 1];
                order[j] = order[j - 1];
                --j;
            }
            d2[j] = d;
            order[j] = i + 1;
        }
        for (k = 0; k < nb; ++k) {
            int32_t ib = order[k];
            int32_t n = perm[r] + 1 + (b->count - ib);
            if (n > IMOABC_MAX_PATH_POINTS ||
                !seg_free_into(ops, p, b->pt[ib], summed ? &joint : NULL)) {
                continue;
            }
            child->count = 0;
            for (i = 0; i <= perm[r]; ++i) {
                child->pt[child->count++] = a->pt[i];
            }
            for (i = ib; i < b->count; ++i) {
                child->pt[child->count++] = b->pt[i];
            }
            drop_repeats(child);
            /* Only a parent that does not match its summaries could fail. */
            return !summed || cross_sums(ops, child, perm[r], as, ib, b, bs, &joint, cs);
        }
    }
    return 0;
}

/* ---- variable-neighbourhood local search -------------------------------- */

imoabc_point_t imoabc_draw_in_disc(imoabc_rng_t *rng, imoabc_point_t c, double r)
{
    int32_t k;

    /* Rejection from the enclosing square: 4 / pi pairs a point on average
     * and no trigonometry. 64 rejections in a row have odds below 2^-140;
     * the bound only keeps the loop visibly finite (then the centre). */
    for (k = 0; k < 64; ++k) {
        double u = 2.0 * imoabc_rng_uniform(rng) - 1.0;
        double v = 2.0 * imoabc_rng_uniform(rng) - 1.0;
        if (u * u + v * v <= 1.0) {
            c.x += r * u;
            c.y += r * v;
            return c;
        }
    }
    return c;
}


static int32_t inside_map(const imoabc_ops_t *ops, imoabc_point_t q)
{
    return imoabc_grid_holds(ops->grid, q.x, q.y);
}

/* Move point i of path to a uniform random point of the disc of radius r
 * around it, keeping both adjacent segments free (and, with sums, their
 * summaries). Returns 1 on success. */
static int32_t move_point(const imoabc_ops_t *ops, imoabc_path_t *path,
                          imoabc_seg_summary_t *sums, int32_t i, double r, int32_t tries)
{
    imoabc_seg_summary_t in, out;
    imoabc_point_t p = path->pt[i];
    int32_t t;

    for (t = 0; t < tries; ++t) {
        imoabc_point_t q = imoabc_draw_in_disc(ops->rng, p, r);
        /* No point_ok test first: the walks of both segments test q as an
         * end by the same rule, and in the clearance disc q is rarely
         * blocked (1 draw in 20 on Map2), so the test cost more than the
         * walks it saved. */
        if (!inside_map(ops, q)) {
            continue;
        }
        if (drawn_seg_free(ops, path->pt[i - 1], q, sums != NULL ? &in : NULL) &&
            drawn_seg_free(ops, q, path->pt[i + 1], sums != NULL ? &out : NULL)) {
            path->pt[i] = q;
            if (sums != NULL) {
                sums[i - 1] = in;
                sums[i] = out;
            }
            return 1;
        }
    }
    return 0;
}

int32_t imoabc_op_vns(const imoabc_ops_t *ops, imoabc_path_t *path, imoabc_seg_summary_t *sums,
                      double k_l, int32_t tries, double shorten_prob)
{
    double diag = sqrt(ops->world_w * ops->world_w + ops->world_h * ops->world_h);
    int32_t moved = 0, chosen = 0, i;

    for (i = 1; i + 1 < path->count; ++i) {
        double r;
        if (!(imoabc_rng_uniform(ops->rng) < k_l)) {
            continue;
        }
        ++chosen;
        /* d_x: the point's distance to the nearest obstacle is its radius. */
        r = imoabc_grid_clearance_at(ops->grid, path->pt[i]);
        if (r >= (double)IMOABC_CLEARANCE_NONE * 0.5) {
            r = diag;
        }
        moved += move_point(ops, path, sums, i, r, tries);
    }
    if (chosen == 0 && path->count > 2) {
        /* "at least one point of each path" takes part (paper 4.3). */
        double r;
        i = 1 + (int32_t)imoabc_rng_below(ops->rng, (uint32_t)(path->count - 2));
        r = imoabc_grid_clearance_at(ops->grid, path->pt[i]);
        if (r >= (double)IMOABC_CLEARANCE_NONE * 0.5) {
            r = diag;
        }
        moved += move_point(ops, path, sums, i, r, tries);
    }
    if (imoabc_rng_uniform(ops->rng) < shorten_prob) {
        (void)imoabc_op_shorten(ops, path, sums);
    }
    return moved;
}

int32_t imoabc_op_fixed_move(const imoabc_ops_t *ops, imoabc_path_t *path,
                             imoabc_seg_summary_t *sums, double radius, int32_t tries)
{
    int32_t i;

    if (path->count < 3) {
        return 0;
    }
    i = 1 + (int32_t)imoabc_rng_below(ops->rng, (uint32_t)(path->count - 2));
    return move_point(ops, path, sums, i, radius, tries);
}
