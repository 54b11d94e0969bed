/*
 * src/lcm/clock.h - the two clocks of the LCM glue, in microseconds: the
 * monotonic one for periods, deadlines and ages, the wall clock for the
 * utime of outgoing messages (LCM's convention, on the sender's clock).
 */
#ifndef IMOABC_LCM_CLOCK_H
#define IMOABC_LCM_CLOCK_H

#include <stdint.h>
#include <time.h>

static inline int64_t imoabc_lcm_mono_us(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (int64_t)ts.tv_sec * 1000000 + (int64_t)(ts.tv_nsec / 1000);
}

static inline int64_t imoabc_lcm_wall_us(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_REALTIME, &ts);
    return (int64_t)ts.tv_sec * 1000000 + (int64_t)(ts.tv_nsec / 1000);
}

#endif /* IMOABC_LCM_CLOCK_H */
