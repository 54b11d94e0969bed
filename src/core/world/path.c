/*
 * path.c - exact grid traversal of segments and the two objectives
 * (paper 2.4-2.5, SPEC "Paths and objectives").
 *
 * A segment is walked cell by cell (Amanatides & Woo 1987). In each visited
 * cell we know the sub-segment inside it, which gives three things at once:
 *   - whether the cell is blocked (collision);
 *   - whether the sub-segment comes within the grid's margin of an edge or
 *     a corner, in which case the neighbour across that edge or corner is
 *     touched too and must be free (conservative collision). The margin is
 *     IMOABC_TOUCH_EPS for a point robot, or the fraction of a cell of the
 *     robot's radius that configuration-space cells do not cover;
 *   - whether the segment crosses the cell's interior (sub-length > eps), in
 *     which case the cell's cost is charged; an axis-parallel segment lying
 *     along a grid line is charged the worse of the two cells it separates.
 * A diagonal segment usually goes through the fast walk (fast_walk.c),
 * which gives this walk's answer without its branch per cell, or declines.
 * Costs are quantised to multiples of 2^-20 by imoabc_grid_finalize, so
 * these double sums are exact: a path's safety does not depend on the order
 * of its additions, and equal paths have bit-equal objectives.
 */
#include "imoabc/path.h"

#include <float.h>
#include <math.h>
#include <string.h>

#include "core/world/fast_walk.h"
#include "core/internal.h"

#define MIN2(a, b) ((a) < (b) ? (a) : (b))
#define MAX2(a, b) ((a) > (b) ? (a) : (b))

/* Squared distance from point (px, py) to segment (x0, y0)-(x1, y1). */
static double point_seg_dist2(double px, double py, double x0, double y0, double x1,
                              double y1)
{
    double dx = x1 - x0, dy = y1 - y0;
    double l2 = dx * dx + dy * dy;
    double t = l2 > 0.0 ? ((px - x0) * dx + (py - y0) * dy) / l2 : 0.0;
    double qx, qy;

    t = t < 0.0 ? 0.0 : (t > 1.0 ? 1.0 : t);
    qx = x0 + t * dx - px;
    qy = y0 + t * dy - py;
    return qx * qx + qy * qy;
}

/* Index of the first cell a coordinate v in [0, n] enters when moving in
 * direction s, clamped to [0, n - 1]. On a cell edge the direction decides
 * the side. Truncation serves as floor here because v > -1 (the callers'
 * map test lets v fall below 0 by rounding only, and both then give the
 * clamped 0); it avoids a libm call on the hottest path of the library. */
static int32_t start_index(double v, int32_t s, int32_t n)
{
    int32_t k = (int32_t)v;

    /* On an edge, moving down: the cell below. Arithmetic, not a branch:
     * the direction is a coin toss per segment. */
    k -= (s < 0) & ((double)k == v);
    return k < 0 ? 0 : (k > n - 1 ? n - 1 : k);
}

/* Index of the last cell a coordinate ending at v occupies. */
static int32_t end_index(double v, int32_t s, int32_t n)
{
    int32_t k = (int32_t)v;

    k -= (s > 0) & ((double)k == v); /* arriving at an edge from below: the cell below */
    return k < 0 ? 0 : (k > n - 1 ? n - 1 : k);
}

typedef struct {
    double ax, ay, dx, dy, len;
} seg_t;


/* Conservative touch test of the sub-segment t in [t0, t1] inside cell
 * (cx, cy): the cell itself, and each neighbour across an edge or corner
 * the sub-segment comes within e (the margin) of. Only needed for cells
 * next to an obstacle (grid->near). Returns 1 when something is blocked. */
static int32_t touches_blocked(const seg_t *s, int32_t cx, int32_t cy, double t0, double t1,
                               uint32_t m, double e)
{
    double x0, x1, y0, y1;
    int32_t nl, nr, nb, nt;

    if (m & IMOABC_NEAR_SELF) {
        return 1;
    }
    x0 = s->ax + t0 * s->dx - (double)cx;
    x1 = s->ax + t1 * s->dx - (double)cx;
    y0 = s->ay + t0 * s->dy - (double)cy;
    y1 = s->ay + t1 * s->dy - (double)cy;
    nl = MIN2(x0, x1) < e;
    nr = MAX2(x0, x1) > 1.0 - e;
    nb = MIN2(y0, y1) < e;
    nt = MAX2(y0, y1) > 1.0 - e;
    if ((nl && (m & IMOABC_NEAR_W)) || (nr && (m & IMOABC_NEAR_E)) ||
        (nb && (m & IMOABC_NEAR_S)) || (nt && (m & IMOABC_NEAR_N))) {
        return 1;
    }
    /* Diagonal neighbours: only when the sub-segment passes near the corner. */
    return (nl && nb && (m & IMOABC_NEAR_SW) &&
            point_seg_dist2(0.0, 0.0, x0, y0, x1, y1) < e * e) ||
           (nr && nb && (m & IMOABC_NEAR_SE) &&
            point_seg_dist2(1.0, 0.0, x0, y0, x1, y1) < e * e) ||
           (nl && nt && (m & IMOABC_NEAR_NW) &&
            point_seg_dist2(0.0, 1.0, x0, y0, x1, y1) < e * e) ||
           (nr && nt && (m & IMOABC_NEAR_NE) &&
            point_seg_dist2(1.0, 1.0, x0, y0, x1, y1) < e * e);
}

/* Cost charged for the cell with index cell when the segment crosses its
 * interior. A segment lying along a cell edge (axis-parallel, within
 * IMOABC_TOUCH_EPS of a grid line) is charged the worse of the two cells
 * the edge separates; edge_d is the index offset of the other cell, 0 when
 * the segment is not on an edge, and then both reads are the cell itself:
 * no branch in the walk's hot loop. */
static double charge(const imoabc_grid_t *g, int32_t cell, int32_t edge_d)
{
    float c = g->cost[cell], o = g->cost[cell + edge_d];

    return (double)(o > c ? o : c);
}

/* Offset (in cell indices) of the cell across the grid line that an
 * axis-parallel segment at coordinate v runs along, or 0. lo/hi say whether
 * the neighbour below/above exists. */
static int32_t edge_offset(double v, int32_t cell_v, int32_t n, int32_t stride)
{
    const double e = IMOABC_TOUCH_EPS;
    double f = v - (double)cell_v;

    if (f < e && cell_v > 0) {
        return -stride;
    }
    if (f > 1.0 - e && cell_v + 1 < n) {
        return stride;
    }
    return 0;
}

/* One pass over the cells of segment a-b; cost only when want_cost. The
 * fast walk answers first where it can (allow_fast), with the same result
 * (src/core/world/fast_walk.c). */
static imoabc_status_t trace(const imoabc_grid_t *grid, imoabc_point_t a, imoabc_point_t b,
                             int32_t want_cost, int32_t allow_fast, imoabc_trace_t *out)
{
    seg_t s;
    double bx, by, tmx, tmy, tdx, tdy, t, inv, sum = 0.0;
    int32_t sx, sy, cx, cy, ex, ey, nx, ny, left, edge_d = 0, cell, row;
    int32_t cells = 0, first_cell = -1, last_cell = -1;
    const uint16_t *near;

    if (grid == NULL || out == NULL || !grid->finalized) {
        return IMOABC_ERR_INVAL;
    }
    out->collides = 0;
    out->cost = 0.0;
    out->cells = 0;
    out->first_cell = -1;
    out->last_cell = -1;
    out->first_cost = 0.0;
    near = grid->near;
    inv = grid->inv_resolution;
    s.ax = (a.x - grid->origin_x) * inv;
    s.ay = (a.y - grid->origin_y) * inv;
    bx = (b.x - grid->origin_x) * inv;
    by = (b.y - grid->origin_y) * inv;
    if (!imoabc_grid_holds(grid, a.x, a.y) || !imoabc_grid_holds(grid, b.x, b.y)) {
        /* NaN and infinities fail the inside test too; only then is it
         * worth telling bad input from a segment that leaves the map. */
        if (!isfinite(a.x) || !isfinite(a.y) || !isfinite(b.x) || !isfinite(b.y)) {
            return IMOABC_ERR_INVAL;
        }
        out->collides = 1;
        return IMOABC_OK;
    }
    if (allow_fast && imoabc_fast_walk(grid, s.ax, s.ay, bx, by, out)) {
        return IMOABC_OK;
    }
    s.dx = bx - s.ax;
    s.dy = by - s.ay;
    s.len = sqrt(s.dx * s.dx + s.dy * s.dy);
    if (s.len <= IMOABC_TOUCH_EPS) {
        /* Shorter than the tolerance: it touches what either end does (so
         * the answer does not depend on its direction). */
        out->collides = !imoabc_touch_free(grid, s.ax, s.ay) || !imoabc_touch_free(grid, bx, by);
        return IMOABC_OK;
    }
    /* Signs without branches: their outcome is a coin toss per segment. */
    sx = (s.dx > 0.0) - (s.dx < 0.0);
    sy = (s.dy > 0.0) - (s.dy < 0.0);
    cx = start_index(s.ax, sx, grid->width);
    cy = start_index(s.ay, sy, grid->height);
    ex = end_index(bx, sx, grid->width);
    ey = end_index(by, sy, grid->height);
    /* Steps left on each axis; a segment shorter than the edge it starts on
     * has none on that axis. */
    nx = (ex - cx) * sx;
    ny = (ey - cy) * sy;
    nx = nx > 0 ? nx : 0;
    ny = ny > 0 ? ny : 0;
    tdx = sx != 0 ? 1.0 / fabs(s.dx) : HUGE_VAL;
    tdy = sy != 0 ? 1.0 / fabs(s.dy) : HUGE_VAL;
    /* tmx / tmy: where the segment crosses into the next column / row, or
     * HUGE_VAL once that axis has no steps left. The step counts, not the
     * crossing times, decide when an axis is done, so rounding can never
     * walk past the end cell, and the last cell's t1 comes out as 1.
     * (cx + [sx > 0] - ax) * sx is the distance to the next column's edge
     * in the direction of travel, exactly (negation and * +-1 are exact). */
    tmx = nx == 0 ? HUGE_VAL
                  : ((double)cx + (double)(sx > 0) - s.ax) * (double)sx * tdx;
    tmy = ny == 0 ? HUGE_VAL
                  : ((double)cy + (double)(sy > 0) - s.ay) * (double)sy * tdy;
    if (sy == 0) {
        edge_d = edge_offset(s.ay, cy, grid->height, grid->width);
    } else if (sx == 0) {
        edge_d = edge_offset(s.ax, cx, grid->width, 1);
    }
    t = 0.0;
    cell = cy * grid->width + cx;
    row = sy * grid->width;
    /* The hot loop of the library: one iteration a cell, whose sub-segment
     * is t in [t, t1]. The sums live in locals, not in *out, so they stay
     * in registers; the first charged cell's cost is looked up after the
     * loop, which keeps a data-dependent branch out of it. */
    for (left = nx + ny; left >= 0; --left) {
        /* Two named minima compile to minsd; a nested macro became branches. */
        double tn = tmx < tmy ? tmx : tmy;
        double t1 = tn < 1.0 ? tn : 1.0;
        if (near[cell] != 0u && touches_blocked(&s, cx, cy, t, t1, near[cell], grid->margin)) {
            out->collides = 1;
            return IMOABC_OK;
        }
        /* Charge crossed interiors only: a cell merely touched at a corner
         * (sub-length within eps) costs nothing. */
        if (want_cost && (t1 - t) * s.len > IMOABC_TOUCH_EPS) {
            first_cell = cells == 0 ? cell : first_cell;
            last_cell = cell;
            sum += charge(grid, cell, edge_d);
            cells += 1;
        }
        if (left == 0) {
            break; /* the last cell: nothing to step to */
        }
        t = t1;
        if (tmx < tmy) {
            cx += sx;
            cell += sx;
            nx -= 1;
            tmx = nx > 0 ? tmx + tdx : HUGE_VAL;
        } else {
            cy += sy;
            cell += row;
            ny -= 1;
            tmy = ny > 0 ? tmy + tdy : HUGE_VAL;
        }
    }
    out->cost = sum;
    out->cells = cells;
    out->first_cell = first_cell;
    out->last_cell = last_cell;
    out->first_cost = cells > 0 ? charge(grid, first_cell, edge_d) : 0.0;
    return IMOABC_OK;
}

imoabc_status_t imoabc_segment_trace(const imoabc_grid_t *grid, imoabc_point_t a,
                                     imoabc_point_t b, imoabc_trace_t *out)
{
    return trace(grid, a, b, 1, 1, out);
}

imoabc_status_t imoabc_segment_trace_exact(const imoabc_grid_t *grid, imoabc_point_t a,
                                           imoabc_point_t b, imoabc_trace_t *out)
{
    return trace(grid, a, b, 1, 0, out);
}

/* Radius (grid units) of a disc around grid point (gx, gy), inside the
 * map, that no blocked cell (nor, for a robot of some size, the map's edge)
 * comes within the touch tolerance of. The
 * clearance is centre to centre: the point may sit half a cell diagonal
 * from its cell's centre, and the blocked cell reaches half a diagonal
 * towards it; keep_off is that diagonal plus the margin. */
static double free_radius(const imoabc_grid_t *g, double gx, double gy, double keep_off)
{
    /* gx, gy > -1 (inside the map, below 0 by rounding only): truncation
     * is floor clamped to the map. */
    int32_t cx = (int32_t)gx, cy = (int32_t)gy;
    double r;

    cx = cx >= g->width ? g->width - 1 : cx;
    cy = cy >= g->height ? g->height - 1 : cy;
    /* The clearance is a float: on a large map its rounding reaches 1e-4
     * of a cell, so the disc gives up a float's relative error of it. */
    r = (double)g->clearance[cy * g->width + cx] * (g->inv_resolution * (1.0 - FLT_EPSILON)) -
        keep_off;
    if (g->robot_radius > 0.0) {
        /* The map's edge is a wall for a robot of some size (grid.h): the
         * disc keeps the margin from it too. */
        double e = MIN2(MIN2(gx, gy), MIN2((double)g->width - gx, (double)g->height - gy));
        r = MIN2(r, e - g->margin);
    }
    return r;
}

/* Sphere-tracing steps before the exact walk takes over. */
#define FREE_MARCH_STEPS 32

int32_t imoabc_segment_free(const imoabc_grid_t *grid, imoabc_point_t a, imoabc_point_t b)
{
    imoabc_trace_t tr;
    double ax, ay, bx, by, len, ux = 0.0, uy = 0.0, keep_off, inv, done = 0.0;
    imoabc_point_t p = a;
    int32_t k;

    if (grid == NULL || !grid->finalized || !isfinite(a.x) || !isfinite(a.y) ||
        !isfinite(b.x) || !isfinite(b.y)) {
        return 0;
    }
    inv = grid->inv_resolution;
    ax = (a.x - grid->origin_x) * inv;
    ay = (a.y - grid->origin_y) * inv;
    bx = (b.x - grid->origin_x) * inv;
    by = (b.y - grid->origin_y) * inv;
    if (!imoabc_grid_holds(grid, a.x, a.y) || !imoabc_grid_holds(grid, b.x, b.y)) {
        return 0;
    }
    /* Far from obstacles a segment is proved free a disc at a time (the map
     * is convex, so a segment between two inside points stays inside); the
     * cell walk runs only over the part near an obstacle. In grid units,
     * along the unit direction (ux, uy): no division inside the march,
     * whose every step waits on the one before. */
    len = sqrt((bx - ax) * (bx - ax) + (by - ay) * (by - ay));
    if (len > 0.0) {
        ux = (bx - ax) / len;
        uy = (by - ay) / len;
    }
    keep_off = 1.41421356237309515 + grid->margin;
    for (k = 0; k < FREE_MARCH_STEPS; ++k) {
        double r = free_radius(grid, ax + ux * done, ay + uy * done, keep_off);
        if (r >= len - done) {
            return 1;
        }
        if (r < 2.0) {
            break;
        }
        done += r;
    }
    if (done > 0.0) {
        p.x = a.x + (b.x - a.x) * (done / len);
        p.y = a.y + (b.y - a.y) * (done / len);
    }
    if (trace(grid, p, b, 0, 1, &tr) != IMOABC_OK) {
        return 0;
    }
    return !tr.collides;
}

double imoabc_path_length(const imoabc_path_t *path)
{
    double sum = 0.0;
    int32_t i;

    for (i = 0; i + 1 < path->count; ++i) {
        double dx = path->pt[i + 1].x - path->pt[i].x;
        double dy = path->pt[i + 1].y - path->pt[i].y;
        sum += sqrt(dx * dx + dy * dy);
    }
    return sum;
}

imoabc_status_t imoabc_segcache_init(imoabc_segcache_t *cache, imoabc_seg_entry_t *entries,
                                     uint32_t count)
{
    uint32_t i;

    if (cache == NULL || entries == NULL || count == 0u || (count & (count - 1u)) != 0u) {
        return IMOABC_ERR_INVAL;
    }
    cache->entries = entries;
    cache->mask = count - 1u;
    cache->hits = 0;
    cache->misses = 0;
    for (i = 0; i < count; ++i) {
        entries[i].used = 0;
    }
    return IMOABC_OK;
}

static uint64_t bits_of(double v)
{
    uint64_t u;
    memcpy(&u, &v, sizeof u);
    return u;
}

/* The slot of segment a-b. The four products are independent, so they
 * overlap in the pipeline; their high halves mix every bit of each key. */
static imoabc_seg_entry_t *cache_slot(imoabc_segcache_t *c, imoabc_point_t a, imoabc_point_t b)
{
    uint64_t h = (bits_of(a.x) * 0x9E3779B97F4A7C15ull) ^ (bits_of(a.y) * 0xBF58476D1CE4E5B9ull) ^
                 (bits_of(b.x) * 0x94D049BB133111EBull) ^ (bits_of(b.y) * 0xD6E8FEB86659FD93ull);
    return &c->entries[(uint32_t)(h >> 40) & c->mask];
}

/* Trace one segment, through the cache when there is one. A collided
 * segment is stored too (used == 2, no summary): shortening and crossing
 * ask again about the same blocked shortcuts while their paths stay
 * unchanged, and each such miss walked the cells up to the obstacle. */
static imoabc_status_t trace_cached(const imoabc_grid_t *grid, imoabc_point_t a,
                                    imoabc_point_t b, imoabc_segcache_t *cache,
                                    imoabc_trace_t *tr)
{
    imoabc_seg_entry_t *e;
    imoabc_status_t st;

    if (cache == NULL) {
        return trace(grid, a, b, 1, 1, tr);
    }
    e = cache_slot(cache, a, b);
    if (e->used && e->ax == a.x && e->ay == a.y && e->bx == b.x && e->by == b.y) {
        cache->hits += 1;
        if (e->used == 2) {
            tr->collides = 1;
            return IMOABC_OK;
        }
        tr->collides = 0;
        tr->cost = e->cost;
        tr->first_cost = e->first_cost;
        tr->first_cell = e->first_cell;
        tr->last_cell = e->last_cell;
        tr->cells = e->cells;
        return IMOABC_OK;
    }
    cache->misses += 1;
    st = trace(grid, a, b, 1, 1, tr);
    if (st == IMOABC_OK) {
        e->ax = a.x;
        e->ay = a.y;
        e->bx = b.x;
        e->by = b.y;
        e->cost = tr->cost;
        e->first_cost = tr->first_cost;
        e->first_cell = tr->first_cell;
        e->last_cell = tr->last_cell;
        e->cells = tr->cells;
        e->used = tr->collides ? 2 : 1;
    }
    return st;
}

int32_t imoabc_segment_free_cached(const imoabc_grid_t *grid, imoabc_point_t a,
                                   imoabc_point_t b, imoabc_segcache_t *cache)
{
    imoabc_trace_t tr;

    if (cache == NULL) {
        return imoabc_segment_free(grid, a, b);
    }
    return trace_cached(grid, a, b, cache, &tr) == IMOABC_OK && !tr.collides;
}

static void summary_of(const imoabc_trace_t *tr, imoabc_seg_summary_t *out)
{
    out->cost = tr->cost;
    out->first_cost = tr->first_cost;
    out->first_cell = tr->first_cell;
    out->last_cell = tr->last_cell;
}

int32_t imoabc_segment_summary(const imoabc_grid_t *grid, imoabc_point_t a, imoabc_point_t b,
                               imoabc_segcache_t *cache, imoabc_seg_summary_t *out)
{
    imoabc_trace_t tr;

    if (out == NULL || trace_cached(grid, a, b, cache, &tr) != IMOABC_OK || tr.collides) {
        return 0;
    }
    summary_of(&tr, out);
    return 1;
}

/* The joint-cell rule, the one place it is applied: a segment adds its cost,
 * less its first cell's charge when that cell is the previous segment's last
 * (the cell holding a joint is crossed by both, and counts once). *last is
 * the last crossed cell so far, -1 before any. */
static void add_segment(double *safety, int32_t *last, const imoabc_seg_summary_t *s)
{
    *safety += s->cost;
    if (s->first_cell >= 0) {
        if (s->first_cell == *last) {
            *safety -= s->first_cost;
        }
        *last = s->last_cell;
    }
}

void imoabc_path_safety_add(double *safety, int32_t *last_cell, const imoabc_seg_summary_t *s)
{
    add_segment(safety, last_cell, s);
}

/* Evaluate path through the cache, writing each segment's summary to
 * sums[k] when sums is not NULL. */
static imoabc_status_t evaluate(const imoabc_grid_t *grid, imoabc_path_t *path,
                                imoabc_segcache_t *cache, imoabc_seg_summary_t *sums)
{
    double safety = 0.0;
    int32_t last_cell = -1;
    int32_t i;

    if (grid == NULL || path == NULL || path->count < 2 ||
        path->count > IMOABC_MAX_PATH_POINTS) {
        return IMOABC_ERR_INVAL;
    }
    for (i = 0; i + 1 < path->count; ++i) {
        imoabc_trace_t tr;
        imoabc_seg_summary_t s;
        imoabc_status_t st = trace_cached(grid, path->pt[i], path->pt[i + 1], cache, &tr);
        if (st != IMOABC_OK) {
            return st;
        }
        if (tr.collides) {
            return IMOABC_ERR_COLLISION;
        }
        summary_of(&tr, &s);
        add_segment(&safety, &last_cell, &s);
        if (sums != NULL) {
            sums[i] = s;
        }
    }
    path->obj.length = imoabc_path_length(path);
    path->obj.safety = safety;
    return IMOABC_OK;
}

imoabc_status_t imoabc_path_evaluate_cached(const imoabc_grid_t *grid, imoabc_path_t *path,
                                            imoabc_segcache_t *cache)
{
    return evaluate(grid, path, cache, NULL);
}

imoabc_status_t imoabc_path_evaluate_summed(const imoabc_grid_t *grid, imoabc_path_t *path,
                                            imoabc_segcache_t *cache,
                                            imoabc_seg_summary_t *sums)
{
    if (sums == NULL) {
        return IMOABC_ERR_INVAL;
    }
    return evaluate(grid, path, cache, sums);
}

void imoabc_path_objectives(imoabc_path_t *path, const imoabc_seg_summary_t *sums)
{
    double safety = 0.0;
    int32_t last_cell = -1;
    int32_t i;

    for (i = 0; i + 1 < path->count; ++i) {
        add_segment(&safety, &last_cell, &sums[i]);
    }
    path->obj.length = imoabc_path_length(path);
    path->obj.safety = safety;
}

imoabc_status_t imoabc_path_evaluate(const imoabc_grid_t *grid, imoabc_path_t *path)
{
    return imoabc_path_evaluate_cached(grid, path, NULL);
}

int32_t imoabc_dominates(const imoabc_objectives_t *a, const imoabc_objectives_t *b)
{
    return a->length <= b->length && a->safety <= b->safety &&
           (a->length < b->length || a->safety < b->safety);
}

void imoabc_path_copy(imoabc_path_t *dst, const imoabc_path_t *src)
{
    int32_t i;

    dst->count = src->count;
    for (i = 0; i < src->count; ++i) {
        dst->pt[i] = src->pt[i];
    }
    dst->obj = src->obj;
}
