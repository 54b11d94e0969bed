/*
 * front.c - evaluation, archive, normalisation, Hv record and result view,
 * shared by every planner of the core (see imoabc/front.h).
 */
#include "imoabc/front.h"

#include <math.h>

#include "core/internal.h"
#include "core/operators/operators.h"
#include "imoabc/metrics.h"

void imoabc_front_carve(imoabc_front_t *f, imoabc_arena_t *a, int32_t archive_capacity,
                        int32_t max_iterations)
{
    size_t cap1 = (size_t)IMOABC_ARCHIVE_SLOTS(archive_capacity);

    f->archive.slots = imoabc_arena_take(a, cap1, sizeof(imoabc_path_t), IMOABC_ALIGN);
    f->archive.crowd = imoabc_arena_take(a, cap1, sizeof(double), IMOABC_ALIGN);
    f->archive.order = imoabc_arena_take(a, cap1, sizeof(int32_t), IMOABC_ALIGN);
    f->sorted = imoabc_arena_take(a, cap1, sizeof(imoabc_path_t), IMOABC_ALIGN);
    f->objs = imoabc_arena_take(a, cap1, sizeof(imoabc_objectives_t), IMOABC_ALIGN);
    f->objs_scratch = imoabc_arena_take(a, cap1, sizeof(imoabc_objectives_t), IMOABC_ALIGN);
    f->hv_history = imoabc_arena_take(a, (size_t)max_iterations + 1u, sizeof(double),
                                      IMOABC_ALIGN);
    f->cache.entries = imoabc_arena_take(a, IMOABC_SEG_CACHE_ENTRIES,
                                         sizeof(imoabc_seg_entry_t), IMOABC_ALIGN);
}

imoabc_status_t imoabc_task_check(const imoabc_grid_t *grid, imoabc_point_t start,
                                  imoabc_point_t goal, const imoabc_objectives_t *nadir)
{
    int32_t c;

    if (grid == NULL) {
        return IMOABC_ERR_INVAL;
    }
    if (!grid->finalized) {
        return IMOABC_ERR_STATE;
    }
    if (!isfinite(start.x) || !isfinite(start.y) || !isfinite(goal.x) || !isfinite(goal.y)) {
        return IMOABC_ERR_INVAL;
    }
    if (imoabc_grid_cell_of(grid, start, &c, &c) != 0 ||
        imoabc_grid_cell_of(grid, goal, &c, &c) != 0) {
        return IMOABC_ERR_OUTSIDE;
    }
    if (!imoabc_grid_point_free(grid, start) || !imoabc_grid_point_free(grid, goal)) {
        return IMOABC_ERR_BLOCKED;
    }
    if (start.x == goal.x && start.y == goal.y) {
        return IMOABC_ERR_INVAL; /* nothing to plan */
    }
    if (nadir != NULL &&
        !imoabc_nadir_usable(*nadir, hypot(goal.x - start.x, goal.y - start.y))) {
        return IMOABC_ERR_INVAL; /* a nadir must lie beyond the ideal point (|ST|, 0) */
    }
    if (!imoabc_grid_connected(grid, start, goal)) {
        return IMOABC_ERR_NO_PATH; /* no free region joins them */
    }
    return IMOABC_OK;
}

imoabc_status_t imoabc_init_check(imoabc_status_t cfg_status, const imoabc_grid_t *grid,
                                  const void *buf, imoabc_point_t start, imoabc_point_t goal,
                                  const imoabc_objectives_t *nadir)
{
    if (grid == NULL || buf == NULL) {
        return IMOABC_ERR_INVAL;
    }
    if (cfg_status != IMOABC_OK) {
        return cfg_status;
    }
    return imoabc_task_check(grid, start, goal, nadir);
}

int32_t imoabc_task_start_at_fault(const imoabc_grid_t *grid, imoabc_point_t start,
                                   imoabc_status_t st)
{
    int32_t c;

    return st == IMOABC_ERR_OUTSIDE ? imoabc_grid_cell_of(grid, start, &c, &c) != 0
                                    : !imoabc_grid_point_free(grid, start);
}

size_t imoabc_front_size(int32_t archive_capacity, int32_t max_iterations)
{
    imoabc_arena_t a;
    imoabc_front_t f;

    if (archive_capacity < 2 || archive_capacity > IMOABC_MAX_ARCHIVE || max_iterations < 1 ||
        max_iterations > IMOABC_MAX_ITERATIONS) {
        return 0;
    }
    imoabc_arena_init(&a, NULL, 0);
    imoabc_front_carve(&f, &a, archive_capacity, max_iterations);
    return imoabc_arena_used(&a);
}

imoabc_status_t imoabc_front_setup(imoabc_front_t *f, int32_t archive_capacity,
                                   int32_t max_iterations, imoabc_point_t start,
                                   imoabc_point_t goal, const imoabc_objectives_t *nadir)
{
    imoabc_status_t st;
    double dx = goal.x - start.x, dy = goal.y - start.y;

    st = imoabc_archive_init(&f->archive, f->archive.slots, f->archive.crowd,
                             f->archive.order, archive_capacity);
    if (st == IMOABC_OK) {
        st = imoabc_segcache_init(&f->cache, f->cache.entries, IMOABC_SEG_CACHE_ENTRIES);
    }
    if (st != IMOABC_OK) {
        return st;
    }
    f->sorted_count = 0;
    f->sorted_valid = 0;
    f->hv_history[0] = 0.0;
    f->max_iterations = max_iterations;
    f->ideal.length = sqrt(dx * dx + dy * dy);
    f->ideal.safety = 0.0;
    f->nadir.length = 0.0;
    f->nadir.safety = 0.0;
    if (nadir != NULL) {
        f->nadir = *nadir;
    }
    f->evaluations = 0;
    f->last_inserted = 0;
    return IMOABC_OK;
}

imoabc_status_t imoabc_front_init(imoabc_front_t *f, int32_t archive_capacity,
                                  int32_t max_iterations, imoabc_point_t start,
                                  imoabc_point_t goal, const imoabc_objectives_t *nadir,
                                  void *buf, size_t len)
{
    imoabc_arena_t a;
    double dx = goal.x - start.x, dy = goal.y - start.y;

    if (f == NULL || buf == NULL || max_iterations < 1 || archive_capacity < 2 ||
        !isfinite(hypot(dx, dy))) {
        return IMOABC_ERR_INVAL; /* also a NaN or infinite start or goal */
    }
    if (archive_capacity > IMOABC_MAX_ARCHIVE || max_iterations > IMOABC_MAX_ITERATIONS) {
        return IMOABC_ERR_CAPACITY;
    }
    imoabc_arena_init(&a, buf, len);
    imoabc_front_carve(f, &a, archive_capacity, max_iterations);
    if (imoabc_arena_failed(&a)) {
        return IMOABC_ERR_NOMEM;
    }
    return imoabc_front_setup(f, archive_capacity, max_iterations, start, goal, nadir);
}

imoabc_status_t imoabc_front_offer(imoabc_front_t *f, const imoabc_path_t *path)
{
    int32_t inserted = 0;
    imoabc_status_t st;

    f->sorted_valid = 0;
    st = imoabc_archive_offer(&f->archive, path, &inserted);
    f->last_inserted = st == IMOABC_OK && inserted;
    return st;
}

imoabc_status_t imoabc_front_evaluate(imoabc_front_t *f, const imoabc_grid_t *grid,
                                      imoabc_path_t *path, imoabc_seg_summary_t *sums)
{
    imoabc_status_t st = sums != NULL ? imoabc_path_evaluate_summed(grid, path, &f->cache, sums)
                                      : imoabc_path_evaluate_cached(grid, path, &f->cache);

    f->evaluations += 1;
    if (st != IMOABC_OK) {
        return st;
    }
    return imoabc_front_offer(f, path);
}

imoabc_status_t imoabc_front_offer_summed(imoabc_front_t *f, imoabc_path_t *path,
                                          const imoabc_seg_summary_t *sums)
{
    imoabc_path_objectives(path, sums);
    f->evaluations += 1;
    return imoabc_front_offer(f, path);
}

imoabc_objectives_t imoabc_nadir_from_worst(double ideal_length, double worst_length,
                                            double worst_safety)
{
    imoabc_objectives_t n;

    n.length = fmax(1.1 * worst_length, ideal_length * 1.1 + 1e-9);
    n.safety = fmax(1.1 * worst_safety, 1.0);
    return n;
}

void imoabc_front_set_nadir_from_worst(imoabc_front_t *f, double worst_length,
                                       double worst_safety)
{
    f->nadir = imoabc_nadir_from_worst(f->ideal.length, worst_length, worst_safety);
}

double imoabc_hv_normalised(imoabc_objectives_t *objs, int32_t n, imoabc_objectives_t ideal,
                            imoabc_objectives_t nadir, imoabc_objectives_t *scratch)
{
    imoabc_objectives_t ref;
    double hv = 0.0;
    int32_t i;

    ref.length = 1.0;
    ref.safety = 1.0;
    if (n == 0 || imoabc_normalize(objs, n, ideal, nadir, objs) != IMOABC_OK) {
        return 0.0;
    }
    /* The ideal point bounds every feasible path from below (|ST|, 0), so a
     * normalised value below 0 is rounding (a straight path's summed length a
     * few ulps under |ST|); left as is it lifts Hv above 1. */
    for (i = 0; i < n; ++i) {
        objs[i].length = objs[i].length < 0.0 ? 0.0 : objs[i].length;
        objs[i].safety = objs[i].safety < 0.0 ? 0.0 : objs[i].safety;
    }
    if (imoabc_hypervolume(objs, n, ref, scratch, &hv) != IMOABC_OK) {
        return 0.0;
    }
    return hv;
}

double imoabc_front_hv_points(const imoabc_objectives_t *objs, int32_t n,
                              imoabc_objectives_t ideal, imoabc_objectives_t nadir,
                              imoabc_objectives_t *work)
{
    int32_t i;

    if (objs == NULL || work == NULL || n < 1) {
        return 0.0;
    }
    for (i = 0; i < n; ++i) {
        work[i] = objs[i];
    }
    return imoabc_hv_normalised(work, n, ideal, nadir, work + n);
}

double imoabc_front_hv(imoabc_front_t *f)
{
    int32_t i, n = f->archive.count;

    for (i = 0; i < n; ++i) {
        f->objs[i] = f->archive.slots[i].obj;
    }
    return imoabc_hv_normalised(f->objs, n, f->ideal, f->nadir, f->objs_scratch);
}

void imoabc_front_record(imoabc_front_t *f, int32_t iteration)
{
    if (iteration >= 0 && iteration <= f->max_iterations) {
        f->hv_history[iteration] = imoabc_front_hv(f);
    }
}

/* The archive sorted by length (insertion sort; n <= capacity). */
static void sort_archive(imoabc_front_t *f)
{
    int32_t i, n = f->archive.count;

    for (i = 0; i < n; ++i) {
        int32_t j = i;
        const imoabc_path_t *p = &f->archive.slots[i];
        while (j > 0 && f->sorted[j - 1].obj.length > p->obj.length) {
            imoabc_path_copy(&f->sorted[j], &f->sorted[j - 1]);
            --j;
        }
        imoabc_path_copy(&f->sorted[j], p);
    }
    f->sorted_count = n;
    f->sorted_valid = 1;
}

imoabc_status_t imoabc_front_result(imoabc_front_t *f, int32_t iterations, int32_t recorded,
                                    imoabc_result_t *res)
{
    int32_t i;

    if (f == NULL || res == NULL || iterations < 0 || iterations > f->max_iterations) {
        return IMOABC_ERR_INVAL;
    }
    if (!f->sorted_valid) {
        sort_archive(f);
    }
    res->paths = f->sorted;
    res->count = f->sorted_count;
    res->knee = -1;
    res->iterations = iterations;
    res->evaluations = f->evaluations;
    res->hv_history = f->hv_history;
    res->ideal = f->ideal;
    res->nadir = f->nadir;
    if (!recorded) {
        /* Stopped before this iteration's record (a deadline in the
         * initialisation): the history ends on the Hv of what there is, so
         * that it agrees with the result's. */
        f->hv_history[iterations] = imoabc_front_hv(f);
    }
    res->hypervolume = f->hv_history[iterations];
    if (res->count > 0) {
        for (i = 0; i < res->count; ++i) {
            f->objs[i] = f->sorted[i].obj;
        }
        if (imoabc_knee(f->objs, res->count, f->ideal, f->nadir, &res->knee) != IMOABC_OK) {
            res->knee = 0;
        }
    }
    return IMOABC_OK;
}
