/*
 * colour.c - what the renderer computes without OpenGL: colours (hex,
 * mixing, the path ramp, the series palette) and axis ticks.
 */
#include <math.h>

#include "imoabc/render.h"
#include "render/canvas.h"

imoabc_rnd_rgba_t imoabc_rnd_hex(uint32_t rgb, uint8_t alpha)
{
    imoabc_rnd_rgba_t c;
    c.r = (uint8_t)((rgb >> 16) & 0xFFu);
    c.g = (uint8_t)((rgb >> 8) & 0xFFu);
    c.b = (uint8_t)(rgb & 0xFFu);
    c.a = alpha;
    return c;
}

static uint8_t lerp_u8(uint8_t a, uint8_t b, double t)
{
    double v = (double)a + ((double)b - (double)a) * t;
    if (v < 0.0) {
        v = 0.0;
    }
    if (v > 255.0) {
        v = 255.0;
    }
    return (uint8_t)lround(v);
}

imoabc_rnd_rgba_t imoabc_rnd_mix(imoabc_rnd_rgba_t a, imoabc_rnd_rgba_t b, double t)
{
    imoabc_rnd_rgba_t c;
    c.r = lerp_u8(a.r, b.r, t);
    c.g = lerp_u8(a.g, b.g, t);
    c.b = lerp_u8(a.b, b.b, t);
    c.a = lerp_u8(a.a, b.a, t);
    return c;
}

/* Viridis sampled at 0, 1/8, ..., 1 of its range (published reference
 * values), interpolated linearly between them; t in [0, 1] maps onto the
 * first 85 % so that the safest path stays visible on a light background. */
imoabc_rnd_rgba_t imoabc_rnd_ramp(double t)
{
    static const uint32_t stops[] = {0x440154u, 0x472D7Bu, 0x3B528Bu, 0x2C728Eu, 0x21918Cu,
                                     0x28AE80u, 0x5EC962u, 0xADDC30u, 0xFDE725u};
    const int32_t last = (int32_t)(sizeof stops / sizeof stops[0]) - 1;
    double u, f;
    int32_t i;
    if (!(t > 0.0)) {
        return imoabc_rnd_hex(IMOABC_RENDER_RGB_SHORTEST, 255);
    }
    if (t >= 1.0) {
        return imoabc_rnd_hex(IMOABC_RENDER_RGB_SAFEST, 255);
    }
    u = t * 0.85 * (double)last;
    i = (int32_t)floor(u);
    if (i >= last) {
        i = last - 1;
    }
    f = u - (double)i;
    return imoabc_rnd_mix(imoabc_rnd_hex(stops[i], 255), imoabc_rnd_hex(stops[i + 1], 255), f);
}

/* Okabe-Ito palette: distinguishable with the common colour-vision
 * deficiencies; black is left for outlines and the ideal/nadir marks. */
imoabc_rnd_rgba_t imoabc_rnd_series_colour(int32_t i)
{
    static const uint32_t pal[IMOABC_RENDER_MAX_SERIES] = {
        0x0072B2u, 0xD55E00u, 0x009E73u, 0xCC79A7u, 0xE69F00u, 0x56B4E9u, 0xF0E442u, 0x999999u};
    if (i < 0) {
        i = 0;
    }
    return imoabc_rnd_hex(pal[i % IMOABC_RENDER_MAX_SERIES], 255);
}

void imoabc_rnd_nice_range(double *lo, double *hi, int32_t target, double *step, int32_t *decimals)
{
    double span = *hi - *lo, raw, mag, f, st;
    int32_t dec;
    if (!(span > 0.0)) {
        /* A single value: open a window around it. */
        double pad = fabs(*lo) > 0.0 ? fabs(*lo) * 0.1 : 1.0;
        *lo -= pad;
        *hi += pad;
        span = *hi - *lo;
    }
    if (target < 2) {
        target = 2;
    }
    raw = span / (double)target;
    mag = pow(10.0, floor(log10(raw)));
    f = raw / mag;
    st = (f <= 1.0 ? 1.0 : f <= 2.0 ? 2.0 : f <= 5.0 ? 5.0 : 10.0) * mag;
    *lo = floor(*lo / st + 1e-9) * st;
    *hi = ceil(*hi / st - 1e-9) * st;
    dec = (int32_t)(-floor(log10(st) + 1e-9));
    *decimals = dec > 0 ? dec : 0;
    *step = st;
}

int32_t imoabc_rnd_ticks(double lo, double hi, double step, int32_t max, double *k0)
{
    double a, b, n;

    *k0 = 0.0;
    if (!(step > 0.0) || !isfinite(step) || !isfinite(lo) || !isfinite(hi)) {
        return 0;
    }
    a = ceil(lo / step - 1e-9);
    b = floor(hi / step + 1e-9);
    if (!isfinite(a) || !isfinite(b) || b < a) {
        return 0;
    }
    *k0 = a;
    n = b - a + 1.0;
    return n > (double)max ? max : (int32_t)n;
}
