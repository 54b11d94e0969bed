/* plannerd_life.c - the planner daemon's lifecycle (plannerd.h): create
 * and destroy, attach to an lcm_t and detach, stop the robot before going,
 * and the counters. The engine itself is plannerd.c. */
#include "lcm/plannerd.h"

#include <stdlib.h>
#include <string.h>

#include "lcm/clock.h"
#include "lcm/plannerd_engine.h"

#include "imoabc_planner_status_t.h"

static void raw_handler(void *user, const char *channel, const void *data, size_t len)
{
    imoabc_plannerd_inject((imoabc_plannerd_t *)user, channel, data, len);
}

static void oversized_handler(void *user, const char *channel, size_t len)
{
    imoabc_pd_engine_oversized((imoabc_plannerd_t *)user, channel, len);
}

imoabc_plannerd_t *imoabc_plannerd_create(const imoabc_plannerd_options_t *o,
                                          imoabc_error_t *err)
{
    imoabc_plannerd_t *d;

    if (imoabc_plannerd_options_check(o, err) != 0) {
        return NULL;
    }
    d = (imoabc_plannerd_t *)calloc(1, sizeof *d);
    if (d == NULL) {
        (void)imoabc_error_fail(err, IMOABC_ERR_NOMEM, NULL, 0, "out of memory");
        return NULL;
    }
    d->o = *o;
    d->o.tracker.dt_s = 1.0 / o->control_rate_hz;
    imoabc_lcm_hub_init(&d->hub, raw_handler, d);
    imoabc_lcm_hub_on_oversized(&d->hub, oversized_handler);
    imoabc_pd_intake_init(&d->in, &d->o);
    imoabc_pd_log_init(&d->log, d->o.log);
    /* Over tcpq the link reads messages itself, none beyond the gate's
     * bound (a map's, the largest), so one cannot grow the daemon. */
    if (imoabc_lcm_hub_reserve(&d->hub, imoabc_pd_intake_max_len(&d->in, IMOABC_PD_MSG_MAP)) !=
        0) {
        (void)imoabc_error_fail(err, IMOABC_ERR_NOMEM, NULL, 0,
                                "out of memory for the receive buffer");
        imoabc_plannerd_destroy(d);
        return NULL;
    }
    if (imoabc_pd_plan_init(&d->plan, &d->o, &d->hub, err) != 0) {
        imoabc_plannerd_destroy(d);
        return NULL;
    }
    if (imoabc_pd_follow_init(&d->follow, &d->o, &d->hub, err) != 0) {
        imoabc_plannerd_destroy(d);
        return NULL;
    }
    d->req.request_id = -1;
    d->state = IMOABC_PLANNER_STATUS_T_STATE_IDLE;
    d->next_status_us = imoabc_lcm_mono_us();
    return d;
}

void imoabc_plannerd_destroy(imoabc_plannerd_t *d)
{
    if (d == NULL) {
        return;
    }
    imoabc_pd_plan_free(&d->plan);
    imoabc_lcm_hub_free(&d->hub);
    free(d);
}

int imoabc_plannerd_attach(imoabc_plannerd_t *d, lcm_t *lc)
{
    imoabc_lcm_hub_sub_t subs[5];

    if (d == NULL || lc == NULL) {
        return -1;
    }
    /* Maps are big: keep few queued; only the latest robot state matters.
     * Over tcpq no payload beyond the gate's size bound is stored. */
    subs[0].channel = d->o.ch_map;
    subs[0].queue_capacity = 2;
    subs[0].max_payload = imoabc_pd_intake_max_len(&d->in, IMOABC_PD_MSG_MAP);
    subs[1].channel = d->o.ch_request;
    subs[1].queue_capacity = 0;
    subs[1].max_payload = imoabc_pd_intake_max_len(&d->in, IMOABC_PD_MSG_REQUEST);
    subs[2].channel = d->o.ch_state;
    subs[2].queue_capacity = 1;
    subs[2].max_payload = imoabc_pd_intake_max_len(&d->in, IMOABC_PD_MSG_STATE);
    subs[3].channel = d->o.ch_params;
    subs[3].queue_capacity = 0;
    subs[3].max_payload = imoabc_pd_intake_max_len(&d->in, IMOABC_PD_MSG_PARAMS);
    subs[4].channel = d->o.ch_command;
    subs[4].queue_capacity = 0;
    subs[4].max_payload = imoabc_pd_intake_max_len(&d->in, IMOABC_PD_MSG_COMMAND);
    return imoabc_lcm_hub_attach(&d->hub, lc, subs, 5);
}

void imoabc_plannerd_detach(imoabc_plannerd_t *d)
{
    if (d != NULL) {
        imoabc_lcm_hub_detach(&d->hub);
    }
}

int imoabc_plannerd_stop_robot(imoabc_plannerd_t *d)
{
    int drove;

    if (d == NULL) {
        return 0;
    }
    drove = imoabc_pd_follow_driving(&d->follow);
    if (drove) {
        /* no time left to brake: the robot stops on its own limits */
        imoabc_pd_follow_halt(&d->follow, d->req.request_id);
        imoabc_pd_log(&d->log, 0, "shutting down: robot commanded to stop");
    }
    d->goal_active = 0;
    d->paused = 0;
    d->pend_valid = 0; /* nothing new starts while going */
    d->replan_due = 0;
    return drove;
}

void imoabc_plannerd_stats(const imoabc_plannerd_t *d, imoabc_plannerd_stats_t *s)
{
    if (d != NULL && s != NULL) {
        memset(s, 0, sizeof *s);
        s->handled = d->in.handled;
        s->rejected = d->in.rejected;
        s->plans = d->plans;
        s->replans = d->replans;
        s->superseded = d->superseded;
        s->commands = d->commands;
        s->wheel_msgs = d->follow.wheel_msgs;
        s->publish_errors = d->hub.publish_errors;
        s->state = d->state;
    }
}
