/*
 * core/rrt_index.h - exact nearest-neighbour search over a growing RRT;
 * internal.
 *
 * Nodes are binned into a fixed IMOABC_RRT_BUCKETS x IMOABC_RRT_BUCKETS
 * grid over the map, each bin a singly linked list through node.next. A
 * query walks rings of bins outwards from its own bin and stops once no
 * unvisited bin can hold a nearer node. Only bins inside the box of the
 * non-empty bins are looked at: a tree grows from one root, so for most of
 * its life most bins are empty, and a query far from the tree would
 * otherwise walk many empty rings.
 *
 * The caller owns the bins (IMOABC_RRT_BUCKETS^2 int32_t) and the nodes;
 * nothing is allocated.
 */
#ifndef IMOABC_CORE_RRT_INDEX_H
#define IMOABC_CORE_RRT_INDEX_H

#include <stdint.h>

#include "imoabc/path.h"
#include "imoabc/abc.h"

typedef struct {
    int32_t *head;              /* IMOABC_RRT_BUCKETS^2 bins, -1 = empty */
    double bw, bh;              /* bin size, map units */
    double inv_bw, inv_bh;      /* their inverses: a query's bin is two products */
    double x0, y0;              /* map origin, map units */
    int32_t lox, hix, loy, hiy; /* box of the non-empty bins, inclusive */
} imoabc_rrt_index_t;

/* An empty index over the map [x0, x0 + w] x [y0, y0 + h] (w, h > 0),
 * laid over bins. */
void imoabc_rrt_index_init(imoabc_rrt_index_t *ix, int32_t *bins, double x0, double y0,
                           double w, double h);

/* File node k (its x, y set) into its bin; writes nodes[k].next. */
void imoabc_rrt_index_add(imoabc_rrt_index_t *ix, imoabc_rrt_node_t *nodes, int32_t k);

/* Index of a node of nodes[0..count) nearest to q, every one of them
 * added; its squared distance in *d2. count >= 1. Of nodes at exactly the
 * same distance any one may be returned. */
int32_t imoabc_rrt_index_nearest(const imoabc_rrt_index_t *ix, const imoabc_rrt_node_t *nodes,
                                 int32_t count, imoabc_point_t q, double *d2);

#endif /* IMOABC_CORE_RRT_INDEX_H */
