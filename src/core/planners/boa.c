/*
 * boa.c - BOA* on the 8-connected grid without corner cutting (see boa.h).
 *
 * BOA* keeps one number per cell, g2_min: the least cost of any label
 * expanded there. Labels leave the open list in lexicographic (f1, f2)
 * order; with consistent heuristics a label is dominated exactly when its
 * g2 is not below g2_min of its cell, or its f2 not below g2_min of the goal
 * cell, so each dominance check is one comparison.
 *
 * Exactness: lengths are (straight, diagonal) move counts and compared
 * exactly (a + b sqrt 2 against c + d sqrt 2 through integer squares);
 * costs are integers in units of 2^-24. So equal objective values compare
 * equal and the front never holds two labels of the same objectives.
 */
#include "imoabc/boa.h"

#include <float.h>

#include <stdint.h>

#include "core/internal.h"
#include "core/planners/boa_internal.h"

#define BOA_INF INT64_MAX

/* Cells filled per expansion of the step budget in the PREPARE phase. */
#define BOA_FILL_PER_UNIT 16

/* dj_pos markers. */
#define BOA_DJ_ABSENT (-1)
#define BOA_DJ_SETTLED (-2)

/* The eight moves; the first four are straight. */
static const int32_t k_dx[8] = {1, -1, 0, 0, 1, 1, -1, -1};
static const int32_t k_dy[8] = {0, 0, 1, -1, 1, -1, 1, -1};
/* The move back of each: k_dx[k_back[k]] = -k_dx[k], the same for y. */
static const uint8_t k_back[8] = {1, 0, 3, 2, 7, 6, 5, 4};
/* The length of each move, in cells. */
static const float k_move[8] = {1.0f, 1.0f, 1.0f, 1.0f, 1.41421356f, 1.41421356f, 1.41421356f,
                                1.41421356f};
/* dj_next of the goal cell, and of cells the heuristic has not reached. */
#define BOA_NO_MOVE 0xFFu

static int32_t is_finite(double v)
{
    return v == v && v < 1e300 && v > -1e300;
}

/* Take the search's arrays for a grid of cells cells from a. */
static void boa_carve(imoabc_boa_t *boa, const imoabc_boa_config_t *cfg, size_t cells,
                      imoabc_arena_t *a)
{
    boa->h_cost = imoabc_arena_take(a, cells, sizeof(int64_t), IMOABC_ALIGN);
    boa->g2_min = imoabc_arena_take(a, cells, sizeof(int64_t), IMOABC_ALIGN);
    boa->dj_heap = imoabc_arena_take(a, cells, sizeof(int32_t), IMOABC_ALIGN);
    boa->dj_pos = imoabc_arena_take(a, cells, sizeof(int32_t), IMOABC_ALIGN);
    boa->dj_len = imoabc_arena_take(a, cells, sizeof(float), IMOABC_ALIGN);
    boa->dj_next = imoabc_arena_take(a, cells, sizeof(uint8_t), 1u);
    boa->nodes = imoabc_arena_take(a, (size_t)cfg->max_nodes, sizeof(imoabc_boa_node_t),
                                   IMOABC_ALIGN);
    boa->open = imoabc_arena_take(a, (size_t)cfg->max_open, sizeof(imoabc_boa_open_t),
                                  IMOABC_ALIGN);
    boa->solutions = imoabc_arena_take(a, (size_t)cfg->max_solutions, sizeof(int32_t),
                                       IMOABC_ALIGN);
    boa->res_paths = imoabc_arena_take(a, (size_t)cfg->max_solutions, sizeof(imoabc_path_t),
                                       IMOABC_ALIGN);
    boa->res_objs = imoabc_arena_take(a, (size_t)cfg->max_solutions,
                                      sizeof(imoabc_objectives_t), IMOABC_ALIGN);
    boa->res_scratch = imoabc_arena_take(a, (size_t)cfg->max_solutions,
                                         sizeof(imoabc_objectives_t), IMOABC_ALIGN);
}

size_t imoabc_boa_size(const imoabc_boa_config_t *cfg, int32_t width, int32_t height)
{
    imoabc_arena_t a;
    imoabc_boa_t boa;

    if (imoabc_boa_config_check(cfg) != IMOABC_OK || !imoabc_grid_dims_ok(width, height)) {
        return 0;
    }
    imoabc_arena_init(&a, NULL, 0);
    boa_carve(&boa, cfg, (size_t)width * (size_t)height, &a);
    return imoabc_arena_used(&a);
}


imoabc_status_t imoabc_boa_init(imoabc_boa_t *boa, const imoabc_boa_config_t *cfg,
                                const imoabc_grid_t *grid, imoabc_point_t start,
                                imoabc_point_t goal, void *buf, size_t len)
{
    imoabc_status_t st;
    int32_t sx, sy, gx, gy;
    size_t need;
    imoabc_arena_t a;

    if (boa == NULL) {
        return IMOABC_ERR_INVAL;
    }
    boa->phase = IMOABC_BOA_PHASE_FAILED;
    boa->grid = NULL; /* a failed init leaves a state that step refuses */
    if (grid == NULL || buf == NULL) {
        return IMOABC_ERR_INVAL;
    }
    st = imoabc_boa_config_check(cfg);
    if (st != IMOABC_OK) {
        return st;
    }
    if (!is_finite(start.x) || !is_finite(start.y) || !is_finite(goal.x) || !is_finite(goal.y)) {
        return IMOABC_ERR_INVAL;
    }
    if (!imoabc_grid_dims_ok(grid->width, grid->height)) {
        return IMOABC_ERR_CAPACITY;
    }
    if (!grid->finalized || grid->blocked == NULL || grid->cost == NULL) {
        return IMOABC_ERR_STATE;
    }
    need = imoabc_boa_size(cfg, grid->width, grid->height);
    if (need == 0) {
        return IMOABC_ERR_CAPACITY;
    }
    imoabc_arena_init(&a, buf, len);
    boa_carve(boa, cfg, (size_t)grid->width * (size_t)grid->height, &a);
    if (imoabc_arena_failed(&a)) {
        return IMOABC_ERR_NOMEM;
    }
    if (imoabc_grid_cell_of(grid, start, &sx, &sy) != 0 ||
        imoabc_grid_cell_of(grid, goal, &gx, &gy) != 0) {
        return IMOABC_ERR_OUTSIDE;
    }
    if (!imoabc_grid_point_free(grid, start) || !imoabc_grid_point_free(grid, goal)) {
        return IMOABC_ERR_BLOCKED;
    }

    boa->cfg = *cfg;
    boa->grid = grid;
    boa->start = start;
    boa->goal = goal;
    boa->start_cell = sy * grid->width + sx;
    boa->goal_cell = gy * grid->width + gx;
    boa->cells = grid->width * grid->height;
    boa->error = IMOABC_OK;
    boa->fill_next = 0;

    boa->dj_count = 0;
    boa->node_count = 0;
    boa->open_count = 0;
    boa->open_peak = 0;
    boa->solution_count = 0;
    boa->expansions = 0;
    boa->heuristic_pops = 0;
    boa->heuristic_done = 0;
    boa->res_hv = 0.0;
    boa->phase = IMOABC_BOA_PHASE_PREPARE;
    return IMOABC_OK;
}

/* ---- exact arithmetic ---------------------------------------------------- */

/* Sign of (s1 + d1 sqrt 2) - (s2 + d2 sqrt 2), exactly. */
static int32_t cmp_len(int32_t s1, int32_t d1, int32_t s2, int32_t d2)
{
    int64_t ds = (int64_t)s1 - (int64_t)s2;
    int64_t dd = (int64_t)d1 - (int64_t)d2;
    int64_t a, b;

    if (ds >= 0 && dd >= 0) {
        return (ds > 0 || dd > 0) ? 1 : 0;
    }
    if (ds <= 0 && dd <= 0) {
        return (ds < 0 || dd < 0) ? -1 : 0;
    }
    /* Opposite signs: compare ds^2 with 2 dd^2; they are never equal for
     * nonzero integers because sqrt 2 is irrational. */
    a = ds * ds;
    b = 2 * dd * dd;
    if (ds > 0) {
        return a > b ? 1 : -1;
    }
    return b > a ? 1 : -1;
}

/* Quantized cost of entering cell c; -1 when the cost is out of range. */
static int64_t cell_cost_q(const imoabc_grid_t *grid, int32_t c)
{
    double v = (double)grid->cost[c];

    if (!(v >= 0.0) || v > IMOABC_BOA_MAX_CELL_COST) {
        return -1;
    }
    return (int64_t)(v * IMOABC_BOA_COST_SCALE + 0.5);
}

imoabc_point_t imoabc_boa_cell_centre(const imoabc_grid_t *grid, int32_t c)
{
    imoabc_point_t p;

    p.x = grid->origin_x + ((double)(c % grid->width) + 0.5) * grid->resolution;
    p.y = grid->origin_y + ((double)(c / grid->width) + 0.5) * grid->resolution;
    return p;
}

/* A robot's radius of k whole cells and a fraction f (grid->margin) blocks
 * the cells within k of an obstacle and keeps f from the rest. Up to half
 * a cell, f leaves every free cell's centre, and every move between the
 * centres of free cells allowed below, free too. Beyond it, a centre next
 * to an obstacle or the map's edge lies within f of it, and so may a move:
 * then both are tested by the rule of path.h itself. */
#define BOA_MARGIN_EXACT 0.5

static int32_t cell_free(const imoabc_grid_t *grid, int32_t cx, int32_t cy)
{
    int32_t c;

    if (cx < 0 || cy < 0 || cx >= grid->width || cy >= grid->height) {
        return 0;
    }
    c = cy * grid->width + cx;
    return grid->blocked[c] == 0 &&
           (grid->margin < BOA_MARGIN_EXACT || imoabc_grid_point_free(grid, imoabc_boa_cell_centre(grid, c)));
}

/* Neighbour of cell (cx, cy) in direction k, or -1 when the move is not
 * allowed: outside, blocked, a diagonal whose side cells are not free, or
 * (with a margin beyond half a cell) a move that collides. */
static int32_t neighbour(const imoabc_grid_t *grid, int32_t cx, int32_t cy, int32_t k)
{
    int32_t nx = cx + k_dx[k], ny = cy + k_dy[k];
    int32_t c = cy * grid->width + cx, n = ny * grid->width + nx;

    if (!cell_free(grid, nx, ny)) {
        return -1;
    }
    if (k >= 4 && (!cell_free(grid, nx, cy) || !cell_free(grid, cx, ny))) {
        return -1;
    }
    if (grid->margin >= BOA_MARGIN_EXACT &&
        !imoabc_segment_free(grid, imoabc_boa_cell_centre(grid, c), imoabc_boa_cell_centre(grid, n))) {
        return -1;
    }
    return n;
}

/* ---- backward Dijkstra (indexed binary heap on cells) -------------------- */

static void dj_set(imoabc_boa_t *boa, int32_t i, int32_t cell)
{
    boa->dj_heap[i] = cell;
    boa->dj_pos[cell] = i;
}

/* The heap's order: least cost first, then (the safest path's tie-break,
 * imoabc_boa_safest_path) the shorter way to the goal. The costs settle as
 * with cost alone, so the heuristic is the same. */
static int32_t dj_before(const imoabc_boa_t *boa, int32_t a, int32_t b)
{
    return boa->h_cost[a] < boa->h_cost[b] ||
           (boa->h_cost[a] == boa->h_cost[b] && boa->dj_len[a] < boa->dj_len[b]);
}

static void dj_up(imoabc_boa_t *boa, int32_t i)
{
    int32_t cell = boa->dj_heap[i];

    /* Bound: i halves every pass. */
    while (i > 0) {
        int32_t parent = (i - 1) / 2;
        if (!dj_before(boa, cell, boa->dj_heap[parent])) {
            break;
        }
        dj_set(boa, i, boa->dj_heap[parent]);
        i = parent;
    }
    dj_set(boa, i, cell);
}

static void dj_down(imoabc_boa_t *boa, int32_t i)
{
    int32_t cell = boa->dj_heap[i];
    int32_t n = boa->dj_count;

    /* Bound: i at least doubles every pass. */
    while (2 * i + 1 < n) {
        int32_t child = 2 * i + 1;
        if (child + 1 < n && dj_before(boa, boa->dj_heap[child + 1], boa->dj_heap[child])) {
            child++;
        }
        if (!dj_before(boa, boa->dj_heap[child], cell)) {
            break;
        }
        dj_set(boa, i, boa->dj_heap[child]);
        i = child;
    }
    dj_set(boa, i, cell);
}

/* Lower (h_cost, dj_len) of cell to (key, len) in the heap's order,
 * inserting the cell when absent; toward says which way that path from
 * cell to the goal leaves it. The heap holds each cell at most once, so it
 * never outgrows its per-cell array. */
static void dj_decrease(imoabc_boa_t *boa, int32_t cell, int64_t key, float len, uint8_t toward)
{
    if (boa->dj_pos[cell] == BOA_DJ_SETTLED || key > boa->h_cost[cell] ||
        (key == boa->h_cost[cell] && !(len < boa->dj_len[cell]))) {
        return;
    }
    boa->dj_len[cell] = len;
    boa->dj_next[cell] = toward;
    boa->h_cost[cell] = key;
    if (boa->dj_pos[cell] == BOA_DJ_ABSENT) {
        dj_set(boa, boa->dj_count, cell);
        boa->dj_count++;
    }
    dj_up(boa, boa->dj_pos[cell]);
}

static int32_t dj_pop(imoabc_boa_t *boa)
{
    int32_t top = boa->dj_heap[0];

    boa->dj_count--;
    if (boa->dj_count > 0) {
        dj_set(boa, 0, boa->dj_heap[boa->dj_count]);
        dj_down(boa, 0);
    }
    boa->dj_pos[top] = BOA_DJ_SETTLED;
    return top;
}

/* ---- open list (binary heap of labels on (f1, f2)) ---------------------- */

static int32_t open_less(const imoabc_boa_open_t *a, const imoabc_boa_open_t *b)
{
    int32_t c = cmp_len(a->f_straight, a->f_diagonal, b->f_straight, b->f_diagonal);

    if (c != 0) {
        return c < 0;
    }
    return a->f_cost_q < b->f_cost_q;
}

static imoabc_status_t open_push(imoabc_boa_t *boa, const imoabc_boa_open_t *e)
{
    int32_t i;

    if (boa->open_count >= boa->cfg.max_open) {
        return IMOABC_ERR_CAPACITY;
    }
    i = boa->open_count++;
    if (boa->open_count > boa->open_peak) {
        boa->open_peak = boa->open_count;
    }
    /* Bound: i halves every pass. */
    while (i > 0) {
        int32_t parent = (i - 1) / 2;
        if (!open_less(e, &boa->open[parent])) {
            break;
        }
        boa->open[i] = boa->open[parent];
        i = parent;
    }
    boa->open[i] = *e;
    return IMOABC_OK;
}

static void open_pop(imoabc_boa_t *boa, imoabc_boa_open_t *out)
{
    imoabc_boa_open_t last;
    int32_t i = 0, n;

    *out = boa->open[0];
    boa->open_count--;
    n = boa->open_count;
    if (n == 0) {
        return;
    }
    last = boa->open[n];
    /* Bound: i at least doubles every pass. */
    while (2 * i + 1 < n) {
        int32_t child = 2 * i + 1;
        if (child + 1 < n && open_less(&boa->open[child + 1], &boa->open[child])) {
            child++;
        }
        if (!open_less(&boa->open[child], &last)) {
            break;
        }
        boa->open[i] = boa->open[child];
        i = child;
    }
    boa->open[i] = last;
}

/* ---- phases --------------------------------------------------------------- */

static imoabc_status_t fail(imoabc_boa_t *boa, imoabc_status_t st)
{
    boa->phase = IMOABC_BOA_PHASE_FAILED;
    boa->error = st;
    return st;
}

/* Octile heuristic of cell c as move counts. */
static void octile(const imoabc_boa_t *boa, int32_t c, int32_t *hs, int32_t *hd)
{
    int32_t w = boa->grid->width;
    int32_t dx = c % w - boa->goal_cell % w;
    int32_t dy = c / w - boa->goal_cell / w;

    dx = dx < 0 ? -dx : dx;
    dy = dy < 0 ? -dy : dy;
    *hd = dx < dy ? dx : dy;
    *hs = (dx < dy ? dy : dx) - *hd;
}

/* Fill an open entry for a label at cell c. */
static void make_label(const imoabc_boa_t *boa, int32_t c, int32_t parent, int32_t gs, int32_t gd,
                       int64_t g2, imoabc_boa_open_t *e)
{
    int32_t hs, hd;

    octile(boa, c, &hs, &hd);
    e->cell = c;
    e->parent = parent;
    e->straight = gs;
    e->diagonal = gd;
    e->cost_q = g2;
    e->f_straight = gs + hs;
    e->f_diagonal = gd + hd;
    e->f_cost_q = g2 + boa->h_cost[c];
}

static imoabc_status_t begin_search(imoabc_boa_t *boa)
{
    boa->heuristic_done = 1;
    imoabc_boa_open_t e;
    int64_t q = cell_cost_q(boa->grid, boa->start_cell);

    if (q < 0) {
        return fail(boa, IMOABC_ERR_INVAL);
    }
    if (boa->h_cost[boa->start_cell] == BOA_INF) {
        boa->phase = IMOABC_BOA_PHASE_DONE;
        return IMOABC_ERR_NO_PATH;
    }
    make_label(boa, boa->start_cell, -1, 0, 0, q, &e);
    boa->phase = IMOABC_BOA_PHASE_SEARCH;
    if (open_push(boa, &e) != IMOABC_OK) {
        return fail(boa, IMOABC_ERR_CAPACITY);
    }
    return IMOABC_OK;
}

static imoabc_status_t step_prepare(imoabc_boa_t *boa)
{
    int64_t budget = (int64_t)boa->cfg.expansions_per_step * BOA_FILL_PER_UNIT;
    int64_t h0 = boa->cfg.cost_heuristic == IMOABC_BOA_H_ZERO ? 0 : BOA_INF;
    int64_t i;

    for (i = 0; i < budget && boa->fill_next < boa->cells; ++i) {
        int32_t c = boa->fill_next++;
        if (boa->grid->blocked[c] == 0 && cell_cost_q(boa->grid, c) < 0) {
            return fail(boa, IMOABC_ERR_INVAL);
        }
        boa->h_cost[c] = h0;
        boa->g2_min[c] = BOA_INF;
        boa->dj_pos[c] = BOA_DJ_ABSENT;
        boa->dj_len[c] = FLT_MAX;
    }
    if (boa->fill_next < boa->cells) {
        return IMOABC_OK;
    }
    if (boa->cfg.cost_heuristic == IMOABC_BOA_H_ZERO) {
        return begin_search(boa);
    }
    boa->phase = IMOABC_BOA_PHASE_HEURISTIC;
    dj_decrease(boa, boa->goal_cell, 0, 0.0f, BOA_NO_MOVE);
    return IMOABC_OK;
}

static imoabc_status_t step_heuristic(imoabc_boa_t *boa)
{
    const imoabc_grid_t *grid = boa->grid;
    int32_t i, k;

    for (i = 0; i < boa->cfg.expansions_per_step && boa->dj_count > 0; ++i) {
        int32_t u = dj_pop(boa);
        int32_t ux = u % grid->width, uy = u / grid->width;
        /* A forward move v -> u costs the cost of u, so u's predecessors
         * get h(u) + cost(u). Moves are symmetric on this graph. */
        int64_t cand = boa->h_cost[u] + cell_cost_q(grid, u);

        boa->heuristic_pops++;
        for (k = 0; k < 8; ++k) {
            int32_t v = neighbour(grid, ux, uy, k);
            if (v >= 0) {
                dj_decrease(boa, v, cand, boa->dj_len[u] + k_move[k], k_back[k]);
            }
        }
    }
    if (boa->dj_count > 0) {
        return IMOABC_OK;
    }
    return begin_search(boa);
}

static imoabc_status_t step_search(imoabc_boa_t *boa)
{
    const imoabc_grid_t *grid = boa->grid;
    int32_t i, k;

    for (i = 0; i < boa->cfg.expansions_per_step && boa->open_count > 0; ++i) {
        imoabc_boa_open_t x;
        int32_t node, cx, cy;

        open_pop(boa, &x);
        if (x.cost_q >= boa->g2_min[x.cell] || x.f_cost_q >= boa->g2_min[boa->goal_cell]) {
            continue;
        }
        boa->g2_min[x.cell] = x.cost_q;
        if (boa->node_count >= boa->cfg.max_nodes) {
            return fail(boa, IMOABC_ERR_CAPACITY);
        }
        node = boa->node_count++;
        boa->nodes[node].cell = x.cell;
        boa->nodes[node].parent = x.parent;
        boa->nodes[node].straight = x.straight;
        boa->nodes[node].diagonal = x.diagonal;
        boa->nodes[node].cost_q = x.cost_q;
        boa->expansions++;
        if (x.cell == boa->goal_cell) {
            if (boa->solution_count >= boa->cfg.max_solutions) {
                return fail(boa, IMOABC_ERR_CAPACITY);
            }
            boa->solutions[boa->solution_count++] = node;
            continue;
        }
        cx = x.cell % grid->width;
        cy = x.cell / grid->width;
        for (k = 0; k < 8; ++k) {
            imoabc_boa_open_t y;
            int32_t t = neighbour(grid, cx, cy, k);
            int64_t g2;

            if (t < 0 || boa->h_cost[t] == BOA_INF) {
                continue;
            }
            g2 = x.cost_q + cell_cost_q(grid, t);
            make_label(boa, t, node, x.straight + (k < 4 ? 1 : 0), x.diagonal + (k < 4 ? 0 : 1),
                       g2, &y);
            if (g2 >= boa->g2_min[t] || y.f_cost_q >= boa->g2_min[boa->goal_cell]) {
                continue;
            }
            if (open_push(boa, &y) != IMOABC_OK) {
                return fail(boa, IMOABC_ERR_CAPACITY);
            }
        }
    }
    if (boa->open_count > 0) {
        return IMOABC_OK;
    }
    boa->phase = IMOABC_BOA_PHASE_DONE;
    return boa->solution_count > 0 ? IMOABC_ERR_DONE : IMOABC_ERR_NO_PATH;
}

imoabc_status_t imoabc_boa_step(imoabc_boa_t *boa)
{
    if (IMOABC_STATE_CHECK(boa) != IMOABC_OK) {
        return IMOABC_STATE_CHECK(boa);
    }
    switch (boa->phase) {
    case IMOABC_BOA_PHASE_PREPARE: return step_prepare(boa);
    case IMOABC_BOA_PHASE_HEURISTIC: return step_heuristic(boa);
    case IMOABC_BOA_PHASE_SEARCH: return step_search(boa);
    case IMOABC_BOA_PHASE_DONE:
        return boa->solution_count > 0 ? IMOABC_ERR_DONE : IMOABC_ERR_NO_PATH;
    case IMOABC_BOA_PHASE_FAILED: return boa->error;
    }
    return IMOABC_ERR_STATE;
}

imoabc_status_t imoabc_boa_run(imoabc_boa_t *boa)
{
    imoabc_status_t st = IMOABC_OK;

    /* Each step makes progress (fills, settles or pops at least one item,
     * or changes phase), and every phase is finite: the loop ends. */
    while (st == IMOABC_OK) {
        st = imoabc_boa_step(boa);
    }
    return st;
}

imoabc_status_t imoabc_boa_safest_path(const imoabc_boa_t *boa, imoabc_path_t *path,
                                       double *cell_cost)
{
    const imoabc_grid_t *grid;
    int32_t c, n = 0, prev = -1, guard;
    int64_t sum;

    if (boa == NULL || path == NULL) {
        return IMOABC_ERR_INVAL;
    }
    if (boa->grid == NULL || !boa->heuristic_done ||
        boa->cfg.cost_heuristic != IMOABC_BOA_H_DIJKSTRA) {
        return IMOABC_ERR_STATE;
    }
    if (boa->h_cost[boa->start_cell] == BOA_INF) {
        return IMOABC_ERR_NO_PATH;
    }
    grid = boa->grid;
    c = boa->start_cell;
    sum = cell_cost_q(grid, c);
    path->pt[n++] = boa->start;
    path->pt[n++] = imoabc_boa_cell_centre(grid, c);
    /* Down the Dijkstra tree: every cell's move was set by a cell settled
     * before it, so the walk ends at the goal within cells moves. */
    for (guard = 0; c != boa->goal_cell && guard < boa->cells; ++guard) {
        int32_t k = boa->dj_next[c];
        if (k >= 8) {
            return IMOABC_ERR_STATE; /* not reached: cannot be with a finite h_cost */
        }
        if (prev >= 0 && k != prev) {
            if (n >= IMOABC_MAX_PATH_POINTS - 2) {
                return IMOABC_ERR_CAPACITY;
            }
            path->pt[n++] = imoabc_boa_cell_centre(grid, c); /* a corner */
        }
        prev = k;
        c += k_dy[k] * grid->width + k_dx[k];
        sum += cell_cost_q(grid, c);
    }
    if (c != boa->goal_cell) {
        return IMOABC_ERR_STATE;
    }
    path->pt[n++] = imoabc_boa_cell_centre(grid, c);
    path->pt[n++] = boa->goal;
    path->count = n;
    if (cell_cost != NULL) {
        *cell_cost = (double)sum / IMOABC_BOA_COST_SCALE;
    }
    return imoabc_boa_finish_path(boa, path);
}
