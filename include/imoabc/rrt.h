/*
 * imoabc/rrt.h - the RRT's tree storage, which IMO-ABC, NSGA-II and MO-PSO
 * carve from their buffers for the initial paths (paper 3.2). Internal:
 * the types appear in the planners' states only.
 */
#ifndef IMOABC_RRT_H
#define IMOABC_RRT_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Bins per axis of the RRT's nearest-neighbour index. */
#define IMOABC_RRT_BUCKETS 16

typedef struct {
    double x, y;     /* world units */
    int32_t parent;  /* index of the parent node, -1 for the root */
    int32_t next;    /* next node in the same nearest-neighbour bin */
} imoabc_rrt_node_t;

#ifdef __cplusplus
}
#endif

#endif /* IMOABC_RRT_H */
