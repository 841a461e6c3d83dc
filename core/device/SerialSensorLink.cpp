#include "core/device/SerialSensorLink.h"

#include <chrono>

namespace sc::core::device {

namespace {

std::int64_t monotonicNs()
{
    return std::chrono::duration_cast<std::chrono::nanoseconds>(
               std::chrono::steady_clock::now().time_since_epoch())
        .count();
}

} // namespace

SerialSensorLink::SerialSensorLink(SerialSensorSettings settings)
    : m_settings(std::move(settings))
    , m_io(QStringLiteral("sensor DAQ"), m_cancel)
{ }

QString SerialSensorLink::description() const
{
    return QStringLiteral("sensor DAQ (%1) on %2")
        .arg(DaqProtocol::modeName(m_settings.mode), m_settings.serial.describe());
}

Expected<void> SerialSensorLink::open()
{
    auto opened = m_io.open(m_settings.serial);
    m_wanted = opened.hasValue();
    m_decoder.resynchronise();
    m_queue.clear();
    return opened;
}

void SerialSensorLink::close()
{
    m_wanted = false;
    m_io.close();
}

bool SerialSensorLink::isOpen() const
{
    return m_io.isOpen();
}

Expected<void> SerialSensorLink::reopen()
{
    auto opened = m_io.open(m_settings.serial);
    if (opened) {
        m_wanted = true;
        ++m_reconnects;
        // The sequence baseline is meaningless across an outage (16-bit numbers may have wrapped).
        m_decoder.resynchronise();
    }
    return opened;
}

cell::SensorLinkStats SerialSensorLink::stats() const
{
    return m_settings.mode == SensorMode::Polled ? m_polledStats : m_decoder.stats();
}

quint64 SerialSensorLink::discardedBytes() const
{
    return m_staleBytes + m_decoder.discardedBytes();
}

Expected<void> SerialSensorLink::ready(const QString &what)
{
    if (m_cancel.isCancelled())
        return m_io.fail(LinkFailure::Cancelled, what, QStringLiteral("cancelled"));
    if (m_io.isOpen())
        return {};
    if (!m_wanted)
        return m_io.fail(LinkFailure::NotOpen, what, QStringLiteral("link is not open"));
    if (!m_settings.serial.autoReconnect)
        return m_io.fail(LinkFailure::Disconnected, what, QStringLiteral("port was lost; reopen() it"));
    return reopen();
}

Expected<cell::RawSample> SerialSensorLink::readPolled()
{
    const QString what = QStringLiteral("poll");
    if (auto ok = ready(what); !ok)
        return ok.error();
    auto stale = m_io.discardInput(what);
    if (!stale)
        return stale.error();
    m_staleBytes += static_cast<quint64>(*stale);
    if (auto sent = m_io.write(QByteArray(1, static_cast<char>(DaqProtocol::kPollRequest)), what); !sent)
        return sent.error();
    const int timeoutMs = m_settings.serial.responseTimeoutMs;
    QDeadlineTimer deadline(timeoutMs);
    QByteArray answer;
    while (answer.size() < DaqProtocol::kPollAnswerSize) {
        auto bytes = m_io.waitForBytes(deadline, what);
        if (!bytes) {
            if (m_io.lastFailure() != LinkFailure::Cancelled)
                ++m_polledStats.lost;
            return bytes.error();
        }
        if (bytes->isEmpty()) {
            ++m_polledStats.lost;
            if (answer.isEmpty())
                return m_io.fail(LinkFailure::Timeout, what,
                                 QStringLiteral("no answer within %1 ms").arg(timeoutMs));
            ++m_polledStats.corrupt;
            return m_io.fail(LinkFailure::ShortFrame, what,
                             QStringLiteral("short answer: %1 of %2 bytes within %3 ms")
                                 .arg(answer.size())
                                 .arg(DaqProtocol::kPollAnswerSize)
                                 .arg(timeoutMs));
        }
        answer += *bytes;
    }
    // More than one answer's worth: the card (or the line) sent bytes nobody asked for, so
    // which 12 of them are the sample is unknowable.
    if (answer.size() > DaqProtocol::kPollAnswerSize) {
        ++m_polledStats.corrupt;
        ++m_polledStats.lost;
        return m_io.fail(
            LinkFailure::Garbage, what,
            QStringLiteral("overlong answer: %1 bytes, expected %2 (garbage or a duplicated answer)")
                .arg(answer.size())
                .arg(DaqProtocol::kPollAnswerSize));
    }
    auto counts = DaqProtocol::decodePollAnswer(answer);
    if (!counts)
        return m_io.fail(LinkFailure::Garbage, what, counts.error().message);
    cell::RawSample sample;
    sample.counts = *counts;
    sample.sequence = ++m_pollSequence;
    sample.hostTimeNs = monotonicNs();
    ++m_polledStats.samples;
    m_io.clearFailure();
    return sample;
}

void SerialSensorLink::decode(const QByteArray &bytes)
{
    m_scratch.clear();
    m_decoder.feed(bytes.constData(), bytes.size(), m_scratch, monotonicNs());
    for (const auto &s : m_scratch)
        m_queue.push_back(s);
    while (m_queue.size() > m_settings.queueCapacity) {
        m_queue.pop_front();
        ++m_overflow;
    }
}

Expected<void> SerialSensorLink::drain(const QString &what)
{
    // One read hands over at most a driver's chunk (4095 bytes on a pseudo-terminal) while more
    // waits behind it; stopping there would take a frame from the chunk for the newest. Bounded,
    // though no line outruns a loop of non-blocking reads for long.
    for (int i = 0; i < kMaxDrainReads; ++i) {
        auto bytes = m_io.takeAvailable(what);
        if (!bytes)
            return bytes.error();
        if (bytes->isEmpty())
            return {};
        decode(*bytes);
    }
    return {};
}

Expected<void> SerialSensorLink::waitForFrames(int waitMs, const QString &what, std::size_t minFrames)
{
    if (auto ok = ready(what); !ok)
        return ok.error();
    const std::uint64_t corruptBefore = m_decoder.stats().corrupt;
    const std::uint64_t junkBefore = m_decoder.discardedBytes();
    if (auto ok = drain(what); !ok)
        return ok.error();
    QDeadlineTimer deadline(waitMs);
    while (m_queue.size() < minFrames) {
        auto bytes = m_io.waitForBytes(deadline, what);
        if (!bytes)
            return bytes.error();
        if (bytes->isEmpty()) {
            if (waitMs == 0)
                return {};
            // Bytes that never made a frame are what a wrong baud rate (or a card in the other
            // mode) looks like; the half frame left at the end is only the last of them.
            const std::uint64_t corrupt = m_decoder.stats().corrupt - corruptBefore;
            const std::uint64_t junk = m_decoder.discardedBytes() - junkBefore;
            if (corrupt > 0 || junk > 0)
                return m_io.fail(LinkFailure::Garbage, what,
                                 QStringLiteral("no valid frame within %1 ms: %2 frames failed the CRC, %3 "
                                                "junk bytes — check the baud rate and the mode (polled or "
                                                "stream)")
                                     .arg(waitMs)
                                     .arg(corrupt)
                                     .arg(junk));
            if (m_decoder.pendingBytes() > 0)
                return m_io.fail(
                    LinkFailure::ShortFrame, what,
                    QStringLiteral("incomplete frame (%1 of %2 bytes) and nothing more within %3 ms")
                        .arg(m_decoder.pendingBytes())
                        .arg(DaqProtocol::kFrameSize)
                        .arg(waitMs));
            return m_io.fail(LinkFailure::Timeout, what,
                             QStringLiteral("no frame within %1 ms (is the card streaming?)").arg(waitMs));
        }
        decode(*bytes);
    }
    m_io.clearFailure();
    return {};
}

Expected<cell::RawSample> SerialSensorLink::read()
{
    if (m_settings.mode == SensorMode::Polled)
        return readPolled();
    const QString what = QStringLiteral("stream");
    if (auto ok = ready(what); !ok)
        return ok.error();
    // Whatever has arrived by now was measured before this call, so before the move the caller
    // has just made: after a pause a driver's buffer holds frames a second old. Only a frame that
    // starts arriving after the drain is a reading of the cell as it is now.
    if (auto ok = drain(what); !ok)
        return ok.error();
    m_queue.clear();
    const std::size_t needed = m_decoder.pendingBytes() > 0 ? 2 : 1; // the cut frame is old too
    auto ok = waitForFrames(m_settings.serial.responseTimeoutMs, what, needed);
    if (!ok)
        return ok.error();
    const cell::RawSample newest = m_queue.back();
    m_queue.clear();
    return newest;
}

Expected<std::vector<cell::RawSample>> SerialSensorLink::readAvailable(int waitMs)
{
    std::vector<cell::RawSample> out;
    if (m_settings.mode == SensorMode::Polled) {
        auto sample = readPolled();
        if (!sample)
            return sample.error();
        out.push_back(*sample);
        return out;
    }
    auto ok = waitForFrames(waitMs, QStringLiteral("stream"));
    if (!ok)
        return ok.error();
    out.assign(m_queue.begin(), m_queue.end());
    m_queue.clear();
    return out;
}

} // namespace sc::core::device
