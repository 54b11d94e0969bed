/* convert.c - checks of decoded messages and conversions (see convert.h). */
#include "lcm/convert.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "imoabc/metrics.h"
#include "imoabc_planner_status_t.h"

static imoabc_status_t reject(imoabc_lcm_verdict_t *v, int32_t code, const char *what)
{
    v->code = code;
    return imoabc_error_fail(&v->err, IMOABC_ERR_INVAL, NULL, 0, "%s", what);
}

static imoabc_status_t accept(imoabc_lcm_verdict_t *v)
{
    v->code = IMOABC_PLANNER_STATUS_T_CODE_OK;
    imoabc_error_reset(&v->err, NULL);
    return IMOABC_OK;
}

static int finite2(double a, double b)
{
    return isfinite(a) && isfinite(b);
}

imoabc_status_t imoabc_lcm_map_check(const imoabc_occupancy_map_t *m, int64_t max_cells,
                                     imoabc_lcm_verdict_t *v)
{
    int64_t n;
    int32_t i;

    if (v == NULL) {
        return IMOABC_ERR_INVAL;
    }
    if (m == NULL) {
        return reject(v, IMOABC_PLANNER_STATUS_T_CODE_INTERNAL, "no map");
    }
    if (m->map_id < 0) {
        /* Statuses say map_id -1 for "no map": a map may not look like none. */
        v->code = IMOABC_PLANNER_STATUS_T_CODE_RANGE;
        return imoabc_error_fail(&v->err, IMOABC_ERR_INVAL, NULL, 0, "map_id %lld: must be >= 0",
                                 (long long)m->map_id);
    }
    if (m->width < 1 || m->height < 1) {
        v->code = IMOABC_PLANNER_STATUS_T_CODE_RANGE;
        return imoabc_error_fail(&v->err, IMOABC_ERR_INVAL, NULL, 0,
                                 "map size %d x %d: both must be >= 1", (int)m->width,
                                 (int)m->height);
    }
    n = (int64_t)m->width * (int64_t)m->height;
    if (m->width > IMOABC_MAX_GRID_DIM || m->height > IMOABC_MAX_GRID_DIM || n > max_cells ||
        n > (int64_t)IMOABC_MAX_CELLS) {
        v->code = IMOABC_PLANNER_STATUS_T_CODE_SIZE;
        return imoabc_error_fail(&v->err, IMOABC_ERR_INVAL, NULL, 0,
                                 "map %d x %d exceeds the capacity (%lld cells, edge %d)",
                                 (int)m->width, (int)m->height, (long long)max_cells,
                                 (int)IMOABC_MAX_GRID_DIM);
    }
    if ((int64_t)m->num_cells != n || (m->cells == NULL && n > 0)) {
        v->code = IMOABC_PLANNER_STATUS_T_CODE_SIZE;
        return imoabc_error_fail(&v->err, IMOABC_ERR_INVAL, NULL, 0,
                                 "num_cells %d != width * height %lld", (int)m->num_cells,
                                 (long long)n);
    }
    if (!isfinite(m->resolution) || !finite2(m->origin_x, m->origin_y)) {
        return reject(v, IMOABC_PLANNER_STATUS_T_CODE_NOT_FINITE,
                      "resolution or origin is not finite");
    }
    if (!(m->resolution >= IMOABC_MIN_RESOLUTION) || m->resolution > 1e6 ||
        fabs(m->origin_x) > 1e12 ||
        fabs(m->origin_y) > 1e12) {
        return reject(v, IMOABC_PLANNER_STATUS_T_CODE_RANGE,
                      "resolution must be in [1e-9, 1e6], |origin| <= 1e12");
    }
    /* 0 says nothing; anything else is the sender's word for the scale the
     * robot's metres are turned into map units by, so it must be sane. */
    if (!isfinite(m->unit_m)) {
        return reject(v, IMOABC_PLANNER_STATUS_T_CODE_NOT_FINITE, "unit_m is not finite");
    }
    if (m->unit_m != 0.0 && !(m->unit_m >= 1e-9 && m->unit_m <= 1e6)) {
        v->code = IMOABC_PLANNER_STATUS_T_CODE_RANGE;
        return imoabc_error_fail(&v->err, IMOABC_ERR_INVAL, NULL, 0,
                                 "unit_m %g: metres per map unit must be 0 (not said) or in "
                                 "[1e-9, 1e6]",
                                 m->unit_m);
    }
    for (i = 0; i < m->num_cells; i++) {
        if (m->cells[i] < -1 || m->cells[i] > 100) {
            v->code = IMOABC_PLANNER_STATUS_T_CODE_RANGE;
            return imoabc_error_fail(&v->err, IMOABC_ERR_INVAL, NULL, 0,
                                     "cell %d has code %d; codes are -1, 0..99, 100", (int)i,
                                     (int)m->cells[i]);
        }
    }
    if (m->num_layers < 0 || m->num_layers > IMOABC_MAX_INFLATION_LAYERS ||
        (m->layer_cost == NULL && m->num_layers > 0)) {
        v->code = IMOABC_PLANNER_STATUS_T_CODE_SIZE;
        return imoabc_error_fail(&v->err, IMOABC_ERR_INVAL, NULL, 0, "num_layers %d outside 0..%d",
                                 (int)m->num_layers, (int)IMOABC_MAX_INFLATION_LAYERS);
    }
    for (i = 0; i < m->num_layers; i++) {
        if (!isfinite(m->layer_cost[i])) {
            return reject(v, IMOABC_PLANNER_STATUS_T_CODE_NOT_FINITE,
                          "an inflation layer cost is not finite");
        }
        if (m->layer_cost[i] < 0.0f || m->layer_cost[i] > 1.0f) {
            return reject(v, IMOABC_PLANNER_STATUS_T_CODE_RANGE,
                          "inflation layer costs must be in [0, 1]");
        }
    }
    if (!isfinite(m->inflation_radius)) {
        return reject(v, IMOABC_PLANNER_STATUS_T_CODE_NOT_FINITE,
                      "inflation_radius is not finite");
    }
    if (m->inflation_radius < 0.0 || (m->inflation_radius > 0.0 && m->num_layers != 0)) {
        return reject(v, IMOABC_PLANNER_STATUS_T_CODE_RANGE,
                      "inflation_radius must be >= 0, and 0 when layer_cost is given");
    }
    if (ceil(m->inflation_radius / m->resolution - 1e-9) > (double)IMOABC_MAX_INFLATION_LAYERS) {
        v->code = IMOABC_PLANNER_STATUS_T_CODE_SIZE;
        return imoabc_error_fail(&v->err, IMOABC_ERR_INVAL, NULL, 0,
                                 "inflation_radius %g is %.0f cells at resolution %g, beyond "
                                 "the %d layers a grid supports",
                                 m->inflation_radius,
                                 ceil(m->inflation_radius / m->resolution - 1e-9),
                                 m->resolution, (int)IMOABC_MAX_INFLATION_LAYERS);
    }
    if (m->has_nadir != 0 && m->has_nadir != 1) {
        return reject(v, IMOABC_PLANNER_STATUS_T_CODE_RANGE, "has_nadir must be 0 or 1");
    }
    if (m->has_nadir == 1) {
        if (!finite2(m->nadir_length, m->nadir_safety)) {
            return reject(v, IMOABC_PLANNER_STATUS_T_CODE_NOT_FINITE, "nadir is not finite");
        }
        imoabc_objectives_t nadir;
        nadir.length = m->nadir_length;
        nadir.safety = m->nadir_safety;
        if (!imoabc_nadir_usable(nadir, 0.0)) {
            return reject(v, IMOABC_PLANNER_STATUS_T_CODE_RANGE,
                          "nadir must be positive, its safety at least 2^-20");
        }
    }
    return accept(v);
}

imoabc_status_t imoabc_lcm_map_to_grid(const imoabc_occupancy_map_t *m, imoabc_grid_t *grid,
                                       void *buf, size_t len)
{
    return imoabc_lcm_map_to_grid_for_robot(m, 0.0, grid, buf, len);
}

imoabc_status_t imoabc_lcm_map_to_grid_for_robot(const imoabc_occupancy_map_t *m,
                                                 double robot_radius, imoabc_grid_t *grid,
                                                 void *buf, size_t len)
{
    return imoabc_lcm_map_to_grid_inflated(m, robot_radius, -1.0, grid, buf, len);
}

imoabc_status_t imoabc_lcm_map_to_grid_inflated(const imoabc_occupancy_map_t *m,
                                                double robot_radius, double inflation_radius,
                                                imoabc_grid_t *grid, void *buf, size_t len)
{
    imoabc_inflation_t inf;
    imoabc_status_t st;
    int32_t cx, cy, i;

    if (m == NULL || grid == NULL || buf == NULL || m->num_cells < 0 ||
        (int64_t)m->num_cells != (int64_t)m->width * (int64_t)m->height ||
        m->num_layers < 0) {
        return IMOABC_ERR_INVAL;
    }
    if (m->num_layers > IMOABC_MAX_INFLATION_LAYERS) {
        return IMOABC_ERR_CAPACITY;
    }
    /* Checked before the grid is touched, so that this refusal leaves the
     * caller's map in force (imoabc_grid_set_robot_radius's own test). */
    if (!(m->resolution > 0.0) || !isfinite(robot_radius) || robot_radius < 0.0) {
        return IMOABC_ERR_INVAL;
    }
    if (robot_radius / m->resolution > (double)IMOABC_MAX_INFLATION_LAYERS) {
        return IMOABC_ERR_CAPACITY;
    }
    if (inflation_radius < 0.0 && m->inflation_radius > 0.0) {
        inflation_radius = m->inflation_radius; /* the message's own, in map units */
    }
    if (inflation_radius >= 0.0) {
        st = imoabc_inflation_span(&inf, inflation_radius, m->resolution);
        if (st != IMOABC_OK) {
            return st;
        }
    } else if (!(inflation_radius < 0.0)) {
        return IMOABC_ERR_INVAL; /* NaN */
    } else {
        inf.count = m->num_layers;
        for (i = 0; i < IMOABC_MAX_INFLATION_LAYERS; i++) {
            inf.layer_cost[i] = i < m->num_layers ? m->layer_cost[i] : 0.0f;
        }
    }
    st = imoabc_grid_init(grid, m->width, m->height, m->resolution, m->origin_x, m->origin_y,
                          buf, len);
    if (st != IMOABC_OK) {
        return st;
    }
    /* Rows are bottom first in both the message and the grid. */
    for (cy = 0; cy < m->height; cy++) {
        for (cx = 0; cx < m->width; cx++) {
            int8_t c = m->cells[(size_t)cy * (size_t)m->width + (size_t)cx];
            if (c == IMOABC_LCM_CELL_UNKNOWN || c == IMOABC_LCM_CELL_BLOCKED) {
                st = imoabc_grid_set_cell(grid, cx, cy, 1.0f, 1);
            } else if (c >= 0 && c < 100) {
                if (c == 0) {
                    continue; /* cells start free */
                }
                st = imoabc_grid_set_cell(grid, cx, cy, (float)c / 100.0f, 0);
            } else {
                st = IMOABC_ERR_INVAL;
            }
            if (st != IMOABC_OK) {
                imoabc_grid_clear(grid);
                return st;
            }
        }
    }
    st = imoabc_grid_set_robot_radius(grid, robot_radius);
    if (st != IMOABC_OK) {
        imoabc_grid_clear(grid);
        return st;
    }
    return imoabc_grid_finalize(grid, &inf);
}

/* FNV-1a, 64 bits, over n bytes. */
static uint64_t fnv1a(uint64_t h, const void *data, size_t n)
{
    const unsigned char *p = (const unsigned char *)data;
    size_t i;

    for (i = 0; i < n; ++i) {
        h = (h ^ p[i]) * 0x100000001b3ull;
    }
    return h;
}

int64_t imoabc_lcm_map_id_of(const imoabc_occupancy_map_t *m)
{
    uint64_t h = 0xcbf29ce484222325ull;
    double nadir[2] = {0.0, 0.0};

    h = fnv1a(h, &m->width, sizeof m->width);
    h = fnv1a(h, &m->height, sizeof m->height);
    h = fnv1a(h, &m->resolution, sizeof m->resolution);
    h = fnv1a(h, &m->origin_x, sizeof m->origin_x);
    h = fnv1a(h, &m->origin_y, sizeof m->origin_y);
    if (m->num_cells > 0 && m->cells != NULL) {
        h = fnv1a(h, m->cells, (size_t)m->num_cells);
    }
    if (m->num_layers > 0 && m->layer_cost != NULL) {
        h = fnv1a(h, m->layer_cost, (size_t)m->num_layers * sizeof *m->layer_cost);
    }
    if (m->inflation_radius > 0.0) {
        h = fnv1a(h, &m->inflation_radius, sizeof m->inflation_radius);
    }
    /* The same cells in other units are another world for the robot. */
    if (m->unit_m > 0.0) {
        h = fnv1a(h, &m->unit_m, sizeof m->unit_m);
    }
    if (m->has_nadir == 1) {
        nadir[0] = m->nadir_length;
        nadir[1] = m->nadir_safety;
    }
    h = fnv1a(h, nadir, sizeof nadir);
    return (int64_t)(h >> 2);
}

imoabc_status_t imoabc_lcm_map_from_grid(const imoabc_grid_t *grid,
                                         const imoabc_inflation_t *inf, int64_t utime,
                                         int64_t map_id, const char *name,
                                         imoabc_occupancy_map_t *out, int8_t *cells,
                                         size_t cells_cap, float *layers)
{
    size_t n, i;
    int32_t k;

    if (grid == NULL || inf == NULL || out == NULL || cells == NULL || layers == NULL ||
        inf->count < 0) {
        return IMOABC_ERR_INVAL;
    }
    if (inf->count > IMOABC_MAX_INFLATION_LAYERS) {
        return IMOABC_ERR_CAPACITY;
    }
    n = (size_t)grid->width * (size_t)grid->height;
    if (n > cells_cap || n > 0x7fffffffu) {
        return IMOABC_ERR_CAPACITY;
    }
    for (i = 0; i < n; i++) {
        if (grid->blocked[i]) {
            cells[i] = IMOABC_LCM_CELL_BLOCKED;
        } else {
            double q = floor((double)grid->occupancy[i] * 100.0 + 0.5);
            cells[i] = (int8_t)(q < 0.0 ? 0 : (q > 99.0 ? 99 : (int)q));
        }
    }
    for (k = 0; k < inf->count; k++) {
        layers[k] = inf->layer_cost[k];
    }
    memset(out, 0, sizeof *out);
    out->utime = utime;
    out->map_id = map_id;
    out->width = grid->width;
    out->height = grid->height;
    out->resolution = grid->resolution;
    out->origin_x = grid->origin_x;
    out->origin_y = grid->origin_y;
    out->num_cells = (int32_t)n;
    out->cells = cells;
    out->num_layers = inf->count;
    out->layer_cost = layers;
    out->inflation_radius = 0.0; /* the layers as given */
    out->unit_m = 0.0;           /* not said: the sender sets it when it knows */
    out->has_nadir = 0;
    out->name = (char *)(name != NULL ? name : ""); /* the encoder only reads it */
    return IMOABC_OK;
}

imoabc_status_t imoabc_lcm_request_check(const imoabc_plan_request_t *r,
                                         int32_t max_iterations_cap,
                                         imoabc_lcm_verdict_t *v)
{
    if (v == NULL) {
        return IMOABC_ERR_INVAL;
    }
    if (r == NULL) {
        return reject(v, IMOABC_PLANNER_STATUS_T_CODE_INTERNAL, "no request");
    }
    if (r->start_from_robot != 0 && r->start_from_robot != 1) {
        return reject(v, IMOABC_PLANNER_STATUS_T_CODE_RANGE, "start_from_robot must be 0 or 1");
    }
    if (!finite2(r->goal_x, r->goal_y) ||
        (r->start_from_robot == 0 &&
         (!finite2(r->start_x, r->start_y) || !isfinite(r->start_theta)))) {
        return reject(v, IMOABC_PLANNER_STATUS_T_CODE_NOT_FINITE,
                      "start or goal is not finite");
    }
    if (r->has_goal_theta != 0 && r->has_goal_theta != 1) {
        return reject(v, IMOABC_PLANNER_STATUS_T_CODE_RANGE, "has_goal_theta must be 0 or 1");
    }
    if (r->has_goal_theta == 1 && !isfinite(r->goal_theta)) {
        return reject(v, IMOABC_PLANNER_STATUS_T_CODE_NOT_FINITE, "goal_theta is not finite");
    }
    if (r->follow < IMOABC_PLAN_REQUEST_T_FOLLOW_KNEE ||
        r->follow > IMOABC_PLAN_REQUEST_T_FOLLOW_NONE) {
        return reject(v, IMOABC_PLANNER_STATUS_T_CODE_RANGE, "follow must be 0..4 (FOLLOW_*)");
    }
    if (r->follow == IMOABC_PLAN_REQUEST_T_FOLLOW_INDEX && r->follow_index < 0) {
        return reject(v, IMOABC_PLANNER_STATUS_T_CODE_RANGE, "follow_index must be >= 0");
    }
    if (r->max_iterations < 0 || r->max_iterations > max_iterations_cap) {
        v->code = IMOABC_PLANNER_STATUS_T_CODE_RANGE;
        return imoabc_error_fail(&v->err, IMOABC_ERR_INVAL, NULL, 0,
                                 "max_iterations %d outside 0..%d", (int)r->max_iterations,
                                 (int)max_iterations_cap);
    }
    if (r->deadline_ms < 0 || r->deadline_ms > IMOABC_LCM_MAX_DEADLINE_MS) {
        v->code = IMOABC_PLANNER_STATUS_T_CODE_RANGE;
        return imoabc_error_fail(&v->err, IMOABC_ERR_INVAL, NULL, 0, "deadline_ms %d outside 0..%d",
                                 (int)r->deadline_ms, (int)IMOABC_LCM_MAX_DEADLINE_MS);
    }
    return accept(v);
}

imoabc_status_t imoabc_lcm_state_check(const imoabc_robot_state_t *s, imoabc_lcm_verdict_t *v)
{
    if (v == NULL) {
        return IMOABC_ERR_INVAL;
    }
    if (s == NULL) {
        return reject(v, IMOABC_PLANNER_STATUS_T_CODE_INTERNAL, "no robot state");
    }
    if (!finite2(s->x, s->y) || !finite2(s->theta, s->v) || !isfinite(s->w)) {
        return reject(v, IMOABC_PLANNER_STATUS_T_CODE_NOT_FINITE, "robot state is not finite");
    }
    if (!finite2(s->w1, s->w2)) {
        return reject(v, IMOABC_PLANNER_STATUS_T_CODE_NOT_FINITE,
                      "robot state's measured wheel speeds are not finite");
    }
    if (s->collision != 0 && s->collision != 1) {
        return reject(v, IMOABC_PLANNER_STATUS_T_CODE_RANGE, "collision must be 0 or 1");
    }
    return accept(v);
}

/* A refusal of parameters: the reason starts "params ID refused: ", as the
 * daemon's answers about parameters do, so a sender finds its own. */
static imoabc_status_t refuse_params(imoabc_lcm_verdict_t *v, int32_t code, int64_t id,
                                     const char *what)
{
    v->code = code;
    return imoabc_error_fail(&v->err, IMOABC_ERR_INVAL, NULL, 0, "params %lld refused: %s",
                             (long long)id, what);
}

imoabc_status_t imoabc_lcm_params_check(const imoabc_planner_params_t *p,
                                        imoabc_lcm_verdict_t *v)
{
    char what[128];

    if (v == NULL) {
        return IMOABC_ERR_INVAL;
    }
    if (p == NULL) {
        return reject(v, IMOABC_PLANNER_STATUS_T_CODE_INTERNAL, "no parameters");
    }
    if ((p->has_deadline != 0 && p->has_deadline != 1) ||
        (p->has_robot_radius != 0 && p->has_robot_radius != 1) ||
        (p->has_inflation_radius != 0 && p->has_inflation_radius != 1)) {
        return refuse_params(v, IMOABC_PLANNER_STATUS_T_CODE_RANGE, p->params_id,
                             "every has_ flag must be 0 or 1");
    }
    if (!finite2(p->robot_radius, p->inflation_radius)) {
        return refuse_params(v, IMOABC_PLANNER_STATUS_T_CODE_NOT_FINITE, p->params_id,
                             "robot_radius or inflation_radius is not finite");
    }
    if (p->has_deadline && (p->deadline_ms < 0 || p->deadline_ms > IMOABC_LCM_MAX_DEADLINE_MS)) {
        (void)snprintf(what, sizeof what, "deadline_ms %d outside 0..%d (0 = none)",
                       (int)p->deadline_ms, (int)IMOABC_LCM_MAX_DEADLINE_MS);
        return refuse_params(v, IMOABC_PLANNER_STATUS_T_CODE_RANGE, p->params_id, what);
    }
    if ((p->has_robot_radius && fabs(p->robot_radius) > 1e9) ||
        (p->has_inflation_radius && fabs(p->inflation_radius) > 1e9)) {
        return refuse_params(v, IMOABC_PLANNER_STATUS_T_CODE_RANGE, p->params_id,
                             "robot_radius and inflation_radius must be within 1e9 map units "
                             "(negative: the default)");
    }
    if (p->mode < IMOABC_PLANNER_PARAMS_T_MODE_KEEP || p->mode > IMOABC_PLANNER_PARAMS_T_MODE_PAPER) {
        (void)snprintf(what, sizeof what,
                       "mode %d: 0 keeps it, 1 the improved IMO-ABC, 2 the paper's", (int)p->mode);
        return refuse_params(v, IMOABC_PLANNER_STATUS_T_CODE_RANGE, p->params_id, what);
    }
    if (!p->has_deadline && !p->has_robot_radius && !p->has_inflation_radius &&
        p->mode == IMOABC_PLANNER_PARAMS_T_MODE_KEEP) {
        return refuse_params(v, IMOABC_PLANNER_STATUS_T_CODE_RANGE, p->params_id,
                             "nothing to change: every has_ flag is 0 and mode is MODE_KEEP");
    }
    return accept(v);
}

const char *imoabc_lcm_command_name(int8_t command)
{
    switch (command) {
    case IMOABC_ROBOT_COMMAND_T_CANCEL: return "CANCEL";
    case IMOABC_ROBOT_COMMAND_T_STOP: return "STOP";
    case IMOABC_ROBOT_COMMAND_T_RESUME: return "RESUME";
    case IMOABC_ROBOT_COMMAND_T_ESTOP: return "ESTOP";
    case IMOABC_ROBOT_COMMAND_T_RELEASE: return "RELEASE";
    default: return "unknown";
    }
}

imoabc_status_t imoabc_lcm_command_check(const imoabc_robot_command_t *c, double max_wheel_accel,
                                         imoabc_lcm_verdict_t *v)
{
    if (v == NULL) {
        return IMOABC_ERR_INVAL;
    }
    if (c == NULL) {
        return reject(v, IMOABC_PLANNER_STATUS_T_CODE_INTERNAL, "no command");
    }
    if (c->command < IMOABC_ROBOT_COMMAND_T_CANCEL || c->command > IMOABC_ROBOT_COMMAND_T_RELEASE) {
        v->code = IMOABC_PLANNER_STATUS_T_CODE_RANGE;
        return imoabc_error_fail(&v->err, IMOABC_ERR_INVAL, NULL, 0,
                                 "command %d unknown: CANCEL 1, STOP 2, RESUME 3, ESTOP 4, "
                                 "RELEASE 5", (int)c->command);
    }
    if (c->command == IMOABC_ROBOT_COMMAND_T_ESTOP) {
        return accept(v); /* never refused for a detail */
    }
    if (c->command_id < 0) {
        v->code = IMOABC_PLANNER_STATUS_T_CODE_RANGE;
        return imoabc_error_fail(&v->err, IMOABC_ERR_INVAL, NULL, 0,
                                 "command_id %lld: must be >= 0", (long long)c->command_id);
    }
    if (c->request_id < -1) {
        v->code = IMOABC_PLANNER_STATUS_T_CODE_RANGE;
        return imoabc_error_fail(&v->err, IMOABC_ERR_INVAL, NULL, 0,
                                 "request_id %lld: must be a request's id (>= 0), or -1 for "
                                 "whatever is in force", (long long)c->request_id);
    }
    if (!isfinite(c->max_wheel_decel)) {
        return reject(v, IMOABC_PLANNER_STATUS_T_CODE_NOT_FINITE, "max_wheel_decel is not finite");
    }
    if (c->max_wheel_decel < 0.0) {
        v->code = IMOABC_PLANNER_STATUS_T_CODE_RANGE;
        return imoabc_error_fail(&v->err, IMOABC_ERR_INVAL, NULL, 0,
                                 "max_wheel_decel %g rad/s^2: must be >= 0 (0 = the robot's "
                                 "limit, %g)", c->max_wheel_decel, max_wheel_accel);
    }
    if ((c->command == IMOABC_ROBOT_COMMAND_T_CANCEL || c->command == IMOABC_ROBOT_COMMAND_T_STOP) &&
        c->max_wheel_decel > 0.0 &&
        c->max_wheel_decel < IMOABC_LCM_MIN_DECEL_FRACTION * max_wheel_accel) {
        v->code = IMOABC_PLANNER_STATUS_T_CODE_RANGE;
        return imoabc_error_fail(&v->err, IMOABC_ERR_INVAL, NULL, 0,
                                 "max_wheel_decel %g rad/s^2 is below %g, a tenth of the robot's "
                                 "wheel acceleration limit %g: a stop may take at most ten times "
                                 "its shortest braking", c->max_wheel_decel,
                                 IMOABC_LCM_MIN_DECEL_FRACTION * max_wheel_accel, max_wheel_accel);
    }
    return accept(v);
}

imoabc_status_t imoabc_lcm_pareto_fill(const imoabc_result_t *res, imoabc_pareto_set_t *out,
                                       imoabc_pareto_path_t *paths, int32_t paths_cap,
                                       double *xy, size_t xy_cap)
{
    int32_t i, k;
    size_t used = 0;

    if (res == NULL || out == NULL || paths == NULL || xy == NULL || res->count < 0 ||
        (res->count > 0 && res->paths == NULL)) {
        return IMOABC_ERR_INVAL;
    }
    if (res->count > paths_cap) {
        return IMOABC_ERR_CAPACITY;
    }
    for (i = 0; i < res->count; i++) {
        const imoabc_path_t *p = &res->paths[i];
        if (p->count < 2 || p->count > IMOABC_MAX_PATH_POINTS) {
            return IMOABC_ERR_INVAL;
        }
        if ((size_t)p->count * 2u > xy_cap - used) {
            return IMOABC_ERR_CAPACITY;
        }
        paths[i].num_points = p->count;
        paths[i].x = xy + used;
        paths[i].y = xy + used + (size_t)p->count;
        for (k = 0; k < p->count; k++) {
            paths[i].x[k] = p->pt[k].x;
            paths[i].y[k] = p->pt[k].y;
        }
        used += (size_t)p->count * 2u;
        paths[i].length = p->obj.length;
        paths[i].safety = p->obj.safety;
    }
    out->num_paths = res->count;
    out->paths = paths;
    out->knee_index = res->count > 0 ? res->knee : -1;
    out->hypervolume = res->hypervolume;
    out->ideal_length = res->ideal.length;
    out->ideal_safety = res->ideal.safety;
    out->nadir_length = res->nadir.length;
    out->nadir_safety = res->nadir.safety;
    out->iterations = res->iterations;
    out->evaluations = res->evaluations;
    out->num_curves = 0;
    out->curves = NULL;
    return IMOABC_OK;
}

imoabc_status_t imoabc_lcm_pareto_curves(imoabc_pareto_set_t *out, const imoabc_curve_t *curves,
                                         imoabc_pareto_curve_t *out_curves, double *buf,
                                         size_t buf_cap, int8_t *kept, size_t kept_cap)
{
    size_t used = 0;
    int32_t i, k;

    if (out == NULL || curves == NULL || out_curves == NULL || buf == NULL || kept == NULL ||
        out->num_paths < 0) {
        return IMOABC_ERR_INVAL;
    }
    out->num_curves = 0;
    out->curves = NULL;
    for (i = 0; i < out->num_paths; i++) {
        if (curves[i].count < 2 || curves[i].sample == NULL) {
            return IMOABC_ERR_INVAL;
        }
    }
    for (i = 0; i < out->num_paths; i++) {
        imoabc_pareto_curve_t *p = &out_curves[i];
        const imoabc_curve_t *c = &curves[i];
        size_t n = (size_t)c->count;
        /* used <= kept_cap and 4 used <= buf_cap hold: no difference wraps. */
        if (n > kept_cap - used || 4u * n > buf_cap - 4u * used) {
            return IMOABC_ERR_CAPACITY;
        }
        p->num_samples = c->count;
        p->x = buf + 4u * used;
        p->y = p->x + n;
        p->heading = p->y + n;
        p->curvature = p->heading + n;
        p->kept = kept + used;
        for (k = 0; k < c->count; k++) {
            const imoabc_sample_t *q = &c->sample[k];
            p->x[k] = q->x;
            p->y[k] = q->y;
            p->heading[k] = q->heading_rad;
            p->curvature[k] = q->curvature;
            p->kept[k] = (int8_t)((q->flags & IMOABC_SAMPLE_KEPT) != 0u ? 1 : 0);
        }
        used += n;
    }
    out->num_curves = out->num_paths;
    out->curves = out_curves;
    return IMOABC_OK;
}

imoabc_status_t imoabc_lcm_path_from_msg(const imoabc_pareto_path_t *p, imoabc_path_t *out)
{
    int32_t k;

    if (p == NULL || out == NULL || p->num_points < 2 || p->x == NULL || p->y == NULL) {
        return IMOABC_ERR_INVAL;
    }
    if (p->num_points > IMOABC_MAX_PATH_POINTS) {
        return IMOABC_ERR_CAPACITY;
    }
    for (k = 0; k < p->num_points; k++) {
        if (!finite2(p->x[k], p->y[k])) {
            return IMOABC_ERR_INVAL;
        }
    }
    for (k = 0; k < p->num_points; k++) {
        out->pt[k].x = p->x[k];
        out->pt[k].y = p->y[k];
    }
    out->count = p->num_points;
    out->obj.length = p->length;
    out->obj.safety = p->safety;
    return IMOABC_OK;
}

int32_t imoabc_lcm_choose_path(const imoabc_result_t *res, int8_t follow, int32_t follow_index)
{
    int32_t i, best;

    if (res == NULL || res->count <= 0 || res->paths == NULL) {
        return -1;
    }
    switch (follow) {
    case IMOABC_PLAN_REQUEST_T_FOLLOW_KNEE:
        return (res->knee >= 0 && res->knee < res->count) ? res->knee : 0;
    case IMOABC_PLAN_REQUEST_T_FOLLOW_SHORTEST:
        best = 0;
        for (i = 1; i < res->count; i++) {
            if (res->paths[i].obj.length < res->paths[best].obj.length) {
                best = i;
            }
        }
        return best;
    case IMOABC_PLAN_REQUEST_T_FOLLOW_SAFEST:
        best = 0;
        for (i = 1; i < res->count; i++) {
            const imoabc_objectives_t *a = &res->paths[i].obj, *b = &res->paths[best].obj;
            if (a->safety < b->safety || (a->safety == b->safety && a->length < b->length)) {
                best = i;
            }
        }
        return best;
    case IMOABC_PLAN_REQUEST_T_FOLLOW_INDEX:
        if (follow_index < 0) {
            return -1;
        }
        return follow_index < res->count ? follow_index : res->count - 1;
    default:
        return -1;
    }
}
