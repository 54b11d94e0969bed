/*
 * tools/bench-pairs.c - the default IMO-ABC on real and generated maps, over
 * many random long start/goal pairs (make experiments-pairs,
 * docs/experiments/pairs.md).
 *
 * Per map (native, ROS map_server or MovingAI), --pairs pairs of free cell
 * centres in one free region, at least --min-span of the map's diagonal
 * apart, drawn from --seed. Per pair:
 *   - the default IMO-ABC (every improvement switch, 100 iterations), and
 *     NSGA-II stopped at the same number of objective evaluations, each
 *     over --runs seeds, without a frozen nadir (as imoabc-plan and the
 *     daemon run them on a user's map);
 *   - BOA*'s exact front on the 8-connected cell graph (the grid front),
 *     where it answers;
 *   - the exact any-angle shortest path (imoabc/anyangle.h), the optimum of
 *     the length objective.
 * Hv per pair against one normalisation for all three: ideal (optimum, 0),
 * nadir 1.1 times the largest length and safety any of them found. The
 * routes of a front: its homotopy classes (bench/homotopy.h) among the
 * obstacles of at least --min-cells cells.
 *
 * Writes --out (Markdown, one row a map) and the same name with .csv (one
 * row a pair). Exit 0; 2 bad usage; 3 a map that cannot be read or has no
 * such pairs; 4 a run that failed; 5 output that cannot be written.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "bench/homotopy.h"
#include "imoabc/anyangle.h"
#include "imoabc/boa.h"
#include "imoabc/imoabc.h"
#include "imoabc/mapio.h"
#include "imoabc/run.h"

#define MAX_MAPS 16
#define MAX_PAIRS 200
#define MAX_RUNS 30
#define MAX_ANCHORS 8192
#define MAX_WORD 1024
#define MAX_FRONT 4096 /* points of BOA*'s front */
#define PAIR_TRIES 2000000
#define MAX_SEEDS 100

typedef struct {
    imoabc_objectives_t obj[MAX_FRONT];
    int32_t count;
    int32_t classes; /* distinct homotopy classes of its members */
} front_t;

typedef struct {
    imoabc_point_t start, goal;
    double optimum;     /* any-angle shortest length; NaN when it failed */
    double hv_boa;
    double hv_abc, hv_nsga; /* means over the runs */
    double shortest_ratio;  /* mean over the runs that found a path of the shortest
                               member / optimum (/ the straight line when the
                               optimum failed); NaN when no run found a path */
    double evaluations;     /* mean of IMO-ABC's runs */
    double boa_ms;          /* BOA*'s wall time */
    int32_t boa_ok;
    int32_t boa_classes;
    int32_t abc_multi;      /* runs whose front spans more than one class */
} pair_t;

static imoabc_search_t search; /* large: one for the process */
static front_t abc_fronts[MAX_RUNS], nsga_fronts[MAX_RUNS], boa_front;
static imoabc_path_t boa_paths[MAX_FRONT + 1];
static int32_t word[MAX_WORD];
static imoabc_point_t anchors[MAX_ANCHORS];
static int32_t n_anchors;
static imoabc_objectives_t scratch[MAX_FRONT];

static double now_ms(void)
{
    struct timespec t;

    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec * 1e3 + (double)t.tv_nsec / 1e6;
}

/* Grow *buf (*len bytes) to at least n bytes; 0, or -1 without memory. */
static int grow(void **buf, size_t *len, size_t n)
{
    void *p;

    if (n <= *len) {
        return 0;
    }
    p = realloc(*buf, n);
    if (p == NULL) {
        return -1;
    }
    *buf = p;
    *len = n;
    return 0;
}

static int usage(void)
{
    fprintf(stderr,
            "usage: bench-pairs --out FILE.md [--pairs N (1..%d) [30]] [--runs R (1..%d) [3]]\n"
            "                   [--seed S [1]] [--min-span F (0..0.9) [0.4]]\n"
            "                   [--min-cells C (1..1000000) [16]] [--grid-seeds K (0..%d) [20]]\n"
            "                   MAP [MAP ...]\n"
            "MAP: a native .map, a ROS map_server .yaml or a MovingAI .map (at most %d)\n",
            MAX_PAIRS, MAX_RUNS, MAX_SEEDS, MAX_MAPS);
    return 2;
}

/* FNV-1a over the reduced word: classes are told apart by it. */
static uint64_t word_hash(const int32_t *w, int32_t n)
{
    uint64_t h = 1469598103934665603ull;
    int32_t i;

    for (i = 0; i < n; ++i) {
        h ^= (uint32_t)w[i];
        h *= 1099511628211ull;
    }
    h ^= (uint64_t)n;
    return h * 1099511628211ull;
}

/* Distinct classes among paths[0..n); -1 when a word does not fit. */
static int32_t count_classes(const imoabc_path_t *paths, int32_t n)
{
    static uint64_t seen[MAX_FRONT + 1];
    int32_t i, j, distinct = 0, len;

    for (i = 0; i < n; ++i) {
        uint64_t h;
        if (imoabc_bench_homotopy_word(&paths[i], anchors, n_anchors, word, MAX_WORD, &len) !=
            IMOABC_OK) {
            return -1;
        }
        h = word_hash(word, len);
        for (j = 0; j < distinct && seen[j] != h; ++j) {
        }
        if (j == distinct) {
            seen[distinct++] = h;
        }
    }
    return distinct;
}

/* One run of cfg from s to g through the driver; its front into f.
 * budget_evals > 0 stops it at the step that reaches that many. */
static imoabc_status_t run_one(const imoabc_grid_t *grid, const imoabc_search_config_t *cfg,
                               imoabc_point_t s, imoabc_point_t g, int64_t budget_evals,
                               void **buf, size_t *len, front_t *f, int64_t *evaluations)
{
    imoabc_run_budget_t budget;
    imoabc_run_report_t rep;
    imoabc_result_t res;
    size_t n = imoabc_search_size(cfg, grid->width, grid->height);
    imoabc_status_t st;
    int32_t i;

    if (n == 0) {
        return IMOABC_ERR_INVAL;
    }
    if (grow(buf, len, n) != 0) {
        return IMOABC_ERR_NOMEM;
    }
    imoabc_run_budget_default(&budget);
    budget.max_evaluations = budget_evals;
    st = imoabc_search_init(&search, cfg, grid, s, g, *buf, n);
    if (st == IMOABC_OK) {
        st = imoabc_run(&search, &budget, NULL, NULL, &rep);
    }
    if (st == IMOABC_OK) {
        st = imoabc_search_result(&search, &res);
    }
    if (st != IMOABC_OK) {
        /* NO_PATH is a result, not a failure of the study: an empty front. */
        f->count = 0;
        f->classes = 0;
        *evaluations = 0;
        return st;
    }
    f->count = res.count;
    for (i = 0; i < res.count; ++i) {
        f->obj[i] = res.paths[i].obj;
    }
    f->classes = count_classes(res.paths, res.count);
    *evaluations = res.evaluations;
    return IMOABC_OK;
}

/* BOA*'s whole front into boa_front; 0, or -1 when it does not answer
 * (a capacity of the search, or no path). */
static int run_boa(const imoabc_grid_t *grid, imoabc_point_t s, imoabc_point_t g, void **buf,
                   size_t *len)
{
    imoabc_search_config_t c;
    imoabc_run_budget_t budget;
    imoabc_run_report_t rep;
    imoabc_boa_stats_t br;
    size_t n;
    int32_t count = 0, i;

    (void)imoabc_search_config_default(&c, IMOABC_ALGO_BOA);
    n = imoabc_search_size(&c, grid->width, grid->height);
    if (n == 0 || grow(buf, len, n) != 0) {
        return -1;
    }
    imoabc_run_budget_default(&budget);
    if (imoabc_search_init(&search, &c, grid, s, g, *buf, n) != IMOABC_OK ||
        imoabc_run(&search, &budget, NULL, NULL, &rep) != IMOABC_OK ||
        rep.stop != IMOABC_RUN_DONE || imoabc_boa_stats(&search.u.boa, &br) != IMOABC_OK ||
        br.solutions > MAX_FRONT ||
        imoabc_boa_front(&search.u.boa, boa_paths, MAX_FRONT + 1, &count) != IMOABC_OK ||
        count < 1) {
        return -1;
    }
    boa_front.count = count;
    for (i = 0; i < count; ++i) {
        boa_front.obj[i] = boa_paths[i].obj;
    }
    boa_front.classes = count_classes(boa_paths, count);
    return 0;
}

static double front_hv(const front_t *f, imoabc_objectives_t ideal, imoabc_objectives_t nadir)
{
    imoabc_objectives_t ref = {1.0, 1.0};
    double hv = NAN;

    if (f->count < 1) {
        return 0.0;
    }
    if (imoabc_normalize(f->obj, f->count, ideal, nadir, scratch) != IMOABC_OK) {
        return NAN;
    }
    if (imoabc_hypervolume(scratch, f->count, ref, scratch, &hv) != IMOABC_OK) {
        return NAN;
    }
    return hv;
}

static void widen(imoabc_objectives_t *worst, const front_t *f)
{
    int32_t i;

    for (i = 0; i < f->count; ++i) {
        worst->length = fmax(worst->length, f->obj[i].length);
        worst->safety = fmax(worst->safety, f->obj[i].safety);
    }
}

static double shortest_of(const front_t *f)
{
    double s = INFINITY;
    int32_t i;

    for (i = 0; i < f->count; ++i) {
        s = fmin(s, f->obj[i].length);
    }
    return s;
}

/* The centre of cell i. */
static imoabc_point_t cell_centre(const imoabc_grid_t *g, int32_t i)
{
    imoabc_point_t p;

    int32_t cx = i % g->width, cy = i / g->width;

    p.x = g->origin_x + ((double)cx + 0.5) * g->resolution;
    p.y = g->origin_y + ((double)cy + 0.5) * g->resolution;
    return p;
}

/* npairs pairs of free cell centres, drawn from the free cells (listed in
 * free_cells, width * height long) until a pair is far enough apart and
 * in one free region. -1 when PAIR_TRIES draws do not give them. */
static int draw_pairs(const imoabc_grid_t *g, uint64_t seed, int32_t npairs, double min_span,
                      int32_t *free_cells, pair_t *pairs)
{
    imoabc_rng_t rng;
    double diag = hypot(imoabc_grid_world_width(g), imoabc_grid_world_height(g));
    int32_t got = 0, t, nfree = 0, i;

    for (i = 0; i < g->width * g->height; ++i) {
        if (!g->blocked[i]) {
            free_cells[nfree++] = i;
        }
    }
    if (nfree < 2) {
        return -1;
    }
    imoabc_rng_seed(&rng, seed, 7);
    for (t = 0; t < PAIR_TRIES && got < npairs; ++t) {
        imoabc_point_t a = cell_centre(g, free_cells[imoabc_rng_below(&rng, (uint32_t)nfree)]);
        imoabc_point_t b = cell_centre(g, free_cells[imoabc_rng_below(&rng, (uint32_t)nfree)]);
        if ((a.x == b.x && a.y == b.y) || hypot(b.x - a.x, b.y - a.y) < min_span * diag ||
            !imoabc_grid_connected(g, a, b)) {
            continue;
        }
        memset(&pairs[got], 0, sizeof pairs[got]);
        pairs[got].start = a;
        pairs[got].goal = b;
        ++got;
    }
    return got == npairs ? 0 : -1;
}

/* Exact two-sided sign test: wins against losses, ties left out. */
static double sign_test(int32_t wins, int32_t losses)
{
    int32_t n = wins + losses, k = wins < losses ? wins : losses, i;
    double p = 0.0, c = 1.0;

    if (n == 0) {
        return 1.0;
    }
    for (i = 0; i <= k; ++i) {
        p += c;
        c = c * (double)(n - i) / (double)(i + 1);
    }
    p = 2.0 * p * pow(0.5, (double)n);
    return p > 1.0 ? 1.0 : p;
}

typedef struct {
    const char *path;
    int32_t pairs, runs;
    uint64_t seed;
    double min_span;
    int32_t min_cells;
    int32_t grid_seeds; /* the default's cfg.grid_seeds; 0: the default without them */
} study_t;

/* Every pair of one map: 0, or the exit code. */
static int study_map(const study_t *st, const char *path, FILE *md, FILE *csv)
{
    static pair_t pairs[MAX_PAIRS];
    imoabc_map_info_t info;
    imoabc_map_error_t err;
    imoabc_grid_t grid;
    void *gbuf = NULL, *sbuf = NULL, *abuf = NULL;
    size_t slen = 0, n, alen;
    int32_t *work = NULL;
    char msg[512];
    int rc = 0;
    int32_t p, r, ge_nsga = 0, wins = 0, losses = 0, ge_boa = 0, with_boa = 0, exact = 0;
    int32_t boa_multi = 0, abc_multi_there = 0, abc_none = 0, nsga_none = 0;
    double sum_ratio = 0.0, max_ratio = 0.0, sum_abc = 0.0, sum_nsga = 0.0, sum_evals = 0.0;
    double sum_boa_ms = 0.0;

    if (imoabc_map_probe(path, &info, &err) != IMOABC_OK) {
        imoabc_map_error_format(&err, msg, (int32_t)sizeof msg);
        fprintf(stderr, "bench-pairs: %s\n", msg);
        return 3;
    }
    n = imoabc_grid_size(info.width, info.height);
    gbuf = n ? malloc(n) : NULL;
    work = malloc(2u * (size_t)info.width * (size_t)info.height * sizeof *work);
    alen = imoabc_anyangle_size(info.width, info.height);
    abuf = alen ? malloc(alen) : NULL;
    if (gbuf == NULL || work == NULL || abuf == NULL ||
        imoabc_grid_init(&grid, info.width, info.height, info.resolution, info.origin_x,
                         info.origin_y, gbuf, n) != IMOABC_OK) {
        fprintf(stderr, "bench-pairs: %s: no memory for the grid\n", path);
        rc = 3;
        goto out;
    }
    if (imoabc_map_load(path, &info, &grid, &err) != IMOABC_OK) {
        imoabc_map_error_format(&err, msg, (int32_t)sizeof msg);
        fprintf(stderr, "bench-pairs: %s\n", msg);
        rc = 3;
        goto out;
    }
    if (imoabc_bench_obstacle_anchors(&grid, st->min_cells, work, anchors, MAX_ANCHORS,
                                      &n_anchors) != IMOABC_OK) {
        fprintf(stderr, "bench-pairs: %s: more than %d obstacles\n", path, MAX_ANCHORS);
        rc = 3;
        goto out;
    }
    if (draw_pairs(&grid, st->seed, st->pairs, st->min_span, work, pairs) != 0) {
        fprintf(stderr, "bench-pairs: %s: not %d pairs of free cells %.2f of the diagonal apart "
                        "in one region\n", path, st->pairs, st->min_span);
        rc = 3;
        goto out;
    }
    for (p = 0; p < st->pairs; ++p) {
        pair_t *q = &pairs[p];
        imoabc_path_t shortest;
        imoabc_anyangle_stats_t as;
        imoabc_objectives_t ideal, worst = {0.0, 0.0};
        double ratio_sum = 0.0;
        int32_t hv_ok = 1, ratio_n = 0;

        q->optimum = NAN;
        if (imoabc_anyangle_shortest(&grid, q->start, q->goal, abuf, alen, &shortest, &as) ==
                IMOABC_OK &&
            as.exact) {
            q->optimum = as.length;
        }
        {
            double t0 = now_ms();
            q->boa_ok = run_boa(&grid, q->start, q->goal, &sbuf, &slen) == 0;
            q->boa_ms = now_ms() - t0;
        }
        for (r = 0; r < st->runs; ++r) {
            imoabc_search_config_t c;
            int64_t evals = 0, nevals = 0, budget;
            uint64_t seed = st->seed * 100000u + (uint64_t)p * MAX_RUNS + (uint64_t)r + 1u;
            imoabc_status_t s1, s2;

            (void)imoabc_search_config_default(&c, IMOABC_ALGO_ABC);
            c.u.abc.seed = seed;
            c.u.abc.grid_seeds = st->grid_seeds;
            if (st->grid_seeds == 0) {
                c.u.abc.improve &= ~IMOABC_IMPROVE_GRID_SEEDS;
            }
            s1 = run_one(&grid, &c, q->start, q->goal, 0, &sbuf, &slen, &abc_fronts[r], &evals);
            /* A default run that found no path spent no counted budget:
             * NSGA-II then gets the studies' usual 20 000. */
            budget = evals > 0 ? evals : 20000;
            (void)imoabc_search_config_default(&c, IMOABC_ALGO_NSGA2);
            c.u.nsga2.seed = seed;
            /* The budget, not the cap, ends the run. */
            c.u.nsga2.max_iterations = (int32_t)(budget / c.u.nsga2.population) + 2;
            s2 = run_one(&grid, &c, q->start, q->goal, budget, &sbuf, &slen, &nsga_fronts[r],
                         &nevals);
            if ((s1 != IMOABC_OK && s1 != IMOABC_ERR_NO_PATH) ||
                (s2 != IMOABC_OK && s2 != IMOABC_ERR_NO_PATH)) {
                fprintf(stderr, "bench-pairs: %s: pair %d run %d: %s\n", path, p, r,
                        imoabc_status_str(s1 != IMOABC_OK ? s1 : s2));
                rc = 4;
                goto out;
            }
            abc_none += s1 == IMOABC_ERR_NO_PATH;
            nsga_none += s2 == IMOABC_ERR_NO_PATH;
            q->evaluations += (double)evals / (double)st->runs;
            widen(&worst, &abc_fronts[r]);
            widen(&worst, &nsga_fronts[r]);
        }
        if (q->boa_ok) {
            widen(&worst, &boa_front);
        }
        ideal.length = isnan(q->optimum)
                           ? hypot(q->goal.x - q->start.x, q->goal.y - q->start.y)
                           : q->optimum;
        ideal.safety = 0.0;
        worst.length = 1.1 * worst.length;
        worst.safety = worst.safety > 0.0 ? 1.1 * worst.safety : 1.0;
        if (!(worst.length > ideal.length)) {
            worst.length = ideal.length * 1.1 + 1e-9;
        }
        for (r = 0; r < st->runs; ++r) {
            double ha = front_hv(&abc_fronts[r], ideal, worst);
            double hn = front_hv(&nsga_fronts[r], ideal, worst);
            hv_ok &= !isnan(ha) && !isnan(hn);
            q->hv_abc += ha / (double)st->runs;
            q->hv_nsga += hn / (double)st->runs;
            if (abc_fronts[r].count > 0) {
                ratio_sum += shortest_of(&abc_fronts[r]) / ideal.length;
                ++ratio_n;
            }
            q->abc_multi += abc_fronts[r].classes > 1;
        }
        q->shortest_ratio = ratio_n > 0 ? ratio_sum / (double)ratio_n : NAN;
        q->hv_boa = q->boa_ok ? front_hv(&boa_front, ideal, worst) : NAN;
        q->boa_classes = q->boa_ok ? boa_front.classes : -1;
        if (!hv_ok) {
            fprintf(stderr, "bench-pairs: %s: pair %d: a front could not be measured\n", path, p);
            rc = 4;
            goto out;
        }
        /* Ties (both found the same front) count for the default. */
        ge_nsga += q->hv_abc >= q->hv_nsga;
        wins += q->hv_abc > q->hv_nsga;
        losses += q->hv_abc < q->hv_nsga;
        sum_abc += q->hv_abc;
        sum_nsga += q->hv_nsga;
        sum_evals += q->evaluations;
        sum_boa_ms += q->boa_ms;
        if (q->boa_ok) {
            ++with_boa;
            ge_boa += q->hv_abc >= q->hv_boa;
            if (q->boa_classes > 1) {
                ++boa_multi;
                abc_multi_there += q->abc_multi;
            }
        }
        if (!isnan(q->optimum) && !isnan(q->shortest_ratio)) {
            ++exact;
            sum_ratio += q->shortest_ratio;
            max_ratio = fmax(max_ratio, q->shortest_ratio);
        }
        {
            char boa_hv[32];
            snprintf(boa_hv, sizeof boa_hv, q->boa_ok ? "%.6f" : "none", q->hv_boa);
            fprintf(csv, "%s,%d,%.9g,%.9g,%.9g,%.9g,%.9g,%.6f,%.6f,%s,%d,%.6f,%d,%.0f\n",
                    info.name, p, q->start.x, q->start.y, q->goal.x, q->goal.y, q->optimum,
                    q->hv_abc, q->hv_nsga, boa_hv, q->boa_classes, q->shortest_ratio,
                    q->abc_multi, q->evaluations);
        }
        fprintf(stderr, "bench-pairs: %s: pair %d/%d: Hv %.4f against NSGA-II %.4f, grid "
                        "front %.4f (%d classes; the default's runs with more than one: %d), "
                        "shortest %.4f of the optimum\n",
                info.name, p + 1, st->pairs, q->hv_abc, q->hv_nsga, q->hv_boa, q->boa_classes,
                q->abc_multi, q->shortest_ratio);
    }
    fprintf(md,
            "| %s | %dx%d | %d | %d | %d | %.0f | %d (%.0f %%) | %d / %d, p %.2g | %.4f | %.4f | "
            "%d of %d, %.0f ms | %.4f | %.4f | %d | %d of %d | %d / %d |\n",
            info.name, info.width, info.height, n_anchors, st->pairs, st->runs,
            sum_evals / st->pairs, ge_nsga, 100.0 * ge_nsga / st->pairs, wins, losses,
            sign_test(wins, losses), sum_abc / st->pairs, sum_nsga / st->pairs, ge_boa,
            with_boa, sum_boa_ms / st->pairs, exact ? sum_ratio / exact : NAN, max_ratio, boa_multi, abc_multi_there,
            boa_multi * st->runs, abc_none, nsga_none);
out:
    free(gbuf);
    free(sbuf);
    free(abuf);
    free(work);
    return rc;
}

/* v as a whole number in [lo, hi] into *out; 0, or -1 when it is not one. */
static int parse_long(const char *v, long lo, long hi, long *out)
{
    char *end = NULL;
    long x = strtol(v, &end, 10);

    if (end == v || *end || x < lo || x > hi) {
        return -1;
    }
    *out = x;
    return 0;
}

int main(int argc, char **argv)
{
    study_t st = {NULL, 30, 3, 1u, 0.4, 16, 20};
    const char *maps[MAX_MAPS], *out = NULL;
    char csv_path[1024];
    int32_t nmaps = 0, i;
    FILE *md, *csv;
    int rc = 0;

    for (i = 1; i < argc && argv[i] != NULL; ++i) {
        const char *a = argv[i], *v = i + 1 < argc ? argv[i + 1] : NULL;
        char *end = NULL;
        long x;
        if (strcmp(a, "--out") == 0 && v != NULL) {
            out = v;
        } else if (strcmp(a, "--pairs") == 0 && v != NULL) {
            if (parse_long(v, 1, MAX_PAIRS, &x) != 0) {
                return usage();
            }
            st.pairs = (int32_t)x;
        } else if (strcmp(a, "--runs") == 0 && v != NULL) {
            if (parse_long(v, 1, MAX_RUNS, &x) != 0) {
                return usage();
            }
            st.runs = (int32_t)x;
        } else if (strcmp(a, "--seed") == 0 && v != NULL) {
            if (parse_long(v, 0, 1000000, &x) != 0) {
                return usage();
            }
            st.seed = (uint64_t)x;
        } else if (strcmp(a, "--min-span") == 0 && v != NULL) {
            double f = strtod(v, &end);
            if (end == v || *end || !(f >= 0.0 && f <= 0.9)) {
                return usage();
            }
            st.min_span = f;
        } else if (strcmp(a, "--min-cells") == 0 && v != NULL) {
            if (parse_long(v, 1, 1000000, &x) != 0) {
                return usage();
            }
            st.min_cells = (int32_t)x;
        } else if (strcmp(a, "--grid-seeds") == 0 && v != NULL) {
            if (parse_long(v, 0, MAX_SEEDS, &x) != 0) {
                return usage();
            }
            st.grid_seeds = (int32_t)x;
        } else if (a[0] == '-') {
            return usage();
        } else {
            if (nmaps >= MAX_MAPS) {
                return usage();
            }
            maps[nmaps++] = a;
            continue;
        }
        ++i;
    }
    if (out == NULL || nmaps == 0 || strlen(out) < 4 || strlen(out) + 1 > sizeof csv_path ||
        strcmp(out + strlen(out) - 3, ".md") != 0) {
        return usage();
    }
    snprintf(csv_path, sizeof csv_path, "%.*s.csv", (int)(strlen(out) - 3), out);
    md = fopen(out, "w");
    csv = fopen(csv_path, "w");
    if (md == NULL || csv == NULL) {
        fprintf(stderr, "bench-pairs: cannot write %s or %s\n", out, csv_path);
        if (md) {
            fclose(md);
        }
        if (csv) {
            fclose(csv);
        }
        return 5;
    }
    if (st.grid_seeds > 0) {
        fprintf(md, "### The default IMO-ABC on random long start/goal pairs (make "
                    "experiments-pairs)\n\n"
                    "The default starts from up to %d members of BOA*'s grid front "
                    "(IMOABC_IMPROVE_GRID_SEEDS, imoabc/gridseed.h: its own bounded BOA* "
                    "run inside each IMO-ABC run; the seeds' evaluations count, BOA*'s work "
                    "does not). The BOA* time in the table is the study's own complete "
                    "grid front, not the seeds'.\n\n",
                st.grid_seeds);
    } else {
        fprintf(md, "### The default IMO-ABC without its grid seeds on random long start/goal "
                    "pairs (make experiments-pairs)\n\n"
                    "As the default, with IMOABC_IMPROVE_GRID_SEEDS cleared: the sampling "
                    "initialisation alone.\n\n");
    }
    fprintf(md,
            "Per pair: the default IMO-ABC (100 iterations) and NSGA-II at the same "
            "evaluations, %d seeds each; Hv against one normalisation per pair "
            "(ideal: the any-angle optimum and safety 0; nadir: 1.1 x the worst length and "
            "safety any front found). Pairs: free cells at least %.2f of the diagonal apart, "
            "seed %llu. Classes: homotopy classes among obstacles of at least %d cells.\n\n"
            "| map | cells | obstacles | pairs | runs | evaluations | Hv >= NSGA-II (pairs) | wins / losses, "
            "sign test | Hv default | Hv NSGA-II | Hv >= grid front (pairs), BOA* time | shortest / optimum "
            "| worst | grid front > 1 class (pairs) | default > 1 class there (runs) | runs without a "
            "path, default / NSGA-II |\n"
            "|---|---|---:|---:|---:|---:|---:|---|---:|---:|---|---:|---:|---:|---|---|\n",
            st.runs, st.min_span, (unsigned long long)st.seed, st.min_cells);
    fprintf(csv, "map,pair,start_x,start_y,goal_x,goal_y,optimum,hv_default,hv_nsga2,hv_boa,"
                 "boa_classes,shortest_ratio,default_multi_class_runs,evaluations\n");
    for (i = 0; i < nmaps && rc == 0; ++i) {
        rc = study_map(&st, maps[i], md, csv);
    }
    if (fclose(md) != 0) {
        rc = rc ? rc : 5;
    }
    if (fclose(csv) != 0) {
        rc = rc ? rc : 5;
    }
    return rc;
}
