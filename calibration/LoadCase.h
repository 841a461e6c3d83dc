#pragma once

#include "calibration/Wrench.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>

namespace sc::calibration {

/**
 * @brief One known load applied to the assembled sensor: a force of @c magnitudeN along the
 * unit @c direction acting at @c pointM (sensor frame, metres), and the six element voltages
 * measured under it. The wrench about the sensor origin is [F·u; p × F·u].
 */
struct LoadCase
{
    int line = 0; ///< source line (0 when built in code)
    double magnitudeN = 0.0;
    Eigen::Vector3d direction = Eigen::Vector3d::UnitZ(); ///< unit vector
    Eigen::Vector3d pointM = Eigen::Vector3d::Zero();
    std::array<double, 6> volts {}; ///< element 1..6 outputs, V

    /// The applied wrench about the sensor origin (N, N·m).
    Wrench applied() const
    {
        const Eigen::Vector3d f = magnitudeN * direction;
        const Eigen::Vector3d m = pointM.cross(f);
        Wrench w;
        for (int i = 0; i < 3; ++i) {
            w.v[static_cast<std::size_t>(i)] = f(i);
            w.v[static_cast<std::size_t>(i + 3)] = m(i);
        }
        return w;
    }
};

} // namespace sc::calibration
