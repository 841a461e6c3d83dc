#pragma once

#include "core/live/RecorderStats.h"
#include "core/live/WrenchBuffer.h"

#include <QObject>

#include <cstdint>
#include <memory>
#include <mutex>

class QFile;
class QTimer;

namespace sc::core::live {

/**
 * @brief The writing half of a CsvRecorder: a QObject that lives on the recorder's QThread and
 * owns everything it touches there (the file, a share of the buffer, its poll timer, the
 * counts it publishes), so that it never reaches into the CsvRecorder that started it.
 *
 * It is created on the caller's thread with the file open and the header written (so that
 * start() reports those errors at once), moved to the recording thread, started by
 * QThread::started and finished by a queued finish(), and it deletes itself on the thread's
 * finished(). Should a stop give up waiting for it (a disk that does not answer), it still
 * finishes the file and frees itself when the write returns; nothing it uses is freed under it.
 */
class CsvRecorderWorker : public QObject
{
    Q_OBJECT

public:
    /// @brief The counts, shared between the worker (which writes them) and the recorder
    /// (which reads snapshots from any thread); the last owner frees them.
    struct Shared
    {
        mutable std::mutex mutex; ///< guards stats
        RecorderStats stats;
    };

    /// @brief Takes @p file (open, header written); reads @p buffer from sample @p firstIndex
    /// every @p pollIntervalMs and publishes what it did in @p shared.
    CsvRecorderWorker(std::shared_ptr<const WrenchBuffer> buffer, std::unique_ptr<QFile> file,
                      std::uint64_t firstIndex, int pollIntervalMs, std::shared_ptr<Shared> shared);

    /// @brief Reads once and starts the poll timer; on the recording thread (QThread::started).
    void begin();
    /// @brief Writes every sample pushed before it was called and the trailer, closes the file,
    /// publishes the final counts (recording = false) and quits the thread. Queued by
    /// CsvRecorder::stop(), once.
    void finish();

private:
    bool drainOnce();
    void fail(const QString &message);

    std::shared_ptr<const WrenchBuffer> m_buffer;
    QFile *m_file; ///< a child: moves to the recording thread with the worker, deleted with it
    QTimer *m_timer = nullptr; ///< created in begin(), on the recording thread
    int m_pollIntervalMs;
    std::shared_ptr<Shared> m_shared;
    std::uint64_t m_nextIndex;
    bool m_haveSequence = false;
    std::uint32_t m_lastSequence = 0;
    bool m_failed = false; ///< a write failed: the file gets no more rows and no trailer
    QByteArray m_chunk;
};

} // namespace sc::core::live
