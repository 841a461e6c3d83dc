#include "core/device/PortEnumerator.h"

#include <QSerialPortInfo>

namespace sc::core::device {

std::vector<AvailablePort> PortEnumerator::availablePorts()
{
    std::vector<AvailablePort> out;
    const auto infos = QSerialPortInfo::availablePorts();
    out.reserve(static_cast<std::size_t>(infos.size()));
    for (const QSerialPortInfo &info : infos) {
        AvailablePort p;
        p.path = info.systemLocation();
        p.name = info.portName();
        p.description = info.description();
        p.manufacturer = info.manufacturer();
        p.serialNumber = info.serialNumber();
        if (info.hasVendorIdentifier())
            p.vendorId = info.vendorIdentifier();
        if (info.hasProductIdentifier())
            p.productId = info.productIdentifier();
        out.push_back(std::move(p));
    }
    return out;
}

} // namespace sc::core::device
