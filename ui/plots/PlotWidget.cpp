#include "ui/plots/PlotWidget.h"

#include "ui/plots/LineDecimator.h"

#include <QAreaSeries>
#include <QChart>
#include <QChartView>
#include <QFile>
#include <QFileInfo>
#include <QFontMetricsF>
#include <QGraphicsLayout>
#include <QGraphicsScene>
#include <QGraphicsTextItem>
#include <QLegend>
#include <QLegendMarker>
#include <QLineSeries>
#include <QPainter>
#include <QPixmap>
#include <QScatterSeries>
#include <QSvgGenerator>
#include <QVBoxLayout>
#include <QValueAxis>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <tuple>

namespace sc::ui::plots {

namespace {

using calibration::Expected;
using calibration::makeError;

// A colour-blind friendly categorical palette (Okabe–Ito), so that series stay apart in print.
// Its yellow is left out: on white it is all but invisible, worst of all over a dashed reference
// line. The paler orange and sky blue come last, when the strong colours are taken.
const QColor kPalette[]
    = {QColor(0x00, 0x72, 0xB2), QColor(0xD5, 0x5E, 0x00), QColor(0x00, 0x9E, 0x73), QColor(0xCC, 0x79, 0xA7),
       QColor(0x00, 0x00, 0x00), QColor(0xE6, 0x9F, 0x00), QColor(0x56, 0xB4, 0xE9)};
constexpr int kPaletteSize = int(sizeof(kPalette) / sizeof(kPalette[0]));
const QColor kOutlierColor(0xD0, 0x10, 0x10);
const QColor kReferenceColor(0x70, 0x70, 0x70);

constexpr double kLineWidth = 1.5;
constexpr double kScatterSize = 8.0;
constexpr double kOutlierSize = 15.0;
constexpr double kMinPointSize = 10.0;
constexpr int kMinViewWidth = 160;
constexpr int kMinViewHeight = 120;
// Before the chart has been laid out its plot area is empty; decimate for a typical width.
constexpr int kFallbackColumns = 640;
// Enough steps to get from any interval asked for to one tick over the whole plot.
constexpr int kMaxTickWidenings = 24;
// A legend inside the plot area: off the axes, over a see-through white that keeps grid lines
// and data under it visible.
constexpr double kLegendInsetPx = 6.0;
const QColor kInsideLegendFill(255, 255, 255, 215);
const QColor kInsideLegendBorder(0xC0, 0xC0, 0xC0);

struct SeriesEntry
{
    SeriesStyle style = SeriesStyle::Line;
    QColor colour;
    bool inLegend = true;
    QXYSeries *xy = nullptr; // Line, Scatter, Outlier
    // Line: the pieces after the first of a series with gaps, created when first needed and
    // kept (cleared) so that a live plot does not create series at every update.
    std::vector<QLineSeries *> pieces;
    QList<QList<QPointF>> segments; // Line: as given, one list per piece
    QAreaSeries *area = nullptr; // Histogram
    QLineSeries *upper = nullptr; // Histogram outline
    QLineSeries *lower = nullptr; // Histogram baseline
    QList<QPointF> raw; // as given (histogram: the outline)
    QList<double> edges; // histogram only
    QList<double> counts; // histogram only
};

struct ReferenceLine
{
    Qt::Orientation orientation = Qt::Horizontal;
    double value = 0.0;
    QLineSeries *series = nullptr;
};

/// Ticks at multiples of an interval (setTickInterval), widened to keep their labels apart.
struct DynamicTicks
{
    double asked = 0.0; // 0: the axis has fixed ticks
    double minGapPx = 0.0;
};

struct Bounds
{
    double x0 = std::numeric_limits<double>::infinity();
    double x1 = -std::numeric_limits<double>::infinity();
    double y0 = std::numeric_limits<double>::infinity();
    double y1 = -std::numeric_limits<double>::infinity();

    void addX(double x)
    {
        if (std::isfinite(x)) {
            x0 = std::min(x0, x);
            x1 = std::max(x1, x);
        }
    }
    void addY(double y)
    {
        if (std::isfinite(y)) {
            y0 = std::min(y0, y);
            y1 = std::max(y1, y);
        }
    }
    void add(const QPointF &p)
    {
        if (std::isfinite(p.x()) && std::isfinite(p.y())) {
            addX(p.x());
            addY(p.y());
        }
    }
    bool hasX() const { return x0 <= x1; }
    bool hasY() const { return y0 <= y1; }
};

/// The legend swatch of outlier markers: the see-through fill of the marker on the plot (its
/// red outline is the marker's pen).
QBrush legendBrushFor(const QColor &c)
{
    QColor fill = c;
    fill.setAlpha(50);
    return QBrush(fill);
}

/// Widens an empty or zero-width span so that the axis stays usable, then adds the margin.
void padSpan(double &lo, double &hi, double marginFraction)
{
    if (hi - lo <= 0.0) {
        const double half = std::abs(lo) > 0.0 ? std::abs(lo) * 0.1 : 1.0;
        lo -= half;
        hi += half;
        return;
    }
    const double margin = (hi - lo) * std::max(0.0, marginFraction);
    lo -= margin;
    hi += margin;
}

/// Rounds a span outwards to a 1-2-5 step of at most @p intervals intervals, so that tick labels
/// read well; with @p integer the step is a whole number (counts). Returns the step.
double niceSpan(double &lo, double &hi, int intervals = 6, bool integer = false)
{
    const double span = hi - lo;
    if (!(span > 0.0) || !std::isfinite(span))
        return 0.0;
    const double raw = span / std::max(1, intervals);
    const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
    double step = magnitude;
    for (double m : {1.0, 2.0, 2.5, 5.0, 10.0}) {
        step = m * magnitude;
        if (integer && std::abs(step - std::round(step)) > 1e-9)
            continue; // 2.5 below 10, any fraction below 1
        // The outward rounding may add an interval at each end: check what it really gives.
        const double l = std::floor(lo / step + 1e-9) * step;
        const double h = std::ceil(hi / step - 1e-9) * step;
        if (step >= raw && std::lround((h - l) / step) <= std::max(1, intervals))
            break;
    }
    if (integer)
        step = std::max(1.0, std::round(step));
    // A small tolerance keeps a bound that is already on a step where it is.
    lo = std::floor(lo / step + 1e-9) * step;
    hi = std::ceil(hi / step - 1e-9) * step;
    return step;
}

/// A label format with as many decimals as @p step needs (none for whole steps), so that 5, 10,
/// 15 do not read 5.0, 10.0, 15.0 and 2.5 is not rounded to 3.
QString labelFormatFor(double step)
{
    int decimals = 0;
    while (decimals < 6
           && std::abs(step * std::pow(10.0, decimals) - std::round(step * std::pow(10.0, decimals)))
               > 1e-6 * std::pow(10.0, decimals))
        ++decimals;
    return QStringLiteral("%.%1f").arg(decimals);
}

} // namespace

struct PlotWidget::Private
{
    QChart *chart = nullptr;
    QChartView *view = nullptr;
    QValueAxis *xAxis = nullptr;
    QValueAxis *yAxis = nullptr;
    std::map<QString, SeriesEntry> series;
    QStringList order;
    std::map<QString, ReferenceLine> references;
    bool autoRange = false;
    bool integerX = false;
    bool integerY = false;
    int nextColour = 0;
    int lastColumns = 0;
    double lineWidth = kLineWidth;
    bool barsOverReferenceLines = false;
    Qt::Alignment legendCorner; // empty: the legend is a row under the plot
    QMarginsF defaultPadding; // the chart layout's own, restored by setCompact(false)
    DynamicTicks xTicks;
    DynamicTicks yTicks;

    void attach(QAbstractSeries *s)
    {
        chart->addSeries(s);
        s->attachAxis(xAxis);
        s->attachAxis(yAxis);
    }

    QAbstractSeries *main(const SeriesEntry &e) const
    {
        return e.xy ? static_cast<QAbstractSeries *>(e.xy) : e.area;
    }

    void hideLegendMarker(QAbstractSeries *s)
    {
        for (QLegendMarker *marker : chart->legend()->markers(s))
            marker->setVisible(false);
    }

    Bounds dataBounds() const
    {
        Bounds b;
        for (const auto &[name, entry] : series) {
            const bool visible = entry.xy ? entry.xy->isVisible() : (entry.area && entry.area->isVisible());
            if (!visible)
                continue;
            for (const QPointF &p : entry.raw)
                b.add(p);
        }
        for (const auto &[name, ref] : references)
            (ref.orientation == Qt::Horizontal) ? b.addY(ref.value) : b.addX(ref.value);
        return b;
    }
};

PlotWidget::PlotWidget(const QString &objectName, QWidget *parent)
    : QWidget(parent)
    , d(std::make_unique<Private>())
{
    setObjectName(objectName);

    d->chart = new QChart;
    d->chart->setAnimationOptions(QChart::NoAnimation); // live data: animations only lag
    d->chart->setBackgroundRoundness(0);
    d->chart->setMargins(QMargins(4, 4, 4, 4));
    d->chart->legend()->setAlignment(Qt::AlignBottom);
    {
        qreal l = 0, t = 0, r = 0, b = 0;
        d->chart->layout()->getContentsMargins(&l, &t, &r, &b);
        d->defaultPadding = QMarginsF(l, t, r, b);
    }

    QFont base = font();
    if (base.pointSizeF() < kMinPointSize)
        base.setPointSizeF(kMinPointSize);
    QFont titleFont = base;
    titleFont.setBold(true);
    titleFont.setPointSizeF(base.pointSizeF() + 1.0);
    d->chart->setTitleFont(titleFont);
    d->chart->legend()->setFont(base);

    d->xAxis = new QValueAxis;
    d->yAxis = new QValueAxis;
    for (QValueAxis *axis : {d->xAxis, d->yAxis}) {
        axis->setLabelsFont(base);
        axis->setTitleFont(base);
        axis->setRange(0.0, 1.0);
    }
    d->xAxis->setObjectName(objectName + QStringLiteral("XAxis"));
    d->yAxis->setObjectName(objectName + QStringLiteral("YAxis"));
    d->chart->addAxis(d->xAxis, Qt::AlignBottom);
    d->chart->addAxis(d->yAxis, Qt::AlignLeft);

    d->view = new QChartView(d->chart, this); // the view owns the chart
    d->view->setObjectName(objectName + QStringLiteral("View"));
    d->view->setRenderHint(QPainter::Antialiasing);
    // Small: a panel sets the minimum its plots need (three across beside a form need less than
    // one alone); this only keeps the chart drawable.
    d->view->setMinimumSize(kMinViewWidth, kMinViewHeight);

    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(d->view);

    // The decimation width follows the plot area, which the chart lays out after a resize.
    connect(d->chart, &QChart::plotAreaChanged, this, [this](const QRectF &) {
        updateDynamicTicks(); // how many labels fit depends on the size too
        placeLegend();
        if (plotColumns() != d->lastColumns)
            refreshAllDisplayed();
    });
}

PlotWidget::~PlotWidget() = default;

QString PlotWidget::axisTitle(const QString &quantity, const QString &unit)
{
    if (unit.isEmpty())
        return quantity;
    return quantity + QStringLiteral(" (") + unit + QLatin1Char(')');
}

void PlotWidget::setTitle(const QString &title)
{
    d->chart->setTitle(title);
}

QString PlotWidget::title() const
{
    return d->chart->title();
}

void PlotWidget::setAxisTitles(const QString &xTitle, const QString &yTitle)
{
    d->xAxis->setTitleText(xTitle);
    d->yAxis->setTitleText(yTitle);
}

QString PlotWidget::xAxisTitle() const
{
    return d->xAxis->titleText();
}

QString PlotWidget::yAxisTitle() const
{
    return d->yAxis->titleText();
}

void PlotWidget::setXRange(double min, double max)
{
    if (!(max > min) || !std::isfinite(min) || !std::isfinite(max))
        return;
    d->autoRange = false;
    applyRanges(min, max, yMin(), yMax());
}

void PlotWidget::setYRange(double min, double max)
{
    if (!(max > min) || !std::isfinite(min) || !std::isfinite(max))
        return;
    d->autoRange = false;
    applyRanges(xMin(), xMax(), min, max);
}

double PlotWidget::xMin() const
{
    return d->xAxis->min();
}

double PlotWidget::xMax() const
{
    return d->xAxis->max();
}

double PlotWidget::yMin() const
{
    return d->yAxis->min();
}

double PlotWidget::yMax() const
{
    return d->yAxis->max();
}

void PlotWidget::setAutoRange(bool on)
{
    d->autoRange = on;
    if (on)
        fitRangesToData();
}

bool PlotWidget::autoRange() const
{
    return d->autoRange;
}

void PlotWidget::fitRangesToData(double marginFraction, bool niceNumbers)
{
    const Bounds b = d->dataBounds();
    double x0 = xMin(), x1 = xMax(), y0 = yMin(), y1 = yMax();
    // A margin never pushes an axis across zero when the data stays on one side of it.
    auto keepSign = [](double dataLo, double dataHi, double &lo, double &hi) {
        if (dataLo >= 0.0 && lo < 0.0)
            lo = 0.0;
        if (dataHi <= 0.0 && hi > 0.0)
            hi = 0.0;
    };
    if (b.hasX()) {
        x0 = b.x0;
        x1 = b.x1;
        padSpan(x0, x1, marginFraction);
        if (b.x1 > b.x0)
            keepSign(b.x0, b.x1, x0, x1);
    }
    if (b.hasY()) {
        y0 = b.y0;
        y1 = b.y1;
        padSpan(y0, y1, marginFraction);
        if (b.y1 > b.y0)
            keepSign(b.y0, b.y1, y0, y1);
    }
    if (niceNumbers) {
        for (auto [axis, lo, hi, integer] :
             {std::tuple {d->xAxis, &x0, &x1, d->integerX}, std::tuple {d->yAxis, &y0, &y1, d->integerY}}) {
            if (const double step = niceSpan(*lo, *hi, 6, integer); step > 0.0) {
                axis->setTickType(QValueAxis::TicksFixed);
                axis->setTickCount(int(std::lround((*hi - *lo) / step)) + 1);
                axis->setLabelFormat(labelFormatFor(step));
            }
        }
    }
    applyRanges(x0, x1, y0, y1);
}

void PlotWidget::setNiceXRange(double min, double max, int maxIntervals)
{
    applyNiceRange(Qt::Horizontal, min, max, maxIntervals);
}

void PlotWidget::setNiceYRange(double min, double max, int maxIntervals)
{
    applyNiceRange(Qt::Vertical, min, max, maxIntervals);
}

void PlotWidget::applyNiceRange(Qt::Orientation axis, double min, double max, int maxIntervals)
{
    if (!(max > min) || !std::isfinite(min) || !std::isfinite(max))
        return;
    const bool horizontal = axis == Qt::Horizontal;
    const double step = niceSpan(min, max, maxIntervals, horizontal ? d->integerX : d->integerY);
    QValueAxis *a = horizontal ? d->xAxis : d->yAxis;
    if (step > 0.0) {
        a->setTickType(QValueAxis::TicksFixed);
        a->setTickCount(int(std::lround((max - min) / step)) + 1);
        a->setLabelFormat(labelFormatFor(step));
    }
    horizontal ? setXRange(min, max) : setYRange(min, max);
}

void PlotWidget::setTickInterval(Qt::Orientation axis, double interval)
{
    if (!(interval > 0.0) || !std::isfinite(interval))
        return;
    QValueAxis *a = axis == Qt::Horizontal ? d->xAxis : d->yAxis;
    a->setTickType(QValueAxis::TicksDynamic);
    a->setTickAnchor(0.0);
    a->setTickInterval(interval);
    a->setLabelFormat(labelFormatFor(interval));
    (axis == Qt::Horizontal ? d->xTicks : d->yTicks).asked = interval;
    updateDynamicTicks();
}

void PlotWidget::setMinTickLabelGap(Qt::Orientation axis, double px)
{
    (axis == Qt::Horizontal ? d->xTicks : d->yTicks).minGapPx = std::isfinite(px) ? std::max(0.0, px) : 0.0;
    updateDynamicTicks();
}

double PlotWidget::tickInterval(Qt::Orientation axis) const
{
    const QValueAxis *a = axis == Qt::Horizontal ? d->xAxis : d->yAxis;
    return a->tickType() == QValueAxis::TicksDynamic ? a->tickInterval() : 0.0;
}

void PlotWidget::updateDynamicTicks()
{
    const QRectF area = d->chart->plotArea();
    for (auto [axis, ticks, horizontal] :
         {std::tuple {d->xAxis, &d->xTicks, true}, std::tuple {d->yAxis, &d->yTicks, false}}) {
        if (!(ticks->asked > 0.0) || axis->tickType() != QValueAxis::TicksDynamic)
            continue;
        const double lo = axis->min(), hi = axis->max();
        const double lengthPx = horizontal ? area.width() : area.height();
        double step = ticks->asked;
        // Before the first layout there is no plot area to measure: the interval asked for.
        if (ticks->minGapPx > 0.0 && lengthPx >= 2.0 && hi > lo) {
            const QFontMetricsF metrics(axis->labelsFont());
            const double pxPerUnit = lengthPx / (hi - lo);
            for (int i = 0; i < kMaxTickWidenings; ++i) {
                // Neighbours are centred on their ticks: half of each, at most the widest label.
                double labelPx = metrics.height();
                if (horizontal) {
                    const QByteArray format = labelFormatFor(step).toLatin1();
                    labelPx = 0.0;
                    for (double k = std::ceil(lo / step - 1e-9); k <= std::floor(hi / step + 1e-9); k += 1.0)
                        labelPx = std::max(
                            labelPx,
                            metrics.horizontalAdvance(QString::asprintf(format.constData(), k * step)));
                }
                if (step * pxPerUnit >= labelPx + ticks->minGapPx)
                    break;
                step = niceStep(step * (1.0 + 1e-6));
            }
        }
        if (axis->tickInterval() != step) {
            axis->setTickInterval(step);
            axis->setLabelFormat(labelFormatFor(step));
        }
    }
}

double PlotWidget::niceStep(double rough)
{
    if (!(rough > 0.0) || !std::isfinite(rough))
        return 0.0;
    const double magnitude = std::pow(10.0, std::floor(std::log10(rough)));
    for (double m : {1.0, 2.0, 2.5, 5.0})
        if (m * magnitude >= rough * (1.0 - 1e-9))
            return m * magnitude;
    return 10.0 * magnitude;
}

void PlotWidget::setIntegerTicks(Qt::Orientation axis, bool on)
{
    (axis == Qt::Horizontal ? d->integerX : d->integerY) = on;
}

QString PlotWidget::labelFormat(Qt::Orientation axis) const
{
    return (axis == Qt::Horizontal ? d->xAxis : d->yAxis)->labelFormat();
}

int PlotWidget::tickCount(Qt::Orientation axis) const
{
    return (axis == Qt::Horizontal ? d->xAxis : d->yAxis)->tickCount();
}

void PlotWidget::applyRanges(double x0, double x1, double y0, double y1)
{
    const bool xChanged = x0 != xMin() || x1 != xMax();
    const bool yChanged = y0 != yMin() || y1 != yMax();
    if (!xChanged && !yChanged)
        return;
    d->xAxis->setRange(x0, x1);
    d->yAxis->setRange(y0, y1);
    refreshReferenceLines();
    updateDynamicTicks();
    if (xChanged)
        refreshAllDisplayed(); // decimation depends on the visible x range
    Q_EMIT rangesChanged();
}

void PlotWidget::setLegendVisible(bool visible)
{
    d->chart->legend()->setVisible(visible);
}

void PlotWidget::setLegendInside(Qt::Alignment corner)
{
    QLegend *legend = d->chart->legend();
    d->legendCorner = corner & (Qt::AlignLeft | Qt::AlignRight | Qt::AlignTop | Qt::AlignBottom);
    if (!d->legendCorner) {
        legend->setBackgroundVisible(false);
        legend->setAlignment(Qt::AlignBottom);
        legend->attachToChart();
        return;
    }
    legend->detachFromChart();
    legend->setAlignment(Qt::AlignLeft); // entries one under the other
    legend->setBackgroundVisible(true);
    legend->setBrush(kInsideLegendFill);
    legend->setPen(QPen(kInsideLegendBorder, 1.0));
    placeLegend();
}

Qt::Alignment PlotWidget::legendInside() const
{
    return d->legendCorner;
}

void PlotWidget::placeLegend()
{
    if (!d->legendCorner)
        return;
    QLegend *legend = d->chart->legend();
    const QRectF area = d->chart->plotArea();
    if (area.width() < 2.0 || area.height() < 2.0)
        return; // placed once the chart has been laid out
    // A detached legend fills the rectangle it is given column by column, and its own size hint
    // counts each entry as high as its text only: given that, it puts every entry in a column of
    // its own. Measure the entries as drawn (each text sits in its entry's item) instead.
    const QFontMetricsF metrics(legend->font());
    double rowHeight = metrics.height() + 9.0; // before the first layout: text, swatch margins
    double rowWidth = 0.0;
    int rows = 0;
    for (QLegendMarker *marker : legend->markers()) {
        if (marker->isVisible()) {
            ++rows;
            rowWidth = std::max(rowWidth, metrics.horizontalAdvance(marker->label()) + 2.0 * rowHeight);
        }
    }
    for (QGraphicsItem *item : d->chart->scene()->items()) {
        const auto *text = dynamic_cast<const QGraphicsTextItem *>(item);
        if (text && text->parentItem() && legend->isAncestorOf(text) && text->isVisible()) {
            rowHeight = std::max(rowHeight, text->parentItem()->boundingRect().height());
            rowWidth = std::max(rowWidth, text->parentItem()->boundingRect().width());
        }
    }
    qreal left = 0, top = 0, right = 0, bottom = 0;
    legend->layout()->getContentsMargins(&left, &top, &right, &bottom);
    const QSizeF size = QSizeF(rowWidth + left + right, rows * rowHeight + top + bottom)
                            .boundedTo(area.size() - QSizeF(2 * kLegendInsetPx, 2 * kLegendInsetPx));
    const double x = d->legendCorner & Qt::AlignRight ? area.right() - kLegendInsetPx - size.width()
                                                      : area.left() + kLegendInsetPx;
    const double y = d->legendCorner & Qt::AlignBottom ? area.bottom() - kLegendInsetPx - size.height()
                                                       : area.top() + kLegendInsetPx;
    legend->setGeometry(QRectF(QPointF(x, y), size));
    legend->update();
}

QStringList PlotWidget::drawnLegendTexts() const
{
    QLegend *legend = d->chart->legend();
    if (!legend->isVisible() || !d->chart->scene())
        return {};
    std::vector<std::pair<QPointF, QString>> found;
    // The legend clips its entries to its frame: one outside it is cut too, however it is spelt.
    const QRectF frame = legend->mapRectToScene(legend->rect()).adjusted(-1.0, -1.0, 1.0, 1.0);
    for (QGraphicsItem *item : d->chart->scene()->items()) {
        const auto *text = dynamic_cast<const QGraphicsTextItem *>(item);
        if (text && text->isVisible() && legend->isAncestorOf(text) && !text->toPlainText().isEmpty()) {
            const QRectF r = text->sceneBoundingRect();
            found.emplace_back(r.topLeft(),
                               text->toPlainText() + (frame.contains(r) ? QString() : QStringLiteral("...")));
        }
    }
    // Reading order: rows top to bottom, entries left to right.
    std::sort(found.begin(), found.end(), [](const auto &a, const auto &b) {
        return std::tuple(std::lround(a.first.y()), a.first.x())
            < std::tuple(std::lround(b.first.y()), b.first.x());
    });
    QStringList out;
    for (const auto &[pos, text] : found)
        out << text;
    return out;
}

QList<PlotWidget::DrawnLabel> PlotWidget::drawnTickLabels(Qt::Orientation axis) const
{
    if (!d->chart->scene())
        return {};
    const QRectF area = d->chart->mapRectToScene(d->chart->plotArea());
    QList<DrawnLabel> out;
    for (QGraphicsItem *item : d->chart->scene()->items()) {
        const auto *text = dynamic_cast<const QGraphicsTextItem *>(item);
        if (!text || !text->isVisible() || d->chart->legend()->isAncestorOf(text))
            continue;
        // Tick labels are the numbers beside the plot area; titles are words.
        bool number = false;
        text->toPlainText().toDouble(&number);
        if (!number)
            continue;
        const QRectF r = text->sceneBoundingRect();
        const bool below = r.top() >= area.bottom() - 1.0 && r.center().x() >= area.left() - r.width()
            && r.center().x() <= area.right() + r.width();
        const bool left = r.right() <= area.left() + 1.0 && r.center().y() >= area.top() - r.height()
            && r.center().y() <= area.bottom() + r.height();
        if (axis == Qt::Horizontal ? !below : !left)
            continue;
        const QRect inView = d->view->mapFromScene(r).boundingRect();
        out << DrawnLabel {text->toPlainText(),
                           QRectF(d->view->mapTo(this, inView.topLeft()), inView.size())};
    }
    std::sort(out.begin(), out.end(), [axis](const DrawnLabel &a, const DrawnLabel &b) {
        return axis == Qt::Horizontal ? a.rect.center().x() < b.rect.center().x()
                                      : a.rect.center().y() > b.rect.center().y();
    });
    return out;
}

void PlotWidget::setCompact(bool on)
{
    // The chart's own layout pads the background by several pixels on every side by default.
    const QMarginsF padding = on ? QMarginsF() : d->defaultPadding;
    d->chart->layout()->setContentsMargins(padding.left(), padding.top(), padding.right(), padding.bottom());
    d->chart->setMargins(on ? QMargins(2, 2, 2, 2) : QMargins(4, 4, 4, 4));
}

void PlotWidget::setBarsOverReferenceLines(bool on)
{
    d->barsOverReferenceLines = on;
    raiseDataSeries();
}

bool PlotWidget::barsOverReferenceLines() const
{
    return d->barsOverReferenceLines;
}

QColor PlotWidget::paletteColour(int index)
{
    return kPalette[((index % kPaletteSize) + kPaletteSize) % kPaletteSize];
}

bool PlotWidget::addSeries(const QString &name, SeriesStyle style, const QColor &color)
{
    if (d->series.count(name) || d->references.count(name))
        return false;
    QColor c = color;
    if (!c.isValid())
        c = style == SeriesStyle::Outlier ? kOutlierColor : paletteColour(d->nextColour++);

    SeriesEntry entry;
    entry.style = style;
    entry.colour = c;
    switch (style) {
    case SeriesStyle::Line: {
        auto *line = new QLineSeries;
        QPen pen(c, d->lineWidth);
        pen.setCosmetic(true);
        line->setPen(pen);
        entry.xy = line;
        break;
    }
    case SeriesStyle::Scatter: {
        auto *scatter = new QScatterSeries;
        scatter->setMarkerShape(QScatterSeries::MarkerShapeCircle);
        scatter->setMarkerSize(kScatterSize);
        scatter->setColor(c);
        scatter->setBorderColor(c.darker(130));
        entry.xy = scatter;
        break;
    }
    case SeriesStyle::Outlier: {
        auto *scatter = new QScatterSeries;
        scatter->setMarkerShape(QScatterSeries::MarkerShapeRectangle);
        scatter->setMarkerSize(kOutlierSize);
        QColor fill = c;
        fill.setAlpha(50); // see-through, so that the point under the marker stays visible
        scatter->setBrush(fill);
        scatter->setPen(QPen(c, 2.0));
        entry.xy = scatter;
        break;
    }
    case SeriesStyle::Histogram: {
        entry.upper = new QLineSeries;
        entry.lower = new QLineSeries;
        entry.area = new QAreaSeries(entry.upper, entry.lower);
        entry.upper->setParent(entry.area);
        entry.lower->setParent(entry.area);
        QColor fill = c;
        fill.setAlpha(160);
        entry.area->setBrush(fill);
        entry.area->setPen(QPen(c.darker(140), 1.0));
        break;
    }
    }
    QAbstractSeries *s = entry.xy ? static_cast<QAbstractSeries *>(entry.xy) : entry.area;
    s->setName(name);
    s->setObjectName(name);
    d->attach(s);
    if (style == SeriesStyle::Outlier) {
        // The default legend marker is a filled square of the brush, which is all but white
        // here: draw it like the marker on the plot, a red outline round a pale fill.
        for (QLegendMarker *marker : d->chart->legend()->markers(s)) {
            marker->setPen(QPen(c, 2.0));
            marker->setBrush(legendBrushFor(c));
        }
    }
    d->series.emplace(name, entry);
    d->order << name;
    return true;
}

QColor PlotWidget::seriesColour(const QString &name) const
{
    auto it = d->series.find(name);
    return it == d->series.end() ? QColor() : it->second.colour;
}

QBrush PlotWidget::legendBrush(const QString &name) const
{
    auto it = d->series.find(name);
    if (it == d->series.end())
        return {};
    const auto markers = d->chart->legend()->markers(d->main(it->second));
    return markers.isEmpty() ? QBrush() : markers.first()->brush();
}

QPen PlotWidget::legendPen(const QString &name) const
{
    auto it = d->series.find(name);
    if (it == d->series.end())
        return {};
    const auto markers = d->chart->legend()->markers(d->main(it->second));
    return markers.isEmpty() ? QPen() : markers.first()->pen();
}

void PlotWidget::setSeriesPenStyle(const QString &name, Qt::PenStyle style)
{
    auto it = d->series.find(name);
    if (it == d->series.end() || it->second.style != SeriesStyle::Line)
        return;
    QPen pen = it->second.xy->pen();
    pen.setStyle(style);
    it->second.xy->setPen(pen);
    for (QLineSeries *piece : it->second.pieces)
        piece->setPen(pen);
}

bool PlotWidget::hasSeries(const QString &name) const
{
    return d->series.count(name) > 0;
}

void PlotWidget::removeSeries(const QString &name)
{
    auto it = d->series.find(name);
    if (it == d->series.end())
        return;
    QAbstractSeries *s = d->main(it->second);
    d->chart->removeSeries(s);
    delete s;
    for (QLineSeries *piece : it->second.pieces) {
        d->chart->removeSeries(piece);
        delete piece;
    }
    d->series.erase(it);
    d->order.removeAll(name);
    // Series removed and added again (a panel switching what it compares) take the same colours
    // as the first time, instead of walking on through the palette.
    if (d->series.empty())
        d->nextColour = 0;
}

QStringList PlotWidget::seriesNames() const
{
    return d->order;
}

void PlotWidget::setSeriesVisible(const QString &name, bool visible)
{
    auto it = d->series.find(name);
    if (it == d->series.end())
        return;
    QAbstractSeries *s = d->main(it->second);
    s->setVisible(visible);
    for (QLegendMarker *marker : d->chart->legend()->markers(s))
        marker->setVisible(visible && it->second.inLegend);
    for (QLineSeries *piece : it->second.pieces)
        piece->setVisible(visible);
    placeLegend();
}

void PlotWidget::setSeriesInLegend(const QString &name, bool inLegend)
{
    auto it = d->series.find(name);
    if (it == d->series.end())
        return;
    it->second.inLegend = inLegend;
    QAbstractSeries *s = d->main(it->second);
    for (QLegendMarker *marker : d->chart->legend()->markers(s))
        marker->setVisible(s->isVisible() && inLegend);
    placeLegend();
}

void PlotWidget::setSeriesData(const QString &name, const QList<QPointF> &points)
{
    auto it = d->series.find(name);
    if (it == d->series.end() || it->second.style == SeriesStyle::Histogram)
        return;
    it->second.raw = points;
    it->second.segments = {points};
    if (d->autoRange) {
        const double x0 = xMin(), x1 = xMax();
        fitRangesToData();
        if (x0 != xMin() || x1 != xMax())
            return; // the range change re-decimated every series already
    }
    refreshDisplayed(name);
}

void PlotWidget::setSeriesSegments(const QString &name, const QList<QList<QPointF>> &segments)
{
    auto it = d->series.find(name);
    if (it == d->series.end() || it->second.style != SeriesStyle::Line)
        return;
    SeriesEntry &entry = it->second;
    entry.segments.clear();
    entry.raw.clear();
    for (const QList<QPointF> &segment : segments) {
        if (segment.isEmpty())
            continue;
        entry.segments << segment;
        entry.raw << segment;
    }
    if (d->autoRange) {
        const double x0 = xMin(), x1 = xMax();
        fitRangesToData();
        if (x0 != xMin() || x1 != xMax())
            return;
    }
    refreshDisplayed(name);
}

int PlotWidget::segmentCount(const QString &name) const
{
    auto it = d->series.find(name);
    if (it == d->series.end() || !it->second.xy)
        return 0;
    int n = it->second.xy->count() > 0 ? 1 : 0;
    for (const QLineSeries *piece : it->second.pieces)
        n += piece->count() > 0 ? 1 : 0;
    return n;
}

Expected<void> PlotWidget::setHistogram(const QString &name, const QList<double> &binEdges,
                                        const QList<double> &counts)
{
    auto it = d->series.find(name);
    if (it == d->series.end())
        return makeError(QStringLiteral("no such series"), {}, 0, name);
    if (it->second.style != SeriesStyle::Histogram)
        return makeError(QStringLiteral("the series is not a histogram"), {}, 0, name);
    if (!counts.isEmpty() && binEdges.size() != counts.size() + 1)
        return makeError(
            QStringLiteral("a histogram needs one more bin edge than counts (%1 edges, %2 counts)")
                .arg(binEdges.size())
                .arg(counts.size()),
            {}, 0, name);
    for (qsizetype i = 0; i < binEdges.size(); ++i) {
        if (!std::isfinite(binEdges[i]) || (i > 0 && binEdges[i] < binEdges[i - 1]))
            return makeError(QStringLiteral("bin edges must be finite and increasing (edge %1)").arg(i), {},
                             0, name);
    }
    for (double c : counts)
        if (!std::isfinite(c))
            return makeError(QStringLiteral("bar heights must be finite"), {}, 0, name);

    // Each bar drops to the baseline at its edges, so neighbouring bars stay visibly apart.
    QList<QPointF> outline;
    outline.reserve(counts.size() * 4);
    for (qsizetype i = 0; i < counts.size(); ++i) {
        outline << QPointF(binEdges[i], 0.0) << QPointF(binEdges[i], counts[i])
                << QPointF(binEdges[i + 1], counts[i]) << QPointF(binEdges[i + 1], 0.0);
    }
    it->second.edges = binEdges;
    it->second.counts = counts;
    it->second.raw = outline;
    it->second.upper->replace(outline);
    if (counts.isEmpty())
        it->second.lower->clear();
    else
        it->second.lower->replace({QPointF(binEdges.first(), 0.0), QPointF(binEdges.last(), 0.0)});
    if (d->autoRange)
        fitRangesToData();
    return {};
}

QList<QPointF> PlotWidget::seriesData(const QString &name) const
{
    auto it = d->series.find(name);
    return it == d->series.end() ? QList<QPointF> {} : it->second.raw;
}

QList<QPointF> PlotWidget::displayedData(const QString &name) const
{
    auto it = d->series.find(name);
    if (it == d->series.end())
        return {};
    if (!it->second.xy)
        return it->second.upper->points();
    QList<QPointF> out = it->second.xy->points();
    for (const QLineSeries *piece : it->second.pieces)
        out << piece->points();
    return out;
}

void PlotWidget::clearData()
{
    for (auto &[name, entry] : d->series) {
        entry.raw.clear();
        entry.segments.clear();
        for (QLineSeries *piece : entry.pieces)
            piece->clear();
        entry.edges.clear();
        entry.counts.clear();
        if (entry.xy)
            entry.xy->clear();
        if (entry.upper) {
            entry.upper->clear();
            entry.lower->clear();
        }
    }
}

void PlotWidget::setReferenceLine(const QString &name, Qt::Orientation orientation, double value,
                                  const QColor &color, const QString &label)
{
    if (d->series.count(name))
        return;
    auto it = d->references.find(name);
    if (it == d->references.end()) {
        ReferenceLine ref;
        ref.series = new QLineSeries;
        ref.series->setObjectName(name);
        d->attach(ref.series);
        it = d->references.emplace(name, ref).first;
        // Data on a reference line (a success rate of 1 on the line at 1) must stay visible.
        raiseDataSeries();
    }
    ReferenceLine &ref = it->second;
    ref.orientation = orientation;
    ref.value = value;
    // As wide as the data lines: a 1.5 px dash drawn aliased comes out 1 or 2 px depending on
    // where the line falls, so two thresholds of one plot would look different.
    QPen pen(color.isValid() ? color : kReferenceColor, d->lineWidth, Qt::DashLine);
    pen.setCosmetic(true);
    ref.series->setPen(pen);
    ref.series->setName(label.isEmpty() ? name : label);
    if (label.isEmpty())
        d->hideLegendMarker(ref.series);
    else
        for (QLegendMarker *marker : d->chart->legend()->markers(ref.series))
            marker->setVisible(true);
    if (d->autoRange)
        fitRangesToData();
    refreshReferenceLines();
    placeLegend();
}

void PlotWidget::removeReferenceLine(const QString &name)
{
    auto it = d->references.find(name);
    if (it == d->references.end())
        return;
    d->chart->removeSeries(it->second.series);
    delete it->second.series;
    d->references.erase(it);
}

bool PlotWidget::hasReferenceLine(const QString &name) const
{
    return d->references.count(name) > 0;
}

double PlotWidget::referenceLineWidth(const QString &name) const
{
    auto it = d->references.find(name);
    return it == d->references.end() ? 0.0 : it->second.series->pen().widthF();
}

QStringList PlotWidget::paintOrder() const
{
    // Items of one kind are painted in the order they were added to the chart.
    QStringList out;
    for (QAbstractSeries *s : d->chart->series())
        if (!s->objectName().isEmpty() && !out.contains(s->objectName()))
            out << s->objectName();
    return out;
}

void PlotWidget::raiseDataSeries()
{
    for (const QString &name : std::as_const(d->order)) {
        SeriesEntry &entry = d->series.at(name);
        if (entry.style == SeriesStyle::Histogram && !d->barsOverReferenceLines)
            continue; // bars are filled: by default the lines drawn on them stay on top
        QAbstractSeries *s = d->main(entry);
        const bool visible = s->isVisible();
        d->chart->removeSeries(s);
        d->attach(s);
        s->setVisible(visible);
        for (QLegendMarker *marker : d->chart->legend()->markers(s)) {
            marker->setVisible(visible && entry.inLegend);
            if (entry.style == SeriesStyle::Outlier) {
                marker->setPen(QPen(entry.colour, 2.0));
                marker->setBrush(legendBrushFor(entry.colour));
            }
        }
        for (QLineSeries *piece : entry.pieces) {
            d->chart->removeSeries(piece);
            d->attach(piece);
            d->hideLegendMarker(piece);
        }
    }
}

void PlotWidget::refreshReferenceLines()
{
    for (auto &[name, ref] : d->references) {
        if (ref.orientation == Qt::Horizontal)
            ref.series->replace({QPointF(xMin(), ref.value), QPointF(xMax(), ref.value)});
        else
            ref.series->replace({QPointF(ref.value, yMin()), QPointF(ref.value, yMax())});
    }
}

int PlotWidget::plotColumns() const
{
    const int width = int(std::floor(d->chart->plotArea().width()));
    return width >= 2 ? width : kFallbackColumns;
}

void PlotWidget::refreshDisplayed(const QString &name)
{
    auto it = d->series.find(name);
    if (it == d->series.end() || !it->second.xy)
        return;
    SeriesEntry &entry = it->second;
    if (entry.style != SeriesStyle::Line) {
        entry.xy->replace(entry.raw);
        return;
    }
    const int columns = plotColumns();
    const auto decimated = [&](qsizetype i) {
        return i < entry.segments.size() ? LineDecimator::minMax(entry.segments[i], xMin(), xMax(), columns)
                                         : QList<QPointF> {};
    };
    entry.xy->replace(decimated(0));
    for (qsizetype i = 1; i < std::max<qsizetype>(entry.segments.size(), qsizetype(entry.pieces.size()) + 1);
         ++i) {
        if (std::size_t(i - 1) >= entry.pieces.size()) {
            auto *piece = new QLineSeries;
            piece->setPen(entry.xy->pen());
            piece->setVisible(entry.xy->isVisible());
            piece->setObjectName(name);
            d->attach(piece);
            d->hideLegendMarker(piece);
            entry.pieces.push_back(piece);
        }
        entry.pieces[std::size_t(i - 1)]->replace(decimated(i));
    }
}

void PlotWidget::refreshAllDisplayed()
{
    d->lastColumns = plotColumns();
    for (const auto &[name, entry] : d->series)
        if (entry.style == SeriesStyle::Line)
            refreshDisplayed(name);
}

void PlotWidget::resizeEvent(QResizeEvent *event)
{
    QWidget::resizeEvent(event);
    // plotAreaChanged re-decimates once the chart has laid itself out for the new size.
}

void PlotWidget::setAntialiased(bool on)
{
    d->view->setRenderHint(QPainter::Antialiasing, on);
}

bool PlotWidget::antialiased() const
{
    return d->view->renderHints().testFlag(QPainter::Antialiasing);
}

double PlotWidget::lineWidth() const
{
    return d->lineWidth;
}

void PlotWidget::setLineWidth(double px)
{
    if (!(px > 0.0) || !std::isfinite(px))
        return;
    d->lineWidth = px;
    for (auto &[name, entry] : d->series) {
        if (entry.style != SeriesStyle::Line || !entry.xy)
            continue;
        QPen pen = entry.xy->pen();
        pen.setWidthF(px);
        entry.xy->setPen(pen);
        for (QLineSeries *piece : entry.pieces)
            piece->setPen(pen);
    }
    for (auto &[name, ref] : d->references) {
        QPen pen = ref.series->pen();
        pen.setWidthF(px);
        ref.series->setPen(pen);
    }
}

Expected<void> PlotWidget::exportPng(const QString &path)
{
    const QPixmap pixmap = grab();
    if (pixmap.isNull())
        return makeError(QStringLiteral("the plot could not be drawn"), path);
    if (!pixmap.save(path, "PNG"))
        return makeError(QStringLiteral("cannot write the PNG file"), path);
    return {};
}

Expected<void> PlotWidget::exportSvg(const QString &path)
{
    {
        // QSvgGenerator reports no write errors; probe the file first so that a bad folder says so.
        QFile probe(path);
        if (!probe.open(QIODevice::WriteOnly | QIODevice::Truncate))
            return makeError(QStringLiteral("cannot write the SVG file: %1").arg(probe.errorString()), path);
    }
    const QSize size = d->view->size().isEmpty() ? QSize(800, 500) : d->view->size();
    QSvgGenerator generator;
    generator.setFileName(path);
    generator.setSize(size);
    generator.setViewBox(QRect(QPoint(0, 0), size));
    generator.setTitle(title().isEmpty() ? objectName() : title());
    generator.setDescription(QStringLiteral("SplineCell plot %1").arg(objectName()));
    QPainter painter;
    if (!painter.begin(&generator))
        return makeError(QStringLiteral("cannot start drawing the SVG file"), path);
    painter.setRenderHint(QPainter::Antialiasing);
    d->chart->scene()->render(&painter, QRectF(QPointF(0, 0), size),
                              d->view->mapToScene(d->view->viewport()->rect()).boundingRect());
    painter.end();
    if (QFileInfo(path).size() <= 0)
        return makeError(QStringLiteral("the SVG file is empty"), path);
    return {};
}

} // namespace sc::ui::plots
