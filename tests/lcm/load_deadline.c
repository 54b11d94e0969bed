/*
 * load_deadline - how late a plan request with a deadline returns
 * (docs/reliability.md, "Deadlines").
 *
 * The daemon's engine runs in this process on memq:// with its default
 * budget (Ps = 100). For every map named on the command line and every
 * deadline, RUNS requests whose iteration budget is far beyond what the
 * deadline allows are handed to it (imoabc_plannerd_inject) and the time
 * from the hand-over to the return of the spin that plans and publishes
 * the answer is measured: that is when a caller in the same process has
 * its Pareto set. The overrun is that time minus the deadline. Prints the
 * distribution per map and deadline (min, median, 99th percentile, max)
 * as a Markdown table; exit 1 when any overrun exceeds the bound (1 ms by
 * default), so the number in the docs is also a check.
 *
 * Usage: load_deadline [--runs N] [--bound-ms B] [--out FILE] MAP...
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <lcm/lcm.h>

#include "imoabc/mapio.h"
#include "lcm/convert.h"
#include "lcm/lcmtest.h"
#include "lcm/plannerd.h"

static const int k_deadlines_ms[] = {5, 20, 50, 100};
#define N_DEADLINES ((int)(sizeof k_deadlines_ms / sizeof k_deadlines_ms[0]))

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return x < y ? -1 : x > y ? 1 : 0;
}

typedef struct {
    int answered;
    int64_t id;
    int8_t status;
} catch_t;

static void on_set(const lcm_recv_buf_t *rb, const char *ch, const imoabc_pareto_set_t *m,
                   void *user)
{
    catch_t *c = user;
    (void)rb;
    (void)ch;
    c->answered++;
    c->id = m->request_id;
    c->status = m->status;
}

/* Load a map file and encode it as an occupancy_map_t (malloc'd). */
static void *encode_map_file(const char *path, int64_t id, int *len, imoabc_map_info_t *info)
{
    imoabc_map_error_t err;
    imoabc_grid_t g;
    imoabc_occupancy_map_t m;
    float layers[IMOABC_MAX_INFLATION_LAYERS];
    void *buf, *out = NULL;
    int8_t *cells;
    size_t n;
    char msg[512];

    if (imoabc_map_probe(path, info, &err) != IMOABC_OK) {
        imoabc_map_error_format(&err, msg, (int32_t)sizeof msg);
        fprintf(stderr, "load_deadline: %s\n", msg);
        return NULL;
    }
    n = (size_t)info->width * (size_t)info->height;
    buf = malloc(imoabc_grid_size(info->width, info->height));
    cells = malloc(n);
    if (buf != NULL && cells != NULL &&
        imoabc_grid_init(&g, info->width, info->height, info->resolution, info->origin_x,
                         info->origin_y, buf, imoabc_grid_size(info->width, info->height)) ==
            IMOABC_OK &&
        imoabc_map_load(path, info, &g, &err) == IMOABC_OK &&
        imoabc_lcm_map_from_grid(&g, &info->inflation, 1, id, info->name, &m, cells, n, layers) ==
            IMOABC_OK) {
        m.has_nadir = (int8_t)info->has_nadir;
        m.nadir_length = info->nadir.length;
        m.nadir_safety = info->nadir.safety;
        *len = imoabc_occupancy_map_t_encoded_size(&m);
        out = malloc((size_t)*len);
        if (out != NULL && imoabc_occupancy_map_t_encode(out, 0, *len, &m) != *len) {
            free(out);
            out = NULL;
        }
    }
    free(buf);
    free(cells);
    return out;
}

int main(int argc, char **argv)
{
    int runs = 30, i, k, r, nmaps = 0, fails = 0;
    double bound_ms = 1.0;
    const char *out_path = NULL, *maps[16];
    FILE *o;
    imoabc_plannerd_options_t opt;
    imoabc_plannerd_t *d;
    lcm_t *lc;
    catch_t c;
    imoabc_pareto_set_t_subscription_t *sub;
    double *over;
    int64_t next_id = 1;

    for (i = 1; i < argc; i++) {
        if (strcmp(argv[i], "--runs") == 0 && i + 1 < argc) runs = (int)strtol(argv[++i], NULL, 10);
        else if (strcmp(argv[i], "--bound-ms") == 0 && i + 1 < argc) bound_ms = strtod(argv[++i], NULL);
        else if (strcmp(argv[i], "--out") == 0 && i + 1 < argc) out_path = argv[++i];
        else if (argv[i][0] != '-' && nmaps < 16) maps[nmaps++] = argv[i];
        else {
            fprintf(stderr, "usage: load_deadline [--runs N] [--bound-ms B] [--out FILE] MAP...\n");
            return 2;
        }
    }
    if (nmaps == 0 || runs < 1 || runs > 100000) {
        fprintf(stderr, "load_deadline: give at least one map; runs in [1, 100000]\n");
        return 2;
    }
    over = malloc(sizeof *over * (size_t)runs);
    imoabc_plannerd_options_default(&opt);
    opt.log = NULL;
    opt.max_iterations = 10000;
    lc = lcm_create("memq://");
    d = imoabc_plannerd_create(&opt, NULL);
    if (over == NULL || lc == NULL || d == NULL || imoabc_plannerd_attach(d, lc) != 0) {
        fprintf(stderr, "load_deadline: cannot set up the daemon on memq://\n");
        free(over);
        imoabc_plannerd_destroy(d);
        if (lc != NULL) lcm_destroy(lc);
        return 1;
    }
    memset(&c, 0, sizeof c);
    sub = imoabc_pareto_set_t_subscribe(lc, IMOABC_PLANNERD_CH_PARETO, on_set, &c);
    o = out_path != NULL ? fopen(out_path, "w") : stdout;
    if (o == NULL) o = stdout;
    fprintf(o, "| map | deadline | runs | overrun min | median | p99 | max | stopped by the deadline |\n");
    fprintf(o, "|---|---|---|---|---|---|---|---|\n");

    for (i = 0; i < nmaps; i++) {
        imoabc_map_info_t info;
        int lmap;
        void *map = encode_map_file(maps[i], 100 + i, &lmap, &info);
        if (map == NULL || !info.has_start || !info.has_goal) {
            fprintf(stderr, "load_deadline: %s: no map, start or goal\n", maps[i]);
            free(map);
            fails++;
            continue;
        }
        imoabc_plannerd_inject(d, IMOABC_PLANNERD_CH_MAP, map, (size_t)lmap);
        free(map);
        for (k = 0; k < N_DEADLINES; k++) {
            int by_deadline = 0;
            for (r = 0; r < runs; r++) {
                imoabc_plan_request_t q;
                int lreq, spins;
                void *req;
                int64_t t0, t1;
                lt_request_default(&q, next_id);
                q.start_x = info.start.x;
                q.start_y = info.start.y;
                q.goal_x = info.goal.x;
                q.goal_y = info.goal.y;
                q.max_iterations = 10000;
                q.deadline_ms = k_deadlines_ms[k];
                q.seed = next_id;
                req = lt_encode_request(&q, &lreq);
                c.answered = 0;
                t0 = lt_now_us();
                imoabc_plannerd_inject(d, IMOABC_PLANNERD_CH_REQUEST, req, (size_t)lreq);
                (void)imoabc_plannerd_spin(d, 0);
                t1 = lt_now_us();
                free(req);
                /* Deliver the published set to our subscriber (not timed). */
                for (spins = 0; spins < 10 && c.answered == 0; spins++) lcm_handle_timeout(lc, 0);
                if (c.answered == 0 || c.id != next_id) {
                    fprintf(stderr, "load_deadline: request %lld not answered\n", (long long)next_id);
                    fails++;
                }
                by_deadline += c.status == IMOABC_PARETO_SET_T_STATUS_DEADLINE;
                over[r] = (double)(t1 - t0) / 1000.0 - k_deadlines_ms[k];
                next_id++;
            }
            qsort(over, (size_t)runs, sizeof *over, cmp_double);
            fprintf(o, "| %s | %d ms | %d | %+.3f ms | %+.3f ms | %+.3f ms | %+.3f ms | %d of %d |\n",
                    info.name, k_deadlines_ms[k], runs, over[0], over[runs / 2],
                    over[(int)floor(0.99 * (runs - 1))], over[runs - 1], by_deadline, runs);
            if (over[runs - 1] > bound_ms) fails++;
        }
    }
    if (o != stdout) fclose(o);
    imoabc_pareto_set_t_unsubscribe(lc, sub);
    imoabc_plannerd_detach(d);
    imoabc_plannerd_destroy(d);
    lcm_destroy(lc);
    free(over);
    printf("load_deadline: %s (bound: deadline + %.3f ms)\n", fails == 0 ? "PASS" : "FAIL", bound_ms);
    return fails == 0 ? 0 : 1;
}
