#pragma once

#include "calibration/CouplingMatrix.h"
#include "calibration/ElementFit.h"
#include "calibration/Expected.h"
#include "calibration/Wrench.h"

#include <array>
#include <cstdint>

namespace sc::calibration {

/// @brief The DAQ's bipolar converter (App. F4): counts = round(V / fullScaleV · 2^15), clamped to int16.
struct AdcSpan
{
    double fullScaleV = 2.5;
};

/**
 * @brief The run-time sensor chain and its exact inverse (thesis Ch. 4, App. A, B, E, F4):
 * 16-bit bipolar ADC counts ↔ element volts ↔ element forces (one linear fit per element) ↔
 * wrench at the sensor origin in the sensor frame (coupling matrix M, wrench = M·f).
 *
 * The forward direction is what the app does with every sample of the DAQ card; the inverse is
 * what the simulated cell does to produce counts the forward direction reads exactly as it
 * reads the real card's. Tare is not the chain's business (the app subtracts a bias wrench).
 *
 * ADC: App. F4 gives a 16-bit bipolar converter but not its span. The default ±2.5 V is the
 * span that Table IIA's element limit implies: 247 N "limited by circuit" × ≈0.0094 V/N (the
 * version-2 fits of Tables VII, IX, XI) ≈ 2.3 V. Editable.
 */
class SensorChain
{
public:
    static constexpr int kElements = 6;
    using Counts = std::array<std::int16_t, kElements>;
    using ElementValues = std::array<double, kElements>;

    using Adc = AdcSpan;

    /// @brief A chain from the six element fits (in element order 1..6) and M. Refuses a zero or
    /// non-finite slope, a non-finite intercept, a singular or non-finite M and a bad ADC span,
    /// naming the field.
    static Expected<SensorChain> create(const std::array<ElementFit, kElements> &fits,
                                        const Matrix6 &coupling, Adc adc = AdcSpan {});

    // Forward (app) direction.
    /// @brief Volts of one ADC count value.
    double voltsFromCount(std::int16_t count) const;
    /// @brief Element forces (N) from six voltages, through the fits.
    ElementValues elementForcesFromVolts(const ElementValues &volts) const;
    /// @brief Wrench (N, N·m, sensor frame) from element forces.
    Wrench wrenchFromElementForces(const ElementValues &forcesN) const;
    /// @brief The whole forward chain: counts → wrench.
    Wrench wrenchFromCounts(const Counts &counts) const;

    // Inverse (simulation) direction.
    /// @brief Nearest count for @p volts, saturating at the converter's limits.
    std::int16_t countFromVolts(double volts) const;
    /// @brief Element forces (N) that produce @p w: M⁻¹·w.
    ElementValues elementForcesFromWrench(const Wrench &w) const;
    /// @brief Counts for element forces (N), through the fits and the converter.
    Counts countsFromElementForces(const ElementValues &forcesN) const;
    /// @brief The whole inverse chain; @p elementNoiseN (optional) is added to each element force
    /// before conversion, the way the real elements are noisy.
    Counts countsFromWrench(const Wrench &w, const ElementValues *elementNoiseN = nullptr) const;

    /// @brief True when a count is at a converter limit (the reading is clipped).
    static bool saturated(const Counts &counts);
    /// One count expressed as element force, N, per element.
    ElementValues elementForcePerCountN() const;

    const Matrix6 &coupling() const { return m_m; }
    const Matrix6 &couplingInverse() const { return m_inv; }
    const Adc &adc() const { return m_adc; }
    const ElementValues &slopesVPerN() const { return m_slope; }
    const ElementValues &interceptsV() const { return m_intercept; }

private:
    SensorChain() = default;

    ElementValues m_slope {};
    ElementValues m_intercept {};
    Matrix6 m_m = Matrix6::Zero();
    Matrix6 m_inv = Matrix6::Zero();
    Adc m_adc;
};

} // namespace sc::calibration
