#include "ui/plots/PlotWidget.h"

#include <QFile>
#include <QImage>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QSvgRenderer>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>
#include <limits>
#include <memory>

using sc::ui::plots::PlotWidget;
using sc::ui::plots::SeriesStyle;

/**
 * @brief PlotWidget offscreen: series, fixed and automatic ranges, decimation at the widget's
 * width, reference lines, histograms, and PNG/SVG export.
 */
class TestPlotWidget : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void initTestCase();
    void seriesAndFixedRanges();
    void lineSeriesIsDecimatedToPlotWidth();
    void autoRangeFollowsData();
    void referenceLinesSpanThePlot();
    void histogram();
    void exportsPngAndSvg();
    void exportToMissingFolderFails();
    void antialiasingAndLineWidth();
    void segmentsLeaveGapsOpen();
    void niceRangesAndWholeNumberLabels();
    void removedSeriesTakeTheirColoursAgain();
    void paletteHasNoPaleYellow();
    void outlierLegendLooksLikeTheMarker();
    void dataIsDrawnOverReferenceLines();
    void referenceLinesFollowTheLineWidth();
    void barsCanBePaintedOverReferenceLines();
    void tickLabelsKeepTheirGap();
    void drawnLegendShowsWhatIsCut();
    void legendInsideHasRoomForEveryEntry();

private:
    static QList<QPointF> noisyRamp(int count);
};

void TestPlotWidget::initTestCase()
{
    QStandardPaths::setTestModeEnabled(true);
}

QList<QPointF> TestPlotWidget::noisyRamp(int count)
{
    QList<QPointF> points;
    for (int i = 0; i < count; ++i)
        points << QPointF(i, 0.01 * i + std::sin(0.7 * i));
    return points;
}

void TestPlotWidget::seriesAndFixedRanges()
{
    PlotWidget plot(QStringLiteral("forcePlot"));
    QCOMPARE(plot.objectName(), QStringLiteral("forcePlot"));
    QVERIFY(plot.findChild<QWidget *>(QStringLiteral("forcePlotView")));
    plot.setAxisTitles(PlotWidget::axisTitle(tr("Time"), QStringLiteral("s")),
                       PlotWidget::axisTitle(tr("Force"), QStringLiteral("N")));
    QCOMPARE(plot.xAxisTitle(), QStringLiteral("Time (s)"));
    QCOMPARE(plot.yAxisTitle(), QStringLiteral("Force (N)"));

    QVERIFY(plot.addSeries(QStringLiteral("Fx"), SeriesStyle::Line));
    QVERIFY(!plot.addSeries(QStringLiteral("Fx"), SeriesStyle::Scatter)); // names are unique
    QVERIFY(plot.addSeries(QStringLiteral("points"), SeriesStyle::Scatter));
    QCOMPARE(plot.seriesNames(), (QStringList {QStringLiteral("Fx"), QStringLiteral("points")}));

    plot.setXRange(0.0, 10.0);
    plot.setYRange(-30.0, 10.0);
    plot.setSeriesData(QStringLiteral("Fx"), {{0, -40}, {5, 0}, {20, 30}});
    // Fixed axes: data outside does not move them.
    QCOMPARE(plot.xMin(), 0.0);
    QCOMPARE(plot.xMax(), 10.0);
    QCOMPARE(plot.yMin(), -30.0);
    QCOMPARE(plot.yMax(), 10.0);
    QCOMPARE(plot.seriesData(QStringLiteral("Fx")).size(), 3);
    QCOMPARE(plot.displayedData(QStringLiteral("Fx")).size(), 3);

    plot.setXRange(5.0, 1.0); // ignored
    QCOMPARE(plot.xMax(), 10.0);

    plot.removeSeries(QStringLiteral("Fx"));
    QVERIFY(!plot.hasSeries(QStringLiteral("Fx")));
    plot.setSeriesData(QStringLiteral("Fx"), {{1, 1}}); // unknown: ignored, no crash
    plot.clearData();
    QVERIFY(plot.displayedData(QStringLiteral("points")).isEmpty());
}

void TestPlotWidget::lineSeriesIsDecimatedToPlotWidth()
{
    PlotWidget plot(QStringLiteral("livePlot"));
    plot.resize(700, 400);
    plot.show();
    QVERIFY(QTest::qWaitForWindowExposed(&plot));
    plot.addSeries(QStringLiteral("Fz"), SeriesStyle::Line);
    plot.addSeries(QStringLiteral("raw"), SeriesStyle::Scatter);
    constexpr int kCount = 20000;
    QList<QPointF> points = noisyRamp(kCount);
    points[12345].setY(500.0); // one-sample spike
    plot.setXRange(0, kCount);
    plot.setYRange(-10, 600);
    plot.setSeriesData(QStringLiteral("Fz"), points);
    plot.setSeriesData(QStringLiteral("raw"), points.mid(0, 3000));

    QTRY_VERIFY_WITH_TIMEOUT(plot.plotColumns() < 700, 5000); // laid out
    const int columns = plot.plotColumns();
    QVERIFY(columns > 100);
    QList<QPointF> shown = plot.displayedData(QStringLiteral("Fz"));
    QVERIFY2(shown.size() <= 2 * columns + 4, qPrintable(QString::number(shown.size())));
    QVERIFY(shown.contains(points[12345]));
    // Scatter series are not decimated.
    QCOMPARE(plot.displayedData(QStringLiteral("raw")).size(), 3000);
    QCOMPARE(plot.seriesData(QStringLiteral("Fz")).size(), kCount);

    // Zooming into the x range re-decimates from the full data.
    plot.setXRange(12000, 12100);
    shown = plot.displayedData(QStringLiteral("Fz"));
    QVERIFY(shown.contains(points[12050]));

    // A wider widget gets more columns.
    plot.setXRange(0, kCount);
    plot.resize(1400, 400);
    QTRY_VERIFY_WITH_TIMEOUT(plot.plotColumns() > columns, 5000);
    QTRY_VERIFY_WITH_TIMEOUT(plot.displayedData(QStringLiteral("Fz")).size() > shown.size(), 5000);
}

void TestPlotWidget::autoRangeFollowsData()
{
    PlotWidget plot(QStringLiteral("autoPlot"));
    plot.addSeries(QStringLiteral("s"), SeriesStyle::Line);
    plot.setSeriesData(QStringLiteral("s"), {{0, 0}, {10, 5}});
    QCOMPARE(plot.xMax(), 1.0); // default range, no autoscale unless asked
    QSignalSpy spy(&plot, &PlotWidget::rangesChanged);
    plot.setAutoRange(true);
    QVERIFY(plot.autoRange());
    // Data from 0 up: the margin goes above, not below zero.
    QCOMPARE(plot.xMin(), 0.0);
    QVERIFY(plot.xMax() > 10.0);
    QCOMPARE(plot.yMin(), 0.0);
    QVERIFY(plot.yMax() > 5.0);
    plot.setSeriesData(QStringLiteral("s"), {{0, 0}, {100, -50}});
    QVERIFY(plot.xMax() > 100.0);
    QVERIFY(plot.yMin() < -50.0);
    QVERIFY(spy.count() >= 2);
    plot.setYRange(-1, 1); // fixing a range ends auto ranging
    QVERIFY(!plot.autoRange());
    plot.setSeriesData(QStringLiteral("s"), {{0, 0}, {1000, 9}});
    QCOMPARE(plot.yMax(), 1.0);

    // A single value still gives a usable range.
    plot.fitRangesToData(0.0, false);
    plot.setSeriesData(QStringLiteral("s"), {{3, 3}});
    plot.fitRangesToData(0.0, false);
    QVERIFY(plot.xMax() > plot.xMin());
    QVERIFY(plot.yMax() > plot.yMin());
}

void TestPlotWidget::referenceLinesSpanThePlot()
{
    PlotWidget plot(QStringLiteral("refPlot"));
    plot.setXRange(0, 10);
    plot.setYRange(-40, 20);
    plot.setReferenceLine(QStringLiteral("fzMin"), Qt::Horizontal, -30.0, Qt::red, tr("Fz limit"));
    plot.setReferenceLine(QStringLiteral("edge"), Qt::Vertical, 4.0);
    QVERIFY(plot.hasReferenceLine(QStringLiteral("fzMin")));
    plot.addSeries(QStringLiteral("d"), SeriesStyle::Line);
    plot.setSeriesData(QStringLiteral("d"), {{0, 50}, {1, 60}});
    plot.fitRangesToData(0.0, false);
    // The fit includes the reference lines so that a threshold stays in view.
    QCOMPARE(plot.yMin(), -30.0);
    QCOMPARE(plot.yMax(), 60.0);
    QCOMPARE(plot.xMin(), 0.0);
    QCOMPARE(plot.xMax(), 4.0);
    plot.setReferenceLine(QStringLiteral("edge"), Qt::Vertical, 8.0); // moves
    plot.fitRangesToData(0.0, false);
    QCOMPARE(plot.xMax(), 8.0);
    // Nice numbers round outwards to a 1-2-5 step: -30 … 60 becomes -40 … 60 in steps of 20.
    plot.fitRangesToData(0.0, true);
    QCOMPARE(plot.yMin(), -40.0);
    QCOMPARE(plot.yMax(), 60.0);
    plot.removeReferenceLine(QStringLiteral("edge"));
    QVERIFY(!plot.hasReferenceLine(QStringLiteral("edge")));
}

void TestPlotWidget::histogram()
{
    PlotWidget plot(QStringLiteral("histPlot"));
    plot.addSeries(QStringLiteral("cycle"), SeriesStyle::Histogram);
    QVERIFY(plot.setHistogram(QStringLiteral("cycle"), {0, 1, 2}, {3, 5}).hasValue());
    QCOMPARE(plot.displayedData(QStringLiteral("cycle")),
             (QList<QPointF> {{0, 0}, {0, 3}, {1, 3}, {1, 0}, {1, 0}, {1, 5}, {2, 5}, {2, 0}}));
    auto bad = plot.setHistogram(QStringLiteral("cycle"), {0, 1}, {3, 5});
    QVERIFY(!bad.hasValue());
    QVERIFY(bad.error().message.contains(QStringLiteral("bin edge")));
    QCOMPARE(bad.error().field, QStringLiteral("cycle"));
    QVERIFY(!plot.setHistogram(QStringLiteral("cycle"), {0, 2, 1}, {3, 5}).hasValue());
    QVERIFY(!plot.setHistogram(QStringLiteral("nope"), {0, 1}, {1}).hasValue());
    plot.addSeries(QStringLiteral("line"), SeriesStyle::Line);
    QVERIFY(!plot.setHistogram(QStringLiteral("line"), {0, 1}, {1}).hasValue());
    plot.fitRangesToData(0.0, false);
    QCOMPARE(plot.yMin(), 0.0);
    QCOMPARE(plot.yMax(), 5.0);
}

void TestPlotWidget::exportsPngAndSvg()
{
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    PlotWidget plot(QStringLiteral("exportPlot"));
    plot.setTitle(tr("Element 1"));
    plot.setAxisTitles(PlotWidget::axisTitle(tr("Load"), QStringLiteral("N")),
                       PlotWidget::axisTitle(tr("Output"), QStringLiteral("V")));
    plot.addSeries(QStringLiteral("fit"), SeriesStyle::Line);
    plot.addSeries(QStringLiteral("points"), SeriesStyle::Scatter);
    plot.addSeries(QStringLiteral("outliers"), SeriesStyle::Outlier);
    plot.setSeriesData(QStringLiteral("fit"), {{0, 0}, {100, 1}});
    plot.setSeriesData(QStringLiteral("points"), {{10, 0.1}, {50, 0.52}, {90, 0.89}});
    plot.setSeriesData(QStringLiteral("outliers"), {{50, 0.52}});
    plot.setReferenceLine(QStringLiteral("zero"), Qt::Horizontal, 0.0);
    plot.fitRangesToData();
    plot.resize(640, 400);
    plot.show();
    QVERIFY(QTest::qWaitForWindowExposed(&plot));

    const QString png = dir.filePath(QStringLiteral("plot.png"));
    const auto pngResult = plot.exportPng(png);
    QVERIFY2(pngResult.hasValue(), qPrintable(pngResult ? QString() : pngResult.error().toString()));
    QImage image(png);
    QVERIFY(!image.isNull());
    QCOMPARE(image.size(), plot.grab().size());
    // Something is drawn: the picture is not a single colour.
    const QRgb corner = image.pixel(0, 0);
    bool varied = false;
    for (int y = 0; y < image.height() && !varied; y += 3)
        for (int x = 0; x < image.width() && !varied; x += 3)
            varied = image.pixel(x, y) != corner;
    QVERIFY(varied);

    const QString svg = dir.filePath(QStringLiteral("plot.svg"));
    const auto svgResult = plot.exportSvg(svg);
    QVERIFY2(svgResult.hasValue(), qPrintable(svgResult ? QString() : svgResult.error().toString()));
    QFile file(svg);
    QVERIFY(file.open(QIODevice::ReadOnly));
    const QByteArray text = file.readAll();
    QVERIFY(text.size() > 1000);
    QVERIFY(text.contains("<svg"));
    QVERIFY(text.contains("</svg>"));
    QVERIFY(text.contains("Element 1"));
    QSvgRenderer renderer(svg);
    QVERIFY(renderer.isValid());
    QCOMPARE(renderer.viewBox().size(), plot.findChild<QWidget *>(QStringLiteral("exportPlotView"))->size());
}

void TestPlotWidget::exportToMissingFolderFails()
{
    QTemporaryDir dir;
    PlotWidget plot(QStringLiteral("failPlot"));
    plot.resize(300, 200);
    const QString png = dir.filePath(QStringLiteral("missing/plot.png"));
    const auto pngResult = plot.exportPng(png);
    QVERIFY(!pngResult.hasValue());
    QCOMPARE(pngResult.error().file, png);
    const QString svg = dir.filePath(QStringLiteral("missing/plot.svg"));
    const auto svgResult = plot.exportSvg(svg);
    QVERIFY(!svgResult.hasValue());
    QCOMPARE(svgResult.error().file, svg);
    QVERIFY(svgResult.error().message.contains(QStringLiteral("SVG")));
}

void TestPlotWidget::antialiasingAndLineWidth()
{
    PlotWidget plot(QStringLiteral("livePlot"));
    QVERIFY(plot.antialiased()); // exports and static charts
    QCOMPARE(plot.lineWidth(), 1.5);
    QVERIFY(plot.addSeries(QStringLiteral("before"), SeriesStyle::Line));
    plot.setAntialiased(false);
    plot.setLineWidth(1.0);
    QVERIFY(!plot.antialiased());
    QCOMPARE(plot.lineWidth(), 1.0);
    plot.setLineWidth(0.0); // refused: keeps the width
    plot.setLineWidth(std::nan(""));
    QCOMPARE(plot.lineWidth(), 1.0);
    QVERIFY(plot.addSeries(QStringLiteral("after"), SeriesStyle::Line));
    plot.setSeriesData(QStringLiteral("after"), {QPointF(0.0, 0.0), QPointF(1.0, 1.0)});
    QCOMPARE(plot.seriesData(QStringLiteral("after")).size(), 2);
}

void TestPlotWidget::segmentsLeaveGapsOpen()
{
    PlotWidget plot(QStringLiteral("segments"));
    plot.resize(400, 300);
    plot.show();
    QVERIFY(plot.addSeries(QStringLiteral("s"), SeriesStyle::Line));
    plot.setXRange(0.0, 10.0);
    plot.setSeriesSegments(QStringLiteral("s"),
                           {{QPointF(0, 1), QPointF(1, 2)}, {QPointF(5, 3), QPointF(6, 4)}});
    QCOMPARE(plot.segmentCount(QStringLiteral("s")), 2);
    QCOMPARE(plot.seriesData(QStringLiteral("s")).size(), 4);
    QCOMPARE(plot.displayedData(QStringLiteral("s")).size(), 4);
    // Fewer pieces later: the spare one is emptied, not drawn with old points.
    plot.setSeriesSegments(QStringLiteral("s"), {{QPointF(0, 1), QPointF(6, 4)}});
    QCOMPARE(plot.segmentCount(QStringLiteral("s")), 1);
    plot.setSeriesData(QStringLiteral("s"), {QPointF(0, 1), QPointF(1, 1)});
    QCOMPARE(plot.segmentCount(QStringLiteral("s")), 1);
    plot.clearData();
    QCOMPARE(plot.segmentCount(QStringLiteral("s")), 0);
}

void TestPlotWidget::niceRangesAndWholeNumberLabels()
{
    PlotWidget plot(QStringLiteral("nice"));
    plot.setIntegerTicks(Qt::Vertical, true);
    plot.setNiceYRange(0.0, 519.2, 4);
    QCOMPARE(plot.yMin(), 0.0);
    QCOMPARE(plot.yMax(), 600.0); // 0, 200, 400, 600: not 519.2 in steps of 129.8
    QCOMPARE(plot.tickCount(Qt::Vertical), 4);
    QCOMPARE(plot.labelFormat(Qt::Vertical), QStringLiteral("%.0f"));
    plot.setNiceXRange(0.0, 20.0);
    QCOMPARE(plot.xMax(), 20.0);
    QCOMPARE(plot.labelFormat(Qt::Horizontal), QStringLiteral("%.0f")); // 5, 10, not 5.0, 10.0
    plot.setNiceXRange(-0.78, 0.78, 4);
    QCOMPARE(plot.labelFormat(Qt::Horizontal), QStringLiteral("%.1f"));
    // Whole-number ticks never step by 2.5 or a fraction.
    plot.setNiceYRange(30.0, 40.0, 6);
    const double step = (plot.yMax() - plot.yMin()) / (plot.tickCount(Qt::Vertical) - 1);
    QCOMPARE(step, std::round(step));
    QCOMPARE(PlotWidget::niceStep(6.0), 10.0);
    QCOMPARE(PlotWidget::niceStep(0.39), 0.5);
    QCOMPARE(PlotWidget::niceStep(2.1), 2.5);
}

void TestPlotWidget::removedSeriesTakeTheirColoursAgain()
{
    PlotWidget plot(QStringLiteral("colours"));
    plot.addSeries(QStringLiteral("a"), SeriesStyle::Line);
    plot.addSeries(QStringLiteral("b"), SeriesStyle::Line);
    const QColor a = plot.seriesColour(QStringLiteral("a"));
    const QColor b = plot.seriesColour(QStringLiteral("b"));
    QVERIFY(a != b);
    for (int round = 0; round < 3; ++round) {
        plot.removeSeries(QStringLiteral("a"));
        plot.removeSeries(QStringLiteral("b"));
        plot.addSeries(QStringLiteral("a"), SeriesStyle::Line);
        plot.addSeries(QStringLiteral("b"), SeriesStyle::Line);
        QCOMPARE(plot.seriesColour(QStringLiteral("a")), a);
        QCOMPARE(plot.seriesColour(QStringLiteral("b")), b);
    }
}

void TestPlotWidget::paletteHasNoPaleYellow()
{
    for (int i = 0; i < 16; ++i) {
        const QColor c = PlotWidget::paletteColour(i);
        // Luminance of a line on white: the Okabe–Ito yellow (#F0E442) is about 0.86.
        const double luminance = 0.2126 * c.redF() + 0.7152 * c.greenF() + 0.0722 * c.blueF();
        QVERIFY2(luminance < 0.7, qPrintable(c.name()));
    }
}

void TestPlotWidget::outlierLegendLooksLikeTheMarker()
{
    PlotWidget plot(QStringLiteral("outliers"));
    plot.setReferenceLine(QStringLiteral("zero"), Qt::Horizontal, 0.0); // re-adds the series
    QVERIFY(plot.addSeries(QStringLiteral("Outliers"), SeriesStyle::Outlier));
    plot.setReferenceLine(QStringLiteral("one"), Qt::Horizontal, 1.0);
    const QBrush brush = plot.legendBrush(QStringLiteral("Outliers"));
    QCOMPARE(brush.color().rgb(), plot.seriesColour(QStringLiteral("Outliers")).rgb());
    QVERIFY(brush.color().alpha() < 255); // the see-through fill, as on the plot
    const QPen pen = plot.legendPen(QStringLiteral("Outliers")); // and the red outline
    QCOMPARE(pen.color(), plot.seriesColour(QStringLiteral("Outliers")));
    QCOMPARE(pen.widthF(), 2.0);
}

void TestPlotWidget::dataIsDrawnOverReferenceLines()
{
    PlotWidget plot(QStringLiteral("order"));
    plot.addSeries(QStringLiteral("rate"), SeriesStyle::Line);
    plot.setReferenceLine(QStringLiteral("one"), Qt::Horizontal, 1.0);
    const QStringList order = plot.paintOrder();
    QVERIFY2(order.indexOf(QStringLiteral("rate")) > order.indexOf(QStringLiteral("one")),
             qPrintable(order.join(QStringLiteral(", "))));
}

void TestPlotWidget::referenceLinesFollowTheLineWidth()
{
    PlotWidget plot(QStringLiteral("widths"));
    plot.setReferenceLine(QStringLiteral("before"), Qt::Horizontal, 1.0);
    plot.setLineWidth(1.0);
    plot.setReferenceLine(QStringLiteral("after"), Qt::Horizontal, 2.0);
    QCOMPARE(plot.referenceLineWidth(QStringLiteral("before")), 1.0);
    QCOMPARE(plot.referenceLineWidth(QStringLiteral("after")), 1.0);
}

void TestPlotWidget::barsCanBePaintedOverReferenceLines()
{
    auto barsAfterLines = [](const PlotWidget &plot) {
        const QStringList order = plot.paintOrder();
        return order.indexOf(QStringLiteral("bars")) > order.indexOf(QStringLiteral("early"))
            && order.indexOf(QStringLiteral("bars")) > order.indexOf(QStringLiteral("late"));
    };
    PlotWidget lines(QStringLiteral("linesOnTop"));
    lines.addSeries(QStringLiteral("bars"), SeriesStyle::Histogram);
    lines.setReferenceLine(QStringLiteral("early"), Qt::Vertical, 1.0);
    lines.setReferenceLine(QStringLiteral("late"), Qt::Vertical, 2.0);
    QVERIFY(!lines.barsOverReferenceLines());
    QVERIFY2(!barsAfterLines(lines), qPrintable(lines.paintOrder().join(QStringLiteral(", "))));

    PlotWidget bars(QStringLiteral("barsOnTop"));
    bars.setBarsOverReferenceLines(true);
    bars.addSeries(QStringLiteral("bars"), SeriesStyle::Histogram);
    bars.setReferenceLine(QStringLiteral("early"), Qt::Vertical, 1.0);
    QVERIFY(bars.setHistogram(QStringLiteral("bars"), {0.0, 1.0, 2.0}, {3.0, 4.0}).hasValue());
    bars.setReferenceLine(QStringLiteral("late"), Qt::Vertical, 2.0); // added after the bars
    QVERIFY2(barsAfterLines(bars), qPrintable(bars.paintOrder().join(QStringLiteral(", "))));
    QCOMPARE(bars.seriesData(QStringLiteral("bars")).size(), 8); // re-stacking kept the bars
}

void TestPlotWidget::tickLabelsKeepTheirGap()
{
    // Ticks every 0.1 over ±0.575 in 200 px: labels "-0.5" … "0.5" would all but touch.
    constexpr double kGap = 12.0;
    auto makePlot = [](const QString &name, double gap) {
        auto plot = std::make_unique<PlotWidget>(name);
        plot->setAxisTitles(QStringLiteral("Mx (N·m)"), QString());
        plot->setXRange(-0.575, 0.575);
        plot->setYRange(0.0, 300.0);
        plot->setTickInterval(Qt::Horizontal, 0.1);
        plot->setMinTickLabelGap(Qt::Horizontal, gap);
        plot->resize(200, 180);
        plot->show();
        return plot;
    };
    auto minGap = [](const QList<PlotWidget::DrawnLabel> &labels) {
        double gap = std::numeric_limits<double>::infinity();
        for (qsizetype i = 1; i < labels.size(); ++i)
            gap = std::min(gap, labels[i].rect.left() - labels[i - 1].rect.right());
        return gap;
    };
    auto asked = makePlot(QStringLiteral("asked"), 0.0);
    auto spaced = makePlot(QStringLiteral("spaced"), kGap);
    QVERIFY(QTest::qWaitForWindowExposed(spaced.get()));
    QTRY_VERIFY_WITH_TIMEOUT(spaced->drawnTickLabels(Qt::Horizontal).size() >= 3, 5000);
    QCOMPARE(asked->tickInterval(Qt::Horizontal), 0.1); // no gap asked: the interval as set
    QVERIFY(spaced->tickInterval(Qt::Horizontal) > 0.1);
    const auto labels = spaced->drawnTickLabels(Qt::Horizontal);
    QStringList texts;
    for (const auto &l : labels)
        texts << l.text;
    // Round ticks, 0 among them, and the labels apart by the gap (the drawn boxes have a margin).
    QVERIFY2(texts.contains(QStringLiteral("0.0")) || texts.contains(QStringLiteral("0")),
             qPrintable(texts.join(QLatin1Char(' '))));
    QVERIFY2(minGap(labels) >= kGap / 2, qPrintable(texts.join(QLatin1Char(' '))));
    // Wider, the interval steps back down towards the one asked for.
    const double narrow = spaced->tickInterval(Qt::Horizontal);
    spaced->resize(1000, 180);
    QTRY_VERIFY_WITH_TIMEOUT(spaced->tickInterval(Qt::Horizontal) < narrow, 5000);
    QTRY_VERIFY_WITH_TIMEOUT(minGap(spaced->drawnTickLabels(Qt::Horizontal)) >= kGap / 2, 5000);
}

void TestPlotWidget::drawnLegendShowsWhatIsCut()
{
    PlotWidget plot(QStringLiteral("legend"));
    for (const char *name : {"A rather long series name", "Another long series name", "Third"})
        plot.addSeries(QString::fromLatin1(name), SeriesStyle::Scatter);
    plot.setSeriesData(QStringLiteral("Third"), {{0.0, 0.0}, {1.0, 1.0}});
    plot.resize(180, 200);
    plot.show();
    QVERIFY(QTest::qWaitForWindowExposed(&plot));
    QTRY_VERIFY_WITH_TIMEOUT(plot.drawnLegendTexts().join(QString()).contains(QStringLiteral("...")), 5000);
    plot.resize(900, 300);
    QTRY_COMPARE_WITH_TIMEOUT(
        plot.drawnLegendTexts(),
        QStringList({QStringLiteral("A rather long series name"), QStringLiteral("Another long series name"),
                     QStringLiteral("Third")}),
        5000);
    plot.setSeriesVisible(QStringLiteral("Third"), false);
    QTRY_COMPARE_WITH_TIMEOUT(plot.drawnLegendTexts().size(), 2, 5000);
    // Out of the legend, on the plot: showing the series again or re-stacking it (a new
    // reference line) does not bring the entry back.
    plot.setSeriesInLegend(QStringLiteral("Another long series name"), false);
    plot.setSeriesVisible(QStringLiteral("Another long series name"), true);
    plot.setReferenceLine(QStringLiteral("band"), Qt::Horizontal, 0.5, {}, QStringLiteral("Band"));
    QTRY_COMPARE_WITH_TIMEOUT(
        plot.drawnLegendTexts(),
        QStringList({QStringLiteral("Band"), QStringLiteral("A rather long series name")}), 5000);
}

void TestPlotWidget::legendInsideHasRoomForEveryEntry()
{
    const QStringList names = {QStringLiteral("Fit"), QStringLiteral("Loading"), QStringLiteral("Unloading"),
                               QStringLiteral("Excluded")};
    PlotWidget plot(QStringLiteral("inside"));
    for (const QString &name : names)
        plot.addSeries(name, SeriesStyle::Scatter);
    plot.addSeries(QStringLiteral("Outliers"), SeriesStyle::Outlier);
    plot.setXRange(0.0, 300.0);
    plot.setYRange(0.0, 1.2);
    plot.resize(266, 360); // a row under the plot cuts these five
    plot.show();
    QVERIFY(QTest::qWaitForWindowExposed(&plot));
    QTRY_VERIFY_WITH_TIMEOUT(plot.drawnLegendTexts().join(QString()).contains(QStringLiteral("...")), 5000);
    plot.setLegendInside(Qt::AlignTop | Qt::AlignLeft);
    QCOMPARE(plot.legendInside(), Qt::AlignTop | Qt::AlignLeft);
    QTRY_COMPARE_WITH_TIMEOUT(plot.drawnLegendTexts(), names + QStringList {QStringLiteral("Outliers")},
                              5000);
    // Fewer entries, a shorter column: still every one whole.
    plot.setSeriesVisible(QStringLiteral("Unloading"), false);
    QTRY_COMPARE_WITH_TIMEOUT(plot.drawnLegendTexts().size(), 4, 5000);
    QVERIFY(!plot.drawnLegendTexts().join(QString()).contains(QStringLiteral("...")));
    plot.setLegendInside({});
    QCOMPARE(plot.legendInside(), Qt::Alignment());
}

QTEST_MAIN(TestPlotWidget)
#include "tst_plotwidget.moc"
