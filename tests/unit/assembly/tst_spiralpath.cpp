// The spiral search of §5.6 as robot commands: probe moves of the profile's arc step, out to
// its maximum radius, with no probe point farther than the capture radius from any point of
// the disc it searches.
#include "core/assembly/SpiralPath.h"

#include <QTest>

#include <cmath>
#include <vector>

using namespace sc::core;
using learning::MoveKind;

class TestSpiralPath : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void probesCoverTheDisc_data()
    {
        QTest::addColumn<double>("arcStepMm");
        QTest::addColumn<double>("maxRadiusMm");
        QTest::addColumn<int>("stepIncrements");
        QTest::newRow("default: 1 mm out to 2 mm") << 1.0 << 2.0 << 2;
        QTest::newRow("one increment") << 0.5 << 2.0 << 1;
        QTest::newRow("1.5 mm out to 3 mm") << 1.5 << 3.0 << 3;
    }
    void probesCoverTheDisc()
    {
        QFETCH(double, arcStepMm);
        QFETCH(double, maxRadiusMm);
        QFETCH(int, stepIncrements);
        learning::TuningProfile p;
        p.spiral.arcStep = arcStepMm * 1e-3;
        p.spiral.maxRadius = maxRadiusMm * 1e-3;
        assembly::SpiralPath spiral(p);
        std::vector<std::pair<double, double>> points {{0.0, 0.0}};
        double x = 0.0, y = 0.0;
        while (auto m = spiral.next()) {
            QCOMPARE(int(m->steps), stepIncrements);
            const cell::Pose d = m->delta(p.increments);
            QVERIFY(std::abs(d.z) < 1e-15 && std::abs(d.theta) < 1e-15);
            x += d.x;
            y += d.y;
            points.emplace_back(x, y);
            QVERIFY(points.size() < 1000);
        }
        QCOMPARE(spiral.probes(), int(points.size()) - 1);
        // Every point of the disc is within half a diagonal of the probe grid of some probe: the
        // hole cannot hide between them when the capture radius exceeds it (1.025 mm for the
        // default spline against 0.71 mm here).
        const double step = arcStepMm * 1e-3;
        const double cover = step * std::sqrt(0.5) + 1e-9;
        for (double px = -maxRadiusMm * 1e-3; px <= maxRadiusMm * 1e-3; px += 0.1e-3) {
            for (double py = -maxRadiusMm * 1e-3; py <= maxRadiusMm * 1e-3; py += 0.1e-3) {
                if (std::hypot(px, py) > maxRadiusMm * 1e-3)
                    continue;
                double best = 1.0;
                for (const auto &[qx, qy] : points)
                    best = std::min(best, std::hypot(px - qx, py - qy));
                QVERIFY2(best <= cover,
                         qPrintable(QStringLiteral("(%1, %2) mm").arg(px * 1e3).arg(py * 1e3)));
            }
        }
        spiral.reset();
        QVERIFY(spiral.next());
        QCOMPARE(spiral.probes(), 1);
    }
};

QTEST_GUILESS_MAIN(TestSpiralPath)
#include "tst_spiralpath.moc"
