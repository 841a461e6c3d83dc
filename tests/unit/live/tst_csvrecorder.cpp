// The CSV recorder: N samples written and read back exactly (count and values), units in the
// header, an overrun counted and not hidden, sequence gaps counted, an unopenable path refused
// naming the file; a recorder destroyed while recording finishes its file.
#include "core/live/CsvRecorder.h"

#include <QFile>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

#include <memory>

using namespace sc::core::live;

namespace {

WrenchSample sample(int i)
{
    WrenchSample s;
    s.timeS = i * 0.001 + 1e-7 / 3.0; // not a short decimal: the shortest form must still read back
    s.sequence = static_cast<std::uint32_t>(i);
    for (int e = 0; e < 6; ++e)
        s.counts[static_cast<std::size_t>(e)]
            = static_cast<std::int16_t>(((i * 131 + e * 977) % 65536) - 32768);
    for (int a = 0; a < 6; ++a)
        s.wrench.v[static_cast<std::size_t>(a)]
            = (i - 2500) * 0.0123456789 / (a + 1) + (a == 2 ? -30.0 : 0.0);
    return s;
}

struct Csv
{
    QList<QByteArray> comments;
    QByteArray columns;
    QList<QList<QByteArray>> rows;
};

Csv readCsv(const QString &path)
{
    Csv csv;
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        return csv;
    while (!f.atEnd()) {
        const QByteArray line = f.readLine().chopped(1);
        if (line.startsWith('#'))
            csv.comments << line;
        else if (csv.columns.isEmpty())
            csv.columns = line;
        else
            csv.rows << line.split(',');
    }
    return csv;
}

} // namespace

class TstCsvRecorder : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void writesEverySampleExactly()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("run.csv"));
        auto buffer = std::make_shared<WrenchBuffer>(4096);
        buffer->push(sample(-1)); // before the recording: not in the file
        CsvRecorder recorder(buffer, {5, false});
        auto started = recorder.start(path, QStringLiteral("unit test"));
        QVERIFY2(started.hasValue(), qPrintable(started ? QString() : started.error().toString()));
        QVERIFY(recorder.isRecording());
        constexpr int kSamples = 5000;
        std::vector<WrenchSample> chunk;
        for (int i = 0; i < kSamples; ++i) {
            chunk.push_back(sample(i));
            if (chunk.size() == 250) {
                buffer->push(chunk);
                chunk.clear();
                // Let the recorder keep up with a 4096-sample ring (no timing assumption: wait for it).
                QTRY_VERIFY_WITH_TIMEOUT(recorder.stats().samples + 1000 >= static_cast<std::uint64_t>(i + 1),
                                         10000);
            }
        }
        auto stats = recorder.stop();
        QVERIFY2(stats.hasValue(), qPrintable(stats ? QString() : stats.error().toString()));
        QVERIFY(!recorder.isRecording());
        QCOMPARE(stats->samples, std::uint64_t(kSamples));
        QCOMPARE(stats->overrunSamples, std::uint64_t(0));
        QCOMPARE(stats->sequenceGaps, std::uint64_t(0));
        QCOMPARE(stats->bytesWritten, QFileInfo(path).size());
        QCOMPARE(stats->durationS(), sample(kSamples - 1).timeS - sample(0).timeS);

        const Csv csv = readCsv(path);
        QCOMPARE(csv.columns, CsvRecorder::columnLine());
        QVERIFY(csv.columns.startsWith("time_s,sequence,e1_counts"));
        QVERIFY(csv.columns.endsWith("Fx_N,Fy_N,Fz_N,Mx_Nm,My_Nm,Mz_Nm"));
        QVERIFY(csv.comments.first().contains("SplineCell"));
        QVERIFY(std::any_of(csv.comments.begin(), csv.comments.end(), [](const QByteArray &c) {
            return c.startsWith("# units:") && c.contains("N\xc2\xb7m");
        }));
        QVERIFY(csv.comments.last().startsWith("# end: 5000 samples, 0 lost"));
        QCOMPARE(csv.rows.size(), kSamples);
        for (int i = 0; i < kSamples; ++i) {
            const WrenchSample s = sample(i);
            const auto &row = csv.rows[i];
            QCOMPARE(row.size(), 14);
            QCOMPARE(row[0].toDouble(), s.timeS);
            QCOMPARE(row[1].toUInt(), s.sequence);
            for (int e = 0; e < 6; ++e)
                QCOMPARE(row[2 + e].toInt(), int(s.counts[static_cast<std::size_t>(e)]));
            for (int a = 0; a < 6; ++a)
                QCOMPARE(row[8 + a].toDouble(), s.wrench.v[static_cast<std::size_t>(a)]);
        }
    }

    void overrunIsCounted()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("overrun.csv"));
        auto buffer = std::make_shared<WrenchBuffer>(100);
        CsvRecorder recorder(buffer, {60000, false}); // reads once at start, then only at stop
        QVERIFY(recorder.start(path).hasValue());
        std::vector<WrenchSample> many;
        for (int i = 0; i < 250; ++i)
            many.push_back(sample(i));
        buffer->push(many); // one push: the ring keeps the last 100, whenever the recorder reads
        auto stats = recorder.stop();
        QVERIFY(stats.hasValue());
        QCOMPARE(stats->samples, std::uint64_t(100));
        QCOMPARE(stats->overrunSamples, std::uint64_t(150));
        QCOMPARE(stats->overrunEvents, std::uint64_t(1));
        const Csv csv = readCsv(path);
        QCOMPARE(csv.rows.size(), 100);
        QCOMPARE(csv.rows.first()[1].toUInt(), 150u);
        QVERIFY(csv.comments.last().contains("150 lost to buffer overrun"));
    }

    void sequenceGapsAreCounted()
    {
        QTemporaryDir dir;
        auto buffer = std::make_shared<WrenchBuffer>(1000);
        CsvRecorder recorder(buffer);
        QVERIFY(recorder.start(dir.filePath(QStringLiteral("gaps.csv"))).hasValue());
        std::vector<WrenchSample> s {sample(0), sample(1), sample(5), sample(6), sample(9)};
        buffer->push(s);
        auto stats = recorder.stop();
        QVERIFY(stats.hasValue());
        QCOMPARE(stats->samples, std::uint64_t(5));
        QCOMPARE(stats->sequenceGaps, std::uint64_t(2));
    }

    void destroyedWhileRecordingFinishesTheFile()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("dropped.csv"));
        auto buffer = std::make_shared<WrenchBuffer>(1000);
        {
            CsvRecorder recorder(buffer, {60000, false}); // nothing read before the end
            QVERIFY(recorder.start(path).hasValue());
            std::vector<WrenchSample> s;
            for (int i = 0; i < 10; ++i)
                s.push_back(sample(i));
            buffer->push(s);
        } // no stop(): the destructor stops the worker, which writes the rest and the trailer
        const Csv csv = readCsv(path);
        QCOMPARE(csv.rows.size(), 10);
        QVERIFY(csv.comments.last().startsWith("# end: 10 samples, 0 lost"));
    }

    void unopenablePath()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("no-such-folder/run.csv"));
        CsvRecorder recorder(std::make_shared<WrenchBuffer>(10));
        auto started = recorder.start(path);
        QVERIFY(!started.hasValue());
        QCOMPARE(started.error().file, path);
        QVERIFY2(started.error().toString().contains(QStringLiteral("cannot open the recording file")),
                 qPrintable(started.error().toString()));
        QVERIFY(!recorder.isRecording());
        QVERIFY(recorder.stop().hasValue()); // nothing to stop: harmless
    }

    void refusesSecondStartAndEmptyPath()
    {
        QTemporaryDir dir;
        CsvRecorder recorder(std::make_shared<WrenchBuffer>(10));
        auto empty = recorder.start(QString());
        QVERIFY(!empty.hasValue());
        QCOMPARE(empty.error().field, QStringLiteral("path"));
        QVERIFY(recorder.start(dir.filePath(QStringLiteral("a.csv"))).hasValue());
        auto again = recorder.start(dir.filePath(QStringLiteral("b.csv")));
        QVERIFY(!again.hasValue());
        QVERIFY(again.error().message.contains(QStringLiteral("running already")));
        QVERIFY(recorder.stop().hasValue());
        // A new recording after the first one ended.
        QVERIFY(recorder.start(dir.filePath(QStringLiteral("b.csv"))).hasValue());
        QVERIFY(recorder.stop().hasValue());
    }
};

QTEST_GUILESS_MAIN(TstCsvRecorder)
#include "tst_csvrecorder.moc"
