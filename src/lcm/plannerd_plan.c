/* plannerd_plan.c - the planner daemon's planning (plannerd_plan.h). */
#include "lcm/plannerd_plan.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "imoabc/front.h"
#include "imoabc/metrics.h"
#include "imoabc/run.h"
#include "lcm/clock.h"

#include "imoabc_planner_status_t.h"

/* The radius paths keep from obstacles, map units: the option, or the
 * circle about the reference point P that holds the body box (C lies d
 * behind P, the box is centred on C), which the body sweeps when it turns
 * on the spot about P. */
double imoabc_pd_plan_radius(const imoabc_plannerd_options_t *o)
{
    const imoabc_robot_t *r = &o->robot;
    if (o->robot_radius >= 0.0) {
        return o->robot_radius;
    }
    return hypot(0.5 * r->body_length_m + r->centroid_offset_m, 0.5 * r->body_width_m) /
           o->tracker.map_unit_m;
}

double imoabc_pd_plan_turn_radius(const imoabc_plannerd_options_t *o)
{
    double v_wheels = o->robot.wheel_radius_m * o->robot.max_wheel_speed_rad_s, v, r = 0.0;

    if (o->min_turn_radius > 0.0 || !o->turn_radius_from_robot) {
        return o->min_turn_radius;
    }
    v = o->tracker.max_speed_m_s;
    if (!(v > 0.0 && v < v_wheels)) {
        v = v_wheels * (2.0 / 3.0);
    }
    if (imoabc_smooth_radius_for_robot(&o->robot, v, o->tracker.max_turn_rate_rad_s,
                                       o->tracker.map_unit_m, &r) != IMOABC_OK ||
        !(r > 0.0 && r <= 1e9)) {
        return -1.0;
    }
    return r;
}

static size_t pareto_encode_bound(int curves)
{
    /* hash, header, count, per path (count, x, y, length, safety), trailer,
     * the curves' count and per curve its count and samples (x, y, heading,
     * curvature, kept) */
    return 8u + 26u + 4u +
           (size_t)IMOABC_MAX_ARCHIVE * (4u + 16u * (size_t)IMOABC_MAX_PATH_POINTS + 16u) +
           (curves ? 4u + (size_t)IMOABC_MAX_ARCHIVE * 4u + 33u * (size_t)IMOABC_PD_CURVE_SAMPLES
            : 4u) + 76u + 1024u;
}

/* The curves' buffers, for a daemon that smooths. 0, or -1 out of memory. */
static int curves_init(imoabc_pd_plan_t *p, double min_turn_radius)
{
    const size_t n = (size_t)IMOABC_MAX_ARCHIVE, m = (size_t)IMOABC_PD_CURVE_SAMPLES;

    p->min_turn_radius = min_turn_radius;
    if (min_turn_radius <= 0.0) {
        return 0;
    }
    p->curves = (imoabc_curve_t *)malloc(n * sizeof *p->curves);
    p->sent_curves = (imoabc_curve_t *)malloc(n * sizeof *p->sent_curves);
    p->curve_order = (int32_t *)malloc(n * sizeof *p->curve_order);
    p->curve_obj = (imoabc_objectives_t *)malloc(3u * n * sizeof *p->curve_obj);
    p->curve_paths = (imoabc_path_t *)malloc(n * sizeof *p->curve_paths);
    p->pool = (imoabc_sample_t *)malloc(m * sizeof *p->pool);
    p->curve_cache =
        (imoabc_seg_entry_t *)malloc((size_t)IMOABC_SEG_CACHE_ENTRIES * sizeof *p->curve_cache);
    p->out_samples = (double *)malloc(4u * m * sizeof *p->out_samples);
    p->out_kept = (int8_t *)malloc(m * sizeof *p->out_kept);
    p->out_curves = (imoabc_pareto_curve_t *)malloc(n * sizeof *p->out_curves);
    return p->curves != NULL && p->sent_curves != NULL && p->curve_order != NULL &&
                   p->curve_obj != NULL && p->curve_paths != NULL && p->pool != NULL &&
                   p->curve_cache != NULL && p->out_samples != NULL && p->out_kept != NULL &&
                   p->out_curves != NULL
               ? 0
               : -1;
}

int imoabc_pd_plan_init(imoabc_pd_plan_t *p, const imoabc_plannerd_options_t *o,
                        imoabc_lcm_hub_t *hub, imoabc_error_t *err)
{
    imoabc_search_config_t sc;
    imoabc_abc_config_t *cfg = &sc.u.abc;
    int32_t side;
    size_t grid_bytes, plan_bytes;
    const double turn_radius = imoabc_pd_plan_turn_radius(o);

    memset(p, 0, sizeof *p);
    if (turn_radius < 0.0) {
        (void)imoabc_error_fail(err, IMOABC_ERR_INVAL, NULL, 0,
                                "no turning radius can be derived from the robot's "
                                "parameters; give --min-turn-radius");
        return -1;
    }
    (void)imoabc_search_config_default(&sc, IMOABC_ALGO_ABC);
    cfg->population = o->population;
    /* Sized for the improved mode whatever the daemon starts in: a
     * planner_params message may switch it at run time, and its grid seeds
     * need more room than the paper's algorithm. */
    cfg->paper = 0;
    cfg->max_iterations = o->max_iterations;
    if (imoabc_abc_config_check(cfg) != IMOABC_OK) {
        (void)imoabc_error_fail(err, IMOABC_ERR_INVAL, NULL, 0,
                                "population %d or max iterations %d not accepted",
                                (int)o->population, (int)o->max_iterations);
        return -1;
    }
    side = (int32_t)ceil(sqrt((double)o->max_cells));
    if (side > IMOABC_MAX_GRID_DIM) {
        side = IMOABC_MAX_GRID_DIM;
    }
    /* A square of side^2 >= max_cells cells, plus the line work space of the
     * longest edge a map may have (grid.h sizes grow with both). */
    grid_bytes = imoabc_grid_size(side, side) + imoabc_grid_size(IMOABC_MAX_GRID_DIM, 1);
    plan_bytes = imoabc_search_size(&sc, side, side);
    {
        /* The grid seeds' BOA* grows with the map up to grid_seed_max_cells
         * and is left out above it: a map smaller than the largest may need
         * more. The largest square that still has seeds sizes that case. */
        int32_t seeded = (int32_t)floor(sqrt((double)cfg->grid_seed_max_cells));
        size_t with_seeds;
        seeded = seeded < side ? seeded : side;
        with_seeds = seeded > 0 ? imoabc_search_size(&sc, seeded, seeded) : 0;
        plan_bytes = with_seeds > plan_bytes ? with_seeds : plan_bytes;
    }
    if (grid_bytes == 0 || plan_bytes == 0) {
        (void)imoabc_error_fail(err, IMOABC_ERR_INVAL, NULL, 0, "cannot size the workspace");
        return -1;
    }
    p->hub = hub;
    p->ch_pareto = o->ch_pareto;
    p->population = o->population;
    p->default_iterations = o->default_iterations;
    p->default_seed = o->default_seed;
    p->replan_deadline_ms = o->replan_deadline_ms;
    p->o = *o;
    p->radius = imoabc_pd_plan_radius(o);
    p->unit_m = o->tracker.map_unit_m;
    p->loop_hook = o->plan_loop_hook;
    p->hook_user = o->hook_user;
    p->map_id = -1;
    p->grid_cap = grid_bytes;
    p->ws_len = grid_bytes + plan_bytes;
    p->ws = (unsigned char *)malloc(p->ws_len);
    p->seeds = (imoabc_path_t *)malloc((size_t)IMOABC_MAX_ARCHIVE * sizeof *p->seeds);
    p->out_paths =
        (imoabc_pareto_path_t *)calloc((size_t)IMOABC_MAX_ARCHIVE, sizeof *p->out_paths);
    p->out_xy_cap = 2u * (size_t)IMOABC_MAX_ARCHIVE * (size_t)IMOABC_MAX_PATH_POINTS;
    p->out_xy = (double *)malloc(p->out_xy_cap * sizeof *p->out_xy);
    p->enc_cap = pareto_encode_bound(turn_radius > 0.0);
    p->enc = (unsigned char *)malloc(p->enc_cap);
    if (p->ws == NULL || p->seeds == NULL || p->out_paths == NULL || p->out_xy == NULL ||
        p->enc == NULL || curves_init(p, turn_radius) != 0) {
        (void)imoabc_error_fail(err, IMOABC_ERR_NOMEM, NULL, 0,
                                "out of memory for a %zu-byte workspace", p->ws_len);
        return -1;
    }
    return 0;
}

void imoabc_pd_plan_free(imoabc_pd_plan_t *p)
{
    free(p->ws);
    free(p->seeds);
    free(p->out_paths);
    free(p->out_xy);
    free(p->enc);
    free(p->curves);
    free(p->sent_curves);
    free(p->curve_order);
    free(p->curve_obj);
    free(p->curve_paths);
    free(p->pool);
    free(p->curve_cache);
    free(p->out_samples);
    free(p->out_kept);
    free(p->out_curves);
    p->out_curves = NULL;
    p->curves = p->sent_curves = NULL;
    p->curve_order = NULL;
    p->curve_obj = NULL;
    p->curve_paths = NULL;
    p->pool = NULL;
    p->curve_cache = NULL;
    p->out_samples = NULL;
    p->out_kept = NULL;
    p->ws = NULL;
    p->seeds = NULL;
    p->out_paths = NULL;
    p->out_xy = NULL;
    p->enc = NULL;
}

static int32_t status_code_of(imoabc_status_t s)
{
    switch (s) {
    case IMOABC_ERR_OUTSIDE: return IMOABC_PLANNER_STATUS_T_CODE_OUTSIDE;
    case IMOABC_ERR_BLOCKED: return IMOABC_PLANNER_STATUS_T_CODE_BLOCKED;
    case IMOABC_ERR_NO_PATH: return IMOABC_PLANNER_STATUS_T_CODE_NO_PATH;
    case IMOABC_ERR_CAPACITY:
    case IMOABC_ERR_NOMEM: return IMOABC_PLANNER_STATUS_T_CODE_SIZE;
    case IMOABC_ERR_INVAL: return IMOABC_PLANNER_STATUS_T_CODE_RANGE;
    default: return IMOABC_PLANNER_STATUS_T_CODE_INTERNAL;
    }
}

/* ------------------------------------------------------------------ map */

int imoabc_pd_plan_map(imoabc_pd_plan_t *p, const imoabc_occupancy_map_t *mp,
                       imoabc_lcm_verdict_t *v)
{
    const imoabc_occupancy_map_t m = *mp;
    imoabc_plannerd_options_t at_unit = p->o;
    imoabc_status_t s;
    size_t need;
    double radius, turn_radius = p->min_turn_radius;
    int32_t i;

    /* Senders republish the map for late joiners: the same id is the same
     * map (occupancy_map_t.lcm), so neither reload nor replan. */
    if (p->have_map && m.map_id == p->map_id) {
        return 0;
    }
    need = imoabc_grid_size(m.width, m.height);
    if (need == 0 || need > p->grid_cap) {
        v->code = IMOABC_PLANNER_STATUS_T_CODE_SIZE;
        (void)imoabc_error_fail(&v->err, IMOABC_ERR_INVAL, NULL, 0, "%s",
                                "map exceeds the grid workspace");
        return -1;
    }
    /* The map's own unit, when it says one, turns the robot's metres into
     * its map units; a user's --map-unit-m that disagrees is a mistake one
     * of the two made, and guessing would give the robot the wrong size. */
    if (m.unit_m > 0.0) {
        if (p->o.map_unit_given &&
            fabs(m.unit_m - p->o.tracker.map_unit_m) > 1e-9 * p->o.tracker.map_unit_m) {
            v->code = IMOABC_PLANNER_STATUS_T_CODE_RANGE;
            (void)imoabc_error_fail(&v->err, IMOABC_ERR_INVAL, NULL, 0,
                                    "map %lld not loaded: it says %g m a map unit, the daemon "
                                    "was given --map-unit-m %g (drop the option to take the "
                                    "map's)%s",
                                    (long long)m.map_id, m.unit_m, p->o.tracker.map_unit_m,
                                    p->have_map ? "; the map in force stays" : "");
            return -1;
        }
        at_unit.tracker.map_unit_m = m.unit_m;
    }
    radius = imoabc_pd_plan_radius(&at_unit);
    if (p->min_turn_radius > 0.0 && at_unit.min_turn_radius <= 0.0) {
        turn_radius = imoabc_pd_plan_turn_radius(&at_unit); /* derived from the robot */
        if (!(turn_radius > 0.0)) {
            v->code = IMOABC_PLANNER_STATUS_T_CODE_RANGE;
            (void)imoabc_error_fail(&v->err, IMOABC_ERR_INVAL, NULL, 0,
                                    "map %lld not loaded: no turning radius at %g m a map unit",
                                    (long long)m.map_id, at_unit.tracker.map_unit_m);
            return -1;
        }
    }
    s = imoabc_lcm_map_to_grid_inflated(&m, radius, p->o.inflation_radius, &p->grid, p->ws,
                                        p->grid_cap);
    if (s != IMOABC_OK) {
        /* The conversion checks before it writes: a grid still finalized
         * is the map in force, untouched. */
        p->have_map = p->have_map && p->grid.finalized;
        if (s == IMOABC_ERR_CAPACITY &&
            radius / m.resolution > (double)IMOABC_MAX_INFLATION_LAYERS) {
            /* Too fine a map for the robot's radius in cells (grid.h), or
             * a wrong --map-unit-m: the numbers to fix it. */
            (void)imoabc_error_fail(
                &v->err, s, NULL, 0,
                "map %lld not loaded: the robot radius, %g map units, is %.0f cells at its "
                "resolution %g, beyond the %d a grid supports (at %g m a map unit%s)",
                (long long)m.map_id, radius, radius / m.resolution, m.resolution,
                IMOABC_MAX_INFLATION_LAYERS, at_unit.tracker.map_unit_m,
                m.unit_m > 0.0 ? ", the map's" : ": is --map-unit-m right?");
        } else if (s == IMOABC_ERR_CAPACITY && p->o.inflation_radius / m.resolution >
                                                   (double)IMOABC_MAX_INFLATION_LAYERS) {
            (void)imoabc_error_fail(&v->err, s, NULL, 0,
                                    "map %lld not loaded: --inflation-radius %g is %.0f cells "
                                    "at its resolution %g, beyond the %d layers a grid supports",
                                    (long long)m.map_id, p->o.inflation_radius,
                                    ceil(p->o.inflation_radius / m.resolution - 1e-9), m.resolution,
                                    IMOABC_MAX_INFLATION_LAYERS);
        } else {
            (void)imoabc_error_fail(&v->err, s, NULL, 0, "map %lld not loaded: %s%s",
                                    (long long)m.map_id, imoabc_status_str(s),
                                    p->have_map ? " (the map in force stays)" : "");
        }
        v->code = status_code_of(s);
        return -1;
    }
    p->have_map = 1;
    p->map_id = m.map_id;
    p->map_inflation_radius = m.inflation_radius;
    p->map_layers.count = m.num_layers;
    for (i = 0; i < IMOABC_MAX_INFLATION_LAYERS; i++) {
        p->map_layers.layer_cost[i] = i < m.num_layers ? m.layer_cost[i] : 0.0f;
    }
    p->radius = radius;
    p->unit_m = at_unit.tracker.map_unit_m;
    p->min_turn_radius = turn_radius;
    p->has_nadir = m.has_nadir == 1;
    p->nadir.length = m.nadir_length;
    p->nadir.safety = m.nadir_safety;
    return 1;
}

/* The safety layers of the map in force at inflation option d (map units;
 * < 0 the map's own), as imoabc_lcm_map_to_grid_inflated derives them. */
static imoabc_status_t map_inflation(const imoabc_pd_plan_t *p, double d, imoabc_inflation_t *inf)
{
    if (d < 0.0 && p->map_inflation_radius > 0.0) {
        d = p->map_inflation_radius;
    }
    if (d >= 0.0) {
        return imoabc_inflation_span(inf, d, p->grid.resolution);
    }
    *inf = p->map_layers;
    return IMOABC_OK;
}

int imoabc_pd_plan_set_params(imoabc_pd_plan_t *p, const imoabc_planner_params_t *m,
                              imoabc_lcm_verdict_t *v, char *what, size_t what_len)
{
    imoabc_plannerd_options_t next = p->o;
    imoabc_inflation_t inf;
    double radius;
    int world;
    char inflation[48];

    if (m->has_robot_radius) {
        next.robot_radius = m->robot_radius < 0.0 ? -1.0 : m->robot_radius;
    }
    if (m->has_inflation_radius) {
        next.inflation_radius = m->inflation_radius < 0.0 ? -1.0 : m->inflation_radius;
    }
    if (m->has_deadline) {
        next.default_deadline_ms = m->deadline_ms;
    }
    if (m->mode != IMOABC_PLANNER_PARAMS_T_MODE_KEEP) {
        next.paper = m->mode == IMOABC_PLANNER_PARAMS_T_MODE_PAPER;
    }
    {
        imoabc_plannerd_options_t at_unit = next;
        at_unit.tracker.map_unit_m = p->unit_m;
        radius = imoabc_pd_plan_radius(&at_unit);
    }
    world = radius != p->radius || next.inflation_radius != p->o.inflation_radius;
    if (p->have_map && world) {
        /* Both checked before the grid is touched: a refusal changes nothing. */
        if (radius / p->grid.resolution > (double)IMOABC_MAX_INFLATION_LAYERS) {
            v->code = IMOABC_PLANNER_STATUS_T_CODE_SIZE;
            (void)imoabc_error_fail(&v->err, IMOABC_ERR_INVAL, NULL, 0,
                                    "params %lld refused: robot radius %g map units is %.0f "
                                    "cells at the map's resolution %g, beyond the %d a grid "
                                    "supports; nothing changed",
                                    (long long)m->params_id, radius, radius / p->grid.resolution,
                                    p->grid.resolution, IMOABC_MAX_INFLATION_LAYERS);
            return -1;
        }
        if (map_inflation(p, next.inflation_radius, &inf) != IMOABC_OK) {
            v->code = IMOABC_PLANNER_STATUS_T_CODE_SIZE;
            (void)imoabc_error_fail(&v->err, IMOABC_ERR_INVAL, NULL, 0,
                                    "params %lld refused: inflation radius %g is %.0f cells at "
                                    "the map's resolution %g, beyond the %d layers a grid "
                                    "supports; nothing changed",
                                    (long long)m->params_id, next.inflation_radius,
                                    ceil(next.inflation_radius / p->grid.resolution - 1e-9),
                                    p->grid.resolution, IMOABC_MAX_INFLATION_LAYERS);
            return -1;
        }
        if (imoabc_grid_set_robot_radius(&p->grid, radius) != IMOABC_OK ||
            imoabc_grid_finalize(&p->grid, &inf) != IMOABC_OK) {
            /* Not reached after the checks above; the grid is unusable if
             * it were, so the map is dropped rather than planned on. */
            p->have_map = 0;
            v->code = IMOABC_PLANNER_STATUS_T_CODE_INTERNAL;
            (void)imoabc_error_fail(&v->err, IMOABC_ERR_INVAL, NULL, 0,
                                    "params %lld: the grid could not be built again; the map is "
                                    "dropped until it is sent again",
                                    (long long)m->params_id);
            return -1;
        }
    }
    p->o = next;
    p->radius = radius;
    if (p->o.inflation_radius < 0.0) {
        (void)snprintf(inflation, sizeof inflation, "%s", "the map's layers");
    } else {
        (void)snprintf(inflation, sizeof inflation, "over %g map units", p->o.inflation_radius);
    }
    (void)snprintf(what, what_len,
                   "deadline %d ms (0 = none), robot radius %g map units, safety layers %s, "
                   "%s IMO-ABC",
                   (int)p->o.default_deadline_ms, p->radius, inflation,
                   p->o.paper ? "the paper's" : "the improved");
    return world && p->have_map;
}

int64_t imoabc_pd_plan_map_id(const imoabc_pd_plan_t *p)
{
    return p->have_map ? p->map_id : -1;
}

/* ---------------------------------------------------------------- start */

/* Keep the part of a previous path ahead of the robot: the robot's
 * position, then the vertices after the segment nearest to it. */
static int32_t trim_seed(const imoabc_path_t *in, imoabc_point_t from, imoabc_point_t goal,
                         imoabc_path_t *out)
{
    int32_t i, best = 0, k;
    double best_d = HUGE_VAL;

    for (i = 0; i + 1 < in->count; i++) {
        double ax = in->pt[i].x, ay = in->pt[i].y;
        double dx = in->pt[i + 1].x - ax, dy = in->pt[i + 1].y - ay;
        double l2 = dx * dx + dy * dy, t = 0.0, ex, ey, dd;
        if (l2 > 0.0) {
            t = ((from.x - ax) * dx + (from.y - ay) * dy) / l2;
            t = t < 0.0 ? 0.0 : (t > 1.0 ? 1.0 : t);
        }
        ex = ax + t * dx - from.x;
        ey = ay + t * dy - from.y;
        dd = ex * ex + ey * ey;
        if (dd < best_d) {
            best_d = dd;
            best = i;
        }
    }
    out->pt[0] = from;
    k = 1;
    for (i = best + 1; i < in->count && k < IMOABC_MAX_PATH_POINTS; i++) {
        out->pt[k++] = in->pt[i];
    }
    out->pt[k - 1] = goal; /* the goal is the same request's goal */
    out->count = k;
    return k >= 2;
}

/* p->why for a plan the planner would not start (status s): the point at
 * fault named, and one kept out only by the robot's radius told from one
 * inside an obstacle, so that the sender knows what to move. */
static void refusal_reason(imoabc_pd_plan_t *p, imoabc_status_t s, imoabc_point_t start,
                           imoabc_point_t goal)
{
    int start_bad;
    imoabc_point_t q;

    if (s == IMOABC_ERR_NO_PATH) {
        /* The planner's start-up test: the two lie in free regions that no
         * collision-free path joins (a goal walled in, say). */
        snprintf(p->why, sizeof p->why,
                 "no collision-free path from (%.9g, %.9g) to (%.9g, %.9g): no free region holds both",
                 start.x, start.y, goal.x, goal.y);
        return;
    }
    if (s == IMOABC_ERR_INVAL && start.x == goal.x && start.y == goal.y) {
        snprintf(p->why, sizeof p->why, "start and goal are the same point (%.9g, %.9g)",
                 start.x, start.y);
        return;
    }
    if (s != IMOABC_ERR_OUTSIDE && s != IMOABC_ERR_BLOCKED) {
        snprintf(p->why, sizeof p->why, "cannot plan from (%.9g, %.9g) to (%.9g, %.9g): %s",
                 start.x, start.y, goal.x, goal.y, imoabc_status_str(s));
        return;
    }
    start_bad = imoabc_task_start_at_fault(&p->grid, start, s);
    q = start_bad ? start : goal;
    if (s == IMOABC_ERR_OUTSIDE) {
        snprintf(p->why, sizeof p->why, "%s (%.9g, %.9g) is outside the map [%.9g, %.9g] x [%.9g, %.9g]",
                 start_bad ? "start" : "goal", q.x, q.y, p->grid.origin_x,
                 p->grid.origin_x + imoabc_grid_world_width(&p->grid), p->grid.origin_y,
                 p->grid.origin_y + imoabc_grid_world_height(&p->grid));
    } else if (imoabc_grid_point_kind(&p->grid, q) == IMOABC_CELL_ROBOT) {
        snprintf(p->why, sizeof p->why,
                 "%s (%.9g, %.9g) is nearer %s than the robot radius (%g map units)",
                 start_bad ? "start" : "goal", q.x, q.y,
                 imoabc_grid_edge_distance(&p->grid, q) < p->radius ? "the map's edge"
                                                                    : "an obstacle",
                 p->radius);
    } else {
        snprintf(p->why, sizeof p->why, "%s (%.9g, %.9g) is inside an obstacle",
                 start_bad ? "start" : "goal", q.x, q.y);
    }
}

int32_t imoabc_pd_plan_begin(imoabc_pd_plan_t *p, const imoabc_plan_request_t *r, int replan,
                             imoabc_point_t start, imoabc_point_t goal)
{
    imoabc_search_config_t sc;
    imoabc_abc_config_t *cfg = &sc.u.abc;
    imoabc_status_t s;
    size_t need;
    int32_t i, kept = 0, accepted = 0;

    (void)imoabc_search_config_default(&sc, IMOABC_ALGO_ABC);
    cfg->population = p->population;
    cfg->paper = p->o.paper != 0;
    cfg->max_iterations = r->max_iterations > 0 ? r->max_iterations : p->default_iterations;
    cfg->seed = r->seed != 0 ? (uint64_t)r->seed : p->default_seed;
    cfg->has_nadir = p->has_nadir;
    cfg->nadir = p->nadir;
    need = imoabc_search_size(&sc, p->grid.width, p->grid.height);
    if (need == 0 || need > p->ws_len - p->grid_cap) {
        snprintf(p->why, sizeof p->why, "%s", "budget exceeds the planner workspace");
        return IMOABC_PLANNER_STATUS_T_CODE_SIZE;
    }
    s = imoabc_search_init(&p->search, &sc, &p->grid, start, goal, p->ws + p->grid_cap,
                           p->ws_len - p->grid_cap);
    if (s != IMOABC_OK) {
        refusal_reason(p, s, start, goal);
        return status_code_of(s);
    }
    if (replan && p->seed_count > 0) {
        /* Trim in place: seeds are the daemon's own copies. */
        for (i = 0; i < p->seed_count; i++) {
            if (trim_seed(&p->seeds[i], start, goal, &p->seeds[kept])) {
                kept++;
            }
        }
        if (kept > 0) {
            (void)imoabc_abc_seed(&p->search.u.abc, p->seeds, kept, &accepted);
        }
    }
    return 0;
}

/* The request's deadline, counted from its receipt; for a replan the
 * sooner of that and --replan-deadline-ms, counted from now; for a request
 * without one, the daemon's default. */
int64_t imoabc_pd_plan_deadline_us(const imoabc_pd_plan_t *p, const imoabc_plan_request_t *r,
                                   int replan, int64_t recv_us)
{
    int32_t deadline_ms = replan ? p->replan_deadline_ms : 0;

    if (r->deadline_ms > 0) {
        deadline_ms = replan && deadline_ms > 0 && deadline_ms < r->deadline_ms ? deadline_ms
                                                                                 : r->deadline_ms;
    } else if (!replan) {
        deadline_ms = p->o.default_deadline_ms;
    }
    if (deadline_ms <= 0) {
        return 0;
    }
    return (replan ? imoabc_lcm_mono_us() : recv_us) + (int64_t)deadline_ms * 1000;
}

/* ------------------------------------------------------------------ run */

static double mono_s(void *unused)
{
    (void)unused;
    return (double)imoabc_lcm_mono_us() * 1e-6;
}

typedef struct {
    imoabc_pd_plan_t *p;
    const imoabc_pd_plan_hooks_t *h;
} between_steps_t;

/* The driver's callback after every step: the robot is driven, the
 * progress read-out updated, a heartbeat may go out. Never stops the run. */
static int32_t between_steps(const imoabc_progress_t *pr, void *user)
{
    const between_steps_t *b = (const between_steps_t *)user;
    int64_t now = imoabc_lcm_mono_us();

    if (b->h->drive != NULL) {
        b->h->drive(b->h->user, now);
    }
    b->p->iterations = pr->iteration;
    b->p->paths = pr->archive_count;
    if (b->h->beat != NULL) {
        b->h->beat(b->h->user, now);
    }
    return 0;
}

/* While a replan runs the robot keeps being driven along the old path on
 * a dead-reckoned pose (h->drive), and heartbeats keep their rate, telling
 * how far the plan has got (h->beat). The driver applies the deadline the
 * anytime way: it stops when another step like the last would end past
 * it, so the answer comes before the deadline, not a step after. */
imoabc_status_t imoabc_pd_plan_run(imoabc_pd_plan_t *p, int64_t deadline_us,
                                   const imoabc_pd_plan_hooks_t *h, int *hit_deadline)
{
    imoabc_run_budget_t budget;
    imoabc_run_report_t rep;
    between_steps_t b;
    imoabc_status_t s;

    *hit_deadline = 0;
    imoabc_run_budget_default(&budget);
    if (deadline_us > 0) {
        int64_t left_us = deadline_us - imoabc_lcm_mono_us();
        /* The smoothing and the message come after the loop: keep them
         * their last time (a margin on it), but never more than half. */
        int64_t keep_us = p->finish_us + p->finish_us / 4;
        if (left_us > 0) {
            left_us -= keep_us < left_us / 2 ? keep_us : left_us / 2;
        }
        budget.clock = mono_s;
        budget.deadline_s = left_us > 0 ? (double)left_us * 1e-6 : 0.0;
    }
    b.p = p;
    b.h = h;
    p->planning = 1;
    if (p->loop_hook != NULL) {
        p->loop_hook(p->hook_user, 1);
    }
    s = imoabc_run(&p->search, &budget, between_steps, &b, &rep);
    if (p->loop_hook != NULL) {
        p->loop_hook(p->hook_user, 0);
    }
    p->planning = 0;
    if (s != IMOABC_OK) {
        return s;
    }
    *hit_deadline = rep.stop == IMOABC_RUN_DEADLINE;
    return rep.status;
}

/* p->res smoothed, evaluated and filtered on its curves; on a failure
 * (more samples than the pool holds) p->res stays the polylines and
 * p->curve_status says why. */
static void smooth_result(imoabc_pd_plan_t *p)
{
    imoabc_smooth_config_t cfg;
    imoabc_curve_set_t set;
    imoabc_segcache_t cache;
    imoabc_status_t st;
    int32_t k;

    imoabc_smooth_config_default(&cfg);
    cfg.min_radius = p->min_turn_radius;
    p->planned = p->res.count;
    st = imoabc_segcache_init(&cache, p->curve_cache, IMOABC_SEG_CACHE_ENTRIES);
    if (st == IMOABC_OK) {
        st = imoabc_curve_set_init(&set, p->curves, p->curve_order, p->curve_obj,
                                   IMOABC_MAX_ARCHIVE, p->pool, IMOABC_PD_CURVE_SAMPLES);
    }
    if (st == IMOABC_OK) {
        st = imoabc_smooth_set(&p->grid, &cfg, p->res.paths, p->res.count, &cache, &set);
    }
    p->curve_status = st;
    if (st != IMOABC_OK) {
        return;
    }
    for (k = 0; k < set.kept; ++k) {
        imoabc_path_copy(&p->curve_paths[k], &p->res.paths[set.order[k]]);
        p->curve_paths[k].obj = set.obj[k];
        p->sent_curves[k] = set.curve[set.order[k]];
    }
    p->res.paths = p->curve_paths;
    p->res.count = set.kept;
    if (imoabc_knee(set.obj, set.kept, p->res.ideal, p->res.nadir, &p->res.knee) != IMOABC_OK) {
        p->res.knee = 0;
    }
    p->res.hypervolume = imoabc_front_hv_points(set.obj, set.kept, p->res.ideal, p->res.nadir,
                                                p->curve_obj + IMOABC_MAX_ARCHIVE);
    p->curves_sent = 1;
}

static int32_t plan_result(imoabc_pd_plan_t *p, imoabc_status_t s);

int32_t imoabc_pd_plan_result(imoabc_pd_plan_t *p, imoabc_status_t s)
{
    int64_t t0 = imoabc_lcm_mono_us();
    int32_t code = plan_result(p, s);

    p->finish_us = imoabc_lcm_mono_us() - t0;
    return code;
}

static int32_t plan_result(imoabc_pd_plan_t *p, imoabc_status_t s)
{
    if (s != IMOABC_OK && s != IMOABC_ERR_DONE && s != IMOABC_ERR_NO_PATH) {
        snprintf(p->why, sizeof p->why, "planner step failed: %s", imoabc_status_str(s));
        return IMOABC_PLANNER_STATUS_T_CODE_INTERNAL;
    }
    if (imoabc_search_result(&p->search, &p->res) != IMOABC_OK) {
        snprintf(p->why, sizeof p->why, "%s", "planner result unavailable");
        return IMOABC_PLANNER_STATUS_T_CODE_INTERNAL;
    }
    /* The planner's archive seeds the next replan, whatever the curves. */
    if (p->res.count > 0) {
        memcpy(p->seeds, p->res.paths, (size_t)p->res.count * sizeof *p->seeds);
        p->seed_count = p->res.count;
    }
    p->curves_sent = 0;
    p->curve_status = IMOABC_OK;
    p->planned = p->res.count;
    if (p->min_turn_radius > 0.0 && p->res.count > 0) {
        smooth_result(p);
    }
    memset(&p->set, 0, sizeof p->set);
    if (imoabc_lcm_pareto_fill(&p->res, &p->set, p->out_paths, IMOABC_MAX_ARCHIVE, p->out_xy,
                               p->out_xy_cap) != IMOABC_OK ||
        (p->curves_sent &&
         imoabc_lcm_pareto_curves(&p->set, p->sent_curves, p->out_curves, p->out_samples,
                                  4u * (size_t)IMOABC_PD_CURVE_SAMPLES, p->out_kept,
                                  (size_t)IMOABC_PD_CURVE_SAMPLES) != IMOABC_OK)) {
        snprintf(p->why, sizeof p->why, "%s", "result does not fit the message");
        return IMOABC_PLANNER_STATUS_T_CODE_INTERNAL;
    }
    p->iterations = p->res.iterations;
    p->paths = p->res.count;
    return 0;
}

const char *imoabc_pd_plan_curve_note(imoabc_pd_plan_t *p)
{
    if (p->min_turn_radius <= 0.0 || p->planned == 0) {
        p->curve_note[0] = '\0';
    } else if (p->curves_sent) {
        snprintf(p->curve_note, sizeof p->curve_note, ", curves R %g: %d of %d non-dominated",
                 p->min_turn_radius, (int)p->res.count, (int)p->planned);
    } else {
        snprintf(p->curve_note, sizeof p->curve_note, ", polylines sent: smoothing failed (%s)",
                 imoabc_status_str(p->curve_status));
    }
    return p->curve_note;
}

/* -------------------------------------------------------------- publish */

double imoabc_pd_plan_publish_set(imoabc_pd_plan_t *p, const imoabc_plan_request_t *r,
                                  int replan, int8_t status, int32_t follow, int64_t recv_us)
{
    imoabc_pareto_set_t *m = &p->set;
    int n;

    m->utime = imoabc_lcm_wall_us();
    m->request_id = r->request_id;
    m->map_id = p->map_id;
    m->replan = (int8_t)(replan ? 1 : 0);
    m->status = status;
    m->follow_index = follow;
    m->wall_time_ms = (double)(imoabc_lcm_mono_us() - recv_us) / 1000.0;
    n = imoabc_pareto_set_t_encode(p->enc, 0, (int)p->enc_cap, m);
    imoabc_lcm_hub_publish(p->hub, p->ch_pareto, p->enc, n);
    return m->wall_time_ms;
}

void imoabc_pd_plan_publish_empty(imoabc_pd_plan_t *p, const imoabc_plan_request_t *r,
                                  int8_t status, int replan)
{
    imoabc_pareto_set_t m;
    int n;

    memset(&m, 0, sizeof m);
    m.utime = imoabc_lcm_wall_us();
    m.request_id = r->request_id;
    m.map_id = imoabc_pd_plan_map_id(p);
    m.replan = (int8_t)(replan ? 1 : 0);
    m.status = status;
    m.num_paths = 0;
    m.paths = p->out_paths;
    m.knee_index = -1;
    m.follow_index = -1;
    n = imoabc_pareto_set_t_encode(p->enc, 0, (int)p->enc_cap, &m);
    imoabc_lcm_hub_publish(p->hub, p->ch_pareto, p->enc, n);
}
