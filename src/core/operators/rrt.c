/*
 * rrt.c - the RRT initialisation of IMO-ABC (paper 3.2), with its greedy
 * line-of-sight reduction.
 * Choices the paper leaves open are in docs/algorithm.md.
 */
#include "core/operators/operators.h"

#include <math.h>

#include "core/operators/rrt_index.h"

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
            if (ops_seg_free(ops, raw[i], raw[j])) {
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
                                                                    : ops_random_point(ops);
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
        if (!ops_point_ok(ops, nw) || !ops_seg_free(ops, near, nw)) {
            continue; /* the paper: regenerate the random point */
        }
        nodes[count].x = nw.x;
        nodes[count].y = nw.y;
        nodes[count].parent = bi;
        imoabc_rrt_index_add(&ix, nodes, count);
        ++count;
        if (!(ops_dist2(nw, ops->goal) < step * step && ops_seg_free(ops, nw, ops->goal))) {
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
        imoabc_ops_drop_repeats(out);
        return IMOABC_OK;
    }
    return IMOABC_ERR_NO_PATH;
}
