/*
 * apps/goal_fit.c - which path of a Pareto set the robot's body fits along
 * (apps/goal_app.h): the map, the footprint swept along each path
 * (imoabc_collision_sweep), the requested path if it fits, else the
 * fitting one nearest the ideal point.
 */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "imoabc/collision.h"

#include "imoabc_plan_request_t.h"

#include "goal_app.h"

/* Load the map for the footprint check. */
int load_grid(goal_t *g)
{
    imoabc_map_info_t info;
    imoabc_map_error_t err;
    char msg[512];
    size_t n;
    imoabc_status_t st;

    memset(&info, 0, sizeof info);
    st = imoabc_map_probe(g->o.map_path, &info, &err);
    if (st == IMOABC_OK) {
        n = imoabc_grid_size(info.width, info.height);
        g->grid_buf = n > 0 ? malloc(n) : NULL;
        if (g->grid_buf == NULL) {
            fprintf(stderr, "imoabc-goal: no memory for the map\n");
            return -1;
        }
        st = imoabc_grid_init(&g->grid, info.width, info.height, info.resolution,
                              info.origin_x, info.origin_y, g->grid_buf, n);
        if (st == IMOABC_OK) {
            st = imoabc_map_load(g->o.map_path, &info, &g->grid, &err);
        }
    }
    if (st != IMOABC_OK) {
        imoabc_map_error_format(&err, msg, (int32_t)sizeof msg);
        fprintf(stderr, "imoabc-goal: %s (%s)\n", msg, imoabc_status_str(st));
        return -1;
    }
    return 0;
}

/* Metres per map unit: --map-unit-m, else by the map's format (ROS maps
 * are in metres, the others in the paper maps' centimetres), with or
 * without the footprint check. */
double unit_scale(const goal_opts_t *o)
{
    if (o->map_unit_m > 0.0) {
        return o->map_unit_m;
    }
    return imoabc_map_default_unit_m(o->map_format);
}

/* 1 when the body fits along p (starting from the robot's heading). */
int path_fits(const goal_t *g, const imoabc_pareto_path_t *p, imoabc_sweep_result_t *r)
{
    imoabc_path_t q;
    imoabc_collision_config_t cfg;
    int32_t i;

    memset(r, 0, sizeof *r);
    if (p->num_points < 2 || p->num_points > IMOABC_MAX_PATH_POINTS) {
        return 0;
    }
    memset(&q, 0, sizeof q);
    q.count = p->num_points;
    for (i = 0; i < p->num_points; ++i) {
        q.pt[i].x = p->x[i];
        q.pt[i].y = p->y[i];
    }
    imoabc_collision_config_default(&cfg);
    if (imoabc_collision_sweep(&g->grid, &g->o.robot, &q, g->rs.theta, g->scale,
                               g->o.fit_margin_m / g->scale, &cfg, r) != IMOABC_OK) {
        return 0;
    }
    return !r->collides;
}

/* The index the request asked for, as the daemon would pick it. */
static int32_t preferred_index(const goal_t *g, const imoabc_pareto_set_t *m)
{
    int32_t i, best = 0;

    switch (g->o.follow) {
    case IMOABC_PLAN_REQUEST_T_FOLLOW_SHORTEST:
        return 0; /* sorted by length ascending */
    case IMOABC_PLAN_REQUEST_T_FOLLOW_SAFEST:
        for (i = 1; i < m->num_paths; ++i) {
            if (m->paths[i].safety < m->paths[best].safety) {
                best = i;
            }
        }
        return best;
    case IMOABC_PLAN_REQUEST_T_FOLLOW_INDEX:
        return g->o.follow_index < m->num_paths ? g->o.follow_index : m->num_paths - 1;
    default:
        return m->knee_index;
    }
}

/* Choose the path to follow: the preferred one if the body fits along it,
 * else the fitting one nearest the ideal point. -1 when none fits. */
int32_t choose_fitting(goal_t *g, const imoabc_pareto_set_t *m)
{
    imoabc_sweep_result_t r;
    int32_t i, best = -1, pref = preferred_index(g, m), fitting = 0;
    double dl = m->nadir_length - m->ideal_length, ds = m->nadir_safety - m->ideal_safety;
    double best_d = 1e300;

    if (pref >= 0 && pref < m->num_paths) {
        if (path_fits(g, &m->paths[pref], &r)) {
            say(g, "the body fits along path #%d (%d poses checked)", (int)pref,
                (int)r.poses_checked);
            return pref;
        }
        say(g, "the body does not fit along path #%d: it would touch an obstacle with P at "
               "(%.2f, %.2f, %.2f rad), %s %d", (int)pref, r.pose.x, r.pose.y,
            r.pose.theta_rad, r.turning ? "turning before segment" : "on segment",
            (int)r.segment);
    }
    dl = dl > 0.0 ? dl : 1.0;
    ds = ds > 0.0 ? ds : 1.0;
    for (i = 0; i < m->num_paths; ++i) {
        double a, b, d;
        if (i == pref || !path_fits(g, &m->paths[i], &r)) {
            continue;
        }
        ++fitting;
        a = (m->paths[i].length - m->ideal_length) / dl;
        b = (m->paths[i].safety - m->ideal_safety) / ds;
        d = a * a + b * b;
        if (d < best_d) {
            best_d = d;
            best = i;
        }
    }
    if (best >= 0) {
        say(g, "%d other paths of %d fit the body; following #%d, the fitting one nearest "
               "the ideal point", (int)fitting, (int)m->num_paths, (int)best);
    }
    return best;
}
