// The world's one seeded random stream (PCG32): every random decision of the simulation comes from here.
#pragma once

#include <cstdint>

namespace deixis::game {

/// PCG32 (XSH-RR output, 64-bit LCG state; O'Neill 2014). Small, fast, and its whole state is two
/// words, so it goes into the state hash and a replay can check it. Call it once per statement:
/// C++ leaves the evaluation order of function arguments unspecified.
class Rng {
public:
    explicit Rng(std::uint64_t seed = 0x853c49e6748fea9bull, std::uint64_t stream = 0xda3e39cb94b95bdbull) {
        reseed(seed, stream);
    }

    void reseed(std::uint64_t seed, std::uint64_t stream = 0xda3e39cb94b95bdbull) {
        state_ = 0;
        inc_ = (stream << 1u) | 1u;
        next();
        state_ += seed;
        next();
    }

    /// Uniform 32-bit value.
    std::uint32_t next() {
        const std::uint64_t old = state_;
        state_ = old * 6364136223846793005ull + inc_;
        const auto xorshifted = static_cast<std::uint32_t>(((old >> 18u) ^ old) >> 27u);
        const auto rot = static_cast<std::uint32_t>(old >> 59u);
        return (xorshifted >> rot) | (xorshifted << ((32u - rot) & 31u));
    }

    /// Uniform integer in [0, bound) without modulo bias (Lemire's rejection on the low word). bound > 0.
    std::uint32_t below(std::uint32_t bound) {
        if (bound <= 1) return 0;
        const std::uint32_t threshold = (0u - bound) % bound;
        for (;;) {
            const std::uint32_t r = next();
            if (r >= threshold) return r % bound;
        }
    }

    /// Uniform float in [0, 1) from the top 24 bits (exact, no rounding surprises).
    float unit() { return static_cast<float>(next() >> 8) * (1.0f / 16777216.0f); }

    std::uint64_t state() const { return state_; }
    std::uint64_t increment() const { return inc_; }

private:
    std::uint64_t state_ = 0;
    std::uint64_t inc_ = 1;
};

}  // namespace deixis::game
