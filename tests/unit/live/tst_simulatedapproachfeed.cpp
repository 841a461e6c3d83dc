// The simulated approach that feeds the live panel's screenshot: a continuous 1 kHz stream,
// tared to zero in free space, with real contact forces once the shaft lands.
#include "core/live/SimulatedApproachFeed.h"

#include <QTest>

#include <cmath>

using namespace sc::core::live;

class TstSimulatedApproachFeed : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void approachAndContact()
    {
        WrenchBuffer buffer(100000);
        auto pushed = SimulatedApproachFeed::fill(buffer);
        QVERIFY2(pushed.hasValue(), qPrintable(pushed ? QString() : pushed.error().toString()));
        QCOMPARE(*pushed, 13 * 1000); // 13 poses, one second of 1 kHz samples each
        std::uint64_t next = 0;
        const auto samples = buffer.readFrom(0, next);
        QCOMPARE(samples.size(), std::size_t(13000));
        double freeFz = 0.0;
        double lowestFz = 0.0;
        double largestGap = 0.0;
        for (std::size_t i = 0; i < samples.size(); ++i) {
            if (i < 1000)
                freeFz += samples[i].wrench.fz() / 1000.0;
            lowestFz = std::min(lowestFz, samples[i].wrench.fz());
            if (i > 0) {
                QCOMPARE(samples[i].sequence, samples[i - 1].sequence + 1);
                largestGap = std::max(largestGap, samples[i].timeS - samples[i - 1].timeS);
            }
        }
        QVERIFY2(std::abs(freeFz) < 0.2, qPrintable(QString::number(freeFz))); // tared in free space
        QVERIFY2(lowestFz < -2.0,
                 qPrintable(QString::number(lowestFz))); // pressed onto the part (FRAMES.md: Fz < 0)
        QVERIFY2(largestGap < 0.0015, qPrintable(QString::number(largestGap))); // continuous time axis
    }
};

QTEST_GUILESS_MAIN(TstSimulatedApproachFeed)
#include "tst_simulatedapproachfeed.moc"
