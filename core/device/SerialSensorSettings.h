#pragma once

#include "core/device/DaqProtocol.h"
#include "core/device/SerialSettings.h"

#include <cstddef>

namespace sc::core::device {

/// @brief Settings of the sensor DAQ link: the port, the mode and the sample queue.
struct SerialSensorSettings
{
    SerialSensorSettings()
    {
        serial.baudRate = 115200; // App. F4: "Serial link RS 232 (maximum 115200 bauds)"
        serial.responseTimeoutMs = 200;
    }

    SerialSettings serial;
    SensorMode mode = SensorMode::Polled;
    /// Streaming: samples kept for readAvailable() between two calls (65 s at 1 kHz); older
    /// ones are dropped and counted as overflow.
    std::size_t queueCapacity = 1u << 16;
};

} // namespace sc::core::device
