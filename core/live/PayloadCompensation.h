#pragma once

#include "calibration/Expected.h"
#include "calibration/Wrench.h"

#include <Eigen/Core>

namespace sc::core::live {

/**
 * @brief What hangs below the sensor (gripper, shaft, PCD): its mass and its centre of mass in
 * the sensor frame S (m). SI.
 */
struct Payload
{
    double massKg = 0.0;
    double comX = 0.0; ///< m, sensor frame
    double comY = 0.0;
    double comZ = 0.0; ///< m; negative: below the sensor (the tool hangs from it)

    friend bool operator==(const Payload &, const Payload &) = default;
};

/**
 * @brief Removes the payload's weight from a reading so that what is left is the contact alone.
 *
 * Sign convention of core/sim/FRAMES.md: a reading is the wrench the sensor applies to the
 * tool, at the S origin, in S. Holding the payload still, the sensor applies F = −m·g (g in S,
 * pointing down) and M = c × F (c the centre of mass), so the compensated reading is
 * reading − [F; c × F].
 *
 * The gravity vector in S is R_SB·g_B with R_SB the transpose of the tool orientation. On the
 * SCARA the tool axis stays vertical and joint 4 turns S about that vertical, so g_S = (0, 0,
 * −g) for every θ: the payload wrench of a SCARA does not change with θ (a rotation about the
 * gravity direction leaves gravity unchanged). The orientation is still an argument, so that a
 * tilted mount or another robot is handled by the same code, and the θ-invariance is tested
 * rather than assumed.
 *
 * Unlike a tare, the compensation stays right when the payload changes after the tare (the
 * gripper picks up the shaft): tare with the bare gripper, then compensate with the mass of
 * what is held.
 */
class PayloadCompensation
{
public:
    /// @brief A compensation for @p payload; refuses a mass outside [0, 20) kg and a centre of
    /// mass that is not finite or more than 1 m from the sensor, naming the field.
    static calibration::Expected<PayloadCompensation> create(const Payload &payload);
    /// @brief No payload: compensate() returns the reading unchanged.
    PayloadCompensation() = default;

    /// @brief Orientation of a SCARA tool: S is the base frame turned by @p thetaRad about +Z
    /// (core/sim/FRAMES.md).
    static Eigen::Matrix3d scaraOrientation(double thetaRad);
    /// @brief The gravity acceleration (m/s²) in S for the tool orientation @p sensorToBase.
    static Eigen::Vector3d gravityInSensor(const Eigen::Matrix3d &sensorToBase);

    /// @brief The wrench the sensor reads from the payload alone (N, N·m, S).
    calibration::Wrench payloadWrench(const Eigen::Matrix3d &sensorToBase) const;
    /// @brief @p reading minus the payload wrench.
    calibration::Wrench compensate(const calibration::Wrench &reading,
                                   const Eigen::Matrix3d &sensorToBase) const;
    /// @brief SCARA shorthand: the orientation from θ.
    calibration::Wrench compensate(const calibration::Wrench &reading, double thetaRad) const
    {
        return compensate(reading, scaraOrientation(thetaRad));
    }

    /// @brief The payload modelled (mass 0 for a default-constructed compensation).
    const Payload &payload() const { return m_payload; }

    static constexpr double kMaxMassKg = 20.0; ///< the sim's tool-mass limit; far above the cell's 1.2 kg
    static constexpr double kMaxComDistanceM = 1.0;

private:
    Payload m_payload;
};

} // namespace sc::core::live
