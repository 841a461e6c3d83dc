// Low-pass filter of the live wrench: step responses against the closed forms, −3 dB at the
// cutoff, steady start after reset, and every refused setting.
#include "core/live/LowPassFilter.h"

#include <QTest>

#include <cmath>
#include <numbers>

using namespace sc::core::live;
using sc::calibration::Wrench;

Q_DECLARE_METATYPE(LowPassFilter::Kind)

namespace {

Wrench uniform(double v)
{
    Wrench w;
    w.v.fill(v);
    return w;
}

/// Continuous step response of a 2nd-order Butterworth (ζ = 1/√2) at @p t.
double butterworthStep(double fc, double t)
{
    const double wn = 2.0 * std::numbers::pi * fc;
    const double zeta = 1.0 / std::numbers::sqrt2;
    const double wd = wn * std::sqrt(1.0 - zeta * zeta);
    return 1.0
        - std::exp(-zeta * wn * t)
        * (std::cos(wd * t) + zeta / std::sqrt(1.0 - zeta * zeta) * std::sin(wd * t));
}

} // namespace

class TstLowPassFilter : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void stepResponse_data()
    {
        QTest::addColumn<LowPassFilter::Kind>("kind");
        QTest::addColumn<double>("cutoffHz");
        QTest::addColumn<double>("rateHz");
        QTest::addColumn<int>("steps");
        QTest::addColumn<double>("expected");
        QTest::addColumn<double>("tolerance");
        const auto first = LowPassFilter::Kind::FirstOrder;
        const auto bw = LowPassFilter::Kind::Butterworth2;
        // First order: exactly 1 − exp(−2π·fc·n/fs) (matched pole).
        QTest::newRow("1st 10Hz@1k n=1")
            << first << 10.0 << 1000.0 << 1 << 1.0 - std::exp(-0.02 * std::numbers::pi) << 1e-12;
        QTest::newRow("1st 10Hz@1k n=16 (τ)")
            << first << 10.0 << 1000.0 << 16 << 1.0 - std::exp(-0.32 * std::numbers::pi) << 1e-12;
        QTest::newRow("1st 10Hz@1k n=100")
            << first << 10.0 << 1000.0 << 100 << 1.0 - std::exp(-2.0 * std::numbers::pi) << 1e-12;
        QTest::newRow("1st 50Hz@7k n=70")
            << first << 50.0 << 7000.0 << 70 << 1.0 - std::exp(-std::numbers::pi) << 1e-12;
        // Butterworth: the bilinear transform integrates like the trapezoidal rule, so the step
        // that arrives at sample 1 acts as if it came half a sample earlier: after n samples the
        // output is the continuous response at (n − ½)/fs, closely when fc ≪ fs.
        QTest::newRow("bw 10Hz@1k n=10")
            << bw << 10.0 << 1000.0 << 10 << butterworthStep(10.0, (10 - 0.5) / 1000.0) << 1e-3;
        QTest::newRow("bw 10Hz@1k n=25")
            << bw << 10.0 << 1000.0 << 25 << butterworthStep(10.0, (25 - 0.5) / 1000.0) << 1e-3;
        QTest::newRow("bw 10Hz@1k n=50")
            << bw << 10.0 << 1000.0 << 50 << butterworthStep(10.0, (50 - 0.5) / 1000.0) << 1e-3;
        QTest::newRow("bw 10Hz@1k n=100")
            << bw << 10.0 << 1000.0 << 100 << butterworthStep(10.0, (100 - 0.5) / 1000.0) << 1e-3;
        QTest::newRow("bw 5Hz@1k n=300 (settled)") << bw << 5.0 << 1000.0 << 300 << 1.0 << 2e-3;
    }

    void stepResponse()
    {
        QFETCH(LowPassFilter::Kind, kind);
        QFETCH(double, cutoffHz);
        QFETCH(double, rateHz);
        QFETCH(int, steps);
        QFETCH(double, expected);
        QFETCH(double, tolerance);
        auto f = LowPassFilter::create({kind, cutoffHz, rateHz});
        QVERIFY2(f.hasValue(), qPrintable(f ? QString() : f.error().toString()));
        QCOMPARE(f->apply(uniform(0.0)).fz(), 0.0); // primes at rest
        Wrench y;
        for (int i = 0; i < steps; ++i)
            y = f->apply(uniform(1.0));
        for (std::size_t axis = 0; axis < Wrench::kAxes; ++axis)
            QVERIFY2(std::abs(y.v[axis] - expected) <= tolerance,
                     qPrintable(
                         QStringLiteral("axis %1: %2, expected %3").arg(axis).arg(y.v[axis]).arg(expected)));
    }

    void butterworthOvershoot()
    {
        // ζ = 1/√2: overshoot exp(−π) = 4.32 %.
        auto f = LowPassFilter::create({LowPassFilter::Kind::Butterworth2, 10.0, 1000.0});
        QVERIFY(f.hasValue());
        f->apply(uniform(0.0));
        double peak = 0.0;
        for (int i = 0; i < 1000; ++i)
            peak = std::max(peak, f->apply(uniform(1.0)).fx());
        QVERIFY2(std::abs(peak - (1.0 + std::exp(-std::numbers::pi))) < 2e-3,
                 qPrintable(QString::number(peak)));
    }

    void gainAtCutoff_data()
    {
        QTest::addColumn<LowPassFilter::Kind>("kind");
        QTest::addColumn<double>("tolerance");
        QTest::newRow("butterworth: exactly −3 dB (pre-warped)") << LowPassFilter::Kind::Butterworth2 << 2e-3;
        QTest::newRow("first order: −3 dB within 1 %") << LowPassFilter::Kind::FirstOrder << 1e-2;
    }

    void gainAtCutoff()
    {
        QFETCH(LowPassFilter::Kind, kind);
        QFETCH(double, tolerance);
        const double fc = 20.0, fs = 1000.0;
        auto f = LowPassFilter::create({kind, fc, fs});
        QVERIFY(f.hasValue());
        double amplitude = 0.0;
        for (int n = 0; n < 5000; ++n) {
            const double y = f->apply(uniform(std::sin(2.0 * std::numbers::pi * fc * n / fs))).mz();
            if (n >= 4000)
                amplitude = std::max(amplitude, std::abs(y));
        }
        QVERIFY2(std::abs(amplitude - 1.0 / std::numbers::sqrt2) < tolerance,
                 qPrintable(QString::number(amplitude)));
    }

    void resetStartsSteady()
    {
        auto f = LowPassFilter::create({LowPassFilter::Kind::Butterworth2, 5.0, 1000.0});
        QVERIFY(f.hasValue());
        for (int i = 0; i < 100; ++i)
            f->apply(uniform(0.0));
        f->reset();
        // After a reset a constant 12 N is passed on at once, without a transient from the past.
        for (int i = 0; i < 50; ++i)
            QCOMPARE(qRound64(f->apply(uniform(12.0)).fz() * 1e9), qRound64(12.0 * 1e9));
    }

    void noneIsIdentity()
    {
        auto f = LowPassFilter::create({LowPassFilter::Kind::None, -1.0, 0.0}); // settings unused
        QVERIFY(f.hasValue());
        Wrench w;
        w.v = {1, -2, 3, -4, 5, -6};
        QCOMPARE(f->apply(w), w);
        QCOMPARE(f->describe(), QStringLiteral("none"));
    }

    void refused_data()
    {
        QTest::addColumn<double>("cutoffHz");
        QTest::addColumn<double>("rateHz");
        QTest::addColumn<QString>("field");
        QTest::newRow("zero rate") << 10.0 << 0.0 << QStringLiteral("sampleRateHz");
        QTest::newRow("NaN rate") << 10.0 << std::nan("") << QStringLiteral("sampleRateHz");
        QTest::newRow("negative cutoff") << -1.0 << 1000.0 << QStringLiteral("cutoffHz");
        QTest::newRow("infinite cutoff")
            << std::numeric_limits<double>::infinity() << 1000.0 << QStringLiteral("cutoffHz");
        QTest::newRow("Nyquist") << 500.0 << 1000.0 << QStringLiteral("cutoffHz");
    }

    void refused()
    {
        QFETCH(double, cutoffHz);
        QFETCH(double, rateHz);
        QFETCH(QString, field);
        for (auto kind : {LowPassFilter::Kind::FirstOrder, LowPassFilter::Kind::Butterworth2}) {
            auto f = LowPassFilter::create({kind, cutoffHz, rateHz});
            QVERIFY(!f.hasValue());
            QCOMPARE(f.error().field, field);
        }
    }
};

QTEST_GUILESS_MAIN(TstLowPassFilter)
#include "tst_lowpassfilter.moc"
