/*
 * apps/plan_seed.c - --grid-seeds K: IMO-ABC starts from K members of BOA*'s
 * exact front on the 8-connected cell graph (docs/improved.md, "Seeds from
 * the grid front").
 *
 * The sampling initialisation (RRT and space segmentation) finds one way
 * through a maze or a cave, often a poor one, and the search stays near it;
 * the grid front holds the best cell paths of every trade-off, so the
 * search starts from routes it would not find. BOA* runs first, in a
 * buffer of its own with bounds far below its defaults (a seed needs a
 * few routes, not the whole front), and under half of --deadline-ms when
 * one is given. A BOA* that stops on its bounds or the deadline still
 * gives the solutions it found; one that found none leaves the run
 * unseeded, and the summary says so.
 */
#include <math.h>
#include <stdlib.h>

#include "plan.h"
#include "imoabc/boa.h"
#include "imoabc/run.h"
#include "imoabc/search.h"

/* BOA*'s bounds for seeding: labels kept and waiting, solutions kept. */
#define SEED_BOA_NODES 262144
#define SEED_BOA_SOLUTIONS 512

int plan_grid_seeds(const options_t *o, const world_t *w, double deadline_s,
                    imoabc_path_t *seeds, grid_seeds_t *gs)
{
    static imoabc_search_t boa; /* large: static, not on the stack */
    imoabc_search_config_t c;
    imoabc_run_budget_t budget;
    imoabc_run_report_t rep;
    imoabc_result_t res;
    imoabc_status_t st;
    void *buf;
    double t0 = plan_clock_s(NULL);
    /* Seeds beyond the population would be dropped from the safe end. */
    int32_t k = o->grid_seeds < o->cfg.population ? o->grid_seeds : o->cfg.population, i;

    gs->taken = 0;
    gs->front = 0;
    gs->why = NULL;
    (void)imoabc_search_config_default(&c, IMOABC_ALGO_BOA);
    c.u.boa.max_nodes = SEED_BOA_NODES;
    c.u.boa.max_open = SEED_BOA_NODES;
    c.u.boa.max_solutions = SEED_BOA_SOLUTIONS;
    gs->bytes = imoabc_search_size(&c, w->info.width, w->info.height);
    buf = gs->bytes ? malloc(gs->bytes) : NULL;
    if (buf == NULL) {
        return fail(EXIT_CAPACITY, "--grid-seeds: no memory for BOA* on %s", o->map);
    }
    st = imoabc_search_init(&boa, &c, &w->grid, o->start, o->goal, buf, gs->bytes);
    if (st == IMOABC_OK) {
        imoabc_run_budget_default(&budget);
        if (deadline_s > 0.0) {
            budget.clock = plan_clock_s;
            budget.deadline_s = deadline_s;
        }
        /* CAPACITY (its bounds) and a deadline leave valid solutions. */
        st = imoabc_run(&boa, &budget, NULL, NULL, &rep);
        if (st == IMOABC_ERR_CAPACITY) {
            gs->why = "BOA* reached its seeding bounds";
            st = IMOABC_OK;
        } else if (st == IMOABC_OK && rep.stop == IMOABC_RUN_DEADLINE) {
            gs->why = "BOA* reached half the deadline";
        }
    }
    if (st == IMOABC_OK) {
        st = imoabc_search_result(&boa, &res);
    }
    if (st == IMOABC_OK && res.count > 0) {
        /* res.paths is sorted by length: take k spread from the shortest
         * to the safest. */
        gs->front = res.count;
        if (k > res.count) {
            k = res.count;
        }
        for (i = 0; i < k; ++i) {
            int32_t at = k == 1 ? 0
                                : (int32_t)lround((double)i * (double)(res.count - 1) /
                                                  (double)(k - 1));
            seeds[i] = res.paths[at];
        }
        gs->taken = k;
    } else if (st == IMOABC_ERR_NO_PATH || (st == IMOABC_OK && res.count == 0)) {
        gs->why = "BOA* found no path within its bounds";
    } else {
        /* A path with more turns than a path may hold, or another failure
         * of the grid search: plan without seeds, as without the option. */
        gs->why = imoabc_status_str(st);
    }
    free(buf);
    gs->ms = (plan_clock_s(NULL) - t0) * 1e3;
    return 0;
}
