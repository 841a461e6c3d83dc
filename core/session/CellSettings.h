#pragma once

#include "core/device/SerialRobotSettings.h"
#include "core/device/SerialSensorSettings.h"

#include <QMetaType>

#include <cstdint>

namespace sc::core::session {

/**
 * @brief Which cell the worker drives: the simulated cell (the embedded default) or the real
 * one over two serial ports (App. F, G).
 */
struct CellSettings
{
    enum class Kind : std::uint8_t { Simulated, Serial };
    Kind kind = Kind::Simulated;
    device::SerialRobotSettings robot; ///< used when kind == Serial
    device::SerialSensorSettings sensor; ///< used when kind == Serial
};

} // namespace sc::core::session

Q_DECLARE_METATYPE(sc::core::session::CellSettings)
