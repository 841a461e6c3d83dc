#include "ui/BackgroundJob.h"

#include <QDeadlineTimer>
#include <QThread>
#include <QtGlobal>

namespace sc::ui {

BackgroundJob::BackgroundJob(QObject *parent)
    : QObject(parent)
{ }

BackgroundJob::~BackgroundJob()
{
    stop();
}

QObject *BackgroundJob::prepare()
{
    if (m_stopped || m_run)
        return nullptr;
    if (!m_thread) {
        // No parent: a thread that outlives stop()'s bound must not be deleted with the job.
        m_thread = new QThread;
        m_thread->setObjectName(objectName().isEmpty() ? QStringLiteral("background-job") : objectName());
        m_worker = new QObject;
        m_worker->moveToThread(m_thread);
        connect(m_thread, &QThread::finished, m_worker, &QObject::deleteLater);
        m_thread->start();
    }
    m_run = std::make_shared<Run>();
    m_run->receiver = this;
    return m_worker;
}

bool BackgroundJob::finish(const std::shared_ptr<Run> &run)
{
    if (run != m_run)
        return false;
    m_run.reset();
    return true;
}

void BackgroundJob::cancel()
{
    if (m_run)
        m_run->cancel.cancel();
}

bool BackgroundJob::stop()
{
    m_stopped = true;
    if (m_run) {
        m_run->cancel.cancel();
        // Under the lock: once it is null, the worker can no longer post to this object.
        const std::lock_guard lock(m_run->deliverMutex);
        m_run->receiver = nullptr;
    }
    m_run.reset();
    if (!m_thread)
        return true;
    // Queued behind the work already posted: that work still starts (and sees its token set),
    // where QThread::quit() at once would drop it unseen.
    QThread *thread = m_thread;
    QMetaObject::invokeMethod(
        m_worker, [thread] { thread->quit(); }, Qt::QueuedConnection);
    const bool stopped = m_thread->wait(QDeadlineTimer(kStopWaitMs));
    if (stopped) {
        delete m_thread;
    } else {
        qWarning("%s: the work did not stop within %d ms; it finishes on its own",
                 qPrintable(m_thread->objectName()), kStopWaitMs);
        connect(m_thread, &QThread::finished, m_thread, &QObject::deleteLater);
        if (m_thread->isFinished()) // it ended between the wait and the connect
            m_thread->deleteLater();
    }
    m_thread = nullptr;
    m_worker = nullptr;
    return stopped;
}

} // namespace sc::ui
