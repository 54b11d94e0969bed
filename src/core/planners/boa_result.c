/*
 * boa_result.c - what a BOA* search hands back (see boa.h): its statistics,
 * each solution as cells and as a polyline, the re-evaluated front, and the
 * result and progress read-outs every search of the core offers.
 */
#include "imoabc/boa.h"

#include <math.h>
#include <stdint.h>

#include "core/internal.h"
#include "core/planners/boa_internal.h"
#include "imoabc/metrics.h"

imoabc_status_t imoabc_boa_stats(const imoabc_boa_t *boa, imoabc_boa_stats_t *res)
{
    if (res == NULL || IMOABC_STATE_CHECK(boa) != IMOABC_OK) {
        return res == NULL ? IMOABC_ERR_INVAL : IMOABC_STATE_CHECK(boa);
    }
    res->solutions = boa->solution_count;
    res->complete = boa->phase == IMOABC_BOA_PHASE_DONE;
    res->phase = boa->phase;
    res->expansions = boa->expansions;
    res->heuristic_pops = boa->heuristic_pops;
    res->nodes_used = boa->node_count;
    res->open_peak = boa->open_peak;
    res->error = boa->error;
    return IMOABC_OK;
}

/* ---- solutions ------------------------------------------------------------ */

static imoabc_status_t check_index(const imoabc_boa_t *boa, int32_t index)
{
    if (IMOABC_STATE_CHECK(boa) != IMOABC_OK) {
        return IMOABC_STATE_CHECK(boa);
    }
    if (index < 0 || index >= boa->solution_count) {
        return IMOABC_ERR_INVAL;
    }
    return IMOABC_OK;
}

/* Cells on the chain ending at node; 0 when the chain is broken. */
static int32_t chain_length(const imoabc_boa_t *boa, int32_t node)
{
    int32_t n = 0;

    /* Bound: a chain visits each pool node at most once. */
    while (node >= 0 && n <= boa->node_count) {
        n++;
        node = boa->nodes[node].parent;
    }
    return node < 0 ? n : 0;
}

imoabc_status_t imoabc_boa_solution(const imoabc_boa_t *boa, int32_t index,
                                    imoabc_boa_solution_t *sol)
{
    imoabc_status_t st = check_index(boa, index);
    const imoabc_boa_node_t *n;

    if (st != IMOABC_OK) {
        return st;
    }
    if (sol == NULL) {
        return IMOABC_ERR_INVAL;
    }
    n = &boa->nodes[boa->solutions[index]];
    sol->straight = n->straight;
    sol->diagonal = n->diagonal;
    sol->cells = chain_length(boa, boa->solutions[index]);
    sol->obj.length = ((double)n->straight + 1.41421356237309504880 * (double)n->diagonal) *
                      boa->grid->resolution;
    sol->obj.safety = (double)n->cost_q / IMOABC_BOA_COST_SCALE;
    return IMOABC_OK;
}

imoabc_status_t imoabc_boa_solution_cells(const imoabc_boa_t *boa, int32_t index,
                                          int32_t *cells, int32_t cap, int32_t *count)
{
    imoabc_status_t st = check_index(boa, index);
    int32_t n, node, i;

    if (st != IMOABC_OK) {
        return st;
    }
    if (count == NULL || (cells == NULL && cap > 0) || cap < 0) {
        return IMOABC_ERR_INVAL;
    }
    node = boa->solutions[index];
    n = chain_length(boa, node);
    *count = n;
    if (n == 0) {
        return IMOABC_ERR_STATE; /* a broken chain: the state was overwritten */
    }
    if (n > cap || cells == NULL) {
        return IMOABC_ERR_CAPACITY;
    }
    for (i = n - 1; i >= 0; --i) {
        cells[i] = boa->nodes[node].cell;
        node = boa->nodes[node].parent;
    }
    return IMOABC_OK;
}

/* 1 when p lies on segment a-b (within a tolerance relative to the cell
 * size), so that dropping p changes neither the path's cells nor its
 * length. */
static int32_t on_segment(imoabc_point_t a, imoabc_point_t p, imoabc_point_t b, double res)
{
    double abx = b.x - a.x, aby = b.y - a.y;
    double apx = p.x - a.x, apy = p.y - a.y;
    double cross = abx * apy - aby * apx;
    double tol = 1e-9 * res * res;

    if (cross > tol || cross < -tol) {
        return 0;
    }
    return apx * (b.x - p.x) + apy * (b.y - p.y) >= -tol;
}

/* Remove point i of path (0 < i < count - 1). */
static void drop_point(imoabc_path_t *path, int32_t i)
{
    int32_t j;

    for (j = i; j + 1 < path->count; ++j) {
        path->pt[j] = path->pt[j + 1];
    }
    path->count--;
}

imoabc_status_t imoabc_boa_solution_path(const imoabc_boa_t *boa, int32_t index,
                                         imoabc_path_t *path)
{
    imoabc_status_t st = check_index(boa, index);
    const imoabc_grid_t *grid;
    int32_t node, prev_dir = -1, n = 0, i, w;

    if (st != IMOABC_OK) {
        return st;
    }
    if (path == NULL) {
        return IMOABC_ERR_INVAL;
    }
    grid = boa->grid;
    w = grid->width;
    node = boa->solutions[index];
    if (chain_length(boa, node) == 0) {
        return IMOABC_ERR_STATE;
    }

    /* Walk goal -> start, writing points in reverse: the goal point, then
     * the cell centres where the move direction changes (and the two end
     * cells), then the start point. */
    path->pt[n++] = boa->goal;
    /* Bound: the chain is finite (chain_length checked it). */
    while (node >= 0) {
        int32_t parent = boa->nodes[node].parent;
        int32_t c = boa->nodes[node].cell;
        int32_t dir = -1;

        if (parent >= 0) {
            int32_t pc = boa->nodes[parent].cell;
            dir = (c / w - pc / w + 1) * 3 + (c % w - pc % w + 1);
        }
        if (dir != prev_dir || parent < 0 || prev_dir < 0) {
            if (n >= IMOABC_MAX_PATH_POINTS - 1) {
                return IMOABC_ERR_CAPACITY;
            }
            path->pt[n++] = imoabc_boa_cell_centre(grid, c);
        }
        prev_dir = dir;
        node = parent;
    }
    path->pt[n++] = boa->start;
    path->count = n;
    for (i = 0; i < n / 2; ++i) {
        imoabc_point_t t = path->pt[i];
        path->pt[i] = path->pt[n - 1 - i];
        path->pt[n - 1 - i] = t;
    }

    return imoabc_boa_finish_path(boa, path);
}

imoabc_status_t imoabc_boa_finish_path(const imoabc_boa_t *boa, imoabc_path_t *path)
{
    const imoabc_grid_t *grid = boa->grid;

    /* The end cells' centres are dropped when the exact start or goal lies on
     * the same straight run (or on the centre itself). */
    if (path->count > 2 && on_segment(path->pt[0], path->pt[1], path->pt[2], grid->resolution)) {
        drop_point(path, 1);
    }
    if (path->count > 2 &&
        on_segment(path->pt[path->count - 3], path->pt[path->count - 2],
                   path->pt[path->count - 1], grid->resolution)) {
        drop_point(path, path->count - 2);
    }
    /* The first and last segments leave the cell graph: check them before
     * the full evaluation so the error says what is wrong. */
    if (!imoabc_segment_free(grid, path->pt[0], path->pt[1]) ||
        !imoabc_segment_free(grid, path->pt[path->count - 2], path->pt[path->count - 1])) {
        return IMOABC_ERR_COLLISION;
    }
    return imoabc_path_evaluate(grid, path);
}

/* Lexicographic (length, safety) order. */
static int32_t obj_before(const imoabc_objectives_t *a, const imoabc_objectives_t *b)
{
    if (a->length != b->length) {
        return a->length < b->length;
    }
    return a->safety < b->safety;
}

imoabc_status_t imoabc_boa_front(const imoabc_boa_t *boa, imoabc_path_t *paths, int32_t cap,
                                 int32_t *count)
{
    int32_t i, j, kept = 0;
    double best_safety = 0.0;

    if (boa == NULL || count == NULL || cap < 0 || (paths == NULL && cap > 0)) {
        return IMOABC_ERR_INVAL;
    }
    if (boa->grid == NULL) {
        return IMOABC_ERR_STATE;
    }
    *count = 0;
    if (boa->solution_count > cap) {
        return IMOABC_ERR_CAPACITY;
    }
    for (i = 0; i < boa->solution_count; ++i) {
        imoabc_status_t st = imoabc_boa_solution_path(boa, i, &paths[i]);
        if (st != IMOABC_OK) {
            return st;
        }
    }
    /* Insertion sort by (length, safety): BOA* found them by grid length,
     * and the polylines add the same start and goal offsets, so this is
     * near-sorted and costs about one pass. Bound: n^2 in the worst case. */
    for (i = 1; i < boa->solution_count; ++i) {
        for (j = i; j > 0 && obj_before(&paths[j].obj, &paths[j - 1].obj); --j) {
            imoabc_path_t t = paths[j];
            paths[j] = paths[j - 1];
            paths[j - 1] = t;
        }
    }
    /* In that order a member is dominated (or repeats an earlier member's
     * objectives) exactly when some earlier member is at least as safe. */
    for (i = 0; i < boa->solution_count; ++i) {
        if (i == 0 || paths[i].obj.safety < best_safety) {
            best_safety = paths[i].obj.safety;
            if (kept != i) {
                paths[kept] = paths[i];
            }
            kept++;
        }
    }
    *count = kept;
    return IMOABC_OK;
}

/* ---- the read-outs every search offers ------------------------------------ */

imoabc_status_t imoabc_boa_result(imoabc_boa_t *boa, imoabc_result_t *res)
{
    imoabc_status_t st;
    double worst_length = 0.0, worst_safety = 0.0;
    int32_t i, n = 0;

    if (res == NULL || IMOABC_STATE_CHECK(boa) != IMOABC_OK) {
        return res == NULL ? IMOABC_ERR_INVAL : IMOABC_STATE_CHECK(boa);
    }
    st = imoabc_boa_front(boa, boa->res_paths, boa->cfg.max_solutions, &n);
    if (st != IMOABC_OK) {
        return st;
    }
    res->paths = boa->res_paths;
    res->count = n;
    res->iterations = 0;
    res->evaluations = boa->expansions;
    res->ideal.length = hypot(boa->goal.x - boa->start.x, boa->goal.y - boa->start.y);
    res->ideal.safety = 0.0;
    for (i = 0; i < n; ++i) {
        worst_length = fmax(worst_length, boa->res_paths[i].obj.length);
        worst_safety = fmax(worst_safety, boa->res_paths[i].obj.safety);
    }
    res->nadir = boa->cfg.has_nadir
                     ? boa->cfg.nadir
                     : imoabc_nadir_from_worst(res->ideal.length, worst_length, worst_safety);
    for (i = 0; i < n; ++i) {
        boa->res_objs[i] = boa->res_paths[i].obj;
    }
    boa->res_hv = imoabc_hv_normalised(boa->res_objs, n, res->ideal, res->nadir,
                                       boa->res_scratch);
    res->hypervolume = boa->res_hv;
    res->hv_history = &boa->res_hv;
    res->knee = -1;
    if (n > 0) {
        for (i = 0; i < n; ++i) {
            boa->res_objs[i] = boa->res_paths[i].obj;
        }
        if (imoabc_knee(boa->res_objs, n, res->ideal, res->nadir, &res->knee) != IMOABC_OK) {
            res->knee = 0;
        }
    }
    return IMOABC_OK;
}

imoabc_status_t imoabc_boa_progress(const imoabc_boa_t *boa, imoabc_progress_t *p)
{
    if (p == NULL || IMOABC_STATE_CHECK(boa) != IMOABC_OK) {
        return p == NULL ? IMOABC_ERR_INVAL : IMOABC_STATE_CHECK(boa);
    }
    switch (boa->phase) {
    case IMOABC_BOA_PHASE_SEARCH: p->phase = IMOABC_PHASE_SEARCH; break;
    case IMOABC_BOA_PHASE_DONE:
    case IMOABC_BOA_PHASE_FAILED: p->phase = IMOABC_PHASE_DONE; break;
    default: p->phase = IMOABC_PHASE_INIT; break;
    }
    p->iteration = 0;
    p->evaluations = boa->expansions;
    p->archive_count = boa->solution_count;
    p->error = boa->phase == IMOABC_BOA_PHASE_FAILED ? boa->error : IMOABC_OK;
    if (boa->phase == IMOABC_BOA_PHASE_DONE && boa->solution_count == 0) {
        p->error = IMOABC_ERR_NO_PATH;
    }
    return IMOABC_OK;
}
