#pragma once

#include "core/cell/RawSample.h"
#include "core/cell/SensorLink.h"

#include <QByteArray>

#include <cstdint>
#include <vector>

namespace sc::core::device {

/**
 * @brief Incremental decoder of the DAQ streaming frames (layout in DaqProtocol).
 *
 * Bytes arrive in arbitrary pieces. The decoder looks for the sync bytes, checks the CRC and
 * resynchronises after garbage: bytes before a sync are discarded (and counted), a frame whose
 * CRC fails counts as corrupt and the search resumes one byte after its sync. Sequence numbers
 * (16-bit, extended here to 32 bits) give the losses: a gap of n counts n − 1 lost samples (a
 * corrupt frame therefore also shows as one lost sample), a repeated or older number counts as
 * duplicated and is not delivered. A gap of 32768 frames or more cannot be told from an old
 * frame (32 s at 1 kHz); the link resets the sequence after a reconnect for that reason.
 */
class DaqStreamDecoder
{
public:
    DaqStreamDecoder();

    /// @brief Decodes @p size bytes; appends the good, new samples to @p out stamped @p hostTimeNs.
    void feed(const char *data, qsizetype size, std::vector<cell::RawSample> &out, std::int64_t hostTimeNs);
    /// @brief Forgets buffered bytes and the last sequence number (counters kept).
    void resynchronise();
    /// @brief Everything back to zero.
    void reset();

    cell::SensorLinkStats stats() const { return m_stats; }
    std::uint64_t discardedBytes() const { return m_discarded; }
    /// @brief Bytes held waiting for the rest of a frame.
    qsizetype pendingBytes() const { return m_buffer.size() - m_start; }

private:
    void accept(const char *frame, std::vector<cell::RawSample> &out, std::int64_t hostTimeNs);

    QByteArray m_buffer;
    qsizetype m_start = 0;
    bool m_haveLast = false;
    std::uint16_t m_lastSequence = 0;
    std::uint32_t m_extended = 0;
    cell::SensorLinkStats m_stats;
    std::uint64_t m_discarded = 0;
};

} // namespace sc::core::device
