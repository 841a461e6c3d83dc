// splinecell-cli simulate probe / mesh-sim through a real process: the exact JSON of issue 4,
// the contact properties for both parts, and the usage errors (exit 2).
#include "tests/support/ProgramRun.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QRegularExpression>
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
                 (QStringList {QStringLiteral("contact"), QStringLiteral("part"), QStringLiteral("pcd"),
                               QStringLiteral("pose"), QStringLiteral("wrench")}));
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
        QCOMPARE(
            o.keys(),
            (QStringList {"attempts", "attempts_23_deg_or_more", "direction", "effective_p_first",
                          "effective_p_second", "histogram", "mean_deg", "p_first", "p_second",
                          "rotation_90pct_deg", "rotations", "seed", "threshold_first", "threshold_second"}));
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

    /// The JSON carries every figure the text prints, and the same values (to the text's digits).
    void probeJsonCarriesEveryFigureOfTheText_data()
    {
        QTest::addColumn<QStringList>("args");
        QTest::newRow("free, spline")
            << QStringList {"--x-mm=0", "--y-mm=0", "--theta-deg=0", "--depth-mm=-2"};
        QTest::newRow("on the face, phased")
            << QStringList {"--x-mm=0.5", "--y-mm=-0.25", "--theta-deg=2", "--depth-mm=2"};
        QTest::newRow("chamfer, plain, tilted") << QStringList {
            "--x-mm=0", "--y-mm=-0.6", "--theta-deg=0", "--depth-mm=0.8", "--part=plain", "--tilt-deg=1"};
    }
    void probeJsonCarriesEveryFigureOfTheText()
    {
        QFETCH(QStringList, args);
        const QStringList base = QStringList {"simulate", "probe", "--no-noise"} + args;
        const Run text = cli(base);
        const Run json = cli(base + QStringList {"--json"});
        QCOMPARE(text.exitCode, 0);
        QCOMPARE(json.exitCode, 0);
        const QJsonObject o = QJsonDocument::fromJson(json.out).object();
        const QString t = QString::fromUtf8(text.out);
        const auto figures = [&t](const QString &pattern) {
            const QRegularExpressionMatch m = QRegularExpression(pattern).match(t);
            QStringList out;
            for (int i = 1; i <= m.lastCapturedIndex(); ++i)
                out << m.captured(i);
            return out;
        };
        // Equal to the digits the text prints: within half a unit of its last digit.
        const auto same = [](const QString &printed, double value) {
            const qsizetype dot = printed.indexOf(QLatin1Char('.'));
            const int decimals = dot < 0 ? 0 : int(printed.size() - dot - 1);
            return std::abs(printed.toDouble() - value) <= 0.5 * std::pow(10.0, -decimals) + 1e-12;
        };
        const QString num = QStringLiteral("(-?[0-9.]+)");

        QCOMPARE(figures(QStringLiteral("part: +(.+)\n")).value(0), o.value("part").toString());
        QCOMPARE(figures(QStringLiteral("contact: +(\\S+)")).value(0), o.value("contact").toString());
        const QJsonObject pose = o.value("pose").toObject();
        const QStringList p
            = figures(QStringLiteral("pose: +x %1 mm, y %1 mm, phase %1°, depth %1 mm").arg(num));
        QCOMPARE(p.size(), 4);
        const QStringList poseKeys {"x_mm", "y_mm", "theta_deg", "depth_mm"};
        for (int i = 0; i < 4; ++i)
            QVERIFY2(same(p[i], pose.value(poseKeys[i]).toDouble()), qPrintable(poseKeys[i]));
        const QJsonObject w = o.value("wrench").toObject();
        const QStringList f = figures(QStringLiteral("force: +Fx +%1 +Fy +%1 +Fz +%1 N").arg(num));
        const QStringList m = figures(QStringLiteral("moment: +Mx +%1 +My +%1 +Mz +%1 N·m").arg(num));
        QCOMPARE(f.size() + m.size(), 6);
        const QStringList axes {"Fx", "Fy", "Fz", "Mx", "My", "Mz"};
        for (int i = 0; i < 6; ++i)
            QVERIFY2(same((f + m)[i], w.value(axes[i]).toDouble()), qPrintable(axes[i] + t));
        const QJsonObject pcd = o.value("pcd").toObject();
        const QStringList c
            = figures(QStringLiteral("PCD: +lateral %1 mm, tilt %1°, axial %1 mm, torsion %1°(, DISLOCATED)?")
                          .arg(num));
        QVERIFY2(c.size() >= 4, qPrintable(t));
        const QStringList pcdKeys {"lateral_mm", "tilt_deg", "axial_mm", "torsion_deg"};
        for (int i = 0; i < 4; ++i)
            QVERIFY2(same(c[i], pcd.value(pcdKeys[i]).toDouble()), qPrintable(pcdKeys[i]));
        QCOMPARE(pcd.value("dislocated").toBool(), c.size() > 4 && !c[4].isEmpty());
    }

    void meshSimJsonCarriesEveryFigureOfTheText()
    {
        const QStringList base {"mesh-sim",        "--p-first=0.9",   "--p-second=0.6",
                                "--attempts=5000", "--direction=ccw", "--seed=3"};
        const Run text = cli(base);
        const Run json = cli(base + QStringList {"--json"});
        QCOMPARE(text.exitCode, 0);
        QCOMPARE(json.exitCode, 0);
        const QJsonObject o = QJsonDocument::fromJson(json.out).object();
        const QString t = QString::fromUtf8(text.out);
        const QRegularExpressionMatch head
            = QRegularExpression(QStringLiteral("(\\d+) attempts, (\\w+), P\\(not mesh\\) first ([0-9.]+) "
                                                "\\(rule: random\\(100\\) > (\\d+), "
                                                "effective ([0-9.]+)\\), later ([0-9.]+) \\(> (\\d+), "
                                                "effective ([0-9.]+)\\), seed (\\d+)"))
                  .match(t);
        QVERIFY2(head.hasMatch(), qPrintable(t));
        QCOMPARE(head.captured(1).toLongLong(), o.value("attempts").toInteger());
        QCOMPARE(head.captured(2), o.value("direction").toString());
        QCOMPARE(head.captured(3).toDouble(), o.value("p_first").toDouble());
        QCOMPARE(head.captured(4).toInt(), o.value("threshold_first").toInt());
        QVERIFY(std::abs(head.captured(5).toDouble() - o.value("effective_p_first").toDouble()) < 1e-6);
        QCOMPARE(head.captured(6).toDouble(), o.value("p_second").toDouble());
        QCOMPARE(head.captured(7).toInt(), o.value("threshold_second").toInt());
        QVERIFY(std::abs(head.captured(8).toDouble() - o.value("effective_p_second").toDouble()) < 1e-6);
        QCOMPARE(head.captured(9), o.value("seed").toString());

        const QJsonArray rotations = o.value("rotations").toArray();
        const QJsonObject histogram = o.value("histogram").toObject();
        QRegularExpressionMatchIterator rows
            = QRegularExpression(QStringLiteral("(?m)^ *(\\d+)° +(\\d+) +([0-9.]+) +([0-9.]+)%$"))
                  .globalMatch(t);
        int n = 0;
        for (; rows.hasNext(); ++n) {
            const QRegularExpressionMatch row = rows.next();
            QVERIFY(n < rotations.size());
            const QJsonObject r = rotations.at(n).toObject();
            QCOMPARE(row.captured(1).toInt(), r.value("rotation_deg").toInt());
            QCOMPARE(row.captured(2).toLongLong(), r.value("attempts").toInteger());
            QCOMPARE(histogram.value(row.captured(1)).toInteger(), r.value("attempts").toInteger());
            QVERIFY(std::abs(row.captured(3).toDouble() - r.value("expected").toDouble()) <= 0.05 + 1e-9);
            QVERIFY(std::abs(row.captured(4).toDouble() - r.value("cumulative_pct").toDouble())
                    <= 0.005 + 1e-9);
        }
        QVERIFY(n > 0);
        QCOMPARE(n, rotations.size());
        const QRegularExpressionMatch tail
            = QRegularExpression(QStringLiteral("mean ([0-9.]+)°, 90% of attempts within 0 to (-?\\d+)°.*, "
                                                "(\\d+) attempt\\(s\\) at 23°"))
                  .match(t);
        QVERIFY2(tail.hasMatch(), qPrintable(t));
        QVERIFY(std::abs(tail.captured(1).toDouble() - o.value("mean_deg").toDouble()) <= 0.005 + 1e-9);
        QCOMPARE(tail.captured(2).toInt(), o.value("rotation_90pct_deg").toInt());
        QCOMPARE(tail.captured(3).toLongLong(), o.value("attempts_23_deg_or_more").toInteger());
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
