/*
 * archive.c - the bounded archive of mutually non-dominated paths.
 *
 * Invariant kept between calls: order[0..count) holds the slot indices of the
 * members sorted by length ascending. Because members are mutually
 * non-dominated, lengths are then strictly increasing and safeties strictly
 * decreasing, so one order serves both objectives of the crowding distance
 * and pruning needs no sort. Slots themselves are unordered, which keeps path
 * copies (each up to IMOABC_MAX_PATH_POINTS points) to one per change.
 *
 * Core rules: no heap, no I/O, libm only, loops bounded by count or capacity.
 */
#include <math.h>
#include <stddef.h>

#include "imoabc/archive.h"
#include "imoabc/config.h"

/* Objectives closer than this, relative to the larger magnitude, are the
 * same solution: the planner's operators often rebuild a path it has seen. */
#define ARCHIVE_DUP_REL 1e-9

static int rel_equal(double x, double y)
{
    double mag = fmax(fabs(x), fabs(y));
    return fabs(x - y) <= ARCHIVE_DUP_REL * mag;
}

static int is_duplicate(const imoabc_objectives_t *a, const imoabc_objectives_t *b)
{
    return rel_equal(a->length, b->length) && rel_equal(a->safety, b->safety);
}

/* Pareto dominance for minimisation, the same relation as imoabc_dominates
 * in path.c; kept here as a static so the hot loop inlines it and this
 * module links without path.c. */
static int dominates(const imoabc_objectives_t *a, const imoabc_objectives_t *b)
{
    return a->length <= b->length && a->safety <= b->safety &&
           (a->length < b->length || a->safety < b->safety);
}

static int archive_valid(const imoabc_archive_t *ar)
{
    return ar->slots != NULL && ar->crowd != NULL && ar->order != NULL &&
           ar->capacity >= 2 && ar->capacity <= IMOABC_MAX_ARCHIVE && ar->count >= 0 &&
           ar->count <= ar->capacity;
}

imoabc_status_t imoabc_archive_init(imoabc_archive_t *ar, imoabc_path_t *slots,
                                    double *crowd, int32_t *order, int32_t capacity)
{
    if (ar == NULL || slots == NULL || crowd == NULL || order == NULL || capacity < 2) {
        return IMOABC_ERR_INVAL;
    }
    if (capacity > IMOABC_MAX_ARCHIVE) {
        return IMOABC_ERR_CAPACITY;
    }
    ar->slots = slots;
    ar->crowd = crowd;
    ar->order = order;
    ar->capacity = capacity;
    ar->count = 0;
    return IMOABC_OK;
}

void imoabc_archive_clear(imoabc_archive_t *ar)
{
    if (ar != NULL) {
        ar->count = 0;
    }
}

/* Remove every member the candidate dominates. crowd[] serves as the map
 * from old to new slot index (-1 for removed; small integers are exact in a
 * double). Holes are filled from the back, one path copy per hole. */
static void remove_dominated(imoabc_archive_t *ar, const imoabc_objectives_t *c)
{
    double *remap = ar->crowd;
    int32_t n = ar->count;
    int32_t kept = 0;
    int32_t lo = 0;
    int32_t hi = n - 1;
    int32_t i;

    for (i = 0; i < n; ++i) {
        if (dominates(c, &ar->slots[i].obj)) {
            remap[i] = -1.0;
        } else {
            remap[i] = (double)i;
        }
    }
    /* Each pass moves lo up and hi down, so at most n passes. */
    while (lo < hi) {
        while (lo < hi && remap[lo] >= 0.0) {
            ++lo;
        }
        while (hi > lo && remap[hi] < 0.0) {
            --hi;
        }
        if (lo >= hi) {
            break;
        }
        imoabc_path_copy(&ar->slots[lo], &ar->slots[hi]);
        remap[hi] = (double)lo;
        ++lo;
        --hi;
    }
    for (i = 0; i < n; ++i) {
        double r = remap[ar->order[i]];
        if (r >= 0.0) {
            ar->order[kept] = (int32_t)r;
            ++kept;
        }
    }
    ar->count = kept;
}

static const imoabc_objectives_t *member_obj(const imoabc_archive_t *ar,
                                             const imoabc_path_t *cand, int32_t slot)
{
    return slot == ar->capacity ? &cand->obj : &ar->slots[slot].obj;
}

/* Insert slot id into order[0..n) at its length rank; returns the position.
 * Lengths in the archive are strictly increasing and the candidate's length
 * equals none of them (that would be a duplicate or a dominance). */
static int32_t order_insert(imoabc_archive_t *ar, const imoabc_path_t *cand, int32_t n,
                            int32_t slot)
{
    int32_t lo = 0;
    int32_t hi = n;
    int32_t i;
    double len = cand->obj.length;

    while (lo < hi) { /* binary search, log2(n) + 1 passes */
        int32_t mid = lo + (hi - lo) / 2;
        if (member_obj(ar, cand, ar->order[mid])->length < len) {
            lo = mid + 1;
        } else {
            hi = mid;
        }
    }
    for (i = n; i > lo; --i) {
        ar->order[i] = ar->order[i - 1];
    }
    ar->order[lo] = slot;
    return lo;
}

/* NSGA-II crowding of the n (>= 3) members in order[0..n) into crowd[pos].
 * Sorted by length ascending, the set is sorted by safety descending, so the
 * neighbours along both objectives are the same two members. */
static void crowding(imoabc_archive_t *ar, const imoabc_path_t *cand, int32_t n)
{
    const imoabc_objectives_t *first = member_obj(ar, cand, ar->order[0]);
    const imoabc_objectives_t *last = member_obj(ar, cand, ar->order[n - 1]);
    double range_l = last->length - first->length;
    double range_s = first->safety - last->safety;
    int32_t p;

    ar->crowd[0] = HUGE_VAL;
    ar->crowd[n - 1] = HUGE_VAL;
    for (p = 1; p < n - 1; ++p) {
        const imoabc_objectives_t *prev = member_obj(ar, cand, ar->order[p - 1]);
        const imoabc_objectives_t *next = member_obj(ar, cand, ar->order[p + 1]);
        double d = 0.0;
        if (range_l > 0.0) {
            d += (next->length - prev->length) / range_l;
        }
        if (range_s > 0.0) {
            d += (prev->safety - next->safety) / range_s;
        }
        ar->crowd[p] = d;
    }
}

/* The archive is full and the candidate belongs on the front: rank all
 * capacity + 1, drop the most crowded interior one. The candidate is never
 * copied unless it survives. */
static int32_t insert_with_prune(imoabc_archive_t *ar, const imoabc_path_t *cand)
{
    int32_t cap = ar->capacity;
    int32_t n = cap + 1;
    int32_t pc = order_insert(ar, cand, cap, cap);
    int32_t victim = -1;
    double best = HUGE_VAL;
    int32_t p;
    int32_t slot;

    crowding(ar, cand, n);
    /* The candidate loses ties, so equally crowded incumbents do not churn. */
    if (pc > 0 && pc < n - 1) {
        victim = pc;
        best = ar->crowd[pc];
    }
    for (p = 1; p < n - 1; ++p) {
        if (ar->crowd[p] < best) {
            best = ar->crowd[p];
            victim = p;
        }
    }
    if (victim < 0) {
        victim = (pc == 1) ? 2 : 1; /* unreachable with finite crowding */
    }
    slot = ar->order[victim];
    if (slot != cap) {
        imoabc_path_copy(&ar->slots[slot], cand);
        ar->order[pc] = slot;
    }
    for (p = victim; p < n - 1; ++p) {
        ar->order[p] = ar->order[p + 1];
    }
    return slot != cap;
}

imoabc_status_t imoabc_archive_offer(imoabc_archive_t *ar, const imoabc_path_t *path,
                                     int32_t *inserted)
{
    const imoabc_objectives_t *c;
    int32_t ndom = 0;
    int32_t i;

    if (ar == NULL || path == NULL || inserted == NULL || !archive_valid(ar)) {
        return IMOABC_ERR_INVAL;
    }
    c = &path->obj;
    if (path->count < 2 || path->count > IMOABC_MAX_PATH_POINTS || !isfinite(c->length) ||
        !isfinite(c->safety) || c->length < 0.0 || c->safety < 0.0) {
        return IMOABC_ERR_INVAL;
    }
    *inserted = 0;
    for (i = 0; i < ar->count; ++i) {
        const imoabc_objectives_t *m = &ar->slots[i].obj;
        if (is_duplicate(m, c) || dominates(m, c)) {
            return IMOABC_OK;
        }
        if (dominates(c, m)) {
            ++ndom;
        }
    }
    if (ndom > 0) {
        remove_dominated(ar, c);
    }
    if (ar->count < ar->capacity) {
        imoabc_path_copy(&ar->slots[ar->count], path);
        (void)order_insert(ar, path, ar->count, ar->count);
        ar->count += 1;
        *inserted = 1;
    } else {
        *inserted = insert_with_prune(ar, path);
    }
    return IMOABC_OK;
}

imoabc_status_t imoabc_archive_extremes(const imoabc_archive_t *ar, int32_t *longest,
                                        int32_t *least_safe)
{
    int32_t i;
    int32_t il = 0;
    int32_t is = 0;

    if (ar == NULL || longest == NULL || least_safe == NULL || !archive_valid(ar)) {
        return IMOABC_ERR_INVAL;
    }
    if (ar->count == 0) {
        return IMOABC_ERR_STATE;
    }
    /* A plain scan rather than the order ends: it needs no invariant. */
    for (i = 1; i < ar->count; ++i) {
        if (ar->slots[i].obj.length > ar->slots[il].obj.length) {
            il = i;
        }
        if (ar->slots[i].obj.safety > ar->slots[is].obj.safety) {
            is = i;
        }
    }
    *longest = il;
    *least_safe = is;
    return IMOABC_OK;
}
