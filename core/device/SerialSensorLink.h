#pragma once

#include "core/cell/SensorLink.h"
#include "core/device/CancelToken.h"
#include "core/device/DaqStreamDecoder.h"
#include "core/device/LinkFailure.h"
#include "core/device/SerialPortIo.h"
#include "core/device/SerialSensorSettings.h"

#include <deque>
#include <vector>

namespace sc::core::device {

/**
 * @brief The sensor DAQ card over a serial port (App. B4, F4), as a cell::SensorLink; polled
 * (one byte out, 12 bytes back) or framed streaming (DaqProtocol).
 *
 * read() returns a sample measured after the call began: polled, it asks the card and waits for
 * the answer; streaming, it drains the port (every frame already there was measured before the
 * call, so before the move just made) and waits, bounded by the answer timeout, for the next
 * frame that arrives whole after that.
 * readAvailable() hands over every streamed sample (for plots and recording). Bounded waits,
 * cancellable from another thread; unplug, silence, short and garbled answers are clear
 * errors naming the port; the counters of SensorLinkStats never hide a loss.
 */
class SerialSensorLink : public cell::SensorLink
{
public:
    explicit SerialSensorLink(SerialSensorSettings settings);

    QString description() const override;
    Expected<void> open() override;
    void close() override;
    bool isOpen() const override;
    Expected<cell::RawSample> read() override;
    cell::SensorLinkStats stats() const override;

    /// @brief Streaming: every sample decoded since the last call, waiting up to @p waitMs for
    /// at least one (0: no wait). Polled: one read().
    Expected<std::vector<cell::RawSample>> readAvailable(int waitMs);
    /// @brief Closes and opens the port again (after an unplug, when the port is back); counts a
    /// reconnect and restarts the sequence baseline (the card's numbers may have wrapped meanwhile).
    Expected<void> reopen();
    /// @brief Cancel the call in progress (and later ones, until clearCancel()); any thread.
    void cancel() { m_cancel.cancel(); }
    /// @brief Re-arms the link after cancel().
    void clearCancel() { m_cancel.clear(); }
    /// @brief The token cancel() sets; lives as long as the link.
    CancelToken &cancelToken() { return m_cancel; }
    /// @brief The kind of the last failed call; None after the next sample read.
    LinkFailure lastFailure() const { return m_io.lastFailure(); }
    /// @brief The port, baud rate, mode and timeouts the link was opened with.
    const SerialSensorSettings &settings() const { return m_settings; }
    /// Bytes skipped while resynchronising (streaming) or dropped as stale before a poll.
    quint64 discardedBytes() const;
    /// Samples dropped because readAvailable() was not called often enough.
    quint64 queueOverflows() const { return m_overflow; }
    /// Successful reopen() calls, manual or automatic (autoReconnect).
    quint64 reconnects() const { return m_reconnects; }

private:
    Expected<void> ready(const QString &what);
    Expected<cell::RawSample> readPolled();
    void decode(const QByteArray &bytes);
    /// Reads and decodes until the port has nothing more.
    Expected<void> drain(const QString &what);
    Expected<void> waitForFrames(int waitMs, const QString &what, std::size_t minFrames = 1);

    /// Reads one drain makes at most (64 MiB on a pseudo-terminal).
    static constexpr int kMaxDrainReads = 16384;

    SerialSensorSettings m_settings;
    CancelToken m_cancel;
    SerialPortIo m_io;
    DaqStreamDecoder m_decoder;
    std::vector<cell::RawSample> m_scratch;
    std::deque<cell::RawSample> m_queue;
    bool m_wanted = false;
    cell::SensorLinkStats m_polledStats;
    quint32 m_pollSequence = 0;
    quint64 m_staleBytes = 0;
    quint64 m_overflow = 0;
    quint64 m_reconnects = 0;
};

} // namespace sc::core::device
