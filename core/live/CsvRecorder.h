#pragma once

#include "calibration/Expected.h"
#include "core/live/CsvRecorderWorker.h"
#include "core/live/RecorderStats.h"
#include "core/live/WrenchBuffer.h"

#include <QByteArray>
#include <QString>

#include <cstdint>
#include <memory>

class QThread;

namespace sc::core::live {

/**
 * @brief Records the wrench stream of a WrenchBuffer to a CSV file, on a thread of its own, for
 * runs of hours.
 *
 * The writing is done by a CsvRecorderWorker moved to a QThread (the project's worker rule): it
 * reads the buffer with readFrom() every poll interval (a QTimer on that thread) and appends the
 * rows through QFile's buffer; it never holds more than one poll's samples, so memory does not
 * grow with the length of the run. No sample is lost while the ring is not overrun (the ring
 * holds 65 s at 1 kHz by default, the recorder reads every 20 ms); an overrun is counted, not
 * hidden. stop() writes every sample pushed before it was called.
 *
 * stop() asks the worker to finish by a queued call and waits for the thread at most
 * kStopWaitMs, so that a disk that does not answer cannot hang its caller (the GUI thread, in
 * the live panel). The worker owns everything it touches and deletes itself on the thread's
 * finished(), so when the wait gives up, nothing is freed under it: it closes the file when the
 * write returns. Needs a QCoreApplication, as the rest of the application does.
 *
 * File: `#` comment lines (what, when it started, units), the column line
 * `time_s,sequence,e1_counts,…,e6_counts,Fx_N,Fy_N,Fz_N,Mx_Nm,My_Nm,Mz_Nm`, one row per sample
 * (doubles in the shortest form that reads back exactly), and a `# end:` trailer with the
 * counts. Any CSV reader that skips `#` lines reads it (pandas: comment='#').
 */
class CsvRecorder
{
public:
    /// The longest stop() waits for the recording thread to write what remains and close the
    /// file: at most one ring of samples, well under a second on a disk that answers.
    static constexpr int kStopWaitMs = 5000;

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
    /// error naming the file. Idempotent (a second call returns the same counts). Waits at most
    /// kStopWaitMs: if the thread has not finished by then, returns an error saying so and the
    /// recording (isRecording()) goes on until the file is closed; a later call waits again.
    calibration::Expected<RecorderStats> stop();
    /// @brief Whether a recording runs (started and its file not closed yet).
    bool isRecording() const;
    /// @brief A snapshot of the counts (any thread).
    RecorderStats stats() const;

    /// @brief The column line (without newline).
    static QByteArray columnLine();
    /// @brief Appends one row for @p sample (with newline) to @p out.
    static void appendRow(QByteArray &out, const WrenchSample &sample);

private:
    std::shared_ptr<const WrenchBuffer> m_buffer;
    Options m_options;
    /// The running recording's counts, shared with its worker (which may outlive this object).
    std::shared_ptr<CsvRecorderWorker::Shared> m_shared;
    std::unique_ptr<QThread> m_thread; ///< until its wait succeeded, or handed off in the destructor
    /// Until finish() is queued to it; never used after that, as it deletes itself on finished().
    CsvRecorderWorker *m_worker = nullptr;
};

} // namespace sc::core::live
