/*
 * apps/moving_obstacle.h - the scripted moving boxes of imoabc-sim
 * (--moving-obstacle): parsing a box's script, where it is at a time, and
 * which cells it covers. Program-local: nothing here is installed.
 *
 * A box is an axis-aligned rectangle of W x H map units. Its centre stands
 * at (X0, Y0) until T0 seconds after the simulator started, then moves
 * along the straight line to (X1, Y1) at SPEED map units per second, and
 * stays there. No allocation, no I/O: the caller owns every struct.
 */
#ifndef IMOABC_APPS_MOVING_OBSTACLE_H
#define IMOABC_APPS_MOVING_OBSTACLE_H

#include <stddef.h>
#include <stdint.h>

#include "imoabc/grid.h"

/* Boxes one simulator moves: enough for a scenario, and a bound on the
 * work of each integration step (one cell span per box). */
#define IMOABC_SIM_MAX_MOVING 8

/* The script of one box. Map units, seconds. */
typedef struct {
    double x0, y0;  /* centre before and at t0 */
    double x1, y1;  /* centre from the end of the motion on */
    double w, h;    /* width (along x) and height (along y), > 0 */
    double speed;   /* map units per second, > 0 */
    double t0;      /* seconds after the simulator's start, >= 0 */
} imoabc_moving_box_t;

/* Cells (cx0..cx1) x (cy0..cy1), both inclusive; empty when cx1 < cx0. */
typedef struct {
    int32_t cx0, cy0, cx1, cy1;
} imoabc_cell_span_t;

/* Parse "X0,Y0:X1,Y1:W,H:SPEED[:T0]" into *b (T0 is 0 when not given).
 * Returns 0, or -1 with the reason in why (len bytes, always terminated):
 * a wrong number of fields, a field that is no finite decimal number, W or
 * H not > 0, SPEED not > 0, T0 < 0. *b is untouched on error. */
int imoabc_moving_box_parse(const char *spec, imoabc_moving_box_t *b, char *why, size_t len);

/* 0 when the box lies inside the map rectangle of g at both ends (so at
 * every point between), else -1 with the reason in why. */
int imoabc_moving_box_check(const imoabc_moving_box_t *b, const imoabc_grid_t *g, char *why,
                            size_t len);

/* Seconds after the start at which the box stands still for good:
 * t0 + |(x1, y1) - (x0, y0)| / speed. */
double imoabc_moving_box_end_s(const imoabc_moving_box_t *b);

/* The box's centre at t seconds after the start, map units. */
void imoabc_moving_box_at(const imoabc_moving_box_t *b, double t, double *x, double *y);

/* The cells of g that a W x H box centred on (x, y) covers with a positive
 * area (a box edge on a cell edge does not take the cell beyond it, as
 * imoabc_grid_add_rect), clipped to the grid: empty when none. Only the
 * grid's geometry is read. */
void imoabc_moving_box_cells(const imoabc_moving_box_t *b, double x, double y,
                             const imoabc_grid_t *g, imoabc_cell_span_t *s);

#endif /* IMOABC_APPS_MOVING_OBSTACLE_H */
