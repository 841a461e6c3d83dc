// splinecell-cli simulate probe / mesh-sim through a real process: the exact JSON of issue 4,
// the contact properties for both parts, and the usage errors (exit 2).
#include "tests/support/ProgramRun.h"

#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTest>

#include <cmath>

class TestSimCli : public QObject
{
    Q_OBJECT

private:
    using Run = sc::tests::ProgramRun;
    static Run cli(const QStringList &args) { return sc::tests::runCli(args, sc::tests::ProgramOptions()); }
    static QJsonObject probe(double x, double y, double t, double d, const QString &part, bool noise = false)
    {
        QStringList a {QStringLiteral("simulate"),
                       QStringLiteral("probe"),
                       QStringLiteral("--x-mm=%1").arg(x),
                       QStringLiteral("--y-mm=%1").arg(y),
                       QStringLiteral("--theta-deg=%1").arg(t),
                       QStringLiteral("--depth-mm=%1").arg(d),
                       QStringLiteral("--part"),
                       part,
                       QStringLiteral("--json")};
        if (!noise)
            a << QStringLiteral("--no-noise");
        const Run r = cli(a);
        if (r.exitCode != 0)
            qWarning("%s", r.err.constData());
        return QJsonDocument::fromJson(r.out).object();
    }

private Q_SLOTS:
    void probeJsonHasTheIssuesShape()
    {
        const QJsonObject o = probe(0.0, 0.0, 0.0, -2.0, QStringLiteral("spline"), true);
        QCOMPARE(o.keys(),
                 (QStringList {QStringLiteral("contact"), QStringLiteral("pcd"), QStringLiteral("wrench")}));
        const QJsonObject w = o.value(QStringLiteral("wrench")).toObject();
        for (const char *axis : {"Fx", "Fy", "Fz", "Mx", "My", "Mz"})
            QVERIFY2(w.value(QLatin1String(axis)).isDouble(), axis);
        const QJsonObject pcd = o.value(QStringLiteral("pcd")).toObject();
        QVERIFY(pcd.value(QStringLiteral("lateral_mm")).isDouble());
        QVERIFY(pcd.value(QStringLiteral("tilt_deg")).isDouble());
        QCOMPARE(pcd.value(QStringLiteral("dislocated")).toBool(true), false);
        QCOMPARE(o.value(QStringLiteral("contact")).toString(), QStringLiteral("free"));
        QVERIFY(std::abs(w.value(QStringLiteral("Fz")).toDouble()) < 1.0); // tared, noise only
    }

    void probeShowsThePropertiesForBothParts_data()
    {
        QTest::addColumn<QString>("part");
        QTest::newRow("spline") << QStringLiteral("spline");
        QTest::newRow("plain") << QStringLiteral("plain");
    }
    void probeShowsThePropertiesForBothParts()
    {
        QFETCH(QString, part);
        const auto wrench = [](const QJsonObject &o, const char *axis) {
            return o.value(QStringLiteral("wrench")).toObject().value(QLatin1String(axis)).toDouble();
        };
        const auto contact
            = [](const QJsonObject &o) { return o.value(QStringLiteral("contact")).toString(); };
        // Free space: zero after tare (no noise: exactly).
        const QJsonObject free = probe(0.0, 0.0, 0.0, -1.0, part);
        QCOMPARE(contact(free), QStringLiteral("free"));
        QCOMPARE(wrench(free, "Fz"), 0.0);
        // Face landing: My follows an X offset, -Mx a Y offset.
        const QJsonObject faceX = probe(-2.0, 0.0, 0.0, 0.6, part);
        QCOMPARE(contact(faceX), QStringLiteral("face"));
        QVERIFY(wrench(faceX, "Fz") < -1.0);
        QVERIFY(wrench(faceX, "My") < 0.0);
        const QJsonObject faceY = probe(0.0, 2.5, 0.0, 0.6, part);
        QVERIFY(wrench(faceY, "Mx") < 0.0);
        // Chamfer: the sensor's lateral force points toward the offset (the shaft is pushed to the axis).
        const QJsonObject chamfer = probe(0.0, -0.6, 0.0, 0.8, part);
        QCOMPARE(contact(chamfer), QStringLiteral("chamfer"));
        QVERIFY(wrench(chamfer, "Fy") < -0.1);
        // Centred and phased: to the bottom, under §7.3.1's thresholds.
        const QJsonObject bottom = probe(0.0, 0.0, 0.0, 25.4, part);
        QCOMPARE(contact(bottom), QStringLiteral("bottom"));
        QVERIFY(wrench(bottom, "Fz") > -30.0 && wrench(bottom, "Fz") < 0.0);
        // Phase: only the spline cares.
        const QJsonObject phased = probe(0.0, 0.0, 3.0, 1.5, part);
        if (part == QLatin1String("spline")) {
            QCOMPARE(contact(phased), QStringLiteral("teeth"));
            QVERIFY(wrench(phased, "Fz") < -2.0);
            QVERIFY(wrench(phased, "Mz") > 0.005);
            const QJsonObject other = probe(0.0, 0.0, -3.0, 1.5, part);
            QVERIFY(wrench(other, "Mz") < -0.005);
        } else {
            QCOMPARE(contact(phased), QStringLiteral("free"));
        }
    }

    void probeRefusesBadArguments_data()
    {
        QTest::addColumn<QStringList>("args");
        const QStringList ok {QStringLiteral("--x-mm=0"), QStringLiteral("--y-mm=0"),
                              QStringLiteral("--theta-deg=0"), QStringLiteral("--depth-mm=1")};
        QTest::newRow("missing depth") << ok.mid(0, 3);
        QTest::newRow("not a number") << (ok.mid(1) + QStringList {QStringLiteral("--x-mm=north")});
        QTest::newRow("out of range") << (ok.mid(1) + QStringList {QStringLiteral("--x-mm=500")});
        QTest::newRow("bad part") << (ok + QStringList {QStringLiteral("--part=gear")});
        QTest::newRow("stray argument") << (ok + QStringList {QStringLiteral("extra")});
        QTest::newRow("unknown option") << (ok + QStringList {QStringLiteral("--speed=3")});
    }
    void probeRefusesBadArguments()
    {
        QFETCH(QStringList, args);
        const Run r = cli(QStringList {QStringLiteral("simulate"), QStringLiteral("probe")} + args);
        QCOMPARE(r.exitCode, 2);
        QVERIFY(r.out.isEmpty());
        QVERIFY(r.err.contains("splinecell-cli"));
    }

    void meshSimJsonIsAHistogramOfTheAttempts()
    {
        const Run r = cli({QStringLiteral("mesh-sim"), QStringLiteral("--p-first"), QStringLiteral("0.95"),
                           QStringLiteral("--p-second"), QStringLiteral("0.70"), QStringLiteral("--attempts"),
                           QStringLiteral("39000"), QStringLiteral("--direction"), QStringLiteral("cw"),
                           QStringLiteral("--seed"), QStringLiteral("7"), QStringLiteral("--json")});
        QCOMPARE(r.exitCode, 0);
        const QJsonObject o = QJsonDocument::fromJson(r.out).object();
        QCOMPARE(o.keys(), QStringList {QStringLiteral("histogram")});
        const QJsonObject h = o.value(QStringLiteral("histogram")).toObject();
        qint64 total = 0;
        for (auto it = h.begin(); it != h.end(); ++it)
            total += it.value().toInteger();
        QCOMPARE(total, qint64(39000));
        // Rules of App. G2: P(0) = 0.06, P(1) = 0.94·0.31.
        QVERIFY(std::abs(h.value(QStringLiteral("0")).toDouble() / 39000.0 - 0.06) < 0.01);
        QVERIFY(std::abs(h.value(QStringLiteral("1")).toDouble() / 39000.0 - 0.94 * 0.31) < 0.015);
        // Same seed, same output.
        const Run again
            = cli({QStringLiteral("mesh-sim"), QStringLiteral("--p-first=0.95"),
                   QStringLiteral("--p-second=0.70"), QStringLiteral("--attempts=39000"),
                   QStringLiteral("--direction=cw"), QStringLiteral("--seed=7"), QStringLiteral("--json")});
        QCOMPARE(again.out, r.out);
    }

    void meshSimRefusesBadArguments_data()
    {
        QTest::addColumn<QStringList>("args");
        QTest::newRow("p-first above 1")
            << QStringList {QStringLiteral("--p-first=1.2"), QStringLiteral("--p-second=0.7"),
                            QStringLiteral("--attempts=10")};
        QTest::newRow("no attempts") << QStringList {QStringLiteral("--p-first=0.9"),
                                                     QStringLiteral("--p-second=0.7")};
        QTest::newRow("zero attempts")
            << QStringList {QStringLiteral("--p-first=0.9"), QStringLiteral("--p-second=0.7"),
                            QStringLiteral("--attempts=0")};
        QTest::newRow("bad direction")
            << QStringList {QStringLiteral("--p-first=0.9"), QStringLiteral("--p-second=0.7"),
                            QStringLiteral("--attempts=10"), QStringLiteral("--direction=up")};
        QTest::newRow("bad seed") << QStringList {
            QStringLiteral("--p-first=0.9"), QStringLiteral("--p-second=0.7"),
            QStringLiteral("--attempts=10"), QStringLiteral("--seed=-4")};
    }
    void meshSimRefusesBadArguments()
    {
        QFETCH(QStringList, args);
        const Run r = cli(QStringList {QStringLiteral("mesh-sim")} + args);
        QCOMPARE(r.exitCode, 2);
        QVERIFY(r.err.contains("mesh-sim"));
    }
};

QTEST_GUILESS_MAIN(TestSimCli)
#include "tst_simcli.moc"
