// ATI .cal import/export: a file in ATI's layout reads correctly (UserAxis, and Axis/scale with
// BasicTransform for older files), round trips, and malformed files are refused clearly.
#include "calibration/AtiCalibrationFile.h"

#include <QTemporaryDir>
#include <QTest>

#include <cmath>

using namespace sc::calibration;

namespace {

const QString kFixtures = QStringLiteral(SPLINECELL_SOURCE_DIR "/tests/data/calibration/");

QByteArray wrap(const QByteArray &calibrationAttrs, const QByteArray &body,
                const QByteArray &sensorAttrs = "NumGages=\"6\"")
{
    return "<?xml version=\"1.0\" encoding=\"utf-8\"?>\n<FTSensor Serial=\"FT1\" " + sensorAttrs
        + ">\n<Calibration " + calibrationAttrs + ">\n" + body + "</Calibration>\n</FTSensor>\n";
}

QByteArray userAxes(int skip = -1, const QByteArray &fxValues = "1 0 0 0 0 0")
{
    const char *names[] = {"Fx", "Fy", "Fz", "Tx", "Ty", "Tz"};
    QByteArray out;
    for (int i = 0; i < 6; ++i) {
        if (i == skip)
            continue;
        QByteArray v;
        for (int c = 0; c < 6; ++c)
            v += c == i ? " 2" : " 0";
        out += "<UserAxis Name=\"" + QByteArray(names[i]) + "\" values=\"" + (i == 0 ? fxValues : v)
            + "\" max=\"100\"/>\n";
    }
    return out;
}

const QByteArray kUnits = "ForceUnits=\"N\" TorqueUnits=\"N-m\" DistUnits=\"m\"";

} // namespace

class TstAtiCalibrationFile : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void readsRealLayout()
    {
        auto cal = AtiCalibrationFile::readFile(kFixtures + "ati_ft99001.cal");
        QVERIFY2(cal.hasValue(), qPrintable(cal ? QString() : cal.error().toString()));
        QCOMPARE(cal->serial, QStringLiteral("FT99001"));
        QCOMPARE(cal->bodyStyle, QStringLiteral("SC-V2"));
        QCOMPARE(cal->partNumber, QStringLiteral("SC-370-1280"));
        QCOMPARE(cal->calDate, QStringLiteral("12/12/2026"));
        QCOMPARE(cal->forceUnits, QStringLiteral("N"));
        QCOMPARE(cal->torqueUnits, QStringLiteral("N-mm"));
        QCOMPARE(cal->matrixSource, QStringLiteral("UserAxis"));
        QCOMPARE(cal->matrix(0, 0), 27.26013);
        QCOMPARE(cal->matrix(3, 2), 3650.9936);
        QCOMPARE(cal->max[3], 21000.0);
        QVERIFY(cal->basicTransform.has_value());
        QCOMPARE((*cal->basicTransform)[2], 12.5);
        // SI: torque rows from N-mm to N·m.
        QVERIFY(std::abs(cal->siMatrix()(3, 2) - 3.6509936) < 1e-12);
        QVERIFY(std::abs(cal->siMax()[3] - 21.0) < 1e-12);
        const CalibrationDocument doc = AtiCalibrationFile::toDocument(*cal);
        QVERIFY(doc.canConvert());
        QCOMPARE(doc.sensorSerial, QStringLiteral("FT99001"));
        QCOMPARE(doc.date.date(), QDate(2026, 12, 12));
    }

    void axisOnlyFileGivesTheUserAxisMatrix()
    {
        auto user = AtiCalibrationFile::readFile(kFixtures + "ati_ft99001.cal");
        auto axis = AtiCalibrationFile::readFile(kFixtures + "ati_ft99001_axis_only.cal");
        QVERIFY2(axis.hasValue(), qPrintable(axis ? QString() : axis.error().toString()));
        QCOMPARE(axis->matrixSource, QStringLiteral("Axis/scale with BasicTransform"));
        // Same sensor: equal to the five printed decimals of the Axis rows.
        const double rel
            = (axis->matrix - user->matrix).cwiseAbs().maxCoeff() / user->matrix.cwiseAbs().maxCoeff();
        QVERIFY2(rel < 1e-5, qPrintable(QString::number(rel)));
    }

    void roundTrip()
    {
        auto cal = AtiCalibrationFile::readFile(kFixtures + "ati_ft99001.cal");
        QVERIFY(cal.hasValue());
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("out.cal"));
        QVERIFY(AtiCalibrationFile::writeFile(*cal, path).hasValue());
        auto again = AtiCalibrationFile::readFile(path);
        QVERIFY2(again.hasValue(), qPrintable(again ? QString() : again.error().toString()));
        QVERIFY((again->matrix - cal->matrix).cwiseAbs().maxCoeff() < 1e-9);
        QCOMPARE(again->max, cal->max);
        QCOMPARE(again->torqueUnits, cal->torqueUnits);
        QCOMPARE(*again->basicTransform, *cal->basicTransform);

        // A SplineCell calibration → ATI → back gives the same volts → wrench.
        auto doc = CalibrationDocument::loadFile(
            QStringLiteral(SPLINECELL_SOURCE_DIR "/calibration/data/sensor_v2_calibration.json"));
        QVERIFY(doc.hasValue());
        QString warning;
        auto exported = AtiCalibrationFile::fromDocument(*doc, &warning);
        QVERIFY(exported.hasValue());
        QVERIFY(warning.contains(QStringLiteral("offset")));
        const QString p2 = dir.filePath(QStringLiteral("v2.cal"));
        QVERIFY(AtiCalibrationFile::writeFile(*exported, p2).hasValue());
        auto imported = AtiCalibrationFile::readFile(p2);
        QVERIFY(imported.hasValue());
        const Matrix6 c = doc->effectiveVoltageMatrix()->first;
        QVERIFY((imported->siMatrix() - c).cwiseAbs().maxCoeff() / c.cwiseAbs().maxCoeff() < 1e-9);
        QVERIFY(std::abs(imported->siMax()[2] - 1283.07) < 0.1);
    }

    void refusesMalformed_data()
    {
        QTest::addColumn<QByteArray>("xml");
        QTest::addColumn<QString>("message");
        QTest::newRow("not xml") << QByteArray("Fx,Fy\n1,2\n") << "well-formed";
        QTest::newRow("truncated") << wrap(kUnits, userAxes()).left(200) << "well-formed";
        QTest::newRow("wrong root") << QByteArray("<?xml version=\"1.0\"?><Sensor/>")
                                    << "root element is <Sensor>";
        QTest::newRow("no calibration")
            << QByteArray("<FTSensor Serial=\"x\"></FTSensor>") << "no <Calibration>";
        QTest::newRow("no force units")
            << wrap("TorqueUnits=\"N-m\" DistUnits=\"m\"", userAxes()) << "no ForceUnits";
        QTest::newRow("unknown force unit")
            << wrap("ForceUnits=\"dyn\" TorqueUnits=\"N-m\" DistUnits=\"m\"", userAxes())
            << "ForceUnits=\"dyn\"";
        QTest::newRow("unknown torque unit")
            << wrap("ForceUnits=\"N\" TorqueUnits=\"N-furlong\" DistUnits=\"m\"", userAxes())
            << "TorqueUnits";
        QTest::newRow("five values") << wrap(kUnits, userAxes(-1, "1 0 0 0 0")) << "5 numbers";
        QTest::newRow("non-number") << wrap(kUnits, userAxes(-1, "1 0 zero 0 0 0"))
                                    << "'zero' is not a number";
        QTest::newRow("missing axis") << wrap(kUnits, userAxes(4)) << "Name=\"Ty\"> is missing";
        QTest::newRow("duplicate axis")
            << wrap(kUnits, userAxes() + "<UserAxis Name=\"Fz\" values=\"0 0 1 0 0 0\" max=\"1\"/>\n")
            << "appears twice";
        QTest::newRow("unknown axis")
            << wrap(kUnits, "<UserAxis Name=\"Fw\" values=\"0 0 1 0 0 0\" max=\"1\"/>\n") << "not one of";
        QTest::newRow("no matrix") << wrap(kUnits, "<BasicTransform Dx=\"0\"/>\n") << "neither";
        QTest::newRow("eight gauges") << wrap(kUnits, userAxes(), "NumGages=\"8\"") << "8 gauges";
        QTest::newRow("bad max") << wrap(kUnits,
                                         "<UserAxis Name=\"Fx\" values=\"1 0 0 0 0 0\" max=\"big\"/>\n")
                                 << "max=\"big\"";
        QTest::newRow("singular") << wrap(kUnits, userAxes(-1, "0 0 0 0 0 0")) << "singular";
        QTest::newRow("negative max")
            << wrap(kUnits, userAxes(0) + "<UserAxis Name=\"Fx\" values=\"2 0 0 0 0 0\" max=\"-5\"/>\n")
            << "max=\"-5\" must be greater than 0";
    }
    void refusesMalformed()
    {
        QFETCH(QByteArray, xml);
        QFETCH(QString, message);
        auto cal = AtiCalibrationFile::parse(xml, QStringLiteral("bad.cal"));
        QVERIFY(!cal.hasValue());
        QCOMPARE(cal.error().file, QStringLiteral("bad.cal"));
        QVERIFY2(cal.error().message.contains(message), qPrintable(cal.error().toString()));
    }

    void malformedFixtureOnDisk()
    {
        auto cal = AtiCalibrationFile::readFile(kFixtures + "bad_ati_values.cal");
        QVERIFY(!cal.hasValue());
        QVERIFY(cal.error().line > 1);
        QCOMPARE(cal.error().field, QStringLiteral("values"));
    }
};

QTEST_GUILESS_MAIN(TstAtiCalibrationFile)
#include "tst_aticalibrationfile.moc"
