// The oracle of issue 5: the lateral capture measured on the simulated physics (a descent just
// inside enters while one just outside lands on the face, wider than the chamfers), the phase
// angle the tooth chamfers' (no pose meshes beyond it; a push alone meshes less), and the count
// from a part's errors, the robot's offset and its repeatability.
#include "core/assembly/OracleMoves.h"
#include "core/sim/SimulatedCell.h"

#include <QTest>

#include <cmath>
#include <memory>
#include <numbers>

using namespace sc::core;
using assembly::OracleMoves;

namespace {

constexpr double kMm = 1e-3;
constexpr double kDeg = std::numbers::pi / 180.0;

sim::SimulatedCellConfig configFor(const QString &part)
{
    sim::SimulatedCellConfig c;
    c.part = part == QLatin1String("plain") ? sim::PartProfile::plain() : sim::PartProfile::spline();
    return c;
}

/// The cell of @p config with an ideal robot (no errors) and no sensor noise, parts as @p errors.
std::unique_ptr<sim::SimulatedCell> idealCell(const sim::SimulatedCellConfig &config,
                                              const sim::PartErrors &errors)
{
    sim::SimulatedCellConfig ideal = config;
    ideal.robot.errorsEnabled = false;
    ideal.sensorNoise = false;
    auto created = sim::SimulatedCell::create(ideal);
    if (!created)
        qFatal("%s", qPrintable(created.error().toString()));
    (*created)->setPartErrors(errors);
    return std::move(*created);
}

/// Descends at offset @p x from 5 mm above the face in 0.2 mm steps, at any of five step phases,
/// to @p depthM below it while @p goOn holds after each step; whether @p reached holds at the end.
template<typename GoOn, typename Reached>
bool descends(sim::SimulatedCell &cell, double x, double depthM, GoOn goOn, Reached reached)
{
    const double hx = cell.config().robot.holeX + x;
    const double hy = cell.config().robot.holeY;
    for (int phase = 0; phase < 5; ++phase) {
        cell.resetPcd();
        bool going = true;
        for (int k = 0; going; ++k) {
            const double depth = std::min(-5 * kMm - 0.04 * kMm * phase + 0.2 * kMm * k, depthM);
            going = cell.moveTo({hx, hy, -depth, 0.0}).hasValue() && goOn(cell);
            if (depth >= depthM)
                break;
        }
        if (going && reached(cell))
            return true;
    }
    return false;
}

/// Whether the ideal robot's approach descent at offset x reaches 2 mm below the face off the face.
bool enters(const sim::SimulatedCellConfig &config, double x)
{
    auto cell = idealCell(config, {});
    return descends(
        *cell, x, 2 * kMm, [](sim::SimulatedCell &) { return true; },
        [](sim::SimulatedCell &c) { return !c.dislocated() && c.solution().kind != sim::ContactKind::Face; });
}

/// Whether the ideal robot's push straight down at the hole's axis, to 4 mm below the face,
/// meshes a phase error of @p phase before the reading passes 31 N of compression (the −30 N
/// threshold and a 1 N margin).
bool pushMeshes(const sim::SimulatedCellConfig &config, double phase)
{
    sim::PartErrors e;
    e.phase = phase;
    auto cell = idealCell(config, e);
    return descends(
        *cell, 0.0, 4 * kMm,
        [](sim::SimulatedCell &c) { return !c.dislocated() && c.solution().wrench.fz() > -31.0; },
        [](sim::SimulatedCell &c) { return c.solution().meshed; });
}

} // namespace

class TstOracleMoves : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void measuredCaptureIsThePhysicalOne_data()
    {
        QTest::addColumn<QString>("part");
        QTest::newRow("spline") << QStringLiteral("spline");
        QTest::newRow("plain") << QStringLiteral("plain");
    }
    void measuredCaptureIsThePhysicalOne()
    {
        QFETCH(QString, part);
        const auto config = configFor(part);
        const auto geometric = OracleMoves::geometricCapture(config.part);
        const auto measured = OracleMoves::measureCapture(config, -30.0);
        const double pushAngle = OracleMoves::pushPhaseCapture(config, -30.0);
        QCOMPARE(measured.pushAngleRad, pushAngle);
        qInfo("%s: capture radius %.4f mm (chamfers %.4f mm), angle %.3f° (a push alone %.3f°)",
              qPrintable(part), measured.radiusM / kMm, geometric.radiusM / kMm, measured.angleRad / kDeg,
              pushAngle / kDeg);
        // The PCD tilts under the chamfer load and carries the tip further in than the chamfers reach.
        QVERIFY(measured.radiusM > geometric.radiusM);
        QVERIFY(measured.radiusM < geometric.radiusM + 0.5 * kMm);
        QVERIFY(enters(config, measured.radiusM - 2e-6));
        QVERIFY(!enters(config, measured.radiusM + 5e-6));
        if (!config.part.isSpline()) {
            QVERIFY(std::isinf(measured.angleRad));
            QVERIFY(std::isinf(pushAngle));
            return;
        }
        // After a lateral move the count's angle is the tooth chamfers' own.
        QCOMPARE(measured.angleRad, geometric.angleRad);
        // A push alone: the PCD's torsion spring lets the tooth chamfers turn the shaft only part
        // of their width before the push reaches the threshold; both signs, either side of the edge.
        QVERIFY(pushAngle < geometric.angleRad);
        QVERIFY(pushAngle > 0.5 * geometric.angleRad);
        for (const double sign : {1.0, -1.0}) {
            QVERIFY(pushMeshes(config, sign * (pushAngle - 0.01 * kDeg)));
            QVERIFY(!pushMeshes(config, sign * (pushAngle + 0.01 * kDeg)));
        }
        // A lower compressive threshold stops the push earlier: less of the chamfers is used.
        QVERIFY(OracleMoves::pushPhaseCapture(config, -15.0) < pushAngle);
        // A softer torsion spring lets the chamfers turn the shaft further, up to their whole
        // width: the region widens with it.
        sim::SimulatedCellConfig soft = config;
        soft.pcd.torsionStiffnessNmPerRad /= 4.0;
        const double softAngle = OracleMoves::pushPhaseCapture(soft, -30.0);
        qInfo("a quarter of the torsion stiffness: %.3f°", softAngle / kDeg);
        QVERIFY(softAngle > pushAngle);
        QVERIFY(softAngle <= geometric.angleRad);
        QVERIFY(pushMeshes(soft, softAngle - 0.01 * kDeg));
        QVERIFY(!pushMeshes(soft, softAngle + 0.01 * kDeg));
    }

    void noPoseMeshesBeyondTheChamfers_data()
    {
        QTest::addColumn<double>("torsionScale");
        QTest::newRow("default torsion spring") << 1.0;
        QTest::newRow("a tenth of its stiffness") << 0.1;
    }
    void noPoseMeshesBeyondTheChamfers()
    {
        // The count's phase angle is a bound whatever state a push starts from: 0.01° beyond the
        // tooth chamfers, no pose of the tip (offsets across the entry, depths down to 4 mm, any
        // torsion spring) meshes; 0.01° inside, with a soft spring, some do.
        QFETCH(double, torsionScale);
        sim::SimulatedCellConfig config = configFor(QStringLiteral("spline"));
        config.pcd.torsionStiffnessNmPerRad *= torsionScale;
        const double angle = OracleMoves::geometricCapture(config.part).angleRad;
        int meshedInside = 0;
        for (const double sign : {1.0, -1.0}) {
            for (const double margin : {0.01 * kDeg, -0.01 * kDeg}) {
                sim::PartErrors e;
                e.phase = sign * (angle + margin);
                for (const double x : {0.0, 0.3 * kMm, -0.6 * kMm, 0.9 * kMm}) {
                    auto cell = idealCell(config, e);
                    for (double depth = -1.0 * kMm; depth <= 4.0 * kMm; depth += 0.1 * kMm) {
                        if (!cell->moveTo(
                                {cell->config().robot.holeX + x, cell->config().robot.holeY, -depth, 0.0}))
                            break;
                        if (cell->dislocated())
                            break;
                        if (margin > 0)
                            QVERIFY2(!cell->solution().meshed,
                                     qPrintable(
                                         QStringLiteral("%1 mm, %2 mm deep").arg(x / kMm).arg(depth / kMm)));
                        else
                            meshedInside += cell->solution().meshed ? 1 : 0;
                    }
                }
            }
        }
        if (torsionScale < 1.0)
            QVERIFY(meshedInside > 0);
    }

    void count_data()
    {
        // Capture 1 mm, 4° (3° for a push from the approach); increments 0.5 mm and 1° (15 per
        // command); search sizes 1, 2.
        QTest::addColumn<double>("dxMm");
        QTest::addColumn<double>("dyMm");
        QTest::addColumn<double>("phaseDeg");
        QTest::addColumn<double>("biasXMm");
        QTest::addColumn<double>("repeatMm");
        QTest::addColumn<int>("lateral");
        QTest::addColumn<int>("rotation");
        QTest::newRow("centred") << 0.0 << 0.0 << 0.0 << 0.0 << 0.0 << 0 << 0;
        QTest::newRow("inside the capture") << 0.7 << 0.7 << 2.9 << 0.0 << 0.0 << 0 << 0;
        // 3°-4°: a push from the approach does not mesh it, a push after a lateral move may.
        QTest::newRow("beyond a push's angle") << 0.7 << 0.7 << 3.5 << 0.0 << 0.0 << 0 << 1;
        QTest::newRow("beyond a push's angle, after a step") << 1.3 << 0.0 << 3.9 << 0.0 << 0.0 << 1 << 0;
        QTest::newRow("beyond a push's angle, a lucky landing")
            << 1.02 << 0.0 << 3.9 << 0.0 << 0.0254 << 0 << 0;
        QTest::newRow("one increment out") << 1.3 << 0.0 << 0.0 << 0.0 << 0.0 << 1 << 0;
        QTest::newRow("two increments in one move") << 1.9 << 0.0 << 0.0 << 0.0 << 0.0 << 1 << 0;
        QTest::newRow("both axes") << 1.3 << -1.3 << 0.0 << 0.0 << 0.0 << 2 << 0;
        QTest::newRow("robot offset brings it in") << 1.05 << 0.0 << 0.0 << 0.07 << 0.0 << 0 << 0;
        QTest::newRow("robot offset takes it out") << -0.98 << 0.0 << 0.0 << 0.07 << 0.0 << 1 << 0;
        QTest::newRow("within the repeatability") << 1.02 << 0.0 << 0.0 << 0.0 << 0.0254 << 0 << 0;
        QTest::newRow("phase out by one command") << 0.0 << 0.0 << 10.0 << 0.0 << 0.0 << 0 << 1;
        QTest::newRow("phase wraps at the pitch") << 0.0 << 0.0 << 58.0 << 0.0 << 0.0 << 0 << 0;
        QTest::newRow("phase out by two commands") << 0.0 << 0.0 << 25.0 << 0.0 << 0.0 << 0 << 2;
    }
    void count()
    {
        QFETCH(double, dxMm);
        QFETCH(double, dyMm);
        QFETCH(double, phaseDeg);
        QFETCH(double, biasXMm);
        QFETCH(double, repeatMm);
        QFETCH(int, lateral);
        QFETCH(int, rotation);
        sim::PartErrors e;
        e.dx = dxMm * kMm;
        e.dy = dyMm * kMm;
        e.phase = phaseDeg * kDeg;
        OracleMoves::Robot robot;
        robot.biasX = biasXMm * kMm;
        robot.repeatabilityM = repeatMm * kMm;
        const OracleMoves::Capture capture {1.0 * kMm, 4.0 * kDeg, 3.0 * kDeg};
        const auto b = OracleMoves::count(e, sim::PartProfile::spline(), {}, robot, capture);
        QCOMPARE(b.lateral, lateral);
        QCOMPARE(b.rotation, rotation);
        QCOMPARE(b.total(), 2 + lateral + rotation);
    }
};

QTEST_GUILESS_MAIN(TstOracleMoves)
#include "tst_oraclemoves.moc"
