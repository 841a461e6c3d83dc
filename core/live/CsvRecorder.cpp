#include "core/live/CsvRecorder.h"

#include <QDateTime>
#include <QFile>

#include <charconv>
#include <chrono>

namespace sc::core::live {

using calibration::Expected;
using calibration::makeError;

namespace {

void appendNumber(QByteArray &out, double value)
{
    char buf[32];
    const auto r = std::to_chars(buf, buf + sizeof buf, value); // shortest form that reads back exactly
    out.append(buf, r.ptr - buf);
}

void appendNumber(QByteArray &out, long long value)
{
    char buf[24];
    const auto r = std::to_chars(buf, buf + sizeof buf, value);
    out.append(buf, r.ptr - buf);
}

} // namespace

CsvRecorder::CsvRecorder(std::shared_ptr<const WrenchBuffer> buffer)
    : CsvRecorder(std::move(buffer), Options {})
{ }

CsvRecorder::CsvRecorder(std::shared_ptr<const WrenchBuffer> buffer, Options options)
    : m_buffer(std::move(buffer))
    , m_options(options)
{ }

CsvRecorder::~CsvRecorder()
{
    stop();
}

QByteArray CsvRecorder::columnLine()
{
    return QByteArrayLiteral("time_s,sequence,e1_counts,e2_counts,e3_counts,e4_counts,e5_counts,e6_counts,"
                             "Fx_N,Fy_N,Fz_N,Mx_Nm,My_Nm,Mz_Nm");
}

void CsvRecorder::appendRow(QByteArray &out, const WrenchSample &s)
{
    appendNumber(out, s.timeS);
    out.append(',');
    appendNumber(out, static_cast<long long>(s.sequence));
    for (std::int16_t c : s.counts) {
        out.append(',');
        appendNumber(out, static_cast<long long>(c));
    }
    for (double v : s.wrench.v) {
        out.append(',');
        appendNumber(out, v);
    }
    out.append('\n');
}

Expected<void> CsvRecorder::start(const QString &path, const QString &note)
{
    if (isRecording())
        return makeError(QStringLiteral("a recording to %1 is running already").arg(m_stats.path), path);
    if (m_thread.joinable())
        m_thread.join();
    if (!m_buffer)
        return makeError(QStringLiteral("no stream to record"), path);
    if (path.isEmpty())
        return makeError(QStringLiteral("no file name given for the recording"), {}, 0,
                         QStringLiteral("path"));
    auto file = std::make_unique<QFile>(path);
    if (!file->open(QIODevice::WriteOnly | QIODevice::Truncate))
        return makeError(
            QStringLiteral("cannot open the recording file for writing: %1").arg(file->errorString()), path);
    QByteArray header;
    header += "# SplineCell wrench recording\n";
    header += "# started " + QDateTime::currentDateTimeUtc().toString(Qt::ISODateWithMs).toUtf8() + '\n';
    if (!note.isEmpty())
        header += "# " + note.simplified().toUtf8() + '\n';
    header += "# units: time_s = seconds since the stream started; sequence = the link's sample number; "
              "e1..e6 = ADC counts (16-bit bipolar); Fx Fy Fz in N; Mx My Mz in N\xc2\xb7m "
              "(sensor frame, tare and payload removed)\n";
    header += columnLine() + '\n';
    if (file->write(header) != header.size())
        return makeError(QStringLiteral("cannot write the recording file: %1").arg(file->errorString()),
                         path);

    m_file = std::move(file);
    m_nextIndex = m_options.fromOldest ? m_buffer->totalPushed() - m_buffer->size() : m_buffer->totalPushed();
    m_haveSequence = false;
    {
        const std::lock_guard lock(m_mutex);
        m_stats = RecorderStats {};
        m_stats.path = path;
        m_stats.recording = true;
        m_stats.bytesWritten = header.size();
        m_stopRequested = false;
    }
    m_thread = std::thread([this] { run(); });
    return {};
}

bool CsvRecorder::isRecording() const
{
    const std::lock_guard lock(m_mutex);
    return m_stats.recording;
}

RecorderStats CsvRecorder::stats() const
{
    const std::lock_guard lock(m_mutex);
    return m_stats;
}

void CsvRecorder::run()
{
    for (;;) {
        if (!drainOnce())
            return;
        std::unique_lock lock(m_mutex);
        if (m_wake.wait_for(lock, std::chrono::milliseconds(m_options.pollIntervalMs),
                            [this] { return m_stopRequested; }))
            break;
    }
    drainOnce(); // everything pushed before stop() was called
}

bool CsvRecorder::drainOnce()
{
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
        appendRow(m_chunk, s);
    }
    if (!m_chunk.isEmpty() && m_file->write(m_chunk) != m_chunk.size()) {
        fail(QStringLiteral("cannot write the recording file %1: %2")
                 .arg(m_file->fileName(), m_file->errorString()));
        return false;
    }
    const std::lock_guard lock(m_mutex);
    if (missed > 0) {
        m_stats.overrunSamples += missed;
        ++m_stats.overrunEvents;
    }
    m_stats.sequenceGaps += gaps;
    if (!samples.empty()) {
        if (m_stats.samples == 0)
            m_stats.firstTimeS = samples.front().timeS;
        m_stats.lastTimeS = samples.back().timeS;
        m_stats.samples += samples.size();
    }
    m_stats.bytesWritten += m_chunk.size();
    return true;
}

void CsvRecorder::fail(const QString &message)
{
    const std::lock_guard lock(m_mutex);
    m_stats.error = message;
}

Expected<RecorderStats> CsvRecorder::stop()
{
    {
        const std::lock_guard lock(m_mutex);
        m_stopRequested = true;
    }
    m_wake.notify_all();
    if (m_thread.joinable())
        m_thread.join();
    if (!m_file)
        return stats();
    RecorderStats s = stats();
    if (s.error.isEmpty()) {
        QByteArray trailer = "# end: " + QByteArray::number(static_cast<qulonglong>(s.samples)) + " samples, "
            + QByteArray::number(static_cast<qulonglong>(s.overrunSamples)) + " lost to buffer overrun, "
            + QByteArray::number(static_cast<qulonglong>(s.sequenceGaps)) + " sequence gaps\n";
        if (m_file->write(trailer) != trailer.size() || !m_file->flush())
            s.error = QStringLiteral("cannot write the recording file %1: %2")
                          .arg(m_file->fileName(), m_file->errorString());
        else
            s.bytesWritten += trailer.size();
    }
    m_file->close();
    m_file.reset();
    s.recording = false;
    {
        const std::lock_guard lock(m_mutex);
        m_stats = s;
    }
    if (!s.error.isEmpty())
        return makeError(s.error, s.path);
    return s;
}

} // namespace sc::core::live
