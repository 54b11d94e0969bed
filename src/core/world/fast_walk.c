/*
 * fast_walk.c - the exact cell walk's answer for a diagonal segment,
 * without its branch per cell.
 *
 * The cell walk (path.c) branches on which grid line comes next, a coin
 * toss on a diagonal segment that costs a mispredicted branch every other
 * cell; in the planner's local search that branch was most of the walk's
 * time. For a diagonal segment on a grid whose margin is the touch
 * tolerance (a point robot, or a robot radius of whole cells) this walk
 * takes the same steps with no such branch: it follows the difference of
 * the next column and row crossing times in 2^-40 fixed point, where
 * choosing the next line is a sign and a mask. Away from close calls it
 * gives the cell walk's answer, bit for bit:
 *   - every choice it makes is decided by far more than the rounding of
 *     either walk, so it visits the cell walk's cells, and sums their costs
 *     in the same order;
 *   - every visited cell is crossed by more than the tolerance, so the cell
 *     walk charges it too;
 *   - a straight segment comes within the margin of a cell it does not
 *     cross only at one of its ends, or near a grid corner whose two lines
 *     it crosses at nearly the same time: crossing times t and u put the
 *     corner |t - u| |dx dy| / len >= |t - u| / (tdx + tdy) from the line
 *     (grid units, tdx = 1 / |dx|). So with both ends clear of the grid
 *     lines and no two crossings close, the cell walk's touch test fails
 *     exactly where a visited cell is blocked. An end exactly on a grid
 *     line or corner (a map's start and goal often are) counts as a
 *     crossing of that line at t = 0 or 1, and touches the cells on both
 *     sides of it.
 * Anything else (an end near a line, two crossings within gap_t, a segment
 * spanning under 1 / FAST_MAX_TD of a cell on an axis, a larger margin) is
 * declined, and the cell walk answers. tests/test_fast_walk.c compares the
 * two on segments of every kind.
 */
#include "core/world/fast_walk.h"

#include <math.h>

#include "core/internal.h"

#define FAST_ONE 1099511627776.0 /* 2^40: fixed-point unit of t in [0, 1] */
/* Crossing-time steps up to 64 keep every fixed-point time below 2^47. */
#define FAST_MAX_TD 64.0
#define FAST_NEVER ((int64_t)1 << 50) /* the next crossing of an axis with no steps */

/* 1 when an end's offset f in its cell (on one axis) lies exactly on a
 * grid line or at least d from both. */
static int32_t axis_ok(double f, double d)
{
    return f == 0.0 || (f >= d && f <= 1.0 - d);
}

/* A segment set up for the walk: its first cell, steps and crossing times
 * (t in units of 2^-40). */
typedef struct {
    int32_t cell, sx, row, nx, ny;
    int64_t tx0, ty0, dtx, dty, gap;
} fast_seg_t;

enum { FAST_DECLINE, FAST_DECIDED, FAST_WALK };

/* Set segment (ax, ay)-(bx, by) up in *f: FAST_WALK; FAST_DECIDED when an
 * end on a grid line already collides (*out says so); FAST_DECLINE when
 * the cell walk must answer. */
static int32_t set_up(const imoabc_grid_t *g, double ax, double ay, double bx, double by,
                      fast_seg_t *f, imoabc_trace_t *out)
{
    const double dx = bx - ax, dy = by - ay, adx = fabs(dx), ady = fabs(dy);
    /* Truncation serves as floor where it matters: an end below 0 gives
     * an offset below 0, or a cell outside the map, and is declined. */
    const int32_t ix = (int32_t)ax, iy = (int32_t)ay, jx = (int32_t)bx, jy = (int32_t)by;
    int32_t cx, cy, ex, ey;
    double fax, fay, fbx, fby, r, tdx, tdy;

    /* Axis-parallel or nearly (edge rules, fixed-point range), a robot
     * margin beyond the tolerance (the touch test looks past the visited
     * cells), or one column (no diagonal steps; the step count in walk()
     * needs a column step and a row step that differ). */
    if (!(adx * FAST_MAX_TD >= 1.0 && ady * FAST_MAX_TD >= 1.0) ||
        g->margin > IMOABC_TOUCH_EPS || g->width < 2) {
        return FAST_DECLINE;
    }
    fax = ax - (double)ix;
    fay = ay - (double)iy;
    fbx = bx - (double)jx;
    fby = by - (double)jy;
    if (!axis_ok(fax, 2.0 * g->margin) || !axis_ok(fay, 2.0 * g->margin) ||
        !axis_ok(fbx, 2.0 * g->margin) || !axis_ok(fby, 2.0 * g->margin)) {
        return FAST_DECLINE;
    }
    f->sx = dx > 0.0 ? 1 : -1;
    f->row = (dy > 0.0 ? 1 : -1) * g->width;
    /* A start on a line enters the cell in the direction of travel, an end
     * on a line lies in the cell it is reached from (path.c's start_index
     * and end_index). */
    cx = ix - (fax == 0.0 && dx < 0.0);
    cy = iy - (fay == 0.0 && dy < 0.0);
    ex = jx - (fbx == 0.0 && dx > 0.0);
    ey = jy - (fby == 0.0 && dy > 0.0);
    /* imoabc_grid_holds lets an end lie a rounding slack outside the map,
     * which far from the origin is a fair part of a cell (the cell walk
     * clamps such ends to the edge cells): only ends on the map proper. */
    if ((uint32_t)cx >= (uint32_t)g->width || (uint32_t)cy >= (uint32_t)g->height ||
        (uint32_t)ex >= (uint32_t)g->width || (uint32_t)ey >= (uint32_t)g->height) {
        return FAST_DECLINE;
    }
    /* An end on a grid line touches the cells on both sides of it (four
     * at a corner), which the cell walk's first or last cell test checks. */
    if (((fax == 0.0 || fay == 0.0) && !imoabc_touch_free(g, ax, ay)) ||
        ((fbx == 0.0 || fby == 0.0) && !imoabc_touch_free(g, bx, by))) {
        out->collides = 1;
        return FAST_DECIDED;
    }
    f->nx = (ex - cx) * f->sx;
    f->ny = (ey - cy) * (dy > 0.0 ? 1 : -1);
    f->nx = f->nx > 0 ? f->nx : 0;
    f->ny = f->ny > 0 ? f->ny : 0;
    f->cell = cy * g->width + cx;
    /* The set-up may round differently from the cell walk's (one division
     * for both steps): the gap below is far wider than that. */
    r = 1.0 / (adx * ady);
    tdx = ady * r;
    tdy = adx * r;
    /* Close calls: a corner within 4 margins of the segment, or a cell
     * crossed for under 4 margin / len (len exceeds |dx| and |dy|, so that
     * is less). In fixed point the bound adds a unit per conversion and per
     * step, and the set-up's rounding, which is far below a unit. */
    f->gap = (int64_t)(4.0 * g->margin * (tdx + tdy) * FAST_ONE) + 4 * (int64_t)(f->nx + f->ny) +
             16;
    f->dtx = (int64_t)(tdx * FAST_ONE);
    f->dty = (int64_t)(tdy * FAST_ONE);
    f->tx0 = f->nx > 0 ? (int64_t)(((double)cx + (double)(dx > 0.0) - ax) * (double)f->sx * tdx *
                                   FAST_ONE)
                       : FAST_NEVER;
    f->ty0 = f->ny > 0 ? (int64_t)(((double)cy + (double)(dy > 0.0) - ay) *
                                   (dy > 0.0 ? 1.0 : -1.0) * tdy * FAST_ONE)
                       : FAST_NEVER;
    return FAST_WALK;
}

/* Walk set-up segment f into *out: 1, or 0 on a close call. */
static int32_t walk(const imoabc_grid_t *g, const fast_seg_t *f, imoabc_trace_t *out)
{
    const uint16_t *near = g->near;
    const float *cost = g->cost;
    const int32_t n = f->nx + f->ny, first = f->cell, row = f->row, dcell = f->sx - f->row;
    const int64_t gap = f->gap, dty = f->dty, dboth = f->dtx + f->dty;
    const uint64_t gap2 = 2u * (uint64_t)gap;
    /* The ends count as crossings at t = 0 and t = 1. */
    uint64_t close = n > 0 && (f->tx0 < gap || f->ty0 < gap);
    /* d = (next column crossing) - (next row crossing): a column step adds
     * dtx to it, a row step takes dty off. */
    int64_t d = f->tx0 - f->ty0, last;
    int32_t cell = first, k, kx;
    double sum = 0.0;

    for (k = 0; k < n; ++k) {
        /* mx is all ones when the column's line comes first (a tie goes to
         * the row, as in the cell walk, and is a close call anyway). */
        int64_t mx = -(int64_t)(d < 0);
        /* After a close call the steps may be wrong, and may even leave
         * the map: stop before reading the cell. */
        if (close != 0u || (near[cell] & IMOABC_NEAR_SELF)) {
            break; /* blocked: the answer, if the steps so far were right */
        }
        sum += (double)cost[cell];
        close |= (uint64_t)(d + gap) < gap2; /* |d| < gap */
        cell += row + (dcell & (int32_t)mx);
        d += (dboth & mx) - dty;
    }
    if (close) {
        return 0;
    }
    if (k < n) {
        /* Stopped at a blocked cell: column steps so far, from
         * cell - first = kx sx + (k - kx) row; the answer stands if neither
         * axis took more steps than it has. */
        kx = (int32_t)(((int64_t)cell - first - (int64_t)k * row) / dcell);
        if (kx > f->nx || k - kx > f->ny) {
            return 0;
        }
        out->collides = 1;
        return 1;
    }
    /* All steps taken: they were the cell walk's when the walk ends in its
     * last cell (with sx != row, one count of column steps gets there). */
    if (cell != first + f->nx * f->sx + f->ny * row) {
        return 0;
    }
    if (near[cell] & IMOABC_NEAR_SELF) {
        out->collides = 1;
        return 1;
    }
    /* The last crossing (the later of the last column and row ones) must
     * lie a gap before the end, as the first one after the start. */
    last = f->nx > 0 ? f->tx0 + (int64_t)(f->nx - 1) * f->dtx : 0;
    if (f->ny > 0 && f->ty0 + (int64_t)(f->ny - 1) * dty > last) {
        last = f->ty0 + (int64_t)(f->ny - 1) * dty;
    }
    if (n > 0 && (int64_t)FAST_ONE - last < gap) {
        return 0;
    }
    out->cost = sum + (double)cost[cell];
    out->cells = n + 1;
    out->first_cell = first;
    out->last_cell = cell;
    out->first_cost = (double)cost[first];
    return 1;
}

int32_t imoabc_fast_walk(const imoabc_grid_t *g, double ax, double ay, double bx, double by,
                         imoabc_trace_t *out)
{
    fast_seg_t f;

    switch (set_up(g, ax, ay, bx, by, &f, out)) {
    case FAST_DECIDED:
        return 1;
    case FAST_WALK:
        return walk(g, &f, out);
    default:
        return 0;
    }
}
