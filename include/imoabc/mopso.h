/*
 * imoabc/mopso.h - MO-PSO baseline after Zhang, Gong and Zhang 2013 ("Robot
 * path planning in uncertain environment using multi-objective particle
 * swarm optimization", Neurocomputing 103, 172-185), the seed paper's
 * reference [28].
 *
 * Encoding: n lines perpendicular to the start-goal segment S-T split the
 * workspace; a particle holds one coordinate per line (the signed offset
 * along it), so its path is S, P1 .. Pn, T. Particles may be infeasible:
 * the constraint violation is the number of blocked segments, compared by
 * constrained dominance (a feasible path beats an infeasible one, fewer
 * blocked segments beat more). A self-adaptive mutation re-draws the points
 * of blocked segments; feasible particles get a shrinking random mutation.
 * Leaders come from the external archive of feasible non-dominated paths
 * (binary tournament on crowding distance); personal bests by constrained
 * dominance. Only feasible paths are offered to the archive, and the archive
 * is the result. The same objective code, archive, metrics and PRNG as
 * IMO-ABC; docs/baselines.md lists every choice and the tuning.
 *
 * Where no path of the S-T frame can be feasible (a goal inside a trap that
 * opens away from the start, so every path must pass beyond T), the lines
 * are spread over the S-T extent that one RRT path needs instead; see
 * docs/baselines.md.
 *
 * Use (the same shape as abc.h):
 *   imoabc_mopso_config_t cfg; imoabc_mopso_config_default(&cfg);
 *   size_t n = imoabc_mopso_size(&cfg);
 *   imoabc_mopso_init(&ps, &cfg, &grid, start, goal, buf, n);
 *   while (imoabc_mopso_step(&ps) == IMOABC_OK && !deadline_passed()) {}
 *   imoabc_mopso_result(&ps, &res);
 *
 * imoabc_mopso_step: while initialising, one particle (the first step also
 * lays out the lines); afterwards one iteration of the whole swarm.
 *
 * Memory: no allocation; state lives in the imoabc_mopso_t the caller owns
 * and in the buffer given to init. The grid must stay alive and unchanged
 * while the swarm runs. Results point into that memory.
 */
#ifndef IMOABC_MOPSO_H
#define IMOABC_MOPSO_H

#include <stddef.h>
#include <stdint.h>

#include "imoabc/archive.h"
#include "imoabc/config.h"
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

typedef struct {
    /* ---- budget, shared with IMO-ABC (defaults in brackets) ---- */
    int32_t population;       /* particles, Ps [100] */
    int32_t max_iterations;   /* iterations, Imax [100] */
    uint64_t seed;            /* PRNG seed [1] */
    int32_t archive_capacity; /* bound of the external archive [100] */

    /* ---- swarm (docs/baselines.md: tuned values) ---- */
    double w_start, w_end;    /* inertia, linearly from w_start to w_end [0.7, 0.3] */
    double c1, c2;            /* cognitive and social acceleration [1.5, 1.5] */
    double vmax_frac;         /* speed cap, fraction of a line's span [0.2] */
    double mutation_prob;     /* per feasible particle and iteration, first
                                 iteration; shrinks to 0 at the last [0.2] */
    double mutation_scale;    /* mutation step, fraction of a line's span [0.1] */
    double repair_prob;       /* per point on a blocked segment: re-drawn [0.5] */
    int32_t init_feasible;    /* 1: initial particles placed feasibly line by
                                 line; 0: uniform on the lines (the source) [1] */
    int32_t seg_lines;        /* lines; 0 = auto: line_spacing_cells apart, 3..30 [0] */
    double line_spacing_cells; /* auto spacing of the lines, in cells, >= 1 [5] */
    int32_t seg_tries;        /* draws per line in feasible placement [30] */

    /* ---- RRT (only to lay out lines on trap maps) ---- */
    double rrt_step;          /* map units; 0 = auto [0] */
    double rrt_goal_bias;     /* [0.05] */
    int32_t rrt_max_nodes;    /* <= IMOABC_MAX_RRT_NODES [4000] */

    /* ---- normalisation (Hv record), as imoabc_abc_config_t ---- */
    int32_t has_nadir;        /* [0] */
    imoabc_objectives_t nadir; /* without one: 1.1 x the worst feasible initial path */
} imoabc_mopso_config_t;

/* State. Fields are internal; read results with imoabc_mopso_result. */
typedef struct {
    imoabc_mopso_config_t cfg;
    const imoabc_grid_t *grid;
    imoabc_point_t start, goal;
    imoabc_rng_t rng;
    imoabc_steps_t progress;
    int32_t filled;           /* initialised particles */
    int32_t framed;           /* lines laid out */
    int32_t extended;         /* 1 when the lines reach beyond S-T (trap map) */
    double rrt_step;

    /* The lines: line k passes through mid[k] along nrm, offsets lo..hi. */
    int32_t lines;
    imoabc_point_t nrm;
    imoabc_point_t mid[IMOABC_MAX_SEG_LINES];
    double lo[IMOABC_MAX_SEG_LINES], hi[IMOABC_MAX_SEG_LINES];

    /* Storage carved from the caller's buffer (per particle: lines values). */
    double *x, *v, *pb;       /* position, velocity, personal best */
    double *pb_viol, *viol;   /* constraint violation of pb and of x */
    imoabc_objectives_t *pb_obj, *obj;
    imoabc_path_t *work;      /* one scratch path */
    imoabc_rrt_node_t *nodes;
    imoabc_point_t *chain;
    int32_t *bins;
    imoabc_front_t front;     /* archive, segment cache, normalisation, Hv record */
    int32_t leaders;          /* members of the leader pool of this iteration */
    double *lead_pos;         /* their line offsets, IMOABC_MAX_SEG_LINES apart */
    double *lead_crowd;       /* their crowding distances */
    int32_t *lead_idx;        /* sorting scratch */
} imoabc_mopso_t;

/* Defaults (the budget of IMO-ABC's paper defaults, tuned swarm values). */
void imoabc_mopso_config_default(imoabc_mopso_config_t *cfg);

/* Errors: INVAL (NULL, out of range), CAPACITY (population, archive, lines,
 * RRT nodes or iterations beyond their IMOABC_MAX_* caps). */
imoabc_status_t imoabc_mopso_config_check(const imoabc_mopso_config_t *cfg);

/* Bytes of the buffer init needs for cfg; 0 when cfg is invalid. */
size_t imoabc_mopso_size(const imoabc_mopso_config_t *cfg);

/* Prepare a run. Errors: INVAL (NULL, non-finite points, start equals goal,
 * a nadir not beyond the ideal point), CAPACITY, NOMEM (len too small),
 * OUTSIDE / BLOCKED (start or goal), STATE (grid not finalized), NO_PATH
 * (start and goal in different free regions). */
imoabc_status_t imoabc_mopso_init(imoabc_mopso_t *ps, const imoabc_mopso_config_t *cfg,
                                  const imoabc_grid_t *grid, imoabc_point_t start,
                                  imoabc_point_t goal, void *buf, size_t len);

/* One unit of work. OK while more remains, DONE after the last iteration,
 * NO_PATH when the lines cannot be laid out (the RRT found no path);
 * errors are sticky. INVAL for NULL, STATE without a successful init
 * (a zeroed state or a failed init). */
imoabc_status_t imoabc_mopso_step(imoabc_mopso_t *ps);

/* Step until done; OK when the last iteration completed. */
imoabc_status_t imoabc_mopso_run(imoabc_mopso_t *ps);

/* Current phase (IMOABC_PHASE_INIT for NULL). */
imoabc_phase_t imoabc_mopso_phase(const imoabc_mopso_t *ps);

/* Progress read-out (imoabc/progress.h), as imoabc_abc_progress.
 * Errors: INVAL (NULL), STATE (no successful init). */
imoabc_status_t imoabc_mopso_progress(const imoabc_mopso_t *ps, imoabc_progress_t *p);

/* The archive so far, as IMO-ABC's result; count 0 while no particle has
 * been feasible. Valid until the next step or init. Errors: INVAL (NULL), STATE (no successful init). */
imoabc_status_t imoabc_mopso_result(imoabc_mopso_t *ps, imoabc_result_t *res);

#ifdef __cplusplus
}
#endif

#endif /* IMOABC_MOPSO_H */
