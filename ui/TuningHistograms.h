#pragma once

#include "core/learning/TuningProfile.h"

#include <QWidget>

#include <array>
#include <vector>

class QLabel;

namespace sc::ui::plots {
class PlotWidget;
}

namespace sc::ui {

/**
 * @brief Six histograms (Fx … Mz) of recorded readings with a profile's region edges drawn under
 * them as thin vertical lines at ±edge (issue 7). The plots are named `histogram_Fx` …
 * `histogram_Mz`, the edge lines `edge_<axis>_<neg|pos>_<k>`; one caption above them
 * (`histogramCaption`) says what the bars count and which edge colour is which side.
 */
class TuningHistograms : public QWidget
{
    Q_OBJECT
public:
    static constexpr int kBins = 41;

    explicit TuningHistograms(QWidget *parent = nullptr);

    /// @brief Replaces the readings (N, N·m) per axis.
    void setReadings(const std::array<std::vector<double>, core::learning::kAxes> &readings);
    /// @brief Draws @p edges (moves the lines; refits the x range to readings and edges).
    void setEdges(const std::array<core::learning::AxisEdges, core::learning::kAxes> &edges);

    plots::PlotWidget *plot(int axis) const { return m_plots[static_cast<std::size_t>(axis)]; }
    /// @brief Readings shown on @p axis.
    std::size_t readingCount(int axis) const { return m_readings[static_cast<std::size_t>(axis)].size(); }

private:
    void redraw(std::size_t axis);
    void updateCaption();

    QLabel *m_caption = nullptr;
    std::array<plots::PlotWidget *, core::learning::kAxes> m_plots {};
    std::array<std::vector<double>, core::learning::kAxes> m_readings;
    std::array<core::learning::AxisEdges, core::learning::kAxes> m_edges;
};

} // namespace sc::ui
