/* Counter-based random numbers (internal). */
#ifndef CHUTE_RANDOM_H
#define CHUTE_RANDOM_H
#include <stdint.h>
/* SplitMix64 finaliser: a bijective 64-bit mixer. */
uint64_t chute_i_mix64(uint64_t z);
/* 64 random bits that depend only on (seed, stream, counter). */
uint64_t chute_i_random_bits(uint64_t seed, uint64_t stream, uint64_t counter);
/* The same bits in two parts, for a loop over counters of one (seed, stream): key once, then
 * chute_i_random_bits_keyed(key, counter) == chute_i_random_bits(seed, stream, counter). */
uint64_t chute_i_random_key(uint64_t seed, uint64_t stream);
uint64_t chute_i_random_bits_keyed(uint64_t key, uint64_t counter);
/* Uniform double in [0, 1) with 53 random bits. */
double chute_i_uniform(uint64_t seed, uint64_t stream, uint64_t counter);
/* Standard normal from two uniforms at counters (2c, 2c+1) of a sub-stream (Box-Muller). */
double chute_i_normal(uint64_t seed, uint64_t stream, uint64_t counter);
#endif
