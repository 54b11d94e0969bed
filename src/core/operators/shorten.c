/*
 * shorten.c - path-shortening (paper 3.3).
 * Choices the paper leaves open are in docs/algorithm.md.
 */
#include "core/operators/operators.h"

#include <math.h>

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
    if (!ops_seg_free_into(ops, path->pt[i], path->pt[j], sums != NULL ? &joined : NULL)) {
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
