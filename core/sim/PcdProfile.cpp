#include "core/sim/PcdProfile.h"

#include <cmath>

namespace sc::core::sim {

namespace {

bool positive(double v)
{
    return std::isfinite(v) && v > 0.0;
}

} // namespace

Expected<void> PcdProfile::validate() const
{
    struct Field
    {
        const char *name;
        double value;
    };
    const Field fields[] = {
        {"lateral_stiffness", lateralStiffnessNPerM},
        {"cocking_stiffness", cockingStiffnessNmPerRad},
        {"axial_stiffness", axialStiffnessNPerM},
        {"torsion_stiffness", torsionStiffnessNmPerRad},
        {"lateral_range", lateralRangeM},
        {"cocking_range", cockingRangeRad},
        {"torsion_range", torsionRangeRad},
        {"axial_range", axialRangeM},
        {"compression_capacity", compressionCapacityN},
        {"tension_capacity", tensionCapacityN},
        {"lateral_capacity", lateralCapacityN},
        {"cocking_capacity", cockingCapacityNm},
        {"hard_stop_factor", hardStopFactor},
        {"residual_stiffness_fraction", residualStiffnessFraction},
        {"compliance_centre_to_tip", complianceCentreToTipM},
        {"sensor_to_compliance_centre", sensorToComplianceCentreM},
    };
    for (const Field &f : fields)
        if (!positive(f.value))
            return calibration::makeError(QStringLiteral("must be a positive finite number"), {}, 0,
                                          QString::fromLatin1(f.name));
    if (residualStiffnessFraction >= 1.0)
        return calibration::makeError(QStringLiteral("must be below 1"), {}, 0,
                                      QStringLiteral("residual_stiffness_fraction"));
    if (hardStopFactor < 1.0)
        return calibration::makeError(QStringLiteral("must be at least 1"), {}, 0,
                                      QStringLiteral("hard_stop_factor"));
    return {};
}

} // namespace sc::core::sim
