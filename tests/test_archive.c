/*
 * test_archive.c - the bounded non-dominated archive.
 *
 * Random streams of objective points (fixed seeds, imoabc_rng) are offered
 * one by one. After every offer the archive is compared with what a
 * brute-force model written here predicts: an O(n^2) Pareto filter of all
 * points offered so far while the capacity is not reached, and, when it is,
 * the previous members plus the candidate with the most crowded interior
 * point removed, the crowding computed the textbook NSGA-II way (one sort
 * per objective). Nothing here reuses src/core/pareto/archive.c.
 */
#include <math.h>
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <string.h>
#include <cmocka.h>

#include "imoabc/archive.h"
#include "imoabc/config.h"
#include "imoabc/rng.h"

#define STREAM_MAX 600

static imoabc_path_t g_slots[IMOABC_ARCHIVE_SLOTS(IMOABC_MAX_ARCHIVE)];
static double g_crowd[IMOABC_ARCHIVE_SLOTS(IMOABC_MAX_ARCHIVE)];
static int32_t g_order[IMOABC_ARCHIVE_SLOTS(IMOABC_MAX_ARCHIVE)];

static imoabc_objectives_t g_offered[STREAM_MAX];

static imoabc_objectives_t obj(double l, double s)
{
    imoabc_objectives_t o;
    o.length = l;
    o.safety = s;
    return o;
}

/* A path whose points encode its objectives, so a test can tell that the
 * archive moved the whole path and not only its objectives. */
static imoabc_path_t make_path(double l, double s)
{
    imoabc_path_t p;
    memset(&p, 0, sizeof p);
    p.count = 3;
    p.pt[0].x = 0.0;
    p.pt[0].y = 0.0;
    p.pt[1].x = l;
    p.pt[1].y = s;
    p.pt[2].x = l + s;
    p.pt[2].y = -1.0;
    p.obj = obj(l, s);
    return p;
}

static int dom(imoabc_objectives_t a, imoabc_objectives_t b)
{
    return (a.length <= b.length && a.safety <= b.safety) &&
           (a.length < b.length || a.safety < b.safety);
}

static int same(imoabc_objectives_t a, imoabc_objectives_t b)
{
    return a.length == b.length && a.safety == b.safety;
}

static void init_archive(imoabc_archive_t *ar, int32_t capacity)
{
    assert_int_equal(imoabc_archive_init(ar, g_slots, g_crowd, g_order, capacity), IMOABC_OK);
    assert_int_equal(ar->count, 0);
}

static int32_t offer(imoabc_archive_t *ar, double l, double s)
{
    imoabc_path_t p = make_path(l, s);
    int32_t ins = -1;
    assert_int_equal(imoabc_archive_offer(ar, &p, &ins), IMOABC_OK);
    assert_true(ins == 0 || ins == 1);
    return ins;
}

/* Index of the member with exactly these objectives, -1 when absent. */
static int find_member(const imoabc_archive_t *ar, imoabc_objectives_t o)
{
    int i;
    for (i = 0; i < ar->count; ++i) {
        if (same(ar->slots[i].obj, o)) {
            return i;
        }
    }
    return -1;
}

/* Members mutually non-dominated, distinct, with intact payloads. */
static void check_members(const imoabc_archive_t *ar)
{
    int i;
    int j;
    assert_true(ar->count >= 0 && ar->count <= ar->capacity);
    for (i = 0; i < ar->count; ++i) {
        const imoabc_path_t *p = &ar->slots[i];
        assert_int_equal(p->count, 3);
        assert_true(p->pt[1].x == p->obj.length && p->pt[1].y == p->obj.safety);
        assert_true(p->pt[2].x == p->obj.length + p->obj.safety && p->pt[2].y == -1.0);
        for (j = 0; j < ar->count; ++j) {
            if (i != j) {
                assert_false(dom(ar->slots[i].obj, ar->slots[j].obj));
                assert_false(same(ar->slots[i].obj, ar->slots[j].obj));
            }
        }
    }
}

/* The archive holds exactly the points of want[0..n) (which are distinct). */
static void check_equals_set(const imoabc_archive_t *ar, const imoabc_objectives_t *want, int n)
{
    int i;
    assert_int_equal(ar->count, n);
    for (i = 0; i < n; ++i) {
        if (find_member(ar, want[i]) < 0) {
            print_error("missing member (%.17g, %.17g)\n", want[i].length, want[i].safety);
            fail();
        }
    }
}

/* ---- stream generators ------------------------------------------------ */

enum { GEN_UNIFORM, GEN_FRONT, GEN_DISCRETE, GEN_COUNT };

/* Objective values of the magnitude the planner produces: length in map
 * units around 400-1000, safety a sum of cell costs 0-50. */
static imoabc_objectives_t gen_point(imoabc_rng_t *rng, int kind)
{
    double u = imoabc_rng_uniform(rng);
    double v = imoabc_rng_uniform(rng);
    switch (kind) {
    case GEN_UNIFORM:
        return obj(400.0 + 600.0 * u, 50.0 * v);
    case GEN_FRONT:
        /* close to a convex front, so most points are non-dominated for a
         * while and the archive fills up */
        return obj(400.0 + 600.0 * u, 50.0 * (1.0 - u) * (1.0 - u) + 2.0 * v);
    default:
        /* coarse values along a front: many ties in one objective and
         * exact repeats */
        {
            uint32_t k = imoabc_rng_below(rng, 40u);
            return obj(400.0 + 10.0 * (double)k,
                       (double)((39u - k) * 3u / 4u + imoabc_rng_below(rng, 3u)));
        }
    }
}

/* ---- brute force: capacity never reached ------------------------------ */

static void run_unbounded_stream(uint64_t seed, int kind, int n)
{
    imoabc_archive_t ar;
    imoabc_rng_t rng;
    imoabc_objectives_t want[STREAM_MAX];
    int t;

    assert_true(n <= IMOABC_MAX_ARCHIVE && n <= STREAM_MAX);
    init_archive(&ar, IMOABC_MAX_ARCHIVE);
    imoabc_rng_seed(&rng, seed, (uint64_t)kind);
    for (t = 0; t < n; ++t) {
        imoabc_objectives_t c = gen_point(&rng, kind);
        int32_t ins;
        int expect_ins = 1;
        int nw = 0;
        int i;
        int j;

        if (t > 3 && t % 17 == 0) {
            c = g_offered[imoabc_rng_below(&rng, (uint32_t)t)]; /* exact repeat */
        }
        /* Without pruning, c joins iff no earlier offer weakly dominates it:
         * a member that left was dominated by another, which dominates c too. */
        for (i = 0; i < t; ++i) {
            if (dom(g_offered[i], c) || same(g_offered[i], c)) {
                expect_ins = 0;
            }
        }
        g_offered[t] = c;
        ins = offer(&ar, c.length, c.safety);
        assert_int_equal(ins, expect_ins);

        /* O(n^2) filter: offered points no offered point dominates, the
         * first of each group of equal points only. */
        for (i = 0; i <= t; ++i) {
            int keep = 1;
            for (j = 0; j <= t && keep; ++j) {
                if (dom(g_offered[j], g_offered[i]) ||
                    (j < i && same(g_offered[j], g_offered[i]))) {
                    keep = 0;
                }
            }
            if (keep) {
                want[nw++] = g_offered[i];
            }
        }
        check_members(&ar);
        check_equals_set(&ar, want, nw);
    }
}

static void test_unbounded_uniform(void **state)
{
    (void)state;
    run_unbounded_stream(1u, GEN_UNIFORM, 250);
    run_unbounded_stream(2u, GEN_UNIFORM, 250);
}

static void test_unbounded_front(void **state)
{
    (void)state;
    run_unbounded_stream(3u, GEN_FRONT, 250);
    run_unbounded_stream(4u, GEN_FRONT, 250);
}

static void test_unbounded_discrete(void **state)
{
    (void)state;
    run_unbounded_stream(5u, GEN_DISCRETE, 250);
    run_unbounded_stream(6u, GEN_DISCRETE, 250);
}

/* ---- brute force: pruning at capacity --------------------------------- */

/* Textbook NSGA-II crowding of set[0..n): per objective, sort an index array
 * (selection sort), give the ends infinity and the others the normalised gap
 * between their neighbours. */
static void crowding_reference(const imoabc_objectives_t *set, int n, double *cd)
{
    int idx[IMOABC_MAX_ARCHIVE + 1];
    int m;
    int i;
    int j;
    for (i = 0; i < n; ++i) {
        cd[i] = 0.0;
    }
    if (n < 1) {
        return; /* nothing to rank (and -O3 then sees idx[] is always set) */
    }
    for (m = 0; m < 2; ++m) {
        double lo;
        double hi;
        for (i = 0; i < n; ++i) {
            idx[i] = i;
        }
        for (i = 0; i < n; ++i) {
            int best = i;
            for (j = i + 1; j < n; ++j) {
                double vj = m == 0 ? set[idx[j]].length : set[idx[j]].safety;
                double vb = m == 0 ? set[idx[best]].length : set[idx[best]].safety;
                if (vj < vb) {
                    best = j;
                }
            }
            j = idx[i];
            idx[i] = idx[best];
            idx[best] = j;
        }
        lo = m == 0 ? set[idx[0]].length : set[idx[0]].safety;
        hi = m == 0 ? set[idx[n - 1]].length : set[idx[n - 1]].safety;
        cd[idx[0]] = HUGE_VAL;
        cd[idx[n - 1]] = HUGE_VAL;
        for (i = 1; i < n - 1; ++i) {
            double prev = m == 0 ? set[idx[i - 1]].length : set[idx[i - 1]].safety;
            double next = m == 0 ? set[idx[i + 1]].length : set[idx[i + 1]].safety;
            cd[idx[i]] += (next - prev) / (hi - lo);
        }
    }
}

static void run_bounded_stream(uint64_t seed, int kind, int n, int32_t cap)
{
    imoabc_archive_t ar;
    imoabc_rng_t rng;
    imoabc_objectives_t before[IMOABC_MAX_ARCHIVE + 1];
    imoabc_objectives_t next[IMOABC_MAX_ARCHIVE + 1];
    double cd[IMOABC_MAX_ARCHIVE + 1];
    int prunes = 0;
    int t;

    assert_true(n <= STREAM_MAX);
    init_archive(&ar, cap);
    imoabc_rng_seed(&rng, seed, 100u + (uint64_t)kind);
    for (t = 0; t < n; ++t) {
        imoabc_objectives_t c = gen_point(&rng, kind);
        imoabc_objectives_t shortest;
        imoabc_objectives_t safest;
        int nb = ar.count;
        int nn = 0;
        int rejected = 0;
        int i;
        int32_t ins;
        int32_t il;
        int32_t is;

        if (t > 3 && t % 13 == 0) {
            c = g_offered[imoabc_rng_below(&rng, (uint32_t)t)];
        }
        g_offered[t] = c;
        for (i = 0; i < nb; ++i) {
            before[i] = ar.slots[i].obj;
        }
        ins = offer(&ar, c.length, c.safety);
        check_members(&ar);

        /* model: reject, or drop what c dominates and add c */
        for (i = 0; i < nb; ++i) {
            if (dom(before[i], c) || same(before[i], c)) {
                rejected = 1;
            }
        }
        if (rejected) {
            assert_int_equal(ins, 0);
            check_equals_set(&ar, before, nb);
        } else {
            for (i = 0; i < nb; ++i) {
                if (!dom(c, before[i])) {
                    next[nn++] = before[i];
                }
            }
            next[nn++] = c;
            if (nn <= cap) {
                assert_int_equal(ins, 1);
                check_equals_set(&ar, next, nn);
            } else {
                /* exactly one of next[] is gone: an interior one, and none
                 * is more crowded than it */
                double least = HUGE_VAL;
                int gone = -1;
                int missing = 0;
                ++prunes;
                assert_int_equal(nn, cap + 1);
                assert_int_equal(ar.count, cap);
                crowding_reference(next, nn, cd);
                for (i = 0; i < nn; ++i) {
                    least = fmin(least, cd[i]);
                    if (find_member(&ar, next[i]) < 0) {
                        gone = i;
                        ++missing;
                    }
                }
                assert_int_equal(missing, 1);
                assert_true(isfinite(cd[gone])); /* never an extreme */
                assert_true(cd[gone] <= least + 1e-12);
                assert_int_equal(ins, gone == nn - 1 ? 0 : 1);
            }
        }

        /* The shortest and the safest of everything offered so far (ties
         * broken by the other objective) are on the true front and extreme
         * whenever a prune happens, so they must be members. */
        shortest = g_offered[0];
        safest = g_offered[0];
        for (i = 1; i <= t; ++i) {
            imoabc_objectives_t o = g_offered[i];
            if (o.length < shortest.length ||
                (o.length == shortest.length && o.safety < shortest.safety)) {
                shortest = o;
            }
            if (o.safety < safest.safety ||
                (o.safety == safest.safety && o.length < safest.length)) {
                safest = o;
            }
        }
        assert_true(find_member(&ar, shortest) >= 0);
        assert_true(find_member(&ar, safest) >= 0);
        /* extremes: largest length is the safest, largest safety the shortest */
        assert_int_equal(imoabc_archive_extremes(&ar, &il, &is), IMOABC_OK);
        assert_true(same(ar.slots[il].obj, safest));
        assert_true(same(ar.slots[is].obj, shortest));
    }
    /* the stream must actually have exercised pruning */
    assert_true(prunes > 10);
}

static void test_bounded_front(void **state)
{
    (void)state;
    run_bounded_stream(11u, GEN_FRONT, 600, 8);
    run_bounded_stream(12u, GEN_FRONT, 600, 2);
    run_bounded_stream(13u, GEN_FRONT, 600, 3);
    run_bounded_stream(14u, GEN_FRONT, 600, 100);
}

static void test_bounded_discrete(void **state)
{
    (void)state;
    run_bounded_stream(15u, GEN_DISCRETE, 600, 5);
}

/* ---- hand-worked cases ------------------------------------------------ */

static void test_duplicates(void **state)
{
    imoabc_archive_t ar;
    (void)state;
    init_archive(&ar, 10);
    assert_int_equal(offer(&ar, 500.0, 10.0), 1);
    assert_int_equal(offer(&ar, 500.0, 10.0), 0); /* the same again */
    /* 5e-10 relative: a duplicate even though it would dominate */
    assert_int_equal(offer(&ar, 500.0 * (1.0 - 5e-10), 10.0), 0);
    assert_int_equal(offer(&ar, 500.0, 10.0 * (1.0 - 5e-10)), 0);
    assert_int_equal(ar.count, 1);
    assert_true(ar.slots[0].obj.length == 500.0);
    /* 2e-9 relative: a genuinely better path, which replaces the member */
    assert_int_equal(offer(&ar, 500.0 * (1.0 - 2e-9), 10.0), 1);
    assert_int_equal(ar.count, 1);
    assert_true(ar.slots[0].obj.length == 500.0 * (1.0 - 2e-9));
    /* zero safety compares equal to zero */
    assert_int_equal(offer(&ar, 450.0, 0.0), 1);
    assert_int_equal(offer(&ar, 450.0, 0.0), 0);
    /* 450 dominates 500*(1-2e-9), 10 */
    assert_int_equal(ar.count, 1);
    check_members(&ar);
}

static void test_dominance_replaces(void **state)
{
    imoabc_archive_t ar;
    imoabc_objectives_t want[2];
    (void)state;
    init_archive(&ar, 10);
    assert_int_equal(offer(&ar, 10.0, 1.0), 1);
    assert_int_equal(offer(&ar, 1.0, 10.0), 1);
    assert_int_equal(offer(&ar, 5.0, 5.0), 1);
    assert_int_equal(offer(&ar, 6.0, 6.0), 0); /* dominated by (5, 5) */
    assert_int_equal(offer(&ar, 5.0, 6.0), 0); /* equal length, worse safety */
    /* (4, 0.5) dominates (5, 5) and (10, 1) at once */
    assert_int_equal(offer(&ar, 4.0, 0.5), 1);
    want[0] = obj(1.0, 10.0);
    want[1] = obj(4.0, 0.5);
    check_equals_set(&ar, want, 2);
    check_members(&ar);
    /* (0.5, 0.25) dominates everything */
    assert_int_equal(offer(&ar, 0.5, 0.25), 1);
    want[0] = obj(0.5, 0.25);
    check_equals_set(&ar, want, 1);
    check_members(&ar);
}

static void test_prune_worked(void **state)
{
    imoabc_archive_t ar;
    imoabc_objectives_t want[3];
    int32_t il;
    int32_t is;
    (void)state;

    init_archive(&ar, 3);
    assert_int_equal(offer(&ar, 1.0, 10.0), 1);
    assert_int_equal(offer(&ar, 2.0, 9.0), 1);
    assert_int_equal(offer(&ar, 10.0, 1.0), 1);
    /* With (5, 5): ranges 9 and 9. Crowding of (2, 9): (5-1)/9 + (10-5)/9 = 1;
     * of (5, 5): (10-2)/9 + (9-1)/9 = 16/9. (2, 9) goes, the candidate stays. */
    assert_int_equal(offer(&ar, 5.0, 5.0), 1);
    want[0] = obj(1.0, 10.0);
    want[1] = obj(5.0, 5.0);
    want[2] = obj(10.0, 1.0);
    check_equals_set(&ar, want, 3);
    check_members(&ar);

    /* With (5.5, 4.6): crowding of (5, 5) is (5.5-1)/9 + (10-4.6)/9 = 1.1, of
     * the candidate (10-5)/9 + (5-1)/9 = 1: the candidate is dropped. */
    assert_int_equal(offer(&ar, 5.5, 4.6), 0);
    check_equals_set(&ar, want, 3);

    /* A new shortest (0.5, 12) is an extreme: ranges 9.5 and 11; crowding of
     * (1, 10) is 4.5/9.5 + 7/11 = 1.11, of (5, 5) 9/9.5 + 9/11 = 1.77. */
    assert_int_equal(offer(&ar, 0.5, 12.0), 1);
    want[0] = obj(0.5, 12.0);
    check_equals_set(&ar, want, 3);
    check_members(&ar);

    assert_int_equal(imoabc_archive_extremes(&ar, &il, &is), IMOABC_OK);
    assert_true(same(ar.slots[il].obj, obj(10.0, 1.0)));
    assert_true(same(ar.slots[is].obj, obj(0.5, 12.0)));
}

static void test_prune_tie_keeps_incumbent(void **state)
{
    imoabc_archive_t ar;
    imoabc_objectives_t want[3];
    (void)state;
    init_archive(&ar, 3);
    assert_int_equal(offer(&ar, 0.0, 8.0), 1);
    assert_int_equal(offer(&ar, 8.0, 0.0), 1);
    assert_int_equal(offer(&ar, 2.0, 6.0), 1);
    /* With (6, 2): ranges 8 and 8; (2, 6) scores 6/8 + 6/8 = 1.5 and so does
     * the candidate, exactly. The candidate loses the tie. */
    assert_int_equal(offer(&ar, 6.0, 2.0), 0);
    want[0] = obj(0.0, 8.0);
    want[1] = obj(8.0, 0.0);
    want[2] = obj(2.0, 6.0);
    check_equals_set(&ar, want, 3);
}

static void test_clear(void **state)
{
    imoabc_archive_t ar;
    int32_t il;
    int32_t is;
    (void)state;
    init_archive(&ar, 4);
    assert_int_equal(offer(&ar, 3.0, 3.0), 1);
    assert_int_equal(offer(&ar, 1.0, 5.0), 1);
    imoabc_archive_clear(&ar);
    assert_int_equal(ar.count, 0);
    assert_int_equal(imoabc_archive_extremes(&ar, &il, &is), IMOABC_ERR_STATE);
    /* usable again; the once-dominated point is welcome now */
    assert_int_equal(offer(&ar, 4.0, 4.0), 1);
    assert_int_equal(offer(&ar, 3.0, 3.0), 1);
    assert_int_equal(ar.count, 1);
    assert_int_equal(imoabc_archive_extremes(&ar, &il, &is), IMOABC_OK);
    assert_int_equal(il, 0);
    assert_int_equal(is, 0);
    imoabc_archive_clear(NULL); /* harmless */
}

/* ---- errors ----------------------------------------------------------- */

static void test_init_errors(void **state)
{
    imoabc_archive_t ar;
    (void)state;
    assert_int_equal(imoabc_archive_init(NULL, g_slots, g_crowd, g_order, 4), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_archive_init(&ar, NULL, g_crowd, g_order, 4), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_archive_init(&ar, g_slots, NULL, g_order, 4), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_archive_init(&ar, g_slots, g_crowd, NULL, 4), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_archive_init(&ar, g_slots, g_crowd, g_order, 1), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_archive_init(&ar, g_slots, g_crowd, g_order, 0), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_archive_init(&ar, g_slots, g_crowd, g_order, -7), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_archive_init(&ar, g_slots, g_crowd, g_order, IMOABC_MAX_ARCHIVE + 1),
                     IMOABC_ERR_CAPACITY);
    assert_int_equal(imoabc_archive_init(&ar, g_slots, g_crowd, g_order, IMOABC_MAX_ARCHIVE),
                     IMOABC_OK);
    assert_int_equal(imoabc_archive_init(&ar, g_slots, g_crowd, g_order, 2), IMOABC_OK);
}

static void test_offer_errors(void **state)
{
    imoabc_archive_t ar;
    imoabc_archive_t bad;
    imoabc_path_t p = make_path(5.0, 5.0);
    int32_t ins = 7;
    (void)state;
    init_archive(&ar, 4);
    assert_int_equal(offer(&ar, 1.0, 9.0), 1);

    assert_int_equal(imoabc_archive_offer(NULL, &p, &ins), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_archive_offer(&ar, NULL, &ins), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_archive_offer(&ar, &p, NULL), IMOABC_ERR_INVAL);

    /* an archive never initialised, or with a corrupt count */
    memset(&bad, 0, sizeof bad);
    assert_int_equal(imoabc_archive_offer(&bad, &p, &ins), IMOABC_ERR_INVAL);
    bad = ar;
    bad.count = bad.capacity + 1;
    assert_int_equal(imoabc_archive_offer(&bad, &p, &ins), IMOABC_ERR_INVAL);
    bad = ar;
    bad.count = -1;
    assert_int_equal(imoabc_archive_offer(&bad, &p, &ins), IMOABC_ERR_INVAL);

    /* bad paths: point count out of range, objectives not finite or negative */
    p.count = 1;
    assert_int_equal(imoabc_archive_offer(&ar, &p, &ins), IMOABC_ERR_INVAL);
    p.count = IMOABC_MAX_PATH_POINTS + 1;
    assert_int_equal(imoabc_archive_offer(&ar, &p, &ins), IMOABC_ERR_INVAL);
    p = make_path(NAN, 5.0);
    assert_int_equal(imoabc_archive_offer(&ar, &p, &ins), IMOABC_ERR_INVAL);
    p = make_path(5.0, INFINITY);
    assert_int_equal(imoabc_archive_offer(&ar, &p, &ins), IMOABC_ERR_INVAL);
    p = make_path(-1.0, 5.0);
    assert_int_equal(imoabc_archive_offer(&ar, &p, &ins), IMOABC_ERR_INVAL);
    p = make_path(5.0, -0.5);
    assert_int_equal(imoabc_archive_offer(&ar, &p, &ins), IMOABC_ERR_INVAL);

    /* nothing changed */
    assert_int_equal(ar.count, 1);
    assert_true(same(ar.slots[0].obj, obj(1.0, 9.0)));
    /* a full-capacity path is fine */
    p = make_path(5.0, 5.0);
    p.count = IMOABC_MAX_PATH_POINTS;
    assert_int_equal(imoabc_archive_offer(&ar, &p, &ins), IMOABC_OK);
    assert_int_equal(ins, 1);
    assert_int_equal(ar.slots[find_member(&ar, obj(5.0, 5.0))].count, IMOABC_MAX_PATH_POINTS);
}

static void test_extremes_errors(void **state)
{
    imoabc_archive_t ar;
    imoabc_archive_t bad;
    int32_t il;
    int32_t is;
    (void)state;
    init_archive(&ar, 4);
    assert_int_equal(imoabc_archive_extremes(&ar, &il, &is), IMOABC_ERR_STATE);
    assert_int_equal(offer(&ar, 1.0, 9.0), 1);
    assert_int_equal(imoabc_archive_extremes(NULL, &il, &is), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_archive_extremes(&ar, NULL, &is), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_archive_extremes(&ar, &il, NULL), IMOABC_ERR_INVAL);
    memset(&bad, 0, sizeof bad);
    assert_int_equal(imoabc_archive_extremes(&bad, &il, &is), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_archive_extremes(&ar, &il, &is), IMOABC_OK);
    assert_int_equal(il, 0);
    assert_int_equal(is, 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_unbounded_uniform),
        cmocka_unit_test(test_unbounded_front),
        cmocka_unit_test(test_unbounded_discrete),
        cmocka_unit_test(test_bounded_front),
        cmocka_unit_test(test_bounded_discrete),
        cmocka_unit_test(test_duplicates),
        cmocka_unit_test(test_dominance_replaces),
        cmocka_unit_test(test_prune_worked),
        cmocka_unit_test(test_prune_tie_keeps_incumbent),
        cmocka_unit_test(test_clear),
        cmocka_unit_test(test_init_errors),
        cmocka_unit_test(test_offer_errors),
        cmocka_unit_test(test_extremes_errors),
    };
    return cmocka_run_group_tests_name("archive", tests, NULL, NULL);
}
