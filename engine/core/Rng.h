// The project's own random numbers: PCG32 (O'Neill, pcg-random.org, "XSH RR" output) with its own
// float and range helpers. The standard library's distributions differ between implementations;
// these give the same numbers on every platform and compiler for the same seed.
//
//   Rng rng(layerSeed);
//   float angle = rng.uniform(0.0f, 6.2831853f);
//   uint32_t pick = rng.below(10);
#pragma once
#include <cstdint>

namespace scree {

// splitmix64: turns any 64-bit value (a seed, a seed combined with an id) into a well-mixed one.
inline uint64_t splitmix64(uint64_t x) {
    x += 0x9E3779B97F4A7C15ull;
    x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
    x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
    return x ^ (x >> 31);
}

class Rng {
public:
    explicit Rng(uint64_t seed = 0x853C49E6748FEA9Bull, uint64_t stream = 0xDA3E39CB94B95BDBull) {
        mState = 0;
        mInc = (stream << 1u) | 1u;
        next();
        mState += splitmix64(seed);
        next();
    }

    uint32_t next() {
        uint64_t old = mState;
        mState = old * 6364136223846793005ull + mInc;
        uint32_t xorshifted = static_cast<uint32_t>(((old >> 18u) ^ old) >> 27u);
        uint32_t rot = static_cast<uint32_t>(old >> 59u);
        return (xorshifted >> rot) | (xorshifted << ((~rot + 1u) & 31u));
    }

    // Uniform in [0, 1), 24 bits of mantissa: exactly representable, identical everywhere.
    float uniform() { return static_cast<float>(next() >> 8) * (1.0f / 16777216.0f); }
    float uniform(float lo, float hi) { return lo + (hi - lo) * uniform(); }

    // Uniform integer in [0, bound) without modulo bias (Lemire's method, integer-only).
    uint32_t below(uint32_t bound) {
        if (bound == 0) return 0;
        uint64_t m = static_cast<uint64_t>(next()) * bound;
        uint32_t low = static_cast<uint32_t>(m);
        if (low < bound) {
            uint32_t threshold = (~bound + 1u) % bound;
            while (low < threshold) {
                m = static_cast<uint64_t>(next()) * bound;
                low = static_cast<uint32_t>(m);
            }
        }
        return static_cast<uint32_t>(m >> 32);
    }

private:
    uint64_t mState;
    uint64_t mInc;
};

}  // namespace scree
