/* test_kinematics.c - the robot model against closed forms (paper 2.1). */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>

#include "imoabc/grid.h"
#include "imoabc/kinematics.h"


/* assert_float_equal casts to float; this keeps double precision. */
#define assert_near(a, b, tol) \
    assert_true(fabs((double)(a) - (double)(b)) <= (tol))

static imoabc_robot_t robot_r1(void)
{
    imoabc_robot_t r;

    imoabc_robot_default(&r);
    r.wheel_radius_m = 0.05;
    r.track_width_m = 0.4;
    return r;
}

static void test_defaults_valid(void **state)
{
    imoabc_robot_t r;

    (void)state;
    imoabc_robot_default(&r);
    assert_int_equal(imoabc_robot_check(&r), IMOABC_OK);
    /* The body must hold its wheels. */
    assert_true(r.body_width_m >= r.track_width_m);
}

static void test_robot_check_rejects(void **state)
{
    imoabc_robot_t r, bad;

    (void)state;
    imoabc_robot_default(&r);
    assert_int_equal(imoabc_robot_check(NULL), IMOABC_ERR_INVAL);
    bad = r; bad.wheel_radius_m = 0.0;
    assert_int_equal(imoabc_robot_check(&bad), IMOABC_ERR_INVAL);
    bad = r; bad.track_width_m = -1.0;
    assert_int_equal(imoabc_robot_check(&bad), IMOABC_ERR_INVAL);
    bad = r; bad.centroid_offset_m = -0.01;
    assert_int_equal(imoabc_robot_check(&bad), IMOABC_ERR_INVAL);
    bad = r; bad.body_length_m = NAN;
    assert_int_equal(imoabc_robot_check(&bad), IMOABC_ERR_INVAL);
    bad = r; bad.body_width_m = INFINITY;
    assert_int_equal(imoabc_robot_check(&bad), IMOABC_ERR_INVAL);
    bad = r; bad.max_wheel_speed_rad_s = 0.0;
    assert_int_equal(imoabc_robot_check(&bad), IMOABC_ERR_INVAL);
    bad = r; bad.max_wheel_accel_rad_s2 = -2.0;
    assert_int_equal(imoabc_robot_check(&bad), IMOABC_ERR_INVAL);
}

/* Hand-worked: R = 0.05, l = 0.4. w1 = 10, w2 = 6: v = 0.05 * 16 / 2 = 0.4,
 * w = 0.05 * 4 / 0.4 = 0.5. The paper's printed eq. 2.4 would give 0.1. */
static void test_forward_inverse(void **state)
{
    imoabc_robot_t r = robot_r1();
    double v, w, w1, w2;

    (void)state;
    assert_int_equal(imoabc_kinematics_forward(&r, 10.0, 6.0, &v, &w), IMOABC_OK);
    assert_near(v, 0.4, 1e-12);
    assert_near(w, 0.5, 1e-12);
    assert_int_equal(imoabc_kinematics_inverse(&r, 0.4, 0.5, &w1, &w2), IMOABC_OK);
    assert_near(w1, 10.0, 1e-12);
    assert_near(w2, 6.0, 1e-12);
    /* Equal wheels: straight line; opposite wheels: turn in place. */
    assert_int_equal(imoabc_kinematics_forward(&r, 3.0, 3.0, &v, &w), IMOABC_OK);
    assert_near(w, 0.0, 0.0);
    assert_near(v, 0.15, 1e-12);
    assert_int_equal(imoabc_kinematics_forward(&r, 4.0, -4.0, &v, &w), IMOABC_OK);
    assert_near(v, 0.0, 0.0);
    assert_near(w, 1.0, 1e-12);

    assert_int_equal(imoabc_kinematics_forward(&r, NAN, 0.0, &v, &w), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_kinematics_forward(&r, 0.0, 0.0, NULL, &w), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_kinematics_forward(NULL, 0.0, 0.0, &v, &w), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_kinematics_inverse(&r, INFINITY, 0.0, &w1, &w2), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_kinematics_inverse(&r, 0.0, 0.0, &w1, NULL), IMOABC_ERR_INVAL);
    /* Finite inputs whose results are beyond a double: refused, not inf. */
    v = 1.0;
    assert_int_equal(imoabc_kinematics_forward(&r, 1.7e308, 1.7e308, &v, &w), IMOABC_ERR_INVAL);
    assert_near(v, 1.0, 0.0);
    assert_int_equal(imoabc_kinematics_inverse(&r, 1.7e308, 1.7e308, &w1, &w2),
                     IMOABC_ERR_INVAL);
    {
        imoabc_pose_t p = {0.0, 0.0, 0.0}, q = {5.0, 5.0, 0.0};
        assert_int_equal(imoabc_kinematics_integrate(&p, 1e308, 0.0, 1e10, &q), IMOABC_ERR_INVAL);
        assert_near(q.x, 5.0, 0.0);
    }
}

/* Straight line: theta = 30 deg, v = 2, dt = 3 -> moves 6 along the heading. */
static void test_integrate_straight(void **state)
{
    imoabc_pose_t p = {1.0, 2.0, IMOABC_PI / 6.0}, q;

    (void)state;
    assert_int_equal(imoabc_kinematics_integrate(&p, 2.0, 0.0, 3.0, &q), IMOABC_OK);
    assert_near(q.x, 1.0 + 6.0 * cos(IMOABC_PI / 6.0), 1e-12);
    assert_near(q.y, 2.0 + 6.0 * sin(IMOABC_PI / 6.0), 1e-12);
    assert_near(q.theta_rad, IMOABC_PI / 6.0, 1e-15);
}

/* Constant curvature: from the origin heading +x, v = 1, w = 0.5 is a circle
 * of radius 2 about (0, 2): after time t, (2 sin(wt), 2 - 2 cos(wt)). One
 * big step and a thousand small ones must both land on it (no Euler drift). */
static void test_integrate_arc(void **state)
{
    imoabc_pose_t p = {0.0, 0.0, 0.0}, q;
    double t = 2.0, a = 0.5 * t;
    int i;

    (void)state;
    assert_int_equal(imoabc_kinematics_integrate(&p, 1.0, 0.5, t, &q), IMOABC_OK);
    assert_near(q.x, 2.0 * sin(a), 1e-12);
    assert_near(q.y, 2.0 - 2.0 * cos(a), 1e-12);
    assert_near(q.theta_rad, a, 1e-12);
    q = p;
    for (i = 0; i < 1000; ++i) {
        assert_int_equal(imoabc_kinematics_integrate(&q, 1.0, 0.5, t / 1000.0, &q), IMOABC_OK);
    }
    assert_near(q.x, 2.0 * sin(a), 1e-10);
    assert_near(q.y, 2.0 - 2.0 * cos(a), 1e-10);
    /* A full circle returns to the start, heading wrapped. */
    assert_int_equal(imoabc_kinematics_integrate(&p, 1.0, 0.5, 4.0 * IMOABC_PI, &q), IMOABC_OK);
    assert_near(q.x, 0.0, 1e-12);
    assert_near(q.y, 0.0, 1e-12);
    assert_near(fabs(q.theta_rad), 0.0, 1e-12);
    /* Tiny angular speed: matches the straight line to first order. */
    assert_int_equal(imoabc_kinematics_integrate(&p, 1.0, 1e-12, 1.0, &q), IMOABC_OK);
    assert_near(q.x, 1.0, 1e-12);
    assert_near(q.y, 0.5e-12, 1e-15);
}

/* Turn in place: v = 0 keeps P fixed; the heading wraps into (-pi, pi]. */
static void test_integrate_turn_in_place(void **state)
{
    imoabc_pose_t p = {3.0, -1.0, 3.0}, q;

    (void)state;
    assert_int_equal(imoabc_kinematics_integrate(&p, 0.0, 1.0, 0.5, &q), IMOABC_OK);
    assert_near(q.x, 3.0, 0.0);
    assert_near(q.y, -1.0, 0.0);
    assert_near(q.theta_rad, 3.5 - 2.0 * IMOABC_PI, 1e-12);
    assert_int_equal(imoabc_kinematics_integrate(&p, 0.0, 1.0, -0.5, &q), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_kinematics_integrate(&p, NAN, 1.0, 0.5, &q), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_kinematics_integrate(NULL, 0.0, 1.0, 0.5, &q), IMOABC_ERR_INVAL);
    p.x = INFINITY;
    assert_int_equal(imoabc_kinematics_integrate(&p, 0.0, 1.0, 0.5, &q), IMOABC_ERR_INVAL);
}

static void test_angle_wrap(void **state)
{
    (void)state;
    assert_near(imoabc_angle_wrap(IMOABC_PI), IMOABC_PI, 1e-15);
    assert_near(imoabc_angle_wrap(-IMOABC_PI), IMOABC_PI, 1e-15);
    assert_near(imoabc_angle_wrap(3.0 * IMOABC_PI / 2.0), -IMOABC_PI / 2.0, 1e-12);
    assert_near(imoabc_angle_wrap(1e6), remainder(1e6, 2.0 * IMOABC_PI), 1e-9);
    assert_true(isnan(imoabc_angle_wrap(NAN)));
}

/* Eq. 2.2 and 2.3: C = P - d (cos, sin); and the derivative of C along an
 * exact arc, taken by central differences, matches eq. 2.3. */
static void test_centroid(void **state)
{
    imoabc_pose_t p = {1.0, 1.0, IMOABC_PI / 2.0}, c, a, b, ca, cb;
    double d = 0.25, v = 0.7, w = -1.3, h = 1e-5, vx, vy;

    (void)state;
    assert_int_equal(imoabc_kinematics_centroid(&p, d, &c), IMOABC_OK);
    assert_near(c.x, 1.0, 1e-15);
    assert_near(c.y, 0.75, 1e-15);
    assert_near(c.theta_rad, IMOABC_PI / 2.0, 0.0);

    p.theta_rad = 0.4;
    assert_int_equal(imoabc_kinematics_integrate(&p, v, w, h, &b), IMOABC_OK);
    assert_int_equal(imoabc_kinematics_integrate(&p, -v, -w, h, &a), IMOABC_OK);
    assert_int_equal(imoabc_kinematics_centroid(&a, d, &ca), IMOABC_OK);
    assert_int_equal(imoabc_kinematics_centroid(&b, d, &cb), IMOABC_OK);
    assert_int_equal(imoabc_kinematics_centroid_velocity(0.4, v, w, d, &vx, &vy), IMOABC_OK);
    assert_near(vx, (cb.x - ca.x) / (2.0 * h), 1e-8);
    assert_near(vy, (cb.y - ca.y) / (2.0 * h), 1e-8);

    assert_int_equal(imoabc_kinematics_centroid(&p, -1.0, &c), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_kinematics_centroid(NULL, d, &c), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_kinematics_centroid_velocity(NAN, v, w, d, &vx, &vy),
                     IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_kinematics_centroid_velocity(0.0, v, w, d, NULL, &vy),
                     IMOABC_ERR_INVAL);
}

/* Limits: max wheel speed 30, accel 60 rad/s^2, dt 0.05 -> 3 rad/s a step. */
static void test_limit(void **state)
{
    imoabc_robot_t r;
    double a, b;
    int32_t lim = 0;

    (void)state;
    imoabc_robot_default(&r);
    /* Within limits: unchanged. */
    assert_int_equal(imoabc_kinematics_limit(&r, 1.0, 1.0, 2.0, 0.5, 0.05, &a, &b, &lim),
                     IMOABC_OK);
    assert_near(a, 2.0, 0.0);
    assert_near(b, 0.5, 0.0);
    assert_int_equal(lim, 0);
    /* Speed: (60, 30) scales to (30, 15), keeping the ratio; with no
     * acceleration bound in the way (big dt). */
    assert_int_equal(imoabc_kinematics_limit(&r, 0.0, 0.0, 60.0, 30.0, 10.0, &a, &b, &lim),
                     IMOABC_OK);
    assert_near(a, 30.0, 1e-12);
    assert_near(b, 15.0, 1e-12);
    assert_int_equal(lim, 1);
    /* Acceleration: from rest towards (10, 5) moves the common fraction 3/10. */
    assert_int_equal(imoabc_kinematics_limit(&r, 0.0, 0.0, 10.0, 5.0, 0.05, &a, &b, &lim),
                     IMOABC_OK);
    assert_near(a, 3.0, 1e-12);
    assert_near(b, 1.5, 1e-12);
    assert_int_equal(lim, 1);
    /* A previous command beyond the speed limit still ends within it. */
    assert_int_equal(imoabc_kinematics_limit(&r, 40.0, 40.0, 40.0, 40.0, 0.05, &a, &b, NULL),
                     IMOABC_OK);
    assert_true(a <= 30.0 && b <= 30.0);

    assert_int_equal(imoabc_kinematics_limit(&r, 0.0, 0.0, NAN, 0.0, 0.05, &a, &b, NULL),
                     IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_kinematics_limit(&r, 0.0, 0.0, 0.0, 0.0, 0.0, &a, &b, NULL),
                     IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_kinematics_limit(&r, 0.0, 0.0, 0.0, 0.0, 0.05, NULL, &b, NULL),
                     IMOABC_ERR_INVAL);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_defaults_valid),
        cmocka_unit_test(test_robot_check_rejects),
        cmocka_unit_test(test_forward_inverse),
        cmocka_unit_test(test_integrate_straight),
        cmocka_unit_test(test_integrate_arc),
        cmocka_unit_test(test_integrate_turn_in_place),
        cmocka_unit_test(test_angle_wrap),
        cmocka_unit_test(test_centroid),
        cmocka_unit_test(test_limit),
    };

    return cmocka_run_group_tests_name("kinematics", tests, NULL, NULL);
}
