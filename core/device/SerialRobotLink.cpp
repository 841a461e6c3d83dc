#include "core/device/SerialRobotLink.h"

#include <QElapsedTimer>
#include <QtMath>

#include <cmath>

namespace sc::core::device {

namespace {

QString describePose(const cell::Pose &p)
{
    const auto f = AdeptProtocol::toController(p);
    return QStringLiteral("(%1, %2, %3 mm, %4°)")
        .arg(f[0], 0, 'f', 3)
        .arg(f[1], 0, 'f', 3)
        .arg(f[2], 0, 'f', 3)
        .arg(f[3], 0, 'f', 3);
}

} // namespace

SerialRobotLink::SerialRobotLink(SerialRobotSettings settings)
    : m_settings(std::move(settings))
    , m_io(QStringLiteral("robot controller"), m_cancel)
{
    m_clock.start();
}

double SerialRobotLink::elapsedSeconds() const
{
    return static_cast<double>(m_clock.nsecsElapsed()) * 1e-9;
}

QString SerialRobotLink::description() const
{
    return QStringLiteral("Adept controller on %1").arg(m_settings.serial.describe());
}

Expected<void> SerialRobotLink::open()
{
    auto opened = m_io.open(m_settings.serial);
    m_wanted = opened.hasValue();
    return opened;
}

void SerialRobotLink::close()
{
    m_wanted = false;
    m_io.close();
}

bool SerialRobotLink::isOpen() const
{
    return m_io.isOpen();
}

Expected<void> SerialRobotLink::reopen()
{
    auto opened = m_io.open(m_settings.serial);
    if (opened)
        m_wanted = true;
    return opened;
}

bool SerialRobotLink::withinTolerance(const cell::Pose &a, const cell::Pose &b) const
{
    const double d = std::hypot(a.x - b.x, a.y - b.y, a.z - b.z);
    return d <= m_settings.positionToleranceM && std::abs(a.theta - b.theta) <= m_settings.angleToleranceRad;
}

Expected<void> SerialRobotLink::ready(const QString &what)
{
    if (m_cancel.isCancelled())
        return m_io.fail(LinkFailure::Cancelled, what, QStringLiteral("cancelled"));
    if (m_io.isOpen())
        return {};
    if (!m_wanted)
        return m_io.fail(LinkFailure::NotOpen, what, QStringLiteral("link is not open"));
    if (!m_settings.serial.autoReconnect)
        return m_io.fail(LinkFailure::Disconnected, what, QStringLiteral("port was lost; reopen() it"));
    auto reopened = m_io.open(m_settings.serial);
    if (!reopened)
        return reopened.error();
    return {};
}

Expected<void> SerialRobotLink::drainLateAnswers(const QString &what)
{
    // Bounded by the answer timeout: a controller that keeps talking is reported by the next
    // command's own checks, not waited for here.
    QDeadlineTimer bound(m_settings.serial.responseTimeoutMs);
    while (!bound.hasExpired()) {
        auto late = m_io.waitForBytes(
            QDeadlineTimer(std::min<qint64>(kQuietMs, std::max<qint64>(1, bound.remainingTime()))), what);
        if (!late)
            return late.error();
        if (late->isEmpty())
            break;
        m_staleBytes += static_cast<quint64>(late->size());
    }
    m_resync = false;
    return {};
}

Expected<void> SerialRobotLink::send(const QByteArray &bytes, const QString &what)
{
    if (auto ok = ready(what); !ok)
        return ok.error();
    if (m_resync)
        if (auto ok = drainLateAnswers(what); !ok)
            return ok.error();
    auto stale = m_io.discardInput(what);
    if (!stale)
        return stale.error();
    m_staleBytes += static_cast<quint64>(*stale);
    return m_io.write(bytes, what);
}

Expected<cell::Pose> SerialRobotLink::query(const QString &what)
{
    // The previous `where` failed: its answer, and those of polls before it, may still be queued.
    const bool recovering = m_resync;
    if (auto sent = send(AdeptProtocol::encodeCommand(AdeptCommand::Where), what); !sent)
        return sent.error();
    ++m_polls;
    m_parser.reset();
    const int timeoutMs = m_settings.serial.responseTimeoutMs;
    QDeadlineTimer deadline(timeoutMs);
    // Until the answer is complete, any failure may leave a late answer on the line.
    m_resync = true;
    for (;;) {
        auto bytes = m_io.waitForBytes(deadline, what);
        if (!bytes)
            return bytes.error();
        if (bytes->isEmpty()) {
            if (m_parser.fieldsDone() == 0 && m_parser.partialLine().isEmpty())
                return m_io.fail(LinkFailure::Timeout, what,
                                 QStringLiteral("no answer to 'where' within %1 ms").arg(timeoutMs));
            return m_io.fail(
                LinkFailure::ShortFrame, what,
                QStringLiteral("answer to 'where' stopped after %1 of %2 fields (then '%3') within %4 ms")
                    .arg(m_parser.fieldsDone())
                    .arg(AdeptProtocol::kFieldCount)
                    .arg(AdeptProtocol::escape(m_parser.partialLine()))
                    .arg(timeoutMs));
        }
        const auto status = m_parser.feed(*bytes);
        if (status == AdeptResponseParser::Status::Failed) {
            // The rest of the garbage would only confuse the next command.
            (void)m_io.discardInput(what);
            return m_io.fail(LinkFailure::Garbage, what,
                             QStringLiteral("garbage in the answer to 'where': field '%1': %2")
                                 .arg(m_parser.error().field, m_parser.error().message));
        }
        if (status == AdeptResponseParser::Status::Complete) {
            const cell::Pose pose = AdeptProtocol::fromController(m_parser.fields());
            m_resync = false;
            // A controller that comes back after a stall answers every poll it was sent, so this
            // may be an owed answer with more behind it: let the line go quiet now, or the next
            // command would read the rest as its answer (or as garbage, cut by the discard).
            if (recovering)
                if (auto drained = drainLateAnswers(what); !drained)
                    return drained.error();
            m_io.clearFailure();
            return pose;
        }
    }
}

Expected<cell::Pose> SerialRobotLink::where()
{
    return query(QStringLiteral("where"));
}

Expected<cell::Pose> SerialRobotLink::waitUntil(const QString &what, const std::optional<cell::Pose> &target)
{
    QDeadlineTimer deadline(m_settings.moveTimeoutMs);
    std::optional<cell::Pose> last;
    int same = 0;
    for (;;) {
        auto pose = query(what);
        if (!pose)
            return pose.error();
        if (target) {
            if (withinTolerance(*pose, *target))
                return *pose;
        } else {
            same = (last && withinTolerance(*pose, *last)) ? same + 1 : 1;
            if (same >= m_settings.homeSettlePolls)
                return *pose;
        }
        last = *pose;
        if (deadline.hasExpired()) {
            QString detail = QStringLiteral("not reached within %1 ms; last pose %2")
                                 .arg(m_settings.moveTimeoutMs)
                                 .arg(describePose(*pose));
            if (target)
                detail += QStringLiteral(", %1 mm from the target")
                              .arg(1000.0
                                       * std::hypot(pose->x - target->x, pose->y - target->y,
                                                    pose->z - target->z),
                                   0, 'f', 3);
            return m_io.fail(LinkFailure::NotReached, what, detail);
        }
        if (m_cancel.waitFor(m_settings.pollIntervalMs))
            return m_io.fail(LinkFailure::Cancelled, what, QStringLiteral("cancelled while the robot moves"));
    }
}

Expected<cell::Pose> SerialRobotLink::moveTo(const cell::Pose &target)
{
    const QString what = QStringLiteral("move to %1").arg(describePose(target));
    if (auto sent = send(AdeptProtocol::encodeMove(target), what); !sent)
        return sent.error();
    auto reached = waitUntil(what, target);
    return reached;
}

Expected<void> SerialRobotLink::setGripperClosed(bool closed)
{
    const QString what = closed ? QStringLiteral("close gripper") : QStringLiteral("open gripper");
    if (auto sent
        = send(AdeptProtocol::encodeCommand(closed ? AdeptCommand::CloseGripper : AdeptCommand::OpenGripper),
               what);
        !sent)
        return sent.error();
    // The controller does not answer 0x03/0x04: the `where` after them shows it alive and reading,
    // which is all that can be checked (a lost 03/04 byte goes unseen, PROTOCOLS.md).
    auto alive = query(what);
    if (!alive)
        return alive.error();
    return {};
}

Expected<cell::Pose> SerialRobotLink::home()
{
    const QString what = QStringLiteral("home");
    if (auto sent = send(AdeptProtocol::encodeCommand(AdeptCommand::Home), what); !sent)
        return sent.error();
    auto reached = waitUntil(what, m_settings.homePose);
    return reached;
}

} // namespace sc::core::device
