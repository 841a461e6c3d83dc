#include "core/learning/Discretiser.h"
#include "core/learning/TuningProfile.h"
#include "core/learning/TuningProfileValidator.h"
#include "core/profiles/EdgeProposer.h"
#include "core/profiles/NoiseFloor.h"

#include <QTest>

#include <cmath>

using namespace sc::core::learning;
using namespace sc::core::profiles;

namespace {

using Readings = std::array<std::vector<double>, kAxes>;

NoiseFloor::Sigma uniformSigma(double s)
{
    NoiseFloor::Sigma out;
    out.fill(s);
    return out;
}

/// Every axis: @p n readings spread evenly over (0, @p max] on both signs.
Readings spread(int n, double max)
{
    Readings r;
    for (auto &axis : r) {
        for (int i = 1; i <= n; ++i) {
            axis.push_back(max * i / n);
            axis.push_back(-max * i / n);
        }
    }
    return r;
}

void checkFloor(const EdgeProposal &p, double k)
{
    for (std::size_t a = 0; a < kAxes; ++a) {
        const double gap = k * p.sigma[a];
        for (const auto *e : {&p.profile.edges[a].negative, &p.profile.edges[a].positive}) {
            QVERIFY2((*e)[0] >= gap * (1.0 - 1e-9),
                     qPrintable(QStringLiteral("axis %1 first edge %2 < %3").arg(a).arg((*e)[0]).arg(gap)));
            for (std::size_t j = 1; j < e->size(); ++j)
                QVERIFY2((*e)[j] - (*e)[j - 1] >= gap * (1.0 - 1e-9),
                         qPrintable(QStringLiteral("axis %1 edges %2 and %3 closer than %4")
                                        .arg(a)
                                        .arg((*e)[j - 1])
                                        .arg((*e)[j])
                                        .arg(gap)));
        }
    }
    QVERIFY(TuningProfileValidator::validate(p.profile).empty());
}

} // namespace

/// @brief Proposed edges respect the noise floor, populate levels evenly and validate.
class TestEdgeProposer : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void noiseFloorFromTheCouplingMatrix()
    {
        sc::calibration::Matrix6 m = sc::calibration::Matrix6::Identity();
        m(2, 0) = 3.0;
        m(2, 1) = 4.0; // row 2: (3, 4, 1, 0, 0, 0), norm √26
        const auto s = NoiseFloor::fromCoupling(m, 0.12);
        QCOMPARE(s[0], 0.12);
        QVERIFY(std::fabs(s[2] - 0.12 * std::sqrt(26.0)) < 1e-12);

        auto thesis = NoiseFloor::thesisSensor();
        QVERIFY2(thesis, qPrintable(thesis ? QString() : thesis.error().toString()));
        for (double v : *thesis)
            QVERIFY(v > 0.0 && std::isfinite(v));
        // Six rods share each force axis: σ of a force is below one element's 0.12 N · √6,
        // and the moments (N·m at a lever of centimetres) are far smaller than the forces.
        QVERIFY((*thesis)[2] < 0.12 * std::sqrt(6.0) * 2.0);
        QVERIFY((*thesis)[5] < (*thesis)[0]);
    }

    void quantilesAreLinear()
    {
        const std::vector<double> v {1.0, 2.0, 3.0, 4.0};
        QCOMPARE(EdgeProposer::quantile(v, 0.0), 1.0);
        QCOMPARE(EdgeProposer::quantile(v, 1.0), 4.0);
        QCOMPARE(EdgeProposer::quantile(v, 0.5), 2.5);
    }

    void levelsArePopulatedEvenly()
    {
        const Readings r = spread(600, 60.0);
        auto p = EdgeProposer::propose(r, uniformSigma(0.01), TuningProfile {});
        QVERIFY2(p, qPrintable(p ? QString() : p.error().toString()));
        checkFloor(*p, 3.0);
        // 600 readings a side in six levels: 100 each, give or take the rounding of the edges.
        std::array<int, kMaxLevel + 1> count {};
        for (double v : r[2]) {
            if (v >= 0.0)
                ++count[static_cast<std::size_t>(Discretiser::level(v, p->profile.edges[2]))];
        }
        for (int c : count)
            QVERIFY2(std::abs(c - 100) <= 2, qPrintable(QString::number(c)));
        QVERIFY(!p->reasoning[2].isEmpty());
        QVERIFY(p->reasoning[2].join(QLatin1Char('\n')).contains(QStringLiteral("quantiles")));
    }

    void quietReadingsArePushedToTheFloor()
    {
        // All readings inside the noise: every edge is pushed to k·σ steps: 0.3, 0.6, … 1.5 N.
        Readings r;
        for (auto &axis : r)
            for (int i = 0; i < 100; ++i)
                axis.push_back((i % 2 ? 1 : -1) * 0.001 * (i + 1));
        auto p = EdgeProposer::propose(r, uniformSigma(0.1), TuningProfile {});
        QVERIFY2(p, qPrintable(p ? QString() : p.error().toString()));
        checkFloor(*p, 3.0);
        const std::array<double, 5> expected {0.3, 0.6, 0.9, 1.2, 1.5};
        for (std::size_t j = 0; j < 5; ++j) {
            QVERIFY(std::fabs(p->profile.edges[0].positive[j] - expected[j]) < 1e-9);
            QVERIFY(std::fabs(p->profile.edges[4].negative[j] - expected[j]) < 1e-9);
        }
        QVERIFY(p->reasoning[0].join(QLatin1Char('\n')).contains(QStringLiteral("raised")));
    }

    void largerKSpreadsFurther_data()
    {
        QTest::addColumn<double>("k");
        QTest::newRow("k=2") << 2.0;
        QTest::newRow("k=3") << 3.0;
        QTest::newRow("k=5") << 5.0;
        QTest::newRow("k=10") << 10.0;
    }
    void largerKSpreadsFurther()
    {
        QFETCH(double, k);
        auto sigma = NoiseFloor::thesisSensor();
        QVERIFY(sigma);
        EdgeProposer::Options o;
        o.k = k;
        auto p = EdgeProposer::propose(spread(300, 5.0), *sigma, TuningProfile {}, o);
        QVERIFY2(p, qPrintable(p ? QString() : p.error().toString()));
        checkFloor(*p, k);
    }

    void sensorRangePullsBack()
    {
        EdgeProposer::Options o;
        o.sensorRange = sc::calibration::Wrench {{50.0, 50.0, 50.0, 50.0, 50.0, 50.0}};
        auto p = EdgeProposer::propose(spread(600, 100.0), uniformSigma(1.0), TuningProfile {}, o);
        QVERIFY2(p, qPrintable(p ? QString() : p.error().toString()));
        checkFloor(*p, 3.0);
        QCOMPARE(p->profile.edges[2].negative[4], 50.0);
        QCOMPARE(p->profile.edges[2].negative[3], 47.0);
        QCOMPARE(p->profile.edges[2].negative[2], 44.0);
        QVERIFY(TuningProfileValidator::validate(p->profile, o.sensorRange).empty());

        o.sensorRange = sc::calibration::Wrench {{12.0, 12.0, 12.0, 12.0, 12.0, 12.0}};
        auto tooSmall = EdgeProposer::propose(spread(600, 100.0), uniformSigma(1.0), TuningProfile {}, o);
        QVERIFY(!tooSmall);
        QCOMPARE(tooSmall.error().field, QStringLiteral("edges.Fx.negative"));
        QVERIFY(tooSmall.error().message.contains(QStringLiteral("do not fit")));
    }

    void fewReadingsKeepTheBase()
    {
        Readings r;
        r[2] = {-12.0, -3.0};
        auto p = EdgeProposer::propose(r, uniformSigma(0.1), TuningProfile {});
        QVERIFY(p);
        QCOMPARE(p->profile.edges[2].negative, TuningProfile {}.edges[2].negative);
        QVERIFY(p->reasoning[2].join(QLatin1Char('\n')).contains(QStringLiteral("keeping the base edges")));
        checkFloor(*p, 3.0);
    }

    void badInputsAreRefused()
    {
        auto sigma = uniformSigma(0.1);
        sigma[4] = 0.0;
        auto p = EdgeProposer::propose(spread(50, 5.0), sigma, TuningProfile {});
        QVERIFY(!p);
        QCOMPARE(p.error().field, QStringLiteral("sigma.My"));
        EdgeProposer::Options o;
        o.k = -1.0;
        auto q = EdgeProposer::propose(spread(50, 5.0), uniformSigma(0.1), TuningProfile {}, o);
        QVERIFY(!q);
        QCOMPARE(q.error().field, QStringLiteral("k"));
    }
};

QTEST_GUILESS_MAIN(TestEdgeProposer)
#include "tst_edgeproposer.moc"
