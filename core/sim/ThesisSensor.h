#pragma once

#include "calibration/Expected.h"
#include "calibration/SensorChain.h"

namespace sc::core::sim {

/**
 * @brief The default sensor of the simulated cell: the thesis' version-2 wrist sensor.
 *
 * Geometry from Table IA (R = 38 mm, H = 34.6 mm, d = 9 mm, L = 40 mm, 60°) through the
 * calibration library's rod arrangement (App. A) and its generic coupling matrix; element fits
 * from the calibration points of Tables VII, IX and XI (App. E, loads in kgf) through the
 * calibration library's least-squares fitter — the same fits a technician gets from those tables.
 * The element noise is Table IIA's absolute uncertainty per element, 0.12 N.
 */
class ThesisSensor
{
public:
    /// Table IIA: absolute uncertainty of one element, N.
    static constexpr double kElementUncertaintyN = 0.12;

    /// @brief The version-2 chain (fits, M, ADC).
    static calibration::Expected<calibration::SensorChain> chain(calibration::SensorChain::Adc adc
                                                                 = calibration::AdcSpan {});
};

} // namespace sc::core::sim
