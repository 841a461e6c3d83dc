// Geometry → coupling matrix (App. A): generic construction equals the closed form A50, and the
// axis range and resolution reproduce Tables II, IIA and III.
#include "calibration/CouplingMatrix.h"
#include "calibration/SensorGeometry.h"
#include "calibration/Units.h"

#include <QJsonDocument>
#include <QTest>

#include <Eigen/Geometry>

#include <cmath>

using namespace sc::calibration;

namespace {

ThesisGeometryParameters params(double r, double h, double d, double l, double angle)
{
    return {units::mm(r), units::mm(h), units::mm(d), units::mm(l), units::deg(angle)};
}

const QString kData = QStringLiteral(SPLINECELL_SOURCE_DIR "/calibration/data/");

bool near(double a, double b, double relTol)
{
    return std::abs(a - b) <= relTol * std::abs(b);
}

} // namespace

class TstCouplingMatrix : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void genericEqualsA50_data()
    {
        QTest::addColumn<QString>("file");
        QTest::addColumn<double>("r");
        QTest::addColumn<double>("h");
        QTest::addColumn<double>("d");
        QTest::addColumn<double>("l");
        QTest::addColumn<double>("angle");
        QTest::newRow("version 1, Table I")
            << "sensor_v1_geometry.json" << 41.0 << 99.4 << 7.5 << 103.0 << 74.8;
        QTest::newRow("version 2, Table IA")
            << "sensor_v2_geometry.json" << 38.0 << 34.6 << 9.0 << 40.0 << 60.0;
    }
    void genericEqualsA50()
    {
        QFETCH(QString, file);
        QFETCH(double, r);
        QFETCH(double, h);
        QFETCH(double, d);
        QFETCH(double, l);
        QFETCH(double, angle);
        auto g = SensorGeometry::fromJsonFile(kData + file);
        QVERIFY2(g.hasValue(), qPrintable(g ? QString() : g.error().toString()));
        const ThesisGeometryParameters p = params(r, h, d, l, angle);
        const CouplingMatrix m = CouplingMatrix::fromGeometry(*g);
        const Matrix6 a50 = CouplingMatrix::closedFormA50(p, g->impliedRodLengthM());
        QVERIFY2((m.matrix() - a50).cwiseAbs().maxCoeff() < 1e-12,
                 qPrintable(QString::number((m.matrix() - a50).norm())));
        // With the printed L instead of the one R, H, d imply, a and b differ by L/L' (≤ 0.3 %).
        const Matrix6 printed = CouplingMatrix::closedFormA50(p, p.rodLengthM);
        QVERIFY((m.matrix() - printed).cwiseAbs().maxCoeff() / m.matrix().cwiseAbs().maxCoeff() < 4e-3);
        // The printed L and angle agree with R, H, d to within the print's rounding.
        QVERIFY(near(g->impliedRodLengthM(), p.rodLengthM, 4e-3));
        QVERIFY(std::abs(units::toDeg(g->impliedRodAngleRad()) - angle) < 0.6);
        // Row sums: equal forces (pure Fz) make no moment and no lateral force.
        for (int row : {0, 1, 3, 4, 5})
            QVERIFY(std::abs(m.matrix().row(row).sum()) < 1e-15);
        // Every column is [u; p × u] with |u| = 1.
        for (int c = 0; c < 6; ++c)
            QVERIFY(std::abs(m.matrix().block<3, 1>(0, c).norm() - 1.0) < 1e-12);
    }

    void momentsIndependentOfPointOnRod()
    {
        // p × u is the same for any point of the rod's line: recompute with the base points.
        auto g = SensorGeometry::fromJsonFile(kData + "sensor_v2_geometry.json");
        QVERIFY(g.hasValue());
        const CouplingMatrix m = CouplingMatrix::fromGeometry(*g);
        for (int i = 0; i < 6; ++i) {
            const Eigen::Vector3d u = g->direction(i);
            const Eigen::Vector3d viaBase = g->basePoints()[static_cast<std::size_t>(i)].cross(u);
            QVERIFY((viaBase - m.matrix().block<3, 1>(3, i)).norm() < 1e-12);
        }
        // Round trip element forces ↔ wrench.
        Vector6 f;
        f << 10, -5, 3, 7, -2, 1;
        const Wrench w = m.wrenchFromElementForces(f);
        auto back = m.elementForcesFromWrench(w);
        QVERIFY(back.hasValue());
        QVERIFY((*back - f).norm() < 1e-9);
    }

    /// Tables II, IIA, III: the figures SplineCell derives and the printed ones (N, N·m).
    void axisFiguresMatchTables_data()
    {
        QTest::addColumn<QString>("file");
        QTest::addColumn<AxisValues>("printedRange"); // NaN where not printed
        QTest::addColumn<AxisValues>("printedResolution");
        QTest::addColumn<double>("rangeTolerance");
        constexpr double n = std::numeric_limits<double>::quiet_NaN();
        QTest::newRow("v1 Table II") << "sensor_v1_geometry.json" << AxisValues {340, 320, 2620, n, n, n}
                                     << AxisValues {0.22, 0.19, 1.3, 0.030, 0.032, 0.012} << 0.025;
        QTest::newRow("v2 Table III") << "sensor_v2_geometry.json" << AxisValues {370, 360, 1280, 21, 24, 24}
                                      << AxisValues {0.24, 0.21, 0.63, 0.014, 0.014, 0.012} << 0.02;
    }
    void axisFiguresMatchTables()
    {
        QFETCH(QString, file);
        QFETCH(AxisValues, printedRange);
        QFETCH(AxisValues, printedResolution);
        QFETCH(double, rangeTolerance);
        auto g = SensorGeometry::fromJsonFile(kData + file);
        QVERIFY(g.hasValue());
        const CouplingMatrix m = CouplingMatrix::fromGeometry(*g);
        auto range = m.axisRange(g->elementLimitN());
        QVERIFY(range.hasValue());
        const AxisValues res = m.axisResolution(g->elementResolutionN());
        for (std::size_t a = 0; a < 6; ++a) {
            if (!std::isnan(printedRange[a]))
                QVERIFY2(near((*range)[a], printedRange[a], rangeTolerance),
                         qPrintable(QStringLiteral("%1: %2 vs %3")
                                        .arg(Wrench::kAxisNames[a])
                                        .arg((*range)[a])
                                        .arg(printedRange[a])));
            // Printed to two significant figures.
            QVERIFY2(near(res[a], printedResolution[a], 0.06),
                     qPrintable(QStringLiteral("%1: %2 vs %3")
                                    .arg(Wrench::kAxisNames[a])
                                    .arg(res[a])
                                    .arg(printedResolution[a])));
        }
    }

    void conditionNumber()
    {
        auto g1 = SensorGeometry::fromJsonFile(kData + "sensor_v1_geometry.json");
        auto g2 = SensorGeometry::fromJsonFile(kData + "sensor_v2_geometry.json");
        const CouplingMatrix m1 = CouplingMatrix::fromGeometry(*g1);
        const CouplingMatrix m2 = CouplingMatrix::fromGeometry(*g2);
        QVERIFY(near(m1.conditionNumber(), 107.67, 1e-3));
        QVERIFY(near(m2.conditionNumber(), 52.569, 1e-3));
        QVERIFY(m1.conditionNumberMillimetres() != m1.conditionNumber()); // the unit matters
        QCOMPARE(m2.rank(), 6);
    }

    void singularGeometryRefused()
    {
        SensorGeometry::Points top {};
        SensorGeometry::Points base {};
        for (std::size_t i = 0; i < 6; ++i) { // six vertical rods: no lateral force is measurable
            const double a = static_cast<double>(i) * units::kPi / 3.0;
            top[i] = Eigen::Vector3d(0.04 * std::cos(a), 0.04 * std::sin(a), 0.0);
            base[i] = top[i] - Eigen::Vector3d(0, 0, 0.03);
        }
        auto g = SensorGeometry::fromPoints(top, base);
        QVERIFY(g.hasValue());
        const CouplingMatrix m = CouplingMatrix::fromGeometry(*g);
        QVERIFY(m.rank() < 6);
        QVERIFY(!m.inverse().hasValue());
        QVERIFY(!m.axisRange(100.0).hasValue());
        QVERIFY(std::isinf(m.conditionNumber()));
        base[2] = top[2];
        QVERIFY(!SensorGeometry::fromPoints(top, base).hasValue());
    }

    void jsonRoundTripByPoints()
    {
        auto g = SensorGeometry::fromJsonFile(kData + "sensor_v2_geometry.json");
        QVERIFY(g.hasValue());
        auto same = SensorGeometry::fromJson(g->toJson(), QStringLiteral("round trip"));
        QVERIFY(same.hasValue());
        QCOMPARE(same->elementLimitN(), 247.0);
        // The same rods given point by point.
        auto points = SensorGeometry::fromPoints(g->topPoints(), g->basePoints());
        QVERIFY(points.hasValue());
        auto byPoints = SensorGeometry::fromJson(points->toJson(), QStringLiteral("points"));
        QVERIFY2(byPoints.hasValue(), qPrintable(byPoints ? QString() : byPoints.error().toString()));
        QVERIFY((CouplingMatrix::fromGeometry(*byPoints).matrix() - CouplingMatrix::fromGeometry(*g).matrix())
                    .norm()
                < 1e-12);
    }

    void badGeometryJson_data()
    {
        QTest::addColumn<QByteArray>("json");
        QTest::addColumn<QString>("field");
        const QByteArray head = R"({"format":"splinecell-sensor-geometry","version":1,"length_unit":"mm",)";
        QTest::newRow("format") << QByteArray(R"({"format":"x"})") << "format";
        QTest::newRow("unit") << QByteArray(
            R"({"format":"splinecell-sensor-geometry","version":1,"length_unit":"furlong","parameters":{}})")
                              << "length_unit";
        QTest::newRow("neither") << head + R"("name":"x"})"
                                 << "";
        QTest::newRow("missing R") << head + R"("parameters":{"H":1,"d":1,"L":1,"rod_angle_deg":60}})"
                                   << "parameters.R";
        QTest::newRow("string H") << head
                + R"("parameters":{"R":38,"H":"x","d":9,"L":40,"rod_angle_deg":60}})"
                                  << "parameters.H";
        QTest::newRow("R-2d <= 0") << head
                + R"("parameters":{"R":10,"H":30,"d":9,"L":40,"rod_angle_deg":60}})"
                                   << "parameters.d";
        QTest::newRow("five rods") << head + R"("rods":[{},{},{},{},{}]})"
                                   << "rods";
        QTest::newRow("R 1e200 mm") << head
                + R"("parameters":{"R":1e200,"H":34.6,"d":9,"L":40,"rod_angle_deg":60}})"
                                    << "parameters.R";
        // Six rods, rod 3's top point far beyond the bound: its norm would overflow.
        QByteArray rods = head + R"("rods":[)";
        for (int i = 1; i <= 6; ++i)
            rods += QByteArray(i > 1 ? "," : "") + R"({"element":)" + QByteArray::number(i) + R"(,"top":[)"
                + (i == 3 ? "1e200" : "10") + R"(,0,0],"base":[0,0,-30]})";
        QTest::newRow("rod coordinate 1e200 mm") << rods + "]}"
                                                 << "rods[2].top";
        QTest::newRow("negative limit") << head
                + R"("parameters":{"R":38,"H":34.6,"d":9,"L":40,"rod_angle_deg":60},"element_limit_N":-1})"
                                        << "element_limit_N";
    }
    void badGeometryJson()
    {
        QFETCH(QByteArray, json);
        QFETCH(QString, field);
        auto g = SensorGeometry::fromJson(QJsonDocument::fromJson(json).object(), QStringLiteral("g.json"));
        QVERIFY(!g.hasValue());
        QCOMPARE(g.error().file, QStringLiteral("g.json"));
        QCOMPARE(g.error().field, field);
    }

    void hugeCoordinatesAreRefusedNotOverflowed()
    {
        SensorGeometry::Points top {};
        SensorGeometry::Points base {};
        for (std::size_t i = 0; i < top.size(); ++i) {
            top[i] = Eigen::Vector3d(0.01 * static_cast<double>(i + 1), 0.0, 0.0);
            base[i] = Eigen::Vector3d(0.0, 0.01, -0.03);
        }
        QVERIFY(SensorGeometry::fromPoints(top, base).hasValue());
        top[4] = Eigen::Vector3d(1e200, 0.0, 0.0);
        auto g = SensorGeometry::fromPoints(top, base);
        QVERIFY(!g.hasValue());
        QVERIFY2(g.error().message.contains(QStringLiteral("rod 5")), qPrintable(g.error().toString()));
    }

    void badGeometryFile()
    {
        auto g = SensorGeometry::fromJsonFile(
            QStringLiteral(SPLINECELL_SOURCE_DIR "/tests/data/calibration/bad_geometry.json"));
        QVERIFY(!g.hasValue());
        QVERIFY(g.error().message.contains(QStringLiteral("not valid JSON")));
    }
};

QTEST_GUILESS_MAIN(TstCouplingMatrix)
#include "tst_couplingmatrix.moc"
