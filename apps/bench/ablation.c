/*
 * apps/bench/ablation.c - the ablation study (Tables 6-8): IMO-ABC against
 * IMO-ABC-NH, -NV and -NG (without hybrid initialisation, without
 * variable-neighbourhood search, without global search): mean Hv, RPI and
 * a Wilcoxon rank-sum test per pair, on every map.
 *
 * Writes ablation-runs.csv and ablation-{nh,nv,ng}.{md,csv}.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "bench.h"
#include "bench/stats.h"

int bench_study_ablation(const bench_t *b)
{
    static const algo_t algs[4] = {ALG_IMOABC, ALG_NH, ALG_NV, ALG_NG};
    static const char *const file[4] = {"", "ablation-nh", "ablation-nv", "ablation-ng"};
    static const char *const what[4] = {"", "hybrid initialisation (Table 6)",
                                        "variable-neighbourhood search (Table 7)",
                                        "global search (Table 8)"};
    static imoabc_table_t t;
    double x[MAX_RUNS], y[MAX_RUNS];
    int32_t njobs = 0, v, m;
    job_t *jobs = bench_make_jobs(b, algs, 4, &njobs);
    record_t *recs = NULL;
    int rc = 0;

    if (jobs == NULL || bench_run_all(b, jobs, njobs, &recs, "ablation") != 0) {
        free(jobs);
        return EXIT_RUN;
    }
    rc = bench_write_runs_csv(b, "ablation-runs", jobs, recs, njobs);
    for (v = 1; v < 4 && rc == 0; ++v) {
        double sum[6] = {0, 0, 0, 0, 0, 0};
        char title[160];
        int32_t row, c;
        imoabc_table_init(&t, 10);
        imoabc_table_head(&t, 0, "Map", IMOABC_ALIGN_LEFT);
        imoabc_table_head(&t, 1, "Best Hv", IMOABC_ALIGN_RIGHT);
        imoabc_table_head(&t, 2, "IMO-ABC Hv", IMOABC_ALIGN_RIGHT);
        snprintf(title, sizeof title, "%s Hv", algo_name[algs[v]]);
        imoabc_table_head(&t, 3, title, IMOABC_ALIGN_RIGHT);
        imoabc_table_head(&t, 4, "RPI IMO-ABC", IMOABC_ALIGN_RIGHT);
        imoabc_table_head(&t, 5, "RPI variant", IMOABC_ALIGN_RIGHT);
        imoabc_table_head(&t, 6, "sd IMO-ABC", IMOABC_ALIGN_RIGHT);
        imoabc_table_head(&t, 7, "sd variant", IMOABC_ALIGN_RIGHT);
        imoabc_table_head(&t, 8, "U (IMO-ABC)", IMOABC_ALIGN_RIGHT);
        imoabc_table_head(&t, 9, "p (rank-sum)", IMOABC_ALIGN_RIGHT);
        for (m = 0; m < b->nmaps; ++m) {
            double ma, sa, mb, sb, best, ra, rb;
            imoabc_ranksum_t w;
            int32_t na = bench_collect(jobs, recs, njobs, ALG_IMOABC, m, F_HV, x);
            int32_t nb = bench_collect(jobs, recs, njobs, algs[v], m, F_HV, y);
            if (imoabc_bench_mean_sd(x, na, &ma, &sa) != IMOABC_OK ||
                imoabc_bench_mean_sd(y, nb, &mb, &sb) != IMOABC_OK ||
                imoabc_bench_ranksum(x, na, y, nb, &w) != IMOABC_OK) {
                rc = EXIT_RUN;
                break;
            }
            best = ma > mb ? ma : mb;
            if (best <= 0.0 || imoabc_rpi(best, ma, &ra) != IMOABC_OK ||
                imoabc_rpi(best, mb, &rb) != IMOABC_OK) {
                ra = NAN;
                rb = NAN;
            }
            imoabc_table_add_row(&t, &row);
            imoabc_table_text(&t, row, 0, b->maps[m].info.name);
            imoabc_table_num(&t, row, 1, best, 4);
            imoabc_table_num(&t, row, 2, ma, 4);
            imoabc_table_num(&t, row, 3, mb, 4);
            imoabc_table_num(&t, row, 4, ra, 2);
            imoabc_table_num(&t, row, 5, rb, 2);
            imoabc_table_num(&t, row, 6, sa, 4);
            imoabc_table_num(&t, row, 7, sb, 4);
            imoabc_table_num(&t, row, 8, w.u_a, 1);
            imoabc_table_num(&t, row, 9, w.p_two_sided, 4);
            sum[0] += best;
            sum[1] += ma;
            sum[2] += mb;
            sum[3] += ra;
            sum[4] += rb;
        }
        if (rc != 0) {
            break;
        }
        imoabc_table_add_row(&t, &row);
        imoabc_table_text(&t, row, 0, "Mean");
        for (c = 0; c < 5; ++c) {
            imoabc_table_num(&t, row, c + 1, sum[c] / (double)b->nmaps, c < 3 ? 4 : 2);
        }
        snprintf(title, sizeof title, "IMO-ABC against %s: without %s, %d runs", algo_name[algs[v]],
                 what[v], (int)b->runs);
        rc = bench_write_table(b, &t, file[v], title) == 0 ? 0 : EXIT_OUTPUT;
    }
    bench_free_records(recs, njobs);
    free(jobs);
    return rc;
}
