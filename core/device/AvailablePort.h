#pragma once

#include <QString>

#include <cstdint>
#include <optional>

namespace sc::core::device {

/**
 * @brief A serial port the system offers, as plain values (PortEnumerator): what a GUI lists
 * without touching the serial-port API.
 */
struct AvailablePort
{
    QString path; ///< what SerialSettings::port takes, e.g. /dev/ttyUSB0 or COM3
    QString name; ///< the short name, e.g. ttyUSB0
    QString description;
    QString manufacturer;
    QString serialNumber;
    std::optional<std::uint16_t> vendorId; ///< USB adapters only
    std::optional<std::uint16_t> productId;
};

} // namespace sc::core::device
