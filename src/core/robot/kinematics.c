/* kinematics.c - differential-drive model of paper 2.1 (see kinematics.h). */
#include "imoabc/kinematics.h"
#include "imoabc/grid.h"

#include <math.h>
#include <stddef.h>

#define KIN_TWO_PI (2.0 * IMOABC_PI)

void imoabc_robot_default(imoabc_robot_t *r)
{
    r->wheel_radius_m = 0.015;
    r->track_width_m = 0.045;
    r->centroid_offset_m = 0.01;
    r->body_length_m = 0.06;
    r->body_width_m = 0.045;
    r->max_wheel_speed_rad_s = 30.0;
    r->max_wheel_accel_rad_s2 = 60.0;
}

static int finite_pos(double x)
{
    return isfinite(x) && x > 0.0;
}

imoabc_status_t imoabc_robot_check(const imoabc_robot_t *r)
{
    if (r == NULL) {
        return IMOABC_ERR_INVAL;
    }
    if (!finite_pos(r->wheel_radius_m) || !finite_pos(r->track_width_m) ||
        !finite_pos(r->body_length_m) || !finite_pos(r->body_width_m) ||
        !finite_pos(r->max_wheel_speed_rad_s) || !finite_pos(r->max_wheel_accel_rad_s2)) {
        return IMOABC_ERR_INVAL;
    }
    if (!isfinite(r->centroid_offset_m) || r->centroid_offset_m < 0.0) {
        return IMOABC_ERR_INVAL;
    }
    return IMOABC_OK;
}

double imoabc_angle_wrap(double theta_rad)
{
    double t;

    if (!isfinite(theta_rad)) {
        return theta_rad;
    }
    /* remainder() lands in [-pi, pi] in one step, with no loop whose count
     * would depend on the size of the input. */
    t = remainder(theta_rad, KIN_TWO_PI);
    if (t <= -IMOABC_PI) {
        t += KIN_TWO_PI;
    }
    if (t > IMOABC_PI) {
        t -= KIN_TWO_PI;
    }
    return t;
}

imoabc_status_t imoabc_kinematics_forward(const imoabc_robot_t *r, double w1_rad_s,
                                          double w2_rad_s, double *v_m_s, double *w_rad_s)
{
    if (v_m_s == NULL || w_rad_s == NULL || imoabc_robot_check(r) != IMOABC_OK ||
        !isfinite(w1_rad_s) || !isfinite(w2_rad_s)) {
        return IMOABC_ERR_INVAL;
    }
    {
        double v = r->wheel_radius_m * (w1_rad_s + w2_rad_s) * 0.5;
        /* Standard form; the paper's eq. 2.4 divides by 2 instead of by l. */
        double w = r->wheel_radius_m * (w1_rad_s - w2_rad_s) / r->track_width_m;
        if (!isfinite(v) || !isfinite(w)) {
            return IMOABC_ERR_INVAL; /* finite wheel speeds, but beyond a double */
        }
        *v_m_s = v;
        *w_rad_s = w;
    }
    return IMOABC_OK;
}

imoabc_status_t imoabc_kinematics_inverse(const imoabc_robot_t *r, double v_m_s,
                                          double w_rad_s, double *w1_rad_s, double *w2_rad_s)
{
    double half;

    if (w1_rad_s == NULL || w2_rad_s == NULL || imoabc_robot_check(r) != IMOABC_OK ||
        !isfinite(v_m_s) || !isfinite(w_rad_s)) {
        return IMOABC_ERR_INVAL;
    }
    half = 0.5 * w_rad_s * r->track_width_m;
    if (!isfinite((v_m_s + half) / r->wheel_radius_m) ||
        !isfinite((v_m_s - half) / r->wheel_radius_m)) {
        return IMOABC_ERR_INVAL; /* finite speeds, but beyond a double */
    }
    *w1_rad_s = (v_m_s + half) / r->wheel_radius_m;
    *w2_rad_s = (v_m_s - half) / r->wheel_radius_m;
    return IMOABC_OK;
}

imoabc_status_t imoabc_kinematics_limit(const imoabc_robot_t *r, double prev_w1_rad_s,
                                        double prev_w2_rad_s, double want_w1_rad_s,
                                        double want_w2_rad_s, double dt_s, double *w1_rad_s,
                                        double *w2_rad_s, int32_t *limited)
{
    double a = want_w1_rad_s, b = want_w2_rad_s, big, d1, d2, dmax, step;
    int32_t changed = 0;

    if (w1_rad_s == NULL || w2_rad_s == NULL || imoabc_robot_check(r) != IMOABC_OK ||
        !isfinite(prev_w1_rad_s) || !isfinite(prev_w2_rad_s) || !isfinite(a) ||
        !isfinite(b) || !isfinite(dt_s) || dt_s <= 0.0) {
        return IMOABC_ERR_INVAL;
    }
    /* 1. Speed: scale both wheels alike so the curvature survives. */
    big = fmax(fabs(a), fabs(b));
    if (big > r->max_wheel_speed_rad_s) {
        a *= r->max_wheel_speed_rad_s / big;
        b *= r->max_wheel_speed_rad_s / big;
        changed = 1;
    }
    /* 2. Acceleration: a common fraction of the way from the previous
     * command. The previous command may itself be beyond the speed limit
     * (a caller's first call); the result is then still moved towards the
     * limited request, and clamped below. */
    d1 = a - prev_w1_rad_s;
    d2 = b - prev_w2_rad_s;
    dmax = fmax(fabs(d1), fabs(d2));
    step = r->max_wheel_accel_rad_s2 * dt_s;
    if (dmax > step) {
        double f = step / dmax;
        a = prev_w1_rad_s + f * d1;
        b = prev_w2_rad_s + f * d2;
        changed = 1;
    }
    /* Rounding in the two steps above must never leave a wheel a hair
     * beyond its speed limit. */
    a = fmin(fmax(a, -r->max_wheel_speed_rad_s), r->max_wheel_speed_rad_s);
    b = fmin(fmax(b, -r->max_wheel_speed_rad_s), r->max_wheel_speed_rad_s);
    *w1_rad_s = a;
    *w2_rad_s = b;
    if (limited != NULL) {
        *limited = changed;
    }
    return IMOABC_OK;
}

/* sin(x) / x, accurate near 0 where the quotient loses all its digits. */
static double sinc(double x)
{
    double x2 = x * x;

    if (fabs(x) < 1e-4) {
        /* Taylor series; the next term, x^6 / 5040, is below 1e-27. */
        return 1.0 - x2 / 6.0 + x2 * x2 / 120.0;
    }
    return sin(x) / x;
}

imoabc_status_t imoabc_kinematics_integrate(const imoabc_pose_t *in, double v, double w_rad_s,
                                            double dt_s, imoabc_pose_t *out)
{
    double half, chord, mid, th;

    if (in == NULL || out == NULL || !isfinite(in->x) || !isfinite(in->y) ||
        !isfinite(in->theta_rad) || !isfinite(v) || !isfinite(w_rad_s) || !isfinite(dt_s) ||
        dt_s < 0.0) {
        return IMOABC_ERR_INVAL;
    }
    /* Exact solution of eq. 2.1 for constant v, w: the chord of the arc has
     * length v dt sinc(w dt / 2) and points along the mean heading. This
     * form has no 1 / w and so needs no special case for straight motion. */
    half = 0.5 * w_rad_s * dt_s;
    chord = v * dt_s * sinc(half);
    th = in->theta_rad;
    mid = th + half;
    if (!isfinite(half) || !isfinite(chord) || !isfinite(in->x + chord * cos(mid)) ||
        !isfinite(in->y + chord * sin(mid))) {
        return IMOABC_ERR_INVAL; /* finite inputs, but a pose beyond a double */
    }
    out->x = in->x + chord * cos(mid);
    out->y = in->y + chord * sin(mid);
    out->theta_rad = imoabc_angle_wrap(th + 2.0 * half);
    return IMOABC_OK;
}

imoabc_status_t imoabc_kinematics_centroid(const imoabc_pose_t *p, double d, imoabc_pose_t *c)
{
    double th;

    if (p == NULL || c == NULL || !isfinite(p->x) || !isfinite(p->y) ||
        !isfinite(p->theta_rad) || !isfinite(d) || d < 0.0) {
        return IMOABC_ERR_INVAL;
    }
    th = p->theta_rad;
    c->x = p->x - d * cos(th);
    c->y = p->y - d * sin(th);
    c->theta_rad = th;
    return IMOABC_OK;
}

imoabc_status_t imoabc_kinematics_centroid_velocity(double theta_rad, double v, double w_rad_s,
                                                    double d, double *vx, double *vy)
{
    if (vx == NULL || vy == NULL || !isfinite(theta_rad) || !isfinite(v) ||
        !isfinite(w_rad_s) || !isfinite(d) || d < 0.0) {
        return IMOABC_ERR_INVAL;
    }
    *vx = v * cos(theta_rad) + d * w_rad_s * sin(theta_rad);
    *vy = v * sin(theta_rad) - d * w_rad_s * cos(theta_rad);
    return IMOABC_OK;
}
