/* test_tracker_curve.c - the tracker on sampled curves, against closed forms
 * and closed-loop runs with the exact integrator. The curves are written
 * here from their geometry (lines and circle arcs), not by the smoother,
 * except one, which is the smoother's curve of a right angle. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <string.h>

#include "imoabc/grid.h"
#include "imoabc/kinematics.h"
#include "imoabc/smooth.h"
#include "imoabc/tracker.h"

#define assert_near(a, b, tol) assert_true(fabs((double)(a) - (double)(b)) <= (tol))

#define MAX_S 1024

typedef struct {
    imoabc_robot_t robot;
    imoabc_tracker_config_t cfg;
    imoabc_tracker_t tr;
    imoabc_sample_t s[MAX_S];
    int32_t n;
} fixture_t;

static fixture_t fx;

static void setup_default(void)
{
    memset(&fx, 0, sizeof fx);
    imoabc_robot_default(&fx.robot);
    imoabc_tracker_config_default(&fx.cfg);
    assert_int_equal(imoabc_tracker_init(&fx.tr, &fx.cfg, &fx.robot), IMOABC_OK);
}

/* Append a sample at (x, y) whose piece to the next has curvature k. */
static void add(double x, double y, double k, uint32_t flags)
{
    assert_true(fx.n < MAX_S);
    fx.s[fx.n].x = x;
    fx.s[fx.n].y = y;
    fx.s[fx.n].curvature = k;
    fx.s[fx.n].flags = flags;
    fx.n++;
}

/* Samples of an arc about (cx, cy) of radius r from angle a0 to a1 (a1 >
 * a0: counter-clockwise, a left turn), pieces of them; the end point is
 * not written (it starts the next piece). */
static void add_arc(double cx, double cy, double r, double a0, double a1, int pieces)
{
    double k = a1 > a0 ? 1.0 / r : -1.0 / r;
    int i;

    for (i = 0; i < pieces; ++i) {
        double a = a0 + (a1 - a0) * i / pieces;
        add(cx + r * cos(a), cy + r * sin(a), k, 0u);
    }
}

/* What one closed-loop run saw. */
typedef struct {
    int steps, reached, stops, moving; /* moving: once above 0.2 m/s */
    double max_abs_cross_m, max_w_rad_s, max_acc_rad_s2, min_v_moving_m_s;
    double max_turn_rate_rad_s;
    imoabc_pose_t pose;
} run_t;

/* Drive the robot from pose with the exact integrator until the goal or
 * max_steps; check every command against the wheel limits (speed, and
 * acceleration from the previous command). A stop is the speed falling
 * below 1 mm/s after the robot moved, away from the goal. */
static run_t drive(imoabc_pose_t pose, int max_steps, double stop_from_s)
{
    imoabc_tracker_output_t out;
    run_t r;
    double p1 = 0.0, p2 = 0.0, t = 0.0;
    double acc = fx.robot.max_wheel_accel_rad_s2 * fx.cfg.dt_s;
    int i, was_moving = 0;

    memset(&r, 0, sizeof r);
    r.min_v_moving_m_s = 1e9;
    for (i = 0; i < max_steps; ++i) {
        double v, w;
        assert_int_equal(imoabc_tracker_update(&fx.tr, &pose, &out), IMOABC_OK);
        assert_true(fabs(out.w1_rad_s) <= fx.robot.max_wheel_speed_rad_s * (1.0 + 1e-12));
        assert_true(fabs(out.w2_rad_s) <= fx.robot.max_wheel_speed_rad_s * (1.0 + 1e-12));
        assert_true(fabs(out.w1_rad_s - p1) <= acc * (1.0 + 1e-9));
        assert_true(fabs(out.w2_rad_s - p2) <= acc * (1.0 + 1e-9));
        r.max_w_rad_s = fmax(r.max_w_rad_s, fmax(fabs(out.w1_rad_s), fabs(out.w2_rad_s)));
        r.max_acc_rad_s2 = fmax(r.max_acc_rad_s2, fmax(fabs(out.w1_rad_s - p1),
                                                       fabs(out.w2_rad_s - p2)) / fx.cfg.dt_s);
        p1 = out.w1_rad_s;
        p2 = out.w2_rad_s;
        assert_int_equal(imoabc_kinematics_forward(&fx.robot, p1, p2, &v, &w), IMOABC_OK);
        r.max_turn_rate_rad_s = fmax(r.max_turn_rate_rad_s, fabs(w));
        if (!out.goal_reached && t >= stop_from_s) {
            r.max_abs_cross_m = fmax(r.max_abs_cross_m, fabs(out.cross_track_m));
        }
        if (v > 0.05) {
            was_moving = 1;
        }
        if (v > 0.2) {
            r.moving = 1; /* up to speed: the start's ramp is over */
        }
        if (r.moving && !out.goal_reached && out.distance_to_goal_m > 0.05) {
            r.min_v_moving_m_s = fmin(r.min_v_moving_m_s, v);
        }
        if (was_moving && !out.goal_reached && out.distance_to_goal_m > 0.02) {
            if (fabs(v) < 1e-3) {
                r.stops++;
                was_moving = 0;
            }
        }
        if (out.goal_reached && fabs(p1) < 1e-12 && fabs(p2) < 1e-12) {
            r.reached = 1;
            break;
        }
        assert_int_equal(imoabc_kinematics_integrate(&pose, v / fx.cfg.map_unit_m, w,
                                                     fx.cfg.dt_s, &pose), IMOABC_OK);
        t += fx.cfg.dt_s;
    }
    r.steps = i;
    r.pose = pose;
    return r;
}

/* A straight line, the robot on it and heading along it: both wheels
 * equal at every step, the cross-track error 0, the goal reached. */
static void test_straight(void **state)
{
    imoabc_pose_t pose = {10.0, 20.0, atan2(30.0, 200.0)};
    imoabc_tracker_output_t out;
    int i;

    (void)state;
    setup_default();
    add(10.0, 20.0, 0.0, 0u);
    add(210.0, 50.0, 0.0, 0u);
    assert_int_equal(imoabc_tracker_set_curve(&fx.tr, fx.s, fx.n), IMOABC_OK);
    for (i = 0; i < 200; ++i) {
        double v, w;
        assert_int_equal(imoabc_tracker_update(&fx.tr, &pose, &out), IMOABC_OK);
        assert_near(out.w1_rad_s, out.w2_rad_s, 1e-9);
        assert_near(out.cross_track_m, 0.0, 1e-9);
        if (out.goal_reached) {
            break;
        }
        assert_int_equal(imoabc_kinematics_forward(&fx.robot, out.w1_rad_s, out.w2_rad_s, &v, &w),
                         IMOABC_OK);
        assert_int_equal(imoabc_kinematics_integrate(&pose, v / fx.cfg.map_unit_m, w,
                                                     fx.cfg.dt_s, &pose), IMOABC_OK);
    }
    assert_true(out.goal_reached);
    assert_true(hypot(pose.x - 210.0, pose.y - 50.0) <= 1.0);
}

/* Three quarters of a circle of radius r = 50 units (0.5 m), entered on
 * the arc with its tangent heading: in steady state the wheels turn at
 * v (1 +- l / (2 r)) / R_wheel, v the speed cap (0.3 m/s: the turn rate
 * v / r = 0.6 rad/s and the outer wheel 20.9 rad/s are within limits),
 * and the cross-track error is nil. Both directions. */
static void test_arc_steady_state(void **state)
{
    const double r_units = 50.0, r_m = 0.5;
    int dir;

    (void)state;
    for (dir = -1; dir <= 1; dir += 2) {
        imoabc_pose_t pose;
        imoabc_tracker_output_t out;
        double a1 = dir > 0 ? 1.5 * IMOABC_PI : -1.5 * IMOABC_PI, v, l, R;
        int i, seen = 0;

        setup_default();
        l = fx.robot.track_width_m;
        R = fx.robot.wheel_radius_m;
        v = fx.cfg.max_speed_m_s;
        add_arc(100.0, 100.0, r_units, 0.0, a1, 48);
        add(100.0 + r_units * cos(a1), 100.0 + r_units * sin(a1), 0.0, 0u);
        assert_int_equal(imoabc_tracker_set_curve(&fx.tr, fx.s, fx.n), IMOABC_OK);
        pose.x = 150.0;
        pose.y = 100.0;
        pose.theta_rad = dir * 0.5 * IMOABC_PI;
        for (i = 0; i < 400; ++i) {
            double vv, w;
            assert_int_equal(imoabc_tracker_update(&fx.tr, &pose, &out), IMOABC_OK);
            /* Past the speed-up (2 s) and before the slowing for the goal. */
            if (i * fx.cfg.dt_s > 2.0 && out.distance_to_goal_m > 0.5) {
                double left = v * (1.0 - 0.5 * l / r_m) / R, right = v * (1.0 + 0.5 * l / r_m) / R;
                if (dir < 0) {
                    double t = left;
                    left = right;
                    right = t;
                }
                assert_near(out.w1_rad_s, right, 1e-3 * right);
                assert_near(out.w2_rad_s, left, 1e-3 * right);
                assert_near(out.cross_track_m, 0.0, 1e-4);
                seen++;
            }
            if (out.goal_reached) {
                break;
            }
            assert_int_equal(imoabc_kinematics_forward(&fx.robot, out.w1_rad_s, out.w2_rad_s,
                                                       &vv, &w), IMOABC_OK);
            assert_int_equal(imoabc_kinematics_integrate(&pose, vv / fx.cfg.map_unit_m, w,
                                                         fx.cfg.dt_s, &pose), IMOABC_OK);
        }
        assert_true(seen > 40);
    }
}

/* A line, a right angle blended by a quarter circle of 20 units, a line:
 * the robot never stops on the way, keeps the cross-track error small and
 * respects the wheel limits. */
static void add_blended_corner(double r)
{
    add(0.0, 0.0, 0.0, 0u);
    add_arc(100.0 - r, r, r, -0.5 * IMOABC_PI, 0.0, 8);
    add(100.0, r, 0.0, 0u);
    add(100.0, 100.0, 0.0, 0u);
}

static void test_blended_corner_no_stop(void **state)
{
    imoabc_pose_t pose = {0.0, 0.0, 0.0};
    run_t r;

    (void)state;
    setup_default();
    add_blended_corner(20.0);
    assert_int_equal(imoabc_tracker_set_curve(&fx.tr, fx.s, fx.n), IMOABC_OK);
    r = drive(pose, 2000, 0.0);
    assert_true(r.reached);
    assert_int_equal(r.stops, 0);
    /* Once up to speed, the slowest before the goal's approach: the arc's
     * turn-rate bound, 3 rad/s at 0.2 m, is 0.6 m/s, above the cap; so the
     * robot stays at 0.3 m/s but for the feedback's slowing. */
    assert_true(r.min_v_moving_m_s > 0.2);
    assert_true(r.max_abs_cross_m < 0.005);
    assert_true(hypot(r.pose.x - 100.0, r.pose.y - 100.0) <= 1.0);
}

/* The same corner kept (no arc, the sample flagged KEPT): the robot drives
 * to it, stops, turns in place and goes on; exactly one stop. */
static void test_kept_corner_stops(void **state)
{
    imoabc_pose_t pose = {0.0, 0.0, 0.0};
    imoabc_tracker_output_t out;
    run_t r;
    int i, turned = 0;
    double closest = 1e9, v_near = 1e9;

    (void)state;
    setup_default();
    add(0.0, 0.0, 0.0, 0u);
    add(100.0, 0.0, 0.0, IMOABC_SAMPLE_KEPT);
    add(100.0, 100.0, 0.0, 0u);
    assert_int_equal(imoabc_tracker_set_curve(&fx.tr, fx.s, fx.n), IMOABC_OK);
    for (i = 0; i < 2000; ++i) {
        double v, w;
        assert_int_equal(imoabc_tracker_update(&fx.tr, &pose, &out), IMOABC_OK);
        closest = fmin(closest, hypot(pose.x - 100.0, pose.y));
        if (hypot(pose.x - 100.0, pose.y) < 2.0) {
            v_near = fmin(v_near, fabs(out.v_m_s));
        }
        if (out.turning_in_place && !turned) {
            turned = 1;
            assert_int_equal(out.segment, 1);
        }
        if (out.goal_reached) {
            break;
        }
        assert_int_equal(imoabc_kinematics_forward(&fx.robot, out.w1_rad_s, out.w2_rad_s, &v, &w),
                         IMOABC_OK);
        assert_int_equal(imoabc_kinematics_integrate(&pose, v / fx.cfg.map_unit_m, w,
                                                     fx.cfg.dt_s, &pose), IMOABC_OK);
    }
    assert_true(turned);
    assert_true(v_near < 1e-9); /* stopped at the corner */
    /* Driven to the corner (within the tolerance, 1 unit), not cut. */
    assert_true(closest <= fx.cfg.goal_tolerance_m / fx.cfg.map_unit_m + 1e-9);
    setup_default();
    add(0.0, 0.0, 0.0, 0u);
    add(100.0, 0.0, 0.0, IMOABC_SAMPLE_KEPT);
    add(100.0, 100.0, 0.0, 0u);
    assert_int_equal(imoabc_tracker_set_curve(&fx.tr, fx.s, fx.n), IMOABC_OK);
    pose.x = pose.y = pose.theta_rad = 0.0;
    r = drive(pose, 2000, 0.0);
    assert_true(r.reached);
    assert_int_equal(r.stops, 1);
}

/* A tight arc (r = 5 units, 5 cm) after a straight run: the turn-rate
 * bound allows 3 rad/s x 0.05 m = 0.15 m/s on it, the wheels 0.45 / (1 +
 * 0.045 / 0.1) = 0.31 m/s; the robot slows before the arc so that on it
 * the turn rate stays within the bound (with a little feedback). */
static void test_slows_before_curvature(void **state)
{
    imoabc_pose_t pose = {0.0, 0.0, 0.0};
    imoabc_tracker_output_t out;
    double max_v_on_arc = 0.0, max_w = 0.0;
    int i;

    (void)state;
    setup_default();
    add(0.0, 0.0, 0.0, 0u);
    add_arc(150.0, 5.0, 5.0, -0.5 * IMOABC_PI, 0.5 * IMOABC_PI, 16);
    add(150.0, 10.0, 0.0, 0u);
    add(0.0, 10.0, 0.0, 0u);
    assert_int_equal(imoabc_tracker_set_curve(&fx.tr, fx.s, fx.n), IMOABC_OK);
    for (i = 0; i < 3000; ++i) {
        double v, w;
        assert_int_equal(imoabc_tracker_update(&fx.tr, &pose, &out), IMOABC_OK);
        assert_int_equal(imoabc_kinematics_forward(&fx.robot, out.w1_rad_s, out.w2_rad_s, &v, &w),
                         IMOABC_OK);
        if (out.segment >= 1 && out.segment <= 16) {
            max_v_on_arc = fmax(max_v_on_arc, v);
        }
        max_w = fmax(max_w, fabs(w));
        if (out.goal_reached) {
            break;
        }
        assert_int_equal(imoabc_kinematics_integrate(&pose, v / fx.cfg.map_unit_m, w,
                                                     fx.cfg.dt_s, &pose), IMOABC_OK);
    }
    assert_true(out.goal_reached);
    assert_true(max_v_on_arc <= 0.15 * 1.02);
    assert_true(max_w <= fx.cfg.max_turn_rate_rad_s * (1.0 + 1e-9));
}

/* Offset 2 cm to the right of a straight line: the cross-track error is
 * reported as -0.02 m, and the feedback brings it back (critically damped
 * over L = 0.1 m: after 1 m of travel well under a millimetre) without
 * crossing to the other side by more than a tenth of it. */
static void test_cross_track_feedback(void **state)
{
    imoabc_pose_t pose = {0.0, -2.0, 0.0};
    imoabc_tracker_output_t out;
    double over = 0.0;
    int i;

    (void)state;
    setup_default();
    add(0.0, 0.0, 0.0, 0u);
    add(300.0, 0.0, 0.0, 0u);
    assert_int_equal(imoabc_tracker_set_curve(&fx.tr, fx.s, fx.n), IMOABC_OK);
    assert_int_equal(imoabc_tracker_update(&fx.tr, &pose, &out), IMOABC_OK);
    assert_near(out.cross_track_m, -0.02, 1e-12);
    for (i = 0; i < 1000 && pose.x < 150.0; ++i) {
        double v, w;
        assert_int_equal(imoabc_kinematics_forward(&fx.robot, out.w1_rad_s, out.w2_rad_s, &v, &w),
                         IMOABC_OK);
        assert_int_equal(imoabc_kinematics_integrate(&pose, v / fx.cfg.map_unit_m, w,
                                                     fx.cfg.dt_s, &pose), IMOABC_OK);
        assert_int_equal(imoabc_tracker_update(&fx.tr, &pose, &out), IMOABC_OK);
        over = fmax(over, out.cross_track_m);
    }
    assert_true(pose.x >= 150.0);
    assert_true(fabs(out.cross_track_m) < 1e-3);
    assert_true(over < 0.002);
}

/* The smoother's curve of a right angle in free space (R = 20), followed
 * in closed loop: no stop, the wheel limits hold, the goal is reached. */
static void test_smoothed_curve(void **state)
{
    static unsigned char buf[1 << 20];
    imoabc_grid_t grid;
    imoabc_inflation_t inf;
    imoabc_smooth_config_t scfg;
    imoabc_path_t path;
    imoabc_curve_t curve;
    imoabc_pose_t pose = {20.0, 20.0, 0.0};
    run_t r;

    (void)state;
    setup_default();
    assert_int_equal(imoabc_grid_init(&grid, 50, 50, 10.0, 0.0, 0.0, buf, sizeof buf),
                     IMOABC_OK);
    imoabc_inflation_default(&inf);
    assert_int_equal(imoabc_grid_finalize(&grid, &inf), IMOABC_OK);
    memset(&path, 0, sizeof path);
    path.count = 3;
    path.pt[0].x = 20.0;
    path.pt[0].y = 20.0;
    path.pt[1].x = 400.0;
    path.pt[1].y = 20.0;
    path.pt[2].x = 400.0;
    path.pt[2].y = 400.0;
    imoabc_smooth_config_default(&scfg);
    scfg.min_radius = 20.0;
    assert_int_equal(imoabc_curve_init(&curve, fx.s, MAX_S), IMOABC_OK);
    assert_int_equal(imoabc_smooth_path(&grid, &scfg, &path, NULL, &curve), IMOABC_OK);
    assert_int_equal(curve.kept, 0);
    assert_int_equal(imoabc_tracker_set_curve(&fx.tr, curve.sample, curve.count), IMOABC_OK);
    r = drive(pose, 4000, 0.0);
    assert_true(r.reached);
    assert_int_equal(r.stops, 0);
    assert_true(r.max_abs_cross_m < 0.005);
    assert_true(hypot(r.pose.x - 400.0, r.pose.y - 400.0) <= 1.0);
}

/* Seeded random curves of lines and arcs (radius 10-80 units, turns up to
 * pi, kept corners here and there), random start headings: every command
 * within the wheel limits, every run reaches the goal. */
static void test_random_curves_limits(void **state)
{
    uint64_t seed = 12345u;
    int run;

    (void)state;
    for (run = 0; run < 60; ++run) {
        double x = 0.0, y = 0.0, th = 0.0;
        imoabc_pose_t pose;
        run_t r;
        int legs, j;

        setup_default();
#define RND() ((double)((seed = seed * 6364136223846793005ull + 1442695040888963407ull) >> 11) / \
               9007199254740992.0)
        legs = 2 + (int)(RND() * 5);
        for (j = 0; j < legs; ++j) {
            double len = 20.0 + RND() * 150.0, rad = 10.0 + RND() * 70.0;
            double turn = (RND() - 0.5) * 2.0 * IMOABC_PI, cx, cy, sg = turn > 0 ? 1.0 : -1.0;
            int kept = RND() < 0.2, pieces, i;

            add(x, y, 0.0, kept && j > 0 ? IMOABC_SAMPLE_KEPT : 0u);
            x += len * cos(th);
            y += len * sin(th);
            if (j + 1 == legs) {
                break;
            }
            pieces = 1 + (int)(fabs(turn) / (IMOABC_PI / 8.0));
            cx = x - sg * rad * sin(th);
            cy = y + sg * rad * cos(th);
            for (i = 0; i < pieces; ++i) {
                double a = th - sg * 0.5 * IMOABC_PI + turn * i / pieces;
                add(cx + rad * cos(a), cy + rad * sin(a), sg / rad, 0u);
            }
            th += turn;
            x = cx + rad * cos(th - sg * 0.5 * IMOABC_PI);
            y = cy + rad * sin(th - sg * 0.5 * IMOABC_PI);
        }
        add(x, y, 0.0, 0u);
#undef RND
        assert_int_equal(imoabc_tracker_set_curve(&fx.tr, fx.s, fx.n), IMOABC_OK);
        pose.x = fx.s[0].x;
        pose.y = fx.s[0].y;
        pose.theta_rad = (double)run * 0.7;
        r = drive(pose, 20000, 0.0);
        assert_true(r.reached);
        assert_true(r.max_w_rad_s <= fx.robot.max_wheel_speed_rad_s * (1.0 + 1e-12));
        assert_true(r.max_acc_rad_s2 <= fx.robot.max_wheel_accel_rad_s2 * (1.0 + 1e-9));
        assert_true(hypot(r.pose.x - x, r.pose.y - y) <= 1.5);
    }
}

/* The feed-forward looks preview_time_s * v ahead: 1 cm before a left arc
 * of 20 units at 0.3 m/s (1.5 cm of preview) the robot on the line already
 * turns left, by the arc's curvature; without preview it goes straight. It
 * never looks past a kept corner: the same arc after a kept sample gives
 * no turn. */
static void test_preview(void **state)
{
    imoabc_pose_t pose = {99.0, 0.0, 0.0};
    imoabc_tracker_output_t out;
    double v = 0.3, w1 = v / 0.015;
    int kept;

    (void)state;
    for (kept = 0; kept <= 2; ++kept) {
        setup_default();
        if (kept == 1) {
            fx.cfg.preview_time_s = 0.0;
            assert_int_equal(imoabc_tracker_init(&fx.tr, &fx.cfg, &fx.robot), IMOABC_OK);
        }
        add(0.0, 0.0, 0.0, 0u);
        add(100.0, 0.0, 1.0 / 20.0, kept == 2 ? IMOABC_SAMPLE_KEPT : 0u);
        add(120.0, 20.0, 0.0, 0u);
        add(120.0, 100.0, 0.0, 0u);
        assert_int_equal(imoabc_tracker_set_curve(&fx.tr, fx.s, fx.n), IMOABC_OK);
        assert_int_equal(imoabc_tracker_set_command(&fx.tr, w1, w1), IMOABC_OK);
        assert_int_equal(imoabc_tracker_update(&fx.tr, &pose, &out), IMOABC_OK);
        assert_int_equal(out.segment, 0);
        if (kept == 0) {
            /* k = 1 / 0.2 m: w = 5 v, the wheels (v -+ w l / 2) / R. */
            assert_true(out.w1_rad_s > out.w2_rad_s);
            assert_near(out.w_rad_s / out.v_m_s, 5.0, 1e-9);
        } else {
            assert_near(out.w1_rad_s, out.w2_rad_s, 1e-12);
        }
    }
}

/* Errors, capacity, and a refused curve leaving the one in force. */
static void test_errors(void **state)
{
    static imoabc_sample_t big[IMOABC_TRACKER_MAX_SAMPLES + 1];
    imoabc_tracker_t fresh;
    imoabc_pose_t pose = {0.0, 0.0, 0.0};
    imoabc_tracker_output_t out;
    int32_t i;

    (void)state;
    setup_default();
    memset(&fresh, 0, sizeof fresh);
    add(0.0, 0.0, 0.0, 0u);
    add(100.0, 0.0, 0.0, 0u);
    assert_int_equal(imoabc_tracker_set_curve(&fresh, fx.s, 2), IMOABC_ERR_STATE);
    assert_int_equal(imoabc_tracker_set_curve(NULL, fx.s, 2), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_tracker_set_curve(&fx.tr, NULL, 2), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_tracker_set_curve(&fx.tr, fx.s, 1), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_tracker_set_curve(&fx.tr, fx.s, 2), IMOABC_OK);
    /* Capacity: one sample more than IMOABC_TRACKER_MAX_SAMPLES. */
    for (i = 0; i <= IMOABC_TRACKER_MAX_SAMPLES; ++i) {
        big[i].x = (double)i;
        big[i].y = 0.0;
    }
    assert_int_equal(imoabc_tracker_set_curve(&fx.tr, big, IMOABC_TRACKER_MAX_SAMPLES + 1),
                     IMOABC_ERR_CAPACITY);
    assert_int_equal(imoabc_tracker_set_curve(&fx.tr, big, IMOABC_TRACKER_MAX_SAMPLES),
                     IMOABC_OK);
    assert_int_equal(imoabc_tracker_set_curve(&fx.tr, fx.s, 2), IMOABC_OK);
    /* All samples equal; NaN; a curvature no circle through the chord has
     * (chord 100, radius 10). */
    fx.s[1].x = 0.0;
    assert_int_equal(imoabc_tracker_set_curve(&fx.tr, fx.s, 2), IMOABC_ERR_INVAL);
    fx.s[1].x = NAN;
    assert_int_equal(imoabc_tracker_set_curve(&fx.tr, fx.s, 2), IMOABC_ERR_INVAL);
    fx.s[1].x = 100.0;
    fx.s[0].curvature = 0.1;
    assert_int_equal(imoabc_tracker_set_curve(&fx.tr, fx.s, 2), IMOABC_ERR_INVAL);
    fx.s[0].curvature = INFINITY;
    assert_int_equal(imoabc_tracker_set_curve(&fx.tr, fx.s, 2), IMOABC_ERR_INVAL);
    /* The curve in force is still the line to (100, 0). */
    assert_int_equal(imoabc_tracker_update(&fx.tr, &pose, &out), IMOABC_OK);
    assert_near(out.distance_to_goal_m, 1.0, 1e-12);
    assert_near(out.w1_rad_s, out.w2_rad_s, 1e-12);
    /* A repeated sample is dropped, its KEPT flag passes on. */
    fx.n = 0;
    add(0.0, 0.0, 0.0, 0u);
    add(50.0, 0.0, 0.0, 0u);
    add(50.0, 0.0, 0.0, IMOABC_SAMPLE_KEPT);
    add(50.0, 50.0, 0.0, 0u);
    assert_int_equal(imoabc_tracker_set_curve(&fx.tr, fx.s, fx.n), IMOABC_OK);
    assert_int_equal(fx.tr.ccount, 3);
    assert_int_equal(fx.tr.cstop[1], 1);
    /* set_path replaces a curve, clear drops it. */
    assert_int_equal(imoabc_tracker_clear(&fx.tr), IMOABC_OK);
    assert_int_equal(fx.tr.ccount, 0);
    assert_int_equal(imoabc_tracker_update(&fx.tr, &pose, &out), IMOABC_OK);
    assert_near(out.distance_to_goal_m, 0.0, 0.0);
    /* A bad track length. */
    fx.cfg.track_length_m = 0.0;
    assert_int_equal(imoabc_tracker_config_check(&fx.cfg), IMOABC_ERR_INVAL);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_straight),
        cmocka_unit_test(test_arc_steady_state),
        cmocka_unit_test(test_blended_corner_no_stop),
        cmocka_unit_test(test_kept_corner_stops),
        cmocka_unit_test(test_slows_before_curvature),
        cmocka_unit_test(test_cross_track_feedback),
        cmocka_unit_test(test_smoothed_curve),
        cmocka_unit_test(test_random_curves_limits),
        cmocka_unit_test(test_preview),
        cmocka_unit_test(test_errors),
    };

    return cmocka_run_group_tests_name("tracker_curve", tests, NULL, NULL);
}
