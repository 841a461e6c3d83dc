#include "core/live/GaugeHealth.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sc::core::live {

using calibration::makeError;

namespace {
constexpr int kMaxCount = std::numeric_limits<std::int16_t>::max();
constexpr int kMinCount = std::numeric_limits<std::int16_t>::min();
} // namespace

calibration::Expected<GaugeHealth> GaugeHealth::create(const Settings &settings)
{
    if (settings.railMarginCounts < 0 || settings.railMarginCounts >= kMaxCount / 2)
        return makeError(QStringLiteral("must be in [0, %1) counts").arg(kMaxCount / 2), {}, 0,
                         QStringLiteral("railMarginCounts"));
    if (settings.openCircuitCounts < kMinCount || settings.openCircuitCounts > kMaxCount)
        return makeError(QStringLiteral("must be a 16-bit count"), {}, 0,
                         QStringLiteral("openCircuitCounts"));
    if (!(std::isfinite(settings.stuckMaxStdDevCounts) && settings.stuckMaxStdDevCounts >= 0.0))
        return makeError(QStringLiteral("must be a finite, non-negative number of counts"), {}, 0,
                         QStringLiteral("stuckMaxStdDevCounts"));
    if (settings.minSamples < 2)
        return makeError(QStringLiteral("must be at least 2"), {}, 0, QStringLiteral("minSamples"));
    if (!(std::isfinite(settings.driftLimitCounts) && settings.driftLimitCounts > 0.0))
        return makeError(QStringLiteral("must be a positive number of counts"), {}, 0,
                         QStringLiteral("driftLimitCounts"));
    GaugeHealth h;
    h.m_settings = settings;
    return h;
}

std::array<GaugeElementHealth, 6> GaugeHealth::assess(std::span<const WrenchSample> window,
                                                      const std::optional<Reference> &unloadedReference) const
{
    std::array<GaugeElementHealth, 6> out;
    const int high = kMaxCount - m_settings.railMarginCounts;
    const int low = kMinCount + m_settings.railMarginCounts;
    for (std::size_t e = 0; e < 6; ++e) {
        GaugeElementHealth &h = out[e];
        const int element = static_cast<int>(e) + 1;
        h.samples = static_cast<int>(window.size());
        if (h.samples < m_settings.minSamples) {
            h.status = GaugeStatus::NoData;
            h.message = QStringLiteral("element %1: %2 samples, %3 needed")
                            .arg(element)
                            .arg(h.samples)
                            .arg(m_settings.minSamples);
            continue;
        }
        double sum = 0.0;
        int minC = kMaxCount;
        int maxC = kMinCount;
        int atHigh = 0, atLow = 0, atOpen = 0;
        for (const WrenchSample &s : window) {
            const int c = s.counts[e];
            sum += c;
            minC = std::min(minC, c);
            maxC = std::max(maxC, c);
            atHigh += c >= high ? 1 : 0;
            atLow += c <= low ? 1 : 0;
            atOpen += c == m_settings.openCircuitCounts ? 1 : 0;
        }
        const double mean = sum / h.samples;
        double sq = 0.0;
        for (const WrenchSample &s : window) {
            const double d = s.counts[e] - mean;
            sq += d * d;
        }
        h.meanCounts = mean;
        h.stdDevCounts = std::sqrt(sq / (h.samples - 1));
        h.minCounts = minC;
        h.maxCounts = maxC;
        h.saturatedSamples = atHigh + atLow;

        if (atOpen == h.samples) {
            h.status = GaugeStatus::OpenBridge;
            h.message
                = QStringLiteral("element %1: open bridge (pinned at %2 counts, the open-circuit value)")
                      .arg(element)
                      .arg(m_settings.openCircuitCounts);
        } else if ((atHigh == h.samples || atLow == h.samples)
                   && h.stdDevCounts <= m_settings.stuckMaxStdDevCounts) {
            h.status = GaugeStatus::StuckAtRail;
            h.message
                = QStringLiteral("element %1: stuck at the %2 rail (%3 counts, no noise)")
                      .arg(element)
                      .arg(atHigh == h.samples ? QStringLiteral("positive") : QStringLiteral("negative"))
                      .arg(qRound(mean));
        } else if (h.saturatedSamples > 0) {
            h.status = GaugeStatus::Saturated;
            h.message = QStringLiteral("element %1: saturated in %2 of %3 samples (range %4…%5 counts)")
                            .arg(element)
                            .arg(h.saturatedSamples)
                            .arg(h.samples)
                            .arg(minC)
                            .arg(maxC);
        } else if (unloadedReference
                   && std::abs(mean - (*unloadedReference)[e]) > m_settings.driftLimitCounts) {
            h.status = GaugeStatus::Drift;
            h.message = QStringLiteral("element %1: unloaded reading drifted by %2 counts (limit %3)")
                            .arg(element)
                            .arg(qRound(mean - (*unloadedReference)[e]))
                            .arg(m_settings.driftLimitCounts);
        } else {
            h.status = GaugeStatus::Ok;
            h.message = QStringLiteral("element %1: ok (mean %2, σ %3 counts)")
                            .arg(element)
                            .arg(mean, 0, 'f', 0)
                            .arg(h.stdDevCounts, 0, 'f', 1);
        }
    }
    return out;
}

QString GaugeHealth::statusName(GaugeStatus status)
{
    switch (status) {
    case GaugeStatus::NoData:
        return QStringLiteral("no data");
    case GaugeStatus::Ok:
        return QStringLiteral("ok");
    case GaugeStatus::Drift:
        return QStringLiteral("drift");
    case GaugeStatus::Saturated:
        return QStringLiteral("saturated");
    case GaugeStatus::StuckAtRail:
        return QStringLiteral("stuck at rail");
    case GaugeStatus::OpenBridge:
        return QStringLiteral("open bridge");
    }
    return {};
}

} // namespace sc::core::live
