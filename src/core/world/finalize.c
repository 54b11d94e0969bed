/*
 * finalize.c - what imoabc_grid_finalize derives from the occupancy (paper
 * 2.2, SPEC "World and grid"): the inflation layers and cell costs, the
 * free regions (connectivity), the exact Euclidean distance transform
 * (clearance) and the cells a robot of some radius cannot enter.
 */
#include "imoabc/grid.h"

#include <float.h>
#include <math.h>
#include <stdint.h>

#include "core/internal.h"

/* The line work arrays, in grid->lines (see line_bytes in grid.c): the
 * envelope's parabolas v, the numerators and denominators of their
 * intersections, and the row's squared column distances f. */
typedef struct {
    int32_t *v;
    int64_t *z_num;
    int64_t *z_den;
    int64_t *f;
} edt_lines_t;

static edt_lines_t edt_lines(const imoabc_grid_t *g)
{
    edt_lines_t l;
    int32_t longest = g->width > g->height ? g->width : g->height;

    l.z_num = (int64_t *)(void *)g->lines;
    l.z_den = l.z_num + longest + 1;
    l.f = l.z_den + longest;
    l.v = (int32_t *)(void *)(l.f + longest);
    return l;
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

imoabc_status_t imoabc_inflation_span(imoabc_inflation_t *inf, double span, double resolution)
{
    double layers;
    int32_t i, n;

    if (inf == NULL || !isfinite(span) || !isfinite(resolution) || span < 0.0 ||
        !(resolution > 0.0)) {
        return IMOABC_ERR_INVAL;
    }
    layers = ceil(span / resolution - 1e-9);
    if (layers > (double)IMOABC_MAX_INFLATION_LAYERS) {
        return IMOABC_ERR_CAPACITY;
    }
    n = layers > 0.0 ? (int32_t)layers : 0;
    for (i = 0; i < IMOABC_MAX_INFLATION_LAYERS; ++i) {
        inf->layer_cost[i] = 0.0f;
    }
    /* (10n - 9k) / 10n: whole numbers, one rounding, so that n = 3 gives
     * the floats 0.7f, 0.4f, 0.1f of the default exactly. */
    for (i = 0; i < n; ++i) {
        inf->layer_cost[i] =
            (float)((double)(10 * n - 9 * (i + 1)) / (double)(10 * n));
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

/* The forward pass's value at cell (x, y) from its row above (y - 1) and
 * the cell on its left, each looked at only when it is on the map. */
static float cheb_forward_edge(const imoabc_grid_t *g, const float *dist, float cap, int32_t x,
                               int32_t y)
{
    int32_t w = g->width;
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
    return d;
}

/* The backward pass's value at (x, y) from the row below (y + 1) and the
 * cell on its right. */
static float cheb_backward_edge(const imoabc_grid_t *g, const float *dist, int32_t x, int32_t y)
{
    int32_t w = g->width, h = g->height;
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
    return d;
}

/* Every value is a whole number of cells up to cap, so the sums are exact
 * and the minima do not depend on the order they are taken in: the edge
 * cells go through the checked functions above, the inside of each row
 * (all eight neighbours on the map) through a loop without the checks,
 * which is most of a large map's time here. */
static void chebyshev(const imoabc_grid_t *g, float *dist, float cap)
{
    int32_t w = g->width, h = g->height, x, y;

    for (y = 0; y < h; ++y) {
        float *row = dist + (size_t)y * (size_t)w;
        dist[(size_t)y * (size_t)w] = cheb_forward_edge(g, dist, cap, 0, y);
        if (y == 0) {
            for (x = 1; x < w; ++x) {
                row[x] = cheb_forward_edge(g, dist, cap, x, 0);
            }
            continue;
        }
        {
            const float *up = row - w;
            const uint8_t *b = g->blocked + (size_t)y * (size_t)w;
            for (x = 1; x + 1 < w; ++x) {
                float d = b[x] ? 0.0f : cap;
                d = min_dist(d, up[x] + 1.0f);
                d = min_dist(d, up[x - 1] + 1.0f);
                d = min_dist(d, up[x + 1] + 1.0f);
                row[x] = min_dist(d, row[x - 1] + 1.0f);
            }
        }
        if (w > 1) {
            row[w - 1] = cheb_forward_edge(g, dist, cap, w - 1, y);
        }
    }
    for (y = h - 1; y >= 0; --y) {
        float *row = dist + (size_t)y * (size_t)w;
        row[w - 1] = cheb_backward_edge(g, dist, w - 1, y);
        if (y == h - 1) {
            for (x = w - 2; x >= 0; --x) {
                row[x] = cheb_backward_edge(g, dist, x, y);
            }
            continue;
        }
        {
            const float *down = row + w;
            for (x = w - 2; x >= 1; --x) {
                float d = row[x];
                d = min_dist(d, down[x] + 1.0f);
                d = min_dist(d, down[x - 1] + 1.0f);
                d = min_dist(d, down[x + 1] + 1.0f);
                row[x] = min_dist(d, row[x + 1] + 1.0f);
            }
        }
        if (w > 1) {
            row[0] = cheb_backward_edge(g, dist, 0, y);
        }
    }
}

/* Per cell, which of itself and its eight neighbours are blocked
 * (IMOABC_NEAR_* bits): traversal tests only the sides a segment gets near,
 * and skips a cell whose mask is 0 without looking further. */
static uint16_t near_mask_at(const imoabc_grid_t *g, int32_t x, int32_t y, int32_t outside_blocks)
{
    static const int32_t dx[9] = {0, -1, 1, 0, 0, -1, 1, -1, 1};
    static const int32_t dy[9] = {0, 0, 0, -1, 1, -1, -1, 1, 1};
    static const uint16_t bit[9] = {IMOABC_NEAR_SELF, IMOABC_NEAR_W,  IMOABC_NEAR_E,
                                    IMOABC_NEAR_S,    IMOABC_NEAR_N,  IMOABC_NEAR_SW,
                                    IMOABC_NEAR_SE,   IMOABC_NEAR_NW, IMOABC_NEAR_NE};
    uint16_t m = 0u;
    int32_t k;

    for (k = 0; k < 9; ++k) {
        int32_t nx = x + dx[k], ny = y + dy[k];
        int32_t inside = nx >= 0 && ny >= 0 && nx < g->width && ny < g->height;
        if (inside ? g->blocked[ny * g->width + nx] != 0u : outside_blocks) {
            m = (uint16_t)(m | bit[k]);
        }
    }
    return m;
}

/* The bit when the cell value v is blocked (not 0), else 0, without a
 * branch. */
static uint16_t near_bit(uint8_t v, uint16_t bit)
{
    return (uint16_t)(bit & (uint16_t)(0u - (uint16_t)(v != 0u)));
}

static void near_masks(imoabc_grid_t *g)
{
    /* For a robot of some size the outside of the map is a wall (the
     * robot's body must stay on the map); for a point it is not. */
    int32_t outside_blocks = g->robot_radius > 0.0;
    int32_t w = g->width, h = g->height, x, y;

    for (y = 0; y < h; ++y) {
        uint16_t *out = g->near + (size_t)y * (size_t)w;
        const uint8_t *row = g->blocked + (size_t)y * (size_t)w;
        out[0] = near_mask_at(g, 0, y, outside_blocks);
        if (y == 0 || y == h - 1) {
            for (x = 1; x < w; ++x) {
                out[x] = near_mask_at(g, x, y, outside_blocks);
            }
            continue;
        }
        /* Inside: all eight neighbours are on the map. */
        for (x = 1; x + 1 < w; ++x) {
            const uint8_t *s = row - w, *n = row + w;
            out[x] = (uint16_t)(near_bit(row[x], IMOABC_NEAR_SELF) |
                                near_bit(row[x - 1], IMOABC_NEAR_W) |
                                near_bit(row[x + 1], IMOABC_NEAR_E) |
                                near_bit(s[x], IMOABC_NEAR_S) | near_bit(n[x], IMOABC_NEAR_N) |
                                near_bit(s[x - 1], IMOABC_NEAR_SW) |
                                near_bit(s[x + 1], IMOABC_NEAR_SE) |
                                near_bit(n[x - 1], IMOABC_NEAR_NW) |
                                near_bit(n[x + 1], IMOABC_NEAR_NE));
        }
        if (w > 1) {
            out[w - 1] = near_mask_at(g, w - 1, y, outside_blocks);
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
 * "no path exists" test. Two passes in memory order (union-find, then
 * labels, both in the component layer): a breadth-first fill jumped between rows and
 * missed the cache on large maps. The first pass works on runs, the
 * stretches of free cells in a row: every cell of a run points at its first
 * cell, and a run is joined with each run of the row below that it
 * touches, so the finds are per run, not per cell. Components are numbered
 * 1, 2, ... in the order of their first cell, row by row, as a fill seeded
 * row by row numbers them; that depends only on which cells are
 * connected, not on how the sets were joined. */
static void label_components(imoabc_grid_t *g)
{
    /* The union-find parents live in the component layer itself: a
     * parent is never after its cell (runs point at their first cell,
     * joins hang the later root under the earlier one, path halving only
     * moves a pointer further back), so the labelling pass below, in
     * index order, finds at each free cell a parent whose label is
     * already written, the label of the same set. */
    int32_t *parent = g->component;
    int32_t w = g->width, h = g->height, n = g->width * g->height, i, x, y, label = 0;

    for (y = 0; y < h; ++y) {
        const uint8_t *b = g->blocked + (size_t)y * (size_t)w;
        int32_t base = y * w, run = -1; /* first cell of the current run */
        for (x = 0; x < w; ++x) {
            i = base + x;
            if (b[x]) {
                parent[i] = i;
                run = -1;
                continue;
            }
            if (run < 0) {
                run = i;
            }
            parent[i] = run;
            /* The cell below joins the run once per run of the row below
             * that it touches: at the run's first cell, or where a run
             * below starts under it. */
            if (y > 0 && !b[x - w] && (i == run || b[x - w - 1])) {
                set_join(parent, run, i - w);
            }
        }
    }
    for (i = 0; i < n; ++i) {
        int32_t p;
        if (g->blocked[i]) {
            g->component[i] = -1;
            continue;
        }
        /* A parent p < i was labelled before i; p == i is a set's root,
         * its first cell, which numbers the set. */
        p = parent[i];
        g->component[i] = p == i ? ++label : g->component[p];
    }
    g->component_count = label;
}

/* ---- exact Euclidean distance transform ---------------------------------- */

#define EDT_INF 1e20

/* One row of the squared Euclidean distance transform (Felzenszwalb &
 * Huttenlocher 2012, "Distance Transforms of Sampled Functions", the lower
 * envelope of the parabolas (x - p)^2 + f[p]), written as clearance in map
 * units. f[p] < 0 marks a column without a blocked cell, whose parabola is
 * never the lowest and is left out. Every quantity is a whole number: an
 * intersection is kept as the fraction z_num / z_den (z_den > 0) and
 * compared by cross-multiplying, so there is no division and no rounding
 * (f and p^2 are below 2^24, so numerators below 2^26, denominators below
 * 2^14 and their products below 2^40). Without a blocked cell in any
 * column (robot_cells on a map without obstacles) the row is
 * IMOABC_CLEARANCE_NONE. */
static void edt_row(const edt_lines_t *l, int32_t n, double resolution, float *out)
{
    const int64_t *f = l->f;
    int32_t *v = l->v;
    int64_t *z_num = l->z_num, *z_den = l->z_den;
    int32_t k = -1, q;

    for (q = 0; q < n; ++q) {
        int64_t fq, num, den;
        if (f[q] < 0) {
            continue;
        }
        fq = f[q] + (int64_t)q * q;
        if (k < 0) {
            k = 0;
            v[0] = q;
            continue;
        }
        /* Drop the parabolas the new one hides, at most k of them: the
         * first is never dropped (its interval starts at minus infinity).
         * The new one's interval starts at num / den. */
        num = fq - (f[v[k]] + (int64_t)v[k] * v[k]);
        den = 2 * ((int64_t)q - v[k]);
        while (k > 0 && num * z_den[k] <= z_num[k] * den) {
            --k;
            num = fq - (f[v[k]] + (int64_t)v[k] * v[k]);
            den = 2 * ((int64_t)q - v[k]);
        }
        ++k;
        v[k] = q;
        z_num[k] = num;
        z_den[k] = den;
    }
    if (k < 0) {
        for (q = 0; q < n; ++q) {
            out[q] = IMOABC_CLEARANCE_NONE;
        }
        return;
    }
    {
        int32_t top = k;
        k = 0;
        for (q = 0; q < n; ++q) {
            int64_t dq, d;
            /* Move on while the next parabola's interval starts below q. */
            while (k < top && z_num[k + 1] < (int64_t)q * z_den[k + 1]) {
                ++k;
            }
            dq = (int64_t)q - v[k];
            d = dq * dq + f[v[k]];
            out[q] = (float)(sqrt((double)d) * resolution);
        }
    }
}

static void distance_transform(imoabc_grid_t *g)
{
    edt_lines_t l = edt_lines(g);
    int32_t w = g->width, h = g->height, x, y;
    float *col = g->clearance; /* the columns' distances, then the result */

    /* Columns: in a binary column the squared distance transform is the
     * square of the distance to the column's nearest blocked cell. A sweep
     * down and a sweep up over whole rows find it for every column at
     * once, in memory order; walking each column on its own touched a new
     * cache line per cell and took most of a large map's finalize. Exact
     * in float: whole cells, at most 4095; a column with no blocked cell
     * keeps EDT_INF (adding 1 to it changes nothing). */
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
    /* Rows: the lower envelope of the columns' parabolas. Each row is
     * copied out, squared, before it is written back, so the layer serves
     * both. */
    for (y = 0; y < h; ++y) {
        float *c = col + (size_t)y * (size_t)w;
        for (x = 0; x < w; ++x) {
            /* EDT_INF is beyond int64: converted only when finite. */
            l.f[x] = c[x] < (float)EDT_INF ? (int64_t)c[x] * (int64_t)c[x] : -1;
        }
        edt_row(&l, w, g->resolution, c);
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
    /* The clearance layer holds the Chebyshev distances for now; the
     * distance transform below overwrites it. */
    chebyshev(g, g->clearance, 2.0f);
    for (i = 0; i < n; ++i) {
        if (g->blocked[i] == IMOABC_CELL_FREE && g->clearance[i] <= 1.0f) {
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
    /* Layer distances in the clearance layer, until the clearance itself
     * is computed at the end. */
    chebyshev(grid, grid->clearance, (float)(IMOABC_MAX_INFLATION_LAYERS + 1));
    for (i = 0; i < n; ++i) {
        float c = grid->occupancy[i];
        if (grid->blocked[i]) {
            c = 1.0f;
        } else {
            int32_t d = (int32_t)grid->clearance[i];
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
