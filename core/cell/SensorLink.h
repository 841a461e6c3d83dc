#pragma once

#include "calibration/Expected.h"
#include "core/cell/RawSample.h"

#include <QString>

#include <cstdint>

namespace sc::core::cell {

using calibration::Expected;

/**
 * @brief Counters a sensor link keeps so that lost data is visible, never silent.
 */
struct SensorLinkStats
{
    std::uint64_t samples = 0;
    std::uint64_t lost = 0; ///< gaps in the sequence numbers
    std::uint64_t duplicated = 0;
    std::uint64_t corrupt = 0; ///< CRC or framing failures
};

/**
 * @brief The one interface in front of every wrist-sensor source: the simulated sensor chain
 * and the DAQ card over a serial port (polled, App. B4; or framed streaming).
 *
 * read() returns the most recent sample (polled: asks the card and waits for its answer).
 * Conversion of counts to a wrench is not the link's business: the app's forward chain
 * (calibration) does it, identically for every link.
 */
class SensorLink
{
public:
    virtual ~SensorLink() = default;

    /// Human-readable description, e.g. "simulated wrist sensor (16-bit DAQ)".
    virtual QString description() const = 0;
    /// Connects to the sensor; call it on the thread that will read. The error says why.
    virtual Expected<void> open() = 0;
    /// Disconnects; read() fails until the next open() (no automatic reconnect after it).
    virtual void close() = 0;
    /// False before open(), after close(), and after an unplug of a serial link.
    virtual bool isOpen() const = 0;

    /// One sample taken after the call began (raw int16 counts); an error on a closed or lost link,
    /// a timeout or a garbled answer. Blocks up to the link's answer timeout.
    virtual Expected<RawSample> read() = 0;
    /// Counters since the link was made; open() and reconnects do not reset them.
    virtual SensorLinkStats stats() const = 0;
};

} // namespace sc::core::cell
