#include "core/live/PayloadCompensation.h"

#include "calibration/Units.h"

#include <Eigen/Geometry>

#include <cmath>

namespace sc::core::live {

using calibration::makeError;
using calibration::Wrench;

calibration::Expected<PayloadCompensation> PayloadCompensation::create(const Payload &payload)
{
    if (!(std::isfinite(payload.massKg) && payload.massKg >= 0.0 && payload.massKg < kMaxMassKg))
        return makeError(
            QStringLiteral("must be a finite mass in [0, %1) kg, got %2").arg(kMaxMassKg).arg(payload.massKg),
            {}, 0, QStringLiteral("mass_kg"));
    const double com[3] = {payload.comX, payload.comY, payload.comZ};
    const char *names[3] = {"com_x_m", "com_y_m", "com_z_m"};
    for (int i = 0; i < 3; ++i) {
        if (!std::isfinite(com[i]) || std::abs(com[i]) > kMaxComDistanceM)
            return makeError(QStringLiteral("must be a finite distance within ±%1 m of the sensor, got %2")
                                 .arg(kMaxComDistanceM)
                                 .arg(com[i]),
                             {}, 0, QString::fromLatin1(names[i]));
    }
    PayloadCompensation c;
    c.m_payload = payload;
    return c;
}

Eigen::Matrix3d PayloadCompensation::scaraOrientation(double thetaRad)
{
    return Eigen::AngleAxisd(thetaRad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
}

Eigen::Vector3d PayloadCompensation::gravityInSensor(const Eigen::Matrix3d &sensorToBase)
{
    const Eigen::Vector3d gBase(0.0, 0.0, -calibration::units::kStandardGravity);
    return sensorToBase.transpose() * gBase;
}

Wrench PayloadCompensation::payloadWrench(const Eigen::Matrix3d &sensorToBase) const
{
    // The sensor holds the payload: F = −m·g, M = c × F (both at the S origin, in S).
    const Eigen::Vector3d force = -m_payload.massKg * gravityInSensor(sensorToBase);
    const Eigen::Vector3d com(m_payload.comX, m_payload.comY, m_payload.comZ);
    const Eigen::Vector3d moment = com.cross(force);
    Wrench w;
    for (int i = 0; i < 3; ++i) {
        w.v[static_cast<std::size_t>(i)] = force(i);
        w.v[static_cast<std::size_t>(i + 3)] = moment(i);
    }
    return w;
}

Wrench PayloadCompensation::compensate(const Wrench &reading, const Eigen::Matrix3d &sensorToBase) const
{
    if (m_payload.massKg == 0.0)
        return reading;
    return reading - payloadWrench(sensorToBase);
}

} // namespace sc::core::live
