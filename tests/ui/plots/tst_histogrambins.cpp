#include "ui/plots/HistogramBins.h"

#include <QTest>

#include <limits>

using sc::ui::plots::HistogramBins;

/**
 * @brief Equal-width binning for histogram plots.
 */
class TestHistogramBins : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void compute_data();
    void compute();
    void fromDataRange();
};

void TestHistogramBins::compute_data()
{
    QTest::addColumn<QList<double>>("values");
    QTest::addColumn<int>("bins");
    QTest::addColumn<double>("min");
    QTest::addColumn<double>("max");
    QTest::addColumn<QList<double>>("edges");
    QTest::addColumn<QList<double>>("counts");

    const double nan = std::numeric_limits<double>::quiet_NaN();
    QTest::newRow("four bins") << QList<double> {0, 0.5, 1, 1.5, 2, 3.9, 4} << 4 << 0.0 << 4.0
                               << QList<double> {0, 1, 2, 3, 4} << QList<double> {2, 2, 1, 2};
    QTest::newRow("outside and NaN not counted") << QList<double> {-1, 0.2, nan, 5, 0.7} << 2 << 0.0 << 1.0
                                                 << QList<double> {0, 0.5, 1} << QList<double> {1, 1};
    QTest::newRow("no bins") << QList<double> {1, 2} << 0 << 0.0 << 1.0 << QList<double> {}
                             << QList<double> {};
    QTest::newRow("empty range") << QList<double> {1, 2} << 3 << 1.0 << 1.0 << QList<double> {}
                                 << QList<double> {};
}

void TestHistogramBins::compute()
{
    QFETCH(QList<double>, values);
    QFETCH(int, bins);
    QFETCH(double, min);
    QFETCH(double, max);
    QFETCH(QList<double>, edges);
    QFETCH(QList<double>, counts);
    const HistogramBins h = HistogramBins::compute(values, bins, min, max);
    QCOMPARE(h.edges, edges);
    QCOMPARE(h.counts, counts);
}

void TestHistogramBins::fromDataRange()
{
    const HistogramBins h = HistogramBins::compute({2, 4, 6, 10}, 2);
    QCOMPARE(h.edges, (QList<double> {2, 6, 10}));
    QCOMPARE(h.counts, (QList<double> {2, 2}));
    const HistogramBins single = HistogramBins::compute({3}, 1);
    QCOMPARE(single.edges, (QList<double> {2.5, 3.5}));
    QCOMPARE(single.counts, (QList<double> {1}));
    QVERIFY(HistogramBins::compute({}, 3).edges.isEmpty());
}

QTEST_MAIN(TestHistogramBins)
#include "tst_histogrambins.moc"
