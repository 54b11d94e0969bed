/*
 * boa-calibrate - how a map compares with the paper's numbers, by BOA*.
 *
 *   boa-calibrate [--knee L,S]... [--csv FILE] [--imoabc N] MAP...
 *
 * For each map: the exact BOA* front on the 8-connected cell graph, its
 * polylines re-evaluated by the library's objective code, and the same
 * polylines after greedy string pulling (each point joined to the farthest
 * later point it sees: "pulled") and after pulling only where safety does
 * not get worse ("safepull"); both approach the any-angle front from above.
 * Prints the shortest path, the safest, the front member nearest the given
 * knee length, and the knee (eq. 3.1) against the map's nadir; and the
 * any-angle shortest path by a visibility graph over the obstacles' corners.
 *
 * --knee L,S  the paper's knee point for the first map (repeat per map, in
 *             order); without it the knee-length rows are left out.
 * --csv FILE  append every front member as map,kind,length,safety.
 * --imoabc N  also run IMO-ABC (paper defaults, the map's nadir) with seeds
 *             1..N and print the mean and spread of its knee, as Table 9.
 *
 * A tool for calibrating maps, not part of the library: it allocates.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "imoabc/anyangle.h"
#include "imoabc/boa.h"
#include "imoabc/grid.h"
#include "imoabc/mapio.h"
#include "imoabc/metrics.h"
#include "imoabc/path.h"
#include "imoabc/abc.h"

#include "../apps/cli.h"

#define MAX_MAPS 16

typedef struct {
    double length, safety;
    int has;
} knee_t;

static double now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* Greedy string pulling: from each kept point jump to the farthest later
 * point the segment reaches collision-free. */
static void pull(const imoabc_grid_t *g, const imoabc_path_t *in, imoabc_path_t *out)
{
    int32_t i = 0;

    out->count = 0;
    out->pt[out->count++] = in->pt[0];
    while (i < in->count - 1) {
        int32_t j = in->count - 1;
        while (j > i + 1 && !imoabc_segment_free(g, in->pt[i], in->pt[j])) {
            j--;
        }
        out->pt[out->count++] = in->pt[j];
        i = j;
    }
}

/* Any-angle shortest path by the library's reference (imoabc/anyangle.h):
 * a visibility graph over the blocked cells' convex corners. */
static int32_t anyangle_shortest(const imoabc_grid_t *g, imoabc_point_t s, imoabc_point_t t,
                                 imoabc_path_t *out)
{
    size_t len = imoabc_anyangle_size(g->width, g->height);
    void *buf = len > 0 ? malloc(len) : NULL;
    int32_t ok;

    ok = buf != NULL && imoabc_anyangle_shortest(g, s, t, buf, len, out, NULL) == IMOABC_OK;
    free(buf);
    return ok;
}

/* Cost-aware string pulling: drop the points between i and j only when
 * the shortcut does not raise the path's safety, so the result is at
 * least as good in both objectives as the BOA* polyline it came from. */
static void safe_pull(const imoabc_grid_t *g, imoabc_path_t *p)
{
    imoabc_path_t trial;
    int32_t i = 0;

    /* p was evaluated by imoabc_boa_front. */
    while (i < p->count - 2) {
        int32_t j, moved = 0;
        for (j = p->count - 1; j > i + 1 && !moved; --j) {
            int32_t k, m = 0;
            if (!imoabc_segment_free(g, p->pt[i], p->pt[j])) {
                continue;
            }
            for (k = 0; k < p->count; ++k) {
                if (k <= i || k >= j) {
                    trial.pt[m++] = p->pt[k];
                }
            }
            trial.count = m;
            if (imoabc_path_evaluate(g, &trial) == IMOABC_OK &&
                trial.obj.safety <= p->obj.safety + 1e-9) {
                *p = trial;
                moved = 1;
            }
        }
        i++;
    }
}

static int cmp_obj(const void *a, const void *b)
{
    const imoabc_path_t *p = a, *q = b;
    if (p->obj.length != q->obj.length) {
        return p->obj.length < q->obj.length ? -1 : 1;
    }
    return (p->obj.safety > q->obj.safety) - (p->obj.safety < q->obj.safety);
}

/* Sort by length and keep the non-dominated members; returns the count. */
static int32_t nondominated(imoabc_path_t *p, int32_t n)
{
    int32_t i, kept = 0;
    double best = 0.0;

    qsort(p, (size_t)n, sizeof *p, cmp_obj);
    for (i = 0; i < n; ++i) {
        if (kept == 0 || p[i].obj.safety < best) {
            best = p[i].obj.safety;
            p[kept++] = p[i];
        }
    }
    return kept;
}

static void report_front(const char *name, const char *kind, const imoabc_path_t *p, int32_t n,
                         const imoabc_map_info_t *info, const knee_t *knee, FILE *csv)
{
    imoabc_objectives_t ideal, *objs;
    int32_t i, k = -1;

    if (n < 1) {
        /* p[0] and p[n - 1] below need a member. */
        printf("  %-8s front empty\n", kind);
        return;
    }
    ideal.length = hypot(info->goal.x - info->start.x, info->goal.y - info->start.y);
    ideal.safety = 0.0;
    printf("  %-8s front %4d points; shortest %8.2f (safety %6.2f); safest %8.2f (safety %6.2f)\n",
           kind, (int)n, p[0].obj.length, p[0].obj.safety, p[n - 1].obj.length,
           p[n - 1].obj.safety);
    objs = malloc((size_t)n * sizeof *objs);
    if (objs == NULL) {
        return;
    }
    for (i = 0; i < n; ++i) {
        objs[i] = p[i].obj;
        if (csv != NULL) {
            fprintf(csv, "%s,%s,%.6f,%.6f\n", name, kind, p[i].obj.length, p[i].obj.safety);
        }
    }
    if (info->has_nadir && imoabc_knee(objs, n, ideal, info->nadir, &k) == IMOABC_OK) {
        printf("  %-8s knee (eq. 3.1, map nadir)        %8.2f (safety %6.2f)\n", kind,
               p[k].obj.length, p[k].obj.safety);
    }
    if (knee->has) {
        /* The safest member no longer than the knee length, and the first
         * member at least that long. */
        int32_t near = -1;
        for (i = 0; i < n; ++i) {
            if (p[i].obj.length <= knee->length) {
                near = i;
            }
        }
        if (near >= 0) {
            printf("  %-8s safest within knee length %.2f: %8.2f (safety %6.2f)\n", kind,
                   knee->length, p[near].obj.length, p[near].obj.safety);
        }
        if (near + 1 < n) {
            printf("  %-8s next longer:                      %8.2f (safety %6.2f)\n", kind,
                   p[near + 1].obj.length, p[near + 1].obj.safety);
        }
    }
    free(objs);
}

/* IMO-ABC with the paper's defaults, seeds 1..runs: mean and standard
 * deviation of the knee, and the mean run time. */
static void run_imoabc(const imoabc_grid_t *grid, const imoabc_map_info_t *info, int32_t runs,
                       FILE *csv)
{
    imoabc_abc_config_t cfg;
    size_t len;
    void *buf;
    double sl = 0.0, sl2 = 0.0, ss = 0.0, ss2 = 0.0, st_sum = 0.0, hv = 0.0;
    int32_t r, ok = 0;
    imoabc_abc_t *pl = malloc(sizeof *pl);

    imoabc_abc_config_default(&cfg);
    cfg.paper = 1; /* the paper's algorithm, as Table 9 */
    cfg.has_nadir = info->has_nadir;
    cfg.nadir = info->nadir;
    len = imoabc_abc_size(&cfg);
    buf = malloc(len);
    if (pl == NULL || buf == NULL) {
        free(pl);
        free(buf);
        return;
    }
    for (r = 1; r <= runs; ++r) {
        imoabc_result_t res;
        double t0 = now_s();
        cfg.seed = (uint64_t)r;
        if (imoabc_abc_init(pl, &cfg, grid, info->start, info->goal, buf, len) != IMOABC_OK) {
            break;
        }
        imoabc_abc_run(pl);
        st_sum += now_s() - t0;
        if (imoabc_abc_result(pl, &res) != IMOABC_OK || res.count == 0 || res.knee < 0) {
            continue;
        }
        {
            double l = res.paths[res.knee].obj.length, s = res.paths[res.knee].obj.safety;
            int32_t i;
            sl += l;
            sl2 += l * l;
            ss += s;
            ss2 += s * s;
            hv += res.hypervolume;
            ok++;
            for (i = 0; csv != NULL && i < res.count; ++i) {
                fprintf(csv, "%s,imoabc-seed%d,%.6f,%.6f\n", info->name, (int)r,
                        res.paths[i].obj.length, res.paths[i].obj.safety);
            }
        }
    }
    if (ok > 0) {
        double ml = sl / ok, ms = ss / ok;
        printf("  imoabc   %d runs: knee %.2f +- %.2f, safety %.2f +- %.2f; Hv %.4f; %.2f s a run\n",
               (int)ok, ml, sqrt(fmax(0.0, sl2 / ok - ml * ml)), ms,
               sqrt(fmax(0.0, ss2 / ok - ms * ms)), hv / ok, st_sum / runs);
    }
    free(buf);
    free(pl);
}

static int calibrate(const char *path, const knee_t *knee, FILE *csv, int32_t runs)
{
    imoabc_map_info_t info;
    imoabc_map_error_t err;
    imoabc_grid_t grid;
    imoabc_boa_config_t cfg;
    imoabc_boa_t boa;
    imoabc_boa_stats_t res;
    imoabc_path_t *front = NULL, *pulled = NULL;
    void *gbuf = NULL, *bbuf = NULL;
    size_t glen, blen;
    imoabc_status_t st;
    int32_t count = 0, i, rc = 1;
    double t0;
    char msg[512];

    memset(&info, 0, sizeof info);
    st = imoabc_map_probe(path, &info, &err);
    if (st != IMOABC_OK) {
        imoabc_map_error_format(&err, msg, (int32_t)sizeof msg);
        fprintf(stderr, "%s\n", msg);
        return 1;
    }
    glen = imoabc_grid_size(info.width, info.height);
    gbuf = malloc(glen);
    if (gbuf == NULL ||
        imoabc_grid_init(&grid, info.width, info.height, info.resolution, info.origin_x,
                         info.origin_y, gbuf, glen) != IMOABC_OK) {
        fprintf(stderr, "%s: cannot lay out the grid\n", path);
        goto out;
    }
    st = imoabc_map_load(path, &info, &grid, &err);
    if (st != IMOABC_OK) {
        imoabc_map_error_format(&err, msg, (int32_t)sizeof msg);
        fprintf(stderr, "%s\n", msg);
        goto out;
    }
    imoabc_boa_config_default(&cfg);
    cfg.max_nodes = 1 << 24;
    cfg.max_open = 1 << 24;
    cfg.max_solutions = 1 << 16;
    blen = imoabc_boa_size(&cfg, grid.width, grid.height);
    bbuf = malloc(blen);
    if (bbuf == NULL) {
        fprintf(stderr, "%s: out of memory\n", path);
        goto out;
    }
    st = imoabc_boa_init(&boa, &cfg, &grid, info.start, info.goal, bbuf, blen);
    if (st != IMOABC_OK) {
        fprintf(stderr, "%s: boa init: %s\n", path, imoabc_status_str(st));
        goto out;
    }
    t0 = now_s();
    st = imoabc_boa_run(&boa);
    imoabc_boa_stats(&boa, &res);
    printf("%s (%s): %dx%d cells, %d blocked; BOA* %s in %.2f s, %lld expansions, "
           "%d nodes, open peak %d\n",
           path, info.name, (int)grid.width, (int)grid.height, (int)grid.blocked_count,
           imoabc_status_str(st), now_s() - t0, (long long)res.expansions, (int)res.nodes_used,
           (int)res.open_peak);
    if (res.solutions == 0) {
        goto out;
    }
    front = malloc((size_t)res.solutions * sizeof *front);
    pulled = malloc((size_t)res.solutions * sizeof *pulled);
    if (front == NULL || pulled == NULL) {
        goto out;
    }
    st = imoabc_boa_front(&boa, front, res.solutions, &count);
    if (st != IMOABC_OK) {
        fprintf(stderr, "%s: boa front: %s\n", path, imoabc_status_str(st));
        goto out;
    }
    {
        imoabc_boa_solution_t s0;
        imoabc_boa_solution(&boa, 0, &s0);
        printf("  cells    shortest %8.2f (cost %6.2f), %d solutions on the cell graph\n",
               s0.obj.length, s0.obj.safety, (int)res.solutions);
    }
    report_front(info.name, "boa", front, count, &info, knee, csv);
    for (i = 0; i < count; ++i) {
        pull(&grid, &front[i], &pulled[i]);
        if (imoabc_path_evaluate(&grid, &pulled[i]) != IMOABC_OK) {
            fprintf(stderr, "%s: pulled path %d collides\n", path, (int)i);
            goto out;
        }
    }
    report_front(info.name, "pulled", pulled, nondominated(pulled, count), &info, knee, csv);
    for (i = 0; i < count; ++i) {
        pulled[i] = front[i];
        safe_pull(&grid, &pulled[i]);
    }
    report_front(info.name, "safepull", pulled, nondominated(pulled, count), &info, knee, csv);
    if (anyangle_shortest(&grid, info.start, info.goal, &pulled[0])) {
        printf("  anyangle shortest %8.2f (safety %6.2f), %d points; %.1f %% below the knee "
               "length\n",
               pulled[0].obj.length, pulled[0].obj.safety, (int)pulled[0].count,
               knee->has ? 100.0 * (1.0 - pulled[0].obj.length / knee->length) : 0.0);
    }
    if (runs > 0) {
        run_imoabc(&grid, &info, runs, csv);
    }
    rc = 0;
out:
    free(front);
    free(pulled);
    free(bbuf);
    free(gbuf);
    return rc;
}

/* --knee L,S: the next map's knee. */
static int read_knee(const imoabc_cli_opt_t *opt, const char *value, char *why, size_t len)
{
    knee_t *knees = (knee_t *)opt->dest;
    int32_t n = 0;
    double l, s;

    while (n < MAX_MAPS && knees[n].has) {
        n++;
    }
    if (n == MAX_MAPS) {
        snprintf(why, len, "at most %d knees", MAX_MAPS);
        return -1;
    }
    if (imoabc_cli_pair(value, &l, &s) != 0) {
        snprintf(why, len, "want LENGTH,SAFETY, two decimal numbers");
        return -1;
    }
    knees[n].length = l;
    knees[n].safety = s;
    knees[n].has = 1;
    return 0;
}

int main(int argc, char **argv)
{
    knee_t knees[MAX_MAPS];
    const char *maps[MAX_MAPS];
    const char *csv_path = NULL;
    int nmaps = 0, i, code;
    FILE *csv = NULL;
    int rc = 0;
    int32_t runs = 0;

    memset(knees, 0, sizeof knees);
    {
        imoabc_cli_opt_t opts[] = {
            {IMOABC_CLI_GROUP("options:")},
            {IMOABC_CLI_CUSTOM("--knee", "L,S", read_knee, knees,
                               "the paper's knee point of the next map, in order; without it "
                               "the knee-length rows are left out"),
             .repeat = 1},
            {IMOABC_CLI_FILE("--csv", &csv_path, "append every front member as "
                                                  "map,kind,length,safety")},
            {IMOABC_CLI_INT("--imoabc", "N", NULL, 0, 100000, &runs,
                            "also run IMO-ABC with seeds 1..N, as Table 9")},
        };
        const imoabc_cli_t cli = {
            .prog = "boa-calibrate",
            .synopsis = "[options] MAP...",
            .about = "How a map compares with the paper's numbers, by BOA* (docs/maps.md).\n",
            IMOABC_CLI_TABLE(opts),
            .usage_status = 2,
            .args_metavar = "MAP",
            .args = maps,
            .n_args = &nmaps,
            .max_args = MAX_MAPS,
        };
        code = imoabc_cli_run(&cli, argc, argv);
        if (code >= 0) {
            return code;
        }
    }
    if (csv_path != NULL) {
        csv = fopen(csv_path, "a");
        if (csv == NULL) {
            fprintf(stderr, "cannot open %s\n", csv_path);
            return 2;
        }
    }
    for (i = 0; i < nmaps; ++i) {
        if (knees[i].has) {
            printf("paper knee: %.2f, %.2f\n", knees[i].length, knees[i].safety);
        }
        rc |= calibrate(maps[i], &knees[i], csv, runs);
    }
    if (csv != NULL) {
        fclose(csv);
    }
    return rc;
}
