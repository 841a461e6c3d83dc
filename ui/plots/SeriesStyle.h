#pragma once

namespace sc::ui::plots {

/**
 * @brief How PlotWidget draws a named series.
 */
enum class SeriesStyle {
    Line, ///< connected points, min/max decimated to the pixel columns when x is sorted
    Scatter, ///< unconnected round markers (measured points)
    Outlier, ///< large hollow markers drawn on top: points flagged as not belonging
    Histogram, ///< filled bars between bin edges from a zero baseline (PlotWidget::setHistogram)
};

} // namespace sc::ui::plots
