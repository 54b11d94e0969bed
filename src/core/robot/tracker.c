/* tracker.c - pure pursuit with corner stops and turn in place, and curve
 * following with feed-forward curvature and feedback (tracker.h). */
#include "imoabc/tracker.h"

#include <math.h>
#include <stddef.h>
#include <string.h>

/* Points closer than this (metres) to their predecessor are dropped. */
#define TR_MIN_SEG_M 1e-9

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
static double project(imoabc_point_t a, imoabc_point_t b, imoabc_point_t p, double *len)
{
    double dx = b.x - a.x, dy = b.y - a.y, l2 = dx * dx + dy * dy;

    *len = sqrt(l2);
    return ((p.x - a.x) * dx + (p.y - a.y) * dy) / l2;
}

static double dist(imoabc_point_t a, imoabc_point_t b)
{
    return hypot(b.x - a.x, b.y - a.y);
}

static imoabc_point_t lerp(imoabc_point_t a, imoabc_point_t b, double t)
{
    imoabc_point_t q;

    q.x = a.x + t * (b.x - a.x);
    q.y = a.y + t * (b.y - a.y);
    return q;
}

/* Step 1: leave behind the segments P has passed. Each pass of the loop
 * either advances the segment or stops, so count passes bound it. */
static double clampd(double x, double lo, double hi)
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
        double len, t = project(tr->pt[i], tr->pt[i + 1], p, &len);
        t = clampd(t, 0.0, 1.0);
        best = fmin(best, dist(p, lerp(tr->pt[i], tr->pt[i + 1], t)));
    }
    return best;
}

static void advance(imoabc_tracker_t *tr, imoabc_point_t p)
{
    int32_t k;

    for (k = 0; k < tr->count && tr->segment + 2 < tr->count; ++k) {
        int32_t i = tr->segment;
        double len, t = project(tr->pt[i], tr->pt[i + 1], p, &len);

        if (tr->stop[i + 1]) {
            if (dist(p, tr->pt[i + 1]) >= tr->cfg.goal_tolerance_m) {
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
    double len, t = project(tr->pt[i], tr->pt[i + 1], p, &len), left, rest;
    imoabc_point_t a = tr->pt[i], b = tr->pt[i + 1];

    *cross = ((b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x)) / len;
    t = fmin(fmax(t, 0.0), 1.0);
    left = lookahead;
    rest = (1.0 - t) * len;
    *to_stop = rest;
    *to_goal = rest;
    if (left <= rest) {
        *carrot = lerp(a, b, t + left / len);
        left = 0.0;
    } else {
        *carrot = b;
        left -= rest;
    }
    if (tr->stop[i + 1]) {
        stopped = 1;
    }
    for (j = i + 1; j + 1 < tr->count; ++j) {
        double l = dist(tr->pt[j], tr->pt[j + 1]);

        *to_goal += l;
        if (!stopped) {
            *to_stop += l;
            if (left > 0.0) {
                if (left <= l) {
                    *carrot = lerp(tr->pt[j], tr->pt[j + 1], left / l);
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

/* ------------------------------------------------------------- curves */

/* Curvature below this (1/m) is a straight piece. */
#define TR_STRAIGHT_1_M 1e-12

/* Speed the wheels and the turn-rate bound allow on curvature k (1/m):
 * the outer wheel v (1 + l |k| / 2) / R within its limit, v |k| within
 * max_turn_rate, and v within v_cap. */
static double speed_on(const imoabc_tracker_t *tr, double k, double v_cap)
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

static double v_cap_of(const imoabc_tracker_t *tr)
{
    double v_cap = tr->robot.wheel_radius_m * tr->robot.max_wheel_speed_rad_s;

    if (tr->cfg.max_speed_m_s > 0.0) {
        v_cap = fmin(v_cap, tr->cfg.max_speed_m_s);
    }
    return v_cap;
}

static double decel_of(const imoabc_tracker_t *tr)
{
    return tr->cfg.decel_m_s2 > 0.0
               ? tr->cfg.decel_m_s2
               : 0.5 * tr->robot.wheel_radius_m * tr->robot.max_wheel_accel_rad_s2;
}

/* Length along the curve of the piece from a to b of curvature k (the
 * shorter arc), or -1 when no circle of curvature k passes both. */
static double piece_length(imoabc_point_t a, imoabc_point_t b, double k)
{
    double c = dist(a, b), h = 0.5 * c * fabs(k);

    if (fabs(k) <= TR_STRAIGHT_1_M) {
        return c;
    }
    if (h > 1.0 + 1e-9) {
        return -1.0;
    }
    return 2.0 * asin(fmin(h, 1.0)) / fabs(k);
}

/* The samples in metres, repeats dropped, checked whole; n the number
 * kept. 0 or INVAL. */
static imoabc_status_t curve_check(const imoabc_tracker_t *tr, const imoabc_sample_t *sample,
                                   int32_t count, int32_t *n)
{
    const double s = tr->cfg.map_unit_m;
    imoabc_point_t last = {0.0, 0.0};
    double last_k = 0.0;
    int32_t i;

    *n = 0;
    for (i = 0; i < count; ++i) {
        imoabc_point_t q;
        double k = sample[i].curvature / s;
        q.x = sample[i].x * s;
        q.y = sample[i].y * s;
        if (!isfinite(q.x) || !isfinite(q.y) || !isfinite(k)) {
            return IMOABC_ERR_INVAL;
        }
        if (*n > 0 && dist(last, q) < TR_MIN_SEG_M) {
            continue;
        }
        if (*n > 0 && piece_length(last, q, last_k) < 0.0) {
            return IMOABC_ERR_INVAL; /* no circle of that curvature through both */
        }
        last = q;
        last_k = k;
        ++*n;
    }
    return *n >= 2 ? IMOABC_OK : IMOABC_ERR_INVAL;
}

/* Speeds allowed on arrival at each sample: what the pieces on either side
 * allow, 0 at a stop, then lowered backwards so that the robot can slow
 * with the planned deceleration from each to the next. */
static void curve_profile(imoabc_tracker_t *tr)
{
    const double v_cap = v_cap_of(tr), a = decel_of(tr);
    int32_t n = tr->ccount, j;

    tr->piece[0].v_max_m_s = speed_on(tr, tr->piece[0].k_1_m, v_cap);
    for (j = 1; j < n; ++j) {
        tr->piece[j].v_max_m_s =
            tr->cstop[j] ? 0.0
                         : fmin(speed_on(tr, tr->piece[j - 1].k_1_m, v_cap),
                                speed_on(tr, tr->piece[j].k_1_m, v_cap));
    }
    for (j = n - 2; j >= 0; --j) {
        double u = tr->piece[j + 1].v_max_m_s;
        tr->piece[j].v_max_m_s =
            fmin(tr->piece[j].v_max_m_s, sqrt(u * u + 2.0 * a * tr->piece[j].len_m));
    }
}

imoabc_status_t imoabc_tracker_set_curve(imoabc_tracker_t *tr, const imoabc_sample_t *sample,
                                         int32_t count)
{
    const double s = tr != NULL ? tr->cfg.map_unit_m : 1.0;
    imoabc_status_t st;
    int32_t i, n = 0;
    double acc = 0.0;

    if (tr == NULL || sample == NULL) {
        return IMOABC_ERR_INVAL;
    }
    if (tr->initialized != 1) {
        return IMOABC_ERR_STATE;
    }
    if (count < 2) {
        return IMOABC_ERR_INVAL;
    }
    if (count > IMOABC_TRACKER_MAX_SAMPLES) {
        return IMOABC_ERR_CAPACITY;
    }
    /* Checked whole before the path in force is touched. */
    st = curve_check(tr, sample, count, &n);
    if (st != IMOABC_OK) {
        return st;
    }
    n = 0;
    for (i = 0; i < count; ++i) {
        imoabc_point_t q;
        q.x = sample[i].x * s;
        q.y = sample[i].y * s;
        if (n > 0 && hypot(q.x - tr->piece[n - 1].x, q.y - tr->piece[n - 1].y) < TR_MIN_SEG_M) {
            tr->cstop[n - 1] |= (uint8_t)((sample[i].flags & IMOABC_SAMPLE_KEPT) != 0u);
            continue;
        }
        tr->piece[n].x = q.x;
        tr->piece[n].y = q.y;
        tr->piece[n].k_1_m = sample[i].curvature / s;
        tr->piece[n].len_m = 0.0;
        tr->cstop[n] = (uint8_t)((sample[i].flags & IMOABC_SAMPLE_KEPT) != 0u);
        ++n;
    }
    for (i = 0; i + 1 < n; ++i) {
        imoabc_point_t a = {tr->piece[i].x, tr->piece[i].y};
        imoabc_point_t b = {tr->piece[i + 1].x, tr->piece[i + 1].y};
        tr->piece[i].len_m = piece_length(a, b, tr->piece[i].k_1_m);
        tr->piece[i].s_m = acc;
        acc += tr->piece[i].len_m;
    }
    tr->piece[n - 1].k_1_m = 0.0;
    tr->piece[n - 1].s_m = acc;
    tr->cstop[0] = 0;     /* the start is where the robot is, not a stop */
    tr->cstop[n - 1] = 1; /* the goal */
    tr->ccount = n;
    tr->count = 0;
    tr->segment = 0;
    tr->turning = 0;
    tr->reached = 0;
    curve_profile(tr);
    return IMOABC_OK;
}

/* Where P is with respect to piece i: how far along it (may be < 0 or
 * beyond its length), the signed distance to its left, the tangent and
 * the curvature there, and the projection. */
typedef struct {
    double along_m, cross_m, theta_rad, k_1_m;
    imoabc_point_t ref;
} tr_proj_t;

static tr_proj_t curve_project(const imoabc_tracker_t *tr, int32_t i, imoabc_point_t p)
{
    const imoabc_tracker_piece_t *pa = &tr->piece[i], *pb = &tr->piece[i + 1];
    imoabc_point_t a = {pa->x, pa->y}, b = {pb->x, pb->y};
    double c = dist(a, b), ux = (b.x - a.x) / c, uy = (b.y - a.y) / c, k = pa->k_1_m;
    tr_proj_t q;

    q.k_1_m = k;
    if (fabs(k) <= TR_STRAIGHT_1_M) {
        q.along_m = (p.x - a.x) * ux + (p.y - a.y) * uy;
        q.cross_m = ux * (p.y - a.y) - uy * (p.x - a.x);
        q.theta_rad = atan2(uy, ux);
        q.ref.x = a.x + q.along_m * ux;
        q.ref.y = a.y + q.along_m * uy;
    } else {
        /* The centre lies on the chord's bisector, to the left for k > 0,
         * at sqrt(rho^2 - (c / 2)^2) from the chord (the shorter arc). */
        double rho = 1.0 / fabs(k), sg = k > 0.0 ? 1.0 : -1.0;
        double h = sqrt(fmax(rho * rho - 0.25 * c * c, 0.0)), d, ang_a, ang_p;
        imoabc_point_t ctr;
        ctr.x = 0.5 * (a.x + b.x) - sg * h * uy;
        ctr.y = 0.5 * (a.y + b.y) + sg * h * ux;
        d = dist(ctr, p);
        ang_a = atan2(a.y - ctr.y, a.x - ctr.x);
        ang_p = d > 0.0 ? atan2(p.y - ctr.y, p.x - ctr.x) : ang_a;
        q.along_m = sg * imoabc_angle_wrap(ang_p - ang_a) * rho;
        q.cross_m = sg * (rho - d);
        q.theta_rad = imoabc_angle_wrap(ang_p + sg * 0.5 * IMOABC_PI);
        q.ref.x = ctr.x + rho * cos(ang_p);
        q.ref.y = ctr.y + rho * sin(ang_p);
    }
    return q;
}

/* Step 1 on a curve: leave behind the pieces P has passed; a stop sample
 * only within goal_tolerance of it along the curve (the goal: reached; a
 * kept corner: turn in place onto the next piece). */
static void curve_advance(imoabc_tracker_t *tr, imoabc_point_t p)
{
    int32_t k;

    for (k = 0; k < tr->ccount && tr->segment + 1 < tr->ccount; ++k) {
        int32_t i = tr->segment;
        tr_proj_t q = curve_project(tr, i, p);
        double rest = tr->piece[i].len_m - q.along_m;

        if (tr->cstop[i + 1]) {
            if (rest > tr->cfg.goal_tolerance_m) {
                break;
            }
            if (i + 2 == tr->ccount) {
                tr->reached = 1;
                tr->turning = 0;
                break;
            }
            tr->segment = i + 1;
            tr->turning = 1; /* a kept corner: stop and turn */
            break;
        }
        if (rest > 0.0) {
            break;
        }
        tr->segment = i + 1;
    }
}

/* Distance (metres) from p to the curve ahead, by the chords of its
 * pieces (an arc of at most pi/8 is within 2 % of its radius of them). */
static double curve_off_path(const imoabc_tracker_t *tr, imoabc_point_t p)
{
    double best = HUGE_VAL;
    int32_t i;

    for (i = tr->segment; i + 1 < tr->ccount; ++i) {
        imoabc_point_t a = {tr->piece[i].x, tr->piece[i].y};
        imoabc_point_t b = {tr->piece[i + 1].x, tr->piece[i + 1].y};
        double len, t = clampd(project(a, b, p, &len), 0.0, 1.0);
        best = fmin(best, dist(p, lerp(a, b, t)));
    }
    if (tr->segment + 1 >= tr->ccount) {
        imoabc_point_t g = {tr->piece[tr->ccount - 1].x, tr->piece[tr->ccount - 1].y};
        best = dist(p, g);
    }
    return best;
}

/* What one control step wants, before the limits. */
typedef struct {
    double v, w;            /* body twist, m/s, rad/s */
    double alpha;           /* heading error, signed, rad */
    double cross;           /* cross-track error, m */
    double to_goal;         /* along the path, m */
    imoabc_point_t carrot;  /* pursued or reference point, metres */
} tr_want_t;

/* The spin's turn rate for heading error alpha: slowing so that the turn
 * ends on the heading rather than overshooting it, |w| <= sqrt(2 a
 * |alpha|) with the angular deceleration the wheels allow (halved). */
static double spin_rate(const imoabc_tracker_t *tr, double alpha)
{
    const imoabc_robot_t *r = &tr->robot;
    double w_cap = 2.0 * r->wheel_radius_m * r->max_wheel_speed_rad_s / r->track_width_m;
    double w_acc = r->wheel_radius_m * r->max_wheel_accel_rad_s2 / r->track_width_m;

    w_cap = fmin(fmin(w_cap, tr->cfg.max_turn_rate_rad_s), sqrt(2.0 * w_acc * fabs(alpha)));
    return clampd(tr->cfg.turn_gain_1_s * alpha, -w_cap, w_cap);
}

/* Within the turn-rate bound, keeping the curvature: a larger w lowers v. */
static void cap_turn_rate(const imoabc_tracker_config_t *c, tr_want_t *m)
{
    if (fabs(m->w) > c->max_turn_rate_rad_s) {
        m->v *= c->max_turn_rate_rad_s / fabs(m->w);
        m->w = m->w > 0.0 ? c->max_turn_rate_rad_s : -c->max_turn_rate_rad_s;
    }
}

/* Curvature of the curve d metres beyond along on piece i, never looking
 * past the next stop sample (the robot stops there). Bounded by the
 * samples. */
static double curve_k_ahead(const imoabc_tracker_t *tr, int32_t i, double along, double d)
{
    double left = fmax(along, 0.0) + d;
    int32_t j = i, k;

    for (k = 0; k < tr->ccount && j + 2 < tr->ccount; ++k) {
        if (left <= tr->piece[j].len_m || tr->cstop[j + 1]) {
            break;
        }
        left -= tr->piece[j].len_m;
        ++j;
    }
    return tr->piece[j].k_1_m;
}

/* Steps 1-4 on a curve. */
static void curve_want(imoabc_tracker_t *tr, const imoabc_pose_t *pose, imoabc_point_t p,
                       tr_want_t *m)
{
    const imoabc_tracker_config_t *c = &tr->cfg;
    const double L = c->track_length_m;
    int32_t i;
    tr_proj_t q;
    double rest, u, v_cap = v_cap_of(tr), k, fb, den;

    curve_advance(tr, p);
    i = tr->segment < tr->ccount - 1 ? tr->segment : tr->ccount - 2;
    q = curve_project(tr, i, p);
    rest = tr->piece[i].len_m - q.along_m;
    m->cross = q.cross_m;
    m->carrot = q.ref;
    m->to_goal = tr->piece[tr->ccount - 1].s_m - tr->piece[i].s_m -
                 clampd(q.along_m, 0.0, tr->piece[i].len_m);
    if (tr->reached) {
        return;
    }
    m->alpha = imoabc_angle_wrap(q.theta_rad - pose->theta_rad);
    if (fabs(m->alpha) > c->turn_in_place_rad) {
        tr->turning = 1;
    } else if (tr->turning && fabs(m->alpha) < c->turn_exit_rad) {
        tr->turning = 0;
    }
    if (tr->turning) {
        m->w = spin_rate(tr, m->alpha);
        return;
    }
    /* Speed: the piece's, and what lets the robot slow to the next
     * sample's; a creep speed before a stop so that it arrives. */
    u = tr->piece[i + 1].v_max_m_s;
    m->v = fmin(speed_on(tr, q.k_1_m, v_cap), sqrt(u * u + 2.0 * decel_of(tr) * fmax(rest, 0.0)));
    m->v = fmax(m->v, fmin(c->min_speed_m_s, v_cap));
    m->v *= fmax(cos(m->alpha), 0.1);
    /* Curvature: the curve's a little ahead (the wheels and the link take
     * that long to follow a change), corrected for the offset, plus
     * feedback on the cross-track and heading errors (e_th = -alpha). */
    den = fmax(1.0 - q.k_1_m * q.cross_m, 0.5);
    fb = clampd(-q.cross_m / (L * L) + 2.0 * sin(m->alpha) / L, -2.0 / L, 2.0 / L);
    k = curve_k_ahead(tr, i, q.along_m, m->v * c->preview_time_s) * cos(m->alpha) / den + fb;
    m->w = k * m->v;
    cap_turn_rate(c, m);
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
    if (tr->segment + 2 == tr->count && dist(p, tr->pt[tr->count - 1]) < c->goal_tolerance_m) {
        tr->reached = 1;
        tr->turning = 0;
    }
    if (tr->reached) {
        return;
    }
    dc = dist(p, m->carrot);
    m->alpha = imoabc_angle_wrap(atan2(m->carrot.y - p.y, m->carrot.x - p.x) - pose->theta_rad);
    if (fabs(m->alpha) > c->turn_in_place_rad) {
        tr->turning = 1;
    } else if (tr->turning && fabs(m->alpha) < c->turn_exit_rad) {
        tr->turning = 0;
    }
    if (tr->turning) {
        m->w = spin_rate(tr, m->alpha);
        return;
    }
    m->v = fmin(v_cap_of(tr), sqrt(2.0 * decel_of(tr) * to_stop));
    m->v = fmax(m->v, fmin(c->min_speed_m_s, v_cap_of(tr)));
    /* Slow down while the heading is still off, as regulated pure
     * pursuit does; alpha is below turn_in_place_rad <= pi here. */
    m->v *= fmax(cos(m->alpha), 0.1);
    m->w = dc > 0.0 ? 2.0 * sin(m->alpha) / dc * m->v : 0.0;
    cap_turn_rate(c, m);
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
        curve_want(tr, pose, p, &m);
    } else if (tr->count >= 2 && !tr->reached) {
        path_want(tr, pose, p, &m);
    }
    if (tr->reached) {
        m.v = 0.0;
        m.w = 0.0;
        m.alpha = 0.0;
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
    out->goal_reached = tr->reached;
    out->turning_in_place = tr->turning;
    out->limited = limited;
    out->segment = tr->segment;
    out->heading_error_rad = m.alpha;
    out->cross_track_m = m.cross;
    out->off_path_m = tr->ccount >= 2 ? curve_off_path(tr, p)
                      : tr->count >= 2 ? off_path(tr, p)
                                       : 0.0;
    out->distance_to_goal_m = tr->reached ? 0.0 : m.to_goal;
    out->carrot.x = m.carrot.x / c->map_unit_m;
    out->carrot.y = m.carrot.y / c->map_unit_m;
    return IMOABC_OK;
}
