#pragma once

#include "calibration/Expected.h"
#include "calibration/Units.h"
#include "core/sim/PartErrors.h"

#include <QString>

#include <cstdint>

namespace sc::core::sim {

using calibration::Error;
using calibration::Expected;

/**
 * @brief Draws the part errors of each assembly from a seed (§6.5, §7.3.6).
 *
 * Defaults: lateral error Gaussian with σ = 0.5 mm per axis (§6.5: the cumulative shaft, hole
 * and robot error), spline phase uniform within ±10° (§3.3), no tilt. Each assembly has its own
 * random stream derived from (seed, index), so the same seed gives the same parts to every
 * strategy, whatever the strategy draws in between.
 */
class PartErrorGenerator
{
public:
    enum class Distribution { Gaussian, Uniform, None };

    struct Profile
    {
        std::uint64_t seed = 1;
        Distribution lateral = Distribution::Gaussian;
        double lateralM = 0.5e-3; ///< σ (Gaussian) or half-width (uniform), per axis
        Distribution phase = Distribution::Uniform;
        double phaseRad = calibration::units::deg(10.0); ///< σ or half-width
        Distribution tilt = Distribution::None;
        double tiltRad = 0.0; ///< σ or half-width, per axis
    };

    /// @brief Validates @p profile (non-negative finite spreads), naming the field.
    static Expected<PartErrorGenerator> create(const Profile &profile);

    /// @brief The errors of assembly @p index (0-based).
    PartErrors errorsFor(std::uint64_t index) const;
    /// @brief As create() accepted it; its seed fixes every assembly's errors.
    const Profile &profile() const { return m_profile; }

    /// @brief "gaussian", "uniform" or "none".
    static QString distributionName(Distribution d);
    /// @brief Parses a distribution name; nullopt-like failure as an Error naming @p field.
    static Expected<Distribution> parseDistribution(const QString &name, const QString &field);

private:
    explicit PartErrorGenerator(const Profile &p)
        : m_profile(p)
    { }
    Profile m_profile;
};

} // namespace sc::core::sim
