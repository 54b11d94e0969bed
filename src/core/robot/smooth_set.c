/*
 * smooth_set.c - a Pareto set evaluated on its smoothed curves and filtered
 * again (imoabc/smooth.h, docs/smoothing.md "Objectives on the curves").
 *
 * The objectives are the curves' own (smooth.c evaluates the samples by the
 * planners' traversal and joint-cell rule); this file lays the curves over
 * one pool of samples and keeps the members no other member's curve
 * dominates. Work: count smoothings, then count^2 dominance tests and an
 * insertion sort of the members left (count <= IMOABC_MAX_ARCHIVE in any
 * planner's result).
 */
#include "imoabc/smooth.h"

#include <math.h>
#include <stddef.h>

imoabc_status_t imoabc_curve_set_init(imoabc_curve_set_t *set, imoabc_curve_t *curves,
                                      int32_t *order, imoabc_objectives_t *obj,
                                      int32_t capacity, imoabc_sample_t *pool,
                                      int64_t pool_samples)
{
    if (set == NULL || curves == NULL || order == NULL || obj == NULL || pool == NULL ||
        capacity < 1 || pool_samples < 2) {
        return IMOABC_ERR_INVAL;
    }
    set->curve = curves;
    set->order = order;
    set->obj = obj;
    set->capacity = capacity;
    set->pool = pool;
    set->pool_samples = pool_samples;
    set->count = set->kept = 0;
    set->used = 0;
    set->blends = set->shrunk = set->corners_kept = 0;
    return IMOABC_OK;
}

imoabc_status_t imoabc_smooth_set_bound(const imoabc_grid_t *grid,
                                        const imoabc_smooth_config_t *cfg,
                                        const imoabc_path_t *paths, int32_t count,
                                        int64_t *samples)
{
    int64_t total = 0;
    int32_t i;

    if (paths == NULL || samples == NULL || count < 1) {
        return IMOABC_ERR_INVAL;
    }
    for (i = 0; i < count; ++i) {
        int32_t n;
        imoabc_status_t st = imoabc_smooth_bound(grid, cfg, &paths[i], &n);
        if (st != IMOABC_OK) {
            return st;
        }
        total += n;
    }
    *samples = total;
    return IMOABC_OK;
}

/* 1 when member j removes member i: its objectives dominate i's, or equal
 * them and j comes first. */
static int32_t removes(const imoabc_objectives_t *obj, int32_t j, int32_t i)
{
    const imoabc_objectives_t *a = &obj[j], *b = &obj[i];

    if (a->length == b->length && a->safety == b->safety) {
        return j < i;
    }
    return imoabc_dominates(a, b);
}

/* 1 when member a goes before member b: shorter, then safer, then first. */
static int32_t before(const imoabc_objectives_t *obj, int32_t a, int32_t b)
{
    if (obj[a].length != obj[b].length) {
        return obj[a].length < obj[b].length;
    }
    if (obj[a].safety != obj[b].safety) {
        return obj[a].safety < obj[b].safety;
    }
    return a < b;
}

imoabc_status_t imoabc_pareto_filter(const imoabc_objectives_t *obj, int32_t n, int32_t *order,
                                     int32_t *kept)
{
    int32_t i, j, m = 0;

    if (obj == NULL || order == NULL || kept == NULL || n < 0) {
        return IMOABC_ERR_INVAL;
    }
    for (i = 0; i < n; ++i) {
        if (!isfinite(obj[i].length) || !isfinite(obj[i].safety)) {
            return IMOABC_ERR_INVAL;
        }
    }
    for (i = 0; i < n; ++i) {
        int32_t out = 0;
        for (j = 0; j < n && !out; ++j) {
            out = j != i && removes(obj, j, i);
        }
        if (!out) {
            /* Insert i among the m kept so far, in order. */
            int32_t k = m;
            while (k > 0 && before(obj, i, order[k - 1])) {
                order[k] = order[k - 1];
                --k;
            }
            order[k] = i;
            ++m;
        }
    }
    *kept = m;
    return IMOABC_OK;
}

static imoabc_status_t set_fail(imoabc_curve_set_t *set, int32_t at, imoabc_status_t st)
{
    set->count = at;
    set->kept = 0;
    return st;
}

imoabc_status_t imoabc_smooth_set(const imoabc_grid_t *grid, const imoabc_smooth_config_t *cfg,
                                  const imoabc_path_t *paths, int32_t count,
                                  imoabc_segcache_t *cache, imoabc_curve_set_t *set)
{
    int32_t i, k;
    imoabc_status_t st;

    if (set == NULL || set->curve == NULL || set->order == NULL || set->obj == NULL ||
        set->pool == NULL || set->capacity < 1 || set->pool_samples < 2) {
        return IMOABC_ERR_INVAL;
    }
    set->used = 0;
    set->blends = set->shrunk = set->corners_kept = 0;
    if (paths == NULL || count < 1) {
        return set_fail(set, 0, IMOABC_ERR_INVAL);
    }
    if (count > set->capacity) {
        return set_fail(set, 0, IMOABC_ERR_CAPACITY);
    }
    for (i = 0; i < count; ++i) {
        imoabc_curve_t *c = &set->curve[i];
        int64_t room = set->pool_samples - set->used;
        if (room < 2) {
            return set_fail(set, i, IMOABC_ERR_CAPACITY);
        }
        /* The rest of the pool, then only what the curve took. */
        st = imoabc_curve_init(c, set->pool + set->used,
                               room > INT32_MAX ? INT32_MAX : (int32_t)room);
        if (st == IMOABC_OK) {
            st = imoabc_smooth_path(grid, cfg, &paths[i], cache, c);
        }
        if (st != IMOABC_OK) {
            return set_fail(set, i, st);
        }
        c->capacity = c->count;
        set->used += c->count;
        set->obj[i] = c->obj;
    }
    set->count = count;
    st = imoabc_pareto_filter(set->obj, count, set->order, &set->kept);
    if (st != IMOABC_OK) {
        return set_fail(set, count, st);
    }
    for (k = 0; k < set->kept; ++k) {
        const imoabc_curve_t *c = &set->curve[set->order[k]];
        set->obj[k] = c->obj;
        set->blends += c->blends;
        set->shrunk += c->shrunk;
        set->corners_kept += c->kept;
    }
    return IMOABC_OK;
}
