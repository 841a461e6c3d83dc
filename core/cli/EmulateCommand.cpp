#include "core/cli/EmulateCommand.h"

#include "core/cli/ExitCode.h"
#include "core/device/Emulator.h"
#include "core/sim/SimulatedCell.h"
#include "core/sim/SimulatedRobotLink.h"
#include "core/sim/SimulatedSensorLink.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QJsonArray>
#include <QSocketNotifier>
#include <QTimer>

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <fcntl.h>
#include <mutex>
#include <unistd.h>

namespace sc::core::cli {

namespace {

// Self-pipe: the signal handler may only write(); the event loop reads the other end.
int g_signalPipe[2] = {-1, -1};

extern "C" void onTerminationSignal(int signal)
{
    const char byte = static_cast<char>(signal);
    if (g_signalPipe[1] >= 0)
        (void)!::write(g_signalPipe[1], &byte, 1);
}

constexpr qint64 kLogWindowMs = 1000;
constexpr int kLogLinesPerWindow = 10;

QString faultGrammar()
{
    return QStringLiteral(
        "Fault to inject; repeat the option or separate faults with ';'.\n"
        "  KIND:LINK[:PARAM=N,...]   KIND drop|garbage|corrupt|duplicate|stall|disconnect, LINK "
        "robot|sensor\n"
        "  PARAM at=N | after=N | every=N (which units: robot commands / sensor frames or polls, from 1),\n"
        "        count=N (consecutive units, default 1), bytes=N (drop: bytes lost from the end; garbage:\n"
        "        junk bytes, default 16), ms=N (stall: silence, required; disconnect: port returns after N "
        "ms)\n"
        "  e.g. drop:robot:after=20,count=5  garbage:sensor:every=100  stall:robot:at=30,ms=3000\n"
        "       disconnect:sensor:at=50,ms=2000");
}

} // namespace

void EmulateCommand::configure(QCommandLineParser &parser) const
{
    parser.addOption({QStringLiteral("robot-link"),
                      QStringLiteral("Also publish the robot pseudo-terminal as this symlink."),
                      QStringLiteral("PATH")});
    parser.addOption({QStringLiteral("sensor-link"),
                      QStringLiteral("Also publish the sensor pseudo-terminal as this symlink."),
                      QStringLiteral("PATH")});
    parser.addOption({QStringLiteral("mode"),
                      QStringLiteral("Sensor DAQ mode: polled (App. B4) or stream (framed)."),
                      QStringLiteral("polled|stream"), QStringLiteral("polled")});
    parser.addOption({QStringLiteral("rate"), QStringLiteral("Streaming frame rate in Hz (default 1000)."),
                      QStringLiteral("HZ"), QStringLiteral("1000")});
    parser.addOption({QStringLiteral("fault"), faultGrammar(), QStringLiteral("SPEC")});
    parser.addOption(
        {QStringLiteral("duration-s"),
         QStringLiteral("Stop after S seconds (default: until SIGINT/SIGTERM or 'quit' on stdin)."),
         QStringLiteral("S")});
    parser.addOption(
        {QStringLiteral("move-ms"),
         QStringLiteral(
             "Time the emulated robot takes per move; 'where' reports intermediate poses (default 0)."),
         QStringLiteral("MS"), QStringLiteral("0")});
    parser.addOption(
        {QStringLiteral("part"),
         QStringLiteral(
             "Assembly index whose parts the simulated cell loads first (default 0). Each time the "
             "host closes the gripper after opening it (the unload after a successful assembly), the "
             "next part is loaded, so `run --assemblies N` sees the parts of `learn --assemblies N` "
             "with the same --seed; an aborted assembly sends no gripper command and keeps its part "
             "(core/device/PROTOCOLS.md)."),
         QStringLiteral("N"), QStringLiteral("0")});
    parser.addOption({QStringLiteral("seed"),
                      QStringLiteral("Seed of the parts' initial errors, as for learn (default 1)."),
                      QStringLiteral("S"), QStringLiteral("1")});
}

int EmulateCommand::run(const QCommandLineParser &parser, const QStringList &positional, CliOutput &out)
{
    if (!positional.isEmpty()) {
        out.error(QStringLiteral("emulate: unexpected argument '%1'").arg(positional.first()));
        return kExitUsage;
    }
    device::EmulatorSettings settings;
    settings.robotLinkPath = parser.value(QStringLiteral("robot-link"));
    settings.sensorLinkPath = parser.value(QStringLiteral("sensor-link"));
    const auto mode = device::DaqProtocol::parseMode(parser.value(QStringLiteral("mode")));
    if (!mode) {
        out.error(QStringLiteral("emulate: --mode must be polled or stream, not '%1'")
                      .arg(parser.value(QStringLiteral("mode"))));
        return kExitUsage;
    }
    settings.mode = *mode;
    bool ok = false;
    settings.rateHz = parser.value(QStringLiteral("rate")).toDouble(&ok);
    if (!ok || !(settings.rateHz > 0.0) || settings.rateHz > device::EmulatorSettings::kMaxRateHz) {
        out.error(QStringLiteral("emulate: --rate must be a number in (0, %1] Hz, not '%2'")
                      .arg(device::EmulatorSettings::kMaxRateHz)
                      .arg(parser.value(QStringLiteral("rate"))));
        return kExitUsage;
    }
    settings.moveDurationMs = parser.value(QStringLiteral("move-ms")).toInt(&ok);
    if (!ok || settings.moveDurationMs < 0) {
        out.error(QStringLiteral("emulate: --move-ms must be a non-negative integer, not '%1'")
                      .arg(parser.value(QStringLiteral("move-ms"))));
        return kExitUsage;
    }
    const qulonglong part = parser.value(QStringLiteral("part")).toULongLong(&ok);
    if (!ok) {
        out.error(QStringLiteral("emulate: --part must be a non-negative integer, not '%1'")
                      .arg(parser.value(QStringLiteral("part"))));
        return kExitUsage;
    }
    const qulonglong seed = parser.value(QStringLiteral("seed")).toULongLong(&ok);
    if (!ok) {
        out.error(QStringLiteral("emulate: --seed must be a non-negative integer, not '%1'")
                      .arg(parser.value(QStringLiteral("seed"))));
        return kExitUsage;
    }
    double durationS = -1.0;
    if (parser.isSet(QStringLiteral("duration-s"))) {
        durationS = parser.value(QStringLiteral("duration-s")).toDouble(&ok);
        if (!ok || !(durationS > 0.0)) {
            out.error(QStringLiteral("emulate: --duration-s must be a positive number, not '%1'")
                          .arg(parser.value(QStringLiteral("duration-s"))));
            return kExitUsage;
        }
    }
    for (const QString &text : parser.values(QStringLiteral("fault"))) {
        auto faults = device::FaultSpec::parseList(text);
        if (!faults) {
            out.error(faults.error());
            return kExitUsage;
        }
        for (const auto &f : *faults)
            settings.faults.push_back(f);
    }
    if (auto valid = device::Emulator::validate(settings); !valid) {
        out.error(valid.error());
        return kExitUsage;
    }

    sim::SimulatedCellConfig config;
    config.errors.seed = seed;
    auto cell = sim::SimulatedCell::create(config);
    if (!cell) {
        out.error(cell.error());
        return kExitFailure;
    }
    std::shared_ptr<sim::SimulatedCell> shared = std::move(*cell);
    shared->loadPart(part);
    sim::SimulatedRobotLink robot(shared);
    sim::SimulatedSensorLink sensor(shared);

    device::Emulator emulator(robot, sensor, settings);
    // A fault on every frame at 20 kHz would be 20,000 lines a second: a few lines a second are
    // printed, the rest counted and summarised (the exit statistics count every fault).
    std::mutex logMutex;
    QElapsedTimer logWindow;
    logWindow.start();
    int linesInWindow = 0;
    std::uint64_t suppressed = 0;
    const auto flushSuppressed = [&] {
        if (suppressed > 0)
            std::fprintf(stderr, "emulate: … %llu more lines like these not shown\n",
                         static_cast<unsigned long long>(suppressed));
        suppressed = 0;
    };
    emulator.setLogger([&](const QString &line) {
        std::lock_guard lock(logMutex);
        if (logWindow.elapsed() >= kLogWindowMs) {
            flushSuppressed();
            logWindow.restart();
            linesInWindow = 0;
        }
        if (++linesInWindow > kLogLinesPerWindow) {
            ++suppressed;
            return;
        }
        std::fprintf(stderr, "emulate: %s\n", line.toLocal8Bit().constData());
        std::fflush(stderr);
    });
    // Each cycle the next part, as `learn` loads part i for assembly i; the operator re-seats
    // dislocated springs before it (Campaign does the same).
    emulator.setNextPartHook([&shared] {
        shared->loadPart(shared->partErrors().index + 1);
        if (shared->dislocated())
            shared->resetPcd();
    });
    if (auto started = emulator.start(); !started) {
        out.error(started.error());
        return kExitFailure;
    }

    QJsonArray faultTexts;
    for (const auto &f : settings.faults)
        faultTexts.append(f.text);
    const QString modeName = device::DaqProtocol::modeName(settings.mode);
    if (out.json()) {
        out.document(QJsonObject {{QStringLiteral("robot_port"), emulator.robotPort()},
                                  {QStringLiteral("sensor_port"), emulator.sensorPort()},
                                  {QStringLiteral("robot_pty"), emulator.robotPty()},
                                  {QStringLiteral("sensor_pty"), emulator.sensorPty()},
                                  {QStringLiteral("mode"), modeName},
                                  {QStringLiteral("rate_hz"), settings.rateHz},
                                  {QStringLiteral("move_ms"), settings.moveDurationMs},
                                  {QStringLiteral("first_part"), static_cast<qint64>(part)},
                                  {QStringLiteral("seed"), static_cast<qint64>(seed)},
                                  {QStringLiteral("faults"), faultTexts}});
    } else {
        out.text(QStringLiteral("robot port:  %1 (%2)").arg(emulator.robotPort(), emulator.robotPty()));
        out.text(QStringLiteral("sensor port: %1 (%2)").arg(emulator.sensorPort(), emulator.sensorPty()));
        out.text(QStringLiteral("sensor mode: %1%2")
                     .arg(modeName,
                          settings.mode == device::SensorMode::Streaming
                              ? QStringLiteral(" at %1 Hz").arg(settings.rateHz)
                              : QString()));
        out.text(QStringLiteral("serving; stop with Ctrl-C, or type 'quit', 'stats' or 'fault SPEC'"));
    }
    std::fflush(stdout);

    QEventLoop loop;
    if (::pipe2(g_signalPipe, O_CLOEXEC | O_NONBLOCK) != 0) {
        out.error(QStringLiteral("emulate: pipe failed"));
        return kExitFailure;
    }
    struct sigaction action
    {
    };
    action.sa_handler = onTerminationSignal;
    sigemptyset(&action.sa_mask);
    struct sigaction oldInt
    {
    }, oldTerm {};
    ::sigaction(SIGINT, &action, &oldInt);
    ::sigaction(SIGTERM, &action, &oldTerm);
    int signalSeen = 0;
    QSocketNotifier signalNotifier(g_signalPipe[0], QSocketNotifier::Read);
    QObject::connect(&signalNotifier, &QSocketNotifier::activated, &loop, [&] {
        char byte = 0;
        if (::read(g_signalPipe[0], &byte, 1) == 1)
            signalSeen = byte;
        loop.quit();
    });

    // Commands on stdin: "fault SPEC", "stats", "quit".
    QByteArray stdinBuffer;
    QSocketNotifier stdinNotifier(STDIN_FILENO, QSocketNotifier::Read);
    auto printStats = [&] {
        const auto s = emulator.stats();
        std::fprintf(
            stderr,
            "emulate: robot commands %llu (protocol errors %llu), sensor %s %llu, frames sent %llu, "
            "achieved %.1f Hz, faults fired %llu, disconnects %llu, reconnects %llu, unsent bytes %llu, "
            "schedule slips %llu, backend errors %llu\n",
            static_cast<unsigned long long>(s.robotCommands),
            static_cast<unsigned long long>(s.robotProtocolErrors),
            settings.mode == device::SensorMode::Streaming ? "frames" : "polls",
            static_cast<unsigned long long>(s.sensorUnits), static_cast<unsigned long long>(s.framesSent),
            s.achievedRateHz, static_cast<unsigned long long>(s.faultsFired),
            static_cast<unsigned long long>(s.disconnects), static_cast<unsigned long long>(s.reconnects),
            static_cast<unsigned long long>(s.unsentBytes), static_cast<unsigned long long>(s.scheduleSlips),
            static_cast<unsigned long long>(s.backendErrors));
        std::fflush(stderr);
    };
    QObject::connect(&stdinNotifier, &QSocketNotifier::activated, &loop, [&] {
        char chunk[512];
        const ssize_t n = ::read(STDIN_FILENO, chunk, sizeof(chunk));
        if (n <= 0) {
            // End of input (or an error): stop listening, keep serving.
            if (n == 0 || (errno != EAGAIN && errno != EINTR))
                stdinNotifier.setEnabled(false);
            return;
        }
        stdinBuffer.append(chunk, n);
        qsizetype eol;
        while ((eol = stdinBuffer.indexOf('\n')) >= 0) {
            const QString line = QString::fromLocal8Bit(stdinBuffer.left(eol)).trimmed();
            stdinBuffer.remove(0, eol + 1);
            if (line.isEmpty())
                continue;
            if (line == QLatin1String("quit")) {
                loop.quit();
            } else if (line == QLatin1String("stats")) {
                printStats();
            } else if (line.startsWith(QLatin1String("fault "))) {
                auto faults = device::FaultSpec::parseList(line.mid(6));
                if (!faults) {
                    out.error(faults.error());
                    continue;
                }
                for (const auto &f : *faults)
                    emulator.injectFault(f);
                std::fprintf(stderr, "emulate: fault queued: %s\n", line.mid(6).toLocal8Bit().constData());
                std::fflush(stderr);
            } else {
                out.error(
                    QStringLiteral("emulate: unknown command '%1' (fault SPEC, stats, quit)").arg(line));
            }
        }
    });
    if (durationS > 0.0)
        QTimer::singleShot(static_cast<int>(durationS * 1000.0), &loop, &QEventLoop::quit);

    loop.exec();

    ::sigaction(SIGINT, &oldInt, nullptr);
    ::sigaction(SIGTERM, &oldTerm, nullptr);
    signalNotifier.setEnabled(false);
    ::close(g_signalPipe[0]);
    ::close(g_signalPipe[1]);
    g_signalPipe[0] = g_signalPipe[1] = -1;
    emulator.stop();
    {
        std::lock_guard lock(logMutex);
        flushSuppressed();
    }
    if (signalSeen)
        std::fprintf(stderr, "emulate: stopped by signal %d\n", signalSeen);
    printStats();
    return kExitOk;
}

} // namespace sc::core::cli
