#pragma once

#include "calibration/Expected.h"

#include <QString>

namespace sc::core::device {

using calibration::Expected;

/**
 * @brief A POSIX pseudo-terminal pair made with openpty() (in glibc itself since 2.34, so no
 * -lutil), raw mode, master non-blocking, optionally published under a symlink path (what the
 * user passes to `--robot-link`/`--sensor-link` and to the serial link).
 *
 * The emulator keeps its own slave descriptor open, so the master never sees a hang-up when a
 * client closes and reopens the port. close() closes both ends and removes the symlink: to the
 * client it looks like an unplugged adapter (reads fail, the path is gone).
 */
class PseudoTerminal
{
public:
    PseudoTerminal() = default;
    ~PseudoTerminal();
    PseudoTerminal(const PseudoTerminal &) = delete;
    PseudoTerminal &operator=(const PseudoTerminal &) = delete;

    /// @brief Creates the pair; with @p symlinkPath, points that path at the slave (replacing an
    /// old symlink there, refusing to replace anything else).
    Expected<void> open(const QString &symlinkPath = {});
    /// @brief Closes both ends and removes the symlink, unless it now points elsewhere (another
    /// emulator took the path). Safe to call twice.
    void close();
    bool isOpen() const { return m_master >= 0; }
    /// @brief The emulator's end (non-blocking); −1 when closed. Owned by this object.
    int masterFd() const { return m_master; }
    /// The slave device, e.g. "/dev/pts/3".
    QString slaveName() const { return m_slaveName; }
    /// The symlink if one was asked for, else the slave device: the path clients open.
    QString path() const { return m_symlink.isEmpty() ? m_slaveName : m_symlink; }

private:
    int m_master = -1;
    int m_slave = -1;
    QString m_slaveName;
    QString m_symlink;
};

} // namespace sc::core::device
