// Per-element least-squares fits against hand-computed values, outliers, tolerance, hysteresis,
// and the figures of the thesis' shipped tables (App. E).
#include "calibration/ElementCsvReader.h"
#include "calibration/ElementFitter.h"
#include "calibration/StudentT.h"
#include "calibration/Units.h"

#include <QTest>

#include <cmath>

using namespace sc::calibration;

namespace {

ElementSeries series(std::vector<double> f, std::vector<double> v)
{
    ElementSeries s;
    s.element = 1;
    s.loadsN = std::move(f);
    s.volts = std::move(v);
    return s;
}

const QString kData = QStringLiteral(SPLINECELL_SOURCE_DIR "/calibration/data/");

} // namespace

class TstElementFitter : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void handComputed_data()
    {
        QTest::addColumn<std::vector<double>>("loads");
        QTest::addColumn<std::vector<double>>("volts");
        QTest::addColumn<double>("slope");
        QTest::addColumn<double>("intercept");
        QTest::addColumn<double>("r2");
        QTest::addColumn<double>("se");
        QTest::addColumn<double>("maxDevPct");
        // F̄ = 2.5, V̄ = 5, Sxx = 5, Sxy = 9.7 → slope 1.94, intercept 0.15; residuals
        // 0.01, -0.13, 0.23, -0.11; SSE 0.082, SST 18.9; FSO = 1.94·4 = 7.76.
        QTest::newRow("four points") << std::vector<double> {1, 2, 3, 4}
                                     << std::vector<double> {2.1, 3.9, 6.2, 7.8} << 1.94 << 0.15
                                     << 1.0 - 0.082 / 18.9 << std::sqrt(0.082 / 2.0) << 100.0 * 0.23 / 7.76;
        // Exact line: zero residuals.
        QTest::newRow("exact") << std::vector<double> {0, 10, 20} << std::vector<double> {0.5, 1.5, 2.5}
                               << 0.1 << 0.5 << 1.0 << 0.0 << 0.0;
        // Negative slope (an element in compression).
        QTest::newRow("negative") << std::vector<double> {1, 2, 3} << std::vector<double> {-0.1, -0.2, -0.3}
                                  << -0.1 << 0.0 << 1.0 << 0.0 << 0.0;
    }
    void handComputed()
    {
        QFETCH(std::vector<double>, loads);
        QFETCH(std::vector<double>, volts);
        QFETCH(double, slope);
        QFETCH(double, intercept);
        QFETCH(double, r2);
        QFETCH(double, se);
        QFETCH(double, maxDevPct);
        auto fit = ElementFitter::fit(series(loads, volts));
        QVERIFY2(fit.hasValue(), qPrintable(fit ? QString() : fit.error().toString()));
        QVERIFY(std::abs(fit->slopeVPerN - slope) < 1e-12);
        QVERIFY(std::abs(fit->interceptV - intercept) < 1e-12);
        QVERIFY(std::abs(fit->r2 - r2) < 1e-12);
        QVERIFY(std::abs(fit->standardError - se) < 1e-12);
        QVERIFY(std::abs(fit->maxDeviationPctFs - maxDevPct) < 1e-9);
        QCOMPARE(fit->residuals.size(), loads.size());
        // Run-time inverse.
        QVERIFY(std::abs(fit->forceFromVolts(fit->voltsFromForce(3.7)) - 3.7) < 1e-12);
    }

    void kgfIsConvertedToNewtons()
    {
        auto set = ElementCsvReader::parse(QStringLiteral("load_kgf,element_1_V\n1,0.1\n2,0.2\n3,0.3\n"),
                                           QStringLiteral("k"));
        QVERIFY(set.hasValue());
        auto fit = ElementFitter::fit(set->elements[0]);
        QVERIFY(fit.hasValue());
        QVERIFY(std::abs(fit->slopeVPerN - 0.1 / units::kNewtonPerKgf) < 1e-15);
    }

    void toleranceDecides_data()
    {
        QTest::addColumn<double>("tolerance");
        QTest::addColumn<bool>("within");
        QTest::newRow("1 %") << 1.0 << false; // max deviation 2.96 % FS
        QTest::newRow("3 %") << 3.0 << true;
    }
    void toleranceDecides()
    {
        QFETCH(double, tolerance);
        QFETCH(bool, within);
        FitOptions o;
        o.tolerancePctFs = tolerance;
        auto fit = ElementFitter::fit(series({1, 2, 3, 4}, {2.1, 3.9, 6.2, 7.8}), o);
        QVERIFY(fit.hasValue());
        QCOMPARE(fit->withinTolerance, within);
        QCOMPARE(fit->tolerancePctFs, tolerance);
    }

    void studentT()
    {
        // Tabulated two-sided 5 % critical values: t(0.975, 9) = 2.262, t(0.975, 30) = 2.042.
        QVERIFY(std::abs(StudentT::upperQuantile(0.025, 9) - 2.2622) < 1e-3);
        QVERIFY(std::abs(StudentT::upperQuantile(0.025, 30) - 2.0423) < 1e-3);
        QVERIFY(std::abs(StudentT::upperTail(0.0, 5) - 0.5) < 1e-12);
    }

    void flagsAndRefitsOutlier()
    {
        std::vector<double> f;
        std::vector<double> v;
        for (int i = 0; i < 10; ++i) {
            f.push_back(10.0 * (i + 1));
            v.push_back(0.01 * f.back() + 0.05 + (i % 2 ? 0.0005 : -0.0005));
        }
        v[6] += 0.05; // one point that does not belong
        auto fit = ElementFitter::fit(series(f, v));
        QVERIFY(fit.hasValue());
        QCOMPARE(fit->outliers, std::vector<int> {6});
        QVERIFY(fit->excluded.empty());
        QVERIFY(std::abs(fit->studentised[6]) > fit->outlierThreshold);

        FitOptions o;
        o.excludeOutliers = true;
        auto refit = ElementFitter::fit(series(f, v), o);
        QVERIFY(refit.hasValue());
        QCOMPARE(refit->outliers, std::vector<int> {6});
        QCOMPARE(refit->excluded, std::vector<int> {6});
        QCOMPARE(refit->pointsUsed, 9);
        QVERIFY(std::abs(refit->slopeVPerN - 0.01) < 2e-5);
        QVERIFY(std::abs(refit->residuals[6] - 0.05) < 2e-3); // still reported for the excluded row
        QVERIFY(std::isnan(refit->studentised[6]));
        QVERIFY(refit->maxDeviationPctFs < fit->maxDeviationPctFs);
    }

    void hysteresis()
    {
        auto set = ElementCsvReader::parse(
            QStringLiteral("load_N,element_1_V,series\n0,0,loading\n10,1,loading\n20,2,loading\n"
                           "20,2,unloading\n10,1.05,unloading\n0,0.02,unloading\n"),
            QStringLiteral("h"));
        QVERIFY(set.hasValue());
        auto fit = ElementFitter::fit(set->elements[0]);
        QVERIFY(fit.hasValue());
        QVERIFY(fit->hasHysteresis());
        // max |unloading − loading| = 0.05 V at 10 N; FSO = 0.1 V/N · 20 N = 2 V → 2.5 % FS.
        QVERIFY(std::abs(fit->hysteresisPctFs - 2.5) < 1e-9);
        auto noUnload = ElementFitter::fit(series({0, 10, 20}, {0, 1, 2}));
        QVERIFY(!noUnload->hasHysteresis());
    }

    void refusesBadOptions_data()
    {
        QTest::addColumn<double>("tolerance");
        QTest::addColumn<double>("threshold");
        QTest::addColumn<std::vector<int>>("exclude");
        QTest::addColumn<QString>("message");
        QTest::newRow("zero tolerance") << 0.0 << 0.0 << std::vector<int> {} << "tolerance";
        QTest::newRow("negative threshold") << 1.0 << -1.0 << std::vector<int> {} << "threshold";
        QTest::newRow("row out of range") << 1.0 << 0.0 << std::vector<int> {7} << "does not exist";
        QTest::newRow("too many excluded") << 1.0 << 0.0 << std::vector<int> {0, 1} << "only 2 point";
    }
    void refusesBadOptions()
    {
        QFETCH(double, tolerance);
        QFETCH(double, threshold);
        QFETCH(std::vector<int>, exclude);
        QFETCH(QString, message);
        FitOptions o;
        o.tolerancePctFs = tolerance;
        o.outlierThreshold = threshold;
        o.excludeRows = exclude;
        auto fit = ElementFitter::fit(series({1, 2, 3, 4}, {0.1, 0.2, 0.3, 0.4}), o);
        QVERIFY(!fit.hasValue());
        QVERIFY2(fit.error().message.contains(message), qPrintable(fit.error().toString()));
    }

    /// The thesis' tables as shipped: what the data warrants (see calibration/data/README.md).
    void shippedTables_data()
    {
        QTest::addColumn<QStringList>("files");
        QTest::addColumn<int>("element");
        QTest::addColumn<double>("slopeVPerKgf");
        QTest::addColumn<bool>("within");
        QTest::addColumn<std::vector<int>>("outliers");
        const QStringList v1 {"table_VI_v1_elements_1_2.csv", "table_VIII_v1_elements_3_4.csv",
                              "table_X_v1_elements_5_6.csv"};
        const QStringList v2 {"table_VII_v2_elements_1_2.csv", "table_IX_v2_elements_3_4.csv",
                              "table_XI_v2_elements_5_6.csv"};
        QTest::newRow("v1 e1") << v1 << 1 << 0.043858 << true << std::vector<int> {};
        QTest::newRow("v1 e2") << v1 << 2 << 0.042512 << true << std::vector<int> {};
        QTest::newRow("v1 e3") << v1 << 3 << 0.045237 << true << std::vector<int> {};
        QTest::newRow("v1 e4") << v1 << 4 << 0.047017 << true << std::vector<int> {};
        QTest::newRow("v1 e5") << v1 << 5 << 0.050136 << true << std::vector<int> {};
        // 1.01918 V at 24.971 kgf (printed with five decimals) is far off the line.
        QTest::newRow("v1 e6") << v1 << 6 << 0.042320 << false << std::vector<int> {11};
        // Version 2: every element bends over its two highest loads (15.902 and 18.150 kgf) and
        // fails 1 % FS; no single point stands out by the rule.
        for (int e = 1; e <= 6; ++e)
            QTest::newRow(qPrintable(QStringLiteral("v2 e%1").arg(e)))
                << v2 << e << 0.0 << false << std::vector<int> {};
    }
    void shippedTables()
    {
        QFETCH(QStringList, files);
        QFETCH(int, element);
        QFETCH(double, slopeVPerKgf);
        QFETCH(bool, within);
        QFETCH(std::vector<int>, outliers);
        QStringList paths;
        for (const QString &f : files)
            paths << kData + f;
        auto set = ElementCsvReader::readFiles(paths);
        QVERIFY2(set.hasValue(), qPrintable(set ? QString() : set.error().toString()));
        auto fit = ElementFitter::fit(*set->find(element));
        QVERIFY(fit.hasValue());
        if (slopeVPerKgf > 0.0)
            QVERIFY2(std::abs(fit->slopeVPerN * units::kNewtonPerKgf - slopeVPerKgf) < 1e-5,
                     qPrintable(QString::number(fit->slopeVPerN * units::kNewtonPerKgf, 'g', 8)));
        QCOMPARE(fit->withinTolerance, within);
        QCOMPARE(fit->outliers, outliers);
        QVERIFY(fit->r2 > 0.97);
    }
};

QTEST_GUILESS_MAIN(TstElementFitter)
#include "tst_elementfitter.moc"
