/*
 * imoabc/gridseed.h - IMO-ABC's grid seeds (IMOABC_IMPROVE_GRID_SEEDS,
 * abc.h): BOA*'s exact front on the 8-connected cell graph, found under
 * bounds of its own, seeds the initial population.
 *
 * Why: the sampling initialisation (RRT and space segmentation) finds one
 * way through a maze, a cave or a room of shelves, often a poor one, and
 * the search stays near it. The grid front holds the best cell path of
 * every trade-off, on every route the trade-offs need, so the search
 * starts from routes it would not find (docs/improved.md).
 *
 * The search interface (search.h) runs this stage for IMO-ABC; a caller of
 * imoabc_abc_* directly does without it. The order, one bounded step at a
 * time, so that any step may be the last:
 *   1. IMO-ABC's first step (its first path, as without seeds; when it
 *      finds none, the stage still runs and its seeds rescue the run);
 *   2. BOA* steps (each a bounded unit of work) until its front is
 *      complete, a bound stops it or it finds no path on the cell graph;
 *   3. in the step that ends BOA*, grid_seeds members of what it found,
 *      spread from the shortest to the safest, go in through
 *      imoabc_abc_seed (their evaluations count as any others); when BOA*
 *      stopped before its front was complete (a bound, or cut short), what
 *      it found is the short end, and the safest cell path, which its cost
 *      heuristic already holds (imoabc_boa_safest_path), joins them;
 *   4. IMO-ABC's steps, the rest of its initialisation first.
 * BOA*'s work is no objective evaluation: it is not in the evaluation
 * count. The step that seeds evaluates up to grid_seeds + 1 paths (the
 * safest cell path besides), so a run under an evaluation budget ends
 * within that many of it. A caller's deadline covers BOA*'s steps as any;
 * the driver (run.h) cuts BOA* short once its seed share of the deadline
 * has passed, or when the run stops while BOA* runs, and seeds what it
 * found. A run whose sampling found no path is not cut: only BOA* can
 * still find one. A rescued run asks the sampling nothing more: the rest
 * of its population repeats the seeds, and its scouts keep their sources
 * when the crossing of extremes does not replace them.
 *
 * The stage is off, and the search is IMO-ABC without seeds, when
 * cfg.paper is set, the bit is clear, grid_seeds is 0, or the map has more
 * than grid_seed_max_cells cells (BOA*'s per-cell arrays take 29 bytes a
 * cell). A BOA* that finds no cell path leaves the run unseeded; one that
 * stops at a bound before its first solution seeds the safest cell path
 * alone (when it has at most IMOABC_MAX_PATH_POINTS points);
 * imoabc_search_grid_seeds says what happened.
 *
 * Memory: BOA*'s buffer follows IMO-ABC's in the search's buffer
 * (imoabc_grid_seeds_size bytes; imoabc_search_size counts both).
 */
#ifndef IMOABC_GRIDSEED_H
#define IMOABC_GRIDSEED_H

#include <stddef.h>
#include <stdint.h>

#include "imoabc/abc.h"
#include "imoabc/boa.h"
#include "imoabc/status.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Why a caller ends BOA* early (imoabc_grid_seeds_cut). */
typedef enum {
    IMOABC_GRID_SEEDS_CUT_SHARE = 1, /* its share of a deadline has passed */
    IMOABC_GRID_SEEDS_CUT_STOP = 2   /* the run stops */
} imoabc_grid_seeds_cut_t;

typedef enum {
    IMOABC_GRID_SEEDS_OFF = 0,    /* not used for this run (see above) */
    IMOABC_GRID_SEEDS_RUNNING = 1, /* waiting for IMO-ABC's first step, or BOA* stepping */
    IMOABC_GRID_SEEDS_DONE = 2    /* BOA* ended; its seeds, if any, are in */
} imoabc_grid_seeds_state_t;

/* What the stage did, for a caller's summary. */
typedef struct {
    imoabc_grid_seeds_state_t state;
    int32_t front;        /* Pareto points BOA* found */
    int32_t taken;        /* of which were offered as seeds */
    int32_t accepted;     /* of which IMO-ABC kept (imoabc_abc_seed) */
    int64_t expansions;   /* labels BOA* expanded */
    int32_t steps;        /* search steps BOA* took */
    imoabc_status_t ended; /* how BOA* ended: DONE (its front complete),
                              CAPACITY (a bound: the shortest part of the front),
                              NO_PATH (none on the cell graph), another error;
                              OK while running or when off */
    size_t bytes;         /* BOA*'s buffer */
    int32_t cut;          /* the caller ended BOA* early (imoabc_grid_seeds_cut): an
                             imoabc_grid_seeds_cut_t, 0 when not */
    int32_t safest;       /* 1: BOA*'s front was not complete, and the safest cell path
                             (imoabc_boa_safest_path) was seeded besides (in taken) */
} imoabc_grid_seeds_info_t;

/* The stage's state. Fields are internal. */
typedef struct {
    imoabc_grid_seeds_state_t state;
    int32_t want;         /* cfg.grid_seeds */
    int32_t taken, accepted, steps, cut, safest;
    imoabc_status_t ended;
    size_t bytes;
    imoabc_path_t seed;   /* one seed on its way into the population */
    imoabc_boa_t boa;
} imoabc_grid_seeds_t;

/* The bounds BOA* runs under for cfg (labels, solutions; its other fields
 * at their defaults). Errors: INVAL (NULL). */
imoabc_status_t imoabc_grid_seeds_boa_config(const imoabc_abc_config_t *cfg,
                                             imoabc_boa_config_t *boa);

/* 1 when the stage runs for cfg on a width x height grid, else 0. */
int32_t imoabc_grid_seeds_used(const imoabc_abc_config_t *cfg, int32_t width, int32_t height);

/* Bytes of BOA*'s buffer for cfg on a width x height grid; 0 when the
 * stage is off (or cfg or the dimensions are invalid). */
size_t imoabc_grid_seeds_size(const imoabc_abc_config_t *cfg, int32_t width, int32_t height);

/* Prepare the stage for the run pl was just initialised for, over buf (len
 * >= imoabc_grid_seeds_size bytes). A BOA* init that fails for the task
 * turns the stage off with the reason in ended; only a len too small is an
 * error (NOMEM). Errors: INVAL (NULL). */
imoabc_status_t imoabc_grid_seeds_init(imoabc_grid_seeds_t *g, const imoabc_abc_config_t *cfg,
                                       const imoabc_grid_t *grid, imoabc_point_t start,
                                       imoabc_point_t goal, void *buf, size_t len);

/* The run's next step, when it belongs to the stage: the stage is running,
 * IMO-ABC has stepped and is still initialising with room left. Then one
 * BOA* step, and in the step that ends BOA* the seeds go into pl; *st is
 * OK (the run goes on whatever BOA* found) or the error of imoabc_abc_seed
 * that is no path's fault; returns 1. Else returns 0 and the step is
 * IMO-ABC's (a stage whose population was filled before by the caller's
 * seeds ends here, with nothing to seed). */
int32_t imoabc_grid_seeds_step(imoabc_grid_seeds_t *g, imoabc_abc_t *pl, imoabc_status_t *st);

/* End a running BOA* now, between steps: the solutions it found so far
 * (the shortest part of the front, each Pareto-optimal) and the safest
 * cell path are seeded as at its end. The driver does this when its
 * deadline's seed share has passed (why SHARE), so that BOA* cannot take
 * the whole of a short deadline, and when the run stops while BOA* runs
 * (why STOP), so that what it found is kept. At the share a run whose
 * sampling found no path is not cut: only BOA* can still find one. Nothing
 * happens before IMO-ABC's first step or after the stage. Returns OK or
 * the error of imoabc_abc_seed that is no path's fault. Errors: INVAL
 * (NULL, an unknown why). */
imoabc_status_t imoabc_grid_seeds_cut(imoabc_grid_seeds_t *g, imoabc_abc_t *pl,
                                      imoabc_grid_seeds_cut_t why);

/* 1 when IMO-ABC's first step found no path (NO_PATH, an empty
 * population) and the stage has not run yet: its BOA* may find what the
 * sampling could not, so the search goes on with the stage's steps. When
 * BOA* finds nothing either, the step that ends it returns NO_PATH. */
int32_t imoabc_grid_seeds_can_rescue(const imoabc_grid_seeds_t *g, const imoabc_abc_t *pl);

/* What the stage did so far. Errors: INVAL (NULL). */
imoabc_status_t imoabc_grid_seeds_report(const imoabc_grid_seeds_t *g,
                                         imoabc_grid_seeds_info_t *info);

#ifdef __cplusplus
}
#endif

#endif
