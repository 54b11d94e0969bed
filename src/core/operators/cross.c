/*
 * cross.c - path-crossing (paper 3.4).
 * Choices the paper leaves open are in docs/algorithm.md.
 */
#include "core/operators/operators.h"

#include <math.h>

/* Summaries of a crossing child: a's segments up to the cut, the joint, and
 * b's segments from its cut point on. A parent with repeated points loses
 * them in the child (imoabc_ops_drop_repeats), which shifts its segments;
 * that child's segments are traced again instead (they are free: they are a
 * parent's). */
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
            double d = ops_dist2(p, b->pt[i + 1]);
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
                !ops_seg_free_into(ops, p, b->pt[ib], summed ? &joint : NULL)) {
                continue;
            }
            child->count = 0;
            for (i = 0; i <= perm[r]; ++i) {
                child->pt[child->count++] = a->pt[i];
            }
            for (i = ib; i < b->count; ++i) {
                child->pt[child->count++] = b->pt[i];
            }
            imoabc_ops_drop_repeats(child);
            /* Only a parent that does not match its summaries could fail. */
            return !summed || cross_sums(ops, child, perm[r], as, ib, b, bs, &joint, cs);
        }
    }
    return 0;
}

int32_t imoabc_op_cross_resummed(const imoabc_ops_t *ops, const imoabc_path_t *a,
                                 const imoabc_path_t *b, imoabc_path_t *child,
                                 imoabc_seg_summary_t *cs)
{
    int32_t k;

    if (!imoabc_op_cross(ops, a, NULL, b, NULL, child, NULL)) {
        return 0;
    }
    /* Every segment was a parent's or tested by the crossing through the
     * cache, so these are look-ups. */
    for (k = 0; k + 1 < child->count; ++k) {
        if (!imoabc_segment_summary(ops->grid, child->pt[k], child->pt[k + 1], ops->cache,
                                    &cs[k])) {
            return 0; /* not reached: crossing keeps paths feasible */
        }
    }
    return 1;
}
