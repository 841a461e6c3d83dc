#include "ui/BackgroundJob.h"

#include <QRegularExpression>
#include <QSignalSpy>
#include <QTest>
#include <QThread>

#include <atomic>
#include <memory>

using sc::core::device::CancelToken;
using sc::ui::BackgroundJob;

namespace {

constexpr int kWaitMs = 30000;

} // namespace

/// @brief The panels' worker: results by a queued call on the GUI thread, cancel and a bounded stop.
class TestBackgroundJob : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void deliversTheResultOnTheOwnersThread()
    {
        BackgroundJob job;
        QSignalSpy finished(&job, &BackgroundJob::finished);
        auto workThread = std::make_shared<std::atomic<QThread *>>(nullptr);
        QThread *doneThread = nullptr;
        int result = 0;
        QVERIFY(job.start<int>(
            [workThread](const CancelToken &) {
                workThread->store(QThread::currentThread());
                return 42;
            },
            [&](int r) {
                doneThread = QThread::currentThread();
                result = r;
            }));
        QVERIFY(job.busy());
        QVERIFY(!job.start<int>([](const CancelToken &) { return 0; }, [](int) {})); // one at a time
        QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 1, kWaitMs);
        QCOMPARE(result, 42);
        QVERIFY(!job.current());
        QCOMPARE(doneThread, QThread::currentThread());
        QVERIFY(workThread->load() != nullptr);
        QVERIFY(workThread->load() != QThread::currentThread());
        QVERIFY(!job.busy());
        // The same worker takes the next piece of work.
        QVERIFY(job.start<int>([](const CancelToken &) { return 7; }, [&](int r) { result = r; }));
        QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 2, kWaitMs);
        QCOMPARE(result, 7);
    }

    void cancelReachesTheWork()
    {
        BackgroundJob job;
        bool cancelled = false;
        // Work that only ends once it sees the cancel.
        QVERIFY(job.start<bool>(
            [](const CancelToken &cancel) {
                while (!cancel.isCancelled())
                    QThread::msleep(1);
                return true;
            },
            [&](bool c) { cancelled = c; }));
        job.cancel();
        QTRY_VERIFY_WITH_TIMEOUT(cancelled, kWaitMs);
        QVERIFY(!job.busy());
    }

    void destructionCancelsAndDropsTheResult()
    {
        auto job = std::make_unique<BackgroundJob>();
        auto sawCancel = std::make_shared<std::atomic<bool>>(false);
        bool delivered = false;
        QVERIFY(job->start<int>(
            [sawCancel](const CancelToken &cancel) {
                while (!cancel.isCancelled())
                    QThread::msleep(1);
                sawCancel->store(true);
                return 1;
            },
            [&](int) { delivered = true; }));
        const auto run = job->current();
        QVERIFY(run);
        QTRY_VERIFY_WITH_TIMEOUT(run->started.load(), kWaitMs);
        job.reset();
        QVERIFY(sawCancel->load()); // the work ended by the cancel, before the destructor returned
        QVERIFY(run->ended.load());
        QVERIFY(run->cancelledWhenEnded.load());
        QCoreApplication::processEvents();
        QVERIFY(!delivered);
    }

    void workStartedBeforeTheStopStillRuns()
    {
        // Stopped at once: the work posted before still runs, with its token set (a store that
        // ignores it completes), but its result is dropped.
        auto sawCancel = std::make_shared<std::atomic<bool>>(false);
        bool delivered = false;
        std::shared_ptr<const BackgroundJob::Run> run;
        {
            BackgroundJob job;
            QVERIFY(job.start<int>(
                [sawCancel](const CancelToken &cancel) {
                    sawCancel->store(cancel.isCancelled());
                    return 1;
                },
                [&](int) { delivered = true; }));
            run = job.current();
            QVERIFY(job.stop());
        }
        QVERIFY(run->started.load());
        QVERIFY(run->ended.load());
        QVERIFY(sawCancel->load());
        QCoreApplication::processEvents();
        QVERIFY(!delivered);
    }

    void stopIsBoundedWhenTheWorkIgnoresTheCancel()
    {
        // Work that ignores its token until the test lets it go: stop() gives up after its bound
        // instead of blocking, and the thread finishes on its own later.
        auto release = std::make_shared<std::atomic<bool>>(false);
        BackgroundJob job;
        bool delivered = false;
        QVERIFY(job.start<int>(
            [release](const CancelToken &) {
                while (!release->load())
                    QThread::msleep(1);
                return 1;
            },
            [&](int) { delivered = true; }));
        const auto run = job.current();
        QTRY_VERIFY_WITH_TIMEOUT(run->started.load(), kWaitMs);
        QTest::ignoreMessage(QtWarningMsg, QRegularExpression(QStringLiteral("did not stop within")));
        QVERIFY(!job.stop());
        QVERIFY(run->cancel.isCancelled());
        QVERIFY(!run->ended.load());
        QVERIFY(!job.start<int>([](const CancelToken &) { return 0; }, [](int) {})); // stopped for good
        release->store(true);
        QTRY_VERIFY_WITH_TIMEOUT(run->ended.load(), kWaitMs);
        QCoreApplication::processEvents();
        QVERIFY(!delivered);
    }
};

QTEST_MAIN(TestBackgroundJob)
#include "tst_backgroundjob.moc"
