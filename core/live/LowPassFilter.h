#pragma once

#include "calibration/Expected.h"
#include "calibration/Wrench.h"

#include <QString>

#include <array>
#include <cstdint>

namespace sc::core::live {

/**
 * @brief A per-axis low-pass filter for the wrench stream: none, first order, or a second-order
 * Butterworth, with the cutoff in Hz at a given sample rate.
 *
 * First order: matched pole, y += a·(x − y) with a = 1 − exp(−2π·fc/fs), so the step response
 * after n samples is exactly 1 − (1 − a)^n = 1 − exp(−2π·fc·n/fs), the continuous RC response.
 * Butterworth: the bilinear transform with the cutoff pre-warped, so the gain at fc is exactly
 * −3 dB; direct form II transposed. After reset() the next sample initialises the state to a
 * steady state at that sample (no start-up transient from zero, which would look like a load).
 */
class LowPassFilter
{
public:
    enum class Kind : std::uint8_t { None, FirstOrder, Butterworth2 };

    struct Settings
    {
        Kind kind = Kind::None;
        double cutoffHz = 50.0;
        double sampleRateHz = 1000.0;
    };

    /// @brief The filter @p settings describe; refuses a non-finite or non-positive rate or
    /// cutoff and a cutoff at or above the Nyquist frequency (fs/2), naming the field.
    static calibration::Expected<LowPassFilter> create(const Settings &settings);
    /// @brief A filter that passes samples unchanged.
    LowPassFilter() = default;

    /// @brief Filters one sample (all six axes).
    calibration::Wrench apply(const calibration::Wrench &in);
    /// @brief Forgets the history: the next sample starts from a steady state.
    void reset() { m_primed = false; }

    /// @brief As create() accepted them; Kind::None for a default-constructed filter.
    const Settings &settings() const { return m_settings; }
    /// @brief "none", "1st order 10 Hz", "Butterworth 2nd order 10 Hz".
    QString describe() const;
    /// @brief "none" / "first-order" / "butterworth2".
    static QString kindName(Kind kind);

private:
    void prime(const calibration::Wrench &in);

    Settings m_settings;
    // First order: a; Butterworth: b0, b1, b2, a1, a2 (a0 = 1).
    double m_a = 1.0;
    double m_b0 = 1.0, m_b1 = 0.0, m_b2 = 0.0, m_a1 = 0.0, m_a2 = 0.0;
    std::array<double, calibration::Wrench::kAxes> m_y {}; ///< first order: last output
    std::array<double, calibration::Wrench::kAxes> m_z1 {}; ///< Butterworth state
    std::array<double, calibration::Wrench::kAxes> m_z2 {};
    bool m_primed = false;
};

} // namespace sc::core::live
