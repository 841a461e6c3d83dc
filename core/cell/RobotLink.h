#pragma once

#include "calibration/Expected.h"
#include "core/cell/Pose.h"

#include <QString>

namespace sc::core::cell {

using calibration::Expected;

/**
 * @brief The one interface in front of every robot: the simulated SCARA and the Adept
 * controller over a serial port (App. G `ARUNrob.cpp`: where, move, close, open, home).
 *
 * Calls are synchronous and made on the worker thread that owns the link; a move returns when
 * the pose is reached (the serial link polls `where`), or with an error (timeout, lost link,
 * limit). Implementations never leave a move half-commanded on error.
 */
class RobotLink
{
public:
    virtual ~RobotLink() = default;

    /// Human-readable description, e.g. "simulated SCARA" or "Adept on /dev/ttyUSB0".
    virtual QString description() const = 0;

    virtual Expected<void> open() = 0;
    virtual void close() = 0;
    virtual bool isOpen() const = 0;

    /// Current pose as the controller reports it.
    virtual Expected<Pose> where() = 0;
    /// Move to @p target and return the pose reached.
    virtual Expected<Pose> moveTo(const Pose &target) = 0;
    virtual Expected<void> setGripperClosed(bool closed) = 0;
    virtual Expected<Pose> home() = 0;

    /// Simulated seconds (or wall seconds on a real cell) spent in moves so far; the cycle-time
    /// clock of the assembly reports.
    virtual double elapsedSeconds() const = 0;
};

} // namespace sc::core::cell
