#pragma once

#include <QList>
#include <QPointF>

namespace sc::ui::plots {

/**
 * @brief Reduces a line series to what a screen can show: at most two points (the minimum and
 * the maximum, in their original order) per pixel column, so that a one-sample spike survives.
 *
 * Used by PlotWidget for line series; a plain function of its inputs so that it is unit tested.
 */
class LineDecimator
{
public:
    /**
     * @brief Min/max decimation of @p points over @p columns pixel columns spanning
     * [@p xMin, @p xMax].
     *
     * Points must be sorted by x (ascending); otherwise they are returned unchanged except for
     * the non-finite ones. Points with a non-finite coordinate are dropped. Points left of
     * @p xMin (and right of @p xMax) form one extra bucket each, so that the line still
     * enters and leaves the visible range with the right slope. Input with at most
     * 2 × @p columns finite points, or a degenerate range or column count, is returned as is
     * (minus non-finite points).
     */
    static QList<QPointF> minMax(const QList<QPointF> &points, double xMin, double xMax, int columns);

    /// @brief True when the x coordinates never decrease.
    static bool isSortedByX(const QList<QPointF> &points);
};

} // namespace sc::ui::plots
