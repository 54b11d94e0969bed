/*
 * tests/test_render.c - the rendering module: known scenes checked pixel by
 * pixel at places worked out by hand, image sizes, PNG round trips,
 * byte-identical re-renders, the CSV readers and every error path.
 *
 * Expected colours are the documented constants of render.h, or, for the
 * cost shading, the blend worked out here; never a previous render.
 */
/* mknod: XSI */
#define _XOPEN_SOURCE 700
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <png.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "imoabc/render.h"
#include "imoabc_occupancy_map_t.h"
#include "imoabc_pareto_set_t.h"
#include "imoabc_robot_state_t.h"
#include <lcm/eventlog.h>
#include <dirent.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <sys/wait.h>
#include <unistd.h>

/* Directory of the test binary: outputs go there, next to the build. */
static char out_dir[512] = ".";

/* Output files carry the process id, so that two runs at once (a build and
 * a sanitizer build, or a valgrind run) never share a file. */
static void out_path(char *buf, size_t n, const char *name)
{
    (void)snprintf(buf, n, "%s/%ld-%s", out_dir, (long)getpid(), name);
}

static void data_path(char *buf, size_t n, const char *name)
{
    (void)snprintf(buf, n, "tests/data/render/%s", name);
}

/* ---- a hand-built 40 x 20 grid of 5-unit cells at origin (10, 20) ---- */
enum { GW = 40, GH = 20 };
static float occ[GW * GH], cost[GW * GH], clear_[GW * GH];
static uint8_t blk[GW * GH];
static imoabc_grid_t grid;

static void build_grid(void)
{
    int32_t x, y;
    memset(&grid, 0, sizeof grid);
    memset(occ, 0, sizeof occ);
    memset(cost, 0, sizeof cost);
    memset(blk, 0, sizeof blk);
    grid.width = GW;
    grid.height = GH;
    grid.resolution = 5.0;
    grid.origin_x = 10.0;
    grid.origin_y = 20.0;
    grid.occupancy = occ;
    grid.blocked = blk;
    grid.cost = cost;
    grid.clearance = clear_;
    grid.finalized = 1;
    /* A wall: cells x 18..21, y 0..11 (world x 100..120, y 20..80). */
    for (y = 0; y <= 11; y++) {
        for (x = 18; x <= 21; x++) {
            blk[y * GW + x] = 1;
            occ[y * GW + x] = 1.0f;
            cost[y * GW + x] = 1.0f;
        }
    }
    /* A patch of cost 0.5: cells x 30..33, y 15..18 (world x 160..180, y 95..115). */
    for (y = 15; y <= 18; y++) {
        for (x = 30; x <= 33; x++) {
            cost[y * GW + x] = 0.5f;
        }
    }
}

static imoabc_path_t paths[2];

static void build_paths(void)
{
    memset(paths, 0, sizeof paths);
    /* Path 0, about 197.5 long: start (20, 45), (95, 95), goal (190, 45). */
    paths[0].count = 3;
    paths[0].pt[0].x = 20;
    paths[0].pt[0].y = 45;
    paths[0].pt[1].x = 95;
    paths[0].pt[1].y = 95;
    paths[0].pt[2].x = 190;
    paths[0].pt[2].y = 45;
    paths[0].obj.length = 197.5;
    paths[0].obj.safety = 9.0;
    /* Path 1, 300 long (the knee): up, across at y = 110, down. */
    paths[1].count = 4;
    paths[1].pt[0].x = 20;
    paths[1].pt[0].y = 45;
    paths[1].pt[1].x = 20;
    paths[1].pt[1].y = 110;
    paths[1].pt[2].x = 190;
    paths[1].pt[2].y = 110;
    paths[1].pt[3].x = 190;
    paths[1].pt[3].y = 45;
    paths[1].obj.length = 300.0;
    paths[1].obj.safety = 1.25;
}

static void scene_full(imoabc_scene_t *sc)
{
    build_grid();
    build_paths();
    imoabc_scene_init(sc, &grid);
    sc->has_start = 1;
    sc->has_goal = 1;
    sc->start.x = 20;
    sc->start.y = 45;
    sc->goal.x = 190;
    sc->goal.y = 45;
    sc->paths = paths;
    sc->path_count = 2;
    sc->knee = 1;
    sc->title = "test scene";
}

static uint32_t pixel(const uint8_t *rgba, int32_t w, int32_t x, int32_t y)
{
    const uint8_t *p = rgba + ((size_t)y * (size_t)w + (size_t)x) * 4;
    return ((uint32_t)p[0] << 16) | ((uint32_t)p[1] << 8) | (uint32_t)p[2];
}

/* The pixel holding world point (x, y), from the layout's mapping (the
 * layout itself is checked against the drawn frame in test_layout_frame). */
static uint32_t world_pixel(const uint8_t *rgba, const imoabc_scene_layout_t *L, double x,
                            double y)
{
    double px = L->map_x0_px + (x - grid.origin_x) * L->px_per_unit;
    double py = L->map_y0_px + (grid.origin_y + GH * grid.resolution - y) * L->px_per_unit;
    return pixel(rgba, L->width_px, (int32_t)floor(px), (int32_t)floor(py));
}

static int close_rgb(uint32_t a, uint32_t b, int tol)
{
    int k;
    for (k = 0; k < 3; k++) {
        int ca = (int)((a >> (8 * k)) & 0xFF), cb = (int)((b >> (8 * k)) & 0xFF);
        if (abs(ca - cb) > tol) {
            return 0;
        }
    }
    return 1;
}

/* The line a program shows for err (imoabc_error_format): what the
 * assertions on messages look at. */
static const char *text(const imoabc_error_t *err)
{
    static char buf[IMOABC_ERROR_TEXT_MAX];
    return imoabc_error_format(err, buf, sizeof buf);
}

static uint8_t *render_scene(const imoabc_scene_t *sc, int32_t width, imoabc_scene_layout_t *L)
{
    imoabc_error_t err;
    uint8_t *rgba;
    size_t len;
    assert_int_equal(imoabc_render_scene_layout(sc, width, L, &err), IMOABC_OK);
    len = (size_t)L->width_px * (size_t)L->height_px * 4;
    rgba = malloc(len);
    assert_non_null(rgba);
    assert_int_equal(imoabc_render_scene_rgba(sc, width, rgba, len, &err), IMOABC_OK);
    return rgba;
}

/* A map far from its origin (1e12 map units, within the format's range):
 * its tick multiples are beyond any int, and converting them to one left
 * both axes without ticks or labels. A tick mark below the frame must be
 * drawn in black within the map's span. */
static void test_far_origin_ticks(void **state)
{
    imoabc_scene_t sc;
    imoabc_scene_layout_t L;
    uint8_t *rgba;
    int32_t x, y, s, black = 0;
    (void)state;
    build_grid();
    grid.origin_x = 999999999900.0;
    grid.origin_y = 999999999900.0;
    imoabc_scene_init(&sc, &grid);
    rgba = render_scene(&sc, 1000, &L);
    s = 2; /* the scale at 1000 px */
    y = (int32_t)floor(L.map_y0_px + GH * grid.resolution * L.px_per_unit) + 3 * s;
    for (x = (int32_t)ceil(L.map_x0_px); x < (int32_t)(L.map_x0_px + GW * grid.resolution *
                                                          L.px_per_unit);
         x++) {
        black += pixel(rgba, L.width_px, x, y) == 0x000000u;
    }
    assert_true(black > 0);
    free(rgba);
}

/* Long x labels (a map 1e9 units from its origin): the last one, centred
 * on its tick at the map's right edge, reaches half its width past the
 * map. It used to run under the legend's swatches; every label pixel must
 * now lie left of the legend's first blocked-colour pixel. */
static void test_x_labels_clear_legend(void **state)
{
    imoabc_scene_t sc;
    imoabc_scene_layout_t L;
    uint8_t *rgba;
    int32_t x, y, s = 2, label_right = -1, swatch_left = -1;
    int32_t map_right, band_top;
    (void)state;
    build_grid();
    grid.origin_x = 1000000000.0;
    imoabc_scene_init(&sc, &grid);
    rgba = render_scene(&sc, 1000, &L);
    map_right = (int32_t)ceil(L.map_x0_px + GW * grid.resolution * L.px_per_unit) + s;
    band_top = (int32_t)floor(L.map_y0_px + GH * grid.resolution * L.px_per_unit) + 7 * s;
    for (y = band_top; y < band_top + 7 * s && y < L.height_px; y++) {
        for (x = map_right + 1; x < L.width_px; x++) {
            if (pixel(rgba, L.width_px, x, y) == 0x000000u && x > label_right) {
                label_right = x;
            }
        }
    }
    for (y = 0; y < L.height_px; y++) {
        for (x = map_right + 1; x < L.width_px; x++) {
            if (pixel(rgba, L.width_px, x, y) == IMOABC_RENDER_RGB_BLOCKED &&
                (swatch_left < 0 || x < swatch_left)) {
                swatch_left = x;
            }
        }
    }
    assert_true(label_right > map_right); /* the label does reach past the map */
    assert_true(swatch_left > 0);
    assert_true(label_right < swatch_left);
    free(rgba);
}

/* A curve's kept corner (the robot stops and turns in place there) is
 * marked on the map and explained in the legend: with one sample flagged
 * IMOABC_SAMPLE_KEPT the image differs from the same scene without the
 * flag at that sample on the map, and beside the map, where the legend
 * gains its row. */
static void test_kept_corner_legend(void **state)
{
    static imoabc_sample_t samples[2][4];
    imoabc_curve_t curves[2];
    imoabc_scene_t sc;
    imoabc_scene_layout_t L0, L1;
    uint8_t *plain, *kept;
    int32_t i, k, x, y, legend_diff = 0;
    double map_right;
    (void)state;
    scene_full(&sc);
    memset(curves, 0, sizeof curves);
    for (i = 0; i < 2; i++) {
        for (k = 0; k < paths[i].count; k++) {
            memset(&samples[i][k], 0, sizeof samples[i][k]);
            samples[i][k].x = paths[i].pt[k].x;
            samples[i][k].y = paths[i].pt[k].y;
        }
        curves[i].sample = samples[i];
        curves[i].count = paths[i].count;
        curves[i].capacity = 4;
        curves[i].obj = paths[i].obj;
    }
    sc.curves = curves;
    plain = render_scene(&sc, 1000, &L0);
    samples[1][1].flags = IMOABC_SAMPLE_KEPT; /* the knee's corner at (20, 110) */
    kept = render_scene(&sc, 1000, &L1);
    assert_int_equal(L0.width_px, L1.width_px);
    assert_true(L1.height_px >= L0.height_px);
    {
        /* The mark: an outlined square of 6 px a side at 1000 px around
         * the corner, drawn over the path there. */
        double cx = L1.map_x0_px + (20.0 - grid.origin_x) * L1.px_per_unit;
        double cy = L1.map_y0_px + (grid.origin_y + GH * grid.resolution - 110.0) * L1.px_per_unit;
        int32_t mark_diff = 0;
        for (y = (int32_t)cy - 10; y <= (int32_t)cy + 10; y++) {
            for (x = (int32_t)cx - 10; x <= (int32_t)cx + 10; x++) {
                mark_diff += pixel(plain, L0.width_px, x, y) != pixel(kept, L1.width_px, x, y);
            }
        }
        assert_true(mark_diff > 10);
    }
    map_right = L1.map_x0_px + GW * grid.resolution * L1.px_per_unit;
    for (y = 0; y < L0.height_px; y++) {
        for (x = (int32_t)map_right + 20; x < L0.width_px; x++) {
            legend_diff += pixel(plain, L0.width_px, x, y) != pixel(kept, L1.width_px, x, y);
        }
    }
    assert_true(legend_diff > 50);
    free(plain);
    free(kept);
}

static void test_scene_pixels(void **state)
{
    imoabc_scene_t sc;
    imoabc_scene_layout_t L;
    uint8_t *rgba;
    uint32_t half;
    (void)state;
    scene_full(&sc);
    rgba = render_scene(&sc, 1000, &L);
    assert_int_equal(L.width_px, 1000);
    /* Blocked cell (19, 5), centre (107.5, 47.5). */
    assert_int_equal(world_pixel(rgba, &L, 107.5, 47.5), IMOABC_RENDER_RGB_BLOCKED);
    /* A free cell of cost 0: (6, 14), centre (42.5, 92.5). */
    assert_int_equal(world_pixel(rgba, &L, 42.5, 92.5), IMOABC_RENDER_RGB_FREE);
    /* Cost 0.5 halfway from white to 0xE39A5C: (241, 204.5, 173.5). */
    half = (241u << 16) | (205u << 8) | 174u;
    assert_true(close_rgb(world_pixel(rgba, &L, 167.5, 102.5), half, 1));
    /* Start and goal marker centres. */
    assert_int_equal(world_pixel(rgba, &L, 20.0, 45.0), IMOABC_RENDER_RGB_START);
    assert_int_equal(world_pixel(rgba, &L, 190.0, 45.0), IMOABC_RENDER_RGB_GOAL);
    /* The shorter path gets the shortest end of the ramp: midpoint of its
     * second segment, (142.5, 70). */
    assert_int_equal(world_pixel(rgba, &L, 142.5, 70.0), IMOABC_RENDER_RGB_SHORTEST);
    /* The knee is the longer path: safest colour at its core... */
    assert_int_equal(world_pixel(rgba, &L, 105.0, 110.0), IMOABC_RENDER_RGB_SAFEST);
    /* ...and a black outline 2 scale units (s = 2 at 1000 px) off its axis:
     * 4 px above the core's centre line. */
    {
        double px = L.map_x0_px + (105.0 - 10.0) * L.px_per_unit;
        double py = L.map_y0_px + (120.0 - 110.0) * L.px_per_unit - 4.0;
        assert_int_equal(pixel(rgba, L.width_px, (int32_t)floor(px), (int32_t)floor(py)),
                         IMOABC_RENDER_RGB_OUTLINE);
    }
    free(rgba);
}

static void test_paths_clipped_to_map(void **state)
{
    imoabc_scene_t sc;
    imoabc_scene_layout_t L;
    uint8_t *rgba;
    double x1, py;
    (void)state;
    scene_full(&sc);
    sc.has_start = sc.has_goal = 0;
    sc.knee = -1;
    sc.path_count = 1;
    /* A path that leaves the map on the right (map x ends at 210). */
    paths[0].count = 2;
    paths[0].pt[0].x = 150.0;
    paths[0].pt[0].y = 92.5;
    paths[0].pt[1].x = 400.0;
    paths[0].pt[1].y = 92.5;
    rgba = render_scene(&sc, 1000, &L);
    assert_int_equal(world_pixel(rgba, &L, 180.0, 92.5), IMOABC_RENDER_RGB_SHORTEST);
    /* Beyond the frame (2 px wide at s = 2) and before the legend: background. */
    x1 = L.map_x0_px + 200.0 * L.px_per_unit;
    py = L.map_y0_px + (120.0 - 92.5) * L.px_per_unit;
    assert_int_equal(pixel(rgba, L.width_px, (int32_t)x1 + 5, (int32_t)floor(py)),
                     IMOABC_RENDER_RGB_BACKGROUND);
    free(rgba);
}

static void test_layout_frame(void **state)
{
    imoabc_scene_t sc;
    imoabc_scene_layout_t L;
    uint8_t *rgba;
    int32_t x0, y0, x1, y1, midy;
    (void)state;
    scene_full(&sc);
    sc.path_count = 0;
    sc.knee = -1;
    sc.has_start = sc.has_goal = 0;
    rgba = render_scene(&sc, 800, &L);
    /* The map keeps its 2:1 aspect. */
    x0 = (int32_t)L.map_x0_px;
    y0 = (int32_t)L.map_y0_px;
    x1 = (int32_t)lround(L.map_x0_px + 200.0 * L.px_per_unit);
    y1 = (int32_t)lround(L.map_y0_px + 100.0 * L.px_per_unit);
    assert_true(fabs((double)(x1 - x0) - 2.0 * (double)(y1 - y0)) <= 2.0);
    assert_true(x1 < L.width_px && y1 < L.height_px);
    /* Row through free cells (world y 92.5): first map pixel is free, the
     * one left of it is the black frame; same at the right edge. */
    midy = (int32_t)floor(L.map_y0_px + (120.0 - 92.5) * L.px_per_unit);
    assert_int_equal(pixel(rgba, L.width_px, x0, midy), IMOABC_RENDER_RGB_FREE);
    assert_int_equal(pixel(rgba, L.width_px, x0 - 1, midy), 0x000000u);
    assert_int_equal(pixel(rgba, L.width_px, x1 - 1, midy), IMOABC_RENDER_RGB_FREE);
    assert_int_equal(pixel(rgba, L.width_px, x1, midy), 0x000000u);
    /* Bottom edge under a wall cell (world x 107.5): blocked, then frame. */
    assert_int_equal(pixel(rgba, L.width_px, (int32_t)floor(L.map_x0_px + 97.5 * L.px_per_unit),
                           y1 - 1),
                     IMOABC_RENDER_RGB_BLOCKED);
    assert_int_equal(pixel(rgba, L.width_px, (int32_t)floor(L.map_x0_px + 97.5 * L.px_per_unit),
                           y1),
                     0x000000u);
    free(rgba);
}

static void test_small_image_and_trajectory(void **state)
{
    imoabc_scene_t sc;
    imoabc_scene_layout_t L;
    imoabc_pose_t poses[21];
    uint8_t *rgba;
    int32_t i;
    uint32_t tint;
    (void)state;
    scene_full(&sc);
    sc.path_count = 0;
    sc.knee = -1;
    /* Drive along y = 100 from x = 20 to 60, facing +x. */
    for (i = 0; i < 21; i++) {
        poses[i].x = 20.0 + 2.0 * i;
        poses[i].y = 100.0;
        poses[i].theta_rad = 0.0;
    }
    sc.poses = poses;
    sc.pose_count = 21;
    sc.footprint_length = 8.0;
    sc.footprint_width = 6.0;
    sc.footprint_every = 10;
    rgba = render_scene(&sc, 400, &L); /* text scale 1 */
    assert_int_equal(L.width_px, 400);
    /* On the trajectory between two poses. */
    assert_int_equal(world_pixel(rgba, &L, 31.0, 100.0), IMOABC_RENDER_RGB_ROBOT);
    /* Inside the footprint at pose 10 (x 36..44, y 97..103), off the line
     * and away from its heading tick: translucent robot colour over free. */
    tint = 0;
    {
        double a = 48.0 / 255.0;
        uint32_t r = (uint32_t)lround(255.0 * (1 - a) + 0xD8 * a);
        uint32_t g = (uint32_t)lround(255.0 * (1 - a) + 0x1B * a);
        uint32_t b = (uint32_t)lround(255.0 * (1 - a) + 0x60 * a);
        tint = (r << 16) | (g << 8) | b;
    }
    assert_true(close_rgb(world_pixel(rgba, &L, 38.0, 101.8), tint, 2));
    /* Outside every box, a free cell stays free. */
    assert_int_equal(world_pixel(rgba, &L, 80.0, 100.0), IMOABC_RENDER_RGB_FREE);
    free(rgba);
}

/* Read a PNG back with libpng's simplified API into RGB. */
static uint8_t *read_png(const char *path, int32_t *w, int32_t *h)
{
    png_image img;
    uint8_t *buf;
    memset(&img, 0, sizeof img);
    img.version = PNG_IMAGE_VERSION;
    if (!png_image_begin_read_from_file(&img, path)) {
        return NULL;
    }
    img.format = PNG_FORMAT_RGB;
    buf = malloc(PNG_IMAGE_SIZE(img));
    if (buf == NULL || !png_image_finish_read(&img, NULL, buf, 0, NULL)) {
        free(buf);
        png_image_free(&img);
        return NULL;
    }
    *w = (int32_t)img.width;
    *h = (int32_t)img.height;
    return buf;
}

static uint8_t *slurp(const char *path, long *n)
{
    FILE *fp = fopen(path, "rb");
    uint8_t *buf;
    if (fp == NULL) {
        return NULL;
    }
    fseek(fp, 0, SEEK_END);
    *n = ftell(fp);
    fseek(fp, 0, SEEK_SET);
    buf = malloc((size_t)*n);
    if (buf != NULL && fread(buf, 1, (size_t)*n, fp) != (size_t)*n) {
        free(buf);
        buf = NULL;
    }
    fclose(fp);
    return buf;
}

static void test_png_roundtrip_and_determinism(void **state)
{
    imoabc_scene_t sc;
    imoabc_scene_layout_t L;
    char a[600], b[600];
    imoabc_error_t err;
    uint8_t *rgba, *rgb, *fa, *fb;
    int32_t w = 0, h = 0, i;
    long na = 0, nb = 0;
    (void)state;
    scene_full(&sc);
    out_path(a, sizeof a, "render-a.png");
    out_path(b, sizeof b, "render-b.png");
    assert_int_equal(imoabc_render_plan_png(a, &grid, sc.start, sc.goal, paths, 2, 1, "t", NULL, 640,
                                            &err),
                     IMOABC_OK);
    assert_int_equal(imoabc_render_plan_png(b, &grid, sc.start, sc.goal, paths, 2, 1, "t", NULL, 640,
                                            &err),
                     IMOABC_OK);
    fa = slurp(a, &na);
    fb = slurp(b, &nb);
    assert_non_null(fa);
    assert_non_null(fb);
    assert_int_equal(na, nb);
    assert_memory_equal(fa, fb, (size_t)na);
    free(fa);
    free(fb);
    /* The file holds exactly the pixels the RGBA call gives. */
    sc.title = "t";
    rgba = render_scene(&sc, 640, &L);
    rgb = read_png(a, &w, &h);
    assert_non_null(rgb);
    assert_int_equal(w, L.width_px);
    assert_int_equal(h, L.height_px);
    for (i = 0; i < w * h; i++) {
        assert_int_equal(rgb[3 * i], rgba[4 * i]);
        assert_int_equal(rgb[3 * i + 1], rgba[4 * i + 1]);
        assert_int_equal(rgb[3 * i + 2], rgba[4 * i + 2]);
        assert_int_equal(rgba[4 * i + 3], 255);
    }
    free(rgb);
    free(rgba);
    remove(a);
    remove(b);
}

static void test_front_pixels(void **state)
{
    imoabc_objectives_t a[3] = {{460.0, 30.0}, {500.0, 12.0}, {600.0, 3.0}};
    imoabc_objectives_t b[2] = {{480.0, 35.0}, {650.0, 8.0}};
    imoabc_objectives_t ideal = {400.0, 0.0}, nadir = {700.0, 40.0};
    imoabc_front_series_t s[2] = {{"IMO-ABC", a, 3, 1}, {"NSGA-II", b, 2, -1}};
    imoabc_plot_frame_t F;
    imoabc_error_t err;
    uint8_t *rgba;
    size_t len;
    double px, py, sx, sy;
    (void)state;
    assert_int_equal(imoabc_render_front_frame(s, 2, &ideal, &nadir, 1000, &F, &err),
                     IMOABC_OK);
    assert_int_equal(F.width_px, 1000);
    assert_int_equal(F.height_px, 750);
    /* Axes span the fronts (not the far reference points), on round numbers. */
    assert_true(F.x_min <= 460.0 && F.x_max >= 650.0 && F.y_min <= 3.0 && F.y_max >= 35.0);
    assert_true(F.x_min > 400.0 || F.x_max < 700.0);
    assert_true(fabs(F.x_min / 50.0 - floor(F.x_min / 50.0 + 0.5)) < 1e-9);
    assert_true(F.y_min >= 0.0); /* objectives are >= 0: no negative axis */
    len = (size_t)F.width_px * (size_t)F.height_px * 4;
    rgba = malloc(len);
    assert_non_null(rgba);
    assert_int_equal(imoabc_render_front_rgba(s, 2, &ideal, &nadir, "fronts", NULL, 1000, rgba, len,
                                              &err),
                     IMOABC_OK);
    sx = (F.box_x1_px - F.box_x0_px) / (F.x_max - F.x_min);
    sy = (F.box_y1_px - F.box_y0_px) / (F.y_max - F.y_min);
    /* Series 0 is blue 0x0072B2 (Okabe-Ito), series 1 vermilion 0xD55E00. */
    px = F.box_x0_px + (600.0 - F.x_min) * sx;
    py = F.box_y1_px - (3.0 - F.y_min) * sy;
    assert_int_equal(pixel(rgba, 1000, (int32_t)floor(px), (int32_t)floor(py)), 0x0072B2u);
    px = F.box_x0_px + (650.0 - F.x_min) * sx;
    py = F.box_y1_px - (8.0 - F.y_min) * sy;
    assert_int_equal(pixel(rgba, 1000, (int32_t)floor(px), (int32_t)floor(py)), 0xD55E00u);
    /* The knee (500, 12) wears a black ring 8 scale units (16 px) out. */
    px = F.box_x0_px + (500.0 - F.x_min) * sx;
    py = F.box_y1_px - (12.0 - F.y_min) * sy;
    assert_int_equal(pixel(rgba, 1000, (int32_t)floor(px + 16.5), (int32_t)floor(py)), 0u);
    /* The ideal point (400, 0) lies left of the axes: its cross sits on the
     * frame at (x_min, 0), grey for "off scale". */
    assert_true(F.x_min > 400.0 && F.y_min == 0.0);
    px = F.box_x0_px;
    py = F.box_y1_px;
    assert_int_equal(pixel(rgba, 1000, (int32_t)floor(px), (int32_t)floor(py) - 1), 0x8C8C8Cu);
    free(rgba);
}

/* Bounding box of the pixels where two images of one size differ; returns
 * how many differ. */
static long diff_box(const uint8_t *a, const uint8_t *b, int32_t w, int32_t h, int32_t *x0,
                     int32_t *y0, int32_t *x1, int32_t *y1)
{
    long n = 0;
    int32_t x, y;
    *x0 = w;
    *y0 = h;
    *x1 = -1;
    *y1 = -1;
    for (y = 0; y < h; y++) {
        for (x = 0; x < w; x++) {
            if (pixel(a, w, x, y) != pixel(b, w, x, y)) {
                n++;
                *x0 = x < *x0 ? x : *x0;
                *y0 = y < *y0 ? y : *y0;
                *x1 = x > *x1 ? x : *x1;
                *y1 = y > *y1 ? y : *y1;
            }
        }
    }
    return n;
}

/* The unit a map is in is named in the map image's legend and on the front
 * plot's length axis, and only there; no unit means "map units". */
static void test_units_labels(void **state)
{
    imoabc_scene_t sc;
    imoabc_scene_layout_t L;
    imoabc_objectives_t a[2] = {{460.0, 30.0}, {600.0, 3.0}};
    imoabc_front_series_t fs[1] = {{"IMO-ABC", a, 2, 0}};
    imoabc_plot_frame_t F;
    uint8_t *none, *named, *metres;
    imoabc_error_t err;
    size_t len;
    int32_t x0, y0, x1, y1;
    (void)state;
    scene_full(&sc);
    none = render_scene(&sc, 800, &L);
    sc.units = "map units";
    named = render_scene(&sc, 800, &L);
    sc.units = "m";
    metres = render_scene(&sc, 800, &L);
    assert_int_equal(diff_box(none, named, L.width_px, L.height_px, &x0, &y0, &x1, &y1), 0);
    assert_true(diff_box(none, metres, L.width_px, L.height_px, &x0, &y0, &x1, &y1) > 0);
    /* Right of the map, in the legend's column, below its other rows. */
    assert_true((double)x0 > L.map_x0_px + (double)GW * grid.resolution * L.px_per_unit);
    assert_true(y0 > L.height_px / 4);
    free(none);
    free(named);
    free(metres);

    assert_int_equal(imoabc_render_front_frame(fs, 1, NULL, NULL, 800, &F, &err),
                     IMOABC_OK);
    len = (size_t)F.width_px * (size_t)F.height_px * 4;
    none = malloc(len);
    named = malloc(len);
    metres = malloc(len);
    assert_true(none != NULL && named != NULL && metres != NULL);
    assert_int_equal(imoabc_render_front_rgba(fs, 1, NULL, NULL, "f", NULL, 800, none, len, &err),
                     IMOABC_OK);
    assert_int_equal(imoabc_render_front_rgba(fs, 1, NULL, NULL, "f", "map units", 800, named,
                                              len, &err),
                     IMOABC_OK);
    assert_int_equal(imoabc_render_front_rgba(fs, 1, NULL, NULL, "f", "m", 800, metres, len, &err),
                     IMOABC_OK);
    assert_int_equal(diff_box(none, named, F.width_px, F.height_px, &x0, &y0, &x1, &y1), 0);
    assert_true(diff_box(none, metres, F.width_px, F.height_px, &x0, &y0, &x1, &y1) > 0);
    /* Below the axes box and its tick labels: the length axis's title. */
    assert_true((double)y0 > F.box_y1_px);
    assert_true((double)x0 > F.box_x0_px && (double)x1 < F.box_x1_px);
    free(none);
    free(named);
    free(metres);
}

/* Pixels of exactly rgb right of the map (the legend's column). */
static long legend_pixels(const uint8_t *rgba, const imoabc_scene_layout_t *L, uint32_t rgb)
{
    int32_t x, y, x0 = (int32_t)(L->map_x0_px + (double)GW * grid.resolution * L->px_per_unit) + 2;
    long n = 0;
    for (y = 0; y < L->height_px; y++) {
        for (x = x0; x < L->width_px; x++) {
            n += pixel(rgba, L->width_px, x, y) == rgb;
        }
    }
    return n;
}

/* Cells blocked only by the robot's radius get a legend swatch of their
 * colour, and only when the map has some. */
static void test_robot_cells_legend(void **state)
{
    imoabc_scene_t sc;
    imoabc_scene_layout_t L;
    uint8_t *rgba;
    long without, with;
    (void)state;
    scene_full(&sc);
    rgba = render_scene(&sc, 800, &L);
    without = legend_pixels(rgba, &L, IMOABC_RENDER_RGB_ROBOT_CELL);
    free(rgba);
    blk[5 * GW + 17] = IMOABC_CELL_ROBOT; /* next to the wall */
    rgba = render_scene(&sc, 800, &L);
    with = legend_pixels(rgba, &L, IMOABC_RENDER_RGB_ROBOT_CELL);
    free(rgba);
    blk[5 * GW + 17] = 0;
    assert_int_equal(without, 0);
    assert_true(with >= 100); /* a swatch of 24 x 9 scale units at least */
}

static void test_hv_pixels(void **state)
{
    double hv[2 * 11];
    imoabc_hv_series_t s = {"IMO-ABC", hv, 2, 11};
    imoabc_plot_frame_t F;
    char png[600];
    imoabc_error_t err;
    uint8_t *rgba;
    size_t len;
    int32_t i, w = 0, h = 0;
    double px, py;
    (void)state;
    /* Two runs 0.4 and 0.6 everywhere: mean 0.5, sd 0.1414. */
    for (i = 0; i < 11; i++) {
        hv[i] = 0.4;
        hv[11 + i] = 0.6;
    }
    assert_int_equal(imoabc_render_hv_frame(&s, 1, 1000, &F, &err), IMOABC_OK);
    assert_true(F.x_min <= 0.0 && F.x_max >= 10.0);
    assert_true(F.y_min >= 0.0 && F.y_max <= 1.0);
    len = (size_t)F.width_px * (size_t)F.height_px * 4;
    rgba = malloc(len);
    assert_non_null(rgba);
    assert_int_equal(imoabc_render_hv_rgba(&s, 1, "hv", 1000, rgba, len, &err),
                     IMOABC_OK);
    px = F.box_x0_px + (5.0 - F.x_min) / (F.x_max - F.x_min) * (F.box_x1_px - F.box_x0_px);
    py = F.box_y1_px - (0.5 - F.y_min) / (F.y_max - F.y_min) * (F.box_y1_px - F.box_y0_px);
    assert_int_equal(pixel(rgba, 1000, (int32_t)floor(px), (int32_t)floor(py)), 0x0072B2u);
    /* Inside the band (mean + 0.1), off the line: the blue tinted at 64/255. */
    py = F.box_y1_px - (0.6 - F.y_min) / (F.y_max - F.y_min) * (F.box_y1_px - F.box_y0_px);
    {
        double a = 64.0 / 255.0;
        uint32_t r = (uint32_t)lround(255.0 * (1 - a) + 0x00 * a);
        uint32_t g = (uint32_t)lround(255.0 * (1 - a) + 0x72 * a);
        uint32_t b = (uint32_t)lround(255.0 * (1 - a) + 0xB2 * a);
        uint32_t got = pixel(rgba, 1000, (int32_t)floor(px), (int32_t)floor(py));
        /* A light grid line may run there; accept either the tint or tinted grey. */
        assert_true(close_rgb(got, (r << 16) | (g << 8) | b, 3) ||
                    close_rgb(got, 0xACC6DCu, 12));
    }
    free(rgba);
    out_path(png, sizeof png, "render-hv.png");
    assert_int_equal(imoabc_render_hv_png(png, &s, 1, NULL, 500, &err), IMOABC_OK);
    rgba = read_png(png, &w, &h);
    assert_non_null(rgba);
    assert_int_equal(w, 500);
    assert_int_equal(h, 375);
    free(rgba);
    remove(png);
}

/* Line panels: two stacked, the PNG twice as tall as a panel; a
 * horizontal line at y = 2 over x in [0, 10] is drawn in the first series'
 * colour in the middle of the first panel's box; every error. */
static void test_lines_pixels(void **state)
{
    static const double x[3] = {0.0, 5.0, 10.0}, y[3] = {2.0, 2.0, 2.0};
    static const double y2[3] = {0.0, 1.0, 3.0};
    imoabc_line_series_t a[2] = {{"flat", x, y, 3}, {"rising", x, y2, 3}};
    imoabc_line_series_t b[1] = {{"other", x, y2, 3}};
    imoabc_line_panel_t p[2] = {{"lines", "t (s)", "w (rad/s)", a, 2},
                                {NULL, "t (s)", "e (mm)", b, 1}};
    imoabc_error_t err;
    char png[600];
    uint8_t *rgba;
    size_t len = imoabc_render_lines_bytes(2, 800);
    int32_t w = 0, h = 0, row, found = 0;
    double bad = NAN;
    (void)state;
    assert_int_equal(len, (size_t)800 * 600 * 2 * 4);
    rgba = malloc(len);
    assert_non_null(rgba);
    assert_int_equal(imoabc_render_lines_rgba(p, 2, 800, rgba, len, &err), IMOABC_OK);
    /* In the middle column of the first panel the flat line's blue is
     * found (the rising one, orange, crosses there too). */
    for (row = 0; row < 600; row++) {
        uint32_t c = pixel(rgba, 800, 400, row);
        /* blue well above red: the line (anti-aliased), not grey or white */
        found |= (int32_t)(c & 0xFFu) - (int32_t)(c >> 16) > 80;
    }
    assert_true(found);
    assert_int_equal(imoabc_render_lines_rgba(p, 2, 800, rgba, len - 1, &err), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_render_lines_rgba(p, 0, 800, rgba, len, &err), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_render_lines_rgba(NULL, 1, 800, rgba, len, &err), IMOABC_ERR_INVAL);
    a[0].count = 1;
    assert_int_equal(imoabc_render_lines_rgba(p, 1, 800, rgba, len, &err), IMOABC_ERR_INVAL);
    a[0].count = 3;
    a[0].y = &bad;
    a[0].count = 1;
    assert_int_equal(imoabc_render_lines_rgba(p, 1, 800, rgba, len, &err), IMOABC_ERR_INVAL);
    a[0].y = y;
    a[0].count = 3;
    p[0].n_series = IMOABC_RENDER_MAX_SERIES + 1;
    assert_int_equal(imoabc_render_lines_rgba(p, 1, 800, rgba, len, &err), IMOABC_ERR_CAPACITY);
    p[0].n_series = 2;
    assert_int_equal(imoabc_render_lines_bytes(0, 800), 0);
    free(rgba);
    out_path(png, sizeof png, "render-lines.png");
    assert_int_equal(imoabc_render_lines_png(png, p, 2, 600, &err), IMOABC_OK);
    rgba = read_png(png, &w, &h);
    assert_non_null(rgba);
    assert_int_equal(w, 600);
    assert_int_equal(h, 900);
    free(rgba);
    remove(png);
}

static void test_render_errors(void **state)
{
    imoabc_scene_t sc;
    imoabc_scene_layout_t L;
    imoabc_objectives_t a[2] = {{1.0, 2.0}, {2.0, 1.0}}, bad[1] = {{NAN, 1.0}};
    imoabc_front_series_t s[IMOABC_RENDER_MAX_SERIES + 1];
    imoabc_hv_series_t hs;
    double hv[4] = {0.1, 0.2, 0.3, 1.5};
    uint8_t small[16];
    char png[600];
    imoabc_error_t err;
    int32_t i;
    (void)state;
    scene_full(&sc);
    /* Zero, tiny and huge sizes. */
    assert_int_equal(imoabc_render_scene_layout(&sc, 0, &L, &err), IMOABC_ERR_INVAL);
    assert_non_null(strstr(text(&err), "width"));
    assert_int_equal(imoabc_render_scene_layout(&sc, 100, &L, &err), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_render_scene_layout(&sc, IMOABC_RENDER_MAX_DIM_PX + 1, &L, &err),
                     IMOABC_ERR_INVAL);
    /* No scene, no grid, empty grid, bad knee, bad path, NaN pose. */
    assert_int_equal(imoabc_render_scene_layout(NULL, 800, &L, &err), IMOABC_ERR_INVAL);
    sc.grid = NULL;
    assert_int_equal(imoabc_render_scene_png("x.png", &sc, 800, &err),
                     IMOABC_ERR_INVAL);
    scene_full(&sc);
    grid.width = 0;
    assert_int_equal(imoabc_render_scene_layout(&sc, 800, &L, &err), IMOABC_ERR_INVAL);
    scene_full(&sc);
    sc.knee = 2;
    assert_int_equal(imoabc_render_scene_layout(&sc, 800, &L, &err), IMOABC_ERR_INVAL);
    assert_non_null(strstr(text(&err), "knee"));
    scene_full(&sc);
    paths[0].count = 1;
    assert_int_equal(imoabc_render_scene_layout(&sc, 800, &L, &err), IMOABC_ERR_INVAL);
    scene_full(&sc);
    paths[1].pt[2].y = NAN;
    assert_int_equal(imoabc_render_scene_layout(&sc, 800, &L, &err), IMOABC_ERR_INVAL);
    scene_full(&sc);
    sc.pose_count = 3;
    assert_int_equal(imoabc_render_scene_layout(&sc, 800, &L, &err), IMOABC_ERR_INVAL);
    scene_full(&sc);
    sc.footprint_width = -1.0;
    assert_int_equal(imoabc_render_scene_layout(&sc, 800, &L, &err), IMOABC_ERR_INVAL);
    scene_full(&sc);
    sc.start.x = INFINITY;
    assert_int_equal(imoabc_render_scene_layout(&sc, 800, &L, &err), IMOABC_ERR_INVAL);
    /* Buffer too small. */
    scene_full(&sc);
    assert_int_equal(imoabc_render_scene_rgba(&sc, 800, small, sizeof small, &err),
                     IMOABC_ERR_NOMEM);
    assert_int_equal(imoabc_render_scene_rgba(&sc, 800, NULL, (size_t)1 << 30, &err),
                     IMOABC_ERR_INVAL);
    /* Unwritable PNG: a directory that does not exist. */
    out_path(png, sizeof png, "no-such-dir/x.png");
    assert_int_equal(imoabc_render_scene_png(png, &sc, 400, &err), IMOABC_ERR_IO);
    assert_non_null(strstr(text(&err), "no-such-dir"));
    assert_int_equal(imoabc_render_scene_png("", &sc, 400, &err), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_render_scene_png(NULL, &sc, 400, NULL), IMOABC_ERR_INVAL);

    /* Fronts: none, empty, NaN, bad knee, too many, zero size. */
    for (i = 0; i <= IMOABC_RENDER_MAX_SERIES; i++) {
        s[i].name = "s";
        s[i].pts = a;
        s[i].count = 2;
        s[i].knee = -1;
    }
    assert_int_equal(imoabc_render_front_png(png, NULL, 0, NULL, NULL, NULL, NULL, 800, &err),
                     IMOABC_ERR_INVAL);
    s[0].count = 0;
    assert_int_equal(imoabc_render_front_png(png, s, 1, NULL, NULL, NULL, NULL, 800, &err),
                     IMOABC_ERR_INVAL);
    assert_non_null(strstr(text(&err), "empty"));
    s[0].count = 2;
    s[0].knee = 2;
    assert_int_equal(imoabc_render_front_png(png, s, 1, NULL, NULL, NULL, NULL, 800, &err),
                     IMOABC_ERR_INVAL);
    s[0].knee = -1;
    s[1].pts = bad;
    s[1].count = 1;
    assert_int_equal(imoabc_render_front_png(png, s, 2, NULL, NULL, NULL, NULL, 800, &err),
                     IMOABC_ERR_INVAL);
    s[1].pts = a;
    s[1].count = 2;
    assert_int_equal(imoabc_render_front_png(png, s, IMOABC_RENDER_MAX_SERIES + 1, NULL, NULL,
                                             NULL, NULL, 800, &err),
                     IMOABC_ERR_CAPACITY);
    assert_int_equal(imoabc_render_front_png(png, s, 1, NULL, NULL, NULL, NULL, 0, &err),
                     IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_render_front_png(png, s, 1, bad, NULL, NULL, NULL, 800, &err),
                     IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_render_front_rgba(s, 1, NULL, NULL, NULL, NULL, 800, small, sizeof small,
                                              &err),
                     IMOABC_ERR_NOMEM);
    /* Finite values beyond the plot's range: their axis spans overflowed
     * to NaN. Refused, as are such an ideal or nadir. */
    {
        imoabc_objectives_t huge[2] = {{1e308, -1e308}, {-1e308, 1e308}};
        imoabc_objectives_t far_ideal = {2e15, 0.0};
        imoabc_front_series_t hs1 = {"huge", huge, 2, -1};
        imoabc_plot_frame_t fr;
        assert_int_equal(imoabc_render_front_frame(&hs1, 1, NULL, NULL, 800, &fr, &err),
                         IMOABC_ERR_INVAL);
        assert_non_null(strstr(text(&err), "within"));
        assert_int_equal(imoabc_render_front_frame(s, 1, &far_ideal, NULL, 800, &fr, &err),
                         IMOABC_ERR_INVAL);
        huge[0].length = IMOABC_RENDER_MAX_VALUE;
        huge[0].safety = 0.0;
        huge[1].length = -IMOABC_RENDER_MAX_VALUE;
        huge[1].safety = IMOABC_RENDER_MAX_VALUE;
        assert_int_equal(imoabc_render_front_frame(&hs1, 1, NULL, NULL, 800, &fr, &err),
                         IMOABC_OK);
        assert_true(isfinite(fr.x_min) && isfinite(fr.x_max) && fr.x_max > fr.x_min);
    }
    /* No buffer at all is a bad argument, whatever length comes with it. */
    assert_int_equal(imoabc_render_front_rgba(s, 1, NULL, NULL, NULL, NULL, 800, NULL,
                                              (size_t)1 << 30, &err),
                     IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_render_front_png(png, s, 1, NULL, NULL, NULL, NULL, 800, &err),
                     IMOABC_ERR_IO);
    /* Hv: out of range, too few iterations, too many series. */
    hs.name = "x";
    hs.hv = hv;
    hs.runs = 2;
    hs.iterations = 2;
    assert_int_equal(imoabc_render_hv_png(png, &hs, 1, NULL, 800, &err),
                     IMOABC_ERR_INVAL);
    assert_non_null(strstr(text(&err), "outside"));
    hs.runs = 1;
    hs.iterations = 1;
    assert_int_equal(imoabc_render_hv_png(png, &hs, 1, NULL, 800, &err),
                     IMOABC_ERR_INVAL);
    hs.iterations = 3;
    assert_int_equal(imoabc_render_hv_png(png, &hs, IMOABC_RENDER_MAX_SERIES + 1, NULL, 800, &err),
                     IMOABC_ERR_CAPACITY);
    assert_int_equal(imoabc_render_hv_rgba(&hs, 1, NULL, 800, small, sizeof small, &err),
                     IMOABC_ERR_NOMEM);
    assert_int_equal(imoabc_render_hv_rgba(&hs, 1, NULL, 800, NULL, (size_t)1 << 30, &err),
                     IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_render_hv_png(png, &hs, 1, NULL, 800, &err),
                     IMOABC_ERR_IO);
}

static void test_csv_front(void **state)
{
    imoabc_objectives_t o[8];
    int32_t n = -1, k = -2;
    char p[600];
    imoabc_error_t err;
    (void)state;
    data_path(p, sizeof p, "front_ok.csv");
    assert_int_equal(imoabc_render_read_front_csv(p, o, 8, &n, &k, &err), IMOABC_OK);
    assert_int_equal(n, 3);
    assert_int_equal(k, 1);
    assert_true(o[1].length == 484.78 && o[1].safety == 13.35);
    assert_int_equal(imoabc_render_read_front_csv(p, o, 2, &n, &k, &err),
                     IMOABC_ERR_CAPACITY);
    assert_non_null(strstr(text(&err), "front_ok.csv:4:"));
    data_path(p, sizeof p, "front_empty.csv");
    assert_int_equal(imoabc_render_read_front_csv(p, o, 8, &n, &k, &err), IMOABC_OK);
    assert_int_equal(n, 0);
    assert_int_equal(k, -1);
    data_path(p, sizeof p, "front_nan.csv");
    assert_int_equal(imoabc_render_read_front_csv(p, o, 8, &n, &k, &err),
                     IMOABC_ERR_PARSE);
    assert_non_null(strstr(text(&err), "front_nan.csv:3:"));
    data_path(p, sizeof p, "front_header.csv");
    assert_int_equal(imoabc_render_read_front_csv(p, o, 8, &n, &k, &err),
                     IMOABC_ERR_PARSE);
    assert_non_null(strstr(text(&err), ":1:"));
    data_path(p, sizeof p, "front_two_knees.csv");
    assert_int_equal(imoabc_render_read_front_csv(p, o, 8, &n, &k, &err),
                     IMOABC_ERR_PARSE);
    assert_non_null(strstr(text(&err), ":3:"));
    data_path(p, sizeof p, "front_gap.csv");
    assert_int_equal(imoabc_render_read_front_csv(p, o, 8, &n, &k, &err),
                     IMOABC_ERR_PARSE);
    data_path(p, sizeof p, "front_fields.csv");
    assert_int_equal(imoabc_render_read_front_csv(p, o, 8, &n, &k, &err),
                     IMOABC_ERR_PARSE);
    assert_non_null(strstr(text(&err), ":3:"));
    data_path(p, sizeof p, "does-not-exist.csv");
    assert_int_equal(imoabc_render_read_front_csv(p, o, 8, &n, &k, &err),
                     IMOABC_ERR_IO);
    assert_non_null(strstr(text(&err), "does-not-exist.csv"));
    assert_int_equal(imoabc_render_read_front_csv(p, NULL, 8, &n, &k, &err),
                     IMOABC_ERR_INVAL);
    /* A directory opens but cannot be read: an I/O error, not a parse error. */
    assert_int_equal(imoabc_render_read_front_csv("tests/data/render", o, 8, &n, &k, &err),
                     IMOABC_ERR_IO);
}

static void test_csv_paths_and_hv(void **state)
{
    static imoabc_path_t ps[4];
    double hv[16];
    int32_t n = 0, runs = 0, its = 0, i;
    char p[600];
    imoabc_error_t err;
    FILE *fp;
    (void)state;
    data_path(p, sizeof p, "paths_ok.csv");
    assert_int_equal(imoabc_render_read_paths_csv(p, ps, 4, &n, &err), IMOABC_OK);
    assert_int_equal(n, 2);
    assert_int_equal(ps[0].count, 3);
    assert_int_equal(ps[1].count, 4);
    assert_true(ps[1].pt[2].x == 190.0 && ps[1].pt[2].y == 110.0);
    assert_int_equal(imoabc_render_read_paths_csv(p, ps, 1, &n, &err),
                     IMOABC_ERR_CAPACITY);
    assert_non_null(strstr(text(&err), ":5:"));
    data_path(p, sizeof p, "paths_order.csv");
    assert_int_equal(imoabc_render_read_paths_csv(p, ps, 4, &n, &err),
                     IMOABC_ERR_PARSE);
    assert_non_null(strstr(text(&err), ":3:"));
    data_path(p, sizeof p, "paths_single.csv");
    assert_int_equal(imoabc_render_read_paths_csv(p, ps, 4, &n, &err),
                     IMOABC_ERR_PARSE);
    data_path(p, sizeof p, "paths_inf.csv");
    assert_int_equal(imoabc_render_read_paths_csv(p, ps, 4, &n, &err),
                     IMOABC_ERR_PARSE);
    assert_non_null(strstr(text(&err), ":3:"));
    /* One path with more points than a path holds. */
    out_path(p, sizeof p, "render-long.csv");
    fp = fopen(p, "w");
    assert_non_null(fp);
    fprintf(fp, "path,point,x,y\n");
    for (i = 0; i <= IMOABC_MAX_PATH_POINTS; i++) {
        fprintf(fp, "0,%d,%d,1\n", (int)i, (int)i);
    }
    fclose(fp);
    assert_int_equal(imoabc_render_read_paths_csv(p, ps, 4, &n, &err),
                     IMOABC_ERR_CAPACITY);
    remove(p);
    /* A first row that does not start path 0 names the one row that would. */
    out_path(p, sizeof p, "render-first.csv");
    fp = fopen(p, "w");
    assert_non_null(fp);
    fprintf(fp, "path,point,x,y\n1,0,5,5\n");
    fclose(fp);
    assert_int_equal(imoabc_render_read_paths_csv(p, ps, 4, &n, &err),
                     IMOABC_ERR_PARSE);
    assert_non_null(strstr(text(&err), "(expected path 0 point 0)"));
    remove(p);
    assert_int_equal(imoabc_render_read_paths_csv(NULL, ps, 4, &n, &err),
                     IMOABC_ERR_INVAL);

    data_path(p, sizeof p, "hv_ok.csv");
    assert_int_equal(imoabc_render_read_hv_csv(p, hv, 16, &runs, &its, &err),
                     IMOABC_OK);
    assert_int_equal(runs, 2);
    assert_int_equal(its, 3);
    assert_true(hv[4] == 0.4);
    assert_int_equal(imoabc_render_read_hv_csv(p, hv, 5, &runs, &its, &err),
                     IMOABC_ERR_CAPACITY);
    data_path(p, sizeof p, "hv_ragged.csv");
    assert_int_equal(imoabc_render_read_hv_csv(p, hv, 16, &runs, &its, &err),
                     IMOABC_ERR_PARSE);
    data_path(p, sizeof p, "hv_range.csv");
    assert_int_equal(imoabc_render_read_hv_csv(p, hv, 16, &runs, &its, &err),
                     IMOABC_ERR_PARSE);
    assert_non_null(strstr(text(&err), ":3:"));
    data_path(p, sizeof p, "front_ok.csv");
    assert_int_equal(imoabc_render_read_hv_csv(p, hv, 16, &runs, &its, &err),
                     IMOABC_ERR_PARSE);
}

/* ---- imoabc-render on an LCM log (the program, run as a child) ---- */

static void log_event(lcm_eventlog_t *log, const char *channel, const void *data, int len,
                      int64_t t)
{
    lcm_eventlog_event_t ev;
    memset(&ev, 0, sizeof ev);
    ev.timestamp = t;
    ev.channel = (char *)channel;
    ev.channellen = (int32_t)strlen(channel);
    ev.data = (void *)data;
    ev.datalen = len;
    assert_int_equal(lcm_eventlog_write_event(log, &ev), 0);
}

/* Runs the program after the shell words prefix ("" for none); returns its
 * exit status (-1 when it did not exit). */
static int run_render_prefixed(const char *prefix, const char *args)
{
    char cmd[4096];
    int st;
    (void)snprintf(cmd, sizeof cmd, "%s %s/../bin/imoabc-render %s 2>/dev/null", prefix, out_dir,
                   args);
    st = system(cmd);
    return (st != -1 && WIFEXITED(st)) ? WEXITSTATUS(st) : -1;
}

static int run_render(const char *args)
{
    return run_render_prefixed("", args);
}

/* How many files in path's folder have names that start with its name. */
static int count_files_named(const char *path)
{
    char dir[600];
    const char *slash = strrchr(path, '/');
    const char *base = slash != NULL ? slash + 1 : path;
    DIR *d;
    struct dirent *e;
    int n = 0;
    (void)snprintf(dir, sizeof dir, "%.*s", slash != NULL ? (int)(slash - path) : 1,
                   slash != NULL ? path : ".");
    d = opendir(dir);
    assert_non_null(d);
    while ((e = readdir(d)) != NULL) {
        n += strncmp(e->d_name, base, strlen(base)) == 0;
    }
    closedir(d);
    return n;
}

static void write_demo_log(const char *path, int corrupt)
{
    lcm_eventlog_t *log = lcm_eventlog_create(path, "w");
    imoabc_occupancy_map_t m;
    imoabc_robot_state_t rs;
    imoabc_pareto_set_t ps;
    imoabc_pareto_path_t pp;
    static int8_t cells[GW * GH];
    float layers[1] = {0.5f};
    double px[3] = {20, 95, 190}, py[3] = {45, 95, 45};
    uint8_t buf[8192];
    int32_t i, x, y, n;
    assert_non_null(log);
    memset(&m, 0, sizeof m);
    memset(cells, 0, sizeof cells);
    for (y = 0; y <= 11; y++) {
        for (x = 18; x <= 21; x++) {
            cells[y * GW + x] = 100;
        }
    }
    m.width = GW;
    m.height = GH;
    m.resolution = 5.0;
    m.origin_x = 10.0;
    m.origin_y = 20.0;
    m.num_cells = GW * GH;
    m.cells = cells;
    m.num_layers = 1;
    m.layer_cost = layers;
    m.name = (char *)"LogMap";
    n = imoabc_occupancy_map_t_encode(buf, 0, (int)sizeof buf, &m);
    assert_true(n > 0);
    log_event(log, "IMOABC_MAP", buf, n, 1);
    memset(&pp, 0, sizeof pp);
    pp.num_points = 3;
    pp.x = px;
    pp.y = py;
    pp.length = 197.5;
    pp.safety = 9.0;
    memset(&ps, 0, sizeof ps);
    ps.num_paths = 1;
    ps.paths = &pp;
    ps.knee_index = 0;
    ps.follow_index = 0;
    ps.ideal_length = 170.0;
    ps.nadir_length = 400.0;
    ps.nadir_safety = 20.0;
    n = imoabc_pareto_set_t_encode(buf, 0, (int)sizeof buf, &ps);
    assert_true(n > 0);
    log_event(log, "IMOABC_PARETO_SET", buf, n, 2);
    /* The robot drives along y = 110 from x = 30 to 150. */
    for (i = 0; i <= 60; i++) {
        memset(&rs, 0, sizeof rs);
        rs.utime = 1000 * i;
        rs.x = 30.0 + 2.0 * i;
        rs.y = 110.0;
        rs.w1 = 0.5 * i; /* measured wheels, for the tracking outputs */
        rs.w2 = 0.25 * i;
        n = imoabc_robot_state_t_encode(buf, 0, (int)sizeof buf, &rs);
        assert_true(n > 0);
        log_event(log, "IMOABC_ROBOT_STATE", buf, n, 3 + i);
    }
    if (corrupt) {
        /* A state with its fingerprint right and the rest cut short. */
        n = imoabc_robot_state_t_encode(buf, 0, (int)sizeof buf, &rs);
        log_event(log, "IMOABC_ROBOT_STATE", buf, n / 2, 99);
    }
    lcm_eventlog_destroy(log);
}

/* Distance from p to segment a-b, for the tracking check (its own code). */
static double seg_dist(double px, double py, double ax, double ay, double bx, double by)
{
    double dx = bx - ax, dy = by - ay, t = ((px - ax) * dx + (py - ay) * dy) / (dx * dx + dy * dy);
    t = t < 0.0 ? 0.0 : (t > 1.0 ? 1.0 : t);
    return hypot(px - (ax + t * dx), py - (ay + t * dy));
}

/* --tracking-csv and --tracking-png of the demo log: one row per robot
 * state, its time from the first state, the wheels it measured, and its
 * distance from the path the set told it to follow, (20, 45), (95, 95),
 * (190, 45), worked out here; in map units, since the log's map does not
 * say its unit. The corrupt state is skipped. */
static void test_render_tracking(void **state)
{
    char logp[600], csv[600], png[600], args[2048], line[256];
    FILE *f;
    int i = 0;
    uint8_t *rgb;
    int32_t w = 0, h = 0;
    (void)state;
    out_path(logp, sizeof logp, "render-track.lcmlog");
    out_path(csv, sizeof csv, "render-track.csv");
    out_path(png, sizeof png, "render-track.png");
    write_demo_log(logp, 1);
    (void)snprintf(args, sizeof args, "--lcm-log %s --tracking-csv %s --tracking-png %s", logp,
                   csv, png);
    assert_int_equal(run_render(args), 0);
    f = fopen(csv, "r");
    assert_non_null(f);
    assert_non_null(fgets(line, sizeof line, f));
    assert_string_equal(line, "t_s,w1_rad_s,w2_rad_s,cross_track_units\n");
    while (fgets(line, sizeof line, f) != NULL) {
        double t, w1, w2, d, x = 30.0 + 2.0 * i, want;
        assert_int_equal(sscanf(line, "%lf,%lf,%lf,%lf", &t, &w1, &w2, &d), 4);
        want = fmin(seg_dist(x, 110.0, 20.0, 45.0, 95.0, 95.0),
                    seg_dist(x, 110.0, 95.0, 95.0, 190.0, 45.0));
        assert_true(fabs(t - 1e-6 * i) < 1e-9);
        assert_true(fabs(w1 - 0.5 * i) < 1e-9 && fabs(w2 - 0.25 * i) < 1e-9);
        assert_true(fabs(d - want) < 1e-5);
        i++;
    }
    assert_int_equal(fclose(f), 0);
    assert_int_equal(i, 61);
    rgb = read_png(png, &w, &h);
    assert_non_null(rgb);
    assert_int_equal(w, 1000);
    free(rgb);
    /* Without a log there is nothing to plot. */
    (void)snprintf(args, sizeof args, "--tracking-png %s", png);
    assert_int_equal(run_render(args), 2);
    remove(logp);
    remove(csv);
    remove(png);
}

static void test_render_lcm_log(void **state)
{
    char logp[600], bad[600], png[600], args[2048];
    imoabc_scene_t sc;
    imoabc_scene_layout_t L;
    imoabc_pose_t poses[61];
    uint8_t *rgb;
    int32_t w = 0, h = 0, i;
    (void)state;
    out_path(logp, sizeof logp, "render-demo.lcmlog");
    out_path(bad, sizeof bad, "render-bad.lcmlog");
    out_path(png, sizeof png, "render-log.png");
    write_demo_log(logp, 0);
    write_demo_log(bad, 1);
    (void)snprintf(args, sizeof args, "--lcm-log %s --png %s --width 800", logp, png);
    assert_int_equal(run_render(args), 0);
    rgb = read_png(png, &w, &h);
    assert_non_null(rgb);
    /* The same scene through the API gives the layout (title and trajectory
     * present, as the program draws them). */
    build_grid();
    imoabc_scene_init(&sc, &grid);
    for (i = 0; i < 61; i++) {
        poses[i].x = 30.0 + 2.0 * i;
        poses[i].y = 110.0;
        poses[i].theta_rad = 0.0;
    }
    sc.poses = poses;
    sc.pose_count = 61;
    sc.title = "LogMap - robot run";
    assert_int_equal(imoabc_render_scene_layout(&sc, 800, &L, NULL), IMOABC_OK);
    assert_int_equal(w, L.width_px);
    assert_int_equal(h, L.height_px);
    {
        /* RGB pixel at world (x, y). */
#define AT(X, Y)                                                                             \
    ((uint32_t)rgb[3 * ((size_t)floor(L.map_y0_px + (120.0 - (Y)) * L.px_per_unit) * (size_t)w + \
                        (size_t)floor(L.map_x0_px + ((X)-10.0) * L.px_per_unit))] << 16 |     \
     (uint32_t)rgb[3 * ((size_t)floor(L.map_y0_px + (120.0 - (Y)) * L.px_per_unit) * (size_t)w + \
                        (size_t)floor(L.map_x0_px + ((X)-10.0) * L.px_per_unit)) + 1] << 8 |  \
     (uint32_t)rgb[3 * ((size_t)floor(L.map_y0_px + (120.0 - (Y)) * L.px_per_unit) * (size_t)w + \
                        (size_t)floor(L.map_x0_px + ((X)-10.0) * L.px_per_unit)) + 2])
        /* The map came from the log: a wall cell is blocked. */
        assert_int_equal(AT(107.5, 47.5), IMOABC_RENDER_RGB_BLOCKED);
        /* The start marker sits on the first pose (the log's map has none). */
        assert_int_equal(AT(30.0, 110.0), IMOABC_RENDER_RGB_START);
        /* On the trajectory between footprints. */
        assert_int_equal(AT(91.0, 110.0), IMOABC_RENDER_RGB_ROBOT);
        /* The goal marker at the end of the Pareto path. */
        assert_int_equal(AT(190.0, 45.0), IMOABC_RENDER_RGB_GOAL);
#undef AT
    }
    free(rgb);
    /* A corrupt payload is skipped (counted on stderr): the same image as
     * the log without it. */
    {
        char png2[600];
        uint8_t *rgb2;
        int32_t w2 = 0, h2 = 0;
        out_path(png2, sizeof png2, "render-log-bad.png");
        (void)snprintf(args, sizeof args, "--lcm-log %s --png %s --width 800", bad, png2);
        assert_int_equal(run_render(args), 0);
        rgb = read_png(png, &w, &h);
        rgb2 = read_png(png2, &w2, &h2);
        assert_non_null(rgb);
        assert_non_null(rgb2);
        assert_int_equal(w, w2);
        assert_int_equal(h, h2);
        assert_memory_equal(rgb, rgb2, (size_t)w * (size_t)h * 3u);
        free(rgb);
        free(rgb2);
        remove(png2);
    }
    /* A missing log, no output, bad width: errors. */
    (void)snprintf(args, sizeof args, "--lcm-log %s/no-such.lcmlog --png %s", out_dir, png);
    assert_int_equal(run_render(args), 1);
    (void)snprintf(args, sizeof args, "--lcm-log %s", logp);
    assert_int_equal(run_render(args), 2);
    (void)snprintf(args, sizeof args, "--lcm-log %s --png %s --width 0", logp, png);
    assert_int_equal(run_render(args), 2);
    remove(logp);
    remove(bad);
    remove(png);
}

/* Appends an event in LCM's log format by hand, with the payload length
 * it declares (declared, which a damaged log gets wrong) and the bytes it
 * has (len), after the sync word sync (LCM's, or a damaged one). */
static void append_raw_event(const char *path, uint32_t sync, const char *channel,
                             const void *data, uint32_t len, uint32_t declared)
{
    uint8_t h[28];
    uint32_t clen = (uint32_t)strlen(channel), words[7];
    FILE *f = fopen(path, "ab");
    int i;
    assert_non_null(f);
    words[0] = sync;
    words[1] = 0;
    words[2] = 1000; /* event number */
    words[3] = 0;
    words[4] = 5000; /* time */
    words[5] = clen;
    words[6] = declared;
    for (i = 0; i < 7; i++) {
        h[4 * i] = (uint8_t)(words[i] >> 24);
        h[4 * i + 1] = (uint8_t)(words[i] >> 16);
        h[4 * i + 2] = (uint8_t)(words[i] >> 8);
        h[4 * i + 3] = (uint8_t)words[i];
    }
    assert_int_equal(fwrite(h, 1, sizeof h, f), sizeof h);
    assert_int_equal(fwrite(channel, 1, clen, f), clen);
    assert_int_equal(fwrite(data, 1, len, f), len);
    assert_int_equal(fclose(f), 0);
}

/* A damaged log: a last event declaring a 2 GiB payload (it crashed the
 * program inside liblcm), an event with a bad sync word, garbage between
 * events. Each is skipped and counted in one warning; the events around
 * them are drawn (the events read include the good state after the garbage);
 * a FIFO as the log or as a CSV is refused at once. In a folder made here,
 * removed. */
static void test_render_damaged_log(void **state)
{
    char dir[64], logp[128], png[128], errf[128], fifo[128], cmd[2048], text[2048];
    uint8_t buf[512], junk[40];
    imoabc_robot_state_t rs;
    int n, st;
    FILE *f;
    (void)state;

    (void)snprintf(dir, sizeof dir, "/tmp/imoabc-render-XXXXXX");
    assert_non_null(mkdtemp(dir));
    (void)snprintf(logp, sizeof logp, "%s/damaged.lcmlog", dir);
    (void)snprintf(png, sizeof png, "%s/run.png", dir);
    (void)snprintf(errf, sizeof errf, "%s/render.err", dir);
    (void)snprintf(fifo, sizeof fifo, "%s/fifo.lcmlog", dir);
    write_demo_log(logp, 0);
    memset(&rs, 0, sizeof rs);
    rs.x = 170.0;
    rs.y = 110.0;
    n = imoabc_robot_state_t_encode(buf, 0, (int)sizeof buf, &rs);
    assert_true(n > 0);
    /* A state behind a damaged sync word (skipped), garbage, a good state
     * (kept), and a last event declaring 2 GiB with 12 bytes. */
    append_raw_event(logp, 0xEDA1DA00u, "IMOABC_ROBOT_STATE", buf, (uint32_t)n, (uint32_t)n);
    memset(junk, 0x5a, sizeof junk);
    f = fopen(logp, "ab");
    assert_non_null(f);
    assert_int_equal(fwrite(junk, 1, sizeof junk, f), sizeof junk);
    assert_int_equal(fclose(f), 0);
    append_raw_event(logp, 0xEDA1DA01u, "IMOABC_ROBOT_STATE", buf, (uint32_t)n, (uint32_t)n);
    append_raw_event(logp, 0xEDA1DA01u, "IMOABC_ROBOT_STATE", buf, 12, 0x7fffffffu);

    (void)snprintf(cmd, sizeof cmd, "exec timeout 60 %s/../bin/imoabc-render --lcm-log %s --png %s 2>%s",
                   out_dir, logp, png, errf);
    st = system(cmd);
    assert_true(st != -1 && WIFEXITED(st));
    assert_int_equal(WEXITSTATUS(st), 0);
    f = fopen(errf, "r");
    assert_non_null(f);
    memset(text, 0, sizeof text);
    assert_true(fread(text, 1, sizeof text - 1, f) > 0);
    assert_int_equal(fclose(f), 0);
    /* Two stretches: the bad sync word with the garbage after it, and the
     * event cut short; 63 events of the demo and the good state. */
    assert_non_null(strstr(text, "skipped 2 damaged parts of the log"));
    assert_non_null(strstr(text, "read the 64 events around them"));
    {
        int32_t w = 0, h = 0;
        uint8_t *rgb = read_png(png, &w, &h);
        assert_non_null(rgb);
        free(rgb);
    }

    assert_int_equal(mkfifo(fifo, 0644), 0);
    (void)snprintf(cmd, sizeof cmd, "exec timeout 20 %s/../bin/imoabc-render --lcm-log %s --png %s 2>%s",
                   out_dir, fifo, png, errf);
    st = system(cmd);
    assert_true(st != -1 && WIFEXITED(st));
    assert_int_equal(WEXITSTATUS(st), 1);
    f = fopen(errf, "r");
    assert_non_null(f);
    memset(text, 0, sizeof text);
    assert_true(fread(text, 1, sizeof text - 1, f) > 0);
    assert_int_equal(fclose(f), 0);
    assert_non_null(strstr(text, "FIFO"));
    /* The same FIFO as a CSV input. */
    (void)snprintf(cmd, sizeof cmd,
                   "exec timeout 20 %s/../bin/imoabc-render --front-csv %s --front-png %s 2>%s",
                   out_dir, fifo, png, errf);
    st = system(cmd);
    assert_true(st != -1 && WIFEXITED(st));
    assert_int_equal(WEXITSTATUS(st), 1);
    f = fopen(errf, "r");
    assert_non_null(f);
    memset(text, 0, sizeof text);
    assert_true(fread(text, 1, sizeof text - 1, f) > 0);
    assert_int_equal(fclose(f), 0);
    assert_non_null(strstr(text, "a FIFO (named pipe), not a regular file"));

    assert_int_equal(unlink(fifo), 0);
    assert_int_equal(unlink(logp), 0);
    assert_int_equal(unlink(png), 0);
    assert_int_equal(unlink(errf), 0);
    assert_int_equal(rmdir(dir), 0);
}

/* The largest resident set (kB) of the programs that cmd runs: measured in
 * a child of its own, so that only they count. -1 when cmd failed. */
static long child_max_rss_kb(const char *cmd)
{
    int fds[2], st = 0;
    long kb = -1;
    pid_t pid;
    assert_int_equal(pipe(fds), 0);
    pid = fork();
    assert_true(pid >= 0);
    if (pid == 0) {
        struct rusage ru;
        int rc = system(cmd);
        long v = -1;
        if (rc != -1 && WIFEXITED(rc) && WEXITSTATUS(rc) == 0 &&
            getrusage(RUSAGE_CHILDREN, &ru) == 0) {
            v = (long)ru.ru_maxrss;
        }
        _exit(write(fds[1], &v, sizeof v) == (ssize_t)sizeof v ? 0 : 1);
    }
    (void)close(fds[1]);
    assert_int_equal(read(fds[0], &kb, sizeof kb), (ssize_t)sizeof kb);
    (void)close(fds[0]);
    assert_int_equal(waitpid(pid, &st, 0), pid);
    return kb;
}

/* n robot states on a line across map1, one LCM event each. */
static void write_states_log(const char *path, long n)
{
    lcm_eventlog_t *log = lcm_eventlog_create(path, "w");
    imoabc_robot_state_t rs;
    uint8_t buf[256];
    long i;
    int len;
    assert_non_null(log);
    for (i = 0; i < n; i++) {
        memset(&rs, 0, sizeof rs);
        rs.utime = i;
        rs.x = 20.0 + 460.0 * (double)i / (double)n;
        rs.y = 100.0 + 50.0 * (double)((i / 1000) % 2);
        len = imoabc_robot_state_t_encode(buf, 0, (int)sizeof buf, &rs);
        assert_true(len > 0);
        log_event(log, "IMOABC_ROBOT_STATE", buf, len, i);
    }
    lcm_eventlog_destroy(log);
}

/* A long run's log (300 000 states, 31 MB) is drawn in bounded memory: the
 * GL used to queue every segment and disc of the trajectory until the
 * image was read, some 190 MB more than a short run; now the resident set
 * grows by little more than the poses themselves (24 bytes each). */
static void test_render_long_log_memory(void **state)
{
    char dir[64], small[128], big[128], png[128], cmd[1024];
    long small_kb, big_kb;
#if defined(__SANITIZE_ADDRESS__)
    /* ASan keeps freed blocks in quarantine (256 MB), which the GL's
     * buffers fill; without it the resident set means what it says. */
    const char *env = "ASAN_OPTIONS=\"${ASAN_OPTIONS:+$ASAN_OPTIONS:}quarantine_size_mb=0:"
                      "thread_local_quarantine_size_kb=0\" ";
#else
    const char *env = "";
#endif
    (void)state;

    (void)snprintf(dir, sizeof dir, "/tmp/imoabc-render-XXXXXX");
    assert_non_null(mkdtemp(dir));
    (void)snprintf(small, sizeof small, "%s/short.lcmlog", dir);
    (void)snprintf(big, sizeof big, "%s/long.lcmlog", dir);
    (void)snprintf(png, sizeof png, "%s/run.png", dir);
    write_states_log(small, 1000);
    write_states_log(big, 300000);
    (void)snprintf(cmd, sizeof cmd,
                   "%s%s/../bin/imoabc-render --map maps/map1.map --lcm-log %s --png %s 2>/dev/null",
                   env, out_dir, small, png);
    small_kb = child_max_rss_kb(cmd);
    (void)snprintf(cmd, sizeof cmd,
                   "%s%s/../bin/imoabc-render --map maps/map1.map --lcm-log %s --png %s 2>/dev/null",
                   env, out_dir, big, png);
    big_kb = child_max_rss_kb(cmd);
    assert_true(small_kb > 0);
    assert_true(big_kb > 0);
    print_message("imoabc-render: 1000 states %ld kB, 300000 states %ld kB\n", small_kb, big_kb);
    assert_true(big_kb - small_kb < 48L * 1024);
    assert_int_equal(unlink(small), 0);
    assert_int_equal(unlink(big), 0);
    assert_int_equal(unlink(png), 0);
    assert_int_equal(rmdir(dir), 0);
}

/* A failed run keeps what was there: an image of an earlier run survives a
 * write that fails (a full disk, here a file size limit), no temporary is
 * left beside it, and a device node or FIFO named as an output is refused
 * before anything is written (it used to be written to, then removed on
 * the error, or to block on the FIFO). */
static void test_render_outputs_kept(void **state)
{
    char front[600], png[600], dev[600], fifo[600], args[2048], now[16];
    struct stat st;
    FILE *f;
    (void)state;
    data_path(front, sizeof front, "front_ok.csv");
    out_path(png, sizeof png, "render-old.png");
    out_path(dev, sizeof dev, "render-full");
    out_path(fifo, sizeof fifo, "render-fifo");
    f = fopen(png, "w");
    assert_non_null(f);
    assert_true(fputs("OLD\n", f) >= 0);
    assert_int_equal(fclose(f), 0);
    /* 8 blocks of 512 bytes: less than the image. */
    (void)snprintf(args, sizeof args, "--front-csv %s --front-png %s", front, png);
    assert_int_equal(run_render_prefixed("trap '' XFSZ; ulimit -f 8;", args), 1);
    f = fopen(png, "r");
    assert_non_null(f);
    memset(now, 0, sizeof now);
    assert_true(fread(now, 1, sizeof now - 1, f) == 4);
    assert_int_equal(fclose(f), 0);
    assert_string_equal(now, "OLD\n");
    assert_int_equal(count_files_named(png), 1);
    (void)unlink(fifo);
    assert_int_equal(mkfifo(fifo, 0644), 0);
    (void)snprintf(args, sizeof args, "--front-csv %s --front-png %s", front, fifo);
    assert_int_equal(run_render_prefixed("exec timeout 20", args), 1);
    assert_int_equal(lstat(fifo, &st), 0);
    assert_true(S_ISFIFO(st.st_mode));
    assert_int_equal(unlink(fifo), 0);
    /* A node with /dev/full's numbers, made here, when this process may. */
    (void)unlink(dev);
    if (mknod(dev, S_IFCHR | 0600, makedev(1, 7)) == 0) {
        (void)snprintf(args, sizeof args, "--front-csv %s --front-png %s", front, dev);
        assert_int_equal(run_render(args), 1);
        assert_int_equal(lstat(dev, &st), 0);
        assert_true(S_ISCHR(st.st_mode));
        assert_int_equal(unlink(dev), 0);
    }
    assert_int_equal(unlink(png), 0);
}

int main(int argc, char **argv)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_scene_pixels),
        cmocka_unit_test(test_kept_corner_legend),
        cmocka_unit_test(test_far_origin_ticks),
        cmocka_unit_test(test_x_labels_clear_legend),
        cmocka_unit_test(test_paths_clipped_to_map),
        cmocka_unit_test(test_layout_frame),
        cmocka_unit_test(test_small_image_and_trajectory),
        cmocka_unit_test(test_png_roundtrip_and_determinism),
        cmocka_unit_test(test_front_pixels),
        cmocka_unit_test(test_units_labels),
        cmocka_unit_test(test_robot_cells_legend),
        cmocka_unit_test(test_hv_pixels),
        cmocka_unit_test(test_lines_pixels),
        cmocka_unit_test(test_render_errors),
        cmocka_unit_test(test_csv_front),
        cmocka_unit_test(test_csv_paths_and_hv),
        cmocka_unit_test(test_render_lcm_log),
        cmocka_unit_test(test_render_tracking),
        cmocka_unit_test(test_render_damaged_log),
        cmocka_unit_test(test_render_long_log_memory),
        cmocka_unit_test(test_render_outputs_kept),
    };
    if (argc > 0 && argv[0] != NULL) {
        const char *slash = strrchr(argv[0], '/');
        if (slash != NULL && (size_t)(slash - argv[0]) < sizeof out_dir) {
            (void)snprintf(out_dir, sizeof out_dir, "%.*s", (int)(slash - argv[0]), argv[0]);
        }
    }
    return cmocka_run_group_tests_name("render", tests, NULL, NULL);
}
