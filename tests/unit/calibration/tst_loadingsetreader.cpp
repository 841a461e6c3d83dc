// Loading-set reader: values too large for the arithmetic are either handled exactly (any
// finite direction) or refused by the documented bounds, naming file, line and column.
#include "calibration/LoadingSetReader.h"

#include <QTest>

#include <cmath>

using namespace sc::calibration;

namespace {

const QString kHeader
    = QStringLiteral("load_%1,dir_x,dir_y,dir_z,point_x_%2,point_y_%2,point_z_%2,element_1_V,element_2_V,"
                     "element_3_V,element_4_V,element_5_V,element_6_V\n");

QString header(const QString &loadUnit = QStringLiteral("N"),
               const QString &lengthUnit = QStringLiteral("mm"))
{
    return kHeader.arg(loadUnit, lengthUnit);
}

} // namespace

class TstLoadingSetReader : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void normalisesAnyFiniteDirection_data()
    {
        QTest::addColumn<QString>("direction");
        QTest::addColumn<double>("x");
        QTest::addColumn<double>("y");
        QTest::addColumn<double>("z");
        const double h = std::sqrt(0.5);
        QTest::newRow("unit") << "0,0,1" << 0.0 << 0.0 << 1.0;
        QTest::newRow("1e200 (squared norm overflows)") << "1e200,0,0" << 1.0 << 0.0 << 0.0;
        QTest::newRow("two huge components") << "1e300,-1e300,0" << h << -h << 0.0;
        QTest::newRow("largest double") << "0,1.7976931348623157e308,1.7976931348623157e308" << 0.0 << h << h;
        QTest::newRow("tiny (squared norm underflows)") << "0,0,-1e-200" << 0.0 << 0.0 << -1.0;
    }
    void normalisesAnyFiniteDirection()
    {
        QFETCH(QString, direction);
        QFETCH(double, x);
        QFETCH(double, y);
        QFETCH(double, z);
        auto set = LoadingSetReader::parse(
            header() + QStringLiteral("10,%1,0,0,0,0.1,0.2,0.3,0.4,0.5,0.6\n").arg(direction),
            QStringLiteral("big.csv"));
        QVERIFY2(set.hasValue(), qPrintable(set ? QString() : set.error().toString()));
        const Eigen::Vector3d u = set->cases.at(0).direction;
        QVERIFY(u.allFinite());
        QVERIFY(std::abs(u.norm() - 1.0) < 1e-12);
        QVERIFY(std::abs(u.x() - x) < 1e-12);
        QVERIFY(std::abs(u.y() - y) < 1e-12);
        QVERIFY(std::abs(u.z() - z) < 1e-12);
        QVERIFY(set->cases.at(0).applied().v[0] == 10.0 * u.x());
    }

    void acceptsTheBounds()
    {
        // Exactly at the bounds is still accepted (the bounds are inclusive).
        const QString row = QStringLiteral("%1,0,0,1,%2,0,0,%3,0,0,0,0,0\n")
                                .arg(LoadingSetReader::kMaxLoadN, 0, 'g', 17)
                                .arg(LoadingSetReader::kMaxPointM, 0, 'g', 17)
                                .arg(LoadingSetReader::kMaxVolts, 0, 'g', 17);
        auto set = LoadingSetReader::parse(header(QStringLiteral("N"), QStringLiteral("m")) + row,
                                           QStringLiteral("edge.csv"));
        QVERIFY2(set.hasValue(), qPrintable(set ? QString() : set.error().toString()));
        QVERIFY(set->cases.at(0).applied().v[4]
                == -LoadingSetReader::kMaxLoadN * LoadingSetReader::kMaxPointM);
    }

    void refusesOutOfBounds_data()
    {
        QTest::addColumn<QString>("loadUnit");
        QTest::addColumn<QString>("row");
        QTest::addColumn<QString>("field");
        QTest::addColumn<QString>("message");
        QTest::newRow("load 1e200 N") << "N"
                                      << "1e200,0,0,1,0,0,0,0,0,0,0,0,0"
                                      << "load_N"
                                      << "beyond";
        QTest::newRow("negative load") << "N"
                                       << "-2e9,0,0,1,0,0,0,0,0,0,0,0,0"
                                       << "load_N"
                                       << "beyond";
        // 1e308 kgf is finite as typed and infinite in newtons.
        QTest::newRow("1e308 kgf overflows in N") << "kgf"
                                                  << "1e308,0,0,1,0,0,0,0,0,0,0,0,0"
                                                  << "load_kgf"
                                                  << "beyond";
        QTest::newRow("point 1e200 mm") << "N"
                                        << "10,0,0,1,0,1e200,0,0,0,0,0,0,0"
                                        << "point_y_mm"
                                        << "beyond";
        QTest::newRow("point 2 km") << "N"
                                    << "10,0,0,1,0,0,2e6,0,0,0,0,0,0"
                                    << "point_z_mm"
                                    << "beyond";
        QTest::newRow("volts 1e200") << "N"
                                     << "10,0,0,1,0,0,0,0,0,0,1e200,0,0"
                                     << "element_4_V"
                                     << "beyond";
        QTest::newRow("volts -1e4") << "N"
                                    << "10,0,0,1,0,0,0,0,0,0,0,0,-1e4"
                                    << "element_6_V"
                                    << "beyond";
        QTest::newRow("zero direction") << "N"
                                        << "10,0,0,0,0,0,0,0,0,0,0,0,0"
                                        << "dir_x"
                                        << "zero vector";
        QTest::newRow("overflowing number") << "N"
                                            << "10,1e400,0,0,0,0,0,0,0,0,0,0,0"
                                            << "dir_x"
                                            << "not a";
    }
    void refusesOutOfBounds()
    {
        QFETCH(QString, loadUnit);
        QFETCH(QString, row);
        QFETCH(QString, field);
        QFETCH(QString, message);
        // A good first case, so the bad one is on line 3.
        const QString text = header(loadUnit) + QStringLiteral("10,0,0,1,0,0,0,0.1,0.2,0.3,0.4,0.5,0.6\n")
            + row + QLatin1Char('\n');
        auto set = LoadingSetReader::parse(text, QStringLiteral("bad.csv"));
        QVERIFY(!set.hasValue());
        QCOMPARE(set.error().file, QStringLiteral("bad.csv"));
        QCOMPARE(set.error().line, 3);
        QCOMPARE(set.error().field, field);
        QVERIFY2(set.error().message.contains(message), qPrintable(set.error().toString()));
    }
};

QTEST_GUILESS_MAIN(TstLoadingSetReader)
#include "tst_loadingsetreader.moc"
