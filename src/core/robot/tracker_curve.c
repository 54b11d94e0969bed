/* tracker_curve.c - following a sampled curve (tracker.h, "curves"): the
 * samples checked and turned into pieces, the speed profile along them,
 * where the robot is on them, and the steering (feed-forward curvature with
 * a short preview, plus feedback on cross-track and heading error). */
#include <math.h>
#include <stddef.h>
#include <string.h>

#include "core/robot/tracker_internal.h"

/* Length along the curve of the piece from a to b of curvature k (the
 * shorter arc), or -1 when no circle of curvature k passes both. */
static double piece_length(imoabc_point_t a, imoabc_point_t b, double k)
{
    double c = imoabc_tr_dist(a, b), h = 0.5 * c * fabs(k);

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
        if (*n > 0 && imoabc_tr_dist(last, q) < TR_MIN_SEG_M) {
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
    const double v_cap = imoabc_tr_v_cap_of(tr), a = imoabc_tr_decel_of(tr);
    int32_t n = tr->ccount, j;

    tr->piece[0].v_max_m_s = imoabc_tr_speed_on(tr, tr->piece[0].k_1_m, v_cap);
    for (j = 1; j < n; ++j) {
        tr->piece[j].v_max_m_s =
            tr->cstop[j] ? 0.0
                         : fmin(imoabc_tr_speed_on(tr, tr->piece[j - 1].k_1_m, v_cap),
                                imoabc_tr_speed_on(tr, tr->piece[j].k_1_m, v_cap));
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
    tr->has_heading = 0;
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
    double c = imoabc_tr_dist(a, b), ux = (b.x - a.x) / c, uy = (b.y - a.y) / c, k = pa->k_1_m;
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
        d = imoabc_tr_dist(ctr, p);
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
double imoabc_tr_curve_off_path(const imoabc_tracker_t *tr, imoabc_point_t p)
{
    double best = HUGE_VAL;
    int32_t i;

    for (i = tr->segment; i + 1 < tr->ccount; ++i) {
        imoabc_point_t a = {tr->piece[i].x, tr->piece[i].y};
        imoabc_point_t b = {tr->piece[i + 1].x, tr->piece[i + 1].y};
        double len, t = imoabc_tr_clampd(imoabc_tr_project(a, b, p, &len), 0.0, 1.0);
        best = fmin(best, imoabc_tr_dist(p, imoabc_tr_lerp(a, b, t)));
    }
    if (tr->segment + 1 >= tr->ccount) {
        imoabc_point_t g = {tr->piece[tr->ccount - 1].x, tr->piece[tr->ccount - 1].y};
        best = imoabc_tr_dist(p, g);
    }
    return best;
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
void imoabc_tr_curve_want(imoabc_tracker_t *tr, const imoabc_pose_t *pose, imoabc_point_t p,
                       tr_want_t *m)
{
    const imoabc_tracker_config_t *c = &tr->cfg;
    const double L = c->track_length_m;
    int32_t i;
    tr_proj_t q;
    double rest, u, v_cap = imoabc_tr_v_cap_of(tr), k, fb, den;

    curve_advance(tr, p);
    i = tr->segment < tr->ccount - 1 ? tr->segment : tr->ccount - 2;
    q = curve_project(tr, i, p);
    rest = tr->piece[i].len_m - q.along_m;
    m->cross = q.cross_m;
    m->carrot = q.ref;
    m->to_goal = tr->piece[tr->ccount - 1].s_m - tr->piece[i].s_m -
                 imoabc_tr_clampd(q.along_m, 0.0, tr->piece[i].len_m);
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
        m->w = imoabc_tr_spin_rate(tr, m->alpha);
        return;
    }
    /* Speed: the piece's, and what lets the robot slow to the next
     * sample's; a creep speed before a stop so that it arrives. */
    u = tr->piece[i + 1].v_max_m_s;
    m->v = fmin(imoabc_tr_speed_on(tr, q.k_1_m, v_cap), sqrt(u * u + 2.0 * imoabc_tr_decel_of(tr) * fmax(rest, 0.0)));
    m->v = fmax(m->v, fmin(c->min_speed_m_s, v_cap));
    m->v *= fmax(cos(m->alpha), 0.1);
    /* Curvature: the curve's a little ahead (the wheels and the link take
     * that long to follow a change), corrected for the offset, plus
     * feedback on the cross-track and heading errors (e_th = -alpha). */
    den = fmax(1.0 - q.k_1_m * q.cross_m, 0.5);
    fb = imoabc_tr_clampd(-q.cross_m / (L * L) + 2.0 * sin(m->alpha) / L, -2.0 / L, 2.0 / L);
    k = curve_k_ahead(tr, i, q.along_m, m->v * c->preview_time_s) * cos(m->alpha) / den + fb;
    m->w = k * m->v;
    imoabc_tr_cap_turn_rate(c, m);
}
