/*
 * anyangle.c - the exact any-angle shortest path on the grid model, by a
 * visibility graph over the convex corners of the blocked region
 * (imoabc/anyangle.h says what is exact and what is a bound).
 *
 * Why these nodes: the free set is the map minus the blocked cells grown by
 * the margin, with touching forbidden. A shortest path in it is taut: it
 * bends only where it wraps an obstacle corner whose free angle exceeds
 * 180 degrees, and on a grid those are the corners with exactly one of the
 * four cells around them blocked. A corner with two diagonal cells blocked
 * is a pinch no segment passes (conservative collision), and from either
 * free side its free angle is 90 degrees: never a bend. Cells off the map
 * count as free here; a corner pushed off the map fails the point test.
 *
 * Dijkstra picks the nearest unsettled node by a linear scan (no heap, no
 * recursion; N^2 work for N nodes) and tests a segment only when it would
 * shorten the other node's distance, which keeps the tests few: the
 * segment test is the dear part.
 */
#include "imoabc/anyangle.h"

#include <math.h>

#include "core/arena.h"
#include "core/internal.h"
#include "imoabc/config.h"

typedef struct {
    imoabc_point_t *pt;   /* nodes: 0 start, 1 goal, then the corners */
    double *dist;         /* map units from the start */
    int32_t *prev;        /* predecessor on the shortest path, -1 none */
    unsigned char *done;  /* 1 once settled */
    int32_t cap;          /* nodes the arrays hold */
} graph_t;

static int32_t node_cap(int32_t w, int32_t h)
{
    return 2 + (w + 1) * (h + 1);
}

static void carve(imoabc_arena_t *a, graph_t *g, int32_t cap)
{
    g->cap = cap;
    g->pt = imoabc_arena_take(a, (size_t)cap, sizeof *g->pt, IMOABC_ALIGN);
    g->dist = imoabc_arena_take(a, (size_t)cap, sizeof *g->dist, IMOABC_ALIGN);
    g->prev = imoabc_arena_take(a, (size_t)cap, sizeof *g->prev, IMOABC_ALIGN);
    g->done = imoabc_arena_take(a, (size_t)cap, 1, 1);
}

size_t imoabc_anyangle_size(int32_t width, int32_t height)
{
    imoabc_arena_t a;
    graph_t g;

    if (width < 1 || height < 1 || width > IMOABC_MAX_GRID_DIM || height > IMOABC_MAX_GRID_DIM) {
        return 0;
    }
    imoabc_arena_init(&a, NULL, 0);
    carve(&a, &g, node_cap(width, height));
    return imoabc_arena_used(&a);
}

static int32_t cell_blocked(const imoabc_grid_t *g, int32_t cx, int32_t cy)
{
    return cx >= 0 && cy >= 0 && cx < g->width && cy < g->height &&
           g->blocked[(size_t)cy * (size_t)g->width + (size_t)cx] != 0u;
}

/* The graph's nodes for grid view g: start, goal and every convex corner
 * pushed off its blocked cell by off cells on both axes, when free.
 * Returns the node count. */
static int32_t build_nodes(const imoabc_grid_t *g, graph_t *gr, imoabc_point_t s,
                           imoabc_point_t t, double off)
{
    int32_t n = 2, i, j;

    gr->pt[0] = s;
    gr->pt[1] = t;
    for (j = 0; j <= g->height; ++j) {
        for (i = 0; i <= g->width; ++i) {
            int32_t bl = 0, bx = 0, by = 0, dx, dy;
            for (dy = -1; dy <= 0; ++dy) {
                for (dx = -1; dx <= 0; ++dx) {
                    if (cell_blocked(g, i + dx, j + dy)) {
                        bl++;
                        bx = dx;
                        by = dy;
                    }
                }
            }
            if (bl == 1 && n < gr->cap) {
                imoabc_point_t p;
                /* Away from the blocked cell, which lies at (bx, by) in {-1, 0}. */
                p.x = g->origin_x + ((double)i + (bx < 0 ? off : -off)) * g->resolution;
                p.y = g->origin_y + ((double)j + (by < 0 ? off : -off)) * g->resolution;
                if (imoabc_grid_point_free(g, p)) {
                    gr->pt[n++] = p;
                }
            }
        }
    }
    return n;
}

/* Dijkstra from node 0 until node 1 is settled; returns its distance
 * (INFINITY when unreachable) and counts the segment tests in *tests. */
static double search(const imoabc_grid_t *g, graph_t *gr, int32_t n, int64_t *tests)
{
    int32_t i, k;

    for (i = 0; i < n; ++i) {
        gr->dist[i] = INFINITY;
        gr->prev[i] = -1;
        gr->done[i] = 0;
    }
    gr->dist[0] = 0.0;
    for (k = 0; k < n; ++k) {
        int32_t u = -1;
        for (i = 0; i < n; ++i) {
            if (!gr->done[i] && (u < 0 || gr->dist[i] < gr->dist[u])) {
                u = i;
            }
        }
        if (u < 0 || gr->dist[u] == INFINITY) {
            break;
        }
        gr->done[u] = 1;
        if (u == 1) {
            break;
        }
        for (i = 0; i < n; ++i) {
            double d;
            if (gr->done[i]) {
                continue;
            }
            d = gr->dist[u] + hypot(gr->pt[i].x - gr->pt[u].x, gr->pt[i].y - gr->pt[u].y);
            if (d < gr->dist[i]) {
                (*tests)++;
                if (imoabc_segment_free(g, gr->pt[u], gr->pt[i])) {
                    gr->dist[i] = d;
                    gr->prev[i] = u;
                }
            }
        }
    }
    return gr->dist[1];
}

/* The settled path to node 1, start first, into *path. */
static imoabc_status_t unwind(const graph_t *gr, int32_t n, imoabc_path_t *path)
{
    int32_t m = 0, v, i;

    for (v = 1; v >= 0 && m < IMOABC_MAX_PATH_POINTS && m < n; v = gr->prev[v]) {
        path->pt[m++] = gr->pt[v];
    }
    if (v >= 0) {
        return IMOABC_ERR_CAPACITY;
    }
    for (i = 0; i < m / 2; ++i) {
        imoabc_point_t tmp = path->pt[i];
        path->pt[i] = path->pt[m - 1 - i];
        path->pt[m - 1 - i] = tmp;
    }
    path->count = m;
    return IMOABC_OK;
}

static imoabc_status_t check_end(const imoabc_grid_t *g, imoabc_point_t p)
{
    int32_t cx, cy;

    if (!isfinite(p.x) || !isfinite(p.y)) {
        return IMOABC_ERR_INVAL;
    }
    if (imoabc_grid_cell_of(g, p, &cx, &cy) != 0) {
        return IMOABC_ERR_OUTSIDE;
    }
    return imoabc_grid_point_free(g, p) ? IMOABC_OK : IMOABC_ERR_BLOCKED;
}

imoabc_status_t imoabc_anyangle_shortest(const imoabc_grid_t *grid, imoabc_point_t start,
                                         imoabc_point_t goal, void *buf, size_t len,
                                         imoabc_path_t *path, imoabc_anyangle_stats_t *stats)
{
    imoabc_anyangle_stats_t st;
    imoabc_arena_t a;
    imoabc_status_t rc;
    graph_t gr;
    size_t need;
    int32_t n, exact;
    double d;

    if (path == NULL) {
        return IMOABC_ERR_INVAL;
    }
    path->count = 0;
    if (grid == NULL || buf == NULL || !grid->finalized || grid->blocked == NULL) {
        return IMOABC_ERR_INVAL;
    }
    rc = check_end(grid, start);
    if (rc == IMOABC_OK) {
        rc = check_end(grid, goal);
    }
    if (rc != IMOABC_OK) {
        return rc;
    }
    need = imoabc_anyangle_size(grid->width, grid->height);
    if (need == 0 || len < need) {
        return need == 0 ? IMOABC_ERR_INVAL : IMOABC_ERR_NOMEM;
    }
    imoabc_arena_init(&a, buf, len);
    carve(&a, &gr, node_cap(grid->width, grid->height));
    if (imoabc_arena_failed(&a)) {
        return IMOABC_ERR_NOMEM;
    }
    st.segment_tests = 0;
    exact = grid->margin <= IMOABC_TOUCH_EPS;
    /* The point robot's tolerance (1e-6 cell) lies well inside the offset. */
    n = build_nodes(grid, &gr, start, goal,
                    exact ? IMOABC_ANYANGLE_OFFSET : grid->margin + IMOABC_ANYANGLE_OFFSET);
    st.nodes = n;
    d = search(grid, &gr, n, &st.segment_tests);
    if (d == INFINITY) {
        return IMOABC_ERR_NO_PATH;
    }
    rc = unwind(&gr, n, path);
    if (rc == IMOABC_OK) {
        rc = imoabc_path_evaluate(grid, path);
    }
    if (rc != IMOABC_OK) {
        path->count = 0;
        return rc;
    }
    st.length = path->obj.length;
    st.lower_bound = st.length;
    st.exact = exact;
    if (!exact) {
        /* The same blocked cells with the point robot's tolerance: a
         * superset of the free segments, so no longer an optimum. The map
         * edge stays a wall (robot_radius is kept). */
        imoabc_grid_t relaxed = *grid;
        relaxed.margin = IMOABC_TOUCH_EPS;
        n = build_nodes(&relaxed, &gr, start, goal, IMOABC_ANYANGLE_OFFSET);
        d = search(&relaxed, &gr, n, &st.segment_tests);
        st.lower_bound = d < st.length ? d : st.length;
    }
    if (stats != NULL) {
        *stats = st;
    }
    return IMOABC_OK;
}
