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
 * corrupt frame therefore also shows as one lost sample), a repeated number or one at most
 * kDuplicateWindow behind counts as duplicated and is not delivered. A number further behind is
 * a DAQ that restarted its count (a reset or power cycle of the card): it is counted as a
 * sequence reset, taken as the new baseline and delivered, with no loss counted (how many frames
 * the restart cost cannot be known). A forward gap of 32768 frames or more cannot be told from a
 * restart (32 s at 1 kHz); the link resets the sequence after a reconnect for that reason.
 */
class DaqStreamDecoder
{
public:
    /// A frame at most this many numbers behind the last one is a duplicate (a repeated or
    /// late frame), further behind a restart of the card's count.
    static constexpr std::uint16_t kDuplicateWindow = 16;

    DaqStreamDecoder();

    /// @brief Decodes @p size bytes; appends the good, new samples to @p out stamped @p hostTimeNs.
    void feed(const char *data, qsizetype size, std::vector<cell::RawSample> &out, std::int64_t hostTimeNs);
    /// @brief Forgets buffered bytes and the last sequence number (counters kept).
    void resynchronise();
    /// @brief Everything back to zero.
    void reset();

    /// @brief Samples delivered, lost, duplicated and corrupt since construction or reset().
    cell::SensorLinkStats stats() const { return m_stats; }
    /// @brief Bytes skipped while resynchronising: those before a sync, and one per corrupt frame.
    std::uint64_t discardedBytes() const { return m_discarded; }
    /// @brief Times the sequence jumped back beyond kDuplicateWindow (a card reset) and was
    /// taken as the new baseline.
    std::uint64_t sequenceResets() const { return m_sequenceResets; }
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
    std::uint64_t m_sequenceResets = 0;
};

} // namespace sc::core::device
