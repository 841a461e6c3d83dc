#include "calibration/AssembledCheck.h"

#include <Eigen/Dense>

#include <cmath>
#include <limits>

namespace sc::calibration {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// Per-axis full scale: the geometry's range (element limit through M), the rated maximum, or
/// the largest load the set applies.
Expected<std::pair<AxisValues, QString>> fullScale(const LoadingSet &set, const CalibrationDocument &cal)
{
    if (cal.geometry && cal.geometry->elementLimitN() > 0.0) {
        const CouplingMatrix m = cal.couplingMatrix ? CouplingMatrix(*cal.couplingMatrix)
                                                    : CouplingMatrix::fromGeometry(*cal.geometry);
        auto range = m.axisRange(cal.geometry->elementLimitN());
        if (range)
            return std::make_pair(*range, QStringLiteral("axis range from the geometry's element limit"));
    }
    if (cal.axisMax)
        return std::make_pair(*cal.axisMax, QStringLiteral("rated axis maximum of the calibration"));
    AxisValues fs {};
    for (const LoadCase &c : set.cases) {
        const Wrench w = c.applied();
        for (std::size_t a = 0; a < 6; ++a)
            fs[a] = std::max(fs[a], std::abs(w[a]));
    }
    for (std::size_t a = 0; a < 6; ++a)
        if (fs[a] <= 0.0)
            return makeError(
                QStringLiteral("the loading set never loads %1 and the calibration states no range for it; "
                               "no full scale to express errors in")
                    .arg(QString::fromLatin1(Wrench::kAxisNames[a])),
                set.sourceFile);
    return std::make_pair(fs, QStringLiteral("largest load the set applies"));
}

} // namespace

Expected<CheckResult> AssembledCheck::run(const LoadingSet &set, const CalibrationDocument &calibration)
{
    if (set.cases.empty())
        return makeError(QStringLiteral("the loading set has no load cases"), set.sourceFile);
    auto effective = calibration.effectiveVoltageMatrix();
    if (!effective)
        return effective.error();
    auto fs = fullScale(set, calibration);
    if (!fs)
        return fs.error();

    CheckResult r;
    r.fullScale = fs->first;
    r.fullScaleSource = fs->second;
    for (auto &row : r.crossTalkPctFs)
        row.fill(kNaN);
    AxisValues sumSq {};
    for (const LoadCase &c : set.cases) {
        CaseCheck cc;
        cc.line = c.line;
        cc.applied = c.applied();
        Vector6 v;
        for (int i = 0; i < 6; ++i)
            v(i) = c.volts[static_cast<std::size_t>(i)];
        cc.measured = Wrench::fromEigen(effective->first * v + effective->second);
        double dominant = 0.0;
        for (std::size_t a = 0; a < 6; ++a) {
            cc.errorPctFs[a] = 100.0 * (cc.measured[a] - cc.applied[a]) / r.fullScale[a];
            const double load = std::abs(cc.applied[a]) / r.fullScale[a];
            if (load > dominant) {
                dominant = load;
                cc.dominantAxis = static_cast<int>(a);
            }
            r.maxErrorPctFs[a] = std::max(r.maxErrorPctFs[a], std::abs(cc.errorPctFs[a]));
            sumSq[a] += cc.errorPctFs[a] * cc.errorPctFs[a];
        }
        if (cc.dominantAxis >= 0) {
            auto &row = r.crossTalkPctFs[static_cast<std::size_t>(cc.dominantAxis)];
            for (std::size_t b = 0; b < 6; ++b) {
                const double e = std::abs(cc.errorPctFs[b]);
                row[b] = std::isnan(row[b]) ? e : std::max(row[b], e);
            }
        }
        r.cases.push_back(cc);
    }
    for (std::size_t a = 0; a < 6; ++a)
        r.rmsErrorPctFs[a] = std::sqrt(sumSq[a] / static_cast<double>(set.cases.size()));

    // Least-squares C, c0 with W ≈ C V + c0: design [V 1] (n × 7), one column of W per axis.
    FittedMatrix &fm = r.fitted;
    fm.geometric = effective->first;
    const Eigen::Index n = static_cast<Eigen::Index>(set.cases.size());
    Eigen::MatrixXd x(n, 7);
    Eigen::MatrixXd y(n, 6);
    for (Eigen::Index k = 0; k < n; ++k) {
        const LoadCase &c = set.cases[static_cast<std::size_t>(k)];
        for (int i = 0; i < 6; ++i)
            x(k, i) = c.volts[static_cast<std::size_t>(i)];
        x(k, 6) = 1.0;
        y.row(k) = r.cases[static_cast<std::size_t>(k)].applied.toEigen().transpose();
    }
    Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(x);
    fm.rank = static_cast<int>(qr.rank());
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(x);
    const auto &s = svd.singularValues();
    fm.conditionNumber
        = s(s.size() - 1) > 0.0 ? s(0) / s(s.size() - 1) : std::numeric_limits<double>::infinity();
    if (n < kMinCasesForFit) {
        fm.reason
            = QStringLiteral("not enough load cases for a 6×6 fit: %1 (the fit has 7 unknowns per axis; "
                             "SplineCell asks for at least %2)")
                  .arg(n)
                  .arg(kMinCasesForFit);
    } else if (fm.rank < 7) {
        fm.reason
            = QStringLiteral("the loading set is not rich enough: the voltages [V 1] have rank %1 of 7 — "
                             "load more independent directions and points")
                  .arg(fm.rank);
    } else if (!(fm.conditionNumber <= kMaxDesignCondition)) {
        fm.reason
            = QStringLiteral("the loading set is ill-conditioned (condition number %1 > %2): the fit would "
                             "amplify the noise")
                  .arg(fm.conditionNumber, 0, 'g', 3)
                  .arg(kMaxDesignCondition, 0, 'g', 3);
    } else {
        const Eigen::MatrixXd beta = qr.solve(y); // 7 × 6
        fm.possible = true;
        fm.matrix = beta.topRows(6).transpose();
        fm.offset = beta.row(6).transpose();
        const double geoNorm = fm.geometric.norm();
        fm.relativeDifference = geoNorm > 0.0 ? (fm.matrix - fm.geometric).norm() / geoNorm : kNaN;
        for (Eigen::Index k = 0; k < n; ++k) {
            const Vector6 w = fm.matrix * x.row(k).head<6>().transpose() + fm.offset;
            for (std::size_t a = 0; a < 6; ++a) {
                const double e = 100.0
                    * std::abs(w(static_cast<Eigen::Index>(a)) - y(k, static_cast<Eigen::Index>(a)))
                    / r.fullScale[a];
                fm.maxErrorPctFs[a] = std::max(fm.maxErrorPctFs[a], e);
            }
        }
        fm.reason = QStringLiteral("fitted from %1 load cases; design condition number %2")
                        .arg(n)
                        .arg(fm.conditionNumber, 0, 'g', 4);
    }
    return r;
}

} // namespace sc::calibration
