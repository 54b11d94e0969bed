/* plannerd_follow.c - the planner daemon's following and braking (plannerd_follow.h). */
#include "lcm/plannerd_follow.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "lcm/clock.h"

#include "imoabc_wheel_speeds_t.h"

int imoabc_pd_follow_init(imoabc_pd_follow_t *f, const imoabc_plannerd_options_t *o,
                          imoabc_lcm_hub_t *hub, imoabc_error_t *err)
{
    memset(f, 0, sizeof *f);
    f->hub = hub;
    f->ch_wheels = o->ch_wheels;
    f->robot = o->robot;
    f->cfg = o->tracker;
    f->period_us = (int64_t)(1e6 / o->control_rate_hz);
    f->state_timeout_us = (int64_t)(o->state_timeout_s * 1e6);
    f->max_off_path_m = o->max_off_path_m;
    f->brake_accel = o->robot.max_wheel_accel_rad_s2;
    f->last_dist = -1.0;
    if (imoabc_tracker_init(&f->tracker, &f->cfg, &f->robot) == IMOABC_OK) {
        return 0;
    }
    if (f->cfg.max_speed_m_s > 0.0 && f->cfg.min_speed_m_s > f->cfg.max_speed_m_s) {
        (void)imoabc_error_fail(err, IMOABC_ERR_INVAL, NULL, 0,
                                "--max-speed %g m/s is below the final approach's creep speed, %g m/s",
                                f->cfg.max_speed_m_s, f->cfg.min_speed_m_s);
    } else {
        (void)imoabc_error_fail(err, IMOABC_ERR_INVAL, NULL, 0,
                                "robot or tracker parameters not accepted");
    }
    return -1;
}

static void publish_wheels(imoabc_pd_follow_t *f, double w1, double w2, int64_t request_id)
{
    imoabc_wheel_speeds_t m;
    unsigned char buf[64];
    int n;

    m.utime = imoabc_lcm_wall_us();
    m.request_id = request_id;
    m.w1 = w1;
    m.w2 = w2;
    n = imoabc_wheel_speeds_t_encode(buf, 0, (int)sizeof buf, &m);
    imoabc_lcm_hub_publish(f->hub, f->ch_wheels, buf, n);
    f->cmd_w1 = w1;
    f->cmd_w2 = w2;
    f->sent_us = imoabc_lcm_mono_us();
    f->wheel_msgs++;
}

/* The command in force becomes c1, c2 (rad/s), for the tracker too. */
static void set_command(imoabc_pd_follow_t *f, double c1, double c2)
{
    f->cmd_w1 = c1;
    f->cmd_w2 = c2;
    (void)imoabc_tracker_set_command(&f->tracker, c1, c2);
}

void imoabc_pd_follow_state(imoabc_pd_follow_t *f, const imoabc_robot_state_t *rs, int64_t now)
{
    /* After a gap in the state the robot's wheels are what it says, not
     * what was last sent (it may have stopped, or not heard us). */
    if (!f->have_state || f->gap_us != 0 || now - f->rs_us > f->state_timeout_us) {
        f->resync = 1;
    }
    f->rs = *rs;
    f->have_state = 1;
    f->rs_us = now;
    f->gap_us = 0; /* received after the gap: fresh */
}

void imoabc_pd_follow_link_gap(imoabc_pd_follow_t *f, int64_t now)
{
    set_command(f, 0.0, 0.0);
    f->gap_us = now > 0 ? now : 1;
    f->resync = 1;
    f->sent_us = 0;
}

/* The command in force from the wheels the latest state measures (its v
 * in map units/s and w), within the wheel speed limit; zero when they do
 * not give a finite command. */
static void resync_from_state(imoabc_pd_follow_t *f)
{
    double w1 = 0.0, w2 = 0.0;

    if (imoabc_kinematics_inverse(&f->robot, f->rs.v * f->cfg.map_unit_m, f->rs.w, &w1, &w2) !=
            IMOABC_OK ||
        imoabc_kinematics_limit(&f->robot, w1, w2, w1, w2, f->cfg.dt_s, &w1, &w2, NULL) !=
            IMOABC_OK ||
        !isfinite(w1) || !isfinite(w2)) {
        w1 = 0.0;
        w2 = 0.0;
    }
    set_command(f, w1, w2);
    f->resync = 0;
}

/* The state is at most state_timeout_us old, so the guess stays short. */
int imoabc_pd_follow_pose(imoabc_pd_follow_t *f, int64_t now, imoabc_pose_t *pose)
{
    double v_m_s, w_rad_s, dt;
    imoabc_pose_t base;

    if (!f->have_state || f->gap_us != 0 || now - f->rs_us > f->state_timeout_us) {
        return 0;
    }
    if (f->dr_us < f->rs_us) { /* a fresh state replaces the dead reckoning */
        f->dr_pose.x = f->rs.x;
        f->dr_pose.y = f->rs.y;
        f->dr_pose.theta_rad = f->rs.theta;
        f->dr_us = f->rs_us;
    }
    base = f->dr_pose;
    dt = (double)(now - f->dr_us) * 1e-6;
    if (dt > 0.0 &&
        imoabc_kinematics_forward(&f->robot, f->cmd_w1, f->cmd_w2, &v_m_s, &w_rad_s) ==
            IMOABC_OK &&
        imoabc_kinematics_integrate(&base, v_m_s / f->cfg.map_unit_m, w_rad_s, dt,
                                    &f->dr_pose) == IMOABC_OK) {
        f->dr_us = now;
    }
    *pose = f->dr_pose;
    return 1;
}

/* A replan starts from where the robot is. With a robot that has reported
 * but whose state has gone stale (it is held still meanwhile), that place
 * is unknown: the replan waits for a fresh state rather than plan from the
 * request's start, which the robot left long ago. A daemon that never had
 * a robot state plans from the request's start. */
int imoabc_pd_follow_pose_known(imoabc_pd_follow_t *f, int64_t now)
{
    imoabc_pose_t pose;

    return !f->have_state || imoabc_pd_follow_pose(f, now, &pose);
}

/* One control period's step of the command in force towards zero, as hard
 * as the robot's wheel acceleration allows (both wheels by one fraction,
 * so the robot slows along its arc). Returns 1 once the command is zero. */
static int brake_step(imoabc_pd_follow_t *f, int64_t request_id)
{
    double w1 = 0.0, w2 = 0.0;
    int32_t limited = 0;
    imoabc_robot_t brake = f->robot;

    brake.max_wheel_accel_rad_s2 = f->brake_accel; /* at most the robot's limit */
    if (imoabc_kinematics_limit(&brake, f->cmd_w1, f->cmd_w2, 0.0, 0.0, f->cfg.dt_s, &w1, &w2,
                                &limited) != IMOABC_OK) {
        w1 = 0.0;
        w2 = 0.0;
    }
    (void)imoabc_tracker_set_command(&f->tracker, w1, w2);
    publish_wheels(f, w1, w2, request_id);
    return w1 == 0.0 && w2 == 0.0;
}

/* Driving has ended: no command is due any more. */
static void not_driving(imoabc_pd_follow_t *f)
{
    f->braking = 0;
    f->sent_us = 0;
}

int imoabc_pd_follow_path(imoabc_pd_follow_t *f, const imoabc_path_t *path, int64_t now)
{
    if (imoabc_tracker_set_path(&f->tracker, path) != IMOABC_OK) {
        return 0;
    }
    if (!f->following && !f->braking) {
        f->next_control_us = now;
    }
    f->following = 1;
    f->braking = 0;      /* the tracker goes on from the command in force */
    f->brake_accel = f->robot.max_wheel_accel_rad_s2;
    f->last_dist = -1.0; /* unknown until the tracker's first step on this path */
    return 1;
}

int imoabc_pd_follow_curve(imoabc_pd_follow_t *f, const imoabc_curve_t *curve,
                           const imoabc_path_t *path, int64_t now)
{
    if (imoabc_tracker_set_curve(&f->tracker, curve->sample, curve->count) != IMOABC_OK) {
        return imoabc_pd_follow_path(f, path, now) ? 2 : 0;
    }
    if (!f->following && !f->braking) {
        f->next_control_us = now;
    }
    f->following = 1;
    f->braking = 0;
    f->brake_accel = f->robot.max_wheel_accel_rad_s2;
    f->last_dist = -1.0;
    return 1;
}

void imoabc_pd_follow_stop(imoabc_pd_follow_t *f)
{
    f->following = 0;
    f->holding = 0;
    (void)imoabc_tracker_clear(&f->tracker);
    f->braking = f->cmd_w1 != 0.0 || f->cmd_w2 != 0.0;
    if (!f->braking) {
        not_driving(f);
    }
}

int imoabc_pd_follow_blocked_ahead(const imoabc_pd_follow_t *f, const imoabc_grid_t *grid)
{
    const imoabc_tracker_t *t = &f->tracker;
    const double u = f->cfg.map_unit_m;
    const int32_t n = t->ccount > 0 ? t->ccount : t->count;
    imoabc_point_t a, b;
    int32_t k;

    if (!f->following || !(u > 0.0) || t->segment < 0 || t->segment >= n) {
        return 0;
    }
    for (k = t->segment; k + 1 < n; ++k) {
        if (t->ccount > 0) {
            a.x = t->piece[k].x / u;
            a.y = t->piece[k].y / u;
            b.x = t->piece[k + 1].x / u;
            b.y = t->piece[k + 1].y / u;
        } else {
            a.x = t->pt[k].x / u;
            a.y = t->pt[k].y / u;
            b.x = t->pt[k + 1].x / u;
            b.y = t->pt[k + 1].y / u;
        }
        if (!imoabc_segment_free(grid, a, b)) {
            return 1;
        }
    }
    return 0;
}

int imoabc_pd_follow_set_unit(imoabc_pd_follow_t *f, double unit_m)
{
    imoabc_tracker_config_t cfg = f->cfg;

    if (unit_m == f->cfg.map_unit_m) {
        return 0;
    }
    cfg.map_unit_m = unit_m;
    /* A path in force is in the old map's units: brake; the replan that a
     * new map brings gives the next one. */
    if (f->following) {
        imoabc_pd_follow_stop(f);
    }
    if (imoabc_tracker_init(&f->tracker, &cfg, &f->robot) != IMOABC_OK) {
        (void)imoabc_tracker_init(&f->tracker, &f->cfg, &f->robot);
        (void)imoabc_tracker_set_command(&f->tracker, f->cmd_w1, f->cmd_w2);
        return -1;
    }
    f->cfg = cfg;
    /* The wheels keep turning: braking and the next path start from them. */
    (void)imoabc_tracker_set_command(&f->tracker, f->cmd_w1, f->cmd_w2);
    return 0;
}

void imoabc_pd_follow_goal_heading(imoabc_pd_follow_t *f, int has, double theta_rad)
{
    /* The request gate checked theta; an uninitialised tracker cannot be. */
    (void)imoabc_tracker_set_goal_heading(&f->tracker, has, has ? theta_rad : 0.0);
}

void imoabc_pd_follow_stop_at(imoabc_pd_follow_t *f, double decel, int64_t now)
{
    imoabc_pd_follow_stop(f);
    f->brake_accel = decel > 0.0 && decel < f->robot.max_wheel_accel_rad_s2
                         ? decel
                         : f->robot.max_wheel_accel_rad_s2;
    if (f->braking) {
        f->next_control_us = now; /* the first step at once */
    }
}

void imoabc_pd_follow_halt(imoabc_pd_follow_t *f, int64_t request_id)
{
    publish_wheels(f, 0.0, 0.0, request_id);
    imoabc_pd_follow_stop(f);
    (void)imoabc_tracker_set_command(&f->tracker, 0.0, 0.0);
    not_driving(f);
}

imoabc_pd_tick_t imoabc_pd_follow_tick(imoabc_pd_follow_t *f, int64_t now, int64_t request_id,
                                       double *off_path_m)
{
    imoabc_tracker_output_t out;
    imoabc_pose_t pose;

    if ((!f->following && !f->braking) || now < f->next_control_us) {
        return IMOABC_PD_TICK_NONE;
    }
    /* Keep the grid of ticks; skip missed ones rather than bursting. */
    f->next_control_us += f->period_us;
    if (f->next_control_us <= now) {
        f->next_control_us = now + f->period_us;
    }
    /* No command went out for a state timeout while driving: the robot
     * may have stopped on its own wheel timeout. */
    if (f->sent_us != 0 && now - f->sent_us > f->state_timeout_us) {
        imoabc_pd_follow_link_gap(f, now);
    }
    if (f->resync && f->have_state && f->gap_us == 0 && now - f->rs_us <= f->state_timeout_us) {
        resync_from_state(f);
    }
    if (!f->following) {
        if (brake_step(f, request_id)) {
            not_driving(f);
        }
        return IMOABC_PD_TICK_NONE;
    }
    if (f->have_state && f->rs.collision) {
        imoabc_pd_follow_halt(f, request_id); /* in contact: nothing to brake along */
        return IMOABC_PD_TICK_COLLISION;
    }
    if (!imoabc_pd_follow_pose(f, now, &pose)) {
        /* No fresh state: brake to a stop and hold still until the robot
         * reports again; the first such tick says so. */
        (void)brake_step(f, request_id);
        if (!f->holding) {
            f->holding = 1;
            return IMOABC_PD_TICK_HOLD;
        }
        return IMOABC_PD_TICK_NONE;
    }
    f->holding = 0;
    if (imoabc_tracker_update(&f->tracker, &pose, &out) != IMOABC_OK) {
        (void)brake_step(f, request_id);
        return IMOABC_PD_TICK_NONE;
    }
    if (f->max_off_path_m > 0.0 && out.off_path_m > f->max_off_path_m) {
        /* Pushed, or back after a gap somewhere else: this path no longer
         * starts where the robot is. */
        imoabc_pd_follow_stop(f);
        *off_path_m = out.off_path_m;
        return IMOABC_PD_TICK_OFF_PATH;
    }
    f->last_dist = out.distance_to_goal_m / f->cfg.map_unit_m;
    publish_wheels(f, out.w1_rad_s, out.w2_rad_s, request_id);
    if (out.goal_reached && fabs(out.w1_rad_s) < 1e-9 && fabs(out.w2_rad_s) < 1e-9) {
        f->following = 0;
        not_driving(f);
        return IMOABC_PD_TICK_GOAL;
    }
    return IMOABC_PD_TICK_NONE;
}

int imoabc_pd_follow_driving(const imoabc_pd_follow_t *f)
{
    return f->following || f->braking;
}

int64_t imoabc_pd_follow_due_us(const imoabc_pd_follow_t *f)
{
    return imoabc_pd_follow_driving(f) ? f->next_control_us : INT64_MAX;
}

double imoabc_pd_follow_distance(const imoabc_pd_follow_t *f)
{
    return f->following ? f->last_dist : -1.0;
}
