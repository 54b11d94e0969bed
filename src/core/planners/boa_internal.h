/*
 * core/planners/boa_internal.h - what boa.c and boa_result.c share;
 * internal.
 */
#ifndef IMOABC_CORE_BOA_INTERNAL_H
#define IMOABC_CORE_BOA_INTERNAL_H

#include "imoabc/grid.h"

/* The world point at the centre of grid cell c (cy * width + cx). */
imoabc_point_t imoabc_boa_cell_centre(const imoabc_grid_t *grid, int32_t c);

#endif /* IMOABC_CORE_BOA_INTERNAL_H */
