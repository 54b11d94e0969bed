/*
 * core/operators/operators.h - the path operators of IMO-ABC (paper 3.2-3.6),
 * shared by the planners; internal.
 *
 * Every operator works on caller-owned paths, draws from the caller's PRNG,
 * and keeps paths feasible: a point or segment is only accepted after the
 * conservative collision test. None of them evaluates objectives; the
 * caller does, once per candidate.
 */
#ifndef IMOABC_CORE_OPERATORS_H
#define IMOABC_CORE_OPERATORS_H

#include <stdint.h>

#include "imoabc/grid.h"
#include "imoabc/path.h"
#include "imoabc/abc.h"
#include "imoabc/rng.h"
#include "imoabc/status.h"
#include "core/internal.h"

typedef struct {
    const imoabc_grid_t *grid;
    imoabc_rng_t *rng;
    imoabc_point_t start, goal;
    double world_w, world_h;   /* map extent, map units */
    double x0, y0;             /* map origin, map units */
    imoabc_segcache_t *cache;  /* segments of candidate paths; may be NULL */
} imoabc_ops_t;

/* The context of a run on grid from start to goal: the map's extent comes
 * from the grid; cache may be NULL. */
void imoabc_ops_init(imoabc_ops_t *ops, const imoabc_grid_t *grid, imoabc_rng_t *rng,
                     imoabc_point_t start, imoabc_point_t goal, imoabc_segcache_t *cache);

/* Remove points that repeat their predecessor exactly: zero-length segments
 * carry nothing and would confuse crossing. The last point keeps the goal's
 * coordinates because a dropped repeat has the same ones. */
void imoabc_ops_drop_repeats(imoabc_path_t *p);

/* ---- the tests every operator makes (inline: they sit in the inner loops) ---- */

static inline double ops_dist2(imoabc_point_t a, imoabc_point_t b)
{
    double dx = a.x - b.x, dy = a.y - b.y;
    return dx * dx + dy * dy;
}

static inline imoabc_point_t ops_random_point(const imoabc_ops_t *ops)
{
    imoabc_point_t p;
    p.x = ops->x0 + imoabc_rng_uniform(ops->rng) * ops->world_w;
    p.y = ops->y0 + imoabc_rng_uniform(ops->rng) * ops->world_h;
    return p;
}

static inline int32_t ops_seg_free(const imoabc_ops_t *ops, imoabc_point_t a,
                                   imoabc_point_t b)
{
    return imoabc_segment_free(ops->grid, a, b);
}

/* A segment that becomes part of a candidate path: checked through the
 * segment cache, so the candidate's evaluation finds its cost there. */
static inline int32_t ops_path_seg_free(const imoabc_ops_t *ops, imoabc_point_t a,
                                        imoabc_point_t b)
{
    return imoabc_segment_free_cached(ops->grid, a, b, ops->cache);
}

/* The same check for an operator that keeps its path's segment summaries
 * (sum != NULL): the walk that proves the segment free also gives its
 * summary. Shortening and crossing test the same pairs of points again and
 * again while their paths stay unchanged, so they go through the cache. */
static inline int32_t ops_seg_free_into(const imoabc_ops_t *ops, imoabc_point_t a,
                                        imoabc_point_t b, imoabc_seg_summary_t *sum)
{
    return sum != NULL ? imoabc_segment_summary(ops->grid, a, b, ops->cache, sum)
                       : ops_path_seg_free(ops, a, b);
}

/* For a point the local search has just drawn: no segment to it was ever
 * walked, so with summaries the cache is skipped, lookup and store. */
static inline int32_t ops_drawn_seg_free(const imoabc_ops_t *ops, imoabc_point_t a,
                                         imoabc_point_t b, imoabc_seg_summary_t *sum)
{
    return sum != NULL ? imoabc_segment_summary(ops->grid, a, b, NULL, sum)
                       : ops_path_seg_free(ops, a, b);
}

/* A new point must be free before any segment to it can be: this O(1) test
 * rejects most bad draws without walking a segment's cells. */
static inline int32_t ops_point_ok(const imoabc_ops_t *ops, imoabc_point_t p)
{
    return imoabc_grid_point_free(ops->grid, p);
}

/* 1 when q lies on the map. */
static inline int32_t ops_inside_map(const imoabc_ops_t *ops, imoabc_point_t q)
{
    return imoabc_grid_holds(ops->grid, q.x, q.y);
}

/* RRT from start to goal (paper 3.2): uniform samples (the goal with
 * probability goal_bias), extension by step, until a new node lies within
 * step of the goal and sees it. Paths longer than IMOABC_MAX_PATH_POINTS are
 * reduced by a greedy line-of-sight pass. nodes and chain hold max_nodes + 1
 * elements, bins IMOABC_RRT_BUCKETS^2 (the nearest-neighbour index).
 * Errors: NO_PATH (node bound hit), CAPACITY (cannot fit). */
imoabc_status_t imoabc_op_rrt(const imoabc_ops_t *ops, imoabc_rrt_node_t *nodes,
                              imoabc_point_t *chain, int32_t *bins, int32_t max_nodes,
                              double step, double goal_bias, imoabc_path_t *out);

/* Space segmentation (paper 3.2, Fig. 3): one point on each of `lines`
 * perpendiculars to S-T, each resampled (up to `tries`, then backtracking)
 * until the segment from the previous point is free. Errors: NO_PATH. */
imoabc_status_t imoabc_op_segmentation(const imoabc_ops_t *ops, int32_t lines, int32_t tries,
                                       imoabc_path_t *out);

/* A random feasible path (ablations NH and NG): a random walk of uniformly
 * drawn visible points until the goal is visible. Errors: NO_PATH. */
imoabc_status_t imoabc_op_random(const imoabc_ops_t *ops, imoabc_path_t *out);

/* A uniform random point of the disc of radius r (map units) round c. */
imoabc_point_t imoabc_draw_in_disc(imoabc_rng_t *rng, imoabc_point_t c, double r);

/* Segment summaries. The operators below change an existing path. Given
 * the summaries of its segments (sums[k] for points k, k + 1, as written by
 * imoabc_path_evaluate_summed; room for IMOABC_MAX_PATH_POINTS - 1), they
 * keep them in step with every change, and imoabc_path_objectives then
 * evaluates the result without walking or looking up any segment again.
 * With NULL summaries they check segments through ops->cache instead, for
 * an evaluation through the cache afterwards. Either way the path, the
 * draws and so the results are the same. */

/* Path-shortening (paper 3.3): two random non-adjacent points joined when
 * the segment between them is free. Returns 1 when the path changed. */
int32_t imoabc_op_shorten(const imoabc_ops_t *ops, imoabc_path_t *path,
                          imoabc_seg_summary_t *sums);

/* Path-crossing (paper 3.4): a random interior point of a joined to the
 * nearest interior point of b that it sees; the child is a's head and b's
 * tail. Returns 1 and writes child when a pair was found, 0 otherwise.
 * Summaries are kept when as, bs and cs are all given. */
int32_t imoabc_op_cross(const imoabc_ops_t *ops, const imoabc_path_t *a,
                        const imoabc_seg_summary_t *as, const imoabc_path_t *b,
                        const imoabc_seg_summary_t *bs, imoabc_path_t *child,
                        imoabc_seg_summary_t *cs);

/* Path-crossing of a with b where b has no summaries (an archive member,
 * IMOABC_IMPROVE_ARCHIVE): the child's summaries are then looked up through
 * ops->cache (the crossing tested its new joint there). Returns 1 when a
 * child was made, as imoabc_op_cross. */
int32_t imoabc_op_cross_resummed(const imoabc_ops_t *ops, const imoabc_path_t *a,
                                 const imoabc_path_t *b, imoabc_path_t *child,
                                 imoabc_seg_summary_t *cs);

/* Variable-neighbourhood local search (paper 3.5): each interior point is
 * chosen with probability k_l (at least one), moved to a random point within
 * its clearance radius when both adjacent segments stay free (up to tries
 * draws); then path-shortening with probability shorten_prob. Returns the
 * number of points moved. */
int32_t imoabc_op_vns(const imoabc_ops_t *ops, imoabc_path_t *path, imoabc_seg_summary_t *sums,
                      double k_l, int32_t tries, double shorten_prob);

/* Fixed-neighbourhood move used by the NV ablation: one random interior
 * point moved within `radius` map units. Returns 1 when it moved. */
int32_t imoabc_op_fixed_move(const imoabc_ops_t *ops, imoabc_path_t *path,
                             imoabc_seg_summary_t *sums, double radius, int32_t tries);

/* ---- variable length (IMOABC_IMPROVE_VARLEN, varlen.c); summaries required ---- */

/* Insert a waypoint: a segment drawn with probability in proportion to its
 * length is split at a random point m of its middle half, and the new point
 * is drawn in the disc of m's clearance radius (the neighbourhood of 3.5)
 * until both new segments are free (up to tries draws). Returns 1 when a
 * point was inserted. */
int32_t imoabc_op_insert(const imoabc_ops_t *ops, imoabc_path_t *path, imoabc_seg_summary_t *sums,
                         int32_t tries);

/* Delete a random interior waypoint when its two neighbours see each other.
 * Returns 1 when a point was deleted. */
int32_t imoabc_op_delete(const imoabc_ops_t *ops, imoabc_path_t *path, imoabc_seg_summary_t *sums);

/* Safe string-pull: one sweep from the start; a waypoint is removed when its
 * neighbours see each other and the path's safety does not grow by it.
 * Removing a point never lengthens a path (the triangle inequality), so each
 * path weakly dominates the one before: no length is bought with safety, as
 * the blind shortening of 3.3 may. Returns the number of points removed. */
int32_t imoabc_op_string_pull(const imoabc_ops_t *ops, imoabc_path_t *path,
                              imoabc_seg_summary_t *sums);

#endif
