/*
 * boa_config.c - BOA*'s configuration: defaults and checks (see boa.h).
 */
#include "imoabc/boa.h"

#include <stddef.h>

#include "core/internal.h"

/* Default capacities (documented in boa.h). */
#define BOA_DEFAULT_NODES 2097152
#define BOA_DEFAULT_OPEN 2097152
#define BOA_DEFAULT_SOLUTIONS 4096
#define BOA_DEFAULT_EXPANSIONS 4096

void imoabc_boa_config_default(imoabc_boa_config_t *cfg)
{
    if (cfg == NULL) {
        return;
    }
    cfg->max_nodes = BOA_DEFAULT_NODES;
    cfg->max_open = BOA_DEFAULT_OPEN;
    cfg->max_solutions = BOA_DEFAULT_SOLUTIONS;
    cfg->expansions_per_step = BOA_DEFAULT_EXPANSIONS;
    cfg->cost_heuristic = IMOABC_BOA_H_DIJKSTRA;
    imoabc_nadir_unset(&cfg->has_nadir, &cfg->nadir);
}

imoabc_status_t imoabc_boa_config_check(const imoabc_boa_config_t *cfg)
{
    if (cfg == NULL) {
        return IMOABC_ERR_INVAL;
    }
    if (cfg->max_nodes < 1 || cfg->max_open < 1 || cfg->max_solutions < 1 ||
        cfg->expansions_per_step < 1) {
        return IMOABC_ERR_INVAL;
    }
    if (cfg->cost_heuristic != IMOABC_BOA_H_DIJKSTRA && cfg->cost_heuristic != IMOABC_BOA_H_ZERO) {
        return IMOABC_ERR_INVAL;
    }
    if (!imoabc_nadir_config_ok(cfg->has_nadir, cfg->nadir)) {
        return IMOABC_ERR_INVAL;
    }
    return IMOABC_OK;
}
