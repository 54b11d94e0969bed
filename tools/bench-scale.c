/*
 * bench-scale - time and memory against map size (make bench-scale).
 *
 * One building at every size: 20 m square, 5 x 5 rooms with a door in each
 * inner wall and a piece of furniture in each room, walls 10 cm thick,
 * rasterized at side x side cells (50 to 2000: 40 cm to 1 cm a cell) and
 * written as a ROS map_server map (YAML + 8-bit PGM), as a user's map comes.
 * The task is the same at every size, from the first room to the last, so
 * what grows is the number of cells, not the problem. Per size:
 *   - load: imoabc_map_probe, imoabc_grid_init and imoabc_map_load of the
 *     file (YAML, PGM, occupancy into the grid, and the finalize load does),
 *     what a program pays before it plans;
 *   - finalize: imoabc_grid_finalize alone, with the paper's three safety
 *     layers stretched over 0.3 m (imoabc_inflation_span), for a robot of
 *     radius 0 and of 0.2 m;
 *   - plan: IMO-ABC as the default (improved) and as the paper's, Ps 100,
 *     100 iterations, seeds 1..runs; the default also with the robot radius;
 *   - BOA*: one run to its end or BOA_DEADLINE_S (status, time, paths).
 * Medians of runs; bytes from the library's size functions. The exponent b
 * of time = a * cells^b is fitted by least squares on log-log over the
 * sizes from 250 cells a side (below that, fixed costs dominate).
 * Writes a Markdown section to --out.
 *
 * usage: bench-scale --out FILE [--work DIR] [--runs N] [--sides 50,100,...]
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "imoabc/imoabc.h"
#include "imoabc/mapio.h"
#include "imoabc/run.h"

#define MAX_SIDES 8
#define MAX_RUNS 15
#define MAP_M 20.0         /* the building's side, metres */
#define ROOMS 5            /* rooms a side */
#define WALL_M 0.10        /* wall thickness */
#define DOOR_M 1.0         /* door width */
#define INFLATION_M 0.3    /* safety layers span this */
#define ROBOT_M 0.2        /* the robot radius of the radius columns */
#define BOA_DEADLINE_S 20.0 /* BOA* grows faster than the others: bounded */
#define BOA_DEADLINE_TEXT "20 s"

enum { PLAN_DEFAULT, PLAN_PAPER, PLAN_RADIUS, PLAN_KINDS };

typedef struct {
    double load_ms, fin_ms, fin_radius_ms;
    double plan_ms[PLAN_KINDS], hv[PLAN_KINDS];
    double boa_ms;
    const char *boa_status;
    size_t grid_bytes, abc_bytes, boa_bytes;
    int side;
    int boa_paths;
} row_t;

static double now_ms(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec * 1e3 + (double)ts.tv_nsec / 1e6;
}

static double clock_s(void *unused)
{
    (void)unused;
    return now_ms() / 1e3;
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return x < y ? -1 : (x > y ? 1 : 0);
}

static double median(double *v, int n)
{
    qsort(v, (size_t)n, sizeof *v, cmp_double);
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

/* 1 when the cell whose centre is (x, y) metres is blocked. */
static int blocked_at(double x, double y)
{
    double room = MAP_M / ROOMS;
    double fx = fmod(x, room), fy = fmod(y, room);
    int on_vwall = fx < WALL_M / 2 || fx > room - WALL_M / 2 || x < WALL_M || x > MAP_M - WALL_M;
    int on_hwall = fy < WALL_M / 2 || fy > room - WALL_M / 2 || y < WALL_M || y > MAP_M - WALL_M;
    int outer = x < WALL_M || y < WALL_M || x > MAP_M - WALL_M || y > MAP_M - WALL_M;
    /* Doors at the middle of each wall piece, so every room opens on its
     * four neighbours. */
    int door_v = fabs(fy - room / 2) < DOOR_M / 2, door_h = fabs(fx - room / 2) < DOOR_M / 2;
    int furniture = fx > 0.6 && fx < 1.6 && fy > 2.6 && fy < 3.2;
    if (outer) {
        return 1;
    }
    if (on_vwall && !door_v) {
        return 1;
    }
    if (on_hwall && !door_h) {
        return 1;
    }
    return furniture;
}

/* dir/scale-N.yaml and .pgm for a side x side raster; 0 on failure. */
static int write_map(const char *dir, int side, char *yaml, size_t len)
{
    char pgm[600];
    FILE *f;
    unsigned char *row = malloc((size_t)side);
    int x, y;
    double res = MAP_M / side;

    snprintf(yaml, len, "%s/scale-%d.yaml", dir, side);
    snprintf(pgm, sizeof pgm, "%s/scale-%d.pgm", dir, side);
    f = fopen(pgm, "wb");
    if (f == NULL || row == NULL) {
        free(row);
        if (f != NULL) {
            fclose(f);
        }
        return 0;
    }
    fprintf(f, "P5\n%d %d\n255\n", side, side);
    for (y = side - 1; y >= 0; y--) { /* PGM rows from the top */
        for (x = 0; x < side; x++) {
            row[x] = blocked_at((x + 0.5) * res, (y + 0.5) * res) ? 0 : 254;
        }
        fwrite(row, 1, (size_t)side, f);
    }
    free(row);
    if (fclose(f) != 0) {
        return 0;
    }
    f = fopen(yaml, "w");
    if (f == NULL) {
        return 0;
    }
    fprintf(f,
            "image: scale-%d.pgm\nresolution: %.17g\norigin: [0.0, 0.0, 0.0]\nnegate: 0\n"
            "occupied_thresh: 0.65\nfree_thresh: 0.196\n",
            side, res);
    return fclose(f) == 0;
}

/* Load the file into a fresh grid for a robot of radius (map units), as
 * a program does: imoabc_map_load reads the cells and finalizes (timed
 * together, *load_ms); then the finalize alone is timed once more on the
 * same grid (*fin_ms), so the reading is the difference. The caller frees
 * *mem. */
static int load_grid(const char *yaml, double radius, imoabc_grid_t *g, void **mem,
                     double *load_ms, double *fin_ms)
{
    imoabc_map_info_t info;
    imoabc_map_error_t err;
    double t0 = now_ms();
    size_t n;

    memset(&info, 0, sizeof info);
    *mem = NULL;
    if (imoabc_map_probe(yaml, &info, &err) != IMOABC_OK) {
        return 0;
    }
    n = imoabc_grid_size(info.width, info.height);
    *mem = malloc(n);
    if (*mem == NULL ||
        imoabc_inflation_span(&info.inflation, INFLATION_M, info.resolution) != IMOABC_OK ||
        imoabc_grid_init(g, info.width, info.height, info.resolution, info.origin_x,
                         info.origin_y, *mem, n) != IMOABC_OK ||
        imoabc_grid_set_robot_radius(g, radius) != IMOABC_OK ||
        imoabc_map_load(yaml, &info, g, &err) != IMOABC_OK) {
        return 0;
    }
    *load_ms = now_ms() - t0;
    t0 = now_ms();
    if (imoabc_grid_finalize(g, &info.inflation) != IMOABC_OK) {
        return 0;
    }
    *fin_ms = now_ms() - t0;
    return 1;
}

/* Median planning time over seeds 1..runs and the median Hv. */
static int plan(const imoabc_grid_t *g, imoabc_search_config_t *cfg, int runs, double *ms,
                double *hv, size_t *bytes)
{
    static imoabc_search_t s;
    imoabc_point_t start = {1.0, 1.0}, goal = {MAP_M - 1.0, MAP_M - 1.0};
    imoabc_run_budget_t budget;
    double t[MAX_RUNS], h[MAX_RUNS];
    size_t n = imoabc_search_size(cfg, g->width, g->height);
    void *buf = malloc(n);
    int i;

    if (buf == NULL || n == 0) {
        free(buf);
        return 0;
    }
    *bytes = n;
    imoabc_run_budget_default(&budget);
    for (i = 0; i < runs; i++) {
        imoabc_result_t res;
        double t0 = now_ms();
        cfg->u.abc.seed = (uint64_t)i + 1u;
        if (imoabc_search_init(&s, cfg, g, start, goal, buf, n) != IMOABC_OK ||
            imoabc_run(&s, &budget, NULL, NULL, NULL) != IMOABC_OK ||
            imoabc_search_result(&s, &res) != IMOABC_OK) {
            free(buf);
            return 0;
        }
        t[i] = now_ms() - t0;
        h[i] = res.hypervolume;
    }
    free(buf);
    *ms = median(t, runs);
    *hv = median(h, runs);
    return 1;
}

static void boa(const imoabc_grid_t *g, row_t *r)
{
    static imoabc_search_t s;
    imoabc_search_config_t cfg;
    imoabc_point_t start = {1.0, 1.0}, goal = {MAP_M - 1.0, MAP_M - 1.0};
    imoabc_run_budget_t budget;
    imoabc_run_report_t rep;
    imoabc_result_t res;
    size_t n;
    void *buf;
    double t0;

    imoabc_search_config_default(&cfg, IMOABC_ALGO_BOA);
    n = imoabc_search_size(&cfg, g->width, g->height);
    r->boa_bytes = n;
    r->boa_status = "no memory";
    buf = n > 0 ? malloc(n) : NULL;
    if (buf == NULL) {
        return;
    }
    t0 = now_ms();
    if (imoabc_search_init(&s, &cfg, g, start, goal, buf, n) != IMOABC_OK) {
        r->boa_status = "init failed";
    } else {
        imoabc_run_budget_default(&budget);
        budget.clock = clock_s;
        budget.deadline_s = BOA_DEADLINE_S;
        (void)imoabc_run(&s, &budget, NULL, NULL, &rep);
        r->boa_ms = now_ms() - t0;
        r->boa_status = imoabc_status_str(rep.status);
        if (rep.stop == IMOABC_RUN_DEADLINE) {
            r->boa_status = "stopped at " BOA_DEADLINE_TEXT;
        } else if (rep.status == IMOABC_ERR_DONE || rep.status == IMOABC_OK) {
            r->boa_status = "done";
            if (imoabc_search_result(&s, &res) == IMOABC_OK) {
                r->boa_paths = res.count;
            }
        }
    }
    free(buf);
}

/* Least-squares slope of log(y) on log(cells) over rows from index lo. */
static double exponent(const row_t *rows, int n, int lo, const double *y)
{
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    int i, m = 0;
    for (i = lo; i < n; i++) {
        double x = log((double)rows[i].side * rows[i].side), v = log(y[i]);
        if (!(y[i] > 0)) {
            continue;
        }
        sx += x;
        sy += v;
        sxx += x * x;
        sxy += x * v;
        m++;
    }
    return m >= 2 ? (m * sxy - sx * sy) / (m * sxx - sx * sx) : NAN;
}

int main(int argc, char **argv)
{
    const char *out_path = NULL, *work = "build";
    int sides[MAX_SIDES] = {50, 100, 250, 500, 1000, 2000}, nsides = 6, runs = 5, i, k, lo = 0;
    row_t rows[MAX_SIDES];
    double y[PLAN_KINDS + 3][MAX_SIDES];
    FILE *out;

    for (i = 1; i + 1 < argc; i += 2) {
        if (strcmp(argv[i], "--out") == 0) {
            out_path = argv[i + 1];
        } else if (strcmp(argv[i], "--work") == 0) {
            work = argv[i + 1];
        } else if (strcmp(argv[i], "--runs") == 0) {
            char *end;
            long v = strtol(argv[i + 1], &end, 10);
            runs = *end == '\0' && v >= 1 && v <= MAX_RUNS ? (int)v : 0;
        } else if (strcmp(argv[i], "--sides") == 0) {
            char *p = argv[i + 1], *end;
            nsides = 0;
            while (*p != '\0' && nsides < MAX_SIDES) {
                long v = strtol(p, &end, 10);
                if (end == p || v < 20 || v > 4096) {
                    nsides = 0;
                    break;
                }
                sides[nsides++] = (int)v;
                p = *end == ',' ? end + 1 : end;
            }
        }
    }
    if (out_path == NULL || runs < 1 || runs > MAX_RUNS || nsides < 1 || argc % 2 == 0) {
        fprintf(stderr, "usage: bench-scale --out FILE [--work DIR] [--runs 1..%d] "
                        "[--sides S,S,... (20..4096)]\n",
                MAX_RUNS);
        return 2;
    }
    memset(rows, 0, sizeof rows);
    for (i = 0; i < nsides; i++) {
        row_t *r = &rows[i];
        char yaml[600];
        imoabc_grid_t g, gr;
        void *mem = NULL, *memr = NULL;
        imoabc_search_config_t cfg;
        double unused;
        size_t other_bytes;
        int ok;

        r->side = sides[i];
        if (!write_map(work, r->side, yaml, sizeof yaml) ||
            !load_grid(yaml, 0.0, &g, &mem, &r->load_ms, &r->fin_ms) ||
            !load_grid(yaml, ROBOT_M, &gr, &memr, &unused, &r->fin_radius_ms)) {
            fprintf(stderr, "bench-scale: cannot build the %d x %d map in %s\n", r->side,
                    r->side, work);
            free(mem);
            free(memr);
            return 1;
        }
        r->grid_bytes = imoabc_grid_size(r->side, r->side);
        imoabc_search_config_default(&cfg, IMOABC_ALGO_ABC);
        /* The bytes column is the default's (with its grid seeds where the
         * map has them); the other two runs' are not kept. */
        ok = plan(&g, &cfg, runs, &r->plan_ms[PLAN_DEFAULT], &r->hv[PLAN_DEFAULT], &r->abc_bytes);
        ok = ok && plan(&gr, &cfg, runs, &r->plan_ms[PLAN_RADIUS], &r->hv[PLAN_RADIUS],
                        &other_bytes);
        cfg.u.abc.paper = 1;
        ok = ok && plan(&g, &cfg, runs, &r->plan_ms[PLAN_PAPER], &r->hv[PLAN_PAPER],
                        &other_bytes);
        if (!ok) {
            fprintf(stderr, "bench-scale: planning failed on the %d x %d map\n", r->side,
                    r->side);
            free(mem);
            free(memr);
            return 1;
        }
        boa(&g, r);
        fprintf(stderr,
                "bench-scale: %4d: load %.1f ms, finalize %.1f ms (radius %.1f), plan %.1f / "
                "%.1f / %.1f ms, BOA* %s %.0f ms\n",
                r->side, r->load_ms, r->fin_ms, r->fin_radius_ms, r->plan_ms[PLAN_DEFAULT],
                r->plan_ms[PLAN_PAPER], r->plan_ms[PLAN_RADIUS], r->boa_status, r->boa_ms);
        free(mem);
        free(memr);
    }
    while (lo < nsides && rows[lo].side < 250) {
        lo++;
    }
    if (nsides - lo < 2) {
        lo = 0;
    }
    for (i = 0; i < nsides; i++) {
        y[0][i] = rows[i].load_ms;
        y[1][i] = rows[i].fin_ms;
        for (k = 0; k < PLAN_KINDS; k++) {
            y[2 + k][i] = rows[i].plan_ms[k];
        }
        y[2 + PLAN_KINDS][i] = strcmp(rows[i].boa_status, "done") == 0 ? rows[i].boa_ms : 0.0;
    }
    out = fopen(out_path, "w");
    if (out == NULL) {
        fprintf(stderr, "bench-scale: cannot write %s\n", out_path);
        return 1;
    }
    fprintf(out,
            "## Scaling with map size (make bench-scale)\n\n"
            "One building (20 m square, 5 x 5 rooms with doors, furniture, 10 cm walls) as a ROS\n"
            "map at every size, the same task from the first room to the last (1, 1) to\n"
            "(19, 19) m, so only the cell count grows. Load: probe, grid and imoabc_map_load\n"
            "(the YAML and PGM into the grid, and its finalize), what a program pays before\n"
            "it plans; finalize: that finalize alone, layers over %.1f m, robot radius 0 (and\n"
            "%.1f m); plan: IMO-ABC Ps 100,\n"
            "100 iterations, median of %d seeds, the default (improved), the paper's, and the\n"
            "default with the %.1f m robot; BOA*: one run to its end or %s. Bytes from the size\n"
            "functions: grid (imoabc_grid_size), the default IMO-ABC's workspace\n"
            "(imoabc_search_size: its grid seeds' BOA* included up to 512 x 512),\n"
            "BOA*'s.\n\n"
            "| side | cells | m a cell | load ms | of which finalize ms | finalize r ms | plan ms | "
            "paper ms | plan r ms | r / 0 | BOA* ms | BOA* | grid bytes | bytes a cell | "
            "IMO-ABC bytes | BOA* bytes |\n"
            "|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|---:|---:|---:|---:|\n",
            INFLATION_M, ROBOT_M, runs, ROBOT_M, BOA_DEADLINE_TEXT);
    for (i = 0; i < nsides; i++) {
        const row_t *r = &rows[i];
        double cells = (double)r->side * r->side;
        fprintf(out,
                "| %d | %.0f | %.3f | %.1f | %.1f | %.1f | %.1f | %.1f | %.1f | %.2f | %.0f | %s, %d "
                "paths | %zu | %.1f | %zu | %zu |\n",
                r->side, cells, MAP_M / r->side, r->load_ms, r->fin_ms, r->fin_radius_ms,
                r->plan_ms[PLAN_DEFAULT], r->plan_ms[PLAN_PAPER], r->plan_ms[PLAN_RADIUS],
                r->plan_ms[PLAN_RADIUS] / r->plan_ms[PLAN_DEFAULT], r->boa_ms, r->boa_status,
                r->boa_paths, r->grid_bytes, (double)r->grid_bytes / cells, r->abc_bytes,
                r->boa_bytes);
    }
    fprintf(out,
            "\nFitted exponent b of time = a cells^b, sides %d to %d (1 is linear in cells;\n"
            "0.5 is linear in the side, what a segment's traversal costs):\n\n"
            "| load | finalize | plan | paper | plan r | BOA* |\n|---:|---:|---:|---:|---:|---:|\n"
            "| %.2f | %.2f | %.2f | %.2f | %.2f | %.2f |\n",
            rows[lo].side, rows[nsides - 1].side, exponent(rows, nsides, lo, y[0]),
            exponent(rows, nsides, lo, y[1]), exponent(rows, nsides, lo, y[2]),
            exponent(rows, nsides, lo, y[3]), exponent(rows, nsides, lo, y[4]),
            exponent(rows, nsides, lo, y[5]));
    fclose(out);
    printf("bench-scale: written to %s\n", out_path);
    return 0;
}
