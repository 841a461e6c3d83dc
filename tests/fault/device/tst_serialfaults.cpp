#include "core/device/Emulator.h"
#include "core/device/SerialRobotLink.h"
#include "core/device/SerialSensorLink.h"
#include "core/sim/SimulatedCell.h"
#include "core/sim/SimulatedRobotLink.h"
#include "core/sim/SimulatedSensorLink.h"

#include <QDeadlineTimer>
#include <QFile>
#include <QScopeGuard>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

#include <mutex>
#include <unistd.h>

using namespace sc::core;
using device::LinkFailure;

Q_DECLARE_METATYPE(sc::core::device::LinkFailure)

namespace {

/// The simulated cell behind an emulator with @p faults, on unique symlink paths.
struct Bench
{
    Bench(const QString &faults, device::SensorMode mode = device::SensorMode::Polled,
          std::function<void(const QString &)> logger = {})
    {
        auto created = sim::SimulatedCell::create(sim::SimulatedCellConfig {});
        QVERIFY(created);
        cell = std::move(*created);
        cell->loadPart(0);
        robot = std::make_unique<sim::SimulatedRobotLink>(cell);
        sensor = std::make_unique<sim::SimulatedSensorLink>(cell);
        device::EmulatorSettings settings;
        auto parsed = device::FaultSpec::parseList(faults);
        QVERIFY2(parsed, parsed ? "" : qPrintable(parsed.error().toString()));
        settings.faults = *parsed;
        settings.mode = mode;
        settings.rateHz = 1000.0;
        const QString tag = QStringLiteral("%1-%2").arg(::getpid()).arg(++s_count);
        settings.robotLinkPath = dir.filePath(QStringLiteral("frobot-") + tag);
        settings.sensorLinkPath = dir.filePath(QStringLiteral("fsensor-") + tag);
        emulator = std::make_unique<device::Emulator>(*robot, *sensor, settings);
        if (logger)
            emulator->setLogger(std::move(logger));
        auto started = emulator->start();
        QVERIFY2(started, started ? "" : qPrintable(started.error().toString()));
    }

    device::SerialRobotSettings robotSettings(int timeoutMs = 500) const
    {
        device::SerialRobotSettings s;
        s.serial.portName = emulator->robotPort();
        s.serial.responseTimeoutMs = timeoutMs;
        s.moveTimeoutMs = 1000;
        return s;
    }
    device::SerialSensorSettings sensorSettings(device::SensorMode mode, int timeoutMs = 300) const
    {
        device::SerialSensorSettings s;
        s.serial.portName = emulator->sensorPort();
        s.serial.responseTimeoutMs = timeoutMs;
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

/// Reads streamed samples until @p frames have been accounted for (received or lost); bounded.
cell::SensorLinkStats streamFor(device::SerialSensorLink &link, std::uint64_t frames,
                                cell::SensorLinkStats &base)
{
    QDeadlineTimer deadline(20000);
    bool first = true;
    while (!deadline.hasExpired()) {
        auto batch = link.readAvailable(300);
        if (!batch)
            continue;
        if (first) {
            // Whatever was half-sent before the port was opened is not the fault under test.
            base = link.stats();
            first = false;
            continue;
        }
        const auto s = link.stats();
        if (s.samples + s.lost - base.samples - base.lost >= frames)
            break;
    }
    auto s = link.stats();
    return {s.samples - base.samples, s.lost - base.lost, s.duplicated - base.duplicated,
            s.corrupt - base.corrupt};
}

} // namespace

/// @brief Each injected fault becomes the clear error it should, within bounded time, and the
/// links come back: timeouts, garbage, short frames, stalls, unplugging and reconnection,
/// busy and missing ports, cancel from another thread.
class TestSerialFaults : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void robotWhereFaults_data()
    {
        QTest::addColumn<QString>("fault");
        QTest::addColumn<LinkFailure>("failure");
        QTest::addColumn<QString>("contains");
        QTest::newRow("silence") << "drop:robot:at=2" << LinkFailure::Timeout
                                 << "no answer to 'where' within 500 ms";
        QTest::newRow("short answer")
            << "drop:robot:at=2,bytes=5" << LinkFailure::ShortFrame << "stopped after 3 of 4 fields";
        QTest::newRow("garbage") << "garbage:robot:at=2" << LinkFailure::Garbage
                                 << "garbage in the answer to 'where'";
        QTest::newRow("corrupt digit")
            << "corrupt:robot:at=2" << LinkFailure::Garbage << "cannot be part of a number";
        QTest::newRow("stall longer than the timeout")
            << "stall:robot:at=2,ms=1500" << LinkFailure::Timeout << "no answer";
    }
    void robotWhereFaults()
    {
        QFETCH(QString, fault);
        QFETCH(LinkFailure, failure);
        QFETCH(QString, contains);
        Bench bench(fault);
        device::SerialRobotLink link(bench.robotSettings());
        QVERIFY(link.open());
        QVERIFY(link.where()); // unit 1
        auto bad = link.where(); // unit 2: the fault
        QVERIFY(!bad);
        QCOMPARE(link.lastFailure(), failure);
        QVERIFY2(bad.error().message.contains(contains), qPrintable(bad.error().toString()));
        QCOMPARE(bad.error().file, bench.emulator->robotPort());
        QVERIFY(
            bad.error().toString().startsWith(bench.emulator->robotPort() + ": robot controller: where: "));
        // The link recovers by itself once the fault has passed.
        {
            // The expression talks to the link: latch the first success, or QTRY's re-checks
            // would make more calls than the recovery under test.
            bool recovered = false;
            QTRY_VERIFY_WITH_TIMEOUT((recovered = recovered || link.where().hasValue()), 60000);
        }
        QCOMPARE(link.lastFailure(), LinkFailure::None);
    }

    void robotShortStallIsAbsorbed()
    {
        Bench bench(QStringLiteral("stall:robot:at=1,ms=200"));
        device::SerialRobotLink link(bench.robotSettings(2000));
        QVERIFY(link.open());
        auto pose = link.where();
        QVERIFY2(pose, pose ? "" : qPrintable(pose.error().toString()));
        QCOMPARE(bench.emulator->stats().faultsFired, 1u);
    }

    void robotBackFromAStallLeavesNoOwedAnswers()
    {
        // Silent for 1.8 s against a 0.5 s timeout: about four polls go unanswered, and the
        // controller answers them all at once when it comes back.
        Bench bench(QStringLiteral("stall:robot:at=1,ms=1800"));
        device::SerialRobotLink link(bench.robotSettings());
        QVERIFY(link.open());
        auto pose = link.where();
        QVERIFY(!pose);
        for (int i = 0; i < 20 && !pose; ++i)
            pose = link.where(); // each try waits out the answer timeout
        QVERIFY2(pose, pose ? "" : qPrintable(pose.error().toString()));
        // The owed answers were read off the line by the call that recovered (or failed it as
        // garbage, and the next try drained them), not left for the next command to cut in half.
        const quint64 drained = link.staleBytes();
        auto moved = link.moveTo({0.4, 0.19, 0.09, 0.0});
        QVERIFY2(moved, moved ? "" : qPrintable(moved.error().toString()));
        QCOMPARE(link.staleBytes(), drained);
        QCOMPARE(link.lastFailure(), LinkFailure::None);
    }

    void robotDroppedMoveIsNotReached()
    {
        Bench bench(QStringLiteral("drop:robot:at=1"));
        device::SerialRobotLink link(bench.robotSettings());
        QVERIFY(link.open());
        auto moved = link.moveTo({0.4, 0.19, 0.09, 0.0});
        QVERIFY(!moved);
        QCOMPARE(link.lastFailure(), LinkFailure::NotReached);
        QVERIFY2(moved.error().message.contains("not reached within 1000 ms"),
                 qPrintable(moved.error().toString()));
        QVERIFY(moved.error().message.contains("mm from the target"));
        // A second attempt goes through.
        QVERIFY(link.moveTo({0.4, 0.19, 0.09, 0.0}));
    }

    void robotGarbageAfterGripperIsHandled()
    {
        Bench bench(QStringLiteral("garbage:robot:at=1"));
        device::SerialRobotLink link(bench.robotSettings());
        QVERIFY(link.open());
        // Unsolicited junk after "close" is either seen in the confirming `where` or flushed as stale.
        auto closed = link.setGripperClosed(true);
        if (!closed)
            QCOMPARE(link.lastFailure(), LinkFailure::Garbage);
        {
            // The expression talks to the link: latch the first success, or QTRY's re-checks
            // would make more calls than the recovery under test.
            bool recovered = false;
            QTRY_VERIFY_WITH_TIMEOUT((recovered = recovered || link.where().hasValue()), 60000);
        }
    }

    void robotUnplugAndReconnect()
    {
        Bench bench(QStringLiteral("disconnect:robot:at=2,ms=400"));
        device::SerialRobotLink link(bench.robotSettings());
        QVERIFY(link.open());
        QVERIFY(link.where());
        auto lost = link.where();
        QVERIFY(!lost);
        QCOMPARE(link.lastFailure(), LinkFailure::Disconnected);
        QVERIFY2(lost.error().message.contains("port lost"), qPrintable(lost.error().toString()));
        // No errno left over from an earlier call ("Inappropriate ioctl for device").
        QVERIFY2(!lost.error().message.contains("ioctl")
                     && !lost.error().message.contains("QSerialPort error"),
                 qPrintable(lost.error().toString()));
        QVERIFY(!link.isOpen());
        // While the port is away, calls fail fast naming it; then the link reopens by itself.
        {
            // The expression talks to the link: latch the first success, or QTRY's re-checks
            // would make more calls than the recovery under test.
            bool recovered = false;
            QTRY_VERIFY_WITH_TIMEOUT((recovered = recovered || link.where().hasValue()), 60000);
        }
        QVERIFY(link.isOpen());
        QCOMPARE(bench.emulator->stats().reconnects, 1u);
        QVERIFY(link.moveTo({0.4, 0.19, 0.09, 0.0}));
    }

    void robotExplicitReopen()
    {
        Bench bench(QStringLiteral("disconnect:robot:at=1,ms=300"));
        auto settings = bench.robotSettings();
        settings.serial.autoReconnect = false;
        device::SerialRobotLink link(settings);
        QVERIFY(link.open());
        QVERIFY(!link.where());
        auto again = link.where();
        QVERIFY(!again);
        QVERIFY(again.error().message.contains("reopen() it"));
        {
            // The expression talks to the link: latch the first success, or QTRY's re-checks
            // would make more calls than the recovery under test.
            bool recovered = false;
            QTRY_VERIFY_WITH_TIMEOUT((recovered = recovered || link.reopen().hasValue()), 60000);
        }
        QVERIFY(link.where());
    }

    void robotCancelDoesNotWaitForTheTimeout()
    {
        // The link the emulator's thread cancels, under a lock: where() returns as soon as it
        // sees the flag, which cancel() sets before it wakes the waiters, so the emulator's
        // thread may still be inside cancel() when this thread goes on to destroy the link.
        struct
        {
            std::mutex mutex;
            device::SerialRobotLink *link = nullptr;
        } target;
        const auto setTarget = [&target](device::SerialRobotLink *link) {
            const std::lock_guard lock(target.mutex);
            target.link = link;
        };
        // The cancel comes from the emulator's thread the moment the stall begins: a real event
        // on another thread, as a stop button's would be.
        Bench bench(QStringLiteral("stall:robot:at=1,ms=20000"), device::SensorMode::Polled,
                    [&target](const QString &line) {
                        const std::lock_guard lock(target.mutex);
                        if (target.link && line.contains("stall"))
                            target.link->cancel();
                    });
        device::SerialRobotLink link(bench.robotSettings(15000));
        setTarget(&link);
        // Before the link is destroyed, on every way out of this function.
        const auto forget = qScopeGuard([&setTarget] { setTarget(nullptr); });
        QVERIFY(link.open());
        auto pose = link.where();
        QVERIFY(!pose);
        QCOMPARE(link.lastFailure(), LinkFailure::Cancelled);
        QVERIFY(pose.error().message.contains("cancelled"));
        // Sticky: later calls fail at once too, until the owner clears it.
        QVERIFY(!link.where());
        link.clearCancel();
    }

    void busyAndMissingPorts()
    {
        Bench bench(QString {});
        device::SerialRobotLink first(bench.robotSettings());
        QVERIFY(first.open());
        device::SerialRobotLink second(bench.robotSettings());
        auto busy = second.open();
        QVERIFY(!busy);
        QCOMPARE(second.lastFailure(), LinkFailure::Busy);
        QVERIFY2(busy.error().message.contains("busy"), qPrintable(busy.error().toString()));
        QCOMPARE(busy.error().file, bench.emulator->robotPort());
        // The same device under other names: its /dev/pts path, and a second symlink to it. Lock
        // files named after the path would give each name its own, and root ignores TIOCEXCL.
        const QString alias = bench.dir.filePath(QStringLiteral("alias"));
        QVERIFY(QFile::link(bench.emulator->robotPty(), alias));
        for (const QString &name : {bench.emulator->robotPty(), alias}) {
            device::SerialRobotSettings other = bench.robotSettings();
            other.serial.portName = name;
            device::SerialRobotLink again(other);
            auto refused = again.open();
            QVERIFY2(!refused, qPrintable(name));
            QCOMPARE(again.lastFailure(), LinkFailure::Busy);
            QVERIFY2(refused.error().message.contains("port busy"), qPrintable(refused.error().toString()));
            QCOMPARE(refused.error().file, name);
        }
        first.close();
        // Released with the port: the next owner may take it under any name.
        device::SerialRobotSettings viaAlias = bench.robotSettings();
        viaAlias.serial.portName = alias;
        device::SerialRobotLink next(viaAlias);
        QVERIFY(next.open());
        QVERIFY(next.where());

        device::SerialRobotSettings missing;
        missing.serial.portName = bench.dir.filePath(QStringLiteral("no-such-port"));
        device::SerialRobotLink absent(missing);
        auto notFound = absent.open();
        QVERIFY(!notFound);
        QCOMPARE(absent.lastFailure(), LinkFailure::NotFound);
        QVERIFY(notFound.error().toString().startsWith(missing.serial.portName));
        QVERIFY(!absent.where()); // never opened: a clear "not open", no hang
        QCOMPARE(absent.lastFailure(), LinkFailure::NotOpen);

        device::SerialRobotSettings unnamed;
        unnamed.serial.portName.clear();
        device::SerialRobotLink noName(unnamed);
        QVERIFY(!noName.open());
        QCOMPARE(noName.lastFailure(), LinkFailure::OpenFailed);
    }

    void notASerialPort_data()
    {
        QTest::addColumn<QString>("kind");
        QTest::newRow("regular file") << "a regular file";
        QTest::newRow("folder") << "a folder";
    }
    void notASerialPort()
    {
        QFETCH(QString, kind);
        QTemporaryDir dir;
        QString path = dir.path();
        if (kind == QLatin1String("a regular file")) {
            path = dir.filePath(QStringLiteral("port.txt"));
            QFile f(path);
            QVERIFY(f.open(QIODevice::WriteOnly));
            f.write("not a tty\n");
        }
        device::SerialRobotSettings s;
        s.serial.portName = path;
        device::SerialRobotLink link(s);
        auto opened = link.open();
        QVERIFY(!opened);
        QCOMPARE(link.lastFailure(), LinkFailure::OpenFailed);
        QVERIFY2(opened.error().message.contains(QStringLiteral("not a serial port"))
                     && opened.error().message.contains(kind),
                 qPrintable(opened.error().toString()));
    }

    void streamWithNoValidFrameNamesTheBaudRate()
    {
        // Bytes keep coming but none makes a frame: what a wrong baud rate looks like. The error
        // must say so, not report the last half frame as the problem.
        Bench bench(QStringLiteral("corrupt:sensor:every=1"), device::SensorMode::Streaming);
        device::SerialSensorLink link(bench.sensorSettings(device::SensorMode::Streaming, 200));
        QVERIFY(link.open());
        auto sample = link.read();
        QVERIFY(!sample);
        QCOMPARE(link.lastFailure(), LinkFailure::Garbage);
        const QString message = sample.error().message;
        QVERIFY2(message.contains(QStringLiteral("no valid frame within 200 ms"))
                     && message.contains(QStringLiteral("failed the CRC"))
                     && message.contains(QStringLiteral("check the baud rate")),
                 qPrintable(message));
        QVERIFY(link.stats().corrupt > 0u);
    }

    void sensorPolledFaults_data()
    {
        QTest::addColumn<QString>("fault");
        QTest::addColumn<LinkFailure>("failure");
        QTest::addColumn<QString>("contains");
        QTest::newRow("silence") << "drop:sensor:at=2" << LinkFailure::Timeout << "no answer within 300 ms";
        QTest::newRow("short") << "drop:sensor:at=2,bytes=4" << LinkFailure::ShortFrame
                               << "short answer: 8 of 12 bytes";
        QTest::newRow("garbage") << "garbage:sensor:at=2,bytes=3" << LinkFailure::Garbage
                                 << "overlong answer: 15 bytes";
        QTest::newRow("duplicate") << "duplicate:sensor:at=2" << LinkFailure::Garbage
                                   << "overlong answer: 24 bytes";
        QTest::newRow("stall") << "stall:sensor:at=2,ms=1500" << LinkFailure::Timeout << "no answer";
        QTest::newRow("unplug") << "disconnect:sensor:at=2,ms=300" << LinkFailure::Disconnected
                                << "port lost";
    }
    void sensorPolledFaults()
    {
        QFETCH(QString, fault);
        QFETCH(LinkFailure, failure);
        QFETCH(QString, contains);
        Bench bench(fault);
        device::SerialSensorLink link(bench.sensorSettings(device::SensorMode::Polled));
        QVERIFY(link.open());
        QVERIFY(link.read());
        auto bad = link.read();
        QVERIFY(!bad);
        QCOMPARE(link.lastFailure(), failure);
        QVERIFY2(bad.error().message.contains(contains), qPrintable(bad.error().toString()));
        QVERIFY(bad.error().toString().startsWith(bench.emulator->sensorPort() + ": sensor DAQ: poll: "));
        QVERIFY(link.stats().lost >= 1u);
        {
            // The expression talks to the link: latch the first success, or QTRY's re-checks
            // would make more calls than the recovery under test.
            bool recovered = false;
            QTRY_VERIFY_WITH_TIMEOUT((recovered = recovered || link.read().hasValue()), 60000);
        }
    }

    void streamCounts_data()
    {
        QTest::addColumn<QString>("fault");
        QTest::addColumn<int>("frames");
        QTest::addColumn<int>("expectLost"); // −1: equal to corrupt
        QTest::addColumn<int>("expectDuplicated");
        QTest::addColumn<bool>("expectCorrupt");
        QTest::newRow("garbage between frames") << "garbage:sensor:every=50" << 400 << 0 << 0 << false;
        QTest::newRow("dropped frames") << "drop:sensor:every=100,count=3" << 400 << 9 << 0 << false;
        QTest::newRow("short frames") << "drop:sensor:every=100,bytes=5" << 400 << -1 << 0 << true;
        QTest::newRow("corrupt frames") << "corrupt:sensor:every=100" << 400 << -1 << 0 << true;
        QTest::newRow("duplicated frames") << "duplicate:sensor:every=100" << 400 << 0 << 3 << false;
    }
    void streamCounts()
    {
        QFETCH(QString, fault);
        QFETCH(int, frames);
        QFETCH(int, expectLost);
        QFETCH(int, expectDuplicated);
        QFETCH(bool, expectCorrupt);
        Bench bench(fault, device::SensorMode::Streaming);
        device::SerialSensorLink link(bench.sensorSettings(device::SensorMode::Streaming));
        QVERIFY(link.open());
        cell::SensorLinkStats base;
        const auto d = streamFor(link, std::uint64_t(frames), base);
        QVERIFY(d.samples > 300u);
        // The window ends after a whole batch, so it holds W ≥ frames frames: faults every 100
        // frames hit it W/100 times, give or take one.
        const std::uint64_t window = d.samples + d.lost;
        const std::uint64_t hitsMax = window / 100 + 1;
        if (expectLost >= 0) {
            QVERIFY2(d.lost >= std::uint64_t(expectLost) && d.lost <= 3 * hitsMax,
                     qPrintable(QStringLiteral("lost %1 in %2 frames").arg(d.lost).arg(window)));
        } else {
            QCOMPARE(d.lost, d.corrupt); // each rejected frame is one missing sequence number
        }
        if (expectDuplicated > 0)
            QVERIFY2(d.duplicated >= std::uint64_t(expectDuplicated) && d.duplicated <= hitsMax,
                     qPrintable(QStringLiteral("duplicated %1 in %2 frames").arg(d.duplicated).arg(window)));
        else
            QCOMPARE(d.duplicated, 0u);
        if (expectCorrupt)
            QVERIFY(d.corrupt >= 3u);
        else
            QCOMPARE(d.corrupt, 0u);
        if (fault.startsWith("garbage"))
            QVERIFY(link.discardedBytes() >= 16u * 5u);
    }

    void streamStallTimesOutThenResumes()
    {
        Bench bench(QStringLiteral("stall:sensor:at=300,ms=1500"), device::SensorMode::Streaming);
        device::SerialSensorLink link(bench.sensorSettings(device::SensorMode::Streaming, 200));
        QVERIFY(link.open());
        std::optional<sc::calibration::Error> error;
        QDeadlineTimer deadline(20000);
        while (!error && !deadline.hasExpired()) {
            auto s = link.read();
            if (!s)
                error = s.error();
        }
        QVERIFY(error);
        QCOMPARE(link.lastFailure(), LinkFailure::Timeout);
        QVERIFY2(error->message.contains("no frame within 200 ms"), qPrintable(error->toString()));
        {
            // The expression talks to the link: latch the first success, or QTRY's re-checks
            // would make more calls than the recovery under test.
            bool recovered = false;
            QTRY_VERIFY_WITH_TIMEOUT((recovered = recovered || link.read().hasValue()), 60000);
        }
        QCOMPARE(link.stats().lost, 0u); // a stalled card is silent; it skips no sequence numbers
    }

    void streamUnplugAndReconnect()
    {
        Bench bench(QStringLiteral("disconnect:sensor:at=300,ms=400"), device::SensorMode::Streaming);
        device::SerialSensorLink link(bench.sensorSettings(device::SensorMode::Streaming));
        QVERIFY(link.open());
        std::optional<sc::calibration::Error> error;
        QDeadlineTimer deadline(20000);
        while (!error && !deadline.hasExpired()) {
            auto s = link.read();
            if (!s)
                error = s.error();
        }
        QVERIFY(error);
        QCOMPARE(link.lastFailure(), LinkFailure::Disconnected);
        QVERIFY2(error->message.contains("port lost"), qPrintable(error->toString()));
        {
            // The expression talks to the link: latch the first success, or QTRY's re-checks
            // would make more calls than the recovery under test.
            bool recovered = false;
            QTRY_VERIFY_WITH_TIMEOUT((recovered = recovered || link.read().hasValue()), 60000);
        }
        QCOMPARE(link.reconnects(), 1u);
        QCOMPARE(bench.emulator->stats().disconnects, 1u);
    }

    void faultOnCommand()
    {
        Bench bench(QString {});
        device::SerialRobotLink link(bench.robotSettings());
        QVERIFY(link.open());
        QVERIFY(link.where());
        auto spec = device::FaultSpec::parse(QStringLiteral("drop:robot"));
        QVERIFY(spec);
        bench.emulator->injectFault(*spec); // no trigger: the next command
        QVERIFY(!link.where());
        QCOMPARE(link.lastFailure(), LinkFailure::Timeout);
        QVERIFY(link.where());
    }
};

QTEST_GUILESS_MAIN(TestSerialFaults)
#include "tst_serialfaults.moc"
