#include "core/learning/LevelWeights.h"
#include "core/learning/TuningProfile.h"

#include <QTest>

#include <cmath>

using namespace sc::core::learning;

/// E = sqrt(Σ w(l)·l²) and the success rule (§6.7), hand-computed with the default weights
/// 1.0, 0.9, 0.8, 0.7, 0.6, 0.5 (w·l² = 0, 0.9, 3.2, 6.3, 9.6, 12.5).
class TestEvaluation : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void evaluate_data()
    {
        QTest::addColumn<QList<int>>("levels");
        QTest::addColumn<double>("e");
        QTest::newRow("quiet") << QList<int> {0, 0, 0, 0, 0, 0} << 0.0;
        QTest::newRow("Fx+1") << QList<int> {1, 0, 0, 0, 0, 0} << std::sqrt(0.9);
        QTest::newRow("Fx-1 same as +1") << QList<int> {-1, 0, 0, 0, 0, 0} << std::sqrt(0.9);
        QTest::newRow("Fz-2 My+1") << QList<int> {0, 0, -2, 0, 1, 0} << std::sqrt(4.1);
        QTest::newRow("Fx-3 Fy+4") << QList<int> {-3, 4, 0, 0, 0, 0} << std::sqrt(15.9);
        QTest::newRow("all 5") << QList<int> {5, -5, 5, -5, 5, -5} << std::sqrt(75.0);
        QTest::newRow("1..5 and 0") << QList<int> {1, 2, 3, 4, 5, 0}
                                    << std::sqrt(0.9 + 3.2 + 6.3 + 9.6 + 12.5);
    }
    void evaluate()
    {
        QFETCH(QList<int>, levels);
        QFETCH(double, e);
        State s;
        for (int i = 0; i < kAxes; ++i)
            s.levels[static_cast<std::size_t>(i)] = static_cast<std::int8_t>(levels[i]);
        const LevelWeights w {TuningProfile {}};
        QVERIFY2(std::fabs(w.evaluate(s) - e) < 1e-12, qPrintable(QString::number(w.evaluate(s), 'g', 17)));
    }

    void weights_data()
    {
        QTest::addColumn<int>("level");
        QTest::addColumn<double>("weight");
        QTest::addColumn<double>("share");
        QTest::newRow("0") << 0 << 1.0 << 0.0;
        QTest::newRow("1") << 1 << 0.9 << 0.9;
        QTest::newRow("-2") << -2 << 0.8 << 3.2;
        QTest::newRow("3") << 3 << 0.7 << 6.3;
        QTest::newRow("4") << 4 << 0.6 << 9.6;
        QTest::newRow("-5") << -5 << 0.5 << 12.5;
    }
    void weights()
    {
        QFETCH(int, level);
        QFETCH(double, weight);
        QFETCH(double, share);
        const LevelWeights w {TuningProfile {}};
        QCOMPARE(w.weight(level), weight);
        QVERIFY(std::fabs(w.weightedComponent(level) - share) < 1e-12);
    }

    void successRule_data()
    {
        QTest::addColumn<double>("before");
        QTest::addColumn<double>("after");
        QTest::addColumn<bool>("success");
        QTest::newRow("lower") << 3.0 << 2.0 << true;
        QTest::newRow("equal is a failure") << 2.0 << 2.0 << false;
        QTest::newRow("higher") << 2.0 << 3.0 << false;
        QTest::newRow("to zero") << 0.9486 << 0.0 << true;
        QTest::newRow("zero stays zero") << 0.0 << 0.0 << false;
    }
    void successRule()
    {
        QFETCH(double, before);
        QFETCH(double, after);
        QFETCH(bool, success);
        QCOMPARE(LevelWeights::succeeded(before, after), success);
    }

    void higherLevelNeverEvaluatesLower()
    {
        // With valid weights, raising any one level raises E (so the success rule means "less force").
        const LevelWeights w {TuningProfile {}};
        for (int l = 1; l <= kMaxLevel; ++l)
            QVERIFY(w.weightedComponent(l) > w.weightedComponent(l - 1));
    }
};

QTEST_GUILESS_MAIN(TestEvaluation)
#include "tst_evaluation.moc"
