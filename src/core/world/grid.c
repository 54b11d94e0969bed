/*
 * grid.c - the grid's memory, occupancy rasterization and the queries of
 * cells and points every planner makes (paper 2.2, SPEC "World and grid").
 * What imoabc_grid_finalize derives is in finalize.c.
 */
#include "imoabc/grid.h"

#include <float.h>
#include <math.h>
#include <stdint.h>

#include "core/internal.h"

/* ---- memory layout ------------------------------------------------------ */

/* Bytes of the per-line work arrays of the distance transform for a grid
 * whose longer edge is n cells: the intersections' numerators (int64
 * n + 1), their denominators and the row's values (int64 n each), the
 * parabolas (int32 n); see edt_lines in finalize.c. */
static size_t line_bytes(int32_t n)
{
    return (size_t)(n + 1) * sizeof(int64_t) + 2u * (size_t)n * sizeof(int64_t) +
           (size_t)n * sizeof(int32_t);
}

int32_t imoabc_grid_dims_ok(int32_t width, int32_t height)
{
    if (width < 1 || height < 1) {
        return 0;
    }
    if (width > IMOABC_MAX_GRID_DIM || height > IMOABC_MAX_GRID_DIM) {
        return 0;
    }
    return (long)width * (long)height <= IMOABC_MAX_CELLS;
}

/* Take the layers of a width x height grid from a: three float layers,
 * the distance transform's line work (lines), the components, the blocked
 * bytes and the neighbour masks. */
static void grid_carve(imoabc_grid_t *g, int32_t width, int32_t height, imoabc_arena_t *a)
{
    size_t n = (size_t)width * (size_t)height;
    int32_t longest = width > height ? width : height;

    g->occupancy = imoabc_arena_take(a, n, sizeof(float), IMOABC_ALIGN);
    g->cost = imoabc_arena_take(a, n, sizeof(float), IMOABC_ALIGN);
    g->clearance = imoabc_arena_take(a, n, sizeof(float), IMOABC_ALIGN);
    g->lines = imoabc_arena_take(a, line_bytes(longest), 1u, IMOABC_ALIGN);
    g->component = imoabc_arena_take(a, n, sizeof(int32_t), IMOABC_ALIGN);
    g->blocked = imoabc_arena_take(a, n, sizeof(uint8_t), IMOABC_ALIGN);
    g->near = imoabc_arena_take(a, n, sizeof(uint16_t), IMOABC_ALIGN);
}

size_t imoabc_grid_size(int32_t width, int32_t height)
{
    imoabc_arena_t a;
    imoabc_grid_t g;

    if (!imoabc_grid_dims_ok(width, height)) {
        return 0;
    }
    imoabc_arena_init(&a, NULL, 0);
    grid_carve(&g, width, height, &a);
    return imoabc_arena_used(&a);
}

imoabc_status_t imoabc_grid_init(imoabc_grid_t *grid, int32_t width, int32_t height,
                                 double resolution, double origin_x, double origin_y,
                                 void *buf, size_t len)
{
    imoabc_arena_t a;

    if (grid == NULL || buf == NULL) {
        return IMOABC_ERR_INVAL;
    }
    /* Bounds that keep every length and area finite: a map of 4096 cells of
     * 1e9 units is 4e12 units wide, and squares of that stay far from
     * overflow. */
    if (!(resolution >= IMOABC_MIN_RESOLUTION && resolution <= IMOABC_MAX_RESOLUTION) ||
        !(fabs(origin_x) <= IMOABC_MAX_ORIGIN) || !(fabs(origin_y) <= IMOABC_MAX_ORIGIN) ||
        width < 1 || height < 1) {
        return IMOABC_ERR_INVAL;
    }
    if (!imoabc_grid_dims_ok(width, height)) {
        return IMOABC_ERR_CAPACITY;
    }
    imoabc_arena_init(&a, buf, len);
    grid_carve(grid, width, height, &a);
    if (imoabc_arena_failed(&a)) {
        return IMOABC_ERR_NOMEM;
    }
    grid->width = width;
    grid->height = height;
    grid->resolution = resolution;
    grid->inv_resolution = 1.0 / resolution;
    grid->origin_x = origin_x;
    grid->origin_y = origin_y;
    {
        /* origin + size carries one rounding, and so may a caller's own
         * sum or a file's decimal edge: a few ulps of slack each side. */
        double w = (double)width * resolution, h = (double)height * resolution;
        double sx = 4.0 * DBL_EPSILON * (fabs(origin_x) + w);
        double sy = 4.0 * DBL_EPSILON * (fabs(origin_y) + h);
        grid->x_lo = origin_x - sx;
        grid->x_hi = origin_x + w + sx;
        grid->y_lo = origin_y - sy;
        grid->y_hi = origin_y + h + sy;
    }
    grid->robot_radius = 0.0;
    grid->margin = IMOABC_TOUCH_EPS;
    imoabc_grid_clear(grid);
    return IMOABC_OK;
}

void imoabc_grid_clear(imoabc_grid_t *grid)
{
    size_t n = (size_t)grid->width * (size_t)grid->height;
    size_t i;

    /* One layer at a time: each loop is a plain fill the compiler turns
     * into memset or wide stores (interleaved, a 2000 x 2000 map took
     * 20 ms). */
    for (i = 0; i < n; ++i) {
        grid->occupancy[i] = 0.0f;
    }
    for (i = 0; i < n; ++i) {
        grid->blocked[i] = 0u;
    }
    for (i = 0; i < n; ++i) {
        grid->cost[i] = 0.0f;
    }
    for (i = 0; i < n; ++i) {
        grid->clearance[i] = IMOABC_CLEARANCE_NONE;
    }
    for (i = 0; i < n; ++i) {
        grid->component[i] = 0;
    }
    for (i = 0; i < n; ++i) {
        grid->near[i] = 0u;
    }
    grid->finalized = 0;
    grid->blocked_count = 0;
    grid->component_count = 0;
}

/* ---- rasterization ------------------------------------------------------ */

static void add_coverage(imoabc_grid_t *g, int32_t cx, int32_t cy, double fraction)
{
    size_t i = (size_t)cy * (size_t)g->width + (size_t)cx;
    double o = (double)g->occupancy[i] + fraction;

    if (fraction <= IMOABC_BLOCK_EPS) {
        return;
    }
    g->occupancy[i] = (float)(o > 1.0 ? 1.0 : o);
    g->blocked[i] = 1u;
    g->finalized = 0;
}

/* Cell index range [lo, hi] overlapped by the open interval (a, b) in grid
 * units, clipped to [0, n - 1]. Returns 0 when empty. */
static int32_t cell_span(double a, double b, int32_t n, int32_t *lo, int32_t *hi)
{
    double fa = floor(a);
    double cb = ceil(b) - 1.0;

    if (b <= 0.0 || a >= (double)n || !(b > a)) {
        return 0;
    }
    *lo = fa < 0.0 ? 0 : (int32_t)fa;
    *hi = cb > (double)(n - 1) ? n - 1 : (int32_t)cb;
    return *lo <= *hi;
}

imoabc_status_t imoabc_grid_add_rect(imoabc_grid_t *grid, double x0, double y0, double x1,
                                     double y1)
{
    double gx0, gx1, gy0, gy1;
    int32_t cx0, cx1, cy0, cy1, cx, cy;

    if (grid == NULL || !isfinite(x0) || !isfinite(y0) || !isfinite(x1) || !isfinite(y1)) {
        return IMOABC_ERR_INVAL;
    }
    gx0 = (fmin(x0, x1) - grid->origin_x) / grid->resolution;
    gx1 = (fmax(x0, x1) - grid->origin_x) / grid->resolution;
    gy0 = (fmin(y0, y1) - grid->origin_y) / grid->resolution;
    gy1 = (fmax(y0, y1) - grid->origin_y) / grid->resolution;
    if (!cell_span(gx0, gx1, grid->width, &cx0, &cx1) ||
        !cell_span(gy0, gy1, grid->height, &cy0, &cy1)) {
        return IMOABC_OK; /* zero area or entirely outside: covers nothing */
    }
    for (cy = cy0; cy <= cy1; ++cy) {
        double oy = fmin(gy1, (double)cy + 1.0) - fmax(gy0, (double)cy);
        for (cx = cx0; cx <= cx1; ++cx) {
            double ox = fmin(gx1, (double)cx + 1.0) - fmax(gx0, (double)cx);
            add_coverage(grid, cx, cy, ox * oy);
        }
    }
    return IMOABC_OK;
}

/* Largest polygon after clipping against the four cell edges (each clip
 * of a convex polygon adds at most one vertex), plus one: clip_half stops
 * short of writing two vertices past its end, and a full polygon must not
 * stop it. */
#define CLIP_CAP (IMOABC_MAX_POLY_VERTICES + 5)

/* Clip polygon (in, n) against the half-plane s * (coordinate axis) <= s * c
 * (axis 0 = x, 1 = y; s = +1 keeps the side below c, -1 the side above).
 * Sutherland-Hodgman; returns the new vertex count. */
static int32_t clip_half(const imoabc_point_t *in, int32_t n, int32_t axis, double c, double s,
                         imoabc_point_t *out)
{
    int32_t i;
    int32_t m = 0;

    for (i = 0; i < n && m < CLIP_CAP - 1; ++i) {
        imoabc_point_t p = in[i];
        imoabc_point_t q = in[(i + 1) % n];
        double pv = s * ((axis == 0 ? p.x : p.y) - c);
        double qv = s * ((axis == 0 ? q.x : q.y) - c);
        if (pv <= 0.0) {
            out[m++] = p;
        }
        if ((pv < 0.0 && qv > 0.0) || (pv > 0.0 && qv < 0.0)) {
            double t = pv / (pv - qv);
            out[m].x = p.x + t * (q.x - p.x);
            out[m].y = p.y + t * (q.y - p.y);
            ++m;
        }
    }
    return m;
}

static double shoelace(const imoabc_point_t *p, int32_t n)
{
    double a = 0.0;
    int32_t i;

    for (i = 0; i < n; ++i) {
        const imoabc_point_t *q = &p[(i + 1) % n];
        a += p[i].x * q->y - q->x * p[i].y;
    }
    return 0.5 * a;
}

/* Convex and simple: every turn has the same sign and the edge directions
 * wind exactly once (a pentagram turns one way but winds twice). */
static int32_t is_convex(const imoabc_point_t *v, int32_t n)
{
    int32_t i;
    int32_t sign = 0;
    double winding = 0.0;

    for (i = 0; i < n; ++i) {
        const imoabc_point_t *a = &v[i];
        const imoabc_point_t *b = &v[(i + 1) % n];
        const imoabc_point_t *c = &v[(i + 2) % n];
        double e1x = b->x - a->x, e1y = b->y - a->y;
        double e2x = c->x - b->x, e2y = c->y - b->y;
        double cross = e1x * e2y - e1y * e2x;
        if ((e1x == 0.0 && e1y == 0.0) || (e2x == 0.0 && e2y == 0.0)) {
            return 0; /* repeated vertex */
        }
        if (cross > 0.0) {
            if (sign < 0) {
                return 0;
            }
            sign = 1;
        } else if (cross < 0.0) {
            if (sign > 0) {
                return 0;
            }
            sign = -1;
        }
        winding += atan2(cross, e1x * e2x + e1y * e2y);
    }
    return sign != 0 && fabs(fabs(winding) - 2.0 * IMOABC_PI) < 1e-6;
}

imoabc_status_t imoabc_grid_add_polygon(imoabc_grid_t *grid, const imoabc_point_t *vertices,
                                        int32_t count)
{
    imoabc_point_t poly[IMOABC_MAX_POLY_VERTICES];
    imoabc_point_t a[CLIP_CAP], b[CLIP_CAP];
    double minx, maxx, miny, maxy;
    int32_t i, cx0, cx1, cy0, cy1, cx, cy;

    if (grid == NULL || vertices == NULL || count < 3) {
        return IMOABC_ERR_INVAL;
    }
    if (count > IMOABC_MAX_POLY_VERTICES) {
        return IMOABC_ERR_CAPACITY;
    }
    for (i = 0; i < count; ++i) {
        if (!isfinite(vertices[i].x) || !isfinite(vertices[i].y)) {
            return IMOABC_ERR_INVAL;
        }
        poly[i].x = (vertices[i].x - grid->origin_x) / grid->resolution;
        poly[i].y = (vertices[i].y - grid->origin_y) / grid->resolution;
    }
    if (!is_convex(poly, count) || fabs(shoelace(poly, count)) <= 0.0) {
        return IMOABC_ERR_INVAL;
    }
    minx = maxx = poly[0].x;
    miny = maxy = poly[0].y;
    for (i = 1; i < count; ++i) {
        minx = fmin(minx, poly[i].x);
        maxx = fmax(maxx, poly[i].x);
        miny = fmin(miny, poly[i].y);
        maxy = fmax(maxy, poly[i].y);
    }
    if (!cell_span(minx, maxx, grid->width, &cx0, &cx1) ||
        !cell_span(miny, maxy, grid->height, &cy0, &cy1)) {
        return IMOABC_OK;
    }
    for (cy = cy0; cy <= cy1; ++cy) {
        for (cx = cx0; cx <= cx1; ++cx) {
            int32_t n = clip_half(poly, count, 0, (double)cx, -1.0, a);
            n = clip_half(a, n, 0, (double)cx + 1.0, 1.0, b);
            n = clip_half(b, n, 1, (double)cy, -1.0, a);
            n = clip_half(a, n, 1, (double)cy + 1.0, 1.0, b);
            if (n >= 3) {
                add_coverage(grid, cx, cy, fabs(shoelace(b, n)));
            }
        }
    }
    return IMOABC_OK;
}

imoabc_status_t imoabc_grid_set_cell(imoabc_grid_t *grid, int32_t cx, int32_t cy,
                                     float occupancy, int32_t blocked)
{
    size_t i;

    if (grid == NULL || cx < 0 || cy < 0 || cx >= grid->width || cy >= grid->height ||
        !(occupancy >= 0.0f && occupancy <= 1.0f)) {
        return IMOABC_ERR_INVAL;
    }
    i = (size_t)cy * (size_t)grid->width + (size_t)cx;
    grid->occupancy[i] = occupancy;
    grid->blocked[i] = blocked ? 1u : 0u;
    grid->finalized = 0;
    return IMOABC_OK;
}

/* ---- queries ------------------------------------------------------------ */

#define MAX2(a, b) ((a) > (b) ? (a) : (b))

static int32_t cell_blocked(const imoabc_grid_t *g, int32_t cx, int32_t cy)
{
    if (cx < 0 || cy < 0 || cx >= g->width || cy >= g->height) {
        /* Beyond the map's edge: a wall for a robot of some size, whose
         * body must stay on the map, not for a point (the paper's robot). */
        return g->robot_radius > 0.0;
    }
    return g->blocked[(size_t)cy * (size_t)g->width + (size_t)cx] != 0;
}

int32_t imoabc_touch_free(const imoabc_grid_t *g, double gx, double gy)
{
    /* The disc of radius margin around the point, the rule the segment walk
     * applies to a segment's ends (sides by distance, corners by distance
     * to the corner): a point is free exactly when a segment ending there
     * may end there. */
    const double e = g->margin;
    int32_t x0, x1, y0, y1, x, y;
    /* gx, gy > -1 (the caller's map test; below 0 by rounding only):
     * truncation is floor clamped to the map. */
    int32_t cx = (int32_t)gx, cy = (int32_t)gy;

    cx = cx >= g->width ? g->width - 1 : cx;
    cy = cy >= g->height ? g->height - 1 : cy;
    if (g->near[(size_t)cy * (size_t)g->width + (size_t)cx] == 0u) {
        /* Neither the cell nor a neighbour is blocked, and the margin (under
         * a cell) reaches no farther: free, without four floor calls. */
        return 1;
    }
    x0 = (int32_t)floor(gx - e);
    x1 = (int32_t)floor(gx + e);
    y0 = (int32_t)floor(gy - e);
    y1 = (int32_t)floor(gy + e);
    for (y = y0; y <= y1; ++y) {
        for (x = x0; x <= x1; ++x) {
            /* Distance from the point to cell (x, y)'s closed square. */
            double dx = MAX2(MAX2((double)x - gx, gx - (double)(x + 1)), 0.0);
            double dy = MAX2(MAX2((double)y - gy, gy - (double)(y + 1)), 0.0);
            if (dx * dx + dy * dy < e * e && cell_blocked(g, x, y)) {
                return 0;
            }
        }
    }
    return 1;
}

int32_t imoabc_grid_cell_of(const imoabc_grid_t *grid, imoabc_point_t p, int32_t *cx,
                            int32_t *cy)
{
    double gx = (p.x - grid->origin_x) * grid->inv_resolution;
    double gy = (p.y - grid->origin_y) * grid->inv_resolution;
    int32_t ix, iy;

    if (!imoabc_grid_holds(grid, p.x, p.y)) {
        return -1;
    }
    /* Inside, gx and gy lie within rounding of [0, width] x [0, height]. */
    ix = (int32_t)floor(gx);
    iy = (int32_t)floor(gy);
    ix = ix < 0 ? 0 : ix;
    iy = iy < 0 ? 0 : iy;
    *cx = ix >= grid->width ? grid->width - 1 : ix;
    *cy = iy >= grid->height ? grid->height - 1 : iy;
    return 0;
}

int32_t imoabc_grid_point_free(const imoabc_grid_t *grid, imoabc_point_t p)
{
    double gx = (p.x - grid->origin_x) * grid->inv_resolution;
    double gy = (p.y - grid->origin_y) * grid->inv_resolution;

    if (!imoabc_grid_holds(grid, p.x, p.y)) {
        return 0;
    }
    return imoabc_touch_free(grid, gx, gy);
}

uint8_t imoabc_grid_point_kind(const imoabc_grid_t *grid, imoabc_point_t p)
{
    double gx = (p.x - grid->origin_x) * grid->inv_resolution;
    double gy = (p.y - grid->origin_y) * grid->inv_resolution;
    int32_t x, y;

    if (imoabc_grid_point_free(grid, p)) {
        return IMOABC_CELL_FREE;
    }
    if (imoabc_grid_cell_of(grid, p, &x, &y) != 0) {
        return IMOABC_CELL_OBSTACLE; /* off the map */
    }
    /* The cells whose closure holds p, as the point robot's touch test. */
    for (y = (int32_t)floor(gy - IMOABC_TOUCH_EPS); y <= (int32_t)floor(gy + IMOABC_TOUCH_EPS);
         ++y) {
        for (x = (int32_t)floor(gx - IMOABC_TOUCH_EPS);
             x <= (int32_t)floor(gx + IMOABC_TOUCH_EPS); ++x) {
            if (x >= 0 && y >= 0 && x < grid->width && y < grid->height &&
                grid->blocked[(size_t)y * (size_t)grid->width + (size_t)x] ==
                    IMOABC_CELL_OBSTACLE) {
                return IMOABC_CELL_OBSTACLE;
            }
        }
    }
    return IMOABC_CELL_ROBOT;
}

double imoabc_grid_edge_distance(const imoabc_grid_t *grid, imoabc_point_t p)
{
    double dx = p.x - grid->origin_x, dy = p.y - grid->origin_y;
    double w = imoabc_grid_world_width(grid), h = imoabc_grid_world_height(grid);
    double d = dx < w - dx ? dx : w - dx;

    d = dy < d ? dy : d;
    return h - dy < d ? h - dy : d;
}

double imoabc_grid_clearance_at(const imoabc_grid_t *grid, imoabc_point_t p)
{
    int32_t cx, cy;
    size_t i;

    if (imoabc_grid_cell_of(grid, p, &cx, &cy) != 0) {
        return 0.0;
    }
    i = (size_t)cy * (size_t)grid->width + (size_t)cx;
    return grid->blocked[i] ? 0.0 : (double)grid->clearance[i];
}

double imoabc_grid_world_width(const imoabc_grid_t *grid)
{
    return (double)grid->width * grid->resolution;
}

double imoabc_grid_world_height(const imoabc_grid_t *grid)
{
    return (double)grid->height * grid->resolution;
}

int32_t imoabc_grid_connected(const imoabc_grid_t *grid, imoabc_point_t a, imoabc_point_t b)
{
    int32_t ax, ay, bx, by, ca, cb;

    if (grid == NULL || !grid->finalized || imoabc_grid_cell_of(grid, a, &ax, &ay) != 0 ||
        imoabc_grid_cell_of(grid, b, &bx, &by) != 0) {
        return 0;
    }
    ca = grid->component[ay * grid->width + ax];
    cb = grid->component[by * grid->width + bx];
    return ca > 0 && ca == cb;
}

/* Parameter interval [lo, hi] of the points m + s * n inside the map. */
void imoabc_grid_line_span(const imoabc_grid_t *g, imoabc_point_t m, imoabc_point_t n, double *lo,
                           double *hi)
{
    double x0 = g->origin_x, y0 = g->origin_y;
    double a = -HUGE_VAL, b = HUGE_VAL;

    if (fabs(n.x) > 1e-12) {
        double s0 = (x0 - m.x) / n.x, s1 = (x0 + imoabc_grid_world_width(g) - m.x) / n.x;
        a = fmax(a, fmin(s0, s1));
        b = fmin(b, fmax(s0, s1));
    }
    if (fabs(n.y) > 1e-12) {
        double s0 = (y0 - m.y) / n.y, s1 = (y0 + imoabc_grid_world_height(g) - m.y) / n.y;
        a = fmax(a, fmin(s0, s1));
        b = fmin(b, fmax(s0, s1));
    }
    *lo = a;
    *hi = b;
}
