#pragma once

#include "calibration/Expected.h"
#include "core/live/WrenchBuffer.h"

namespace sc::core::live {

/**
 * @brief Fills a WrenchBuffer with a real stream from the simulated cell: the shaft is lowered
 * in Z increments onto a hole that is off its nominal place, lands on the chamfer and the face,
 * and is pressed down — so the six plots show contact forces the way the cell produces them.
 *
 * The chain is the app's own: SimulatedCell → SimulatedSensorLink (int16 counts with element
 * noise) → calibration::SensorChain of the version-2 sensor (core/sim/ThesisSensor) → minus a
 * tare averaged in free space. One sample per simulated millisecond, the robot's move time
 * (about 1 s, §7.3.10) filled with samples at each pose, so the time axis is continuous.
 * For the live panel's screenshot and for tests and benchmarks that need realistic data.
 */
class SimulatedApproachFeed
{
public:
    struct Options
    {
        double startHeightM = 0.003; ///< tip above the hole's top face
        double stepM = 0.0004; ///< Z increment, 0.4 mm (§7.3.1)
        int steps = 12; ///< down to 1.8 mm below the face: landing, then pressing
        double holeOffsetXM = 0.0012; ///< true hole minus nominal: the shaft lands off-centre
        double holeOffsetYM = -0.0006;
        int samplesPerPose = 0; ///< 0: one move time of samples (continuous time axis)
        bool noise = true;
    };

    /// @brief Runs the approach and pushes every sample into @p buffer; the number pushed.
    static calibration::Expected<int> fill(WrenchBuffer &buffer, const Options &options);
    static calibration::Expected<int> fill(WrenchBuffer &buffer) { return fill(buffer, Options {}); }
};

} // namespace sc::core::live
