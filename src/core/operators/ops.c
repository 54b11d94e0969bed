/*
 * ops.c - the operators' run context and the helpers they share (paper 3.2-3.5).
 * Choices the paper leaves open are in docs/algorithm.md.
 */
#include "core/operators/operators.h"

#include <math.h>

void imoabc_ops_init(imoabc_ops_t *ops, const imoabc_grid_t *grid, imoabc_rng_t *rng,
                     imoabc_point_t start, imoabc_point_t goal, imoabc_segcache_t *cache)
{
    ops->grid = grid;
    ops->rng = rng;
    ops->start = start;
    ops->goal = goal;
    ops->world_w = imoabc_grid_world_width(grid);
    ops->world_h = imoabc_grid_world_height(grid);
    ops->x0 = grid->origin_x;
    ops->y0 = grid->origin_y;
    ops->cache = cache;
}

void imoabc_ops_drop_repeats(imoabc_path_t *p)
{
    int32_t i, m = 1;

    for (i = 1; i < p->count; ++i) {
        if (p->pt[i].x != p->pt[m - 1].x || p->pt[i].y != p->pt[m - 1].y) {
            p->pt[m++] = p->pt[i];
        }
    }
    p->count = m;
}
