#include "ui/TuningHistograms.h"

#include "calibration/Wrench.h"
#include "ui/plots/HistogramBins.h"
#include "ui/plots/PlotWidget.h"

#include <QGridLayout>
#include <QLabel>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>
#include <limits>

namespace sc::ui {

namespace {

using core::learning::kAxes;
using core::learning::kMaxLevel;

const QString kReadings = QStringLiteral("Readings");
constexpr int kMaxTickIntervals = 4;
// Apart by more than a space: "-0.5 0.0 0.5" a space apart read as one number.
constexpr double kTickLabelGapPx = 12.0;
// Three across beside the profile form in a 1280 px window; the few ticks still fit.
constexpr int kMinPlotWidth = 160;
constexpr int kMinPlotHeight = 150;
// Ten edges per plot: thin and pale, under the bars, so that they mark the regions without
// hiding the readings. The bars are grey, so that neither edge colour is taken for them.
constexpr double kEdgeLineWidthPx = 1.0;
constexpr int kEdgeAlpha = 150;
const QColor kNegativeEdge(0xD5, 0x5E, 0x00, kEdgeAlpha);
const QColor kPositiveEdge(0x00, 0x72, 0xB2, kEdgeAlpha);
const QColor kBars(0x40, 0x40, 0x40);

QString axisName(std::size_t a)
{
    return QString::fromLatin1(calibration::Wrench::kAxisNames[a]);
}

} // namespace

TuningHistograms::TuningHistograms(QWidget *parent)
    : QWidget(parent)
{
    setObjectName(QStringLiteral("tuningHistograms"));
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    // One caption for all six instead of a y title and a chart title each: "moves" beside each
    // plot took a sixth of its width, "Fx, n = 1581" above it a sixth of its height (the x
    // titles say which axis a plot is).
    m_caption = new QLabel(this);
    m_caption->setObjectName(QStringLiteral("histogramCaption"));
    m_caption->setWordWrap(true);
    layout->addWidget(m_caption);
    auto *grid = new QGridLayout;
    grid->setSpacing(4);
    layout->addLayout(grid, 1);
    for (std::size_t a = 0; a < kAxes; ++a) {
        auto *p = new plots::PlotWidget(QStringLiteral("histogram_%1").arg(axisName(a)), this);
        p->setAxisTitles(
            plots::PlotWidget::axisTitle(axisName(a), a < 3 ? QStringLiteral("N") : QStringLiteral("N·m")),
            QString());
        p->setLegendVisible(false);
        p->setCompact(true);
        p->setIntegerTicks(Qt::Vertical, true); // counts of moves
        p->setMinTickLabelGap(Qt::Horizontal, kTickLabelGapPx);
        p->setLineWidth(kEdgeLineWidthPx); // the edges: the plot has no line series
        p->setBarsOverReferenceLines(true);
        p->addSeries(kReadings, plots::SeriesStyle::Histogram, kBars);
        p->setMinimumSize(kMinPlotWidth, kMinPlotHeight);
        m_plots[a] = p;
        grid->addWidget(p, static_cast<int>(a / 3), static_cast<int>(a % 3));
        m_edges[a] = core::learning::TuningProfile {}.edges[a];
    }
    for (std::size_t a = 0; a < kAxes; ++a)
        redraw(a);
    updateCaption();
}

void TuningHistograms::updateCaption()
{
    std::size_t least = std::numeric_limits<std::size_t>::max(), most = 0;
    for (const auto &r : m_readings) {
        const auto n = static_cast<std::size_t>(
            std::count_if(r.begin(), r.end(), [](double v) { return std::isfinite(v); }));
        least = std::min(least, n);
        most = std::max(most, n);
    }
    const QString n = least == most ? QString::number(most) : QStringLiteral("%1–%2").arg(least).arg(most);
    // One line above the plots at 1280 × 800.
    m_caption->setText(tr("Moves per bin (n = %1). Dashed: region edges, "
                          "<span style=\"color:%2\">negative</span> and "
                          "<span style=\"color:%3\">positive</span>.")
                           .arg(n, QColor(kNegativeEdge.rgb()).name(), QColor(kPositiveEdge.rgb()).name()));
}

void TuningHistograms::setReadings(const std::array<std::vector<double>, kAxes> &readings)
{
    m_readings = readings;
    for (std::size_t a = 0; a < kAxes; ++a)
        redraw(a);
    updateCaption();
}

void TuningHistograms::setEdges(const std::array<core::learning::AxisEdges, kAxes> &edges)
{
    m_edges = edges;
    for (std::size_t a = 0; a < kAxes; ++a)
        redraw(a);
}

void TuningHistograms::redraw(std::size_t a)
{
    plots::PlotWidget *p = m_plots[a];
    // Symmetric range over the edges and 99 % of the readings: a few jam or overload readings
    // must not squeeze the region where the edges are into one bar.
    std::vector<double> mags;
    mags.reserve(m_readings[a].size());
    for (double v : m_readings[a]) {
        if (std::isfinite(v))
            mags.push_back(std::fabs(v));
    }
    double span = std::max(m_edges[a].negative.back(), m_edges[a].positive.back());
    if (!mags.empty()) {
        const auto k = static_cast<std::ptrdiff_t>(0.99 * static_cast<double>(mags.size() - 1));
        std::nth_element(mags.begin(), mags.begin() + k, mags.end());
        span = std::max(span, mags[static_cast<std::size_t>(k)]);
    }
    if (!(span > 0.0) || !std::isfinite(span))
        span = 1.0;
    span *= 1.15;
    int beyond = 0;
    for (double m : mags)
        beyond += m > span ? 1 : 0;
    // The caption has the count; this axis' and what is off the drawn range are in the tooltip.
    p->setToolTip(
        tr("%1: %2 readings, %3 beyond the drawn range").arg(axisName(a)).arg(mags.size()).arg(beyond));
    const QList<double> values(m_readings[a].begin(), m_readings[a].end());
    const auto bins = plots::HistogramBins::compute(values, kBins, -span, span);
    p->setHistogram(kReadings, bins.edges, bins.counts);
    double top = 1.0;
    for (double c : bins.counts)
        top = std::max(top, c);
    for (std::size_t k = 0; k < static_cast<std::size_t>(kMaxLevel); ++k) {
        p->setReferenceLine(QStringLiteral("edge_%1_neg_%2").arg(axisName(a)).arg(k), Qt::Vertical,
                            -m_edges[a].negative[k], kNegativeEdge);
        p->setReferenceLine(QStringLiteral("edge_%1_pos_%2").arg(axisName(a)).arg(k), Qt::Vertical,
                            m_edges[a].positive[k], kPositiveEdge);
    }
    // The range stays where the readings are; the ticks fall on round numbers inside it, few
    // enough (at most five, fewer when the labels would touch) to read in a plot a third of the
    // panel wide.
    p->setXRange(-span, span);
    p->setTickInterval(Qt::Horizontal, plots::PlotWidget::niceStep(2.0 * span / kMaxTickIntervals));
    p->setNiceYRange(0.0, top * 1.05, kMaxTickIntervals);
}

} // namespace sc::ui
