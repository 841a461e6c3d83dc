#include "core/device/Emulator.h"

#include "core/device/AdeptCommandParser.h"
#include "core/device/AdeptProtocol.h"
#include "core/device/DaqProtocol.h"
#include "core/device/PseudoTerminal.h"

#include <QDeadlineTimer>
#include <QDir>
#include <QFileInfo>
#include <QThread>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <ctime>
#include <deque>
#include <optional>
#include <poll.h>
#include <sys/eventfd.h>
#include <unistd.h>

namespace sc::core::device {

namespace {

using Clock = std::int64_t; // CLOCK_MONOTONIC nanoseconds
constexpr Clock kNever = -1;
/// The longest a serving thread waits in one poll() (for host bytes, room to write, the end of
/// a stall or of a pulled cable) before it looks at the stop flag again. stop() also wakes the
/// threads through their eventfd at once; this cap is what bounds the stop when a thread is
/// elsewhere (writing to a full pseudo-terminal) or a wake-up were lost.
constexpr Clock kStopPollNs = 20'000'000;

Clock nowNs()
{
    timespec ts {};
    ::clock_gettime(CLOCK_MONOTONIC, &ts);
    return static_cast<Clock>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

/// Waits for @p fds until the absolute time @p deadline (kNever: no deadline), but never longer
/// than kStopPollNs at a time, so that the caller's loop looks at its stop flag within that
/// bound; a return at the cap reads as a timeout (0), and the caller's loop simply goes round
/// again. ppoll takes a relative timespec with nanosecond resolution, which is what keeps a
/// 1 kHz stream on time.
int pollUntil(std::vector<pollfd> &fds, Clock deadline)
{
    const Clock now = nowNs();
    const Clock capped = deadline == kNever ? now + kStopPollNs : std::min(deadline, now + kStopPollNs);
    const Clock wait = std::max<Clock>(0, capped - now);
    const timespec ts {static_cast<time_t>(wait / 1'000'000'000), static_cast<long>(wait % 1'000'000'000)};
    return ::ppoll(fds.data(), fds.size(), &ts, nullptr);
}

/// Junk for garbage faults: bytes 0x80…0xFE except the sync byte 0xA5, so a robot parser fails
/// at the first byte and a DAQ decoder never sees a false frame start (exact counts in tests;
/// false syncs are covered by the decoder's unit tests).
QByteArray junk(int size, std::uint32_t &state)
{
    QByteArray out;
    out.reserve(size);
    while (out.size() < size) {
        state = state * 1664525u + 1013904223u;
        const auto b = static_cast<std::uint8_t>(0x80 + ((state >> 24) % 0x7F));
        if (b != DaqProtocol::kSync0)
            out += static_cast<char>(b);
    }
    return out;
}

cell::Pose lerp(const cell::Pose &a, const cell::Pose &b, double t)
{
    return {a.x + t * (b.x - a.x), a.y + t * (b.y - a.y), a.z + t * (b.z - a.z),
            a.theta + t * (b.theta - a.theta)};
}

} // namespace

/// One served pseudo-terminal and its fault state; touched by its thread, plus the mutexed parts.
struct Emulator::Channel
{
    FaultSpec::Link link = FaultSpec::Link::Robot;
    QString symlink;
    PseudoTerminal pty;
    int wakeFd = -1;
    /// The serving thread; a QThread so that stop() can wait for it with a bound.
    std::unique_ptr<QThread> thread;
    const std::atomic<bool> *stop = nullptr; ///< the emulator's stop flag, for writeAll()
    /// Set by the serving thread as its last act; stop() reads it after wait() (see there).
    std::atomic<bool> ended {false};

    mutable std::mutex mutex; // faults and paths
    std::vector<FaultSpec> faults;
    QString path;
    QString slave;

    bool connected = false;
    Clock reconnectAt = kNever;
    Clock stalledUntil = 0;
    std::uint64_t unit = 0; ///< last unit served
    std::uint64_t stallDone = 0; ///< unit whose stall has been served
    std::uint32_t junkState = 0x5eed;

    ~Channel()
    {
        if (wakeFd >= 0)
            ::close(wakeFd);
    }

    Expected<void> openPty()
    {
        auto opened = pty.open(symlink);
        if (!opened)
            return opened;
        std::lock_guard lock(mutex);
        path = pty.path();
        slave = pty.slaveName();
        connected = true;
        return {};
    }

    /// Faults hitting unit @p u; faults given without a trigger are bound to @p u here.
    std::vector<FaultSpec> hits(std::uint64_t u)
    {
        std::lock_guard lock(mutex);
        std::vector<FaultSpec> out;
        for (auto &f : faults) {
            if (f.trigger == FaultSpec::Trigger::Next) {
                f.trigger = FaultSpec::Trigger::At;
                f.unit = u;
            }
            if (f.hits(u))
                out.push_back(f);
        }
        return out;
    }

    void wake() const
    {
        const std::uint64_t one = 1;
        if (wakeFd >= 0)
            (void)!::write(wakeFd, &one, sizeof(one));
    }

    /// Writes @p data, waiting at most @p boundMs for room, and not at all once the emulator
    /// stops (pollUntil() returns within kStopPollNs to look); returns the bytes not written.
    qsizetype writeAll(const QByteArray &data, int boundMs)
    {
        qsizetype done = 0;
        const Clock deadline = nowNs() + static_cast<Clock>(boundMs) * 1'000'000;
        while (done < data.size() && connected && !(stop && *stop)) {
            const ssize_t n
                = ::write(pty.masterFd(), data.constData() + done, static_cast<size_t>(data.size() - done));
            if (n > 0) {
                done += n;
                continue;
            }
            if (n < 0 && errno != EAGAIN && errno != EINTR)
                break;
            if (nowNs() >= deadline)
                break;
            std::vector<pollfd> fds {{pty.masterFd(), POLLOUT, 0}};
            pollUntil(fds, deadline);
        }
        return data.size() - done;
    }
};

Emulator::Emulator(cell::RobotLink &robot, cell::SensorLink &sensor, EmulatorSettings settings)
    : m_robot(robot)
    , m_sensor(sensor)
    , m_settings(std::move(settings))
{ }

Emulator::~Emulator()
{
    stop();
}

Expected<void> Emulator::validate(const EmulatorSettings &settings)
{
    if (!(settings.rateHz > 0.0) || settings.rateHz > EmulatorSettings::kMaxRateHz)
        return calibration::makeError(QStringLiteral("rate %1 Hz is outside (0, %2] Hz")
                                          .arg(settings.rateHz)
                                          .arg(EmulatorSettings::kMaxRateHz),
                                      {}, 0, QStringLiteral("rate"));
    if (settings.moveDurationMs < 0)
        return calibration::makeError(QStringLiteral("move duration must not be negative"), {}, 0,
                                      QStringLiteral("move-ms"));
    // "X" and "./X" are one file: compared as absolute, clean paths.
    const auto absolute = [](const QString &p) { return QDir::cleanPath(QFileInfo(p).absoluteFilePath()); };
    if (!settings.robotLinkPath.isEmpty() && !settings.sensorLinkPath.isEmpty()
        && absolute(settings.robotLinkPath) == absolute(settings.sensorLinkPath))
        return calibration::makeError(QStringLiteral("robot and sensor links need different paths"),
                                      settings.robotLinkPath, 0, QStringLiteral("sensor-link"));
    for (const QString &p : {settings.robotLinkPath, settings.sensorLinkPath}) {
        if (p.isEmpty())
            continue;
        const QFileInfo info(p);
        if (!info.absoluteDir().exists())
            return calibration::makeError(
                QStringLiteral("folder '%1' does not exist").arg(info.absolutePath()), p);
    }
    return {};
}

void Emulator::log(const QString &line)
{
    if (m_logger)
        m_logger(line);
}

Expected<void> Emulator::start()
{
    if (m_running)
        return {};
    if (auto ok = validate(m_settings); !ok)
        return ok;
    {
        std::lock_guard lock(m_backendMutex);
        if (!m_robot.isOpen())
            if (auto ok = m_robot.open(); !ok)
                return ok;
        if (!m_sensor.isOpen())
            if (auto ok = m_sensor.open(); !ok)
                return ok;
    }
    m_robotChannel = std::make_unique<Channel>();
    m_robotChannel->link = FaultSpec::Link::Robot;
    m_robotChannel->symlink = m_settings.robotLinkPath;
    m_sensorChannel = std::make_unique<Channel>();
    m_sensorChannel->link = FaultSpec::Link::Sensor;
    m_sensorChannel->symlink = m_settings.sensorLinkPath;
    m_sensorChannel->junkState = 0xda7a;
    for (const auto &f : m_settings.faults)
        (f.link == FaultSpec::Link::Robot ? m_robotChannel : m_sensorChannel)->faults.push_back(f);
    for (Channel *ch : {m_robotChannel.get(), m_sensorChannel.get()}) {
        ch->stop = &m_stop;
        ch->wakeFd = ::eventfd(0, EFD_NONBLOCK | EFD_CLOEXEC);
        if (ch->wakeFd < 0)
            return calibration::makeError(QStringLiteral("emulator: eventfd failed: %1")
                                              .arg(QString::fromLocal8Bit(std::strerror(errno))));
        if (auto ok = ch->openPty(); !ok) {
            m_robotChannel->pty.close();
            m_sensorChannel->pty.close();
            return ok;
        }
    }
    m_stop = false;
    m_stats = {};
    m_running = true;
    m_robotChannel->thread.reset(QThread::create([this] {
        runRobot();
        m_robotChannel->ended.store(true, std::memory_order_release);
    }));
    m_robotChannel->thread->setObjectName(QStringLiteral("Emulator robot"));
    m_sensorChannel->thread.reset(QThread::create([this] {
        runSensor();
        m_sensorChannel->ended.store(true, std::memory_order_release);
    }));
    m_sensorChannel->thread->setObjectName(QStringLiteral("Emulator sensor"));
    m_robotChannel->thread->start();
    m_sensorChannel->thread->start();
    return {};
}

void Emulator::stop()
{
    if (!m_running)
        return;
    m_stop = true;
    // Both woken first, so that they stop together and the waits below overlap.
    for (Channel *ch : {m_robotChannel.get(), m_sensorChannel.get()})
        ch->wake();
    for (Channel *ch : {m_robotChannel.get(), m_sensorChannel.get()}) {
        // The loops look at the stop flag within kStopPollNs wherever they wait, and serve at
        // most the unit in hand (one backend call, one write bounded the same way), so a
        // thread ends within kStopWaitMs unless a backend or the logger blocks, which they must
        // not. Should one do so all the same, the thread is waited for rather than abandoned:
        // it uses this emulator and the caller's links, which must not be freed under it (and
        // a QThread is never terminated). The warning says why the stop hangs.
        if (!ch->thread->wait(QDeadlineTimer(kStopWaitMs))) {
            // Not through the logger: it may be what blocks, and it is the serving threads'.
            qWarning("emulator: the %s thread did not stop within %d ms (a blocked backend or logger); "
                     "waiting for it",
                     ch->link == FaultSpec::Link::Robot ? "robot" : "sensor", kStopWaitMs);
            ch->thread->wait();
        }
        // wait() orders the loop's end before the teardown below, but through QThread's own
        // mutex, which ThreadSanitizer cannot see in a Qt not built for it; the flag the loop
        // set last says the same in C++ terms, so that a TSan run checks this teardown.
        [[maybe_unused]] const bool ended = ch->ended.load(std::memory_order_acquire);
        Q_ASSERT(ended);
        ch->thread.reset();
        ch->pty.close();
    }
    m_running = false;
}

QString Emulator::robotPort() const
{
    if (!m_robotChannel)
        return {};
    std::lock_guard lock(m_robotChannel->mutex);
    return m_robotChannel->path;
}

QString Emulator::sensorPort() const
{
    if (!m_sensorChannel)
        return {};
    std::lock_guard lock(m_sensorChannel->mutex);
    return m_sensorChannel->path;
}

QString Emulator::robotPty() const
{
    if (!m_robotChannel)
        return {};
    std::lock_guard lock(m_robotChannel->mutex);
    return m_robotChannel->slave;
}

QString Emulator::sensorPty() const
{
    if (!m_sensorChannel)
        return {};
    std::lock_guard lock(m_sensorChannel->mutex);
    return m_sensorChannel->slave;
}

void Emulator::injectFault(const FaultSpec &spec)
{
    Channel *ch = spec.link == FaultSpec::Link::Robot ? m_robotChannel.get() : m_sensorChannel.get();
    if (!ch)
        return;
    {
        std::lock_guard lock(ch->mutex);
        ch->faults.push_back(spec);
    }
    ch->wake();
}

EmulatorStats Emulator::stats() const
{
    std::lock_guard lock(m_statsMutex);
    return m_stats;
}

namespace {

/// Closes @p pty as if the cable were pulled; schedules its return after @p ms (−1: never).
template<typename Ch> void pullCable(Ch &ch, int ms)
{
    ch.pty.close();
    ch.connected = false;
    ch.reconnectAt = ms > 0 ? nowNs() + static_cast<Clock>(ms) * 1'000'000 : kNever;
}

} // namespace

void Emulator::runRobot()
{
    Channel &ch = *m_robotChannel;
    AdeptCommandParser parser;
    struct Pending
    {
        AdeptRequest request;
        std::uint64_t unit;
    };
    std::deque<Pending> pending;
    cell::Pose motionFrom, motionTo;
    Clock motionStart = 0;
    const Clock motionNs = static_cast<Clock>(m_settings.moveDurationMs) * 1'000'000;
    bool released = false; // the gripper was opened: closing it again takes the next shaft
    auto bump = [this](auto member) {
        std::lock_guard lock(m_statsMutex);
        ++(m_stats.*member);
    };

    auto currentPose = [&]() -> std::optional<cell::Pose> {
        std::lock_guard lock(m_backendMutex);
        auto pose = m_robot.where();
        if (!pose)
            return std::nullopt;
        const Clock since = nowNs() - motionStart;
        if (motionNs > 0 && since < motionNs)
            return lerp(motionFrom, motionTo, static_cast<double>(since) / static_cast<double>(motionNs));
        return *pose;
    };
    auto execute = [&](const AdeptRequest &r) {
        std::lock_guard lock(m_backendMutex);
        auto before = m_robot.where();
        Expected<void> ok;
        std::optional<cell::Pose> after;
        switch (r.command) {
        case AdeptCommand::Move: {
            auto reached = m_robot.moveTo(AdeptProtocol::fromController(r.fields));
            if (reached)
                after = *reached;
            else
                ok = reached.error();
            break;
        }
        case AdeptCommand::Home: {
            auto reached = m_robot.home();
            if (reached)
                after = *reached;
            else
                ok = reached.error();
            break;
        }
        case AdeptCommand::CloseGripper:
        case AdeptCommand::OpenGripper:
            ok = m_robot.setGripperClosed(r.command == AdeptCommand::CloseGripper);
            if (ok && r.command == AdeptCommand::OpenGripper) {
                released = true;
            } else if (ok && released) {
                released = false;
                if (m_nextPart)
                    m_nextPart();
            }
            break;
        case AdeptCommand::Where:
            break;
        }
        if (!ok) {
            {
                std::lock_guard statsLock(m_statsMutex);
                ++m_stats.backendErrors;
            }
            log(QStringLiteral("robot: %1 refused by the cell: %2")
                    .arg(AdeptProtocol::commandName(r.command), ok.error().toString()));
        }
        if (after && before) {
            motionFrom = *before;
            motionTo = *after;
            motionStart = nowNs();
        }
    };

    // Serves the first pending command; false when it must wait (stall) or the port went away.
    auto serve = [&]() -> bool {
        const Pending p = pending.front();
        const auto faults = ch.hits(p.unit);
        auto find = [&](FaultSpec::Kind k) -> const FaultSpec * {
            for (const auto &f : faults)
                if (f.kind == k)
                    return &f;
            return nullptr;
        };
        auto fired = [&](const FaultSpec &f) {
            bump(&EmulatorStats::faultsFired);
            log(QStringLiteral("robot: fault %1 at command %2 (%3)")
                    .arg(f.text)
                    .arg(p.unit)
                    .arg(AdeptProtocol::commandName(p.request.command)));
        };
        if (const auto *stall = find(FaultSpec::Kind::Stall); stall && ch.stallDone != p.unit) {
            ch.stallDone = p.unit;
            ch.stalledUntil = nowNs() + static_cast<Clock>(stall->ms) * 1'000'000;
            fired(*stall);
            return false;
        }
        if (const auto *cut = find(FaultSpec::Kind::Disconnect)) {
            fired(*cut);
            pending.clear();
            parser.reset();
            pullCable(ch, cut->ms);
            bump(&EmulatorStats::disconnects);
            return false;
        }
        pending.pop_front();
        bump(&EmulatorStats::robotCommands);
        const auto *drop = find(FaultSpec::Kind::Drop);
        const auto *garbage = find(FaultSpec::Kind::Garbage);
        const auto *corrupt = find(FaultSpec::Kind::Corrupt);
        for (const auto *f : {drop, garbage, corrupt})
            if (f)
                fired(*f);
        if (p.request.command == AdeptCommand::Where) {
            if (drop && drop->bytes < 0)
                return true;
            QByteArray answer;
            if (auto pose = currentPose())
                answer = AdeptProtocol::encodeWhereAnswer(*pose);
            if (corrupt) {
                const auto digit
                    = std::find_if(answer.begin(), answer.end(), [](char c) { return c >= '0' && c <= '9'; });
                if (digit != answer.end())
                    *digit = 'G';
            }
            if (garbage)
                answer = junk(garbage->bytes < 0 ? 16 : garbage->bytes, ch.junkState) + "\r\n";
            if (drop)
                answer.chop(std::min<qsizetype>(drop->bytes, answer.size()));
            if (const qsizetype lost = ch.writeAll(answer, 200)) {
                std::lock_guard lock(m_statsMutex);
                m_stats.unsentBytes += static_cast<std::uint64_t>(lost);
            }
            return true;
        }
        // A dropped or corrupted command never reaches the controller program intact.
        if (!drop && !corrupt)
            execute(p.request);
        if (garbage)
            ch.writeAll(junk(garbage->bytes < 0 ? 16 : garbage->bytes, ch.junkState) + "\r\n", 200);
        return true;
    };

    char buffer[4096];
    while (!m_stop) {
        Clock now = nowNs();
        if (!ch.connected && ch.reconnectAt != kNever && now >= ch.reconnectAt) {
            if (auto ok = ch.openPty(); ok) {
                ch.reconnectAt = kNever;
                bump(&EmulatorStats::reconnects);
                log(QStringLiteral("robot: port back at %1").arg(ch.pty.path()));
            } else {
                log(QStringLiteral("robot: cannot re-create the port: %1").arg(ok.error().toString()));
                ch.reconnectAt = now + 1'000'000'000;
            }
        }
        while (!pending.empty() && ch.connected && nowNs() >= ch.stalledUntil && !m_stop) {
            if (!serve())
                break;
        }
        now = nowNs();
        const bool stalled = now < ch.stalledUntil;
        Clock deadline = kNever;
        if (!ch.connected)
            deadline = ch.reconnectAt;
        else if (stalled)
            deadline = ch.stalledUntil;
        std::vector<pollfd> fds {{ch.wakeFd, POLLIN, 0}};
        if (ch.connected && !stalled)
            fds.push_back({ch.pty.masterFd(), POLLIN, 0});
        if (pollUntil(fds, deadline) < 0 && errno != EINTR)
            break;
        if (fds[0].revents & POLLIN) {
            std::uint64_t count = 0;
            (void)!::read(ch.wakeFd, &count, sizeof(count));
        }
        if (fds.size() > 1 && (fds[1].revents & POLLIN)) {
            const ssize_t n = ::read(ch.pty.masterFd(), buffer, sizeof(buffer));
            if (n > 0) {
                for (auto &event : parser.feed(QByteArrayView(buffer, n))) {
                    if (event.request) {
                        pending.push_back({*event.request, ++ch.unit});
                    } else if (event.error) {
                        bump(&EmulatorStats::robotProtocolErrors);
                        log(QStringLiteral("robot: %1").arg(event.error->toString()));
                    }
                }
            }
        }
    }
}

void Emulator::runSensor()
{
    Channel &ch = *m_sensorChannel;
    const bool streaming = m_settings.mode == SensorMode::Streaming;
    const Clock period = static_cast<Clock>(1e9 / m_settings.rateHz);
    constexpr int kMaxBurst = 50; // frames sent at once to catch up before re-basing the schedule
    Clock next = nowNs() + period;
    Clock firstFrame = kNever;
    std::uint64_t pendingPolls = 0;

    auto sample = [&]() -> std::optional<DaqProtocol::Counts> {
        std::lock_guard lock(m_backendMutex);
        auto s = m_sensor.read();
        if (!s) {
            std::lock_guard statsLock(m_statsMutex);
            ++m_stats.backendErrors;
            return std::nullopt;
        }
        return s->counts;
    };

    // Produces unit ch.unit + 1 (a frame, or a poll answer); false when it must wait or the
    // port went away.
    auto produce = [&]() -> bool {
        const std::uint64_t u = ch.unit + 1;
        const auto faults = ch.hits(u);
        auto find = [&](FaultSpec::Kind k) -> const FaultSpec * {
            for (const auto &f : faults)
                if (f.kind == k)
                    return &f;
            return nullptr;
        };
        auto fired = [&](const FaultSpec &f) {
            {
                std::lock_guard lock(m_statsMutex);
                ++m_stats.faultsFired;
            }
            log(QStringLiteral("sensor: fault %1 at %2 %3")
                    .arg(f.text, streaming ? QStringLiteral("frame") : QStringLiteral("poll"))
                    .arg(u));
        };
        if (const auto *stall = find(FaultSpec::Kind::Stall); stall && ch.stallDone != u) {
            ch.stallDone = u;
            ch.stalledUntil = nowNs() + static_cast<Clock>(stall->ms) * 1'000'000;
            next = ch.stalledUntil; // a stalled card is silent, it does not buffer
            fired(*stall);
            return false;
        }
        if (const auto *cut = find(FaultSpec::Kind::Disconnect)) {
            fired(*cut);
            ch.unit = u; // the unit is spent: it must not unplug the port again when it returns
            pendingPolls = 0;
            pullCable(ch, cut->ms);
            std::lock_guard lock(m_statsMutex);
            ++m_stats.disconnects;
            return false;
        }
        const auto counts = sample();
        if (!counts)
            return true;
        ch.unit = u;
        QByteArray bytes = streaming ? DaqProtocol::encodeFrame(static_cast<std::uint16_t>(u), *counts)
                                     : DaqProtocol::encodePollAnswer(*counts);
        const auto *drop = find(FaultSpec::Kind::Drop);
        const auto *garbage = find(FaultSpec::Kind::Garbage);
        const auto *corrupt = find(FaultSpec::Kind::Corrupt);
        const auto *duplicate = find(FaultSpec::Kind::Duplicate);
        for (const auto *f : {drop, garbage, corrupt, duplicate})
            if (f)
                fired(*f);
        if (corrupt)
            bytes[5] = static_cast<char>(bytes[5] ^ 0x01);
        if (drop)
            bytes.chop(drop->bytes < 0 ? bytes.size() : std::min<qsizetype>(drop->bytes, bytes.size()));
        if (duplicate)
            bytes += bytes;
        if (garbage)
            bytes.prepend(junk(garbage->bytes < 0 ? 16 : garbage->bytes, ch.junkState));
        // Streaming never blocks on a reader that is not there: the card would not wait either.
        const qsizetype lost = bytes.isEmpty() ? 0 : ch.writeAll(bytes, streaming ? 0 : 200);
        const Clock t = nowNs();
        std::lock_guard lock(m_statsMutex);
        ++m_stats.sensorUnits;
        m_stats.unsentBytes += static_cast<std::uint64_t>(lost);
        if (streaming && lost == 0 && !bytes.isEmpty()) {
            ++m_stats.framesSent;
            if (firstFrame == kNever)
                firstFrame = t;
            m_stats.streamSeconds = static_cast<double>(t - firstFrame) * 1e-9;
            if (m_stats.streamSeconds > 0.0)
                m_stats.achievedRateHz = static_cast<double>(m_stats.framesSent - 1) / m_stats.streamSeconds;
        }
        return true;
    };

    char buffer[4096];
    while (!m_stop) {
        Clock now = nowNs();
        if (!ch.connected && ch.reconnectAt != kNever && now >= ch.reconnectAt) {
            if (auto ok = ch.openPty(); ok) {
                ch.reconnectAt = kNever;
                next = nowNs() + period;
                {
                    std::lock_guard lock(m_statsMutex);
                    ++m_stats.reconnects;
                }
                log(QStringLiteral("sensor: port back at %1").arg(ch.pty.path()));
            } else {
                log(QStringLiteral("sensor: cannot re-create the port: %1").arg(ok.error().toString()));
                ch.reconnectAt = now + 1'000'000'000;
            }
        }
        if (ch.connected && now >= ch.stalledUntil) {
            if (streaming) {
                int burst = 0;
                while (ch.connected && nowNs() >= next && burst < kMaxBurst && !m_stop) {
                    if (!produce())
                        break;
                    next += period;
                    ++burst;
                }
                if (ch.connected && nowNs() >= ch.stalledUntil && nowNs() >= next + period) {
                    std::lock_guard lock(m_statsMutex);
                    ++m_stats.scheduleSlips;
                    next = nowNs() + period;
                }
            } else {
                while (pendingPolls > 0 && ch.connected && nowNs() >= ch.stalledUntil && !m_stop) {
                    if (!produce())
                        break;
                    --pendingPolls;
                }
            }
        }
        now = nowNs();
        const bool stalled = now < ch.stalledUntil;
        Clock deadline = kNever;
        if (!ch.connected)
            deadline = ch.reconnectAt;
        else if (stalled)
            deadline = ch.stalledUntil;
        else if (streaming)
            deadline = next;
        std::vector<pollfd> fds {{ch.wakeFd, POLLIN, 0}};
        if (ch.connected && !stalled)
            fds.push_back({ch.pty.masterFd(), POLLIN, 0});
        if (pollUntil(fds, deadline) < 0 && errno != EINTR)
            break;
        if (fds[0].revents & POLLIN) {
            std::uint64_t count = 0;
            (void)!::read(ch.wakeFd, &count, sizeof(count));
        }
        if (fds.size() > 1 && (fds[1].revents & POLLIN)) {
            const ssize_t n = ::read(ch.pty.masterFd(), buffer, sizeof(buffer));
            // Polled: every byte starts one sample (App. B4). Streaming: host bytes are ignored.
            if (n > 0 && !streaming)
                pendingPolls += static_cast<std::uint64_t>(n);
        }
    }
}

} // namespace sc::core::device
