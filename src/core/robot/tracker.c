/* tracker.c - pure pursuit with corner stops and turn in place, and the
 * control step for polylines and curves (tracker.h); the curves' own
 * parts are in tracker_curve.c. */
#include "imoabc/tracker.h"

#include <math.h>
#include <stddef.h>
#include <string.h>

#include "core/robot/tracker_internal.h"

void imoabc_tracker_config_default(imoabc_tracker_config_t *cfg)
{
    cfg->dt_s = 0.05;
    cfg->map_unit_m = 0.01;
    cfg->lookahead_m = 0.05;
    cfg->lookahead_time_s = 0.3;
    cfg->goal_tolerance_m = 0.01;
    cfg->corner_angle_rad = 0.35;
    cfg->turn_in_place_rad = 0.6;
    cfg->turn_exit_rad = 0.15;
    cfg->turn_gain_1_s = 4.0;
    cfg->max_turn_rate_rad_s = 3.0;
    cfg->max_speed_m_s = 0.3;
    cfg->min_speed_m_s = 0.02;
    cfg->decel_m_s2 = 0.0;
    cfg->track_length_m = 0.1;
    cfg->preview_time_s = 0.05;
    cfg->heading_tolerance_rad = 0.05;
}

static int pos_finite(double x)
{
    return isfinite(x) && x > 0.0;
}

static int nonneg_finite(double x)
{
    return isfinite(x) && x >= 0.0;
}

imoabc_status_t imoabc_tracker_config_check(const imoabc_tracker_config_t *cfg)
{
    if (cfg == NULL) {
        return IMOABC_ERR_INVAL;
    }
    if (!pos_finite(cfg->dt_s) || !pos_finite(cfg->map_unit_m) ||
        !pos_finite(cfg->lookahead_m) || !pos_finite(cfg->goal_tolerance_m) ||
        !pos_finite(cfg->turn_gain_1_s) || !pos_finite(cfg->max_turn_rate_rad_s) ||
        !nonneg_finite(cfg->lookahead_time_s) || !nonneg_finite(cfg->max_speed_m_s) ||
        !nonneg_finite(cfg->min_speed_m_s) || !nonneg_finite(cfg->decel_m_s2) ||
        !pos_finite(cfg->track_length_m) || !nonneg_finite(cfg->preview_time_s)) {
        return IMOABC_ERR_INVAL;
    }
    if (!nonneg_finite(cfg->corner_angle_rad) || cfg->corner_angle_rad > IMOABC_PI) {
        return IMOABC_ERR_INVAL;
    }
    if (cfg->max_speed_m_s > 0.0 && cfg->min_speed_m_s > cfg->max_speed_m_s) {
        return IMOABC_ERR_INVAL; /* a creep speed above the cap */
    }
    if (!pos_finite(cfg->turn_in_place_rad) || cfg->turn_in_place_rad > IMOABC_PI ||
        !pos_finite(cfg->turn_exit_rad) || cfg->turn_exit_rad > cfg->turn_in_place_rad) {
        return IMOABC_ERR_INVAL;
    }
    if (!pos_finite(cfg->heading_tolerance_rad) ||
        cfg->heading_tolerance_rad > cfg->turn_exit_rad) {
        return IMOABC_ERR_INVAL;
    }
    return IMOABC_OK;
}

imoabc_status_t imoabc_tracker_init(imoabc_tracker_t *tr, const imoabc_tracker_config_t *cfg,
                                    const imoabc_robot_t *robot)
{
    if (tr == NULL || imoabc_tracker_config_check(cfg) != IMOABC_OK ||
        imoabc_robot_check(robot) != IMOABC_OK) {
        return IMOABC_ERR_INVAL;
    }
    tr->cfg = *cfg;
    tr->robot = *robot;
    tr->count = 0;
    tr->segment = 0;
    tr->turning = 0;
    tr->reached = 0;
    tr->w1_rad_s = 0.0;
    tr->w2_rad_s = 0.0;
    tr->ccount = 0;
    tr->has_heading = 0;
    tr->heading_done = 0;
    tr->goal_heading_rad = 0.0;
    tr->initialized = 1;
    return IMOABC_OK;
}

/* Unsigned turn angle at vertex b between a->b and b->c, in [0, pi]. */
static double turn_angle(imoabc_point_t a, imoabc_point_t b, imoabc_point_t c)
{
    double ux = b.x - a.x, uy = b.y - a.y, vx = c.x - b.x, vy = c.y - b.y;

    return fabs(atan2(ux * vy - uy * vx, ux * vx + uy * vy));
}

imoabc_status_t imoabc_tracker_set_path(imoabc_tracker_t *tr, const imoabc_path_t *path)
{
    int32_t i, n = 0;
    double s;

    if (tr == NULL || path == NULL) {
        return IMOABC_ERR_INVAL;
    }
    if (tr->initialized != 1) {
        return IMOABC_ERR_STATE;
    }
    if (path->count < 2 || path->count > IMOABC_MAX_PATH_POINTS) {
        return IMOABC_ERR_INVAL;
    }
    s = tr->cfg.map_unit_m;
    /* Checked whole before the path in force is touched: a path refused
     * must leave the robot on the one it follows. */
    {
        imoabc_point_t last = {0.0, 0.0};
        for (i = 0; i < path->count; ++i) {
            imoabc_point_t q;
            q.x = path->pt[i].x * s;
            q.y = path->pt[i].y * s;
            if (!isfinite(q.x) || !isfinite(q.y)) {
                return IMOABC_ERR_INVAL; /* not finite, or not in metres */
            }
            if (n == 0 || hypot(q.x - last.x, q.y - last.y) >= TR_MIN_SEG_M) {
                last = q;
                ++n;
            }
        }
        if (n < 2) {
            return IMOABC_ERR_INVAL;
        }
    }
    n = 0;
    for (i = 0; i < path->count; ++i) {
        imoabc_point_t q;
        q.x = path->pt[i].x * s;
        q.y = path->pt[i].y * s;
        if (n > 0 && hypot(q.x - tr->pt[n - 1].x, q.y - tr->pt[n - 1].y) < TR_MIN_SEG_M) {
            continue;
        }
        tr->pt[n] = q;
        ++n;
    }
    tr->count = n;
    tr->ccount = 0;
    for (i = 0; i < n; ++i) {
        tr->stop[i] = 0;
    }
    tr->stop[n - 1] = 1;
    for (i = 1; i + 1 < n; ++i) {
        if (turn_angle(tr->pt[i - 1], tr->pt[i], tr->pt[i + 1]) > tr->cfg.corner_angle_rad) {
            tr->stop[i] = 1;
        }
    }
    tr->segment = 0;
    tr->turning = 0;
    tr->reached = 0;
    tr->has_heading = 0;
    return IMOABC_OK;
}

imoabc_status_t imoabc_tracker_set_goal_heading(imoabc_tracker_t *tr, int32_t has,
                                                double heading_rad)
{
    if (tr == NULL || (has && !isfinite(heading_rad))) {
        return IMOABC_ERR_INVAL;
    }
    if (tr->initialized != 1) {
        return IMOABC_ERR_STATE;
    }
    tr->has_heading = has != 0;
    tr->goal_heading_rad = has ? imoabc_angle_wrap(heading_rad) : 0.0;
    tr->heading_done = 0;
    return IMOABC_OK;
}

imoabc_status_t imoabc_tracker_clear(imoabc_tracker_t *tr)
{
    if (tr == NULL) {
        return IMOABC_ERR_INVAL;
    }
    if (tr->initialized != 1) {
        return IMOABC_ERR_STATE;
    }
    tr->count = 0;
    tr->ccount = 0;
    tr->segment = 0;
    tr->turning = 0;
    tr->reached = 0;
    tr->has_heading = 0;
    return IMOABC_OK;
}

imoabc_status_t imoabc_tracker_set_command(imoabc_tracker_t *tr, double w1_rad_s,
                                           double w2_rad_s)
{
    if (tr == NULL || !isfinite(w1_rad_s) || !isfinite(w2_rad_s)) {
        return IMOABC_ERR_INVAL;
    }
    if (tr->initialized != 1) {
        return IMOABC_ERR_STATE;
    }
    tr->w1_rad_s = w1_rad_s;
    tr->w2_rad_s = w2_rad_s;
    return IMOABC_OK;
}

/* Projection parameter of p on segment a-b (unclamped) and the segment's
 * length. */
double imoabc_tr_project(imoabc_point_t a, imoabc_point_t b, imoabc_point_t p, double *len)
{
    double dx = b.x - a.x, dy = b.y - a.y, l2 = dx * dx + dy * dy;

    *len = sqrt(l2);
    return ((p.x - a.x) * dx + (p.y - a.y) * dy) / l2;
}

double imoabc_tr_dist(imoabc_point_t a, imoabc_point_t b)
{
    return hypot(b.x - a.x, b.y - a.y);
}

imoabc_point_t imoabc_tr_lerp(imoabc_point_t a, imoabc_point_t b, double t)
{
    imoabc_point_t q;

    q.x = a.x + t * (b.x - a.x);
    q.y = a.y + t * (b.y - a.y);
    return q;
}

/* Step 1: leave behind the segments P has passed. Each pass of the loop
 * either advances the segment or stops, so count passes bound it. */
double imoabc_tr_clampd(double x, double lo, double hi)
{
    return fmin(fmax(x, lo), hi);
}

/* Distance (metres) from p to the nearest point of the path ahead: the
 * segment being followed and every one after it. */
static double off_path(const imoabc_tracker_t *tr, imoabc_point_t p)
{
    double best = HUGE_VAL;
    int32_t i;

    for (i = tr->segment; i + 1 < tr->count; ++i) {
        double len, t = imoabc_tr_project(tr->pt[i], tr->pt[i + 1], p, &len);
        t = imoabc_tr_clampd(t, 0.0, 1.0);
        best = fmin(best, imoabc_tr_dist(p, imoabc_tr_lerp(tr->pt[i], tr->pt[i + 1], t)));
    }
    return best;
}

static void advance(imoabc_tracker_t *tr, imoabc_point_t p)
{
    int32_t k;

    for (k = 0; k < tr->count && tr->segment + 2 < tr->count; ++k) {
        int32_t i = tr->segment;
        double len, t = imoabc_tr_project(tr->pt[i], tr->pt[i + 1], p, &len);

        if (tr->stop[i + 1]) {
            if (imoabc_tr_dist(p, tr->pt[i + 1]) >= tr->cfg.goal_tolerance_m) {
                break;
            }
        } else if (t < 1.0) {
            break;
        }
        tr->segment = i + 1;
        tr->turning = 0;
    }
}

/* Step 2: the carrot, the distance along the path to the next stop vertex
 * and to the goal. */
static void carrot_of(const imoabc_tracker_t *tr, imoabc_point_t p, double lookahead,
                      imoabc_point_t *carrot, double *to_stop, double *to_goal, double *cross)
{
    int32_t i = tr->segment, j, stopped = 0;
    double len, t = imoabc_tr_project(tr->pt[i], tr->pt[i + 1], p, &len), left, rest;
    imoabc_point_t a = tr->pt[i], b = tr->pt[i + 1];

    *cross = ((b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x)) / len;
    t = fmin(fmax(t, 0.0), 1.0);
    left = lookahead;
    rest = (1.0 - t) * len;
    *to_stop = rest;
    *to_goal = rest;
    if (left <= rest) {
        *carrot = imoabc_tr_lerp(a, b, t + left / len);
        left = 0.0;
    } else {
        *carrot = b;
        left -= rest;
    }
    if (tr->stop[i + 1]) {
        stopped = 1;
    }
    for (j = i + 1; j + 1 < tr->count; ++j) {
        double l = imoabc_tr_dist(tr->pt[j], tr->pt[j + 1]);

        *to_goal += l;
        if (!stopped) {
            *to_stop += l;
            if (left > 0.0) {
                if (left <= l) {
                    *carrot = imoabc_tr_lerp(tr->pt[j], tr->pt[j + 1], left / l);
                    left = 0.0;
                } else {
                    *carrot = tr->pt[j + 1];
                    left -= l;
                }
            }
            if (tr->stop[j + 1]) {
                stopped = 1;
            }
        }
    }
}

/* ------------------------------------- speeds, shared with the curves */

/* Speed the wheels and the turn-rate bound allow on curvature k (1/m):
 * the outer wheel v (1 + l |k| / 2) / R within its limit, v |k| within
 * max_turn_rate, and v within v_cap. */
double imoabc_tr_speed_on(const imoabc_tracker_t *tr, double k, double v_cap)
{
    const imoabc_robot_t *r = &tr->robot;
    double ak = fabs(k), v;

    v = fmin(v_cap, r->wheel_radius_m * r->max_wheel_speed_rad_s /
                        (1.0 + 0.5 * r->track_width_m * ak));
    if (ak > TR_STRAIGHT_1_M) {
        v = fmin(v, tr->cfg.max_turn_rate_rad_s / ak);
    }
    return v;
}

double imoabc_tr_v_cap_of(const imoabc_tracker_t *tr)
{
    double v_cap = tr->robot.wheel_radius_m * tr->robot.max_wheel_speed_rad_s;

    if (tr->cfg.max_speed_m_s > 0.0) {
        v_cap = fmin(v_cap, tr->cfg.max_speed_m_s);
    }
    return v_cap;
}

double imoabc_tr_decel_of(const imoabc_tracker_t *tr)
{
    return tr->cfg.decel_m_s2 > 0.0
               ? tr->cfg.decel_m_s2
               : 0.5 * tr->robot.wheel_radius_m * tr->robot.max_wheel_accel_rad_s2;
}



/* The spin's turn rate for heading error alpha: slowing so that the turn
 * ends on the heading rather than overshooting it, |w| <= sqrt(2 a
 * |alpha|) with the angular deceleration the wheels allow (halved). */
double imoabc_tr_spin_rate(const imoabc_tracker_t *tr, double alpha)
{
    const imoabc_robot_t *r = &tr->robot;
    double w_cap = 2.0 * r->wheel_radius_m * r->max_wheel_speed_rad_s / r->track_width_m;
    double w_acc = r->wheel_radius_m * r->max_wheel_accel_rad_s2 / r->track_width_m;

    w_cap = fmin(fmin(w_cap, tr->cfg.max_turn_rate_rad_s), sqrt(2.0 * w_acc * fabs(alpha)));
    return imoabc_tr_clampd(tr->cfg.turn_gain_1_s * alpha, -w_cap, w_cap);
}

/* Within the turn-rate bound, keeping the curvature: a larger w lowers v. */
void imoabc_tr_cap_turn_rate(const imoabc_tracker_config_t *c, tr_want_t *m)
{
    if (fabs(m->w) > c->max_turn_rate_rad_s) {
        m->v *= c->max_turn_rate_rad_s / fabs(m->w);
        m->w = m->w > 0.0 ? c->max_turn_rate_rad_s : -c->max_turn_rate_rad_s;
    }
}


/* ---------------------------------------------------------- polylines */

/* Steps 1-4 on a polyline. */
static void path_want(imoabc_tracker_t *tr, const imoabc_pose_t *pose, imoabc_point_t p,
                      tr_want_t *m)
{
    const imoabc_robot_t *r = &tr->robot;
    const imoabc_tracker_config_t *c = &tr->cfg;
    double v_now = 0.5 * r->wheel_radius_m * fabs(tr->w1_rad_s + tr->w2_rad_s);
    double look = fmax(c->lookahead_m, v_now * c->lookahead_time_s), to_stop = 0.0, dc;

    advance(tr, p);
    carrot_of(tr, p, look, &m->carrot, &to_stop, &m->to_goal, &m->cross);
    if (tr->segment + 2 == tr->count && imoabc_tr_dist(p, tr->pt[tr->count - 1]) < c->goal_tolerance_m) {
        tr->reached = 1;
        tr->turning = 0;
    }
    if (tr->reached) {
        return;
    }
    dc = imoabc_tr_dist(p, m->carrot);
    m->alpha = imoabc_angle_wrap(atan2(m->carrot.y - p.y, m->carrot.x - p.x) - pose->theta_rad);
    if (fabs(m->alpha) > c->turn_in_place_rad) {
        tr->turning = 1;
    } else if (tr->turning && fabs(m->alpha) < c->turn_exit_rad) {
        tr->turning = 0;
    }
    if (tr->turning) {
        m->w = imoabc_tr_spin_rate(tr, m->alpha);
        return;
    }
    m->v = fmin(imoabc_tr_v_cap_of(tr), sqrt(2.0 * imoabc_tr_decel_of(tr) * to_stop));
    m->v = fmax(m->v, fmin(c->min_speed_m_s, imoabc_tr_v_cap_of(tr)));
    /* Slow down while the heading is still off, as regulated pure
     * pursuit does; alpha is below turn_in_place_rad <= pi here. */
    m->v *= fmax(cos(m->alpha), 0.1);
    m->w = dc > 0.0 ? 2.0 * sin(m->alpha) / dc * m->v : 0.0;
    imoabc_tr_cap_turn_rate(c, m);
}

imoabc_status_t imoabc_tracker_update(imoabc_tracker_t *tr, const imoabc_pose_t *pose,
                                      imoabc_tracker_output_t *out)
{
    const imoabc_robot_t *r;
    const imoabc_tracker_config_t *c;
    imoabc_point_t p;
    tr_want_t m;
    double want1 = 0.0, want2 = 0.0;
    int32_t limited = 0;
    imoabc_status_t st;

    if (tr == NULL || pose == NULL || out == NULL || !isfinite(pose->x) ||
        !isfinite(pose->y) || !isfinite(pose->theta_rad)) {
        return IMOABC_ERR_INVAL;
    }
    if (tr->initialized != 1) {
        return IMOABC_ERR_STATE;
    }
    r = &tr->robot;
    c = &tr->cfg;
    p.x = pose->x * c->map_unit_m;
    p.y = pose->y * c->map_unit_m;
    memset(&m, 0, sizeof m);
    m.carrot = p;
    if (tr->ccount >= 2) {
        imoabc_tr_curve_want(tr, pose, p, &m);
    } else if (tr->count >= 2 && !tr->reached) {
        path_want(tr, pose, p, &m);
    }
    if (tr->reached) {
        m.v = 0.0;
        m.w = 0.0;
        m.alpha = 0.0;
        /* At the goal with a heading to reach: turn in place about P. Once
         * within the tolerance it is done for this path (no chasing of the
         * last milliradians while the wheels come to rest). */
        if (tr->has_heading && !tr->heading_done) {
            double e = imoabc_angle_wrap(tr->goal_heading_rad - pose->theta_rad);
            if (fabs(e) < c->heading_tolerance_rad) {
                tr->heading_done = 1;
                tr->turning = 0;
            } else {
                m.w = imoabc_tr_spin_rate(tr, e);
                m.alpha = e;
                tr->turning = 1;
            }
        }
    }

    st = imoabc_kinematics_inverse(r, m.v, m.w, &want1, &want2);
    if (st != IMOABC_OK) {
        return st;
    }
    st = imoabc_kinematics_limit(r, tr->w1_rad_s, tr->w2_rad_s, want1, want2, c->dt_s,
                                 &tr->w1_rad_s, &tr->w2_rad_s, &limited);
    if (st != IMOABC_OK) {
        return st;
    }
    out->w1_rad_s = tr->w1_rad_s;
    out->w2_rad_s = tr->w2_rad_s;
    st = imoabc_kinematics_forward(r, tr->w1_rad_s, tr->w2_rad_s, &out->v_m_s, &out->w_rad_s);
    if (st != IMOABC_OK) {
        return st;
    }
    out->goal_reached = tr->reached && (!tr->has_heading || tr->heading_done);
    out->turning_in_place = tr->turning;
    out->limited = limited;
    out->segment = tr->segment;
    out->heading_error_rad = m.alpha;
    out->cross_track_m = m.cross;
    out->off_path_m = tr->ccount >= 2 ? imoabc_tr_curve_off_path(tr, p)
                      : tr->count >= 2 ? off_path(tr, p)
                                       : 0.0;
    out->distance_to_goal_m = tr->reached ? 0.0 : m.to_goal;
    out->carrot.x = m.carrot.x / c->map_unit_m;
    out->carrot.y = m.carrot.y / c->map_unit_m;
    return IMOABC_OK;
}
