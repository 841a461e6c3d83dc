// The CSV recorder against a file that stops taking data (a stalled disk or network share; here
// a real named pipe that nobody reads, so that the worker's write blocks in the kernel): stop()
// gives up after its bound with an error naming the file instead of hanging the GUI thread, the
// recording still ends whole once the file takes data again, and the next recording can start.
// The same holds when the recorder is destroyed while its write is stuck.
#include "core/live/CsvRecorder.h"

#include <QDeadlineTimer>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

#include <fcntl.h>
#include <poll.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <memory>
#include <optional>

using namespace sc::core::live;

namespace {

/// Far more than a pipe holds (64 KiB): the worker's write blocks until the pipe is read.
constexpr int kSamples = 4096;
/// How long the drain below waits for the worker to close its end before the test fails.
constexpr int kDrainTimeoutMs = 60000;

void pushAll(WrenchBuffer &buffer)
{
    std::vector<WrenchSample> all(kSamples);
    for (int i = 0; i < kSamples; ++i) {
        all[static_cast<std::size_t>(i)].sequence = static_cast<std::uint32_t>(i);
        all[static_cast<std::size_t>(i)].timeS = i * 0.001;
        all[static_cast<std::size_t>(i)].wrench.v = {1.25, -2.5, -30.125, 0.0625, -0.03125, 0.015625};
    }
    buffer.push(all);
}

/// A named pipe in a scratch folder, its read end open but not read from yet, and a stream.
struct StalledFile
{
    QTemporaryDir dir;
    QString path = dir.filePath(QStringLiteral("stalled.csv"));
    int fd = ::mkfifo(path.toLocal8Bit().constData(), 0600) == 0
        ? ::open(path.toLocal8Bit().constData(), O_RDONLY | O_NONBLOCK)
        : -1;
    std::shared_ptr<WrenchBuffer> buffer = std::make_shared<WrenchBuffer>(kSamples);
};

/// Reads @p fd until the writer closes its end; the bytes read, or nullopt on a timeout or error.
std::optional<QByteArray> drain(int fd)
{
    QByteArray all;
    const QDeadlineTimer deadline(kDrainTimeoutMs);
    char chunk[65536];
    while (!deadline.hasExpired()) {
        pollfd p {fd, POLLIN, 0};
        if (::poll(&p, 1, 100) < 0)
            return std::nullopt;
        const ssize_t n = ::read(fd, chunk, sizeof chunk);
        if (n > 0)
            all.append(chunk, static_cast<qsizetype>(n));
        else if (n == 0)
            return all; // every writer has closed
        else if (errno != EAGAIN && errno != EINTR)
            return std::nullopt;
    }
    return std::nullopt;
}

int dataRows(const QByteArray &csv)
{
    int rows = -1; // the column line is not a row
    for (const QByteArray &line : csv.split('\n'))
        rows += !line.isEmpty() && !line.startsWith('#') ? 1 : 0;
    return rows;
}

} // namespace

class TstCsvRecorderStall : public QObject
{
    Q_OBJECT

    /// Starts @p recorder on @p path and pushes more than the pipe holds, so that its writes block.
    static void startStuck(CsvRecorder &recorder, WrenchBuffer &buffer, const QString &path)
    {
        const auto started = recorder.start(path);
        QVERIFY2(started.hasValue(), qPrintable(started ? QString() : started.error().toString()));
        pushAll(buffer);
    }

    /// Reads the pipe @p fd until the recorder closes it: every sample pushed, then the trailer.
    static void expectWholeRecording(int fd)
    {
        const auto csv = drain(fd);
        ::close(fd);
        QVERIFY2(csv.has_value(), "the recorder's thread never closed the file");
        QCOMPARE(dataRows(*csv), kSamples);
        QVERIFY2(csv->contains(QByteArrayLiteral("# end: ") + QByteArray::number(kSamples)),
                 csv->right(200).constData());
    }

private Q_SLOTS:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void stopGivesUpAndTheRecordingStillEndsWhole()
    {
        StalledFile file;
        QVERIFY2(file.fd >= 0, strerror(errno));
        CsvRecorder recorder(file.buffer, {5, false});
        startStuck(recorder, *file.buffer, file.path);
        if (QTest::currentTestFailed())
            return;

        const auto stopped = recorder.stop();
        QVERIFY(!stopped.hasValue());
        QCOMPARE(stopped.error().file, file.path);
        QVERIFY2(stopped.error().message.contains(QStringLiteral("still being written")),
                 qPrintable(stopped.error().toString()));
        // Refused, not stacked: the stuck recording still holds its thread.
        const QString next = file.dir.filePath(QStringLiteral("next.csv"));
        const auto refused = recorder.start(next);
        QVERIFY(!refused.hasValue());
        QVERIFY2(refused.error().message.contains(QStringLiteral("running already")),
                 qPrintable(refused.error().toString()));

        // The file takes data again: everything pushed before stop() arrives, then the trailer.
        expectWholeRecording(file.fd);
        if (QTest::currentTestFailed())
            return;
        QTRY_VERIFY_WITH_TIMEOUT(!recorder.isRecording(), kDrainTimeoutMs);

        // The next recording starts on a fresh thread and ends normally.
        const auto started = recorder.start(next);
        QVERIFY2(started.hasValue(), qPrintable(started ? QString() : started.error().toString()));
        const auto second = recorder.stop();
        QVERIFY2(second.hasValue(), qPrintable(second ? QString() : second.error().toString()));
        QCOMPARE(second->path, next);
    }

    void aRecorderDestroyedWhileStuckLetsItsThreadFinish()
    {
        StalledFile file;
        QVERIFY2(file.fd >= 0, strerror(errno));
        {
            CsvRecorder recorder(file.buffer, {5, false});
            startStuck(recorder, *file.buffer, file.path);
        } // ~CsvRecorder: its stop() gives up; the thread is handed to its own finished()
        expectWholeRecording(file.fd);
        if (QTest::currentTestFailed())
            return;
        // The worker deletes itself when its thread finishes (it held the last other share of the
        // stream); then the QThread's own deleteLater(), queued here, runs: nothing is left over.
        QTRY_COMPARE_WITH_TIMEOUT(file.buffer.use_count(), 1L, kDrainTimeoutMs);
        QTest::qWait(0);
    }
};

QTEST_GUILESS_MAIN(TstCsvRecorderStall)
#include "tst_csvrecorderstall.moc"
