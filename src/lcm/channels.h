/*
 * src/lcm/channels.h - the default names of the LCM channels, one place
 * for every program (docs/lcm.md has the table: type, sender, rate).
 *
 * A program names each of its channels with an option whose default is
 * one of these (apps/cli.h, IMOABC_CLI_CHANNEL), and --channel-prefix P
 * puts P before every default: R1_IMOABC_MAP. So that a prefix of the
 * longest length (IMOABC_CLI_MAX_CHANNEL_PREFIX, 32) still gives names
 * within LCM's 63 characters, a name here has at most
 * IMOABC_LCM_CHANNEL_BASE_MAX characters (tests/test_cli.c checks every
 * one of them). Add a new channel here and to IMOABC_LCM_CHANNELS.
 */
#ifndef IMOABC_LCM_CHANNELS_H
#define IMOABC_LCM_CHANNELS_H

#define IMOABC_LCM_CHANNEL_BASE_MAX 31

#define IMOABC_LCM_CH_MAP "IMOABC_MAP"                       /* occupancy_map_t */
#define IMOABC_LCM_CH_MAP_REQUEST "IMOABC_MAP_REQUEST"       /* any: asks for the map */
#define IMOABC_LCM_CH_PLAN_REQUEST "IMOABC_PLAN_REQUEST"     /* plan_request_t */
#define IMOABC_LCM_CH_ROBOT_STATE "IMOABC_ROBOT_STATE"       /* robot_state_t */
#define IMOABC_LCM_CH_PARETO_SET "IMOABC_PARETO_SET"         /* pareto_set_t */
#define IMOABC_LCM_CH_WHEEL_SPEEDS "IMOABC_WHEEL_SPEEDS"     /* wheel_speeds_t */
#define IMOABC_LCM_CH_PLANNER_STATUS "IMOABC_PLANNER_STATUS" /* planner_status_t */
#define IMOABC_LCM_CH_PLANNER_PARAMS "IMOABC_PLANNER_PARAMS" /* planner_params_t */
#define IMOABC_LCM_CH_COMMAND "IMOABC_COMMAND"               /* robot_command_t */

/* Every name above, for checks that must cover them all. */
#define IMOABC_LCM_CHANNELS                                                                        \
    IMOABC_LCM_CH_MAP, IMOABC_LCM_CH_MAP_REQUEST, IMOABC_LCM_CH_PLAN_REQUEST,                     \
        IMOABC_LCM_CH_ROBOT_STATE, IMOABC_LCM_CH_PARETO_SET, IMOABC_LCM_CH_WHEEL_SPEEDS,          \
        IMOABC_LCM_CH_PLANNER_STATUS, IMOABC_LCM_CH_PLANNER_PARAMS, IMOABC_LCM_CH_COMMAND

#endif
