#include "core/sim/PartProfile.h"
#include "calibration/Units.h"

#include <cmath>

namespace sc::core::sim {

namespace {

bool positive(double v)
{
    return std::isfinite(v) && v > 0.0;
}

Error fieldError(const char *field, const QString &message)
{
    return calibration::makeError(message, {}, 0, QString::fromLatin1(field));
}

} // namespace

PartProfile PartProfile::spline()
{
    return PartProfile {};
}

PartProfile PartProfile::plain()
{
    PartProfile p;
    p.kind = Kind::Plain;
    p.name = QStringLiteral("plain Ø20 mm into Ø20.05 mm");
    p.shaftDiameterM = 20.0e-3;
    p.diametralClearanceM = 0.05e-3;
    p.splineCount = 0;
    return p;
}

double PartProfile::splinePitchRad() const
{
    return splineCount > 0 ? 2.0 * calibration::units::kPi / splineCount : 0.0;
}

Expected<void> PartProfile::validate() const
{
    if (!positive(shaftDiameterM) || shaftDiameterM > 0.5)
        return fieldError("shaft_diameter", QStringLiteral("must be a positive length below 0.5 m"));
    if (!positive(diametralClearanceM) || diametralClearanceM > 0.1 * shaftDiameterM)
        return fieldError("diametral_clearance",
                          QStringLiteral("must be positive and below 10% of the diameter"));
    if (!positive(shaftChamferWidthM) || shaftChamferWidthM >= 0.4 * shaftDiameterM)
        return fieldError("shaft_chamfer_width",
                          QStringLiteral("must be positive and below 40% of the diameter"));
    if (!positive(holeChamferWidthM) || holeChamferWidthM >= 0.4 * shaftDiameterM)
        return fieldError("hole_chamfer_width",
                          QStringLiteral("must be positive and below 40% of the diameter"));
    const double lo = calibration::units::deg(5.0);
    const double hi = calibration::units::deg(85.0);
    if (!(shaftChamferAngleRad >= lo && shaftChamferAngleRad <= hi))
        return fieldError("shaft_chamfer_angle", QStringLiteral("must lie between 5° and 85°"));
    if (!(holeChamferAngleRad >= lo && holeChamferAngleRad <= hi))
        return fieldError("hole_chamfer_angle", QStringLiteral("must lie between 5° and 85°"));
    if (!positive(holeDepthM) || holeDepthM > 0.2)
        return fieldError("hole_depth", QStringLiteral("must be a positive length below 0.2 m"));
    if (!positive(shaftLengthM) || shaftLengthM <= holeDepthM * 0.5)
        return fieldError("shaft_length",
                          QStringLiteral("must be positive and longer than half the hole depth"));
    if (!std::isfinite(frictionCoefficient) || frictionCoefficient < 0.0 || frictionCoefficient > 1.0)
        return fieldError("friction_coefficient", QStringLiteral("must lie in [0, 1]"));
    if (kind == Kind::Spline) {
        if (splineCount < 2 || splineCount > 48)
            return fieldError("spline_count", QStringLiteral("must be between 2 and 48"));
        if (!(minorDiameterRatio > 0.5 && minorDiameterRatio < 1.0))
            return fieldError("minor_diameter_ratio", QStringLiteral("must lie in (0.5, 1)"));
        if (!(toothWidthRatio > 0.0 && toothWidthRatio < 0.5))
            return fieldError("tooth_width_ratio", QStringLiteral("must lie in (0, 0.5)"));
        if (!positive(toothChamferWidthM) || toothChamferWidthM > toothWidthRatio * shaftDiameterM / 2.0)
            return fieldError("tooth_chamfer_width",
                              QStringLiteral("must be positive and at most half the tooth width"));
        if (!(toothChamferAngleRad >= lo && toothChamferAngleRad <= hi))
            return fieldError("tooth_chamfer_angle", QStringLiteral("must lie between 5° and 85°"));
    }
    return {};
}

} // namespace sc::core::sim
