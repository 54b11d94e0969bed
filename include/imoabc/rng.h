/*
 * imoabc/rng.h - the library's own seeded PRNG (PCG32, O'Neill 2014).
 *
 * Deterministic for a given seed on every platform; never rand(). The state
 * is a plain value the caller owns.
 */
#ifndef IMOABC_RNG_H
#define IMOABC_RNG_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef struct {
    uint64_t state;
    uint64_t inc;
} imoabc_rng_t;

/* Seed a generator. Any seed value, 0 included, is valid. */
void imoabc_rng_seed(imoabc_rng_t *rng, uint64_t seed, uint64_t stream);

/* Next 32 uniformly distributed bits. */
uint32_t imoabc_rng_u32(imoabc_rng_t *rng);

/* Uniform double in [0, 1), 53 bits. */
double imoabc_rng_uniform(imoabc_rng_t *rng);

/* Uniform integer in [0, n) without modulo bias; returns 0 when n <= 1. */
uint32_t imoabc_rng_below(imoabc_rng_t *rng, uint32_t n);

#ifdef __cplusplus
}
#endif

#endif /* IMOABC_RNG_H */
