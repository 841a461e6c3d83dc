#pragma once

#include "calibration/CalibrationSet.h"
#include "calibration/ElementFit.h"
#include "calibration/ElementSeries.h"
#include "calibration/Expected.h"

#include <vector>

namespace sc::calibration {

/// @brief What the technician chose for a fit.
struct FitOptions
{
    double tolerancePctFs = 1.0; ///< non-linearity tolerance, % of full-scale output
    /// |externally studentised residual| above which a row is an outlier; 0 (the default) uses the
    /// Bonferroni critical value t(1 - outlierAlpha/(2n), n - 3) of Student's t.
    double outlierThreshold = 0.0;
    double outlierAlpha = 0.05; ///< family-wise false-alarm probability of the automatic threshold
    bool excludeOutliers = false; ///< refit once without the flagged rows
    std::vector<int> excludeRows; ///< rows the technician excluded by hand (0-based)
};

/**
 * @brief Per-element least-squares fit (Eigen) of volts against force.
 *
 * Outlier rule: a row is flagged when the absolute value of its externally studentised
 * residual t_i = e_i / (s_(i) · sqrt(1 - h_ii)) exceeds FitOptions::outlierThreshold, where
 * h_ii is the leverage of the row and s_(i) the residual standard error of the fit without
 * row i. By default the threshold is the Bonferroni critical value of Student's t with n - 3
 * degrees of freedom at a family-wise level of 5 % (for 12 points: 3.81; for 11: 3.93), so that
 * a clean set of n points raises a false alarm in at most one calibration in twenty. Needs at
 * least 4 rows (with 3, s_(i) has no degree of freedom; nothing is flagged).
 * Flagged rows are kept in the fit unless excludeOutliers is set; then the line is refitted
 * once without them and the flags of the first pass are kept.
 */
class ElementFitter
{
public:
    static Expected<ElementFit> fit(const ElementSeries &series, const FitOptions &options = {});
    /// Fits every element of @p set, in element order.
    static Expected<std::vector<ElementFit>> fitAll(const CalibrationSet &set,
                                                    const FitOptions &options = {});
};

} // namespace sc::calibration
