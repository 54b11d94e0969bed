/*
 * metrics.c - normalisation, exact 2-D hypervolume, set coverage, knee, RPI
 * (paper 4.2, eqs. 3.1, 4.1-4.3).
 *
 * Core rules: no heap, no I/O, libm only, every loop bounded by an argument
 * count, no recursion. Sorting is in place in the caller's scratch.
 */
#include <math.h>
#include <stddef.h>

#include "imoabc/metrics.h"

#include "imoabc/grid.h"

/* Below this many points insertion sort beats heapsort; above it heapsort
 * keeps the worst case at O(n log n) for large unions of fronts. */
#define METRICS_INSERTION_MAX 48

static int obj_finite(imoabc_objectives_t o)
{
    return isfinite(o.length) && isfinite(o.safety);
}

/* Normalisation is only defined when nadir lies strictly beyond ideal in
 * both objectives; anything else would divide by zero or flip the sense. */
static int bounds_valid(imoabc_objectives_t ideal, imoabc_objectives_t nadir)
{
    if (!obj_finite(ideal) || !obj_finite(nadir)) {
        return 0;
    }
    /* The spans must be finite too: (-DBL_MAX, DBL_MAX) overflows. */
    return nadir.length > ideal.length && nadir.safety > ideal.safety &&
           isfinite(nadir.length - ideal.length) && isfinite(nadir.safety - ideal.safety);
}

/* p normalised against ideal and the spans; 0 when either value
 * overflows a double (a point far beyond a tiny span). */
static int normalised(imoabc_objectives_t p, imoabc_objectives_t ideal, double span_l,
                      double span_s, imoabc_objectives_t *out)
{
    out->length = (p.length - ideal.length) / span_l;
    out->safety = (p.safety - ideal.safety) / span_s;
    return obj_finite(*out);
}

int32_t imoabc_nadir_usable(imoabc_objectives_t nadir, double ideal_length)
{
    return obj_finite(nadir) && nadir.length > 0.0 &&
           nadir.length - ideal_length > 1e-9 * ideal_length &&
           nadir.safety >= 1.0 / IMOABC_COST_QUANTUM;
}

imoabc_status_t imoabc_normalize(const imoabc_objectives_t *in, int32_t n,
                                 imoabc_objectives_t ideal, imoabc_objectives_t nadir,
                                 imoabc_objectives_t *out)
{
    double span_l;
    double span_s;
    int32_t i;

    if (n < 0 || (n > 0 && (in == NULL || out == NULL))) {
        return IMOABC_ERR_INVAL;
    }
    if (!bounds_valid(ideal, nadir)) {
        return IMOABC_ERR_INVAL;
    }
    span_l = nadir.length - ideal.length;
    span_s = nadir.safety - ideal.safety;
    /* Check everything before writing: in and out may alias, and a failed
     * call must leave the caller's data untouched. */
    for (i = 0; i < n; ++i) {
        imoabc_objectives_t o;
        if (!obj_finite(in[i]) || !normalised(in[i], ideal, span_l, span_s, &o)) {
            return IMOABC_ERR_INVAL;
        }
    }
    for (i = 0; i < n; ++i) {
        (void)normalised(in[i], ideal, span_l, span_s, &out[i]);
    }
    return IMOABC_OK;
}

/* Lexicographic order: length ascending, then safety ascending, so that of
 * points with equal length the best comes first in the sweep. */
static int obj_less(const imoabc_objectives_t *a, const imoabc_objectives_t *b)
{
    if (a->length < b->length) {
        return 1;
    }
    if (b->length < a->length) {
        return 0;
    }
    return a->safety < b->safety;
}

static void insertion_sort(imoabc_objectives_t *p, int32_t n)
{
    int32_t i;
    for (i = 1; i < n; ++i) {
        imoabc_objectives_t key = p[i];
        int32_t j = i - 1;
        while (j >= 0 && obj_less(&key, &p[j])) { /* bound: j decreases to -1 */
            p[j + 1] = p[j];
            --j;
        }
        p[j + 1] = key;
    }
}

/* Restore the max-heap property below root in p[0..n); bounded by the
 * heap depth because child at least doubles each step. */
static void sift_down(imoabc_objectives_t *p, int32_t root, int32_t n)
{
    int32_t r = root;
    while (2 * r + 1 < n) {
        int32_t child = 2 * r + 1;
        imoabc_objectives_t tmp;
        if (child + 1 < n && obj_less(&p[child], &p[child + 1])) {
            child = child + 1;
        }
        if (!obj_less(&p[r], &p[child])) {
            return;
        }
        tmp = p[r];
        p[r] = p[child];
        p[child] = tmp;
        r = child;
    }
}

static void heap_sort(imoabc_objectives_t *p, int32_t n)
{
    int32_t i;
    for (i = n / 2 - 1; i >= 0; --i) {
        sift_down(p, i, n);
    }
    for (i = n - 1; i > 0; --i) {
        imoabc_objectives_t tmp = p[0];
        p[0] = p[i];
        p[i] = tmp;
        sift_down(p, 0, i);
    }
}

static void sort_points(imoabc_objectives_t *p, int32_t n)
{
    int32_t i;
    int sorted = 1;
    /* The planner hands us its archive, which is usually sorted already:
     * one linear check saves the sort on the hot path. */
    for (i = 1; i < n && sorted; ++i) {
        if (obj_less(&p[i], &p[i - 1])) {
            sorted = 0;
        }
    }
    if (sorted) {
        return;
    }
    if (n <= METRICS_INSERTION_MAX) {
        insertion_sort(p, n);
    } else {
        heap_sort(p, n);
    }
}

imoabc_status_t imoabc_hypervolume(const imoabc_objectives_t *pts, int32_t n,
                                   imoabc_objectives_t ref, imoabc_objectives_t *scratch,
                                   double *hv)
{
    int32_t i;
    int32_t m = 0;
    double area = 0.0;
    double prev_s;

    if (hv == NULL || n < 0 || (n > 0 && (pts == NULL || scratch == NULL))) {
        return IMOABC_ERR_INVAL;
    }
    if (!obj_finite(ref)) {
        return IMOABC_ERR_INVAL;
    }
    for (i = 0; i < n; ++i) {
        if (!obj_finite(pts[i])) {
            return IMOABC_ERR_INVAL;
        }
    }
    /* Keep only points that strictly dominate the reference: the others span
     * an empty box. Writing index m never passes reading index i, so scratch
     * may even be pts itself. */
    for (i = 0; i < n; ++i) {
        if (pts[i].length < ref.length && pts[i].safety < ref.safety) {
            scratch[m] = pts[i];
            ++m;
        }
    }
    sort_points(scratch, m);
    /* Sweep by increasing length: each point that lowers the running best
     * safety adds the horizontal slab [s, prev_s) x [l, ref_l). Dominated
     * points and duplicates do not lower it and add nothing. */
    prev_s = ref.safety;
    for (i = 0; i < m; ++i) {
        if (scratch[i].safety < prev_s) {
            area += (ref.length - scratch[i].length) * (prev_s - scratch[i].safety);
            prev_s = scratch[i].safety;
        }
    }
    if (!isfinite(area)) {
        return IMOABC_ERR_INVAL; /* finite points, but an area beyond a double */
    }
    *hv = area;
    return IMOABC_OK;
}

imoabc_status_t imoabc_set_coverage(const imoabc_objectives_t *a, int32_t na,
                                    const imoabc_objectives_t *b, int32_t nb, double *sc)
{
    int32_t i;
    int32_t j;
    int32_t covered = 0;

    if (sc == NULL || na < 0 || nb < 0 || (na > 0 && a == NULL) || (nb > 0 && b == NULL)) {
        return IMOABC_ERR_INVAL;
    }
    for (i = 0; i < na; ++i) {
        if (!obj_finite(a[i])) {
            return IMOABC_ERR_INVAL;
        }
    }
    for (j = 0; j < nb; ++j) {
        if (!obj_finite(b[j])) {
            return IMOABC_ERR_INVAL;
        }
    }
    if (nb == 0) {
        *sc = 0.0;
        return IMOABC_OK;
    }
    /* Zitzler's weak dominance: a covers b when a is no worse in both
     * objectives, so a point equal to b covers it. */
    for (j = 0; j < nb; ++j) {
        for (i = 0; i < na; ++i) {
            if (a[i].length <= b[j].length && a[i].safety <= b[j].safety) {
                ++covered;
                break;
            }
        }
    }
    *sc = (double)covered / (double)nb;
    return IMOABC_OK;
}

imoabc_status_t imoabc_knee(const imoabc_objectives_t *pts, int32_t n,
                            imoabc_objectives_t ideal, imoabc_objectives_t nadir,
                            int32_t *knee)
{
    double span_l;
    double span_s;
    double best = 0.0;
    int32_t best_i = -1;
    int32_t i;

    if (pts == NULL || knee == NULL || n < 1 || !bounds_valid(ideal, nadir)) {
        return IMOABC_ERR_INVAL;
    }
    span_l = nadir.length - ideal.length;
    span_s = nadir.safety - ideal.safety;
    for (i = 0; i < n; ++i) {
        imoabc_objectives_t o;
        double d;
        if (!obj_finite(pts[i]) || !normalised(pts[i], ideal, span_l, span_s, &o)) {
            return IMOABC_ERR_INVAL;
        }
        /* The ideal point normalises to (0, 0), so eq. 3.1 is the norm of
         * the normalised point: hypot, whose squares cannot overflow. */
        d = hypot(o.length, o.safety);
        if (best_i < 0 || d < best) {
            best = d;
            best_i = i;
        }
    }
    *knee = best_i;
    return IMOABC_OK;
}

imoabc_status_t imoabc_rpi(double hv_best, double hv, double *rpi)
{
    double v;

    if (rpi == NULL || !isfinite(hv_best) || !isfinite(hv) || !(hv_best > 0.0)) {
        return IMOABC_ERR_INVAL;
    }
    v = (hv_best - hv) / hv_best * 100.0;
    if (!isfinite(v)) {
        return IMOABC_ERR_INVAL; /* a denormal hv_best: the ratio overflows */
    }
    *rpi = v;
    return IMOABC_OK;
}
