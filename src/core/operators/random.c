/*
 * random.c - a random feasible path: the initialisation of the NH and NG
 * ablations (paper 4.4) and of the NSGA-II baseline.
 * Choices the paper leaves open are in docs/algorithm.md.
 */
#include "core/operators/operators.h"

#include <math.h>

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
            if (ops_path_seg_free(ops, cur, ops->goal)) {
                out->pt[out->count++] = ops->goal;
                imoabc_ops_drop_repeats(out);
                return IMOABC_OK;
            }
            if (out->count >= IMOABC_MAX_PATH_POINTS - 1) {
                break;
            }
            for (t = 0; t < RANDOM_TRIES; ++t) {
                imoabc_point_t q = ops_random_point(ops);
                if (ops_point_ok(ops, q) && ops_path_seg_free(ops, cur, q)) {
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
