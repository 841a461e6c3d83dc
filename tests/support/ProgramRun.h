#pragma once

// Runs one of the built programs the way a user runs it, for the integration tests: a fresh
// process, its own environment, standard input closed after an optional text, a bounded wait.

#include <QByteArray>
#include <QProcess>
#include <QProcessEnvironment>
#include <QString>
#include <QStringList>

namespace sc::tests {

/// How to start the program: what differs between the tests that run it.
struct ProgramOptions
{
    QByteArray stdinText; ///< written to standard input, which is then closed
    QString password; ///< SPLINECELL_PASSWORD (never inherited from the test's environment)
    QString dataHome; ///< XDG_DATA_HOME when not empty: where the default database goes
    QString workDir; ///< working directory when not empty
    bool offscreen = false; ///< QT_QPA_PLATFORM=offscreen (the GUI program)
    int timeoutMs = 120000; ///< then the process is killed and the exit code is -1
};

/// @brief What the program did: exit code (-1 when it crashed or was killed), stdout, stderr.
struct ProgramRun
{
    int exitCode = -1;
    QByteArray out;
    QByteArray err;
};

inline ProgramRun runProgram(const QString &program, const QStringList &args, const ProgramOptions &options)
{
    QProcess p;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.remove(QStringLiteral("SPLINECELL_PASSWORD"));
    if (!options.password.isEmpty())
        env.insert(QStringLiteral("SPLINECELL_PASSWORD"), options.password);
    if (!options.dataHome.isEmpty())
        env.insert(QStringLiteral("XDG_DATA_HOME"), options.dataHome);
    if (options.offscreen)
        env.insert(QStringLiteral("QT_QPA_PLATFORM"), QStringLiteral("offscreen"));
    p.setProcessEnvironment(env);
    if (!options.workDir.isEmpty())
        p.setWorkingDirectory(options.workDir);
    p.start(program, args);
    p.write(options.stdinText);
    p.closeWriteChannel();
    if (!p.waitForFinished(options.timeoutMs)) {
        p.kill();
        p.waitForFinished();
    }
    return {p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1, p.readAllStandardOutput(),
            p.readAllStandardError()};
}

/// @brief splinecell-cli with @p args.
inline ProgramRun runCli(const QStringList &args, const ProgramOptions &options)
{
    return runProgram(QStringLiteral(SPLINECELL_CLI_PATH), args, options);
}

/// @brief splinecell-cli with @p args, as a user at a terminal: @p stdinText typed in (a password
/// asked for), @p password in SPLINECELL_PASSWORD (for --user).
inline ProgramRun runCliTyping(const QStringList &args, const QByteArray &stdinText = {},
                               const QString &password = {})
{
    ProgramOptions o;
    o.stdinText = stdinText;
    o.password = password;
    return runCli(args, o);
}

} // namespace sc::tests
