/*
 * src/lcm/plannerd_intake.h - the planner daemon's receive gate, and its log.
 *
 * Every payload on every channel the daemon serves goes through one gate
 * before anything else sees it, in this order:
 *   1. size: against the channel's bound (a map: --max-cells + 64 KiB; a
 *      request, a robot state or a command, fixed-size types: 4096 bytes); over tcpq
 *      the hub link applies the same bound before liblcm reads the payload
 *      and passes only its length here (data NULL);
 *   2. structure (wire.h): fingerprint, counts, strings, no trailing bytes;
 *   3. the generated decoder;
 *   4. semantics (convert.h): counts against dimensions and capacity, NaN
 *      and infinity, ranges.
 * A payload that passes comes out decoded and checked; one that fails
 * comes out as a verdict: a planner_status_t CODE_*, a one-line reason, and
 * whom the refusal is about. The gate publishes nothing: the engine answers
 * the refusal (counted, logged, a status: reject_about in plannerd.c).
 *
 * The log: one line per event on the daemon's FILE; rejections are limited
 * to IMOABC_PD_LOG_BURST lines a second, the rest counted and summed up in
 * one line when the second is over (at the next rejection or heartbeat).
 *
 * Internal to the daemon (src/lcm/plannerd*.c). Allocates nothing itself;
 * the generated decoder of a map allocates its arrays (_msg_release frees).
 */
#ifndef IMOABC_LCM_PLANNERD_INTAKE_H
#define IMOABC_LCM_PLANNERD_INTAKE_H

#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

#include "lcm/convert.h"
#include "lcm/plannerd.h"

#include "imoabc_occupancy_map_t.h"
#include "imoabc_plan_request_t.h"
#include "imoabc_planner_params_t.h"
#include "imoabc_robot_command_t.h"
#include "imoabc_robot_state_t.h"

/* Rejection log lines per second; the rest are counted and summarised. */
#define IMOABC_PD_LOG_BURST 10

/* Largest payload accepted on the request, state, parameters and command
 * channels: the types are fixed-size, so anything longer is malformed anyway. */
#define IMOABC_PD_SMALL_MSG_MAX 4096

/* What came through the gate. */
typedef enum {
    IMOABC_PD_MSG_NONE = 0, /* not a channel the daemon serves: ignored, not counted */
    IMOABC_PD_MSG_MAP,      /* u.map, decoded and checked */
    IMOABC_PD_MSG_REQUEST,  /* u.request, decoded and checked */
    IMOABC_PD_MSG_STATE,    /* u.state, decoded and checked */
    IMOABC_PD_MSG_PARAMS,   /* u.params, decoded and checked on its own */
    IMOABC_PD_MSG_COMMAND,  /* u.command, decoded and checked */
    IMOABC_PD_MSG_REFUSED   /* verdict and about say why and for whom */
} imoabc_pd_msg_kind_t;

/* Whom a refusal is about (the status's request_id). */
typedef enum {
    IMOABC_PD_ABOUT_ACTIVE = 0, /* a map or a state: the active or last request */
    IMOABC_PD_ABOUT_NOBODY,     /* bytes that are no readable request: id -1, so that no
                                   client takes the refusal for one of its own */
    IMOABC_PD_ABOUT_SENDER,     /* a readable request: its own id (u.request); it also gets
                                   its one, empty, Pareto set */
    IMOABC_PD_ABOUT_COMMAND     /* a readable command: the request and command ids it
                                   names (u.command) */
} imoabc_pd_about_t;

typedef struct {
    imoabc_pd_msg_kind_t kind;
    union {
        imoabc_occupancy_map_t map; /* its arrays are the decoder's: _msg_release */
        imoabc_plan_request_t request;
        imoabc_robot_state_t state;
        imoabc_planner_params_t params;
        imoabc_robot_command_t command;
    } u;
    imoabc_lcm_verdict_t verdict; /* REFUSED: code (CODE_*) and reason */
    imoabc_pd_about_t about;      /* REFUSED: whom it is about */
    imoabc_pd_msg_kind_t holds;   /* which member of u is decoded (NONE: none), for _release */
} imoabc_pd_msg_t;

typedef struct {
    /* ---- set at init (channel strings are the options') ---- */
    const char *ch_map, *ch_request, *ch_state, *ch_params, *ch_command;
    int64_t max_cells;      /* largest map accepted, cells */
    int32_t max_iterations; /* largest Imax a request may ask for */
    double max_wheel_accel; /* the robot's, rad/s^2: the gentlest stop a command may ask for */
    /* ---- counters (planner_status_t messages_handled, _rejected) ---- */
    int64_t handled;        /* payloads on a served channel */
    int64_t rejected;       /* refusals of any kind, the gate's and the engine's */
} imoabc_pd_intake_t;

typedef struct {
    FILE *f;            /* NULL: no log */
    int64_t window_us;  /* monotonic start of the rate limit's window */
    int32_t in_window;  /* rejection lines written in it */
    int64_t suppressed; /* rejection lines kept out of it */
} imoabc_pd_log_t;

void imoabc_pd_intake_init(imoabc_pd_intake_t *in, const imoabc_plannerd_options_t *o);

/* The gate: channel and payload (len bytes) in, msg out. Returns msg->kind.
 * Counts every payload on a served channel as handled (not as rejected:
 * the engine does that when it answers). Call imoabc_pd_msg_release
 * once the message has been used, whatever the kind. */
imoabc_pd_msg_kind_t imoabc_pd_intake_gate(imoabc_pd_intake_t *in, const char *channel,
                                           const void *data, size_t len, imoabc_pd_msg_t *msg);

/* The largest payload the gate takes on a channel of kind (MAP, REQUEST,
 * STATE or COMMAND), bytes: the size check of gate 1, which the hub link applies over
 * tcpq before liblcm reads the payload (hub.h). */
size_t imoabc_pd_intake_max_len(const imoabc_pd_intake_t *in, imoabc_pd_msg_kind_t kind);

/* Count one refusal: the gate's, once the engine has answered it, or one
 * of the engine's own (a request it cannot plan). */
void imoabc_pd_intake_refused(imoabc_pd_intake_t *in);

/* Free what the decoder allocated (nothing for a payload it never saw). */
void imoabc_pd_msg_release(imoabc_pd_msg_t *msg);

void imoabc_pd_log_init(imoabc_pd_log_t *log, FILE *f);

/* One line "imoabc-plannerd: ...". limited: a rejection, subject to the
 * rate limit. */
#if defined(__GNUC__)
__attribute__((format(printf, 3, 4)))
#endif
void imoabc_pd_log(imoabc_pd_log_t *log, int limited, const char *fmt, ...);

/* Close the rate limit's window once a second has passed since it opened
 * (now: monotonic us), saying how many rejections it kept out of the log. */
void imoabc_pd_log_window_close(imoabc_pd_log_t *log, int64_t now);

#endif /* IMOABC_LCM_PLANNERD_INTAKE_H */
