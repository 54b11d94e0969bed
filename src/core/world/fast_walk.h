/*
 * core/fast_walk.h - a branch-free walk of diagonal segments that gives the
 * exact cell walk's answer, or declines; not installed.
 */
#ifndef IMOABC_CORE_FAST_WALK_H
#define IMOABC_CORE_FAST_WALK_H

#include <stdint.h>

#include "imoabc/grid.h"
#include "imoabc/path.h"

/* The walk of segment (ax, ay)-(bx, by), in grid units with both ends on
 * the map (the caller's imoabc_grid_holds test), into *out, exactly as the
 * cell walk of src/core/world/path.c reports it: returns 1. Returns 0, with *out
 * untouched, where it cannot be sure of that answer (an axis-parallel
 * segment, an end near a grid line, a close call at a grid corner, a robot
 * margin beyond the touch tolerance); the caller then walks cell by cell.
 * out must come in as the cell walk starts it (no collision, cost 0, cells
 * 0, first and last cell -1, first cost 0). */
int32_t imoabc_fast_walk(const imoabc_grid_t *g, double ax, double ay, double bx, double by,
                         imoabc_trace_t *out);

#endif
