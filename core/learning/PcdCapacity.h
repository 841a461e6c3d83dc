#pragma once

#include "calibration/Units.h"

namespace sc::core::learning {

/**
 * @brief The passive compliance device's load capacities (Table IV): beyond them its springs
 * dislocate (§4.3 item 7). The controller aborts before them, and a tuning profile may not set
 * a force threshold beyond them, or a guarded move would load the springs until they give way.
 */
struct PcdCapacity
{
    static constexpr double kLbfN = calibration::units::kNewtonPerLbf;
    static constexpr double kInM = calibration::units::kMetrePerInch;
    static constexpr double kCompressionN = 84.0 * kLbfN; ///< 84 lb
    static constexpr double kTensionN = 56.0 * kLbfN; ///< 56 lb
    static constexpr double kLateralN = 4.0 * kLbfN; ///< 4 lb
    static constexpr double kCockingNm = 18.0 * kLbfN * kInM; ///< 18 lb·in
};

} // namespace sc::core::learning
