/*
 * imoabc/path.h - path encoding, grid traversal and the two objectives
 * (paper 2.3-2.5).
 *
 * A path is a polyline P0 = S, P1, ..., Pn+1 = T in world units with a
 * variable number of points, stored in a fixed-capacity array.
 *
 * Traversal (one pass per segment, Amanatides-Woo):
 *   - collision is conservative: a segment collides when any cell whose
 *     closure it touches is blocked (so it cannot slip between two diagonal
 *     blocked cells), or when any part of it leaves the map;
 *   - cost counts the cells whose interior the segment crosses. A segment
 *     that runs exactly along a cell edge crosses no interior; it is charged
 *     the worse of the two cells that edge separates.
 * Objectives:
 *   length = sum of Euclidean segment lengths (map units);
 *   safety = sum over segments of the costs of the cells each crosses, where
 *            the cell holding a joint counts once, not once per segment.
 *            Lower is safer.
 */
#ifndef IMOABC_PATH_H
#define IMOABC_PATH_H

#include <stdint.h>

#include "imoabc/config.h"
#include "imoabc/grid.h"
#include "imoabc/status.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct {
    double length; /* map units, lower is better */
    double safety; /* summed cell cost, lower is better */
} imoabc_objectives_t;

typedef struct {
    int32_t count;                              /* points, start and goal included */
    imoabc_point_t pt[IMOABC_MAX_PATH_POINTS];  /* world units */
    imoabc_objectives_t obj;                    /* valid after imoabc_path_evaluate */
} imoabc_path_t;

/* What one pass over a segment's cells found. */
typedef struct {
    int32_t collides;   /* 1 when the segment touches a blocked cell or leaves the map */
    double cost;        /* sum of crossed cells' costs (0 when it collides) */
    int32_t cells;      /* number of cells crossed */
    int32_t first_cell; /* index of the first crossed cell, -1 when none */
    int32_t last_cell;  /* index of the last crossed cell, -1 when none */
    double first_cost;  /* cost charged for first_cell (joint rule) */
} imoabc_trace_t;

/* One pass over the cells of segment a-b. Stops early on collision.
 * Errors: INVAL (NULL, non-finite, grid not finalized). A colliding segment
 * is not an error: it is reported in out->collides. */
imoabc_status_t imoabc_segment_trace(const imoabc_grid_t *grid, imoabc_point_t a,
                                     imoabc_point_t b, imoabc_trace_t *out);

/* 1 when segment a-b is collision-free, 0 otherwise (also for bad input). */
int32_t imoabc_segment_free(const imoabc_grid_t *grid, imoabc_point_t a, imoabc_point_t b);

/* Copy the points and objectives of src into dst: only the count points in
 * use, not the whole capacity. */
void imoabc_path_copy(imoabc_path_t *dst, const imoabc_path_t *src);

/* Compute length and safety of path into path->obj.
 * Errors: INVAL (NULL, count < 2 or > capacity, non-finite points),
 * COLLISION (a segment collides; obj is left unchanged). */
imoabc_status_t imoabc_path_evaluate(const imoabc_grid_t *grid, imoabc_path_t *path);

/* A direct-mapped cache of evaluated segments for repeated evaluations on
 * one grid. Search operators change a few points of a path at a time, so a
 * candidate shares most segments with its parent: through the cache its
 * evaluation looks those up instead of walking their cells again; a
 * collided segment is kept too, so asking again about it walks nothing. Entries
 * are keyed by the exact endpoint coordinates; a clash overwrites. The
 * caller owns the entries (a power-of-two count) and must clear the cache
 * (imoabc_segcache_init) whenever the grid changes. */
typedef struct {
    double ax, ay, bx, by;
    double cost, first_cost;
    int32_t first_cell, last_cell, cells;
    int32_t used; /* 0 empty, 1 free (summary valid), 2 collides */
} imoabc_seg_entry_t;

typedef struct {
    imoabc_seg_entry_t *entries; /* count entries, caller storage */
    uint32_t mask;               /* count - 1 */
    int64_t hits, misses;        /* statistics */
} imoabc_segcache_t;

/* Lay a cache over entries (count a power of two >= 1) and clear it.
 * Errors: INVAL. */
imoabc_status_t imoabc_segcache_init(imoabc_segcache_t *cache, imoabc_seg_entry_t *entries,
                                     uint32_t count);

/* Same result as imoabc_path_evaluate, bit for bit; cache may be NULL. */
imoabc_status_t imoabc_path_evaluate_cached(const imoabc_grid_t *grid, imoabc_path_t *path,
                                            imoabc_segcache_t *cache);

/* Like imoabc_segment_free, for a segment about to become part of a path:
 * a free segment's cost is traced and stored, so evaluating the path later
 * finds it in the cache. cache may be NULL. */
int32_t imoabc_segment_free_cached(const imoabc_grid_t *grid, imoabc_point_t a,
                                   imoabc_point_t b, imoabc_segcache_t *cache);

/* What a path's safety needs from one segment's trace: its cost, and its
 * first and last crossed cells for the joint-cell rule. A search keeps one
 * per segment next to each path it changes, so that a candidate's objectives
 * are a sum over its segments and no unchanged segment is looked up again.
 * Summaries are only valid for the grid they were traced on. */
typedef struct {
    double cost;        /* sum of crossed cells' costs */
    double first_cost;  /* cost charged for first_cell */
    int32_t first_cell; /* index of the first crossed cell, -1 when none */
    int32_t last_cell;  /* index of the last crossed cell, -1 when none */
} imoabc_seg_summary_t;

/* 1 when segment a-b is collision-free, with its summary in *out (0, and
 * *out unchanged, when it collides or the input is bad). The same walk as
 * imoabc_segment_trace, through cache when it is not NULL: worth it for a
 * segment that may have been checked before. */
int32_t imoabc_segment_summary(const imoabc_grid_t *grid, imoabc_point_t a, imoabc_point_t b,
                               imoabc_segcache_t *cache, imoabc_seg_summary_t *out);

/* imoabc_path_evaluate_cached that also writes the summary of segment k
 * (points k, k + 1) to sums[k], k = 0 .. count - 2. sums holds at least
 * IMOABC_MAX_PATH_POINTS - 1 elements. Errors as imoabc_path_evaluate. */
imoabc_status_t imoabc_path_evaluate_summed(const imoabc_grid_t *grid, imoabc_path_t *path,
                                            imoabc_segcache_t *cache,
                                            imoabc_seg_summary_t *sums);

/* path->obj from the summaries of its count - 1 segments: bit for bit what
 * imoabc_path_evaluate gives when the summaries are those of the path's
 * segments. Nothing is checked: the caller keeps them in step. */
void imoabc_path_objectives(imoabc_path_t *path, const imoabc_seg_summary_t *sums);

/* The joint-cell rule for a polyline held elsewhere (a smoothed curve's
 * samples): add segment summary s to the running *safety; *last_cell is -1
 * before the first segment. Adding a path's segments in order gives
 * imoabc_path_evaluate's safety bit for bit. */
void imoabc_path_safety_add(double *safety, int32_t *last_cell, const imoabc_seg_summary_t *s);

/* Euclidean length of the polyline, map units. */
double imoabc_path_length(const imoabc_path_t *path);

/* Pareto dominance for minimisation: 1 when a is no worse in both objectives
 * and strictly better in one. */
int32_t imoabc_dominates(const imoabc_objectives_t *a, const imoabc_objectives_t *b);

#ifdef __cplusplus
}
#endif

#endif /* IMOABC_PATH_H */
