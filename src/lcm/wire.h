/*
 * src/lcm/wire.h - structural checks of raw LCM payloads before decoding.
 *
 * Why: the decoders lcm-gen writes trust the counts inside a message. A
 * negative or oversized count makes them call malloc with a wrapped size or
 * memcpy past the buffer, and a failed decode leaks what it had allocated.
 * So every payload the daemon receives is first walked here, without
 * allocating: fingerprint, every count >= 0 and covered by the bytes that
 * follow, every string NUL-terminated, no trailing bytes, a map not empty
 * (its decoder would memcpy into NULL). A payload that
 * passes decodes safely, and its decode allocates at most about its own size.
 */
#ifndef IMOABC_LCM_WIRE_H
#define IMOABC_LCM_WIRE_H

#include <stddef.h>
#include <stdint.h>

#include "imoabc/error.h"
#include "imoabc/status.h"

/* Which message type a payload should hold. */
typedef enum {
    IMOABC_WIRE_OCCUPANCY_MAP = 0,
    IMOABC_WIRE_PLAN_REQUEST = 1,
    IMOABC_WIRE_PARETO_SET = 2,
    IMOABC_WIRE_WHEEL_SPEEDS = 3,
    IMOABC_WIRE_ROBOT_STATE = 4,
    IMOABC_WIRE_PLANNER_STATUS = 5,
    IMOABC_WIRE_PLANNER_PARAMS = 6,
    IMOABC_WIRE_ROBOT_COMMAND = 7,
    IMOABC_WIRE_COUNT = 8
} imoabc_wire_type_t;

/* Check that data (len bytes) is a well-formed encoding of type. err (may
 * be NULL) is reset first, about no file, so on success its reason is "";
 * on PARSE its reason says what is wrong in one line ("imoabc.plan_request_t:
 * wrong fingerprint (64 bytes)"); a payload is no file, so file stays ""
 * and line 0. Errors: INVAL (NULL data with len > 0, unknown type: reason
 * left ""), PARSE (wrong fingerprint, truncated, negative count, a map
 * without cells, bad string, trailing bytes). */
imoabc_status_t imoabc_wire_check(imoabc_wire_type_t type, const void *data, size_t len,
                                  imoabc_error_t *err);

/* Name of the LCM type, e.g. "imoabc.occupancy_map_t". Never NULL. */
const char *imoabc_wire_type_name(imoabc_wire_type_t type);

#endif /* IMOABC_LCM_WIRE_H */
