#include "core/device/PseudoTerminal.h"

#include <QFile>
#include <QFileInfo>

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <pty.h>
#include <sys/stat.h>
#include <termios.h>
#include <unistd.h>

namespace sc::core::device {

PseudoTerminal::~PseudoTerminal()
{
    close();
}

Expected<void> PseudoTerminal::open(const QString &symlinkPath)
{
    close();
    termios raw {};
    cfmakeraw(&raw);
    cfsetispeed(&raw, B115200);
    cfsetospeed(&raw, B115200);
    char name[256] = {};
    if (::openpty(&m_master, &m_slave, name, &raw, nullptr) != 0) {
        const int e = errno;
        m_master = m_slave = -1;
        return calibration::makeError(
            QStringLiteral("emulator: openpty failed: %1").arg(QString::fromLocal8Bit(std::strerror(e))));
    }
    m_slaveName = QString::fromLocal8Bit(name);
    ::fcntl(m_master, F_SETFL, ::fcntl(m_master, F_GETFL) | O_NONBLOCK);
    ::fcntl(m_master, F_SETFD, FD_CLOEXEC);
    ::fcntl(m_slave, F_SETFD, FD_CLOEXEC);

    if (!symlinkPath.isEmpty()) {
        const QFileInfo info(symlinkPath);
        if (info.exists() && !info.isSymLink()) {
            close();
            return calibration::makeError(
                QStringLiteral("emulator: refusing to replace '%1': it exists and is not a symlink")
                    .arg(symlinkPath),
                symlinkPath);
        }
        // symlink to a temporary name, then rename over the path: a client never sees no path
        // or a half-made one while the port is re-created.
        const QByteArray target = QFile::encodeName(symlinkPath);
        const QByteArray temp = target + ".new-" + QByteArray::number(::getpid());
        ::unlink(temp.constData());
        if (::symlink(name, temp.constData()) != 0 || ::rename(temp.constData(), target.constData()) != 0) {
            const int e = errno;
            ::unlink(temp.constData());
            close();
            return calibration::makeError(QStringLiteral("emulator: cannot create symlink: %1")
                                              .arg(QString::fromLocal8Bit(std::strerror(e))),
                                          symlinkPath);
        }
        m_symlink = symlinkPath;
    }
    return {};
}

void PseudoTerminal::close()
{
    if (!m_symlink.isEmpty()) {
        // Remove the link only while it still points at our slave (another emulator may own it now).
        const QByteArray link = QFile::encodeName(m_symlink);
        char target[256] = {};
        const ssize_t n = ::readlink(link.constData(), target, sizeof(target) - 1);
        if (n > 0 && QString::fromLocal8Bit(target, static_cast<int>(n)) == m_slaveName)
            ::unlink(link.constData());
        m_symlink.clear();
    }
    if (m_slave >= 0)
        ::close(m_slave);
    if (m_master >= 0)
        ::close(m_master);
    m_slave = m_master = -1;
}

} // namespace sc::core::device
