/* test_tracker.c - the path tracker against closed forms and closed-loop runs. */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <string.h>

#include "imoabc/grid.h"
#include "imoabc/kinematics.h"
#include "imoabc/tracker.h"

#define assert_near(a, b, tol) \
    assert_true(fabs((double)(a) - (double)(b)) <= (tol))

typedef struct {
    imoabc_robot_t robot;
    imoabc_tracker_config_t cfg;
    imoabc_tracker_t tr;
} fixture_t;

static fixture_t fx;

static void setup_default(void)
{
    memset(&fx, 0, sizeof fx);
    imoabc_robot_default(&fx.robot);
    imoabc_tracker_config_default(&fx.cfg);
    assert_int_equal(imoabc_tracker_init(&fx.tr, &fx.cfg, &fx.robot), IMOABC_OK);
}

static imoabc_path_t make_path(const double *xy, int32_t n)
{
    imoabc_path_t p;
    int32_t i;

    memset(&p, 0, sizeof p);
    p.count = n;
    for (i = 0; i < n; ++i) {
        p.pt[i].x = xy[2 * i];
        p.pt[i].y = xy[2 * i + 1];
    }
    return p;
}

/* Straight line: robot on the path, heading along it -> both wheels equal
 * at every step, speeding up by exactly the acceleration bound. */
static void test_straight_line(void **state)
{
    const double xy[] = {0.0, 0.0, 100.0, 0.0};
    imoabc_path_t path = make_path(xy, 2);
    imoabc_pose_t pose = {0.0, 0.0, 0.0};
    imoabc_tracker_output_t out;
    double step, look;
    int i;

    (void)state;
    setup_default();
    step = fx.robot.max_wheel_accel_rad_s2 * fx.cfg.dt_s;
    assert_int_equal(imoabc_tracker_set_path(&fx.tr, &path), IMOABC_OK);
    for (i = 1; i <= 5; ++i) {
        assert_int_equal(imoabc_tracker_update(&fx.tr, &pose, &out), IMOABC_OK);
        assert_near(out.w1_rad_s, out.w2_rad_s, 0.0);
        assert_near(out.w1_rad_s, step * i, 1e-9);
        assert_near(out.w_rad_s, 0.0, 0.0);
        assert_int_equal(out.turning_in_place, 0);
        assert_int_equal(out.goal_reached, 0);
        /* Carrot L_d ahead on the line (map units = metres / 0.01), where
         * L_d = max(lookahead, v * lookahead_time) at the speed in force
         * before this step: R * step * (i - 1). */
        look = fmax(fx.cfg.lookahead_m,
                    fx.robot.wheel_radius_m * step * (i - 1) * fx.cfg.lookahead_time_s);
        assert_near(out.carrot.x, look / fx.cfg.map_unit_m, 1e-9);
        assert_near(out.carrot.y, 0.0, 1e-12);
    }
    assert_near(out.distance_to_goal_m, 1.0, 1e-12);
}

/* Constant-curvature arc: the carrot at bearing alpha and distance L_d gives
 * w / v = 2 sin(alpha) / L_d. The robot sits at the start of a segment that
 * leaves at angle beta (< turn_in_place), so alpha = beta and the carrot is
 * exactly L_d away. The first step scales the request uniformly from rest,
 * so the ratio w / v of the command is the requested one. */
static void test_arc_curvature(void **state)
{
    double beta = 0.3, xy[4];
    imoabc_path_t path;
    imoabc_pose_t pose = {10.0, 20.0, 0.0};
    imoabc_tracker_output_t out;

    (void)state;
    setup_default();
    xy[0] = 10.0; xy[1] = 20.0;
    xy[2] = 10.0 + 200.0 * cos(beta); xy[3] = 20.0 + 200.0 * sin(beta);
    path = make_path(xy, 2);
    assert_int_equal(imoabc_tracker_set_path(&fx.tr, &path), IMOABC_OK);
    assert_int_equal(imoabc_tracker_update(&fx.tr, &pose, &out), IMOABC_OK);
    assert_int_equal(out.turning_in_place, 0);
    assert_near(out.heading_error_rad, beta, 1e-12);
    assert_true(out.v_m_s > 0.0);
    assert_near(out.w_rad_s / out.v_m_s, 2.0 * sin(beta) / fx.cfg.lookahead_m, 1e-9);
    /* Left turn: the right wheel (w1) runs faster. */
    assert_true(out.w1_rad_s > out.w2_rad_s);
    /* Mirror image: a right turn. */
    xy[3] = 20.0 - 200.0 * sin(beta);
    path = make_path(xy, 2);
    setup_default();
    assert_int_equal(imoabc_tracker_set_path(&fx.tr, &path), IMOABC_OK);
    assert_int_equal(imoabc_tracker_update(&fx.tr, &pose, &out), IMOABC_OK);
    assert_near(out.w_rad_s / out.v_m_s, -2.0 * sin(beta) / fx.cfg.lookahead_m, 1e-9);
}

/* Turn in place: the path leaves behind the robot -> w1 = -w2, v = 0, and
 * the robot turns the short way (left for +2 rad). */
static void test_turn_in_place(void **state)
{
    const double xy[] = {0.0, 0.0, 100.0 * cos(2.0), 100.0 * sin(2.0)};
    imoabc_path_t path = make_path(xy, 2);
    imoabc_pose_t pose = {0.0, 0.0, 0.0};
    imoabc_tracker_output_t out;
    int i;

    (void)state;
    setup_default();
    assert_int_equal(imoabc_tracker_set_path(&fx.tr, &path), IMOABC_OK);
    for (i = 0; i < 4; ++i) {
        assert_int_equal(imoabc_tracker_update(&fx.tr, &pose, &out), IMOABC_OK);
        assert_int_equal(out.turning_in_place, 1);
        assert_near(out.w1_rad_s, -out.w2_rad_s, 1e-12);
        assert_near(out.v_m_s, 0.0, 1e-12);
        assert_true(out.w_rad_s > 0.0);
    }
}

/* Closed loop with the exact integrator: the robot follows an L-shaped path
 * with a sharp (90 deg) corner and a gentle one, reaches the goal, never
 * leaves the path by more than a small bound, and every command respects the
 * wheel speed and acceleration limits. */
static void test_closed_loop_limits_and_goal(void **state)
{
    const double xy[] = {20.0, 20.0, 120.0, 20.0, 120.0, 120.0, 150.0, 200.0};
    imoabc_path_t path = make_path(xy, 4);
    imoabc_pose_t pose = {20.0, 20.0, 0.3};
    imoabc_tracker_output_t out;
    double p1 = 0.0, p2 = 0.0, max_cross = 0.0, max_corner_gap = 1e9;
    double acc;
    int i, reached_at = -1, turned = 0;

    (void)state;
    setup_default();
    acc = fx.robot.max_wheel_accel_rad_s2 * fx.cfg.dt_s;
    assert_int_equal(imoabc_tracker_set_path(&fx.tr, &path), IMOABC_OK);
    for (i = 0; i < 4000; ++i) {
        double v, w;
        assert_int_equal(imoabc_tracker_update(&fx.tr, &pose, &out), IMOABC_OK);
        assert_true(fabs(out.w1_rad_s) <= fx.robot.max_wheel_speed_rad_s + 1e-12);
        assert_true(fabs(out.w2_rad_s) <= fx.robot.max_wheel_speed_rad_s + 1e-12);
        assert_true(fabs(out.w1_rad_s - p1) <= acc + 1e-9);
        assert_true(fabs(out.w2_rad_s - p2) <= acc + 1e-9);
        p1 = out.w1_rad_s;
        p2 = out.w2_rad_s;
        turned |= out.turning_in_place;
        if (out.segment >= 1 && !out.turning_in_place && out.segment < 3) {
            max_cross = fmax(max_cross, fabs(out.cross_track_m));
        }
        max_corner_gap = fmin(max_corner_gap, hypot(pose.x - 120.0, pose.y - 20.0));
        if (out.goal_reached) {
            reached_at = i;
            break;
        }
        assert_int_equal(imoabc_kinematics_forward(&fx.robot, out.w1_rad_s, out.w2_rad_s, &v, &w),
                         IMOABC_OK);
        /* Robot in map units: v (m/s) / map_unit_m. */
        assert_int_equal(imoabc_kinematics_integrate(&pose, v / fx.cfg.map_unit_m, w,
                                                     fx.cfg.dt_s, &pose), IMOABC_OK);
    }
    assert_true(reached_at > 0);
    assert_true(turned);
    /* The sharp corner was driven to, not cut (within the tolerance, 1 unit). */
    assert_true(max_corner_gap <= fx.cfg.goal_tolerance_m / fx.cfg.map_unit_m);
    /* Cross-track error on the later segments stays under 1 cm. */
    assert_true(max_cross < 0.01);
    assert_true(hypot(pose.x - 150.0, pose.y - 200.0) <= 1.0);
    /* After the goal the command decays to zero within the accel bound. */
    for (i = 0; i < 40; ++i) {
        assert_int_equal(imoabc_tracker_update(&fx.tr, &pose, &out), IMOABC_OK);
        assert_int_equal(out.goal_reached, 1);
        assert_true(fabs(out.w1_rad_s - p1) <= acc + 1e-9);
        p1 = out.w1_rad_s;
        p2 = out.w2_rad_s;
    }
    assert_near(p1, 0.0, 0.0);
    assert_near(p2, 0.0, 0.0);
}

/* Stop vertices: corners sharper than corner_angle_rad, and the goal. */
static void test_goal_detection(void **state)
{
    const double xy[] = {0.0, 0.0, 50.0, 0.0};
    imoabc_path_t path = make_path(xy, 2);
    imoabc_pose_t pose = {49.5, 0.2, 0.0}, far = {30.0, 0.0, 0.0};
    imoabc_tracker_output_t out;

    (void)state;
    setup_default();
    assert_int_equal(imoabc_tracker_set_path(&fx.tr, &path), IMOABC_OK);
    assert_int_equal(imoabc_tracker_update(&fx.tr, &far, &out), IMOABC_OK);
    assert_int_equal(out.goal_reached, 0);
    /* 0.54 units = 5.4 mm from the goal, tolerance 1 cm: reached. */
    assert_int_equal(imoabc_tracker_update(&fx.tr, &pose, &out), IMOABC_OK);
    assert_int_equal(out.goal_reached, 1);
    assert_near(out.distance_to_goal_m, 0.0, 0.0);
    /* Latched, until a new path. */
    assert_int_equal(imoabc_tracker_update(&fx.tr, &far, &out), IMOABC_OK);
    assert_int_equal(out.goal_reached, 1);
    assert_int_equal(imoabc_tracker_set_path(&fx.tr, &path), IMOABC_OK);
    assert_int_equal(imoabc_tracker_update(&fx.tr, &far, &out), IMOABC_OK);
    assert_int_equal(out.goal_reached, 0);
    /* Clear: no path, command decays, never "reached". */
    assert_int_equal(imoabc_tracker_clear(&fx.tr), IMOABC_OK);
    assert_int_equal(imoabc_tracker_update(&fx.tr, &pose, &out), IMOABC_OK);
    assert_int_equal(out.goal_reached, 0);
}

/* Duplicate points are dropped; the segment index refers to what is left. */
static void test_duplicates_and_gentle_corner(void **state)
{
    const double xy[] = {0.0, 0.0, 0.0, 0.0, 50.0, 0.0, 100.0, 5.0};
    imoabc_path_t path = make_path(xy, 4);
    imoabc_pose_t pose = {45.0, 0.0, 0.0};
    imoabc_tracker_output_t out;

    (void)state;
    setup_default();
    assert_int_equal(imoabc_tracker_set_path(&fx.tr, &path), IMOABC_OK);
    assert_int_equal(fx.tr.count, 3);
    /* The corner at (50, 0) turns by atan(0.1) = 0.0997 rad < 0.35: the carrot
     * runs past it, 5 units along the first segment then 0 on the second. */
    assert_int_equal(fx.tr.stop[1], 0);
    assert_int_equal(imoabc_tracker_update(&fx.tr, &pose, &out), IMOABC_OK);
    assert_near(out.carrot.x, 50.0, 1e-9);
    pose.x = 48.0;
    assert_int_equal(imoabc_tracker_update(&fx.tr, &pose, &out), IMOABC_OK);
    assert_true(out.carrot.x > 50.0 && out.carrot.y > 0.0);
    assert_near(hypot(out.carrot.x - 50.0, out.carrot.y), 3.0, 1e-9);
}

/* How far the robot is from the path ahead, by hand on an L: (0,0) ->
 * (100,0) -> (100,100) in map units (1 unit = 0.01 m). Beside the first leg
 * at (50, 30): 0.30 m. Beyond the corner at (130, -40): the corner is
 * nearest, hypot(0.3, 0.4) = 0.5 m. Once on the second leg (the first one
 * passed), a point beside the first leg is measured to the second: the
 * path behind does not count. */
static void test_off_path(void **state)
{
    const double xy[] = {0.0, 0.0, 100.0, 0.0, 100.0, 100.0};
    imoabc_path_t path = make_path(xy, 3);
    imoabc_tracker_output_t out;
    imoabc_pose_t beside = {50.0, 30.0, 0.0}, beyond = {130.0, -40.0, 0.0};
    imoabc_pose_t corner = {100.0, 0.0, 1.5707963267948966}, back = {20.0, 10.0, 0.0};
    (void)state;
    setup_default();
    assert_int_equal(imoabc_tracker_update(&fx.tr, &beside, &out), IMOABC_OK);
    assert_near(out.off_path_m, 0.0, 0.0); /* no path */
    assert_int_equal(imoabc_tracker_set_path(&fx.tr, &path), IMOABC_OK);
    assert_int_equal(imoabc_tracker_update(&fx.tr, &beside, &out), IMOABC_OK);
    assert_near(out.off_path_m, 0.30, 1e-12);
    assert_int_equal(imoabc_tracker_update(&fx.tr, &beyond, &out), IMOABC_OK);
    assert_near(out.off_path_m, 0.50, 1e-12);
    /* At the corner (a stop vertex) the tracker moves on to the second leg. */
    assert_int_equal(imoabc_tracker_update(&fx.tr, &corner, &out), IMOABC_OK);
    assert_int_equal(out.segment, 1);
    assert_near(out.off_path_m, 0.0, 1e-12);
    assert_int_equal(imoabc_tracker_update(&fx.tr, &back, &out), IMOABC_OK);
    assert_near(out.off_path_m, hypot(0.80, 0.0), 1e-12); /* to (100, 10) */
}

static void test_set_command_and_errors(void **state)
{
    imoabc_tracker_t fresh;
    imoabc_tracker_config_t bad;
    imoabc_robot_t rbad;
    imoabc_pose_t pose = {0.0, 0.0, 0.0}, nanpose = {NAN, 0.0, 0.0};
    imoabc_tracker_output_t out;
    const double same[] = {1.0, 1.0, 1.0, 1.0};
    const double xy[] = {0.0, 0.0, 10.0, 0.0};
    imoabc_path_t path = make_path(xy, 2), p2;
    int32_t kept;

    (void)state;
    setup_default();
    memset(&fresh, 0, sizeof fresh);
    /* STATE: not initialised. */
    assert_int_equal(imoabc_tracker_update(&fresh, &pose, &out), IMOABC_ERR_STATE);
    assert_int_equal(imoabc_tracker_set_path(&fresh, &path), IMOABC_ERR_STATE);
    assert_int_equal(imoabc_tracker_clear(&fresh), IMOABC_ERR_STATE);
    assert_int_equal(imoabc_tracker_set_command(&fresh, 0.0, 0.0), IMOABC_ERR_STATE);
    /* INVAL: config and robot. */
    assert_int_equal(imoabc_tracker_config_check(NULL), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_tracker_config_check(&fx.cfg), IMOABC_OK);
    bad = fx.cfg; bad.dt_s = 0.0;
    assert_int_equal(imoabc_tracker_init(&fresh, &bad, &fx.robot), IMOABC_ERR_INVAL);
    bad = fx.cfg; bad.turn_exit_rad = bad.turn_in_place_rad + 0.1;
    assert_int_equal(imoabc_tracker_config_check(&bad), IMOABC_ERR_INVAL);
    bad = fx.cfg; bad.corner_angle_rad = 4.0;
    assert_int_equal(imoabc_tracker_config_check(&bad), IMOABC_ERR_INVAL);
    bad = fx.cfg; bad.map_unit_m = NAN;
    assert_int_equal(imoabc_tracker_config_check(&bad), IMOABC_ERR_INVAL);
    bad = fx.cfg; bad.min_speed_m_s = -1.0;
    assert_int_equal(imoabc_tracker_config_check(&bad), IMOABC_ERR_INVAL);
    bad = fx.cfg; bad.max_speed_m_s = 0.1; bad.min_speed_m_s = 0.2;
    assert_int_equal(imoabc_tracker_config_check(&bad), IMOABC_ERR_INVAL);
    bad.max_speed_m_s = 0.0; /* the wheel limit: no cap to compare with */
    assert_int_equal(imoabc_tracker_config_check(&bad), IMOABC_OK);
    rbad = fx.robot; rbad.track_width_m = 0.0;
    assert_int_equal(imoabc_tracker_init(&fresh, &fx.cfg, &rbad), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_tracker_init(NULL, &fx.cfg, &fx.robot), IMOABC_ERR_INVAL);
    /* INVAL: paths. A refused path leaves the one in force (an all-equal
     * path once dropped it, and the robot stopped on a rejected update). */
    assert_int_equal(imoabc_tracker_set_path(&fx.tr, &path), IMOABC_OK);
    kept = fx.tr.count;
    assert_true(kept >= 2);
    assert_int_equal(imoabc_tracker_set_path(&fx.tr, NULL), IMOABC_ERR_INVAL);
    p2 = make_path(same, 2);
    assert_int_equal(imoabc_tracker_set_path(&fx.tr, &p2), IMOABC_ERR_INVAL);
    assert_int_equal(fx.tr.count, kept);
    p2 = path; p2.count = 1;
    assert_int_equal(imoabc_tracker_set_path(&fx.tr, &p2), IMOABC_ERR_INVAL);
    p2 = path; p2.count = IMOABC_MAX_PATH_POINTS + 1;
    assert_int_equal(imoabc_tracker_set_path(&fx.tr, &p2), IMOABC_ERR_INVAL);
    p2 = path; p2.pt[1].y = INFINITY;
    assert_int_equal(imoabc_tracker_set_path(&fx.tr, &p2), IMOABC_ERR_INVAL);
    assert_int_equal(fx.tr.count, kept);
    assert_int_equal(imoabc_tracker_clear(&fx.tr), IMOABC_OK);
    /* INVAL: poses and commands. */
    assert_int_equal(imoabc_tracker_update(&fx.tr, &nanpose, &out), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_tracker_update(&fx.tr, &pose, NULL), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_tracker_set_command(&fx.tr, NAN, 0.0), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_tracker_clear(NULL), IMOABC_ERR_INVAL);
    /* set_command: the next step starts its rate limit from it. With no
     * path the command decays by one accel step towards zero. */
    assert_int_equal(imoabc_tracker_set_command(&fx.tr, 10.0, 10.0), IMOABC_OK);
    assert_int_equal(imoabc_tracker_update(&fx.tr, &pose, &out), IMOABC_OK);
    assert_near(out.w1_rad_s, 10.0 - fx.robot.max_wheel_accel_rad_s2 * fx.cfg.dt_s, 1e-9);
    assert_near(out.w2_rad_s, out.w1_rad_s, 0.0);
}

/* Drive the fixture's robot in closed loop from pose for at most n steps:
 * every command within the wheel speed and acceleration bounds. Returns the
 * step at which goal_reached first came, -1 if never; *pose is where P is
 * then. */
static int drive_until_reached(imoabc_pose_t *pose, int n)
{
    const double acc = fx.robot.max_wheel_accel_rad_s2 * fx.cfg.dt_s;
    double p1 = 0.0, p2 = 0.0;
    imoabc_tracker_output_t out;
    int i;
    for (i = 0; i < n; ++i) {
        double v, w;
        assert_int_equal(imoabc_tracker_update(&fx.tr, pose, &out), IMOABC_OK);
        assert_true(fabs(out.w1_rad_s) <= fx.robot.max_wheel_speed_rad_s + 1e-12);
        assert_true(fabs(out.w2_rad_s) <= fx.robot.max_wheel_speed_rad_s + 1e-12);
        assert_true(fabs(out.w1_rad_s - p1) <= acc + 1e-9);
        assert_true(fabs(out.w2_rad_s - p2) <= acc + 1e-9);
        p1 = out.w1_rad_s;
        p2 = out.w2_rad_s;
        if (out.goal_reached) {
            return i;
        }
        assert_int_equal(imoabc_kinematics_forward(&fx.robot, out.w1_rad_s, out.w2_rad_s, &v, &w),
                         IMOABC_OK);
        assert_int_equal(imoabc_kinematics_integrate(pose, v / fx.cfg.map_unit_m, w, fx.cfg.dt_s,
                                                     pose),
                         IMOABC_OK);
    }
    return -1;
}

/* A goal heading: the robot drives east to (100, 0) and, there, turns in
 * place to face north (and, in a second run, south-west: the short way,
 * clockwise) before it reports the goal reached; without one it reports
 * it on arrival, facing east. set_path drops a heading; bad arguments. */
static void test_goal_heading(void **state)
{
    const double xy[] = {0.0, 0.0, 100.0, 0.0};
    const double want[2] = {0.5 * IMOABC_PI, -0.75 * IMOABC_PI};
    imoabc_path_t path = make_path(xy, 2);
    imoabc_pose_t pose;
    int k, plain, turned;
    (void)state;

    setup_default();
    assert_int_equal(imoabc_tracker_set_path(&fx.tr, &path), IMOABC_OK);
    memset(&pose, 0, sizeof pose);
    plain = drive_until_reached(&pose, 4000);
    assert_true(plain > 0);
    assert_true(fabs(imoabc_angle_wrap(pose.theta_rad)) < 0.1);
    for (k = 0; k < 2; ++k) {
        setup_default();
        assert_int_equal(imoabc_tracker_set_path(&fx.tr, &path), IMOABC_OK);
        assert_int_equal(imoabc_tracker_set_goal_heading(&fx.tr, 1, want[k]), IMOABC_OK);
        memset(&pose, 0, sizeof pose);
        turned = drive_until_reached(&pose, 4000);
        /* Later than without the heading: the turn takes time. */
        assert_true(turned > plain);
        assert_true(fabs(imoabc_angle_wrap(pose.theta_rad - want[k])) <
                    fx.cfg.heading_tolerance_rad);
        /* Turned about P, at the goal. */
        assert_true(hypot(pose.x - 100.0, pose.y) <= 2.0 * fx.cfg.goal_tolerance_m /
                                                          fx.cfg.map_unit_m);
    }
    /* set_path drops it: the next run ends facing east again. */
    setup_default();
    assert_int_equal(imoabc_tracker_set_goal_heading(&fx.tr, 1, want[0]), IMOABC_OK);
    assert_int_equal(imoabc_tracker_set_path(&fx.tr, &path), IMOABC_OK);
    memset(&pose, 0, sizeof pose);
    assert_int_equal(drive_until_reached(&pose, 4000), plain);
    assert_int_equal(imoabc_tracker_set_goal_heading(&fx.tr, 1, NAN), IMOABC_ERR_INVAL);
    assert_int_equal(imoabc_tracker_set_goal_heading(NULL, 0, 0.0), IMOABC_ERR_INVAL);
    {
        imoabc_tracker_t fresh;
        memset(&fresh, 0, sizeof fresh);
        assert_int_equal(imoabc_tracker_set_goal_heading(&fresh, 1, 0.0), IMOABC_ERR_STATE);
    }
    /* The tolerance must be positive and within turn_exit_rad. */
    fx.cfg.heading_tolerance_rad = 0.0;
    assert_int_equal(imoabc_tracker_config_check(&fx.cfg), IMOABC_ERR_INVAL);
    fx.cfg.heading_tolerance_rad = fx.cfg.turn_exit_rad * 1.01;
    assert_int_equal(imoabc_tracker_config_check(&fx.cfg), IMOABC_ERR_INVAL);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_goal_heading),
        cmocka_unit_test(test_straight_line),
        cmocka_unit_test(test_arc_curvature),
        cmocka_unit_test(test_turn_in_place),
        cmocka_unit_test(test_closed_loop_limits_and_goal),
        cmocka_unit_test(test_goal_detection),
        cmocka_unit_test(test_duplicates_and_gentle_corner),
        cmocka_unit_test(test_off_path),
        cmocka_unit_test(test_set_command_and_errors),
    };

    return cmocka_run_group_tests_name("tracker", tests, NULL, NULL);
}
