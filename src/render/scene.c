/*
 * render/scene.c - the map image: cells shaded by cost, axes in map units,
 * a Pareto set coloured from shortest to safest with the knee outlined, a
 * robot trajectory with its footprint, start and goal, a legend and title.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "imoabc/render.h"
#include "render/canvas.h"
#include "render/scene.h"
#include "render/plotkit.h"


void imoabc_scene_init(imoabc_scene_t *scene, const imoabc_grid_t *grid)
{
    if (scene == NULL) {
        return;
    }
    memset(scene, 0, sizeof *scene);
    scene->grid = grid;
    scene->knee = -1;
}

static int finite2(double a, double b)
{
    return isfinite(a) && isfinite(b);
}

static imoabc_status_t check_scene(const imoabc_scene_t *sc, int32_t width_px, imoabc_error_t *err)
{
    const imoabc_grid_t *g;
    int32_t i, j;
    if (sc == NULL || sc->grid == NULL) {
        return imoabc_error_fail(err, IMOABC_ERR_INVAL, NULL, 0, "no scene or no map");
    }
    if (imoabc_rnd_check_width(width_px, err) != IMOABC_OK) {
        return IMOABC_ERR_INVAL;
    }
    g = sc->grid;
    if (g->width < 1 || g->height < 1 || g->width > IMOABC_MAX_GRID_DIM ||
        g->height > IMOABC_MAX_GRID_DIM || !(g->resolution > 0.0) || !isfinite(g->resolution) ||
        !finite2(g->origin_x, g->origin_y) || g->blocked == NULL ||
        (g->cost == NULL && g->occupancy == NULL)) {
        return imoabc_error_fail(err, IMOABC_ERR_INVAL, NULL, 0,
                                 "map is empty or not initialised (%dx%d cells)", (int)g->width,
                                 (int)g->height);
    }
    if ((sc->has_start && !finite2(sc->start.x, sc->start.y)) ||
        (sc->has_goal && !finite2(sc->goal.x, sc->goal.y))) {
        return imoabc_error_fail(err, IMOABC_ERR_INVAL, NULL, 0, "start or goal is not finite");
    }
    if (sc->path_count < 0 || (sc->path_count > 0 && sc->paths == NULL)) {
        return imoabc_error_fail(err, IMOABC_ERR_INVAL, NULL, 0, "path count %d without paths",
                                 (int)sc->path_count);
    }
    if (sc->knee < -1 || sc->knee >= sc->path_count) {
        return imoabc_error_fail(err, IMOABC_ERR_INVAL, NULL, 0,
                                 "knee %d is not a path index (0..%d)", (int)sc->knee,
                                 (int)sc->path_count - 1);
    }
    for (i = 0; i < sc->path_count; i++) {
        const imoabc_path_t *p = &sc->paths[i];
        if (p->count < 2 || p->count > IMOABC_MAX_PATH_POINTS) {
            return imoabc_error_fail(err, IMOABC_ERR_INVAL, NULL, 0,
                                     "path %d has %d points (needs 2..%d)", (int)i, (int)p->count,
                                     IMOABC_MAX_PATH_POINTS);
        }
        for (j = 0; j < p->count; j++) {
            if (!finite2(p->pt[j].x, p->pt[j].y)) {
                return imoabc_error_fail(err, IMOABC_ERR_INVAL, NULL, 0,
                                         "path %d point %d is not finite", (int)i, (int)j);
            }
        }
    }
    if (imoabc_scene_check_curves(sc, err) != IMOABC_OK) {
        return IMOABC_ERR_INVAL;
    }
    if (sc->pose_count < 0 || (sc->pose_count > 0 && sc->poses == NULL)) {
        return imoabc_error_fail(err, IMOABC_ERR_INVAL, NULL, 0, "pose count %d without poses",
                                 (int)sc->pose_count);
    }
    for (i = 0; i < sc->pose_count; i++) {
        if (!finite2(sc->poses[i].x, sc->poses[i].y) || !isfinite(sc->poses[i].theta_rad)) {
            return imoabc_error_fail(err, IMOABC_ERR_INVAL, NULL, 0, "pose %d is not finite",
                                     (int)i);
        }
    }
    if (!(sc->footprint_length >= 0.0) || !(sc->footprint_width >= 0.0) ||
        !isfinite(sc->footprint_length) || !isfinite(sc->footprint_width) ||
        !isfinite(sc->footprint_offset) || sc->footprint_every < 0) {
        return imoabc_error_fail(err, IMOABC_ERR_INVAL, NULL, 0,
                                 "footprint sizes must be finite and >= 0");
    }
    return IMOABC_OK;
}

imoabc_status_t imoabc_render_scene_layout(const imoabc_scene_t *scene, int32_t width_px,
                                           imoabc_scene_layout_t *layout, imoabc_error_t *err)
{
    layout_t L;
    imoabc_status_t st = check_scene(scene, width_px, err);
    if (st != IMOABC_OK) {
        return st;
    }
    if (layout == NULL) {
        return imoabc_error_fail(err, IMOABC_ERR_INVAL, NULL, 0, "no layout output");
    }
    imoabc_scene_compute_layout(scene, width_px, &L);
    if (L.pub.height_px > IMOABC_RENDER_MAX_DIM_PX) {
        return imoabc_error_fail(err, IMOABC_ERR_INVAL, NULL, 0,
                                 "image would be %d px tall (max %d)", (int)L.pub.height_px,
                                 IMOABC_RENDER_MAX_DIM_PX);
    }
    *layout = L.pub;
    return IMOABC_OK;
}

static imoabc_rnd_rgba_t cell_colour(const imoabc_grid_t *g, int32_t idx)
{
    double c;
    if (g->blocked[idx] == IMOABC_CELL_ROBOT) {
        return imoabc_rnd_hex(IMOABC_RENDER_RGB_ROBOT_CELL, 255);
    }
    if (g->blocked[idx]) {
        return imoabc_rnd_hex(IMOABC_RENDER_RGB_BLOCKED, 255);
    }
    c = g->cost != NULL ? (double)g->cost[idx] : (double)g->occupancy[idx];
    if (!(c > 0.0)) {
        c = 0.0;
    }
    if (c > 1.0) {
        c = 1.0;
    }
    return imoabc_rnd_mix(imoabc_rnd_hex(IMOABC_RENDER_RGB_FREE, 255),
                          imoabc_rnd_hex(IMOABC_RENDER_RGB_COST_FULL, 255), c);
}

static imoabc_status_t draw_map(imoabc_rnd_canvas_t *cv, const layout_t *L, const imoabc_grid_t *g,
                                imoabc_error_t *err)
{
    size_t n = (size_t)g->width * (size_t)g->height;
    uint8_t *rgb = malloc(n * 3);
    size_t i;
    imoabc_status_t st;
    if (rgb == NULL) {
        return imoabc_error_fail(err, IMOABC_ERR_NOMEM, NULL, 0,
                                 "out of memory for the map texture");
    }
    for (i = 0; i < n; i++) {
        imoabc_rnd_rgba_t c = cell_colour(g, (int32_t)i);
        rgb[3 * i] = c.r;
        rgb[3 * i + 1] = c.g;
        rgb[3 * i + 2] = c.b;
    }
    st = imoabc_rnd_image(cv, rgb, g->width, g->height, L->pub.map_x0_px, L->pub.map_y0_px,
                          L->pub.map_x0_px + L->map_w, L->pub.map_y0_px + L->map_h, err);
    free(rgb);
    return st;
}

static void draw_axes(imoabc_rnd_canvas_t *cv, const layout_t *L, const imoabc_grid_t *g)
{
    imoabc_rnd_rgba_t ink = imoabc_rnd_hex(0x000000u, 255);
    double ww = (double)g->width * g->resolution, wh = (double)g->height * g->resolution;
    double x0 = L->pub.map_x0_px, y0 = L->pub.map_y0_px, x1 = x0 + L->map_w, y1 = y0 + L->map_h;
    double s = (double)L->s, px, py, v, k0;
    char buf[64];
    int32_t k, n;
    /* The frame lies just outside the map so that no cell is covered. */
    imoabc_rnd_rect_outline(cv, x0 - s, y0 - s, x1 + s, y1 + s, s, ink);
    n = imoabc_rnd_ticks(g->origin_x, g->origin_x + ww, L->x_step, MAX_TICKS, &k0);
    for (k = 0; k < n; k++) {
        v = (k0 + (double)k) * L->x_step;
        imoabc_scene_to_px(L, g, v, g->origin_y, &px, &py);
        imoabc_rnd_rect(cv, px - s * 0.5, y1 + s, px + s * 0.5, y1 + 5 * s, ink);
        (void)snprintf(buf, sizeof buf, "%.*f", (int)L->x_dec, v);
        imoabc_rnd_text(cv, px - imoabc_rnd_text_width(buf, L->s) * 0.5, y1 + 7 * s, buf, L->s,
                        ink);
    }
    n = imoabc_rnd_ticks(g->origin_y, g->origin_y + wh, L->y_step, MAX_TICKS, &k0);
    for (k = 0; k < n; k++) {
        v = (k0 + (double)k) * L->y_step;
        imoabc_scene_to_px(L, g, g->origin_x, v, &px, &py);
        imoabc_rnd_rect(cv, x0 - 5 * s, py - s * 0.5, x0 - s, py + s * 0.5, ink);
        (void)snprintf(buf, sizeof buf, "%.*f", (int)L->y_dec, v);
        imoabc_rnd_text(cv, x0 - 7 * s - imoabc_rnd_text_width(buf, L->s),
                        py - RND_GLYPH_CAP * s * 0.5, buf, L->s, ink);
    }
}

static void footprint(imoabc_rnd_canvas_t *cv, const layout_t *L, const imoabc_scene_t *sc,
                      const imoabc_pose_t *p, double s)
{
    double c = cos(p->theta_rad), sn = sin(p->theta_rad);
    double hl = sc->footprint_length * 0.5, hw = sc->footprint_width * 0.5;
    double cx = p->x + sc->footprint_offset * c, cy = p->y + sc->footprint_offset * sn;
    static const double corner[4][2] = {{1, 1}, {-1, 1}, {-1, -1}, {1, -1}};
    double xy[8];
    int32_t k;
    imoabc_rnd_rgba_t ink = imoabc_rnd_hex(IMOABC_RENDER_RGB_ROBOT, 255);
    for (k = 0; k < 4; k++) {
        double lx = corner[k][0] * hl, ly = corner[k][1] * hw;
        imoabc_scene_to_px(L, sc->grid, cx + lx * c - ly * sn, cy + lx * sn + ly * c, &xy[2 * k],
              &xy[2 * k + 1]);
    }
    imoabc_rnd_convex(cv, xy, 4, imoabc_rnd_hex(IMOABC_RENDER_RGB_ROBOT, 48));
    for (k = 0; k < 4; k++) {
        int32_t n = (k + 1) % 4;
        imoabc_rnd_segment(cv, xy[2 * k], xy[2 * k + 1], xy[2 * n], xy[2 * n + 1], s, ink);
        imoabc_rnd_disc(cv, xy[2 * k], xy[2 * k + 1], s * 0.5, ink);
    }
    /* A tick towards the heading shows which way the robot faces. */
    {
        double ax, ay, bx, by;
        imoabc_scene_to_px(L, sc->grid, cx, cy, &ax, &ay);
        imoabc_scene_to_px(L, sc->grid, cx + hl * c, cy + hl * sn, &bx, &by);
        imoabc_rnd_segment(cv, ax, ay, bx, by, s, ink);
    }
}

static void draw_trajectory(imoabc_rnd_canvas_t *cv, const layout_t *L, const imoabc_scene_t *sc)
{
    double s = (double)L->s, ax, ay, bx, by;
    int32_t i, every = sc->footprint_every;
    imoabc_rnd_rgba_t ink = imoabc_rnd_hex(IMOABC_RENDER_RGB_ROBOT, 255);
    if (sc->pose_count == 0) {
        return;
    }
    for (i = 0; i + 1 < sc->pose_count; i++) {
        imoabc_scene_to_px(L, sc->grid, sc->poses[i].x, sc->poses[i].y, &ax, &ay);
        imoabc_scene_to_px(L, sc->grid, sc->poses[i + 1].x, sc->poses[i + 1].y, &bx, &by);
        imoabc_rnd_segment(cv, ax, ay, bx, by, 2.0 * s, ink);
        imoabc_rnd_disc(cv, bx, by, 1.0 * s, ink);
        if (i % IMOABC_RND_FINISH_EVERY == IMOABC_RND_FINISH_EVERY - 1) {
            imoabc_rnd_finish(cv); /* memory stays bounded however long the run */
        }
    }
    if (!(sc->footprint_length > 0.0) || !(sc->footprint_width > 0.0)) {
        return;
    }
    if (every == 0) {
        every = sc->pose_count / 12;
        if (every < 1) {
            every = 1;
        }
    }
    for (i = 0; i < sc->pose_count; i += every) {
        footprint(cv, L, sc, &sc->poses[i], s);
    }
    if ((sc->pose_count - 1) % every != 0) {
        footprint(cv, L, sc, &sc->poses[sc->pose_count - 1], s);
    }
}

static void start_marker(imoabc_rnd_canvas_t *cv, double x, double y, double s)
{
    imoabc_rnd_disc(cv, x, y, 6.0 * s, imoabc_rnd_hex(IMOABC_RENDER_RGB_OUTLINE, 255));
    imoabc_rnd_disc(cv, x, y, 4.5 * s, imoabc_rnd_hex(IMOABC_RENDER_RGB_START, 255));
}

static void goal_marker(imoabc_rnd_canvas_t *cv, double x, double y, double s)
{
    double r = 7.5 * s, q = 5.5 * s;
    double outer[8] = {x, y - r, x + r, y, x, y + r, x - r, y};
    double inner[8] = {x, y - q, x + q, y, x, y + q, x - q, y};
    imoabc_rnd_convex(cv, outer, 4, imoabc_rnd_hex(IMOABC_RENDER_RGB_OUTLINE, 255));
    imoabc_rnd_convex(cv, inner, 4, imoabc_rnd_hex(IMOABC_RENDER_RGB_GOAL, 255));
}

static void draw_legend(imoabc_rnd_canvas_t *cv, const layout_t *L, const imoabc_scene_t *sc,
                        double knee_t)
{
    imoabc_rnd_rgba_t ink = imoabc_rnd_hex(0x000000u, 255), grey = imoabc_rnd_hex(0x555555u, 255);
    double s = (double)L->s, x = L->legend_x0 + 4 * s, y = L->legend_y0 + 4 * s;
    double row = (double)((RND_LINE + 4) * L->s), sw = 24 * s, tx = x + sw + 6 * s;
    double bar_w = L->legend_w - 8 * s, mid;
    char buf[96];
    int32_t i, steps = 64;

    if (sc->path_count > 0) {
        (void)snprintf(buf, sizeof buf, "Pareto set: %d", (int)sc->path_count);
        imoabc_rnd_text(cv, x, y, buf, L->s, ink);
        y += row;
        for (i = 0; i < steps; i++) {
            double a = x + bar_w * (double)i / (double)steps;
            double b = x + bar_w * (double)(i + 1) / (double)steps;
            imoabc_rnd_rect(cv, a, y, b, y + 6 * s,
                            imoabc_rnd_ramp((double)i / (double)(steps - 1)));
        }
        y += 9 * s;
        imoabc_rnd_text(cv, x, y, "shortest", L->s, grey);
        imoabc_rnd_text(cv, x + bar_w - imoabc_rnd_text_width("safest", L->s), y, "safest", L->s,
                        grey);
        y += row + 2 * s;
    }
    if (sc->knee >= 0) {
        const imoabc_path_t *k = &sc->paths[sc->knee];
        double pts[4];
        mid = y + RND_GLYPH_CAP * s * 0.5;
        pts[0] = x + 2.5 * s;
        pts[1] = mid;
        pts[2] = x + sw - 2.5 * s;
        pts[3] = mid;
        imoabc_rnd_polyline(cv, pts, 2, 5.0 * s, imoabc_rnd_hex(IMOABC_RENDER_RGB_OUTLINE, 255));
        imoabc_rnd_polyline(cv, pts, 2, 3.0 * s, imoabc_rnd_ramp(knee_t));
        imoabc_rnd_text(cv, tx, y, "knee", L->s, ink);
        y += row;
        (void)snprintf(buf, sizeof buf, "length %.2f", k->obj.length);
        imoabc_rnd_text(cv, tx, y, buf, L->s, ink);
        y += row;
        (void)snprintf(buf, sizeof buf, "safety %.2f", k->obj.safety);
        imoabc_rnd_text(cv, tx, y, buf, L->s, ink);
        y += row + 2 * s;
    }
    if (sc->has_start) {
        start_marker(cv, x + sw * 0.5, y + RND_GLYPH_CAP * s * 0.5, s);
        imoabc_rnd_text(cv, tx, y, "start", L->s, ink);
        y += row + 2 * s;
    }
    if (sc->has_goal) {
        goal_marker(cv, x + sw * 0.5, y + RND_GLYPH_CAP * s * 0.5, s);
        imoabc_rnd_text(cv, tx, y, "goal", L->s, ink);
        y += row + 2 * s;
    }
    if (imoabc_scene_has_kept_corners(sc)) {
        /* The mark of scene_paths.c's kept_corners, in a neutral fill. */
        double cx = x + sw * 0.5, cy = y + RND_GLYPH_CAP * s * 0.5;
        imoabc_rnd_rect(cv, cx - 3 * s, cy - 3 * s, cx + 3 * s, cy + 3 * s, grey);
        imoabc_rnd_rect_outline(cv, cx - 3 * s, cy - 3 * s, cx + 3 * s, cy + 3 * s, s,
                                imoabc_rnd_hex(IMOABC_RENDER_RGB_OUTLINE, 255));
        imoabc_rnd_text(cv, tx, y, "turn in place", L->s, ink);
        y += row + 2 * s;
    }
    if (sc->pose_count > 0) {
        mid = y + RND_GLYPH_CAP * s * 0.5;
        imoabc_rnd_segment(cv, x, mid, x + sw, mid, 2.0 * s,
                           imoabc_rnd_hex(IMOABC_RENDER_RGB_ROBOT, 255));
        imoabc_rnd_text(cv, tx, y, "trajectory", L->s, ink);
        y += row;
        if (sc->footprint_length > 0.0 && sc->footprint_width > 0.0) {
            imoabc_rnd_rect(cv, x + 4 * s, y - s, x + sw - 4 * s, y + 8 * s,
                            imoabc_rnd_hex(IMOABC_RENDER_RGB_ROBOT, 48));
            imoabc_rnd_rect_outline(cv, x + 4 * s, y - s, x + sw - 4 * s, y + 8 * s, s,
                                    imoabc_rnd_hex(IMOABC_RENDER_RGB_ROBOT, 255));
            imoabc_rnd_text(cv, tx, y, "footprint", L->s, ink);
            y += row;
        }
        y += 2 * s;
    }
    imoabc_rnd_rect(cv, x, y - s, x + sw, y + 8 * s,
                    imoabc_rnd_hex(IMOABC_RENDER_RGB_BLOCKED, 255));
    imoabc_rnd_text(cv, tx, y, "blocked", L->s, ink);
    y += row;
    if (imoabc_scene_has_robot_cells(sc->grid)) {
        imoabc_rnd_rect(cv, x, y - s, x + sw, y + 8 * s,
                        imoabc_rnd_hex(IMOABC_RENDER_RGB_ROBOT_CELL, 255));
        imoabc_rnd_text(cv, tx, y, "robot's radius", L->s, ink);
        y += row;
    }
    for (i = 0; i < 8; i++) {
        double a = x + sw * (double)i / 8.0, b = x + sw * (double)(i + 1) / 8.0;
        imoabc_rnd_rect(cv, a, y - s, b, y + 8 * s,
                        imoabc_rnd_mix(imoabc_rnd_hex(IMOABC_RENDER_RGB_FREE, 255),
                                       imoabc_rnd_hex(IMOABC_RENDER_RGB_COST_FULL, 255),
                                       (double)(i + 1) / 8.0));
    }
    imoabc_rnd_rect_outline(cv, x, y - s, x + sw, y + 8 * s, 1.0, imoabc_rnd_hex(0xAAAAAAu, 255));
    imoabc_rnd_text(cv, tx, y, "cost 0 to 1", L->s, ink);
    y += row;
    (void)snprintf(buf, sizeof buf, "units: %.*s", LEGEND_CHARS - 7,
                   sc->units != NULL && sc->units[0] != '\0' ? sc->units : "map units");
    imoabc_rnd_text(cv, x, y, buf, L->s, grey);
}

static imoabc_status_t draw_scene(imoabc_rnd_canvas_t *cv, const layout_t *L,
                                  const imoabc_scene_t *sc, imoabc_error_t *err)
{
    imoabc_status_t st = draw_map(cv, L, sc->grid, err);
    double s = (double)L->s, px, py, knee_t = 0.0;
    if (st != IMOABC_OK) {
        return st;
    }
    draw_axes(cv, L, sc->grid);
    /* Paths and trajectory stay inside the map (a CSV may hold points beyond
     * it); the markers may overhang its edge. */
    imoabc_rnd_clip(cv, L->pub.map_x0_px, L->pub.map_y0_px, L->pub.map_x0_px + L->map_w,
                    L->pub.map_y0_px + L->map_h);
    st = imoabc_scene_draw_paths(cv, L, sc, &knee_t, err);
    if (st == IMOABC_OK) {
        draw_trajectory(cv, L, sc);
    }
    imoabc_rnd_unclip(cv);
    if (st != IMOABC_OK) {
        return st;
    }
    if (sc->has_start) {
        imoabc_scene_to_px(L, sc->grid, sc->start.x, sc->start.y, &px, &py);
        start_marker(cv, px, py, s);
    }
    if (sc->has_goal) {
        imoabc_scene_to_px(L, sc->grid, sc->goal.x, sc->goal.y, &px, &py);
        goal_marker(cv, px, py, s);
    }
    draw_legend(cv, L, sc, knee_t);
    if (sc->title != NULL && sc->title[0] != '\0') {
        imoabc_rnd_title(cv, L->pub.map_x0_px, (double)L->margin, sc->title, 2 * L->s,
                         (double)L->pub.width_px - L->pub.map_x0_px - (double)L->margin,
                         imoabc_rnd_hex(0x000000u, 255));
    }
    return IMOABC_OK;
}

imoabc_status_t imoabc_render_scene_rgba(const imoabc_scene_t *scene, int32_t width_px,
                                         uint8_t *rgba, size_t len, imoabc_error_t *err)
{
    imoabc_scene_layout_t lay;
    layout_t L;
    imoabc_rnd_canvas_t *cv = NULL;
    imoabc_status_t st;
    /* Zeroed: the compiler cannot see that a failed layout returns non-OK. */
    memset(&lay, 0, sizeof lay);
    st = imoabc_render_scene_layout(scene, width_px, &lay, err);
    if (st != IMOABC_OK) {
        return st;
    }
    imoabc_scene_compute_layout(scene, width_px, &L);
    st = imoabc_rnd_open_canvas(lay.width_px, lay.height_px, rgba, len, &cv, err);
    if (st == IMOABC_OK) {
        st = draw_scene(cv, &L, scene, err);
    }
    return imoabc_rnd_close_canvas(cv, st, rgba, len, err);
}

imoabc_status_t imoabc_render_scene_png(const char *png_path, const imoabc_scene_t *scene,
                                        int32_t width_px, imoabc_error_t *err)
{
    imoabc_scene_layout_t lay;
    uint8_t *rgba;
    size_t len;
    imoabc_status_t st;
    if (png_path == NULL || png_path[0] == '\0') {
        return imoabc_error_fail(err, IMOABC_ERR_INVAL, NULL, 0, "no PNG file name");
    }
    memset(&lay, 0, sizeof lay); /* as in imoabc_render_scene_rgba */
    st = imoabc_render_scene_layout(scene, width_px, &lay, err);
    if (st != IMOABC_OK) {
        return st;
    }
    len = (size_t)lay.width_px * (size_t)lay.height_px * 4;
    rgba = len > 0 ? malloc(len) : NULL; /* a layout that succeeded is never empty */
    if (rgba == NULL) {
        return imoabc_error_fail(err, IMOABC_ERR_NOMEM, NULL, 0,
                                 "out of memory for a %dx%d image", (int)lay.width_px,
                                 (int)lay.height_px);
    }
    st = imoabc_render_scene_rgba(scene, width_px, rgba, len, err);
    if (st == IMOABC_OK) {
        st = imoabc_rnd_png_write(png_path, rgba, lay.width_px, lay.height_px, err);
    }
    free(rgba);
    return st;
}

imoabc_status_t imoabc_render_plan_png(const char *png_path, const imoabc_grid_t *grid,
                                       imoabc_point_t start, imoabc_point_t goal,
                                       const imoabc_path_t *paths, int32_t count, int32_t knee,
                                       const char *title, const char *units, int32_t width_px,
                                       imoabc_error_t *err)
{
    imoabc_scene_t sc;
    imoabc_scene_init(&sc, grid);
    sc.has_start = 1;
    sc.has_goal = 1;
    sc.start = start;
    sc.goal = goal;
    sc.paths = paths;
    sc.path_count = count;
    sc.knee = knee;
    sc.title = title;
    sc.units = units;
    return imoabc_render_scene_png(png_path, &sc, width_px, err);
}
