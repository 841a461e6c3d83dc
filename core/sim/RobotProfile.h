#pragma once

#include "calibration/Expected.h"
#include "calibration/Units.h"
#include "core/cell/Pose.h"

namespace sc::core::sim {

using calibration::Error;
using calibration::Expected;

/**
 * @brief The simulated Adept SCARA (thesis App. F, Table XII) and its move-time model, SI.
 *
 * Table XII gives the X/Y resolution (0.00036 in), repeatability (0.001 in, taken as 3σ of a
 * per-move Gaussian error: one draw per command, and a guarded move's path runs from the last
 * command's error to its own) and accuracy (±0.003 in, a constant offset per cell drawn from the
 * seed within ±accuracy per axis), the reach (9.8 to 21.5 in), the Z stroke (8 in) and the joint-4
 * rotation (554°, i.e. ±277°). It gives nothing for Z and θ errors: Z uses the X/Y figures and θ
 * a resolution of 0.005° and a repeatability of 0.01° (assumptions). The base frame has its Z = 0
 * at the hole's top face; the hole's nominal axis is at (holeX, holeY).
 *
 * Time: the thesis waits one second after every command (App. G, `delay(1000)` in
 * PRELIM::MOVE), so a commanded move, a gripper command and home cost secondsPerMove; a guarded
 * move (§5.7, one command at reduced speed) costs secondsPerMove plus secondsPerGuardedStep per
 * step it took.
 */
struct RobotProfile
{
    double resolutionM = 0.00036 * calibration::units::kMetrePerInch;
    double repeatabilityM = 0.001 * calibration::units::kMetrePerInch;
    double accuracyM = 0.003 * calibration::units::kMetrePerInch;
    double thetaResolutionRad = calibration::units::deg(0.005);
    double thetaRepeatabilityRad = calibration::units::deg(0.01);

    double minReachM = 9.8 * calibration::units::kMetrePerInch;
    double maxReachM = 21.5 * calibration::units::kMetrePerInch;
    double zMinM = -0.060;
    double zStrokeM = 8.0 * calibration::units::kMetrePerInch;
    double thetaLimitRad = calibration::units::deg(277.0);

    double holeX = 0.400; ///< nominal hole axis in the base frame, m
    double holeY = 0.000;
    cell::Pose homePose {0.400, 0.200, 0.100, 0.0};

    double secondsPerMove = 1.0;
    double secondsPerGuardedStep = 0.0;

    bool errorsEnabled = true; ///< repeatability and accuracy errors (off: an ideal robot)

    /// @brief Checks every field (and that home and the hole are reachable); names the field.
    Expected<void> validate() const;
    /// @brief An error naming the axis when @p p is outside the joint limits.
    Expected<void> checkLimits(const cell::Pose &p) const;
};

} // namespace sc::core::sim
