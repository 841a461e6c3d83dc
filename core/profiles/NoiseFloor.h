#pragma once

#include "calibration/CouplingMatrix.h"
#include "calibration/Expected.h"
#include "core/learning/State.h"

#include <array>

namespace sc::core::profiles {

/**
 * @brief The sensor's noise standard deviation per axis (N for Fx–Fz, N·m for Mx–Mz).
 *
 * Our choice: derived from the calibration chain, not measured from readings. Each element
 * force carries independent noise of σ_e (Table IIA's absolute uncertainty, 0.12 N, the noise
 * the simulated cell adds); the wrench is M·f (Eq. 4.1), so axis i has
 * σ_i = σ_e · sqrt(Σ_j M_ij²). Measuring σ from "quiet" recorded states would need states
 * known to be free of contact, and a recorded quiet state is already discretised with the
 * edges we are trying to choose; the chain gives the floor before any assembly is recorded.
 */
class NoiseFloor
{
public:
    using Sigma = std::array<double, learning::kAxes>;

    /// @brief σ per axis for coupling matrix @p coupling and element noise @p elementSigmaN (N).
    static Sigma fromCoupling(const calibration::Matrix6 &coupling, double elementSigmaN);
    /// @brief σ per axis of the thesis' version-2 sensor (sim::ThesisSensor) with 0.12 N per element.
    static calibration::Expected<Sigma> thesisSensor();
};

} // namespace sc::core::profiles
