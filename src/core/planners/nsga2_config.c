/*
 * nsga2_config.c - the NSGA-II baseline's configuration (defaults and checks)
 * and memory (the arrays its state takes from the caller's buffer, and
 * their size); see imoabc/nsga2.h.
 */
#include "imoabc/nsga2.h"

#include <math.h>

#include "core/internal.h"
#include "core/planners/baselines.h"

void imoabc_nsga2_config_default(imoabc_nsga2_config_t *cfg)
{
    cfg->population = 100;
    cfg->max_iterations = 100;
    cfg->seed = 1u;
    cfg->archive_capacity = 100;
    cfg->crossover_prob = 0.9;
    cfg->mutation_prob = 0.5;
    cfg->refine_prob = 0.5;
    cfg->mutation_radius_cells = 3.0;
    cfg->mutation_tries = 8;
    cfg->init_method = IMOABC_NSGA2_INIT_RANDOM;
    cfg->rrt_step = 0.0;
    cfg->rrt_goal_bias = 0.05;
    cfg->rrt_max_nodes = 4000;
    imoabc_nadir_unset(&cfg->has_nadir, &cfg->nadir);
}

imoabc_status_t imoabc_nsga2_config_check(const imoabc_nsga2_config_t *cfg)
{
    if (cfg == NULL) {
        return IMOABC_ERR_INVAL;
    }
    if (cfg->population < 4 || cfg->max_iterations < 1 || cfg->archive_capacity < 2 ||
        !imoabc_prob_ok(cfg->crossover_prob) || !imoabc_prob_ok(cfg->mutation_prob) ||
        !imoabc_prob_ok(cfg->refine_prob) || !(cfg->mutation_radius_cells > 0.0) ||
        !isfinite(cfg->mutation_radius_cells) || cfg->mutation_tries < 1 ||
        (cfg->init_method != IMOABC_NSGA2_INIT_RANDOM &&
         cfg->init_method != IMOABC_NSGA2_INIT_RRT) ||
        !(cfg->rrt_step >= 0.0) || !isfinite(cfg->rrt_step) || !imoabc_prob_ok(cfg->rrt_goal_bias) ||
        cfg->rrt_max_nodes < 2) {
        return IMOABC_ERR_INVAL;
    }
    if (!imoabc_nadir_config_ok(cfg->has_nadir, cfg->nadir)) {
        return IMOABC_ERR_INVAL;
    }
    if (cfg->population > IMOABC_MAX_POPULATION || cfg->archive_capacity > IMOABC_MAX_ARCHIVE ||
        cfg->rrt_max_nodes > IMOABC_MAX_RRT_NODES ||
        cfg->max_iterations > IMOABC_MAX_ITERATIONS) {
        return IMOABC_ERR_CAPACITY;
    }
    return IMOABC_OK;
}

/* ---- memory ------------------------------------------------------------ */

/* Take the state's arrays, then its front's, from a. */
void imoabc_nsga2_carve(imoabc_nsga2_t *ga, const imoabc_nsga2_config_t *cfg, imoabc_arena_t *a)
{
    size_t n2 = 2u * (size_t)cfg->population;
    size_t nodes = (size_t)cfg->rrt_max_nodes + 1u;

    ga->pool = imoabc_arena_take(a, n2, sizeof(imoabc_path_t), IMOABC_ALIGN);
    ga->parent = imoabc_arena_take(a, (size_t)cfg->population, sizeof(int32_t), IMOABC_ALIGN);
    ga->rank = imoabc_arena_take(a, n2, sizeof(int32_t), IMOABC_ALIGN);
    ga->crowd = imoabc_arena_take(a, n2, sizeof(double), IMOABC_ALIGN);
    ga->idx = imoabc_arena_take(a, n2, sizeof(int32_t), IMOABC_ALIGN);
    ga->idx2 = imoabc_arena_take(a, n2, sizeof(int32_t), IMOABC_ALIGN);
    ga->members = imoabc_arena_take(a, n2, sizeof(int32_t), IMOABC_ALIGN);
    ga->nodes = imoabc_arena_take(a, nodes, sizeof(imoabc_rrt_node_t), IMOABC_ALIGN);
    ga->chain = imoabc_arena_take(a, nodes, sizeof(imoabc_point_t), IMOABC_ALIGN);
    ga->bins = imoabc_arena_take(a, IMOABC_RRT_BUCKETS * IMOABC_RRT_BUCKETS, sizeof(int32_t),
                                 IMOABC_ALIGN);
    imoabc_front_carve(&ga->front, a, cfg->archive_capacity, cfg->max_iterations);
}

size_t imoabc_nsga2_size(const imoabc_nsga2_config_t *cfg)
{
    imoabc_arena_t a;
    imoabc_nsga2_t ga;

    if (imoabc_nsga2_config_check(cfg) != IMOABC_OK) {
        return 0;
    }
    imoabc_arena_init(&a, NULL, 0);
    imoabc_nsga2_carve(&ga, cfg, &a);
    return imoabc_arena_used(&a);
}
