/*
 * vns.c - the variable-neighbourhood local search (paper 3.5) and the
 * fixed-neighbourhood move of the NV ablation.
 * Choices the paper leaves open are in docs/algorithm.md.
 */
#include "core/operators/operators.h"

#include <math.h>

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
        /* No point test first: the walks of both segments test q as an
         * end by the same rule, and in the clearance disc q is rarely
         * blocked (1 draw in 20 on Map2), so the test cost more than the
         * walks it saved. */
        if (!ops_inside_map(ops, q)) {
            continue;
        }
        if (ops_drawn_seg_free(ops, path->pt[i - 1], q, sums != NULL ? &in : NULL) &&
            ops_drawn_seg_free(ops, q, path->pt[i + 1], sums != NULL ? &out : NULL)) {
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
