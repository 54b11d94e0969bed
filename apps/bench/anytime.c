/*
 * apps/bench/anytime.c - the anytime study (issue 19, docs/improved.md):
 * how the archive's Hv grows with the work done, against objective
 * evaluations and against wall time, for the default IMO-ABC (all
 * improvement switches), the paper's IMO-ABC, NSGA-II and MO-PSO, each at
 * its defaults (--iters iterations, 100 unless given); and the default
 * IMO-ABC under a 5 ms wall-clock deadline against NSGA-II's full run.
 *
 * Times are wall clock on a shared machine, so every run is made in this
 * one process, one after another (--jobs is not used: two workers would
 * share the two cores with each other), seed by seed, the four algorithms
 * and the deadline run of a seed side by side; the tables give medians.
 * The Hv is sampled after init and after every step of the driver (the
 * sampling's own time is taken out of the times); a grid of evaluations
 * and one of times then give each run's Hv at that point: that of its last
 * sample at or before it (a finished run keeps its final Hv).
 *
 * Writes anytime-runs.csv (a row per run), anytime-curves.{md,csv} (Hv at
 * marked times and evaluations), anytime-deadline.{md,csv} (the 5 ms
 * criterion), and per map anytime-MAP-evaluations.{csv,png} and
 * anytime-MAP-time.{csv,png} (median and mean Hv on the grid).
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "bench.h"
#include "bench/stats.h"
#include "imoabc/render.h"
#include "imoabc/run.h"

/* The deadline of the criterion, from before init as the daemon counts. */
#define ANYTIME_DEADLINE_S 0.005
/* Points of each grid (the CSV rows, the plotted points). */
#define ANYTIME_GRID 201

static const algo_t algs[] = {ALG_IMPROVED, ALG_IMOABC, ALG_NSGA2, ALG_MOPSO};
#define NALGS ((int32_t)(sizeof algs / sizeof algs[0]))

/* The marks of the summary table. */
static const double time_marks_ms[] = {1, 2, 5, 10, 20};
static const double eval_marks[] = {2000, 5000, 10000};
#define NTM ((int32_t)(sizeof time_marks_ms / sizeof time_marks_ms[0]))
#define NEM ((int32_t)(sizeof eval_marks / sizeof eval_marks[0]))

/* What the tables need of one run. */
typedef struct {
    int32_t status, iterations, stop, samples, decreases;
    double hv, time_s, last_step_s;
    double max_drop; /* the largest fall of the Hv from one sample to the next */
    int64_t evaluations;
} run_t;

/* The runs of one map: traces[a * runs + r], runs likewise, and the
 * deadline runs dl[r]. */
typedef struct {
    bench_trace_t *traces;
    run_t *runs, *dl;
} map_runs_t;

/* The Hv of trace tr at x (evaluations, or seconds with by_time): that of
 * its last sample at or before x; 0 before its first. */
static double hv_at(const bench_trace_t *tr, double x, int by_time)
{
    double hv = 0.0;
    int32_t i;

    for (i = 0; i < tr->count; ++i) {
        double xi = by_time ? tr->time_s[i] : (double)tr->evaluations[i];
        if (xi > x) {
            break;
        }
        hv = tr->hv[i];
    }
    return hv;
}

static double median_of(double *x, int32_t n)
{
    int32_t i, j;

    if (n < 1) {
        return NAN;
    }
    for (i = 1; i < n; ++i) { /* insertion sort: n <= MAX_RUNS */
        double v = x[i];
        for (j = i; j > 0 && x[j - 1] > v; --j) {
            x[j] = x[j - 1];
        }
        x[j] = v;
    }
    return n % 2 ? x[n / 2] : 0.5 * (x[n / 2 - 1] + x[n / 2]);
}

static void fill_run(run_t *u, imoabc_status_t st, const record_t *rec, const bench_trace_t *tr)
{
    int32_t i;

    memset(u, 0, sizeof *u);
    u->status = (int32_t)st;
    u->hv = st == IMOABC_OK ? rec->hv : NAN;
    u->time_s = rec->time_s;
    u->evaluations = rec->evaluations;
    u->iterations = rec->iterations;
    u->stop = tr->stop;
    u->last_step_s = tr->last_step_s;
    u->samples = tr->count;
    for (i = 1; i < tr->count && tr->sample_hv; ++i) {
        /* A full archive drops its most crowded member for a newcomer:
         * the Hv may then fall a little (counted, not hidden). */
        u->decreases += tr->hv[i] < tr->hv[i - 1];
        u->max_drop = fmax(u->max_drop, tr->hv[i - 1] - tr->hv[i]);
    }
}

/* Every run of map m, seed by seed: the four algorithms traced, then the
 * default under the deadline. EXIT_RUN when a run fails. */
static int run_map(const bench_t *b, int32_t m, map_runs_t *mr)
{
    static record_t rec;
    static bench_trace_t dtr;
    void *work = NULL;
    size_t work_len = 0;
    int32_t r, a;
    imoabc_status_t st;

    for (r = 0; r < b->runs; ++r) {
        job_t j;
        for (a = 0; a < NALGS; ++a) {
            bench_trace_t *tr = &mr->traces[a * b->runs + r];
            bench_job_default(&j, algs[a], m, r, b);
            tr->sample_hv = 1;
            st = bench_run_traced(&b->maps[m], &j, 0.0, tr, &rec, &work, &work_len);
            fill_run(&mr->runs[a * b->runs + r], st, &rec, tr);
            if (st != IMOABC_OK) {
                fprintf(stderr, "imoabc-bench: anytime: %s on %s, seed %llu: %s\n",
                        algo_name[algs[a]], b->maps[m].info.name, (unsigned long long)j.seed,
                        imoabc_status_str(st));
                free(work);
                return EXIT_RUN;
            }
        }
        bench_job_default(&j, ALG_IMPROVED, m, r, b);
        dtr.sample_hv = 0;
        st = bench_run_traced(&b->maps[m], &j, ANYTIME_DEADLINE_S, &dtr, &rec, &work, &work_len);
        fill_run(&mr->dl[r], st, &rec, &dtr);
        if (st != IMOABC_OK) {
            fprintf(stderr, "imoabc-bench: anytime: %s at %g ms on %s, seed %llu: %s\n",
                    algo_name[ALG_IMPROVED], ANYTIME_DEADLINE_S * 1e3, b->maps[m].info.name,
                    (unsigned long long)j.seed, imoabc_status_str(st));
            free(work);
            return EXIT_RUN;
        }
    }
    free(work);
    return 0;
}

static int write_table_csv(const bench_t *b, const imoabc_table_t *t, const char *name)
{
    char path[1024];
    FILE *f;
    int rc = 0;

    snprintf(path, sizeof path, "%s/%s.csv", b->out, name);
    f = fopen(path, "w");
    if (f == NULL || imoabc_table_csv(t, f) != IMOABC_OK) {
        rc = EXIT_OUTPUT;
    }
    if (f != NULL && fclose(f) != 0) {
        rc = EXIT_OUTPUT;
    }
    if (rc != 0) {
        fprintf(stderr, "imoabc-bench: cannot write %s\n", path);
    }
    return rc;
}

/* Map m's curves on one axis: the CSV (x, then per algorithm the median
 * and mean Hv of the runs at x) and the PNG of the medians. */
static int curves(const bench_t *b, int32_t m, const map_runs_t *mr, int by_time)
{
    static imoabc_table_t t;
    static double xs[ANYTIME_GRID], med[NALGS][ANYTIME_GRID];
    imoabc_line_series_t se[NALGS];
    imoabc_line_panel_t panel;
    imoabc_error_t err;
    char name[128], title[200], path[1024], msg[IMOABC_ERROR_TEXT_MAX];
    double hv[MAX_RUNS], xmax = 0.0;
    int32_t a, r, k, row;
    int rc;

    /* Evaluations: as far as any run went; time: the slowest algorithm's
     * median run (a slow outlier of a noisy machine would stretch the
     * axis for nothing). */
    for (a = 0; a < NALGS; ++a) {
        double x[MAX_RUNS];
        for (r = 0; r < b->runs; ++r) {
            const bench_trace_t *tr = &mr->traces[a * b->runs + r];
            x[r] = tr->count < 1 ? 0.0
                   : by_time     ? tr->time_s[tr->count - 1]
                                 : (double)tr->evaluations[tr->count - 1];
            if (!by_time) {
                xmax = fmax(xmax, x[r]);
            }
        }
        if (by_time) {
            xmax = fmax(xmax, median_of(x, b->runs));
        }
    }
    if (!(xmax > 0.0)) {
        xmax = 1.0;
    }
    imoabc_table_init(&t, 1 + 2 * NALGS);
    imoabc_table_head(&t, 0, by_time ? "Time (ms)" : "Evaluations", IMOABC_ALIGN_RIGHT);
    for (a = 0; a < NALGS; ++a) {
        char h[IMOABC_TABLE_CELL];
        snprintf(h, sizeof h, "%s median", algo_name[algs[a]]);
        imoabc_table_head(&t, 1 + 2 * a, h, IMOABC_ALIGN_RIGHT);
        snprintf(h, sizeof h, "%s mean", algo_name[algs[a]]);
        imoabc_table_head(&t, 2 + 2 * a, h, IMOABC_ALIGN_RIGHT);
    }
    for (k = 0; k < ANYTIME_GRID; ++k) {
        xs[k] = xmax * (double)k / (double)(ANYTIME_GRID - 1);
        imoabc_table_add_row(&t, &row);
        imoabc_table_num(&t, row, 0, by_time ? xs[k] * 1e3 : xs[k], by_time ? 3 : 0);
        for (a = 0; a < NALGS; ++a) {
            for (r = 0; r < b->runs; ++r) {
                hv[r] = hv_at(&mr->traces[a * b->runs + r], xs[k], by_time);
            }
            imoabc_table_num(&t, row, 2 + 2 * a, bench_mean_of(hv, b->runs), 4);
            med[a][k] = median_of(hv, b->runs);
            imoabc_table_num(&t, row, 1 + 2 * a, med[a][k], 4);
        }
        if (by_time) {
            xs[k] *= 1e3; /* plotted in ms */
        }
    }
    snprintf(name, sizeof name, "anytime-%s-%s", b->maps[m].info.name,
             by_time ? "time" : "evaluations");
    rc = write_table_csv(b, &t, name);
    if (rc != 0) {
        return rc;
    }
    for (a = 0; a < NALGS; ++a) {
        se[a].name = algo_name[algs[a]];
        se[a].x = xs;
        se[a].y = med[a];
        se[a].count = ANYTIME_GRID;
    }
    snprintf(title, sizeof title, "%s: archive Hv against %s, median of %d runs",
             b->maps[m].info.name, by_time ? "wall time" : "objective evaluations",
             (int)b->runs);
    panel.title = title;
    panel.x_title = by_time ? "wall time from init (ms)" : "objective evaluations";
    panel.y_title = "normalised Hv";
    panel.series = se;
    panel.n_series = NALGS;
    snprintf(path, sizeof path, "%s/%s.png", b->out, name);
    if (imoabc_render_lines_png(path, &panel, 1, PNG_WIDTH, &err) != IMOABC_OK) {
        fprintf(stderr, "imoabc-bench: %s: %s\n", path,
                imoabc_error_format(&err, msg, sizeof msg));
        return EXIT_OUTPUT;
    }
    if (!b->quiet) {
        fprintf(stderr, "imoabc-bench: wrote %s/%s.csv and .png\n", b->out, name);
    }
    return 0;
}

/* The summary rows of map m: per algorithm the medians of its runs' final
 * evaluations, time and Hv, and of the Hv at the marks. */
static void curve_rows(const bench_t *b, int32_t m, const map_runs_t *mr, imoabc_table_t *t)
{
    int32_t a, r, k, row;

    for (a = 0; a < NALGS; ++a) {
        double x[MAX_RUNS];
        const run_t *u = &mr->runs[a * b->runs];
        imoabc_table_add_row(t, &row);
        imoabc_table_text(t, row, 0, b->maps[m].info.name);
        imoabc_table_text(t, row, 1, algo_name[algs[a]]);
        for (r = 0; r < b->runs; ++r) {
            x[r] = (double)u[r].evaluations;
        }
        imoabc_table_num(t, row, 2, median_of(x, b->runs), 0);
        for (r = 0; r < b->runs; ++r) {
            x[r] = u[r].time_s * 1e3;
        }
        imoabc_table_num(t, row, 3, median_of(x, b->runs), 2);
        for (r = 0; r < b->runs; ++r) {
            x[r] = u[r].hv;
        }
        imoabc_table_num(t, row, 4, median_of(x, b->runs), 4);
        for (k = 0; k < NTM; ++k) {
            for (r = 0; r < b->runs; ++r) {
                x[r] = hv_at(&mr->traces[a * b->runs + r], time_marks_ms[k] * 1e-3, 1);
            }
            imoabc_table_num(t, row, 5 + k, median_of(x, b->runs), 4);
        }
        for (k = 0; k < NEM; ++k) {
            for (r = 0; r < b->runs; ++r) {
                x[r] = hv_at(&mr->traces[a * b->runs + r], eval_marks[k], 0);
            }
            imoabc_table_num(t, row, 5 + NTM + k, median_of(x, b->runs), 4);
        }
    }
}

/* The 5 ms criterion on map m: the default's Hv at the deadline against
 * NSGA-II's after its full run, medians and the rank-sum test. */
static int deadline_row(const bench_t *b, int32_t m, const map_runs_t *mr, imoabc_table_t *t)
{
    const run_t *ga = NULL;
    double d[MAX_RUNS], g[MAX_RUNS], x[MAX_RUNS], md, mg;
    imoabc_ranksum_t w;
    int32_t a, r, row;

    for (a = 0; a < NALGS; ++a) {
        if (algs[a] == ALG_NSGA2) {
            ga = &mr->runs[a * b->runs];
        }
    }
    if (ga == NULL) {
        return EXIT_RUN;
    }
    for (r = 0; r < b->runs; ++r) {
        d[r] = mr->dl[r].hv;
        g[r] = ga[r].hv;
    }
    if (imoabc_bench_ranksum(d, b->runs, g, b->runs, &w) != IMOABC_OK) {
        return EXIT_RUN;
    }
    imoabc_table_add_row(t, &row);
    imoabc_table_text(t, row, 0, b->maps[m].info.name);
    md = median_of(d, b->runs);
    mg = median_of(g, b->runs);
    imoabc_table_num(t, row, 1, md, 4);
    for (r = 0; r < b->runs; ++r) {
        x[r] = (double)mr->dl[r].iterations;
    }
    imoabc_table_num(t, row, 2, median_of(x, b->runs), 0);
    for (r = 0; r < b->runs; ++r) {
        x[r] = (double)mr->dl[r].evaluations;
    }
    imoabc_table_num(t, row, 3, median_of(x, b->runs), 0);
    for (r = 0; r < b->runs; ++r) {
        x[r] = mr->dl[r].time_s * 1e3;
    }
    imoabc_table_num(t, row, 4, median_of(x, b->runs), 2);
    imoabc_table_num(t, row, 5, x[b->runs - 1], 2); /* sorted by median_of: the max */
    imoabc_table_num(t, row, 6, mg, 4);
    for (r = 0; r < b->runs; ++r) {
        x[r] = ga[r].time_s * 1e3;
    }
    imoabc_table_num(t, row, 7, median_of(x, b->runs), 2);
    if (w.p_two_sided < 0.001) {
        char cell[IMOABC_TABLE_CELL];
        snprintf(cell, sizeof cell, "%.1e", w.p_two_sided);
        imoabc_table_text(t, row, 8, cell);
    } else {
        imoabc_table_num(t, row, 8, w.p_two_sided, 4);
    }
    /* Holds: the default's median at least NSGA-II's; "a tie" when it is
     * not significantly either way. */
    imoabc_table_text(t, row, 9,
                      md >= mg ? (w.p_two_sided < 0.05 ? "yes (better)" : "yes (tie)")
                               : (w.p_two_sided < 0.05 ? "no (worse)" : "no (tie)"));
    return 0;
}

/* A row per run, every field the tables are made of. */
static int runs_csv(const bench_t *b, FILE *f, int32_t m, const map_runs_t *mr)
{
    int32_t a, r, ok = 1;

    for (a = 0; a <= NALGS; ++a) {
        for (r = 0; r < b->runs; ++r) {
            const unsigned long long seed = b->seed_base + (uint64_t)r;
            const run_t *u = a < NALGS ? &mr->runs[a * b->runs + r] : &mr->dl[r];
            ok = ok &&
                 fprintf(f, "%s,%s,%llu,%g,%d,%.6f,%lld,%d,%.4f,%.4f,%s,%d,%d,%.2e\n",
                         b->maps[m].info.name, algo_name[a < NALGS ? algs[a] : ALG_IMPROVED],
                         seed,
                         a < NALGS ? 0.0 : ANYTIME_DEADLINE_S * 1e3, (int)u->status, u->hv,
                         (long long)u->evaluations, (int)u->iterations, u->time_s * 1e3,
                         u->last_step_s * 1e3,
                         imoabc_run_stop_str((imoabc_run_stop_t)u->stop), (int)u->samples,
                         (int)u->decreases, u->max_drop) > 0;
        }
    }
    return ok ? 0 : EXIT_OUTPUT;
}

/* The machine the times were measured on, for the deadline table. */
static void machine_note(char *buf, size_t len)
{
    FILE *f = fopen("/proc/loadavg", "r"); /* Linux; elsewhere the load is NaN */
    char line[128];
    double l1 = NAN;
    long n = sysconf(_SC_NPROCESSORS_ONLN);

    if (f != NULL) {
        if (fgets(line, sizeof line, f) != NULL) {
            char *end;
            l1 = strtod(line, &end);
            if (end == line) {
                l1 = NAN;
            }
        }
        fclose(f);
    }
    snprintf(buf, len, "%ld cores online, load average %.2f (1 min) at the start", n, l1);
}

int bench_study_anytime(const bench_t *b)
{
    static imoabc_table_t tc, td;
    static const char runs_head[] = "map,algorithm,seed,deadline_ms,status,hv,evaluations,"
                                    "iterations,time_ms,last_step_ms,stop,samples,hv_decreases,"
                                    "hv_max_drop\n";
    char path[1024], title[400], machine[160];
    map_runs_t mr;
    FILE *f;
    int32_t m, k;
    int rc = 0;

    machine_note(machine, sizeof machine);
    mr.traces = malloc((size_t)NALGS * (size_t)b->runs * sizeof *mr.traces);
    mr.runs = malloc((size_t)NALGS * (size_t)b->runs * sizeof *mr.runs);
    mr.dl = malloc((size_t)b->runs * sizeof *mr.dl);
    snprintf(path, sizeof path, "%s/anytime-runs.csv", b->out);
    f = fopen(path, "w");
    if (f == NULL || fputs(runs_head, f) < 0) {
        fprintf(stderr, "imoabc-bench: cannot write %s\n", path);
        rc = EXIT_OUTPUT;
    }
    if (mr.traces == NULL || mr.runs == NULL || mr.dl == NULL) {
        fprintf(stderr, "imoabc-bench: anytime: no memory for the traces\n");
        rc = EXIT_RUN;
    }
    imoabc_table_init(&tc, 5 + NTM + NEM);
    imoabc_table_head(&tc, 0, "Map", IMOABC_ALIGN_LEFT);
    imoabc_table_head(&tc, 1, "Algorithm", IMOABC_ALIGN_LEFT);
    imoabc_table_head(&tc, 2, "Evaluations", IMOABC_ALIGN_RIGHT);
    imoabc_table_head(&tc, 3, "Time (ms)", IMOABC_ALIGN_RIGHT);
    imoabc_table_head(&tc, 4, "Hv", IMOABC_ALIGN_RIGHT);
    for (k = 0; k < NTM; ++k) {
        char h[IMOABC_TABLE_CELL];
        snprintf(h, sizeof h, "Hv at %g ms", time_marks_ms[k]);
        imoabc_table_head(&tc, 5 + k, h, IMOABC_ALIGN_RIGHT);
    }
    for (k = 0; k < NEM; ++k) {
        char h[IMOABC_TABLE_CELL];
        snprintf(h, sizeof h, "Hv at %g evals", eval_marks[k]);
        imoabc_table_head(&tc, 5 + NTM + k, h, IMOABC_ALIGN_RIGHT);
    }
    imoabc_table_init(&td, 10);
    imoabc_table_head(&td, 0, "Map", IMOABC_ALIGN_LEFT);
    imoabc_table_head(&td, 1, "default at 5 ms: Hv", IMOABC_ALIGN_RIGHT);
    imoabc_table_head(&td, 2, "iterations", IMOABC_ALIGN_RIGHT);
    imoabc_table_head(&td, 3, "evaluations", IMOABC_ALIGN_RIGHT);
    imoabc_table_head(&td, 4, "time (ms)", IMOABC_ALIGN_RIGHT);
    imoabc_table_head(&td, 5, "max time (ms)", IMOABC_ALIGN_RIGHT);
    imoabc_table_head(&td, 6, "NSGA-II full run: Hv", IMOABC_ALIGN_RIGHT);
    imoabc_table_head(&td, 7, "NSGA-II time (ms)", IMOABC_ALIGN_RIGHT);
    imoabc_table_head(&td, 8, "p (rank-sum)", IMOABC_ALIGN_RIGHT);
    imoabc_table_head(&td, 9, "criterion holds", IMOABC_ALIGN_LEFT);
    for (m = 0; m < b->nmaps && rc == 0; ++m) {
        if (!b->quiet) {
            fprintf(stderr, "imoabc-bench: anytime, %s: %d runs of each, one at a time\n",
                    b->maps[m].info.name, (int)b->runs);
        }
        rc = run_map(b, m, &mr);
        if (rc == 0) {
            rc = runs_csv(b, f, m, &mr);
        }
        if (rc == 0) {
            rc = curves(b, m, &mr, 0);
        }
        if (rc == 0) {
            rc = curves(b, m, &mr, 1);
        }
        if (rc == 0) {
            curve_rows(b, m, &mr, &tc);
            rc = deadline_row(b, m, &mr, &td);
        }
    }
    if (f != NULL && fclose(f) != 0 && rc == 0) {
        fprintf(stderr, "imoabc-bench: cannot write %s\n", path);
        rc = EXIT_OUTPUT;
    }
    if (rc == 0) {
        snprintf(title, sizeof title,
                 "Archive Hv as the work grows: medians of %d runs, each algorithm at its "
                 "defaults (%d iterations); the Hv at a mark is that of the last step done by "
                 "it (a finished run keeps its final Hv)",
                 (int)b->runs, (int)b->iters);
        rc = bench_write_table(b, &tc, "anytime-curves", title) == 0 ? 0 : EXIT_OUTPUT;
    }
    if (rc == 0) {
        snprintf(title, sizeof title,
                 "The default IMO-ABC under a %g ms deadline (from before init) against "
                 "NSGA-II after its full %d generations: medians of %d runs paired by seed, "
                 "measured side by side in one process; %s",
                 ANYTIME_DEADLINE_S * 1e3, (int)b->iters, (int)b->runs, machine);
        rc = bench_write_table(b, &td, "anytime-deadline", title) == 0 ? 0 : EXIT_OUTPUT;
    }
    free(mr.traces);
    free(mr.runs);
    free(mr.dl);
    return rc;
}
