#include "ui/HeatMapWidget.h"

#include <QPaintEvent>
#include <QPainter>

#include <algorithm>
#include <cmath>

namespace sc::ui {

namespace {
constexpr int kLabelMargin = 48;
constexpr int kTitleHeight = 26;
constexpr int kMinCell = 34;
constexpr int kLegendHeight = 26;
constexpr int kLegendBarWidth = 160;
const QColor kNoValue(215, 215, 215);
// Neither white nor on the white → amber → red scale: the diagonal reads as another kind of value.
const QColor kDiagonal(214, 226, 240);
const QColor kDiagonalFrame(40, 70, 120);

QColor mix(const QColor &a, const QColor &b, double t)
{
    t = std::clamp(t, 0.0, 1.0);
    return QColor::fromRgbF(float(a.redF() + (b.redF() - a.redF()) * t),
                            float(a.greenF() + (b.greenF() - a.greenF()) * t),
                            float(a.blueF() + (b.blueF() - a.blueF()) * t));
}
} // namespace

HeatMapWidget::HeatMapWidget(const QString &objectName, QWidget *parent)
    : QWidget(parent)
{
    setObjectName(objectName);
    setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
}

void HeatMapWidget::setLabels(const QStringList &rows, const QStringList &columns)
{
    m_rows = rows;
    m_columns = columns;
    updateGeometry();
    update();
}

void HeatMapWidget::setValues(const QList<QList<double>> &values)
{
    m_values = values;
    update();
}

void HeatMapWidget::setScaleMaximum(double maximum)
{
    m_maximum = maximum;
    update();
}

void HeatMapWidget::setTitle(const QString &title)
{
    m_title = title;
    update();
}

void HeatMapWidget::setDecimals(int decimals)
{
    m_decimals = std::clamp(decimals, 0, 6);
    update();
}

double HeatMapWidget::value(int row, int column) const
{
    if (row < 0 || row >= m_values.size() || column < 0 || column >= m_values[row].size())
        return std::nan("");
    return m_values[row][column];
}

void HeatMapWidget::setLegendUnit(const QString &unit)
{
    m_legendUnit = unit;
    updateGeometry();
    update();
}

void HeatMapWidget::setDiagonalLabel(const QString &label)
{
    m_diagonalLabel = label;
    updateGeometry();
    update();
}

bool HeatMapWidget::isMarkedDiagonal(int row, int column) const
{
    return row == column && !m_diagonalLabel.isEmpty();
}

QColor HeatMapWidget::cellColour(int row, int column) const
{
    return isMarkedDiagonal(row, column) ? kDiagonal : colourFor(value(row, column));
}

double HeatMapWidget::effectiveMaximum() const
{
    if (m_maximum > 0.0)
        return m_maximum;
    double m = 0.0;
    for (int r = 0; r < int(m_values.size()); ++r)
        for (int c = 0; c < int(m_values[r].size()); ++c)
            if (const double v = m_values[r][c]; std::isfinite(v) && !isMarkedDiagonal(r, c))
                m = std::max(m, std::abs(v));
    return m > 0.0 ? m : 1.0;
}

QColor HeatMapWidget::colourFor(double v) const
{
    if (!std::isfinite(v))
        return kNoValue;
    const double t = std::abs(v) / effectiveMaximum();
    // White → amber for the first half of the scale, amber → red above it.
    const QColor white(255, 255, 255), amber(255, 190, 60), red(210, 30, 30);
    return t < 0.5 ? mix(white, amber, t * 2.0) : mix(amber, red, (t - 0.5) * 2.0);
}

QSize HeatMapWidget::sizeHint() const
{
    const int legend = m_legendUnit.isEmpty() && m_diagonalLabel.isEmpty() ? 0 : kLegendHeight;
    return {kLabelMargin + std::max<int>(6, int(m_columns.size())) * 56,
            kTitleHeight + 24 + std::max<int>(6, int(m_rows.size())) * 40 + legend};
}

QSize HeatMapWidget::minimumSizeHint() const
{
    const int legend = m_legendUnit.isEmpty() && m_diagonalLabel.isEmpty() ? 0 : kLegendHeight;
    return {kLabelMargin + int(m_columns.size()) * kMinCell,
            kTitleHeight + 24 + int(m_rows.size()) * 24 + legend};
}

void HeatMapWidget::paintLegend(QPainter &p, const QRect &area, const QFont &font) const
{
    p.setFont(font);
    const QFontMetrics fm(font);
    int x = area.left();
    const int barHeight = 12;
    const int barTop = area.center().y() - barHeight / 2;
    if (!m_legendUnit.isEmpty()) {
        const QString zero = QStringLiteral("0");
        p.setPen(palette().color(QPalette::Text));
        p.drawText(QRect(x, area.top(), fm.horizontalAdvance(zero) + 4, area.height()), Qt::AlignVCenter,
                   zero);
        x += fm.horizontalAdvance(zero) + 6;
        // The scale as the cells use it, in one-pixel steps.
        const double top = effectiveMaximum();
        for (int i = 0; i < kLegendBarWidth; ++i)
            p.fillRect(QRect(x + i, barTop, 1, barHeight), colourFor(top * i / (kLegendBarWidth - 1)));
        p.setPen(QColor(160, 160, 160));
        p.drawRect(QRect(x, barTop, kLegendBarWidth - 1, barHeight));
        x += kLegendBarWidth + 6;
        const QString max = QStringLiteral("%1 %2").arg(QString::number(top, 'g', 3), m_legendUnit);
        p.setPen(palette().color(QPalette::Text));
        p.drawText(QRect(x, area.top(), fm.horizontalAdvance(max) + 4, area.height()), Qt::AlignVCenter, max);
        x += fm.horizontalAdvance(max) + 24;
    }
    if (!m_diagonalLabel.isEmpty()) {
        const QRect swatch(x, barTop, 2 * barHeight, barHeight);
        p.fillRect(swatch, kDiagonal);
        p.setPen(QPen(kDiagonalFrame, 2.0));
        p.drawRect(swatch);
        x += swatch.width() + 6;
        p.setPen(palette().color(QPalette::Text));
        p.drawText(QRect(x, area.top(), area.right() - x, area.height()), Qt::AlignVCenter, m_diagonalLabel);
    }
}

void HeatMapWidget::paintEvent(QPaintEvent *)
{
    QPainter p(this);
    p.fillRect(rect(), palette().base());
    QFont f = font();
    if (f.pointSizeF() < 10.0)
        f.setPointSizeF(10.0);
    QFont bold = f;
    bold.setBold(true);

    p.setFont(bold);
    p.setPen(palette().color(QPalette::Text));
    p.drawText(QRect(0, 0, width(), kTitleHeight), Qt::AlignCenter, m_title);

    const int rows = int(m_rows.size());
    const int cols = int(m_columns.size());
    if (rows == 0 || cols == 0)
        return;
    const int headerHeight = 22;
    const int legend = m_legendUnit.isEmpty() && m_diagonalLabel.isEmpty() ? 0 : kLegendHeight;
    const QRectF grid(kLabelMargin, kTitleHeight + headerHeight, width() - kLabelMargin - 4,
                      height() - kTitleHeight - headerHeight - 4 - legend);
    if (legend > 0)
        paintLegend(p, QRect(kLabelMargin, height() - legend, width() - kLabelMargin - 4, legend), f);
    const double cw = grid.width() / cols;
    const double ch = grid.height() / rows;

    p.setFont(bold);
    for (int c = 0; c < cols; ++c)
        p.drawText(QRectF(grid.left() + c * cw, kTitleHeight, cw, headerHeight), Qt::AlignCenter,
                   m_columns[c]);
    for (int r = 0; r < rows; ++r)
        p.drawText(QRectF(0, grid.top() + r * ch, kLabelMargin - 6, ch), Qt::AlignRight | Qt::AlignVCenter,
                   m_rows[r]);

    p.setFont(f);
    for (int r = 0; r < rows; ++r) {
        for (int c = 0; c < cols; ++c) {
            const QRectF cell(grid.left() + c * cw, grid.top() + r * ch, cw, ch);
            const double v = value(r, c);
            const QColor fill = cellColour(r, c);
            p.fillRect(cell, fill);
            p.setPen(QColor(160, 160, 160));
            p.drawRect(cell);
            if (isMarkedDiagonal(r, c)) {
                p.setPen(QPen(kDiagonalFrame, 2.0));
                p.drawRect(cell.adjusted(1.5, 1.5, -1.5, -1.5));
            }
            p.setPen(fill.lightnessF() < 0.45 ? Qt::white : Qt::black);
            p.drawText(cell, Qt::AlignCenter,
                       std::isfinite(v) ? QString::number(v, 'f', m_decimals) : QStringLiteral("—"));
        }
    }
}

} // namespace sc::ui
