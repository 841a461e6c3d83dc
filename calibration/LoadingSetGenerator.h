#pragma once

#include "calibration/CalibrationDocument.h"
#include "calibration/Expected.h"
#include "calibration/LoadingSet.h"

#include <cstdint>

namespace sc::calibration {

/**
 * @brief Builds a synthetic assembled-sensor loading set from a calibration: for each load of
 * a fixed design (each force axis ± at several levels through the origin, the same forces at
 * points offset by the lever arm so that the moment axes are loaded, and a tangential force on
 * twice the arm for Mz; each direction scaled so that no element exceeds 90 % of its limit),
 * the element forces f = M⁻¹ W, the voltages
 * V = s·f + b of the element fits, plus Gaussian noise of the stated standard deviation
 * (Box–Muller on std::mt19937_64, so a seed gives the same file on every platform).
 *
 * This is how calibration/data/sensor_v2_loading_set.csv was made (see the data README); it is
 * not a measurement.
 */
class LoadingSetGenerator
{
public:
    struct Options
    {
        double forceFraction = 0.5; ///< largest force as a fraction of the smallest force-axis range
        double leverM = 0.05; ///< lever arm of the offset loads, m
        double noiseV = 0.0005; ///< σ of the voltage noise, V
        std::uint64_t seed = 1;
        int levels = 3; ///< load levels per direction
    };

    static Expected<LoadingSet> generate(const CalibrationDocument &calibration, const Options &options);
};

} // namespace sc::calibration
