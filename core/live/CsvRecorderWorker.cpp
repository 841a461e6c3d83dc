#include "core/live/CsvRecorderWorker.h"

#include "core/live/CsvRecorder.h"

#include <QFile>
#include <QThread>
#include <QTimer>

namespace sc::core::live {

CsvRecorderWorker::CsvRecorderWorker(std::shared_ptr<const WrenchBuffer> buffer, std::unique_ptr<QFile> file,
                                     std::uint64_t firstIndex, int pollIntervalMs,
                                     std::shared_ptr<Shared> shared)
    : m_buffer(std::move(buffer))
    , m_file(file.release())
    , m_pollIntervalMs(pollIntervalMs)
    , m_shared(std::move(shared))
    , m_nextIndex(firstIndex)
{
    m_file->setParent(this);
}

void CsvRecorderWorker::begin()
{
    m_timer = new QTimer(this);
    m_timer->setInterval(m_pollIntervalMs);
    connect(m_timer, &QTimer::timeout, this, [this] {
        if (!drainOnce())
            m_timer->stop(); // the error is published; stop() reports it
    });
    if (drainOnce())
        m_timer->start();
}

bool CsvRecorderWorker::drainOnce()
{
    if (m_failed)
        return false;
    std::uint64_t next = 0;
    std::uint64_t missed = 0;
    const std::vector<WrenchSample> samples = m_buffer->readFrom(m_nextIndex, next, &missed);
    m_nextIndex = next;
    if (samples.empty() && missed == 0)
        return true;
    m_chunk.clear();
    std::uint64_t gaps = 0;
    for (const WrenchSample &s : samples) {
        if (m_haveSequence && s.sequence != m_lastSequence + 1u)
            ++gaps;
        m_haveSequence = true;
        m_lastSequence = s.sequence;
        CsvRecorder::appendRow(m_chunk, s);
    }
    if (!m_chunk.isEmpty() && m_file->write(m_chunk) != m_chunk.size()) {
        fail(QStringLiteral("cannot write the recording file %1: %2")
                 .arg(m_file->fileName(), m_file->errorString()));
        return false;
    }
    const std::lock_guard lock(m_shared->mutex);
    RecorderStats &stats = m_shared->stats;
    if (missed > 0) {
        stats.overrunSamples += missed;
        ++stats.overrunEvents;
    }
    stats.sequenceGaps += gaps;
    if (!samples.empty()) {
        if (stats.samples == 0)
            stats.firstTimeS = samples.front().timeS;
        stats.lastTimeS = samples.back().timeS;
        stats.samples += samples.size();
    }
    stats.bytesWritten += m_chunk.size();
    return true;
}

void CsvRecorderWorker::fail(const QString &message)
{
    m_failed = true;
    const std::lock_guard lock(m_shared->mutex);
    m_shared->stats.error = message;
}

void CsvRecorderWorker::finish()
{
    if (m_timer)
        m_timer->stop();
    drainOnce(); // everything pushed before stop() was called
    RecorderStats s;
    {
        const std::lock_guard lock(m_shared->mutex);
        s = m_shared->stats;
    }
    if (!m_failed) {
        const QByteArray trailer = "# end: " + QByteArray::number(static_cast<qulonglong>(s.samples))
            + " samples, " + QByteArray::number(static_cast<qulonglong>(s.overrunSamples))
            + " lost to buffer overrun, " + QByteArray::number(static_cast<qulonglong>(s.sequenceGaps))
            + " sequence gaps\n";
        if (m_file->write(trailer) != trailer.size() || !m_file->flush())
            s.error = QStringLiteral("cannot write the recording file %1: %2")
                          .arg(m_file->fileName(), m_file->errorString());
        else
            s.bytesWritten += trailer.size();
    }
    m_file->close();
    s.recording = false;
    {
        const std::lock_guard lock(m_shared->mutex);
        m_shared->stats = s;
    }
    // The thread's finished() deletes this worker (and the file, and the timer) on this thread.
    thread()->quit();
}

} // namespace sc::core::live
