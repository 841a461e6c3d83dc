#pragma once

// `splinecell-cli emulate` as a child process, for the integration tests that drive the serial
// cell the way a user would: both protocols on real pseudo-terminals, faults injected by option.

#include <QByteArray>
#include <QFile>
#include <QProcess>
#include <QString>
#include <QStringList>

namespace sc::tests {

/// @brief The emulator, serving both protocols on pseudo-terminals in a folder until destroyed.
class EmulatorProcess
{
public:
    /// How long the emulator may take to start serving.
    static constexpr int kServingTimeoutMs = 30000;

    /// Starts it with its links in @p dir and @p fault (`emulate --fault`, empty for none).
    EmulatorProcess(const QString &dir, const QString &fault)
        : m_robot(dir + QStringLiteral("/robot"))
        , m_sensor(dir + QStringLiteral("/sensor"))
    {
        QStringList args {QStringLiteral("emulate"), QStringLiteral("--robot-link"), m_robot,
                          QStringLiteral("--sensor-link"), m_sensor};
        if (!fault.isEmpty())
            args << QStringLiteral("--fault") << fault;
        m_process.setProcessChannelMode(QProcess::MergedChannels);
        m_process.start(QStringLiteral(SPLINECELL_CLI_PATH), args);
    }
    ~EmulatorProcess()
    {
        m_process.write("quit\n");
        m_process.closeWriteChannel();
        if (!m_process.waitForFinished(5000)) {
            m_process.kill();
            m_process.waitForFinished();
        }
    }
    EmulatorProcess(const EmulatorProcess &) = delete;
    EmulatorProcess &operator=(const EmulatorProcess &) = delete;

    /// Whether the emulator said it serves (and made its links): a poll for QTRY_*, which runs
    /// the event loop that reads the process output in between.
    bool serving()
    {
        m_seen += m_process.readAll();
        return m_seen.contains("serving") && QFile::exists(m_robot) && QFile::exists(m_sensor);
    }
    /// Everything the emulator printed so far (its fault log names the command each fault hit).
    QByteArray output()
    {
        m_process.waitForReadyRead(100);
        m_seen += m_process.readAll();
        return m_seen;
    }
    QString robot() const { return m_robot; }
    QString sensor() const { return m_sensor; }

private:
    QString m_robot;
    QString m_sensor;
    QProcess m_process;
    QByteArray m_seen; ///< its output so far
};

} // namespace sc::tests
