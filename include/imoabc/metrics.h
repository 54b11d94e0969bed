/*
 * imoabc/metrics.h - quality indicators of a front (paper 4.2).
 *
 * All objectives are minimised. Normalisation is explicit and shared:
 *   n = (f - ideal) / (nadir - ideal)   per objective,
 * with ideal = (|ST|, 0) and the nadir frozen per map. A nadir component
 * that does not exceed its ideal is an INVAL error.
 */
#ifndef IMOABC_METRICS_H
#define IMOABC_METRICS_H

#include <stdint.h>

#include "imoabc/path.h"
#include "imoabc/status.h"

#ifdef __cplusplus
extern "C" {
#endif

/* 1 when nadir can normalise fronts of a task whose ideal length (|ST|) is
 * ideal_length (0 when not known yet): finite, length above ideal_length by
 * more than 1e-9 of it (and above 0), safety at least one cost quantum
 * (1 / IMOABC_COST_QUANTUM, the least non-zero cell cost). A smaller span
 * passes "> 0" but makes every normalised value infinite. The planners,
 * the map parser and the LCM map check all apply this one rule. */
int32_t imoabc_nadir_usable(imoabc_objectives_t nadir, double ideal_length);

/* Normalise n points. in and out may be the same array. Errors: INVAL
 * (NULL with n > 0, negative n, non-finite values, a nadir not strictly
 * beyond the ideal or a span beyond a double, a normalised value that
 * overflows); out is then untouched. */
imoabc_status_t imoabc_normalize(const imoabc_objectives_t *in, int32_t n,
                                 imoabc_objectives_t ideal, imoabc_objectives_t nadir,
                                 imoabc_objectives_t *out);

/* Exact 2-D hypervolume of the points (already normalised) against the
 * reference point (ref_l, ref_s), usually (1, 1). Points need not be mutually
 * non-dominated; points that do not strictly dominate the reference add
 * nothing. scratch holds n points and is overwritten. Result in *hv.
 * Errors: INVAL (NULL with n > 0, negative n, non-finite, or finite values
 * whose area overflows a double; *hv is then untouched). */
imoabc_status_t imoabc_hypervolume(const imoabc_objectives_t *pts, int32_t n,
                                   imoabc_objectives_t ref, imoabc_objectives_t *scratch,
                                   double *hv);

/* Set coverage SC(A, B): the fraction of B weakly dominated by some member
 * of A (equal points count as covered). SC is 0 when B is empty.
 * Errors: INVAL. */
imoabc_status_t imoabc_set_coverage(const imoabc_objectives_t *a, int32_t na,
                                    const imoabc_objectives_t *b, int32_t nb, double *sc);

/* Knee: index of the member nearest the ideal point in normalised space
 * (eq. 3.1); ties go to the lower index. Errors: INVAL (n < 1, bad nadir,
 * non-finite points, a normalised value that overflows a double). */
imoabc_status_t imoabc_knee(const imoabc_objectives_t *pts, int32_t n,
                            imoabc_objectives_t ideal, imoabc_objectives_t nadir,
                            int32_t *knee);

/* Relative percentage increase (eq. 4.3): (hv_best - hv) / hv_best * 100.
 * Errors: INVAL (hv_best <= 0, non-finite values, or a result that
 * overflows; *rpi is then untouched). */
imoabc_status_t imoabc_rpi(double hv_best, double hv, double *rpi);

#ifdef __cplusplus
}
#endif

#endif /* IMOABC_METRICS_H */
