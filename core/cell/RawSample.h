#pragma once

#include <QMetaType>

#include <array>
#include <cstdint>

namespace sc::core::cell {

/**
 * @brief One reading of the sensor DAQ: six 16-bit bipolar ADC samples (App. B4, F4), one per
 * strain-gauge element, as the card sends them; plus the link's sequence number and host time.
 */
struct RawSample
{
    std::array<std::int16_t, 6> counts {};
    std::uint32_t sequence = 0; ///< frame sequence (streaming) or poll counter (polled)
    std::int64_t hostTimeNs = 0; ///< monotonic host time of reception
};

} // namespace sc::core::cell

Q_DECLARE_METATYPE(sc::core::cell::RawSample)
