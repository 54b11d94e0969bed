/*
 * fuzz/fuzz_core.c - the core's public API with random configurations.
 *
 * The input builds a small grid (rectangles, polygons that may be concave
 * or degenerate, direct cell writes, inflation layers), a planner
 * configuration that is sometimes absurd, and start and goal points that
 * may lie outside the map or in obstacles; the planner then runs a bounded
 * number of steps. Every status must be one abc.h documents, and every
 * path it returns must pass the independent dense-sampling checker
 * (tests/support/checker.c) and re-evaluate to the same objectives: the
 * planner may fail, but it may never return a path through an obstacle.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fuzz.h"
#include "imoabc/grid.h"
#include "imoabc/metrics.h"
#include "imoabc/path.h"
#include "imoabc/abc.h"
#include "support/checker.h"

#define MAX_STEPS 120

static int init_status_ok(imoabc_status_t s)
{
    return s == IMOABC_OK || s == IMOABC_ERR_INVAL || s == IMOABC_ERR_CAPACITY ||
           s == IMOABC_ERR_NOMEM || s == IMOABC_ERR_OUTSIDE || s == IMOABC_ERR_BLOCKED ||
           s == IMOABC_ERR_STATE || s == IMOABC_ERR_NO_PATH;
}

static void build_obstacles(fuzz_bytes_t *b, imoabc_grid_t *g)
{
    double W = imoabc_grid_world_width(g), H = imoabc_grid_world_height(g);
    double ox = g->origin_x, oy = g->origin_y;
    int n = fuzz_u8(b) % 9, i, k;
    for (i = 0; i < n; i++) {
        int kind = fuzz_u8(b) % 3;
        imoabc_status_t s;
        if (kind == 0) {
            s = imoabc_grid_add_rect(g, ox + fuzz_range(b, -0.1 * W, 1.1 * W),
                                     oy + fuzz_range(b, -0.1 * H, 1.1 * H),
                                     ox + fuzz_range(b, -0.1 * W, 1.1 * W),
                                     oy + fuzz_range(b, -0.1 * H, 1.1 * H));
            FUZZ_CHECK(s == IMOABC_OK || s == IMOABC_ERR_INVAL);
        } else if (kind == 1) {
            imoabc_point_t v[IMOABC_MAX_POLY_VERTICES + 2];
            int32_t nv = (int32_t)(fuzz_u8(b) % 8);
            if (fuzz_u8(b) == 0xee) nv = IMOABC_MAX_POLY_VERTICES + 1;
            for (k = 0; k < nv; k++) {
                v[k].x = ox + fuzz_range(b, -0.1 * W, 1.1 * W);
                v[k].y = oy + fuzz_range(b, -0.1 * H, 1.1 * H);
            }
            s = imoabc_grid_add_polygon(g, v, nv);
            FUZZ_CHECK(s == IMOABC_OK || s == IMOABC_ERR_INVAL || s == IMOABC_ERR_CAPACITY);
        } else {
            int32_t cx = (int32_t)(fuzz_u8(b) % (g->width + 2)) - 1;
            int32_t cy = (int32_t)(fuzz_u8(b) % (g->height + 2)) - 1;
            float occ = (float)fuzz_range(b, -0.1, 1.1);
            s = imoabc_grid_set_cell(g, cx, cy, occ, fuzz_u8(b) & 1);
            FUZZ_CHECK(s == IMOABC_OK || s == IMOABC_ERR_INVAL);
        }
    }
}

static void make_config(fuzz_bytes_t *b, imoabc_abc_config_t *c)
{
    imoabc_abc_config_default(c);
    c->population = 4 + (int32_t)(fuzz_u8(b) % 13);
    c->max_iterations = 1 + (int32_t)(fuzz_u8(b) % 3);
    c->limit = 1 + (int32_t)(fuzz_u8(b) % 16);
    c->archive_capacity = 2 + (int32_t)(fuzz_u8(b) % 20);
    c->rrt_max_nodes = 2 + (int32_t)(fuzz_u8(b) % 400);
    c->seed = fuzz_u32(b);
    c->ablation = fuzz_u8(b) & 7u;
    c->at_inverse = fuzz_u8(b) & 1;
    c->seg_lines = (int32_t)(fuzz_u8(b) % 12);
    c->seg_tries = 1 + (int32_t)(fuzz_u8(b) % 20);
    c->vns_tries = 1 + (int32_t)(fuzz_u8(b) % 8);
    c->k_min = fuzz_range(b, 0.0, 0.5);
    c->k_max = fuzz_range(b, 0.0, 1.0);
    c->rrt_goal_bias = fuzz_range(b, 0.0, 1.0);
    c->shorten_prob = fuzz_range(b, 0.0, 1.0);
    c->rrt_step = fuzz_range(b, 0.0, 50.0);
    c->has_nadir = fuzz_u8(b) & 1;
    c->nadir.length = fuzz_range(b, -10.0, 5000.0);
    c->nadir.safety = fuzz_range(b, -1.0, 200.0);
    /* Now and then one field goes absurd: the check must catch it. */
    switch (fuzz_u8(b) % 16) {
    case 0: c->population = (int32_t)fuzz_u32(b); break;
    case 1: c->max_iterations = (int32_t)fuzz_u32(b); break;
    case 2: c->archive_capacity = (int32_t)fuzz_u32(b); break;
    case 3: c->rrt_max_nodes = (int32_t)fuzz_u32(b); break;
    case 4: c->limit = (int32_t)fuzz_u32(b); break;
    case 5: c->seg_lines = (int32_t)fuzz_u32(b); break;
    case 6: c->k_min = fuzz_f64(b); break;
    case 7: c->ablation = fuzz_u32(b); break;
    default: break;
    }
}

static void check_result(const imoabc_abc_t *pl_c, imoabc_abc_t *pl, const imoabc_grid_t *g,
                         imoabc_point_t start, imoabc_point_t goal)
{
    imoabc_result_t r;
    imoabc_objectives_t objs[IMOABC_MAX_ARCHIVE], scratch[IMOABC_MAX_ARCHIVE], ref = {1.0, 1.0};
    int32_t i, j, knee;
    double hv, sc;
    (void)pl_c;
    FUZZ_CHECK(imoabc_abc_result(pl, &r) == IMOABC_OK);
    FUZZ_CHECK(r.count >= 0 && r.count <= pl->cfg.archive_capacity);
    FUZZ_CHECK(r.count == 0 ? r.knee == -1 : (r.knee >= 0 && r.knee < r.count));
    if (!(r.hypervolume >= 0.0 && r.hypervolume <= 1.0)) {
        fprintf(stderr, "hypervolume %.17g, %d members, ideal (%g, %g), nadir (%g, %g)\n",
                r.hypervolume, (int)r.count, r.ideal.length, r.ideal.safety, r.nadir.length,
                r.nadir.safety);
        FUZZ_CHECK(r.hypervolume >= 0.0 && r.hypervolume <= 1.0);
    }
    for (i = 0; i < r.count; i++) {
        imoabc_path_t p = r.paths[i];
        FUZZ_CHECK(p.count >= 2 && p.count <= IMOABC_MAX_PATH_POINTS);
        FUZZ_CHECK(p.pt[0].x == start.x && p.pt[0].y == start.y);
        FUZZ_CHECK(p.pt[p.count - 1].x == goal.x && p.pt[p.count - 1].y == goal.y);
        FUZZ_CHECK(checker_path_free(g, &p));
        FUZZ_CHECK(imoabc_path_evaluate(g, &p) == IMOABC_OK);
        FUZZ_CHECK(fabs(p.obj.length - r.paths[i].obj.length) <= 1e-9 * (1.0 + p.obj.length));
        FUZZ_CHECK(fabs(p.obj.safety - r.paths[i].obj.safety) <= 1e-9 * (1.0 + p.obj.safety));
        if (i > 0) FUZZ_CHECK(r.paths[i - 1].obj.length <= r.paths[i].obj.length);
        objs[i] = r.paths[i].obj;
    }
    for (i = 0; i < r.count; i++)
        for (j = 0; j < r.count; j++)
            if (i != j) FUZZ_CHECK(!imoabc_dominates(&objs[i], &objs[j]));
    if (r.count > 0) {
        imoabc_status_t s = imoabc_knee(objs, r.count, r.ideal, r.nadir, &knee);
        FUZZ_CHECK(s == IMOABC_OK || s == IMOABC_ERR_INVAL);
        s = imoabc_normalize(objs, r.count, r.ideal, r.nadir, objs);
        FUZZ_CHECK(s == IMOABC_OK || s == IMOABC_ERR_INVAL);
        if (s == IMOABC_OK) {
            s = imoabc_hypervolume(objs, r.count, ref, scratch, &hv);
            FUZZ_CHECK(s == IMOABC_OK || s == IMOABC_ERR_INVAL);
            /* Unclamped: a length a few ulps under |ST| normalises below 0. */
            if (s == IMOABC_OK) FUZZ_CHECK(hv >= 0.0 && hv <= 1.0 + 1e-12);
        }
        FUZZ_CHECK(imoabc_set_coverage(objs, r.count, objs, r.count, &sc) == IMOABC_OK);
        FUZZ_CHECK(sc == 1.0);
    }
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    fuzz_bytes_t b;
    imoabc_grid_t grid;
    imoabc_inflation_t inf;
    imoabc_abc_config_t cfg;
    imoabc_abc_t *pl;
    imoabc_point_t start, goal;
    int32_t w, h, i, accepted;
    double res, W, H;
    size_t glen, total = 0;
    unsigned char *buf;
    imoabc_status_t s;

    fuzz_bytes_init(&b, data, size);
    w = 1 + (int32_t)(fuzz_u8(&b) % 40);
    h = 1 + (int32_t)(fuzz_u8(&b) % 40);
    res = fuzz_range(&b, 0.01, 20.0);
    make_config(&b, &cfg);
    s = imoabc_abc_workspace_size(&cfg, w, h, &total);
    FUZZ_CHECK(s == IMOABC_OK || s == IMOABC_ERR_INVAL || s == IMOABC_ERR_CAPACITY);
    glen = imoabc_grid_size(w, h);
    FUZZ_CHECK(glen > 0);
    if (s != IMOABC_OK) {
        FUZZ_CHECK(imoabc_abc_config_check(&cfg) != IMOABC_OK);
        FUZZ_CHECK(imoabc_abc_size(&cfg) == 0);
        cfg.population = 4; /* go on with a sane config: the grid is still worth it */
        imoabc_abc_config_default(&cfg);
        cfg.population = 6;
        cfg.max_iterations = 2;
        cfg.rrt_max_nodes = 200;
        FUZZ_CHECK(imoabc_abc_workspace_size(&cfg, w, h, &total) == IMOABC_OK);
    }
    FUZZ_CHECK(total > glen);
    buf = malloc(total);
    pl = malloc(sizeof *pl);
    if (buf == NULL || pl == NULL) {
        free(buf);
        free(pl);
        return 0;
    }
    s = imoabc_grid_init(&grid, w, h, res, fuzz_range(&b, -100, 100), fuzz_range(&b, -100, 100),
                         buf, glen);
    if (s != IMOABC_OK) {
        /* Only a non-finite resolution or origin may be refused. */
        FUZZ_CHECK(s == IMOABC_ERR_INVAL);
        goto out;
    }
    /* This target once found that a resolution of 1e289 made lengths
     * overflow (fuzz/corpus/core/resolution-1e289); grid_init now refuses cells
     * beyond IMOABC_MAX_RESOLUTION. The planner part stays with cells up to
     * 1e6 units, the largest an LCM map may carry, to spend its time there. */
    if (!(res <= 1e6)) goto out;
    build_obstacles(&b, &grid);
    imoabc_inflation_default(&inf);
    if (fuzz_u8(&b) & 1) {
        inf.count = (int32_t)(fuzz_u8(&b) % 6);
        for (i = 0; i < inf.count; i++) inf.layer_cost[i] = (float)fuzz_range(&b, -0.2, 1.2);
    }
    /* Planning before finalize is a STATE error. */
    start.x = grid.origin_x + 0.5 * res;
    start.y = grid.origin_y + 0.5 * res;
    s = imoabc_abc_init(pl, &cfg, &grid, start, start, buf + glen, total - glen);
    FUZZ_CHECK(s != IMOABC_OK);
    s = imoabc_grid_finalize(&grid, &inf);
    FUZZ_CHECK(s == IMOABC_OK || s == IMOABC_ERR_INVAL);
    if (s != IMOABC_OK) {
        imoabc_inflation_default(&inf);
        FUZZ_CHECK(imoabc_grid_finalize(&grid, &inf) == IMOABC_OK);
    }
    W = imoabc_grid_world_width(&grid);
    H = imoabc_grid_world_height(&grid);
    start.x = grid.origin_x + fuzz_range(&b, -0.05 * W, 1.05 * W);
    start.y = grid.origin_y + fuzz_range(&b, -0.05 * H, 1.05 * H);
    goal.x = grid.origin_x + fuzz_range(&b, -0.05 * W, 1.05 * W);
    goal.y = grid.origin_y + fuzz_range(&b, -0.05 * H, 1.05 * H);
    if (fuzz_u8(&b) == 0x5a) goal = start;

    s = imoabc_abc_init(pl, &cfg, &grid, start, goal, buf + glen,
                        (fuzz_u8(&b) == 0x33) ? (total - glen) / 2 : total - glen);
    FUZZ_CHECK(init_status_ok(s));
    if (s == IMOABC_OK) {
        FUZZ_CHECK(imoabc_grid_point_free(&grid, start) && imoabc_grid_point_free(&grid, goal));
        FUZZ_CHECK(imoabc_grid_connected(&grid, start, goal));
        if (fuzz_u8(&b) & 1) {
            /* Seed with a straight line: it is taken only when it is free. */
            imoabc_path_t line;
            line.count = 2;
            line.pt[0] = start;
            line.pt[1] = goal;
            s = imoabc_abc_seed(pl, &line, 1, &accepted);
            /* INVAL is documented: with an absurd (finite) resolution such as
             * 1e289 the length overflows to infinity and the archive refuses it. */
            FUZZ_CHECK(s == IMOABC_OK || s == IMOABC_ERR_INVAL);
            if (s == IMOABC_OK) FUZZ_CHECK(accepted == 0 || accepted == 1);
        }
        for (i = 0; i < MAX_STEPS; i++) {
            s = imoabc_abc_step(pl);
            FUZZ_CHECK(s == IMOABC_OK || s == IMOABC_ERR_DONE || s == IMOABC_ERR_NO_PATH);
            if (s != IMOABC_OK) break;
        }
        check_result(pl, pl, &grid, start, goal);
    }
out:
    free(buf);
    free(pl);
    return 0;
}
