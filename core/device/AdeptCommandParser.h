#pragma once

#include "core/device/AdeptProtocol.h"

#include <QByteArray>

#include <array>
#include <optional>
#include <vector>

namespace sc::core::device {

/// @brief One command as the controller receives it (the emulator's view of the protocol).
struct AdeptRequest
{
    AdeptCommand command = AdeptCommand::Where;
    std::array<double, AdeptProtocol::kFieldCount> fields {}; ///< move target, mm and degrees
};

/**
 * @brief Incremental parser of what the host sends to the controller (emulator side): command
 * bytes, and for a move the four number lines. Unknown command bytes and bad move fields are
 * reported and skipped, the way the controller program of App. G answers "Invalid command" and
 * waits for the next one.
 */
class AdeptCommandParser
{
public:
    /// @brief A parsed command or a protocol error, in arrival order.
    struct Event
    {
        std::optional<AdeptRequest> request;
        std::optional<Error> error;
    };

    /// @brief Consumes @p bytes; returns the commands (and errors) they complete.
    std::vector<Event> feed(QByteArrayView bytes);
    /// @brief Forgets a move half received; ready for the next command byte.
    void reset();
    /// @brief True while a move's fields are still being received.
    bool inMove() const { return m_inMove; }

private:
    bool m_inMove = false;
    AdeptRequest m_move;
    int m_field = 0;
    QByteArray m_line;
    bool m_sawCr = false;
    std::optional<Error> m_bad; ///< first problem of the move being read
};

} // namespace sc::core::device
