#pragma once

#include "core/cell/RobotLink.h"
#include "core/device/AdeptResponseParser.h"
#include "core/device/CancelToken.h"
#include "core/device/LinkFailure.h"
#include "core/device/SerialPortIo.h"
#include "core/device/SerialRobotSettings.h"

#include <QElapsedTimer>

namespace sc::core::device {

/**
 * @brief The Adept controller over a serial port (App. G `ARUNrob.cpp`), as a cell::RobotLink.
 *
 * Synchronous and bounded: every call returns within its timeouts, or at once after cancel()
 * from another thread. Move and home completion is confirmed by polling `where` until the pose
 * is within tolerance; gripper commands (which the controller does not answer) are followed by
 * a `where` that shows the controller alive and reading: a silence there fails the command,
 * but a lost 03/04 byte cannot be seen (PROTOCOLS.md). Open on the thread that
 * uses the link (the QSerialPort is created in open()). After an unplug the port is closed and,
 * with autoReconnect, every call first tries to reopen it.
 */
class SerialRobotLink : public cell::RobotLink
{
public:
    explicit SerialRobotLink(SerialRobotSettings settings);

    QString description() const override;
    Expected<void> open() override;
    void close() override;
    bool isOpen() const override;

    Expected<cell::Pose> where() override;
    Expected<cell::Pose> moveTo(const cell::Pose &target) override;
    Expected<void> setGripperClosed(bool closed) override;
    Expected<cell::Pose> home() override;
    /// @brief Wall seconds since the link was made: on the real cell an assembly's cycle time is
    /// all the time it takes (sensor reads, tares, the host's own work), not only the robot's.
    double elapsedSeconds() const override;

    /// @brief Closes and opens the port again (after an unplug, when the port is back).
    Expected<void> reopen();
    /// @brief Cancel the call in progress (and later ones, until clearCancel()); any thread.
    void cancel() { m_cancel.cancel(); }
    /// @brief Re-arms the link after cancel(): the owner calls it after stopping, before the retract.
    void clearCancel() { m_cancel.clear(); }
    /// @brief The token cancel() sets, for waits outside the link; lives as long as the link.
    CancelToken &cancelToken() { return m_cancel; }
    /// @brief The kind of the last failed call; None after the next successful answer.
    LinkFailure lastFailure() const { return m_io.lastFailure(); }
    /// @brief The port, baud rate and timeouts the link was opened with.
    const SerialRobotSettings &settings() const { return m_settings; }
    /// Quiet time that ends the wait for late answers after a failed `where`.
    static constexpr int kQuietMs = 50;
    /// Bytes that arrived unasked (late answers, line noise) and were dropped before a command.
    quint64 staleBytes() const { return m_staleBytes; }
    /// `where` polls made so far.
    quint64 polls() const { return m_polls; }
    /// @brief True when @p a and @p b agree within the settings' tolerances.
    bool withinTolerance(const cell::Pose &a, const cell::Pose &b) const;

private:
    Expected<void> ready(const QString &what);
    Expected<void> send(const QByteArray &bytes, const QString &what);
    Expected<cell::Pose> query(const QString &what);
    Expected<void> drainLateAnswers(const QString &what);
    Expected<cell::Pose> waitUntil(const QString &what, const std::optional<cell::Pose> &target);

    SerialRobotSettings m_settings;
    CancelToken m_cancel;
    SerialPortIo m_io;
    AdeptResponseParser m_parser;
    bool m_wanted = false; ///< open() succeeded and close() was not called: reconnect allowed
    QElapsedTimer m_clock;
    quint64 m_staleBytes = 0;
    quint64 m_polls = 0;
    /// A `where` failed (silence, garbage): its answer may still come late, so the next command
    /// first waits for the line to go quiet.
    bool m_resync = false;
};

} // namespace sc::core::device
