/*
 * apps/plan_curves.c - imoabc-plan --min-turn-radius R (apps/plan.h): the
 * Pareto set smoothed into curves of radius >= R, evaluated on the curves
 * as sampled and filtered again by the library (imoabc_smooth_set,
 * docs/smoothing.md), then told and written as curves.
 */
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "imoabc/front.h"
#include "imoabc/metrics.h"

#include "plan.h"

static double clock_ms(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec * 1e3 + (double)ts.tv_nsec / 1e6;
}

void plan_curves_free(curve_mem_t *mem)
{
    free(mem->pool);
    free(mem->curve);
    free(mem->drawn);
    free(mem->order);
    free(mem->obj);
    free(mem->paths);
    free(mem->entries);
}

/* The library's smoothing of the set into mem's buffers; OK or its error. */
static imoabc_status_t smooth_all(const options_t *o, const world_t *w, curve_mem_t *mem,
                                  const outcome_t *out, imoabc_curve_set_t *set)
{
    imoabc_smooth_config_t cfg;
    imoabc_segcache_t cache;
    int64_t bound;
    size_t n = (size_t)out->count;
    imoabc_status_t st;

    imoabc_smooth_config_default(&cfg);
    cfg.min_radius = o->min_turn_radius;
    st = imoabc_smooth_set_bound(&w->grid, &cfg, out->paths, out->count, &bound);
    if (st != IMOABC_OK) {
        return st;
    }
    mem->pool = malloc(sizeof *mem->pool * (size_t)bound);
    mem->curve = malloc(sizeof *mem->curve * n);
    mem->drawn = malloc(sizeof *mem->drawn * n);
    mem->order = malloc(sizeof *mem->order * n);
    mem->obj = malloc(sizeof *mem->obj * 3 * n); /* and 2 n: the Hv's work space */
    mem->paths = malloc(sizeof *mem->paths * n);
    mem->entries = malloc(sizeof *mem->entries * IMOABC_SEG_CACHE_ENTRIES);
    if (mem->pool == NULL || mem->curve == NULL || mem->drawn == NULL || mem->order == NULL ||
        mem->obj == NULL || mem->paths == NULL || mem->entries == NULL) {
        return IMOABC_ERR_NOMEM;
    }
    st = imoabc_segcache_init(&cache, mem->entries, IMOABC_SEG_CACHE_ENTRIES);
    if (st == IMOABC_OK) {
        st = imoabc_curve_set_init(set, mem->curve, mem->order, mem->obj, out->count, mem->pool,
                                   bound);
    }
    return st == IMOABC_OK ? imoabc_smooth_set(&w->grid, &cfg, out->paths, out->count, &cache, set)
                           : st;
}

int plan_curves(const options_t *o, const world_t *w, curve_mem_t *mem, outcome_t *out)
{
    imoabc_curve_set_t set;
    double t0 = clock_ms();
    int32_t k;
    imoabc_status_t st;

    if (o->min_turn_radius <= 0.0 || out->count < 1) {
        return 0;
    }
    st = smooth_all(o, w, mem, out, &set);
    if (st != IMOABC_OK) {
        /* The paths are the planner's, free by its traversal: no failure
         * but memory is expected here. */
        return fail(st == IMOABC_ERR_NOMEM ? EXIT_CAPACITY : EXIT_INTERNAL,
                    "%s: smoothing the Pareto set with --min-turn-radius %g: %s", o->map,
                    o->min_turn_radius, imoabc_status_str(st));
    }
    /* The members left, in the filter's order, as the output stage reads a
     * planner's result: each with its curve's objectives. */
    for (k = 0; k < set.kept; ++k) {
        imoabc_path_copy(&mem->paths[k], &out->paths[set.order[k]]);
        mem->paths[k].obj = set.obj[k];
        mem->drawn[k] = set.curve[set.order[k]];
        out->samples += mem->drawn[k].count;
    }
    out->planned = out->count;
    out->paths = mem->paths;
    out->curves = mem->drawn;
    out->count = set.kept;
    out->blends = set.blends;
    out->shrunk = set.shrunk;
    out->corners_kept = set.corners_kept;
    out->polyline_hv = out->hv;
    if (imoabc_knee(set.obj, set.kept, out->ideal, out->nadir, &out->knee) != IMOABC_OK) {
        out->knee = 0;
    }
    out->hv = imoabc_front_hv_points(set.obj, set.kept, out->ideal, out->nadir,
                                     mem->obj + out->planned);
    out->smooth_ms = clock_ms() - t0;
    return 0;
}

void print_curves_summary(const options_t *o, const outcome_t *out)
{
    if (out->curves == NULL) {
        return;
    }
    printf("curves      R %g: %d of %d smoothed paths non-dominated on their curves "
           "(polyline Hv %.4f)\n",
           o->min_turn_radius, (int)out->count, (int)out->planned, out->polyline_hv);
    printf("blends      %d arcs (%d shrunk to clear an obstacle), %lld samples\n",
           (int)out->blends, (int)out->shrunk, (long long)out->samples);
    if (out->corners_kept > 0) {
        printf("kept        %d corners: no arc of radius >= %g fits there; the robot stops "
               "and turns in place\n",
               (int)out->corners_kept, o->min_turn_radius);
    } else {
        printf("kept        0 corners\n");
    }
    printf("smoothing   %.2f ms\n", out->smooth_ms);
}

int write_curves_csv(const char *file, const outcome_t *r)
{
    FILE *f = fopen(file, "w");
    int32_t i, k;
    if (f == NULL) {
        return 0;
    }
    fprintf(f, "path,point,x,y,heading_rad,curvature,s,kept\n");
    for (i = 0; i < r->count; ++i) {
        const imoabc_curve_t *c = &r->curves[i];
        for (k = 0; k < c->count; ++k) {
            const imoabc_sample_t *q = &c->sample[k];
            fprintf(f, "%d,%d,%.17g,%.17g,%.17g,%.17g,%.17g,%d\n", (int)i, (int)k, q->x, q->y,
                    q->heading_rad, q->curvature, q->s,
                    (q->flags & IMOABC_SAMPLE_KEPT) != 0u ? 1 : 0);
        }
    }
    return fclose(f) == 0;
}
