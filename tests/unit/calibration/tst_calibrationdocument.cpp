// Calibration document JSON: save/load round trip, volts → wrench, and refusals.
#include "calibration/CalibrationDocument.h"

#include <QFile>
#include <QJsonDocument>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>

using namespace sc::calibration;

namespace {
const QString kData = QStringLiteral(SPLINECELL_SOURCE_DIR "/calibration/data/");
}

class TstCalibrationDocument : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void shippedDocumentsLoad_data()
    {
        QTest::addColumn<QString>("file");
        QTest::addColumn<QString>("serial");
        QTest::newRow("v1") << "sensor_v1_calibration.json"
                            << "thesis-v1";
        QTest::newRow("v2") << "sensor_v2_calibration.json"
                            << "thesis-v2";
    }
    void shippedDocumentsLoad()
    {
        QFETCH(QString, file);
        QFETCH(QString, serial);
        auto doc = CalibrationDocument::loadFile(kData + file);
        QVERIFY2(doc.hasValue(), qPrintable(doc ? QString() : doc.error().toString()));
        QCOMPARE(doc->sensorSerial, serial);
        QCOMPARE(doc->elements.size(), std::size_t(6));
        QVERIFY(doc->geometry.has_value());
        QVERIFY(doc->couplingMatrix.has_value());
        QVERIFY(doc->canConvert());
        QCOMPARE(doc->fit(3)->loadsN.size(), doc->fit(3)->volts.size());
    }

    void roundTripAndConversion()
    {
        auto doc = CalibrationDocument::loadFile(kData + "sensor_v2_calibration.json");
        QVERIFY(doc.hasValue());
        doc->technician = QStringLiteral("Ada");
        doc->notes = QStringLiteral("line 1\nline 2");
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("cal.json"));
        QVERIFY(doc->saveFile(path).hasValue());
        auto back = CalibrationDocument::loadFile(path);
        QVERIFY(back.hasValue());
        QCOMPARE(back->technician, QStringLiteral("Ada"));
        QCOMPARE(back->notes, doc->notes);
        QCOMPARE(back->date, doc->date);
        QCOMPARE(back->fit(5)->slopeVPerN, doc->fit(5)->slopeVPerN);
        QCOMPARE(back->fit(5)->outliers, doc->fit(5)->outliers);
        QVERIFY((*back->couplingMatrix - *doc->couplingMatrix).norm() == 0.0);

        // Volts from a known wrench through the fits and M⁻¹ come back as that wrench.
        Wrench w;
        w.v = {10, -20, 300, 1.5, -2, 0.5};
        const Vector6 f = *CouplingMatrix(*doc->couplingMatrix).elementForcesFromWrench(w);
        std::array<double, 6> volts {};
        for (int e = 0; e < 6; ++e)
            volts[static_cast<std::size_t>(e)] = doc->fit(e + 1)->voltsFromForce(f(e));
        auto measured = back->wrenchFromVolts(volts);
        QVERIFY(measured.hasValue());
        QVERIFY((measured->toEigen() - w.toEigen()).norm() < 1e-9);
    }

    void refuses_data()
    {
        QTest::addColumn<QByteArray>("json");
        QTest::addColumn<QString>("field");
        QTest::newRow("format") << QByteArray(R"({"format":"other"})") << "format";
        QTest::newRow("version") << QByteArray(R"({"format":"splinecell-calibration","version":7})")
                                 << "version";
        QTest::newRow("date") << QByteArray(
            R"({"format":"splinecell-calibration","version":1,"date":"yesterday"})")
                              << "date";
        QTest::newRow("element 9") << QByteArray(
            R"({"format":"splinecell-calibration","version":1,"elements":[{"element":9}]})")
                                   << "elements[0].element";
        QTest::newRow("no slope") << QByteArray(
            R"({"format":"splinecell-calibration","version":1,"elements":[{"element":1,"slope_V_per_N":1,"intercept_V":0},{"element":2,"intercept_V":0}]})")
                                  << "elements[1].slope_V_per_N"; // the JSON path: index 1, not element 1
        QTest::newRow("zero slope") << QByteArray(
            R"({"format":"splinecell-calibration","version":1,"elements":[{"element":2,"slope_V_per_N":0,"intercept_V":0}]})")
                                    << "elements[0].slope_V_per_N";
        QTest::newRow("twice") << QByteArray(R"({"format":"splinecell-calibration","version":1,"elements":[)"
                                             R"({"element":1,"slope_V_per_N":1,"intercept_V":0},)"
                                             R"({"element":1,"slope_V_per_N":1,"intercept_V":0}]})")
                               << "elements[1].element";
        QTest::newRow("matrix") << QByteArray(
            R"({"format":"splinecell-calibration","version":1,"coupling_matrix":[[1,2]]})")
                                << "coupling_matrix";
        QTest::newRow("geometry") << QByteArray(
            R"({"format":"splinecell-calibration","version":1,"geometry":{"format":"x"}})")
                                  << "geometry.format";
    }
    /// From a file, the error also names the line of the field (the key, or the array element).
    void refusesNamingTheLine_data()
    {
        QTest::addColumn<QByteArray>("json");
        QTest::addColumn<int>("line");
        QTest::addColumn<QString>("field");
        const QByteArray head = "{\n  \"format\": \"splinecell-calibration\",\n  \"version\": 1,\n";
        QTest::newRow("second element's slope") << head
                + "  \"elements\": [\n    {\"element\": 1, \"slope_V_per_N\": 1, \"intercept_V\": 0},\n"
                  "    {\"element\": 2,\n     \"slope_V_per_N\": 0,\n     \"intercept_V\": 0}\n  ]\n}\n"
                                                << 7 << "elements[1].slope_V_per_N";
        QTest::newRow("geometry's L") << head
                + "  \"geometry\": {\"format\": \"splinecell-sensor-geometry\", \"version\": 1,\n"
                  "    \"length_unit\": \"mm\", \"parameters\": {\"R\": 38, \"H\": 34.6, \"d\": 9,\n"
                  "      \"L\": 400, \"rod_angle_deg\": 60}}\n}\n"
                                      << 6 << "geometry.parameters.L";
        QTest::newRow("date") << head + "\n  \"date\": \"yesterday\"\n}\n" << 5 << "date";
    }
    void refusesNamingTheLine()
    {
        QFETCH(QByteArray, json);
        QFETCH(int, line);
        QFETCH(QString, field);
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("c.json"));
        {
            QFile f(path);
            QVERIFY(f.open(QIODevice::WriteOnly));
            f.write(json);
        }
        auto doc = CalibrationDocument::loadFile(path);
        QVERIFY(!doc.hasValue());
        QCOMPARE(doc.error().field, field);
        QCOMPARE(doc.error().line, line);
        QVERIFY2(doc.error().toString().startsWith(path + QLatin1Char(':') + QString::number(line) + ": "),
                 qPrintable(doc.error().toString()));
    }

    void refuses()
    {
        QFETCH(QByteArray, json);
        QFETCH(QString, field);
        auto doc
            = CalibrationDocument::fromJson(QJsonDocument::fromJson(json).object(), QStringLiteral("c.json"));
        QVERIFY(!doc.hasValue());
        QCOMPARE(doc.error().field, field);
        QCOMPARE(doc.error().file, QStringLiteral("c.json"));
    }

    void incompleteDocumentCannotConvert()
    {
        CalibrationDocument doc;
        ElementFit f;
        f.element = 1;
        f.slopeVPerN = 0.01;
        doc.elements.push_back(f);
        QVERIFY(!doc.canConvert());
        auto g = SensorGeometry::fromJsonFile(kData + "sensor_v2_geometry.json");
        doc.couplingMatrix = CouplingMatrix::fromGeometry(*g).matrix();
        auto e = doc.effectiveVoltageMatrix();
        QVERIFY(!e.hasValue());
        QVERIFY(e.error().message.contains(QStringLiteral("element 2")));
    }

    void notJson()
    {
        QTemporaryDir dir;
        QFile f(dir.filePath(QStringLiteral("x.json")));
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("{ not json");
        f.close();
        auto doc = CalibrationDocument::loadFile(f.fileName());
        QVERIFY(!doc.hasValue());
        QVERIFY(doc.error().message.contains(QStringLiteral("not valid JSON")));
        QCOMPARE(doc.error().file, f.fileName());
    }
};

QTEST_GUILESS_MAIN(TstCalibrationDocument)
#include "tst_calibrationdocument.moc"
