/*
 * varlen.c - operators that change how many waypoints a path has
 * (IMOABC_IMPROVE_VARLEN, docs/improved.md): waypoint insertion, waypoint
 * deletion and the safe string-pull. Not in the paper, whose operators only
 * move points (3.5) or cut them blindly (3.3).
 */
#include "core/operators/operators.h"

#include <math.h>

/* Remove interior point i of path; segment i - 1 becomes *joined (points
 * i - 1 and i + 1), the segments after it move up by one. */
static void remove_point(imoabc_path_t *path, imoabc_seg_summary_t *sums, int32_t i,
                         const imoabc_seg_summary_t *joined)
{
    int32_t k;

    sums[i - 1] = *joined;
    for (k = i; k + 2 < path->count; ++k) {
        sums[k] = sums[k + 1];
    }
    for (k = i; k + 1 < path->count; ++k) {
        path->pt[k] = path->pt[k + 1];
    }
    path->count -= 1;
}

/* A segment of path drawn with probability in proportion to its length. */
static int32_t pick_segment(const imoabc_ops_t *ops, const imoabc_path_t *path)
{
    double u = imoabc_rng_uniform(ops->rng) * imoabc_path_length(path), run = 0.0;
    int32_t k;

    for (k = 0; k + 2 < path->count; ++k) {
        run += sqrt(ops_dist2(path->pt[k], path->pt[k + 1]));
        if (u < run) {
            return k;
        }
    }
    return path->count - 2;
}

int32_t imoabc_op_insert(const imoabc_ops_t *ops, imoabc_path_t *path, imoabc_seg_summary_t *sums,
                         int32_t tries)
{
    imoabc_seg_summary_t in, out;
    imoabc_point_t a, b, m;
    double t, r;
    int32_t k, j, d;

    if (path->count < 2 || path->count >= IMOABC_MAX_PATH_POINTS) {
        return 0;
    }
    k = pick_segment(ops, path);
    a = path->pt[k];
    b = path->pt[k + 1];
    t = 0.25 + 0.5 * imoabc_rng_uniform(ops->rng);
    m.x = a.x + t * (b.x - a.x);
    m.y = a.y + t * (b.y - a.y);
    /* The local search's neighbourhood (3.5): the disc of m's clearance. */
    r = imoabc_grid_clearance_at(ops->grid, m);
    if (r >= (double)IMOABC_CLEARANCE_NONE * 0.5) {
        r = sqrt(ops->world_w * ops->world_w + ops->world_h * ops->world_h);
    }
    for (d = 0; d < tries; ++d) {
        imoabc_point_t q = imoabc_draw_in_disc(ops->rng, m, r);
        if (!ops_inside_map(ops, q) || !ops_drawn_seg_free(ops, a, q, &in) ||
            !ops_drawn_seg_free(ops, q, b, &out)) {
            continue;
        }
        for (j = path->count; j > k + 1; --j) {
            path->pt[j] = path->pt[j - 1];
        }
        for (j = path->count - 1; j > k + 1; --j) {
            sums[j] = sums[j - 1];
        }
        path->pt[k + 1] = q;
        sums[k] = in;
        sums[k + 1] = out;
        path->count += 1;
        return 1;
    }
    return 0;
}

int32_t imoabc_op_delete(const imoabc_ops_t *ops, imoabc_path_t *path, imoabc_seg_summary_t *sums)
{
    imoabc_seg_summary_t joined;
    int32_t i;

    if (path->count < 3) {
        return 0;
    }
    i = 1 + (int32_t)imoabc_rng_below(ops->rng, (uint32_t)(path->count - 2));
    if (!ops_seg_free_into(ops, path->pt[i - 1], path->pt[i + 1], &joined)) {
        return 0;
    }
    remove_point(path, sums, i, &joined);
    return 1;
}

/* Safety of a path of nseg segments from their summaries, with point skip
 * removed (segments skip - 1 and skip replaced by *joined; skip = 0: the
 * path as it is): the joint-cell rule of imoabc_path_safety_add, in the
 * order imoabc_path_objectives sums. */
static double pulled_safety(const imoabc_seg_summary_t *sums, int32_t nseg, int32_t skip,
                            const imoabc_seg_summary_t *joined)
{
    double safety = 0.0;
    int32_t last = -1, k;

    for (k = 0; k < nseg; ++k) {
        if (skip > 0 && k == skip) {
            continue;
        }
        imoabc_path_safety_add(&safety, &last, skip > 0 && k == skip - 1 ? joined : &sums[k]);
    }
    return safety;
}

int32_t imoabc_op_string_pull(const imoabc_ops_t *ops, imoabc_path_t *path,
                              imoabc_seg_summary_t *sums)
{
    double safety = pulled_safety(sums, path->count - 1, 0, NULL);
    int32_t i = 1, removed = 0, guard;

    /* Each turn removes a point or moves on: 2 x the points bound it. */
    for (guard = 0; guard < 2 * IMOABC_MAX_PATH_POINTS && i + 1 < path->count; ++guard) {
        imoabc_seg_summary_t joined;
        double s;
        if (!ops_seg_free_into(ops, path->pt[i - 1], path->pt[i + 1], &joined)) {
            ++i;
            continue;
        }
        s = pulled_safety(sums, path->count - 1, i, &joined);
        /* The length test only guards against rounding: the triangle
         * inequality holds for the exact values. */
        if (s > safety || sqrt(ops_dist2(path->pt[i - 1], path->pt[i + 1])) >
                              sqrt(ops_dist2(path->pt[i - 1], path->pt[i])) +
                                  sqrt(ops_dist2(path->pt[i], path->pt[i + 1]))) {
            ++i;
            continue;
        }
        remove_point(path, sums, i, &joined);
        safety = s;
        ++removed;
    }
    return removed;
}
