#pragma once

#include "calibration/Expected.h"
#include "core/live/WrenchBuffer.h"

#include <QByteArray>
#include <QString>

#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <thread>

class QFile;

namespace sc::core::live {

/// @brief What a recording has done so far.
struct RecorderStats
{
    QString path;
    bool recording = false;
    std::uint64_t samples = 0; ///< rows written
    /// Samples the buffer overwrote before the recorder could read them (the ring was overrun);
    /// they are missing from the file, and the trailer says so.
    std::uint64_t overrunSamples = 0;
    std::uint64_t overrunEvents = 0; ///< reads that found a gap
    /// Gaps in the link's sequence numbers seen in the recorded stream (lost before the buffer).
    std::uint64_t sequenceGaps = 0;
    qint64 bytesWritten = 0;
    double firstTimeS = 0.0;
    double lastTimeS = 0.0;
    double durationS() const { return samples > 1 ? lastTimeS - firstTimeS : 0.0; }
    QString error; ///< empty unless a write failed (the recording then stopped)
};

/**
 * @brief Records the wrench stream of a WrenchBuffer to a CSV file, on a thread of its own, for
 * runs of hours.
 *
 * The thread reads the buffer with readFrom() every poll interval and appends the rows through
 * QFile's buffer; it never holds more than one poll's samples, so memory does not grow with the
 * length of the run. No sample is lost while the ring is not overrun (the ring holds 65 s at
 * 1 kHz by default, the recorder reads every 20 ms); an overrun is counted, not hidden. stop()
 * writes every sample pushed before it was called.
 *
 * File: `#` comment lines (what, when it started, units), the column line
 * `time_s,sequence,e1_counts,…,e6_counts,Fx_N,Fy_N,Fz_N,Mx_Nm,My_Nm,Mz_Nm`, one row per sample
 * (doubles in the shortest form that reads back exactly), and a `# end:` trailer with the
 * counts. Any CSV reader that skips `#` lines reads it (pandas: comment='#').
 */
class CsvRecorder
{
public:
    struct Options
    {
        int pollIntervalMs = 20;
        bool fromOldest = false; ///< also write what the ring holds already (default: from now on)
    };

    explicit CsvRecorder(std::shared_ptr<const WrenchBuffer> buffer);
    CsvRecorder(std::shared_ptr<const WrenchBuffer> buffer, Options options);
    ~CsvRecorder();
    CsvRecorder(const CsvRecorder &) = delete;
    CsvRecorder &operator=(const CsvRecorder &) = delete;

    /// @brief Creates (truncates) @p path, writes the header and starts the thread. Fails, naming
    /// the file, when it cannot be opened or written, or when a recording runs already.
    calibration::Expected<void> start(const QString &path, const QString &note = {});
    /// @brief Writes what remains, the trailer, closes the file; the final counts, or the write
    /// error naming the file. Idempotent (a second call returns the same counts).
    calibration::Expected<RecorderStats> stop();
    bool isRecording() const;
    /// @brief A snapshot of the counts (any thread).
    RecorderStats stats() const;

    /// @brief The column line (without newline).
    static QByteArray columnLine();
    /// @brief Appends one row for @p sample (with newline) to @p out.
    static void appendRow(QByteArray &out, const WrenchSample &sample);

private:
    void run();
    bool drainOnce();
    void fail(const QString &message);

    std::shared_ptr<const WrenchBuffer> m_buffer;
    Options m_options;
    std::unique_ptr<QFile> m_file;
    std::thread m_thread;
    mutable std::mutex m_mutex; ///< guards m_stats and m_stopRequested
    std::condition_variable m_wake;
    bool m_stopRequested = false;
    RecorderStats m_stats;
    // Used by the recording thread only (and by stop() after the join).
    std::uint64_t m_nextIndex = 0;
    bool m_haveSequence = false;
    std::uint32_t m_lastSequence = 0;
    QByteArray m_chunk;
};

} // namespace sc::core::live
