/*
 * Portable counter-based generator. Every random number of the library is a pure function
 * of (seed, stream, counter), which is what makes Monte Carlo results independent of the
 * thread count and lets any sample be re-run alone:
 *
 *   key  = mix64(seed + 0x9E3779B97F4A7C15 * (stream + 1))
 *   bits = mix64(key ^ mix64(counter + 0xD1B54A32D192ED03))
 *   u    = (bits >> 11) * 2^-53
 *
 * mix64 is SplitMix64's finaliser (Steele, Lea, Flood 2014). Integer arithmetic modulo
 * 2^64 only, so the uniforms are the same on every platform.
 */
#include <math.h>
#include "random.h"
#include "chute/wind.h"

uint64_t chute_i_mix64(uint64_t z)
{
    z = (z ^ (z >> 30)) * UINT64_C(0xBF58476D1CE4E5B9);
    z = (z ^ (z >> 27)) * UINT64_C(0x94D049BB133111EB);
    return z ^ (z >> 31);
}

uint64_t chute_i_random_key(uint64_t seed, uint64_t stream)
{
    return chute_i_mix64(seed + UINT64_C(0x9E3779B97F4A7C15) * (stream + 1));
}

uint64_t chute_i_random_bits_keyed(uint64_t key, uint64_t counter)
{
    return chute_i_mix64(key ^ chute_i_mix64(counter + UINT64_C(0xD1B54A32D192ED03)));
}

uint64_t chute_i_random_bits(uint64_t seed, uint64_t stream, uint64_t counter)
{
    return chute_i_random_bits_keyed(chute_i_random_key(seed, stream), counter);
}

double chute_i_uniform(uint64_t seed, uint64_t stream, uint64_t counter)
{
    return (double)(chute_i_random_bits(seed, stream, counter) >> 11) * 0x1.0p-53;
}

double chute_i_normal(uint64_t seed, uint64_t stream, uint64_t counter)
{
    /* 1 - u is in (0, 1], so the logarithm is finite. */
    double u1 = 1.0 - chute_i_uniform(seed, stream, 2 * counter);
    double u2 = chute_i_uniform(seed, stream, 2 * counter + 1);
    return sqrt(-2.0 * log(u1)) * cos(6.283185307179586 * u2);
}

double chute_random_uniform(uint64_t seed, uint64_t stream, uint64_t counter)
{
    return chute_i_uniform(seed, stream, counter);
}
