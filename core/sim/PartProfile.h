#pragma once

#include "calibration/Expected.h"
#include "calibration/Units.h"

#include <QString>

namespace sc::core::sim {

using calibration::Error;
using calibration::Expected;

/**
 * @brief The shaft and the hole of one assembly: every dimension the contact model uses,
 * editable, with the defaults' sources cited (SI: m, rad).
 *
 * The splined pair is an SAE straight-sided spline, 6 splines, 7/8 in nominal, fit B ("to slide
 * when not under load"), hole clearance 0.05 mm (§7.3.1). SAE straight-sided proportions
 * (SAE J499 / Machinery's Handbook, 6-spline, fit B): minor diameter d = 0.850·D, tooth width
 * W = 0.250·D. The plain pair is Ø20 mm into Ø20.05 mm (§7.3.1). The thesis says both are
 * chamfered (§7.1 b) but gives no chamfer size: the 0.5 mm × 45° end chamfers and the 0.4 mm
 * × 45° tooth-end chamfers are our assumption, chosen so that a lateral error of σ = 0.5 mm
 * (§6.5) misses the chamfer about one time in seven and a phase error within ±10° (§3.3) is
 * captured by the tooth chamfers up to about ±4.5°, in line with Fig. 7.1's 0–5°.
 */
struct PartProfile
{
    enum class Kind { Spline, Plain };

    Kind kind = Kind::Spline;
    QString name = QStringLiteral("SAE 6B 7/8 in spline, fit B");

    double shaftDiameterM = 0.875 * calibration::units::kMetrePerInch; ///< major diameter D of the shaft
                                                                       ///< (spline) or its diameter (plain)
    double diametralClearanceM
        = 0.05e-3; ///< hole minus shaft, on the diameter and on the tooth width, §7.3.1
    double shaftChamferWidthM = 0.5e-3; ///< radial width of the shaft end chamfer (assumption)
    double shaftChamferAngleRad = 0.7853981633974483; ///< chamfer face angle from the axis (45°)
    double holeChamferWidthM = 0.5e-3; ///< radial width of the hole entry chamfer (assumption)
    double holeChamferAngleRad = 0.7853981633974483;
    double holeDepthM = 25.0e-3; ///< tip depth at which the shaft bottoms out (assumption)
    double shaftLengthM = 60.0e-3; ///< shaft length below the gripper (assumption)
    double frictionCoefficient = 0.2; ///< Coulomb μ, steel on steel, dry-to-lubricated (assumption)

    // Spline only.
    int splineCount = 6; ///< SAE 6-spline
    double minorDiameterRatio = 0.850; ///< d / D, SAE 6-spline fit B
    double toothWidthRatio = 0.250; ///< W / D, SAE 6-spline
    double toothChamferWidthM = 0.4e-3; ///< tangential width of each tooth-end chamfer, per part (assumption)
    double toothChamferAngleRad = 0.7853981633974483; ///< 45°

    /// @brief The splined default (SAE 6B 7/8 in, §7.3.1).
    static PartProfile spline();
    /// @brief The plain default: Ø20 mm shaft into a Ø20.05 mm hole (§7.3.1).
    static PartProfile plain();

    /// @brief Checks every field; the error names the field.
    Expected<void> validate() const;

    /// True for a splined pair (the spline fields apply), false for a plain one.
    bool isSpline() const { return kind == Kind::Spline; }
    /// D/2: the major radius of a spline, the radius of a plain shaft.
    double shaftRadiusM() const { return shaftDiameterM / 2.0; }
    /// (D + diametral clearance)/2.
    double holeRadiusM() const { return (shaftDiameterM + diametralClearanceM) / 2.0; }
    /// d = minorDiameterRatio·D (spline only).
    double minorDiameterM() const { return minorDiameterRatio * shaftDiameterM; }
    /// Mean radius of the tooth flanks, where tooth-end contact forces act.
    double toothMeanRadiusM() const { return (shaftDiameterM + minorDiameterM()) / 4.0; }
    /// Angular pitch of the splines, rad.
    double splinePitchRad() const;
    /// Sum of the shaft and hole chamfer widths: W of Eq. 5.2.
    double chamferSumM() const { return shaftChamferWidthM + holeChamferWidthM; }
};

} // namespace sc::core::sim
