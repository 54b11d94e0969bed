/* collision.c - box footprint against blocked cells with libccd (collision.h).
 *
 * The only file of imoabc that includes libccd. libccd never sees our types:
 * it gets a support function and an opaque pointer to a prism_t. */
#include "imoabc/collision.h"

#include <math.h>
#include <stddef.h>

#include <ccd/ccd.h>

/* libccd in double precision is what Debian ships and what we rely on: the
 * margins below are far under float resolution at map scale. */
#ifndef CCD_DOUBLE
#error "imoabc needs libccd built with CCD_DOUBLE"
#endif

typedef struct {
    double cx, cy;
    double ux, uy;     /* unit length axis */
    double hl, hw, hz; /* half extents: length, width, height */
} prism_t;

/* Support point of an oriented prism: the vertex farthest along dir. */
static void prism_support(const void *obj, const ccd_vec3_t *dir, ccd_vec3_t *vec)
{
    const prism_t *p = (const prism_t *)obj;
    double dx = ccdVec3X(dir), dy = ccdVec3Y(dir), dz = ccdVec3Z(dir);
    double along = dx * p->ux + dy * p->uy;      /* dir . u */
    double across = -dx * p->uy + dy * p->ux;    /* dir . v, v = u rotated +90 deg */
    double sl = along >= 0.0 ? p->hl : -p->hl;
    double sw = across >= 0.0 ? p->hw : -p->hw;

    ccdVec3Set(vec, p->cx + sl * p->ux - sw * p->uy, p->cy + sl * p->uy + sw * p->ux,
               dz >= 0.0 ? p->hz : -p->hz);
}

void imoabc_collision_config_default(imoabc_collision_config_t *cfg)
{
    cfg->contact_margin = 1e-6;
    cfg->max_iterations = 100u;
}

static int config_ok(const imoabc_collision_config_t *cfg)
{
    return cfg != NULL && isfinite(cfg->contact_margin) && cfg->contact_margin >= 0.0 &&
           cfg->max_iterations >= 1u;
}

static int box_ok(const imoabc_box_t *b)
{
    return b != NULL && isfinite(b->cx) && isfinite(b->cy) && isfinite(b->theta_rad) &&
           isfinite(b->half_length) && isfinite(b->half_width) && b->half_length > 0.0 &&
           b->half_width > 0.0;
}

imoabc_status_t imoabc_collision_footprint(const imoabc_robot_t *r, const imoabc_pose_t *p,
                                           double map_unit_m, imoabc_box_t *out)
{
    imoabc_pose_t c;

    if (out == NULL || imoabc_robot_check(r) != IMOABC_OK || !isfinite(map_unit_m) ||
        map_unit_m <= 0.0) {
        return IMOABC_ERR_INVAL;
    }
    if (imoabc_kinematics_centroid(p, r->centroid_offset_m / map_unit_m, &c) != IMOABC_OK) {
        return IMOABC_ERR_INVAL;
    }
    out->cx = c.x;
    out->cy = c.y;
    out->theta_rad = c.theta_rad;
    out->half_length = 0.5 * r->body_length_m / map_unit_m;
    out->half_width = 0.5 * r->body_width_m / map_unit_m;
    return IMOABC_OK;
}

static void prism_of(const imoabc_box_t *b, double grow, double hz, prism_t *p)
{
    p->cx = b->cx;
    p->cy = b->cy;
    p->ux = cos(b->theta_rad);
    p->uy = sin(b->theta_rad);
    p->hl = b->half_length + grow;
    p->hw = b->half_width + grow;
    p->hz = hz;
}

/* A prism height of the order of the shapes' size keeps GJK's simplices well
 * conditioned; very flat prisms are where libccd loses accuracy. */
static double prism_height(const prism_t *a, const prism_t *b)
{
    return fmax(fmax(a->hl, a->hw), fmax(b->hl, b->hw));
}

static int gjk(const prism_t *a, const prism_t *b, const imoabc_collision_config_t *cfg)
{
    ccd_t ccd;

    CCD_INIT(&ccd);
    ccd.support1 = prism_support;
    ccd.support2 = prism_support;
    ccd.max_iterations = (unsigned long)cfg->max_iterations;
    return ccdGJKIntersect(a, b, &ccd) ? 1 : 0;
}

imoabc_status_t imoabc_collision_boxes(const imoabc_box_t *a, const imoabc_box_t *b,
                                       const imoabc_collision_config_t *cfg, int32_t *hit)
{
    prism_t pa, pb;
    double hz;

    if (hit == NULL || !box_ok(a) || !box_ok(b) || !config_ok(cfg)) {
        return IMOABC_ERR_INVAL;
    }
    /* The margin goes on one shape only, so it is counted once. */
    prism_of(a, 0.0, 1.0, &pa);
    prism_of(b, cfg->contact_margin, 1.0, &pb);
    hz = prism_height(&pa, &pb);
    pa.hz = hz;
    pb.hz = hz;
    *hit = gjk(&pa, &pb, cfg);
    return IMOABC_OK;
}

/* 1 when every corner of the body lies in the closed map rectangle. */
static int inside_map(const imoabc_grid_t *g, const prism_t *p)
{
    double x0 = g->origin_x, y0 = g->origin_y;
    double x1 = x0 + g->width * g->resolution, y1 = y0 + g->height * g->resolution;
    int k;

    for (k = 0; k < 4; ++k) {
        double sl = (k & 1) ? p->hl : -p->hl, sw = (k & 2) ? p->hw : -p->hw;
        double x = p->cx + sl * p->ux - sw * p->uy, y = p->cy + sl * p->uy + sw * p->ux;
        if (x < x0 || x > x1 || y < y0 || y > y1) {
            return 0;
        }
    }
    return 1;
}

/* floor(v) as a cell index of an axis of n cells, -1 below the axis and n
 * beyond it: v may be any finite double (a body far off the map), which a
 * plain conversion to long would leave undefined. */
static long cell_index(double v, int32_t n)
{
    if (v < 0.0) {
        return -1;
    }
    if (v >= (double)n) {
        return (long)n;
    }
    return (long)floor(v);
}

imoabc_status_t imoabc_collision_check(const imoabc_grid_t *grid, const imoabc_box_t *body,
                                       const imoabc_collision_config_t *cfg,
                                       imoabc_collision_result_t *out)
{
    prism_t pb, pc;
    double ex, ey, m, res, hz;
    long gx0, gx1, gy0, gy1, span_x, span_y, x, y;

    if (out == NULL || grid == NULL || !box_ok(body) || !config_ok(cfg) ||
        grid->blocked == NULL || grid->width <= 0 || grid->height <= 0 ||
        !isfinite(grid->resolution) || grid->resolution <= 0.0) {
        return IMOABC_ERR_INVAL;
    }
    out->collides = 0;
    out->outside = 0;
    out->cells_checked = 0;
    out->hit_cx = -1;
    out->hit_cy = -1;

    prism_of(body, 0.0, 1.0, &pb);
    m = cfg->contact_margin;
    res = grid->resolution;
    /* Axis-aligned half extents of the rotated body. */
    ex = fabs(pb.hl * pb.ux) + fabs(pb.hw * pb.uy);
    ey = fabs(pb.hl * pb.uy) + fabs(pb.hw * pb.ux);
    if (!inside_map(grid, &pb)) {
        out->outside = 1;
        out->collides = 1;
    }
    /* Candidate cells: the bounding box grown by the margin, clipped to the
     * map (outside the map is handled above). */
    gx0 = cell_index((body->cx - ex - m - grid->origin_x) / res, grid->width);
    gx1 = cell_index((body->cx + ex + m - grid->origin_x) / res, grid->width);
    gy0 = cell_index((body->cy - ey - m - grid->origin_y) / res, grid->height);
    gy1 = cell_index((body->cy + ey + m - grid->origin_y) / res, grid->height);
    if (gx0 < 0) gx0 = 0;
    if (gy0 < 0) gy0 = 0;
    if (gx1 > grid->width - 1) gx1 = grid->width - 1;
    if (gy1 > grid->height - 1) gy1 = grid->height - 1;
    if (gx1 < gx0 || gy1 < gy0) {
        return IMOABC_OK; /* wholly outside: already reported */
    }
    span_x = gx1 - gx0 + 1;
    span_y = gy1 - gy0 + 1;
    if (span_x > IMOABC_COLLISION_MAX_CELLS / span_y) {
        return IMOABC_ERR_CAPACITY;
    }

    pc.ux = 1.0;
    pc.uy = 0.0;
    pc.hl = 0.5 * res + m;
    pc.hw = 0.5 * res + m;
    hz = prism_height(&pb, &pc);
    pb.hz = hz;
    pc.hz = hz;
    /* Bounded by span_x * span_y <= IMOABC_COLLISION_MAX_CELLS. */
    for (y = gy0; y <= gy1; ++y) {
        for (x = gx0; x <= gx1; ++x) {
            if (!grid->blocked[y * (long)grid->width + x]) {
                continue;
            }
            pc.cx = grid->origin_x + ((double)x + 0.5) * res;
            pc.cy = grid->origin_y + ((double)y + 0.5) * res;
            out->cells_checked++;
            if (gjk(&pb, &pc, cfg)) {
                out->collides = 1;
                out->hit_cx = (int32_t)x;
                out->hit_cy = (int32_t)y;
                return IMOABC_OK;
            }
        }
    }
    return IMOABC_OK;
}

/* One body pose of the sweep: 1 when it collides (or cannot be checked). */
static int sweep_pose(const imoabc_grid_t *grid, const imoabc_robot_t *r, double x, double y,
                      double th, double scale, double margin,
                      const imoabc_collision_config_t *cfg, imoabc_sweep_result_t *out)
{
    imoabc_pose_t p;
    imoabc_box_t b;
    imoabc_collision_result_t cr;

    p.x = x;
    p.y = y;
    p.theta_rad = imoabc_angle_wrap(th);
    out->poses_checked++;
    if (imoabc_collision_footprint(r, &p, scale, &b) != IMOABC_OK) {
        return 1;
    }
    b.half_length += margin;
    b.half_width += margin;
    if (imoabc_collision_check(grid, &b, cfg, &cr) != IMOABC_OK || cr.collides) {
        out->collides = 1;
        out->pose = p;
        return 1;
    }
    return 0;
}

/* Turn on the spot at (x, y) from heading a to heading b the short way. */
static int sweep_turn(const imoabc_grid_t *grid, const imoabc_robot_t *r, double x, double y,
                      double a, double b, double scale, double margin,
                      const imoabc_collision_config_t *cfg, imoabc_sweep_result_t *out)
{
    double d = imoabc_angle_wrap(b - a);
    /* 3 degrees a sample: at most 60 over half a turn. */
    long n = (long)ceil(fabs(d) / (3.0 * IMOABC_PI / 180.0)), k;

    for (k = 1; k <= n; ++k) {
        if (sweep_pose(grid, r, x, y, a + d * (double)k / (double)n, scale, margin, cfg, out)) {
            return 1;
        }
    }
    return 0;
}

imoabc_status_t imoabc_collision_sweep(const imoabc_grid_t *grid, const imoabc_robot_t *r,
                                       const imoabc_path_t *path, double start_theta_rad,
                                       double map_unit_m, double margin,
                                       const imoabc_collision_config_t *cfg,
                                       imoabc_sweep_result_t *out)
{
    int32_t i;
    double step, heading = start_theta_rad, budget = 0.0;

    if (out == NULL || grid == NULL || path == NULL || grid->blocked == NULL ||
        imoabc_robot_check(r) != IMOABC_OK || !config_ok(cfg) || !isfinite(map_unit_m) ||
        map_unit_m <= 0.0 || !isfinite(margin) || margin < 0.0 || path->count < 2 ||
        path->count > IMOABC_MAX_PATH_POINTS || !isfinite(grid->resolution) ||
        grid->resolution <= 0.0) {
        return IMOABC_ERR_INVAL;
    }
    for (i = 0; i < path->count; ++i) {
        if (!isfinite(path->pt[i].x) || !isfinite(path->pt[i].y)) {
            return IMOABC_ERR_INVAL;
        }
    }
    out->collides = 0;
    out->segment = -1;
    out->turning = 0;
    out->pose.x = path->pt[0].x;
    out->pose.y = path->pt[0].y;
    out->pose.theta_rad = 0.0;
    out->poses_checked = 0;
    step = fmin(0.5 * r->body_width_m / map_unit_m, 0.25 * grid->resolution);
    /* Size the whole sweep first, so it either runs complete or not at all. */
    for (i = 0; i + 1 < path->count; ++i) {
        budget += ceil(hypot(path->pt[i + 1].x - path->pt[i].x,
                             path->pt[i + 1].y - path->pt[i].y) / step) + 62.0;
    }
    if (budget > (double)IMOABC_COLLISION_MAX_SWEEP) {
        return IMOABC_ERR_CAPACITY;
    }
    for (i = 0; i + 1 < path->count; ++i) {
        imoabc_point_t a = path->pt[i], b = path->pt[i + 1];
        double len = hypot(b.x - a.x, b.y - a.y), th;
        long n, k;

        if (len <= 0.0) {
            continue;
        }
        th = atan2(b.y - a.y, b.x - a.x);
        if (isfinite(heading) &&
            sweep_turn(grid, r, a.x, a.y, heading, th, map_unit_m, margin, cfg, out)) {
            out->segment = i;
            out->turning = 1;
            return IMOABC_OK;
        }
        n = (long)ceil(len / step);
        for (k = 0; k <= n; ++k) {
            double t = (double)k / (double)n;
            if (sweep_pose(grid, r, a.x + t * (b.x - a.x), a.y + t * (b.y - a.y), th, map_unit_m,
                           margin, cfg, out)) {
                out->segment = i;
                return IMOABC_OK;
            }
        }
        heading = th;
    }
    if (out->poses_checked == 0) {
        /* Every point the same: the robot stays where it is. That pose is
         * checked at the start heading; without one there is none to check. */
        if (!isfinite(start_theta_rad)) {
            return IMOABC_ERR_INVAL;
        }
        if (sweep_pose(grid, r, path->pt[0].x, path->pt[0].y, start_theta_rad, map_unit_m,
                       margin, cfg, out)) {
            out->segment = 0;
        }
    }
    return IMOABC_OK;
}
