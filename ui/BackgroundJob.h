#pragma once

#include "core/device/CancelToken.h"

#include <QMetaObject>
#include <QObject>

#include <atomic>
#include <functional>
#include <memory>
#include <mutex>
#include <utility>

class QThread;

namespace sc::ui {

/**
 * @brief Runs a panel's long work (replay, proposals, what-if, a store) one piece at a time on
 * a worker thread of its own, and hands the result back to the GUI thread.
 *
 * The work runs in a QObject moved to a QThread (started with the first work): it gets a
 * cancel token, opens whatever it needs (a database connection) on that thread, and returns a
 * plain value, which is delivered to the job's thread by a queued call. stop() — and so the
 * destructor — cancels, drops any result still to be delivered, quits the thread once the work
 * posted before has run (so every piece of work started sees its token) and waits for it at
 * most kStopWaitMs: the GUI never blocks on work for longer than that, and the thread is never
 * terminated. Work that does not return in time is left to finish on its own (its result
 * never reaches the owner) and its thread deletes itself afterwards. The work must capture
 * copies, never the owner: it may outlive it.
 */
class BackgroundJob : public QObject
{
    Q_OBJECT
public:
    /// How long stop() waits for cancelled work to return.
    static constexpr int kStopWaitMs = 5000;

    /// @brief What the work, the job and a test share of one piece of work (thread-safe).
    struct Run
    {
        core::device::CancelToken cancel;
        std::atomic<bool> started {false}; ///< the worker began the work
        std::atomic<bool> ended {false}; ///< the work returned
        std::atomic<bool> cancelledWhenEnded {false}; ///< ... and its token was set by then
        std::mutex deliverMutex; ///< guards receiver: the worker delivers only while it is set
        BackgroundJob *receiver = nullptr;
    };

    explicit BackgroundJob(QObject *parent = nullptr);
    ~BackgroundJob() override;

    /// @brief True from start() until the result was delivered (or the work was stopped).
    bool busy() const { return m_run != nullptr; }
    /// @brief The work in progress, or null.
    std::shared_ptr<const Run> current() const { return m_run; }

    /// @brief Runs @p work on the worker thread; @p done gets its result on this object's thread
    /// unless the job is stopped first. Refuses (false) while busy or after stop().
    template<typename Result>
    bool start(std::function<Result(const core::device::CancelToken &)> work,
               std::function<void(Result)> done)
    {
        QObject *worker = prepare();
        if (!worker)
            return false;
        std::shared_ptr<Run> run = m_run;
        QMetaObject::invokeMethod(
            worker,
            [run, work = std::move(work), done = std::move(done)]() mutable {
                run->started.store(true, std::memory_order_release);
                Result result = work(run->cancel);
                run->cancelledWhenEnded.store(run->cancel.isCancelled(), std::memory_order_release);
                run->ended.store(true, std::memory_order_release);
                const std::lock_guard lock(run->deliverMutex);
                if (!run->receiver)
                    return;
                QMetaObject::invokeMethod(
                    run->receiver,
                    [run, done = std::move(done), result = std::move(result)]() mutable {
                        BackgroundJob *job = run->receiver;
                        if (!job || !job->finish(run))
                            return; // stopped (or replaced) since the result was posted
                        done(std::move(result));
                        Q_EMIT job->finished();
                    },
                    Qt::QueuedConnection);
            },
            Qt::QueuedConnection);
        return true;
    }

    /// @brief Asks the work in progress to stop (it sees its token set); its result, should it
    /// still return one, is delivered as usual.
    void cancel();
    /// @brief Cancels, drops the result still to come, quits the thread and waits at most
    /// kStopWaitMs. Returns false when the work did not return in time. No start() after it.
    bool stop();

Q_SIGNALS:
    /// @brief A result was delivered (after its done callback ran).
    void finished();

private:
    QObject *prepare();
    bool finish(const std::shared_ptr<Run> &run);

    QThread *m_thread = nullptr;
    QObject *m_worker = nullptr;
    std::shared_ptr<Run> m_run;
    bool m_stopped = false;
};

} // namespace sc::ui
