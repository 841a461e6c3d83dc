#pragma once

#include <cstdint>

namespace sc::core::device {

/// @brief What the emulator has done so far (a snapshot; counters only grow).
struct EmulatorStats
{
    std::uint64_t robotCommands = 0; ///< commands received (units of the robot)
    std::uint64_t robotProtocolErrors = 0; ///< invalid command bytes, bad move fields
    std::uint64_t backendErrors = 0; ///< calls the backing cell refused (limits, ...)
    std::uint64_t sensorUnits = 0; ///< frames produced (streaming) or polls answered
    std::uint64_t framesSent = 0; ///< frames actually written (streaming)
    std::uint64_t unsentBytes = 0; ///< bytes the pty would not take (nobody reading)
    std::uint64_t faultsFired = 0;
    std::uint64_t scheduleSlips = 0; ///< times the stream fell so far behind that it re-based
    std::uint64_t disconnects = 0;
    std::uint64_t reconnects = 0;
    double streamSeconds = 0.0; ///< first to last frame
    double achievedRateHz = 0.0; ///< frames per second over streamSeconds
};

} // namespace sc::core::device
