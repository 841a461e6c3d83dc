#pragma once

#include <QString>

#include <vector>

namespace sc::calibration {

/**
 * @brief The measured points of one strain-gauge element (thesis App. E): loads in newtons
 * and the amplified bridge output in volts, the loading series and, when it was measured, the
 * unloading series.
 *
 * Row indices used everywhere (outliers, residuals, the GUI table) are 0-based positions in
 * the loading series, in file order.
 */
struct ElementSeries
{
    int element = 0; ///< 1..6
    std::vector<double> loadsN; ///< loading series, N
    std::vector<double> volts; ///< loading series, V
    std::vector<int> lines; ///< source line of each loading point (0 when typed in)
    std::vector<double> unloadLoadsN; ///< unloading series, N (empty when not measured)
    std::vector<double> unloadVolts; ///< unloading series, V
    std::vector<int> unloadLines; ///< source line of each unloading point
    QString sourceFile; ///< file the points came from (empty when typed in)

    std::size_t size() const { return loadsN.size(); }
    bool hasUnloading() const { return !unloadLoadsN.empty(); }
};

} // namespace sc::calibration
