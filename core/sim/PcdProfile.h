#pragma once

#include "calibration/Expected.h"
#include "calibration/Units.h"

namespace sc::core::sim {

using calibration::Error;
using calibration::Expected;

/**
 * @brief The passive compliance device (thesis §4.3, App. C, Table IV), SI units.
 *
 * Stiffness, ranges and capacities are Table IV's; the axial travel is the float's clearance
 * of 2.5 mm each side (App. C1), beyond which the float bottoms on the housing (hard stop).
 * Table IV gives no torsional stiffness: ours is the lateral stiffness acting at the spring
 * circle (six springs on a radius of about 0.9 in inside the Ø2.75 in housing): 42 lb/in ·
 * (0.9 in)² ≈ 34 lb·in/rad — an estimate, editable. When a load capacity or the torsion range
 * is exceeded the springs dislocate (§4.3 item 7): the device then carries almost nothing
 * (residualStiffnessFraction of its stiffness), so Fz drops suddenly, until reset.
 */
struct PcdProfile
{
    double lateralStiffnessNPerM
        = 42.0 * calibration::units::kNewtonPerLbf / calibration::units::kMetrePerInch; ///< 42 lb/in
    double cockingStiffnessNmPerRad
        = 1280.0 * calibration::units::kNewtonPerLbf * calibration::units::kMetrePerInch; ///< 1280 lb·in/rad
    double axialStiffnessNPerM = 84.0 * calibration::units::kNewtonPerLbf
        / calibration::units::kMetrePerInch; ///< 84 lb/in (App. C2)
    double torsionStiffnessNmPerRad = 34.0 * calibration::units::kNewtonPerLbf
        * calibration::units::kMetrePerInch; ///< estimate, see above

    double lateralRangeM = 0.1 * calibration::units::kMetrePerInch; ///< 0.1 in
    double cockingRangeRad = calibration::units::deg(2.0); ///< 2°
    double torsionRangeRad = calibration::units::deg(5.0); ///< 5°
    double axialRangeM = 2.5e-3; ///< float clearance, App. C1

    double compressionCapacityN = 84.0 * calibration::units::kNewtonPerLbf; ///< 84 lb
    double tensionCapacityN = 56.0 * calibration::units::kNewtonPerLbf; ///< 56 lb
    double lateralCapacityN = 4.0 * calibration::units::kNewtonPerLbf; ///< 4 lb
    double cockingCapacityNm
        = 18.0 * calibration::units::kNewtonPerLbf * calibration::units::kMetrePerInch; ///< 18 lb·in

    /// Stiffness of the hard stops beyond the ranges, as a multiple of the spring stiffness.
    double hardStopFactor = 200.0;
    /// Stiffness left when dislocated, as a fraction of the spring stiffness.
    double residualStiffnessFraction = 0.02;

    /// Compliance centre to shaft tip along the shaft axis: L_g of Eq. 5.3 (assumption: gripper
    /// fingers plus the shaft below them).
    double complianceCentreToTipM = 0.110;
    /// Sensor origin to compliance centre along the tool axis (sensor plate, PCD half height
    /// 2.80 in / 2, Table IV).
    double sensorToComplianceCentreM = 0.045;

    /// @brief Checks every field; the error names the field.
    Expected<void> validate() const;
};

} // namespace sc::core::sim
