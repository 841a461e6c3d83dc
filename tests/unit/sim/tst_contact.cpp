// Properties of the simulated cell's quasi-static contact (thesis §5.1–5.2, §4.3, §7.3.1).
// Frames and signs: core/sim/FRAMES.md.
#include "core/sim/ProbeRun.h"
#include "core/sim/SimulatedCell.h"

#include <QTest>

#include <cmath>

using namespace sc::core::sim;
using sc::calibration::Wrench;

namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

std::unique_ptr<SimulatedCell> makeCell(bool spline, bool noise, bool robotErrors = false)
{
    SimulatedCellConfig c;
    c.part = spline ? PartProfile::spline() : PartProfile::plain();
    c.sensorNoise = noise;
    c.robot.errorsEnabled = robotErrors;
    c.errors.lateral = PartErrorGenerator::Distribution::None;
    c.errors.phase = PartErrorGenerator::Distribution::None;
    auto cell = SimulatedCell::create(c);
    if (!cell)
        qFatal("%s", qPrintable(cell.error().toString()));
    cell.value()->setPartErrors(PartErrors {});
    return std::move(cell.value());
}

ProbeRun::Result probe(SimulatedCell &cell, double xMm, double yMm, double thetaDeg, double depthMm)
{
    auto r = ProbeRun::run(cell, {xMm * 1e-3, yMm * 1e-3, thetaDeg * kDeg, depthMm * 1e-3});
    if (!r)
        qFatal("%s", qPrintable(r.error().toString()));
    return *r;
}

int sign(double v)
{
    return v > 0 ? 1 : (v < 0 ? -1 : 0);
}

} // namespace

class TestContact : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void freeSpaceIsZeroAfterTare_data()
    {
        QTest::addColumn<bool>("spline");
        QTest::addColumn<bool>("noise");
        QTest::addColumn<double>("depthMm");
        QTest::newRow("spline, exact, above") << true << false << -2.0;
        QTest::newRow("plain, exact, above") << false << false << -0.5;
        QTest::newRow("spline, exact, centred inside") << true << false << 10.0;
        QTest::newRow("spline, noisy, above") << true << true << -2.0;
        QTest::newRow("plain, noisy, inside") << false << true << 12.0;
    }
    void freeSpaceIsZeroAfterTare()
    {
        QFETCH(bool, spline);
        QFETCH(bool, noise);
        QFETCH(double, depthMm);
        auto cell = makeCell(spline, noise);
        const auto r = probe(*cell, 0.0, 0.0, 0.0, depthMm);
        QCOMPARE(r.solution.kind, ContactKind::Free);
        // Untared, the sensor holds the tool's weight up (+Fz).
        QVERIFY(cell->trueWrench().fz() > 5.0);
        // Noise: Table IIA's 0.12 N per element through M; exact without noise (same counts).
        const double fTol = noise ? 1.0 : 1e-9;
        const double mTol = noise ? 0.05 : 1e-9;
        for (int i = 0; i < 3; ++i) {
            QVERIFY2(std::abs(r.wrench[i]) <= fTol, qPrintable(QString::number(r.wrench[i])));
            QVERIFY2(std::abs(r.wrench[i + 3]) <= mTol, qPrintable(QString::number(r.wrench[i + 3])));
        }
    }

    void faceLandingMomentsFollowTheOffset_data()
    {
        QTest::addColumn<bool>("spline");
        QTest::addColumn<double>("x");
        QTest::addColumn<double>("y");
        for (bool s : {true, false}) {
            const char *p = s ? "spline" : "plain";
            QTest::addRow("%s +x", p) << s << 2.0 << 0.0;
            QTest::addRow("%s -x", p) << s << -2.0 << 0.0;
            QTest::addRow("%s +y", p) << s << 0.0 << 2.0;
            QTest::addRow("%s -y", p) << s << 0.0 << -2.0;
            QTest::addRow("%s +x-y", p) << s << 1.6 << -1.6;
            QTest::addRow("%s far -x+y", p) << s << -4.0 << 3.0;
        }
    }
    void faceLandingMomentsFollowTheOffset()
    {
        QFETCH(bool, spline);
        QFETCH(double, x);
        QFETCH(double, y);
        auto cell = makeCell(spline, false);
        const auto r = probe(*cell, x, y, 0.0, 0.6);
        QCOMPARE(r.solution.kind, ContactKind::Face);
        QVERIFY2(r.wrench.fz() < -1.0, qPrintable(QString::number(r.wrench.fz())));
        // (My, -Mx) points toward the offset.
        if (x != 0.0)
            QCOMPARE(sign(r.wrench.my()), sign(x));
        if (y != 0.0)
            QCOMPARE(sign(r.wrench.mx()), -sign(y));
        const double along = (r.wrench.my() * x - r.wrench.mx() * y) / std::hypot(x, y);
        QVERIFY(along > 0.01);
    }

    void chamferPushesTowardTheAxis_data()
    {
        QTest::addColumn<bool>("spline");
        QTest::addColumn<double>("x");
        QTest::addColumn<double>("y");
        for (bool s : {true, false}) {
            const char *p = s ? "spline" : "plain";
            QTest::addRow("%s +x", p) << s << 0.6 << 0.0;
            QTest::addRow("%s -y", p) << s << 0.0 << -0.6;
            QTest::addRow("%s diagonal", p) << s << -0.45 << 0.45;
        }
    }
    void chamferPushesTowardTheAxis()
    {
        QFETCH(bool, spline);
        QFETCH(double, x);
        QFETCH(double, y);
        auto cell = makeCell(spline, false);
        const auto r = probe(*cell, x, y, 0.0, 0.8);
        QCOMPARE(r.solution.kind, ContactKind::Chamfer);
        // The shaft is pushed toward the axis: the PCD deflects against the offset...
        const double deflection = r.solution.lateralX * x + r.solution.lateralY * y;
        QVERIFY2(deflection < 0.0, qPrintable(QString::number(deflection)));
        // ...and the sensor's lateral force points toward the offset (FRAMES.md).
        QVERIFY(r.wrench.fx() * x + r.wrench.fy() * y > 0.1);
        QVERIFY(r.wrench.fz() < 0.0);
    }

    void wrongPhaseLandsTeethOnTeeth_data()
    {
        QTest::addColumn<double>("phaseDeg");
        QTest::addColumn<bool>("chamferBites");
        QTest::newRow("+2°") << 2.0 << true;
        QTest::newRow("-2°") << -2.0 << true;
        QTest::newRow("+3.5°") << 3.5 << true;
        QTest::newRow("-3.5°") << -3.5 << true;
        QTest::newRow("+8° (tooth ends flat)") << 8.0 << false;
        QTest::newRow("-15° (tooth ends flat)") << -15.0 << false;
    }
    void wrongPhaseLandsTeethOnTeeth()
    {
        QFETCH(double, phaseDeg);
        QFETCH(bool, chamferBites);
        auto cell = makeCell(true, false);
        const auto aligned = probe(*cell, 0.0, 0.0, 0.0, 1.6);
        QCOMPARE(aligned.solution.kind, ContactKind::Free);
        cell->resetPcd();
        const auto r = probe(*cell, 0.0, 0.0, phaseDeg, 1.6);
        QCOMPARE(r.solution.kind, ContactKind::Teeth);
        QVERIFY2(r.wrench.fz() < -2.0, qPrintable(QString::number(r.wrench.fz())));
        if (chamferBites) {
            // Mz has the sign of the phase error: turning by -sign(Mz) meshes.
            QCOMPARE(sign(r.wrench.mz()), sign(phaseDeg));
            QVERIFY(std::abs(r.wrench.mz()) > 0.005);
            const auto turned
                = probe(*cell, 0.0, 0.0, phaseDeg - sign(r.wrench.mz()) * std::abs(phaseDeg), 1.6);
            QCOMPARE(turned.solution.kind, ContactKind::Free);
        } else {
            QVERIFY(std::abs(r.wrench.mz()) < 0.002); // quantisation only
        }
    }

    void centredPhasedShaftInsertsToTheBottom_data()
    {
        QTest::addColumn<bool>("spline");
        QTest::newRow("spline") << true;
        QTest::newRow("plain") << false;
    }
    void centredPhasedShaftInsertsToTheBottom()
    {
        QFETCH(bool, spline);
        // Robot errors (Table XII) and sensor noise on: the real situation.
        auto cell = makeCell(spline, true, true);
        const double hx = cell->config().robot.holeX;
        const double hy = cell->config().robot.holeY;
        QVERIFY(cell->moveTo({hx, hy, 3e-3, 0.0}).hasValue());
        const Wrench bias = ProbeRun::tare(*cell, 64);
        const double bottom = cell->config().part.holeDepthM;
        // §7.3.1: Z increments of 0.4 mm, thresholds Fz -30/+10 N, Fx and Fy ±10 N.
        double depth = -3e-3;
        while (depth < bottom + 0.4e-3) {
            depth = std::min(depth + 0.4e-3, bottom + 0.4e-3);
            QVERIFY(cell->moveTo({hx, hy, -depth, 0.0}).hasValue());
            const Wrench w = cell->chain().wrenchFromCounts(cell->sample().counts) - bias;
            QVERIFY2(w.fz() >= -30.0 && w.fz() <= 10.0,
                     qPrintable(QStringLiteral("Fz %1 at %2 mm").arg(w.fz()).arg(depth * 1e3)));
            QVERIFY2(std::abs(w.fx()) <= 10.0 && std::abs(w.fy()) <= 10.0,
                     qPrintable(QString::number(w.fx())));
        }
        QCOMPARE(cell->solution().kind, ContactKind::Bottom);
        QVERIFY(cell->solution().tipDepthM > bottom - 0.05e-3);
        QVERIFY(!cell->dislocated());
    }

    void tiltBeyondTheWedgingConditionWedges()
    {
        auto cell = makeCell(true, false);
        const PartProfile &p = cell->config().part;
        // Eq. 5.3 with no lateral error: wedging when θ0 > C/μ, C the clearance ratio (Eq. 5.7).
        const double clearanceRatio = p.diametralClearanceM / (p.shaftDiameterM + p.diametralClearanceM);
        const double thetaW = clearanceRatio / p.frictionCoefficient;
        PartErrors tilted;
        tilted.tiltX = 3.0 * thetaW;
        cell->setPartErrors(tilted);
        auto r = ProbeRun::run(*cell, {0.0, 0.0, 0.0, 3.5e-3});
        QVERIFY(r.hasValue());
        QCOMPARE(r->solution.kind, ContactKind::Wedged);
        QVERIFY(r->wedged);
        QVERIFY(r->solution.tipDepthM < p.frictionCoefficient * p.shaftDiameterM);
        // Pushing harder does not get it in: it is trapped part way.
        const double stuck = r->solution.tipDepthM;
        QVERIFY(cell->moveTo({cell->config().robot.holeX, 0.0, -4.0e-3, 0.0}).hasValue());
        QCOMPARE(cell->solution().kind, ContactKind::Wedged);
        QVERIFY(std::abs(cell->solution().tipDepthM - stuck) < 0.05e-3);
        QVERIFY(cell->solution().wrench.fz() < -10.0);
        // Withdrawing frees it.
        QVERIFY(cell->moveTo({cell->config().robot.holeX, 0.0, 1e-3, 0.0}).hasValue());
        QVERIFY(!cell->wedged());

        // Well inside the condition it does not wedge.
        PartErrors slight;
        slight.tiltX = 0.3 * thetaW;
        cell->setPartErrors(slight);
        auto ok = ProbeRun::run(*cell, {0.0, 0.0, 0.0, 20e-3});
        QVERIFY(ok.hasValue());
        QVERIFY(!ok->wedged);
        QVERIFY(ok->solution.kind != ContactKind::Wedged);
        QVERIFY(ok->solution.tipDepthM > 19e-3);
    }

    void overloadDislocatesThePcd()
    {
        auto cell = makeCell(true, false);
        const double hx = cell->config().robot.holeX;
        // Teeth on teeth (15°, flat tooth ends), pushed down 0.1 mm at a time.
        QVERIFY(cell->moveTo({hx, 0.0, 2e-3, 15.0 * kDeg}).hasValue());
        const Wrench bias = ProbeRun::tare(*cell, 4);
        double worst = 0.0;
        double afterDrop = 0.0;
        for (int k = 1; k <= 80 && !cell->dislocated(); ++k) {
            QVERIFY(cell->moveTo({hx, 0.0, 2e-3 - k * 0.1e-3, 15.0 * kDeg}).hasValue());
            const Wrench w = cell->chain().wrenchFromCounts(cell->sample().counts) - bias;
            if (cell->dislocated())
                afterDrop = w.fz();
            else
                worst = std::min(worst, w.fz());
        }
        QVERIFY(cell->dislocated());
        // The last load before it let go was near the 84 lb compression capacity (Table IV)...
        QVERIFY2(worst < -0.5 * cell->config().pcd.compressionCapacityN, qPrintable(QString::number(worst)));
        // ...and Fz dropped suddenly (§4.3 item 7).
        QVERIFY2(std::abs(afterDrop) < 0.2 * std::abs(worst), qPrintable(QString::number(afterDrop)));
        // It stays dislocated until reset, even in free space.
        QVERIFY(cell->moveTo({hx, 0.0, 5e-3, 0.0}).hasValue());
        QVERIFY(cell->dislocated());
        cell->resetPcd();
        QVERIFY(!cell->dislocated());
    }

    void oneSeedReproducesARun()
    {
        auto runOnce = [](std::uint64_t seed) {
            SimulatedCellConfig c;
            c.errors.seed = seed;
            auto cell = SimulatedCell::create(c);
            if (!cell)
                qFatal("%s", qPrintable(cell.error().toString()));
            SimulatedCell &s = **cell;
            QList<qint64> trace;
            for (std::uint64_t part = 0; part < 3; ++part) {
                s.loadPart(part);
                for (int k = 0; k < 12; ++k) {
                    (void)s.moveTo({0.4 + 0.0002 * k, 0.0, 2e-3 - 0.3e-3 * k, 0.01 * k});
                    const auto sample = s.sample();
                    for (auto c16 : sample.counts)
                        trace << c16;
                    trace << qint64(std::llround(s.actualPose().x * 1e9));
                }
            }
            return trace;
        };
        const auto a = runOnce(42);
        QCOMPARE(runOnce(42), a);
        QVERIFY(runOnce(43) != a);
    }

    void guardedMoveStopsAtTheForceLevel()
    {
        auto cell = makeCell(true, false);
        const double hx = cell->config().robot.holeX;
        QVERIFY(cell->moveTo({hx + 2e-3, 0.0, 3e-3, 0.0}).hasValue());
        const Wrench bias = ProbeRun::tare(*cell, 4);
        const double t0 = cell->elapsedSeconds();
        const int c0 = cell->commandCount();
        auto g = cell->guardedMoveTo(
            {hx + 2e-3, 0.0, -5e-3, 0.0}, 0.1e-3, kDeg, [&](const sc::core::cell::Pose &) {
                return (cell->chain().wrenchFromCounts(cell->sample().counts) - bias).fz() < -5.0;
            });
        QVERIFY(g.hasValue());
        QVERIFY(g->stopped);
        QCOMPARE(cell->solution().kind, ContactKind::Face);
        QVERIFY(g->reached.z > -1e-3); // stopped on the face, not at the target
        QVERIFY(g->steps > 10);
        // One command for the whole guarded move (§5.7), about 1 s (App. G).
        QCOMPARE(cell->commandCount(), c0 + 1);
        QCOMPARE(cell->elapsedSeconds() - t0, cell->config().robot.secondsPerMove);
    }
};

QTEST_GUILESS_MAIN(TestContact)
#include "tst_contact.moc"
