#pragma once

#include <cstdint>

namespace sc::core::learning {

/**
 * @brief A small seeded generator (SplitMix64) with its own uniform and Gaussian draws, so that
 * a seed gives the same moves on every compiler and standard library (std::normal_distribution
 * is implementation-defined).
 */
class SeededRandom
{
public:
    explicit SeededRandom(std::uint64_t seed = 1)
        : m_state(seed)
    { }

    /// The next 64 random bits (SplitMix64).
    std::uint64_t next()
    {
        std::uint64_t z = (m_state += 0x9E3779B97F4A7C15ull);
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
        return z ^ (z >> 31);
    }
    /// Uniform in [0, 1).
    double uniform01() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
    /// Uniform in [−halfWidth, +halfWidth).
    double uniform(double halfWidth) { return (2.0 * uniform01() - 1.0) * halfWidth; }
    /// Normal with mean 0 and standard deviation @p sigma (Box–Muller).
    double gaussian(double sigma);

private:
    std::uint64_t m_state;
};

} // namespace sc::core::learning
