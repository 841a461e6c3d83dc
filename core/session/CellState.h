#pragma once

#include <QMetaType>
#include <QString>

#include <cstdint>

namespace sc::core::session {

/// @brief What the cell is doing, as the operator sees it.
enum class CellState : std::uint8_t {
    Disconnected = 0, ///< no links open
    Idle, ///< links open, shaft retracted, robot still
    Running, ///< a batch or a single step is in progress
    Stopping, ///< stop requested: finishing the current move, then retracting
    EStopped, ///< emergency stop: halted at once; needs a reset before the next start
    Faulted, ///< a link failed; the cell was made safe as far as the robot still answers
};

/// "disconnected", "idle", "running", "stopping", "e-stopped", "faulted".
QString cellStateName(CellState state);

} // namespace sc::core::session

Q_DECLARE_METATYPE(sc::core::session::CellState)
