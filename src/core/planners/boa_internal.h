/*
 * core/planners/boa_internal.h - what boa.c and boa_result.c share;
 * internal.
 */
#ifndef IMOABC_CORE_BOA_INTERNAL_H
#define IMOABC_CORE_BOA_INTERNAL_H

#include "imoabc/boa.h"
#include "imoabc/grid.h"

/* The world point at the centre of grid cell c (cy * width + cx). */
imoabc_point_t imoabc_boa_cell_centre(const imoabc_grid_t *grid, int32_t c);

/* A cell path's polyline (the exact start, cell centres, the exact goal,
 * path->count points) finished as imoabc_boa_solution_path documents: end
 * centres on the end runs dropped, the end segments checked, evaluated.
 * Errors: COLLISION, and those of imoabc_path_evaluate. */
imoabc_status_t imoabc_boa_finish_path(const imoabc_boa_t *boa, imoabc_path_t *path);

#endif /* IMOABC_CORE_BOA_INTERNAL_H */
