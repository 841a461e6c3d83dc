#include "core/learning/Discretiser.h"
#include "core/learning/TuningProfile.h"
#include "core/learning/TuningProfileJson.h"
#include "core/learning/TuningProfileValidator.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QRegularExpression>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>

using namespace sc::core::learning;

namespace {

/// Sets (or with an undefined value removes) the value at a path like "edges.Fz.negative[2]".
void setIn(QJsonObject &obj, QStringList parts, const QJsonValue &value)
{
    static const QRegularExpression indexed(QStringLiteral("^(\\w+)\\[(\\d+)\\]$"));
    const QString head = parts.takeFirst();
    const auto m = indexed.match(head);
    if (m.hasMatch()) {
        QJsonArray a = obj.value(m.captured(1)).toArray();
        const int i = m.captured(2).toInt();
        if (parts.isEmpty()) {
            a[i] = value;
        } else {
            QJsonObject inner = a[i].toObject();
            setIn(inner, parts, value);
            a[i] = inner;
        }
        obj.insert(m.captured(1), a);
        return;
    }
    if (parts.isEmpty()) {
        if (value.isUndefined())
            obj.remove(head);
        else
            obj.insert(head, value);
        return;
    }
    QJsonObject inner = obj.value(head).toObject();
    setIn(inner, parts, value);
    obj.insert(head, inner);
}

QJsonObject with(const QString &path, const QJsonValue &value)
{
    QJsonObject o = TuningProfileJson::toJson(TuningProfile {});
    setIn(o, path.split(QLatin1Char('.')), value);
    return o;
}

QJsonArray numbers(std::initializer_list<double> v)
{
    QJsonArray a;
    for (double d : v)
        a.append(d);
    return a;
}

} // namespace

/// The thesis' default profile, its JSON form, and a message naming the field for each bad value.
class TestTuningProfile : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void defaultsAreTheThesis()
    {
        const TuningProfile p;
        QVERIFY(TuningProfileValidator::validate(p).empty());
        QCOMPARE(p.fz.lower, -30.0); // §7.3.1
        QCOMPARE(p.fz.upper, 10.0);
        QCOMPARE(p.fx.lower, -10.0);
        QCOMPARE(p.fy.upper, 10.0);
        QCOMPARE(p.increments.z, 0.4e-3);
        QCOMPARE(p.increments.xy, 0.5e-3);
        QVERIFY(std::fabs(p.increments.theta - 3.14159265358979323846 / 180.0) < 1e-15);
        QVERIFY(std::fabs(p.rotation.limit - 10.0 * 3.14159265358979323846 / 180.0) < 1e-15);
        QCOMPARE(p.weights.front(), 1.0); // §6.7: highest for level 0
        QCOMPARE(p.weights.back(), 0.5);
        QCOMPARE(p.gradingExcludeFirst, 15); // §7.3.2
        QCOMPARE(p.termination.contactForceFactor, 3.0); // §6.5
        QCOMPARE(p.startMoves.kind, StartMoveDistribution::Kind::Gaussian); // §6.5
        QVERIFY(p.increments.xy >= kRobotResolution && p.increments.z >= kRobotResolution);
        QCOMPARE(kRobotResolution, 0.00036 * 0.0254);
    }

    void jsonRoundTrip()
    {
        TuningProfile p;
        p.name = QStringLiteral("trial-7");
        p.version = 3;
        p.edges[2].negative = {4, 8, 12, 16, 20};
        p.weights = {1.0, 0.95, 0.9, 0.8, 0.7, 0.6};
        p.startMoves.kind = StartMoveDistribution::Kind::Uniform;
        p.startMoves.seed = 18446744073709551615ull;
        p.corrective.forPositive[0] = Move(MoveKind::PlusX);
        p.searchSizes = {1, 3};
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("p.json"));
        QVERIFY(TuningProfileJson::write(path, p));
        const auto back = TuningProfileJson::read(path);
        QVERIFY2(back, qPrintable(back ? QString() : back.error().toString()));
        QCOMPARE(back->name, p.name);
        QCOMPARE(back->version, 3);
        QCOMPARE(back->edges[2].negative, p.edges[2].negative);
        QCOMPARE(back->weights, p.weights);
        QCOMPARE(back->startMoves.kind, StartMoveDistribution::Kind::Uniform);
        QCOMPARE(back->startMoves.seed, p.startMoves.seed);
        QCOMPARE(back->corrective.forPositive[0], Move(MoveKind::PlusX));
        QCOMPARE(back->searchSizes, p.searchSizes);
        QVERIFY(std::fabs(back->increments.z - p.increments.z) < 1e-15);
        QVERIFY(std::fabs(back->increments.theta - p.increments.theta) < 1e-15);
        QVERIFY(std::fabs(back->termination.bottomSlope - p.termination.bottomSlope) < 1e-9);
        // Writing it again gives the same file.
        QCOMPARE(TuningProfileJson::toJson(*back), TuningProfileJson::toJson(p));
    }

    void fileUsesEngineeringUnits()
    {
        const QJsonObject o = TuningProfileJson::toJson(TuningProfile {});
        QCOMPARE(o.value(QStringLiteral("increments")).toObject().value(QStringLiteral("z_mm")).toDouble(),
                 0.4);
        QCOMPARE(
            o.value(QStringLiteral("increments")).toObject().value(QStringLiteral("theta_deg")).toDouble(),
            1.0);
        QCOMPARE(o.value(QStringLiteral("rotation_search"))
                     .toObject()
                     .value(QStringLiteral("limit_deg"))
                     .toDouble(),
                 10.0);
        QCOMPARE(o.value(QStringLiteral("termination"))
                     .toObject()
                     .value(QStringLiteral("bottom_slope_N_per_mm"))
                     .toDouble(),
                 10.0);
    }

    void badField_data()
    {
        QTest::addColumn<QString>("path");
        QTest::addColumn<QJsonValue>("value");
        QTest::addColumn<QString>("field");
        QTest::addColumn<QString>("message");
        const QJsonValue none = QJsonValue(QJsonValue::Undefined);
        QTest::newRow("edges not increasing")
            << "edges.Fx.positive" << QJsonValue(numbers({2, 4, 4, 8, 10})) << "edges.Fx.positive[2]"
            << "strictly increasing";
        QTest::newRow("edges decreasing")
            << "edges.Mz.negative" << QJsonValue(numbers({0.1, 0.05, 0.2, 0.3, 0.4}))
            << "edges.Mz.negative[1]"
            << "strictly increasing";
        QTest::newRow("first edge zero")
            << "edges.Fz.negative[0]" << QJsonValue(0.0) << "edges.Fz.negative[0]"
            << "greater than 0";
        QTest::newRow("five edges needed")
            << "edges.Fy.negative" << QJsonValue(numbers({1, 2, 3})) << "edges.Fy.negative"
            << "array of 5 numbers";
        QTest::newRow("edge not a number")
            << "edges.My.positive[3]" << QJsonValue(QStringLiteral("x")) << "edges.My.positive[3]"
            << "must be a number";
        QTest::newRow("weight above 1") << "weights[0]" << QJsonValue(1.2) << "weights[0]"
                                        << "outside 0.5…1.0";
        QTest::newRow("weight below 0.5") << "weights[5]" << QJsonValue(0.4) << "weights[5]"
                                          << "outside 0.5…1.0";
        QTest::newRow("weight rising")
            << "weights" << QJsonValue(numbers({0.9, 1.0, 0.8, 0.7, 0.6, 0.5})) << "weights[1]"
            << "lowest level";
        QTest::newRow("weights that make E fall")
            << "weights" << QJsonValue(numbers({1, 1, 1, 1, 1, 0.5})) << "weights[5]"
            << "reward a higher force";
        QTest::newRow("lower above upper")
            << "thresholds_N.Fz.lower" << QJsonValue(20.0) << "thresholds_N.Fz.lower"
            << "below the upper";
        QTest::newRow("lower not negative")
            << "thresholds_N.Fx.lower" << QJsonValue(5.0) << "thresholds_N.Fx.lower"
            << "below 0";
        QTest::newRow("upper not positive")
            << "thresholds_N.Fy.upper" << QJsonValue(0.0) << "thresholds_N.Fy.upper"
            << "above 0";
        QTest::newRow("Fz upper beyond the PCD's tension capacity")
            << "thresholds_N.Fz.upper" << QJsonValue(1e308) << "thresholds_N.Fz.upper"
            << "tension capacity";
        QTest::newRow("Fz lower beyond the PCD's compression capacity")
            << "thresholds_N.Fz.lower" << QJsonValue(-1e9) << "thresholds_N.Fz.lower"
            << "compression capacity";
        QTest::newRow("Fx beyond the PCD's lateral capacity")
            << "thresholds_N.Fx.upper" << QJsonValue(18.0) << "thresholds_N.Fx.upper"
            << "lateral capacity";
        QTest::newRow("edge beyond any reading")
            << "edges.Fz.negative" << QJsonValue(numbers({5, 10, 20, 40, 1e9})) << "edges.Fz.negative[4]"
            << "beyond any reading";
        QTest::newRow("moment edge beyond any reading")
            << "edges.Mz.positive" << QJsonValue(numbers({0.1, 0.2, 0.3, 0.4, 1e6})) << "edges.Mz.positive[4]"
            << "beyond any reading";
        QTest::newRow("xy beyond the PCD's lateral range")
            << "increments.xy_mm" << QJsonValue(1000.0) << "increments.xy_mm"
            << "lateral range";
        QTest::newRow("z beyond the approach height")
            << "increments.z_mm" << QJsonValue(6.0) << "increments.z_mm"
            << "approach height";
        QTest::newRow("theta beyond the phase search")
            << "increments.theta_deg" << QJsonValue(11.0) << "increments.theta_deg"
            << "phase search";
        QTest::newRow("retract of a kilometre")
            << "termination.retract_mm" << QJsonValue(1e6) << "termination.retract_mm"
            << "working height";
        QTest::newRow("a million jam restarts")
            << "termination.max_jam_restarts" << QJsonValue(1000000) << "termination.max_jam_restarts"
            << "restarts once";
        QTest::newRow("max moves beyond 10000")
            << "termination.max_moves" << QJsonValue(10001) << "termination.max_moves"
            << "25 times";
        QTest::newRow("spiral radius beyond 5 mm")
            << "spiral.max_radius_mm" << QJsonValue(50.0) << "spiral.max_radius_mm"
            << "ten times";
        QTest::newRow("z finer than the robot") << "increments.z_mm" << QJsonValue(0.005) << "increments.z_mm"
                                                << "robot's resolution";
        QTest::newRow("xy finer than the robot")
            << "increments.xy_mm" << QJsonValue(0.009) << "increments.xy_mm"
            << "Table XII";
        QTest::newRow("theta zero") << "increments.theta_deg" << QJsonValue(0.0) << "increments.theta_deg"
                                    << "greater than 0";
        QTest::newRow("rotation limit below a step")
            << "rotation_search.limit_deg" << QJsonValue(0.5) << "rotation_search.limit_deg"
            << "below one step";
        QTest::newRow("rotation limit above 180")
            << "rotation_search.limit_deg" << QJsonValue(200.0) << "rotation_search.limit_deg"
            << "exceeds 180";
        QTest::newRow("positive_first not a bool")
            << "rotation_search.positive_first" << QJsonValue(1) << "rotation_search.positive_first"
            << "true or false";
        QTest::newRow("spiral radius below pitch")
            << "spiral.max_radius_mm" << QJsonValue(0.2) << "spiral.max_radius_mm"
            << "below one pitch";
        QTest::newRow("spiral pitch too fine") << "spiral.pitch_mm" << QJsonValue(0.001) << "spiral.pitch_mm"
                                               << "resolution";
        QTest::newRow("set moves negative")
            << "spiral.max_set_moves" << QJsonValue(-1) << "spiral.max_set_moves"
            << "0 or more";
        QTest::newRow("contact factor below 1")
            << "termination.contact_force_factor" << QJsonValue(0.5) << "termination.contact_force_factor"
            << "1 or more";
        QTest::newRow("point contact force zero")
            << "termination.point_contact_force_N" << QJsonValue(0.0) << "termination.point_contact_force_N"
            << "greater than 0";
        QTest::newRow("slope negative")
            << "termination.bottom_slope_N_per_mm" << QJsonValue(-3.0) << "termination.bottom_slope_N_per_mm"
            << "greater than 0";
        QTest::newRow("max moves zero") << "termination.max_moves" << QJsonValue(0) << "termination.max_moves"
                                        << "1 or more";
        QTest::newRow("max moves fractional")
            << "termination.max_moves" << QJsonValue(2.5) << "termination.max_moves"
            << "whole number";
        QTest::newRow("jam restarts negative")
            << "termination.max_jam_restarts" << QJsonValue(-1) << "termination.max_jam_restarts"
            << "0 or more";
        QTest::newRow("retract too short")
            << "termination.retract_mm" << QJsonValue(0.0) << "termination.retract_mm"
            << "resolution";
        QTest::newRow("unknown distribution")
            << "start_moves.distribution" << QJsonValue(QStringLiteral("poisson"))
            << "start_moves.distribution"
            << "gaussian or uniform";
        QTest::newRow("spread negative")
            << "start_moves.lateral_spread_mm" << QJsonValue(-1.0) << "start_moves.lateral_spread_mm"
            << "greater than 0";
        QTest::newRow("angular spread zero")
            << "start_moves.angular_spread_deg" << QJsonValue(0.0) << "start_moves.angular_spread_deg"
            << "greater than 0";
        QTest::newRow("seed not a number")
            << "start_moves.seed" << QJsonValue(QStringLiteral("abc")) << "start_moves.seed"
            << "whole number";
        QTest::newRow("corrective move guarded")
            << "corrective_moves.Fx.positive" << QJsonValue(QStringLiteral("approach"))
            << "corrective_moves.Fx.positive"
            << "single step";
        QTest::newRow("corrective move unknown")
            << "corrective_moves.Mz.negative" << QJsonValue(QStringLiteral("?Q"))
            << "corrective_moves.Mz.negative"
            << "not a move";
        QTest::newRow("search sizes not increasing")
            << "search_sizes" << QJsonValue(numbers({2, 1})) << "search_sizes[1]"
            << "strictly increasing";
        QTest::newRow("search size 16") << "search_sizes" << QJsonValue(numbers({1, 16})) << "search_sizes[1]"
                                        << "outside 1…15";
        QTest::newRow("no search sizes") << "search_sizes" << QJsonValue(QJsonArray()) << "search_sizes"
                                         << "at least one";
        QTest::newRow("exclude_first negative")
            << "grading.exclude_first" << QJsonValue(-1) << "grading.exclude_first"
            << "0 or more";
        QTest::newRow("empty name") << "name" << QJsonValue(QStringLiteral(" ")) << "name"
                                    << "must not be empty";
        QTest::newRow("name with @") << "name" << QJsonValue(QStringLiteral("bad/name@1")) << "name"
                                     << "NAME@VERSION";
        QTest::newRow("name with a newline") << "name" << QJsonValue(QStringLiteral("a\nb")) << "name"
                                             << "control characters";
        QTest::newRow("version 0") << "version" << QJsonValue(0) << "version"
                                   << "1 or more";
        QTest::newRow("missing field") << "increments.z_mm" << none << "increments.z_mm"
                                       << "missing";
        QTest::newRow("missing section") << "termination" << none << "termination"
                                         << "missing";
        QTest::newRow("unknown field") << "increments.w_mm" << QJsonValue(1.0) << "increments.w_mm"
                                       << "unknown field";
        QTest::newRow("unknown top-level field") << "colour" << QJsonValue(1.0) << "colour"
                                                 << "unknown field";
        QTest::newRow("weights wrong type") << "weights" << QJsonValue(QStringLiteral("abc")) << "weights"
                                            << "array of 6 numbers";
        QTest::newRow("section wrong type") << "spiral" << QJsonValue(3) << "spiral"
                                            << "must be an object";
        QTest::newRow("wrong format") << "format" << QJsonValue(QStringLiteral("other")) << "format"
                                      << "not a SplineCell tuning profile";
        QTest::newRow("future format") << "format_version" << QJsonValue(2) << "format_version"
                                       << "not supported";
    }
    void badField()
    {
        QFETCH(QString, path);
        QFETCH(QJsonValue, value);
        QFETCH(QString, field);
        QFETCH(QString, message);
        const auto r = TuningProfileJson::fromJson(with(path, value), QStringLiteral("p.json"));
        QVERIFY2(!r, "a bad profile was accepted");
        QCOMPARE(r.error().field, field);
        QCOMPARE(r.error().file, QStringLiteral("p.json"));
        QVERIFY2(r.error().message.contains(message), qPrintable(r.error().toString()));
    }

    /// Read from a file, a field error also gives the line the field is on.
    void badFieldInAFileNamesTheLine_data()
    {
        QTest::addColumn<QString>("path");
        QTest::addColumn<QJsonValue>("value");
        QTest::addColumn<QString>("onTheLine"); // text the named line must hold
        QTest::newRow("weight above 1") << "weights[0]" << QJsonValue(1.2) << "1.2";
        QTest::newRow("edge not a number")
            << "edges.My.positive[3]" << QJsonValue(QStringLiteral("x")) << "\"x\"";
        QTest::newRow("lower above upper") << "thresholds_N.Fz.lower" << QJsonValue(20.0) << "\"lower\": 20";
        QTest::newRow("unknown field") << "increments.w_mm" << QJsonValue(1.0) << "\"w_mm\"";
    }
    void badFieldInAFileNamesTheLine()
    {
        QFETCH(QString, path);
        QFETCH(QJsonValue, value);
        QFETCH(QString, onTheLine);
        QTemporaryDir dir;
        const QString file = dir.filePath(QStringLiteral("p.json"));
        const QByteArray text = QJsonDocument(with(path, value)).toJson(QJsonDocument::Indented);
        {
            QFile f(file);
            QVERIFY(f.open(QIODevice::WriteOnly));
            f.write(text);
        }
        const auto r = TuningProfileJson::read(file);
        QVERIFY2(!r, "a bad profile was accepted");
        QCOMPARE(r.error().file, file);
        QVERIFY2(r.error().line > 0, qPrintable(r.error().toString()));
        const QList<QByteArray> lines = text.split('\n');
        QVERIFY(r.error().line <= lines.size());
        QVERIFY2(lines.at(r.error().line - 1).contains(onTheLine.toUtf8()),
                 lines.at(r.error().line - 1).constData());
        QVERIFY(r.error().toString().startsWith(file + QLatin1Char(':') + QString::number(r.error().line)));
    }

    void validatorListsEveryProblem()
    {
        TuningProfile p;
        p.weights[0] = 2.0;
        p.increments.z = 1e-6;
        p.fx = {10.0, -10.0};
        const auto problems = TuningProfileValidator::validate(p);
        QCOMPARE(problems.size(), std::size_t {3});
        QCOMPARE(problems[0].field, QStringLiteral("weights[0]"));
        QCOMPARE(problems[1].field, QStringLiteral("thresholds_N.Fx.lower"));
        QCOMPARE(problems[2].field, QStringLiteral("increments.z_mm"));
    }

    void edgesInsideSensorRange()
    {
        sc::calibration::Wrench range;
        range.v = {50, 50, 40, 2, 2, 1};
        QVERIFY(TuningProfileValidator::validate(TuningProfile {}, range).empty() == false);
        const auto problems = TuningProfileValidator::validate(TuningProfile {}, range);
        QCOMPARE(problems.size(), std::size_t {1}); // Fz tension edges run to 50 N
        QCOMPARE(problems[0].field, QStringLiteral("edges.Fz.positive[4]"));
        QVERIFY(problems[0].message.contains(QStringLiteral("sensor's range")));
        range.v[2] = 60;
        QVERIFY(TuningProfileValidator::validate(TuningProfile {}, range).empty());
    }

    void badFiles()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("broken.json"));
        QFile f(path);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("{\n  \"name\": \"x\",\n  \"version\": ,\n}\n");
        f.close();
        const auto r = TuningProfileJson::read(path);
        QVERIFY(!r);
        QCOMPARE(r.error().file, path);
        QCOMPARE(r.error().line, 3);
        QVERIFY(r.error().message.contains(QStringLiteral("not valid JSON")));

        QVERIFY(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
        f.write("[1, 2]");
        f.close();
        QVERIFY(TuningProfileJson::read(path).error().message.contains(QStringLiteral("one JSON object")));

        const auto missing = TuningProfileJson::read(dir.filePath(QStringLiteral("none.json")));
        QVERIFY(missing.error().message.contains(QStringLiteral("cannot be read")));
    }
};

QTEST_GUILESS_MAIN(TestTuningProfile)
#include "tst_tuningprofile.moc"
