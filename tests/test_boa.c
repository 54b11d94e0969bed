/*
 * test_boa.c - BOA* against hand-worked fronts and a brute-force
 * enumeration of every simple 8-connected path on tiny grids.
 *
 * The enumerator shares nothing with src/core/planners/boa.c: a depth-first walk with
 * an explicit stack over simple paths, objectives summed in double, and a
 * quadratic non-dominated filter.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>

#include "imoabc/boa.h"
#include "imoabc/grid.h"
#include "imoabc/mapio.h"
#include "imoabc/path.h"
#include "imoabc/rng.h"
#include "support/checker.h"

#define SQRT2 1.41421356237309504880
#define TOL 1e-9
#define MAX_W 80
#define MAX_CELLS (MAX_W * MAX_W)
#define FRONT_CAP 256

#include "support/heapcount.h"

/* ---- fixtures ------------------------------------------------------------ */

typedef struct {
    imoabc_grid_t grid;
    void *grid_buf;
    imoabc_boa_config_t cfg;
    imoabc_boa_t boa;
    void *boa_buf;
    size_t boa_len;
    imoabc_path_t *front;
} fixture_t;

static void fx_grid(fixture_t *fx, int32_t w, int32_t h, double res)
{
    size_t n = imoabc_grid_size(w, h);

    assert_true(n > 0);
    fx->grid_buf = malloc(n);
    assert_non_null(fx->grid_buf);
    assert_int_equal(imoabc_grid_init(&fx->grid, w, h, res, 0.0, 0.0, fx->grid_buf, n), IMOABC_OK);
}

/* No inflation: a free cell's cost is exactly the occupancy the test sets. */
static void fx_finalize(fixture_t *fx)
{
    imoabc_inflation_t inf;

    memset(&inf, 0, sizeof inf);
    inf.count = 0;
    assert_int_equal(imoabc_grid_finalize(&fx->grid, &inf), IMOABC_OK);
}

/* Small capacities so that the tests' buffers stay small. */
static void fx_config(fixture_t *fx)
{
    imoabc_boa_config_default(&fx->cfg);
    fx->cfg.max_nodes = 200000;
    fx->cfg.max_open = 200000;
    fx->cfg.max_solutions = FRONT_CAP;
}

static void fx_alloc_boa(fixture_t *fx)
{
    fx->boa_len = imoabc_boa_size(&fx->cfg, fx->grid.width, fx->grid.height);
    assert_true(fx->boa_len > 0);
    free(fx->boa_buf);
    fx->boa_buf = malloc(fx->boa_len);
    assert_non_null(fx->boa_buf);
}

static imoabc_point_t centre(const imoabc_grid_t *g, int32_t cx, int32_t cy)
{
    imoabc_point_t p;
    p.x = g->origin_x + (cx + 0.5) * g->resolution;
    p.y = g->origin_y + (cy + 0.5) * g->resolution;
    return p;
}

static imoabc_status_t fx_run(fixture_t *fx, int32_t sx, int32_t sy, int32_t gx, int32_t gy)
{
    imoabc_status_t st;

    fx_alloc_boa(fx);
    st = imoabc_boa_init(&fx->boa, &fx->cfg, &fx->grid, centre(&fx->grid, sx, sy),
                         centre(&fx->grid, gx, gy), fx->boa_buf, fx->boa_len);
    assert_int_equal(st, IMOABC_OK);
    return imoabc_boa_run(&fx->boa);
}

static int setup(void **state)
{
    fixture_t *fx = calloc(1, sizeof *fx);

    if (fx == NULL) {
        return -1;
    }
    fx->front = calloc(FRONT_CAP, sizeof *fx->front);
    if (fx->front == NULL) {
        free(fx);
        return -1;
    }
    fx_config(fx);
    *state = fx;
    return 0;
}

static int teardown(void **state)
{
    fixture_t *fx = *state;

    free(fx->grid_buf);
    free(fx->boa_buf);
    free(fx->front);
    free(fx);
    return 0;
}

/* ---- brute force --------------------------------------------------------- */

typedef struct {
    double length, cost;
} bf_point_t;

typedef struct {
    bf_point_t pt[FRONT_CAP];
    int32_t count;
    long paths; /* simple paths enumerated */
} bf_front_t;

static int bf_free(const imoabc_grid_t *g, int32_t x, int32_t y)
{
    return x >= 0 && y >= 0 && x < g->width && y < g->height && !g->blocked[y * g->width + x];
}

/* Insert a point, dropping what it dominates; equal points are kept once. */
static void bf_offer(bf_front_t *f, double len, double cost)
{
    int32_t i, kept = 0;

    for (i = 0; i < f->count; ++i) {
        const bf_point_t *p = &f->pt[i];
        if (p->length <= len + TOL && p->cost <= cost + TOL) {
            return; /* dominated by or equal to a member */
        }
    }
    for (i = 0; i < f->count; ++i) {
        const bf_point_t *p = &f->pt[i];
        if (!(len <= p->length + TOL && cost <= p->cost + TOL)) {
            f->pt[kept++] = *p;
        }
    }
    assert_true(kept < FRONT_CAP);
    f->pt[kept].length = len;
    f->pt[kept].cost = cost;
    f->count = kept + 1;
}

/* Every simple path from (sx, sy) to (gx, gy), 8-connected, a diagonal step
 * only when both side cells are free. Explicit stack of (cell, next move).
 * Returns 0 when more than budget paths reach the goal (the case is then
 * too big to enumerate and is skipped), 1 when the front is complete. */
static int32_t bf_enumerate(const imoabc_grid_t *g, int32_t sx, int32_t sy, int32_t gx,
                            int32_t gy, double res, long budget, bf_front_t *f)
{
    static const int dx[8] = {1, 1, 0, -1, -1, -1, 0, 1};
    static const int dy[8] = {0, 1, 1, 1, 0, -1, -1, -1};
    static int32_t stack_x[MAX_CELLS], stack_y[MAX_CELLS], stack_k[MAX_CELLS];
    static double stack_len[MAX_CELLS], stack_cost[MAX_CELLS];
    static unsigned char on_path[MAX_CELLS];
    int32_t top = 0;
    int32_t w = g->width;

    assert_true(g->width * g->height <= MAX_CELLS);
    memset(on_path, 0, sizeof on_path);
    f->count = 0;
    f->paths = 0;
    stack_x[0] = sx;
    stack_y[0] = sy;
    stack_k[0] = 0;
    stack_len[0] = 0.0;
    stack_cost[0] = g->cost[sy * w + sx];
    on_path[sy * w + sx] = 1;
    if (sx == gx && sy == gy) {
        bf_offer(f, 0.0, stack_cost[0]);
        f->paths = 1;
        return 1;
    }
    while (top >= 0) {
        if (f->paths > budget) {
            return 0;
        }
        int32_t x = stack_x[top], y = stack_y[top], k = stack_k[top];
        int32_t nx, ny;

        if (k == 8) {
            on_path[y * w + x] = 0;
            top--;
            continue;
        }
        stack_k[top] = k + 1;
        nx = x + dx[k];
        ny = y + dy[k];
        if (!bf_free(g, nx, ny) || on_path[ny * w + nx]) {
            continue;
        }
        if (dx[k] != 0 && dy[k] != 0 && (!bf_free(g, nx, y) || !bf_free(g, x, ny))) {
            continue;
        }
        {
            double len = stack_len[top] + ((dx[k] != 0 && dy[k] != 0) ? SQRT2 : 1.0) * res;
            double cost = stack_cost[top] + g->cost[ny * w + nx];
            if (nx == gx && ny == gy) {
                f->paths++;
                bf_offer(f, len, cost);
                continue;
            }
            top++;
            stack_x[top] = nx;
            stack_y[top] = ny;
            stack_k[top] = 0;
            stack_len[top] = len;
            stack_cost[top] = cost;
            on_path[ny * w + nx] = 1;
        }
    }
    return 1;
}

static int cmp_bf(const void *a, const void *b)
{
    const bf_point_t *p = a, *q = b;
    return (p->length > q->length) - (p->length < q->length);
}

/* A second, different reference for grids too big to enumerate: a
 * label-correcting fixed point. Every cell keeps its non-dominated
 * (length, cost) labels; sweeps relax every legal move until nothing
 * changes. With non-negative costs and positive lengths the fixed point is
 * exactly the Pareto set of all paths. No ordering, no heuristic. */
#define LC_MAX_W 10
#define LC_CELLS (LC_MAX_W * LC_MAX_W)
#define LC_LABELS 96

typedef struct {
    bf_point_t lab[LC_CELLS][LC_LABELS];
    int32_t n[LC_CELLS];
} lc_sets_t;

/* 1 when (len, cost) joined set c (dominated members removed). */
static int lc_offer(lc_sets_t *ls, int32_t c, double len, double cost)
{
    int32_t i, kept = 0;

    for (i = 0; i < ls->n[c]; ++i) {
        if (ls->lab[c][i].length <= len + TOL && ls->lab[c][i].cost <= cost + TOL) {
            return 0;
        }
    }
    for (i = 0; i < ls->n[c]; ++i) {
        if (!(len <= ls->lab[c][i].length + TOL && cost <= ls->lab[c][i].cost + TOL)) {
            ls->lab[c][kept++] = ls->lab[c][i];
        }
    }
    assert_true(kept < LC_LABELS);
    ls->lab[c][kept].length = len;
    ls->lab[c][kept].cost = cost;
    ls->n[c] = kept + 1;
    return 1;
}

static void lc_front(const imoabc_grid_t *g, int32_t sx, int32_t sy, int32_t gx, int32_t gy,
                     bf_front_t *f)
{
    static lc_sets_t ls;
    static const int dx[8] = {1, 1, 0, -1, -1, -1, 0, 1};
    static const int dy[8] = {0, 1, 1, 1, 0, -1, -1, -1};
    int32_t w = g->width, h = g->height, sweep, changed = 1, i;

    assert_true(w <= LC_MAX_W && h <= LC_MAX_W);
    memset(ls.n, 0, sizeof ls.n);
    lc_offer(&ls, sy * w + sx, 0.0, g->cost[sy * w + sx]);
    for (sweep = 0; changed && sweep < 4 * LC_CELLS * LC_LABELS; ++sweep) {
        int32_t x, y, k;
        changed = 0;
        for (y = 0; y < h; ++y) {
            for (x = 0; x < w; ++x) {
                int32_t c = y * w + x, j;
                if (!bf_free(g, x, y)) {
                    continue;
                }
                for (k = 0; k < 8; ++k) {
                    int32_t nx = x + dx[k], ny = y + dy[k], nc = ny * w + nx;
                    int diag = dx[k] != 0 && dy[k] != 0;
                    if (!bf_free(g, nx, ny) || (diag && (!bf_free(g, nx, y) || !bf_free(g, x, ny)))) {
                        continue;
                    }
                    for (j = 0; j < ls.n[c]; ++j) {
                        bf_point_t l = ls.lab[c][j];
                        changed |= lc_offer(&ls, nc, l.length + (diag ? SQRT2 : 1.0) * g->resolution,
                                            l.cost + g->cost[nc]);
                    }
                }
            }
        }
    }
    assert_false(changed);
    f->count = 0;
    f->paths = 0;
    for (i = 0; i < ls.n[gy * w + gx]; ++i) {
        bf_offer(f, ls.lab[gy * w + gx][i].length, ls.lab[gy * w + gx][i].cost);
    }
}

/* Independent re-computation of a cell path's objectives, and a check that
 * every move is a legal 8-connected move. */
static void check_cells(const imoabc_grid_t *g, const int32_t *cells, int32_t n, double *len,
                        double *cost)
{
    int32_t i, w = g->width;

    *len = 0.0;
    *cost = g->cost[cells[0]];
    assert_false(g->blocked[cells[0]]);
    for (i = 1; i < n; ++i) {
        int32_t x0 = cells[i - 1] % w, y0 = cells[i - 1] / w;
        int32_t x1 = cells[i] % w, y1 = cells[i] / w;
        int32_t ddx = x1 - x0, ddy = y1 - y0;
        assert_true(abs(ddx) <= 1 && abs(ddy) <= 1 && (ddx != 0 || ddy != 0));
        assert_false(g->blocked[cells[i]]);
        if (ddx != 0 && ddy != 0) {
            assert_true(bf_free(g, x1, y0) && bf_free(g, x0, y1));
            *len += SQRT2 * g->resolution;
        } else {
            *len += g->resolution;
        }
        *cost += g->cost[cells[i]];
    }
}

/* Compare BOA*'s front (cell objectives, cell paths and re-evaluated
 * polylines) with the brute-force one. Start and goal sit at cell centres,
 * so the polylines' objectives equal the cell objectives. */
static void check_against(fixture_t *fx, const bf_front_t *bf_in)
{
    bf_front_t bf = *bf_in;
    imoabc_boa_stats_t res;
    int32_t i, count = 0;
    int32_t cells[MAX_CELLS];

    qsort(bf.pt, (size_t)bf.count, sizeof bf.pt[0], cmp_bf);
    assert_int_equal(imoabc_boa_stats(&fx->boa, &res), IMOABC_OK);
    assert_int_equal(res.complete, 1);
    assert_int_equal(res.solutions, bf.count);
    for (i = 0; i < bf.count; ++i) {
        imoabc_boa_solution_t sol;
        int32_t n;
        double len, cost;

        assert_int_equal(imoabc_boa_solution(&fx->boa, i, &sol), IMOABC_OK);
        assert_true(fabs(sol.obj.length - bf.pt[i].length) < 1e-9);
        assert_true(fabs(sol.obj.safety - bf.pt[i].cost) < 1e-6);
        assert_int_equal(imoabc_boa_solution_cells(&fx->boa, i, cells, MAX_CELLS, &n), IMOABC_OK);
        assert_int_equal(n, sol.cells);
        check_cells(&fx->grid, cells, n, &len, &cost);
        assert_true(fabs(len - bf.pt[i].length) < 1e-9);
        assert_true(fabs(cost - bf.pt[i].cost) < 1e-6);
    }
    assert_int_equal(imoabc_boa_front(&fx->boa, fx->front, FRONT_CAP, &count), IMOABC_OK);
    assert_int_equal(count, bf.count);
    for (i = 0; i < count; ++i) {
        assert_true(checker_path_free(&fx->grid, &fx->front[i]));
        assert_true(fabs(fx->front[i].obj.length - bf.pt[i].length) < 1e-9);
        /* checker_path_safety is not used here: its samples next to the
         * corner a diagonal move passes through may round into a side
         * cell, which the grid rule (interiors only) does not charge. */
        assert_true(fabs(fx->front[i].obj.safety - bf.pt[i].cost) < 1e-5);
    }
}

/* Random grid: a fraction p_block of blocked cells; half the free cells
 * cost 0, the others k * step, k < levels (steps of 1/2^n are exact in
 * float and in double sums). */
static void random_grid_levels(fixture_t *fx, imoabc_rng_t *rng, int32_t w, int32_t h,
                               double p_block, uint32_t levels, float step)
{
    int32_t x, y;

    fx_grid(fx, w, h, 1.0);
    for (y = 0; y < h; ++y) {
        for (x = 0; x < w; ++x) {
            int32_t blocked = imoabc_rng_uniform(rng) < p_block;
            /* Half the cells free of cost, so that detours can pay off. */
            uint32_t k = imoabc_rng_below(rng, 2 * levels);
            float occ = k < levels ? 0.0f : (float)(k - levels) * step;
            assert_int_equal(imoabc_grid_set_cell(&fx->grid, x, y, occ, blocked), IMOABC_OK);
        }
    }
}

static void random_grid(fixture_t *fx, imoabc_rng_t *rng, int32_t w, int32_t h, double p_block)
{
    random_grid_levels(fx, rng, w, h, p_block, 8, 1.0f / 8.0f);
}

static void test_bruteforce_tiny(void **state)
{
    fixture_t *fx = *state;
    static const int32_t sizes[][3] = {{4, 4, 0}, {4, 4, 10}, {5, 4, 15}, {5, 5, 25}, {6, 5, 30}, {6, 6, 35}};
    imoabc_rng_t rng;
    int32_t s, trial, checked = 0, multi = 0;
    long total_paths = 0, skipped = 0;

    imoabc_rng_seed(&rng, 20260512u, 1u);
    for (s = 0; s < (int32_t)(sizeof sizes / sizeof sizes[0]); ++s) {
        for (trial = 0; trial < 10; ++trial) {
            int32_t w = sizes[s][0], h = sizes[s][1];
            int32_t sx, sy, gx, gy, heur;
            bf_front_t bf;

            random_grid(fx, &rng, w, h, sizes[s][2] / 100.0);
            /* Start in the left column, goal in the right one: far enough
             * apart for fronts of several points. */
            sx = 0;
            sy = (int32_t)imoabc_rng_below(&rng, (uint32_t)h);
            gx = w - 1;
            gy = (int32_t)imoabc_rng_below(&rng, (uint32_t)h);
            assert_int_equal(imoabc_grid_set_cell(&fx->grid, sx, sy, 0.25f, 0), IMOABC_OK);
            assert_int_equal(imoabc_grid_set_cell(&fx->grid, gx, gy, 0.5f, 0), IMOABC_OK);
            fx_finalize(fx);
            if (!bf_enumerate(&fx->grid, sx, sy, gx, gy, 1.0, 2000000, &bf)) {
                skipped++;
                free(fx->grid_buf);
                fx->grid_buf = NULL;
                continue;
            }
            total_paths += bf.paths;
            for (heur = 0; heur < 2; ++heur) {
                imoabc_status_t st;
                fx->cfg.cost_heuristic = heur ? IMOABC_BOA_H_ZERO : IMOABC_BOA_H_DIJKSTRA;
                st = fx_run(fx, sx, sy, gx, gy);
                if (bf.count == 0) {
                    assert_int_equal(st, IMOABC_ERR_NO_PATH);
                    continue;
                }
                assert_int_equal(st, IMOABC_ERR_DONE);
                check_against(fx, &bf);
                checked++;
                multi += bf.count > 1;
            }
            free(fx->grid_buf);
            fx->grid_buf = NULL;
        }
    }
    fx->cfg.cost_heuristic = IMOABC_BOA_H_DIJKSTRA;
    print_message("brute force: %ld simple paths, %d runs checked, %d with fronts of 2+ points, "
                  "%ld cases over the enumeration budget\n",
                  total_paths, (int)checked, (int)multi, skipped);
    /* The cases must really test fronts, not only single points. */
    assert_true(checked >= 40);
    assert_true(multi >= 20);
}

/* The safest cell path of the cost heuristic's Dijkstra: its summed cell
 * cost is the reference front's least and its length that of the front's
 * safest point, after a complete search and after
 * one stopped at its first label bound; a path that passes the collision
 * test; STATE without the Dijkstra heuristic. */
static void check_safest(fixture_t *fx, const bf_front_t *ref, int32_t sx, int32_t sy,
                         int32_t gx, int32_t gy)
{
    imoabc_path_t p;
    double least = HUGE_VAL, len = HUGE_VAL, cc = -1.0;
    int32_t i, k;

    for (i = 0; i < ref->count; ++i) {
        least = fmin(least, ref->pt[i].cost);
    }
    for (i = 0; i < ref->count; ++i) {
        if (fabs(ref->pt[i].cost - least) < 1e-9) {
            len = fmin(len, ref->pt[i].length);
        }
    }
    assert_int_equal(imoabc_boa_safest_path(&fx->boa, &p, &cc), IMOABC_OK);
    assert_true(fabs(cc - least) < 1e-9);
    /* The front's safest point, not a longer path of the same cost: start
     * and goal are cell centres here, so the polyline is the cell path. */
    assert_true(fabs(p.obj.length - len) < 1e-6 * len);
    for (k = 0; k + 1 < p.count; ++k) {
        assert_true(imoabc_segment_free(&fx->grid, p.pt[k], p.pt[k + 1]));
    }
    fx->cfg.max_nodes = 1; /* stops at the first expansion: no solution */
    assert_int_equal(fx_run(fx, sx, sy, gx, gy), IMOABC_ERR_CAPACITY);
    cc = -1.0;
    assert_int_equal(imoabc_boa_safest_path(&fx->boa, &p, &cc), IMOABC_OK);
    assert_true(fabs(cc - least) < 1e-9);
    fx->cfg.cost_heuristic = IMOABC_BOA_H_ZERO;
    (void)fx_run(fx, sx, sy, gx, gy);
    assert_int_equal(imoabc_boa_safest_path(&fx->boa, &p, &cc), IMOABC_ERR_STATE);
    fx_config(fx);
}

/* 10 x 10 grids with larger fronts, against the label-correcting fixed
 * point; the two references agree with each other on the tiny cases too. */
static void test_label_correcting(void **state)
{
    fixture_t *fx = *state;
    imoabc_rng_t rng;
    int32_t trial, biggest = 0;

    imoabc_rng_seed(&rng, 424242u, 3u);
    for (trial = 0; trial < 20; ++trial) {
        bf_front_t lc, bf;
        int32_t w = trial < 4 ? 5 : 10, h = trial < 4 ? 4 : 10;
        int32_t sy = (int32_t)imoabc_rng_below(&rng, (uint32_t)h);
        int32_t gy = (int32_t)imoabc_rng_below(&rng, (uint32_t)h);

        /* Small, fine-grained costs: many detours pay off a little. */
        random_grid_levels(fx, &rng, w, h, 0.12, 16, 1.0f / 64.0f);
        assert_int_equal(imoabc_grid_set_cell(&fx->grid, 0, sy, 0.0f, 0), IMOABC_OK);
        assert_int_equal(imoabc_grid_set_cell(&fx->grid, w - 1, gy, 0.0f, 0), IMOABC_OK);
        fx_finalize(fx);
        lc_front(&fx->grid, 0, sy, w - 1, gy, &lc);
        if (trial < 4) {
            int32_t i;
            assert_int_equal(bf_enumerate(&fx->grid, 0, sy, w - 1, gy, 1.0, 50000000, &bf), 1);
            assert_int_equal(bf.count, lc.count);
            qsort(bf.pt, (size_t)bf.count, sizeof bf.pt[0], cmp_bf);
            qsort(lc.pt, (size_t)lc.count, sizeof lc.pt[0], cmp_bf);
            for (i = 0; i < bf.count; ++i) {
                assert_true(fabs(bf.pt[i].length - lc.pt[i].length) < 1e-9);
                assert_true(fabs(bf.pt[i].cost - lc.pt[i].cost) < 1e-9);
            }
        }
        if (lc.count == 0) {
            assert_int_equal(fx_run(fx, 0, sy, w - 1, gy), IMOABC_ERR_NO_PATH);
        } else {
            assert_int_equal(fx_run(fx, 0, sy, w - 1, gy), IMOABC_ERR_DONE);
            check_against(fx, &lc);
            check_safest(fx, &lc, 0, sy, w - 1, gy);
        }
        biggest = lc.count > biggest ? lc.count : biggest;
        free(fx->grid_buf);
        fx->grid_buf = NULL;
    }
    print_message("label-correcting: largest front %d points\n", (int)biggest);
    assert_true(biggest >= 5);
}

/* The four bundled maps (maps/, read from the repository root where the
 * tests run): each loads, BOA* finds a front, and the front brackets the
 * paper's knee as docs/maps.md says: the shortest polyline lies between
 * the ideal length and the knee length plus 10 %, and the safest member is
 * safer than the knee. */
static void test_bundled_maps(void **state)
{
    fixture_t *fx = *state;
    static const char *const files[4] = {"maps/map1.map", "maps/map2.map", "maps/map3.map",
                                         "maps/map4.map"};
    static const double knee[4][2] = {
        {484.78, 13.35}, {568.34, 26.88}, {659.28, 5.23}, {510.27, 5.34}};
    int32_t m, found = 0;

    for (m = 0; m < 4; ++m) {
        imoabc_map_info_t info;
        imoabc_map_error_t err;
        size_t n;
        int32_t count, i;
        double ideal;
        FILE *probe = fopen(files[m], "r");

        if (probe == NULL) {
            continue;
        }
        fclose(probe);
        found++;
        memset(&info, 0, sizeof info);
        assert_int_equal(imoabc_map_probe(files[m], &info, &err), IMOABC_OK);
        assert_int_equal(info.width, 50);
        assert_int_equal(info.height, 50);
        assert_true(info.has_start && info.has_goal && info.has_nadir);
        n = imoabc_grid_size(info.width, info.height);
        free(fx->grid_buf);
        fx->grid_buf = malloc(n);
        assert_non_null(fx->grid_buf);
        assert_int_equal(imoabc_grid_init(&fx->grid, info.width, info.height, info.resolution,
                                          info.origin_x, info.origin_y, fx->grid_buf, n),
                         IMOABC_OK);
        assert_int_equal(imoabc_map_load(files[m], &info, &fx->grid, &err), IMOABC_OK);
        fx_alloc_boa(fx);
        assert_int_equal(imoabc_boa_init(&fx->boa, &fx->cfg, &fx->grid, info.start, info.goal,
                                         fx->boa_buf, fx->boa_len),
                         IMOABC_OK);
        assert_int_equal(imoabc_boa_run(&fx->boa), IMOABC_ERR_DONE);
        assert_int_equal(imoabc_boa_front(&fx->boa, fx->front, FRONT_CAP, &count), IMOABC_OK);
        assert_true(count >= 2);
        ideal = hypot(info.goal.x - info.start.x, info.goal.y - info.start.y);
        for (i = 0; i < count; ++i) {
            assert_true(checker_path_free(&fx->grid, &fx->front[i]));
            assert_true(fx->front[i].obj.length >= ideal);
        }
        assert_true(fx->front[0].obj.length <= 1.10 * knee[m][0]);
        assert_true(fx->front[count - 1].obj.safety < knee[m][1]);
        assert_true(info.nadir.length > fx->front[0].obj.length);
    }
    if (found == 0) {
        skip();
    }
}

/* A one-cell corridor: one path, one point. */
static void test_corridor(void **state)
{
    fixture_t *fx = *state;
    imoabc_boa_stats_t res;
    imoabc_boa_solution_t sol;
    int32_t x, count;

    fx_grid(fx, 9, 3, 10.0);
    for (x = 0; x < 9; ++x) {
        assert_int_equal(imoabc_grid_set_cell(&fx->grid, x, 0, 0.0f, 1), IMOABC_OK);
        assert_int_equal(imoabc_grid_set_cell(&fx->grid, x, 2, 0.0f, 1), IMOABC_OK);
        assert_int_equal(imoabc_grid_set_cell(&fx->grid, x, 1, (float)(x % 3) * 0.25f, 0),
                         IMOABC_OK);
    }
    fx_finalize(fx);
    assert_int_equal(fx_run(fx, 0, 1, 8, 1), IMOABC_ERR_DONE);
    assert_int_equal(imoabc_boa_stats(&fx->boa, &res), IMOABC_OK);
    assert_int_equal(res.solutions, 1);
    assert_int_equal(imoabc_boa_solution(&fx->boa, 0, &sol), IMOABC_OK);
    assert_true(fabs(sol.obj.length - 80.0) < TOL);
    /* x % 3 * 0.25 over x = 0..8: three times (0 + 0.25 + 0.5). */
    assert_true(fabs(sol.obj.safety - 2.25) < TOL);
    assert_int_equal(sol.cells, 9);
    assert_int_equal(imoabc_boa_front(&fx->boa, fx->front, FRONT_CAP, &count), IMOABC_OK);
    assert_int_equal(count, 1);
    /* The straight run merges to start and goal only. */
    assert_int_equal(fx->front[0].count, 2);
    assert_true(fabs(fx->front[0].obj.length - 80.0) < TOL);
    assert_true(fabs(fx->front[0].obj.safety - 2.25) < 1e-6);
    assert_true(fabs(checker_path_safety(&fx->grid, &fx->front[0]) - 2.25) < 1e-6);
}

/* Distance from (px, py) to the nearest obstacle cell (IMOABC_CELL_OBSTACLE,
 * not the robot's cells) or the map's edge, map units, by brute force. */
static double clearance_brute(const imoabc_grid_t *g, double px, double py)
{
    double best = fmin(fmin(px, py), fmin(g->width * g->resolution - px,
                                          g->height * g->resolution - py));
    int32_t x, y;

    for (y = 0; y < g->height; ++y) {
        for (x = 0; x < g->width; ++x) {
            if (g->blocked[y * g->width + x] == IMOABC_CELL_OBSTACLE) {
                double x0 = x * g->resolution, y0 = y * g->resolution;
                double dx = fmax(fmax(x0 - px, px - (x0 + g->resolution)), 0.0);
                double dy = fmax(fmax(y0 - py, py - (y0 + g->resolution)), 0.0);
                best = fmin(best, hypot(dx, dy));
            }
        }
    }
    return best;
}

/* A robot radius whose fraction of a cell is more than a half (0.6 cells
 * here, and 1.7): a free cell's centre next to an obstacle or the edge is
 * then within the radius of it, and so is a move along such cells. Every
 * path of the front must keep the radius, checked by sampling against the
 * obstacles themselves; the search once ignored the fraction and returned
 * paths that failed the library's own check. */
static void test_robot_radius_fraction(void **state)
{
    static const double radii[2] = {0.6, 1.7};
    fixture_t *fx = *state;
    int32_t count, r, i, k;

    for (r = 0; r < 2; ++r) {
        imoabc_status_t st;
        free(fx->grid_buf);
        /* Over a wall from below, then down before a wall from above. */
        fx_grid(fx, 18, 12, 1.0);
        assert_int_equal(imoabc_grid_add_rect(&fx->grid, 6, 0, 8, 6), IMOABC_OK);
        assert_int_equal(imoabc_grid_add_rect(&fx->grid, 13, 7, 14, 12), IMOABC_OK);
        assert_int_equal(imoabc_grid_set_robot_radius(&fx->grid, radii[r]), IMOABC_OK);
        fx_finalize(fx);
        fx_alloc_boa(fx);
        st = imoabc_boa_init(&fx->boa, &fx->cfg, &fx->grid, centre(&fx->grid, 2, 2), centre(&fx->grid, 15, 2),
                             fx->boa_buf, fx->boa_len);
        assert_int_equal(st, IMOABC_OK);
        assert_int_equal(imoabc_boa_run(&fx->boa), IMOABC_ERR_DONE);
        assert_int_equal(imoabc_boa_front(&fx->boa, fx->front, FRONT_CAP, &count), IMOABC_OK);
        assert_true(count >= 1);
        for (i = 0; i < count; ++i) {
            const imoabc_path_t *p = &fx->front[i];
            for (k = 0; k + 1 < p->count; ++k) {
                int32_t j;
                for (j = 0; j <= 200; ++j) {
                    double t = j / 200.0;
                    double x = p->pt[k].x + t * (p->pt[k + 1].x - p->pt[k].x);
                    double y = p->pt[k].y + t * (p->pt[k + 1].y - p->pt[k].y);
                    assert_true(clearance_brute(&fx->grid, x, y) >= radii[r] - 1e-9);
                }
            }
        }
    }
}

/* An open field: every shortest octile path is also the cheapest, so the
 * front is one point, whatever the uniform cost. */
static void test_open_field(void **state)
{
    fixture_t *fx = *state;
    static const float costs[2] = {0.0f, 0.25f};
    int32_t i, x, y;

    for (i = 0; i < 2; ++i) {
        imoabc_boa_solution_t sol;
        int32_t count;

        fx_grid(fx, 20, 12, 10.0);
        for (y = 0; y < 12; ++y) {
            for (x = 0; x < 20; ++x) {
                assert_int_equal(imoabc_grid_set_cell(&fx->grid, x, y, costs[i], 0), IMOABC_OK);
            }
        }
        fx_finalize(fx);
        assert_int_equal(fx_run(fx, 1, 2, 17, 9), IMOABC_ERR_DONE);
        assert_int_equal(imoabc_boa_front(&fx->boa, fx->front, FRONT_CAP, &count), IMOABC_OK);
        assert_int_equal(count, 1);
        assert_int_equal(imoabc_boa_solution(&fx->boa, 0, &sol), IMOABC_OK);
        /* dx = 16, dy = 7: 7 diagonal and 9 straight moves. */
        assert_int_equal(sol.diagonal, 7);
        assert_int_equal(sol.straight, 9);
        assert_true(fabs(sol.obj.length - (9.0 + 7.0 * SQRT2) * 10.0) < TOL);
        assert_true(fabs(sol.obj.safety - 17.0 * costs[i]) < 1e-6);
        assert_true(fabs(fx->front[0].obj.length - sol.obj.length) < 1e-9);
        assert_true(checker_path_free(&fx->grid, &fx->front[0]));
        free(fx->grid_buf);
        fx->grid_buf = NULL;
    }
}

/* A wall at x = 3 with two gaps: the straight route through a risky gap at
 * y = 2 (cost 0.5), and a safe detour through the gap at y = 4. */
static void build_two_routes(fixture_t *fx)
{
    int32_t y;

    fx_grid(fx, 7, 5, 10.0);
    for (y = 0; y < 5; ++y) {
        if (y != 2 && y != 4) {
            assert_int_equal(imoabc_grid_set_cell(&fx->grid, 3, y, 0.0f, 1), IMOABC_OK);
        }
    }
    assert_int_equal(imoabc_grid_set_cell(&fx->grid, 3, 2, 0.5f, 0), IMOABC_OK);
    fx_finalize(fx);
}

static void test_two_routes(void **state)
{
    fixture_t *fx = *state;
    imoabc_boa_solution_t a, b;
    int32_t count, x;

    build_two_routes(fx);
    assert_int_equal(fx_run(fx, 0, 2, 6, 2), IMOABC_ERR_DONE);
    assert_int_equal(imoabc_boa_solution(&fx->boa, 0, &a), IMOABC_OK);
    assert_int_equal(imoabc_boa_solution(&fx->boa, 1, &b), IMOABC_OK);
    assert_int_equal(imoabc_boa_solution(&fx->boa, 2, &b), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_boa_solution(&fx->boa, 1, &b), IMOABC_OK);
    /* Straight through the gap: 6 moves, cost 0.5. The detour
     * (0,2)-(1,3)-(2,4)-(3,4)-(4,4)-(5,3)-(6,2): 4 diagonal, 2 straight;
     * the diagonal (2,3)-(3,4) would cut the corner of (3,3). */
    assert_true(fabs(a.obj.length - 60.0) < TOL);
    assert_true(fabs(a.obj.safety - 0.5) < TOL);
    assert_int_equal(b.straight, 2);
    assert_int_equal(b.diagonal, 4);
    assert_true(fabs(b.obj.safety) < TOL);
    assert_int_equal(imoabc_boa_front(&fx->boa, fx->front, FRONT_CAP, &count), IMOABC_OK);
    assert_int_equal(count, 2);
    assert_true(fx->front[0].obj.length < fx->front[1].obj.length);
    assert_true(fx->front[0].obj.safety > fx->front[1].obj.safety);
    for (x = 0; x < 2; ++x) {
        assert_true(checker_path_free(&fx->grid, &fx->front[x]));
    }
    /* The detour as a polyline: start, the turn cells (2,4) and (4,4), and
     * the goal: 4 points. */
    assert_int_equal(fx->front[1].count, 4);
}

/* Start and goal off the cell centres: the polyline adds the exact end
 * segments, and merges a centre that lies on the first straight run. */
static void test_exact_endpoints(void **state)
{
    fixture_t *fx = *state;
    imoabc_point_t s = {12.0, 25.0}, g = {67.5, 25.0};
    imoabc_boa_solution_t sol;
    int32_t count;

    build_two_routes(fx);
    fx_alloc_boa(fx);
    assert_int_equal(imoabc_boa_init(&fx->boa, &fx->cfg, &fx->grid, s, g, fx->boa_buf,
                                     fx->boa_len),
                     IMOABC_OK);
    assert_int_equal(imoabc_boa_run(&fx->boa), IMOABC_ERR_DONE);
    assert_int_equal(imoabc_boa_front(&fx->boa, fx->front, FRONT_CAP, &count), IMOABC_OK);
    assert_int_equal(count, 2);
    assert_int_equal(imoabc_boa_solution(&fx->boa, 0, &sol), IMOABC_OK);
    /* Cells (1,2)..(6,2): start (12, 25) lies on the row's centre line. */
    assert_true(fabs(sol.obj.length - 50.0) < TOL);
    assert_int_equal(fx->front[0].count, 2);
    assert_true(fabs(fx->front[0].obj.length - 55.5) < 1e-9);
    assert_true(fabs(fx->front[0].obj.safety - 0.5) < 1e-6);
    assert_true(fx->front[0].pt[0].x == s.x && fx->front[0].pt[1].x == g.x);
    assert_true(checker_path_free(&fx->grid, &fx->front[1]));
    /* start == goal cell: a one-cell solution. */
    s.x = 5.0;
    s.y = 5.0;
    g.x = 7.0;
    g.y = 8.0;
    assert_int_equal(imoabc_boa_init(&fx->boa, &fx->cfg, &fx->grid, s, g, fx->boa_buf,
                                     fx->boa_len),
                     IMOABC_OK);
    assert_int_equal(imoabc_boa_run(&fx->boa), IMOABC_ERR_DONE);
    assert_int_equal(imoabc_boa_front(&fx->boa, fx->front, FRONT_CAP, &count), IMOABC_OK);
    assert_int_equal(count, 1);
    assert_true(fabs(fx->front[0].obj.length - sqrt(4.0 + 9.0)) < 1e-9);
}

/* Stepping one expansion at a time gives the same front as run, and a run
 * stopped early holds a prefix of the complete front. */
static void test_steps_and_prefix(void **state)
{
    fixture_t *fx = *state;
    imoabc_rng_t rng;
    imoabc_boa_stats_t full, part;
    imoabc_boa_solution_t full_sol[FRONT_CAP];
    imoabc_status_t st = IMOABC_OK;
    int32_t i, steps = 0, prefix_seen = 0;

    imoabc_rng_seed(&rng, 7u, 1u);
    random_grid(fx, &rng, 30, 30, 0.15);
    assert_int_equal(imoabc_grid_set_cell(&fx->grid, 1, 1, 0.0f, 0), IMOABC_OK);
    assert_int_equal(imoabc_grid_set_cell(&fx->grid, 28, 27, 0.0f, 0), IMOABC_OK);
    fx_finalize(fx);
    assert_int_equal(fx_run(fx, 1, 1, 28, 27), IMOABC_ERR_DONE);
    assert_int_equal(imoabc_boa_stats(&fx->boa, &full), IMOABC_OK);
    assert_true(full.solutions > 3);
    for (i = 0; i < full.solutions; ++i) {
        assert_int_equal(imoabc_boa_solution(&fx->boa, i, &full_sol[i]), IMOABC_OK);
        if (i > 0) {
            assert_true(full_sol[i].obj.length > full_sol[i - 1].obj.length);
            assert_true(full_sol[i].obj.safety < full_sol[i - 1].obj.safety);
        }
    }

    fx->cfg.expansions_per_step = 1;
    fx_alloc_boa(fx);
    assert_int_equal(imoabc_boa_init(&fx->boa, &fx->cfg, &fx->grid, centre(&fx->grid, 1, 1),
                                     centre(&fx->grid, 28, 27), fx->boa_buf, fx->boa_len),
                     IMOABC_OK);
    while (st == IMOABC_OK && steps < 10000000) {
        st = imoabc_boa_step(&fx->boa);
        steps++;
        assert_int_equal(imoabc_boa_stats(&fx->boa, &part), IMOABC_OK);
        if (st == IMOABC_OK && part.solutions > 0 && part.solutions < full.solutions) {
            imoabc_boa_solution_t sol;
            assert_int_equal(part.complete, 0);
            assert_int_equal(imoabc_boa_solution(&fx->boa, part.solutions - 1, &sol), IMOABC_OK);
            assert_true(sol.obj.length == full_sol[part.solutions - 1].obj.length);
            assert_true(sol.obj.safety == full_sol[part.solutions - 1].obj.safety);
            prefix_seen = 1;
        }
    }
    assert_int_equal(st, IMOABC_ERR_DONE);
    assert_true(prefix_seen);
    /* Done repeats. */
    assert_int_equal(imoabc_boa_step(&fx->boa), IMOABC_ERR_DONE);
    assert_int_equal(imoabc_boa_stats(&fx->boa, &part), IMOABC_OK);
    assert_int_equal(part.solutions, full.solutions);
    assert_int_equal(part.complete, 1);
    assert_int_equal(part.expansions, full.expansions);
    fx->cfg.expansions_per_step = 4096;
}

/* The search makes no heap allocation. */
static void test_no_allocation(void **state)
{
    fixture_t *fx = *state;
    imoabc_rng_t rng;
    long before;
    int32_t count;

    imoabc_rng_seed(&rng, 11u, 1u);
    random_grid(fx, &rng, 25, 25, 0.1);
    assert_int_equal(imoabc_grid_set_cell(&fx->grid, 0, 0, 0.0f, 0), IMOABC_OK);
    assert_int_equal(imoabc_grid_set_cell(&fx->grid, 24, 24, 0.0f, 0), IMOABC_OK);
    fx_finalize(fx);
    fx_alloc_boa(fx);
    before = heapcount_calls;
    assert_int_equal(imoabc_boa_init(&fx->boa, &fx->cfg, &fx->grid, centre(&fx->grid, 0, 0),
                                     centre(&fx->grid, 24, 24), fx->boa_buf, fx->boa_len),
                     IMOABC_OK);
    assert_int_equal(imoabc_boa_run(&fx->boa), IMOABC_ERR_DONE);
    assert_int_equal(imoabc_boa_front(&fx->boa, fx->front, FRONT_CAP, &count), IMOABC_OK);
    assert_true(count > 0);
    assert_int_equal(heapcount_calls, before);
}

static void test_capacity(void **state)
{
    fixture_t *fx = *state;
    imoabc_boa_stats_t res;
    int32_t cells[4], n, count, i;

    build_two_routes(fx);
    /* Node pool. */
    fx->cfg.max_nodes = 3;
    assert_int_equal(fx_run(fx, 0, 2, 6, 2), IMOABC_ERR_CAPACITY);
    assert_int_equal(imoabc_boa_step(&fx->boa), IMOABC_ERR_CAPACITY);
    assert_int_equal(imoabc_boa_stats(&fx->boa, &res), IMOABC_OK);
    assert_int_equal(res.error, IMOABC_ERR_CAPACITY);
    assert_int_equal(res.complete, 0);
    fx_config(fx);
    /* Open list. */
    fx->cfg.max_open = 2;
    assert_int_equal(fx_run(fx, 0, 2, 6, 2), IMOABC_ERR_CAPACITY);
    fx_config(fx);
    /* Solutions: the first (shortest) one is kept and valid. */
    fx->cfg.max_solutions = 1;
    assert_int_equal(fx_run(fx, 0, 2, 6, 2), IMOABC_ERR_CAPACITY);
    assert_int_equal(imoabc_boa_stats(&fx->boa, &res), IMOABC_OK);
    assert_int_equal(res.solutions, 1);
    fx_config(fx);
    /* Front and cell buffers. */
    assert_int_equal(fx_run(fx, 0, 2, 6, 2), IMOABC_ERR_DONE);
    assert_int_equal(imoabc_boa_front(&fx->boa, fx->front, 1, &count), IMOABC_ERR_CAPACITY);
    assert_int_equal(imoabc_boa_solution_cells(&fx->boa, 1, cells, 4, &n), IMOABC_ERR_CAPACITY);
    assert_int_equal(n, 7);
    assert_int_equal(imoabc_boa_solution_cells(&fx->boa, 0, cells, 4, &n), IMOABC_ERR_CAPACITY);
    free(fx->grid_buf);

    /* A staircase corridor turns at every cell: more corners than a path
     * holds points. */
    fx_grid(fx, 70, 70, 1.0);
    for (i = 0; i < 70 * 70; ++i) {
        assert_int_equal(imoabc_grid_set_cell(&fx->grid, i % 70, i / 70, 0.0f, 1), IMOABC_OK);
    }
    for (i = 0; i < 68; ++i) {
        assert_int_equal(imoabc_grid_set_cell(&fx->grid, i, i, 0.0f, 0), IMOABC_OK);
        assert_int_equal(imoabc_grid_set_cell(&fx->grid, i + 1, i, 0.0f, 0), IMOABC_OK);
    }
    fx_finalize(fx);
    assert_int_equal(fx_run(fx, 0, 0, 68, 67), IMOABC_ERR_DONE);
    assert_int_equal(imoabc_boa_stats(&fx->boa, &res), IMOABC_OK);
    assert_int_equal(res.solutions, 1);
    assert_int_equal(imoabc_boa_solution_path(&fx->boa, 0, &fx->front[0]), IMOABC_ERR_CAPACITY);
    assert_int_equal(imoabc_boa_front(&fx->boa, fx->front, FRONT_CAP, &count),
                     IMOABC_ERR_CAPACITY);
}

static void test_errors(void **state)
{
    fixture_t *fx = *state;
    imoabc_boa_config_t bad;
    imoabc_boa_t zero;
    imoabc_grid_t fake;
    imoabc_point_t s, g, nan_pt;
    imoabc_boa_stats_t res;
    imoabc_boa_solution_t sol;
    int32_t count, n, cells[8];

    build_two_routes(fx);
    fx_alloc_boa(fx);
    s = centre(&fx->grid, 0, 2);
    g = centre(&fx->grid, 6, 2);
    nan_pt.x = nan("");
    nan_pt.y = 1.0;

    /* Configuration. */
    assert_int_equal(imoabc_boa_config_check(NULL), IMOABC_ERR_INVAL);
    bad = fx->cfg;
    bad.max_open = 0;
    assert_int_equal(imoabc_boa_config_check(&bad), IMOABC_ERR_INVAL);
    assert_true(imoabc_boa_size(&bad, 7, 5) == 0);
    bad = fx->cfg;
    bad.cost_heuristic = 7;
    assert_int_equal(imoabc_boa_config_check(&bad), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_boa_init(&fx->boa, &bad, &fx->grid, s, g, fx->boa_buf, fx->boa_len),
                     IMOABC_ERR_INVAL);
    assert_true(imoabc_boa_size(&fx->cfg, 0, 5) == 0);
    assert_true(imoabc_boa_size(&fx->cfg, IMOABC_MAX_GRID_DIM + 1, 5) == 0);
    assert_true(imoabc_boa_size(NULL, 7, 5) == 0);
    imoabc_boa_config_default(NULL);

    /* Arguments. */
    assert_int_equal(imoabc_boa_init(NULL, &fx->cfg, &fx->grid, s, g, fx->boa_buf, fx->boa_len),
                     IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_boa_init(&fx->boa, &fx->cfg, NULL, s, g, fx->boa_buf, fx->boa_len),
                     IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_boa_init(&fx->boa, &fx->cfg, &fx->grid, s, g, NULL, fx->boa_len),
                     IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_boa_init(&fx->boa, &fx->cfg, &fx->grid, nan_pt, g, fx->boa_buf,
                                     fx->boa_len),
                     IMOABC_ERR_INVAL);
    /* A failed init leaves the state unusable, not half-usable. */
    assert_int_equal(imoabc_boa_step(&fx->boa), IMOABC_ERR_STATE);
    assert_int_equal(imoabc_boa_stats(&fx->boa, &res), IMOABC_ERR_STATE);
    assert_int_equal(imoabc_boa_solution(&fx->boa, 0, &sol), IMOABC_ERR_STATE);
    assert_int_equal(imoabc_boa_front(&fx->boa, fx->front, FRONT_CAP, &count), IMOABC_ERR_STATE);
    memset(&zero, 0, sizeof zero);
    assert_int_equal(imoabc_boa_step(&zero), IMOABC_ERR_STATE);
    assert_int_equal(imoabc_boa_step(NULL), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_boa_run(NULL), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_boa_stats(NULL, &res), IMOABC_ERR_INVAL);

    /* Buffer, grid state and caps. */
    assert_int_equal(imoabc_boa_init(&fx->boa, &fx->cfg, &fx->grid, s, g, fx->boa_buf,
                                     fx->boa_len - 1),
                     IMOABC_ERR_NOMEM);
    fake = fx->grid;
    fake.finalized = 0;
    assert_int_equal(imoabc_boa_init(&fx->boa, &fx->cfg, &fake, s, g, fx->boa_buf, fx->boa_len),
                     IMOABC_ERR_STATE);
    fake = fx->grid;
    fake.width = IMOABC_MAX_GRID_DIM + 1;
    assert_int_equal(imoabc_boa_init(&fx->boa, &fx->cfg, &fake, s, g, fx->boa_buf, fx->boa_len),
                     IMOABC_ERR_CAPACITY);

    /* Start and goal. */
    s.x = -1.0;
    assert_int_equal(imoabc_boa_init(&fx->boa, &fx->cfg, &fx->grid, s, g, fx->boa_buf,
                                     fx->boa_len),
                     IMOABC_ERR_OUTSIDE);
    s = centre(&fx->grid, 3, 1); /* in the wall */
    assert_int_equal(imoabc_boa_init(&fx->boa, &fx->cfg, &fx->grid, g, s, fx->boa_buf,
                                     fx->boa_len),
                     IMOABC_ERR_BLOCKED);
    s.x = 30.0; /* on the wall's edge: touches a blocked cell */
    s.y = 5.0;
    assert_int_equal(imoabc_boa_init(&fx->boa, &fx->cfg, &fx->grid, s, g, fx->boa_buf,
                                     fx->boa_len),
                     IMOABC_ERR_BLOCKED);

    /* Solution accessors. */
    s = centre(&fx->grid, 0, 2);
    assert_int_equal(imoabc_boa_init(&fx->boa, &fx->cfg, &fx->grid, s, g, fx->boa_buf,
                                     fx->boa_len),
                     IMOABC_OK);
    assert_int_equal(imoabc_boa_run(&fx->boa), IMOABC_ERR_DONE);
    assert_int_equal(imoabc_boa_solution(&fx->boa, -1, &sol), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_boa_solution(&fx->boa, 0, NULL), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_boa_solution_cells(&fx->boa, 0, NULL, 8, &n), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_boa_solution_cells(&fx->boa, 0, cells, 8, NULL), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_boa_solution_path(&fx->boa, 0, NULL), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_boa_solution_path(&fx->boa, 5, &fx->front[0]), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_boa_front(&fx->boa, NULL, 3, &count), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_boa_front(&fx->boa, fx->front, FRONT_CAP, NULL), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_boa_stats(&fx->boa, NULL), IMOABC_ERR_INVAL);

    /* The grid changed under the solutions: the polylines now collide.
     * (Changes go through set_cell + finalize: traversal reads the derived
     * layers, not just blocked[].) */
    assert_int_equal(imoabc_grid_set_cell(&fx->grid, 4, 2, 1.0f, 1), IMOABC_OK);
    fx_finalize(fx);
    assert_int_equal(imoabc_boa_solution_path(&fx->boa, 0, &fx->front[0]),
                     IMOABC_ERR_COLLISION);
    assert_int_equal(imoabc_boa_front(&fx->boa, fx->front, FRONT_CAP, &count),
                     IMOABC_ERR_COLLISION);
    assert_int_equal(imoabc_grid_set_cell(&fx->grid, 4, 2, 0.0f, 0), IMOABC_OK);
    fx_finalize(fx);

    /* A cell cost out of range is found by the first step. */
    fx->grid.cost[1] = -0.5f;
    assert_int_equal(imoabc_boa_init(&fx->boa, &fx->cfg, &fx->grid, s, g, fx->boa_buf,
                                     fx->boa_len),
                     IMOABC_OK);
    assert_int_equal(imoabc_boa_run(&fx->boa), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_boa_step(&fx->boa), IMOABC_ERR_INVAL);
    fx->grid.cost[1] = 0.0f;
}

/* A goal walled in: no path, with either heuristic. */
static void test_no_path(void **state)
{
    fixture_t *fx = *state;
    int32_t x, y, heur, count;

    fx_grid(fx, 8, 8, 1.0);
    for (y = 3; y <= 5; ++y) {
        for (x = 3; x <= 5; ++x) {
            if (x != 4 || y != 4) {
                assert_int_equal(imoabc_grid_set_cell(&fx->grid, x, y, 0.0f, 1), IMOABC_OK);
            }
        }
    }
    fx_finalize(fx);
    for (heur = 0; heur < 2; ++heur) {
        fx->cfg.cost_heuristic = heur ? IMOABC_BOA_H_ZERO : IMOABC_BOA_H_DIJKSTRA;
        assert_int_equal(fx_run(fx, 0, 0, 4, 4), IMOABC_ERR_NO_PATH);
        assert_int_equal(imoabc_boa_step(&fx->boa), IMOABC_ERR_NO_PATH);
        assert_int_equal(imoabc_boa_safest_path(&fx->boa, fx->front, NULL),
                         heur ? IMOABC_ERR_STATE : IMOABC_ERR_NO_PATH);
        assert_int_equal(imoabc_boa_front(&fx->boa, fx->front, FRONT_CAP, &count), IMOABC_OK);
        assert_int_equal(count, 0);
    }
    fx->cfg.cost_heuristic = IMOABC_BOA_H_DIJKSTRA;
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test_setup_teardown(test_bruteforce_tiny, setup, teardown),
        cmocka_unit_test_setup_teardown(test_label_correcting, setup, teardown),
        cmocka_unit_test_setup_teardown(test_corridor, setup, teardown),
        cmocka_unit_test_setup_teardown(test_robot_radius_fraction, setup, teardown),
        cmocka_unit_test_setup_teardown(test_open_field, setup, teardown),
        cmocka_unit_test_setup_teardown(test_two_routes, setup, teardown),
        cmocka_unit_test_setup_teardown(test_exact_endpoints, setup, teardown),
        cmocka_unit_test_setup_teardown(test_steps_and_prefix, setup, teardown),
        cmocka_unit_test_setup_teardown(test_no_allocation, setup, teardown),
        cmocka_unit_test_setup_teardown(test_capacity, setup, teardown),
        cmocka_unit_test_setup_teardown(test_errors, setup, teardown),
        cmocka_unit_test_setup_teardown(test_no_path, setup, teardown),
        cmocka_unit_test_setup_teardown(test_bundled_maps, setup, teardown),
    };
    heapcount_enabled = 1; /* every heap call counts: tests compare before and after */
    return cmocka_run_group_tests_name("boa", tests, NULL, NULL);
}
