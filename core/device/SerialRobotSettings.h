#pragma once

#include "calibration/Units.h"
#include "core/cell/Pose.h"
#include "core/device/SerialSettings.h"

#include <optional>

namespace sc::core::device {

/**
 * @brief Settings of the Adept controller link: the port (9600 8N1 as in App. G) and how a
 * move is confirmed — by polling `where` until the pose is within tolerance, never by the
 * thesis' fixed `delai(1000)`.
 */
struct SerialRobotSettings
{
    SerialSettings serial; ///< default 9600 baud, 1 s answer timeout
    /// Position tolerance of "target reached": the ±0.003 in accuracy of Table XII.
    double positionToleranceM = 0.003 * calibration::units::kMetrePerInch;
    /// Angle tolerance; Table XII gives none for joint 4, 0.05° is ten times the sim's resolution.
    double angleToleranceRad = calibration::units::deg(0.05);
    int moveTimeoutMs = 15000; ///< a move round trip takes about 1 s (§7.3.10); 15 s is a stuck robot
    int pollIntervalMs = 10; ///< pause between `where` polls while a move runs
    /// Where `home` ends; unset: home is done when `where` reports the same pose homeSettlePolls times.
    std::optional<cell::Pose> homePose;
    int homeSettlePolls = 3;
};

} // namespace sc::core::device
