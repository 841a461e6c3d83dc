#pragma once

#include "calibration/Expected.h"
#include "core/live/WrenchSample.h"

#include <QString>

#include <array>
#include <cstdint>
#include <optional>
#include <span>

namespace sc::core::live {

/// @brief The state of one strain-gauge element, worst first in order of what it means for the
/// reading (an open bridge reads nothing; a saturated one reads too little).
enum class GaugeStatus : std::uint8_t {
    NoData, ///< too few samples to judge
    Ok,
    Drift, ///< the unloaded reading has moved out of range (re-null the amplifier, re-tare)
    Saturated, ///< some samples at the converter's limits: the load is beyond the element's range
    StuckAtRail, ///< every sample at one converter limit, without noise: amplifier or ADC latched
    OpenBridge, ///< pinned at the open-circuit value: a broken wire or gauge
};

/// @brief One element's verdict and the numbers it rests on.
struct GaugeElementHealth
{
    GaugeStatus status = GaugeStatus::NoData;
    QString message; ///< one line for the operator, naming the element (1..6)
    int samples = 0;
    double meanCounts = 0.0;
    double stdDevCounts = 0.0;
    int minCounts = 0;
    int maxCounts = 0;
    int saturatedSamples = 0;
};

/**
 * @brief Judges each of the six elements from a window of raw ADC counts (App. B4, F4: 16-bit
 * bipolar converter, −32768…32767).
 *
 * - **Open bridge**: every sample equal to the open-circuit value. Our choice, since the thesis
 *   does not describe the DAQ's input stage: an open bridge leaves the instrumentation
 *   amplifier's input to its bias path, which drives the output to the negative supply, so the
 *   converter reads its lowest code, −32768, without any noise (default `openCircuitCounts`).
 * - **Stuck at a rail**: every sample within `railMarginCounts` of +32767 or −32768 with a
 *   standard deviation of at most `stuckMaxStdDevCounts` (a live element always shows its noise:
 *   Table IIA's 0.12 N is about 15 counts on the version-2 sensor), but not the open-circuit case.
 * - **Saturated**: at least one sample within `railMarginCounts` of a rail while the reading
 *   still moves: the load exceeds the element's range and the wrench is wrong while it lasts.
 * - **Drift**: only when the caller says the sensor is unloaded (at a tare) and gives a
 *   reference: the mean moved more than `driftLimitCounts` from it (default: 10 % of full scale,
 *   our choice: beyond that the amplifier needs re-nulling, the tare alone hides lost range).
 */
class GaugeHealth
{
public:
    struct Settings
    {
        int railMarginCounts = 32; ///< "near ±32767": within 0.1 % of full scale
        int openCircuitCounts = -32768;
        double stuckMaxStdDevCounts = 0.5;
        int minSamples = 16;
        double driftLimitCounts = 3277.0; ///< 10 % of 32768
    };
    using Reference = std::array<double, 6>;

    /// @brief Refuses a negative margin, a margin of half the range or more, an open-circuit value
    /// outside int16, a negative noise bound, fewer than 2 samples and a non-positive drift limit.
    static calibration::Expected<GaugeHealth> create(const Settings &settings);
    GaugeHealth() = default;

    /// @brief The six verdicts over @p window. Drift is judged only when @p unloadedReference is
    /// given (the window is an unloaded reading, e.g. at a tare; the reference is the unloaded
    /// reading it is compared with, in counts per element).
    std::array<GaugeElementHealth, 6> assess(std::span<const WrenchSample> window,
                                             const std::optional<Reference> &unloadedReference = {}) const;

    /// @brief "ok", "saturated", "stuck at rail", "open bridge", "drift", "no data".
    static QString statusName(GaugeStatus status);
    /// @brief The limits (counts) it judges with, as create() accepted them.
    const Settings &settings() const { return m_settings; }

private:
    Settings m_settings;
};

} // namespace sc::core::live
