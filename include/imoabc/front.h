/*
 * imoabc/front.h - the bookkeeping every planner of the core shares:
 * evaluation through a segment cache, the bounded archive of non-dominated
 * paths, normalisation against the ideal and nadir points, the per-iteration
 * hypervolume record and the result view.
 *
 * IMO-ABC, NSGA-II and MO-PSO each embed one imoabc_front_t, so the three
 * measure, archive and report in exactly the same way. Applications read
 * results through each planner's _result function; the fields are internal.
 *
 * Memory: imoabc_front_size(capacity, max_iterations) bytes of the caller's
 * buffer, carved by imoabc_front_init, which must stay alive as long as the
 * front. Nothing allocates.
 */
#ifndef IMOABC_FRONT_H
#define IMOABC_FRONT_H

#include <stddef.h>
#include <stdint.h>

#include "imoabc/archive.h"
#include "imoabc/grid.h"
#include "imoabc/path.h"
#include "imoabc/status.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Entries of each planner's segment cache (a power of two). */
#ifndef IMOABC_SEG_CACHE_ENTRIES
#define IMOABC_SEG_CACHE_ENTRIES 4096u
#endif

/* The result of a run, pointing into planner-owned memory that stays valid
 * until the next step or init of that planner. */
typedef struct {
    const imoabc_path_t *paths;  /* archive members, sorted by length ascending */
    int32_t count;               /* members; 0 when nothing was found yet */
    int32_t knee;                /* index of the knee (eq. 3.1), -1 when count == 0 */
    double hypervolume;          /* normalised Hv against (1, 1), in [0, 1] */
    int32_t iterations;          /* completed iterations */
    int64_t evaluations;         /* objective evaluations so far */
    const double *hv_history;    /* hv_history[i]: Hv after iteration i (0 = initial
                                    population), iterations + 1 entries */
    imoabc_objectives_t ideal;   /* (|ST|, 0) */
    imoabc_objectives_t nadir;   /* the nadir used for normalisation */
} imoabc_result_t;

typedef struct {
    imoabc_archive_t archive;          /* non-dominated paths found so far */
    imoabc_segcache_t cache;           /* segments already traced on this grid */
    imoabc_path_t *sorted;             /* the archive sorted by length, for results */
    int32_t sorted_count, sorted_valid;
    imoabc_objectives_t *objs, *objs_scratch; /* archive-sized work arrays */
    double *hv_history;                /* max_iterations + 1 entries */
    int32_t max_iterations;
    imoabc_objectives_t ideal, nadir;  /* normalisation */
    int64_t evaluations;               /* objective evaluations counted */
    int32_t last_inserted;             /* 1 when the last offer joined the archive */
} imoabc_front_t;

/* The checks every planner's init makes of its task, in this order: STATE
 * (grid not finalized), INVAL (non-finite point), OUTSIDE (start or goal
 * outside the map), BLOCKED (start or goal not free), INVAL (start equals
 * goal, or a nadir given that imoabc_nadir_usable refuses for |ST|),
 * NO_PATH (start and goal in different free regions: no path can exist). */
imoabc_status_t imoabc_task_check(const imoabc_grid_t *grid, imoabc_point_t start,
                                  imoabc_point_t goal, const imoabc_objectives_t *nadir);

/* For an OUTSIDE or BLOCKED status of imoabc_task_check (or of a planner's
 * init, which makes it): 1 when the start is the point at fault, 0 when it
 * is the goal. The start is tested first, by the same test, so that a
 * message can name the right one. */
int32_t imoabc_task_start_at_fault(const imoabc_grid_t *grid, imoabc_point_t start,
                                   imoabc_status_t st);

/* Bytes a front with this archive capacity and iteration bound needs; 0 when
 * either is out of range. */
size_t imoabc_front_size(int32_t archive_capacity, int32_t max_iterations);

/* Carve a front from buf (imoabc_front_size bytes, any alignment), with
 * ideal (|ST|, 0) for this start and goal and the given nadir (NULL: none
 * yet; set one with imoabc_front_set_nadir before the first Hv).
 * Errors: INVAL (NULL, archive_capacity < 2, max_iterations < 1, a start or
 * goal that is not finite or whose distance overflows), CAPACITY (archive
 * beyond IMOABC_MAX_ARCHIVE or iterations beyond IMOABC_MAX_ITERATIONS),
 * NOMEM. */
imoabc_status_t imoabc_front_init(imoabc_front_t *f, int32_t archive_capacity,
                                  int32_t max_iterations, imoabc_point_t start,
                                  imoabc_point_t goal, const imoabc_objectives_t *nadir,
                                  void *buf, size_t len);

/* Offer an evaluated, feasible path to the archive. Not counted: for a path
 * already counted when it was evaluated. */
imoabc_status_t imoabc_front_offer(imoabc_front_t *f, const imoabc_path_t *path);

/* Evaluate a candidate (counted) through the front's segment cache and
 * offer it. When sums is not NULL it also receives the summary of each of
 * the path's segments (imoabc_path_evaluate_summed). COLLISION when it
 * collides: operators keep paths feasible, so that is a bug to report, not
 * to hide. */
imoabc_status_t imoabc_front_evaluate(imoabc_front_t *f, const imoabc_grid_t *grid,
                                      imoabc_path_t *path, imoabc_seg_summary_t *sums);

/* Offer a candidate whose segment summaries its operators kept (sums, one
 * per segment, as imoabc_path_evaluate_summed writes them): its objectives
 * are summed from them (imoabc_path_objectives), with no segment traced,
 * and it is counted as one evaluation, as imoabc_front_evaluate counts. */
imoabc_status_t imoabc_front_offer_summed(imoabc_front_t *f, imoabc_path_t *path,
                                          const imoabc_seg_summary_t *sums);

/* The nadir a run uses when its map gives none: 1.1 times the worst
 * length and safety seen (safety at least 1, length beyond the ideal
 * length |ST|). */
imoabc_objectives_t imoabc_nadir_from_worst(double ideal_length, double worst_length,
                                            double worst_safety);

/* imoabc_nadir_from_worst for the front's ideal, frozen into the front. */
void imoabc_front_set_nadir_from_worst(imoabc_front_t *f, double worst_length,
                                       double worst_safety);

/* Normalised hypervolume of the archive against (1, 1). Objectives a few
 * ulps below the ideal (a straight path's summed length) count as 0, so the
 * value stays in [0, 1]. */
double imoabc_front_hv(imoabc_front_t *f);

/* The same Hv for any n points (a front re-evaluated elsewhere, such as on
 * its smoothed curves): normalised against ideal and nadir, values a few
 * ulps below the ideal counted as 0. work holds 2 n points; objs is left
 * as it is. 0 for n < 1, NULL, or a nadir that cannot normalise. */
double imoabc_front_hv_points(const imoabc_objectives_t *objs, int32_t n,
                              imoabc_objectives_t ideal, imoabc_objectives_t nadir,
                              imoabc_objectives_t *work);

/* hv_history[iteration] = the archive's Hv now (iteration <= max_iterations). */
void imoabc_front_record(imoabc_front_t *f, int32_t iteration);

/* Fill res: the archive sorted by length, its knee, Hv (from the record when
 * recorded, else computed now), the record itself. Errors: INVAL. */
imoabc_status_t imoabc_front_result(imoabc_front_t *f, int32_t iterations, int32_t recorded,
                                    imoabc_result_t *res);

#ifdef __cplusplus
}
#endif

#endif /* IMOABC_FRONT_H */
