// App. G2's meshing simulation against the distribution its rules imply:
// P(0) = 1 - q1, P(k ≥ 1) = q1 · q2^(k-1) · (1 - q2), q = P(random(100) > T), T = round(100(1 - p)).
#include "core/sim/MeshingSimulation.h"

#include <QTest>

#include <cmath>

using namespace sc::core::sim;

class TestMeshSim : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void thresholdsAreTheListingsOnes()
    {
        // G2: `statum > 5` labelled 95 %, `statum > 30` labelled 70 %, `> 40` (second listing) 60 %.
        QCOMPARE(MeshingSimulation::threshold(0.95), 5);
        QCOMPARE(MeshingSimulation::threshold(0.70), 30);
        QCOMPARE(MeshingSimulation::threshold(0.60), 40);
        QCOMPARE(MeshingSimulation::effectiveNotMesh(0.95), 0.94);
        QCOMPARE(MeshingSimulation::effectiveNotMesh(0.70), 0.69);
        QCOMPARE(MeshingSimulation::effectiveNotMesh(0.0), 0.0);
        double total = 0.0;
        for (int k = 0; k < 400; ++k)
            total += MeshingSimulation::probability(k, 0.95, 0.70);
        QVERIFY(std::abs(total - 1.0) < 1e-12);
    }

    void followsTheImpliedDistribution_data()
    {
        QTest::addColumn<double>("p1");
        QTest::addColumn<double>("p2");
        QTest::addColumn<bool>("ccw");
        // Fig. 7.2's trials 1, 4, 7, 11 and 14, and two corners.
        QTest::newRow("trial 1") << 0.95 << 0.70 << false;
        QTest::newRow("trial 4") << 0.70 << 0.70 << false;
        QTest::newRow("trial 7") << 0.70 << 0.95 << false;
        QTest::newRow("trial 11") << 0.70 << 0.70 << true;
        QTest::newRow("trial 14") << 0.95 << 0.70 << true;
        QTest::newRow("always meshes") << 0.0 << 0.5 << false;
        QTest::newRow("first never meshes") << 1.0 << 0.2 << false;
    }
    void followsTheImpliedDistribution()
    {
        QFETCH(double, p1);
        QFETCH(double, p2);
        QFETCH(bool, ccw);
        MeshingSimulation::Settings s;
        s.pNotMeshFirst = p1;
        s.pNotMeshSecond = p2;
        s.attempts = 200000;
        s.direction
            = ccw ? MeshingSimulation::Direction::CounterClockwise : MeshingSimulation::Direction::Clockwise;
        s.seed = 2026;
        auto sim = MeshingSimulation::create(s);
        QVERIFY(sim.hasValue());
        const auto r = sim->run();
        std::int64_t total = 0;
        for (auto n : r.histogram)
            total += n;
        QCOMPARE(total, s.attempts);

        // Pearson χ² over bins with an expected count ≥ 5 (the tail pooled into one bin).
        double chi2 = 0.0;
        int bins = 0;
        double tailExpected = 0.0, tailObserved = 0.0;
        double expectedMean = 0.0;
        for (int k = 0; k < 2000; ++k) {
            const double pk = MeshingSimulation::probability(k, p1, p2);
            expectedMean += k * pk;
            const double e = pk * s.attempts;
            const double o = k < int(r.histogram.size()) ? double(r.histogram[std::size_t(k)]) : 0.0;
            if (e >= 5.0) {
                chi2 += (o - e) * (o - e) / e;
                ++bins;
            } else {
                tailExpected += e;
                tailObserved += o;
            }
        }
        if (tailExpected >= 5.0) {
            chi2 += (tailObserved - tailExpected) * (tailObserved - tailExpected) / tailExpected;
            ++bins;
        } else {
            QVERIFY(tailObserved <= 5.0 + 5.0 * std::sqrt(tailExpected + 1.0));
        }
        // χ² critical value at p = 0.001 for df = bins - 1 (Wilson–Hilferty approximation).
        const double df = std::max(1, bins - 1);
        const double z = 3.090;
        const double critical = df * std::pow(1.0 - 2.0 / (9.0 * df) + z * std::sqrt(2.0 / (9.0 * df)), 3.0);
        QVERIFY2(chi2 < critical,
                 qPrintable(QStringLiteral("chi2 %1 >= %2 (df %3)").arg(chi2).arg(critical).arg(df)));
        QVERIFY(std::abs(r.meanDeg - expectedMean) < 0.05 + 0.02 * expectedMean);
    }

    void oneSeedGivesOneHistogram()
    {
        MeshingSimulation::Settings s;
        s.attempts = 5000;
        s.seed = 9;
        const auto a = MeshingSimulation::create(s)->run();
        QCOMPARE(MeshingSimulation::create(s)->run().histogram, a.histogram);
        s.seed = 10;
        QVERIFY(MeshingSimulation::create(s)->run().histogram != a.histogram);
    }

    void refusesBadSettings_data()
    {
        QTest::addColumn<double>("p1");
        QTest::addColumn<double>("p2");
        QTest::addColumn<qint64>("attempts");
        QTest::addColumn<QString>("field");
        QTest::newRow("p1 > 1") << 1.5 << 0.7 << qint64(10) << QStringLiteral("p-first");
        QTest::newRow("p2 < 0") << 0.9 << -0.1 << qint64(10) << QStringLiteral("p-second");
        QTest::newRow("p1 NaN") << std::nan("") << 0.7 << qint64(10) << QStringLiteral("p-first");
        QTest::newRow("no attempts") << 0.9 << 0.7 << qint64(0) << QStringLiteral("attempts");
    }
    void refusesBadSettings()
    {
        QFETCH(double, p1);
        QFETCH(double, p2);
        QFETCH(qint64, attempts);
        QFETCH(QString, field);
        MeshingSimulation::Settings s;
        s.pNotMeshFirst = p1;
        s.pNotMeshSecond = p2;
        s.attempts = attempts;
        auto sim = MeshingSimulation::create(s);
        QVERIFY(!sim.hasValue());
        QCOMPARE(sim.error().field, field);
    }
};

QTEST_GUILESS_MAIN(TestMeshSim)
#include "tst_meshsim.moc"
