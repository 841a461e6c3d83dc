#include "core/learning/LevelWeights.h"

#include <cmath>
#include <cstdlib>

namespace sc::core::learning {

LevelWeights::LevelWeights(const std::array<double, kMaxLevel + 1> &weights)
    : m_weights(weights)
{
    for (std::size_t l = 0; l < m_share.size(); ++l)
        m_share[l] = m_weights[l] * static_cast<double>(l * l);
}

int LevelWeights::clampLevel(int level)
{
    const int m = std::abs(level);
    return m > kMaxLevel ? kMaxLevel : m;
}

double LevelWeights::weight(int level) const
{
    return m_weights[static_cast<std::size_t>(clampLevel(level))];
}

double LevelWeights::evaluate(const State &state) const
{
    double sum = 0.0;
    for (int i = 0; i < kAxes; ++i)
        sum += weightedComponent(state.level(i));
    return std::sqrt(sum);
}

} // namespace sc::core::learning
