// Sensor geometry documents: the fields that describe the same rods twice (L and rod_angle_deg
// beside R, H, d) must agree, and the format version must be one this build reads.
#include "calibration/SensorGeometry.h"
#include "calibration/Units.h"

#include <QJsonDocument>
#include <QTest>

using namespace sc::calibration;

namespace {

const QString kData = QStringLiteral(SPLINECELL_SOURCE_DIR "/calibration/data/");

/// A geometry document: @p version is inserted as JSON text (empty: no "version" field).
QByteArray document(const QByteArray &version, const QByteArray &parameters,
                    const QByteArray &unit = QByteArrayLiteral("mm"))
{
    QByteArray json = R"({"format":"splinecell-sensor-geometry",)";
    if (!version.isEmpty())
        json += R"("version":)" + version + ',';
    return json + R"("length_unit":")" + unit + R"(","parameters":{)" + parameters + "}}";
}

// Table IA (version 2): R, H, d place rods 39.96 mm long at 59.9°; printed 40 mm and 60°.
const QByteArray kV2 = R"("R":38,"H":34.6,"d":9,"L":40,"rod_angle_deg":60)";

} // namespace

class TstSensorGeometry : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void shippedFilesLoad_data()
    {
        QTest::addColumn<QString>("file");
        QTest::newRow("version 1 (printed L and angle rounded)") << "sensor_v1_geometry.json";
        QTest::newRow("version 2") << "sensor_v2_geometry.json";
    }
    void shippedFilesLoad()
    {
        QFETCH(QString, file);
        auto g = SensorGeometry::fromJsonFile(kData + file);
        QVERIFY2(g.hasValue(), qPrintable(g ? QString() : g.error().toString()));
        // What it writes it reads back.
        auto again = SensorGeometry::fromJson(g->toJson(), QStringLiteral("round trip"));
        QVERIFY2(again.hasValue(), qPrintable(again ? QString() : again.error().toString()));
    }

    void consistency_data()
    {
        QTest::addColumn<QByteArray>("json");
        QTest::addColumn<QString>("field"); // empty: accepted
        QTest::addColumn<QString>("message");
        QTest::newRow("consistent") << document("1", kV2) << ""
                                    << "";
        QTest::newRow("L within 2 %")
            << document("1", R"("R":38,"H":34.6,"d":9,"L":40.6,"rod_angle_deg":60)") << ""
            << "";
        QTest::newRow("angle within 1°")
            << document("1", R"("R":38,"H":34.6,"d":9,"L":40,"rod_angle_deg":60.8)") << ""
            << "";
        QTest::newRow("the same in metres")
            << document("1", R"("R":0.038,"H":0.0346,"d":0.009,"L":0.04,"rod_angle_deg":60)", "m") << ""
            << "";
        QTest::newRow("no version") << document("", kV2) << "version"
                                    << "missing";
        QTest::newRow("version 2") << document("2", kV2) << "version"
                                   << "2 is not a geometry format";
        QTest::newRow("version 0") << document("0", kV2) << "version"
                                   << "0 is not";
        QTest::newRow("version 1.5") << document("1.5", kV2) << "version"
                                     << "1.5 is not";
        QTest::newRow("version as text") << document(R"("1")", kV2) << "version"
                                         << "a non-number";
        QTest::newRow("L typed 400") << document("1", R"("R":38,"H":34.6,"d":9,"L":400,"rod_angle_deg":60)")
                                     << "parameters.L"
                                     << "rod 1 is 39.964 mm long";
        QTest::newRow("L 2.2 % short")
            << document("1", R"("R":38,"H":34.6,"d":9,"L":39.1,"rod_angle_deg":60)") << "parameters.L"
            << "L is 39.1 mm";
        QTest::newRow("L in the wrong unit")
            << document("1", R"("R":0.038,"H":0.0346,"d":0.009,"L":40,"rod_angle_deg":60)", "m")
            << "parameters.L"
            << "0.039964 m";
        QTest::newRow("angle 1.5° off")
            << document("1", R"("R":38,"H":34.6,"d":9,"L":40,"rod_angle_deg":61.5)")
            << "parameters.rod_angle_deg"
            << "rod 1 leans at 59.97°";
        QTest::newRow("angle from the vertical")
            << document("1", R"("R":38,"H":34.6,"d":9,"L":40,"rod_angle_deg":30)")
            << "parameters.rod_angle_deg"
            << "rod_angle_deg is 30°";
        // H and d swapped: the rods are 24.9 mm long at 21.3°, and L says 40.
        QTest::newRow("H typed for d")
            << document("1", R"("R":38,"H":9,"d":34.6,"L":40,"rod_angle_deg":60)") << "parameters.d"
            << "R - 2d";
        QTest::newRow("H too small") << document("1", R"("R":38,"H":20,"d":9,"L":40,"rod_angle_deg":60)")
                                     << "parameters.L"
                                     << "rod 1 is";
    }
    void consistency()
    {
        QFETCH(QByteArray, json);
        QFETCH(QString, field);
        QFETCH(QString, message);
        QJsonParseError pe;
        const QJsonDocument doc = QJsonDocument::fromJson(json, &pe);
        QVERIFY2(pe.error == QJsonParseError::NoError, json.constData());
        auto g = SensorGeometry::fromJson(doc.object(), QStringLiteral("geometry.json"));
        if (field.isEmpty()) {
            QVERIFY2(g.hasValue(), qPrintable(g ? QString() : g.error().toString()));
            return;
        }
        QVERIFY(!g.hasValue());
        QCOMPARE(g.error().file, QStringLiteral("geometry.json"));
        QCOMPARE(g.error().field, field);
        QVERIFY2(g.error().message.contains(message), qPrintable(g.error().toString()));
    }
};

QTEST_GUILESS_MAIN(TstSensorGeometry)
#include "tst_sensorgeometry.moc"
