#include "calibration/ElementFitter.h"

#include "calibration/ElementCsvReader.h"
#include "calibration/StudentT.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace sc::calibration {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct Line
{
    double slope = 0.0;
    double intercept = 0.0;
};

/// Least-squares volts = slope·F + intercept over @p rows (QR: robust when loads are large).
Line fitLine(const std::vector<double> &f, const std::vector<double> &v, const std::vector<int> &rows)
{
    const Eigen::Index n = static_cast<Eigen::Index>(rows.size());
    Eigen::MatrixXd x(n, 2);
    Eigen::VectorXd y(n);
    for (Eigen::Index k = 0; k < n; ++k) {
        const std::size_t r = static_cast<std::size_t>(rows[static_cast<std::size_t>(k)]);
        x(k, 0) = f[r];
        x(k, 1) = 1.0;
        y(k) = v[r];
    }
    const Eigen::Vector2d beta = x.colPivHouseholderQr().solve(y);
    return Line {beta(0), beta(1)};
}

/// Linear interpolation of the loading series at @p load (loads sorted ascending).
double interpolate(const std::vector<std::pair<double, double>> &sorted, double load)
{
    for (std::size_t i = 1; i < sorted.size(); ++i) {
        if (load <= sorted[i].first) {
            const auto &[f0, v0] = sorted[i - 1];
            const auto &[f1, v1] = sorted[i];
            if (f1 == f0)
                return v1;
            return v0 + (v1 - v0) * (load - f0) / (f1 - f0);
        }
    }
    return sorted.back().second;
}

} // namespace

Expected<ElementFit> ElementFitter::fit(const ElementSeries &series, const FitOptions &options)
{
    if (auto ok = ElementCsvReader::validate(series); !ok)
        return ok.error();
    const QString field = QStringLiteral("element_%1_V").arg(series.element);
    if (!(options.tolerancePctFs > 0.0) || !std::isfinite(options.tolerancePctFs))
        return makeError(
            QStringLiteral("the tolerance must be a positive percentage (is %1)").arg(options.tolerancePctFs),
            {}, 0, QStringLiteral("tolerance"));
    if (options.outlierThreshold < 0.0 || !std::isfinite(options.outlierThreshold))
        return makeError(QStringLiteral("the outlier threshold must be positive (or 0 for automatic)"), {}, 0,
                         QStringLiteral("outlier_threshold"));
    if (!(options.outlierAlpha > 0.0 && options.outlierAlpha < 1.0))
        return makeError(QStringLiteral("the outlier significance level must be between 0 and 1"), {}, 0,
                         QStringLiteral("outlier_alpha"));

    const int n = static_cast<int>(series.size());
    ElementFit out;
    out.element = series.element;
    out.tolerancePctFs = options.tolerancePctFs;
    out.loadsN = series.loadsN;
    out.volts = series.volts;

    std::vector<int> excluded;
    for (int r : options.excludeRows) {
        if (r < 0 || r >= n)
            return makeError(QStringLiteral("row %1 to exclude does not exist (element %2 has rows 0..%3)")
                                 .arg(r)
                                 .arg(series.element)
                                 .arg(n - 1),
                             series.sourceFile, 0, field);
        if (std::find(excluded.begin(), excluded.end(), r) == excluded.end())
            excluded.push_back(r);
    }

    // Pass 1 (and the only pass unless outliers are to be excluded): flag by the rule.
    auto analyse = [&](const std::vector<int> &excl, ElementFit &fit) -> Expected<void> {
        std::vector<int> rows;
        for (int r = 0; r < n; ++r)
            if (std::find(excl.begin(), excl.end(), r) == excl.end())
                rows.push_back(r);
        if (rows.size() < 3)
            return makeError(
                QStringLiteral("element %1: only %2 point(s) left after exclusions; a fit needs 3")
                    .arg(series.element)
                    .arg(rows.size()),
                series.sourceFile, 0, field);
        double fmin = std::numeric_limits<double>::infinity();
        double fmax = -fmin;
        for (int r : rows) {
            fmin = std::min(fmin, series.loadsN[static_cast<std::size_t>(r)]);
            fmax = std::max(fmax, series.loadsN[static_cast<std::size_t>(r)]);
        }
        if (fmax - fmin <= 0.0)
            return makeError(
                QStringLiteral("element %1: the remaining points all have the same load").arg(series.element),
                series.sourceFile, 0, field);

        const Line line = fitLine(series.loadsN, series.volts, rows);
        fit.slopeVPerN = line.slope;
        fit.interceptV = line.intercept;
        fit.excluded = excl;
        std::sort(fit.excluded.begin(), fit.excluded.end());
        fit.pointsUsed = static_cast<int>(rows.size());
        fit.residuals.assign(static_cast<std::size_t>(n), 0.0);
        fit.studentised.assign(static_cast<std::size_t>(n), kNaN);
        for (int r = 0; r < n; ++r)
            fit.residuals[static_cast<std::size_t>(r)] = series.volts[static_cast<std::size_t>(r)]
                - fit.voltsFromForce(series.loadsN[static_cast<std::size_t>(r)]);

        const double m = static_cast<double>(rows.size());
        double meanF = 0.0;
        double meanV = 0.0;
        for (int r : rows) {
            meanF += series.loadsN[static_cast<std::size_t>(r)];
            meanV += series.volts[static_cast<std::size_t>(r)];
        }
        meanF /= m;
        meanV /= m;
        double sxx = 0.0;
        double sst = 0.0;
        double sse = 0.0;
        for (int r : rows) {
            const std::size_t k = static_cast<std::size_t>(r);
            sxx += (series.loadsN[k] - meanF) * (series.loadsN[k] - meanF);
            sst += (series.volts[k] - meanV) * (series.volts[k] - meanV);
            sse += fit.residuals[k] * fit.residuals[k];
        }
        fit.r2 = sst > 0.0 ? 1.0 - sse / sst : (sse == 0.0 ? 1.0 : 0.0);
        fit.standardError = m > 2.0 ? std::sqrt(sse / (m - 2.0)) : 0.0;
        fit.slopeStandardError = sxx > 0.0 ? fit.standardError / std::sqrt(sxx) : 0.0;

        // Externally studentised residuals: t_i = e_i / (s_(i) sqrt(1 - h_ii)),
        // s_(i)² = (SSE - e_i²/(1 - h_ii)) / (m - 3), h_ii = 1/m + (F_i - F̄)²/Sxx.
        fit.outliers.clear();
        fit.outlierThreshold = options.outlierThreshold > 0.0
            ? options.outlierThreshold
            : (m >= 4.0 ? StudentT::upperQuantile(options.outlierAlpha / (2.0 * m), m - 3.0)
                        : std::numeric_limits<double>::infinity());
        if (m >= 4.0) {
            for (int r : rows) {
                const std::size_t k = static_cast<std::size_t>(r);
                const double h = 1.0 / m + (series.loadsN[k] - meanF) * (series.loadsN[k] - meanF) / sxx;
                const double e = fit.residuals[k];
                if (1.0 - h <= 1e-12)
                    continue;
                const double s2 = (sse - e * e / (1.0 - h)) / (m - 3.0);
                double t = 0.0;
                if (s2 > 1e-30)
                    t = e / std::sqrt(s2 * (1.0 - h));
                else if (std::abs(e) > 1e-12)
                    t = std::copysign(std::numeric_limits<double>::infinity(), e);
                fit.studentised[k] = t;
                if (std::abs(t) > fit.outlierThreshold)
                    fit.outliers.push_back(r);
            }
        }

        fit.fullScaleLoadN = 0.0;
        for (double f : series.loadsN)
            fit.fullScaleLoadN = std::max(fit.fullScaleLoadN, std::abs(f));
        fit.fullScaleOutputV = std::abs(fit.slopeVPerN) * fit.fullScaleLoadN;
        double maxDev = 0.0;
        for (int r : rows)
            maxDev = std::max(maxDev, std::abs(fit.residuals[static_cast<std::size_t>(r)]));
        fit.maxDeviationPctFs = fit.fullScaleOutputV > 0.0 ? 100.0 * maxDev / fit.fullScaleOutputV
                                                           : std::numeric_limits<double>::infinity();
        fit.withinTolerance = fit.maxDeviationPctFs <= options.tolerancePctFs;
        return {};
    };

    if (auto ok = analyse(excluded, out); !ok)
        return ok.error();
    if (options.excludeOutliers && !out.outliers.empty()) {
        const std::vector<int> flagged = out.outliers;
        std::vector<int> excl = excluded;
        for (int r : flagged)
            if (std::find(excl.begin(), excl.end(), r) == excl.end())
                excl.push_back(r);
        ElementFit refit = out;
        if (auto ok = analyse(excl, refit); !ok)
            return ok.error();
        // The flags are those of the fit the technician saw; the refit does not hunt again.
        refit.outliers = flagged;
        out = refit;
    }

    // Hysteresis: max |unloading - loading| at the same load (loading interpolated), % FS.
    if (series.hasUnloading() && out.fullScaleOutputV > 0.0) {
        std::vector<std::pair<double, double>> sorted;
        for (std::size_t i = 0; i < series.size(); ++i)
            sorted.emplace_back(series.loadsN[i], series.volts[i]);
        std::sort(sorted.begin(), sorted.end());
        double worst = 0.0;
        bool any = false;
        for (std::size_t i = 0; i < series.unloadLoadsN.size(); ++i) {
            const double f = series.unloadLoadsN[i];
            if (f < sorted.front().first || f > sorted.back().first)
                continue;
            worst = std::max(worst, std::abs(series.unloadVolts[i] - interpolate(sorted, f)));
            any = true;
        }
        if (any)
            out.hysteresisPctFs = 100.0 * worst / out.fullScaleOutputV;
    }
    return out;
}

Expected<std::vector<ElementFit>> ElementFitter::fitAll(const CalibrationSet &set, const FitOptions &options)
{
    std::vector<ElementFit> fits;
    for (const ElementSeries &s : set.elements) {
        auto f = fit(s, options);
        if (!f)
            return f.error();
        fits.push_back(std::move(f).value());
    }
    return fits;
}

} // namespace sc::calibration
