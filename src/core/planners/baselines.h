/*
 * core/planners/baselines.h - what the files of the NSGA-II and MO-PSO
 * baselines share (the search in nsga2.c / mopso.c, configuration and
 * memory in nsga2_config.c / mopso_config.c); internal.
 */
#ifndef IMOABC_CORE_BASELINES_H
#define IMOABC_CORE_BASELINES_H

#include "core/arena.h"
#include "imoabc/mopso.h"
#include "imoabc/nsga2.h"

/* Take the MO-PSO state's arrays, then its front's, from a (a sizing pass
 * when a has no buffer: see core/arena.h). */
void imoabc_mopso_carve(imoabc_mopso_t *ps, const imoabc_mopso_config_t *cfg, imoabc_arena_t *a);

/* Take the NSGA-II state's arrays, then its front's, from a (a sizing pass
 * when a has no buffer: see core/arena.h). */
void imoabc_nsga2_carve(imoabc_nsga2_t *ga, const imoabc_nsga2_config_t *cfg, imoabc_arena_t *a);

#endif /* IMOABC_CORE_BASELINES_H */
