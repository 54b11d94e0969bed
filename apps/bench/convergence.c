/*
 * apps/bench/convergence.c - Hv per iteration (Figure 15) of IMO-ABC, the
 * baselines and the ablations on every map, and the final mean Hv as a
 * ratio of the exact BOA* front's Hv.
 *
 * Writes convergence-MAP.{csv,md,png} and convergence-boa-ratio.{md,csv}.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "bench.h"
#include "bench/stats.h"
#include "imoabc/render.h"

/* The runs of one convergence study, as its helpers read them. */
typedef struct {
    const bench_t *b;
    const job_t *jobs;
    const record_t *recs;
    int32_t njobs;
    algo_t algs[ALG_COUNT];
    int32_t nalgs;
} convergence_t;

/* Map m's Hv per iteration: hvs[a][r * len + it] for algorithm a, run r
 * (a run that stopped early keeps its last value), and in t one row per
 * iteration with each algorithm's mean and sd over the runs. hv is
 * scratch of b->runs values. EXIT_RUN when memory runs out (the hvs
 * allocated so far are set, the others NULL). */
static int convergence_series(const convergence_t *c, int32_t m, int32_t len,
                              imoabc_table_t *t, double **hvs, double *hv)
{
    const bench_t *b = c->b;
    int32_t a, r, it, row;

    imoabc_table_init(t, 1 + 2 * c->nalgs);
    imoabc_table_head(t, 0, "Iteration", IMOABC_ALIGN_RIGHT);
    for (a = 0; a < c->nalgs; ++a) {
        char h[IMOABC_TABLE_CELL];
        snprintf(h, sizeof h, "%s mean", algo_name[c->algs[a]]);
        imoabc_table_head(t, 1 + 2 * a, h, IMOABC_ALIGN_RIGHT);
        snprintf(h, sizeof h, "%s sd", algo_name[c->algs[a]]);
        imoabc_table_head(t, 2 + 2 * a, h, IMOABC_ALIGN_RIGHT);
    }
    for (it = 0; it < len; ++it) {
        imoabc_table_add_row(t, &row);
        imoabc_table_num(t, row, 0, it, 0);
    }
    for (a = 0; a < c->nalgs; ++a) {
        hvs[a] = malloc((size_t)b->runs * (size_t)len * sizeof(double));
        if (hvs[a] == NULL) {
            return EXIT_RUN;
        }
        for (r = 0; r < b->runs; ++r) {
            const record_t *rr = bench_find_record(c->jobs, c->recs, c->njobs, c->algs[a], m, r);
            for (it = 0; it < len; ++it) {
                int32_t k = rr == NULL || rr->hist_count == 0
                                ? -1
                                : (it < rr->hist_count ? it : rr->hist_count - 1);
                hvs[a][r * len + it] = k < 0 ? 0.0 : rr->hist[k];
            }
        }
        for (it = 0; it < len; ++it) {
            double mu, sd;
            for (r = 0; r < b->runs; ++r) {
                hv[r] = hvs[a][r * len + it];
            }
            if (imoabc_bench_mean_sd(hv, b->runs, &mu, &sd) == IMOABC_OK) {
                imoabc_table_num(t, it, 1 + 2 * a, mu, 4);
                imoabc_table_num(t, it, 2 + 2 * a, sd, 4);
            }
        }
    }
    return 0;
}

/* Write t to path as CSV; EXIT_OUTPUT when it cannot. */
static int write_csv(const imoabc_table_t *t, const char *path)
{
    FILE *f = fopen(path, "w");
    int rc = 0;

    if (f == NULL || imoabc_table_csv(t, f) != IMOABC_OK) {
        rc = EXIT_OUTPUT;
    }
    if (f != NULL && fclose(f) != 0) {
        rc = EXIT_OUTPUT;
    }
    return rc;
}

/* The Markdown of a convergence table: only the rows of the marked
 * iterations (0, 1, 2, 5, 10, ... below len), under title. */
static int write_marked_markdown(const imoabc_table_t *t, int32_t len, const char *title,
                                 const char *path)
{
    static const int32_t marks[] = {0, 1, 2, 5, 10, 20, 50, 100, 200, 500, 1000};
    static imoabc_table_t tm;
    int32_t k, c, rw;
    FILE *f;
    int rc = 0;

    imoabc_table_init(&tm, t->cols);
    for (c = 0; c < t->cols; ++c) {
        imoabc_table_head(&tm, c, t->head[c], t->align[c]);
    }
    for (k = 0; k < (int32_t)(sizeof marks / sizeof marks[0]) && marks[k] < len; ++k) {
        imoabc_table_add_row(&tm, &rw);
        for (c = 0; c < t->cols; ++c) {
            imoabc_table_text(&tm, rw, c, t->cell[marks[k]][c]);
        }
    }
    f = fopen(path, "w");
    if (f == NULL || fprintf(f, "### %s\n\n", title) < 0 ||
        imoabc_table_markdown(&tm, f) != IMOABC_OK) {
        rc = EXIT_OUTPUT;
    }
    if (f != NULL && fclose(f) != 0) {
        rc = EXIT_OUTPUT;
    }
    return rc;
}

/* Map m's convergence files: convergence-<map>.csv (every iteration), .md
 * (the marked ones) and .png (the curves). */
static int convergence_map(const convergence_t *c, int32_t m, double *hv)
{
    const bench_t *b = c->b;
    static imoabc_table_t t;
    imoabc_hv_series_t s[ALG_COUNT];
    double *hvs[ALG_COUNT] = {NULL};
    int32_t a, len = b->iters + 1;
    char name[96], title[160], path[1024], msg[IMOABC_ERROR_TEXT_MAX];
    imoabc_error_t err;
    int rc;

    if (len > MAX_HIST || len > IMOABC_TABLE_MAX_ROWS) {
        len = MAX_HIST < IMOABC_TABLE_MAX_ROWS ? MAX_HIST : IMOABC_TABLE_MAX_ROWS;
    }
    rc = convergence_series(c, m, len, &t, hvs, hv);
    snprintf(name, sizeof name, "convergence-%s", b->maps[m].info.name);
    snprintf(title, sizeof title, "%s: mean Hv per iteration over %d runs (Figure 15)",
             b->maps[m].info.name, (int)b->runs);
    if (rc == 0) {
        snprintf(path, sizeof path, "%s/%s.csv", b->out, name);
        rc = write_csv(&t, path);
    }
    if (rc == 0) {
        snprintf(path, sizeof path, "%s/%s.md", b->out, name);
        rc = write_marked_markdown(&t, len, title, path);
    }
    if (rc == 0 && len >= 2) {
        for (a = 0; a < c->nalgs; ++a) {
            s[a].name = algo_name[c->algs[a]];
            s[a].hv = hvs[a];
            s[a].runs = b->runs;
            s[a].iterations = len;
        }
        snprintf(path, sizeof path, "%s/%s.png", b->out, name);
        if (imoabc_render_hv_png(path, s, c->nalgs, title, PNG_WIDTH, &err) != IMOABC_OK) {
            fprintf(stderr, "imoabc-bench: %s: %s\n", path,
                    imoabc_error_format(&err, msg, sizeof msg));
            rc = EXIT_OUTPUT;
        }
    }
    if (rc == 0 && !b->quiet) {
        fprintf(stderr, "imoabc-bench: wrote %s/%s.md, .csv and .png\n", b->out, name);
    }
    for (a = 0; a < c->nalgs; ++a) {
        free(hvs[a]);
    }
    return rc;
}

/* Final mean Hv as a ratio of the BOA* front's Hv (same ideal and nadir),
 * per map and algorithm: convergence-boa-ratio. */
static int convergence_boa_ratio(const convergence_t *c)
{
    const bench_t *b = c->b;
    static imoabc_table_t t;
    static imoabc_objectives_t boa[MAX_BOA];
    int32_t a, m, row;

    imoabc_table_init(&t, 3 + c->nalgs);
    imoabc_table_head(&t, 0, "Map", IMOABC_ALIGN_LEFT);
    imoabc_table_head(&t, 1, "BOA* points", IMOABC_ALIGN_RIGHT);
    imoabc_table_head(&t, 2, "BOA* Hv", IMOABC_ALIGN_RIGHT);
    for (a = 0; a < c->nalgs; ++a) {
        char h[IMOABC_TABLE_CELL];
        snprintf(h, sizeof h, "%s / BOA*", algo_name[c->algs[a]]);
        imoabc_table_head(&t, 3 + a, h, IMOABC_ALIGN_RIGHT);
    }
    for (m = 0; m < b->nmaps; ++m) {
        double hb;
        int32_t nb = bench_boa_front(&b->maps[m], boa, MAX_BOA);
        if (nb < 1 ||
            bench_front_hv(boa, nb, b->maps[m].ideal, b->maps[m].nadir, &hb) != IMOABC_OK) {
            fprintf(stderr, "imoabc-bench: BOA* failed on %s\n", b->maps[m].info.name);
            return EXIT_RUN;
        }
        imoabc_table_add_row(&t, &row);
        imoabc_table_text(&t, row, 0, b->maps[m].info.name);
        imoabc_table_num(&t, row, 1, nb, 0);
        imoabc_table_num(&t, row, 2, hb, 4);
        for (a = 0; a < c->nalgs; ++a) {
            double x[MAX_RUNS];
            int32_t n = bench_collect(c->jobs, c->recs, c->njobs, c->algs[a], m, F_HV, x);
            imoabc_table_num(&t, row, 3 + a, hb > 0.0 ? bench_mean_of(x, n) / hb : NAN, 4);
        }
    }
    return bench_write_table(b, &t, "convergence-boa-ratio",
                       "Final mean Hv as a ratio of the BOA* front's Hv") == 0
               ? 0
               : EXIT_OUTPUT;
}

/* Figure 15: Hv per iteration of IMO-ABC, the baselines and the ablations
 * on every map, and the final Hv against BOA*'s. */
int bench_study_convergence(const bench_t *b)
{
    convergence_t c;
    job_t *jobs;
    record_t *recs = NULL;
    double *hv;
    int32_t m;
    int rc = 0;

    c.b = b;
    c.nalgs = bench_compared(c.algs);
    /* The ablations too: their curves show where each part acts. */
    c.algs[c.nalgs++] = ALG_NH;
    c.algs[c.nalgs++] = ALG_NV;
    c.algs[c.nalgs++] = ALG_NG;
    jobs = bench_make_jobs(b, c.algs, c.nalgs, &c.njobs);
    if (jobs == NULL || bench_run_all(b, jobs, c.njobs, &recs, "convergence") != 0) {
        free(jobs);
        return EXIT_RUN;
    }
    c.jobs = jobs;
    c.recs = recs;
    hv = malloc((size_t)b->runs * sizeof *hv);
    if (hv == NULL) {
        rc = EXIT_RUN;
    }
    for (m = 0; m < b->nmaps && rc == 0; ++m) {
        rc = convergence_map(&c, m, hv);
    }
    if (rc == 0) {
        rc = convergence_boa_ratio(&c);
    }
    free(hv);
    bench_free_records(recs, c.njobs);
    free(jobs);
    return rc;
}
