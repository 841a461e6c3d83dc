#include "core/learning/Discretiser.h"

#include <cmath>

namespace sc::core::learning {

int Discretiser::level(double reading, const AxisEdges &edges)
{
    if (std::isnan(reading))
        return kMaxLevel;
    const bool negative = reading < 0.0;
    const double magnitude = std::fabs(reading);
    const auto &e = negative ? edges.negative : edges.positive;
    int l = 0;
    while (l < kMaxLevel && magnitude >= e[static_cast<std::size_t>(l)])
        ++l;
    return negative ? -l : l;
}

State Discretiser::discretise(const calibration::Wrench &wrench, TaskPhase phase) const
{
    State s;
    s.phase = phase;
    for (std::size_t i = 0; i < kAxes; ++i)
        s.levels[i] = static_cast<std::int8_t>(level(wrench[i], m_edges[i]));
    return s;
}

} // namespace sc::core::learning
