// SIGKILL in the middle of `splinecell-cli calibrate accept` (issue 8, crash safety).
//
// What this proves: CalibrationStore::accept() writes the calibration row, its points and its
// audit row in ONE SQLite transaction (WAL mode), so a process killed at any moment of the save
// leaves a database that passes the full integrity check, in which the calibration is either
// complete — row, every point, its audit row, a verifying audit chain, one active calibration —
// or absent, and no later open sees a half-written save.
//
// How the kill lands in the save without hooks in the product: the calibration has 5,000 points
// per element (the thesis tables have 11), so the transaction spills pages into the -wal file
// while it is still open. The test first saves it once uninterrupted and notes the largest -wal
// size seen; then each kill point waits until the -wal file has reached a fraction of that size
// (0 = the file exists, the database has just been opened), lets a varying number of ~1 ms looks
// pass, and sends SIGKILL. The -wal file grows only inside the accept transaction (logging in
// writes nothing), so a kill with a non-empty -wal file and no stored calibration is a kill in
// the middle of the save; the test requires at least one of those.

#include "KillHarness.h"

#include "core/access/AuditReader.h"
#include "core/storage/CalibrationStore.h"
#include "core/storage/Database.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSignalSpy>
#include <QSqlQuery>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

#include <iterator>

using sc::core::storage::CalibrationStore;
using sc::core::storage::Database;
using sc::tests::crash::KillOutcome;
using sc::tests::crash::runAndKill;

namespace {

constexpr int kPointsPerElement = 5000;
/// Kill points: when the -wal file has reached this many thousandths of its peak size.
constexpr int kPermille[] = {0, 200, 400, 600, 800, 900, 950, 980, 1000, 1000};
constexpr int kKillPoints = static_cast<int>(std::size(kPermille));
const QByteArray kRootPassword = "root-password";
const QByteArray kTechPassword = "tech-password";

/// Runs splinecell-cli to completion (account set-up).
int cliRun(const QStringList &args, const QByteArray &stdinText, const QByteArray &password)
{
    QProcess p;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.remove(QStringLiteral("SPLINECELL_PASSWORD"));
    if (!password.isEmpty())
        env.insert(QStringLiteral("SPLINECELL_PASSWORD"), QString::fromUtf8(password));
    p.setProcessEnvironment(env);
    p.start(QStringLiteral(SPLINECELL_CLI_PATH), args);
    p.write(stdinText);
    p.closeWriteChannel();
    if (!p.waitForFinished(300000))
        p.kill();
    p.waitForFinished();
    if (p.exitStatus() != QProcess::NormalExit || p.exitCode() != 0)
        qWarning("%s", p.readAllStandardError().constData());
    return p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1;
}

} // namespace

/// @brief Kills `calibrate accept` with SIGKILL at varied moments of the save and checks that the
/// reopened database holds each calibration whole or not at all.
class TestKillCalibration : public QObject
{
    Q_OBJECT

private:
    QTemporaryDir m_dir;
    QString m_db;
    QString m_wal;
    QString m_calibration;

    QStringList acceptArgs() const
    {
        return {QStringLiteral("calibrate"),
                QStringLiteral("accept"),
                m_calibration,
                QStringLiteral("--db"),
                m_db,
                QStringLiteral("--user"),
                QStringLiteral("tech"),
                QStringLiteral("--json")};
    }

    static QProcessEnvironment techEnvironment()
    {
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.insert(QStringLiteral("SPLINECELL_PASSWORD"), QString::fromUtf8(kTechPassword));
        return env;
    }

    /// Reopens the database and checks everything the save guarantees (a failed check fails the
    /// test); sets @p calibrations to how many calibrations are stored.
    void reopenAndCheck(qint64 &calibrations)
    {
        calibrations = -1;
        Database::Options options;
        options.create = false;
        options.integrity = Database::Integrity::Full;
        auto db = Database::open(m_db, options);
        QVERIFY2(db.hasValue(), db ? "" : qPrintable(db.error().toString()));
        auto info = (*db)->info(Database::Integrity::Full);
        QVERIFY(info.hasValue());
        QVERIFY2(info->integrityOk, qPrintable(info->integrityMessage));

        QSqlQuery q((*db)->connection());
        QVERIFY(q.exec(QStringLiteral("SELECT COUNT(*) FROM calibrations")) && q.next());
        const qint64 count = q.value(0).toLongLong();
        // No point and no audit row without its calibration; exactly one active calibration.
        QVERIFY(q.exec(QStringLiteral("SELECT COUNT(*) FROM calibration_points WHERE calibration_id NOT IN "
                                      "(SELECT id FROM calibrations)"))
                && q.next());
        QCOMPARE(q.value(0).toLongLong(), 0);
        QVERIFY(q.exec(QStringLiteral("SELECT COUNT(*) FROM audit_log WHERE action = 'calibration.accept'"))
                && q.next());
        QCOMPARE(q.value(0).toLongLong(), count);
        QVERIFY(q.exec(QStringLiteral("SELECT COUNT(*) FROM calibrations WHERE is_active = 1")) && q.next());
        QCOMPARE(q.value(0).toLongLong(), count > 0 ? 1 : 0);

        // Every calibration whole: ids and versions 1…n, all its points, its audit row, its
        // document readable through the store.
        QVERIFY(q.exec(QStringLiteral("SELECT id, version FROM calibrations ORDER BY id")));
        QList<std::pair<qint64, int>> rows;
        while (q.next())
            rows.append({q.value(0).toLongLong(), q.value(1).toInt()});
        CalibrationStore store(**db);
        qint64 expectedId = 1;
        for (const auto &[id, version] : rows) {
            QCOMPARE(id, expectedId);
            QCOMPARE(version, static_cast<int>(expectedId));
            ++expectedId;
            QSqlQuery p((*db)->connection());
            p.prepare(QStringLiteral("SELECT COUNT(*) FROM calibration_points WHERE calibration_id = ?"));
            p.addBindValue(id);
            QVERIFY(p.exec() && p.next());
            QCOMPARE(p.value(0).toInt(), 6 * kPointsPerElement);
            p.prepare(QStringLiteral(
                "SELECT COUNT(*) FROM audit_log WHERE action = 'calibration.accept' AND target = ?"));
            p.addBindValue(QStringLiteral("calibration %1").arg(id));
            QVERIFY(p.exec() && p.next());
            QCOMPARE(p.value(0).toInt(), 1);
            auto loaded = store.load(id);
            QVERIFY2(loaded.hasValue(), loaded ? "" : qPrintable(loaded.error().toString()));
            QCOMPARE(static_cast<int>(loaded->document.elements.size()), 6);
            for (const auto &fit : loaded->document.elements)
                QCOMPARE(static_cast<int>(fit.loadsN.size()), kPointsPerElement);
        }

        // The audit chain verifies.
        // AuditReader is what the Audit log panel uses: its own connection, AuditLog::verify().
        sc::core::access::AuditReader reader;
        QSignalSpy loaded(&reader, &sc::core::access::AuditReader::loaded);
        QSignalSpy failed(&reader, &sc::core::access::AuditReader::failed);
        reader.load(m_db, -1);
        QVERIFY2(failed.isEmpty(), failed.isEmpty() ? "" : qPrintable(failed.first().at(0).toString()));
        QCOMPARE(loaded.count(), 1);
        const auto verification = loaded.first().at(1).value<sc::core::access::AuditVerification>();
        QVERIFY2(verification.ok, qPrintable(verification.problem));
        // user.add root, user.add tech, then one row per stored calibration.
        QCOMPARE(verification.records, 2 + count);
        calibrations = count;
    }

private Q_SLOTS:
    void initTestCase()
    {
        QStandardPaths::setTestModeEnabled(true);
        QVERIFY(m_dir.isValid());
        m_db = m_dir.filePath(QStringLiteral("crash.db"));
        m_wal = m_db + QStringLiteral("-wal");
        m_calibration = m_dir.filePath(QStringLiteral("large_calibration.json"));

        // The thesis v2 calibration with each element's points repeated to kPointsPerElement.
        QFile in(QStringLiteral(SPLINECELL_SOURCE_DIR "/calibration/data/sensor_v2_calibration.json"));
        QVERIFY(in.open(QIODevice::ReadOnly));
        QJsonObject doc = QJsonDocument::fromJson(in.readAll()).object();
        QJsonArray elements = doc.value(QStringLiteral("elements")).toArray();
        QCOMPARE(elements.size(), 6);
        for (qsizetype e = 0; e < elements.size(); ++e) {
            QJsonObject element = elements.at(e).toObject();
            const QJsonArray points = element.value(QStringLiteral("points")).toArray();
            QVERIFY(!points.isEmpty());
            QJsonArray many;
            for (int i = 0; i < kPointsPerElement; ++i)
                many.append(points.at(i % points.size()));
            element.insert(QStringLiteral("points"), many);
            elements.replace(e, element);
        }
        doc.insert(QStringLiteral("elements"), elements);
        QFile out(m_calibration);
        QVERIFY(out.open(QIODevice::WriteOnly));
        out.write(QJsonDocument(doc).toJson(QJsonDocument::Compact));
        out.close();

        QCOMPARE(cliRun({QStringLiteral("user"), QStringLiteral("add"), QStringLiteral("root"),
                         QStringLiteral("admin"), QStringLiteral("--db"), m_db},
                        kRootPassword + "\n", {}),
                 0);
        QCOMPARE(cliRun({QStringLiteral("user"), QStringLiteral("add"), QStringLiteral("tech"),
                         QStringLiteral("technician"), QStringLiteral("--db"), m_db, QStringLiteral("--user"),
                         QStringLiteral("root")},
                        kTechPassword + "\n", kRootPassword),
                 0);
    }

    void killedSavesLeaveWholeCalibrationsOrNone()
    {
        // One uninterrupted save: it must work, and it tells how large the -wal file gets.
        const KillOutcome full = runAndKill(acceptArgs(), techEnvironment(), m_wal, {});
        QVERIFY2(full.finished && full.exitCode == 0, full.err.constData());
        QVERIFY2(full.walPeakBytes > 0, "the save never showed in the -wal file");
        const QJsonObject stored = QJsonDocument::fromJson(full.out).object();
        QCOMPARE(stored.value(QStringLiteral("version")).toInt(), 1);
        qint64 before = 0;
        reopenAndCheck(before);
        if (QTest::currentTestFailed())
            return;
        QCOMPARE(before, 1);

        int midSave = 0;
        int killedAfterCommit = 0;
        int finished = 0;
        int beforeWrite = 0;
        for (int i = 0; i < kKillPoints; ++i) {
            // From "the -wal file exists" to its full size (reached only in the commit and the
            // checkpoint on close), each with 0…39 extra ~1 ms looks.
            const qint64 threshold = full.walPeakBytes * kPermille[i] / 1000;
            const int extraPolls = (i * 17) % 40;
            const QString wal = m_wal;
            const KillOutcome o = runAndKill(
                acceptArgs(), techEnvironment(), m_wal,
                [wal, threshold] { return sc::tests::crash::fileSize(wal) >= threshold; }, extraPolls);
            QVERIFY(o.started);
            QVERIFY(!o.timedOut);
            if (o.finished)
                QVERIFY2(o.exitCode == 0, o.err.constData());
            qint64 after = 0;
            reopenAndCheck(after);
            if (QTest::currentTestFailed())
                return;
            QVERIFY2(after == before || after == before + 1, "one save stored more than one calibration");
            const bool saved = after == before + 1;
            if (o.killed && !saved && o.walBytesAtKill > 0)
                ++midSave;
            else if (o.killed && !saved)
                ++beforeWrite;
            else if (o.killed)
                ++killedAfterCommit;
            else
                ++finished;
            qInfo("kill point %d: -wal >= %lld bytes + %d looks -> %s at %lld -wal bytes, calibration %s", i,
                  static_cast<long long>(threshold), extraPolls, o.killed ? "killed" : "finished by itself",
                  static_cast<long long>(o.walBytesAtKill), saved ? "stored whole" : "absent");
            before = after;
        }
        qInfo("%d kill points: %d in the middle of the save, %d before it wrote, %d after the commit, %d "
              "finished first (-wal peak %lld bytes)",
              kKillPoints, midSave, beforeWrite, killedAfterCommit, finished,
              static_cast<long long>(full.walPeakBytes));
        QVERIFY2(midSave >= 1, "no kill landed in the middle of the save");
    }
};

QTEST_GUILESS_MAIN(TestKillCalibration)
#include "tst_killcalibration.moc"
