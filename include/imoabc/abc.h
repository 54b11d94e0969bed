/*
 * imoabc/abc.h - IMO-ABC, the improved multi-objective artificial bee
 * colony of Yu et al. 2023 (paper section 3, Algorithm 1).
 *
 * Use:
 *   imoabc_abc_config_t cfg; imoabc_abc_config_default(&cfg);
 *   size_t n; imoabc_abc_workspace_size(&cfg, w, h, &n);    -- total bytes
 *   ... build the grid in the first imoabc_grid_size(w, h) bytes ...
 *   imoabc_abc_init(&pl, &cfg, &grid, start, goal,
 *                   buf + imoabc_grid_size(w, h), n - imoabc_grid_size(w, h));
 *   while (imoabc_abc_step(&pl) == IMOABC_OK && !deadline_passed()) {}
 *   imoabc_abc_result(&pl, &res);
 *
 * imoabc_abc_step does one bounded unit of work: while the population is
 * being initialised, one initial solution; afterwards one full iteration
 * (employed, onlooker and scout stages; with IMOABC_IMPROVE_POLISH, in the
 * last polish_share of the budget, a polish step of at most 2 x population
 * evaluations instead). So a caller can stop at a deadline
 * at any step and keep the archive found so far. The core reads no clock.
 *
 * Memory: the planner never allocates; all state lives in the imoabc_abc_t
 * the caller owns and in the buffer passed to init (imoabc_abc_size(&cfg)
 * bytes). The grid must stay alive and unchanged while the planner runs.
 */
#ifndef IMOABC_ABC_H
#define IMOABC_ABC_H

#include <stddef.h>
#include <stdint.h>

#include "imoabc/archive.h"
#include "imoabc/config.h"
#include "imoabc/front.h"
#include "imoabc/grid.h"
#include "imoabc/path.h"
#include "imoabc/progress.h"
#include "imoabc/rng.h"
#include "imoabc/rrt.h"
#include "imoabc/status.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Ablation switches (paper 4.4). */
#define IMOABC_ABLATE_NH 0x1u /* no hybrid initialisation: random initial paths */
#define IMOABC_ABLATE_NV 0x2u /* no variable-neighbourhood local search */
#define IMOABC_ABLATE_NG 0x4u /* no global search: the scout draws a random path */

/* Improvements beyond the paper (docs/improved.md), each a switch of its own
 * so that its effect is measured alone. All are on by default; paper = 1 (or
 * improve = 0) is the paper's algorithm, bit for bit. */
#define IMOABC_IMPROVE_ONLOOKER 0x1u /* the onlooker's candidate replaces only the
                                        source it was built from; nothing is overwritten */
#define IMOABC_IMPROVE_ARCHIVE 0x2u  /* a candidate that joins the archive is kept; the
                                        employed bee may cross with an archive member */
#define IMOABC_IMPROVE_VARLEN 0x4u   /* after the local search, waypoint insertion
                                        or deletion, then a safe string-pull */
#define IMOABC_IMPROVE_POLISH 0x8u   /* in the last polish_share of the budget, a
                                        pattern search on archive members */
#define IMOABC_IMPROVE_GRID_SEEDS 0x10u /* BOA*'s grid front, under bounds of its own,
                                        seeds the population; run by the search
                                        interface (imoabc/gridseed.h) */
#define IMOABC_IMPROVE_ALL 0x1Fu

typedef struct {
    /* ---- user parameters (paper defaults in brackets) ---- */
    int32_t population;     /* Ps, food sources [100] */
    int32_t limit;          /* Lm, non-updating iterations before a scout [15] */
    double k_min;           /* Kmin of eq. 3.3 [0.1] */
    double k_max;           /* Kmax of eq. 3.3 [0.5] */
    int32_t max_iterations; /* Imax [100] */
    uint64_t seed;          /* PRNG seed [1] */
    uint32_t ablation;      /* IMOABC_ABLATE_* bits [0] */
    int32_t archive_capacity; /* bound of the non-dominated archive [100] */

    /* ---- operator details the paper leaves open (see docs/algorithm.md) ---- */
    int32_t at_inverse;     /* 1: give more initial solutions to the method whose
                               path is nearer the ideal point (eq. 3.2 inverted) [0] */
    double rrt_step;        /* RRT extension step, map units; 0 = auto [0] */
    double rrt_goal_bias;   /* probability of sampling the goal [0.05] */
    int32_t rrt_max_nodes;  /* tree size bound, <= IMOABC_MAX_RRT_NODES [4000] */
    int32_t seg_lines;      /* space-segmentation lines; 0 = auto [0] */
    int32_t seg_tries;      /* samples per line before backtracking [30] */
    int32_t vns_tries;      /* resamples of one point in its neighbourhood [8] */
    double shorten_prob;    /* VNS step 4: probability of path-shortening [0.5] */

    /* ---- improvements beyond the paper (docs/improved.md) ---- */
    int32_t paper;          /* 1: the paper's Algorithm 1 exactly, improve ignored [0] */
    uint32_t improve;       /* IMOABC_IMPROVE_* bits, used when paper is 0
                               [IMOABC_IMPROVE_ALL] */
    double cross_archive;   /* ARCHIVE: probability that the employed bee crosses
                               with a random archive member, not source i + 1 [0.5] */
    double insert_prob;     /* VARLEN: probability of inserting a waypoint [0.2] */
    double delete_prob;     /* VARLEN: probability of deleting one; the two
                               together at most 1 [0.1] */
    double polish_share;    /* POLISH: the last share of the budget, in [0, 1], that
                               the polish takes instead of the search stages [0.2] */
    int64_t budget_evaluations; /* POLISH: the run's budget in objective evaluations,
                               >= 0, the one the driver's max_evaluations enforces;
                               0 = none known. Only paces the polish (it starts at
                               (1 - polish_share) x this, or at (1 - polish_share) x
                               max_iterations iterations, whichever comes first);
                               it stops nothing [0] */
    int32_t grid_seeds;     /* GRID_SEEDS: members of BOA*'s front seeded, spread from
                               the shortest to the safest; 0 = none [20] */
    int32_t grid_seed_labels; /* GRID_SEEDS: BOA*'s bound on labels expanded and on
                               labels waiting, each [32768] */
    int32_t grid_seed_solutions; /* GRID_SEEDS: BOA*'s bound on Pareto points [128] */
    int32_t grid_seed_max_cells; /* GRID_SEEDS: maps with more cells are planned
                               without seeds (BOA* takes 29 bytes a cell) [262144] */

    /* ---- normalisation (eq. 3.1 fitness and the Hv record) ---- */
    int32_t has_nadir;      /* 1 when nadir holds a frozen nadir point [0] */
    imoabc_objectives_t nadir; /* frozen nadir; without one the planner freezes
                                  1.1 x the worst objectives of its first population */
} imoabc_abc_config_t;

/* Results are an imoabc_result_t (imoabc/front.h). */

/* One food source: a path and its counter of non-updating iterations. */
typedef struct {
    imoabc_path_t path;
    int32_t trials;   /* iterations in a row without an update */
    int32_t updated;  /* updated during the current iteration */
} imoabc_abc_source_t;

/* Planner state. Fields are internal; read results with imoabc_abc_result. */
typedef struct {
    imoabc_abc_config_t cfg;
    const imoabc_grid_t *grid;
    imoabc_point_t start, goal;
    imoabc_rng_t rng;
    imoabc_steps_t progress;
    int32_t filled;          /* sources in the population so far */
    int32_t seeded;          /* of which came from imoabc_abc_seed */
    int32_t stepped;         /* a step has run since init */
    int32_t probed;          /* the two probe solutions of 3.2 exist */
    int32_t at_rrt, at_seg;  /* AT_i of eq. 3.2 for RRT and segmentation */
    int32_t rrt_made, seg_made;
    int32_t seg_failed;      /* consecutive segmentation failures */
    int32_t rescued;         /* seeds came after initialisation found no path: the
                                rest of the population repeats them */
    double fitness[2];       /* eq. 3.1 fitness of the two probe solutions */
    double rrt_step;
    int32_t seg_lines;

    /* Storage carved from the caller's buffer. */
    imoabc_abc_source_t *pop;    /* cfg.population sources */
    imoabc_path_t *work;     /* scratch paths */
    imoabc_seg_summary_t *sums; /* segment summaries of the sources and work paths */
    imoabc_rrt_node_t *nodes;
    imoabc_point_t *chain;   /* RRT path extraction */
    int32_t *bins;           /* RRT nearest-neighbour index */
    /* POLISH: the member being polished lives in work[2] between steps. */
    int32_t pol_active;      /* work[2] holds a member under polish */
    int32_t pol_next;        /* archive slot of the next member to polish */
    int32_t pol_point, pol_dir; /* the next move: interior point, direction 0-3 */
    int32_t pol_moved;       /* a move was kept in this sweep */
    int32_t pol_sweeps;      /* sweeps at this step length */
    double pol_step;         /* step length, map units */
    imoabc_front_t front;    /* archive, segment cache, normalisation, Hv record */
} imoabc_abc_t;

/* The paper's tuned parameters (Ps 100, Lm 15, [0.1, 0.5], Imax 100) with
 * every improvement switch on. Set paper = 1 for the paper's algorithm. */
void imoabc_abc_config_default(imoabc_abc_config_t *cfg);

/* Check a configuration. Errors: INVAL (out of range), CAPACITY (beyond a
 * compile-time cap). */
imoabc_status_t imoabc_abc_config_check(const imoabc_abc_config_t *cfg);

/* Bytes the planner needs for cfg (0 when cfg is invalid). */
size_t imoabc_abc_size(const imoabc_abc_config_t *cfg);

/* Total bytes for one planning job on a w x h grid: the grid's bytes
 * (imoabc_grid_size) followed by the planner's (imoabc_abc_size).
 * Errors: INVAL / CAPACITY as for the config and the grid. */
imoabc_status_t imoabc_abc_workspace_size(const imoabc_abc_config_t *cfg, int32_t width,
                                          int32_t height, size_t *bytes);

/* Prepare a run from start to goal on a finalized grid. Errors: INVAL,
 * CAPACITY, NOMEM (len too small), OUTSIDE / BLOCKED (start or goal), STATE
 * (grid not finalized), NO_PATH (start and goal lie in different free regions,
 * so no collision-free path exists). INVAL also when start equals goal.
 * After any error pl holds no run (an earlier one on it is dropped): seed,
 * step and result return STATE until an init succeeds. */
imoabc_status_t imoabc_abc_init(imoabc_abc_t *pl, const imoabc_abc_config_t *cfg,
                                const imoabc_grid_t *grid, imoabc_point_t start,
                                imoabc_point_t goal, void *buf, size_t len);

/* Seed the run with known feasible paths (e.g. the archive of a previous run
 * on an earlier map). Call after init and while the population is being
 * initialised, once or more (until the population is full): before the
 * first step the seeds come first, after it they take the next places. Each path's ends are moved to the
 * run's start and goal. Paths with fewer than 2 or more than
 * IMOABC_MAX_PATH_POINTS points, and paths that collide on the current
 * grid, are skipped; *accepted counts the others. A run whose first step
 * found no path (NO_PATH, nothing in the population) may still be seeded:
 * an accepted seed clears the failure, and the rest of the population is
 * filled with copies of the seeds (the sampling found nothing to add). Errors: INVAL (NULL, a
 * negative count, or a point that is not finite: then nothing is seeded),
 * STATE (no successful init, or the population already complete). */
imoabc_status_t imoabc_abc_seed(imoabc_abc_t *pl, const imoabc_path_t *paths, int32_t count,
                                int32_t *accepted);

/* One unit of work (see above). Returns OK while more work remains, DONE
 * after the last iteration, NO_PATH when initialisation could not find a
 * single collision-free path (the goal is unreachable for the RRT bound),
 * INVAL for NULL, STATE without a successful init. */
imoabc_status_t imoabc_abc_step(imoabc_abc_t *pl);

/* Run until done: steps until the status is not OK. Returns OK when the run
 * completed (the last step's DONE), else the status that stopped it
 * (NO_PATH, STATE, INVAL). */
imoabc_status_t imoabc_abc_run(imoabc_abc_t *pl);

/* Current phase (IMOABC_PHASE_INIT for NULL). */
imoabc_phase_t imoabc_abc_phase(const imoabc_abc_t *pl);

/* Progress read-out (imoabc/progress.h): phase, iterations, evaluations,
 * archive members, the sticky error. Errors: INVAL (NULL), STATE (no
 * successful init). */
imoabc_status_t imoabc_abc_progress(const imoabc_abc_t *pl, imoabc_progress_t *p);

/* The archive so far. Errors: INVAL (NULL), STATE (no successful init). */
imoabc_status_t imoabc_abc_result(imoabc_abc_t *pl, imoabc_result_t *res);

#ifdef __cplusplus
}
#endif

#endif /* IMOABC_ABC_H */
