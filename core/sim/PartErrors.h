#pragma once

#include <cstdint>

namespace sc::core::sim {

/**
 * @brief The true errors of one part pair: where the hole really is relative to its nominal
 * place, and how its splines are turned. Known to the simulation and to reports (oracle),
 * never to a strategy.
 */
struct PartErrors
{
    std::uint64_t index = 0; ///< assembly number the errors were drawn for
    double dx = 0.0; ///< hole axis minus nominal, base frame, m
    double dy = 0.0;
    double phase = 0.0; ///< hole spline phase minus nominal, rad (the shaft must turn by +phase)
    double tiltX = 0.0; ///< shaft tilt relative to the hole axis (tip lean), rad
    double tiltY = 0.0;

    friend bool operator==(const PartErrors &, const PartErrors &) = default;
};

} // namespace sc::core::sim
