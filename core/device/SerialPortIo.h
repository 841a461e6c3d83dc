#pragma once

#include "calibration/Expected.h"
#include "core/device/CancelToken.h"
#include "core/device/LinkFailure.h"
#include "core/device/SerialSettings.h"

#include <QByteArray>
#include <QDeadlineTimer>
#include <QString>

#include <memory>

class QSerialPort;

namespace sc::core::device {

using calibration::Error;
using calibration::Expected;

/**
 * @brief The bounded, cancellable byte I/O both serial links share: one QSerialPort used
 * synchronously (waitForReadyRead / waitForBytesWritten in short slices), every failure turned
 * into an Error that names the port and a LinkFailure kind.
 *
 * The QSerialPort is created in open(), so it belongs to the thread that opens the link (the
 * worker thread); every call must come from that thread. An unplug (ResourceError, read or
 * write error, hang-up of a pseudo-terminal) closes the port; reopen() brings it back.
 */
class SerialPortIo
{
public:
    /// @param role "robot controller" or "sensor DAQ", the start of every message.
    SerialPortIo(QString role, CancelToken &cancel);
    ~SerialPortIo();
    SerialPortIo(const SerialPortIo &) = delete;
    SerialPortIo &operator=(const SerialPortIo &) = delete;

    /// @brief Creates the port on the calling thread, applies @p settings and opens it by its
    /// resolved path, locked (flock) so that no other link opens the same device under any name.
    Expected<void> open(const SerialSettings &settings);
    /// @brief Closes and destroys the port; safe when already closed.
    void close();
    /// @brief False after close() and after an unplug closed the port.
    bool isOpen() const;
    /// @brief The settings of the last open() (the port name even after a failure).
    const SerialSettings &settings() const { return m_settings; }

    /// @brief Writes all of @p bytes within the write timeout. @p what names the operation.
    Expected<void> write(const QByteArray &bytes, const QString &what);
    /// @brief Every byte received so far, without waiting (pumps the port once).
    Expected<QByteArray> takeAvailable(const QString &what);
    /// @brief Waits until some bytes arrive or @p deadline passes (an empty result is a
    /// timeout, not an error); fails on unplug and cancel. Waits in slices of kSliceMs.
    Expected<QByteArray> waitForBytes(const QDeadlineTimer &deadline, const QString &what);
    /// @brief Drops stale input (bytes nobody asked for); returns how many.
    Expected<qsizetype> discardInput(const QString &what);

    /// @brief Records @p failure and returns an Error "ROLE: WHAT: DETAIL" whose file is the port.
    Error fail(LinkFailure failure, const QString &what, const QString &detail);
    /// @brief The kind of the last failure; None after a successful open() or clearFailure().
    LinkFailure lastFailure() const { return m_lastFailure; }
    void clearFailure() { m_lastFailure = LinkFailure::None; }

    /// @brief The device file QSerialPort opens for @p portName ("ttyS1" → "/dev/ttyS1").
    static QString systemLocation(const QString &portName);

    /// Longest single wait; a cancel is seen within this time.
    static constexpr int kSliceMs = 10;

private:
    Error portLost(const QString &what);

    QString m_role;
    CancelToken &m_cancel;
    SerialSettings m_settings;
    std::unique_ptr<QSerialPort> m_port;
    LinkFailure m_lastFailure = LinkFailure::None;
};

} // namespace sc::core::device
