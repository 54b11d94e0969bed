/* plannerd_options.c - the planner daemon's options: defaults and checks (plannerd.h). */
#include "lcm/plannerd.h"

#include <string.h>

#include "imoabc/grid.h"
#include "lcm/convert.h"

void imoabc_plannerd_options_default(imoabc_plannerd_options_t *o)
{
    memset(o, 0, sizeof *o);
    o->ch_map = IMOABC_PLANNERD_CH_MAP;
    o->ch_request = IMOABC_PLANNERD_CH_REQUEST;
    o->ch_state = IMOABC_PLANNERD_CH_STATE;
    o->ch_pareto = IMOABC_PLANNERD_CH_PARETO;
    o->ch_wheels = IMOABC_PLANNERD_CH_WHEELS;
    o->ch_status = IMOABC_PLANNERD_CH_STATUS;
    o->ch_params = IMOABC_PLANNERD_CH_PARAMS;
    o->ch_command = IMOABC_PLANNERD_CH_COMMAND;
    o->max_cells = 4194304;
    o->population = 100;
    o->paper = 0;
    o->default_iterations = 100;
    o->max_iterations = 1000;
    o->default_deadline_ms = 0;
    o->replan_deadline_ms = 300;
    o->default_seed = 1;
    o->control_rate_hz = 20.0;
    o->status_rate_hz = 1.0;
    o->state_timeout_s = 0.5;
    imoabc_robot_default(&o->robot);
    o->robot_radius = -1.0;
    o->inflation_radius = -1.0;
    o->turn_radius_from_robot = 1;
    imoabc_tracker_config_default(&o->tracker);
    o->max_off_path_m = 0.1;
    o->log = stderr;
}

int imoabc_plannerd_options_check(const imoabc_plannerd_options_t *o, imoabc_error_t *err)
{
    if (o == NULL || o->ch_map == NULL || o->ch_request == NULL || o->ch_state == NULL ||
        o->ch_pareto == NULL || o->ch_wheels == NULL || o->ch_status == NULL ||
        o->ch_params == NULL || o->ch_command == NULL) {
        (void)imoabc_error_fail(err, IMOABC_ERR_INVAL, NULL, 0,
                                "missing options or channel names");
        return -1;
    }
    if (o->max_cells < 1 || o->max_cells > (int64_t)IMOABC_MAX_CELLS) {
        (void)imoabc_error_fail(err, IMOABC_ERR_INVAL, NULL, 0, "max cells must be in 1..%lld",
                                (long long)IMOABC_MAX_CELLS);
        return -1;
    }
    if (!(o->control_rate_hz >= 1.0 && o->control_rate_hz <= 1000.0) ||
        !(o->status_rate_hz > 0.0 && o->status_rate_hz <= 100.0) ||
        !(o->state_timeout_s > 0.0 && o->state_timeout_s <= 60.0) ||
        !(o->max_off_path_m >= 0.0 && o->max_off_path_m <= 1e6) ||
        !(o->min_turn_radius >= 0.0 && o->min_turn_radius <= 1e9) ||
        (o->turn_radius_from_robot != 0 && o->turn_radius_from_robot != 1) ||
        !(o->inflation_radius <= 1e9)) {
        (void)imoabc_error_fail(err, IMOABC_ERR_INVAL, NULL, 0,
                                "rates, state timeout, off-path distance, turning or "
                                "inflation radius out of range");
        return -1;
    }
    if (o->default_iterations < 1 || o->max_iterations < o->default_iterations ||
        o->default_deadline_ms < 0 || o->default_deadline_ms > IMOABC_LCM_MAX_DEADLINE_MS ||
        o->replan_deadline_ms < 0 || o->replan_deadline_ms > IMOABC_LCM_MAX_DEADLINE_MS) {
        (void)imoabc_error_fail(err, IMOABC_ERR_INVAL, NULL, 0,
                                "iteration or deadline options out of range");
        return -1;
    }
    return 0;
}
