/*
 * imoabc/nsga2.h - NSGA-II baseline after Davoodi et al. 2013 ("Multi-objective
 * path planning in discrete space", Appl. Soft Comput. 13, 709-720), the
 * seed paper's reference [24].
 *
 * Same path encoding as IMO-ABC (a polyline of free points, imoabc_path_t),
 * the same objective code (imoabc_path_evaluate_cached), the same bounded
 * archive, metrics and PRNG. Generational NSGA-II (Deb et al. 2002): binary
 * tournament on (rank, crowding), crossover, mutation and the path refiner
 * operators, then (mu + lambda) survival by non-dominated rank and crowding.
 * Every operator keeps paths collision-free, so every evaluated path is
 * feasible; each is offered to the archive, which is what the result
 * returns. docs/baselines.md lists every choice and the tuning.
 *
 * Use (the same shape as abc.h):
 *   imoabc_nsga2_config_t cfg; imoabc_nsga2_config_default(&cfg);
 *   size_t n = imoabc_nsga2_size(&cfg);  -- bytes, 0 when cfg is invalid
 *   imoabc_nsga2_init(&ga, &cfg, &grid, start, goal, buf, n);
 *   while (imoabc_nsga2_step(&ga) == IMOABC_OK && !deadline_passed()) {}
 *   imoabc_nsga2_result(&ga, &res);
 *
 * imoabc_nsga2_step does one bounded unit of work: while the population is
 * being initialised, one initial individual; afterwards one generation
 * (population offspring, then survival). The core reads no clock.
 *
 * Memory: no allocation; all state lives in the imoabc_nsga2_t the caller
 * owns and in the buffer given to init. The grid must stay alive and
 * unchanged while the algorithm runs. Results point into that memory.
 */
#ifndef IMOABC_NSGA2_H
#define IMOABC_NSGA2_H

#include <stddef.h>
#include <stdint.h>

#include "imoabc/archive.h"
#include "imoabc/grid.h"
#include "imoabc/path.h"
#include "imoabc/front.h"
#include "imoabc/progress.h"
#include "imoabc/rrt.h"
#include "imoabc/rng.h"
#include "imoabc/status.h"

#ifdef __cplusplus
extern "C" {
#endif

/* How the initial population is drawn. */
#define IMOABC_NSGA2_INIT_RANDOM 0 /* random feasible polylines (the source's random start) */
#define IMOABC_NSGA2_INIT_RRT 1    /* one RRT path per individual */

typedef struct {
    /* ---- budget, shared with IMO-ABC (defaults in brackets) ---- */
    int32_t population;       /* individuals per generation, Ps [100] */
    int32_t max_iterations;   /* generations, Imax [100] */
    uint64_t seed;            /* PRNG seed [1] */
    int32_t archive_capacity; /* bound of the returned non-dominated archive [100] */

    /* ---- genetic operators (docs/baselines.md: tuned values) ---- */
    double crossover_prob;    /* one-point crossover of two parents [0.9] */
    double mutation_prob;     /* per offspring: move, insert or delete a node [0.5] */
    double refine_prob;       /* per offspring: each path refiner applied [0.5] */
    double mutation_radius_cells; /* node move radius, in cells [3] */
    int32_t mutation_tries;   /* draws before a move gives up [8] */
    int32_t init_method;      /* IMOABC_NSGA2_INIT_* [IMOABC_NSGA2_INIT_RANDOM] */

    /* ---- RRT (initialisation fallback and INIT_RRT) ---- */
    double rrt_step;          /* extension step, map units; 0 = auto [0] */
    double rrt_goal_bias;     /* probability of sampling the goal [0.05] */
    int32_t rrt_max_nodes;    /* tree bound, <= IMOABC_MAX_RRT_NODES [4000] */

    /* ---- normalisation (Hv record), as imoabc_abc_config_t ---- */
    int32_t has_nadir;        /* 1 when nadir holds a frozen nadir point [0] */
    imoabc_objectives_t nadir; /* without one: 1.1 x the worst of the first population */
} imoabc_nsga2_config_t;

/* State. Fields are internal; read results with imoabc_nsga2_result. */
typedef struct {
    imoabc_nsga2_config_t cfg;
    const imoabc_grid_t *grid;
    imoabc_point_t start, goal;
    imoabc_rng_t rng;
    imoabc_steps_t progress;
    int32_t filled;           /* initial individuals so far */
    double rrt_step;

    /* Storage carved from the caller's buffer. */
    imoabc_path_t *pool;      /* 2 * population paths: parents and offspring */
    int32_t *parent;          /* population pool indices of the current parents */
    int32_t *rank;            /* 2 * population: non-dominated rank (0 = first front) */
    double *crowd;            /* 2 * population: crowding distance within its front */
    int32_t *idx, *idx2;      /* 2 * population: sorting scratch */
    int32_t *members;         /* 2 * population: pool indices to sort */
    imoabc_rrt_node_t *nodes; /* RRT */
    imoabc_point_t *chain;
    int32_t *bins;
    imoabc_front_t front;     /* archive, segment cache, normalisation, Hv record */
} imoabc_nsga2_t;

/* Defaults (the budget of IMO-ABC's paper defaults, tuned operator rates). */
void imoabc_nsga2_config_default(imoabc_nsga2_config_t *cfg);

/* Errors: INVAL (NULL, out of range), CAPACITY (population, archive, RRT
 * nodes or iterations beyond their IMOABC_MAX_* caps). */
imoabc_status_t imoabc_nsga2_config_check(const imoabc_nsga2_config_t *cfg);

/* Bytes of the buffer init needs for cfg; 0 when cfg is invalid. */
size_t imoabc_nsga2_size(const imoabc_nsga2_config_t *cfg);

/* Prepare a run from start to goal on a finalized grid. Errors: INVAL (NULL,
 * non-finite points, start equals goal, a nadir not beyond the ideal point),
 * CAPACITY, NOMEM (len too small), OUTSIDE / BLOCKED (start or goal), STATE
 * (grid not finalized), NO_PATH (start and goal in different free regions). */
imoabc_status_t imoabc_nsga2_init(imoabc_nsga2_t *ga, const imoabc_nsga2_config_t *cfg,
                                  const imoabc_grid_t *grid, imoabc_point_t start,
                                  imoabc_point_t goal, void *buf, size_t len);

/* One unit of work. OK while more remains, DONE after the last generation,
 * NO_PATH when not one initial path could be built; errors are sticky.
 * INVAL for NULL, STATE without a successful init (a zeroed state or a
 * failed init). */
imoabc_status_t imoabc_nsga2_step(imoabc_nsga2_t *ga);

/* Step until done; OK when the last generation completed. */
imoabc_status_t imoabc_nsga2_run(imoabc_nsga2_t *ga);

/* Current phase (IMOABC_PHASE_INIT for NULL). */
imoabc_phase_t imoabc_nsga2_phase(const imoabc_nsga2_t *ga);

/* Progress read-out (imoabc/progress.h), as imoabc_abc_progress.
 * Errors: INVAL (NULL), STATE (no successful init). */
imoabc_status_t imoabc_nsga2_progress(const imoabc_nsga2_t *ga, imoabc_progress_t *p);

/* The archive so far, in the same form as IMO-ABC's result (paths sorted by
 * length, knee, Hv, iterations, evaluations, Hv history); valid until the
 * next step or init. Errors: INVAL (NULL), STATE (no successful init). */
imoabc_status_t imoabc_nsga2_result(imoabc_nsga2_t *ga, imoabc_result_t *res);

#ifdef __cplusplus
}
#endif

#endif /* IMOABC_NSGA2_H */
