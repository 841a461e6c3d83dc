#pragma once

#include <QString>

#include <cmath>
#include <limits>
#include <vector>

namespace sc::calibration {

/**
 * @brief The least-squares line volts = slopeVPerN · force + interceptV of one element, with
 * its statistics (thesis App. E). A plain value: the GUI shows it, the document stores it, the
 * sensor chain inverts it at run time.
 *
 * Row indices are 0-based positions in the element's loading series.
 */
struct ElementFit
{
    int element = 0; ///< 1..6
    double slopeVPerN = 0.0; ///< V/N
    double interceptV = 0.0; ///< V
    double r2 = 0.0; ///< coefficient of determination of the fit
    double standardError = 0.0; ///< residual standard error sqrt(SSE/(n-2)), V
    double slopeStandardError = 0.0; ///< standard error of the slope, V/N
    double maxDeviationPctFs = 0.0; ///< max |residual| of the fitted points / full-scale output · 100
    double fullScaleLoadN = 0.0; ///< largest |load| in the series, N
    double fullScaleOutputV = 0.0; ///< |slope| · fullScaleLoadN, V
    double hysteresisPctFs = std::numeric_limits<double>::quiet_NaN(); ///< NaN without an unloading series
    double tolerancePctFs = 1.0; ///< tolerance the fit was judged against
    double outlierThreshold
        = 0.0; ///< |externally studentised residual| above which a row was flagged (as used)
    std::vector<int> outliers; ///< rows flagged by the rule (whether or not excluded)
    std::vector<int> excluded; ///< rows left out of this fit (refit on request)
    std::vector<double> loadsN; ///< every loading point, N (including excluded ones)
    std::vector<double> volts; ///< every loading point, V
    std::vector<double> residuals; ///< volts - line, V, for every row (excluded rows too)
    std::vector<double> studentised; ///< externally studentised residual of every row (NaN for excluded)
    bool withinTolerance = false; ///< maxDeviationPctFs <= tolerancePctFs
    int pointsUsed = 0; ///< rows in the fit

    bool hasHysteresis() const { return !std::isnan(hysteresisPctFs); }
    bool isOutlier(int row) const
    {
        for (int r : outliers)
            if (r == row)
                return true;
        return false;
    }
    bool isExcluded(int row) const
    {
        for (int r : excluded)
            if (r == row)
                return true;
        return false;
    }

    /// @brief Run-time inverse: the element force (N) for an output of @p v volts.
    double forceFromVolts(double v) const { return (v - interceptV) / slopeVPerN; }
    /// @brief The output (V) the fit predicts for an element force of @p f newtons.
    double voltsFromForce(double f) const { return slopeVPerN * f + interceptV; }
};

} // namespace sc::calibration
