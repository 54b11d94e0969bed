/* test_plan_cli.c - imoabc-plan as a user runs it: every exit code, the CSV
 * files it writes, checked against the map by the independent checker. */
/* mknod: XSI */
#define _XOPEN_SOURCE 700
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>

#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <signal.h>
#include <dirent.h>
#include <time.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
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

static int run_to(const char *const *args, const char *err_path)
{
    return run_program(args, NULL, err_path, 0);
}

static int run(const char *const *args)
{
    return run_to(args, NULL);
}

#define RUN(...)                                                   \
    do {                                                           \
        const char *a_[] = {IMOABC_PLAN_BIN, __VA_ARGS__, NULL};   \
        rc = run(a_);                                              \
    } while (0)

/* RUN with stderr kept in the file err. */
#define RUN_ERR(err, ...)                                          \
    do {                                                           \
        const char *a_[] = {IMOABC_PLAN_BIN, __VA_ARGS__, NULL};   \
        rc = run_to(a_, err);                                      \
    } while (0)

static void test_exit_codes(void **state)
{
    char bad[512], walled[512], out[512], err[512], text[1024];
    int rc;
    (void)state;
    snprintf(err, sizeof err, "%s/cli-exit.err", IMOABC_TEST_WORK);
    snprintf(bad, sizeof bad, "%s/cli-bad.map", IMOABC_TEST_WORK);
    snprintf(walled, sizeof walled, "%s/cli-walled.map", IMOABC_TEST_WORK);
    snprintf(out, sizeof out, "%s/no-such-dir/front.csv", IMOABC_TEST_WORK);
    write_text(bad, "imoabc-map 1\nsize 100 100\nresolution 10\nrect 1 2 3\n");
    write_text(walled, "imoabc-map 1\nsize 100 100\nresolution 10\nstart 15 15\ngoal 85 85\n"
                       "rect 50 0 60 100\n");

    RUN("--help");
    assert_int_equal(rc, 0);
    RUN("--map", "maps/map1.map", "--bogus");
    assert_int_equal(rc, 2);
    RUN("--map", "maps/map1.map", "--pop", "3");
    assert_int_equal(rc, 2);
    /* A second --map would silently win; an empty one is no file name; an
     * index without its scenario file would be ignored. */
    RUN_ERR(err, "--map", "maps/map1.map", "--map", "maps/map2.map");
    assert_int_equal(rc, 2);
    read_text(err, text, sizeof text);
    assert_non_null(strstr(text, "--map given twice"));
    RUN("--map", "");
    assert_int_equal(rc, 2);
    RUN_ERR(err, "--map", "maps/map1.map", "--scen-index", "3");
    assert_int_equal(rc, 2);
    read_text(err, text, sizeof text);
    assert_non_null(strstr(text, "--scen-index needs --scen"));
    RUN("--map", "maps/map1.map", "--start", "20,250", "--goal", "20,250");
    assert_int_equal(rc, 2);
    RUN("--pop", "10");
    assert_int_equal(rc, 2);
    RUN("--map", "maps/map1.map", "--start", "0x14,250"); /* decimal only, as in map files */
    assert_int_equal(rc, 2);
    /* An option the chosen algorithm does not read is refused, not ignored. */
    RUN_ERR(err, "--map", "maps/map1.map", "--algo", "nsga2", "--paper");
    assert_int_equal(rc, 2);
    read_text(err, text, sizeof text);
    assert_non_null(strstr(text, "--paper is an option of IMO-ABC, not of --algo nsga2"));
    RUN("--map", "maps/map1.map", "--algo", "mopso", "--k-range", "0.2,0.3");
    assert_int_equal(rc, 2);
    RUN("--map", "maps/map1.map", "--algo", "boa", "--nh");
    assert_int_equal(rc, 2);
    RUN_ERR(err, "--map", "maps/map1.map", "--algo", "boa", "--seed", "3");
    assert_int_equal(rc, 2);
    read_text(err, text, sizeof text);
    assert_non_null(strstr(text, "--seed: boa has none"));
    /* Output options that cannot be served are usage errors, found before
     * planning: nothing is written. */
    {
        char front[512];
        snprintf(front, sizeof front, "%s/cli-never-front.csv", IMOABC_TEST_WORK);
        (void)remove(front);
        RUN("--map", "maps/map1.map", "--png", "");
        assert_int_equal(rc, 2);
        RUN("--map", "maps/map1.map", "--algo", "boa", "--hv-csv", "x.csv", "--front-csv", front);
        assert_int_equal(rc, 2);
        assert_true(access(front, F_OK) != 0);
    }
    RUN("--map", "maps/no-such-map.map");
    assert_int_equal(rc, 3);
    RUN("--map", bad);
    assert_int_equal(rc, 4);
    RUN("--map", "maps/map1.map", "--start", "600,10");
    assert_int_equal(rc, 5);
    /* The message gives the map's bounds: this ROS map is 4 x 3 pixels of
     * 0.25 m with its origin at (10, -5), so [10, 11] x [-5, -4.25]. */
    RUN_ERR(err, "--map", "tests/data/mapio/ros_16.yaml", "--start", "10.2,-4.8", "--goal",
            "13.8,-1.2");
    assert_int_equal(rc, 5);
    read_text(err, text, sizeof text);
    assert_non_null(
        strstr(text, "goal (13.8, -1.2) is outside the map [10, 11] x [-5, -4.25]\n"));
    RUN("--map", "maps/map1.map", "--goal", "250,250");
    assert_int_equal(rc, 6);
    RUN_ERR(err, "--map", walled);
    assert_int_equal(rc, 7);
    /* The wall x 50-60 spans the map: the reason says the two are apart. */
    read_text(err, text, sizeof text);
    assert_non_null(strstr(text, "no collision-free path from (15, 15) to (85, 85): no free "
                                 "region holds both\n"));
    RUN("--map", "maps/map1.map", "--robot-radius", "1e9");
    assert_int_equal(rc, 8);
    RUN("--map", "maps/map1.map", "--iters", "2", "--pop", "10", "--front-csv", out);
    assert_int_equal(rc, 9);
}

/* A start or goal that is blocked only by --robot-radius is reported as
 * that, not as "inside an obstacle": the user must move the point or shrink
 * the radius, not look for an obstacle that is not there. Wall x in
 * [50, 60]: (62, 50) is 2 units from it, (55, 50) inside it. */
static void test_blocked_messages(void **state)
{
    char walled[512], err[512], text[1024];
    int rc;
    (void)state;
    snprintf(walled, sizeof walled, "%s/cli-wall.map", IMOABC_TEST_WORK);
    snprintf(err, sizeof err, "%s/cli-wall.err", IMOABC_TEST_WORK);
    write_text(walled, "imoabc-map 1\nsize 100 100\nresolution 10\nstart 15 15\ngoal 85 85\n"
                       "rect 50 0 60 60\n");

    RUN_ERR(err, "--map", walled, "--goal", "62,50", "--robot-radius", "5");
    assert_int_equal(rc, 6);
    read_text(err, text, sizeof text);
    assert_non_null(strstr(text, "goal (62, 50) is nearer an obstacle than --robot-radius 5\n"));
    RUN_ERR(err, "--map", walled, "--start", "55,50", "--robot-radius", "5");
    assert_int_equal(rc, 6);
    read_text(err, text, sizeof text);
    assert_non_null(strstr(text, "start (55, 50) is inside an obstacle\n"));
    /* Every algorithm names the point at fault the same way. */
    RUN_ERR(err, "--map", walled, "--start", "55,50", "--algo", "boa");
    assert_int_equal(rc, 6);
    read_text(err, text, sizeof text);
    assert_non_null(strstr(text, "start (55, 50) is inside an obstacle\n"));
    RUN_ERR(err, "--map", walled, "--start", "55,50", "--algo", "mopso");
    assert_int_equal(rc, 6);
    read_text(err, text, sizeof text);
    assert_non_null(strstr(text, "start (55, 50) is inside an obstacle\n"));
    /* A deadline before BOA*'s first solution is no path found (7), not
     * an empty success. */
    RUN_ERR(err, "--map", "maps/map4.map", "--algo", "boa", "--deadline-ms", "0.001");
    assert_int_equal(rc, 7);
    read_text(err, text, sizeof text);
    assert_non_null(strstr(text, "BOA* found no collision-free path from (430, 80) to (125, 340) "
                                 "before the deadline\n"));
    /* An image this map cannot have is a usage error, before planning. */
    {
        char thin[512];
        snprintf(thin, sizeof thin, "%s/cli-thin.map", IMOABC_TEST_WORK);
        write_text(thin, "imoabc-map 1\nsize 1 4096\nresolution 1\nstart 0.5 1\n"
                         "goal 0.5 4095\n");
        RUN_ERR(err, "--map", thin, "--png", "build/tests/cli-thin.png", "--png-width", "5000");
        assert_int_equal(rc, 2);
        read_text(err, text, sizeof text);
        assert_non_null(strstr(text, "--png-width 5000: image would be 8400 px tall (max 8192)"));
    }
    /* Coordinates far from zero (a UTM origin) keep their digits. */
    {
        char utm[512];
        snprintf(utm, sizeof utm, "%s/cli-utm.map", IMOABC_TEST_WORK);
        write_text(utm, "imoabc-map 1\nsize 100 100\nresolution 10\norigin 500000 4649776\n"
                        "start 500015.5 4649790.25\ngoal 500085 4649860\n");
        RUN_ERR(err, "--map", utm, "--goal", "500150.5,4649800.25");
        assert_int_equal(rc, 5);
        read_text(err, text, sizeof text);
        assert_non_null(strstr(text, "goal (500150.5, 4649800.25) is outside the map [500000, "
                                     "500100] x [4649776, 4649876]\n"));
    }
    /* 3 units from the map's top edge: a wall for a robot of radius 5. */
    RUN_ERR(err, "--map", walled, "--goal", "85,97", "--robot-radius", "5");
    assert_int_equal(rc, 6);
    read_text(err, text, sizeof text);
    assert_non_null(strstr(text, "goal (85, 97) is nearer the map's edge than --robot-radius 5\n"));
    /* Without the radius the same goal is free, and the plan succeeds. */
    RUN_ERR(err, "--map", walled, "--goal", "62,50", "--iters", "2", "--pop", "10");
    assert_int_equal(rc, 0);
}

/* The CSV files agree with each other and with the map: every path is
 * collision-free by the independent checker, its length and safety are what
 * the front says, and exactly one row is the knee. */
static void test_outputs(void **state)
{
    char front[512], paths[512], line[256];
    imoabc_map_info_t info;
    imoabc_map_error_t err;
    imoabc_grid_t g;
    void *mem;
    size_t n;
    FILE *f;
    int rc, rows = 0, knees = 0, i;
    static imoabc_path_t p[IMOABC_MAX_ARCHIVE];
    double len[IMOABC_MAX_ARCHIVE], saf[IMOABC_MAX_ARCHIVE];
    (void)state;
    snprintf(front, sizeof front, "%s/cli-front.csv", IMOABC_TEST_WORK);
    snprintf(paths, sizeof paths, "%s/cli-paths.csv", IMOABC_TEST_WORK);
    RUN("--map", "maps/map4.map", "--iters", "20", "--seed", "3", "--front-csv", front,
        "--paths-csv", paths, "--quiet");
    assert_int_equal(rc, 0);

    assert_int_equal(imoabc_map_probe("maps/map4.map", &info, &err), IMOABC_OK);
    n = imoabc_grid_size(info.width, info.height);
    mem = malloc(n);
    assert_non_null(mem);
    assert_int_equal(imoabc_grid_init(&g, info.width, info.height, info.resolution, info.origin_x,
                                      info.origin_y, mem, n),
                     IMOABC_OK);
    assert_int_equal(imoabc_map_load("maps/map4.map", &info, &g, &err), IMOABC_OK);

    f = fopen(front, "r");
    assert_non_null(f);
    assert_non_null(fgets(line, sizeof line, f));
    assert_string_equal(line, "path,length,safety,knee\n");
    while (fgets(line, sizeof line, f) != NULL) {
        int idx, knee;
        assert_int_equal(sscanf(line, "%d,%lf,%lf,%d", &idx, &len[rows], &saf[rows], &knee), 4);
        assert_int_equal(idx, rows);
        knees += knee;
        p[rows].count = 0;
        ++rows;
    }
    fclose(f);
    assert_true(rows >= 1);
    assert_int_equal(knees, 1);

    f = fopen(paths, "r");
    assert_non_null(f);
    assert_non_null(fgets(line, sizeof line, f));
    assert_string_equal(line, "path,point,x,y\n");
    while (fgets(line, sizeof line, f) != NULL) {
        int idx, pt;
        double x, y;
        assert_int_equal(sscanf(line, "%d,%d,%lf,%lf", &idx, &pt, &x, &y), 4);
        assert_true(idx >= 0 && idx < rows);
        assert_int_equal(pt, p[idx].count);
        p[idx].pt[pt].x = x;
        p[idx].pt[pt].y = y;
        p[idx].count++;
    }
    fclose(f);
    for (i = 0; i < rows; ++i) {
        imoabc_path_t q = p[i];
        assert_true(p[i].pt[0].x == info.start.x && p[i].pt[0].y == info.start.y);
        assert_true(p[i].pt[p[i].count - 1].x == info.goal.x);
        assert_true(checker_path_free(&g, &p[i]));
        assert_int_equal(imoabc_path_evaluate(&g, &q), IMOABC_OK);
        assert_true(q.obj.length == len[i] && q.obj.safety == saf[i]); /* %.17g round trip */
    }
    free(mem);
}

/* A MovingAI scenario's cells count from the map's lower-left corner:
 * on tests/data/mapio/basic.map (origin (100, 200), 2 units a cell, 3 rows)
 * cell (0, 0), the top-left, has its centre at (101, 205), and cell (0, 2)
 * at (101, 201). The paths start and end there. */
static void test_scen_origin(void **state)
{
    char scen[512], paths[512], line[256];
    double first[2] = {0, 0}, last[2] = {0, 0};
    FILE *f;
    int rc, n = 0;
    (void)state;
    snprintf(scen, sizeof scen, "%s/cli-basic.scen", IMOABC_TEST_WORK);
    snprintf(paths, sizeof paths, "%s/cli-basic-paths.csv", IMOABC_TEST_WORK);
    write_text(scen, "version 1\n0\tbasic.map\t5\t3\t0\t0\t0\t2\t4\n");
    RUN("--map", "tests/data/mapio/basic.map", "--scen", scen, "--iters", "5", "--paths-csv",
        paths, "--quiet");
    assert_int_equal(rc, 0);
    f = fopen(paths, "r");
    assert_non_null(f);
    assert_non_null(fgets(line, sizeof line, f)); /* header */
    while (fgets(line, sizeof line, f) != NULL) {
        int path, point;
        double x, y;
        assert_int_equal(sscanf(line, "%d,%d,%lf,%lf", &path, &point, &x, &y), 4);
        if (path == 0) {
            if (point == 0) {
                first[0] = x;
                first[1] = y;
            }
            last[0] = x;
            last[1] = y;
            ++n;
        }
    }
    fclose(f);
    assert_true(n >= 2);
    assert_true(first[0] == 101.0 && first[1] == 205.0);
    assert_true(last[0] == 101.0 && last[1] == 201.0);
}

/* Outputs are all or none: no output may name an input or another output
 * (refused before planning, the input untouched), and a write that fails
 * leaves no half-written file and none of the run's other outputs. */
static void test_outputs_all_or_none(void **state)
{
    const char *map = IMOABC_TEST_WORK "/cli-victim.map";
    const char *kept = IMOABC_TEST_WORK "/cli-kept.csv";
    const char *big = IMOABC_TEST_WORK "/cli-big.csv";
    const char *text = "imoabc-map 1\nsize 500 500\nresolution 10\nstart 20 250\n"
                       "goal 480 250\nrect 200 100 300 400\n";
    char now[512];
    int rc;
    (void)state;

    write_text(map, text);
    RUN("--map", map, "--paths-csv", map, "--quiet");
    assert_int_equal(rc, 2);
    read_text(map, now, sizeof now);
    assert_string_equal(now, text);
    (void)unlink(kept);
    RUN("--map", map, "--front-csv", kept, "--paths-csv", IMOABC_TEST_WORK "/./cli-kept.csv",
        "--quiet");
    assert_int_equal(rc, 2);
    assert_int_equal(access(kept, F_OK), -1);
    RUN("--map", map, "--front-csv", kept, "--paths-csv", IMOABC_TEST_WORK "/no-such-dir/p.csv",
        "--quiet");
    assert_int_equal(rc, 9);
    assert_int_equal(access(kept, F_OK), -1);
    {
        /* The front fits in 4 KiB, the paths do not. */
        const char *a[] = {IMOABC_PLAN_BIN, "--map", map, "--front-csv", kept, "--paths-csv",
                           big, "--quiet", NULL};
        assert_int_equal(run_program(a, NULL, NULL, 4096), 9);
    }
    assert_int_equal(access(kept, F_OK), -1);
    assert_int_equal(access(big, F_OK), -1);
    /* "None" keeps what was there: a file of an earlier run survives a
     * failed one untouched (it used to be removed), and no temporary is
     * left beside it; a run that succeeds replaces it. */
    write_text(kept, "OLD\n");
    RUN("--map", map, "--front-csv", kept, "--png", IMOABC_TEST_WORK "/no-such-dir/x.png",
        "--quiet");
    assert_int_equal(rc, 9);
    read_text(kept, now, sizeof now);
    assert_string_equal(now, "OLD\n");
    {
        DIR *dir = opendir(IMOABC_TEST_WORK);
        struct dirent *e;
        assert_non_null(dir);
        while ((e = readdir(dir)) != NULL) {
            if (strstr(e->d_name, "cli-kept.csv.") != NULL) {
                fail_msg("temporary %s left behind", e->d_name);
            }
        }
        closedir(dir);
    }
    RUN("--map", map, "--front-csv", kept, "--quiet");
    assert_int_equal(rc, 0);
    read_text(kept, now, sizeof now);
    assert_true(strncmp(now, "path,length,safety,knee\n", 24) == 0);
    assert_int_equal(unlink(kept), 0);
}

/* Outputs are checked, every one, before any is written: a directory, a
 * FIFO, a device or a symbolic link to one of them is never replaced by a
 * rename, and a run that names one keeps every other output as it was. A
 * symbolic link to a regular file is written through: the link stays, the
 * file it names gets the new content. */
static void test_outputs_checked_first(void **state)
{
    const char *map = IMOABC_TEST_WORK "/cli-spec.map";
    const char *kept = IMOABC_TEST_WORK "/cli-spec-kept.csv";
    const char *dir = IMOABC_TEST_WORK "/cli-spec-dir";
    const char *fifo = IMOABC_TEST_WORK "/cli-spec-fifo";
    const char *dev = IMOABC_TEST_WORK "/cli-spec-null";
    const char *target = IMOABC_TEST_WORK "/cli-spec-target.csv";
    const char *link = IMOABC_TEST_WORK "/cli-spec-link.csv";
    const char *to_fifo = IMOABC_TEST_WORK "/cli-spec-link-fifo.csv";
    const char *dangling = IMOABC_TEST_WORK "/cli-spec-dangling.csv";
    const char *err = IMOABC_TEST_WORK "/cli-spec.err";
    char now[1024];
    struct stat st;
    int rc;
    (void)state;

    write_text(map, "imoabc-map 1\nsize 500 500\nresolution 10\nstart 20 250\n"
                    "goal 480 250\nrect 200 100 300 400\n");
    write_text(kept, "OLD\n");
    (void)rmdir(dir);
    assert_int_equal(mkdir(dir, 0755), 0);
    RUN_ERR(err, "--map", map, "--iters", "3", "--front-csv", kept, "--paths-csv", dir,
            "--quiet");
    assert_int_equal(rc, 9);
    read_text(kept, now, sizeof now);
    assert_string_equal(now, "OLD\n");
    read_text(err, now, sizeof now);
    assert_non_null(strstr(now, "is a directory"));
    assert_int_equal(rmdir(dir), 0);

    (void)unlink(fifo);
    assert_int_equal(mkfifo(fifo, 0644), 0);
    RUN_ERR(err, "--map", map, "--iters", "3", "--front-csv", kept, "--hv-csv", fifo, "--quiet");
    assert_int_equal(rc, 9);
    assert_int_equal(lstat(fifo, &st), 0);
    assert_true(S_ISFIFO(st.st_mode));
    read_text(kept, now, sizeof now);
    assert_string_equal(now, "OLD\n");
    read_text(err, now, sizeof now);
    assert_non_null(strstr(now, "FIFO"));

    /* A symbolic link to the FIFO is refused too; a link to nothing has no
     * file to write through. */
    (void)unlink(to_fifo);
    assert_int_equal(symlink("cli-spec-fifo", to_fifo), 0);
    RUN("--map", map, "--iters", "3", "--front-csv", to_fifo, "--quiet");
    assert_int_equal(rc, 9);
    assert_int_equal(lstat(to_fifo, &st), 0);
    assert_true(S_ISLNK(st.st_mode));
    assert_int_equal(lstat(fifo, &st), 0);
    assert_true(S_ISFIFO(st.st_mode));
    (void)unlink(dangling);
    assert_int_equal(symlink("cli-spec-no-such-file.csv", dangling), 0);
    RUN("--map", map, "--iters", "3", "--front-csv", dangling, "--quiet");
    assert_int_equal(rc, 9);
    assert_int_equal(lstat(dangling, &st), 0);
    assert_true(S_ISLNK(st.st_mode));

    /* A character device made here (the numbers of /dev/null, so nothing
     * can come of a write), when this process may make one. */
    (void)unlink(dev);
    if (mknod(dev, S_IFCHR | 0600, makedev(1, 3)) == 0) {
        RUN("--map", map, "--iters", "3", "--front-csv", kept, "--png", dev, "--quiet");
        assert_int_equal(rc, 9);
        assert_int_equal(lstat(dev, &st), 0);
        assert_true(S_ISCHR(st.st_mode));
        read_text(kept, now, sizeof now);
        assert_string_equal(now, "OLD\n");
        assert_int_equal(unlink(dev), 0);
    }

    write_text(target, "OLD\n");
    (void)unlink(link);
    assert_int_equal(symlink("cli-spec-target.csv", link), 0);
    RUN("--map", map, "--iters", "3", "--front-csv", link, "--quiet");
    assert_int_equal(rc, 0);
    assert_int_equal(lstat(link, &st), 0);
    assert_true(S_ISLNK(st.st_mode));
    read_text(target, now, sizeof now);
    assert_true(strncmp(now, "path,length,safety,knee\n", 24) == 0);

    /* A file this user may not write is not replaced (root may). */
    if (geteuid() != 0) {
        write_text(kept, "OLD\n");
        assert_int_equal(chmod(kept, 0444), 0);
        RUN("--map", map, "--iters", "3", "--front-csv", kept, "--quiet");
        assert_int_equal(rc, 9);
        read_text(kept, now, sizeof now);
        assert_string_equal(now, "OLD\n");
    }
    assert_int_equal(unlink(link), 0);
    assert_int_equal(unlink(target), 0);
    assert_int_equal(unlink(to_fifo), 0);
    assert_int_equal(unlink(dangling), 0);
    assert_int_equal(unlink(fifo), 0);
    assert_int_equal(unlink(kept), 0);
    assert_int_equal(unlink(map), 0);
    assert_int_equal(unlink(err), 0);
}

/* A map that is no regular file is refused at once with a message that
 * says what it is (a FIFO used to block the program, a directory gave
 * "read error", a link to /dev/zero streamed zeros); the alarm turns a
 * blocked run into a failed test. All in a folder made here and removed. */
static void test_map_not_regular(void **state)
{
    char dir[64], fifo[96], sub[96], zero[96], err[96], text[512];
    int rc;
    (void)state;

    (void)snprintf(dir, sizeof dir, "/tmp/imoabc-plan-XXXXXX");
    assert_non_null(mkdtemp(dir));
    (void)snprintf(fifo, sizeof fifo, "%s/fifo.map", dir);
    (void)snprintf(sub, sizeof sub, "%s/dir.map", dir);
    (void)snprintf(zero, sizeof zero, "%s/zero.map", dir);
    (void)snprintf(err, sizeof err, "%s/plan.err", dir);
    assert_int_equal(mkfifo(fifo, 0644), 0);
    assert_int_equal(mkdir(sub, 0755), 0);
    assert_int_equal(symlink("/dev/zero", zero), 0);
    (void)alarm(20);
    RUN_ERR(err, "--map", fifo);
    assert_int_equal(rc, 3);
    read_text(err, text, sizeof text);
    assert_non_null(strstr(text, "a FIFO (named pipe), not a regular file"));
    RUN_ERR(err, "--map", sub);
    assert_int_equal(rc, 3);
    read_text(err, text, sizeof text);
    assert_non_null(strstr(text, "a directory, not a regular file"));
    RUN_ERR(err, "--map", zero);
    assert_int_equal(rc, 3);
    read_text(err, text, sizeof text);
    assert_non_null(strstr(text, "a character device, not a regular file"));
    /* Whatever its name: a folder without the .map ending is a folder too,
     * not a map of an unknown format. */
    RUN_ERR(err, "--map", dir);
    assert_int_equal(rc, 3);
    read_text(err, text, sizeof text);
    assert_non_null(strstr(text, "a directory, not a regular file"));
    (void)alarm(0);
    assert_int_equal(unlink(fifo), 0);
    assert_int_equal(rmdir(sub), 0);
    assert_int_equal(unlink(zero), 0);
    assert_int_equal(unlink(err), 0);
    assert_int_equal(rmdir(dir), 0);
}

/* Runs the program as a user who is not root (as nobody, 65534, when this
 * test runs as root, which writes into any folder), stderr to err_path;
 * its exit code. */
static int run_unprivileged(const char *const *args, const char *err_path)
{
    pid_t pid = fork();
    int status = 0;

    if (pid == 0) {
        int fd = open("/dev/null", O_WRONLY);
        int efd = open(err_path, O_WRONLY | O_CREAT | O_TRUNC, 0666);
        if (fd < 0 || efd < 0 || dup2(fd, 1) < 0 || dup2(efd, 2) < 0) {
            _exit(126);
        }
        if (geteuid() == 0 && (setgid(65534) != 0 || setuid(65534) != 0)) {
            _exit(126);
        }
        execv(IMOABC_PLAN_BIN, (char *const *)args);
        _exit(127);
    }
    assert_true(pid > 0);
    assert_int_equal(waitpid(pid, &status, 0), pid);
    assert_true(WIFEXITED(status));
    return WEXITSTATUS(status);
}

/* How many entries a folder holds besides . and .. */
static int entries(const char *dir)
{
    DIR *d = opendir(dir);
    struct dirent *e;
    int n = 0;
    assert_non_null(d);
    while ((e = readdir(d)) != NULL) {
        n += strcmp(e->d_name, ".") != 0 && strcmp(e->d_name, "..") != 0;
    }
    (void)closedir(d);
    return n;
}

/* An output in a folder the user may not write: the run is refused before
 * anything is replaced, though the file itself may be written (its
 * temporary cannot be made beside it), the other output in a writable
 * folder keeps its old content, and no temporary is left anywhere. A new
 * file in that folder is refused the same way. All in a folder made here. */
static void test_outputs_read_only_dir(void **state)
{
    char dir[64], w[96], ro[96], paths[128], front[128], fresh[128], err[128], now[512];
    int rc;
    (void)state;

    (void)snprintf(dir, sizeof dir, "/tmp/imoabc-plan-XXXXXX");
    assert_non_null(mkdtemp(dir));
    assert_int_equal(chmod(dir, 0755), 0);
    (void)snprintf(w, sizeof w, "%s/w", dir);
    (void)snprintf(ro, sizeof ro, "%s/ro", dir);
    (void)snprintf(paths, sizeof paths, "%s/paths.csv", w);
    (void)snprintf(front, sizeof front, "%s/front.csv", ro);
    (void)snprintf(fresh, sizeof fresh, "%s/new.csv", ro);
    (void)snprintf(err, sizeof err, "%s/plan.err", dir);
    assert_int_equal(mkdir(w, 0777), 0);
    assert_int_equal(chmod(w, 0777), 0);
    assert_int_equal(mkdir(ro, 0755), 0);
    write_text(paths, "OLD\n");
    write_text(front, "OLD\n");
    assert_int_equal(chmod(paths, 0666), 0);
    assert_int_equal(chmod(front, 0666), 0);
    assert_int_equal(chmod(ro, 0555), 0);
    {
        const char *a[] = {IMOABC_PLAN_BIN, "--map", "maps/map1.map", "--iters", "3",
                           "--paths-csv", paths, "--front-csv", front, "--quiet", NULL};
        rc = run_unprivileged(a, err);
    }
    assert_int_equal(rc, 9);
    read_text(err, now, sizeof now);
    assert_non_null(strstr(now, front));
    assert_non_null(strstr(now, "Permission denied"));
    read_text(paths, now, sizeof now);
    assert_string_equal(now, "OLD\n");
    read_text(front, now, sizeof now);
    assert_string_equal(now, "OLD\n");
    assert_int_equal(entries(w), 1);
    assert_int_equal(entries(ro), 1);
    {
        const char *a[] = {IMOABC_PLAN_BIN, "--map", "maps/map1.map", "--iters", "3",
                           "--paths-csv", paths, "--front-csv", fresh, "--quiet", NULL};
        rc = run_unprivileged(a, err);
    }
    assert_int_equal(rc, 9);
    read_text(paths, now, sizeof now);
    assert_string_equal(now, "OLD\n");
    assert_int_equal(entries(w), 1);
    assert_int_equal(entries(ro), 1);

    assert_int_equal(chmod(ro, 0755), 0);
    assert_int_equal(unlink(front), 0);
    assert_int_equal(rmdir(ro), 0);
    assert_int_equal(unlink(paths), 0);
    assert_int_equal(rmdir(w), 0);
    assert_int_equal(unlink(err), 0);
    assert_int_equal(rmdir(dir), 0);
}

/* A serpentine MovingAI map of 40 x 200 cells: walls every fourth row,
 * their gaps on alternate sides, so a path turns at least four times a wall,
 * 200 times in all, beyond the 128 points a path may have. BOA*'s search
 * succeeds; the message must say the path is what does not fit. */
static void test_boa_path_too_long(void **state)
{
    const char *map = IMOABC_TEST_WORK "/cli-serp.map";
    const char *scen = IMOABC_TEST_WORK "/cli-serp.map.scen";
    const char *err = IMOABC_TEST_WORK "/cli-serp.err";
    char text[512];
    FILE *f = fopen(map, "w");
    int32_t y, x, rc;
    (void)state;

    assert_non_null(f);
    fprintf(f, "type octile\nheight 200\nwidth 40\nmap\n");
    for (y = 0; y < 200; y++) {
        for (x = 0; x < 40; x++) {
            int wall = y % 4 == 3, left_gap = (y / 4) % 2 == 1;
            int gap = left_gap ? (x == 1 || x == 2) : (x == 37 || x == 38);
            fputc(wall && !gap ? '@' : '.', f);
        }
        fputc('\n', f);
    }
    assert_int_equal(fclose(f), 0);
    write_text(scen, "version 1\n0\tcli-serp.map\t40\t200\t1\t0\t1\t199\t0\n");
    RUN_ERR(err, "--map", map, "--scen", scen, "--algo", "boa", "--quiet");
    assert_int_equal(rc, 8);
    read_text(err, text, sizeof text);
    assert_non_null(strstr(text, "more turns than this build's 128 path points"));
    assert_int_equal(unlink(map), 0);
    assert_int_equal(unlink(scen), 0);
    assert_int_equal(unlink(err), 0);
}

/* A ROS map is two files: an output naming the image its YAML names (here
 * through another spelling of its folder) would destroy the map too. */
static void test_outputs_spare_ros_image(void **state)
{
    const char *yaml = IMOABC_TEST_WORK "/cli-ros.yaml";
    const char *pgm = IMOABC_TEST_WORK "/cli-ros.pgm";
    const char *image = "P2\n3 2\n255\n254 254 254\n254 0 254\n";
    char now[512];
    int rc;
    (void)state;

    write_text(yaml, "image: cli-ros.pgm\nresolution: 1.0\norigin: [0.0, 0.0, 0.0]\n"
                     "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n");
    write_text(pgm, image);
    RUN("--map", yaml, "--start", "0.5,1.5", "--goal", "2.5,1.5", "--png",
        IMOABC_TEST_WORK "/../tests/cli-ros.pgm", "--quiet");
    assert_int_equal(rc, 2);
    RUN("--map", yaml, "--start", "0.5,1.5", "--goal", "2.5,1.5", "--front-csv", pgm, "--quiet");
    assert_int_equal(rc, 2);
    read_text(pgm, now, sizeof now);
    assert_string_equal(now, image);
    RUN("--map", yaml, "--start", "0.5,1.5", "--goal", "2.5,1.5", "--quiet");
    assert_int_equal(rc, 0);
    assert_int_equal(unlink(yaml), 0);
    assert_int_equal(unlink(pgm), 0);
}

/* --max-evals ends an iterative run at the evaluation budget, long before
 * its --iters; BOA* (no iterative search) refuses it. */
static void test_max_evals(void **state)
{
    static const char *const algo[3] = {"imoabc", "nsga2", "mopso"};
    char hv[512], err[512], text[1024], line[256];
    int rc, a;
    (void)state;
    snprintf(hv, sizeof hv, "%s/cli-max-evals-hv.csv", IMOABC_TEST_WORK);
    snprintf(err, sizeof err, "%s/cli-max-evals.err", IMOABC_TEST_WORK);
    for (a = 0; a < 3; ++a) {
        int rows = 0;
        FILE *f;
        RUN("--map", "maps/map4.map", "--algo", algo[a], "--iters", "1000", "--max-evals",
            "3000", "--hv-csv", hv, "--quiet");
        assert_int_equal(rc, 0);
        f = fopen(hv, "r");
        assert_non_null(f);
        while (fgets(line, sizeof line, f) != NULL) {
            ++rows;
        }
        fclose(f);
        /* A header, the initial Hv and one row an iteration: 3000
         * evaluations are at most 30 iterations of 100 or more each. */
        assert_true(rows >= 3 && rows <= 32);
    }
    RUN_ERR(err, "--map", "maps/map4.map", "--algo", "boa", "--max-evals", "100");
    assert_int_equal(rc, 2);
    read_text(err, text, sizeof text);
    assert_non_null(strstr(text, "--max-evals"));
    RUN("--map", "maps/map4.map", "--max-evals", "-1");
    assert_int_equal(rc, 2);
}

/* The front CSV (path,length,safety,knee) of file into len/saf; count. */
static int read_front(const char *file, double *len, double *saf, int cap)
{
    char line[256];
    int n = 0;
    FILE *f = fopen(file, "r");

    assert_non_null(f);
    assert_non_null(fgets(line, sizeof line, f)); /* header */
    while (n < cap && fgets(line, sizeof line, f) != NULL) {
        int path, knee;
        assert_int_equal(sscanf(line, "%d,%lf,%lf,%d", &path, &len[n], &saf[n], &knee), 4);
        ++n;
    }
    fclose(f);
    return n;
}

/* Some member of (len, saf)[0..n) is at least as good as (l, s) in both. */
static int covered(const double *len, const double *saf, int n, double l, double s)
{
    int i;

    for (i = 0; i < n; ++i) {
        if (len[i] <= l + 1e-9 * l && saf[i] <= s + 1e-9 * (s > 1.0 ? s : 1.0)) {
            return 1;
        }
    }
    return 0;
}

/* --grid-seeds K starts IMO-ABC from K members of BOA*'s front spread from
 * its shortest to its safest, so the front of the seeded run covers those
 * two: checked against the grid front of a separate --algo boa run. Then
 * each bad use. */
static void test_grid_seeds(void **state)
{
    static double bl[4096], bs[4096], sl[256], ss[256];
    char boa[512], seeded[512], err[512], text[1024];
    int rc, nb, ns, i, shortest = 0, safest = 0;
    (void)state;
    snprintf(boa, sizeof boa, "%s/cli-seeds-boa.csv", IMOABC_TEST_WORK);
    snprintf(seeded, sizeof seeded, "%s/cli-seeds-abc.csv", IMOABC_TEST_WORK);
    snprintf(err, sizeof err, "%s/cli-seeds.err", IMOABC_TEST_WORK);

    RUN("--map", "maps/map2.map", "--algo", "boa", "--front-csv", boa, "--quiet");
    assert_int_equal(rc, 0);
    nb = read_front(boa, bl, bs, 4096);
    assert_true(nb >= 2);
    for (i = 1; i < nb; ++i) {
        shortest = bl[i] < bl[shortest] ? i : shortest;
        safest = bs[i] < bs[safest] ? i : safest;
    }
    RUN("--map", "maps/map2.map", "--grid-seeds", "10", "--iters", "5", "--front-csv", seeded,
        "--quiet");
    assert_int_equal(rc, 0);
    ns = read_front(seeded, sl, ss, 256);
    assert_true(ns >= 1);
    assert_true(covered(sl, ss, ns, bl[shortest], bs[shortest]));
    assert_true(covered(sl, ss, ns, bl[safest], bs[safest]));

    RUN_ERR(err, "--map", "maps/map2.map", "--algo", "nsga2", "--grid-seeds", "5");
    assert_int_equal(rc, 2);
    read_text(err, text, sizeof text);
    assert_non_null(strstr(text, "--grid-seeds"));
    RUN_ERR(err, "--map", "maps/map2.map", "--paper", "--grid-seeds", "5");
    assert_int_equal(rc, 2);
    read_text(err, text, sizeof text);
    assert_non_null(strstr(text, "--paper"));
    RUN("--map", "maps/map2.map", "--grid-seeds", "-1");
    assert_int_equal(rc, 2);
    RUN("--map", "maps/map2.map", "--grid-seeds", "100000");
    assert_int_equal(rc, 2);
}

/* OSMesa is loaded only to draw (src/render/gl.h): with the library
 * missing, a plan without --png works as ever; one with --png is refused
 * before planning, as an output that cannot be written (exit 9), with a
 * message naming the library, no summary and none of its outputs. */
static void test_png_without_osmesa(void **state)
{
    char front[512], png[512], err[512], missing[512], text[2048];
    struct stat st;
    int rc;
    (void)state;
    snprintf(front, sizeof front, "%s/cli-no-osmesa-front.csv", IMOABC_TEST_WORK);
    snprintf(png, sizeof png, "%s/cli-no-osmesa.png", IMOABC_TEST_WORK);
    snprintf(err, sizeof err, "%s/cli-no-osmesa.err", IMOABC_TEST_WORK);
    snprintf(missing, sizeof missing, "%s/no-such-libOSMesa.so.8", IMOABC_TEST_WORK);
    (void)remove(front);
    (void)remove(png);
    assert_int_equal(setenv("IMOABC_OSMESA_LIBRARY", missing, 1), 0);

    RUN("--map", "maps/map1.map", "--iters", "2", "--front-csv", front, "--quiet");
    assert_int_equal(rc, 0);
    read_text(front, text, sizeof text);
    assert_int_equal(strncmp(text, "path,length,safety,knee\n", 24), 0);
    assert_int_equal(remove(front), 0);

    {
        const char *a_[] = {IMOABC_PLAN_BIN, "--map", "maps/map1.map", "--iters", "2",
                            "--front-csv", front, "--png", png, NULL};
        char out[512];
        snprintf(out, sizeof out, "%s/cli-no-osmesa.out", IMOABC_TEST_WORK);
        rc = run_program(a_, out, err, 0);
        read_text(out, text, sizeof text);
        assert_string_equal(text, ""); /* refused before planning: no summary */
    }
    assert_int_equal(rc, 9);
    read_text(err, text, sizeof text);
    assert_non_null(strstr(text, "OSMesa"));
    assert_non_null(strstr(text, "no-such-libOSMesa.so.8"));
    assert_int_equal(stat(front, &st), -1);
    assert_int_equal(stat(png, &st), -1);

    assert_int_equal(unsetenv("IMOABC_OSMESA_LIBRARY"), 0);
}

/* A name that cannot be written is refused before the plan is made: no
 * summary on stdout (the work was not done), exit 9, no file left. */
static void test_outputs_refused_before_planning(void **state)
{
    const char *dir = IMOABC_TEST_WORK "/cli-early";
    const char *png = IMOABC_TEST_WORK "/cli-early/d.png";
    const char *out = IMOABC_TEST_WORK "/cli-early.out";
    char text[256];
    (void)state;

    (void)rmdir(png);
    (void)rmdir(dir);
    assert_int_equal(mkdir(dir, 0755), 0);
    assert_int_equal(mkdir(png, 0755), 0);
    {
        const char *a_[] = {IMOABC_PLAN_BIN, "--map", "maps/map1.map", "--iters", "3000",
                            "--png", png, NULL};
        assert_int_equal(run_program(a_, out, NULL, 0), 9);
    }
    read_text(out, text, sizeof text);
    assert_string_equal(text, ""); /* no summary: it never planned */
    assert_int_equal(entries(png), 0);
    assert_int_equal(rmdir(png), 0);
    assert_int_equal(entries(dir), 0);
    assert_int_equal(rmdir(dir), 0);
}

/* A run ended by SIGTERM (or SIGINT, SIGHUP) while its outputs are being
 * written leaves nothing: the temporaries go, the signal still ends it. A
 * PNG of the widest size takes long enough to catch the temporaries. */
static void test_outputs_signal_leaves_nothing(void **state)
{
    const char *dir = IMOABC_TEST_WORK "/cli-signal";
    const char *png = IMOABC_TEST_WORK "/cli-signal/a.png";
    const char *csv = IMOABC_TEST_WORK "/cli-signal/f.csv";
    pid_t pid;
    int status = 0, waited, seen = 0;
    (void)state;

    (void)unlink(png);
    (void)unlink(csv);
    (void)rmdir(dir);
    assert_int_equal(mkdir(dir, 0755), 0);
    pid = fork();
    if (pid == 0) {
        int nul = open("/dev/null", O_WRONLY);
        if (nul >= 0) {
            dup2(nul, 1);
            dup2(nul, 2);
        }
        signal(SIGTERM, SIG_DFL);
        execl(IMOABC_PLAN_BIN, IMOABC_PLAN_BIN, "--map", "maps/map1.map", "--iters", "5",
              "--png", png, "--png-width", "8192", "--front-csv", csv, "--quiet",
              (char *)NULL);
        _exit(127);
    }
    assert_true(pid > 0);
    /* Up to 60 s for the temporaries to appear (a busy machine). */
    for (waited = 0; waited < 6000 && !seen; ++waited) {
        DIR *d = opendir(dir);
        struct dirent *e;
        assert_non_null(d);
        while ((e = readdir(d)) != NULL) {
            seen |= strstr(e->d_name, ".part") != NULL;
        }
        (void)closedir(d);
        if (!seen) {
            assert_int_equal(waitpid(pid, &status, WNOHANG), 0); /* still running */
            struct timespec ten_ms = {0, 10000000L};
            (void)nanosleep(&ten_ms, NULL);
        }
    }
    assert_true(seen);
    assert_int_equal(kill(pid, SIGTERM), 0);
    assert_int_equal(waitpid(pid, &status, 0), pid);
    if (WIFEXITED(status)) {
        /* It finished between the look and the signal: all written. */
        assert_int_equal(WEXITSTATUS(status), 0);
        assert_int_equal(entries(dir), 2);
        assert_int_equal(unlink(png), 0);
        assert_int_equal(unlink(csv), 0);
    } else {
        assert_true(WIFSIGNALED(status));
        assert_int_equal(WTERMSIG(status), SIGTERM);
        assert_int_equal(entries(dir), 0); /* no temporary, no output */
    }
    assert_int_equal(rmdir(dir), 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_exit_codes),
        cmocka_unit_test(test_blocked_messages),
        cmocka_unit_test(test_scen_origin),
        cmocka_unit_test(test_outputs),
        cmocka_unit_test(test_outputs_all_or_none),
        cmocka_unit_test(test_outputs_checked_first),
        cmocka_unit_test(test_map_not_regular),
        cmocka_unit_test(test_outputs_read_only_dir),
        cmocka_unit_test(test_outputs_spare_ros_image),
        cmocka_unit_test(test_boa_path_too_long),
        cmocka_unit_test(test_max_evals),
        cmocka_unit_test(test_grid_seeds),
        cmocka_unit_test(test_png_without_osmesa),
        cmocka_unit_test(test_outputs_refused_before_planning),
        cmocka_unit_test(test_outputs_signal_leaves_nothing),
    };
    struct stat st;
    if (stat(IMOABC_PLAN_BIN, &st) != 0) {
        fprintf(stderr, "test_plan_cli: %s not built\n", IMOABC_PLAN_BIN);
        return 1;
    }
    return cmocka_run_group_tests_name("plan_cli", tests, NULL, NULL);
}
