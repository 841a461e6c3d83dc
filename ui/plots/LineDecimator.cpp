#include "ui/plots/LineDecimator.h"

#include <cmath>
#include <limits>

namespace sc::ui::plots {

namespace {

bool isFinite(const QPointF &p)
{
    return std::isfinite(p.x()) && std::isfinite(p.y());
}

/// Collects the indices of the smallest and the largest y of one bucket.
struct Bucket
{
    qsizetype minIndex = -1;
    qsizetype maxIndex = -1;

    void add(const QList<QPointF> &points, qsizetype i)
    {
        if (minIndex < 0) {
            minIndex = maxIndex = i;
            return;
        }
        // Strict comparisons keep the first of equal values, which makes the output stable.
        if (points[i].y() < points[minIndex].y())
            minIndex = i;
        if (points[i].y() > points[maxIndex].y())
            maxIndex = i;
    }

    void appendTo(const QList<QPointF> &points, QList<QPointF> &out) const
    {
        if (minIndex < 0)
            return;
        const qsizetype first = std::min(minIndex, maxIndex);
        const qsizetype last = std::max(minIndex, maxIndex);
        out.append(points[first]);
        if (last != first)
            out.append(points[last]);
    }
};

QList<QPointF> finiteOnly(const QList<QPointF> &points)
{
    QList<QPointF> out;
    out.reserve(points.size());
    for (const QPointF &p : points)
        if (isFinite(p))
            out.append(p);
    return out;
}

} // namespace

bool LineDecimator::isSortedByX(const QList<QPointF> &points)
{
    for (qsizetype i = 1; i < points.size(); ++i)
        if (points[i].x() < points[i - 1].x())
            return false;
    return true;
}

QList<QPointF> LineDecimator::minMax(const QList<QPointF> &points, double xMin, double xMax, int columns)
{
    const QList<QPointF> finite = finiteOnly(points);
    const bool rangeOk = std::isfinite(xMin) && std::isfinite(xMax) && xMax > xMin;
    if (columns <= 0 || !rangeOk || finite.size() <= 2 * qsizetype(columns) || !isSortedByX(finite))
        return finite;

    const double columnWidth = (xMax - xMin) / columns;
    QList<QPointF> out;
    out.reserve(2 * qsizetype(columns) + 4);

    // Buckets are visited in x order because the input is sorted: left of range, columns, right.
    Bucket current;
    qint64 currentKey = std::numeric_limits<qint64>::min();
    for (qsizetype i = 0; i < finite.size(); ++i) {
        const double x = finite[i].x();
        qint64 key;
        if (x < xMin)
            key = -1;
        else if (x > xMax)
            key = columns;
        else // x == xMax belongs to the last column, not to the right bucket
            key = std::min<qint64>(qint64(std::floor((x - xMin) / columnWidth)), columns - 1);
        if (key != currentKey) {
            current.appendTo(finite, out);
            current = Bucket {};
            currentKey = key;
        }
        current.add(finite, i);
    }
    current.appendTo(finite, out);
    return out;
}

} // namespace sc::ui::plots
