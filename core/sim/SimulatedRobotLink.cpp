#include "core/sim/SimulatedRobotLink.h"

namespace sc::core::sim {

SimulatedRobotLink::SimulatedRobotLink(std::shared_ptr<SimulatedCell> cell)
    : m_cell(std::move(cell))
{ }

Expected<void> SimulatedRobotLink::open()
{
    m_open = true;
    return {};
}

Expected<void> SimulatedRobotLink::requireOpen() const
{
    if (!m_open)
        return calibration::makeError(QStringLiteral("simulated robot link is not open"));
    return {};
}

Expected<cell::Pose> SimulatedRobotLink::where()
{
    if (auto ok = requireOpen(); !ok)
        return ok.error();
    return m_cell->reportedPose();
}

Expected<cell::Pose> SimulatedRobotLink::moveTo(const cell::Pose &target)
{
    if (auto ok = requireOpen(); !ok)
        return ok.error();
    return m_cell->moveTo(target);
}

Expected<void> SimulatedRobotLink::setGripperClosed(bool closed)
{
    if (auto ok = requireOpen(); !ok)
        return ok;
    m_cell->setGripperClosed(closed);
    return {};
}

Expected<cell::Pose> SimulatedRobotLink::home()
{
    if (auto ok = requireOpen(); !ok)
        return ok.error();
    return m_cell->home();
}

Expected<cell::GuardedMoveResult> SimulatedRobotLink::guardedMoveTo(const cell::Pose &target, double stepM,
                                                                    double stepRad,
                                                                    const cell::GuardPredicate &stop)
{
    if (auto ok = requireOpen(); !ok)
        return ok.error();
    return m_cell->guardedMoveTo(target, stepM, stepRad, stop);
}

} // namespace sc::core::sim
