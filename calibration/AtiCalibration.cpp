#include "calibration/AtiCalibration.h"

#include "calibration/Units.h"

namespace sc::calibration {

std::optional<double> AtiCalibration::forceFactor(const QString &unit)
{
    const QString u = unit.trimmed().toLower();
    if (u == QLatin1String("n"))
        return 1.0;
    if (u == QLatin1String("kn"))
        return 1000.0;
    if (u == QLatin1String("lbf") || u == QLatin1String("lb"))
        return units::kNewtonPerLbf;
    if (u == QLatin1String("klbf"))
        return 1000.0 * units::kNewtonPerLbf;
    if (u == QLatin1String("kgf") || u == QLatin1String("kg"))
        return units::kNewtonPerKgf;
    if (u == QLatin1String("g") || u == QLatin1String("gf"))
        return units::kNewtonPerKgf / 1000.0;
    return std::nullopt;
}

std::optional<double> AtiCalibration::torqueFactor(const QString &unit)
{
    // ATI writes torque units as <force>-<distance>, e.g. N-m, N-mm, lbf-in, lbf-ft, kgf-cm.
    const QString u = unit.trimmed();
    const int dash = u.indexOf(QLatin1Char('-'));
    if (dash <= 0)
        return std::nullopt;
    const auto f = forceFactor(u.left(dash));
    const auto d = distanceFactor(u.mid(dash + 1));
    if (!f || !d)
        return std::nullopt;
    return *f * *d;
}

std::optional<double> AtiCalibration::distanceFactor(const QString &unit)
{
    const QString u = unit.trimmed().toLower();
    if (u == QLatin1String("m"))
        return 1.0;
    if (u == QLatin1String("mm"))
        return 1e-3;
    if (u == QLatin1String("cm"))
        return 1e-2;
    if (u == QLatin1String("in"))
        return units::kMetrePerInch;
    if (u == QLatin1String("ft"))
        return 12.0 * units::kMetrePerInch;
    return std::nullopt;
}

Matrix6 AtiCalibration::siMatrix() const
{
    Matrix6 m = matrix;
    m.topRows<3>() *= forceFactor(forceUnits).value_or(1.0);
    m.bottomRows<3>() *= torqueFactor(torqueUnits).value_or(1.0);
    return m;
}

AxisValues AtiCalibration::siMax() const
{
    AxisValues out = max;
    const double f = forceFactor(forceUnits).value_or(1.0);
    const double t = torqueFactor(torqueUnits).value_or(1.0);
    for (std::size_t i = 0; i < 6; ++i)
        out[i] *= i < 3 ? f : t;
    return out;
}

} // namespace sc::calibration
