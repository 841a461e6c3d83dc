#pragma once

#include "core/learning/Move.h"
#include "core/learning/TuningProfile.h"

#include <optional>

namespace sc::core::assembly {

/**
 * @brief The spiral search of §5.6 ("the robot goes through a spiral search pattern for the
 * next starting point") as robot commands: a square spiral of lateral moves around the point
 * where the shaft landed, legs growing by one arc step every half turn, out to the profile's
 * maximum radius. Each leg step is one command of the arc step (a whole number of X/Y
 * increments), so the sensor is read at every probe point.
 */
class SpiralPath
{
public:
    explicit SpiralPath(const learning::TuningProfile &profile);

    /// @brief The next probe move; nullopt once the spiral has reached its maximum radius.
    std::optional<learning::Move> next();
    /// @brief Starts a new spiral around the shaft's current position (first leg +X, one arc step).
    void reset();
    /// @brief Probe moves handed out since the last reset().
    int probes() const { return m_probes; }

private:
    int m_stepIncrements = 1; ///< one probe move, in X/Y increments (the arc step)
    int m_maxLeg = 0; ///< legs grow to 2·radius/arc step + 1
    int m_leg = 1;
    int m_inLeg = 0;
    int m_direction = 0; ///< 0 +X, 1 +Y, 2 −X, 3 −Y
    int m_legsAtLength = 0;
    int m_probes = 0;
};

} // namespace sc::core::assembly
