/* plannerd_intake.c - the planner daemon's receive gate and log (plannerd_intake.h). */
#include "lcm/plannerd_intake.h"

#include <stdarg.h>
#include <string.h>

#include "lcm/clock.h"
#include "lcm/wire.h"

#include "imoabc_planner_status_t.h"

void imoabc_pd_intake_init(imoabc_pd_intake_t *in, const imoabc_plannerd_options_t *o)
{
    memset(in, 0, sizeof *in);
    in->ch_map = o->ch_map;
    in->ch_request = o->ch_request;
    in->ch_state = o->ch_state;
    in->ch_params = o->ch_params;
    in->ch_command = o->ch_command;
    in->max_cells = o->max_cells;
    in->max_iterations = o->max_iterations;
    in->max_wheel_accel = o->robot.max_wheel_accel_rad_s2;
}

/* ---------------------------------------------------------------- gate */

static imoabc_pd_msg_kind_t kind_of(const imoabc_pd_intake_t *in, const char *channel)
{
    if (strcmp(channel, in->ch_map) == 0) {
        return IMOABC_PD_MSG_MAP;
    }
    if (strcmp(channel, in->ch_request) == 0) {
        return IMOABC_PD_MSG_REQUEST;
    }
    if (strcmp(channel, in->ch_state) == 0) {
        return IMOABC_PD_MSG_STATE;
    }
    if (strcmp(channel, in->ch_params) == 0) {
        return IMOABC_PD_MSG_PARAMS;
    }
    if (strcmp(channel, in->ch_command) == 0) {
        return IMOABC_PD_MSG_COMMAND;
    }
    return IMOABC_PD_MSG_NONE;
}

static imoabc_pd_msg_kind_t refuse(imoabc_pd_msg_t *msg, int32_t code, imoabc_pd_about_t about)
{
    msg->kind = IMOABC_PD_MSG_REFUSED;
    msg->verdict.code = code;
    msg->about = about;
    return msg->kind;
}

size_t imoabc_pd_intake_max_len(const imoabc_pd_intake_t *in, imoabc_pd_msg_kind_t kind)
{
    /* A map: 1 byte per cell plus generous room for the header and layers. */
    return kind == IMOABC_PD_MSG_MAP ? (size_t)in->max_cells + 65536u : IMOABC_PD_SMALL_MSG_MAX;
}

/* Gate 1: the channel's size bound, before a byte is parsed. */
static int oversized(const imoabc_pd_intake_t *in, imoabc_pd_msg_kind_t kind, size_t len,
                     imoabc_lcm_verdict_t *v)
{
    if (len <= imoabc_pd_intake_max_len(in, kind)) {
        return 0;
    }
    if (kind == IMOABC_PD_MSG_MAP) {
        (void)imoabc_error_fail(&v->err, IMOABC_ERR_INVAL, NULL, 0,
                                "map payload of %zu bytes exceeds the capacity", len);
        return 1;
    }
    (void)imoabc_error_fail(&v->err, IMOABC_ERR_INVAL, NULL, 0, "%s",
                            kind == IMOABC_PD_MSG_REQUEST   ? "oversized plan request"
                            : kind == IMOABC_PD_MSG_PARAMS  ? "oversized parameters"
                            : kind == IMOABC_PD_MSG_COMMAND ? "oversized robot command"
                                                            : "oversized robot state");
    return 1;
}

/* Gates 2 and 3: structure, then the generated decoder (which the
 * structural check has made safe). 0 when both pass. */
static int decode(imoabc_pd_msg_kind_t kind, const void *data, size_t len, imoabc_pd_msg_t *msg)
{
    char *why = msg->verdict.err.reason;
    imoabc_wire_type_t type = kind == IMOABC_PD_MSG_MAP       ? IMOABC_WIRE_OCCUPANCY_MAP
                              : kind == IMOABC_PD_MSG_REQUEST ? IMOABC_WIRE_PLAN_REQUEST
                              : kind == IMOABC_PD_MSG_PARAMS  ? IMOABC_WIRE_PLANNER_PARAMS
                              : kind == IMOABC_PD_MSG_COMMAND ? IMOABC_WIRE_ROBOT_COMMAND
                                                              : IMOABC_WIRE_ROBOT_STATE;
    int n = -1;

    if (imoabc_wire_check(type, data, len, &msg->verdict.err) == IMOABC_OK) {
        switch (kind) {
        case IMOABC_PD_MSG_MAP:
            n = imoabc_occupancy_map_t_decode(data, 0, (int)len, &msg->u.map);
            break;
        case IMOABC_PD_MSG_REQUEST:
            n = imoabc_plan_request_t_decode(data, 0, (int)len, &msg->u.request);
            break;
        case IMOABC_PD_MSG_PARAMS:
            n = imoabc_planner_params_t_decode(data, 0, (int)len, &msg->u.params);
            break;
        case IMOABC_PD_MSG_COMMAND:
            n = imoabc_robot_command_t_decode(data, 0, (int)len, &msg->u.command);
            break;
        default: n = imoabc_robot_state_t_decode(data, 0, (int)len, &msg->u.state); break;
        }
    }
    if (n < 0) {
        if (why[0] == '\0') {
            (void)imoabc_error_fail(&msg->verdict.err, IMOABC_ERR_INVAL, NULL, 0, "%s",
                                    "the generated decoder refused it");
        }
        return -1;
    }
    msg->holds = kind;
    return 0;
}

/* Gate 4: the message's values (convert.h). */
static imoabc_status_t validate(const imoabc_pd_intake_t *in, imoabc_pd_msg_t *msg)
{
    switch (msg->holds) {
    case IMOABC_PD_MSG_MAP: return imoabc_lcm_map_check(&msg->u.map, in->max_cells, &msg->verdict);
    case IMOABC_PD_MSG_REQUEST:
        return imoabc_lcm_request_check(&msg->u.request, in->max_iterations, &msg->verdict);
    case IMOABC_PD_MSG_PARAMS: return imoabc_lcm_params_check(&msg->u.params, &msg->verdict);
    case IMOABC_PD_MSG_COMMAND:
        return imoabc_lcm_command_check(&msg->u.command, in->max_wheel_accel, &msg->verdict);
    default: return imoabc_lcm_state_check(&msg->u.state, &msg->verdict);
    }
}

imoabc_pd_msg_kind_t imoabc_pd_intake_gate(imoabc_pd_intake_t *in, const char *channel,
                                           const void *data, size_t len, imoabc_pd_msg_t *msg)
{
    imoabc_pd_msg_kind_t kind = kind_of(in, channel);
    /* Bytes that are no readable request or command name no request; a
     * readable one names its sender's; a map or a state is about the
     * request in force. */
    imoabc_pd_about_t unreadable =
        kind == IMOABC_PD_MSG_REQUEST || kind == IMOABC_PD_MSG_COMMAND ? IMOABC_PD_ABOUT_NOBODY
                                                                        : IMOABC_PD_ABOUT_ACTIVE;

    msg->kind = kind;
    msg->holds = IMOABC_PD_MSG_NONE;
    msg->verdict.code = 0;
    imoabc_error_reset(&msg->verdict.err, NULL);
    msg->about = IMOABC_PD_ABOUT_ACTIVE;
    if (kind == IMOABC_PD_MSG_NONE) {
        return kind;
    }
    in->handled++;
    if (oversized(in, kind, len, &msg->verdict)) {
        return refuse(msg, IMOABC_PLANNER_STATUS_T_CODE_SIZE, unreadable);
    }
    if (data == NULL && len > 0) { /* only its length came: nothing to decode */
        (void)imoabc_error_fail(&msg->verdict.err, IMOABC_ERR_INVAL, NULL, 0, "payload not read");
        return refuse(msg, IMOABC_PLANNER_STATUS_T_CODE_DECODE, unreadable);
    }
    if (decode(kind, data, len, msg) != 0) {
        return refuse(msg, IMOABC_PLANNER_STATUS_T_CODE_DECODE, unreadable);
    }
    if (validate(in, msg) != IMOABC_OK) {
        if (kind != IMOABC_PD_MSG_REQUEST && kind != IMOABC_PD_MSG_COMMAND) {
            imoabc_pd_msg_release(msg); /* a refused request or command stays readable */
        }
        return refuse(msg, msg->verdict.code,
                      kind == IMOABC_PD_MSG_REQUEST   ? IMOABC_PD_ABOUT_SENDER
                      : kind == IMOABC_PD_MSG_COMMAND ? IMOABC_PD_ABOUT_COMMAND
                                                      : unreadable);
    }
    return kind;
}

void imoabc_pd_intake_refused(imoabc_pd_intake_t *in)
{
    in->rejected++;
}

void imoabc_pd_msg_release(imoabc_pd_msg_t *msg)
{
    switch (msg->holds) {
    case IMOABC_PD_MSG_MAP: (void)imoabc_occupancy_map_t_decode_cleanup(&msg->u.map); break;
    case IMOABC_PD_MSG_REQUEST: (void)imoabc_plan_request_t_decode_cleanup(&msg->u.request); break;
    case IMOABC_PD_MSG_STATE: (void)imoabc_robot_state_t_decode_cleanup(&msg->u.state); break;
    case IMOABC_PD_MSG_PARAMS:
        (void)imoabc_planner_params_t_decode_cleanup(&msg->u.params);
        break;
    case IMOABC_PD_MSG_COMMAND:
        (void)imoabc_robot_command_t_decode_cleanup(&msg->u.command);
        break;
    default: break;
    }
    msg->holds = IMOABC_PD_MSG_NONE;
}

/* ----------------------------------------------------------------- log */

void imoabc_pd_log_init(imoabc_pd_log_t *log, FILE *f)
{
    memset(log, 0, sizeof *log);
    log->f = f;
}

/* Called at each rejection and at each heartbeat, so that the count of a
 * flood's tail comes within a second of its end, not with the next
 * rejection, however late. */
void imoabc_pd_log_window_close(imoabc_pd_log_t *log, int64_t now)
{
    if (now - log->window_us < 1000000) {
        return;
    }
    if (log->suppressed > 0 && log->f != NULL) {
        fprintf(log->f, "imoabc-plannerd: %lld more rejections not logged\n",
                (long long)log->suppressed);
        fflush(log->f);
    }
    log->window_us = now;
    log->in_window = 0;
    log->suppressed = 0;
}

void imoabc_pd_log(imoabc_pd_log_t *log, int limited, const char *fmt, ...)
{
    va_list ap;

    if (log->f == NULL) {
        return;
    }
    if (limited) {
        imoabc_pd_log_window_close(log, imoabc_lcm_mono_us());
        if (log->in_window >= IMOABC_PD_LOG_BURST) {
            log->suppressed++;
            return;
        }
        log->in_window++;
    }
    fputs("imoabc-plannerd: ", log->f);
    va_start(ap, fmt);
    vfprintf(log->f, fmt, ap);
    va_end(ap);
    fputc('\n', log->f);
    fflush(log->f);
}
