/*
 * tests/support/searchcfg.h - a configuration of each search small enough
 * for a quick test: 20 members for 10 iterations, BOA* with small pools.
 * Include after <cmocka.h>.
 */
#ifndef IMOABC_TEST_SEARCHCFG_H
#define IMOABC_TEST_SEARCHCFG_H

#include "imoabc/search.h"

static inline void small_search_config(imoabc_search_config_t *cfg, imoabc_algo_t algo)
{
    assert_int_equal(imoabc_search_config_default(cfg, algo), IMOABC_OK);
    switch (algo) {
    case IMOABC_ALGO_ABC:
        cfg->u.abc.population = 20;
        cfg->u.abc.max_iterations = 10;
        break;
    case IMOABC_ALGO_NSGA2:
        cfg->u.nsga2.population = 20;
        cfg->u.nsga2.max_iterations = 10;
        break;
    case IMOABC_ALGO_MOPSO:
        cfg->u.mopso.population = 20;
        cfg->u.mopso.max_iterations = 10;
        break;
    case IMOABC_ALGO_BOA:
        cfg->u.boa.max_nodes = 50000;
        cfg->u.boa.max_open = 50000;
        cfg->u.boa.max_solutions = 256;
        break;
    }
}

#endif /* IMOABC_TEST_SEARCHCFG_H */
