#include "core/learning/Discretiser.h"
#include "core/learning/TuningProfile.h"

#include <QTest>

#include <limits>

using namespace sc::core::learning;
using sc::calibration::Wrench;

/// Wrench → levels with the thesis' default edges, including the three readings §6.7 quotes.
class TestDiscretiser : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void level_data()
    {
        QTest::addColumn<int>("axis");
        QTest::addColumn<double>("reading");
        QTest::addColumn<int>("level");
        // §6.7: "if the robot senses −10 N in Z axis, the discretised force value will be 2"
        QTest::newRow("thesis Fz -10 N -> 2") << 2 << -10.0 << -2;
        // §6.7: "force in Z for a particular step was 8 Newtons, a value of 0 is assigned"
        QTest::newRow("thesis Fz +8 N -> 0") << 2 << 8.0 << 0;
        // §6.7: "for a moment of −0.15 N-m in Z axis a value of 4 was assigned"
        QTest::newRow("thesis Mz -0.15 N·m -> 4") << 5 << -0.15 << -4;
        QTest::newRow("zero") << 0 << 0.0 << 0;
        QTest::newRow("negative zero") << 0 << -0.0 << 0;
        QTest::newRow("Fx below first edge") << 0 << 0.999 << 0;
        QTest::newRow("Fx on first edge takes upper level") << 0 << 1.0 << 1;
        QTest::newRow("Fx -3.9") << 0 << -3.9 << -1;
        QTest::newRow("Fx on the threshold") << 0 << 10.0 << 5;
        QTest::newRow("Fx far beyond the range") << 0 << 1e6 << 5;
        QTest::newRow("Fy -7") << 1 << -7.0 << -3;
        QTest::newRow("Fz -24.99") << 2 << -24.99 << -4;
        QTest::newRow("Fz -30 threshold") << 2 << -30.0 << -5;
        QTest::newRow("Fz +10 threshold") << 2 << 10.0 << 1;
        QTest::newRow("Mx 0.25") << 3 << 0.25 << 2;
        QTest::newRow("My 0.06: a face contact at 10 N shows") << 4 << 0.06 << 1;
        QTest::newRow("My -0.5") << 4 << -0.5 << -5;
        QTest::newRow("Mz 0.07") << 5 << 0.07 << 2;
        QTest::newRow("NaN reads as the worst level") << 0 << std::numeric_limits<double>::quiet_NaN() << 5;
        QTest::newRow("-inf") << 2 << -std::numeric_limits<double>::infinity() << -5;
    }
    void level()
    {
        QFETCH(int, axis);
        QFETCH(double, reading);
        QFETCH(int, level);
        const TuningProfile p;
        QCOMPARE(Discretiser::level(reading, p.edges[static_cast<std::size_t>(axis)]), level);
    }

    void wrenchToState()
    {
        const Discretiser d {TuningProfile {}};
        Wrench w;
        w.v = {3.0, -9.0, -16.0, 0.04, -0.31, 0.2};
        const State s = d.discretise(w, TaskPhase::Insertion);
        QCOMPARE(s.phase, TaskPhase::Insertion);
        const std::array<std::int8_t, kAxes> expected {1, -4, -3, 0, -3, 5};
        QCOMPARE(s.levels, expected);
    }

    void customEdges()
    {
        AxisEdges e {{1, 2, 3, 4, 5}, {0.5, 1, 1.5, 2, 2.5}};
        QCOMPARE(Discretiser::level(1.2, e), 2);
        QCOMPARE(Discretiser::level(-1.2, e), -1);
    }
};

QTEST_GUILESS_MAIN(TestDiscretiser)
#include "tst_discretiser.moc"
