#include "core/sim/SimRandom.h"

#include <cmath>

namespace sc::core::sim {

namespace {

std::uint64_t splitMix(std::uint64_t &x)
{
    std::uint64_t z = (x += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
}

std::uint64_t rotl(std::uint64_t x, int k)
{
    return (x << k) | (x >> (64 - k));
}

} // namespace

void SimRandom::reseed(std::uint64_t seed)
{
    std::uint64_t x = seed;
    for (auto &s : m_s)
        s = splitMix(x);
    m_hasSpare = false;
}

SimRandom SimRandom::derived(std::uint64_t seed, std::uint64_t index)
{
    std::uint64_t x = seed ^ (0xD1B54A32D192ED03ULL * (index + 1));
    return SimRandom(splitMix(x));
}

std::uint64_t SimRandom::next()
{
    const std::uint64_t result = rotl(m_s[1] * 5, 7) * 9;
    const std::uint64_t t = m_s[1] << 17;
    m_s[2] ^= m_s[0];
    m_s[3] ^= m_s[1];
    m_s[1] ^= m_s[2];
    m_s[0] ^= m_s[3];
    m_s[2] ^= t;
    m_s[3] = rotl(m_s[3], 45);
    return result;
}

std::uint32_t SimRandom::uniformInt(std::uint32_t n)
{
    if (n <= 1)
        return 0;
    // Rejection sampling on 32-bit draws: exact uniformity.
    const std::uint32_t limit = static_cast<std::uint32_t>((0x100000000ULL / n) * n - 1);
    for (;;) {
        const auto r = static_cast<std::uint32_t>(next() >> 32);
        if (r <= limit)
            return r % n;
    }
}

double SimRandom::uniform01()
{
    return static_cast<double>(next() >> 11) * (1.0 / 9007199254740992.0);
}

double SimRandom::polarGaussian()
{
    if (m_hasSpare) {
        m_hasSpare = false;
        return m_spare;
    }
    double u = 0.0, v = 0.0, s = 0.0;
    do {
        u = 2.0 * uniform01() - 1.0;
        v = 2.0 * uniform01() - 1.0;
        s = u * u + v * v;
    } while (s >= 1.0 || s == 0.0);
    const double f = std::sqrt(-2.0 * std::log(s) / s);
    m_spare = v * f;
    m_hasSpare = true;
    return u * f;
}

double SimRandom::gaussian()
{
    if (m_hasSpare) {
        m_hasSpare = false;
        return m_spare;
    }
    double u1 = uniform01();
    while (u1 <= 0.0)
        u1 = uniform01();
    const double u2 = uniform01();
    const double r = std::sqrt(-2.0 * std::log(u1));
    const double a = 6.283185307179586 * u2;
    m_spare = r * std::sin(a);
    m_hasSpare = true;
    return r * std::cos(a);
}

} // namespace sc::core::sim
