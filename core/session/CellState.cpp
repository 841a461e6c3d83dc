#include "core/session/CellState.h"

namespace sc::core::session {

QString cellStateName(CellState state)
{
    switch (state) {
    case CellState::Disconnected:
        return QStringLiteral("disconnected");
    case CellState::Idle:
        return QStringLiteral("idle");
    case CellState::Running:
        return QStringLiteral("running");
    case CellState::Stopping:
        return QStringLiteral("stopping");
    case CellState::EStopped:
        return QStringLiteral("e-stopped");
    case CellState::Faulted:
        return QStringLiteral("faulted");
    }
    return QStringLiteral("unknown");
}

} // namespace sc::core::session
