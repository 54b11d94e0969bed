/*
 * grid.c - occupancy rasterization, inflation layers and the exact Euclidean
 * distance transform (paper 2.2, SPEC "World and grid").
 */
#include "imoabc/grid.h"

#include <float.h>
#include <math.h>
#include <stdint.h>

#include "core/internal.h"

/* ---- memory layout ------------------------------------------------------ */

/* Bytes of the per-line work arrays of the distance transform for a grid
 * whose longer edge is n cells: v (int32 n), z (double n + 1), f and d
 * (double n each). */
static size_t line_bytes(int32_t n)
{
    return (size_t)n * sizeof(int32_t) + (size_t)(n + 1) * sizeof(double) +
           2u * (size_t)n * sizeof(double);
}

static int32_t dims_ok(int32_t width, int32_t height)
{
    if (width < 1 || height < 1) {
        return 0;
    }
    if (width > IMOABC_MAX_GRID_DIM || height > IMOABC_MAX_GRID_DIM) {
        return 0;
    }
    return (long)width * (long)height <= IMOABC_MAX_CELLS;
}

size_t imoabc_grid_size(int32_t width, int32_t height)
{
    size_t n;
    int32_t longest;

    if (!dims_ok(width, height)) {
        return 0;
    }
    n = (size_t)width * (size_t)height;
    longest = width > height ? width : height;
    return IMOABC_ALIGN + 4u * n * sizeof(float) + n * sizeof(int32_t) + line_bytes(longest) +
           imoabc_align_size(n) + n * sizeof(uint16_t);
}

/* Line work arrays sit after the four float layers; see line_bytes. */
typedef struct {
    int32_t *v;
    double *z;
    double *f;
    double *d;
} edt_lines_t;

static edt_lines_t edt_lines(const imoabc_grid_t *g)
{
    edt_lines_t l;
    size_t n = (size_t)g->width * (size_t)g->height;
    int32_t longest = g->width > g->height ? g->width : g->height;
    unsigned char *p = (unsigned char *)(g->scratch + n);

    l.z = (double *)(void *)p;
    l.f = l.z + longest + 1;
    l.d = l.f + longest;
    l.v = (int32_t *)(void *)(l.d + longest);
    return l;
}

imoabc_status_t imoabc_grid_init(imoabc_grid_t *grid, int32_t width, int32_t height,
                                 double resolution, double origin_x, double origin_y,
                                 void *buf, size_t len)
{
    size_t n;
    size_t need;
    unsigned char *p;
    int32_t longest;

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
    if (!dims_ok(width, height)) {
        return IMOABC_ERR_CAPACITY;
    }
    need = imoabc_grid_size(width, height);
    if (len < need) {
        return IMOABC_ERR_NOMEM;
    }
    n = (size_t)width * (size_t)height;
    longest = width > height ? width : height;
    p = imoabc_align_ptr(buf);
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
    grid->occupancy = (float *)(void *)p;
    grid->cost = grid->occupancy + n;
    grid->clearance = grid->cost + n;
    grid->scratch = grid->clearance + n;
    p = (unsigned char *)(grid->scratch + n) + line_bytes(longest);
    grid->component = (int32_t *)(void *)p;
    grid->blocked = (uint8_t *)(grid->component + n);
    grid->near = (uint16_t *)(void *)(grid->blocked + imoabc_align_size(n));
    imoabc_grid_clear(grid);
    return IMOABC_OK;
}

void imoabc_grid_clear(imoabc_grid_t *grid)
{
    size_t n = (size_t)grid->width * (size_t)grid->height;
    size_t i;

    for (i = 0; i < n; ++i) {
        grid->occupancy[i] = 0.0f;
        grid->blocked[i] = 0u;
        grid->cost[i] = 0.0f;
        grid->clearance[i] = IMOABC_CLEARANCE_NONE;
        grid->component[i] = 0;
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

/* ---- inflation ---------------------------------------------------------- */

void imoabc_inflation_default(imoabc_inflation_t *inf)
{
    int32_t i;

    for (i = 0; i < IMOABC_MAX_INFLATION_LAYERS; ++i) {
        inf->layer_cost[i] = 0.0f;
    }
    inf->count = 3;
    inf->layer_cost[0] = 0.7f;
    inf->layer_cost[1] = 0.4f;
    inf->layer_cost[2] = 0.1f;
}

imoabc_status_t imoabc_inflation_from_radius(imoabc_inflation_t *inf, double radius,
                                             double decay, double peak,
                                             double resolution)
{
    double layers;
    int32_t i, n;

    if (inf == NULL || !isfinite(radius) || !isfinite(decay) || !isfinite(peak) ||
        !isfinite(resolution) || radius < 0.0 || decay < 0.0 || peak < 0.0 || peak > 1.0 ||
        !(resolution > 0.0)) {
        return IMOABC_ERR_INVAL;
    }
    layers = ceil(radius / resolution - 1e-9);
    if (layers > (double)IMOABC_MAX_INFLATION_LAYERS) {
        return IMOABC_ERR_CAPACITY;
    }
    n = (int32_t)layers;
    for (i = 0; i < IMOABC_MAX_INFLATION_LAYERS; ++i) {
        inf->layer_cost[i] = 0.0f;
    }
    for (i = 0; i < n; ++i) {
        inf->layer_cost[i] = (float)(peak * exp(-decay * (double)i * resolution));
    }
    inf->count = n;
    return IMOABC_OK;
}

/* Chebyshev distance (cells) to the nearest blocked cell, into dist, by the
 * two-pass chamfer with unit weights on all eight neighbours, which is
 * exact for the L-infinity metric. Values saturate at cap. */
/* The smaller of two distances, which are never NaN: a compare, where
 * fminf is a library call on the baseline x86-64 target. */
static float min_dist(float a, float b)
{
    return b < a ? b : a;
}

static void chebyshev(const imoabc_grid_t *g, float *dist, float cap)
{
    int32_t w = g->width, h = g->height, x, y;

    for (y = 0; y < h; ++y) {
        for (x = 0; x < w; ++x) {
            size_t i = (size_t)y * (size_t)w + (size_t)x;
            float d = g->blocked[i] ? 0.0f : cap;
            if (y > 0) {
                d = min_dist(d, dist[i - (size_t)w] + 1.0f);
                if (x > 0) {
                    d = min_dist(d, dist[i - (size_t)w - 1u] + 1.0f);
                }
                if (x + 1 < w) {
                    d = min_dist(d, dist[i - (size_t)w + 1u] + 1.0f);
                }
            }
            if (x > 0) {
                d = min_dist(d, dist[i - 1u] + 1.0f);
            }
            dist[i] = d;
        }
    }
    for (y = h - 1; y >= 0; --y) {
        for (x = w - 1; x >= 0; --x) {
            size_t i = (size_t)y * (size_t)w + (size_t)x;
            float d = dist[i];
            if (y + 1 < h) {
                d = min_dist(d, dist[i + (size_t)w] + 1.0f);
                if (x > 0) {
                    d = min_dist(d, dist[i + (size_t)w - 1u] + 1.0f);
                }
                if (x + 1 < w) {
                    d = min_dist(d, dist[i + (size_t)w + 1u] + 1.0f);
                }
            }
            if (x + 1 < w) {
                d = min_dist(d, dist[i + 1u] + 1.0f);
            }
            dist[i] = d;
        }
    }
}

/* Per cell, which of itself and its eight neighbours are blocked
 * (IMOABC_NEAR_* bits): traversal tests only the sides a segment gets near,
 * and skips a cell whose mask is 0 without looking further. */
static void near_masks(imoabc_grid_t *g)
{
    static const int32_t dx[9] = {0, -1, 1, 0, 0, -1, 1, -1, 1};
    static const int32_t dy[9] = {0, 0, 0, -1, 1, -1, -1, 1, 1};
    static const uint16_t bit[9] = {IMOABC_NEAR_SELF, IMOABC_NEAR_W,  IMOABC_NEAR_E,
                                    IMOABC_NEAR_S,    IMOABC_NEAR_N,  IMOABC_NEAR_SW,
                                    IMOABC_NEAR_SE,   IMOABC_NEAR_NW, IMOABC_NEAR_NE};
    /* For a robot of some size the outside of the map is a wall (the
     * robot's body must stay on the map); for a point it is not. */
    int32_t outside_blocks = g->robot_radius > 0.0;
    int32_t x, y, k;

    for (y = 0; y < g->height; ++y) {
        for (x = 0; x < g->width; ++x) {
            uint16_t m = 0u;
            for (k = 0; k < 9; ++k) {
                int32_t nx = x + dx[k], ny = y + dy[k];
                int32_t inside = nx >= 0 && ny >= 0 && nx < g->width && ny < g->height;
                if (inside ? g->blocked[ny * g->width + nx] != 0u : outside_blocks) {
                    m = (uint16_t)(m | bit[k]);
                }
            }
            g->near[y * g->width + x] = m;
        }
    }
}

/* ---- connectivity ------------------------------------------------------ */

/* The root of cell c's set: the smallest cell index in it. Path halving
 * keeps the chains short; each step at least halves the distance to the
 * root, and indices only decrease towards it, so the loop ends. */
static int32_t set_root(int32_t *parent, int32_t c)
{
    while (parent[c] != c) {
        parent[c] = parent[parent[c]];
        c = parent[c];
    }
    return c;
}

/* Join the sets of free cells a and b under the smaller root. */
static void set_join(int32_t *parent, int32_t a, int32_t b)
{
    int32_t ra = set_root(parent, a), rb = set_root(parent, b);

    if (ra < rb) {
        parent[rb] = ra;
    } else {
        parent[ra] = rb;
    }
}

/* Label the 4-connected components of free cells. A feasible segment
 * visits a chain of free cells that share edges, so two points in
 * different components can never be joined: this is the planner's fast
 * "no path exists" test. Two passes in memory order (union-find over the
 * left and lower neighbours, the sets in the scratch layer; then labels):
 * a breadth-first fill jumped between rows and missed the cache on large
 * maps. Components are numbered 1, 2, ... in the order of their first
 * cell, row by row, as a fill seeded row by row numbers them. */
static void label_components(imoabc_grid_t *g)
{
    int32_t *parent = (int32_t *)(void *)g->scratch;
    int32_t w = g->width, n = g->width * g->height, i, label = 0;

    for (i = 0; i < n; ++i) {
        parent[i] = i;
        if (g->blocked[i]) {
            continue;
        }
        if (i % w > 0 && !g->blocked[i - 1]) {
            set_join(parent, i, i - 1);
        }
        if (i >= w && !g->blocked[i - w]) {
            set_join(parent, i, i - w);
        }
    }
    for (i = 0; i < n; ++i) {
        int32_t r;
        if (g->blocked[i]) {
            g->component[i] = -1;
            continue;
        }
        /* The root is the set's first cell, so it is labelled first. */
        r = set_root(parent, i);
        g->component[i] = r == i ? ++label : g->component[r];
    }
    g->component_count = label;
}

/* ---- exact Euclidean distance transform ---------------------------------- */

#define EDT_INF 1e20

/* One-dimensional squared distance transform of f (n samples) into d
 * (Felzenszwalb & Huttenlocher 2012, "Distance Transforms of Sampled
 * Functions", lower envelope of parabolas). */
static void edt_1d(const double *f, int32_t n, double *d, int32_t *v, double *z)
{
    int32_t k = 0;
    int32_t q;

    v[0] = 0;
    z[0] = -EDT_INF;
    z[1] = EDT_INF;
    for (q = 1; q < n; ++q) {
        double s;
        int32_t guard;
        /* The envelope loses at most k parabolas here; k < n bounds it. */
        for (guard = 0; guard <= n; ++guard) {
            double vq = (double)v[k];
            s = ((f[q] + (double)q * (double)q) - (f[v[k]] + vq * vq)) /
                (2.0 * (double)q - 2.0 * vq);
            if (s > z[k] || k == 0) {
                break;
            }
            --k;
        }
        if (s <= z[k]) {
            /* k == 0 and the new parabola dominates everywhere. */
            v[0] = q;
            z[0] = -EDT_INF;
            z[1] = EDT_INF;
            continue;
        }
        ++k;
        v[k] = q;
        z[k] = s;
        z[k + 1] = EDT_INF;
    }
    k = 0;
    for (q = 0; q < n; ++q) {
        double dq;
        while (z[k + 1] < (double)q && k < n - 1) {
            ++k;
        }
        dq = (double)q - (double)v[k];
        d[q] = dq * dq + f[v[k]];
    }
}

static void distance_transform(imoabc_grid_t *g)
{
    edt_lines_t l = edt_lines(g);
    int32_t w = g->width, h = g->height, x, y;
    float *col = g->scratch;

    /* Columns: in a binary column the squared distance transform is the
     * square of the distance to the column's nearest blocked cell. A sweep
     * down and a sweep up over whole rows find it for every column at
     * once, in memory order; walking each column on its own touched a new
     * cache line per cell and took most of a large map's finalize. Exact
     * in float: whole cells, at most 4095, squares below 2^24; a column
     * with no blocked cell keeps EDT_INF (adding 1 to it changes nothing). */
    for (y = 0; y < h; ++y) {
        const uint8_t *b = g->blocked + (size_t)y * (size_t)w;
        float *c = col + (size_t)y * (size_t)w;
        for (x = 0; x < w; ++x) {
            c[x] = b[x] ? 0.0f : (y > 0 ? c[x - w] + 1.0f : (float)EDT_INF);
        }
    }
    for (y = h - 2; y >= 0; --y) {
        float *c = col + (size_t)y * (size_t)w;
        for (x = 0; x < w; ++x) {
            c[x] = min_dist(c[x], c[x + w] + 1.0f);
        }
    }
    for (x = 0; x < w * h; ++x) {
        col[x] = col[x] < (float)EDT_INF ? col[x] * col[x] : (float)EDT_INF;
    }
    /* Rows: the lower envelope of the columns' parabolas. */
    for (y = 0; y < h; ++y) {
        for (x = 0; x < w; ++x) {
            l.f[x] = (double)col[(size_t)y * (size_t)w + (size_t)x];
        }
        edt_1d(l.f, w, l.d, l.v, l.z);
        for (x = 0; x < w; ++x) {
            g->clearance[(size_t)y * (size_t)w + (size_t)x] =
                (float)(sqrt(l.d[x]) * g->resolution);
        }
    }
}

imoabc_status_t imoabc_grid_set_robot_radius(imoabc_grid_t *grid, double radius)
{
    if (grid == NULL || !isfinite(radius) || radius < 0.0) {
        return IMOABC_ERR_INVAL;
    }
    if (radius / grid->resolution > (double)IMOABC_MAX_INFLATION_LAYERS) {
        return IMOABC_ERR_CAPACITY;
    }
    grid->robot_radius = radius;
    grid->finalized = 0;
    return IMOABC_OK;
}

/* The robot's radius in whole cells, k = floor(radius / resolution); the
 * tolerance keeps a radius of exactly k cells from losing one to rounding. */
static double robot_whole_cells(const imoabc_grid_t *g)
{
    return floor(g->robot_radius / g->resolution + 1e-12);
}

static int32_t min4(int32_t a, int32_t b, int32_t c, int32_t d)
{
    int32_t m = a < b ? a : b;
    m = m < c ? m : c;
    return m < d ? m : d;
}

/* Configuration-space obstacles for a robot of grid->robot_radius: whole
 * cells nearer than k = floor(radius) cells to an obstacle become
 * IMOABC_CELL_ROBOT, the fraction left over becomes the touch margin.
 * The gap between two cells is the distance between their nearest points;
 * for a cell outside the obstacles' 8-neighbourhood D it equals the
 * centre-to-centre distance to the nearest cell of D, so one distance
 * transform over D gives it. Every point within k cells of an obstacle
 * lies in a cell with gap < k, hence a point a further `margin` from those
 * cells is radius from every obstacle. */
static void robot_cells(imoabc_grid_t *g)
{
    size_t n = (size_t)g->width * (size_t)g->height, i;
    double cells = g->robot_radius / g->resolution;
    double k = robot_whole_cells(g);
    const uint8_t ring = 3u; /* temporary mark: next to an obstacle */

    g->margin = cells - k > IMOABC_TOUCH_EPS ? cells - k : IMOABC_TOUCH_EPS;
    if (k < 1.0) {
        return;
    }
    chebyshev(g, g->scratch, 2.0f);
    for (i = 0; i < n; ++i) {
        if (g->blocked[i] == IMOABC_CELL_FREE && g->scratch[i] <= 1.0f) {
            g->blocked[i] = ring;
        }
    }
    distance_transform(g); /* clearance: centre distance to D, map units */
    for (i = 0; i < n; ++i) {
        if (g->blocked[i] == ring ||
            (g->blocked[i] == IMOABC_CELL_FREE &&
             (double)g->clearance[i] < k * g->resolution - 1e-9 * g->resolution)) {
            g->blocked[i] = IMOABC_CELL_ROBOT;
        }
    }
}

/* For a robot of some size the map's edge is a wall, as the robot's body
 * must stay on the map: free cells nearer than k whole cells to the outside
 * (the gap from column x is x cells on the left, width - 1 - x on the
 * right) become IMOABC_CELL_ROBOT, and the touch tests keep the margin from
 * the outside (near_masks, path.c). Called after the inflation: unlike an
 * obstacle the edge adds no cost, as a costmap does not inflate its
 * border. */
static void edge_wall(imoabc_grid_t *g)
{
    double k = robot_whole_cells(g);
    int32_t x, y;

    for (y = 0; y < g->height && k >= 1.0; ++y) {
        for (x = 0; x < g->width; ++x) {
            size_t i = (size_t)y * (size_t)g->width + (size_t)x;
            if (g->blocked[i] == IMOABC_CELL_FREE &&
                (double)min4(x, y, g->width - 1 - x, g->height - 1 - y) < k) {
                g->blocked[i] = IMOABC_CELL_ROBOT;
                g->cost[i] = 1.0f;
            }
        }
    }
}

imoabc_status_t imoabc_grid_finalize(imoabc_grid_t *grid, const imoabc_inflation_t *inf)
{
    size_t n, i;
    int32_t k;

    if (grid == NULL || inf == NULL || inf->count < 0 ||
        inf->count > IMOABC_MAX_INFLATION_LAYERS) {
        return IMOABC_ERR_INVAL;
    }
    for (k = 0; k < inf->count; ++k) {
        if (!(inf->layer_cost[k] >= 0.0f && inf->layer_cost[k] <= 1.0f)) {
            return IMOABC_ERR_INVAL;
        }
    }
    n = (size_t)grid->width * (size_t)grid->height;
    /* A finalize after a change starts from the map's own obstacles. */
    for (i = 0; i < n; ++i) {
        if (grid->blocked[i] == IMOABC_CELL_ROBOT) {
            grid->blocked[i] = IMOABC_CELL_FREE;
        }
    }
    robot_cells(grid);
    chebyshev(grid, grid->scratch, (float)(IMOABC_MAX_INFLATION_LAYERS + 1));
    for (i = 0; i < n; ++i) {
        float c = grid->occupancy[i];
        if (grid->blocked[i]) {
            c = 1.0f;
        } else {
            int32_t d = (int32_t)grid->scratch[i];
            if (d >= 1 && d <= inf->count && inf->layer_cost[d - 1] > c) {
                c = inf->layer_cost[d - 1];
            }
        }
        /* Quantise to multiples of 2^-20: sums of up to 2^32 such costs are
         * exact in double, so safety values are order-independent. c is in
         * [0, 1], so truncation is floor (and no library call). */
        grid->cost[i] = (float)((double)(int64_t)((double)c * IMOABC_COST_QUANTUM + 0.5) /
                                IMOABC_COST_QUANTUM);
    }
    edge_wall(grid);
    grid->blocked_count = 0;
    for (i = 0; i < n; ++i) {
        grid->blocked_count += grid->blocked[i] ? 1 : 0;
    }
    near_masks(grid);
    label_components(grid);
    if (grid->blocked_count > 0) {
        distance_transform(grid);
    } else {
        for (i = 0; i < n; ++i) {
            grid->clearance[i] = IMOABC_CLEARANCE_NONE;
        }
    }
    grid->finalized = 1;
    return IMOABC_OK;
}

/* ---- queries ------------------------------------------------------------ */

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
