/*
 * test_metrics.c - normalisation, hypervolume, set coverage, knee and RPI.
 *
 * Expectations are worked by hand in the comments or come from brute force
 * written here independently of src/core/pareto/metrics.c: inclusion-exclusion over
 * the union of boxes, and a cell count on a dyadic lattice.
 */
#include <float.h>
#include <math.h>
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <stdio.h>
#include <cmocka.h>

#include "imoabc/grid.h"
#include "imoabc/metrics.h"
#include "imoabc/rng.h"

#define MAX_PTS 320

static imoabc_objectives_t obj(double l, double s)
{
    imoabc_objectives_t o;
    o.length = l;
    o.safety = s;
    return o;
}

/* cmocka 1.1.5 only compares floats; this compares doubles and says why. */
static void check_close(double got, double want, double tol, const char *what)
{
    if (!(fabs(got - want) <= tol)) {
        print_error("%s: got %.17g, want %.17g (tol %g)\n", what, got, want, tol);
        fail();
    }
}

/* ---- normalisation ---------------------------------------------------- */

static void test_normalize_worked(void **state)
{
    /* ideal (100, 0), nadir (300, 50): spans 200 and 50. */
    imoabc_objectives_t in[3];
    imoabc_objectives_t out[3];
    (void)state;
    in[0] = obj(150.0, 10.0); /* (50/200, 10/50) = (0.25, 0.2) */
    in[1] = obj(300.0, 50.0); /* the nadir maps to (1, 1) */
    in[2] = obj(100.0, 0.0);  /* the ideal maps to (0, 0) */
    assert_int_equal(imoabc_normalize(in, 3, obj(100.0, 0.0), obj(300.0, 50.0), out), IMOABC_OK);
    check_close(out[0].length, 0.25, 1e-15, "l0");
    check_close(out[0].safety, 0.2, 1e-15, "s0");
    check_close(out[1].length, 1.0, 1e-15, "l1");
    check_close(out[1].safety, 1.0, 1e-15, "s1");
    check_close(out[2].length, 0.0, 1e-15, "l2");
    check_close(out[2].safety, 0.0, 1e-15, "s2");

    /* In place, with the paper's Map1 reference points (Table 3) and the
     * IMO-ABC knee (Table 9): (484.78-460)/(1038.43-460), 13.35/42.8. */
    in[0] = obj(484.78, 13.35);
    assert_int_equal(imoabc_normalize(in, 1, obj(460.0, 0.0), obj(1038.43, 42.8), in), IMOABC_OK);
    check_close(in[0].length, 24.78 / 578.43, 1e-12, "map1 knee l");
    check_close(in[0].safety, 13.35 / 42.8, 1e-12, "map1 knee s");

    /* n = 0 needs no arrays. */
    assert_int_equal(imoabc_normalize(NULL, 0, obj(0.0, 0.0), obj(1.0, 1.0), NULL), IMOABC_OK);
}

static void test_normalize_errors(void **state)
{
    imoabc_objectives_t in[2];
    imoabc_objectives_t out[2];
    imoabc_objectives_t ideal = obj(100.0, 0.0);
    (void)state;
    in[0] = obj(150.0, 10.0);
    in[1] = obj(NAN, 10.0);
    out[0] = obj(-7.0, -7.0);

    /* nadir not beyond ideal, in either objective */
    assert_int_equal(imoabc_normalize(in, 1, ideal, obj(100.0, 50.0), out), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_normalize(in, 1, ideal, obj(300.0, 0.0), out), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_normalize(in, 1, ideal, obj(50.0, 50.0), out), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_normalize(in, 1, ideal, obj(300.0, -1.0), out), IMOABC_ERR_INVAL);
    /* NaN and infinity in the reference points */
    assert_int_equal(imoabc_normalize(in, 1, ideal, obj(NAN, 50.0), out), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_normalize(in, 1, obj(NAN, 0.0), obj(300.0, 50.0), out),
                     IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_normalize(in, 1, ideal, obj(INFINITY, 50.0), out), IMOABC_ERR_INVAL);
    /* NaN in a point: rejected before anything is written */
    assert_int_equal(imoabc_normalize(in, 2, ideal, obj(300.0, 50.0), out), IMOABC_ERR_INVAL);
    check_close(out[0].length, -7.0, 0.0, "out untouched");
    /* Finite, but the span (DBL_MAX - -DBL_MAX) or a normalised value
     * (1e300 over a span of 1e-10) overflows: no infinity, no 0 either. */
    assert_int_equal(imoabc_normalize(in, 1, obj(-DBL_MAX, -DBL_MAX), obj(DBL_MAX, DBL_MAX), out),
                     IMOABC_ERR_INVAL);
    in[1] = obj(1e300, 1.0);
    assert_int_equal(imoabc_normalize(in, 2, obj(0.0, 0.0), obj(1e-10, 1e-10), out),
                     IMOABC_ERR_INVAL);
    check_close(out[0].length, -7.0, 0.0, "out untouched");
    /* counts and pointers */
    assert_int_equal(imoabc_normalize(in, -1, ideal, obj(300.0, 50.0), out), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_normalize(NULL, 1, ideal, obj(300.0, 50.0), out), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_normalize(in, 1, ideal, obj(300.0, 50.0), NULL), IMOABC_ERR_INVAL);
}

/* ---- hypervolume: hand-worked cases ----------------------------------- */

static double hv_of(const imoabc_objectives_t *p, int32_t n, imoabc_objectives_t ref)
{
    imoabc_objectives_t scratch[MAX_PTS];
    double hv = -1.0;
    assert_int_equal(imoabc_hypervolume(p, n, ref, scratch, &hv), IMOABC_OK);
    return hv;
}

static void test_hv_worked(void **state)
{
    imoabc_objectives_t p[8];
    imoabc_objectives_t ref = obj(1.0, 1.0);
    (void)state;

    /* one point: the box [0.5,1] x [0.5,1] */
    p[0] = obj(0.5, 0.5);
    check_close(hv_of(p, 1, ref), 0.25, 1e-15, "one point");

    /* two points: 0.8*0.4 + 0.4*0.8 - overlap 0.4*0.4 = 0.48 */
    p[0] = obj(0.6, 0.2);
    p[1] = obj(0.2, 0.6);
    check_close(hv_of(p, 2, ref), 0.48, 1e-15, "two points");

    /* three points, given out of order. Slabs by safety:
     * [0.7,1): width 0.9 -> 0.27; [0.4,0.7): 0.6 -> 0.18; [0.1,0.4): 0.3 -> 0.09 */
    p[0] = obj(0.4, 0.4);
    p[1] = obj(0.7, 0.1);
    p[2] = obj(0.1, 0.7);
    check_close(hv_of(p, 3, ref), 0.54, 1e-15, "three points");

    /* plus a dominated point (0.5, 0.5) and a duplicate of (0.4, 0.4): same */
    p[3] = obj(0.5, 0.5);
    p[4] = obj(0.4, 0.4);
    check_close(hv_of(p, 5, ref), 0.54, 1e-15, "dominated and duplicate");

    /* a duplicate alone */
    p[0] = obj(0.5, 0.5);
    p[1] = obj(0.5, 0.5);
    check_close(hv_of(p, 2, ref), 0.25, 1e-15, "duplicate pair");

    /* points beyond or on the reference add nothing */
    p[0] = obj(1.2, 0.1);
    p[1] = obj(0.5, 1.0);
    p[2] = obj(1.0, 0.0);
    p[3] = obj(3.0, 3.0);
    check_close(hv_of(p, 4, ref), 0.0, 0.0, "all outside");
    p[4] = obj(0.5, 0.5);
    check_close(hv_of(p, 5, ref), 0.25, 1e-15, "outside plus one");

    /* a point better than the ideal still spans its full box: 1.5 * 0.5 */
    p[0] = obj(-0.5, 0.5);
    check_close(hv_of(p, 1, ref), 0.75, 1e-15, "beyond ideal");

    /* a non-unit reference: (2, 3) against (5, 5) is 3 * 2 */
    p[0] = obj(2.0, 3.0);
    check_close(hv_of(p, 1, obj(5.0, 5.0)), 6.0, 1e-15, "ref (5,5)");

    /* equal lengths: only the safer one counts; 0.5 * 0.8 */
    p[0] = obj(0.5, 0.6);
    p[1] = obj(0.5, 0.2);
    check_close(hv_of(p, 2, ref), 0.4, 1e-15, "equal length");

    /* empty set, NULL arrays allowed */
    {
        double hv = -1.0;
        assert_int_equal(imoabc_hypervolume(NULL, 0, ref, NULL, &hv), IMOABC_OK);
        check_close(hv, 0.0, 0.0, "empty");
    }
}

static void test_hv_scratch_may_alias(void **state)
{
    imoabc_objectives_t p[3];
    double hv = -1.0;
    (void)state;
    p[0] = obj(0.4, 0.4);
    p[1] = obj(2.0, 0.1); /* outside, filtered */
    p[2] = obj(0.1, 0.7);
    /* (0.1,0.7): 0.9*0.3; (0.4,0.4): 0.6*0.3 -> 0.45 */
    assert_int_equal(imoabc_hypervolume(p, 3, obj(1.0, 1.0), p, &hv), IMOABC_OK);
    check_close(hv, 0.45, 1e-15, "aliased scratch");
}

static void test_hv_errors(void **state)
{
    imoabc_objectives_t p[2];
    imoabc_objectives_t scratch[2];
    double hv = 0.0;
    imoabc_objectives_t ref = obj(1.0, 1.0);
    (void)state;
    p[0] = obj(0.5, 0.5);
    p[1] = obj(0.2, NAN);
    assert_int_equal(imoabc_hypervolume(p, 1, ref, scratch, NULL), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_hypervolume(p, -1, ref, scratch, &hv), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_hypervolume(NULL, 1, ref, scratch, &hv), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_hypervolume(p, 1, ref, NULL, &hv), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_hypervolume(p, 2, ref, scratch, &hv), IMOABC_ERR_INVAL);
    p[1] = obj(-INFINITY, 0.2);
    assert_int_equal(imoabc_hypervolume(p, 2, ref, scratch, &hv), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_hypervolume(p, 1, obj(NAN, 1.0), scratch, &hv), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_hypervolume(p, 1, obj(1.0, INFINITY), scratch, &hv),
                     IMOABC_ERR_INVAL);
    /* Finite, but an area beyond a double: refused, not inf. */
    p[0] = obj(-1e308, -1e308);
    hv = 7.0;
    assert_int_equal(imoabc_hypervolume(p, 1, ref, scratch, &hv), IMOABC_ERR_INVAL);
    assert_true(hv == 7.0);
}

/* ---- hypervolume against brute force ---------------------------------- */

/* Exact area of the union of boxes [l_i, rl] x [s_i, rs] by
 * inclusion-exclusion: the intersection of a subset's boxes is the box from
 * its component-wise maximum. Exponential, so n <= 12. */
static double hv_inclusion_exclusion(const imoabc_objectives_t *p, int n, double rl, double rs)
{
    double total = 0.0;
    uint32_t mask;
    for (mask = 1u; mask < (1u << n); ++mask) {
        double ml = -HUGE_VAL;
        double ms = -HUGE_VAL;
        int bits = 0;
        int i;
        for (i = 0; i < n; ++i) {
            if (mask & (1u << i)) {
                ml = fmax(ml, p[i].length);
                ms = fmax(ms, p[i].safety);
                ++bits;
            }
        }
        if (ml < rl && ms < rs) {
            double box = (rl - ml) * (rs - ms);
            total += (bits % 2 == 1) ? box : -box;
        }
    }
    return total;
}

static void test_hv_vs_inclusion_exclusion(void **state)
{
    imoabc_rng_t rng;
    imoabc_objectives_t p[12];
    int trial;
    (void)state;
    imoabc_rng_seed(&rng, 20230113u, 1u);
    for (trial = 0; trial < 300; ++trial) {
        int n = 1 + (int)imoabc_rng_below(&rng, 10u);
        int i;
        double want;
        double got;
        for (i = 0; i < n; ++i) {
            /* [-0.1, 1.2): some points fall beyond the reference */
            p[i].length = -0.1 + 1.3 * imoabc_rng_uniform(&rng);
            p[i].safety = -0.1 + 1.3 * imoabc_rng_uniform(&rng);
        }
        if (trial % 7 == 0 && n > 1) {
            p[n - 1] = p[0]; /* a duplicate now and then */
        }
        want = hv_inclusion_exclusion(p, n, 1.0, 1.0);
        got = hv_of(p, (int32_t)n, obj(1.0, 1.0));
        /* Up to 2^10 - 1 signed terms, each below 1.44 and carrying a few
         * ulp (~2e-16) of rounding: the alternating sum is within about
         * 1023 * 1.44 * 4e-16 < 1e-12 of the truth; 1e-11 leaves margin. */
        check_close(got, want, 1e-11, "hv vs inclusion-exclusion");
    }
}

/* Points on the lattice k/64, k in [0, 70]: the union of their boxes is a
 * union of lattice cells, so counting covered cells of [0,1]^2 gives the
 * exact area. Every quantity is a multiple of 1/4096 and below 2, so both
 * the count and the sweep are exact in double. Large n exercises the
 * heapsort path of the implementation. */
static void test_hv_vs_lattice_count(void **state)
{
    enum { L = 64 };
    imoabc_rng_t rng;
    imoabc_objectives_t p[MAX_PTS];
    int trial;
    (void)state;
    imoabc_rng_seed(&rng, 42u, 7u);
    for (trial = 0; trial < 40; ++trial) {
        int n = (trial < 20) ? 1 + (int)imoabc_rng_below(&rng, 40u)
                             : 100 + (int)imoabc_rng_below(&rng, 200u);
        int i;
        int ci;
        int cj;
        long covered = 0;
        for (i = 0; i < n; ++i) {
            if (trial % 2 == 0) {
                /* near a front, so many points are non-dominated */
                int k = (int)imoabc_rng_below(&rng, 65u);
                int jitter = (int)imoabc_rng_below(&rng, 6u);
                p[i] = obj((double)k / L, (double)(64 - k + jitter) / L);
            } else {
                p[i] = obj((double)imoabc_rng_below(&rng, 71u) / L,
                           (double)imoabc_rng_below(&rng, 71u) / L);
            }
        }
        if (trial == 39) {
            /* already sorted input takes the no-sort shortcut */
            for (i = 0; i < n; ++i) {
                int k = (i * 64) / n;
                p[i] = obj((double)k / L, (double)(63 - k) / L);
            }
        }
        /* cell (ci, cj) spans [ci/L, (ci+1)/L] x [cj/L, (cj+1)/L] */
        for (ci = 0; ci < L; ++ci) {
            for (cj = 0; cj < L; ++cj) {
                for (i = 0; i < n; ++i) {
                    if (p[i].length * L <= (double)ci && p[i].safety * L <= (double)cj) {
                        ++covered;
                        break;
                    }
                }
            }
        }
        check_close(hv_of(p, (int32_t)n, obj(1.0, 1.0)), (double)covered / (L * L), 1e-15,
                    "hv vs lattice count");
    }
}

/* ---- set coverage ----------------------------------------------------- */

static void test_sc_worked(void **state)
{
    imoabc_objectives_t a[3];
    imoabc_objectives_t b[4];
    double sc = -1.0;
    (void)state;
    a[0] = obj(1.0, 3.0);
    a[1] = obj(2.0, 2.0);
    a[2] = obj(3.0, 1.0);
    b[0] = obj(1.0, 3.0); /* equal to a[0]: covered (weak dominance) */
    b[1] = obj(2.5, 2.5); /* dominated by a[1] */
    b[2] = obj(0.5, 4.0); /* shorter than all of A: not covered */
    b[3] = obj(4.0, 0.5); /* safer than all of A: not covered */
    assert_int_equal(imoabc_set_coverage(a, 3, b, 4, &sc), IMOABC_OK);
    check_close(sc, 0.5, 0.0, "SC(A,B) = 2/4");
    /* Only a[0] is covered, by its equal b[0]: SC(B, A) = 1/3. */
    assert_int_equal(imoabc_set_coverage(b, 4, a, 3, &sc), IMOABC_OK);
    check_close(sc, 1.0 / 3.0, 1e-15, "SC(B,A) = 1/3");
    /* A set covers itself entirely under weak dominance. */
    assert_int_equal(imoabc_set_coverage(a, 3, a, 3, &sc), IMOABC_OK);
    check_close(sc, 1.0, 0.0, "SC(A,A)");
    /* equal in one objective, better in the other: covered */
    b[0] = obj(1.0, 3.5);
    assert_int_equal(imoabc_set_coverage(a, 1, b, 1, &sc), IMOABC_OK);
    check_close(sc, 1.0, 0.0, "tie in length");
}

static void test_sc_empty(void **state)
{
    imoabc_objectives_t a[1];
    double sc = -1.0;
    (void)state;
    a[0] = obj(1.0, 1.0);
    assert_int_equal(imoabc_set_coverage(a, 1, NULL, 0, &sc), IMOABC_OK);
    check_close(sc, 0.0, 0.0, "B empty");
    sc = -1.0;
    assert_int_equal(imoabc_set_coverage(NULL, 0, a, 1, &sc), IMOABC_OK);
    check_close(sc, 0.0, 0.0, "A empty");
    sc = -1.0;
    assert_int_equal(imoabc_set_coverage(NULL, 0, NULL, 0, &sc), IMOABC_OK);
    check_close(sc, 0.0, 0.0, "both empty");
}

static void test_sc_errors(void **state)
{
    imoabc_objectives_t a[1];
    imoabc_objectives_t bad[1];
    double sc = 0.0;
    (void)state;
    a[0] = obj(1.0, 1.0);
    bad[0] = obj(NAN, 1.0);
    assert_int_equal(imoabc_set_coverage(a, 1, a, 1, NULL), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_set_coverage(a, -1, a, 1, &sc), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_set_coverage(a, 1, a, -1, &sc), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_set_coverage(NULL, 1, a, 1, &sc), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_set_coverage(a, 1, NULL, 1, &sc), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_set_coverage(bad, 1, a, 1, &sc), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_set_coverage(a, 1, bad, 1, &sc), IMOABC_ERR_INVAL);
}

/* ---- knee and RPI ----------------------------------------------------- */

static void test_knee_worked(void **state)
{
    imoabc_objectives_t p[4];
    imoabc_objectives_t ideal = obj(100.0, 0.0);
    imoabc_objectives_t nadir = obj(300.0, 50.0);
    int32_t k = -1;
    (void)state;
    /* normalised and squared distances to (0, 0):
     *  (110, 40) -> (0.05, 0.8)  0.6425
     *  (200, 10) -> (0.5, 0.2)   0.29
     *  (150, 20) -> (0.25, 0.4)  0.2225  <- knee
     *  (250, 2)  -> (0.75, 0.04) 0.5641 */
    p[0] = obj(110.0, 40.0);
    p[1] = obj(200.0, 10.0);
    p[2] = obj(150.0, 20.0);
    p[3] = obj(250.0, 2.0);
    assert_int_equal(imoabc_knee(p, 4, ideal, nadir, &k), IMOABC_OK);
    /* Normalisation matters: in raw units (110, 40) is nearest (41.2 vs 53.9). */
    assert_int_equal(k, 2);
    /* one member is its own knee */
    assert_int_equal(imoabc_knee(p + 3, 1, ideal, nadir, &k), IMOABC_OK);
    assert_int_equal(k, 0);

    /* exact tie: (0.25, 0.5) and (0.5, 0.25) both give 0.3125; lower index */
    p[0] = obj(150.0, 25.0);
    p[1] = obj(200.0, 12.5);
    assert_int_equal(imoabc_knee(p, 2, ideal, nadir, &k), IMOABC_OK);
    assert_int_equal(k, 0);
    p[0] = obj(200.0, 12.5);
    p[1] = obj(150.0, 25.0);
    assert_int_equal(imoabc_knee(p, 2, ideal, nadir, &k), IMOABC_OK);
    assert_int_equal(k, 0);
}

static void test_knee_errors(void **state)
{
    imoabc_objectives_t p[2];
    imoabc_objectives_t ideal = obj(100.0, 0.0);
    imoabc_objectives_t nadir = obj(300.0, 50.0);
    int32_t k = 0;
    (void)state;
    p[0] = obj(150.0, 20.0);
    p[1] = obj(150.0, NAN);
    assert_int_equal(imoabc_knee(p, 0, ideal, nadir, &k), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_knee(p, -3, ideal, nadir, &k), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_knee(NULL, 1, ideal, nadir, &k), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_knee(p, 1, ideal, nadir, NULL), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_knee(p, 1, ideal, obj(100.0, 50.0), &k), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_knee(p, 1, ideal, obj(300.0, 0.0), &k), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_knee(p, 1, ideal, obj(NAN, 50.0), &k), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_knee(p, 2, ideal, nadir, &k), IMOABC_ERR_INVAL);
    /* A normalised value beyond a double is refused; below that, points
     * whose squared norms would overflow are still told apart: 1e200 is
     * nearer the ideal than 1e250 (by hand: both norms are finite). */
    p[0] = obj(1e300, 1e300);
    p[1] = obj(1e200, 1e200);
    assert_int_equal(imoabc_knee(p, 2, obj(0.0, 0.0), obj(1e-10, 1e-10), &k), IMOABC_ERR_INVAL);
    p[0] = obj(1e250, 1e250);
    k = -1;
    assert_int_equal(imoabc_knee(p, 2, obj(0.0, 0.0), obj(1.0, 1.0), &k), IMOABC_OK);
    assert_int_equal(k, 1);
    assert_int_equal(imoabc_knee(p, 1, obj(-DBL_MAX, 0.0), obj(DBL_MAX, 1.0), &k),
                     IMOABC_ERR_INVAL);
}

static void test_rpi(void **state)
{
    double r = -1.0;
    (void)state;
    /* (0.8 - 0.6) / 0.8 * 100 = 25 */
    assert_int_equal(imoabc_rpi(0.8, 0.6, &r), IMOABC_OK);
    check_close(r, 25.0, 1e-12, "rpi 25");
    assert_int_equal(imoabc_rpi(0.5, 0.5, &r), IMOABC_OK);
    check_close(r, 0.0, 0.0, "rpi 0");
    /* paper Table 6, Map1, IMO-ABC-NH: (0.9045 - 0.9014) / 0.9045 * 100 = 0.3427... */
    assert_int_equal(imoabc_rpi(0.9045, 0.9014, &r), IMOABC_OK);
    check_close(r, 0.34, 0.005, "paper Table 6");
    /* a value above the "best" gives a negative RPI, not an error */
    assert_int_equal(imoabc_rpi(0.5, 0.55, &r), IMOABC_OK);
    check_close(r, -10.0, 1e-12, "rpi negative");

    assert_int_equal(imoabc_rpi(0.0, 0.0, &r), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_rpi(-0.5, 0.1, &r), IMOABC_ERR_INVAL);
    /* A denormal best: the ratio would be -inf. */
    assert_int_equal(imoabc_rpi(1e-320, 1.0, &r), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_rpi(NAN, 0.1, &r), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_rpi(INFINITY, 0.1, &r), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_rpi(0.5, NAN, &r), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_rpi(0.5, -INFINITY, &r), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_rpi(0.5, 0.1, NULL), IMOABC_ERR_INVAL);
}

/* The one nadir rule: finite, length beyond |ST| by more than 1e-9 |ST|,
 * safety at least one cost quantum (2^-20). Hand-picked boundary cases. */
static void test_nadir_usable(void **state)
{
    const double q = 1.0 / IMOABC_COST_QUANTUM;
    (void)state;
    assert_true(imoabc_nadir_usable(obj(400.0, 10.0), 260.0));
    assert_true(imoabc_nadir_usable(obj(400.0, q), 260.0));
    assert_false(imoabc_nadir_usable(obj(400.0, q * 0.5), 260.0));
    assert_false(imoabc_nadir_usable(obj(400.0, 2.2e-310), 260.0));
    assert_false(imoabc_nadir_usable(obj(400.0, 0.0), 260.0));
    assert_false(imoabc_nadir_usable(obj(260.0 + 1e-8, 10.0), 260.0));
    assert_true(imoabc_nadir_usable(obj(260.0 + 1e-6, 10.0), 260.0));
    assert_false(imoabc_nadir_usable(obj(260.0, 10.0), 260.0));
    /* Ideal length not known yet: only "beyond 0". */
    assert_true(imoabc_nadir_usable(obj(1e-3, 10.0), 0.0));
    assert_false(imoabc_nadir_usable(obj(0.0, 10.0), 0.0));
    assert_false(imoabc_nadir_usable(obj(NAN, 10.0), 0.0));
    assert_false(imoabc_nadir_usable(obj(400.0, INFINITY), 0.0));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_normalize_worked),
        cmocka_unit_test(test_normalize_errors),
        cmocka_unit_test(test_hv_worked),
        cmocka_unit_test(test_hv_scratch_may_alias),
        cmocka_unit_test(test_hv_errors),
        cmocka_unit_test(test_hv_vs_inclusion_exclusion),
        cmocka_unit_test(test_hv_vs_lattice_count),
        cmocka_unit_test(test_sc_worked),
        cmocka_unit_test(test_sc_empty),
        cmocka_unit_test(test_sc_errors),
        cmocka_unit_test(test_knee_worked),
        cmocka_unit_test(test_knee_errors),
        cmocka_unit_test(test_rpi),
        cmocka_unit_test(test_nadir_usable),
    };
    return cmocka_run_group_tests_name("metrics", tests, NULL, NULL);
}
