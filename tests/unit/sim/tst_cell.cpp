// The simulated cell as the app sees it: links, robot model (Table XII), move-time model, part
// errors from a seed (§6.5, §3.3), configuration refusals.
#include "core/sim/SimulatedCell.h"
#include "core/sim/SimulatedRobotLink.h"
#include "core/sim/SimulatedSensorLink.h"

#include <QTest>

#include <cmath>

using namespace sc::core::sim;
using sc::core::cell::Pose;

class TestCell : public QObject
{
    Q_OBJECT

private:
    static std::shared_ptr<SimulatedCell> cell(SimulatedCellConfig c = {})
    {
        auto made = SimulatedCell::create(c);
        if (!made)
            qFatal("%s", qPrintable(made.error().toString()));
        return std::shared_ptr<SimulatedCell>(std::move(made.value()));
    }

private Q_SLOTS:
    void linksShareOneCell()
    {
        auto c = cell();
        SimulatedRobotLink robot(c);
        SimulatedSensorLink sensor(c);
        QVERIFY(!robot.where().hasValue()); // not open
        QVERIFY(!sensor.read().hasValue());
        QVERIFY(robot.open().hasValue());
        QVERIFY(sensor.open().hasValue());
        auto home = robot.home();
        QVERIFY(home.hasValue());
        QCOMPARE(robot.elapsedSeconds(), 1.0);
        auto s1 = sensor.read();
        auto s2 = sensor.read();
        QVERIFY(s1.hasValue() && s2.hasValue());
        QCOMPARE(s2->sequence, s1->sequence + 1);
        QVERIFY(s2->hostTimeNs > s1->hostTimeNs);
        QCOMPARE(sensor.stats().samples, std::uint64_t(2));
        // The forward chain reads the weight of the tool from the link's counts.
        const auto w = c->chain().wrenchFromCounts(s1->counts);
        QVERIFY(std::abs(w.fz() - c->config().toolMassKg * 9.80665) < 1.0);
    }

    void guardedMoveThroughTheLinks()
    {
        auto c = cell();
        SimulatedRobotLink robot(c);
        SimulatedSensorLink sensor(c);
        QVERIFY(robot.open().hasValue() && sensor.open().hasValue());
        const double hx = c->config().robot.holeX;
        QVERIFY(robot.moveTo({hx + 2e-3, 0.0, 3e-3, 0.0}).hasValue());
        const double weight = c->chain().wrenchFromCounts(sensor.read()->counts).fz();
        auto guard = [&](const Pose &) {
            return c->chain().wrenchFromCounts(sensor.read()->counts).fz() - weight < -5.0;
        };
        // The simulated link's override: one command.
        const int before = c->commandCount();
        auto fast = robot.guardedMoveTo({hx + 2e-3, 0.0, -5e-3, 0.0}, 0.1e-3, 0.01, guard);
        QVERIFY(fast.hasValue() && fast->stopped);
        QCOMPARE(c->commandCount(), before + 1);
        // The interface's default (what a serial link gets): one move per step, same stop.
        QVERIFY(robot.moveTo({hx + 2e-3, 0.0, 3e-3, 0.0}).hasValue());
        const int before2 = c->commandCount();
        auto stepped = robot.RobotLink::guardedMoveTo({hx + 2e-3, 0.0, -5e-3, 0.0}, 0.1e-3, 0.01, guard);
        QVERIFY(stepped.hasValue() && stepped->stopped);
        QCOMPARE(c->commandCount(), before2 + stepped->steps);
        QVERIFY(std::abs(stepped->reached.z - fast->reached.z) < 0.15e-3);
        QVERIFY(!robot.guardedMoveTo({hx, 0.0, 0.0, 0.0}, 0.0, 0.01, guard).hasValue());
    }

    void robotQuantisesAndReportsCommandedPose()
    {
        auto c = cell();
        const double res = c->config().robot.resolutionM;
        auto p = c->moveTo({0.4 + 0.123456e-3, 0.01, 0.02, 0.1});
        QVERIFY(p.hasValue());
        QVERIFY(std::abs(p->x - (0.4 + 0.123456e-3)) <= res / 2 + 1e-12);
        QVERIFY(std::abs(std::remainder(p->x, res)) < 1e-12);
        // The real tool differs by accuracy (±0.003 in) plus repeatability (0.001 in).
        const Pose a = c->actualPose();
        const double lim = c->config().robot.accuracyM + c->config().robot.repeatabilityM * 2.0;
        QVERIFY(std::abs(a.x - p->x) <= lim);
        QVERIFY(std::abs(a.y - p->y) <= lim);
    }

    void repeatabilityIsOneErrorPerCommand()
    {
        // Table XII's repeatability is the scatter of the poses commands reach: a fresh error for
        // every command, and a continuous path between them, not a new error at every step a
        // guarded move reads the sensor at.
        auto c = cell();
        const auto &robot = c->config().robot;
        QVERIFY(robot.errorsEnabled);
        const double sigma = robot.repeatabilityM / 3.0;
        const double hx = robot.holeX;
        auto errorX = [&] { return c->actualPose().x - c->reportedPose().x - c->robotBiasX(); };

        QVERIFY(c->moveTo({hx, 0.0, 20e-3, 0.0}).hasValue());
        double last = errorX();
        double largestStepChange = 0.0;
        int steps = 0;
        auto g = c->guardedMoveTo({hx, 0.0, 10e-3, 0.0}, 0.1e-3, 0.01, [&](const Pose &) {
            const double e = errorX();
            largestStepChange = std::max(largestStepChange, std::abs(e - last));
            last = e;
            ++steps;
            return false;
        });
        QVERIFY(g.hasValue() && !g->stopped);
        QCOMPARE(steps, 100);
        // From one command's error to the next in 100 steps: a hundredth of at most ~12σ a step.
        QVERIFY2(largestStepChange < 0.15 * sigma, qPrintable(QString::number(largestStepChange / sigma)));

        // Commands to one pose: errors with the table's spread, uncorrelated from one to the next.
        double sum = 0.0, sumSq = 0.0, lagged = 0.0, previous = 0.0;
        const int n = 2000;
        for (int i = 0; i < n; ++i) {
            QVERIFY(c->moveTo({hx + (i % 2 ? 1e-3 : 0.0), 0.0, 20e-3, 0.0}).hasValue());
            const double e = errorX();
            sum += e;
            sumSq += e * e;
            lagged += e * previous;
            previous = e;
        }
        const double mean = sum / n;
        const double sd = std::sqrt(sumSq / n - mean * mean);
        QVERIFY2(sd > 0.9 * sigma && sd < 1.1 * sigma, qPrintable(QString::number(sd / sigma)));
        QVERIFY(std::abs(mean) < 4.0 * sigma / std::sqrt(double(n)));
        QVERIFY(std::abs(lagged / n) < 0.1 * sigma * sigma);
    }

    void jointLimitsRefuseMoves_data()
    {
        QTest::addColumn<double>("x");
        QTest::addColumn<double>("z");
        QTest::addColumn<double>("theta");
        QTest::addColumn<QString>("field");
        QTest::newRow("too close") << 0.1 << 0.0 << 0.0 << QStringLiteral("reach");
        QTest::newRow("too far") << 0.6 << 0.0 << 0.0 << QStringLiteral("reach");
        QTest::newRow("below the stroke") << 0.4 << -0.2 << 0.0 << QStringLiteral("z");
        QTest::newRow("joint 4") << 0.4 << 0.0 << 5.0 << QStringLiteral("theta");
        QTest::newRow("NaN") << std::nan("") << 0.0 << 0.0 << QStringLiteral("pose");
    }
    void jointLimitsRefuseMoves()
    {
        QFETCH(double, x);
        QFETCH(double, z);
        QFETCH(double, theta);
        QFETCH(QString, field);
        auto c = cell();
        const Pose before = c->reportedPose();
        const double t0 = c->elapsedSeconds();
        auto r = c->moveTo({x, 0.0, z, theta});
        QVERIFY(!r.hasValue());
        QCOMPARE(r.error().field, field);
        QCOMPARE(c->reportedPose(), before); // never half-commanded
        QCOMPARE(c->elapsedSeconds(), t0);
    }

    void moveTimeModelIsEditable()
    {
        SimulatedCellConfig cfg;
        cfg.robot.secondsPerMove = 0.25;
        cfg.robot.secondsPerGuardedStep = 0.01;
        auto c = cell(cfg);
        for (int i = 0; i < 8; ++i)
            QVERIFY(c->moveTo({0.4, 0.0, 0.01 + 0.001 * i, 0.0}).hasValue());
        QCOMPARE(c->elapsedSeconds(), 2.0);
        auto g = c->guardedMoveTo({0.4, 0.0, 0.005, 0.0}, 0.001, 0.01, {});
        QVERIFY(g.hasValue());
        QVERIFY(!g->stopped);
        QVERIFY(std::abs(c->elapsedSeconds() - (2.0 + 0.25 + 0.01 * g->steps)) < 1e-12);
    }

    void partErrorsComeFromTheSeed()
    {
        PartErrorGenerator::Profile p;
        p.seed = 77;
        auto g = PartErrorGenerator::create(p);
        QVERIFY(g.hasValue());
        auto again = PartErrorGenerator::create(p);
        // Same seed, same parts, whatever order they are asked for in.
        QCOMPARE(g->errorsFor(5), again->errorsFor(5));
        QCOMPARE(g->errorsFor(0), again->errorsFor(0));
        // Defaults: lateral Gaussian σ = 0.5 mm per axis (§6.5), phase uniform ±10° (§3.3).
        const int n = 20000;
        double sx = 0, sxx = 0, maxPhase = 0, sp = 0, spp = 0;
        for (int i = 0; i < n; ++i) {
            const PartErrors e = g->errorsFor(std::uint64_t(i));
            sx += e.dx;
            sxx += e.dx * e.dx;
            sp += e.phase;
            spp += e.phase * e.phase;
            maxPhase = std::max(maxPhase, std::abs(e.phase));
            QCOMPARE(e.tiltX, 0.0);
        }
        const double sd = std::sqrt(sxx / n - (sx / n) * (sx / n));
        QVERIFY2(std::abs(sd - 0.5e-3) < 0.02e-3, qPrintable(QString::number(sd)));
        const double tenDeg = 10.0 * 3.14159265358979 / 180.0;
        QVERIFY(maxPhase <= tenDeg);
        QVERIFY(maxPhase > 0.99 * tenDeg);
        // Uniform on ±a has σ = a/√3.
        QVERIFY(std::abs(std::sqrt(spp / n) - tenDeg / std::sqrt(3.0)) < 0.02 * tenDeg);
        // The cell exposes the true errors (the oracle's knowledge).
        SimulatedCellConfig cfg;
        cfg.errors = p;
        auto c = cell(cfg);
        c->loadPart(5);
        QCOMPARE(c->partErrors(), g->errorsFor(5));
        QCOMPARE(c->holeActual().x, cfg.robot.holeX + g->errorsFor(5).dx);
    }

    void verticalDescentsDoNotDislocateThePcd()
    {
        // Guarded descents onto the chamfers and teeth, stopped at the −30 N Fz threshold
        // (§7.3.1): far below every Table IV capacity, so the springs must never leave their
        // seats. (The solver once took an iteration that had not converged — a chamfer contact
        // switching to the face — for an over-capacity load, 5 of these 252 descents.)
        const SimulatedCellConfig config;
        auto sim = cell(config);
        int descents = 0;
        for (double r = 0.7; r <= 0.91; r += 0.1) {
            for (int k = 0; k < 12; ++k) {
                for (double ph = -4.5; ph <= 4.51; ph += 1.5) {
                    PartErrors e;
                    const double a = k * 3.14159265358979323846 / 6.0;
                    e.dx = r * 1e-3 * std::cos(a);
                    e.dy = r * 1e-3 * std::sin(a);
                    e.phase = ph * 3.14159265358979323846 / 180.0;
                    sim->setPartErrors(e);
                    sim->resetPcd();
                    const double hx = config.robot.holeX, hy = config.robot.holeY;
                    QVERIFY(sim->moveTo({hx, hy, 5e-3, 0.0}));
                    ++descents;
                    for (double z = 5e-3; z > -3e-3; z -= 0.2e-3) {
                        QVERIFY(sim->moveTo({hx, hy, z, 0.0}));
                        QVERIFY2(!sim->dislocated(),
                                 qPrintable(QStringLiteral("r %1 mm, %2°, phase %3°, z %4 mm")
                                                .arg(r)
                                                .arg(k * 30)
                                                .arg(ph)
                                                .arg(z * 1e3)));
                        if (sim->solution().wrench.fz() <= -30.0)
                            break;
                    }
                }
            }
        }
        QCOMPARE(descents, 252);
    }

    void refusesBadConfiguration_data()
    {
        QTest::addColumn<int>("fault");
        QTest::addColumn<QString>("field");
        QTest::newRow("negative clearance") << 0 << QStringLiteral("diametral_clearance");
        QTest::newRow("μ above 1") << 1 << QStringLiteral("friction_coefficient");
        QTest::newRow("zero cocking stiffness") << 2 << QStringLiteral("cocking_stiffness");
        QTest::newRow("NaN seconds per move") << 3 << QStringLiteral("seconds_per_move");
        QTest::newRow("negative lateral σ") << 4 << QStringLiteral("lateral_spread");
        QTest::newRow("tool lighter than shaft") << 5 << QStringLiteral("tool_mass");
        QTest::newRow("hole out of reach") << 6 << QStringLiteral("hole");
        QTest::newRow("bad ADC span") << 7 << QStringLiteral("adc_full_scale");
        QTest::newRow("one spline") << 8 << QStringLiteral("spline_count");
    }
    void refusesBadConfiguration()
    {
        QFETCH(int, fault);
        QFETCH(QString, field);
        SimulatedCellConfig c;
        switch (fault) {
        case 0:
            c.part.diametralClearanceM = -1e-5;
            break;
        case 1:
            c.part.frictionCoefficient = 1.5;
            break;
        case 2:
            c.pcd.cockingStiffnessNmPerRad = 0.0;
            break;
        case 3:
            c.robot.secondsPerMove = std::nan("");
            break;
        case 4:
            c.errors.lateralM = -1.0;
            break;
        case 5:
            c.toolMassKg = 0.01;
            break;
        case 6:
            c.robot.holeX = 2.0;
            break;
        case 7:
            c.adc.fullScaleV = 0.0;
            break;
        default:
            c.part.splineCount = 1;
            break;
        }
        auto made = SimulatedCell::create(c);
        QVERIFY(!made.hasValue());
        QCOMPARE(made.error().field, field);
    }
};

QTEST_GUILESS_MAIN(TestCell)
#include "tst_cell.moc"
