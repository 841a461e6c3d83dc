#include "calibration/Units.h"

namespace sc::calibration::units {

std::optional<double> forceFactorToNewton(const QString &unit)
{
    const QString u = unit.trimmed().toLower();
    if (u == QLatin1String("n"))
        return 1.0;
    if (u == QLatin1String("kgf") || u == QLatin1String("kg"))
        return kNewtonPerKgf;
    if (u == QLatin1String("lbf") || u == QLatin1String("lb"))
        return kNewtonPerLbf;
    return std::nullopt;
}

std::optional<double> lengthFactorToMetre(const QString &unit)
{
    const QString u = unit.trimmed().toLower();
    if (u == QLatin1String("m"))
        return 1.0;
    if (u == QLatin1String("mm"))
        return kMetrePerMm;
    if (u == QLatin1String("in") || u == QLatin1String("inch"))
        return kMetrePerInch;
    return std::nullopt;
}

} // namespace sc::calibration::units
