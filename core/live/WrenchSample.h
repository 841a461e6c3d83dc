#pragma once

#include "calibration/Wrench.h"

#include <QMetaType>

#include <array>
#include <cstdint>

namespace sc::core::live {

/**
 * @brief One reading of the wrist sensor as the worker hands it to the display and the
 * recorder: the raw ADC counts, the wrench after the chain, tare and payload compensation, and
 * when it was taken.
 */
struct WrenchSample
{
    double timeS = 0.0; ///< seconds since the stream started (cell clock: simulated or monotonic)
    std::uint32_t sequence = 0; ///< the link's sequence number (gaps = lost samples)
    std::array<std::int16_t, 6> counts {}; ///< ADC counts per element (App. B4)
    calibration::Wrench wrench; ///< N, N·m at the tool point, tare and payload removed
};

} // namespace sc::core::live

Q_DECLARE_METATYPE(sc::core::live::WrenchSample)
