#pragma once

#include "calibration/Expected.h"
#include "ui/plots/SeriesStyle.h"

#include <QBrush>
#include <QColor>
#include <QList>
#include <QPen>
#include <QPointF>
#include <QRectF>
#include <QString>
#include <QWidget>

#include <memory>

namespace sc::ui::plots {

/**
 * @brief SplineCell's chart: a thin wrapper that keeps Qt Charts behind our own API, so that
 * panels never include Qt Charts and the backend can be replaced.
 *
 * Named series (line, scatter, outlier markers, histogram bars), fixed axis ranges (auto
 * ranging only when asked), axis titles with units, horizontal and vertical reference lines,
 * min/max decimation of line series to the pixel columns (LineDecimator) and export to PNG and
 * SVG. Updating data replaces the points of the existing series (QXYSeries::replace), which is
 * what live plots at 20–60 Hz need.
 */
class PlotWidget : public QWidget
{
    Q_OBJECT
public:
    /// @brief A plot named @p objectName (the chart view inside is `<objectName>View`).
    explicit PlotWidget(const QString &objectName, QWidget *parent = nullptr);
    ~PlotWidget() override;

    /// @brief "quantity (unit)", the form every axis title takes.
    static QString axisTitle(const QString &quantity, const QString &unit);

    /// @brief The title drawn above the plot area (empty: none).
    void setTitle(const QString &title);
    QString title() const;
    /// @brief Axis titles; use axisTitle() so that the unit is shown.
    void setAxisTitles(const QString &xTitle, const QString &yTitle);
    QString xAxisTitle() const;
    QString yAxisTitle() const;

    /// @brief Fixes the x range (switches auto ranging off). Ignored when @p max <= @p min.
    void setXRange(double min, double max);
    /// @brief Fixes the y range (switches auto ranging off). Ignored when @p max <= @p min.
    void setYRange(double min, double max);
    /// @brief Fixes the x range to [@p min, @p max] rounded outwards to a 1-2-5 step of at most
    /// @p maxIntervals ticks, with labels of as many decimals as the step needs.
    void setNiceXRange(double min, double max, int maxIntervals = 6);
    /// @brief As setNiceXRange(), for y.
    void setNiceYRange(double min, double max, int maxIntervals = 6);
    /// @brief Ticks every @p interval on @p axis, on multiples of it (0 included), whatever the
    /// range: the range can then end between ticks, and the end labels do not stick out.
    void setTickInterval(Qt::Orientation axis, double interval);
    /// @brief With ticks set by setTickInterval(), keeps at least @p px between neighbouring tick
    /// labels: while they would come closer, the interval steps up to the next nice one (from the
    /// interval asked for, again at every resize). 0 (the default) keeps the interval as asked.
    void setMinTickLabelGap(Qt::Orientation axis, double px);
    /// @brief The tick interval in use on @p axis with dynamic ticks (0 with fixed ones).
    double tickInterval(Qt::Orientation axis) const;
    /// @brief The smallest 1-2-2.5-5 × 10^n step not below @p rough (0 for a non-positive one).
    static double niceStep(double rough);
    /// @brief Whole-number ticks (counts): nice ranges and fits never step below 1 on that axis.
    void setIntegerTicks(Qt::Orientation axis, bool on);
    /// @brief The printf-style tick label format of an axis (Qt::Horizontal: x).
    QString labelFormat(Qt::Orientation axis) const;
    /// @brief The number of ticks of an axis, bounds included.
    int tickCount(Qt::Orientation axis) const;
    double xMin() const;
    double xMax() const;
    double yMin() const;
    double yMax() const;
    /// @brief When on, every data update refits both ranges to the data (off by default).
    void setAutoRange(bool on);
    bool autoRange() const;
    /// @brief Fits both ranges to the data and reference lines once, with a relative margin;
    /// with @p niceNumbers the bounds are rounded outwards to a 1-2-5 tick step.
    void fitRangesToData(double marginFraction = 0.05, bool niceNumbers = true);

    void setLegendVisible(bool visible);
    /// @brief Draws the legend as a column inside the plot area, in @p corner (Qt::AlignTop or
    /// Qt::AlignBottom with Qt::AlignLeft or Qt::AlignRight), instead of a row under it: for data
    /// that leaves a corner empty, when a row would not have room for every entry. An empty
    /// @p corner puts the legend back under the plot.
    void setLegendInside(Qt::Alignment corner);
    Qt::Alignment legendInside() const;
    /// @brief The texts the legend draws, visible entries only, as drawn: an entry that does not
    /// fit ends in "..." here as on the screen, and so does one the legend's frame cuts off.
    QStringList drawnLegendTexts() const;

    /// @brief A tick label as the chart draws it.
    struct DrawnLabel
    {
        QString text;
        QRectF rect; ///< in the widget's coordinates
    };
    /// @brief The tick labels of @p axis the chart draws now (the ones it hides for overlapping
    /// left out), in axis order: left to right, bottom to top.
    QList<DrawnLabel> drawnTickLabels(Qt::Orientation axis) const;
    /// @brief Small multiples: no padding round the chart and tight margins, so that a plot a
    /// third of a panel wide keeps most of its width for the data.
    void setCompact(bool on);
    /// @brief Histogram bars are painted over the reference lines (off by default: the lines
    /// are on top). On, a line is seen where no bar covers it, and never hides a bar.
    void setBarsOverReferenceLines(bool on);
    bool barsOverReferenceLines() const;
    /// @brief Antialiased painting of lines and markers (on by default: exports and static
    /// charts). Live plots turn it off: at 30 Hz it is most of the painting's cost.
    void setAntialiased(bool on);
    /// @brief Pen width (px) of the line series and reference lines, those added already and
    /// later (default 1.5). A 1 px aliased line is drawn without the stroker that wider pens need.
    void setLineWidth(double px);
    bool antialiased() const;
    double lineWidth() const;

    /// @brief Colour @p index of the palette the plots pick from (it wraps around), so that a
    /// panel can give one thing the same colour on every plot.
    static QColor paletteColour(int index);
    /// @brief Adds an empty series; false when @p name exists already. An invalid @p color
    /// picks the next colour of the palette (outliers default to red); the palette starts
    /// again once every series has been removed.
    bool addSeries(const QString &name, SeriesStyle style, const QColor &color = {});
    /// @brief The colour a series is drawn with (invalid for unknown names).
    QColor seriesColour(const QString &name) const;
    /// @brief The legend marker of a series draws like its points (outliers: a hollow square).
    QBrush legendBrush(const QString &name) const;
    QPen legendPen(const QString &name) const;
    /// @brief Dashes or dots a line series (Qt::SolidLine by default).
    void setSeriesPenStyle(const QString &name, Qt::PenStyle style);
    bool hasSeries(const QString &name) const;
    void removeSeries(const QString &name);
    QStringList seriesNames() const;
    /// @brief Shows or hides a series (and its legend entry).
    void setSeriesVisible(const QString &name, bool visible);
    /// @brief Leaves a series out of the legend (or puts it back) while it stays on the plot: for
    /// a series the plot's title and axes name already, when the legend is short of room.
    void setSeriesInLegend(const QString &name, bool inLegend);

    /// @brief Replaces the points of series @p name (Line, Scatter or Outlier); line series
    /// are decimated to the current plot width. Unknown names are ignored.
    void setSeriesData(const QString &name, const QList<QPointF> &points);
    /// @brief Replaces the bars of histogram series @p name: bar i spans
    /// [binEdges[i], binEdges[i+1]] with height counts[i]. Fails on mismatched sizes,
    /// decreasing edges or a series that is not a histogram.
    calibration::Expected<void> setHistogram(const QString &name, const QList<double> &binEdges,
                                             const QList<double> &counts);
    /// @brief Replaces the points of line series @p name with separate pieces: no line joins
    /// the end of one piece to the start of the next (a gap in the data stays a gap).
    void setSeriesSegments(const QString &name, const QList<QList<QPointF>> &segments);
    /// @brief How many separate pieces line series @p name is drawn as (0: no points).
    int segmentCount(const QString &name) const;
    /// @brief The points last given to the series (before decimation).
    QList<QPointF> seriesData(const QString &name) const;
    /// @brief The points the chart holds now (after decimation; pieces one after the other).
    QList<QPointF> displayedData(const QString &name) const;
    /// @brief Empties every series (the series and reference lines stay).
    void clearData();

    /// @brief Adds or moves a reference line: Qt::Horizontal draws y = @p value, Qt::Vertical
    /// draws x = @p value, across the whole plot area. A non-empty @p label shows in the legend.
    void setReferenceLine(const QString &name, Qt::Orientation orientation, double value,
                          const QColor &color = {}, const QString &label = {});
    void removeReferenceLine(const QString &name);
    bool hasReferenceLine(const QString &name) const;
    /// @brief The pen width (px) a reference line is drawn with (0 for unknown names).
    double referenceLineWidth(const QString &name) const;
    /// @brief Series and reference line names in the order they are painted, bottom first.
    QStringList paintOrder() const;

    /// @brief Pixel columns of the plot area (the decimation width).
    int plotColumns() const;

    /// @brief Writes the widget as it is drawn (QWidget::grab) to a PNG file.
    calibration::Expected<void> exportPng(const QString &path);
    /// @brief Writes the chart as vector graphics (QSvgGenerator) to an SVG file.
    calibration::Expected<void> exportSvg(const QString &path);

Q_SIGNALS:
    /// @brief The axis ranges changed (by a set, a fit or auto ranging).
    void rangesChanged();

protected:
    void resizeEvent(QResizeEvent *event) override;

private:
    struct Private;
    void refreshDisplayed(const QString &name);
    void refreshAllDisplayed();
    void refreshReferenceLines();
    void applyRanges(double x0, double x1, double y0, double y1);
    void applyNiceRange(Qt::Orientation axis, double min, double max, int maxIntervals);
    void raiseDataSeries();
    void updateDynamicTicks();
    void placeLegend();

    std::unique_ptr<Private> d;
};

} // namespace sc::ui::plots
