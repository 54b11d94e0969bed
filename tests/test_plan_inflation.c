/* test_plan_inflation.c - imoabc-plan --inflation-radius D as a user runs
 * it (issue 20, item 5; docs/model.md "Safety in map units"):
 *   - D of three cells is today's layers: the same front, byte for byte, on
 *     a native map and on the ROS map;
 *   - D = 0.5 m on the ROS map (5 cm cells) gives a front with a real
 *     choice, from the wall-hugging shortest path to paths that keep clear;
 *   - without the option a ROS map planned for a robot of radius R spreads
 *     the layers over 2 R, and a native map keeps its own;
 *   - a negative, NaN or too large D is refused with a message that says
 *     why, before anything is planned or written. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>

#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include "support/runprog.h"
#include "support/textfile.h"

#ifndef IMOABC_PLAN_BIN
#define IMOABC_PLAN_BIN "build/bin/imoabc-plan"
#endif
#ifndef IMOABC_TEST_WORK
#define IMOABC_TEST_WORK "build/tests"
#endif
#define W IMOABC_TEST_WORK "/"
#define ROS_MAP "../shared/maps/ros/smoothers_world.yaml"
#define OUT W "inflation.out"
#define ERR W "inflation.err"

/* Run the program with args, stdout to OUT and stderr to ERR. */
static int run_args(const char *const *args)
{
    return run_program(args, OUT, ERR, 0);
}

#define RUN(...)                                                 \
    do {                                                         \
        const char *a_[] = {IMOABC_PLAN_BIN, __VA_ARGS__, NULL}; \
        rc = run_args(a_);                                       \
    } while (0)

static char text_a[1 << 16], text_b[1 << 16];

/* The two files hold the same bytes. */
static void same_file(const char *a, const char *b)
{
    read_text(a, text_a, sizeof text_a);
    read_text(b, text_b, sizeof text_b);
    assert_true(strlen(text_a) > 20);
    assert_string_equal(text_a, text_b);
}

static int have_ros_map(void)
{
    return access(ROS_MAP, R_OK) == 0;
}

/* Three cells is the paper's layers: the same front as without the option. */
static void test_three_cells_is_today(void **state)
{
    int rc;
    (void)state;
    RUN("--map", "maps/map1.map", "--iters", "20", "--front-csv", W "inf-none.csv", "--quiet");
    assert_int_equal(rc, 0);
    RUN("--map", "maps/map1.map", "--iters", "20", "--inflation-radius", "30", "--front-csv",
        W "inf-30.csv", "--quiet");
    assert_int_equal(rc, 0);
    same_file(W "inf-none.csv", W "inf-30.csv");
    /* 25 units at 10 a cell is 3 layers too (part of a cell counts). */
    RUN("--map", "maps/map1.map", "--iters", "20", "--inflation-radius=25", "--front-csv",
        W "inf-25.csv", "--quiet");
    assert_int_equal(rc, 0);
    same_file(W "inf-none.csv", W "inf-25.csv");
    if (!have_ros_map()) {
        skip(); /* ../shared is absent */
    }
    RUN("--map", ROS_MAP, "--start", "2.5,1.5", "--goal", "14,12", "--iters", "20",
        "--front-csv", W "inf-ros-none.csv", "--quiet");
    assert_int_equal(rc, 0);
    RUN("--map", ROS_MAP, "--start", "2.5,1.5", "--goal", "14,12", "--iters", "20",
        "--inflation-radius", "0.15", "--front-csv", W "inf-ros-015.csv", "--quiet");
    assert_int_equal(rc, 0);
    same_file(W "inf-ros-none.csv", W "inf-ros-015.csv");
}

/* Read a front CSV (path,length,safety,knee): the number of rows, the
 * shortest and the safest member, the knee row. */
typedef struct {
    int n, knee;
    double len[512], saf[512];
} front_t;

static void read_front(const char *path, front_t *f)
{
    FILE *fp = fopen(path, "r");
    char line[256];
    int i, k;
    double l, s;

    assert_non_null(fp);
    assert_non_null(fgets(line, sizeof line, fp));
    assert_string_equal(line, "path,length,safety,knee\n");
    f->n = 0;
    f->knee = -1;
    while (fgets(line, sizeof line, fp) != NULL) {
        assert_int_equal(sscanf(line, "%d,%lf,%lf,%d", &i, &l, &s, &k), 4);
        assert_int_equal(i, f->n);
        assert_true(f->n < 512);
        f->len[f->n] = l;
        f->saf[f->n] = s;
        if (k) {
            f->knee = f->n;
        }
        f->n++;
    }
    assert_int_equal(fclose(fp), 0);
}

/* D = 0.5 m on 5 cm cells: a front that offers a choice. Today (0.15 m)
 * every member is within a centimetre of the shortest length; with the
 * layers over 0.5 m the members spread over more than a metre of length,
 * the safest paying at most a fifth of the shortest's cost, and the knee
 * sits between them. */
static void test_ros_trade_off(void **state)
{
    static front_t f;
    int rc, i, spread = 0;
    (void)state;
    if (!have_ros_map()) {
        skip();
    }
    RUN("--map", ROS_MAP, "--start", "2.5,1.5", "--goal", "14,12", "--inflation-radius", "0.5",
        "--front-csv", W "inf-ros-05.csv");
    assert_int_equal(rc, 0);
    read_text(OUT, text_a, sizeof text_a);
    assert_non_null(strstr(text_a, "safety      10 layers over 0.5 m (--inflation-radius)\n"));
    read_front(W "inf-ros-05.csv", &f);
    assert_true(f.n >= 10);
    assert_true(f.len[f.n - 1] - f.len[0] > 1.0);
    assert_true(f.saf[f.n - 1] < 0.2 * f.saf[0]);
    assert_true(f.knee > 0 && f.knee < f.n - 1);
    /* Members at least 5 cm longer than the shortest and 10 % safer:
     * not one path with its twins. */
    for (i = 1; i < f.n; ++i) {
        spread += f.len[i] > f.len[0] + 0.05 && f.saf[i] < 0.9 * f.saf[0];
    }
    assert_true(spread >= 5);
    for (i = 1; i < f.n; ++i) {
        assert_true(f.len[i] >= f.len[i - 1] && f.saf[i] < f.saf[i - 1]);
    }
}

/* Without the option: a ROS map for a robot of radius R spreads the layers
 * over 2 R when that is more than three cells; a native map, and a ROS map
 * for a smaller robot, say nothing and keep their layers. */
static void test_default_from_robot_radius(void **state)
{
    int rc;
    (void)state;
    RUN("--map", "maps/map1.map", "--iters", "5", "--robot-radius", "4.6");
    assert_int_equal(rc, 0);
    read_text(OUT, text_a, sizeof text_a);
    assert_null(strstr(text_a, "layers over"));
    if (!have_ros_map()) {
        skip();
    }
    /* The example task's start is under 0.1 m from a wall: a task in the
     * open for the robots of some size. */
    RUN("--map", ROS_MAP, "--start", "4,2", "--goal", "12,1.5", "--iters", "5",
        "--robot-radius", "0.2");
    assert_int_equal(rc, 0);
    read_text(OUT, text_a, sizeof text_a);
    assert_non_null(strstr(text_a, "safety      8 layers over 0.4 m (2 x --robot-radius)\n"));
    RUN("--map", ROS_MAP, "--start", "2.5,1.5", "--goal", "14,12", "--iters", "5",
        "--robot-radius", "0.05");
    assert_int_equal(rc, 0);
    read_text(OUT, text_a, sizeof text_a);
    assert_null(strstr(text_a, "layers over"));
    /* The option wins over the default; 0 means no layers at all. */
    RUN("--map", ROS_MAP, "--start", "4,2", "--goal", "12,1.5", "--iters", "5",
        "--robot-radius", "0.2", "--inflation-radius", "0");
    assert_int_equal(rc, 0);
    read_text(OUT, text_a, sizeof text_a);
    assert_non_null(strstr(text_a, "safety      0 layers over 0 m (--inflation-radius)\n"));
    RUN("--map", ROS_MAP, "--start", "4,2", "--goal", "12,1.5", "--iters", "5",
        "--robot-radius", "0.5");
    assert_int_equal(rc, 0);
    read_text(OUT, text_a, sizeof text_a);
    assert_non_null(strstr(text_a, "safety      20 layers over 1 m (2 x --robot-radius)\n"));
}

/* Bad values: told on stderr, exit 2 (usage) or 8 (capacity), no output. */
static void test_bad_values(void **state)
{
    int rc;
    (void)state;
    unlink(W "inf-bad.csv");
    RUN("--map", "maps/map1.map", "--inflation-radius", "-1", "--front-csv", W "inf-bad.csv");
    assert_int_equal(rc, 2);
    read_text(ERR, text_a, sizeof text_a);
    assert_non_null(strstr(text_a, "--inflation-radius"));
    RUN("--map", "maps/map1.map", "--inflation-radius", "nan", "--front-csv", W "inf-bad.csv");
    assert_int_equal(rc, 2);
    read_text(ERR, text_a, sizeof text_a);
    assert_non_null(strstr(text_a, "--inflation-radius"));
    RUN("--map", "maps/map1.map", "--inflation-radius", "1e10");
    assert_int_equal(rc, 2);
    RUN("--map", "maps/map1.map", "--inflation-radius", "0.5m");
    assert_int_equal(rc, 2);
    /* 650 units at 10 a cell: 65 layers, one more than a build allows. */
    RUN("--map", "maps/map1.map", "--inflation-radius", "650", "--front-csv", W "inf-bad.csv");
    assert_int_equal(rc, 8);
    read_text(ERR, text_a, sizeof text_a);
    assert_non_null(strstr(text_a, "imoabc-plan: --inflation-radius 650 is 65 cells at the "
                                   "map's resolution 10, beyond the 64 safety layers"));
    assert_int_equal(access(W "inf-bad.csv", F_OK), -1);
    RUN("--map", "maps/map1.map", "--iters", "5", "--inflation-radius", "640", "--quiet");
    assert_int_equal(rc, 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_three_cells_is_today),
        cmocka_unit_test(test_ros_trade_off),
        cmocka_unit_test(test_default_from_robot_radius),
        cmocka_unit_test(test_bad_values),
    };
    struct stat st;
    if (stat(IMOABC_PLAN_BIN, &st) != 0) {
        fprintf(stderr, "test_plan_inflation: %s not built\n", IMOABC_PLAN_BIN);
        return 1;
    }
    return cmocka_run_group_tests_name("plan_inflation", tests, NULL, NULL);
}
