/*
 * imoabc/boa.h - BOA*, the exact bi-objective reference search
 * (Hernandez, Yeoh, Baier, Zhang, Suazo, Koenig, "A simple and fast
 * bi-objective search algorithm", ICAPS 2020), on the library's grid.
 *
 * Graph: the free cells of a finalized grid, 8-connected. A diagonal move
 * needs both side cells free (no corner cutting), which matches the
 * conservative collision rule of path.h: the segment between two diagonal
 * cell centres touches the closures of all four cells around their shared
 * corner. For a robot radius whose fraction of a cell (grid->margin) is
 * above one half, a cell whose centre is not free (next to an obstacle or
 * the map's edge) and a move whose segment is not free are left out too,
 * tested by path.h's rule itself, so every path returned passes it. The
 * start's and goal's own cells are no exception: when either centre is not
 * free, the graph holds no path (NO_PATH), although a free start or goal
 * point may still be joined to the other off the graph.
 *
 * Objectives of a cell path c0 (start cell), c1, ..., ck (goal cell):
 *   length = (straight moves + sqrt 2 * diagonal moves) * resolution, map units;
 *   cost   = sum of grid->cost over c0..ck (the start cell counted once).
 * BOA* returns every Pareto-optimal (length, cost) point of the cell graph,
 * one cell path per point, in order of increasing length (and so of
 * decreasing cost). Lengths are kept exactly as (straight, diagonal) move
 * counts, costs as integers in units of 2^-24, so ties are exact and the
 * result does not depend on rounding.
 *
 * Heuristics: octile distance for length; for cost, an exact backward
 * Dijkstra from the goal cell (default) or zero. Both are consistent.
 *
 * Use:
 *   imoabc_boa_config_t cfg; imoabc_boa_config_default(&cfg);
 *   size_t n = imoabc_boa_size(&cfg, grid.width, grid.height);
 *   void *buf = ... n bytes, any alignment, owned by the caller ...
 *   imoabc_boa_t boa;
 *   st = imoabc_boa_init(&boa, &cfg, &grid, start, goal, buf, n);
 *   while ((st = imoabc_boa_step(&boa)) == IMOABC_OK && !deadline_passed()) {}
 *   -- st: DONE (complete front), NO_PATH, CAPACITY, or OK (stopped early)
 *   imoabc_boa_result(&boa, &res);   -- the front, as every search gives it
 *   imoabc_boa_stats(&boa, &stats);  -- counts and statistics
 *   imoabc_boa_front(&boa, paths, cap, &count); -- polylines into caller storage
 *
 * Each step does a bounded amount of work (cfg.expansions_per_step cell
 * pops or array fills), so a caller can stop at a deadline. Solutions found
 * so far are already Pareto-optimal: a run stopped early holds the shortest
 * part of the front.
 *
 * Memory: nothing is allocated. All state lives in the imoabc_boa_t the
 * caller owns and in buf (imoabc_boa_size bytes). The grid must stay alive
 * and unchanged from init until the last call that reads solutions.
 */
#ifndef IMOABC_BOA_H
#define IMOABC_BOA_H

#include <stddef.h>
#include <stdint.h>

#include "imoabc/front.h"
#include "imoabc/grid.h"
#include "imoabc/path.h"
#include "imoabc/progress.h"
#include "imoabc/status.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Cost heuristic. */
#define IMOABC_BOA_H_DIJKSTRA 0 /* exact backward Dijkstra on cost (default) */
#define IMOABC_BOA_H_ZERO 1     /* zero: no preprocessing, more expansions */

/* Cell costs are summed as integers in units of 1 / IMOABC_BOA_COST_SCALE. */
#define IMOABC_BOA_COST_SCALE 16777216.0 /* 2^24 */

/* Largest cell cost accepted (grid costs are in [0, 1]; the margin keeps
 * the integer sums far from overflow on the largest grids). */
#define IMOABC_BOA_MAX_CELL_COST 1024.0

typedef struct {
    int32_t max_nodes;           /* expanded labels kept in the pool [2097152] */
    int32_t max_open;            /* labels waiting in the open list [2097152] */
    int32_t max_solutions;       /* Pareto-optimal points kept [4096] */
    int32_t expansions_per_step; /* work bound of one imoabc_boa_step [4096] */
    int32_t cost_heuristic;      /* IMOABC_BOA_H_* [IMOABC_BOA_H_DIJKSTRA] */
    int32_t has_nadir;           /* 1 when nadir holds a frozen nadir point, for the
                                    Hv and knee of imoabc_boa_result [0] */
    imoabc_objectives_t nadir;   /* without one: 1.1 x the front's worst objectives */
} imoabc_boa_config_t;

typedef enum {
    IMOABC_BOA_PHASE_PREPARE = 0,   /* filling the per-cell arrays */
    IMOABC_BOA_PHASE_HEURISTIC = 1, /* backward Dijkstra on cost */
    IMOABC_BOA_PHASE_SEARCH = 2,    /* BOA* proper */
    IMOABC_BOA_PHASE_DONE = 3,      /* front complete (or no path) */
    IMOABC_BOA_PHASE_FAILED = 4     /* stopped on a capacity error */
} imoabc_boa_phase_t;

/* One expanded search node: a path label at a cell. Internal. */
typedef struct {
    int64_t cost_q;   /* summed cell cost, units of 1 / IMOABC_BOA_COST_SCALE */
    int32_t cell;     /* grid index */
    int32_t parent;   /* node index, -1 at the start */
    int32_t straight; /* straight moves so far */
    int32_t diagonal; /* diagonal moves so far */
} imoabc_boa_node_t;

/* One open-list entry: a generated label and its sort key. Internal. A label
 * becomes a node only when it is expanded, so the pool holds expanded
 * labels and the open list the generated ones. */
typedef struct {
    int64_t cost_q;   /* g2 */
    int64_t f_cost_q; /* g2 + cost heuristic */
    int32_t cell;
    int32_t parent;   /* node index, -1 for the start label */
    int32_t straight, diagonal;     /* g1 as move counts */
    int32_t f_straight, f_diagonal; /* g1 + octile heuristic as move counts */
} imoabc_boa_open_t;

/* Objectives of one solution on the cell graph (before re-evaluation). */
typedef struct {
    int32_t straight;      /* straight moves */
    int32_t diagonal;      /* diagonal moves */
    int32_t cells;         /* cells on the path, start and goal included */
    imoabc_objectives_t obj; /* length (map units) and summed cell cost */
} imoabc_boa_solution_t;

typedef struct {
    int32_t solutions;       /* Pareto-optimal points found so far */
    int32_t complete;        /* 1 when the front is complete (phase DONE) */
    imoabc_boa_phase_t phase;
    int64_t expansions;      /* BOA* nodes expanded */
    int64_t heuristic_pops;  /* cells settled by the backward Dijkstra */
    int32_t nodes_used;      /* high-water mark of the node pool */
    int32_t open_peak;       /* high-water mark of the open list */
    imoabc_status_t error;   /* the capacity error that stopped the search, else OK */
} imoabc_boa_stats_t;

/* Search state. Fields are internal; use the functions below. */
typedef struct {
    imoabc_boa_config_t cfg;
    const imoabc_grid_t *grid;
    imoabc_point_t start, goal;   /* world units */
    int32_t start_cell, goal_cell;
    int32_t cells;                /* width * height */
    imoabc_boa_phase_t phase;
    imoabc_status_t error;
    int32_t fill_next;            /* PREPARE: next cell to fill */

    /* Storage carved from the caller's buffer. */
    int64_t *h_cost;              /* per cell: cost heuristic, units of 2^-24 */
    int64_t *g2_min;              /* per cell: least cost of an expanded label */
    int32_t *dj_heap;             /* per cell: Dijkstra heap of cells */
    int32_t *dj_pos;              /* per cell: position in dj_heap, -1 absent, -2 settled */
    float *dj_len;                /* per cell: the length, in cells, of that path (the
                                     Dijkstra's tie-break among equal costs) */
    uint8_t *dj_next;             /* per cell: the move (0-7) that leaves it on its cheapest
                                     path to the goal, the shortest such, 0xFF none (the
                                     goal, unreached) */
    int32_t heuristic_done;       /* the backward Dijkstra is complete */
    int32_t dj_count;
    imoabc_boa_node_t *nodes;     /* cfg.max_nodes */
    int32_t node_count;
    imoabc_boa_open_t *open;      /* cfg.max_open entries, a binary heap on (f1, f2) */
    int32_t open_count;
    int32_t open_peak;
    int32_t *solutions;           /* cfg.max_solutions goal node indices */
    int32_t solution_count;
    int64_t expansions;
    int64_t heuristic_pops;
    imoabc_path_t *res_paths;     /* cfg.max_solutions: the front imoabc_boa_result shows */
    imoabc_objectives_t *res_objs, *res_scratch; /* cfg.max_solutions each: its Hv and knee */
    double res_hv;                /* the Hv of the last imoabc_boa_result */
} imoabc_boa_t;

/* Defaults as in brackets above. */
void imoabc_boa_config_default(imoabc_boa_config_t *cfg);

/* Check a configuration. Errors: INVAL (NULL, a count < 1, unknown
 * heuristic, a nadir given that is not finite and positive). */
imoabc_status_t imoabc_boa_config_check(const imoabc_boa_config_t *cfg);

/* Bytes of buffer a search with cfg on a width x height grid needs; 0 when
 * cfg or the dimensions are invalid or beyond the caps (or the total does
 * not fit a size_t). About 29 bytes a cell + 24 a node + 40 an open entry +
 * 4 + 2100 a solution (its polyline for imoabc_boa_result): with the
 * defaults and a 50 x 50 grid some 143 MB; lower
 * max_nodes and max_open for small targets. */
size_t imoabc_boa_size(const imoabc_boa_config_t *cfg, int32_t width, int32_t height);

/* Prepare a search from start to goal (world units) on a finalized grid.
 * Constant time: the per-cell work happens in the first steps.
 * Errors: INVAL (NULL, bad cfg, non-finite point; a cell cost that is
 * negative, not finite or above IMOABC_BOA_MAX_CELL_COST is reported by the
 * step that meets it), STATE (grid not finalized), NOMEM (len below
 * imoabc_boa_size), CAPACITY (grid beyond the caps), OUTSIDE (start or goal
 * outside the map), BLOCKED (start or goal not free by
 * imoabc_grid_point_free). */
imoabc_status_t imoabc_boa_init(imoabc_boa_t *boa, const imoabc_boa_config_t *cfg,
                                const imoabc_grid_t *grid, imoabc_point_t start,
                                imoabc_point_t goal, void *buf, size_t len);

/* One bounded unit of work. Returns OK while work remains, DONE when the
 * front is complete, NO_PATH when the goal cannot be reached (DONE and
 * NO_PATH repeat on later calls), CAPACITY when the node pool, the open
 * list or the solution array is full (the search stops for good; the
 * solutions found before stay valid and Pareto-optimal), INVAL when boa is
 * NULL or a cell cost is out of range, STATE when init has not succeeded
 * on boa (a zeroed struct or a failed init). */
imoabc_status_t imoabc_boa_step(imoabc_boa_t *boa);

/* Step until the status is not OK, and return that status. */
imoabc_status_t imoabc_boa_run(imoabc_boa_t *boa);

/* Counts and statistics. Errors: INVAL (NULL), STATE (no successful init).
 *
 * The accessors below also return STATE when boa has not been initialised
 * successfully (a zeroed struct or a failed init). */
imoabc_status_t imoabc_boa_stats(const imoabc_boa_t *boa, imoabc_boa_stats_t *res);

/* The solutions so far as the other searches report theirs: res->paths is
 * the re-evaluated front of imoabc_boa_front (sorted by length), pointing
 * into buf until the next step, result or init; knee and Hv against the
 * ideal (|ST|, 0) and cfg.nadir, or without one a nadir of 1.1 x the
 * front's worst objectives (imoabc_nadir_from_worst); iterations 0, evaluations = labels expanded,
 * hv_history the one value of Hv. Errors: INVAL (NULL), STATE (no
 * successful init), CAPACITY and COLLISION as imoabc_boa_front. */
imoabc_status_t imoabc_boa_result(imoabc_boa_t *boa, imoabc_result_t *res);

/* Progress read-out (imoabc/progress.h): phase INIT while preparing the
 * cells and the heuristic, SEARCH, then DONE (also after a capacity error,
 * which error holds, or when no path exists: error NO_PATH); evaluations
 * = labels expanded, archive_count = solutions found. Errors: INVAL,
 * STATE. */
imoabc_status_t imoabc_boa_progress(const imoabc_boa_t *boa, imoabc_progress_t *p);

/* Grid objectives of solution index (0 = shortest). Errors: INVAL (NULL,
 * index outside [0, solutions)). */
imoabc_status_t imoabc_boa_solution(const imoabc_boa_t *boa, int32_t index,
                                    imoabc_boa_solution_t *sol);

/* The cells of solution index, start cell first, as grid indices
 * (cy * width + cx). Errors: INVAL, CAPACITY (more than cap cells, or cells
 * NULL; *count then says how many are needed). */
imoabc_status_t imoabc_boa_solution_cells(const imoabc_boa_t *boa, int32_t index,
                                          int32_t *cells, int32_t cap, int32_t *count);

/* Solution index as a polyline: the exact start point, the cell centres
 * with collinear runs merged, the exact goal point; then evaluated with
 * imoabc_path_evaluate (path->obj). Errors: INVAL, CAPACITY (more than
 * IMOABC_MAX_PATH_POINTS points), COLLISION (a segment collides, e.g. the
 * grid changed since the search). */
imoabc_status_t imoabc_boa_solution_path(const imoabc_boa_t *boa, int32_t index,
                                         imoabc_path_t *path);

/* The safest cell path (least summed cost, from the cost heuristic's own
 * backward Dijkstra; among equal costs the shortest, to float precision:
 * the front's safest point) as a
 * polyline, built and evaluated as imoabc_boa_solution_path builds one. It
 * exists once the heuristic is complete, also when the search stopped at a
 * bound before its first solution. *cell_cost (unless NULL) gets its summed
 * cell cost, the start cell counted once, as the solutions' obj.safety: the
 * front's least. Errors: INVAL (NULL), STATE (no successful init,
 * the heuristic not complete, or IMOABC_BOA_H_ZERO), NO_PATH (the goal
 * cannot be reached), CAPACITY, COLLISION as imoabc_boa_solution_path. */
imoabc_status_t imoabc_boa_safest_path(const imoabc_boa_t *boa, imoabc_path_t *path,
                                       double *cell_cost);

/* All solutions as polylines (imoabc_boa_solution_path), filtered to the
 * non-dominated set of their re-evaluated objectives and sorted by length
 * ascending, into paths[0..*count). cap is the number of paths the caller
 * provides; it must hold every solution (result.solutions), since the
 * filter runs after all are built. Errors: INVAL, CAPACITY (cap too small,
 * or a path beyond IMOABC_MAX_PATH_POINTS), COLLISION. */
imoabc_status_t imoabc_boa_front(const imoabc_boa_t *boa, imoabc_path_t *paths, int32_t cap,
                                 int32_t *count);

#ifdef __cplusplus
}
#endif

#endif /* IMOABC_BOA_H */
