#pragma once

#include <cstdint>

namespace sc::core::sim {

/**
 * @brief Deterministic random numbers for the simulated cell (xoshiro256** seeded by SplitMix64).
 *
 * The standard library's distributions are implementation-defined, so a seed would not give the
 * same parts on another compiler; every draw here is specified bit for bit.
 */
class SimRandom
{
public:
    explicit SimRandom(std::uint64_t seed = 0) { reseed(seed); }

    /// @brief Restart the stream from @p seed.
    void reseed(std::uint64_t seed);
    /// @brief A stream derived from (@p seed, @p index) — e.g. one per assembly, independent of how
    /// many numbers other streams consumed.
    static SimRandom derived(std::uint64_t seed, std::uint64_t index);

    /// @brief 64 random bits.
    std::uint64_t next();
    /// @brief Uniform integer in [0, n) (n > 0), without modulo bias — Turbo C's random(n).
    std::uint32_t uniformInt(std::uint32_t n);
    /// @brief Uniform double in [0, 1).
    double uniform01();
    /// @brief Uniform double in [lo, hi).
    double uniform(double lo, double hi) { return lo + (hi - lo) * uniform01(); }
    /// @brief Standard normal (Box–Muller, both values used).
    double gaussian();
    /// @brief Standard normal by Marsaglia's polar method: no trigonometry, for the sensor noise
    /// drawn at every reading (a separate stream from gaussian(), which the part errors use).
    double polarGaussian();

private:
    std::uint64_t m_s[4] {};
    double m_spare = 0.0;
    bool m_hasSpare = false;
};

} // namespace sc::core::sim
