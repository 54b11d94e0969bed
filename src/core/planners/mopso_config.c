/*
 * mopso_config.c - the MO-PSO baseline's configuration (defaults and checks)
 * and memory (the arrays its state takes from the caller's buffer, and
 * their size); see imoabc/mopso.h.
 */
#include "imoabc/mopso.h"

#include <math.h>

#include "core/internal.h"
#include "core/planners/baselines.h"

void imoabc_mopso_config_default(imoabc_mopso_config_t *cfg)
{
    cfg->population = 100;
    cfg->max_iterations = 100;
    cfg->seed = 1u;
    cfg->archive_capacity = 100;
    cfg->w_start = 0.7;
    cfg->w_end = 0.3;
    cfg->c1 = 1.5;
    cfg->c2 = 1.5;
    cfg->vmax_frac = 0.2;
    cfg->mutation_prob = 0.2;
    cfg->mutation_scale = 0.1;
    cfg->repair_prob = 0.5;
    cfg->init_feasible = 1;
    cfg->seg_lines = 0;
    cfg->line_spacing_cells = 5.0;
    cfg->seg_tries = 30;
    cfg->rrt_step = 0.0;
    cfg->rrt_goal_bias = 0.05;
    cfg->rrt_max_nodes = 4000;
    imoabc_nadir_unset(&cfg->has_nadir, &cfg->nadir);
}

static int32_t coef_ok(double c)
{
    return c >= 0.0 && c <= 10.0; /* also false for NaN */
}

imoabc_status_t imoabc_mopso_config_check(const imoabc_mopso_config_t *cfg)
{
    if (cfg == NULL) {
        return IMOABC_ERR_INVAL;
    }
    if (cfg->population < 4 || cfg->max_iterations < 1 || cfg->archive_capacity < 2 ||
        !coef_ok(cfg->w_start) || !coef_ok(cfg->w_end) || cfg->w_start > 2.0 ||
        cfg->w_end > 2.0 || !coef_ok(cfg->c1) || !coef_ok(cfg->c2) ||
        !(cfg->vmax_frac > 0.0 && cfg->vmax_frac <= 1.0) || !imoabc_prob_ok(cfg->mutation_prob) ||
        !(cfg->mutation_scale > 0.0 && cfg->mutation_scale <= 1.0) ||
        !imoabc_prob_ok(cfg->repair_prob) || (cfg->init_feasible != 0 && cfg->init_feasible != 1) ||
        cfg->seg_lines < 0 || !(cfg->line_spacing_cells >= 1.0 && cfg->line_spacing_cells <= 1e6) ||
        cfg->seg_tries < 1 || !(cfg->rrt_step >= 0.0) ||
        !isfinite(cfg->rrt_step) || !imoabc_prob_ok(cfg->rrt_goal_bias) || cfg->rrt_max_nodes < 2) {
        return IMOABC_ERR_INVAL;
    }
    if (!imoabc_nadir_config_ok(cfg->has_nadir, cfg->nadir)) {
        return IMOABC_ERR_INVAL;
    }
    if (cfg->population > IMOABC_MAX_POPULATION || cfg->archive_capacity > IMOABC_MAX_ARCHIVE ||
        cfg->rrt_max_nodes > IMOABC_MAX_RRT_NODES || cfg->seg_lines > IMOABC_MAX_SEG_LINES ||
        cfg->max_iterations > IMOABC_MAX_ITERATIONS) {
        return IMOABC_ERR_CAPACITY;
    }
    return IMOABC_OK;
}

/* ---- memory ------------------------------------------------------------ */

/* Take the state's arrays, then its front's, from a. Per-particle vectors
 * are sized for IMOABC_MAX_SEG_LINES: the line count of an auto layout is
 * known only once the map is seen. */
void imoabc_mopso_carve(imoabc_mopso_t *ps, const imoabc_mopso_config_t *cfg, imoabc_arena_t *a)
{
    size_t np = (size_t)cfg->population;
    size_t vec = np * IMOABC_MAX_SEG_LINES;
    size_t cap1 = (size_t)IMOABC_ARCHIVE_SLOTS(cfg->archive_capacity);
    size_t nodes = (size_t)cfg->rrt_max_nodes + 1u;

    ps->x = imoabc_arena_take(a, vec, sizeof(double), IMOABC_ALIGN);
    ps->v = imoabc_arena_take(a, vec, sizeof(double), IMOABC_ALIGN);
    ps->pb = imoabc_arena_take(a, vec, sizeof(double), IMOABC_ALIGN);
    ps->pb_viol = imoabc_arena_take(a, np, sizeof(double), IMOABC_ALIGN);
    ps->viol = imoabc_arena_take(a, np, sizeof(double), IMOABC_ALIGN);
    ps->pb_obj = imoabc_arena_take(a, np, sizeof(imoabc_objectives_t), IMOABC_ALIGN);
    ps->obj = imoabc_arena_take(a, np, sizeof(imoabc_objectives_t), IMOABC_ALIGN);
    ps->work = imoabc_arena_take(a, 1u, sizeof(imoabc_path_t), IMOABC_ALIGN);
    ps->nodes = imoabc_arena_take(a, nodes, sizeof(imoabc_rrt_node_t), IMOABC_ALIGN);
    ps->chain = imoabc_arena_take(a, nodes, sizeof(imoabc_point_t), IMOABC_ALIGN);
    ps->bins = imoabc_arena_take(a, IMOABC_RRT_BUCKETS * IMOABC_RRT_BUCKETS, sizeof(int32_t),
                                 IMOABC_ALIGN);
    ps->lead_crowd = imoabc_arena_take(a, cap1, sizeof(double), IMOABC_ALIGN);
    ps->lead_idx = imoabc_arena_take(a, cap1, sizeof(int32_t), IMOABC_ALIGN);
    ps->lead_pos = imoabc_arena_take(a, cap1 * IMOABC_MAX_SEG_LINES, sizeof(double),
                                     IMOABC_ALIGN);
    imoabc_front_carve(&ps->front, a, cfg->archive_capacity, cfg->max_iterations);
}

size_t imoabc_mopso_size(const imoabc_mopso_config_t *cfg)
{
    imoabc_arena_t a;
    imoabc_mopso_t ps;

    if (imoabc_mopso_config_check(cfg) != IMOABC_OK) {
        return 0;
    }
    imoabc_arena_init(&a, NULL, 0);
    imoabc_mopso_carve(&ps, cfg, &a);
    return imoabc_arena_used(&a);
}
