/*
 * plan_minimal.c - the smallest complete use of libimoabc: build a grid in
 * memory, plan with IMO-ABC under a deadline, print the Pareto set. One
 * malloc for the whole job; the library itself never allocates.
 *
 *   cc plan_minimal.c $(pkg-config --cflags --libs imoabc) -lm
 *
 * Another algorithm is one tag away: IMOABC_ALGO_NSGA2, _MOPSO or _BOA.
 */
#define _POSIX_C_SOURCE 200809L
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "imoabc/imoabc.h"
#include "imoabc/run.h"

/* Seconds on a monotonic clock: what the driver reads its deadline on. */
static double mono_s(void *unused)
{
    struct timespec ts;
    (void)unused;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

int main(void)
{
    static imoabc_search_t search; /* large: not on the stack */
    imoabc_search_config_t cfg;
    imoabc_run_budget_t budget;
    imoabc_run_report_t rep;
    imoabc_inflation_t inf;
    imoabc_grid_t grid;
    imoabc_result_t res;
    imoabc_point_t start = {20.0, 100.0}, goal = {280.0, 100.0};
    size_t grid_bytes = imoabc_grid_size(30, 20), search_bytes;
    unsigned char *mem;
    int32_t i;

    imoabc_search_config_default(&cfg, IMOABC_ALGO_ABC); /* Ps 100, Lm 15, 100 it., improved */
    search_bytes = imoabc_search_size(&cfg, 30, 20);
    mem = malloc(grid_bytes + search_bytes);              /* the caller owns all memory */
    if (grid_bytes == 0 || search_bytes == 0 || mem == NULL ||
        imoabc_grid_init(&grid, 30, 20, 10.0, 0.0, 0.0, mem, grid_bytes) != IMOABC_OK) {
        free(mem);
        return 1;
    }
    imoabc_inflation_default(&inf); /* layers 0.7, 0.4, 0.1 */
    if (imoabc_grid_add_rect(&grid, 100.0, 40.0, 200.0, 170.0) != IMOABC_OK || /* map units */
        imoabc_grid_finalize(&grid, &inf) != IMOABC_OK) {
        free(mem);
        return 1;
    }

    imoabc_run_budget_default(&budget); /* the algorithm's own end ... */
    budget.deadline_s = 0.5;            /* ... or half a second, whichever comes first */
    budget.clock = mono_s;
    if (imoabc_search_init(&search, &cfg, &grid, start, goal, mem + grid_bytes, search_bytes) !=
            IMOABC_OK ||
        imoabc_run(&search, &budget, NULL, NULL, &rep) != IMOABC_OK ||
        imoabc_search_result(&search, &res) != IMOABC_OK) {
        free(mem);
        return 1;
    }
    printf("%s: stopped by %s after %ld steps\n", imoabc_algo_name(cfg.algo),
           imoabc_run_stop_str(rep.stop), (long)rep.steps);
    for (i = 0; i < res.count; ++i) {
        printf("%2d  length %7.2f  safety %5.2f%s\n", (int)i, res.paths[i].obj.length,
               res.paths[i].obj.safety, i == res.knee ? "  <- knee" : "");
    }
    free(mem);
    return 0;
}
