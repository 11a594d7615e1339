/*
 * optimize_rng.h - the optimiser's own pseudo-random numbers (targets/linux).
 *
 * What it is
 *   xoshiro256** 1.0 (D. Blackman and S. Vigna, "Scrambled linear
 *   pseudorandom number generators", ACM TOMS 47(4) 36, 2021), seeded
 *   through splitmix64 (Steele, Lea and Flood, "Fast splittable
 *   pseudorandom number generators", OOPSLA 2014) from one 64-bit seed.
 *   Standard normal deviates by Marsaglia's polar method (Marsaglia and
 *   Bray, SIAM Review 6(3), 1964).
 *
 *   The sequence depends only on the seed (no clock, no global state, no
 *   libc rand()), so an optimisation run is reproducible bit for bit on the
 *   same binary. The normal deviates use libm's log and sqrt: reproducible
 *   on one machine and libm, not guaranteed across libms.
 *
 * Memory and time
 *   A ps_rng is 48 bytes (x86-64), caller-owned; each call is O(1) (the polar method
 *   rejects 21.5 % of the pairs). Not thread-safe per instance: use one
 *   generator per thread, or draw everything in one thread (the optimiser
 *   draws every candidate in the main thread, so thread count never changes
 *   the sequence).
 */
#ifndef PS_OPTIMIZE_RNG_H
#define PS_OPTIMIZE_RNG_H

#include <stdint.h>

typedef struct {
    uint64_t s[4];
    int have_spare;  /* the polar method makes deviates in pairs */
    double spare;
} ps_rng;

/* Seeds the generator (any seed, 0 included). */
void ps_rng_seed(ps_rng *r, uint64_t seed);

/* Next 64 random bits. */
uint64_t ps_rng_next(ps_rng *r);

/* Uniform in [0, 1): the top 53 bits scaled by 2^-53. */
double ps_rng_uniform(ps_rng *r);

/* Standard normal deviate N(0, 1). */
double ps_rng_normal(ps_rng *r);

#endif /* PS_OPTIMIZE_RNG_H */
