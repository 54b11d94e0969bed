/* test_plan_curves.c - imoabc-plan --min-turn-radius R as a user runs it:
 * a straight one-segment path, a U-turn, a tight passage where blends
 * shrink or are dropped, R larger than the passage, R = 0 the same bytes as
 * no option, and the bundled maps. Every curve written is checked here,
 * independently of the library:
 *   - the circumradius of every three consecutive samples is at least
 *     R (1 - 1e-9), except where the middle one is a kept corner;
 *     |curvature| <= 1 / R; no chord on a turn longer than R / 2;
 *   - every sample gap is free by the dense-sampling checker
 *     (tests/support/checker.c) on the grid the program planned on;
 *   - each curve runs from the start to the goal, its front length is the
 *     sum of its sample gaps, s rises, and the front is non-dominated with
 *     one knee. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>

#include <fcntl.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include "imoabc/imoabc.h"
#include "imoabc/mapio.h"
#include "support/checker.h"
#include "support/runprog.h"
#include "support/textfile.h"

#ifndef IMOABC_PLAN_BIN
#define IMOABC_PLAN_BIN "build/bin/imoabc-plan"
#endif
#ifndef IMOABC_TEST_WORK
#define IMOABC_TEST_WORK "build/tests"
#endif
#define W IMOABC_TEST_WORK "/"
#define PI 3.14159265358979323846
#define CURVE_TOL 1e-9
#define MAX_FRONT IMOABC_MAX_ARCHIVE

/* Run the program with args, stdout to out_path (or /dev/null). */
static int run_out(const char *const *args, const char *out_path)
{
    return run_program(args, out_path, NULL, 0);
}

#define RUN_OUT(out, ...)                                          \
    do {                                                           \
        const char *a_[] = {IMOABC_PLAN_BIN, __VA_ARGS__, NULL};   \
        rc = run_out(a_, out);                                     \
    } while (0)

/* ---- the grid the program planned on ---------------------------------- */

typedef struct {
    imoabc_map_info_t info;
    imoabc_grid_t grid;
    void *mem;
} world_t;

static void load(world_t *w, const char *map, double robot_radius)
{
    imoabc_map_error_t err;
    size_t n;

    assert_int_equal(imoabc_map_probe(map, &w->info, &err), IMOABC_OK);
    n = imoabc_grid_size(w->info.width, w->info.height);
    w->mem = malloc(n);
    assert_non_null(w->mem);
    assert_int_equal(imoabc_grid_init(&w->grid, w->info.width, w->info.height,
                                      w->info.resolution, w->info.origin_x, w->info.origin_y,
                                      w->mem, n),
                     IMOABC_OK);
    if (robot_radius > 0.0) {
        assert_int_equal(imoabc_grid_set_robot_radius(&w->grid, robot_radius), IMOABC_OK);
    }
    assert_int_equal(imoabc_map_load(map, &w->info, &w->grid, &err), IMOABC_OK);
}

/* ---- the files, read back ------------------------------------------- */

typedef struct {
    int path, kept;
    double x, y, heading, curvature, s;
} row_t;

typedef struct {
    row_t *row;
    int n, cap, paths;
    double len[MAX_FRONT], saf[MAX_FRONT];
    int front, knee;
} files_t;

static void read_files(const char *front, const char *paths, files_t *f)
{
    char line[512];
    FILE *fp = fopen(front, "r");
    int knees = 0;

    memset(f, 0, sizeof *f);
    assert_non_null(fp);
    assert_non_null(fgets(line, sizeof line, fp));
    assert_string_equal(line, "path,length,safety,knee\n");
    while (fgets(line, sizeof line, fp) != NULL) {
        int idx, knee;
        assert_true(f->front < MAX_FRONT);
        assert_int_equal(sscanf(line, "%d,%lf,%lf,%d", &idx, &f->len[f->front],
                                &f->saf[f->front], &knee),
                         4);
        assert_int_equal(idx, f->front);
        if (knee) {
            f->knee = idx;
            ++knees;
        }
        ++f->front;
    }
    fclose(fp);
    assert_int_equal(knees, 1);

    fp = fopen(paths, "r");
    assert_non_null(fp);
    assert_non_null(fgets(line, sizeof line, fp));
    assert_string_equal(line, "path,point,x,y,heading_rad,curvature,s,kept\n");
    while (fgets(line, sizeof line, fp) != NULL) {
        row_t r;
        int pt;
        assert_int_equal(sscanf(line, "%d,%d,%lf,%lf,%lf,%lf,%lf,%d", &r.path, &pt, &r.x, &r.y,
                                &r.heading, &r.curvature, &r.s, &r.kept),
                         8);
        if (f->n == f->cap) {
            f->cap = f->cap ? 2 * f->cap : 4096;
            f->row = realloc(f->row, sizeof *f->row * (size_t)f->cap);
            assert_non_null(f->row);
        }
        /* Paths in order, points in order within each. */
        if (f->n == 0 || r.path != f->row[f->n - 1].path) {
            assert_int_equal(r.path, f->paths);
            assert_int_equal(pt, 0);
            ++f->paths;
        } else {
            assert_true(pt > 0);
        }
        f->row[f->n++] = r;
    }
    fclose(fp);
    assert_int_equal(f->paths, f->front);
}

static double circumradius(const row_t *a, const row_t *b, const row_t *c)
{
    double ab = hypot(b->x - a->x, b->y - a->y), bc = hypot(c->x - b->x, c->y - b->y);
    double ca = hypot(a->x - c->x, a->y - c->y);
    double cross = (b->x - a->x) * (c->y - a->y) - (b->y - a->y) * (c->x - a->x);
    return cross == 0.0 ? HUGE_VAL : ab * bc * ca / (2.0 * fabs(cross));
}

typedef struct {
    int kept, turns; /* kept corners seen, samples on arcs */
    double turning;  /* total |heading change| of the shortest curve, rad */
} seen_t;

/* Every check of the header on the files of one run. */
static seen_t check_files(const world_t *w, const files_t *f, double R, imoabc_point_t start,
                          imoabc_point_t goal)
{
    seen_t seen = {0, 0, 0.0};
    int i = 0, p, j;

    for (p = 0; p < f->paths; ++p) {
        int first = i, last;
        double len = 0.0;
        while (i < f->n && f->row[i].path == p) {
            ++i;
        }
        last = i - 1;
        assert_true(last > first);
        assert_true(f->row[first].x == start.x && f->row[first].y == start.y);
        assert_true(f->row[last].x == goal.x && f->row[last].y == goal.y);
        for (j = first; j < last; ++j) {
            const row_t *a = &f->row[j], *b = &f->row[j + 1];
            imoabc_point_t pa = {a->x, a->y}, pb = {b->x, b->y};
            double gap = hypot(b->x - a->x, b->y - a->y);
            if (!checker_segment_free(&w->grid, pa, pb)) {
                fail_msg("path %d: gap %d (%.17g, %.17g)-(%.17g, %.17g) collides", p, j - first,
                         a->x, a->y, b->x, b->y);
            }
            assert_true(b->s >= a->s);
            assert_true(fabs(a->curvature) <= (1.0 + CURVE_TOL) / R);
            if (a->curvature != 0.0) {
                assert_true(gap <= 0.5 * R * (1.0 + CURVE_TOL));
                seen.turns++;
            }
            len += gap;
            if (p == 0) {
                double d = b->heading - a->heading;
                d = atan2(sin(d), cos(d));
                seen.turning += fabs(d);
            }
        }
        for (j = first + 1; j < last; ++j) {
            const row_t *b = &f->row[j];
            if (b->kept) {
                seen.kept++;
                continue;
            }
            if (circumradius(&f->row[j - 1], b, &f->row[j + 1]) < R * (1.0 - CURVE_TOL)) {
                fail_msg("path %d: samples %d-%d turn tighter than R %g (circumradius %.17g)", p,
                         j - 1 - first, j + 1 - first, R,
                         circumradius(&f->row[j - 1], b, &f->row[j + 1]));
            }
        }
        if (fabs(len - f->len[p]) > 1e-9 * len) {
            fail_msg("path %d: front length %.17g, samples %.17g", p, f->len[p], len);
        }
    }
    /* Sorted by length and non-dominated, by the definition. */
    for (p = 0; p < f->front; ++p) {
        if (p > 0) {
            assert_true(f->len[p] > f->len[p - 1]);
        }
        for (j = 0; j < f->front; ++j) {
            assert_false(j != p && f->len[j] <= f->len[p] && f->saf[j] <= f->saf[p] &&
                         (f->len[j] < f->len[p] || f->saf[j] < f->saf[p]));
        }
    }
    return seen;
}

/* The summary's counts: blends, shrunk, kept. */
static void summary_counts(const char *out, int *blends, int *shrunk, int *kept)
{
    char text[4096];
    const char *b, *k;

    read_text(out, text, sizeof text);
    b = strstr(text, "\nblends      ");
    k = strstr(text, "\nkept        ");
    assert_non_null(b);
    assert_non_null(k);
    assert_int_equal(sscanf(b, "\nblends      %d arcs (%d shrunk", blends, shrunk), 2);
    assert_int_equal(sscanf(k, "\nkept        %d corner", kept), 1);
}

/* Plan on map at R (text R_s) and check what was written; the summary's
 * counts in *c (blends, shrunk, kept). */
static seen_t plan_and_check(const char *map, const char *R_s, const char *robot_s,
                             const char *extra, int *c)
{
    world_t w;
    files_t f;
    seen_t seen;
    int rc;
    double R = atof(R_s);
    const char *front = W "curves-front.csv", *paths = W "curves-paths.csv";
    const char *out = W "curves-summary.txt";
    imoabc_point_t s, g;

    if (extra != NULL) {
        RUN_OUT(out, "--map", map, "--seed", "1", "--min-turn-radius", R_s, "--robot-radius",
                robot_s, "--front-csv", front, "--paths-csv", paths, "--png", extra);
    } else {
        RUN_OUT(out, "--map", map, "--seed", "1", "--min-turn-radius", R_s, "--robot-radius",
                robot_s, "--front-csv", front, "--paths-csv", paths);
    }
    assert_int_equal(rc, 0);
    load(&w, map, atof(robot_s));
    s = w.info.start;
    g = w.info.goal;
    read_files(front, paths, &f);
    seen = check_files(&w, &f, R, s, g);
    summary_counts(out, &c[0], &c[1], &c[2]);
    assert_int_equal(c[2], seen.kept);
    print_message("%s R %s robot %s: %d curves, %d blends (%d shrunk), %d kept corners\n", map,
                  R_s, robot_s, f.paths, c[0], c[1], c[2]);
    free(f.row);
    free(w.mem);
    return seen;
}

/* ---- the cases ------------------------------------------------------------ */

/* A free field: the one Pareto path is the straight segment, which stays
 * two samples, its length |ST| and its curvature 0. */
static void test_straight(void **state)
{
    const char *map = W "curves-free.map";
    int c[3];
    seen_t seen;
    files_t f;
    (void)state;

    write_text(map, "imoabc-map 1\nsize 100 100\nresolution 10\nstart 15 15\ngoal 85 85\n");
    seen = plan_and_check(map, "10", "0", NULL, c);
    read_files(W "curves-front.csv", W "curves-paths.csv", &f);
    assert_int_equal(f.paths, 1);
    assert_int_equal(f.n, 2);
    assert_true(f.row[0].curvature == 0.0 && f.row[0].kept == 0);
    assert_true(f.len[0] == hypot(70.0, 70.0));
    assert_int_equal(c[0], 0);
    assert_int_equal(c[2], 0);
    assert_true(seen.turning == 0.0);
    free(f.row);
}

/* A wall from the bottom edge to y = 150 between start and goal, both
 * below its top: every path climbs, turns about and comes down, a heading
 * change of about pi, in arcs of radius >= R. */
static void test_u_turn(void **state)
{
    const char *map = W "curves-u.map";
    int c[3];
    seen_t seen;
    (void)state;

    write_text(map, "imoabc-map 1\nsize 200 200\nresolution 10\nstart 50 20\ngoal 150 20\n"
                    "rect 90 0 110 150\n");
    seen = plan_and_check(map, "10", "0", W "curves-u.png", c);
    assert_true(c[0] > 0);
    assert_true(seen.turns > 0);
    assert_true(seen.turning > 0.8 * PI);
}

/* A wall 20 thick across the map with a slit one cell wide at y 100..110; the
 * goal above and beyond it, so every path bends where it leaves the slit,
 * next to the wall: the largest blends touch it and shrink, or the corner
 * is kept. With R = 1000, far more than the slit and the legs allow, every
 * corner is kept and the curves are the polylines: never through the wall. */
static void test_tight_passage(void **state)
{
    const char *map = W "curves-slit.map";
    int c[3];
    (void)state;

    write_text(map, "imoabc-map 1\nsize 300 200\nresolution 10\nstart 30 105\ngoal 270 180\n"
                    "rect 140 0 160 100\nrect 140 110 160 200\n");
    (void)plan_and_check(map, "10", "0", W "curves-slit.png", c);
    assert_true(c[1] + c[2] > 0);
    (void)plan_and_check(map, "1000", "0", W "curves-slit-huge.png", c);
    assert_int_equal(c[0], 0);
    assert_true(c[2] > 0);
}

/* R = 0 is the default: the same bytes as no option at all. */
static void test_zero_is_default(void **state)
{
    static const char *const files[] = {W "curves-z0-front.csv", W "curves-z0-paths.csv",
                                        W "curves-z0.png", W "curves-z1-front.csv",
                                        W "curves-z1-paths.csv", W "curves-z1.png"};
    int rc, k;
    (void)state;

    RUN_OUT(NULL, "--map", "maps/map4.map", "--seed", "2", "--front-csv", files[0],
            "--paths-csv", files[1], "--png", files[2]);
    assert_int_equal(rc, 0);
    RUN_OUT(NULL, "--map", "maps/map4.map", "--seed", "2", "--min-turn-radius", "0",
            "--front-csv", files[3], "--paths-csv", files[4], "--png", files[5]);
    assert_int_equal(rc, 0);
    for (k = 0; k < 3; ++k) {
        FILE *a = fopen(files[k], "rb"), *b = fopen(files[k + 3], "rb");
        int ca, cb;
        assert_non_null(a);
        assert_non_null(b);
        do {
            ca = fgetc(a);
            cb = fgetc(b);
            assert_int_equal(ca, cb);
        } while (ca != EOF);
        fclose(a);
        fclose(b);
    }
    /* The polyline header, not the curves'. */
    {
        char text[64];
        read_text(files[1], text, sizeof text);
        assert_true(strncmp(text, "path,point,x,y\n", 15) == 0);
    }
    /* A negative radius is a usage error. */
    RUN_OUT(NULL, "--map", "maps/map4.map", "--min-turn-radius", "-1");
    assert_int_equal(rc, 2);
}

/* The bundled maps, a point robot and one of radius 4.6, R = 10 and 25. */
static void test_bundled_maps(void **state)
{
    static const char *const maps[] = {"maps/map1.map", "maps/map2.map", "maps/map3.map",
                                       "maps/map4.map"};
    int m, c[3], blends = 0;
    (void)state;

    for (m = 0; m < 4; ++m) {
        (void)plan_and_check(maps[m], "10", "0", NULL, c);
        blends += c[0];
        (void)plan_and_check(maps[m], "25", "4.6", NULL, c);
        blends += c[0];
    }
    assert_true(blends > 0);
}

/* The ROS map (metres, 5 cm cells), from ../shared/maps as the other tests
 * find it, with the example task (its start is under 0.1 m from a wall, so
 * the robot is 0.05 m in radius). */
static void test_ros_map(void **state)
{
    const char *map = "../shared/maps/ros/smoothers_world.yaml";
    const char *front = W "curves-ros-front.csv", *paths = W "curves-ros-paths.csv";
    world_t w;
    files_t f;
    imoabc_point_t s = {2.5, 1.5}, g = {14.0, 12.0};
    int rc, r;
    static const char *const radii[] = {"0.15", "0.4"};
    (void)state;

    if (access(map, R_OK) != 0) {
        skip(); /* ../shared is absent */
    }
    load(&w, map, 0.05);
    for (r = 0; r < 2; ++r) {
        RUN_OUT(NULL, "--map", map, "--start", "2.5,1.5", "--goal", "14,12", "--seed", "1",
                "--robot-radius", "0.05", "--min-turn-radius", radii[r], "--front-csv", front,
                "--paths-csv", paths);
        assert_int_equal(rc, 0);
        read_files(front, paths, &f);
        (void)check_files(&w, &f, atof(radii[r]), s, g);
        print_message("ROS map R %s: %d curves, %d samples\n", radii[r], f.paths, f.n);
        free(f.row);
    }
    free(w.mem);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_straight),
        cmocka_unit_test(test_u_turn),
        cmocka_unit_test(test_tight_passage),
        cmocka_unit_test(test_zero_is_default),
        cmocka_unit_test(test_bundled_maps),
        cmocka_unit_test(test_ros_map),
    };
    struct stat st;
    if (stat(IMOABC_PLAN_BIN, &st) != 0) {
        fprintf(stderr, "test_plan_curves: %s not built\n", IMOABC_PLAN_BIN);
        return 1;
    }
    return cmocka_run_group_tests_name("plan_curves", tests, NULL, NULL);
}
