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
 * read() returns the newest sample: polled, it asks the card and waits for the answer;
 * streaming, it decodes what has arrived and waits for a frame only when nothing new is there.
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
    Expected<void> reopen();
    void cancel() { m_cancel.cancel(); }
    void clearCancel() { m_cancel.clear(); }
    CancelToken &cancelToken() { return m_cancel; }
    LinkFailure lastFailure() const { return m_io.lastFailure(); }
    const SerialSensorSettings &settings() const { return m_settings; }
    /// Bytes skipped while resynchronising (streaming) or dropped as stale before a poll.
    quint64 discardedBytes() const;
    /// Samples dropped because readAvailable() was not called often enough.
    quint64 queueOverflows() const { return m_overflow; }
    quint64 reconnects() const { return m_reconnects; }

private:
    Expected<void> ready(const QString &what);
    Expected<cell::RawSample> readPolled();
    Expected<void> pump(const QString &what);
    Expected<void> waitForFrames(int waitMs, const QString &what);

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
