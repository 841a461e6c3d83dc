#include "ui/ProductionBatchRunner.h"

#include "core/session/CellSession.h"

#include <QDeadlineTimer>
#include <QEventLoop>
#include <QTimer>

#include <algorithm>

namespace sc::ui {

using core::session::CellSession;
using core::session::CellState;

namespace {

/// Runs @p loop until it quits or @p deadline expires.
void waitUntil(QEventLoop &loop, const QDeadlineTimer &deadline)
{
    if (deadline.hasExpired())
        return;
    QTimer guard;
    guard.setSingleShot(true);
    QObject::connect(&guard, &QTimer::timeout, &loop, &QEventLoop::quit);
    guard.start(static_cast<int>(std::max<qint64>(1, deadline.remainingTime())));
    loop.exec();
}

} // namespace

ProductionBatchRunner::Outcome ProductionBatchRunner::runAndWait(CellSession &cell,
                                                                 const core::session::BatchRequest &request,
                                                                 const core::access::Session &session,
                                                                 int timeoutMs)
{
    Outcome out;
    const QDeadlineTimer deadline(timeoutMs);

    // A cell that is still connecting (connectOnStart) becomes idle on its own.
    if (cell.state() == CellState::Disconnected) {
        QEventLoop loop;
        const auto c = QObject::connect(&cell, &CellSession::stateChanged, &loop, [&loop](CellState s) {
            if (s != CellState::Disconnected)
                loop.quit();
        });
        waitUntil(loop, deadline);
        QObject::disconnect(c);
    }
    if (cell.state() != CellState::Idle) {
        out.reason
            = QStringLiteral("the cell is %1, not idle").arg(core::session::cellStateName(cell.state()));
        return out;
    }

    QEventLoop loop;
    bool running = false;
    QList<QMetaObject::Connection> connections;
    connections << QObject::connect(&cell, &CellSession::batchFinished, &loop,
                                    [&](int assemblies, int successes, const QString &reason) {
                                        out.finished = true;
                                        out.assemblies = assemblies;
                                        out.successes = successes;
                                        out.reason = reason;
                                        loop.quit();
                                    });
    connections << QObject::connect(&cell, &CellSession::stateChanged, &loop,
                                    [&](CellState s, const QString &detail) {
                                        if (s == CellState::Running)
                                            running = true;
                                        if (s == CellState::EStopped || s == CellState::Faulted) {
                                            out.reason = detail;
                                            loop.quit();
                                        }
                                    });
    connections << QObject::connect(&cell, &CellSession::errorOccurred, &loop, [&](const QString &message) {
        if (!running) { // refused: no batch will finish
            out.reason = message;
            loop.quit();
        }
    });
    cell.startBatch(request, session);
    waitUntil(loop, deadline);
    for (const auto &c : connections)
        QObject::disconnect(c);
    if (!out.finished && out.reason.isEmpty())
        out.reason = QStringLiteral("no batchFinished within %1 ms").arg(timeoutMs);
    return out;
}

} // namespace sc::ui
