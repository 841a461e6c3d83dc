#include "core/live/CsvRecorder.h"

#include <QDateTime>
#include <QDeadlineTimer>
#include <QFile>
#include <QThread>

#include <charconv>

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
    , m_shared(std::make_shared<CsvRecorderWorker::Shared>())
{ }

CsvRecorder::~CsvRecorder()
{
    (void)stop();
    if (!m_thread)
        return;
    // The wait gave up (a disk that does not answer). Destroying a running QThread is fatal, and
    // waiting longer would hang the caller; the worker owns what it touches and deletes itself on
    // finished(), so the thread object is handed to its own finished() too. That deletion runs
    // in this thread's event loop; without one (or should the thread finish between the wait
    // and the connect, and isFinished() not yet say so) the QThread object alone is leaked —
    // not the file, the buffer or the worker.
    QThread *thread = m_thread.release();
    QObject::connect(thread, &QThread::finished, thread, &QObject::deleteLater);
    if (thread->isFinished())
        delete thread; // a deleteLater it may have queued meanwhile goes with it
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
        return makeError(QStringLiteral("a recording to %1 is running already").arg(stats().path), path);
    // A recording whose stop() gave up has closed its file since (it is not recording): its
    // thread is at most quitting, and must have ended before its QThread is destroyed.
    if (m_thread && !m_thread->wait(QDeadlineTimer(kStopWaitMs)))
        return makeError(QStringLiteral("the previous recording's thread has not ended"), path);
    m_thread.reset();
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

    const std::uint64_t first
        = m_options.fromOldest ? m_buffer->totalPushed() - m_buffer->size() : m_buffer->totalPushed();
    // A fresh share of counts: a worker that outlived an earlier stop() keeps its own.
    m_shared = std::make_shared<CsvRecorderWorker::Shared>();
    m_shared->stats.path = path;
    m_shared->stats.recording = true;
    m_shared->stats.bytesWritten = header.size();
    auto thread = std::make_unique<QThread>();
    thread->setObjectName(QStringLiteral("CsvRecorder"));
    auto *worker
        = new CsvRecorderWorker(m_buffer, std::move(file), first, m_options.pollIntervalMs, m_shared);
    worker->moveToThread(thread.get());
    QObject::connect(thread.get(), &QThread::started, worker, &CsvRecorderWorker::begin);
    QObject::connect(thread.get(), &QThread::finished, worker, &QObject::deleteLater);
    m_thread = std::move(thread);
    m_worker = worker;
    m_thread->start();
    return {};
}

bool CsvRecorder::isRecording() const
{
    const std::lock_guard lock(m_shared->mutex);
    return m_shared->stats.recording;
}

RecorderStats CsvRecorder::stats() const
{
    const std::lock_guard lock(m_shared->mutex);
    return m_shared->stats;
}

Expected<RecorderStats> CsvRecorder::stop()
{
    if (!m_thread)
        return stats();
    if (m_worker) {
        // Queued behind any poll in progress; the worker reads every sample pushed before now.
        QMetaObject::invokeMethod(m_worker, &CsvRecorderWorker::finish, Qt::QueuedConnection);
        m_worker = nullptr;
    }
    if (!m_thread->wait(QDeadlineTimer(kStopWaitMs))) {
        const RecorderStats s = stats();
        return makeError(QStringLiteral("the recording file %1 is still being written after %2 s; it is "
                                        "closed when the disk answers")
                             .arg(s.path)
                             .arg(kStopWaitMs / 1000),
                         s.path);
    }
    m_thread.reset();
    const RecorderStats s = stats();
    if (!s.error.isEmpty())
        return makeError(s.error, s.path);
    return s;
}

} // namespace sc::core::live
