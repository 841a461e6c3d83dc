// The sensor chain's inverse (simulation) and forward (app) directions, on the thesis' version-2
// sensor; and its refusals.
#include "calibration/SensorChain.h"
#include "core/sim/SimRandom.h"
#include "core/sim/ThesisSensor.h"

#include <QTest>

#include <cmath>

using namespace sc::calibration;
using sc::core::sim::SimRandom;
using sc::core::sim::ThesisSensor;

class TestSensorChain : public QObject
{
    Q_OBJECT

private:
    static SensorChain chain()
    {
        auto c = ThesisSensor::chain();
        if (!c)
            qFatal("%s", qPrintable(c.error().toString()));
        return *c;
    }
    /// σ of each axis for independent element noise σ_e: sqrt(Σ_i M(a,i)²)·σ_e.
    static double axisSigma(const SensorChain &c, int axis, double sigmaElement)
    {
        return c.coupling().row(axis).norm() * sigmaElement;
    }
    /// Worst-case quantisation error of each axis: Σ_i |M(a,i)|·LSB_i/2.
    static double axisQuantisation(const SensorChain &c, int axis)
    {
        const auto lsb = c.elementForcePerCountN();
        double s = 0.0;
        for (int i = 0; i < 6; ++i)
            s += std::abs(c.coupling()(axis, i)) * lsb[static_cast<std::size_t>(i)] / 2.0;
        return s;
    }

private Q_SLOTS:
    void thesisSensorIsPlausible()
    {
        const SensorChain c = chain();
        // Version-2 fits: about 0.09 V/kgf (Tables VII, IX, XI).
        for (double s : c.slopesVPerN())
            QVERIFY2(s > 0.007 && s < 0.012, qPrintable(QString::number(s)));
        // Fz row: all six rods carry H/L = sin 60°.
        for (int i = 0; i < 6; ++i)
            QVERIFY(std::abs(std::abs(c.coupling()(2, i)) - std::sin(60.0 * 3.14159265358979 / 180.0))
                    < 0.02);
        // 16 bits over ±2.5 V: one count is below Table IIA's 0.12 N element uncertainty.
        for (double f : c.elementForcePerCountN())
            QVERIFY(f < 0.12);
    }

    void noiseFreeRoundTripIsWithinQuantisation()
    {
        const SensorChain c = chain();
        SimRandom rng(7);
        for (int k = 0; k < 2000; ++k) {
            Wrench w;
            for (int a = 0; a < 3; ++a) {
                w.v[static_cast<std::size_t>(a)] = rng.uniform(-60.0, 60.0);
                w.v[static_cast<std::size_t>(a + 3)] = rng.uniform(-2.0, 2.0);
            }
            const Wrench back = c.wrenchFromCounts(c.countsFromWrench(w));
            for (int a = 0; a < 6; ++a)
                QVERIFY2(std::abs(back[static_cast<std::size_t>(a)] - w[static_cast<std::size_t>(a)])
                             <= axisQuantisation(c, a) + 1e-12,
                         qPrintable(QStringLiteral("axis %1").arg(a)));
        }
    }

    void noisyRoundTripIsWithinItsNoise()
    {
        const SensorChain c = chain();
        SimRandom rng(11);
        const double sigma = ThesisSensor::kElementUncertaintyN;
        const int n = 4000;
        double sum[6] {}, sumSq[6] {};
        Wrench w;
        w.v = {12.0, -7.0, -25.0, 0.4, -0.3, 0.1};
        for (int k = 0; k < n; ++k) {
            SensorChain::ElementValues noise {};
            for (double &e : noise)
                e = sigma * rng.gaussian();
            const Wrench back = c.wrenchFromCounts(c.countsFromWrench(w, &noise));
            for (int a = 0; a < 6; ++a) {
                const double d = back[static_cast<std::size_t>(a)] - w[static_cast<std::size_t>(a)];
                // Every reading within 5σ (+ quantisation) of the truth...
                QVERIFY(std::abs(d) < 5.0 * axisSigma(c, a, sigma) + axisQuantisation(c, a));
                sum[a] += d;
                sumSq[a] += d * d;
            }
        }
        for (int a = 0; a < 6; ++a) {
            const double mean = sum[a] / n;
            const double sd = std::sqrt(sumSq[a] / n - mean * mean);
            const double expected = axisSigma(c, a, sigma);
            // ...unbiased, with the spread the element noise implies.
            QVERIFY2(std::abs(mean) < 4.0 * expected / std::sqrt(double(n)) + axisQuantisation(c, a),
                     qPrintable(QStringLiteral("axis %1 mean %2").arg(a).arg(mean)));
            QVERIFY2(std::abs(sd / expected - 1.0) < 0.1,
                     qPrintable(QStringLiteral("axis %1 sd %2 vs %3").arg(a).arg(sd).arg(expected)));
        }
    }

    void countsSaturateAtTheConverterLimits()
    {
        const SensorChain c = chain();
        QCOMPARE(c.countFromVolts(10.0), std::int16_t(32767));
        QCOMPARE(c.countFromVolts(-10.0), std::int16_t(-32768));
        QCOMPARE(c.countFromVolts(0.0), std::int16_t(0));
        QCOMPARE(c.voltsFromCount(16384), 1.25);
        Wrench huge;
        huge.v[2] = -5000.0;
        QVERIFY(SensorChain::saturated(c.countsFromWrench(huge)));
        QVERIFY(!SensorChain::saturated(c.countsFromWrench(Wrench {})));
    }

    void refusesBadInput_data()
    {
        QTest::addColumn<int>("fault");
        QTest::addColumn<QString>("field");
        QTest::newRow("zero slope") << 0 << QStringLiteral("element 3 slope");
        QTest::newRow("NaN intercept") << 1 << QStringLiteral("element 6 intercept");
        QTest::newRow("singular M") << 2 << QStringLiteral("coupling");
        QTest::newRow("infinite M") << 3 << QStringLiteral("coupling");
        QTest::newRow("negative ADC span") << 4 << QStringLiteral("adc_full_scale");
    }
    void refusesBadInput()
    {
        QFETCH(int, fault);
        QFETCH(QString, field);
        const SensorChain good = chain();
        std::array<ElementFit, 6> fits;
        for (std::size_t i = 0; i < 6; ++i) {
            fits[i].slopeVPerN = good.slopesVPerN()[i];
            fits[i].interceptV = good.interceptsV()[i];
        }
        Matrix6 m = good.coupling();
        SensorChain::Adc adc;
        switch (fault) {
        case 0:
            fits[2].slopeVPerN = 0.0;
            break;
        case 1:
            fits[5].interceptV = std::nan("");
            break;
        case 2:
            m.row(5) = m.row(4);
            break;
        case 3:
            m(0, 0) = INFINITY;
            break;
        default:
            adc.fullScaleV = -1.0;
            break;
        }
        auto c = SensorChain::create(fits, m, adc);
        QVERIFY(!c.hasValue());
        QCOMPARE(c.error().field, field);
    }
};

QTEST_GUILESS_MAIN(TestSensorChain)
#include "tst_sensorchain.moc"
