#pragma once

#include "core/device/AvailablePort.h"

#include <vector>

namespace sc::core::device {

/**
 * @brief Lists the serial ports of the system (QSerialPortInfo) as AvailablePort values, so
 * that the UI layer never talks to the serial-port API itself.
 */
class PortEnumerator
{
public:
    /// @brief The ports the system offers now, in the order the system lists them.
    static std::vector<AvailablePort> availablePorts();
};

} // namespace sc::core::device
