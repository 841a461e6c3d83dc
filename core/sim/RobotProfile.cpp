#include "core/sim/RobotProfile.h"
#include "calibration/Units.h"

#include <cmath>

namespace sc::core::sim {

namespace {

Error fieldError(const char *field, const QString &message)
{
    return calibration::makeError(message, {}, 0, QString::fromLatin1(field));
}

} // namespace

Expected<void> RobotProfile::validate() const
{
    struct Field
    {
        const char *name;
        double value;
    };
    const Field fields[] = {{"resolution", resolutionM}, {"theta_resolution", thetaResolutionRad},
                            {"min_reach", minReachM},    {"max_reach", maxReachM},
                            {"z_stroke", zStrokeM},      {"theta_limit", thetaLimitRad}};
    for (const Field &f : fields)
        if (!(std::isfinite(f.value) && f.value > 0.0))
            return fieldError(f.name, QStringLiteral("must be a positive finite number"));
    const Field nonNegative[] = {{"repeatability", repeatabilityM},
                                 {"accuracy", accuracyM},
                                 {"theta_repeatability", thetaRepeatabilityRad},
                                 {"seconds_per_move", secondsPerMove},
                                 {"seconds_per_guarded_step", secondsPerGuardedStep}};
    for (const Field &f : nonNegative)
        if (!(std::isfinite(f.value) && f.value >= 0.0))
            return fieldError(f.name, QStringLiteral("must be a finite number, zero or more"));
    if (maxReachM <= minReachM)
        return fieldError("max_reach", QStringLiteral("must exceed min_reach"));
    if (!std::isfinite(zMinM))
        return fieldError("z_min", QStringLiteral("must be a finite number"));
    if (auto ok = checkLimits(homePose); !ok)
        return fieldError("home",
                          QStringLiteral("home pose is outside the joint limits: ") + ok.error().message);
    if (auto ok = checkLimits(cell::Pose {holeX, holeY, 0.0, 0.0}); !ok)
        return fieldError("hole", QStringLiteral("the hole is outside the workspace: ") + ok.error().message);
    return {};
}

Expected<void> RobotProfile::checkLimits(const cell::Pose &p) const
{
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z) || !std::isfinite(p.theta))
        return fieldError("pose", QStringLiteral("a coordinate is not a finite number"));
    const double reach = std::hypot(p.x, p.y);
    if (reach < minReachM || reach > maxReachM)
        return fieldError("reach",
                          QStringLiteral("reach %1 mm is outside %2..%3 mm (Table XII)")
                              .arg(reach * 1e3, 0, 'f', 1)
                              .arg(minReachM * 1e3, 0, 'f', 1)
                              .arg(maxReachM * 1e3, 0, 'f', 1));
    if (p.z < zMinM - 1e-12 || p.z > zMinM + zStrokeM + 1e-12)
        return fieldError("z",
                          QStringLiteral("z %1 mm is outside the joint-3 stroke %2..%3 mm")
                              .arg(p.z * 1e3, 0, 'f', 2)
                              .arg(zMinM * 1e3, 0, 'f', 1)
                              .arg((zMinM + zStrokeM) * 1e3, 0, 'f', 1));
    if (std::abs(p.theta) > thetaLimitRad)
        return fieldError("theta",
                          QStringLiteral("θ %1° is outside the joint-4 range ±%2°")
                              .arg(calibration::units::toDeg(p.theta), 0, 'f', 1)
                              .arg(calibration::units::toDeg(thetaLimitRad), 0, 'f', 0));
    return {};
}

} // namespace sc::core::sim
