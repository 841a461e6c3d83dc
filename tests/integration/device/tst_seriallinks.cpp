#include "core/device/Emulator.h"
#include "core/device/SerialRobotLink.h"
#include "core/device/SerialSensorLink.h"
#include "core/sim/SimulatedCell.h"
#include "core/sim/SimulatedRobotLink.h"
#include "core/sim/SimulatedSensorLink.h"

#include <QDeadlineTimer>
#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QRegularExpression>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>
#include <QThread>
#include <QtMath>

#include <atomic>
#include <fcntl.h>
#include <functional>
#include <thread>
#include <unistd.h>

using namespace sc::core;

namespace {

/// The simulated cell behind an emulator on two real pseudo-terminals, with unique symlink
/// names (QSerialPort's lock file is named after the basename, and tests run in parallel).
struct Bench
{
    explicit Bench(device::EmulatorSettings settings = {},
                   std::function<void(sim::SimulatedCell &)> nextPart = {})
    {
        auto created = sim::SimulatedCell::create(sim::SimulatedCellConfig {});
        QVERIFY(created);
        cell = std::move(*created);
        cell->loadPart(0);
        robot = std::make_unique<sim::SimulatedRobotLink>(cell);
        sensor = std::make_unique<sim::SimulatedSensorLink>(cell);
        const QString tag = QStringLiteral("%1-%2").arg(::getpid()).arg(++s_count);
        settings.robotLinkPath = dir.filePath(QStringLiteral("robot-") + tag);
        settings.sensorLinkPath = dir.filePath(QStringLiteral("sensor-") + tag);
        emulator = std::make_unique<device::Emulator>(*robot, *sensor, settings);
        if (nextPart)
            emulator->setNextPartHook([this, nextPart] { nextPart(*cell); });
        auto started = emulator->start();
        QVERIFY2(started, started ? "" : qPrintable(started.error().toString()));
    }

    /// What @p f finds in the cell, read under the emulator's lock of the links: its threads
    /// change the cell while it serves (the answer to a command is ordered after the change only
    /// through the pseudo-terminal, not in this process' memory).
    template<typename F> auto atCell(F f)
    {
        return emulator->withBackends([&] { return f(*cell); });
    }

    device::SerialRobotSettings robotSettings() const
    {
        device::SerialRobotSettings s;
        s.serial.portName = emulator->robotPort();
        return s;
    }
    device::SerialSensorSettings sensorSettings(device::SensorMode mode) const
    {
        device::SerialSensorSettings s;
        s.serial.portName = emulator->sensorPort();
        s.serial.baudRate = 921600;
        s.mode = mode;
        return s;
    }

    QTemporaryDir dir;
    std::shared_ptr<sim::SimulatedCell> cell;
    std::unique_ptr<sim::SimulatedRobotLink> robot;
    std::unique_ptr<sim::SimulatedSensorLink> sensor;
    std::unique_ptr<device::Emulator> emulator;
    static inline int s_count = 0;
};

bool near(const cell::Pose &a, const cell::Pose &b, double tolM = 0.0762e-3)
{
    return std::hypot(a.x - b.x, a.y - b.y, a.z - b.z) <= tolM && std::abs(a.theta - b.theta) < 1e-3;
}

} // namespace

/// @brief The serial links against the emulator over real pseudo-terminals, backed by the
/// simulated cell: where, move, gripper, home; polled and streamed samples; the worker thread;
/// the `emulate` command as a user runs it.
class TestSerialLinks : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void robotWhereMoveGripperHome()
    {
        Bench bench;
        device::SerialRobotLink link(bench.robotSettings());
        QVERIFY(link.description().contains(bench.emulator->robotPort()));
        auto opened = link.open();
        QVERIFY2(opened, opened ? "" : qPrintable(opened.error().toString()));
        // The cycle-time clock is the link's wall clock since open (robotClockIsWallTime): it
        // starts at zero and never runs back.
        const double openedAt = link.elapsedSeconds();
        QVERIFY(openedAt >= 0.0);

        const cell::Pose home = bench.atCell([](const sim::SimulatedCell &c) { return c.reportedPose(); });
        auto where = link.where();
        QVERIFY2(where, where ? "" : qPrintable(where.error().toString()));
        QVERIFY(near(*where, home));
        QVERIFY(link.elapsedSeconds() >= openedAt);

        const cell::Pose target {0.401, 0.190, 0.090, qDegreesToRadians(5.0)};
        auto reached = link.moveTo(target);
        QVERIFY2(reached, reached ? "" : qPrintable(reached.error().toString()));
        QVERIFY(near(*reached, target));
        QVERIFY(near(bench.atCell([](const sim::SimulatedCell &c) { return c.reportedPose(); }), target));
        const double afterMove = link.elapsedSeconds();

        QVERIFY(link.setGripperClosed(false));
        QVERIFY(!bench.atCell([](const sim::SimulatedCell &c) { return c.gripperClosed(); }));
        QVERIFY(link.setGripperClosed(true));
        QVERIFY(bench.atCell([](const sim::SimulatedCell &c) { return c.gripperClosed(); }));

        auto homed = link.home();
        QVERIFY2(homed, homed ? "" : qPrintable(homed.error().toString()));
        QVERIFY(near(*homed, bench.cell->config().robot.homePose, 1e-4));
        const double afterHome = link.elapsedSeconds();
        QVERIFY(afterHome >= afterMove);
        QVERIFY(link.where());
        QVERIFY(link.elapsedSeconds() >= afterHome);
        QCOMPARE(link.lastFailure(), device::LinkFailure::None);
        link.close();
        QVERIFY(!link.isOpen());
        QCOMPARE(link.where().error().message.contains("not open"), true);
    }

    void robotClockIsWallTime()
    {
        // The cycle time over serial is the assembly's wall time: sensor reads and the host's
        // own work count, not only the robot's commands. No command is sent while it waits.
        Bench bench;
        device::SerialRobotLink link(bench.robotSettings());
        QVERIFY(link.open());
        const double before = link.elapsedSeconds();
        QTRY_VERIFY_WITH_TIMEOUT(link.elapsedSeconds() > before + 0.05, 10000);
        QCOMPARE(link.polls(), 0u);
    }

    void movePollsUntilReached()
    {
        device::EmulatorSettings settings;
        settings.moveDurationMs = 250; // `where` reports intermediate poses meanwhile
        Bench bench(settings);
        auto s = bench.robotSettings();
        s.homePose = bench.cell->config().robot.homePose;
        device::SerialRobotLink link(s);
        QVERIFY(link.open());
        const cell::Pose target {0.400, 0.180, 0.080, 0.0};
        const quint64 before = link.polls();
        auto reached = link.moveTo(target);
        QVERIFY2(reached, reached ? "" : qPrintable(reached.error().toString()));
        QVERIFY(near(*reached, target));
        QVERIFY2(link.polls() - before > 2, "a move with motion time needs several `where` polls");
        auto homed = link.home();
        QVERIFY2(homed, homed ? "" : qPrintable(homed.error().toString()));
        QVERIFY(near(*homed, *s.homePose));
    }

    void guardedMoveOverSerial()
    {
        Bench bench;
        device::SerialRobotLink link(bench.robotSettings());
        QVERIFY(link.open());
        auto start = link.where();
        QVERIFY(start);
        cell::Pose target = *start;
        target.z -= 0.002;
        int calls = 0;
        auto result = link.guardedMoveTo(target, 0.0004, qDegreesToRadians(1.0),
                                         [&](const cell::Pose &) { return ++calls == 3; });
        QVERIFY2(result, result ? "" : qPrintable(result.error().toString()));
        QVERIFY(result->stopped);
        QCOMPARE(result->steps, 3);
        QVERIFY(std::abs(result->reached.z - (start->z - 0.0012)) < 0.0762e-3);
    }

    void sensorPolled()
    {
        Bench bench;
        device::SerialSensorLink link(bench.sensorSettings(device::SensorMode::Polled));
        QVERIFY(link.open());
        for (quint32 i = 1; i <= 50; ++i) {
            auto sample = link.read();
            QVERIFY2(sample, sample ? "" : qPrintable(sample.error().toString()));
            QCOMPARE(sample->sequence, i);
            QVERIFY(sample->hostTimeNs > 0);
        }
        const auto st = link.stats();
        QCOMPARE(st.samples, 50u);
        QCOMPARE(st.lost + st.corrupt + st.duplicated, 0u);
        // The emulator counts after writing; the link may be faster.
        QTRY_COMPARE_WITH_TIMEOUT(bench.emulator->stats().sensorUnits, 50u, 30000);
    }

    void stopLeavesUnservedWhatAHostThatStoppedReadingAsked()
    {
        // A host asks for 4096 polled samples at once and reads no answer: the pseudo-terminal
        // holds under 2,000 answers, and each one after that waits up to 200 ms for room. stop()
        // must end that rather than serve the rest (minutes); shown by the count of polls
        // served, not by a clock.
        device::EmulatorSettings settings;
        settings.mode = device::SensorMode::Polled;
        Bench bench(settings);
        const int fd = ::open(QFile::encodeName(bench.emulator->sensorPty()).constData(),
                              O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
        QVERIFY(fd >= 0);
        constexpr qsizetype kPolls = 4096;
        const QByteArray polls(kPolls, 'p');
        qsizetype written = 0;
        const auto writeSome = [&] {
            const ssize_t n = ::write(fd, polls.constData() + written, static_cast<size_t>(kPolls - written));
            if (n > 0)
                written += n;
            return written;
        };
        QTRY_COMPARE_WITH_TIMEOUT(writeSome(), kPolls, 10000);
        // The answers no longer fit: the emulator is waiting for room.
        QTRY_VERIFY_WITH_TIMEOUT(bench.emulator->stats().unsentBytes > 0, 30000);
        bench.emulator->stop();
        const auto stats = bench.emulator->stats();
        QVERIFY2(stats.sensorUnits < std::uint64_t(kPolls), qPrintable(QString::number(stats.sensorUnits)));
        ::close(fd);
    }

    void sensorPolledCountsAreTheCells()
    {
        // Without noise, the counts the link reads are the counts the simulated chain makes.
        auto created = sim::SimulatedCell::create([] {
            sim::SimulatedCellConfig c;
            c.sensorNoise = false;
            return c;
        }());
        QVERIFY(created);
        std::shared_ptr<sim::SimulatedCell> cellPtr = std::move(*created);
        cellPtr->loadPart(0);
        const auto expected = cellPtr->sample().counts;
        sim::SimulatedRobotLink robot(cellPtr);
        sim::SimulatedSensorLink sensor(cellPtr);
        QTemporaryDir dir;
        device::EmulatorSettings settings;
        settings.sensorLinkPath = dir.filePath(QStringLiteral("counts-%1").arg(::getpid()));
        device::Emulator emulator(robot, sensor, settings);
        QVERIFY(emulator.start());
        device::SerialSensorSettings s;
        s.serial.portName = emulator.sensorPort();
        device::SerialSensorLink link(s);
        QVERIFY(link.open());
        auto sample = link.read();
        QVERIFY(sample);
        QCOMPARE(sample->counts, expected);
    }

    void sensorStreaming()
    {
        device::EmulatorSettings settings;
        settings.mode = device::SensorMode::Streaming;
        settings.rateHz = 1000.0;
        Bench bench(settings);
        device::SerialSensorLink link(bench.sensorSettings(device::SensorMode::Streaming));
        QVERIFY(link.open());
        auto newest = link.read();
        QVERIFY2(newest, newest ? "" : qPrintable(newest.error().toString()));
        std::vector<cell::RawSample> all;
        QDeadlineTimer deadline(20000);
        while (all.size() < 500 && !deadline.hasExpired()) {
            auto batch = link.readAvailable(200);
            QVERIFY2(batch, batch ? "" : qPrintable(batch.error().toString()));
            all.insert(all.end(), batch->begin(), batch->end());
        }
        QVERIFY(all.size() >= 500);
        for (std::size_t i = 1; i < all.size(); ++i)
            QCOMPARE(all[i].sequence, all[i - 1].sequence + 1);
        QVERIFY(all.front().sequence > newest->sequence);
        const auto st = link.stats();
        QCOMPARE(st.lost, 0u);
        QCOMPARE(st.duplicated, 0u);
        QCOMPARE(st.corrupt, 0u);
    }

    void streamReadIsMeasuredAfterTheCall()
    {
        // At 20 kHz frames pile up while the host is busy elsewhere (a move, a computation); a
        // pseudo-terminal hands them over 4095 bytes a read. The reading must be one the card
        // sent after read() was called, not the newest of the first chunk (a move behind).
        device::EmulatorSettings settings;
        settings.mode = device::SensorMode::Streaming;
        settings.rateHz = 20000.0;
        Bench bench(settings);
        device::SerialSensorLink link(bench.sensorSettings(device::SensorMode::Streaming));
        QVERIFY(link.open());
        QVERIFY(link.read());
        for (int round = 0; round < 3; ++round) {
            const auto before = bench.emulator->stats().sensorUnits;
            // 10000 frames are 180 kB unread: more than the pseudo-terminal holds (the card's later
            // frames are lost), and many reads' worth. Waited for without processing events, as
            // the worker and `run` do: QSerialPort would otherwise read the port in the background.
            QDeadlineTimer pause(30000);
            while (bench.emulator->stats().sensorUnits <= before + 10000 && !pause.hasExpired())
                std::this_thread::yield();
            QVERIFY(!pause.hasExpired());
            const auto sent = bench.emulator->stats().sensorUnits;
            auto sample = link.read();
            QVERIFY2(sample, sample ? "" : qPrintable(sample.error().toString()));
            // Frame numbers are 16-bit on the wire: compare modulo 65536. A pseudo-terminal passes
            // bytes on from a kernel work queue, so a frame or two written just before read() may
            // still be on its way when the port is drained: 20 frames (1 ms) of grace. The stale
            // readings this is about were hundreds to thousands of frames old.
            const auto ahead = static_cast<std::int16_t>(
                static_cast<std::uint16_t>(sample->sequence - static_cast<std::uint32_t>(sent)));
            QVERIFY2(ahead > -20,
                     qPrintable(QStringLiteral("round %1: frame %2 read after frame %3 was sent")
                                    .arg(round)
                                    .arg(sample->sequence % 65536)
                                    .arg(sent % 65536)));
        }
    }

    void emulatorLoadsTheNextPartEachCycle()
    {
        // Opening the gripper releases the assembled part; closing it again takes the next shaft:
        // the cell then holds the next assembly's parts, as `learn` loads part i for assembly i.
        std::atomic<int> loaded = 0;
        Bench bench({}, [&](sim::SimulatedCell &cell) {
            ++loaded;
            cell.loadPart(cell.partErrors().index + 1);
        });
        device::SerialRobotLink link(bench.robotSettings());
        QVERIFY(link.open());
        QVERIFY(link.setGripperClosed(true)); // closed already: no cycle
        QCOMPARE(loaded.load(), 0);
        QVERIFY(link.setGripperClosed(false));
        QCOMPARE(loaded.load(), 0);
        QVERIFY(link.setGripperClosed(true));
        QCOMPARE(loaded.load(), 1);
        QCOMPARE(bench.atCell([](const sim::SimulatedCell &c) { return c.partErrors().index; }),
                 std::uint64_t(1));
        QVERIFY(link.setGripperClosed(true)); // no release in between
        QCOMPARE(loaded.load(), 1);
    }

    void linkOnWorkerThread()
    {
        // The worker creates the ports on its own thread: open, use and close all happen there.
        Bench bench;
        device::SerialRobotLink robot(bench.robotSettings());
        device::SerialSensorLink sensor(bench.sensorSettings(device::SensorMode::Polled));
        bool ok = false;
        QString error;
        std::unique_ptr<QThread> worker(QThread::create([&] {
            auto r = robot.open();
            auto s = sensor.open();
            auto w = robot.where();
            auto m = robot.moveTo({0.4, 0.195, 0.095, 0.0});
            auto x = sensor.read();
            ok = r && s && w && m && x;
            if (!ok)
                error = !w ? w.error().toString()
                    : !m   ? m.error().toString()
                    : !x   ? x.error().toString()
                           : QStringLiteral("open");
            robot.close();
            sensor.close();
        }));
        worker->start();
        QVERIFY(worker->wait(QDeadlineTimer(30000)));
        QVERIFY2(ok, qPrintable(error));
    }

    void emulateCommand()
    {
        QTemporaryDir dir;
        const QString robotPath = dir.filePath(QStringLiteral("cli-robot-%1").arg(::getpid()));
        const QString sensorPath = dir.filePath(QStringLiteral("cli-sensor-%1").arg(::getpid()));
        QProcess emulate;
        emulate.start(QStringLiteral(SPLINECELL_CLI_PATH),
                      {QStringLiteral("emulate"), QStringLiteral("--json"), QStringLiteral("--mode"),
                       QStringLiteral("stream"), QStringLiteral("--rate"), QStringLiteral("500"),
                       QStringLiteral("--robot-link"), robotPath, QStringLiteral("--sensor-link"), sensorPath,
                       QStringLiteral("--duration-s"), QStringLiteral("120")});
        QVERIFY(emulate.waitForStarted(10000));
        QByteArray json;
        QDeadlineTimer deadline(20000);
        while (!json.trimmed().endsWith('}') && !deadline.hasExpired() && emulate.waitForReadyRead(1000))
            json += emulate.readAllStandardOutput();
        json += emulate.readAllStandardOutput();
        QJsonParseError parseError;
        const QJsonObject doc = QJsonDocument::fromJson(json, &parseError).object();
        QVERIFY2(parseError.error == QJsonParseError::NoError, json.constData());
        QCOMPARE(doc.value("robot_port").toString(), robotPath);
        QCOMPARE(doc.value("sensor_port").toString(), sensorPath);
        QCOMPARE(doc.value("mode").toString(), QString("stream"));
        QCOMPARE(doc.value("rate_hz").toDouble(), 500.0);
        QVERIFY(doc.value("robot_pty").toString().startsWith("/dev/pts/"));
        QVERIFY(QFileInfo(robotPath).isSymLink());

        device::SerialRobotSettings rs;
        rs.serial.portName = robotPath;
        device::SerialRobotLink robot(rs);
        QVERIFY(robot.open());
        auto where = robot.where();
        QVERIFY2(where, where ? "" : qPrintable(where.error().toString()));
        device::SerialSensorSettings ss;
        ss.serial.portName = sensorPath;
        ss.mode = device::SensorMode::Streaming;
        device::SerialSensorLink sensor(ss);
        QVERIFY(sensor.open());
        auto sample = sensor.read();
        QVERIFY2(sample, sample ? "" : qPrintable(sample.error().toString()));

        emulate.terminate(); // SIGTERM: a clean stop
        QVERIFY(emulate.waitForFinished(10000));
        QCOMPARE(emulate.exitStatus(), QProcess::NormalExit);
        QCOMPARE(emulate.exitCode(), 0);
        const QByteArray err = emulate.readAllStandardError();
        QVERIFY2(err.contains("stopped by signal 15"), err.constData());
        QVERIFY2(err.contains("robot commands 1"), err.constData());
        QVERIFY(!QFileInfo::exists(robotPath) && !QFileInfo(robotPath).isSymLink());
        // The port is gone: the link says so, naming it.
        auto after = robot.where();
        QVERIFY(!after);
        QVERIFY(after.error().toString().contains(robotPath));
    }

    void emulateSummarisesAFaultStorm()
    {
        // A fault on every frame is 2000 log lines a second: a few are printed, the rest counted.
        QTemporaryDir dir;
        QProcess emulate;
        emulate.start(QStringLiteral(SPLINECELL_CLI_PATH),
                      {QStringLiteral("emulate"), QStringLiteral("--mode"), QStringLiteral("stream"),
                       QStringLiteral("--rate"), QStringLiteral("2000"), QStringLiteral("--fault"),
                       QStringLiteral("corrupt:sensor:every=1"), QStringLiteral("--robot-link"),
                       dir.filePath(QStringLiteral("storm-robot")), QStringLiteral("--sensor-link"),
                       dir.filePath(QStringLiteral("storm-sensor")), QStringLiteral("--duration-s"),
                       QStringLiteral("1")});
        emulate.closeWriteChannel();
        QVERIFY(emulate.waitForFinished(30000));
        QCOMPARE(emulate.exitCode(), 0);
        const QString err = QString::fromLocal8Bit(emulate.readAllStandardError());
        const auto faultLines = err.count(QStringLiteral("sensor: fault corrupt"));
        QVERIFY2(faultLines >= 1 && faultLines <= 30, qPrintable(err.left(2000)));
        QVERIFY2(err.contains(QStringLiteral("more lines like these not shown")), qPrintable(err.left(2000)));
        // The statistics still count every fault.
        const auto fired = QRegularExpression(QStringLiteral("faults fired (\\d+)")).match(err);
        QVERIFY2(fired.hasMatch() && fired.captured(1).toInt() > faultLines, qPrintable(err.right(600)));
    }

    void emulatorRefusesBadSettings_data()
    {
        QTest::addColumn<double>("rate");
        QTest::addColumn<int>("moveMs");
        QTest::addColumn<QString>("robotPath");
        QTest::addColumn<QString>("sensorPath");
        QTest::addColumn<QString>("field");
        QTest::newRow("rate zero") << 0.0 << 0 << QString() << QString() << "rate";
        QTest::newRow("rate too high") << 1e6 << 0 << QString() << QString() << "rate";
        QTest::newRow("negative move time") << 1000.0 << -1 << QString() << QString() << "move-ms";
        QTest::newRow("same paths") << 1000.0 << 0 << "/tmp/x"
                                    << "/tmp/x"
                                    << "sensor-link";
        QTest::newRow("same file, two spellings") << 1000.0 << 0 << "/tmp/x"
                                                  << "/tmp/./y/../x"
                                                  << "sensor-link";
        QTest::newRow("missing folder") << 1000.0 << 0 << "/nonexistent-dir/r" << QString() << "";
    }
    void emulatorRefusesBadSettings()
    {
        QFETCH(double, rate);
        QFETCH(int, moveMs);
        QFETCH(QString, robotPath);
        QFETCH(QString, sensorPath);
        QFETCH(QString, field);
        device::EmulatorSettings s;
        s.rateHz = rate;
        s.moveDurationMs = moveMs;
        s.robotLinkPath = robotPath;
        s.sensorLinkPath = sensorPath;
        auto ok = device::Emulator::validate(s);
        QVERIFY(!ok);
        QCOMPARE(ok.error().field, field);
    }

    void emulatorRefusesToReplaceAFile()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("plain-file"));
        QFile f(path);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.close();
        auto created = sim::SimulatedCell::create(sim::SimulatedCellConfig {});
        QVERIFY(created);
        std::shared_ptr<sim::SimulatedCell> c = std::move(*created);
        sim::SimulatedRobotLink robot(c);
        sim::SimulatedSensorLink sensor(c);
        device::EmulatorSettings s;
        s.robotLinkPath = path;
        device::Emulator emulator(robot, sensor, s);
        auto started = emulator.start();
        QVERIFY(!started);
        QVERIFY2(started.error().message.contains("not a symlink"), qPrintable(started.error().toString()));
        QVERIFY(QFileInfo(path).isFile());
    }

    void emulateCommandRefusals_data()
    {
        QTest::addColumn<QStringList>("args");
        QTest::addColumn<QString>("contains");
        QTest::newRow("mode") << QStringList {"--mode", "fast"} << "--mode must be polled or stream";
        QTest::newRow("rate") << QStringList {"--rate", "0"} << "--rate must be";
        QTest::newRow("rate text") << QStringList {"--rate", "quick"} << "--rate must be";
        QTest::newRow("duration") << QStringList {"--duration-s", "-1"} << "--duration-s must be";
        QTest::newRow("fault") << QStringList {"--fault", "drop:robot:at=x"} << "field 'at'";
        QTest::newRow("link folder") << QStringList {"--robot-link", "/nonexistent-dir/robot"}
                                     << "does not exist";
        QTest::newRow("one link, two spellings")
            << QStringList {"--robot-link", "splinecell-x", "--sensor-link", "./splinecell-x"}
            << "need different paths";
        QTest::newRow("seed") << QStringList {"--seed", "-3"} << "--seed must be";
    }
    void emulateCommandRefusals()
    {
        QFETCH(QStringList, args);
        QFETCH(QString, contains);
        QProcess p;
        p.start(QStringLiteral(SPLINECELL_CLI_PATH), QStringList {QStringLiteral("emulate")} + args);
        QVERIFY(p.waitForFinished(20000));
        QCOMPARE(p.exitCode(), 2);
        const QString err = QString::fromLocal8Bit(p.readAllStandardError());
        QVERIFY2(err.contains(contains), qPrintable(err));
    }
};

QTEST_GUILESS_MAIN(TestSerialLinks)
#include "tst_seriallinks.moc"
