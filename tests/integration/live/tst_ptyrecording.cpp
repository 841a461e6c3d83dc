// The live path over a real pseudo-terminal: the emulator streams the simulated cell's DAQ
// frames at 1 kHz, SerialSensorLink decodes them, the version-2 chain converts them, the
// WrenchBuffer carries them and the CsvRecorder writes them. Every sample read is in the file,
// in order, and the link counts nothing lost, duplicated or corrupt.
#include "core/device/Emulator.h"
#include "core/device/SerialSensorLink.h"
#include "core/live/CsvRecorder.h"
#include "core/live/WrenchBuffer.h"
#include "core/sim/SimulatedCell.h"
#include "core/sim/SimulatedRobotLink.h"
#include "core/sim/SimulatedSensorLink.h"
#include "core/sim/ThesisSensor.h"

#include <QDeadlineTimer>
#include <QFile>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

#include <memory>

using namespace sc::core;

class TstPtyRecording : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void streamToCsv()
    {
        auto created = sim::SimulatedCell::create(sim::SimulatedCellConfig {});
        QVERIFY(created.hasValue());
        std::shared_ptr<sim::SimulatedCell> cell = std::move(*created);
        cell->loadPart(0);
        auto chain = sim::ThesisSensor::chain();
        QVERIFY(chain.hasValue());
        sim::SimulatedRobotLink robot(cell);
        sim::SimulatedSensorLink sensor(cell);
        QTemporaryDir dir;
        device::EmulatorSettings es;
        es.mode = device::SensorMode::Streaming;
        es.rateHz = 1000.0;
        es.sensorLinkPath = dir.filePath(QStringLiteral("sensor"));
        device::Emulator emulator(robot, sensor, es);
        auto started = emulator.start();
        QVERIFY2(started.hasValue(), qPrintable(started ? QString() : started.error().toString()));

        device::SerialSensorSettings ss;
        ss.serial.portName = emulator.sensorPort();
        ss.serial.baudRate = 921600;
        ss.mode = device::SensorMode::Streaming;
        device::SerialSensorLink link(ss);
        auto opened = link.open();
        QVERIFY2(opened.hasValue(), qPrintable(opened ? QString() : opened.error().toString()));
        QVERIFY(link.readAvailable(2000).hasValue()); // what arrived before we listened is not ours

        auto buffer = std::make_shared<live::WrenchBuffer>();
        live::CsvRecorder recorder(buffer);
        const QString path = dir.filePath(QStringLiteral("stream.csv"));
        QVERIFY(recorder.start(path, QStringLiteral("integration test")).hasValue());
        const auto base = link.stats();
        constexpr std::uint64_t kWanted = 2000; // two seconds at 1 kHz
        std::uint64_t pushed = 0;
        std::uint32_t firstSequence = 0;
        QDeadlineTimer deadline(30000);
        while (pushed < kWanted && !deadline.hasExpired()) {
            auto got = link.readAvailable(200);
            QVERIFY2(got.hasValue(), qPrintable(got ? QString() : got.error().toString()));
            std::vector<live::WrenchSample> batch;
            for (const cell::RawSample &r : *got) {
                if (pushed + batch.size() == 0)
                    firstSequence = r.sequence;
                live::WrenchSample s;
                s.timeS = static_cast<double>(r.hostTimeNs) * 1e-9;
                s.sequence = r.sequence;
                s.counts = r.counts;
                s.wrench = chain->wrenchFromCounts(r.counts);
                batch.push_back(s);
            }
            buffer->push(batch);
            pushed += batch.size();
        }
        emulator.stop();
        QVERIFY(pushed >= kWanted);
        auto stats = recorder.stop();
        QVERIFY2(stats.hasValue(), qPrintable(stats ? QString() : stats.error().toString()));
        const auto s = link.stats();
        QCOMPARE(s.lost - base.lost, std::uint64_t(0));
        QCOMPARE(s.duplicated - base.duplicated, std::uint64_t(0));
        QCOMPARE(s.corrupt - base.corrupt, std::uint64_t(0));
        QCOMPARE(stats->samples, pushed);
        QCOMPARE(stats->overrunSamples, std::uint64_t(0));
        QCOMPARE(stats->sequenceGaps, std::uint64_t(0));

        QFile f(path);
        QVERIFY(f.open(QIODevice::ReadOnly));
        std::uint64_t rows = 0;
        bool header = true;
        std::uint32_t expected = firstSequence;
        while (!f.atEnd()) {
            const QByteArray line = f.readLine();
            if (line.startsWith('#'))
                continue;
            if (header) {
                header = false;
                continue;
            }
            const auto fields = line.split(',');
            QCOMPARE(fields.size(), 14);
            QCOMPARE(fields[1].toUInt(), expected++);
            ++rows;
        }
        QCOMPARE(rows, pushed);
    }
};

QTEST_GUILESS_MAIN(TstPtyRecording)
#include "tst_ptyrecording.moc"
