/*
 * plan_minimal.c - the smallest complete use of libimoabc: build a grid in
 * memory, plan with IMO-ABC, print the Pareto set. One malloc for the whole
 * job; the library itself never allocates.
 *
 *   cc plan_minimal.c $(pkg-config --cflags --libs imoabc) -lm
 */
#include <stdio.h>
#include <stdlib.h>

#include "imoabc/imoabc.h"

int main(void)
{
    imoabc_abc_config_t cfg;
    imoabc_inflation_t inf;
    imoabc_grid_t grid;
    imoabc_abc_t planner;
    imoabc_result_t res;
    imoabc_point_t start = {20.0, 100.0}, goal = {280.0, 100.0};
    size_t bytes, grid_bytes;
    unsigned char *mem;
    int32_t i;

    imoabc_abc_config_default(&cfg);         /* the paper's Ps 100, Lm 15, 100 iterations */
    if (imoabc_abc_workspace_size(&cfg, 30, 20, &bytes) != IMOABC_OK) {
        return 1;
    }
    mem = malloc(bytes);                     /* the caller owns all memory */
    grid_bytes = imoabc_grid_size(30, 20);
    if (mem == NULL ||
        imoabc_grid_init(&grid, 30, 20, 10.0, 0.0, 0.0, mem, grid_bytes) != IMOABC_OK) {
        return 1;
    }
    imoabc_grid_add_rect(&grid, 100.0, 40.0, 200.0, 170.0); /* one block, map units */
    imoabc_inflation_default(&inf);                          /* layers 0.7, 0.4, 0.1 */
    imoabc_grid_finalize(&grid, &inf);

    if (imoabc_abc_init(&planner, &cfg, &grid, start, goal, mem + grid_bytes,
                        bytes - grid_bytes) != IMOABC_OK ||
        imoabc_abc_run(&planner) != IMOABC_OK ||
        imoabc_abc_result(&planner, &res) != IMOABC_OK) {
        return 1;
    }
    for (i = 0; i < res.count; ++i) {
        printf("%2d  length %7.2f  safety %5.2f%s\n", (int)i, res.paths[i].obj.length,
               res.paths[i].obj.safety, i == res.knee ? "  <- knee" : "");
    }
    free(mem);
    return 0;
}
