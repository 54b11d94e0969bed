/*
 * apps/bench/taguchi.c - the Taguchi L16(4^3) study of Ps, Lm and
 * [Kmin, Kmax] (Tables 4-5, Figure 8): mean Hv of IMO-ABC per experiment
 * against the paper's, and the main effects of each factor.
 *
 * Writes taguchi-runs.csv, taguchi-l16.{md,csv} and taguchi-effects.{md,csv}.
 */
#include <stdio.h>
#include <stdlib.h>

#include "bench.h"
#include "bench/stats.h"

/* Table 4's levels and Table 5's orthogonal array L16(4^3). */
static const int32_t tg_ps[4] = {50, 100, 150, 200};
static const int32_t tg_lm[4] = {5, 10, 15, 20};
static const double tg_k[4][2] = {{1.0, 1.0}, {0.1, 0.9}, {0.6, 0.9}, {0.1, 0.5}};
static const int32_t tg_l16[16][3] = {{1, 1, 1}, {1, 2, 2}, {1, 3, 3}, {1, 4, 4},
                                      {2, 1, 2}, {2, 2, 1}, {2, 3, 4}, {2, 4, 3},
                                      {3, 1, 3}, {3, 2, 4}, {3, 3, 1}, {3, 4, 2},
                                      {4, 1, 4}, {4, 2, 3}, {4, 3, 2}, {4, 4, 1}};
static const double tg_paper_hv[16] = {0.8741, 0.8749, 0.8752, 0.8764, 0.8836, 0.8940,
                                       0.9027, 0.8909, 0.8787, 0.8821, 0.8805, 0.8849,
                                       0.8764, 0.8836, 0.8877, 0.8856};

int bench_study_taguchi(const bench_t *b)
{
    static imoabc_table_t t;
    int32_t njobs = 16 * b->nmaps * b->runs, e, m, r, n = 0, row, f, l;
    job_t *jobs = calloc((size_t)njobs, sizeof *jobs);
    record_t *recs = NULL;
    double y[16], effect[3 * 4], delta[3];
    int32_t best[3];
    int rc = 0;

    if (jobs == NULL) {
        return EXIT_RUN;
    }
    for (e = 0; e < 16; ++e) {
        for (m = 0; m < b->nmaps; ++m) {
            for (r = 0; r < b->runs; ++r) {
                job_t *j = &jobs[n++];
                bench_job_default(j, ALG_IMOABC, m, r, b);
                j->population = tg_ps[tg_l16[e][0] - 1];
                j->limit = tg_lm[tg_l16[e][1] - 1];
                j->k_min = tg_k[tg_l16[e][2] - 1][0];
                j->k_max = tg_k[tg_l16[e][2] - 1][1];
            }
        }
    }
    if (bench_run_all(b, jobs, njobs, &recs, "taguchi") != 0) {
        free(jobs);
        return EXIT_RUN;
    }
    rc = bench_write_runs_csv(b, "taguchi-runs", jobs, recs, njobs) == 0 ? 0 : EXIT_OUTPUT;

    imoabc_table_init(&t, 6 + b->nmaps);
    imoabc_table_head(&t, 0, "Exp.", IMOABC_ALIGN_RIGHT);
    imoabc_table_head(&t, 1, "Ps", IMOABC_ALIGN_RIGHT);
    imoabc_table_head(&t, 2, "Lm", IMOABC_ALIGN_RIGHT);
    imoabc_table_head(&t, 3, "[Kmin, Kmax]", IMOABC_ALIGN_RIGHT);
    imoabc_table_head(&t, 4, "mean Hv", IMOABC_ALIGN_RIGHT);
    imoabc_table_head(&t, 5, "paper (Table 5)", IMOABC_ALIGN_RIGHT);
    for (m = 0; m < b->nmaps; ++m) {
        imoabc_table_head(&t, 6 + m, b->maps[m].info.name, IMOABC_ALIGN_RIGHT);
    }
    for (e = 0; e < 16; ++e) {
        char k[32];
        double all = 0.0;
        imoabc_table_add_row(&t, &row);
        imoabc_table_num(&t, row, 0, e + 1, 0);
        imoabc_table_num(&t, row, 1, tg_ps[tg_l16[e][0] - 1], 0);
        imoabc_table_num(&t, row, 2, tg_lm[tg_l16[e][1] - 1], 0);
        snprintf(k, sizeof k, "[%.1f, %.1f]", tg_k[tg_l16[e][2] - 1][0],
                 tg_k[tg_l16[e][2] - 1][1]);
        imoabc_table_text(&t, row, 3, k);
        for (m = 0; m < b->nmaps; ++m) {
            double s = 0.0;
            for (r = 0; r < b->runs; ++r) {
                s += recs[(e * b->nmaps + m) * b->runs + r].hv;
            }
            imoabc_table_num(&t, row, 6 + m, s / b->runs, 4);
            all += s;
        }
        y[e] = all / (double)(b->nmaps * b->runs);
        imoabc_table_num(&t, row, 4, y[e], 4);
        imoabc_table_num(&t, row, 5, tg_paper_hv[e], 4);
    }
    if (rc == 0 && bench_write_table(b, &t, "taguchi-l16",
                               "Taguchi L16(4^3): mean Hv over all maps and runs (Table 5)") !=
                       0) {
        rc = EXIT_OUTPUT;
    }

    /* Main effects, ours and the paper's (from Table 5's responses). */
    if (rc == 0) {
        static const char *const fname[3] = {"Ps", "Lm", "[Kmin, Kmax]"};
        double peff[3 * 4], pdelta[3];
        int32_t pbest[3];
        if (imoabc_bench_taguchi_effects(&tg_l16[0][0], y, 16, 3, 4, effect, delta, best) !=
                IMOABC_OK ||
            imoabc_bench_taguchi_effects(&tg_l16[0][0], tg_paper_hv, 16, 3, 4, peff, pdelta,
                                         pbest) != IMOABC_OK) {
            rc = EXIT_RUN;
        } else {
            imoabc_table_init(&t, 9);
            imoabc_table_head(&t, 0, "Factor", IMOABC_ALIGN_LEFT);
            imoabc_table_head(&t, 1, "Source", IMOABC_ALIGN_LEFT);
            for (l = 0; l < 4; ++l) {
                char h[16];
                snprintf(h, sizeof h, "Level %d", (int)(l + 1));
                imoabc_table_head(&t, 2 + l, h, IMOABC_ALIGN_RIGHT);
            }
            imoabc_table_head(&t, 6, "Delta", IMOABC_ALIGN_RIGHT);
            imoabc_table_head(&t, 7, "Best level", IMOABC_ALIGN_RIGHT);
            imoabc_table_head(&t, 8, "Best value", IMOABC_ALIGN_RIGHT);
            for (f = 0; f < 3; ++f) {
                int32_t src;
                for (src = 0; src < 2; ++src) {
                    const double *ef = src == 0 ? effect : peff;
                    int32_t bl = src == 0 ? best[f] : pbest[f];
                    char v[32];
                    imoabc_table_add_row(&t, &row);
                    imoabc_table_text(&t, row, 0, fname[f]);
                    imoabc_table_text(&t, row, 1, src == 0 ? "ours" : "paper");
                    for (l = 0; l < 4; ++l) {
                        imoabc_table_num(&t, row, 2 + l, ef[f * 4 + l], 4);
                    }
                    imoabc_table_num(&t, row, 6, src == 0 ? delta[f] : pdelta[f], 4);
                    imoabc_table_num(&t, row, 7, bl, 0);
                    if (f == 0) {
                        snprintf(v, sizeof v, "%d", (int)tg_ps[bl - 1]);
                    } else if (f == 1) {
                        snprintf(v, sizeof v, "%d", (int)tg_lm[bl - 1]);
                    } else {
                        snprintf(v, sizeof v, "[%.1f, %.1f]", tg_k[bl - 1][0], tg_k[bl - 1][1]);
                    }
                    imoabc_table_text(&t, row, 8, v);
                }
            }
            if (bench_write_table(b, &t, "taguchi-effects",
                            "Taguchi main effects: mean Hv per factor level (Figure 8)") != 0) {
                rc = EXIT_OUTPUT;
            }
        }
    }
    bench_free_records(recs, njobs);
    free(jobs);
    return rc;
}
