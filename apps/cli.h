/*
 * apps/cli.h - what every program needs to read its command line and tell
 * time: strict number parsing and the two clocks. Header-only (static
 * inline), so each program takes what it uses and links nothing more.
 *
 * Parsers return 0 and write *out when the whole string is a number within
 * [lo, hi] (finite for doubles), -1 otherwise, leaving *out untouched.
 * Decimal only: strtod would also take hexadecimal (0x14), which map files
 * refuse, so the command line refuses it too (imoabc_cli_strtod).
 */
#ifndef IMOABC_APPS_CLI_H
#define IMOABC_APPS_CLI_H

#include <errno.h>
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <time.h>

/* strtod for decimal numbers only, end as strtod's: strtod also reads
 * hexadecimal (0x14), which map files refuse. */
static inline double imoabc_cli_strtod(const char *s, char **end)
{
    const char *p = s;

    while (*p == ' ' || *p == '\t') {
        p++;
    }
    if (*p == '+' || *p == '-') {
        p++;
    }
    if (p[0] == '0' && (p[1] == 'x' || p[1] == 'X')) {
        *end = (char *)(uintptr_t)s; /* no number read */
        return 0.0;
    }
    return strtod(s, end);
}

static inline int imoabc_cli_long(const char *s, long long lo, long long hi, long long *out)
{
    char *end = NULL;
    long long v;

    errno = 0;
    v = strtoll(s, &end, 10);
    if (errno != 0 || end == s || *end != '\0' || v < lo || v > hi) {
        return -1;
    }
    *out = v;
    return 0;
}

static inline int imoabc_cli_double(const char *s, double lo, double hi, double *out)
{
    char *end = NULL;
    double v;

    errno = 0;
    v = imoabc_cli_strtod(s, &end);
    if (errno != 0 || end == s || *end != '\0' || !isfinite(v) || !(v >= lo && v <= hi)) {
        return -1;
    }
    *out = v;
    return 0;
}

/* "X,Y": two finite numbers separated by one comma. */
static inline int imoabc_cli_pair(const char *s, double *x, double *y)
{
    char *end = NULL;
    double a, b;

    errno = 0;
    a = imoabc_cli_strtod(s, &end);
    if (errno != 0 || end == s || *end != ',' || !isfinite(a)) {
        return -1;
    }
    s = end + 1;
    b = imoabc_cli_strtod(s, &end);
    if (errno != 0 || end == s || *end != '\0' || !isfinite(b)) {
        return -1;
    }
    *x = a;
    *y = b;
    return 0;
}

/* Seconds on the monotonic clock: for timeouts and rates. */
static inline double imoabc_cli_mono_s(void)
{
    struct timespec ts;

    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* Wall-clock microseconds since the epoch: LCM's utime. */
static inline int64_t imoabc_cli_utime_now(void)
{
    struct timespec ts;

    clock_gettime(CLOCK_REALTIME, &ts);
    return (int64_t)ts.tv_sec * 1000000 + (int64_t)(ts.tv_nsec / 1000);
}

#endif
