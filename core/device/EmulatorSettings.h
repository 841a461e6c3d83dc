#pragma once

#include "core/device/DaqProtocol.h"
#include "core/device/FaultSpec.h"

#include <QString>

#include <vector>

namespace sc::core::device {

/// @brief What the emulator serves and how (see Emulator).
struct EmulatorSettings
{
    QString robotLinkPath; ///< symlink to the robot pty; empty: only the /dev/pts name
    QString sensorLinkPath; ///< symlink to the sensor pty; empty: only the /dev/pts name
    SensorMode mode = SensorMode::Polled;
    double rateHz = 1000.0; ///< streaming frame rate
    std::vector<FaultSpec> faults; ///< scheduled faults
    /// Time the emulated robot takes for a move: `where` reports intermediate poses meanwhile,
    /// so a host must poll until the target is reached (0: moves complete at once).
    int moveDurationMs = 0;

    static constexpr double kMaxRateHz = 20000.0;
};

} // namespace sc::core::device
