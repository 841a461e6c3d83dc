#include "core/assembly/ProductionStatistics.h"

#include <QTest>

#include <cmath>

using sc::core::assembly::AssemblyResult;
using sc::core::assembly::ProductionStatistics;
using sc::core::learning::MoveOutcome;
using sc::core::learning::MoveRecord;

namespace {

AssemblyResult result(double cycleS, bool success, const QString &reason = {})
{
    AssemblyResult r;
    r.success = success;
    r.abortReason = reason;
    r.cycleTimeS = cycleS;
    return r;
}

MoveRecord move(MoveOutcome outcome)
{
    MoveRecord m;
    m.outcome = outcome;
    return m;
}

QStringList reasons(const QMap<QString, int> &map)
{
    QStringList out;
    for (auto it = map.cbegin(); it != map.cend(); ++it)
        out << QStringLiteral("%1=%2").arg(it.key()).arg(it.value());
    return out;
}

constexpr double kNone = -1.0; ///< "no value" in the _data table

double orNone(const std::optional<double> &v)
{
    return v ? *v : kNone;
}

} // namespace

/// The production counters: cycles, aborts by reason, cycle-time mean/σ/mean+3σ, first time through.
class TestProductionStatistics : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void empty()
    {
        const ProductionStatistics s;
        QCOMPARE(s.cycles(), 0);
        QCOMPARE(s.aborts(), 0);
        QVERIFY(!s.lastCycleTimeS());
        QVERIFY(!s.meanCycleTimeS());
        QVERIFY(!s.cycleTimeSigmaS());
        QVERIFY(!s.meanPlus3SigmaS());
        QVERIFY(!s.successRate());
        QVERIFY(!s.firstTimeThroughRate());
        QVERIFY(s.abortReasons().isEmpty());
    }

    void figures_data()
    {
        QTest::addColumn<QList<double>>("times");
        QTest::addColumn<QList<bool>>("success");
        QTest::addColumn<QStringList>("reason");
        QTest::addColumn<QList<int>>("retracts");
        QTest::addColumn<int>("aborts");
        QTest::addColumn<int>("ftt");
        QTest::addColumn<double>("last");
        QTest::addColumn<double>("mean");
        QTest::addColumn<double>("sigma");
        QTest::addColumn<double>("meanPlus3Sigma");
        QTest::addColumn<double>("fttRate");
        QTest::addColumn<QStringList>("abortReasons");

        // 10, 12, 14: mean 12, σ = sqrt((4 + 0 + 4) / 2) = 2, mean + 3σ = 18.
        QTest::newRow("three clean successes")
            << QList<double> {10, 12, 14} << QList<bool> {true, true, true} << QStringList {"", "", ""}
            << QList<int> {0, 0, 0} << 0 << 3 << 14.0 << 12.0 << 2.0 << 18.0 << 1.0 << QStringList {};
        // 20, 10, 30, 40: mean 25, Σd² = 25 + 225 + 25 + 225 = 500, σ = sqrt(500 / 3).
        // The second success had a jam restart (one retract): not first time through.
        QTest::newRow("mixed") << QList<double> {20, 10, 30, 40} << QList<bool> {true, true, false, false}
                               << QStringList {"", "", "second jam", "force limit"} << QList<int> {0, 1, 1, 1}
                               << 2 << 1 << 40.0 << 25.0 << std::sqrt(500.0 / 3.0)
                               << 25.0 + 3.0 * std::sqrt(500.0 / 3.0) << 0.25
                               << QStringList {"force limit=1", "second jam=1"};
        // One failure without a reason: no σ from one cycle.
        QTest::newRow("single unexplained abort")
            << QList<double> {7.5} << QList<bool> {false} << QStringList {"  "} << QList<int> {0} << 1 << 0
            << 7.5 << 7.5 << kNone << kNone << 0.0 << QStringList {"(no reason given)=1"};
        // Identical cycles: σ = 0, mean + 3σ = mean.
        QTest::newRow("identical cycles")
            << QList<double> {5, 5, 5} << QList<bool> {true, false, false}
            << QStringList {"", "second jam", "second jam"} << QList<int> {0, 2, 2} << 2 << 1 << 5.0 << 5.0
            << 0.0 << 5.0 << 1.0 / 3.0 << QStringList {"second jam=2"};
        // A success that still reports an abort reason is not first time through.
        QTest::newRow("success with a reason")
            << QList<double> {8, 4} << QList<bool> {true, true} << QStringList {"recovered", ""}
            << QList<int> {0, 0} << 0 << 1 << 4.0 << 6.0 << std::sqrt(8.0) << 6.0 + 3.0 * std::sqrt(8.0)
            << 0.5 << QStringList {};
    }

    void figures()
    {
        QFETCH(QList<double>, times);
        QFETCH(QList<bool>, success);
        QFETCH(QStringList, reason);
        QFETCH(QList<int>, retracts);
        QFETCH(int, aborts);
        QFETCH(int, ftt);
        QFETCH(double, last);
        QFETCH(double, mean);
        QFETCH(double, sigma);
        QFETCH(double, meanPlus3Sigma);
        QFETCH(double, fttRate);
        QFETCH(QStringList, abortReasons);

        ProductionStatistics s;
        for (int i = 0; i < times.size(); ++i)
            s.add(result(times[i], success[i], reason[i]), retracts[i]);
        QCOMPARE(s.cycles(), int(times.size()));
        QCOMPARE(s.aborts(), aborts);
        QCOMPARE(s.successes() + s.aborts(), s.cycles());
        QCOMPARE(s.firstTimeThrough(), ftt);
        QCOMPARE(orNone(s.lastCycleTimeS()), last);
        QCOMPARE(orNone(s.meanCycleTimeS()), mean);
        QCOMPARE(orNone(s.cycleTimeSigmaS()), sigma);
        QCOMPARE(orNone(s.meanPlus3SigmaS()), meanPlus3Sigma);
        QCOMPARE(orNone(s.firstTimeThroughRate()), fttRate);
        QCOMPARE(orNone(s.successRate()), double(s.successes()) / s.cycles());
        QCOMPARE(reasons(s.abortReasons()), abortReasons);
    }

    void retractsComeFromTheMovesOfTheAssemblyInProgress()
    {
        ProductionStatistics s;
        s.noteMove(move(MoveOutcome::Progressed));
        s.noteMove(move(MoveOutcome::Retracted)); // jam: retract and restart (§5.6)
        s.noteMove(move(MoveOutcome::Succeeded));
        QCOMPARE(s.currentRetracts(), 1);
        s.add(result(12.0, true));
        QCOMPARE(s.firstTimeThrough(), 0);
        QCOMPARE(s.currentRetracts(), 0); // the next assembly starts clean
        s.noteMove(move(MoveOutcome::Progressed));
        s.add(result(10.0, true));
        QCOMPARE(s.firstTimeThrough(), 1);
        // A stop mid-assembly: its retract must not leak into the next cycle.
        s.noteMove(move(MoveOutcome::Retracted));
        s.discardCurrent();
        s.add(result(9.0, true));
        QCOMPARE(s.firstTimeThrough(), 2);
        QCOMPARE(s.cycles(), 3);
        s.clear();
        QCOMPARE(s.cycles(), 0);
        QVERIFY(!s.meanCycleTimeS());
    }

    void longShiftKeepsPrecision()
    {
        // 10^5 cycles alternating 1000.1 / 1000.3 s: mean 1000.2, σ = 0.1·sqrt(n / (n − 1)).
        ProductionStatistics s;
        constexpr int n = 100000;
        for (int i = 0; i < n; ++i)
            s.add(result(i % 2 ? 1000.3 : 1000.1, true), 0);
        QVERIFY(std::abs(*s.meanCycleTimeS() - 1000.2) < 1e-9);
        QVERIFY(std::abs(*s.cycleTimeSigmaS() - 0.1 * std::sqrt(double(n) / (n - 1))) < 1e-9);
    }
};

QTEST_GUILESS_MAIN(TestProductionStatistics)
#include "tst_productionstatistics.moc"
