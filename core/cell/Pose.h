#pragma once

#include <QMetaType>

namespace sc::core::cell {

/**
 * @brief A SCARA pose: tool-point position in the robot base frame and rotation about Z.
 * SI inside the code: metres and radians (conversions to the controller's mm/deg are done by
 * the links).
 */
struct Pose
{
    double x = 0.0; ///< m
    double y = 0.0; ///< m
    double z = 0.0; ///< m, up positive
    double theta = 0.0; ///< rad, about +Z

    friend bool operator==(const Pose &, const Pose &) = default;
};

} // namespace sc::core::cell

Q_DECLARE_METATYPE(sc::core::cell::Pose)
