/*
 * segmentation.c - the space-segmentation initialisation (paper 3.2, Fig. 3).
 * Choices the paper leaves open are in docs/algorithm.md.
 */
#include "core/operators/operators.h"

#include <math.h>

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
        imoabc_grid_line_span(ops->grid, mid[k], nrm, &lo[k], &hi[k]);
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
        if (!ops_point_ok(ops, p) || !ops_path_seg_free(ops, prev, p)) {
            continue;
        }
        if (k == lines - 1 && !ops_path_seg_free(ops, p, ops->goal)) {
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
    imoabc_ops_drop_repeats(out);
    return IMOABC_OK;
}
