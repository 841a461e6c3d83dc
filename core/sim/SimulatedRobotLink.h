#pragma once

#include "core/cell/RobotLink.h"
#include "core/sim/SimulatedCell.h"

#include <memory>

namespace sc::core::sim {

/**
 * @brief The robot link of the simulated cell: the same RobotLink the Adept serial link
 * implements, backed by a shared SimulatedCell. Time is simulated (move-time model).
 */
class SimulatedRobotLink : public cell::RobotLink
{
public:
    explicit SimulatedRobotLink(std::shared_ptr<SimulatedCell> cell);

    QString description() const override { return QStringLiteral("simulated SCARA"); }
    Expected<void> open() override;
    void close() override { m_open = false; }
    bool isOpen() const override { return m_open; }

    Expected<cell::Pose> where() override;
    Expected<cell::Pose> moveTo(const cell::Pose &target) override;
    Expected<void> setGripperClosed(bool closed) override;
    Expected<cell::Pose> home() override;
    /// One command for the whole motion (§5.7), steps evaluated by @p stop.
    Expected<cell::GuardedMoveResult> guardedMoveTo(const cell::Pose &target, double stepM, double stepRad,
                                                    const cell::GuardPredicate &stop) override;
    double elapsedSeconds() const override { return m_cell->elapsedSeconds(); }

    /// The shared cell behind the link; the link keeps it alive.
    SimulatedCell &cell() { return *m_cell; }

private:
    Expected<void> requireOpen() const;

    std::shared_ptr<SimulatedCell> m_cell;
    bool m_open = false;
};

} // namespace sc::core::sim
