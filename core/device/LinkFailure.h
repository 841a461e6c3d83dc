#pragma once

#include <QString>

namespace sc::core::device {

/// @brief What kind of trouble a serial link last had, so the worker can decide (retract when
/// the robot still answers, reconnect after an unplug) without parsing messages.
enum class LinkFailure {
    None,
    NotFound, ///< the port does not exist (unplugged adapter, emulator not running)
    Busy, ///< the port is held by another program (lock file or exclusive open)
    OpenFailed, ///< other open or configuration failure
    NotOpen, ///< a call on a link that is closed
    Timeout, ///< the device was silent for the bounded wait
    Garbage, ///< bytes that do not follow the protocol
    ShortFrame, ///< an answer that stopped part-way
    Disconnected, ///< the port went away while open (ResourceError, read/write error, hang-up)
    Cancelled, ///< the owner cancelled the call
    NotReached, ///< a move did not reach its target within tolerance in time
};

/// @brief Lower-case name, e.g. "timeout".
inline QString linkFailureName(LinkFailure failure)
{
    switch (failure) {
    case LinkFailure::None:
        return QStringLiteral("none");
    case LinkFailure::NotFound:
        return QStringLiteral("not found");
    case LinkFailure::Busy:
        return QStringLiteral("busy");
    case LinkFailure::OpenFailed:
        return QStringLiteral("open failed");
    case LinkFailure::NotOpen:
        return QStringLiteral("not open");
    case LinkFailure::Timeout:
        return QStringLiteral("timeout");
    case LinkFailure::Garbage:
        return QStringLiteral("garbage");
    case LinkFailure::ShortFrame:
        return QStringLiteral("short frame");
    case LinkFailure::Disconnected:
        return QStringLiteral("disconnected");
    case LinkFailure::Cancelled:
        return QStringLiteral("cancelled");
    case LinkFailure::NotReached:
        return QStringLiteral("not reached");
    }
    return QStringLiteral("unknown");
}

} // namespace sc::core::device
