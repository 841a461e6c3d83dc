#pragma once

#include <QList>

namespace sc::ui::plots {

/**
 * @brief Equal-width bins and their counts, ready for PlotWidget::setHistogram.
 */
struct HistogramBins
{
    QList<double> edges; ///< binCount + 1 increasing edges
    QList<double> counts; ///< binCount counts

    /**
     * @brief Counts @p values into @p binCount equal bins over [@p min, @p max]. A value equal
     * to @p max falls into the last bin; values outside the range and non-finite values are
     * not counted. An empty result when @p binCount < 1 or the range is empty.
     */
    static HistogramBins compute(const QList<double> &values, int binCount, double min, double max);
    /// @brief As above, over the range of the finite values (a single value gets a unit-wide range).
    static HistogramBins compute(const QList<double> &values, int binCount);
};

} // namespace sc::ui::plots
