#pragma once

// Shared by the SIGKILL tests of tests/fault/crash/: start splinecell-cli, watch it from outside
// and kill it with SIGKILL when a trigger fires — never after a fixed sleep.

#include <QByteArray>
#include <QDeadlineTimer>
#include <QFileInfo>
#include <QProcess>
#include <QProcessEnvironment>
#include <QString>
#include <QStringList>

#include <algorithm>
#include <functional>

namespace sc::tests::crash {

/// @brief How one run of splinecell-cli ended under runAndKill().
struct KillOutcome
{
    bool started = false;
    bool killed = false; ///< the trigger fired and SIGKILL was sent while it ran
    bool finished = false; ///< it exited by itself (before the trigger fired)
    bool timedOut = false;
    int exitCode = -1;
    qint64 walBytesAtKill = -1; ///< size of the -wal file when SIGKILL was sent (-1: no file)
    qint64 walPeakBytes = 0; ///< largest -wal size seen while it ran
    int polls = 0;
    QByteArray out;
    QByteArray err;
};

/// Size of @p path, -1 when it does not exist (a fresh QFileInfo each time: no caching).
inline qint64 fileSize(const QString &path)
{
    const QFileInfo info(path);
    return info.exists() ? info.size() : -1;
}

/**
 * @brief Runs splinecell-cli with @p args and @p env, looking at it about once a millisecond:
 * when @p trigger returns true, lets @p extraPolls more looks pass (to spread the kill points)
 * and sends SIGKILL (QProcess::kill). A null @p trigger never fires (the run is uninterrupted).
 * @p walPath is watched throughout for KillOutcome::walPeakBytes.
 */
inline KillOutcome runAndKill(const QStringList &args, const QProcessEnvironment &env, const QString &walPath,
                              const std::function<bool()> &trigger, int extraPolls = 0,
                              int timeoutMs = 300000)
{
    KillOutcome o;
    QProcess p;
    p.setProcessEnvironment(env);
    p.start(QStringLiteral(SPLINECELL_CLI_PATH), args);
    p.closeWriteChannel();
    o.started = p.waitForStarted(60000);
    if (!o.started)
        return o;
    const QDeadlineTimer deadline(timeoutMs);
    int countdown = -1; // polls left once the trigger fired
    // waitForFinished(1) is both the look at the process and the ~1 ms pause between looks.
    while (!p.waitForFinished(1)) {
        ++o.polls;
        const qint64 wal = fileSize(walPath);
        o.walPeakBytes = std::max(o.walPeakBytes, wal);
        if (countdown < 0 && trigger && trigger())
            countdown = extraPolls;
        if (countdown == 0) {
            o.walBytesAtKill = wal;
            p.kill(); // SIGKILL on Unix
            p.waitForFinished(-1);
            o.killed = p.exitStatus() == QProcess::CrashExit;
            o.finished = !o.killed;
            break;
        }
        if (countdown > 0)
            --countdown;
        if (deadline.hasExpired()) {
            o.timedOut = true;
            p.kill();
            p.waitForFinished(-1);
            break;
        }
    }
    if (!o.killed && !o.timedOut) {
        o.finished = p.exitStatus() == QProcess::NormalExit;
        o.exitCode = p.exitCode();
    }
    o.out = p.readAllStandardOutput();
    o.err = p.readAllStandardError();
    return o;
}

} // namespace sc::tests::crash
