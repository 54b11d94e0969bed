/*
 * test_mapio.c - map I/O: native, ROS map_server (YAML + PGM) and MovingAI
 * maps, scenarios, and every error the readers report.
 *
 * Expectations are worked out by hand from the files (tests/data/mapio and
 * the small files written below into a scratch folder next to this binary),
 * never taken from the readers' own output. The real ROS map is checked
 * against its raw bytes, read here without the parser.
 */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "imoabc/mapio.h"

#define DATA "tests/data/mapio/"
#define REAL_YAML "../shared/maps/ros/smoothers_world.yaml"
#define REAL_PGM "../shared/maps/ros/smoothers_world.pgm"

#include "support/heapcount.h"

/* Scratch folder for generated files: next to the test binary, so that it
 * lives in build/ (or build-san/) and needs no machine-specific path. */
static char g_scratch[1024];
static char g_paths[8][1200];
static int g_next_path;

static const char *scratch(const char *name)
{
    char *p = g_paths[g_next_path];
    g_next_path = (g_next_path + 1) % 8;
    (void)snprintf(p, sizeof g_paths[0], "%s/%s", g_scratch, name);
    return p;
}

static const char *put_bytes(const char *name, const void *data, size_t len)
{
    const char *path = scratch(name);
    FILE *fp = fopen(path, "wb");
    assert_non_null(fp);
    assert_int_equal(fwrite(data, 1, len, fp), len);
    assert_int_equal(fclose(fp), 0);
    return path;
}

static const char *put(const char *name, const char *text)
{
    return put_bytes(name, text, strlen(text));
}

/* A probed and loaded map with its grid buffer. */
typedef struct {
    imoabc_map_info_t info;
    imoabc_grid_t grid;
    void *buf;
} loaded_t;

static imoabc_status_t load_map(const char *path, loaded_t *m, imoabc_map_error_t *err)
{
    imoabc_status_t st;
    size_t len;

    memset(m, 0, sizeof *m);
    st = imoabc_map_probe(path, &m->info, err);
    if (st != IMOABC_OK) {
        return st;
    }
    len = imoabc_grid_size(m->info.width, m->info.height);
    assert_true(len > 0);
    m->buf = malloc(len);
    assert_non_null(m->buf);
    st = imoabc_grid_init(&m->grid, m->info.width, m->info.height, m->info.resolution,
                          m->info.origin_x, m->info.origin_y, m->buf, len);
    assert_int_equal(st, IMOABC_OK);
    return imoabc_map_load(path, &m->info, &m->grid, err);
}

static void load_ok(const char *path, loaded_t *m)
{
    imoabc_map_error_t err;
    char msg[512];
    imoabc_status_t st = load_map(path, m, &err);
    if (st != IMOABC_OK) {
        imoabc_map_error_format(&err, msg, (int32_t)sizeof msg);
        print_error("unexpected error: %s\n", msg);
    }
    assert_int_equal(st, IMOABC_OK);
}

static void unload(loaded_t *m)
{
    free(m->buf);
    m->buf = NULL;
}

static int blk(const loaded_t *m, int32_t cx, int32_t cy)
{
    return m->grid.blocked[cy * m->grid.width + cx];
}

static double occ(const loaded_t *m, int32_t cx, int32_t cy)
{
    return m->grid.occupancy[cy * m->grid.width + cx];
}

static double cost(const loaded_t *m, int32_t cx, int32_t cy)
{
    return m->grid.cost[cy * m->grid.width + cx];
}

static void near(double got, double want, double tol)
{
    if (fabs(got - want) > tol) {
        print_error("got %.12g, want %.12g (tol %g)\n", got, want, tol);
        fail();
    }
}

/* The error a probe (or a full load) reports, checked for kind, line,
 * a word of the reason, and the file it names. */
static void expect_error_of(imoabc_status_t st, const imoabc_map_error_t *err,
                            imoabc_status_t want, int32_t line, const char *words,
                            const char *file_end)
{
    if (st != want || err->line != line || strstr(err->reason, words) == NULL) {
        print_error("status %d (want %d), line %d (want %d), reason '%s' (want '%s')\n",
                    (int)st, (int)want, (int)err->line, (int)line, err->reason, words);
        fail();
    }
    if (file_end != NULL) {
        size_t n = strlen(err->file), k = strlen(file_end);
        assert_true(n >= k);
        assert_string_equal(err->file + n - k, file_end);
    }
}

static void expect_probe_error(const char *path, imoabc_status_t want, int32_t line,
                               const char *words)
{
    imoabc_map_info_t info;
    imoabc_map_error_t err;
    const char *base = strrchr(path, '/');
    memset(&info, 0, sizeof info);
    expect_error_of(imoabc_map_probe(path, &info, &err), &err, want, line, words,
                    base != NULL ? base + 1 : path);
}

/* Same, for errors about another file than the one probed (a ROS image). */
static void expect_probe_error_in(const char *path, imoabc_status_t want, int32_t line,
                                  const char *words, const char *file_end)
{
    imoabc_map_info_t info;
    imoabc_map_error_t err;
    memset(&info, 0, sizeof info);
    expect_error_of(imoabc_map_probe(path, &info, &err), &err, want, line, words, file_end);
}

/* A native map of 10 x 10 units at 1 a cell with extra lines appended. */
static const char *native_with(const char *name, const char *lines)
{
    static char text[8192];
    (void)snprintf(text, sizeof text, "imoabc-map 1\nsize 10 10\nresolution 1\n%s", lines);
    return put(name, text);
}

/* ---- native format -------------------------------------------------- */

static void test_native_basic(void **state)
{
    loaded_t m;
    int32_t cx, cy;
    /* Occupancy of each cell (2 x 2 units, lower-left corner (100, 200)):
     * rect (102,200)-(104,202) fills (1,0); rect (105,203)-(106,204) is a
     * quarter of (2,1); the triangle (106,202) (110,202) (110,206) under
     * y = x - 104 is half of (3,1), all of (4,1) and half of (4,2). */
    static const double want_occ[3][5] = {
        {0.0, 1.0, 0.0, 0.0, 0.0},  /* cy = 0 */
        {0.0, 0.0, 0.25, 0.5, 1.0}, /* cy = 1 */
        {0.0, 0.0, 0.0, 0.0, 0.5},  /* cy = 2 */
    };
    /* Free cells' cost: the layer at Chebyshev distance 1 is 0.5, at 2 0.25. */
    static const double want_cost[3][5] = {
        {0.5, 1.0, 0.5, 0.5, 0.5},
        {0.5, 0.5, 1.0, 1.0, 1.0},
        {0.25, 0.5, 0.5, 0.5, 1.0},
    };
    (void)state;

    load_ok(DATA "basic.map", &m);
    assert_int_equal(m.info.format, IMOABC_MAP_NATIVE);
    assert_string_equal(imoabc_map_unit_name(m.info.format), "map units");
    assert_int_equal(m.info.width, 5);
    assert_int_equal(m.info.height, 3);
    near(m.info.resolution, 2.0, 0.0);
    near(m.info.origin_x, 100.0, 0.0);
    near(m.info.origin_y, 200.0, 0.0);
    assert_string_equal(m.info.name, "Test Map");
    assert_true(m.info.has_start && m.info.has_goal && m.info.has_nadir);
    near(m.info.start.x, 101.0, 0.0);
    near(m.info.start.y, 201.0, 0.0);
    near(m.info.goal.x, 101.0, 0.0);
    near(m.info.goal.y, 205.0, 0.0);
    near(m.info.nadir.length, 30.0, 0.0);
    near(m.info.nadir.safety, 12.5, 0.0);
    assert_int_equal(m.info.inflation.count, 2);
    near(m.info.inflation.layer_cost[0], 0.5, 1e-7);
    near(m.info.inflation.layer_cost[1], 0.25, 1e-7);
    assert_int_equal(m.grid.finalized, 1);
    for (cy = 0; cy < 3; cy++) {
        for (cx = 0; cx < 5; cx++) {
            near(occ(&m, cx, cy), want_occ[cy][cx], 1e-6);
            assert_int_equal(blk(&m, cx, cy), want_occ[cy][cx] > 0.0);
            near(cost(&m, cx, cy), want_cost[cy][cx], 1e-6);
        }
    }
    /* y grows upwards: the bottom row holds the first rect. */
    assert_false(imoabc_grid_point_free(&m.grid, (imoabc_point_t){103.0, 201.0}));
    assert_true(imoabc_grid_point_free(&m.grid, (imoabc_point_t){103.0, 205.0}));
    unload(&m);
}

static void test_native_defaults_and_radius(void **state)
{
    loaded_t m;
    const char *p;
    (void)state;

    /* No origin, name, start, goal or nadir; inflation given as a radius. */
    p = put("radius.map", "imoabc-map 1\r\n"
                          "\r\n"
                          "   # indented comment\r\n"
                          "inflation-radius 2.5 0 0.8\r\n"
                          "resolution 1\r\n"
                          "rect 4 4 6 6\r\n"
                          "size 10 8\r\n");
    load_ok(p, &m);
    assert_int_equal(m.info.width, 10);
    assert_int_equal(m.info.height, 8);
    near(m.info.origin_x, 0.0, 0.0);
    near(m.info.origin_y, 0.0, 0.0);
    assert_false(m.info.has_start || m.info.has_goal || m.info.has_nadir);
    assert_string_equal(m.info.name, "radius"); /* the file stem */
    /* 2.5 units at 1 a cell: ceil(2.5) = 3 layers of 0.8 (no decay). */
    assert_int_equal(m.info.inflation.count, 3);
    near(m.info.inflation.layer_cost[2], 0.8, 1e-7);
    assert_true(blk(&m, 4, 4) && blk(&m, 5, 5));
    assert_false(blk(&m, 6, 6));
    near(cost(&m, 7, 7), 0.8, 1e-6);  /* distance 2 */
    near(cost(&m, 9, 7), 0.0, 1e-6);  /* distance 4 */
    unload(&m);

    /* "inflation none": no layers. Rect edges exactly on cell edges. */
    p = native_with("none.map", "inflation none\nrect 0 0 1 1\n");
    load_ok(p, &m);
    assert_int_equal(m.info.inflation.count, 0);
    assert_true(blk(&m, 0, 0));
    assert_false(blk(&m, 1, 0) || blk(&m, 0, 1));
    near(cost(&m, 1, 1), 0.0, 0.0);
    unload(&m);

    /* The default layers are the paper's 0.7, 0.4, 0.1. */
    p = native_with("deflayers.map", "rect 0 0 1 1\n");
    load_ok(p, &m);
    assert_int_equal(m.info.inflation.count, 3);
    near(cost(&m, 1, 1), 0.7, 1e-6);
    near(cost(&m, 2, 0), 0.4, 1e-6);
    near(cost(&m, 3, 3), 0.1, 1e-6);
    near(cost(&m, 4, 0), 0.0, 1e-6);
    unload(&m);
}

static void test_native_polygon_and_clip(void **state)
{
    loaded_t m;
    const char *p;
    (void)state;

    /* A diamond centred on (5, 5) with half-diagonal 1, clockwise, with one
     * collinear extra vertex; it covers half of each of the four cells
     * around (5, 5). A rect sticking out of the map is cut at its edge. */
    p = native_with("diamond.map", "poly 5 6  6 5  5 4  4 5  4.5 5.5\n"
                                   "rect 8.5 -3 20 0.5\n");
    load_ok(p, &m);
    near(occ(&m, 4, 4), 0.5, 1e-9);
    near(occ(&m, 5, 4), 0.5, 1e-9);
    near(occ(&m, 4, 5), 0.5, 1e-9);
    near(occ(&m, 5, 5), 0.5, 1e-9);
    near(occ(&m, 3, 4), 0.0, 0.0);
    near(occ(&m, 8, 0), 0.25, 1e-9);
    near(occ(&m, 9, 0), 0.5, 1e-9);
    assert_int_equal(m.grid.blocked_count, 6);
    unload(&m);
}

static void test_native_errors(void **state)
{
    char big[6000];
    char poly[4096];
    int i, n;
    (void)state;

    expect_probe_error(native_with("e_kw.map", "\nbogus 1 2\n"), IMOABC_ERR_PARSE, 5,
                       "unknown keyword 'bogus'");
    expect_probe_error(native_with("e_args.map", "start 1\n"), IMOABC_ERR_PARSE, 4,
                       "'start' takes 2 numbers");
    expect_probe_error(native_with("e_goal.map", "goal 1 2 3\n"), IMOABC_ERR_PARSE, 4,
                       "'goal' takes 2 numbers");
    expect_probe_error(native_with("e_num.map", "origin 1 x2\n"), IMOABC_ERR_PARSE, 4,
                       "'x2' is not a number");
    expect_probe_error(native_with("e_hex.map", "origin 0x10 0\n"), IMOABC_ERR_PARSE, 4,
                       "is not a number");
    expect_probe_error(native_with("e_nan.map", "start nan 1\n"), IMOABC_ERR_PARSE, 4,
                       "not a finite number");
    expect_probe_error(native_with("e_inf.map", "start 1 -inf\n"), IMOABC_ERR_PARSE, 4,
                       "not a finite number");
    expect_probe_error(native_with("e_huge.map", "start 1 1e999\n"), IMOABC_ERR_PARSE, 4,
                       "out of range");
    expect_probe_error(put("e_negsize.map", "imoabc-map 1\nsize -10 10\nresolution 1\n"),
                       IMOABC_ERR_PARSE, 2, "must be positive");
    expect_probe_error(put("e_zerosize.map", "imoabc-map 1\nsize 10 0\nresolution 1\n"),
                       IMOABC_ERR_PARSE, 2, "must be positive");
    expect_probe_error(put("e_zerores.map", "imoabc-map 1\nsize 10 10\nresolution 0\n"),
                       IMOABC_ERR_PARSE, 3, "resolution must be positive");
    expect_probe_error(put("e_negres.map", "imoabc-map 1\nresolution -2\nsize 10 10\n"),
                       IMOABC_ERR_PARSE, 2, "resolution must be positive");
    expect_probe_error(put("e_mult.map", "imoabc-map 1\nsize 10.5 10\nresolution 1\n"),
                       IMOABC_ERR_PARSE, 2, "not a whole number");
    expect_probe_error(put("e_tiny.map", "imoabc-map 1\nsize 0.4 10\nresolution 1\n"),
                       IMOABC_ERR_PARSE, 2, "not a whole number");
    expect_probe_error(put("e_caps.map", "imoabc-map 1\nsize 5000 10\nresolution 1\n"),
                       IMOABC_ERR_CAPACITY, 2, "this build allows");
    expect_probe_error(put("e_caps2.map", "imoabc-map 1\nsize 1e300 1e300\nresolution 1e-300\n"),
                       IMOABC_ERR_CAPACITY, 2, "this build allows");
    expect_probe_error(put("e_dupsize.map", "imoabc-map 1\nsize 10 10\nresolution 1\nsize 10 10\n"),
                       IMOABC_ERR_PARSE, 4, "duplicate 'size' line (first given on line 2)");
    expect_probe_error(native_with("e_dupres.map", "resolution 1\n"), IMOABC_ERR_PARSE, 4,
                       "duplicate 'resolution'");
    expect_probe_error(native_with("e_dupinf.map", "inflation 0.5\ninflation-radius 1 0 1\n"),
                       IMOABC_ERR_PARSE, 5, "duplicate 'inflation'");
    expect_probe_error(put("e_nosize.map", "imoabc-map 1\nresolution 1\n"), IMOABC_ERR_PARSE, 0,
                       "missing 'size");
    expect_probe_error(put("e_nores.map", "imoabc-map 1\nsize 1 1\n"), IMOABC_ERR_PARSE, 0,
                       "missing 'resolution");
    expect_probe_error(native_with("e_concave.map", "poly 0 0 4 0 4 4 2 1 0 4\n"),
                       IMOABC_ERR_PARSE, 4, "not convex");
    expect_probe_error(native_with("e_bowtie.map", "poly 0 0 2 2 2 0 0 2\n"), IMOABC_ERR_PARSE,
                       4, "not convex");
    /* A pentagram turns the same way at every vertex but winds twice. */
    expect_probe_error(native_with("e_star.map",
                                   "poly 5 9  7.35 1.76  1.2 6.24  8.8 6.24  2.65 1.76\n"),
                       IMOABC_ERR_PARSE, 4, "self-intersecting");
    expect_probe_error(native_with("e_closing.map", "poly 1 1 3 1 3 3 1 1\n"), IMOABC_ERR_PARSE,
                       4, "repeated closing vertex");
    expect_probe_error(native_with("e_flat.map", "poly 1 1 2 2 3 3\n"), IMOABC_ERR_PARSE, 4,
                       "zero area");
    expect_probe_error(native_with("e_spike.map", "poly 1 1 5 1 3 1 3 3\n"), IMOABC_ERR_PARSE, 4,
                       "doubles back");
    expect_probe_error(native_with("e_poly2.map", "poly 1 1 2 2\n"), IMOABC_ERR_PARSE, 4,
                       "at least 3 vertices");
    expect_probe_error(native_with("e_polyodd.map", "poly 1 1 2 2 3\n"), IMOABC_ERR_PARSE, 4,
                       "odd count");
    n = snprintf(poly, sizeof poly, "poly");
    for (i = 0; i < IMOABC_MAX_POLY_VERTICES + 1; i++) {
        double a = 2.0 * IMOABC_PI * i / (IMOABC_MAX_POLY_VERTICES + 1);
        n += snprintf(poly + n, sizeof poly - (size_t)n, " %.6f %.6f", 5 + 4 * cos(a),
                      5 + 4 * sin(a));
    }
    (void)snprintf(poly + n, sizeof poly - (size_t)n, "\n");
    expect_probe_error(native_with("e_polycap.map", poly), IMOABC_ERR_CAPACITY, 4,
                       "at most 64");
    expect_probe_error(native_with("e_rectout.map", "rect 10 0 12 5\n"), IMOABC_ERR_PARSE, 4,
                       "rect lies entirely outside the map");
    expect_probe_error(native_with("e_polyout.map", "poly 10 10 12 10 12 12\n"),
                       IMOABC_ERR_PARSE, 4, "poly lies entirely outside");
    /* Its bounding box overlaps the map, the triangle does not. */
    expect_probe_error(native_with("e_polyout2.map", "poly 9.5 11 11 9.5 11 11\n"),
                       IMOABC_ERR_PARSE, 4, "poly lies entirely outside");
    expect_probe_error(native_with("e_rectflat.map", "rect 1 1 1 5\n"), IMOABC_ERR_PARSE, 4,
                       "zero area");
    expect_probe_error(native_with("e_startout.map", "start 11 5\n"), IMOABC_ERR_PARSE, 4,
                       "start (11, 5) lies outside");
    expect_probe_error(native_with("e_goalout.map", "goal 5 -0.5\n"), IMOABC_ERR_PARSE, 4,
                       "goal (5, -0.5) lies outside");
    expect_probe_error(native_with("e_nadir.map", "start 0 0\ngoal 6 8\nnadir 10 5\n"),
                       IMOABC_ERR_PARSE, 6, "not above the ideal length");
    expect_probe_error(native_with("e_nadir2.map", "nadir 10 0\n"), IMOABC_ERR_PARSE, 4,
                       "must be positive");
    /* Below one cost quantum, or a hair above |ST|: no span to normalise by. */
    expect_probe_error(native_with("e_nadir3.map", "nadir 10 1e-7\n"), IMOABC_ERR_PARSE, 4,
                       "safety at least 2^-20");
    expect_probe_error(native_with("e_nadir4.map", "start 0 0\ngoal 6 8\nnadir 10.000000001 5\n"),
                       IMOABC_ERR_PARSE, 6, "not above the ideal length");
    expect_probe_error(native_with("e_infval.map", "inflation 0.7 1.5\n"), IMOABC_ERR_PARSE, 4,
                       "layer 2 value 1.5 is outside [0, 1]");
    n = snprintf(poly, sizeof poly, "inflation");
    for (i = 0; i < IMOABC_MAX_INFLATION_LAYERS + 1; i++) {
        n += snprintf(poly + n, sizeof poly - (size_t)n, " 0.1");
    }
    (void)snprintf(poly + n, sizeof poly - (size_t)n, "\n");
    expect_probe_error(native_with("e_infcap.map", poly), IMOABC_ERR_CAPACITY, 4, "at most 64");
    expect_probe_error(native_with("e_radcap.map", "inflation-radius 100 0 1\n"),
                       IMOABC_ERR_CAPACITY, 4, "more than 64 layers");
    expect_probe_error(native_with("e_radneg.map", "inflation-radius 1 -1 1\n"),
                       IMOABC_ERR_PARSE, 4, "inflation-radius");
    expect_probe_error(native_with("e_name.map",
                                   "name a-name-that-is-far-too-long-to-fit-in-sixty-three-"
                                   "characters-of-info\n"),
                       IMOABC_ERR_PARSE, 4, "name longer than 63");

    /* A line over the bound is an error, not a cut. */
    memset(big, ' ', sizeof big);
    memcpy(big, "imoabc-map 1\nsize 10 10\nresolution 1\n#", 38);
    big[sizeof big - 2] = 'x';
    big[sizeof big - 1] = '\n';
    expect_probe_error(put_bytes("e_long.map", big, sizeof big), IMOABC_ERR_PARSE, 4,
                       "longer than 4096");
    /* Exactly 4096 characters plus CR LF is still fine. */
    memset(big, ' ', 4096 + 40);
    memcpy(big, "imoabc-map 1\nsize 10 10\nresolution 1\n#", 38);
    memcpy(big + 37 + 4096, "\r\n", 2);
    {
        imoabc_map_info_t info;
        imoabc_map_error_t err;
        memset(&info, 0, sizeof info);
        assert_int_equal(imoabc_map_probe(put_bytes("ok_long.map", big, 37 + 4096 + 2), &info,
                                          &err),
                         IMOABC_OK);
    }
    expect_probe_error(put_bytes("e_nul.map", "imoabc-map 1\nsize 1\0 1\n", 23),
                       IMOABC_ERR_PARSE, 2, "NUL byte");
}

/* ---- format detection and general errors ------------------------------ */

static void test_detect_errors(void **state)
{
    imoabc_map_info_t info;
    imoabc_map_error_t err;
    (void)state;

    expect_probe_error(put("e_ext.txt", "imoabc-map 1\n"), IMOABC_ERR_FORMAT, 0,
                       "unknown map format");
    expect_probe_error(put("e_first.map", "hello\n"), IMOABC_ERR_FORMAT, 1,
                       "neither 'imoabc-map 1'");
    expect_probe_error(put("e_empty.map", ""), IMOABC_ERR_FORMAT, 1, "empty file");
    expect_probe_error(put("e_version.map", "imoabc-map 2\n"), IMOABC_ERR_FORMAT, 1,
                       "unsupported native map version");
    expect_probe_error(scratch("does_not_exist.map"), IMOABC_ERR_IO, 0, "cannot open");

    /* Upper-case extensions are recognised. */
    memset(&info, 0, sizeof info);
    assert_int_equal(imoabc_map_probe(put("upper.MAP", "imoabc-map 1\nsize 2 2\nresolution 1\n"),
                                      &info, &err),
                     IMOABC_OK);

    /* NULL arguments: INVAL, with or without an error struct. */
    assert_int_equal(imoabc_map_probe(NULL, &info, &err), IMOABC_ERR_INVAL);
    assert_non_null(strstr(err.reason, "needs a path"));
    assert_int_equal(imoabc_map_probe(DATA "basic.map", NULL, NULL), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_map_probe(DATA "missing.map", &info, NULL), IMOABC_ERR_IO);
}

/* A UTF-8 byte-order mark before the first line, as some editors write,
 * is not part of the text: a native map and a ROS YAML with one load as
 * without it (the YAML once lost its first key to it). */
static void test_byte_order_mark(void **state)
{
    loaded_t m;
    (void)state;
    load_ok(put("bom.map", "\xef\xbb\xbfimoabc-map 1\nname BOM\nsize 100 60\nresolution 10\n"
                           "start 15 15\ngoal 85 45\nrect 40 0 60 30\n"),
            &m);
    assert_int_equal(m.info.format, IMOABC_MAP_NATIVE);
    assert_string_equal(m.info.name, "BOM");
    assert_true(blk(&m, 4, 0) && !blk(&m, 4, 5));
    unload(&m);
    (void)put("bom.pgm", "P2\n2 1\n10\n0 10\n");
    load_ok(put("bom.yaml", "\xef\xbb\xbfimage: bom.pgm\nresolution: 1\norigin: [0, 0, 0]\n"
                            "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.2\n"),
            &m);
    assert_int_equal(m.info.format, IMOABC_MAP_ROS);
    assert_true(blk(&m, 0, 0) && !blk(&m, 1, 0));
    unload(&m);
}

static void test_error_format(void **state)
{
    imoabc_map_error_t err;
    char out[256];
    char tiny[8];
    (void)state;

    memset(&err, 0, sizeof err);
    (void)snprintf(err.file, sizeof err.file, "maps/a.map");
    err.line = 12;
    (void)snprintf(err.reason, sizeof err.reason, "unknown keyword 'x'");
    imoabc_map_error_format(&err, out, (int32_t)sizeof out);
    assert_string_equal(out, "maps/a.map:12: unknown keyword 'x'");
    err.line = 0;
    imoabc_map_error_format(&err, out, (int32_t)sizeof out);
    assert_string_equal(out, "maps/a.map: unknown keyword 'x'");
    imoabc_map_error_format(&err, tiny, (int32_t)sizeof tiny);
    assert_string_equal(tiny, "maps/a.");
    /* Quoted file bytes that would act on a terminal show as '?'; UTF-8
     * text stays. */
    (void)snprintf(err.reason, sizeof err.reason, "'\033[31mRED\033[0m\r' caf\xc3\xa9");
    imoabc_map_error_format(&err, out, (int32_t)sizeof out);
    assert_string_equal(out, "maps/a.map: '?[31mRED?[0m?' caf\xc3\xa9");
    (void)snprintf(err.reason, sizeof err.reason, "unknown keyword 'x'");
    imoabc_map_error_format(NULL, out, (int32_t)sizeof out);
    assert_string_equal(out, "");
    imoabc_map_error_format(&err, NULL, 10); /* must not crash */
    imoabc_map_error_format(&err, out, 0);

    /* A path too long for the error keeps its end, the file's name. */
    {
        char name[400];
        imoabc_map_info_t info;
        memset(name, 'd', sizeof name);
        memcpy(name + sizeof name - 10, "/x.map", 7);
        memset(&info, 0, sizeof info);
        assert_int_equal(imoabc_map_probe(name, &info, &err), IMOABC_ERR_IO);
        assert_int_equal(strlen(err.file), sizeof err.file - 1);
        assert_memory_equal(err.file, "...", 3);
        assert_string_equal(err.file + strlen(err.file) - 6, "/x.map");
    }
}

/* ---- load-time errors and options -------------------------------------- */

static void test_load_errors(void **state)
{
    loaded_t m;
    imoabc_map_error_t err;
    imoabc_map_info_t info;
    imoabc_grid_t small;
    void *buf;
    size_t len;
    const char *p;
    int32_t i, any;
    (void)state;

    /* A grid of other dimensions, or at another place, is refused. */
    load_ok(DATA "basic.map", &m);
    len = imoabc_grid_size(4, 3);
    buf = malloc(len);
    assert_int_equal(imoabc_grid_init(&small, 4, 3, 2.0, 100.0, 200.0, buf, len), IMOABC_OK);
    expect_error_of(imoabc_map_load(DATA "basic.map", &m.info, &small, &err), &err,
                    IMOABC_ERR_INVAL, 0, "grid is 4 x 3 cells but the map is 5 x 3", NULL);
    free(buf);
    assert_int_equal(imoabc_grid_init(&m.grid, 5, 3, 2.0, 0.0, 200.0, m.buf,
                                      imoabc_grid_size(5, 3)),
                     IMOABC_OK);
    expect_error_of(imoabc_map_load(DATA "basic.map", &m.info, &m.grid, &err), &err,
                    IMOABC_ERR_INVAL, 0, "differ from the map's", NULL);

    /* Bad options and NULLs. */
    assert_int_equal(imoabc_grid_init(&m.grid, 5, 3, 2.0, 100.0, 200.0, m.buf,
                                      imoabc_grid_size(5, 3)),
                     IMOABC_OK);
    info = m.info;
    info.unknown_cost = 2.0f;
    expect_error_of(imoabc_map_load(DATA "basic.map", &info, &m.grid, &err), &err,
                    IMOABC_ERR_INVAL, 0, "unknown_cost", NULL);
    info = m.info;
    info.unknown_policy = (imoabc_unknown_policy_t)7;
    expect_error_of(imoabc_map_load(DATA "basic.map", &info, &m.grid, &err), &err,
                    IMOABC_ERR_INVAL, 0, "unknown_policy", NULL);
    info = m.info;
    info.format = IMOABC_MAP_ROS;
    expect_error_of(imoabc_map_load(DATA "basic.map", &info, &m.grid, &err), &err,
                    IMOABC_ERR_INVAL, 0, "another format", NULL);
    info = m.info;
    info.inflation.count = -1;
    expect_error_of(imoabc_map_load(DATA "basic.map", &info, &m.grid, &err), &err,
                    IMOABC_ERR_INVAL, 0, "inflation layers", NULL);
    assert_int_equal(imoabc_map_load(NULL, &m.info, &m.grid, &err), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_map_load(DATA "basic.map", NULL, &m.grid, &err), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_map_load(DATA "basic.map", &m.info, NULL, &err), IMOABC_ERR_INVAL);
    memset(&small, 0, sizeof small);
    expect_error_of(imoabc_map_load(DATA "basic.map", &m.info, &small, &err), &err,
                    IMOABC_ERR_INVAL, 0, "not initialised", NULL);
    unload(&m);

    /* A file that goes bad between probe and load: the grid is left clear. */
    p = native_with("changes.map", "rect 0 0 5 5\n");
    load_ok(p, &m);
    assert_true(m.grid.blocked_count > 0);
    (void)native_with("changes.map", "rect 0 0 5 5\nrect 20 20 30 30\n");
    expect_error_of(imoabc_map_load(p, &m.info, &m.grid, &err), &err, IMOABC_ERR_PARSE, 5,
                    "entirely outside", "changes.map");
    any = 0;
    for (i = 0; i < 100; i++) {
        any |= m.grid.blocked[i] | (m.grid.occupancy[i] != 0.0f);
    }
    assert_int_equal(any, 0);
    assert_int_equal(m.grid.finalized, 0);
    unload(&m);

    /* Probe writes the options' defaults whatever the struct held: it never
     * reads the caller's (possibly uninitialised) memory. */
    memset(&info, 0xab, sizeof info);
    assert_int_equal(imoabc_map_probe(DATA "basic.map", &info, &err), IMOABC_OK);
    assert_int_equal(info.unknown_policy, IMOABC_UNKNOWN_BLOCKED);
    near(info.unknown_cost, 0.5, 0.0);
}

/* ---- ROS map_server ---------------------------------------------------- */

/* ros_basic.pgm, top row first (occ = 1 - p/255; thresholds 0.65, 0.196):
 *     0 (occ 1.00 occupied)  255 (0.00 free)  254 (0.004 free)  100 (0.608 unknown)
 *   200 (0.216 unknown)       50 (0.80 occ.)  128 (0.498 unknown) 255 (free)
 *   255 (free)               255 (free)         0 (occupied)      230 (0.098 free) */
static void test_ros_trinary(void **state)
{
    loaded_t m;
    int32_t cx, cy;
    /* Grid rows bottom first: the PGM's last row is grid row 0. */
    static const int want_blocked[3][4] = {
        {0, 0, 1, 0},
        {1, 1, 1, 0},
        {1, 0, 0, 1},
    };
    (void)state;

    load_ok(DATA "ros_basic.yaml", &m);
    assert_int_equal(m.info.format, IMOABC_MAP_ROS);
    assert_string_equal(imoabc_map_unit_name(m.info.format), "m"); /* map_server: metres */
    assert_int_equal(m.info.width, 4);
    assert_int_equal(m.info.height, 3);
    near(m.info.resolution, 0.5, 0.0);
    near(m.info.origin_x, -1.5, 0.0);
    near(m.info.origin_y, 2.0, 0.0);
    assert_string_equal(m.info.name, "ros_basic");
    assert_false(m.info.has_start || m.info.has_goal || m.info.has_nadir);
    for (cy = 0; cy < 3; cy++) {
        for (cx = 0; cx < 4; cx++) {
            assert_int_equal(blk(&m, cx, cy), want_blocked[cy][cx]);
            near(occ(&m, cx, cy), want_blocked[cy][cx] ? 1.0 : 0.0, 0.0);
        }
    }
    /* World position of the top-left pixel: x in [-1.5, -1), y in [3, 3.5). */
    assert_false(imoabc_grid_point_free(&m.grid, (imoabc_point_t){-1.25, 3.25}));
    assert_true(imoabc_grid_point_free(&m.grid, (imoabc_point_t){-0.75, 3.25}));
    unload(&m);

    /* Unknown cells at a cost instead of blocked. */
    memset(&m.info, 0, sizeof m.info);
    {
        imoabc_map_error_t err;
        size_t len;
        assert_int_equal(imoabc_map_probe(DATA "ros_basic.yaml", &m.info, &err), IMOABC_OK);
        m.info.unknown_policy = IMOABC_UNKNOWN_COST;
        m.info.unknown_cost = 0.3f;
        len = imoabc_grid_size(4, 3);
        m.buf = malloc(len);
        assert_int_equal(imoabc_grid_init(&m.grid, 4, 3, 0.5, -1.5, 2.0, m.buf, len), IMOABC_OK);
        assert_int_equal(imoabc_map_load(DATA "ros_basic.yaml", &m.info, &m.grid, &err),
                         IMOABC_OK);
    }
    assert_false(blk(&m, 3, 2)); /* 100: unknown */
    near(occ(&m, 3, 2), 0.3, 1e-7);
    assert_false(blk(&m, 0, 1)); /* 200 */
    near(occ(&m, 0, 1), 0.3, 1e-7);
    assert_false(blk(&m, 2, 1)); /* 128 */
    near(occ(&m, 2, 1), 0.3, 1e-7);
    assert_true(blk(&m, 1, 1));  /* 50: occupied stays blocked */
    near(occ(&m, 1, 2), 0.0, 0.0);
    unload(&m);
}

/* The image a map reads besides itself: a ROS image resolved against the
 * YAML's folder (kept absolute when absolute), none for the one-file
 * formats, and the YAML's own errors. */
static void test_image_path(void **state)
{
    char out[1200];
    imoabc_map_error_t err;
    (void)state;

    assert_int_equal(imoabc_map_image_path(DATA "ros_basic.yaml", out, sizeof out, &err),
                     IMOABC_OK);
    assert_string_equal(out, DATA "ros_basic.pgm");
    put("abs.yaml", "image: /srv/maps/floor.pgm\nresolution: 1\norigin: [0, 0, 0]\nnegate: 0\n"
                    "occupied_thresh: 0.65\nfree_thresh: 0.196\n");
    assert_int_equal(imoabc_map_image_path(scratch("abs.yaml"), out, sizeof out, &err),
                     IMOABC_OK);
    assert_string_equal(out, "/srv/maps/floor.pgm");
    /* Too small for the answer: IO, and out left empty. */
    assert_int_equal(imoabc_map_image_path(scratch("abs.yaml"), out, 8, &err), IMOABC_ERR_IO);
    assert_string_equal(out, "");
    assert_int_equal(imoabc_map_image_path("maps/map1.map", out, sizeof out, &err), IMOABC_OK);
    assert_string_equal(out, "");
    assert_int_equal(imoabc_map_image_path(scratch("none.yaml"), out, sizeof out, &err),
                     IMOABC_ERR_IO);
    assert_string_equal(out, "");
    put("noimage.yaml", "resolution: 1\norigin: [0, 0, 0]\n");
    assert_int_equal(imoabc_map_image_path(scratch("noimage.yaml"), out, sizeof out, &err),
                     IMOABC_ERR_PARSE);
    assert_int_equal(imoabc_map_image_path(NULL, out, sizeof out, &err), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_map_image_path("maps/map1.map", NULL, 8, &err), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_map_image_path("maps/map1.map", out, 0, &err), IMOABC_ERR_INVAL);
}

/* The same pixels in 16 bits (p * 257, maxval 65535), mode scale: the
 * unknown band becomes rint(100 (occ - 0.196) / 0.454) percent:
 * 100 -> 90.7 -> 0.91; 200 -> 4.3 -> 0.04; 128 -> 66.5 -> 0.67. */
static void test_ros_scale_16bit(void **state)
{
    loaded_t m;
    (void)state;

    load_ok(DATA "ros_16.yaml", &m);
    assert_int_equal(m.info.width, 4);
    assert_int_equal(m.info.height, 3);
    near(m.info.resolution, 0.25, 0.0);
    near(m.info.origin_x, 10.0, 0.0);
    near(m.info.origin_y, -5.0, 0.0);
    assert_true(blk(&m, 0, 2));
    assert_false(blk(&m, 3, 2));
    near(occ(&m, 3, 2), 0.91, 1e-6);
    assert_false(blk(&m, 0, 1));
    near(occ(&m, 0, 1), 0.04, 1e-6);
    assert_false(blk(&m, 2, 1));
    near(occ(&m, 2, 1), 0.67, 1e-6);
    assert_true(blk(&m, 1, 1));
    assert_true(blk(&m, 2, 0));
    near(occ(&m, 3, 0), 0.0, 0.0);
    /* Cost of a traversable cell is at least its occupancy. */
    assert_true(cost(&m, 3, 2) >= 0.91f - 1e-6f);
    unload(&m);
}

/* ros_p2.pgm, maxval 10, thresholds 0.65 / 0.25:
 *   0 (occ 1 occupied)  10 (0 free)  5 (0.5 unknown)
 *   3 (0.7 occupied)     7 (0.3 unknown)  10 (free)   */
static void test_ros_plain_pgm(void **state)
{
    loaded_t m;
    (void)state;

    load_ok(DATA "ros_p2.yaml", &m);
    assert_int_equal(m.info.width, 3);
    assert_int_equal(m.info.height, 2);
    assert_true(blk(&m, 0, 1));
    assert_false(blk(&m, 1, 1));
    assert_true(blk(&m, 2, 1));
    assert_true(blk(&m, 0, 0));
    assert_true(blk(&m, 1, 0));
    assert_false(blk(&m, 2, 0));
    unload(&m);
}

static const unsigned char k_pixels[12] = {0, 255, 254, 100, 200, 50, 128, 255, 255, 255, 0, 230};

static const char *put_pgm(const char *name, const char *header, const unsigned char *px,
                           size_t n)
{
    unsigned char buf[512];
    size_t h = strlen(header);
    memcpy(buf, header, h);
    memcpy(buf + h, px, n);
    return put_bytes(name, buf, h + n);
}

static const char *put_yaml(const char *name, const char *image, const char *extra)
{
    char text[2048];
    (void)snprintf(text, sizeof text,
                   "image: %s\nresolution: 0.5\norigin: [0.0, 0.0, 0.0]\n"
                   "occupied_thresh: 0.65\nfree_thresh: 0.196\n%s",
                   image, extra);
    return put(name, text);
}

/* Thresholds are inclusive (SPEC.md): with maxval 4 and thresholds 0.75 /
 * 0.25, all exact in binary, pixel 1 (occ 0.75) is blocked, pixel 3
 * (occ 0.25) free, pixel 2 (occ 0.5) in the band: 50 % in scale mode. */
static void test_ros_inclusive_thresholds(void **state)
{
    static const unsigned char px[3] = {1, 3, 2};
    char text[512];
    loaded_t m;
    (void)state;

    (void)put_pgm("edge.pgm", "P5 3 1 4\n", px, 3);
    (void)snprintf(text, sizeof text,
                   "image: edge.pgm\nresolution: 0.5\norigin: [0.0, 0.0, 0.0]\n"
                   "negate: 0\noccupied_thresh: 0.75\nfree_thresh: 0.25\nmode: scale\n");
    load_ok(put("edge.yaml", text), &m);
    assert_true(blk(&m, 0, 0));
    assert_false(blk(&m, 1, 0));
    near(occ(&m, 1, 0), 0.0, 0.0);
    assert_false(blk(&m, 2, 0));
    near(occ(&m, 2, 0), 0.5, 1e-6);
    unload(&m);

    /* Thresholds that are not exact in binary: maxval 10 and 0.3 / 0.7.
     * Pixel 7 is occ 3/10, exactly free_thresh: free (1 - 0.7 in doubles
     * is 0.30000000000000004, which once made it unknown); pixel 3 is occ
     * 7/10, exactly occupied_thresh: blocked; in negate mode the same
     * fractions come from pixels 3 and 7. */
    (void)put("dec.pgm", "P2\n3 1\n10\n7 3 10\n");
    load_ok(put("dec.yaml", "image: dec.pgm\nresolution: 1\norigin: [0, 0, 0]\nnegate: 0\n"
                            "occupied_thresh: 0.7\nfree_thresh: 0.3\n"),
            &m);
    assert_false(blk(&m, 0, 0));
    assert_true(blk(&m, 1, 0));
    assert_false(blk(&m, 2, 0)); /* white */
    unload(&m);
    load_ok(put("decn.yaml", "image: dec.pgm\nresolution: 1\norigin: [0, 0, 0]\nnegate: 1\n"
                             "occupied_thresh: 0.7\nfree_thresh: 0.3\n"),
            &m);
    assert_true(blk(&m, 0, 0));
    assert_false(blk(&m, 1, 0));
    assert_true(blk(&m, 2, 0));
    unload(&m);
}

static void test_ros_negate_raw(void **state)
{
    loaded_t m;
    (void)state;

    (void)put_pgm("px.pgm", "P5 4 3 255\n", k_pixels, 12);

    /* negate: occ = p / 255. 0 free, 255 254 200 230 occupied, 100 (0.39)
     * and 128 (0.50) unknown, 50 (0.19608 > 0.196) unknown too. */
    load_ok(put_yaml("neg.yaml", "px.pgm", "negate: 1\n"), &m);
    assert_false(blk(&m, 0, 2));
    assert_true(blk(&m, 1, 2) && blk(&m, 2, 2) && blk(&m, 3, 2));
    assert_true(blk(&m, 0, 1) && blk(&m, 1, 1) && blk(&m, 2, 1) && blk(&m, 3, 1));
    assert_true(blk(&m, 0, 0) && blk(&m, 1, 0) && blk(&m, 3, 0));
    assert_false(blk(&m, 2, 0));
    unload(&m);

    /* raw: the value is the pixel itself; 0..99 a percentage, 100 lethal,
     * above 100 unknown (blocked by default); negate plays no part. */
    load_ok(put_yaml("raw.yaml", "px.pgm", "negate: 1\nmode: raw\n"), &m);
    assert_false(blk(&m, 0, 2));
    near(occ(&m, 0, 2), 0.0, 0.0);
    assert_true(blk(&m, 1, 2) && blk(&m, 2, 2)); /* 255, 254: unknown */
    assert_true(blk(&m, 3, 2));                  /* 100: lethal */
    assert_false(blk(&m, 1, 1));                 /* 50: 50 % */
    near(occ(&m, 1, 1), 0.5, 1e-7);
    assert_true(blk(&m, 0, 1) && blk(&m, 2, 1));  /* 200, 128 */
    assert_false(blk(&m, 2, 0));                 /* 0 */
    unload(&m);

    /* Header tokens may share a line and carry comments; a YAML with
     * single quotes, "true" and an end marker. */
    (void)put_pgm("px2.pgm", "P5#c\n4#c2\n 3\n#c3\n255\n", k_pixels, 12);
    load_ok(put("q.yaml", "image: 'px2.pgm'\nresolution: 0.5\norigin: [0,0,0]  # c\n"
                          "negate: true\noccupied_thresh : 0.65\nfree_thresh:\t0.196\n...\n"
                          "this is not: read\n"),
            &m);
    assert_false(blk(&m, 0, 2));
    unload(&m);
}

static void test_ros_errors(void **state)
{
    unsigned char big[32];
    (void)state;

    (void)put_pgm("ok.pgm", "P5\n4 3\n255\n", k_pixels, 12);
    expect_probe_error_in(put_yaml("e_noimg.yaml", "nothere.pgm", "negate: 0\n"), IMOABC_ERR_IO, 0,
                          "cannot open the map image named on line 1", "nothere.pgm");
    (void)put_pgm("p6.pgm", "P6\n4 3\n255\n", k_pixels, 12);
    expect_probe_error_in(put_yaml("e_magic.yaml", "p6.pgm", "negate: 0\n"), IMOABC_ERR_FORMAT, 1,
                          "P6 is not supported", "p6.pgm");
    (void)put_bytes("png.pgm", "\x89PNG\r\n\x1a\n", 8);
    expect_probe_error_in(put_yaml("e_png.yaml", "png.pgm", "negate: 0\n"), IMOABC_ERR_FORMAT, 1,
                          "not a PGM image", "png.pgm");
    (void)put_pgm("trunc.pgm", "P5\n4 3\n255\n", k_pixels, 11);
    expect_probe_error_in(put_yaml("e_trunc.yaml", "trunc.pgm", "negate: 0\n"), IMOABC_ERR_PARSE, 0,
                          "truncated: 11 of 12 pixels", "trunc.pgm");
    memset(big, 0, sizeof big);
    (void)put_pgm("trunc16.pgm", "P5\n4 3\n65535\n", big, 23);
    expect_probe_error_in(put_yaml("e_trunc16.yaml", "trunc16.pgm", "negate: 0\n"),
                          IMOABC_ERR_PARSE, 0, "truncated: 11 of 12 pixels", "trunc16.pgm");
    /* Five lines; the data ends on line 5 with its last pixel, 3 (once
     * cited as line 6, the count past the final newline). */
    (void)put("trunc2.pgm", "P2\n2 2\n9\n1 2\n3\n");
    expect_probe_error_in(put_yaml("e_trunc2.yaml", "trunc2.pgm", "negate: 0\n"), IMOABC_ERR_PARSE,
                          5, "truncated: 3 of 4", "trunc2.pgm");
    (void)put("trunc3.pgm", "P2\n2 2\n9\n1 2\n3\n\n# end\n");
    expect_probe_error_in(put_yaml("e_trunc3.yaml", "trunc3.pgm", "negate: 0\n"), IMOABC_ERR_PARSE,
                          5, "truncated: 3 of 4", "trunc3.pgm");
    (void)put("hdr.pgm", "P5\n4 3\n");
    expect_probe_error_in(put_yaml("e_hdr.yaml", "hdr.pgm", "negate: 0\n"), IMOABC_ERR_PARSE, 3,
                          "ends before its maxval", "hdr.pgm");
    /* Header errors name the line of the number at fault (maxval: 3). */
    (void)put_pgm("max0.pgm", "P5\n4 3\n0\n", k_pixels, 12);
    expect_probe_error_in(put_yaml("e_max0.yaml", "max0.pgm", "negate: 0\n"), IMOABC_ERR_PARSE, 3,
                          "maxval 0 is outside 1..65535", "max0.pgm");
    (void)put("wlong.pgm", "P5\n# a comment\n99999999999 5\n255\n");
    expect_probe_error_in(put_yaml("e_wlong.yaml", "wlong.pgm", "negate: 0\n"),
                          IMOABC_ERR_CAPACITY, 3, "more than 10 digits", "wlong.pgm");
    (void)put_pgm("maxbig.pgm", "P5\n4 3\n65536\n", k_pixels, 12);
    expect_probe_error_in(put_yaml("e_maxbig.yaml", "maxbig.pgm", "negate: 0\n"), IMOABC_ERR_PARSE,
                          3, "maxval 65536", "maxbig.pgm");
    (void)put_pgm("w0.pgm", "P5\n0 3\n255\n", k_pixels, 12);
    expect_probe_error_in(put_yaml("e_w0.yaml", "w0.pgm", "negate: 0\n"), IMOABC_ERR_PARSE, 2,
                          "has none", "w0.pgm");
    (void)put_pgm("huge.pgm", "P5\n5000 2\n255\n", k_pixels, 12);
    expect_probe_error_in(put_yaml("e_huge.yaml", "huge.pgm", "negate: 0\n"), IMOABC_ERR_CAPACITY,
                          2, "this build allows", "huge.pgm");
    (void)put("above.pgm", "P2\n2 1\n9\n3\n12\n");
    expect_probe_error_in(put_yaml("e_above.yaml", "above.pgm", "negate: 0\n"), IMOABC_ERR_PARSE, 5,
                          "value 12 above maxval 9", "above.pgm");
    (void)put("alpha.pgm", "P2\n2 1\n9\n3 x\n");
    expect_probe_error_in(put_yaml("e_alpha.yaml", "alpha.pgm", "negate: 0\n"), IMOABC_ERR_PARSE, 4,
                          "expected a decimal number", "alpha.pgm");

    /* YAML: every malformed key is named with its line. */
    expect_probe_error(put_yaml("e_yaw.yaml", "ok.pgm", "negate: 0\norigin_is_fine: 1\n"),
                       IMOABC_OK, 0, "");
    expect_probe_error(put("e_yaw2.yaml", "image: ok.pgm\nresolution: 0.5\n"
                                          "origin: [0.0, 0.0, 0.5]\nnegate: 0\n"
                                          "occupied_thresh: 0.65\nfree_thresh: 0.196\n"),
                       IMOABC_ERR_PARSE, 3, "yaw 0.5 rad");
    expect_probe_error(put("e_orig2.yaml", "image: ok.pgm\nresolution: 0.5\n"
                                           "origin: [0.0, 0.0]\nnegate: 0\n"
                                           "occupied_thresh: 0.65\nfree_thresh: 0.196\n"),
                       IMOABC_ERR_PARSE, 3, "3 elements");
    expect_probe_error(put("e_orig4.yaml", "image: ok.pgm\nresolution: 0.5\n"
                                           "origin: [0, 0, 0, 0]\nnegate: 0\n"
                                           "occupied_thresh: 0.65\nfree_thresh: 0.196\n"),
                       IMOABC_ERR_PARSE, 3, "3 elements");
    expect_probe_error(put("e_origblk.yaml", "image: ok.pgm\nresolution: 0.5\n"
                                             "origin:\n  - 0\n  - 0\n  - 0\nnegate: 0\n"
                                             "occupied_thresh: 0.65\nfree_thresh: 0.196\n"),
                       IMOABC_ERR_PARSE, 3, "'origin' has no value");
    expect_probe_error(put("e_origml.yaml", "image: ok.pgm\nresolution: 0.5\n"
                                            "origin: [0, 0,\n   0]\nnegate: 0\n"),
                       IMOABC_ERR_PARSE, 3, "unterminated list");
    expect_probe_error(put("e_nores.yaml", "image: ok.pgm\norigin: [0, 0, 0]\nnegate: 0\n"
                                           "occupied_thresh: 0.65\nfree_thresh: 0.196\n"),
                       IMOABC_ERR_PARSE, 0, "missing key 'resolution'");
    expect_probe_error(put_yaml("e_noneg.yaml", "ok.pgm", ""), IMOABC_ERR_PARSE, 0,
                       "missing key 'negate'");
    expect_probe_error(put_yaml("e_neg.yaml", "ok.pgm", "negate: 2\n"), IMOABC_ERR_PARSE, 6,
                       "negate must be 0, 1, true or false");
    expect_probe_error(put_yaml("e_mode.yaml", "ok.pgm", "negate: 0\nmode: Trinary\n"),
                       IMOABC_ERR_PARSE, 7, "mode must be trinary, scale or raw");
    expect_probe_error(put_yaml("e_dup.yaml", "ok.pgm", "negate: 0\nresolution: 1\n"),
                       IMOABC_ERR_PARSE, 7, "duplicate key 'resolution' (first on line 2)");
    expect_probe_error(put("e_thr.yaml", "image: ok.pgm\nresolution: 0.5\norigin: [0, 0, 0]\n"
                                         "negate: 0\noccupied_thresh: 1.5\nfree_thresh: 0.1\n"),
                       IMOABC_ERR_PARSE, 5, "occupied_thresh must lie in [0, 1]");
    expect_probe_error(put("e_thr2.yaml", "image: ok.pgm\nresolution: 0.5\norigin: [0, 0, 0]\n"
                                          "negate: 0\noccupied_thresh: 0.3\nfree_thresh: 0.4\n"),
                       IMOABC_ERR_PARSE, 5, "must be below occupied_thresh");
    expect_probe_error(put("e_res.yaml", "image: ok.pgm\nresolution: -0.5\n"),
                       IMOABC_ERR_PARSE, 2, "resolution must be positive");
    expect_probe_error(put("e_resnan.yaml", "image: ok.pgm\nresolution: .nan\n"),
                       IMOABC_ERR_PARSE, 2, "not a finite number");
    expect_probe_error(put("e_resnum.yaml", "image: ok.pgm\nresolution: fine\n"),
                       IMOABC_ERR_PARSE, 2, "'fine' is not a number");
    expect_probe_error(put("e_nested.yaml", "image: ok.pgm\nresolution: 0.5\n  more: 1\n"),
                       IMOABC_ERR_PARSE, 3, "one-line value");
    expect_probe_error(put("e_kv.yaml", "image: ok.pgm\njust some words\n"), IMOABC_ERR_PARSE, 2,
                       "expected 'key: value'");
    expect_probe_error(put("e_quote.yaml", "image: \"ok.pgm\n"), IMOABC_ERR_PARSE, 1,
                       "unterminated quoted string");
    expect_probe_error(put("e_esc.yaml", "image: \"o\\k.pgm\"\n"), IMOABC_ERR_PARSE, 1,
                       "escape sequences");
    expect_probe_error(put("e_imgempty.yaml", "image: ''\n"), IMOABC_ERR_PARSE, 1,
                       "'image' is empty");
    expect_probe_error(put("e_doc2.yaml", "image: ok.pgm\n---\n"), IMOABC_ERR_PARSE, 2,
                       "second YAML document");
    expect_probe_error(put("e_list.yaml", "image: [ok.pgm]\n"), IMOABC_ERR_PARSE, 1,
                       "single scalar");
    expect_probe_error(scratch("e_none.yaml"), IMOABC_ERR_IO, 0, "cannot open");
}

/* The real map from navigation2: raw bytes read here, independently. */
static void test_ros_real_map(void **state)
{
    loaded_t m;
    FILE *fp;
    unsigned char *file;
    const unsigned char *px;
    long size;
    int32_t r, c, blocked = 0, asym = 0, mismatches = 0;
    (void)state;

    fp = fopen(REAL_YAML, "rb");
    if (fp == NULL) {
        skip(); /* ../shared is absent */
    }
    (void)fclose(fp);
    fp = fopen(REAL_PGM, "rb");
    assert_non_null(fp);
    assert_int_equal(fseek(fp, 0, SEEK_END), 0);
    size = ftell(fp);
    assert_true(size > 90000);
    rewind(fp);
    file = malloc((size_t)size);
    assert_non_null(file);
    assert_int_equal(fread(file, 1, (size_t)size, fp), (size_t)size);
    (void)fclose(fp);
    /* 8-bit P5 of 300 x 300: the last 90000 bytes are the pixels. */
    assert_memory_equal(file, "P5", 2);
    px = file + size - 90000;

    load_ok(REAL_YAML, &m);
    assert_int_equal(m.info.width, 300);
    assert_int_equal(m.info.height, 300);
    near(m.info.resolution, 0.05, 1e-12);
    near(m.info.origin_x, 0.0, 0.0);
    near(m.info.origin_y, 0.0, 0.0);
    near(imoabc_grid_world_width(&m.grid), 15.0, 1e-9);
    /* Known facts: walls all round, an open centre. */
    assert_true(blk(&m, 0, 299) && blk(&m, 299, 299) && blk(&m, 0, 0) && blk(&m, 299, 0));
    assert_false(blk(&m, 150, 149));
    assert_false(blk(&m, 5, 294));
    for (r = 0; r < 300; r++) {
        for (c = 0; c < 300; c++) {
            /* trinary, negate 0: occupied when 1 - p/255 > 0.65, that is
             * p < 89.25; free when 1 - p/255 < 0.196, p > 205.02. */
            int p = px[r * 300 + c];
            int want_blocked = p <= 205; /* occupied or unknown */
            blocked += want_blocked;
            asym += (p < 128) != (px[(299 - r) * 300 + c] < 128);
            mismatches += blk(&m, c, 299 - r) != want_blocked;
        }
    }
    assert_int_equal(mismatches, 0);
    assert_int_equal(blocked, m.grid.blocked_count);
    assert_int_equal(blocked, 10576); /* 10571 black pixels and 5 dark grey */
    assert_true(asym > 0);           /* the map is not symmetric: the flip is tested */
    free(file);
    unload(&m);
}

/* ---- MovingAI ---------------------------------------------------------- */

/* Anything that is not a regular file is refused when it is opened, with a
 * reason that says what it is: a FIFO (which used to block the reader until
 * a writer came), a directory (which read as an empty or malformed file), a
 * device (/dev/zero streamed zeros for ever), or a symbolic link to one of
 * them, as the map itself, as a ROS map's image or as a scenario. A link to
 * a regular file is read as that file. The alarm turns a reader that blocks
 * into a failed test. Everything is made in a folder of its own, removed at
 * the end. */
static void test_not_regular_files(void **state)
{
    static const char *const yaml_tail =
        "resolution: 1.0\norigin: [0.0, 0.0, 0.0]\nnegate: 0\n"
        "occupied_thresh: 0.65\nfree_thresh: 0.196\n";
    static const char *const names[] = {"fifo.map", "fifo.pgm", "link.map", "good.map",
                                        "good-link.map", "fifo-image.yaml", "dir-image.yaml",
                                        "dev-image.yaml"};
    char dir[64], p[8][128], yaml[512], fifo_map[128], fifo_pgm[128], dir_map[128],
        dir_pgm[128], link_map[128], good[128], good_link[128], zero_map[128];
    const char *const native = "imoabc-map 1\n";
    char cwd[512], real[700];
    imoabc_map_info_t info;
    imoabc_map_error_t err;
    imoabc_point_t s, g;
    FILE *fp;
    size_t i;
    (void)state;

    (void)snprintf(dir, sizeof dir, "/tmp/imoabc-mapio-XXXXXX");
    assert_non_null(mkdtemp(dir));
    for (i = 0; i < 8; i++) {
        (void)snprintf(p[i], sizeof p[i], "%s/%s", dir, names[i]);
    }
    (void)snprintf(fifo_map, sizeof fifo_map, "%s", p[0]);
    (void)snprintf(fifo_pgm, sizeof fifo_pgm, "%s", p[1]);
    (void)snprintf(link_map, sizeof link_map, "%s", p[2]);
    (void)snprintf(good, sizeof good, "%s", p[3]);
    (void)snprintf(good_link, sizeof good_link, "%s", p[4]);
    (void)snprintf(dir_map, sizeof dir_map, "%s/dir.map", dir);
    (void)snprintf(dir_pgm, sizeof dir_pgm, "%s/dir.pgm", dir);
    (void)snprintf(zero_map, sizeof zero_map, "%s/zero.map", dir);
    assert_int_equal(mkfifo(fifo_map, 0644), 0);
    assert_int_equal(mkfifo(fifo_pgm, 0644), 0);
    assert_int_equal(mkdir(dir_map, 0755), 0);
    assert_int_equal(mkdir(dir_pgm, 0755), 0);
    assert_int_equal(symlink("fifo.map", link_map), 0);
    fp = fopen(good, "w");
    assert_non_null(fp);
    assert_true(fputs(native, fp) >= 0);
    assert_int_equal(fclose(fp), 0);
    assert_non_null(getcwd(cwd, sizeof cwd));
    (void)snprintf(real, sizeof real, "%s/%sbasic.map", cwd, DATA);
    assert_int_equal(symlink(real, good_link), 0);
    (void)alarm(20);

    assert_int_equal(imoabc_map_probe(fifo_map, &info, &err), IMOABC_ERR_IO);
    assert_non_null(strstr(err.reason, "FIFO"));
    assert_non_null(strstr(err.reason, "not a regular file"));
    assert_int_equal(imoabc_map_probe(dir_map, &info, &err), IMOABC_ERR_IO);
    assert_non_null(strstr(err.reason, "directory"));
    assert_int_equal(imoabc_map_probe(link_map, &info, &err), IMOABC_ERR_IO);
    assert_non_null(strstr(err.reason, "FIFO"));
    assert_int_equal(symlink("/dev/zero", zero_map), 0);
    assert_int_equal(imoabc_map_probe(zero_map, &info, &err), IMOABC_ERR_IO);
    assert_non_null(strstr(err.reason, "a character device, not a regular file"));
    assert_int_equal(unlink(zero_map), 0);
    assert_int_equal(imoabc_scen_read(fifo_map, 0, 5, 4, 1.0, &s, &g, &err), IMOABC_ERR_IO);
    assert_non_null(strstr(err.reason, "FIFO"));
    assert_int_equal(imoabc_scen_read("/dev/zero", 0, 5, 4, 1.0, &s, &g, &err), IMOABC_ERR_IO);
    assert_non_null(strstr(err.reason, "character device"));
    /* A link to a regular file is that file. */
    memset(&info, 0, sizeof info);
    assert_int_equal(imoabc_map_probe(good_link, &info, &err), IMOABC_OK);
    assert_int_equal(info.width, 5);

    (void)snprintf(yaml, sizeof yaml, "image: fifo.pgm\n%s", yaml_tail);
    fp = fopen(p[5], "w");
    assert_non_null(fp);
    assert_true(fputs(yaml, fp) >= 0);
    assert_int_equal(fclose(fp), 0);
    assert_int_equal(imoabc_map_probe(p[5], &info, &err), IMOABC_ERR_IO);
    assert_non_null(strstr(err.reason, "FIFO"));
    assert_non_null(strstr(err.reason, "not a regular file"));
    assert_non_null(strstr(err.file, "fifo.pgm"));
    (void)snprintf(yaml, sizeof yaml, "image: dir.pgm\n%s", yaml_tail);
    fp = fopen(p[6], "w");
    assert_non_null(fp);
    assert_true(fputs(yaml, fp) >= 0);
    assert_int_equal(fclose(fp), 0);
    assert_int_equal(imoabc_map_probe(p[6], &info, &err), IMOABC_ERR_IO);
    assert_non_null(strstr(err.reason, "directory"));
    assert_null(strstr(err.reason, "PGM"));
    (void)snprintf(yaml, sizeof yaml, "image: /dev/zero\n%s", yaml_tail);
    fp = fopen(p[7], "w");
    assert_non_null(fp);
    assert_true(fputs(yaml, fp) >= 0);
    assert_int_equal(fclose(fp), 0);
    assert_int_equal(imoabc_map_probe(p[7], &info, &err), IMOABC_ERR_IO);
    assert_non_null(strstr(err.reason, "character device"));
    (void)alarm(0);

    for (i = 0; i < 8; i++) {
        assert_int_equal(unlink(p[i]), 0);
    }
    assert_int_equal(rmdir(dir_map), 0);
    assert_int_equal(rmdir(dir_pgm), 0);
    assert_int_equal(rmdir(dir), 0);
}

static void test_movingai_map(void **state)
{
    loaded_t m;
    int32_t cx, cy;
    /* small.map rows top first: "@....", ".T.G.", "..S@.", "O...W". */
    static const int want[4][5] = {
        {1, 0, 0, 0, 1}, /* grid row 0 = file row 3 */
        {0, 0, 0, 1, 0},
        {0, 1, 0, 0, 0},
        {1, 0, 0, 0, 0},
    };
    (void)state;

    load_ok(DATA "small.map", &m);
    assert_int_equal(m.info.format, IMOABC_MAP_MOVINGAI);
    assert_string_equal(imoabc_map_unit_name(m.info.format), "cells");
    assert_int_equal(m.info.width, 5);
    assert_int_equal(m.info.height, 4);
    near(m.info.resolution, 1.0, 0.0);
    assert_string_equal(m.info.name, "small");
    for (cy = 0; cy < 4; cy++) {
        for (cx = 0; cx < 5; cx++) {
            assert_int_equal(blk(&m, cx, cy), want[cy][cx]);
        }
    }
    unload(&m);

    /* The caller may choose another resolution before loading. */
    {
        imoabc_map_info_t info;
        imoabc_map_error_t err;
        imoabc_grid_t g;
        size_t len;
        void *buf;
        memset(&info, 0, sizeof info);
        assert_int_equal(imoabc_map_probe(DATA "small.map", &info, &err), IMOABC_OK);
        info.resolution = 0.5;
        len = imoabc_grid_size(5, 4);
        buf = malloc(len);
        assert_int_equal(imoabc_grid_init(&g, 5, 4, info.resolution, 0.0, 0.0, buf, len),
                         IMOABC_OK);
        assert_int_equal(imoabc_map_load(DATA "small.map", &info, &g, &err), IMOABC_OK);
        assert_false(imoabc_grid_point_free(&g, (imoabc_point_t){0.25, 1.75})); /* '@' */
        assert_true(imoabc_grid_point_free(&g, (imoabc_point_t){0.75, 1.75}));
        free(buf);
    }

    /* Header in another order, CRLF, trailing blank line. */
    load_ok(put("crlf.map", "type octile\r\nwidth 2\r\nheight 1\r\nmap\r\n.@\r\n\r\n"), &m);
    assert_false(blk(&m, 0, 0));
    assert_true(blk(&m, 1, 0));
    unload(&m);
}

static void test_movingai_errors(void **state)
{
    (void)state;
    expect_probe_error(put("m_type.map", "type tile\nheight 1\nwidth 1\nmap\n.\n"),
                       IMOABC_ERR_PARSE, 1, "type 'tile' is not supported");
    expect_probe_error(put("m_type2.map", "type octile extra\n"), IMOABC_ERR_PARSE, 1,
                       "first line must be 'type octile'");
    expect_probe_error(put("m_short.map", "type octile\nheight 2\nwidth 3\nmap\n...\n..\n"),
                       IMOABC_ERR_PARSE, 6, "row 1 has 2 characters, expected width 3");
    expect_probe_error(put("m_rows.map", "type octile\nheight 3\nwidth 1\nmap\n.\n.\n"),
                       IMOABC_ERR_PARSE, 6, "map ends after 2 of 3 rows");
    expect_probe_error(put("m_extra.map", "type octile\nheight 1\nwidth 1\nmap\n.\n\n.\n"),
                       IMOABC_ERR_PARSE, 7, "text after the last");
    expect_probe_error(put("m_noh.map", "type octile\nwidth 1\nmap\n.\n"), IMOABC_ERR_PARSE, 3,
                       "'map' before the height line");
    expect_probe_error(put("m_badh.map", "type octile\nheight -1\n"), IMOABC_ERR_PARSE, 2,
                       "height must be a positive integer");
    expect_probe_error(put("m_bigh.map", "type octile\nheight 99999999999999999999\n"),
                       IMOABC_ERR_CAPACITY, 2, "beyond this build's");
    expect_probe_error(put("m_zeroh.map", "type octile\nheight 000\n"), IMOABC_ERR_PARSE, 2,
                       "height must be a positive integer");
    expect_probe_error(put("m_duph.map", "type octile\nheight 1\nheight 1\n"), IMOABC_ERR_PARSE,
                       3, "duplicate 'height'");
    expect_probe_error(put("m_hdr.map", "type octile\nheight 1\nwidth 1\nsize 3\n"),
                       IMOABC_ERR_PARSE, 4, "expected 'height H'");
    expect_probe_error(put("m_eof.map", "type octile\nheight 1\n"), IMOABC_ERR_PARSE, 2,
                       "ends inside the header");
    expect_probe_error(put("m_caps.map", "type octile\nheight 1\nwidth 9000\nmap\n"),
                       IMOABC_ERR_CAPACITY, 3, "this build allows");
}

static void test_scen(void **state)
{
    imoabc_point_t s, g;
    imoabc_map_error_t err;
    (void)state;

    /* Entry 0: start (1, 0), goal (4, 3) on a 4-row map: file y counts
     * from the top, so grid rows 3 and 0; cell centres. */
    assert_int_equal(imoabc_scen_read(DATA "small.scen", 0, 5, 4, 1.0, &s, &g, &err), IMOABC_OK);
    near(s.x, 1.5, 0.0);
    near(s.y, 3.5, 0.0);
    near(g.x, 4.5, 0.0);
    near(g.y, 0.5, 0.0);
    /* Entry 1 (after a blank line), at 2 units a cell: start (0, 1) ->
     * (0.5, 2.5) * 2; goal (2, 2) -> (2.5, 1.5) * 2. */
    assert_int_equal(imoabc_scen_read(DATA "small.scen", 1, 5, 4, 2.0, &s, &g, &err), IMOABC_OK);
    near(s.x, 1.0, 0.0);
    near(s.y, 5.0, 0.0);
    near(g.x, 5.0, 0.0);
    near(g.y, 3.0, 0.0);
    /* Blank-separated fields work as well. */
    assert_int_equal(imoabc_scen_read(put("sp.scen", "version 1.0\n3 x.map 5 4 0 0 1 1 1.41\n"),
                                      0, 5, 4, 1.0, &s, &g, &err),
                     IMOABC_OK);
    near(s.y, 3.5, 0.0);
    near(g.x, 1.5, 0.0);
    /* Blanks or a tab after the last field are no field. */
    assert_int_equal(imoabc_scen_read(put("trail.scen", "version 1\n3\tx y.map\t5\t4\t0\t0\t"
                                                        "1\t1\t1.41   \n"),
                                      0, 5, 4, 1.0, &s, &g, &err),
                     IMOABC_OK);
    near(g.x, 1.5, 0.0);
    assert_int_equal(imoabc_scen_read(put("trailtab.scen", "version 1\n3\tx.map\t5\t4\t0\t0\t"
                                                           "1\t2\t1.41\t\n"),
                                      0, 5, 4, 1.0, &s, &g, &err),
                     IMOABC_OK);
    near(g.y, 1.5, 0.0);
    assert_int_equal(imoabc_scen_read(put("trailsp.scen",
                                          "version 1\n3 x.map 5 4 0 0 1 1 1.41 \t\n"),
                                      0, 5, 4, 1.0, &s, &g, &err),
                     IMOABC_OK);

    expect_error_of(imoabc_scen_read(DATA "small.scen", 2, 5, 4, 1.0, &s, &g, &err), &err,
                    IMOABC_ERR_INVAL, 0, "no scenario 2: the file has 2", "small.scen");
    expect_error_of(imoabc_scen_read(DATA "small.scen", 0, 5, 5, 1.0, &s, &g, &err), &err,
                    IMOABC_ERR_INVAL, 2, "for a map of 5 x 4 cells, not 5 x 5", "small.scen");
    /* A map of another width too: it once passed, and the start or goal
     * then lay outside the map or in the wrong cell. */
    expect_error_of(imoabc_scen_read(DATA "small.scen", 0, 6, 4, 1.0, &s, &g, &err), &err,
                    IMOABC_ERR_INVAL, 2, "for a map of 5 x 4 cells, not 6 x 4", "small.scen");
    expect_error_of(imoabc_scen_read(DATA "small.scen", -1, 5, 4, 1.0, &s, &g, &err), &err,
                    IMOABC_ERR_INVAL, 0, "index must be >= 0", NULL);
    expect_error_of(imoabc_scen_read(DATA "small.scen", 0, 5, 4, 0.0, &s, &g, &err), &err,
                    IMOABC_ERR_INVAL, 0, "resolution", NULL);
    assert_int_equal(imoabc_scen_read(DATA "small.scen", 0, 5, 4, 1.0, NULL, &g, &err),
                     IMOABC_ERR_INVAL);
    expect_error_of(imoabc_scen_read(put("v.scen", "version 2\n"), 0, 5, 4, 1.0, &s, &g, &err),
                    &err, IMOABC_ERR_PARSE, 1, "version 1", "v.scen");
    expect_error_of(imoabc_scen_read(put("f.scen", "version 1\n0\tm.map\t5\t4\t1\t0\t4\t3\n"), 0,
                                     5, 4, 1.0, &s, &g, &err),
                    &err, IMOABC_ERR_PARSE, 2, "has 8 fields, expected 9", "f.scen");
    expect_error_of(imoabc_scen_read(put("n.scen", "version 1\n0\tm.map\t5\t4\t1\t-1\t4\t3\t2\n"),
                                     0, 5, 4, 1.0, &s, &g, &err),
                    &err, IMOABC_ERR_PARSE, 2, "field 6 ('-1')", "n.scen");
    expect_error_of(imoabc_scen_read(put("o.scen", "version 1\n0\tm.map\t5\t4\t5\t0\t4\t3\t2\n"),
                                     0, 5, 4, 1.0, &s, &g, &err),
                    &err, IMOABC_ERR_PARSE, 2, "outside the scenario's 5 x 4 map", "o.scen");
    expect_error_of(imoabc_scen_read(put("l.scen", "version 1\n0\tm.map\t5\t4\t1\t0\t4\t3\tfar\n"),
                                     0, 5, 4, 1.0, &s, &g, &err),
                    &err, IMOABC_ERR_PARSE, 2, "optimal length", "l.scen");
    expect_error_of(imoabc_scen_read(scratch("none.scen"), 0, 5, 4, 1.0, &s, &g, &err), &err,
                    IMOABC_ERR_IO, 0, "cannot open", "none.scen");
}

/* The example in docs/map-format.md parses and means what the text says. */
static void test_docs_example(void **state)
{
    loaded_t m;
    FILE *fp;
    char text[16384];
    size_t n;
    char *start, *end;
    (void)state;

    fp = fopen("docs/map-format.md", "rb");
    assert_non_null(fp);
    n = fread(text, 1, sizeof text - 1, fp);
    (void)fclose(fp);
    text[n] = '\0';
    start = strstr(text, "```\nimoabc-map 1\n");
    assert_non_null(start);
    start += 4;
    end = strstr(start, "```");
    assert_non_null(end);
    *end = '\0';
    load_ok(put("docs_example.map", start), &m);
    assert_int_equal(m.info.width, 50);
    assert_int_equal(m.info.height, 50);
    assert_string_equal(m.info.name, "Map1");
    near(m.info.nadir.length, 1038.43, 0.0);
    /* The wall x 100..140, y 150..350 is cells 10..13 x 15..34. */
    assert_true(blk(&m, 10, 15) && blk(&m, 13, 34));
    assert_false(blk(&m, 9, 15) || blk(&m, 14, 15) || blk(&m, 10, 35));
    unload(&m);
}

/* Damaged files: every mutant either loads or fails with a clear error;
 * none may crash (run under ASan/UBSan and valgrind). Fixed seed. */
static void test_mutants(void **state)
{
    static const char *const sources[] = {DATA "basic.map", DATA "small.map",
                                          DATA "ros_basic.yaml", DATA "ros_p2.pgm",
                                          DATA "ros_16.pgm", DATA "small.scen"};
    static const char *const names[] = {"mut.map", "mut_ai.map", "mut.yaml",
                                        "mut_p2.pgm", "mut_16.pgm", "mut.scen"};
    uint32_t seed = 12345u;
    int32_t s, k;
    (void)state;

    for (s = 0; s < 6; s++) {
        unsigned char orig[1024], buf[1024];
        size_t n;
        FILE *fp = fopen(sources[s], "rb");
        assert_non_null(fp);
        n = fread(orig, 1, sizeof orig, fp);
        (void)fclose(fp);
        assert_true(n > 8);
        for (k = 0; k < 150; k++) {
            loaded_t m;
            imoabc_map_error_t err;
            imoabc_point_t a, b;
            imoabc_status_t st;
            size_t len = n, j, edits;
            const char *path;
            memcpy(buf, orig, n);
            seed = seed * 1664525u + 1013904223u;
            edits = 1 + (seed >> 28) % 3;
            for (j = 0; j < edits; j++) {
                size_t at;
                seed = seed * 1664525u + 1013904223u;
                at = (seed >> 8) % len;
                switch ((seed >> 4) % 4) {
                case 0: buf[at] = (unsigned char)(seed >> 20); break; /* any byte */
                case 1: buf[at] = (unsigned char)"0.-9 \n#e"[(seed >> 20) % 9]; break;
                case 2: len = at + 1; break;                            /* cut */
                default: memmove(buf + at, buf + at + 1, len - at - 1); len--; break;
                }
                if (len < 2) {
                    len = 2;
                }
            }
            if (s == 3 || s == 4) {
                /* Image mutants are read through an intact YAML. */
                (void)put_bytes(names[s], buf, len);
                path = put_yaml("mut_img.yaml", names[s], "negate: 0\nmode: scale\n");
            } else {
                path = put_bytes(names[s], buf, len);
            }
            if (s == 5) {
                st = imoabc_scen_read(path, 1, 5, 4, 1.0, &a, &b, &err);
            } else {
                st = load_map(path, &m, &err);
                free(m.buf);
            }
            assert_true(st == IMOABC_OK || st == IMOABC_ERR_PARSE || st == IMOABC_ERR_IO ||
                        st == IMOABC_ERR_FORMAT || st == IMOABC_ERR_CAPACITY ||
                        st == IMOABC_ERR_INVAL);
            if (st != IMOABC_OK) {
                assert_true(strlen(err.reason) > 5);
            }
        }
    }
}

/* The readers never touch the heap: the caller owns all memory. */
static void test_no_heap(void **state)
{
    static const char *const paths[] = {DATA "basic.map", DATA "ros_basic.yaml",
                                        DATA "ros_16.yaml", DATA "ros_p2.yaml",
                                        DATA "small.map"};
    int32_t i;
    (void)state;

    for (i = 0; i < 5; i++) {
        imoabc_map_info_t info;
        imoabc_map_error_t err;
        imoabc_grid_t g;
        size_t len;
        void *buf;
        long before;

        memset(&info, 0, sizeof info);
        before = heapcount_calls;
        assert_int_equal(imoabc_map_probe(paths[i], &info, &err), IMOABC_OK);
        assert_int_equal(heapcount_calls, before);
        len = imoabc_grid_size(info.width, info.height);
        buf = malloc(len);
        assert_non_null(buf);
        assert_int_equal(imoabc_grid_init(&g, info.width, info.height, info.resolution,
                                          info.origin_x, info.origin_y, buf, len),
                         IMOABC_OK);
        before = heapcount_calls;
        assert_int_equal(imoabc_map_load(paths[i], &info, &g, &err), IMOABC_OK);
        assert_int_equal(heapcount_calls, before);
        free(buf);
    }
    {
        imoabc_point_t s, gl;
        imoabc_map_error_t err;
        long before = heapcount_calls;
        assert_int_equal(imoabc_scen_read(DATA "small.scen", 1, 5, 4, 1.0, &s, &gl, &err),
                         IMOABC_OK);
        assert_int_equal(imoabc_scen_read(DATA "small.scen", 9, 5, 4, 1.0, &s, &gl, &err),
                         IMOABC_ERR_INVAL);
        assert_int_equal(heapcount_calls, before);
    }
    /* The wrappers do count: this file's own call is seen. */
    {
        long before = heapcount_calls;
        void *volatile p = malloc(16); /* volatile: keep the pair */
        free(p);
        assert_int_equal(heapcount_calls, before + 1);
    }
}

static int make_scratch(void **state)
{
    (void)state;
    if (mkdir(g_scratch, 0755) != 0 && errno != EEXIST) {
        return -1;
    }
    return 0;
}

int main(int argc, char **argv)
{
    const char *slash = argc > 0 ? strrchr(argv[0], '/') : NULL;
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_native_basic),
        cmocka_unit_test(test_native_defaults_and_radius),
        cmocka_unit_test(test_native_polygon_and_clip),
        cmocka_unit_test(test_native_errors),
        cmocka_unit_test(test_detect_errors),
        cmocka_unit_test(test_error_format),
        cmocka_unit_test(test_load_errors),
        cmocka_unit_test(test_ros_trinary),
        cmocka_unit_test(test_image_path),
        cmocka_unit_test(test_ros_scale_16bit),
        cmocka_unit_test(test_ros_plain_pgm),
        cmocka_unit_test(test_ros_negate_raw),
        cmocka_unit_test(test_ros_inclusive_thresholds),
        cmocka_unit_test(test_byte_order_mark),
        cmocka_unit_test(test_ros_errors),
        cmocka_unit_test(test_ros_real_map),
        cmocka_unit_test(test_not_regular_files),
        cmocka_unit_test(test_movingai_map),
        cmocka_unit_test(test_movingai_errors),
        cmocka_unit_test(test_scen),
        cmocka_unit_test(test_docs_example),
        cmocka_unit_test(test_mutants),
        cmocka_unit_test(test_no_heap),
    };

    if (slash != NULL) {
        (void)snprintf(g_scratch, sizeof g_scratch, "%.*s/mapio_scratch",
                       (int)(slash - argv[0]), argv[0]);
    } else {
        (void)snprintf(g_scratch, sizeof g_scratch, "mapio_scratch");
    }
    heapcount_enabled = 1; /* every heap call counts: tests compare before and after */
    return cmocka_run_group_tests(tests, make_scratch, NULL);
}
