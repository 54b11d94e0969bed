/*
 * smooth.c - a polyline turned into straight pieces and circular blends of
 * radius >= R, checked against the grid (imoabc/smooth.h, docs/smoothing.md).
 * The geometry of one blend is in blend.c; this file fits them.
 *
 * Three passes over the corners of the polyline:
 *   1. plan: each corner's smallest tangent length (radius R) and the one it
 *      would like (max_radius, the deviation cap), whether it can be blended
 *      at all, and which of two neighbours is kept where their smallest
 *      blends overlap;
 *   2. share: a leg too short for both neighbours' wishes is shared between
 *      them in proportion to what each would grow beyond its smallest blend;
 *   3. write: per corner the radii from the largest allowed down to R, the
 *      first whose blend is free is written, else the corner is kept.
 * Then the samples are evaluated by the library's objective code.
 */
#include "imoabc/smooth.h"

#include <math.h>

#include "blend.h"

#define COLLINEAR_RAD 1e-9 /* a vertex bending less is no corner */
#define SAME_CELLS 1e-9    /* points closer than this (cells) are one */

typedef struct {
    const imoabc_grid_t *grid;
    const imoabc_point_t *pt;               /* the path's points */
    double radius, max_radius, deviation;   /* resolved config */
    double step, same;                      /* same: duplicate distance, map units */
    int32_t n;                              /* points in idx */
    int32_t dup_n;                          /* points after dropping repeats only */
    int32_t idx[IMOABC_MAX_PATH_POINTS];    /* the points kept, in order */
    double t_hi[IMOABC_MAX_PATH_POINTS];    /* largest tangent length per corner, 0: none */
} plan_t;

/* Appends samples to a curve, dropping one that repeats the last. It counts
 * on past the capacity, storing nothing more, so that the caller learns how
 * many samples the curve takes. */
typedef struct {
    imoabc_curve_t *c;
    double same;
    int32_t count;       /* samples so far, stored or not */
    imoabc_point_t last; /* the last sample's position */
    double s_last;       /* and its distance along the curve */
} writer_t;

void imoabc_smooth_config_default(imoabc_smooth_config_t *cfg)
{
    cfg->min_radius = 10.0;
    cfg->max_radius = 0.0;
    cfg->max_deviation = 0.0;
    cfg->sample_step = 0.0;
}

imoabc_status_t imoabc_smooth_config_check(const imoabc_smooth_config_t *cfg)
{
    if (cfg == NULL || !isfinite(cfg->min_radius) || !isfinite(cfg->max_radius) ||
        !isfinite(cfg->max_deviation) || !isfinite(cfg->sample_step) ||
        cfg->min_radius < 0.0 || cfg->max_deviation < 0.0 ||
        (cfg->max_radius != 0.0 && !(cfg->max_radius >= cfg->min_radius)) ||
        cfg->sample_step < 0.0 || cfg->sample_step > 0.5 * cfg->min_radius) {
        return IMOABC_ERR_INVAL;
    }
    return IMOABC_OK;
}

static void curve_reset(imoabc_curve_t *c)
{
    c->count = 0;
    c->needed = 0;
    c->obj.length = 0.0;
    c->obj.safety = 0.0;
    c->blends = c->shrunk = c->kept = 0;
    c->min_radius_used = 0.0;
}

imoabc_status_t imoabc_curve_init(imoabc_curve_t *curve, imoabc_sample_t *storage,
                                  int32_t capacity)
{
    if (curve == NULL || storage == NULL || capacity < 2) {
        return IMOABC_ERR_INVAL;
    }
    curve->sample = storage;
    curve->capacity = capacity;
    curve_reset(curve);
    return IMOABC_OK;
}

static double dist(imoabc_point_t a, imoabc_point_t b)
{
    double dx = b.x - a.x, dy = b.y - a.y;
    return sqrt(dx * dx + dy * dy);
}

static void corner_of(const plan_t *p, int32_t j, imoabc_blend_corner_t *c)
{
    imoabc_blend_corner(p->pt[p->idx[j - 1]], p->pt[p->idx[j]], p->pt[p->idx[j + 1]], c);
}

static int32_t room_of(const plan_t *p, const imoabc_blend_corner_t *c, double *t_min,
                       double *t_want)
{
    return imoabc_blend_room(c, p->radius, p->max_radius, p->deviation, t_min, t_want);
}

/* Checks of the arguments every entry point shares. */
static imoabc_status_t plan_check(const imoabc_grid_t *grid, const imoabc_smooth_config_t *cfg,
                                  const imoabc_path_t *path)
{
    int32_t i;

    if (grid == NULL || path == NULL || !grid->finalized ||
        imoabc_smooth_config_check(cfg) != IMOABC_OK || path->count < 2 ||
        path->count > IMOABC_MAX_PATH_POINTS) {
        return IMOABC_ERR_INVAL;
    }
    for (i = 0; i < path->count; ++i) {
        if (!isfinite(path->pt[i].x) || !isfinite(path->pt[i].y)) {
            return IMOABC_ERR_INVAL;
        }
    }
    return IMOABC_OK;
}

/* Keep the path's points without repeats (the goal as given). */
static imoabc_status_t plan_dedupe(plan_t *p, const imoabc_path_t *path)
{
    int32_t i;

    p->pt = path->pt;
    p->idx[0] = 0;
    p->n = 1;
    for (i = 1; i < path->count; ++i) {
        if (dist(path->pt[p->idx[p->n - 1]], path->pt[i]) > p->same) {
            p->idx[p->n++] = i;
        } else if (i == path->count - 1 && p->n > 1) {
            p->idx[p->n - 1] = i;
        }
    }
    p->dup_n = p->n;
    return p->n < 2 ? IMOABC_ERR_INVAL : IMOABC_OK;
}

/* Check the arguments, resolve the config and the points. */
static imoabc_status_t plan_points(plan_t *p, const imoabc_grid_t *grid,
                                   const imoabc_smooth_config_t *cfg, const imoabc_path_t *path)
{
    imoabc_status_t st = plan_check(grid, cfg, path);

    if (st != IMOABC_OK) {
        return st;
    }
    p->grid = grid;
    p->radius = cfg->min_radius;
    p->max_radius = cfg->max_radius;
    p->deviation = cfg->max_deviation > 0.0 ? cfg->max_deviation : cfg->min_radius;
    p->step = cfg->sample_step > 0.0 ? cfg->sample_step : 0.25 * cfg->min_radius;
    p->same = SAME_CELLS * grid->resolution;
    return plan_dedupe(p, path);
}

/* Drop the vertices that do not bend (against the last vertex kept). The
 * first m entries of idx are the vertices kept so far; vertex k is tried as
 * the m-th, between the last kept and its successor. */
static void plan_collinear(plan_t *p)
{
    int32_t k, m = 1;
    imoabc_blend_corner_t c;

    for (k = 1; k + 1 < p->n; ++k) {
        p->idx[m] = p->idx[k];
        p->idx[m + 1] = p->idx[k + 1];
        corner_of(p, m, &c);
        if (c.phi > COLLINEAR_RAD) {
            ++m;
        }
    }
    p->idx[m++] = p->idx[p->n - 1];
    p->n = m;
}

/* Passes 1 and 2: t_hi of every corner. */
static void plan_blends(plan_t *p)
{
    int32_t j;
    imoabc_blend_corner_t a, b;
    double amin, awant, bmin, bwant;

    p->t_hi[0] = p->t_hi[p->n - 1] = 0.0;
    for (j = 1; j + 1 < p->n; ++j) {
        corner_of(p, j, &a);
        p->t_hi[j] = room_of(p, &a, &amin, &awant) ? awant : 0.0;
    }
    /* Smallest blends that overlap on a leg: keep the corner needing more. */
    for (j = 1; j + 2 < p->n; ++j) {
        if (p->t_hi[j] > 0.0 && p->t_hi[j + 1] > 0.0) {
            corner_of(p, j, &a);
            corner_of(p, j + 1, &b);
            (void)room_of(p, &a, &amin, &awant);
            (void)room_of(p, &b, &bmin, &bwant);
            if (amin + bmin > a.len_out) {
                p->t_hi[amin > bmin ? j : j + 1] = 0.0;
            }
        }
    }
    /* Share the legs the wishes of both ends do not fit. */
    for (j = 1; j + 2 < p->n; ++j) {
        if (p->t_hi[j] > 0.0 && p->t_hi[j + 1] > 0.0) {
            double slack, grow_a, grow_b;
            corner_of(p, j, &a);
            corner_of(p, j + 1, &b);
            (void)room_of(p, &a, &amin, &awant);
            (void)room_of(p, &b, &bmin, &bwant);
            if (awant + bwant > a.len_out) {
                /* amin + bmin <= len_out here, so grow_a + grow_b > 0. */
                slack = fmax(0.0, a.len_out - amin - bmin);
                grow_a = awant - amin;
                grow_b = bwant - bmin;
                p->t_hi[j] = fmin(p->t_hi[j], amin + slack * grow_a / (grow_a + grow_b));
                p->t_hi[j + 1] = fmin(p->t_hi[j + 1], bmin + slack * grow_b / (grow_a + grow_b));
            }
        }
    }
}

/* Append a sample ds along the curve after the last. One within the
 * duplicate distance of the last is not written: its heading, curvature and
 * flags go to the last. 0 when the count would pass INT32_MAX. */
static int32_t put(writer_t *w, imoabc_point_t q, double heading, double curvature,
                   uint32_t flags, double ds)
{
    imoabc_curve_t *c = w->c;
    imoabc_sample_t *s;

    if (w->count > 0 && dist(q, w->last) <= w->same) {
        if (w->count <= c->capacity) {
            s = &c->sample[w->count - 1];
            s->heading_rad = imoabc_angle_wrap(heading);
            s->curvature = curvature;
            s->flags |= flags;
        }
        return 1;
    }
    if (w->count == INT32_MAX) {
        return 0;
    }
    w->s_last = w->count > 0 ? w->s_last + ds : 0.0;
    w->last = q;
    if (w->count < c->capacity) {
        s = &c->sample[w->count];
        s->x = q.x;
        s->y = q.y;
        s->heading_rad = imoabc_angle_wrap(heading);
        s->curvature = curvature;
        s->s = w->s_last;
        s->flags = flags;
    }
    ++w->count;
    return 1;
}

/* put, after a straight piece from the last sample. */
static int32_t put_line(writer_t *w, imoabc_point_t q, double heading, uint32_t flags)
{
    return put(w, q, heading, 0.0, flags, w->count > 0 ? dist(w->last, q) : 0.0);
}

/* Write the blend a: its tangent points and the samples between. */
static int32_t put_arc(writer_t *w, const imoabc_blend_arc_t *a, double heading_out)
{
    double k_curv = a->side / a->r, ds = a->r * a->dtheta;
    int32_t k, ok = put(w, a->t1, a->theta0, k_curv, 0u, dist(w->last, a->t1));

    for (k = 1; ok && k < a->m; ++k) {
        ok = put(w, imoabc_blend_sample(a, k), imoabc_blend_heading(a, k), k_curv, 0u, ds);
    }
    return ok && put(w, a->t2, heading_out, 0.0, 0u, ds);
}

/* The largest radius corner j (whose geometry is cn) may take: t_hi's, at
 * most max_radius, at least R. */
static double largest_radius(const plan_t *p, int32_t j, const imoabc_blend_corner_t *cn)
{
    double r = p->t_hi[j] / tan(0.5 * cn->phi);

    return fmax(p->radius, p->max_radius > 0.0 ? fmin(p->max_radius, r) : r);
}

/* The k-th of IMOABC_SMOOTH_TRIES radii from r_hi down to R, geometrically. */
static double try_radius(const plan_t *p, double r_hi, int32_t k)
{
    if (k == IMOABC_SMOOTH_TRIES - 1 || r_hi <= p->radius) {
        return p->radius;
    }
    return r_hi * pow(p->radius / r_hi, (double)k / (double)(IMOABC_SMOOTH_TRIES - 1));
}

/* Pass 3 at corner j: the first free blend of the radii tried, or the
 * corner kept. 0 when the count would pass INT32_MAX. */
static int32_t write_corner(const plan_t *p, int32_t j, imoabc_segcache_t *cache, writer_t *w)
{
    imoabc_curve_t *c = w->c;
    imoabc_blend_corner_t cn;
    imoabc_point_t next = p->pt[p->idx[j + 1]];
    double heading_out, r_hi;
    int32_t k;

    corner_of(p, j, &cn);
    heading_out = atan2(cn.uy_out, cn.ux_out);
    if (p->t_hi[j] > 0.0) {
        r_hi = largest_radius(p, j, &cn);
        for (k = 0; k < IMOABC_SMOOTH_TRIES; ++k) {
            imoabc_blend_arc_t a;
            double r = try_radius(p, r_hi, k), m = imoabc_blend_pieces(r, cn.phi, p->step,
                                                                       p->grid->resolution);
            if (m > (double)(INT32_MAX - 2 - w->count)) {
                return 0;
            }
            imoabc_blend_arc(&cn, r, (int32_t)m, &a);
            /* What is checked is what will be written. */
            if (dist(a.t1, w->last) <= w->same) {
                a.t1 = w->last;
            }
            if (j + 2 == p->n && dist(a.t2, next) <= w->same) {
                a.t2 = next;
            }
            if (imoabc_blend_free(p->grid, &a, w->last, next, cache)) {
                c->blends++;
                c->shrunk += k > 0;
                c->min_radius_used = c->blends == 1 ? r : fmin(c->min_radius_used, r);
                return put_arc(w, &a, heading_out);
            }
            if (r == p->radius) {
                break;
            }
        }
    }
    c->kept++;
    return put_line(w, cn.v, heading_out, IMOABC_SAMPLE_KEPT);
}

static double leg_heading(const plan_t *p, int32_t k)
{
    imoabc_point_t a = p->pt[p->idx[k]], b = p->pt[p->idx[k + 1]];
    return atan2(b.y - a.y, b.x - a.x);
}

static void writer_start(writer_t *w, const plan_t *p, imoabc_curve_t *c)
{
    w->c = c;
    w->same = p->same;
    w->count = 0;
    w->s_last = 0.0;
    w->last = p->pt[p->idx[0]];
    curve_reset(c);
}

/* Start, every corner, goal; curve->needed set. 0 past INT32_MAX. */
static int32_t write_curve(const plan_t *p, imoabc_segcache_t *cache, imoabc_curve_t *c)
{
    writer_t w;
    int32_t j, ok;

    writer_start(&w, p, c);
    ok = put_line(&w, p->pt[p->idx[0]], leg_heading(p, 0), 0u);
    for (j = 1; ok && j + 1 < p->n; ++j) {
        ok = write_corner(p, j, cache, &w);
    }
    ok = ok && put_line(&w, p->pt[p->idx[p->n - 1]], leg_heading(p, p->n - 2), 0u);
    c->needed = ok ? w.count : INT32_MAX;
    return ok;
}

/* The polyline without repeats, every corner kept (p deduplicated only). */
static void write_polyline(const plan_t *p, imoabc_curve_t *c)
{
    writer_t w;
    imoabc_blend_corner_t cn;
    int32_t j;

    writer_start(&w, p, c);
    for (j = 0; j < p->n; ++j) {
        uint32_t flags = 0u;
        if (j > 0 && j + 1 < p->n) {
            corner_of(p, j, &cn);
            if (cn.phi > COLLINEAR_RAD) {
                flags = IMOABC_SAMPLE_KEPT;
                c->kept++;
            }
        }
        /* At most IMOABC_MAX_PATH_POINTS samples: the count cannot overflow. */
        (void)put_line(&w, p->pt[p->idx[j]], leg_heading(p, j + 1 < p->n ? j : j - 1), flags);
    }
    c->needed = w.count;
}

/* Length and safety of the sample polyline: the traversal and joint-cell
 * rule of imoabc_path_evaluate, segment by segment. */
static imoabc_status_t evaluate(const imoabc_grid_t *grid, imoabc_curve_t *c,
                                imoabc_segcache_t *cache)
{
    double length = 0.0, safety = 0.0;
    int32_t last = -1, k;

    for (k = 0; k + 1 < c->count; ++k) {
        imoabc_point_t a = {c->sample[k].x, c->sample[k].y};
        imoabc_point_t b = {c->sample[k + 1].x, c->sample[k + 1].y};
        imoabc_seg_summary_t s;
        if (!imoabc_segment_summary(grid, a, b, cache, &s)) {
            return IMOABC_ERR_COLLISION;
        }
        imoabc_path_safety_add(&safety, &last, &s);
        length += dist(a, b);
    }
    c->obj.length = length;
    c->obj.safety = safety;
    return IMOABC_OK;
}

imoabc_status_t imoabc_smooth_bound(const imoabc_grid_t *grid, const imoabc_smooth_config_t *cfg,
                                    const imoabc_path_t *path, int32_t *max_samples)
{
    plan_t p;
    imoabc_blend_corner_t c;
    double total;
    int32_t j;
    imoabc_status_t st = max_samples == NULL ? IMOABC_ERR_INVAL
                                             : plan_points(&p, grid, cfg, path);

    if (st != IMOABC_OK) {
        return st;
    }
    if (p.radius == 0.0) {
        *max_samples = p.dup_n;
        return IMOABC_OK;
    }
    plan_collinear(&p);
    plan_blends(&p);
    /* The fallback writes the collinear vertices too. */
    total = 2.0 + (double)(p.dup_n - p.n);
    for (j = 1; j + 1 < p.n; ++j) {
        total += 1.0;
        if (p.t_hi[j] > 0.0) {
            corner_of(&p, j, &c);
            total += imoabc_blend_pieces(largest_radius(&p, j, &c), c.phi, p.step,
                                         grid->resolution);
        }
    }
    *max_samples = total > (double)INT32_MAX ? INT32_MAX : (int32_t)total;
    return IMOABC_OK;
}

imoabc_status_t imoabc_smooth_path(const imoabc_grid_t *grid, const imoabc_smooth_config_t *cfg,
                                   const imoabc_path_t *path, imoabc_segcache_t *cache,
                                   imoabc_curve_t *curve)
{
    plan_t p;
    int32_t k;
    imoabc_status_t st;

    if (curve == NULL || curve->sample == NULL || curve->capacity < 2) {
        return IMOABC_ERR_INVAL;
    }
    curve_reset(curve);
    st = plan_points(&p, grid, cfg, path);
    if (st != IMOABC_OK) {
        return st;
    }
    for (k = 0; k + 1 < p.n; ++k) {
        if (!imoabc_segment_free_cached(grid, path->pt[p.idx[k]], path->pt[p.idx[k + 1]],
                                        cache)) {
            return IMOABC_ERR_COLLISION;
        }
    }
    st = IMOABC_ERR_COLLISION;
    if (p.radius > 0.0) {
        plan_collinear(&p);
        plan_blends(&p);
        if (!write_curve(&p, cache, curve) || curve->needed > curve->capacity) {
            curve->count = 0;
            return IMOABC_ERR_CAPACITY;
        }
        curve->count = curve->needed;
        st = evaluate(grid, curve, cache);
        (void)plan_dedupe(&p, path); /* the fallback below needs every point */
    }
    if (st == IMOABC_ERR_COLLISION) {
        write_polyline(&p, curve);
        if (curve->needed > curve->capacity) {
            curve->count = 0;
            return IMOABC_ERR_CAPACITY;
        }
        curve->count = curve->needed;
        st = evaluate(grid, curve, cache);
    }
    if (st != IMOABC_OK) {
        curve->count = 0;
    }
    return st;
}

imoabc_status_t imoabc_smooth_radius_for_robot(const imoabc_robot_t *robot, double speed_m_s,
                                               double max_turn_rate_rad_s, double map_unit_m,
                                               double *radius)
{
    double v_max, r_turn, r_wheel;

    if (radius == NULL || imoabc_robot_check(robot) != IMOABC_OK || !isfinite(speed_m_s) ||
        !isfinite(max_turn_rate_rad_s) || !isfinite(map_unit_m) || speed_m_s <= 0.0 ||
        max_turn_rate_rad_s <= 0.0 || map_unit_m <= 0.0) {
        return IMOABC_ERR_INVAL;
    }
    v_max = robot->wheel_radius_m * robot->max_wheel_speed_rad_s;
    if (speed_m_s >= v_max) {
        return IMOABC_ERR_INVAL;
    }
    r_turn = speed_m_s / max_turn_rate_rad_s;
    r_wheel = 0.5 * robot->track_width_m * speed_m_s / (v_max - speed_m_s);
    *radius = fmax(r_turn, r_wheel) / map_unit_m;
    return isfinite(*radius) ? IMOABC_OK : IMOABC_ERR_INVAL;
}
