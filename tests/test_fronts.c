/*
 * test_fronts.c - the fronts of every planner on the four bundled maps, for
 * fixed seeds, bit for bit as they were recorded in tests/data/fronts.txt.
 *
 * A refactor must not change what the planners find: this test runs
 * IMO-ABC (the paper's algorithm, cfg.paper = 1, and its ablations), NSGA-II, MO-PSO and
 * BOA* on maps/map1-4.map, for a point robot and for a robot radius of 4.6
 * units (which takes the exact cell walk instead of the fast one), and
 * compares a digest of each result with the recorded one: the members'
 * points and objectives, the knee, Hv and its per-iteration record,
 * iterations and evaluations, all as raw bits (FNV-1a, 64 bits).
 *
 * The record was written on the code before the architecture refactor:
 *   IMOABC_FRONTS_WRITE=tests/data/fronts.txt build/tests/test_fronts
 * Rewrite it only for a change that is meant to change fronts, and say so.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>

#include "imoabc/boa.h"
#include "imoabc/grid.h"
#include "imoabc/mapio.h"
#include "imoabc/mopso.h"
#include "imoabc/nsga2.h"
#include "imoabc/path.h"
#include "imoabc/abc.h"

#define RECORD "tests/data/fronts.txt"
#define MAPS 4
#define LINE_MAX_CHARS 256
#define MAX_RUNS 256

static const char *const map_files[MAPS] = {"maps/map1.map", "maps/map2.map", "maps/map3.map",
                                            "maps/map4.map"};

typedef struct {
    imoabc_map_info_t info;
    imoabc_grid_t grid;
    unsigned char *buf;
} world_t;

/* ---- digest ---------------------------------------------------------------- */

typedef struct {
    uint64_t h;
} digest_t;

static void dg_bytes(digest_t *d, const void *p, size_t n)
{
    const unsigned char *b = p;
    size_t i;

    for (i = 0; i < n; ++i) {
        d->h ^= b[i];
        d->h *= 1099511628211ull;
    }
}

static void dg_i64(digest_t *d, int64_t v)
{
    dg_bytes(d, &v, sizeof v);
}

static void dg_f64(digest_t *d, double v)
{
    dg_bytes(d, &v, sizeof v);
}

static void dg_path(digest_t *d, const imoabc_path_t *p)
{
    int32_t k;

    dg_i64(d, p->count);
    for (k = 0; k < p->count; ++k) {
        dg_f64(d, p->pt[k].x);
        dg_f64(d, p->pt[k].y);
    }
    dg_f64(d, p->obj.length);
    dg_f64(d, p->obj.safety);
}

static uint64_t digest_result(const imoabc_result_t *r)
{
    digest_t d = {14695981039346656037ull};
    int32_t i;

    dg_i64(&d, r->count);
    dg_i64(&d, r->knee);
    dg_i64(&d, r->iterations);
    dg_i64(&d, r->evaluations);
    dg_f64(&d, r->hypervolume);
    dg_f64(&d, r->nadir.length);
    dg_f64(&d, r->nadir.safety);
    for (i = 0; i <= r->iterations; ++i) {
        dg_f64(&d, r->hv_history[i]);
    }
    for (i = 0; i < r->count; ++i) {
        dg_path(&d, &r->paths[i]);
    }
    return d.h;
}

/* ---- worlds ---------------------------------------------------------------- */

static void load_world(world_t *w, int32_t m, double robot_radius)
{
    imoabc_map_error_t err;
    size_t n;

    memset(w, 0, sizeof *w);
    assert_int_equal(imoabc_map_probe(map_files[m], &w->info, &err), IMOABC_OK);
    n = imoabc_grid_size(w->info.width, w->info.height);
    w->buf = malloc(n);
    assert_non_null(w->buf);
    assert_int_equal(imoabc_grid_init(&w->grid, w->info.width, w->info.height,
                                      w->info.resolution, w->info.origin_x, w->info.origin_y,
                                      w->buf, n),
                     IMOABC_OK);
    assert_int_equal(imoabc_map_load(map_files[m], &w->info, &w->grid, &err), IMOABC_OK);
    if (robot_radius > 0.0) {
        assert_int_equal(imoabc_grid_set_robot_radius(&w->grid, robot_radius), IMOABC_OK);
        assert_int_equal(imoabc_grid_finalize(&w->grid, &w->info.inflation), IMOABC_OK);
    }
}

/* ---- the planners, each as its own header documents it ------------------- */

static uint64_t run_imoabc(const world_t *w, uint64_t seed, uint32_t ablation)
{
    static imoabc_abc_t pl;
    imoabc_abc_config_t cfg;
    imoabc_result_t res;
    void *buf;
    size_t n;
    uint64_t h;

    imoabc_abc_config_default(&cfg);
    cfg.paper = 1; /* the record is of the paper's algorithm; the default is improved */
    cfg.seed = seed;
    cfg.ablation = ablation;
    cfg.has_nadir = w->info.has_nadir;
    cfg.nadir = w->info.nadir;
    n = imoabc_abc_size(&cfg);
    buf = malloc(n);
    assert_non_null(buf);
    assert_int_equal(imoabc_abc_init(&pl, &cfg, &w->grid, w->info.start, w->info.goal, buf, n),
                     IMOABC_OK);
    assert_int_equal(imoabc_abc_run(&pl), IMOABC_OK);
    assert_int_equal(imoabc_abc_result(&pl, &res), IMOABC_OK);
    h = digest_result(&res);
    free(buf);
    return h;
}

static uint64_t run_nsga2(const world_t *w, uint64_t seed)
{
    static imoabc_nsga2_t ga;
    imoabc_nsga2_config_t cfg;
    imoabc_result_t res;
    void *buf;
    size_t n;
    uint64_t h;

    imoabc_nsga2_config_default(&cfg);
    cfg.seed = seed;
    cfg.has_nadir = w->info.has_nadir;
    cfg.nadir = w->info.nadir;
    n = imoabc_nsga2_size(&cfg);
    buf = malloc(n);
    assert_non_null(buf);
    assert_int_equal(imoabc_nsga2_init(&ga, &cfg, &w->grid, w->info.start, w->info.goal, buf, n),
                     IMOABC_OK);
    assert_int_equal(imoabc_nsga2_run(&ga), IMOABC_OK);
    assert_int_equal(imoabc_nsga2_result(&ga, &res), IMOABC_OK);
    h = digest_result(&res);
    free(buf);
    return h;
}

static uint64_t run_mopso(const world_t *w, uint64_t seed)
{
    static imoabc_mopso_t ps;
    imoabc_mopso_config_t cfg;
    imoabc_result_t res;
    void *buf;
    size_t n;
    uint64_t h;

    imoabc_mopso_config_default(&cfg);
    cfg.seed = seed;
    cfg.has_nadir = w->info.has_nadir;
    cfg.nadir = w->info.nadir;
    n = imoabc_mopso_size(&cfg);
    buf = malloc(n);
    assert_non_null(buf);
    assert_int_equal(imoabc_mopso_init(&ps, &cfg, &w->grid, w->info.start, w->info.goal, buf, n),
                     IMOABC_OK);
    assert_int_equal(imoabc_mopso_run(&ps), IMOABC_OK);
    assert_int_equal(imoabc_mopso_result(&ps, &res), IMOABC_OK);
    h = digest_result(&res);
    free(buf);
    return h;
}

/* BOA*'s exact front as polylines, with its expansion count. */
static uint64_t run_boa(const world_t *w)
{
    static imoabc_boa_t boa;
    imoabc_boa_config_t cfg;
    imoabc_boa_stats_t br;
    imoabc_path_t *paths;
    digest_t d = {14695981039346656037ull};
    int32_t count, i;
    void *buf;
    size_t n;

    imoabc_boa_config_default(&cfg);
    cfg.max_nodes = 2000000;
    cfg.max_open = 2000000;
    n = imoabc_boa_size(&cfg, w->grid.width, w->grid.height);
    buf = malloc(n);
    assert_non_null(buf);
    assert_int_equal(imoabc_boa_init(&boa, &cfg, &w->grid, w->info.start, w->info.goal, buf, n),
                     IMOABC_OK);
    assert_int_equal(imoabc_boa_run(&boa), IMOABC_ERR_DONE);
    assert_int_equal(imoabc_boa_stats(&boa, &br), IMOABC_OK);
    paths = malloc(((size_t)br.solutions + 1) * sizeof *paths);
    assert_non_null(paths);
    assert_int_equal(imoabc_boa_front(&boa, paths, br.solutions + 1, &count), IMOABC_OK);
    dg_i64(&d, br.solutions);
    dg_i64(&d, br.expansions);
    dg_i64(&d, count);
    for (i = 0; i < count; ++i) {
        dg_path(&d, &paths[i]);
    }
    free(paths);
    free(buf);
    return d.h;
}

/* ---- the runs -------------------------------------------------------------- */

typedef struct {
    char key[64];
    uint64_t digest;
} run_t;

typedef struct {
    run_t runs[MAX_RUNS];
    int32_t count;
} record_t;

static void add(record_t *r, const char *algo, int32_t m, double radius, uint64_t seed,
                uint64_t digest)
{
    run_t *run;

    assert_true(r->count < MAX_RUNS);
    run = &r->runs[r->count++];
    snprintf(run->key, sizeof run->key, "%s map%d r%g s%llu", algo, (int)m + 1, radius,
             (unsigned long long)seed);
    run->digest = digest;
}

/* Every run of the record, in a fixed order. */
static void run_all(record_t *r)
{
    static const double radii[2] = {0.0, 4.6};
    int32_t m, ri;
    uint64_t s;

    r->count = 0;
    for (m = 0; m < MAPS; ++m) {
        for (ri = 0; ri < 2; ++ri) {
            world_t w;
            double rad = radii[ri];
            uint64_t seeds = rad > 0.0 ? 1u : 3u;
            load_world(&w, m, rad);
            for (s = 1; s <= seeds; ++s) {
                add(r, "imoabc", m, rad, s, run_imoabc(&w, s, 0u));
            }
            if (rad == 0.0) {
                add(r, "imoabc-nh", m, rad, 1, run_imoabc(&w, 1, IMOABC_ABLATE_NH));
                add(r, "imoabc-nv", m, rad, 1, run_imoabc(&w, 1, IMOABC_ABLATE_NV));
                add(r, "imoabc-ng", m, rad, 1, run_imoabc(&w, 1, IMOABC_ABLATE_NG));
            }
            for (s = 1; s <= (rad > 0.0 ? 1u : 2u); ++s) {
                add(r, "nsga2", m, rad, s, run_nsga2(&w, s));
                add(r, "mopso", m, rad, s, run_mopso(&w, s));
            }
            add(r, "boa", m, rad, 0, run_boa(&w));
            free(w.buf);
        }
    }
}

static void write_record(const record_t *r, const char *path)
{
    FILE *f = fopen(path, "w");
    int32_t i;

    assert_non_null(f);
    fprintf(f, "# tests/test_fronts.c: digests of the bundled maps' fronts, one run a line\n");
    for (i = 0; i < r->count; ++i) {
        fprintf(f, "%s %016llx\n", r->runs[i].key, (unsigned long long)r->runs[i].digest);
    }
    assert_int_equal(fclose(f), 0);
}

/* The recorded digest of key, or 0 when the record has no such run. */
static uint64_t recorded(const char *key)
{
    char line[LINE_MAX_CHARS];
    size_t klen = strlen(key);
    uint64_t found = 0;
    FILE *f = fopen(RECORD, "r");

    assert_non_null(f);
    while (fgets(line, sizeof line, f) != NULL) {
        if (strncmp(line, key, klen) == 0 && line[klen] == ' ') {
            found = strtoull(line + klen + 1, NULL, 16);
            break;
        }
    }
    fclose(f);
    return found;
}

static void test_fronts_as_recorded(void **state)
{
    static record_t r;
    const char *out = getenv("IMOABC_FRONTS_WRITE");
    int32_t i, differ = 0;

    (void)state;
    run_all(&r);
    if (out != NULL && out[0] != '\0') {
        write_record(&r, out);
        print_message("wrote %d digests to %s\n", (int)r.count, out);
        return;
    }
    for (i = 0; i < r.count; ++i) {
        uint64_t want = recorded(r.runs[i].key);
        if (want != r.runs[i].digest) {
            print_error("%s: digest %016llx, recorded %016llx\n", r.runs[i].key,
                        (unsigned long long)r.runs[i].digest, (unsigned long long)want);
            differ++;
        }
    }
    assert_int_equal(differ, 0);
    assert_true(r.count > 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_fronts_as_recorded),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
