/*
 * apps/bench/nadir.c - the nadir point derived from the union of all final
 * fronts (every algorithm, the ablations and BOA*) against the frozen one
 * in each map file, with IMO-ABC's and BOA*'s Hv under both.
 *
 * Writes nadir.{md,csv}.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "bench.h"

/* The nadir study's union: final fronts of every algorithm and BOA*. */
#define UNION_CAP (ALG_COUNT * MAX_RUNS * IMOABC_MAX_ARCHIVE + MAX_BOA)

typedef struct {
    imoabc_objectives_t p;
    int32_t src; /* algo_t, or ALG_COUNT for BOA* */
} upoint_t;

static int cmp_upoint(const void *a, const void *b)
{
    const upoint_t *x = a, *y = b;
    if (x->p.length != y->p.length) {
        return x->p.length < y->p.length ? -1 : 1;
    }
    if (x->p.safety != y->p.safety) {
        return x->p.safety < y->p.safety ? -1 : 1;
    }
    return x->src - y->src;
}

/* The nadir of the non-dominated points of u[0..n) (sorted in place by
 * length, then safety; a point is kept when it is strictly safer than
 * every shorter kept point): the longest length and the worst safety among
 * them, and which source each came from. Returns how many were kept. */
static int32_t union_nadir(upoint_t *u, int32_t n, imoabc_objectives_t *dn, int32_t *src_l,
                           int32_t *src_s)
{
    double best_s = INFINITY;
    int32_t i, k = 0;

    dn->length = -INFINITY;
    dn->safety = -INFINITY;
    qsort(u, (size_t)n, sizeof *u, cmp_upoint);
    for (i = 0; i < n; ++i) {
        if (u[i].p.safety < best_s) {
            best_s = u[i].p.safety;
            k++;
            if (u[i].p.length > dn->length) {
                dn->length = u[i].p.length;
                *src_l = u[i].src;
            }
            if (u[i].p.safety > dn->safety) {
                dn->safety = u[i].p.safety;
                *src_s = u[i].src;
            }
        }
    }
    return k;
}

/* Mean Hv of IMO-ABC's final fronts on map m against ideal and nadir (0
 * without runs); -1 when a front's Hv cannot be computed. */
static int mean_imoabc_hv(const job_t *jobs, const record_t *recs, int32_t njobs, int32_t m,
                          imoabc_objectives_t ideal, imoabc_objectives_t nadir, double *mean)
{
    int32_t i, cnt = 0;
    double sum = 0.0;

    for (i = 0; i < njobs; ++i) {
        double h;
        if (jobs[i].map != m || jobs[i].algo != ALG_IMOABC) {
            continue;
        }
        if (bench_front_hv(recs[i].front, recs[i].count, ideal, nadir, &h) != IMOABC_OK) {
            return -1;
        }
        sum += h;
        cnt++;
    }
    *mean = cnt > 0 ? sum / cnt : 0.0;
    return 0;
}

/* The nadir derived from the union of every final front (all algorithms
 * and BOA*) against each map's frozen one, with IMO-ABC's and BOA*'s Hv
 * under both. */
int bench_study_nadir(const bench_t *b)
{
    algo_t algs[ALG_COUNT];
    int32_t nalgs = bench_compared(algs), njobs = 0, m, i, row;
    job_t *jobs;
    record_t *recs = NULL;
    upoint_t *u = malloc(UNION_CAP * sizeof *u);
    static imoabc_objectives_t boa[MAX_BOA];
    static imoabc_table_t t;
    int rc = 0;

    algs[nalgs++] = ALG_NH;
    algs[nalgs++] = ALG_NV;
    algs[nalgs++] = ALG_NG;
    jobs = bench_make_jobs(b, algs, nalgs, &njobs);
    if (u == NULL || jobs == NULL || bench_run_all(b, jobs, njobs, &recs, "nadir") != 0) {
        free(u);
        free(jobs);
        return EXIT_RUN;
    }
    imoabc_table_init(&t, 11);
    imoabc_table_head(&t, 0, "Map", IMOABC_ALIGN_LEFT);
    imoabc_table_head(&t, 1, "frozen nadir (Table 3)", IMOABC_ALIGN_RIGHT);
    imoabc_table_head(&t, 2, "derived nadir", IMOABC_ALIGN_RIGHT);
    imoabc_table_head(&t, 3, "length from", IMOABC_ALIGN_LEFT);
    imoabc_table_head(&t, 4, "safety from", IMOABC_ALIGN_LEFT);
    imoabc_table_head(&t, 5, "union points", IMOABC_ALIGN_RIGHT);
    imoabc_table_head(&t, 6, "non-dominated", IMOABC_ALIGN_RIGHT);
    imoabc_table_head(&t, 7, "IMO-ABC Hv, frozen", IMOABC_ALIGN_RIGHT);
    imoabc_table_head(&t, 8, "IMO-ABC Hv, derived", IMOABC_ALIGN_RIGHT);
    imoabc_table_head(&t, 9, "BOA* Hv, frozen", IMOABC_ALIGN_RIGHT);
    imoabc_table_head(&t, 10, "BOA* Hv, derived", IMOABC_ALIGN_RIGHT);
    for (m = 0; m < b->nmaps && rc == 0; ++m) {
        int32_t n = 0, k, nb, src_l = -1, src_s = -1;
        double hv_f = 0.0, hv_d = 0.0, hb_f = 0.0, hb_d = 0.0;
        imoabc_objectives_t dn;
        char cell[IMOABC_TABLE_CELL];
        const map_t *mp = &b->maps[m];
        for (i = 0; i < njobs; ++i) {
            int32_t q;
            if (jobs[i].map != m) {
                continue;
            }
            for (q = 0; q < recs[i].count && n < UNION_CAP; ++q) {
                u[n].p = recs[i].front[q];
                u[n].src = (int32_t)jobs[i].algo;
                n++;
            }
        }
        nb = bench_boa_front(mp, boa, MAX_BOA);
        if (nb < 1) {
            fprintf(stderr, "imoabc-bench: BOA* failed on %s\n", mp->info.name);
            rc = EXIT_RUN;
            break;
        }
        for (i = 0; i < nb && n < UNION_CAP; ++i) {
            u[n].p = boa[i];
            u[n].src = ALG_COUNT;
            n++;
        }
        k = union_nadir(u, n, &dn, &src_l, &src_s);
        if (mean_imoabc_hv(jobs, recs, njobs, m, mp->ideal, mp->nadir, &hv_f) != 0 ||
            mean_imoabc_hv(jobs, recs, njobs, m, mp->ideal, dn, &hv_d) != 0) {
            rc = EXIT_RUN;
        }
        if (bench_front_hv(boa, nb, mp->ideal, mp->nadir, &hb_f) != IMOABC_OK ||
            bench_front_hv(boa, nb, mp->ideal, dn, &hb_d) != IMOABC_OK) {
            hb_f = NAN;
            hb_d = NAN;
        }
        imoabc_table_add_row(&t, &row);
        imoabc_table_text(&t, row, 0, mp->info.name);
        snprintf(cell, sizeof cell, "(%.2f, %.2f)", mp->nadir.length, mp->nadir.safety);
        imoabc_table_text(&t, row, 1, cell);
        snprintf(cell, sizeof cell, "(%.2f, %.2f)", dn.length, dn.safety);
        imoabc_table_text(&t, row, 2, cell);
        imoabc_table_text(&t, row, 3, src_l == ALG_COUNT ? "BOA*" : algo_name[src_l]);
        imoabc_table_text(&t, row, 4, src_s == ALG_COUNT ? "BOA*" : algo_name[src_s]);
        imoabc_table_num(&t, row, 5, n, 0);
        imoabc_table_num(&t, row, 6, k, 0);
        imoabc_table_num(&t, row, 7, hv_f, 4);
        imoabc_table_num(&t, row, 8, hv_d, 4);
        imoabc_table_num(&t, row, 9, hb_f, 4);
        imoabc_table_num(&t, row, 10, hb_d, 4);
    }
    if (rc == 0 && bench_write_table(b, &t, "nadir",
                               "Nadir points: frozen in the map files against derived from the "
                               "union of all final fronts") != 0) {
        rc = EXIT_OUTPUT;
    }
    bench_free_records(recs, njobs);
    free(jobs);
    free(u);
    return rc;
}
