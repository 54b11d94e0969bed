/*
 * src/lcm/plannerd_engine.h - the planner daemon's state, shared by the
 * engine (plannerd.c: the top loop, messages, ticks, statuses) and its
 * lifecycle (plannerd_life.c: create, attach, stop, counters). Internal to
 * the daemon; everyone else sees the opaque imoabc_plannerd_t of
 * plannerd.h.
 */
#ifndef IMOABC_LCM_PLANNERD_ENGINE_H
#define IMOABC_LCM_PLANNERD_ENGINE_H

#include <stdint.h>

#include "lcm/hub.h"
#include "lcm/plannerd.h"
#include "lcm/plannerd_follow.h"
#include "lcm/plannerd_intake.h"
#include "lcm/plannerd_plan.h"

#include "imoabc_plan_request_t.h"
#include "imoabc_robot_command_t.h"

/* Commands remembered against repeats (a sender resending until it hears
 * the acknowledgement, the repeat crossing a newer command). */
#define IMOABC_PD_CMD_MEMORY 8

/* An encoded planner_status_t: its strings are bounded by chan and reason. */
#define IMOABC_PD_STATUS_ENC_MAX 1024

struct imoabc_plannerd {
    imoabc_plannerd_options_t o;
    imoabc_lcm_hub_t hub;
    imoabc_pd_intake_t in;
    imoabc_pd_log_t log;
    imoabc_pd_plan_t plan;
    imoabc_pd_follow_t follow;

    /* Requests. */
    imoabc_plan_request_t pend;  /* latest valid request not yet planned */
    int pend_valid;
    int64_t pend_recv_us;
    imoabc_planner_params_t pend_params; /* parameters received while planning */
    int pend_params_valid;
    imoabc_plan_request_t req;   /* active goal */
    int goal_active;
    int paused;                  /* a STOP holds the goal d->req (not active); RESUME
                                    makes it active again */
    int estop;                   /* an emergency stop is in force: nothing is driven,
                                    no request planned, until RELEASE */
    int64_t estop_command_id;    /* the ESTOP that put it in force */
    /* The last IMOABC_PD_CMD_MEMORY commands carried out, oldest overwritten:
     * a repeat of one (its id and command) is acknowledged again, about the
     * same request, and not carried out again. */
    struct {
        int64_t id, about;
        int8_t command; /* 0: an empty slot */
    } done_cmd[IMOABC_PD_CMD_MEMORY];
    int32_t done_next;
    int64_t commands;            /* commands carried out */
    int replan_due;              /* a new map, or the robot off its path, while the
                                    goal was active */
    const char *replan_why;      /* the REPLAN event's text (a static string) */
    const char *replan_about;    /* and the channel it is about */

    int8_t state;                /* planner_status_t STATE_* */
    int64_t plans, replans;      /* planning runs completed, of which replans */
    int64_t superseded;          /* requests a newer one replaced before they were planned */
    int64_t next_status_us;

    /* The outgoing status. */
    char reason[256];
    char chan[64];
    unsigned char enc[IMOABC_PD_STATUS_ENC_MAX];
};

/* A payload the hub link refused unread for its size (hub.h): counted,
 * logged and answered as the gate answers one it has read (CODE_SIZE). */
void imoabc_pd_engine_oversized(imoabc_plannerd_t *d, const char *channel, size_t len);

#endif /* IMOABC_LCM_PLANNERD_ENGINE_H */
