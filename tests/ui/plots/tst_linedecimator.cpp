#include "ui/plots/LineDecimator.h"

#include <QTest>

#include <cmath>
#include <limits>

using sc::ui::plots::LineDecimator;

namespace {

/// Points at x = 0, 1, 2, … with the given y values.
QList<QPointF> atIndex(const QList<double> &ys)
{
    QList<QPointF> out;
    for (qsizetype i = 0; i < ys.size(); ++i)
        out << QPointF(double(i), ys[i]);
    return out;
}

} // namespace

/**
 * @brief Exact outputs of the min/max decimation for small inputs.
 */
class TestLineDecimator : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void minMax_data();
    void minMax();
    void spikeSurvivesLongSeries();
    void sortedCheck();
};

void TestLineDecimator::minMax_data()
{
    QTest::addColumn<QList<QPointF>>("input");
    QTest::addColumn<double>("xMin");
    QTest::addColumn<double>("xMax");
    QTest::addColumn<int>("columns");
    QTest::addColumn<QList<QPointF>>("expected");

    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();

    QTest::newRow("empty") << QList<QPointF> {} << 0.0 << 1.0 << 10 << QList<QPointF> {};
    QTest::newRow("few points kept as they are")
        << atIndex({3, 1, 2}) << 0.0 << 2.0 << 2 << atIndex({3, 1, 2});
    QTest::newRow("two columns, min and max in order")
        << atIndex({0, 5, 1, -3, 2, 4, 4, 9, 0, 1}) << 0.0 << 10.0 << 2
        << QList<QPointF> {{1, 5}, {3, -3}, {7, 9}, {8, 0}};
    QTest::newRow("flat column gives one point")
        << atIndex({2, 2, 2, 2, 2, 7, 1, 3}) << 0.0 << 8.0 << 2 << QList<QPointF> {{0, 2}, {5, 7}, {6, 1}};
    QTest::newRow("x equal to xMax is in the last column")
        << atIndex({0, 1, 0, 1, 9}) << 0.0 << 4.0 << 2 << QList<QPointF> {{0, 0}, {1, 1}, {2, 0}, {4, 9}};
    QTest::newRow("points outside the range form edge buckets")
        << QList<QPointF> {{-3, 1}, {-2, 8}, {-1, 0}, {0, 4}, {1, 6}, {2, 5}, {3, 5}, {5, 2}, {6, 7}} << 0.0
        << 4.0 << 2 << QList<QPointF> {{-2, 8}, {-1, 0}, {0, 4}, {1, 6}, {2, 5}, {5, 2}, {6, 7}};
    QTest::newRow("non-finite points are dropped") << QList<QPointF> {{0, 1}, {1, nan}, {2, 3}, {inf, 1}}
                                                   << 0.0 << 10.0 << 5 << QList<QPointF> {{0, 1}, {2, 3}};
    QTest::newRow("unsorted x is not decimated")
        << QList<QPointF> {{0, 1}, {2, 3}, {1, 2}, {3, 0}, {4, 4}} << 0.0 << 4.0 << 1
        << QList<QPointF> {{0, 1}, {2, 3}, {1, 2}, {3, 0}, {4, 4}};
    QTest::newRow("zero columns: unchanged")
        << atIndex({1, 2, 3, 4, 5}) << 0.0 << 4.0 << 0 << atIndex({1, 2, 3, 4, 5});
    QTest::newRow("empty range: unchanged")
        << atIndex({1, 2, 3, 4, 5}) << 2.0 << 2.0 << 1 << atIndex({1, 2, 3, 4, 5});
}

void TestLineDecimator::minMax()
{
    QFETCH(QList<QPointF>, input);
    QFETCH(double, xMin);
    QFETCH(double, xMax);
    QFETCH(int, columns);
    QFETCH(QList<QPointF>, expected);
    QCOMPARE(LineDecimator::minMax(input, xMin, xMax, columns), expected);
}

void TestLineDecimator::spikeSurvivesLongSeries()
{
    // 100 000 samples of a small sine with one single-sample spike, onto 500 columns.
    QList<QPointF> points;
    constexpr int kCount = 100000;
    constexpr int kSpikeAt = 61234;
    for (int i = 0; i < kCount; ++i)
        points << QPointF(i * 1e-3, i == kSpikeAt ? 50.0 : 0.1 * std::sin(i * 0.01));
    const QList<QPointF> out = LineDecimator::minMax(points, 0.0, kCount * 1e-3, 500);
    QVERIFY(out.size() <= 1000);
    QVERIFY(out.size() >= 500);
    QVERIFY(out.contains(points[kSpikeAt]));
    QVERIFY(LineDecimator::isSortedByX(out));
    QCOMPARE(out.first(), points.first());
}

void TestLineDecimator::sortedCheck()
{
    QVERIFY(LineDecimator::isSortedByX({}));
    QVERIFY(LineDecimator::isSortedByX({{0, 0}, {0, 1}, {2, 0}}));
    QVERIFY(!LineDecimator::isSortedByX({{0, 0}, {2, 1}, {1, 0}}));
}

QTEST_MAIN(TestLineDecimator)
#include "tst_linedecimator.moc"
