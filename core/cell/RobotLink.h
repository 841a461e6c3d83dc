#pragma once

#include "calibration/Expected.h"
#include "core/cell/Pose.h"

#include <QString>

#include <algorithm>
#include <cmath>
#include <functional>

namespace sc::core::cell {

using calibration::Expected;

/**
 * @brief How a guarded move (§5.7) ended: the pose reached, whether the guard stopped it
 * before the target, and how many steps it took.
 */
struct GuardedMoveResult
{
    Pose reached;
    bool stopped = false;
    int steps = 0;
};

/// Evaluated after every step of a guarded move, at the pose reached (typically it reads the
/// sensor link and compares a force with a level); true stops the move there.
using GuardPredicate = std::function<bool(const Pose &)>;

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

    /// Connects to the robot; call it on the thread that will use the link. The error says why
    /// (port missing or held by another program, for the serial link).
    virtual Expected<void> open() = 0;
    /// Disconnects; calls fail until the next open() (no automatic reconnect after it).
    virtual void close() = 0;
    /// False before open(), after close(), and after an unplug of a serial link.
    virtual bool isOpen() const = 0;

    /// Current pose as the controller reports it.
    virtual Expected<Pose> where() = 0;
    /// Move to @p target and return the pose reached.
    virtual Expected<Pose> moveTo(const Pose &target) = 0;
    /// Closes (true) or opens the gripper. The Adept does not answer this command: success means
    /// the controller answered a `where` after it, not that the gripper moved.
    virtual Expected<void> setGripperClosed(bool closed) = 0;
    /// Moves to the controller's home pose; returns the pose reached.
    virtual Expected<Pose> home() = 0;

    /**
     * @brief A guarded move (§5.7): toward @p target in straight-line steps of at most @p stepM
     * (X, Y, Z) and @p stepRad (θ), calling @p stop after each step; the move ends at the first
     * step where @p stop returns true, or at the target.
     *
     * The default issues one moveTo per step, which any controller that can move can do (on the
     * Adept: a 0x02 move per step, the host reading the DAQ in between). A link may override it
     * to run the steps faster (the simulated cell charges it as one command).
     */
    virtual Expected<GuardedMoveResult> guardedMoveTo(const Pose &target, double stepM, double stepRad,
                                                      const GuardPredicate &stop)
    {
        auto start = where();
        if (!start)
            return start.error();
        if (!(stepM > 0.0) || !(stepRad > 0.0))
            return calibration::makeError(QStringLiteral("guarded move: step sizes must be positive"));
        const Pose a = *start;
        const double n = std::max({std::hypot(target.x - a.x, target.y - a.y, target.z - a.z) / stepM,
                                   std::abs(target.theta - a.theta) / stepRad, 1.0});
        const int steps = static_cast<int>(std::ceil(n - 1e-9));
        GuardedMoveResult result;
        result.reached = a;
        for (int k = 1; k <= steps; ++k) {
            const double t = static_cast<double>(k) / steps;
            const Pose p {a.x + t * (target.x - a.x), a.y + t * (target.y - a.y), a.z + t * (target.z - a.z),
                          a.theta + t * (target.theta - a.theta)};
            auto reached = moveTo(p);
            if (!reached)
                return reached.error();
            result.reached = *reached;
            result.steps = k;
            if (stop && stop(*reached)) {
                result.stopped = true;
                break;
            }
        }
        return result;
    }

    /// Simulated seconds (or wall seconds on a real cell) spent in moves so far; the cycle-time
    /// clock of the assembly reports.
    virtual double elapsedSeconds() const = 0;
};

} // namespace sc::core::cell
