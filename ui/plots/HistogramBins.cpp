#include "ui/plots/HistogramBins.h"

#include <algorithm>
#include <cmath>

namespace sc::ui::plots {

HistogramBins HistogramBins::compute(const QList<double> &values, int binCount, double min, double max)
{
    HistogramBins out;
    if (binCount < 1 || !std::isfinite(min) || !std::isfinite(max) || !(max > min))
        return out;
    const double width = (max - min) / binCount;
    out.edges.reserve(binCount + 1);
    for (int i = 0; i <= binCount; ++i)
        out.edges << (i == binCount ? max : min + i * width); // the last edge exactly, not by rounding
    out.counts = QList<double>(binCount, 0.0);
    for (double v : values) {
        if (!std::isfinite(v) || v < min || v > max)
            continue;
        const int bin = std::min(binCount - 1, int(std::floor((v - min) / width)));
        out.counts[bin] += 1.0;
    }
    return out;
}

HistogramBins HistogramBins::compute(const QList<double> &values, int binCount)
{
    double lo = 0.0, hi = 0.0;
    bool any = false;
    for (double v : values) {
        if (!std::isfinite(v))
            continue;
        lo = any ? std::min(lo, v) : v;
        hi = any ? std::max(hi, v) : v;
        any = true;
    }
    if (!any)
        return {};
    if (hi == lo) {
        lo -= 0.5;
        hi += 0.5;
    }
    return compute(values, binCount, lo, hi);
}

} // namespace sc::ui::plots
