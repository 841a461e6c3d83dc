#pragma once

#include "calibration/Expected.h"
#include "calibration/Wrench.h"
#include "core/learning/TuningProfile.h"
#include "core/profiles/EdgeProposal.h"
#include "core/profiles/NoiseFloor.h"

#include <array>
#include <optional>
#include <vector>

namespace sc::core::profiles {

/**
 * @brief Proposes region edges per axis from recorded readings and the sensor's noise floor
 * (issue 7 "Automatic discretisation"; the thesis set them by trial, §7.3.4–7.3.8, and asks for
 * an automatic technique, §8.2).
 *
 * Per axis and sign (a reading ≥ 0 counts on the positive side, as Discretiser does):
 * 1. The five edges are the quantiles 1/6 … 5/6 of the readings' magnitudes, so that the six
 *    levels hold equal shares of what the cell actually meets.
 * 2. Then, from the lowest edge up, each edge is pushed to at least k·σ above the previous one
 *    (the first to at least k·σ above zero): no two edges closer than k noise standard
 *    deviations, so that noise alone does not flip a reading between levels, and the quiet
 *    shaft reads level 0. Edges are rounded up to three significant digits.
 * 3. With a sensor range, edges that the push took past the range are pulled back from the top
 *    down (keeping the k·σ spacing); if five edges do not fit, the proposal is refused naming
 *    the axis.
 * With fewer than Options::minReadings readings on a side, that side keeps the base profile's
 * edges (step 2 and 3 still apply). The result is checked with TuningProfileValidator.
 */
class EdgeProposer
{
public:
    struct Options
    {
        double k = 3.0; ///< minimum spacing of edges, in noise σ
        int minReadings = 12; ///< fewer readings on a side: keep the base edges there
        std::optional<calibration::Wrench> sensorRange; ///< full scale per axis (N, N·m)
    };

    /// @brief @p base with edges proposed from @p readings (per axis, N or N·m, signed) and the noise
    /// @p sigma. Refused, naming the field, for k or a σ ≤ 0, five edges that do not fit in the
    /// sensor range, or a result TuningProfileValidator rejects.
    static calibration::Expected<EdgeProposal>
    propose(const std::array<std::vector<double>, learning::kAxes> &readings, const NoiseFloor::Sigma &sigma,
            const learning::TuningProfile &base, const Options &options);
    /// @brief The same with the default Options (k = 3, no sensor range).
    static calibration::Expected<EdgeProposal>
    propose(const std::array<std::vector<double>, learning::kAxes> &readings, const NoiseFloor::Sigma &sigma,
            const learning::TuningProfile &base)
    {
        return propose(readings, sigma, base, Options {});
    }

    /// @brief Quantile @p p (0…1) of sorted @p values, linear between order statistics.
    static double quantile(const std::vector<double> &sorted, double p);
};

} // namespace sc::core::profiles
