/*
 * test_badinput.c - the catalogue of bad inputs (docs/reliability.md).
 *
 * Every case is an input a planner on a robot may be handed by another
 * program or a person, with the error it must get. The expectations come
 * from the headers and docs/map-format.md / docs/lcm.md, not from running
 * the code. Four groups:
 *   files     map files of every format and the render CSVs, through
 *             probe (and load when probe accepts) or the CSV readers;
 *   api       the core's entry points with bad geometry and configurations;
 *   messages  LCM payloads injected into the daemon: each must be answered
 *             by a planner_status_t EVENT_REJECTED with its CODE_*;
 *   limits    wheel commands beyond the robot's limits.
 * After the message group the daemon must still answer a valid request,
 * and the Pareto set it published before the bad messages must still be
 * collision-free on the map it keeps (nothing lost).
 * Scratch files go to the current directory (named after the process) and
 * are removed.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>

#include "imoabc/grid.h"
#include "imoabc/kinematics.h"
#include "imoabc/mapio.h"
#include "imoabc/path.h"
#include "imoabc/abc.h"
#include "imoabc/render.h"
#include "lcm/convert.h"
#include "lcm/lcmtest.h"
#include "lcm/plannerd.h"
#include "support/checker.h"

/* ------------------------------------------------------------ files */

typedef struct {
    const char *what;   /* the catalogue's words */
    const char *ext;    /* file name ending */
    const char *text;   /* contents (NUL-free text) */
    size_t len;         /* 0: strlen(text) */
    imoabc_status_t expect;
} file_case_t;

/* A valid 4 x 3 binary PGM, its header and a truncated copy. */
#define PGM_OK "P5\n4 3\n255\n\xfe\xfe\x00\xfe\xfe\xfe\xfe\xfe\xfe\x00\xfe\xfe"

static const file_case_t k_files[] = {
    {"empty native-named file", ".map", "", 0, IMOABC_ERR_FORMAT},
    {"truncated native file (no resolution)", ".map", "imoabc-map 1\nsize 10 10\n", 0,
     IMOABC_ERR_PARSE},
    {"truncated line inside a rectangle", ".map",
     "imoabc-map 1\nsize 10 10\nresolution 1\nrect 1 1 2", 0, IMOABC_ERR_PARSE},
    {"wrong magic (version 2)", ".map", "imoabc-map 2\nsize 10 10\nresolution 1\n", 0,
     IMOABC_ERR_FORMAT},
    {"unknown extension", ".txt", "imoabc-map 1\nsize 10 10\nresolution 1\n", 0,
     IMOABC_ERR_FORMAT},
    {"huge dimensions", ".map", "imoabc-map 1\nsize 1e9 1e9\nresolution 1\n", 0,
     IMOABC_ERR_CAPACITY},
    {"negative resolution", ".map", "imoabc-map 1\nsize 10 10\nresolution -1\n", 0,
     IMOABC_ERR_PARSE},
    {"NaN resolution", ".map", "imoabc-map 1\nsize 10 10\nresolution nan\n", 0,
     IMOABC_ERR_PARSE},
    {"resolution beyond what a grid takes", ".map",
     "imoabc-map 1\nsize 1e12 1e12\nresolution 1e10\n", 0, IMOABC_ERR_PARSE},
    {"ROS: resolution beyond what a grid takes", ".yaml",
     "image: @PGM@\nresolution: 4e88\norigin: [0, 0, 0]\nnegate: 0\n"
     "occupied_thresh: 0.65\nfree_thresh: 0.196\n",
     0, IMOABC_ERR_PARSE},
    {"non-convex polygon", ".map",
     "imoabc-map 1\nsize 10 10\nresolution 1\npoly 2 2 8 2 5 5 8 8 2 8\n", 0, IMOABC_ERR_PARSE},
    {"self-intersecting polygon (star)", ".map",
     "imoabc-map 1\nsize 10 10\nresolution 1\npoly 5 9 7 1 1 6 9 6 3 1\n", 0, IMOABC_ERR_PARSE},
    {"start outside the map", ".map",
     "imoabc-map 1\nsize 10 10\nresolution 1\nstart 11 5\ngoal 5 5\n", 0, IMOABC_ERR_PARSE},
    {"NUL byte in a line", ".map", "imoabc-map 1\nsize 10\0 10\nresolution 1\n", 36,
     IMOABC_ERR_PARSE},
    {"ROS: image missing", ".yaml",
     "image: no-such-image.pgm\nresolution: 0.05\norigin: [0, 0, 0]\nnegate: 0\n"
     "occupied_thresh: 0.65\nfree_thresh: 0.196\n",
     0, IMOABC_ERR_IO},
    {"ROS: negative resolution", ".yaml",
     "image: @PGM@\nresolution: -0.05\norigin: [0, 0, 0]\nnegate: 0\n"
     "occupied_thresh: 0.65\nfree_thresh: 0.196\n",
     0, IMOABC_ERR_PARSE},
    {"ROS: truncated PGM", ".yaml",
     "image: @PGMCUT@\nresolution: 0.05\norigin: [0, 0, 0]\nnegate: 0\n"
     "occupied_thresh: 0.65\nfree_thresh: 0.196\n",
     0, IMOABC_ERR_PARSE},
    {"ROS: thresholds out of order", ".yaml",
     "image: @PGM@\nresolution: 0.05\norigin: [0, 0, 0]\nnegate: 0\n"
     "occupied_thresh: 0.1\nfree_thresh: 0.9\n",
     0, IMOABC_ERR_PARSE},
    {"MovingAI: fewer rows than the height", ".map",
     "type octile\nheight 3\nwidth 4\nmap\n....\n....\n", 0, IMOABC_ERR_PARSE},
    {"MovingAI: type not octile", ".map", "type hex\nheight 1\nwidth 1\nmap\n.\n", 0,
     IMOABC_ERR_PARSE},
};

static char g_pgm[64], g_pgm_cut[64];

static void write_file(const char *path, const char *data, size_t n)
{
    FILE *f = fopen(path, "wb");
    assert_non_null(f);
    if (n > 0) assert_int_equal(fwrite(data, 1, n, f), n);
    assert_int_equal(fclose(f), 0);
}

/* Replace @PGM@ / @PGMCUT@ with the scratch image names. */
static void subst(const char *in, char *out, size_t cap)
{
    size_t o = 0;
    while (*in != '\0' && o + 64 < cap) {
        if (strncmp(in, "@PGM@", 5) == 0) {
            o += (size_t)snprintf(out + o, cap - o, "%s", g_pgm);
            in += 5;
        } else if (strncmp(in, "@PGMCUT@", 8) == 0) {
            o += (size_t)snprintf(out + o, cap - o, "%s", g_pgm_cut);
            in += 8;
        } else {
            out[o++] = *in++;
        }
    }
    out[o] = '\0';
}

static void test_files(void **state)
{
    size_t i;
    (void)state;
    snprintf(g_pgm, sizeof g_pgm, "badinput-%ld.pgm", (long)getpid());
    snprintf(g_pgm_cut, sizeof g_pgm_cut, "badinput-%ld-cut.pgm", (long)getpid());
    write_file(g_pgm, PGM_OK, sizeof PGM_OK - 1);
    write_file(g_pgm_cut, PGM_OK, sizeof PGM_OK - 5);
    for (i = 0; i < sizeof k_files / sizeof k_files[0]; i++) {
        const file_case_t *c = &k_files[i];
        char path[96], text[1024], msg[600];
        imoabc_map_info_t info;
        imoabc_map_error_t err;
        imoabc_status_t s;
        size_t n;
        snprintf(path, sizeof path, "badinput-%ld-%zu%s", (long)getpid(), i, c->ext);
        if (c->len > 0) {
            memcpy(text, c->text, c->len);
            n = c->len;
        } else {
            subst(c->text, text, sizeof text);
            n = strlen(text);
        }
        write_file(path, text, n);
        memset(&err, 0, sizeof err);
        memset(&info, 0, sizeof info); /* probe reads the options in info (mapio.h) */
        s = imoabc_map_probe(path, &info, &err);
        imoabc_map_error_format(&err, msg, (int32_t)sizeof msg);
        print_message("  %-42s -> %s (%s)\n", c->what, imoabc_status_str(s), msg);
        if (s != c->expect) fail_msg("%s: expected %s, got %s", c->what,
                                     imoabc_status_str(c->expect), imoabc_status_str(s));
        /* A clear error: it names a reason. */
        assert_true(strlen(err.reason) > 0);
        remove(path);
    }
    remove(g_pgm);
    remove(g_pgm_cut);
}

static void test_csv(void **state)
{
    static const struct {
        const char *what, *text;
        int which; /* 0 front, 1 paths */
        imoabc_status_t expect;
    } k[] = {
        {"CSV: empty front file", "", 0, IMOABC_ERR_PARSE},
        {"CSV: NaN length in a front", "path,length,safety,knee\n0,nan,1,0\n", 0,
         IMOABC_ERR_PARSE},
        {"CSV: paths with one point", "path,point,x,y\n0,0,1,1\n", 1, IMOABC_ERR_PARSE},
        {"CSV: more paths than the capacity",
         "path,point,x,y\n0,0,0,0\n0,1,1,1\n1,0,0,0\n1,1,1,1\n2,0,0,0\n2,1,1,1\n", 1,
         IMOABC_ERR_CAPACITY},
    };
    size_t i;
    (void)state;
    for (i = 0; i < sizeof k / sizeof k[0]; i++) {
        imoabc_objectives_t objs[2];
        imoabc_path_t paths[2];
        int32_t count, knee;
        char path[96], msg[IMOABC_ERROR_TEXT_MAX];
        imoabc_error_t err;
        imoabc_status_t s;
        snprintf(path, sizeof path, "badinput-%ld-%zu.csv", (long)getpid(), i);
        write_file(path, k[i].text, strlen(k[i].text));
        s = k[i].which == 0
                ? imoabc_render_read_front_csv(path, objs, 2, &count, &knee, &err)
                : imoabc_render_read_paths_csv(path, paths, 2, &count, &err);
        (void)imoabc_error_format(&err, msg, sizeof msg);
        print_message("  %-42s -> %s (%s)\n", k[i].what, imoabc_status_str(s), msg);
        if (s != k[i].expect) fail_msg("%s: expected %s, got %s", k[i].what,
                                       imoabc_status_str(k[i].expect), imoabc_status_str(s));
        assert_true(strlen(msg) > 0);
        remove(path);
    }
}

/* ------------------------------------------------------------ api */

/* 10 x 10 cells of 1 unit; a wall x in [4, 5] across the whole height
 * closes the right half off; a block at cell (1, 8). */
static void small_grid(imoabc_grid_t *g, void **buf, int walled)
{
    imoabc_inflation_t inf;
    size_t len = imoabc_grid_size(10, 10);
    *buf = malloc(len);
    assert_non_null(*buf);
    assert_int_equal(imoabc_grid_init(g, 10, 10, 1.0, 0.0, 0.0, *buf, len), IMOABC_OK);
    assert_int_equal(imoabc_grid_add_rect(g, 1, 8, 2, 9), IMOABC_OK);
    if (walled) assert_int_equal(imoabc_grid_add_rect(g, 4, 0, 5, 10), IMOABC_OK);
    imoabc_inflation_default(&inf);
    assert_int_equal(imoabc_grid_finalize(g, &inf), IMOABC_OK);
}

static void expect_status(const char *what, imoabc_status_t got, imoabc_status_t want)
{
    print_message("  %-42s -> %s\n", what, imoabc_status_str(got));
    if (got != want) fail_msg("%s: expected %s, got %s", what, imoabc_status_str(want),
                              imoabc_status_str(got));
}

static void test_api(void **state)
{
    imoabc_grid_t g, w;
    void *gb, *wb, *pbuf;
    imoabc_abc_config_t cfg;
    imoabc_abc_t *pl = malloc(sizeof *pl);
    imoabc_point_t in = {0.5, 0.5}, out = {10.5, 0.5}, blocked = {1.5, 8.5}, right = {8.5, 0.5};
    imoabc_point_t bow[4] = {{1, 1}, {3, 3}, {3, 1}, {1, 3}};
    imoabc_point_t concave[5] = {{1, 1}, {5, 1}, {3, 3}, {5, 5}, {1, 5}};
    imoabc_path_t p;
    imoabc_inflation_t inf;
    unsigned char small[64];
    size_t need, plen;
    (void)state;

    assert_non_null(pl);
    small_grid(&g, &gb, 0);
    small_grid(&w, &wb, 1);
    imoabc_abc_config_default(&cfg);
    cfg.population = 8;
    cfg.max_iterations = 2;
    plen = imoabc_abc_size(&cfg);
    pbuf = malloc(plen);
    assert_non_null(pbuf);

    expect_status("grid: NaN resolution",
                  imoabc_grid_init(&w, 10, 10, NAN, 0, 0, small, sizeof small), IMOABC_ERR_INVAL);
    expect_status("grid: negative resolution",
                  imoabc_grid_init(&w, 10, 10, -1.0, 0, 0, small, sizeof small), IMOABC_ERR_INVAL);
    expect_status("grid: zero width", imoabc_grid_init(&w, 0, 10, 1.0, 0, 0, small, sizeof small),
                  IMOABC_ERR_INVAL);
    expect_status("grid: beyond the dimension cap",
                  imoabc_grid_init(&w, IMOABC_MAX_GRID_DIM + 1, 1, 1.0, 0, 0, small, sizeof small),
                  IMOABC_ERR_CAPACITY);
    expect_status("grid: map larger than the buffer",
                  imoabc_grid_init(&w, 10, 10, 1.0, 0, 0, small, sizeof small), IMOABC_ERR_NOMEM);
    free(wb); /* w was re-laid over small by the cases above: build it again */
    small_grid(&w, &wb, 1);
    expect_status("polygon: self-intersecting (bow tie)", imoabc_grid_add_polygon(&g, bow, 4),
                  IMOABC_ERR_INVAL);
    expect_status("polygon: not convex", imoabc_grid_add_polygon(&g, concave, 5),
                  IMOABC_ERR_INVAL);
    expect_status("inflation: radius needing too many layers",
                  imoabc_inflation_from_radius(&inf, 1e6, 0.1, 0.7, 1.0), IMOABC_ERR_CAPACITY);
    expect_status("inflation: NaN decay", imoabc_inflation_from_radius(&inf, 3, NAN, 0.7, 1.0),
                  IMOABC_ERR_INVAL);

    expect_status("planner: start outside the map",
                  imoabc_abc_init(pl, &cfg, &g, out, in, pbuf, plen), IMOABC_ERR_OUTSIDE);
    expect_status("planner: goal in a blocked cell",
                  imoabc_abc_init(pl, &cfg, &g, in, blocked, pbuf, plen), IMOABC_ERR_BLOCKED);
    expect_status("planner: start equals goal", imoabc_abc_init(pl, &cfg, &g, in, in, pbuf, plen),
                  IMOABC_ERR_INVAL);
    expect_status("planner: unreachable goal (walled off)",
                  imoabc_abc_init(pl, &cfg, &w, in, right, pbuf, plen), IMOABC_ERR_NO_PATH);
    expect_status("planner: NaN start",
                  imoabc_abc_init(pl, &cfg, &g, (imoabc_point_t){NAN, 1}, right, pbuf, plen),
                  IMOABC_ERR_INVAL);
    expect_status("planner: buffer too small",
                  imoabc_abc_init(pl, &cfg, &g, in, right, pbuf, plen / 2), IMOABC_ERR_NOMEM);
    cfg.population = 0;
    expect_status("config: zero population", imoabc_abc_config_check(&cfg), IMOABC_ERR_INVAL);
    cfg.population = 1000000;
    expect_status("config: absurd population", imoabc_abc_config_check(&cfg), IMOABC_ERR_CAPACITY);
    cfg.population = 8;
    cfg.max_iterations = 0;
    expect_status("config: zero iterations", imoabc_abc_config_check(&cfg), IMOABC_ERR_INVAL);
    cfg.max_iterations = 2000000000;
    expect_status("config: absurd iterations", imoabc_abc_config_check(&cfg), IMOABC_ERR_CAPACITY);
    cfg.max_iterations = 2;
    cfg.k_min = NAN;
    expect_status("config: NaN Kmin", imoabc_abc_workspace_size(&cfg, 10, 10, &need), IMOABC_ERR_INVAL);
    cfg.k_min = 0.1;

    p.count = 1;
    p.pt[0] = in;
    expect_status("path: a single point", imoabc_path_evaluate(&g, &p), IMOABC_ERR_INVAL);
    p.count = 2;
    p.pt[1] = right;
    expect_status("path: through the wall", imoabc_path_evaluate(&w, &p), IMOABC_ERR_COLLISION);
    p.count = IMOABC_MAX_PATH_POINTS + 1;
    expect_status("path: more points than the capacity", imoabc_path_evaluate(&g, &p),
                  IMOABC_ERR_INVAL);

    /* Out of order: seeding after the initial population is complete. */
    assert_int_equal(imoabc_abc_init(pl, &cfg, &g, in, right, pbuf, plen), IMOABC_OK);
    {
        int32_t acc, guard;
        for (guard = 0; guard <= cfg.population && imoabc_abc_phase(pl) == IMOABC_PHASE_INIT;
             ++guard) {
            assert_int_equal(imoabc_abc_step(pl), IMOABC_OK);
        }
        p.count = 2;
        expect_status("planner: seed after the initialisation", imoabc_abc_seed(pl, &p, 1, &acc),
                      IMOABC_ERR_STATE);
    }
    free(pbuf);
    free(pl);
    free(gb);
    free(wb);
}

/* ------------------------------------------------------------ limits */

static void test_wheel_limits(void **state)
{
    imoabc_robot_t r;
    double w1, w2;
    int32_t limited = 0;
    (void)state;
    imoabc_robot_default(&r);
    /* Twice the speed limit on one wheel: both scaled alike (curvature kept),
     * reached gradually under the acceleration limit from standstill. */
    assert_int_equal(imoabc_kinematics_limit(&r, r.max_wheel_speed_rad_s, r.max_wheel_speed_rad_s / 2,
                                             2 * r.max_wheel_speed_rad_s, r.max_wheel_speed_rad_s,
                                             0.05, &w1, &w2, &limited),
                     IMOABC_OK);
    print_message("  %-42s -> limited to (%g, %g)\n", "wheels: twice the speed limit", w1, w2);
    assert_int_equal(limited, 1);
    assert_true(fabs(w1) <= r.max_wheel_speed_rad_s + 1e-12);
    assert_true(fabs(w2) <= r.max_wheel_speed_rad_s + 1e-12);
    expect_status("wheels: NaN command",
                  imoabc_kinematics_limit(&r, 0, 0, NAN, 1, 0.05, &w1, &w2, &limited),
                  IMOABC_ERR_INVAL);
    expect_status("wheels: zero time step",
                  imoabc_kinematics_limit(&r, 0, 0, 1, 1, 0.0, &w1, &w2, &limited),
                  IMOABC_ERR_INVAL);
}

/* ------------------------------------------------------------ messages */

typedef struct {
    lcm_t *lc;
    imoabc_plannerd_t *d;
    lt_collector_t col;
    lt_grid_t g;
} daemon_t;

static void pump(daemon_t *dm, int n)
{
    int i;
    for (i = 0; i < n; i++) assert_true(imoabc_plannerd_spin(dm->d, 1) >= 0);
}

/* Send payload on channel and expect one EVENT_REJECTED with code. */
static void expect_reject(daemon_t *dm, const char *what, const char *channel, const void *data,
                          int len, int code)
{
    int before = dm->col.rejected_by_code[code], i;
    assert_int_equal(lcm_publish(dm->lc, channel, data, (unsigned)len), 0);
    for (i = 0; i < 50 && dm->col.rejected_by_code[code] == before; i++) pump(dm, 1);
    print_message("  %-42s -> %s, status code %d\n", what,
                  dm->col.rejected_by_code[code] > before ? "rejected" : "NOT rejected", code);
    if (dm->col.rejected_by_code[code] != before + 1)
        fail_msg("%s: no EVENT_REJECTED with code %d", what, code);
}

static void *enc_req(const imoabc_plan_request_t *r, int *len) { return lt_encode_request(r, len); }

static void wait_set(daemon_t *dm, int64_t id)
{
    int i;
    for (i = 0; i < 4000 && (dm->col.last_set == NULL || dm->col.last_set->request_id != id); i++)
        pump(dm, 1);
    assert_non_null(dm->col.last_set);
    assert_int_equal(dm->col.last_set->request_id, id);
}

static void test_messages(void **state)
{
    imoabc_plannerd_options_t o;
    imoabc_plan_request_t r;
    imoabc_robot_state_t rs;
    imoabc_pareto_set_t *before;
    daemon_t dm;
    void *map, *req, *msg;
    int lmap, lreq, len, i;
    unsigned char *bad;
    (void)state;

    memset(&dm, 0, sizeof dm);
    imoabc_plannerd_options_default(&o);
    o.log = NULL;
    o.population = 10;
    o.default_iterations = 5;
    o.max_iterations = 50; /* lt_request_default asks for 20 */
    o.max_cells = 4096;
    dm.lc = lcm_create("memq://");
    assert_non_null(dm.lc);
    dm.d = imoabc_plannerd_create(&o, NULL);
    assert_non_null(dm.d);
    assert_int_equal(imoabc_plannerd_attach(dm.d, dm.lc), 0);
    lt_collector_subscribe(&dm.col, dm.lc);
    assert_int_equal(lt_grid_make(&dm.g, 0), 0);
    map = lt_encode_map(&dm.g, 1, &lmap);
    lt_request_default(&r, 1);
    req = enc_req(&r, &lreq);

    expect_reject(&dm, "LCM: request before any map", "IMOABC_PLAN_REQUEST", req, lreq,
                  IMOABC_PLANNER_STATUS_T_CODE_NO_MAP);
    assert_int_equal(lcm_publish(dm.lc, "IMOABC_MAP", map, (unsigned)lmap), 0);
    r.request_id = 2;
    free(req);
    req = enc_req(&r, &lreq);
    assert_int_equal(lcm_publish(dm.lc, "IMOABC_PLAN_REQUEST", req, (unsigned)lreq), 0);
    wait_set(&dm, 2);
    assert_true(dm.col.last_set->num_paths > 0);
    /* Keep what was published before the bad messages. */
    before = dm.col.last_set;
    dm.col.last_set = NULL;

    /* Counts that disagree with their arrays: num_cells says one more cell
     * than the bytes hold (offset 8+8+8+4+4+32 = 64 is num_cells). */
    bad = malloc((size_t)lmap);
    assert_non_null(bad);
    memcpy(bad, map, (size_t)lmap);
    bad[64 + 3]++;
    expect_reject(&dm, "LCM: map count disagrees with its array", "IMOABC_MAP", bad, lmap,
                  IMOABC_PLANNER_STATUS_T_CODE_DECODE);
    expect_reject(&dm, "LCM: truncated map", "IMOABC_MAP", map, lmap / 2,
                  IMOABC_PLANNER_STATUS_T_CODE_DECODE);
    expect_reject(&dm, "LCM: request on the map channel", "IMOABC_MAP", req, lreq,
                  IMOABC_PLANNER_STATUS_T_CODE_DECODE);
    expect_reject(&dm, "LCM: map on the request channel", "IMOABC_PLAN_REQUEST", map, lmap,
                  IMOABC_PLANNER_STATUS_T_CODE_DECODE);
    expect_reject(&dm, "LCM: empty payload", "IMOABC_PLAN_REQUEST", "", 0,
                  IMOABC_PLANNER_STATUS_T_CODE_DECODE);
    free(bad);
    {
        /* A well-formed map larger than the daemon's capacity (max_cells). */
        lt_grid_t big;
        imoabc_inflation_t inf;
        size_t blen = imoabc_grid_size(100, 100);
        big.buf = malloc(blen);
        assert_non_null(big.buf);
        assert_int_equal(imoabc_grid_init(&big.grid, 100, 100, 5.0, 0, 0, big.buf, blen), 0);
        imoabc_inflation_default(&inf);
        big.inf = inf;
        assert_int_equal(imoabc_grid_finalize(&big.grid, &inf), 0);
        msg = lt_encode_map(&big, 7, &len);
        expect_reject(&dm, "LCM: map larger than the daemon's buffer", "IMOABC_MAP", msg, len,
                      IMOABC_PLANNER_STATUS_T_CODE_SIZE);
        free(msg);
        free(big.buf);
    }
    {
        struct {
            const char *what;
            int field, code;
        } k[] = {
            {"LCM: NaN start pose", 0, IMOABC_PLANNER_STATUS_T_CODE_NOT_FINITE},
            {"LCM: goal outside the map", 1, IMOABC_PLANNER_STATUS_T_CODE_OUTSIDE},
            {"LCM: goal in a blocked cell", 2, IMOABC_PLANNER_STATUS_T_CODE_BLOCKED},
            {"LCM: negative deadline", 3, IMOABC_PLANNER_STATUS_T_CODE_RANGE},
            {"LCM: absurd deadline (a day)", 4, IMOABC_PLANNER_STATUS_T_CODE_RANGE},
            {"LCM: absurd iterations", 5, IMOABC_PLANNER_STATUS_T_CODE_RANGE},
            {"LCM: unknown follow mode", 6, IMOABC_PLANNER_STATUS_T_CODE_RANGE},
            {"LCM: start from robot without a state", 7, IMOABC_PLANNER_STATUS_T_CODE_NO_STATE},
            {"LCM: infinite goal", 8, IMOABC_PLANNER_STATUS_T_CODE_NOT_FINITE},
        };
        for (i = 0; i < (int)(sizeof k / sizeof k[0]); i++) {
            lt_request_default(&r, 100 + i);
            switch (k[i].field) {
            case 0: r.start_x = NAN; break;
            case 1: r.goal_x = 5000.0; break;
            case 2: r.goal_x = 250.0; break; /* the wall x in [200, 300], y in [100, 400] */
            case 3: r.deadline_ms = -5; break;
            case 4: r.deadline_ms = 86400000; break;
            case 5: r.max_iterations = 1000000; break;
            case 6: r.follow = 9; break;
            case 7: r.start_from_robot = 1; break;
            default: r.goal_y = INFINITY; break;
            }
            msg = enc_req(&r, &len);
            expect_reject(&dm, k[i].what, "IMOABC_PLAN_REQUEST", msg, len, k[i].code);
            free(msg);
        }
    }
    memset(&rs, 0, sizeof rs);
    rs.x = NAN;
    msg = lt_encode_state(&rs, &len);
    expect_reject(&dm, "LCM: NaN robot pose", "IMOABC_ROBOT_STATE", msg, len,
                  IMOABC_PLANNER_STATUS_T_CODE_NOT_FINITE);
    free(msg);
    rs.x = 20;
    rs.collision = 7;
    msg = lt_encode_state(&rs, &len);
    expect_reject(&dm, "LCM: collision flag neither 0 nor 1", "IMOABC_ROBOT_STATE", msg, len,
                  IMOABC_PLANNER_STATUS_T_CODE_RANGE);
    free(msg);
    rs.collision = 0;
    rs.w1 = NAN;
    msg = lt_encode_state(&rs, &len);
    expect_reject(&dm, "LCM: NaN measured wheel speed", "IMOABC_ROBOT_STATE", msg, len,
                  IMOABC_PLANNER_STATUS_T_CODE_NOT_FINITE);
    free(msg);
    {
        imoabc_robot_command_t c;
        lt_command_default(&c, 7, 1, -1);
        msg = lt_encode_command(&c, &len);
        expect_reject(&dm, "LCM: unknown robot command", "IMOABC_COMMAND", msg, len,
                      IMOABC_PLANNER_STATUS_T_CODE_RANGE);
        free(msg);
        lt_command_default(&c, IMOABC_ROBOT_COMMAND_T_STOP, 2, -1);
        c.max_wheel_decel = NAN;
        msg = lt_encode_command(&c, &len);
        expect_reject(&dm, "LCM: NaN braking of a stop command", "IMOABC_COMMAND", msg, len,
                      IMOABC_PLANNER_STATUS_T_CODE_NOT_FINITE);
        free(msg);
        lt_command_default(&c, IMOABC_ROBOT_COMMAND_T_CANCEL, 3, 424242);
        msg = lt_encode_command(&c, &len);
        expect_reject(&dm, "LCM: cancel of a request not in force", "IMOABC_COMMAND", msg, len,
                      IMOABC_PLANNER_STATUS_T_CODE_NOT_ACTIVE);
        free(msg);
        msg = lt_encode_command(&c, &len);
        expect_reject(&dm, "LCM: robot command cut short", "IMOABC_COMMAND", msg, len - 3,
                      IMOABC_PLANNER_STATUS_T_CODE_DECODE);
        free(msg);
    }

    /* Nothing lost: the set published before is still valid on the map the
     * daemon kept, and a valid request is still answered. */
    for (i = 0; i < before->num_paths; i++) {
        imoabc_path_t p;
        assert_int_equal(imoabc_lcm_path_from_msg(&before->paths[i], &p), IMOABC_OK);
        assert_true(checker_path_free(&dm.g.grid, &p));
    }
    lt_request_default(&r, 999);
    msg = enc_req(&r, &len);
    assert_int_equal(lcm_publish(dm.lc, "IMOABC_PLAN_REQUEST", msg, (unsigned)len), 0);
    free(msg);
    wait_set(&dm, 999);
    assert_int_equal(dm.col.last_set->map_id, 1);
    assert_true(dm.col.last_set->num_paths > 0);
    for (i = 0; i < dm.col.last_set->num_paths; i++) {
        imoabc_path_t p;
        assert_int_equal(imoabc_lcm_path_from_msg(&dm.col.last_set->paths[i], &p), IMOABC_OK);
        assert_true(checker_path_free(&dm.g.grid, &p));
    }
    imoabc_pareto_set_t_destroy(before);
    free(map);
    free(req);
    imoabc_plannerd_detach(dm.d);
    imoabc_plannerd_destroy(dm.d);
    lt_collector_free(&dm.col);
    lcm_destroy(dm.lc);
    lt_grid_free(&dm.g);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_files),
        cmocka_unit_test(test_csv),
        cmocka_unit_test(test_api),
        cmocka_unit_test(test_wheel_limits),
        cmocka_unit_test(test_messages),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
