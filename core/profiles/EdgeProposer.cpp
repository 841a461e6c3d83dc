#include "core/profiles/EdgeProposer.h"

#include "core/learning/Discretiser.h"
#include "core/learning/TuningProfileValidator.h"

#include <algorithm>
#include <cmath>

namespace sc::core::profiles {

using calibration::Expected;
using calibration::makeError;
using namespace sc::core::learning;

namespace {

QString num(double v)
{
    return QString::number(v, 'g', 4);
}

QString list(const std::array<double, kMaxLevel> &e)
{
    QStringList out;
    for (double v : e)
        out << num(v);
    return out.join(QStringLiteral(", "));
}

double step3(double v)
{
    return std::pow(10.0, std::floor(std::log10(v)) - 2.0);
}

/// Rounds up to three significant digits, never below @p v.
double roundUp(double v)
{
    if (!(v > 0.0))
        return v;
    const double s = step3(v);
    double r = std::ceil(v / s - 1e-9) * s;
    r = QString::number(r, 'g', 12).toDouble();
    // A hair below v is v itself (0.9 + 0.3 is 1.2000000000000002); more is rounded up a step.
    return r < v * (1.0 - 1e-12) ? QString::number(r + s, 'g', 12).toDouble() : r;
}

/// Rounds down to three significant digits, never above @p v.
double roundDown(double v)
{
    if (!(v > 0.0))
        return v;
    const double s = step3(v);
    double r = std::floor(v / s + 1e-9) * s;
    r = QString::number(r, 'g', 12).toDouble();
    return r > v * (1.0 + 1e-12) ? QString::number(r - s, 'g', 12).toDouble() : r;
}

} // namespace

double EdgeProposer::quantile(const std::vector<double> &sorted, double p)
{
    if (sorted.empty())
        return 0.0;
    const double h = (static_cast<double>(sorted.size()) - 1.0) * std::clamp(p, 0.0, 1.0);
    const auto lo = static_cast<std::size_t>(std::floor(h));
    const std::size_t hi = std::min(lo + 1, sorted.size() - 1);
    return sorted[lo] + (h - static_cast<double>(lo)) * (sorted[hi] - sorted[lo]);
}

Expected<EdgeProposal> EdgeProposer::propose(const std::array<std::vector<double>, kAxes> &readings,
                                             const NoiseFloor::Sigma &sigma, const TuningProfile &base,
                                             const Options &options)
{
    if (!std::isfinite(options.k) || options.k <= 0.0)
        return makeError(QStringLiteral("k must be greater than 0 (got %1)").arg(options.k), {}, 0,
                         QStringLiteral("k"));
    EdgeProposal out;
    out.profile = base;
    out.sigma = sigma;
    out.k = options.k;
    for (std::size_t a = 0; a < kAxes; ++a) {
        const QString axis = QString::fromLatin1(calibration::Wrench::kAxisNames[a]);
        const QString unit = a < 3 ? QStringLiteral("N") : QStringLiteral("N·m");
        if (!std::isfinite(sigma[a]) || sigma[a] <= 0.0)
            return makeError(QStringLiteral("the noise σ of %1 must be greater than 0").arg(axis), {}, 0,
                             QStringLiteral("sigma.%1").arg(axis));
        const double floorGap = options.k * sigma[a];
        QStringList &why = out.reasoning[a];
        int used = 0;
        for (const double r : readings[a])
            used += std::isfinite(r) ? 1 : 0;
        out.readings[a] = used;
        why << QStringLiteral("%1: %2 readings; noise σ = %3 %4 (element noise through the coupling matrix), "
                              "so no two edges closer than %5·σ = %6 %4")
                   .arg(axis)
                   .arg(used)
                   .arg(num(sigma[a]), unit, num(options.k), num(floorGap));

        for (const bool negative : {true, false}) {
            const QString side = negative ? QStringLiteral("negative") : QStringLiteral("positive");
            const QString field = QStringLiteral("edges.%1.%2").arg(axis, side);
            std::vector<double> mags;
            for (const double r : readings[a]) {
                if (std::isfinite(r) && (negative ? r < 0.0 : r >= 0.0))
                    mags.push_back(std::fabs(r));
            }
            std::sort(mags.begin(), mags.end());
            std::array<double, kMaxLevel> e = negative ? base.edges[a].negative : base.edges[a].positive;
            if (static_cast<int>(mags.size()) < options.minReadings) {
                why << QStringLiteral("%1: only %2 readings (fewer than %3): keeping the base edges %4 %5")
                           .arg(field)
                           .arg(mags.size())
                           .arg(options.minReadings)
                           .arg(list(e), unit);
            } else {
                for (int j = 0; j < kMaxLevel; ++j)
                    e[static_cast<std::size_t>(j)] = quantile(mags, double(j + 1) / double(kMaxLevel + 1));
                why << QStringLiteral("%1: %2 readings, |reading| from %3 to %4 %5; quantiles 1/6…5/6 "
                                      "(six equally populated levels): %6 %5")
                           .arg(field)
                           .arg(mags.size())
                           .arg(num(mags.front()), num(mags.back()), unit, list(e));
            }
            // Push apart from the bottom up: level 0 holds the noise band, then k·σ between edges.
            for (std::size_t j = 0; j < e.size(); ++j) {
                const double lowest = j == 0 ? floorGap : e[j - 1] + floorGap;
                const double before = e[j];
                e[j] = roundUp(std::max(e[j], lowest));
                if (before < lowest)
                    why << QStringLiteral("%1[%2]: %3 raised to %4 %5 (%6)")
                               .arg(field)
                               .arg(j)
                               .arg(num(before), num(e[j]), unit,
                                    j == 0 ? QStringLiteral(
                                        "at least k·σ above zero, so the noise reads level 0")
                                           : QStringLiteral("at least k·σ above edge %1").arg(j - 1));
            }
            if (options.sensorRange) {
                const double range = std::fabs((*options.sensorRange)[a]);
                if (e.back() > range) {
                    why << QStringLiteral(
                               "%1: the last edge %2 %3 lies past the sensor's range ±%4 %3; pulled "
                               "back from the top")
                               .arg(field, num(e.back()), unit, num(range));
                    e.back() = roundDown(range);
                    for (std::size_t j = e.size() - 1; j-- > 0;)
                        e[j] = std::min(e[j], roundDown(e[j + 1] - floorGap));
                    if (e.front() < floorGap)
                        return makeError(
                            QStringLiteral("five edges %1·σ = %2 %3 apart do not fit in the sensor's "
                                           "range ±%4 %3")
                                .arg(num(options.k), num(floorGap), unit, num(range)),
                            {}, 0, field);
                }
            }
            // How the recorded readings fall into the proposed levels.
            AxisEdges probe;
            probe.positive = e;
            std::array<int, kMaxLevel + 1> population {};
            for (const double m : mags)
                ++population[static_cast<std::size_t>(Discretiser::level(m, probe))];
            QStringList pop;
            for (int c : population)
                pop << QString::number(c);
            why << QStringLiteral("%1 proposed: %2 %3; readings per level 0…5: %4")
                       .arg(field, list(e), unit, pop.join(QStringLiteral(", ")));
            (negative ? out.profile.edges[a].negative : out.profile.edges[a].positive) = e;
        }
    }
    out.profile.description = QStringLiteral("%1 — edges proposed from recorded readings (k = %2 σ)")
                                  .arg(base.description, num(options.k));
    const auto problems = TuningProfileValidator::validate(out.profile, options.sensorRange);
    if (!problems.empty())
        return problems.front();
    return out;
}

} // namespace sc::core::profiles
