// `splinecell-cli run` over real pseudo-terminals against `splinecell-cli emulate` (issue 6):
// whole assemblies over serial with the `learn` report, and faults injected mid-assembly — a
// clear error, the shaft retracted when the robot still answers, no hang, the database
// consistent.
#include "core/storage/Database.h"
#include "tests/support/EmulatorProcess.h"
#include "tests/support/ProgramRun.h"

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QSqlDatabase>
#include <QSqlQuery>
#include <QSqlRecord>
#include <QTemporaryDir>
#include <QTest>

namespace {

using Run = sc::tests::ProgramRun;

using Emulator = sc::tests::EmulatorProcess;
constexpr int kServingTimeoutMs = Emulator::kServingTimeoutMs;

Run cli(const QStringList &args)
{
    sc::tests::ProgramOptions o;
    o.timeoutMs = 300000;
    return sc::tests::runCli(args, o);
}

/// Rows of a query on @p path, through a connection of this test.
QList<QVariantList> rows(const QString &path, const QString &sql)
{
    QList<QVariantList> out;
    {
        QSqlDatabase db = QSqlDatabase::addDatabase(QStringLiteral("QSQLITE"), QStringLiteral("runcli"));
        db.setDatabaseName(path);
        if (db.open()) {
            QSqlQuery q(sql, db);
            while (q.next()) {
                QVariantList r;
                for (int i = 0; i < q.record().count(); ++i)
                    r << q.value(i);
                out << r;
            }
        }
    }
    QSqlDatabase::removeDatabase(QStringLiteral("runcli"));
    return out;
}

} // namespace

class TestRunCli : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void assembliesOverSerial()
    {
        QTemporaryDir dir;
        Emulator emulator(dir.path(), {});
        QTRY_VERIFY_WITH_TIMEOUT(emulator.serving(), kServingTimeoutMs);
        const QString db = dir.filePath(QStringLiteral("run.db"));
        const Run r = cli({QStringLiteral("run"), QStringLiteral("--robot-port"), emulator.robot(),
                           QStringLiteral("--sensor-port"), emulator.sensor(), QStringLiteral("--assemblies"),
                           QStringLiteral("2"), QStringLiteral("--db"), db, QStringLiteral("--json")});
        QVERIFY2(r.exitCode == 0, r.err.constData());
        const QJsonObject doc = QJsonDocument::fromJson(r.out).object();
        const QJsonArray list = doc.value(QStringLiteral("assemblies")).toArray();
        QCOMPARE(list.size(), 2);
        for (const auto &v : list) {
            const QJsonObject a = v.toObject();
            QVERIFY2(a.value(QStringLiteral("success")).toBool(),
                     qPrintable(a.value(QStringLiteral("abort_reason")).toString()));
            QVERIFY(a.value(QStringLiteral("moves")).toInt() >= 2);
        }
        QVERIFY(doc.value(QStringLiteral("summary")).toObject().contains(QStringLiteral("gi_s")));
        QCOMPARE(rows(db, QStringLiteral("SELECT COUNT(*) FROM assemblies")).value(0).value(0).toInt(), 2);
    }

    void faultMidAssembly_data()
    {
        QTest::addColumn<QString>("fault");
        QTest::addColumn<bool>("robotAnswers");
        // Units: robot commands received / sensor polls answered (core/device/PROTOCOLS.md).
        QTest::newRow("sensor unplugged") << "disconnect:sensor:at=15" << true;
        QTest::newRow("sensor stalls") << "stall:sensor:at=15,ms=1500" << true;
        QTest::newRow("sensor garbage") << "garbage:sensor:at=15,count=40" << true;
        QTest::newRow("robot unplugged") << "disconnect:robot:at=80" << false;
        QTest::newRow("robot garbage") << "garbage:robot:at=80" << true;
        // The answer timeout is 1 s: 2.5 s of silence is a dead controller, which then comes back.
        QTest::newRow("robot stalls past the timeout") << "stall:robot:at=80,ms=2500" << true;
        QTest::newRow("robot drops an answer") << "drop:robot:at=80" << true;
        QTest::newRow("robot drops bytes") << "drop:robot:at=80,bytes=5" << true;
        QTest::newRow("sensor drops a frame") << "drop:sensor:at=15" << true;
        QTest::newRow("sensor drops bytes") << "drop:sensor:at=15,bytes=4" << true;
    }
    void faultMidAssembly()
    {
        QFETCH(QString, fault);
        QFETCH(bool, robotAnswers);
        QTemporaryDir dir;
        Emulator emulator(dir.path(), fault);
        QTRY_VERIFY_WITH_TIMEOUT(emulator.serving(), kServingTimeoutMs);
        const QString db = dir.filePath(QStringLiteral("fault.db"));
        const Run r = cli({QStringLiteral("run"), QStringLiteral("--robot-port"), emulator.robot(),
                           QStringLiteral("--sensor-port"), emulator.sensor(), QStringLiteral("--assemblies"),
                           QStringLiteral("3"), QStringLiteral("--db"), db, QStringLiteral("--json")});
        // A clear error and no hang.
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.err.contains("link failure"), r.err.constData());
        // The database is consistent: integrity, and every stored assembly has all its moves.
        QCOMPARE(rows(db, QStringLiteral("PRAGMA integrity_check")).value(0).value(0).toString(),
                 QStringLiteral("ok"));
        const auto aborted = rows(
            db, QStringLiteral("SELECT id FROM assemblies WHERE success = 0 ORDER BY id DESC LIMIT 1"));
        QCOMPARE(aborted.size(), 1);
        const int id = aborted[0][0].toInt();
        const auto moves
            = rows(db,
                   QStringLiteral("SELECT move_index, outcome FROM assembly_moves WHERE assembly_id = %1 "
                                  "ORDER BY move_index")
                       .arg(id));
        QVERIFY(!moves.isEmpty());
        for (int i = 0; i < moves.size(); ++i)
            QCOMPARE(moves[i][0].toInt(), i);
        const QString reason
            = rows(db, QStringLiteral("SELECT abort_reason FROM assemblies WHERE id = %1").arg(id))
                  .value(0)
                  .value(0)
                  .toString();
        const QString json = QJsonDocument::fromJson(r.out)
                                 .object()
                                 .value(QStringLiteral("assemblies"))
                                 .toArray()
                                 .last()
                                 .toObject()
                                 .value(QStringLiteral("abort_reason"))
                                 .toString();
        QCOMPARE(json, reason);
        if (robotAnswers) { // MoveOutcome::Retracted (4): the shaft is out
            QVERIFY2(moves.last()[1].toInt() == 4, r.err.constData());
            QVERIFY2(!reason.contains("not retracted"), qPrintable(reason));
        } else {
            // Not only stderr: the record itself must not read like a retracted ending.
            QVERIFY2(moves.last()[1].toInt() != 4, qPrintable(reason));
            QVERIFY2(reason.contains(QStringLiteral("not retracted — make the cell safe by hand")),
                     qPrintable(reason));
        }
    }

    void failedGripperCommandStopsTheRun()
    {
        // Command 326 is the first 'close gripper' (the regrip after assembly 0's unload). The
        // controller does not answer gripper commands; a silence past the answer timeout on the
        // 'where' after it is the failure that can be seen: the run stops there, exit 1, rather
        // than starting parts with no shaft in the gripper.
        QTemporaryDir dir;
        Emulator emulator(dir.path(), QStringLiteral("stall:robot:at=326,ms=2500"));
        QTRY_VERIFY_WITH_TIMEOUT(emulator.serving(), kServingTimeoutMs);
        const QString db = dir.filePath(QStringLiteral("gripper.db"));
        const Run r = cli({QStringLiteral("run"), QStringLiteral("--robot-port"), emulator.robot(),
                           QStringLiteral("--sensor-port"), emulator.sensor(), QStringLiteral("--assemblies"),
                           QStringLiteral("3"), QStringLiteral("--db"), db, QStringLiteral("--json")});
        QVERIFY2(emulator.output().contains("at command 326 (close gripper)"), emulator.output().constData());
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.err.contains("unloading it failed") && r.err.contains("close gripper"), r.err.constData());
        const auto stored = rows(db, QStringLiteral("SELECT success FROM assemblies ORDER BY id"));
        QCOMPARE(stored.size(), 1); // assembly 0 went in; no part was started after it
        QCOMPARE(stored[0][0].toInt(), 1);
    }

    void lostGripperCommandStopsAtTheFirstDislocation()
    {
        // A lost 'close gripper' byte cannot be seen on the wire (the controller answers no
        // gripper command). The next assembly then finds no shaft: "bottom passed without its
        // force", which on the real cell also means springs to re-seat by hand. The run stops
        // there, instead of recording one such assembly after another.
        QTemporaryDir dir;
        Emulator emulator(dir.path(), QStringLiteral("drop:robot:at=326"));
        QTRY_VERIFY_WITH_TIMEOUT(emulator.serving(), kServingTimeoutMs);
        const QString db = dir.filePath(QStringLiteral("dropped.db"));
        const Run r = cli({QStringLiteral("run"), QStringLiteral("--robot-port"), emulator.robot(),
                           QStringLiteral("--sensor-port"), emulator.sensor(), QStringLiteral("--assemblies"),
                           QStringLiteral("5"), QStringLiteral("--db"), db, QStringLiteral("--json")});
        QVERIFY2(emulator.output().contains("at command 326 (close gripper)"), emulator.output().constData());
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.err.contains("PCD dislocated") && r.err.contains("check that the gripper holds a shaft"),
                 r.err.constData());
        const auto stored = rows(db, QStringLiteral("SELECT success FROM assemblies ORDER BY id"));
        QCOMPARE(stored.size(), 2);
        QCOMPARE(stored[0][0].toInt(), 1);
        QCOMPARE(stored[1][0].toInt(), 0);
    }

    void aRefusedRecordStopsTheRun()
    {
        // The database refuses assembly 1's record (a trigger stands in for a full disk): the run
        // stops there rather than assembling parts it cannot record, names the assembly and the
        // database's reason, and still reports the assembly it saved.
        QTemporaryDir dir;
        Emulator emulator(dir.path(), {});
        QTRY_VERIFY_WITH_TIMEOUT(emulator.serving(), kServingTimeoutMs);
        const QString db = dir.filePath(QStringLiteral("full.db"));
        {
            auto made = sc::core::storage::Database::open(db);
            QVERIFY2(static_cast<bool>(made), made ? "" : qPrintable(made.error().toString()));
        }
        rows(db,
             QStringLiteral("CREATE TRIGGER refuse_one BEFORE INSERT ON assemblies WHEN NEW.ordinal = 1 "
                            "BEGIN SELECT RAISE(ABORT, 'the disk is full'); END"));
        QCOMPARE(rows(db, QStringLiteral("SELECT COUNT(*) FROM sqlite_master WHERE name = 'refuse_one'"))
                     .value(0)
                     .value(0)
                     .toInt(),
                 1);
        const Run r = cli({QStringLiteral("run"), QStringLiteral("--robot-port"), emulator.robot(),
                           QStringLiteral("--sensor-port"), emulator.sensor(), QStringLiteral("--assemblies"),
                           QStringLiteral("3"), QStringLiteral("--db"), db, QStringLiteral("--json")});
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.err.contains("assembly 1 could not be saved") && r.err.contains("the disk is full"),
                 r.err.constData());
        const QJsonArray list
            = QJsonDocument::fromJson(r.out).object().value(QStringLiteral("assemblies")).toArray();
        QCOMPARE(list.size(), 1);
        QCOMPARE(rows(db, QStringLiteral("SELECT ordinal FROM assemblies")), (QList<QVariantList> {{0}}));
    }

    void emptyPortIsAUsageError_data()
    {
        QTest::addColumn<QString>("option");
        QTest::newRow("robot") << "--robot-port";
        QTest::newRow("sensor") << "--sensor-port";
    }
    void emptyPortIsAUsageError()
    {
        QFETCH(QString, option);
        QTemporaryDir dir;
        QStringList args {QStringLiteral("run"),
                          QStringLiteral("--robot-port"),
                          QStringLiteral("/dev/null"),
                          QStringLiteral("--sensor-port"),
                          QStringLiteral("/dev/null"),
                          QStringLiteral("--assemblies"),
                          QStringLiteral("1"),
                          QStringLiteral("--db"),
                          dir.filePath(QStringLiteral("u.db"))};
        args[args.indexOf(option) + 1] = QString();
        const Run r = cli(args);
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.contains((option.mid(2) + QStringLiteral(" must name a port")).toUtf8()),
                 r.err.constData());
    }
};

QTEST_GUILESS_MAIN(TestRunCli)
#include "tst_runcli.moc"
