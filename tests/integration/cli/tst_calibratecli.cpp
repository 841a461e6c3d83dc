// splinecell-cli calibrate …: the built program on the shipped files — exit codes and the JSON
// shapes of issue 3 — and clear refusals of bad input.
#include "tests/support/ProgramRun.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>

namespace {

struct Run : sc::tests::ProgramRun
{
    QJsonObject json() const { return QJsonDocument::fromJson(out).object(); }
};

Run cli(const QStringList &args, const QString &dataHome = {})
{
    sc::tests::ProgramOptions o;
    o.dataHome
        = dataHome.isEmpty() ? QDir::tempPath() + QStringLiteral("/splinecell-calibratecli-test") : dataHome;
    return {sc::tests::runCli(args, o)};
}

const QString kData = QStringLiteral(SPLINECELL_SOURCE_DIR "/calibration/data/");
const QString kFixtures = QStringLiteral(SPLINECELL_SOURCE_DIR "/tests/data/calibration/");

const QStringList kAxes {QStringLiteral("Fx"), QStringLiteral("Fy"), QStringLiteral("Fz"),
                         QStringLiteral("Mx"), QStringLiteral("My"), QStringLiteral("Mz")};

} // namespace

class TstCalibrateCli : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void elementsJson()
    {
        const Run r = cli({QStringLiteral("calibrate"), QStringLiteral("elements"),
                           kData + "table_VI_v1_elements_1_2.csv", kData + "table_VIII_v1_elements_3_4.csv",
                           kData + "table_X_v1_elements_5_6.csv", QStringLiteral("--json")});
        QVERIFY2(r.exitCode == 0, r.err.constData());
        const QJsonArray elements = r.json().value(QStringLiteral("elements")).toArray();
        QCOMPARE(elements.size(), 6);
        for (int i = 0; i < 6; ++i) {
            const QJsonObject e = elements.at(i).toObject();
            QCOMPARE(e.value(QStringLiteral("element")).toInt(), i + 1);
            for (const char *key : {"slope_V_per_N", "intercept_V", "r2", "max_deviation_pct_fs"})
                QVERIFY2(e.value(QLatin1String(key)).isDouble(), key);
            QVERIFY(e.value(QStringLiteral("outliers")).isArray());
            QVERIFY(e.value(QStringLiteral("within_tolerance")).isBool());
        }
        const QJsonObject six = elements.at(5).toObject();
        QCOMPARE(six.value(QStringLiteral("outliers")).toArray(), QJsonArray {11});
        QCOMPARE(six.value(QStringLiteral("within_tolerance")).toBool(), false);
        QCOMPARE(elements.at(0).toObject().value(QStringLiteral("within_tolerance")).toBool(), true);
        QCOMPARE(r.json().value(QStringLiteral("failing_elements")).toArray(), QJsonArray {6});
    }

    void elementsToleranceAndStrict()
    {
        const QStringList base {QStringLiteral("calibrate"), QStringLiteral("elements"),
                                kData + "table_X_v1_elements_5_6.csv"};
        Run r = cli(
            base
            + QStringList {QStringLiteral("--tolerance"), QStringLiteral("6"), QStringLiteral("--json")});
        QCOMPARE(r.exitCode, 0);
        QCOMPARE(r.json().value(QStringLiteral("failing_elements")).toArray().size(), 0);
        r = cli(base + QStringList {QStringLiteral("--strict")});
        QCOMPARE(r.exitCode, 1);
        QVERIFY(r.out.contains("FAILS"));
        r = cli(base + QStringList {QStringLiteral("--tolerance"), QStringLiteral("-1")});
        QCOMPARE(r.exitCode, 2);
        r = cli(base + QStringList {QStringLiteral("--exclude-outliers"), QStringLiteral("--json")});
        QCOMPARE(r.exitCode, 0);
        const QJsonObject six = r.json().value(QStringLiteral("elements")).toArray().at(1).toObject();
        QCOMPARE(six.value(QStringLiteral("excluded")).toArray(), QJsonArray {11});
        QVERIFY(six.value(QStringLiteral("max_deviation_pct_fs")).toDouble() < 1.0);
    }

    void elementsRefusesBadCsv_data()
    {
        QTest::addColumn<QString>("file");
        QTest::addColumn<QByteArray>("message");
        QTest::newRow("ocr") << "bad_ocr_letter.csv"
                             << QByteArray(
                                    "bad_ocr_letter.csv:4: field 'element_5_V': 'O.6304' is not a number");
        QTest::newRow("unit") << "bad_unit.csv" << QByteArray("unknown load unit 'g'");
        QTest::newRow("duplicate") << "bad_duplicate.csv"
                                   << QByteArray(":4: field 'load_kgf': duplicate row");
    }
    void elementsRefusesBadCsv()
    {
        QFETCH(QString, file);
        QFETCH(QByteArray, message);
        const Run r = cli({QStringLiteral("calibrate"), QStringLiteral("elements"), kFixtures + file,
                           QStringLiteral("--json")});
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.err.contains(message), r.err.constData());
        // --json: the one document on stdout is the error, with the file it names.
        const QJsonObject error = r.json().value(QStringLiteral("error")).toObject();
        QVERIFY2(error.value(QStringLiteral("file")).toString().endsWith(file), r.out.constData());
        QVERIFY(!error.value(QStringLiteral("message")).toString().isEmpty());
        QCOMPARE(r.json().value(QStringLiteral("exit_code")).toInt(), 1);
    }

    void couplingJson()
    {
        const Run r = cli({QStringLiteral("calibrate"), QStringLiteral("coupling"),
                           kData + "sensor_v2_geometry.json", QStringLiteral("--json")});
        QVERIFY2(r.exitCode == 0, r.err.constData());
        const QJsonObject o = r.json();
        const QJsonArray m = o.value(QStringLiteral("matrix")).toArray();
        QCOMPARE(m.size(), 6);
        for (const QJsonValue &row : m)
            QCOMPARE(row.toArray().size(), 6);
        QVERIFY(std::abs(m.at(2).toArray().at(0).toDouble() - 0.8658) < 1e-3); // b = H/L
        QVERIFY(o.value(QStringLiteral("condition_number")).toDouble() > 1.0);
        for (const QString &key : {QStringLiteral("axis_range"), QStringLiteral("axis_resolution")}) {
            const QJsonObject axes = o.value(key).toObject();
            for (const QString &a : kAxes)
                QVERIFY2(axes.value(a).toDouble() > 0.0, qPrintable(key + a));
        }
        QVERIFY(
            std::abs(o.value(QStringLiteral("axis_range")).toObject().value(QStringLiteral("Fz")).toDouble()
                     - 1283.07)
            < 0.1);
        QVERIFY(o.value(QStringLiteral("closed_form_a50"))
                    .toObject()
                    .value(QStringLiteral("max_abs_difference"))
                    .toDouble()
                < 1e-12);
        // Human output too.
        const Run h = cli(
            {QStringLiteral("calibrate"), QStringLiteral("coupling"), kData + "sensor_v1_geometry.json"});
        QCOMPARE(h.exitCode, 0);
        QVERIFY(h.out.contains("condition number"));
        const Run bad
            = cli({QStringLiteral("calibrate"), QStringLiteral("coupling"), kFixtures + "bad_geometry.json"});
        QCOMPARE(bad.exitCode, 1);
        QVERIFY(bad.err.contains("not valid JSON"));
    }

    void couplingErrorNamesTheLine_data()
    {
        QTest::addColumn<QByteArray>("text");
        QTest::addColumn<int>("line");
        QTest::addColumn<QString>("field"); // empty: none (a parse error)
        const QByteArray head = "{\n  \"format\": \"splinecell-sensor-geometry\",\n";
        QTest::newRow("L disagrees with R, H, d") << head
                + "  \"version\": 1,\n  \"length_unit\": \"mm\",\n  \"parameters\": {\n"
                  "    \"R\": 38, \"H\": 34.6, \"d\": 9,\n    \"L\": 400,\n    \"rod_angle_deg\": 60\n  "
                  "}\n}\n" << 7 << "parameters.L";
        QTest::newRow("unknown version")
            << head + "  \"length_unit\": \"mm\",\n  \"version\": 3,\n  \"parameters\": {}\n}\n"
            << 4 << "version";
        QTest::newRow("not valid JSON") << head + "  \"version\": 1\n  \"length_unit\": \"mm\"\n}\n"
                                        << 4 << "";
    }
    void couplingErrorNamesTheLine()
    {
        QFETCH(QByteArray, text);
        QFETCH(int, line);
        QFETCH(QString, field);
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("geometry.json"));
        QFile f(path);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(text);
        f.close();
        const Run r
            = cli({QStringLiteral("calibrate"), QStringLiteral("coupling"), path, QStringLiteral("--json")});
        QCOMPARE(r.exitCode, 1);
        const QByteArray where
            = (path + QLatin1Char(':') + QString::number(line) + QLatin1Char(':')).toUtf8();
        QVERIFY2(r.err.contains(where), r.err.constData());
        const QJsonObject error = r.json().value(QStringLiteral("error")).toObject();
        QCOMPARE(error.value(QStringLiteral("file")).toString(), path);
        QCOMPARE(error.value(QStringLiteral("line")).toInt(), line);
        QCOMPARE(error.value(QStringLiteral("field")).toString(), field);
    }

    void checkJson()
    {
        const Run r = cli({QStringLiteral("calibrate"), QStringLiteral("check"),
                           kData + "sensor_v2_loading_set.csv", QStringLiteral("--calibration"),
                           kData + "sensor_v2_calibration.json", QStringLiteral("--json")});
        QVERIFY2(r.exitCode == 0, r.err.constData());
        const QJsonObject o = r.json();
        QCOMPARE(o.value(QStringLiteral("cases")).toInt(), 60);
        const QJsonObject err = o.value(QStringLiteral("axis_error_pct_fs")).toObject();
        const QJsonObject cross = o.value(QStringLiteral("cross_talk_pct_fs")).toObject();
        for (const QString &a : kAxes) {
            QVERIFY(err.value(a).toObject().value(QStringLiteral("max")).toDouble() < 0.1);
            QCOMPARE(cross.value(a).toObject().size(), 6);
        }
        const QJsonObject fitted = o.value(QStringLiteral("fitted_matrix")).toObject();
        QVERIFY(fitted.value(QStringLiteral("possible")).toBool());
        QCOMPARE(fitted.value(QStringLiteral("matrix")).toArray().size(), 6);
        QVERIFY(fitted.value(QStringLiteral("relative_difference")).toDouble() < 0.01);

        const Run missing = cli(
            {QStringLiteral("calibrate"), QStringLiteral("check"), kData + "sensor_v2_loading_set.csv"});
        QCOMPARE(missing.exitCode, 2);
    }

    void binaryInputIsNotEchoedRaw()
    {
        // The error quotes the bad cell; a binary file's NULs and escapes must not reach stderr.
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("bin.csv"));
        QFile f(path);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(QByteArray("load_kgf,element_1_V\n1.0,\x1b[31m\x00\x07x\n", 34));
        f.close();
        const Run r = cli({QStringLiteral("calibrate"), QStringLiteral("elements"), path});
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.err.contains("bin.csv"), r.err.constData());
        for (const char c : r.err)
            QVERIFY2(c == '\n' || static_cast<unsigned char>(c) >= 0x20, r.err.toHex().constData());
    }

    void checkGatesOnATolerance_data()
    {
        // The shipped set's largest errors are 0.02-0.04 % FS per axis (checkJson).
        QTest::addColumn<QString>("tolerance");
        QTest::addColumn<int>("exitCode");
        QTest::addColumn<bool>("within");
        QTest::newRow("1 % FS: every axis within") << "1" << 0 << true;
        QTest::newRow("0.01 % FS: every axis beyond") << "0.01" << 1 << false;
        QTest::newRow("zero is no tolerance") << "0" << 2 << false;
        QTest::newRow("not a number") << "tight" << 2 << false;
    }
    void checkGatesOnATolerance()
    {
        QFETCH(QString, tolerance);
        QFETCH(int, exitCode);
        QFETCH(bool, within);
        const Run r
            = cli({QStringLiteral("calibrate"), QStringLiteral("check"), kData + "sensor_v2_loading_set.csv",
                   QStringLiteral("--calibration"), kData + "sensor_v2_calibration.json",
                   QStringLiteral("--tolerance"), tolerance, QStringLiteral("--json")});
        QCOMPARE(r.exitCode, exitCode);
        if (exitCode == 2)
            return;
        QCOMPARE(r.json().value(QStringLiteral("within_tolerance")).toBool(), within);
        QCOMPARE(r.json().value(QStringLiteral("axes_beyond_tolerance")).toArray().size(), within ? 0 : 6);
        if (!within)
            QVERIFY2(r.err.contains("exceeds 0.01 % FS on Fx"), r.err.constData());
    }

    void atiImportExport()
    {
        Run r = cli({QStringLiteral("calibrate"), QStringLiteral("import-ati"), kFixtures + "ati_ft99001.cal",
                     QStringLiteral("--json")});
        QVERIFY2(r.exitCode == 0, r.err.constData());
        QCOMPARE(r.json().value(QStringLiteral("serial")).toString(), QStringLiteral("FT99001"));
        QCOMPARE(r.json().value(QStringLiteral("torque_units")).toString(), QStringLiteral("N-mm"));
        QCOMPARE(r.json().value(QStringLiteral("matrix")).toArray().size(), 6);

        QTemporaryDir dir;
        const QString out = dir.filePath(QStringLiteral("v2.cal"));
        r = cli({QStringLiteral("calibrate"), QStringLiteral("export-ati"),
                 kData + "sensor_v2_calibration.json", out});
        QVERIFY2(r.exitCode == 0, r.err.constData());
        QVERIFY(QFile::exists(out));
        QVERIFY(r.err.contains("offset")); // the note about the dropped offset
        const QString saved = dir.filePath(QStringLiteral("imported.json"));
        r = cli({QStringLiteral("calibrate"), QStringLiteral("import-ati"), out, QStringLiteral("--save"),
                 saved, QStringLiteral("--json")});
        QVERIFY2(r.exitCode == 0, r.err.constData());
        QVERIFY(std::abs(
                    r.json().value(QStringLiteral("max_si")).toObject().value(QStringLiteral("Fz")).toDouble()
                    - 1283.07)
                < 0.1);
        QVERIFY(QFile::exists(saved));

        r = cli(
            {QStringLiteral("calibrate"), QStringLiteral("import-ati"), kFixtures + "bad_ati_values.cal"});
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.err.contains("bad_ati_values.cal:18: field 'values'"), r.err.constData());
    }

    void acceptAndList()
    {
        QTemporaryDir dir;
        const QString db = dir.filePath(QStringLiteral("cell.db"));
        QVERIFY(cli({QStringLiteral("db"), QStringLiteral("check"), QStringLiteral("--db"), db}).exitCode
                == 0); // a fresh file: the reading commands below do not create one
        Run r = cli({QStringLiteral("calibrate"), QStringLiteral("list"), QStringLiteral("--db"), db,
                     QStringLiteral("--json")});
        QVERIFY2(r.exitCode == 0, r.err.constData());
        QCOMPARE(r.json().value(QStringLiteral("calibrations")).toArray().size(), 0);
        for (int i = 1; i <= 2; ++i) {
            r = cli({QStringLiteral("calibrate"), QStringLiteral("accept"),
                     kData + "sensor_v2_calibration.json", QStringLiteral("--db"), db,
                     QStringLiteral("--json")});
            QVERIFY2(r.exitCode == 0, r.err.constData());
            QCOMPARE(r.json().value(QStringLiteral("version")).toInt(), i);
            QVERIFY(r.json().value(QStringLiteral("active")).toBool());
        }
        r = cli({QStringLiteral("calibrate"), QStringLiteral("list"), QStringLiteral("--db"), db,
                 QStringLiteral("--json")});
        const QJsonArray list = r.json().value(QStringLiteral("calibrations")).toArray();
        QCOMPARE(list.size(), 2);
        QVERIFY(list.at(0).toObject().value(QStringLiteral("active")).toBool());
        QVERIFY(!list.at(1).toObject().value(QStringLiteral("active")).toBool());
        r = cli({QStringLiteral("calibrate"), QStringLiteral("list"), QStringLiteral("--db"), db});
        QVERIFY(r.out.contains("thesis-v2 v2"));

        r = cli({QStringLiteral("calibrate"), QStringLiteral("accept"), kFixtures + "bad_geometry.json",
                 QStringLiteral("--db"), db});
        QCOMPARE(r.exitCode, 1);
    }

    void generateLoadingRefusesOptionsOutOfRange_data()
    {
        QTest::addColumn<QString>("option");
        QTest::addColumn<QString>("value");
        QTest::newRow("a million levels (929 MB and counting)") << "--levels"
                                                                << "1000000";
        QTest::newRow("zero levels") << "--levels"
                                     << "0";
        QTest::newRow("noise of 1e308 V (inf in the file)") << "--noise"
                                                            << "1e308";
        QTest::newRow("negative noise") << "--noise"
                                        << "-0.1";
        QTest::newRow("negative lever") << "--lever-mm"
                                        << "-5";
        QTest::newRow("lever of a kilometre") << "--lever-mm"
                                              << "1e6";
    }
    void generateLoadingRefusesOptionsOutOfRange()
    {
        QFETCH(QString, option);
        QFETCH(QString, value);
        QTemporaryDir dir;
        const QString csv = dir.filePath(QStringLiteral("set.csv"));
        const Run r
            = cli({QStringLiteral("calibrate"), QStringLiteral("generate-loading"), csv,
                   QStringLiteral("--calibration"), kData + "sensor_v2_calibration.json", option, value});
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.contains(option.mid(2).toUtf8()), r.err.constData());
        QVERIFY(!QFile::exists(csv));
        // In range, the same command writes the set.
        const Run ok = cli({QStringLiteral("calibrate"), QStringLiteral("generate-loading"), csv,
                            QStringLiteral("--calibration"), kData + "sensor_v2_calibration.json"});
        QVERIFY2(ok.exitCode == 0, ok.err.constData());
        QVERIFY(QFile::exists(csv));
    }

    void acceptRefusesACalibrationThatCannotSeeEveryLoad()
    {
        // A zero coupling matrix reads every wrench as zero: the cell's force limits would never
        // trip. The error names the calibration file and its field; nothing is stored.
        QTemporaryDir dir;
        QFile in(kData + "sensor_v2_calibration.json");
        QVERIFY(in.open(QIODevice::ReadOnly));
        QJsonObject doc = QJsonDocument::fromJson(in.readAll()).object();
        QJsonArray zero;
        for (int i = 0; i < 6; ++i)
            zero.append(QJsonArray {0, 0, 0, 0, 0, 0});
        doc.insert(QStringLiteral("coupling_matrix"), zero);
        const QString path = dir.filePath(QStringLiteral("zero.json"));
        QFile out(path);
        QVERIFY(out.open(QIODevice::WriteOnly));
        out.write(QJsonDocument(doc).toJson());
        out.close();
        const QString db = dir.filePath(QStringLiteral("cell.db"));
        Run r
            = cli({QStringLiteral("calibrate"), QStringLiteral("accept"), path, QStringLiteral("--db"), db});
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.err.contains(QFileInfo(path).fileName().toUtf8() + ": field 'coupling_matrix'"),
                 r.err.constData());
        QVERIFY2(r.err.contains("singular"), r.err.constData());
        QVERIFY(!QFile::exists(db)); // refused before the database was even opened
    }
};

QTEST_GUILESS_MAIN(TstCalibrateCli)
#include "tst_calibratecli.moc"
