// Assembled-sensor check on synthetic sets with a known answer, the least-squares 6×6 fit, and
// the loading-set reader's refusals.
#include "calibration/AssembledCheck.h"
#include "calibration/LoadingSetGenerator.h"
#include "calibration/LoadingSetReader.h"

#include <QTest>

#include <cmath>

using namespace sc::calibration;

namespace {

/// Version-2 geometry with ideal element fits (0.01 V/N, zero intercept).
CalibrationDocument idealCalibration()
{
    CalibrationDocument doc;
    auto g = SensorGeometry::fromJsonFile(
        QStringLiteral(SPLINECELL_SOURCE_DIR "/calibration/data/sensor_v2_geometry.json"));
    doc.geometry = *g;
    doc.couplingMatrix = CouplingMatrix::fromGeometry(*g).matrix();
    for (int e = 1; e <= 6; ++e) {
        ElementFit f;
        f.element = e;
        f.slopeVPerN = 0.01;
        f.interceptV = 0.0;
        f.withinTolerance = true;
        doc.elements.push_back(f);
    }
    return doc;
}

LoadingSet generated(const CalibrationDocument &doc, double noise)
{
    LoadingSetGenerator::Options o;
    o.noiseV = noise;
    return *LoadingSetGenerator::generate(doc, o);
}

} // namespace

class TstAssembledCheck : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void exactSetHasNoErrorAndFitsTheGeometricMatrix()
    {
        const CalibrationDocument doc = idealCalibration();
        const LoadingSet set = generated(doc, 0.0);
        QCOMPARE(set.cases.size(), std::size_t(60));
        auto r = AssembledCheck::run(set, doc);
        QVERIFY2(r.hasValue(), qPrintable(r ? QString() : r.error().toString()));
        for (std::size_t a = 0; a < 6; ++a) {
            QVERIFY(r->maxErrorPctFs[a] < 1e-9);
            QVERIFY(!std::isnan(r->crossTalkPctFs[a][a])); // every axis is the dominant one somewhere
        }
        QVERIFY(r->fitted.possible);
        QCOMPARE(r->fitted.rank, 7);
        QVERIFY(r->fitted.relativeDifference < 1e-9);
        // Geometric C = M · diag(1/s) = 100 M.
        QVERIFY((r->fitted.geometric - 100.0 * *doc.couplingMatrix).norm() < 1e-9);
    }

    void knownGainErrorGivesKnownCrossTalk()
    {
        // Element 3's amplifier reads 2 % high: for a pure +Fz load F, element 3 carries
        // F·M⁻¹(3, Fz), so the error is ΔW = C(:,3) · 0.02 · 0.01 · f3 — computed independently here.
        const CalibrationDocument doc = idealCalibration();
        LoadingSet set;
        LoadCase c;
        c.magnitudeN = 500.0;
        c.direction = Eigen::Vector3d::UnitZ();
        const CouplingMatrix m(*doc.couplingMatrix);
        const Vector6 f = *m.elementForcesFromWrench(c.applied());
        for (int e = 0; e < 6; ++e)
            c.volts[static_cast<std::size_t>(e)] = 0.01 * f(e) * (e == 2 ? 1.02 : 1.0);
        set.cases.push_back(c);
        auto r = AssembledCheck::run(set, doc);
        QVERIFY(r.hasValue());
        const AxisValues fs = *m.axisRange(247.0);
        const Vector6 dw = m.matrix().col(2) * 0.02 * f(2);
        QCOMPARE(r->cases[0].dominantAxis, 2);
        for (std::size_t a = 0; a < 6; ++a) {
            const double expected = 100.0 * std::abs(dw(static_cast<Eigen::Index>(a))) / fs[a];
            QVERIFY2(
                std::abs(r->crossTalkPctFs[2][a] - expected) < 1e-9,
                qPrintable(QStringLiteral("%1 %2 %3").arg(a).arg(r->crossTalkPctFs[2][a]).arg(expected)));
        }
        QVERIFY(std::isnan(r->crossTalkPctFs[0][0])); // no case loads Fx
        QVERIFY(!r->fitted.possible);
        QVERIFY(r->fitted.reason.contains(QStringLiteral("not enough")));
    }

    void noisySetFitsWithinNoise()
    {
        const CalibrationDocument doc = idealCalibration();
        const LoadingSet set = generated(doc, 0.001);
        auto r = AssembledCheck::run(set, doc);
        QVERIFY(r.hasValue());
        QVERIFY(r->fitted.possible);
        QVERIFY(r->fitted.relativeDifference > 0.0);
        QVERIFY(r->fitted.relativeDifference < 0.01);
        for (std::size_t a = 0; a < 6; ++a)
            QVERIFY(r->maxErrorPctFs[a] < 0.5);
        // Same seed, same set.
        const LoadingSet again = generated(doc, 0.001);
        QCOMPARE(again.cases[17].volts, set.cases[17].volts);
    }

    void poorSetIsSaidToBePoor()
    {
        const CalibrationDocument doc = idealCalibration();
        LoadingSet set;
        const CouplingMatrix m(*doc.couplingMatrix);
        for (int k = 1; k <= 20; ++k) { // only Fz through the origin: rank 2 of 7
            LoadCase c;
            c.magnitudeN = 20.0 * k;
            const Vector6 f = *m.elementForcesFromWrench(c.applied());
            for (int e = 0; e < 6; ++e)
                c.volts[static_cast<std::size_t>(e)] = 0.01 * f(e);
            set.cases.push_back(c);
        }
        auto r = AssembledCheck::run(set, doc);
        QVERIFY(r.hasValue());
        QVERIFY(!r->fitted.possible);
        QVERIFY(r->fitted.rank < 7);
        QVERIFY2(r->fitted.reason.contains(QStringLiteral("rank")), qPrintable(r->fitted.reason));
    }

    void needsAConvertingCalibration()
    {
        CalibrationDocument empty;
        LoadingSet set;
        set.cases.push_back(LoadCase {});
        QVERIFY(!AssembledCheck::run(set, empty).hasValue());
    }

    void csvRoundTripAndShippedSet()
    {
        const CalibrationDocument doc = idealCalibration();
        const LoadingSet set = generated(doc, 0.0005);
        auto back = LoadingSetReader::parse(LoadingSetReader::toCsv(set, QStringLiteral("test")),
                                            QStringLiteral("rt.csv"));
        QVERIFY2(back.hasValue(), qPrintable(back ? QString() : back.error().toString()));
        QCOMPARE(back->cases.size(), set.cases.size());
        QVERIFY((back->cases[5].applied().toEigen() - set.cases[5].applied().toEigen()).norm() < 1e-6);

        const QString d = QStringLiteral(SPLINECELL_SOURCE_DIR "/calibration/data/");
        auto shipped = LoadingSetReader::readFile(d + "sensor_v2_loading_set.csv");
        QVERIFY(shipped.hasValue());
        auto cal = CalibrationDocument::loadFile(d + "sensor_v2_calibration.json");
        QVERIFY(cal.hasValue());
        auto r = AssembledCheck::run(*shipped, *cal);
        QVERIFY(r.hasValue());
        QVERIFY(r->fitted.possible);
        for (std::size_t a = 0; a < 6; ++a)
            QVERIFY(r->maxErrorPctFs[a] < 0.1); // generated with 0.5 mV noise from the same calibration
    }

    void readerRefuses_data()
    {
        QTest::addColumn<QString>("text");
        QTest::addColumn<int>("line");
        QTest::addColumn<QString>("field");
        const QString h = QStringLiteral(
            "load_N,dir_x,dir_y,dir_z,point_x_mm,point_y_mm,point_z_mm,element_1_V,element_2_V,"
            "element_3_V,element_4_V,element_5_V,element_6_V\n");
        const QString row = QStringLiteral("10,0,0,1,0,0,0,0.1,0.1,0.1,0.1,0.1,0.1\n");
        QTest::newRow("no element 6")
            << QString(h).replace(QStringLiteral(",element_6_V"), QString()) << 1 << "element_6_V";
        QTest::newRow("no dir_y") << QString(h).replace(QStringLiteral("dir_y,"), QString()) << 1 << "dir_y";
        QTest::newRow("point unit") << QString(h).replace(QStringLiteral("point_x_mm"),
                                                          QStringLiteral("point_x_ft"))
                                    << 1 << "point_x_ft";
        QTest::newRow("mixed point units")
            << QString(h).replace(QStringLiteral("point_y_mm"), QStringLiteral("point_y_m")) << 1
            << "point_y_m";
        QTest::newRow("load unit") << QString(h).replace(QStringLiteral("load_N"),
                                                         QStringLiteral("load_stone"))
                                   << 1 << "load_stone";
        QTest::newRow("zero direction") << h + "10,0,0,0,0,0,0,0.1,0.1,0.1,0.1,0.1,0.1\n" << 2 << "dir_x";
        QTest::newRow("non-number") << h + "10,0,0,1,0,0,0,0.1,x,0.1,0.1,0.1,0.1\n" << 2 << "element_2_V";
        QTest::newRow("NaN") << h + "nan,0,0,1,0,0,0,0.1,0.1,0.1,0.1,0.1,0.1\n" << 2 << "load_N";
        QTest::newRow("duplicate") << h + row + row << 3 << "load_N";
        QTest::newRow("short row") << h + "10,0,0,1\n" << 2 << "point_x_mm";
        QTest::newRow("no cases") << h << 1 << "";
    }
    void readerRefuses()
    {
        QFETCH(QString, text);
        QFETCH(int, line);
        QFETCH(QString, field);
        auto set = LoadingSetReader::parse(text, QStringLiteral("load.csv"));
        QVERIFY(!set.hasValue());
        QCOMPARE(set.error().file, QStringLiteral("load.csv"));
        QCOMPARE(set.error().line, line);
        QCOMPARE(set.error().field, field);
    }
};

QTEST_GUILESS_MAIN(TstAssembledCheck)
#include "tst_assembledcheck.moc"
