/*
 * imoabc/search.h - one interface over the four searches of the core:
 * IMO-ABC (imoabc/abc.h), NSGA-II (nsga2.h), MO-PSO (mopso.h) and the
 * exact BOA* (boa.h).
 *
 * Use:
 *   imoabc_search_config_t cfg;
 *   imoabc_search_config_default(&cfg, IMOABC_ALGO_NSGA2);
 *   cfg.u.nsga2.seed = 7;                       -- the algorithm's own fields
 *   size_t n = imoabc_search_size(&cfg, grid.width, grid.height);
 *   imoabc_search_t s;                          -- caller-owned, large: static
 *   imoabc_search_init(&s, &cfg, &grid, start, goal, buf, n);
 *   while (imoabc_search_step(&s) == IMOABC_OK) {}   -- or imoabc_run (run.h)
 *   imoabc_search_result(&s, &res);
 *
 * Each call does what the algorithm's own function of the same name does,
 * chosen by the tag; the algorithms' headers document the details (what
 * one step is, which statuses it returns). imoabc_search_step returns OK
 * while work remains, IMOABC_ERR_DONE when the search has finished (for
 * BOA*: the front is complete), else the error that stopped it.
 *
 * IMO-ABC's steps include, by default, those of its grid seeds
 * (IMOABC_IMPROVE_GRID_SEEDS, gridseed.h): after its first step, BOA*
 * steps under bounds of its own, then the search goes on seeded. A first
 * step that finds no path then returns OK, not NO_PATH, while BOA* may
 * still find one; the step that ends BOA* without one returns NO_PATH (and
 * the next step, when a caller cut BOA* short without one).
 *
 * Memory: nothing allocates. The state lives in the imoabc_search_t the
 * caller owns and in buf (imoabc_search_size bytes, any alignment); the
 * grid must stay alive and unchanged while the search runs. Results point
 * into buf until the next step or init.
 *
 * Errors on an unusable state, the same for all four algorithms: INVAL for
 * a NULL pointer (or an unknown algorithm tag), STATE for a zeroed state
 * or one whose init failed.
 */
#ifndef IMOABC_SEARCH_H
#define IMOABC_SEARCH_H

#include <stddef.h>
#include <stdint.h>

#include "imoabc/boa.h"
#include "imoabc/front.h"
#include "imoabc/grid.h"
#include "imoabc/gridseed.h"
#include "imoabc/mopso.h"
#include "imoabc/nsga2.h"
#include "imoabc/abc.h"
#include "imoabc/progress.h"
#include "imoabc/status.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef enum {
    IMOABC_ALGO_ABC = 0,   /* IMO-ABC (abc.h): improved by default, the paper's with paper = 1 */
    IMOABC_ALGO_NSGA2 = 1, /* NSGA-II baseline (nsga2.h) */
    IMOABC_ALGO_MOPSO = 2, /* MO-PSO baseline (mopso.h) */
    IMOABC_ALGO_BOA = 3    /* BOA*, the exact reference (boa.h) */
} imoabc_algo_t;

/* Number of algorithms; tags are 0 .. IMOABC_ALGO_COUNT - 1. */
#define IMOABC_ALGO_COUNT 4

/* A configuration of one algorithm: algo says which member of u is used. */
typedef struct {
    imoabc_algo_t algo;
    union {
        imoabc_abc_config_t abc;
        imoabc_nsga2_config_t nsga2;
        imoabc_mopso_config_t mopso;
        imoabc_boa_config_t boa;
    } u;
} imoabc_search_config_t;

/* The state of one search. Fields are internal. */
typedef struct {
    imoabc_algo_t algo;
    union {
        imoabc_abc_t abc;
        imoabc_nsga2_t nsga2;
        imoabc_mopso_t mopso;
        imoabc_boa_t boa;
    } u;
    imoabc_grid_seeds_t seeds; /* IMO-ABC's grid seeds (gridseed.h) */
} imoabc_search_t;

/* The algorithm's name as the programs print it ("IMO-ABC", "NSGA-II",
 * "MO-PSO", "BOA*"); "?" for an unknown tag. Never NULL. */
const char *imoabc_algo_name(imoabc_algo_t algo);

/* cfg for algo with that algorithm's defaults. Errors: INVAL (NULL, unknown
 * algo). */
imoabc_status_t imoabc_search_config_default(imoabc_search_config_t *cfg, imoabc_algo_t algo);

/* Bytes of the buffer init needs for cfg on a width x height grid (the
 * grid's own bytes are apart: imoabc_grid_size); 0 when cfg or the
 * dimensions are invalid. For IMO-ABC with its grid seeds, BOA*'s buffer
 * (imoabc_grid_seeds_size) is counted too, after IMO-ABC's own. */
size_t imoabc_search_size(const imoabc_search_config_t *cfg, int32_t width, int32_t height);

/* Prepare a search from start to goal on a finalized grid, over buf (len
 * bytes). Errors: INVAL (NULL, unknown algo), and those of the algorithm's
 * init. After an error s holds no search: step, result and progress return
 * STATE until an init succeeds. */
imoabc_status_t imoabc_search_init(imoabc_search_t *s, const imoabc_search_config_t *cfg,
                                   const imoabc_grid_t *grid, imoabc_point_t start,
                                   imoabc_point_t goal, void *buf, size_t len);

/* One bounded unit of work (see above). */
imoabc_status_t imoabc_search_step(imoabc_search_t *s);

/* The non-dominated paths so far (imoabc/front.h), valid until the next
 * step or init. Errors: INVAL, STATE, and BOA*'s CAPACITY / COLLISION. */
imoabc_status_t imoabc_search_result(imoabc_search_t *s, imoabc_result_t *res);

/* Progress read-out (imoabc/progress.h). Errors: INVAL, STATE. While
 * IMO-ABC's grid seeds are found, it is IMO-ABC's (its initialisation). */
imoabc_status_t imoabc_search_progress(const imoabc_search_t *s, imoabc_progress_t *p);

/* End IMO-ABC's grid seeds' BOA* now, for why, and seed what it found
 * (imoabc_grid_seeds_cut); OK and nothing for the other algorithms or
 * when the stage is not running. Errors: INVAL (NULL, an unknown why),
 * STATE (no successful init), and those of imoabc_abc_seed. */
imoabc_status_t imoabc_search_grid_seeds_cut(imoabc_search_t *s, imoabc_grid_seeds_cut_t why);

/* What IMO-ABC's grid seeds did (gridseed.h); state OFF for the other
 * algorithms. Errors: INVAL (NULL), STATE (no successful init). */
imoabc_status_t imoabc_search_grid_seeds(const imoabc_search_t *s,
                                         imoabc_grid_seeds_info_t *info);

#ifdef __cplusplus
}
#endif

#endif /* IMOABC_SEARCH_H */
