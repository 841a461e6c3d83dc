#include "core/device/SerialPortIo.h"

#include <QFile>
#include <QFileInfo>
#include <QSerialPort>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <sys/file.h>
#include <sys/stat.h>

namespace sc::core::device {

SerialPortIo::SerialPortIo(QString role, CancelToken &cancel)
    : m_role(std::move(role))
    , m_cancel(cancel)
{ }

SerialPortIo::~SerialPortIo()
{
    close();
}

Error SerialPortIo::fail(LinkFailure failure, const QString &what, const QString &detail)
{
    m_lastFailure = failure;
    return calibration::makeError(QStringLiteral("%1: %2: %3").arg(m_role, what, detail),
                                  m_settings.portName);
}

QString SerialPortIo::systemLocation(const QString &portName)
{
    // QSerialPort's own rule: a bare name ("ttyUSB0") is a device in /dev, a path is a path.
    if (portName.startsWith(QLatin1Char('/')) || portName.startsWith(QLatin1String("./"))
        || portName.startsWith(QLatin1String("../")))
        return portName;
    return QStringLiteral("/dev/") + portName;
}

Expected<void> SerialPortIo::open(const SerialSettings &settings)
{
    close();
    m_settings = settings;
    const QString what = QStringLiteral("open");
    if (settings.portName.isEmpty())
        return fail(LinkFailure::OpenFailed, what, QStringLiteral("no port name given"));
    if (settings.baudRate <= 0)
        return fail(LinkFailure::OpenFailed, what,
                    QStringLiteral("baud rate %1 is not positive").arg(settings.baudRate));
    // One device, one owner, whatever it is called: QSerialPort's lock file is named after the
    // path given (a symlink and its target get two), and root ignores TIOCEXCL. So the device is
    // opened by its resolved path and flock()ed below.
    const QFileInfo info(systemLocation(settings.portName));
    if (!info.exists())
        return fail(LinkFailure::NotFound, what,
                    QStringLiteral("no such port (unplugged, or the emulator is not running): %1")
                        .arg(info.filePath()));
    const QString device = info.canonicalFilePath();
    struct stat st
    {
    };
    if (::stat(QFile::encodeName(device).constData(), &st) != 0 || !S_ISCHR(st.st_mode))
        return fail(LinkFailure::OpenFailed, what,
                    QStringLiteral("not a serial port: %1 is %2")
                        .arg(device,
                             info.isDir()        ? QStringLiteral("a folder")
                                 : info.isFile() ? QStringLiteral("a regular file")
                                                 : QStringLiteral("not a character device")));
    auto port = std::make_unique<QSerialPort>();
    port->setPortName(device);
    if (!port->open(QIODevice::ReadWrite)) {
        const auto error = port->error();
        const QString detail = port->errorString();
        if (error == QSerialPort::DeviceNotFoundError || !QFileInfo::exists(device))
            return fail(
                LinkFailure::NotFound, what,
                QStringLiteral("no such port (unplugged, or the emulator is not running): %1").arg(detail));
        if (error == QSerialPort::PermissionError)
            return fail(LinkFailure::Busy, what,
                        QStringLiteral("port busy (held by another program) or not permitted: %1 (%2)")
                            .arg(detail, device));
        return fail(LinkFailure::OpenFailed, what, detail);
    }
    if (::flock(static_cast<int>(port->handle()), LOCK_EX | LOCK_NB) != 0) {
        const int e = errno;
        port->close();
        if (e == EWOULDBLOCK)
            return fail(LinkFailure::Busy, what,
                        QStringLiteral("port busy: %1 is held by another program (another run on the "
                                       "same device, perhaps under another name)")
                            .arg(device));
        return fail(
            LinkFailure::OpenFailed, what,
            QStringLiteral("cannot lock %1: %2").arg(device, QString::fromLocal8Bit(std::strerror(e))));
    }
    const bool configured = port->setBaudRate(settings.baudRate) && port->setDataBits(settings.dataBits)
        && port->setParity(settings.parity) && port->setStopBits(settings.stopBits)
        && port->setFlowControl(settings.flowControl);
    if (!configured) {
        const QString detail = port->errorString();
        port->close();
        return fail(LinkFailure::OpenFailed, what,
                    QStringLiteral("cannot apply %1: %2").arg(settings.describe(), detail));
    }
    // Whatever the device sent before we listened is stale.
    port->clear(QSerialPort::AllDirections);
    m_port = std::move(port);
    m_lastFailure = LinkFailure::None;
    return {};
}

void SerialPortIo::close()
{
    if (m_port) {
        if (m_port->isOpen())
            m_port->close();
        m_port.reset();
    }
}

bool SerialPortIo::isOpen() const
{
    return m_port && m_port->isOpen();
}

Error SerialPortIo::portLost(const QString &what)
{
    // On a hang-up QSerialPort's text is whatever errno last held ("Inappropriate ioctl for
    // device" from an earlier ioctl), so a read or resource error is named, not quoted.
    QString cause = QStringLiteral("port closed");
    if (m_port) {
        switch (m_port->error()) {
        case QSerialPort::ReadError:
            cause = QStringLiteral("read failed");
            break;
        case QSerialPort::ResourceError:
            cause = QStringLiteral("the device went away");
            break;
        case QSerialPort::WriteError:
            cause = QStringLiteral("write failed: %1").arg(m_port->errorString());
            break;
        default:
            cause = m_port->errorString();
            break;
        }
    }
    close();
    return fail(LinkFailure::Disconnected, what,
                QStringLiteral("port lost (unplugged or closed by the other side: %1)").arg(cause));
}

Expected<void> SerialPortIo::write(const QByteArray &bytes, const QString &what)
{
    if (!isOpen())
        return fail(LinkFailure::NotOpen, what, QStringLiteral("port is not open"));
    if (m_cancel.isCancelled())
        return fail(LinkFailure::Cancelled, what, QStringLiteral("cancelled"));
    if (m_port->write(bytes) != bytes.size())
        return portLost(what);
    QDeadlineTimer deadline(m_settings.writeTimeoutMs);
    while (m_port->bytesToWrite() > 0) {
        if (m_cancel.isCancelled())
            return fail(LinkFailure::Cancelled, what, QStringLiteral("cancelled while writing"));
        if (deadline.hasExpired())
            return fail(LinkFailure::Timeout, what,
                        QStringLiteral("%1 bytes not sent within %2 ms")
                            .arg(m_port->bytesToWrite())
                            .arg(m_settings.writeTimeoutMs));
        const int slice = static_cast<int>(std::clamp<qint64>(deadline.remainingTime(), 1, kSliceMs));
        if (!m_port->waitForBytesWritten(slice)) {
            const auto error = m_port->error();
            if (error != QSerialPort::NoError && error != QSerialPort::TimeoutError)
                return portLost(what);
            m_port->clearError();
        }
    }
    return {};
}

Expected<QByteArray> SerialPortIo::takeAvailable(const QString &what)
{
    if (!isOpen())
        return fail(LinkFailure::NotOpen, what, QStringLiteral("port is not open"));
    if (!m_port->waitForReadyRead(0)) {
        const auto error = m_port->error();
        if (error != QSerialPort::NoError && error != QSerialPort::TimeoutError)
            return portLost(what);
        m_port->clearError();
    }
    return m_port->readAll();
}

Expected<QByteArray> SerialPortIo::waitForBytes(const QDeadlineTimer &deadline, const QString &what)
{
    if (!isOpen())
        return fail(LinkFailure::NotOpen, what, QStringLiteral("port is not open"));
    if (m_port->bytesAvailable() > 0)
        return m_port->readAll();
    for (;;) {
        if (m_cancel.isCancelled())
            return fail(LinkFailure::Cancelled, what, QStringLiteral("cancelled"));
        const qint64 remaining = deadline.remainingTime();
        if (remaining == 0)
            return QByteArray();
        const int slice
            = static_cast<int>(remaining < 0 ? kSliceMs : std::clamp<qint64>(remaining, 1, kSliceMs));
        if (m_port->waitForReadyRead(slice))
            return m_port->readAll();
        const auto error = m_port->error();
        if (error != QSerialPort::NoError && error != QSerialPort::TimeoutError)
            return portLost(what);
        m_port->clearError();
    }
}

Expected<qsizetype> SerialPortIo::discardInput(const QString &what)
{
    auto stale = takeAvailable(what);
    if (!stale)
        return stale.error();
    return stale->size();
}

} // namespace sc::core::device
