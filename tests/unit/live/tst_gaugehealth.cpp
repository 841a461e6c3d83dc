// Per-element gauge health from raw counts: each status, the priority between them, and the
// refused settings.
#include "core/live/GaugeHealth.h"

#include <QTest>

#include <vector>

using namespace sc::core::live;

Q_DECLARE_METATYPE(GaugeStatus)

namespace {

/// 200 samples: every element a noisy reading around @p mean (±20 counts, deterministic),
/// element @p special replaced by @p value(i).
template<typename F> std::vector<WrenchSample> window(int special, F value, double mean = 400.0)
{
    std::vector<WrenchSample> out(200);
    for (int i = 0; i < 200; ++i) {
        WrenchSample &s = out[static_cast<std::size_t>(i)];
        s.sequence = static_cast<std::uint32_t>(i);
        s.timeS = i * 0.001;
        for (int e = 0; e < 6; ++e)
            s.counts[static_cast<std::size_t>(e)]
                = static_cast<std::int16_t>(mean + ((i * 7 + e * 3) % 41) - 20);
        if (special >= 0)
            s.counts[static_cast<std::size_t>(special)] = static_cast<std::int16_t>(value(i));
    }
    return out;
}

} // namespace

class TstGaugeHealth : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void status_data()
    {
        QTest::addColumn<int>("element");
        QTest::addColumn<int>("kind");
        QTest::addColumn<GaugeStatus>("expected");
        QTest::addColumn<QString>("messagePart");
        QTest::newRow("ok") << 0 << 0 << GaugeStatus::Ok << QStringLiteral("element 1: ok");
        QTest::newRow("open bridge") << 2 << 1 << GaugeStatus::OpenBridge
                                     << QStringLiteral("element 3: open bridge");
        QTest::newRow("stuck positive")
            << 3 << 2 << GaugeStatus::StuckAtRail << QStringLiteral("element 4: stuck at the positive rail");
        QTest::newRow("stuck negative, not open")
            << 4 << 3 << GaugeStatus::StuckAtRail << QStringLiteral("element 5: stuck at the negative rail");
        QTest::newRow("saturated peaks")
            << 5 << 4 << GaugeStatus::Saturated << QStringLiteral("element 6: saturated in 20 of 200");
        QTest::newRow("clipped while moving at the rail")
            << 1 << 5 << GaugeStatus::Saturated << QStringLiteral("element 2: saturated");
    }

    void status()
    {
        QFETCH(int, element);
        QFETCH(int, kind);
        QFETCH(GaugeStatus, expected);
        QFETCH(QString, messagePart);
        auto value = [kind](int i) -> int {
            switch (kind) {
            case 1:
                return -32768;
            case 2:
                return 32767;
            case 3:
                return -32767;
            case 4:
                return i % 10 == 0 ? 32767 : 20000 + i; // overload peaks
            case 5:
                return 32767 - (i % 3) * 100; // at the rail a third of the time, moving
            default:
                return 500 + (i % 31);
            }
        };
        auto health = GaugeHealth::create({});
        QVERIFY(health.hasValue());
        const auto samples = window(element, value);
        const auto result = health->assess(samples);
        const auto &h = result[static_cast<std::size_t>(element)];
        QCOMPARE(h.status, expected);
        QVERIFY2(h.message.startsWith(messagePart), qPrintable(h.message));
        QCOMPARE(h.samples, 200);
        for (int e = 0; e < 6; ++e) {
            if (e != element)
                QCOMPARE(result[static_cast<std::size_t>(e)].status, GaugeStatus::Ok);
        }
    }

    void drift()
    {
        auto health = GaugeHealth::create({});
        QVERIFY(health.hasValue());
        const auto samples = window(
            -1, [](int) { return 0; }, 4000.0);
        GaugeHealth::Reference ref {};
        ref.fill(4000.0);
        ref[1] = 500.0; // element 2 read 500 counts unloaded at the reference: 3500 counts of drift
        auto result = health->assess(samples, ref);
        QCOMPARE(result[1].status, GaugeStatus::Drift);
        QVERIFY2(result[1].message.contains(QStringLiteral("drifted by 3500 counts")),
                 qPrintable(result[1].message));
        QCOMPARE(result[0].status, GaugeStatus::Ok);
        // Without an unloaded reference, a large reading is a load, not drift.
        result = health->assess(samples);
        QCOMPARE(result[1].status, GaugeStatus::Ok);
    }

    void tooFewSamples()
    {
        auto health = GaugeHealth::create({});
        QVERIFY(health.hasValue());
        auto samples = window(-1, [](int) { return 0; });
        samples.resize(5);
        const auto result = health->assess(samples);
        QCOMPARE(result[0].status, GaugeStatus::NoData);
        QCOMPARE(GaugeHealth::statusName(result[0].status), QStringLiteral("no data"));
    }

    void refused_data()
    {
        QTest::addColumn<int>("which");
        QTest::addColumn<QString>("field");
        QTest::newRow("margin") << 0 << QStringLiteral("railMarginCounts");
        QTest::newRow("open value") << 1 << QStringLiteral("openCircuitCounts");
        QTest::newRow("noise") << 2 << QStringLiteral("stuckMaxStdDevCounts");
        QTest::newRow("samples") << 3 << QStringLiteral("minSamples");
        QTest::newRow("drift") << 4 << QStringLiteral("driftLimitCounts");
    }

    void refused()
    {
        QFETCH(int, which);
        QFETCH(QString, field);
        GaugeHealth::Settings s;
        switch (which) {
        case 0:
            s.railMarginCounts = -1;
            break;
        case 1:
            s.openCircuitCounts = 40000;
            break;
        case 2:
            s.stuckMaxStdDevCounts = -0.1;
            break;
        case 3:
            s.minSamples = 1;
            break;
        default:
            s.driftLimitCounts = 0.0;
            break;
        }
        auto h = GaugeHealth::create(s);
        QVERIFY(!h.hasValue());
        QCOMPARE(h.error().field, field);
    }
};

QTEST_GUILESS_MAIN(TstGaugeHealth)
#include "tst_gaugehealth.moc"
