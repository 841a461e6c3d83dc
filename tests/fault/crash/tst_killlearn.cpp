// SIGKILL in the middle of a learning batch, `splinecell-cli learn` (issue 8, crash safety).
//
// What this proves: ExperienceStore::persistAssembly() writes each assembly — its row, every move,
// the states it visited and its example sequence — in ONE transaction, so killing the batch at
// any moment leaves a database that passes the full integrity check, in which every stored
// assembly has all its moves and every stored example all its steps, the experience loads again
// (ExperienceStore::load), the audit chain verifies, and nothing committed before the kill is
// gone: at most the assembly in progress is lost.
//
// Kill points: the test counts the committed assemblies through its own connection (WAL readers
// never block the writer). Once k of this batch are there (k varies from 1 to 9), it either lets
// a varying number of ~1 ms looks pass (the kill lands somewhere in the next assemblies, mostly
// while one is being simulated), or waits for the -wal file to change — the batch is writing an
// assembly — and kills at once, so that kills also land inside the write. No fixed sleep decides
// anything; the test reports how many kills hit a write.

#include "KillHarness.h"

#include "core/access/AuditReader.h"
#include "core/learning/ExperienceBase.h"
#include "core/storage/Database.h"
#include "core/storage/ExperienceStore.h"

#include <QDateTime>
#include <QFileInfo>
#include <QSignalSpy>
#include <QSqlDatabase>
#include <QSqlQuery>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

#include <unordered_set>
#include <utility>

using sc::core::learning::ExperienceBase;
using sc::core::learning::StateKey;
using sc::core::storage::Database;
using sc::core::storage::ExperienceStore;
using sc::tests::crash::KillOutcome;
using sc::tests::crash::runAndKill;

namespace {

constexpr int kBatch = 400; // far more than the largest kill point: every run is killed mid-batch
constexpr int kKillPoints = 24;

/// Counts committed assemblies through a separate connection (the test's "watch" connection).
class AssemblyWatch
{
public:
    explicit AssemblyWatch(const QString &path)
    {
        QSqlDatabase db = QSqlDatabase::addDatabase(QStringLiteral("QSQLITE"), kName);
        db.setDatabaseName(path);
        db.setConnectOptions(QStringLiteral("QSQLITE_BUSY_TIMEOUT=0"));
        m_ok = db.open();
    }
    ~AssemblyWatch()
    {
        {
            QSqlDatabase db = QSqlDatabase::database(kName, false);
            db.close();
        }
        QSqlDatabase::removeDatabase(kName);
    }
    AssemblyWatch(const AssemblyWatch &) = delete;
    AssemblyWatch &operator=(const AssemblyWatch &) = delete;

    bool ok() const { return m_ok; }
    /// Committed assemblies, or -1 while the table cannot be read.
    qint64 count() const
    {
        QSqlQuery q(QSqlDatabase::database(kName, false));
        if (!q.exec(QStringLiteral("SELECT COUNT(*) FROM assemblies")) || !q.next())
            return -1;
        return q.value(0).toLongLong();
    }

private:
    static inline const QString kName = QStringLiteral("kill-learn-watch");
    bool m_ok = false;
};

} // namespace

/// @brief Kills `learn` with SIGKILL mid-batch and checks that the reopened database holds every
/// committed assembly whole and loses at most the one in progress.
class TestKillLearn : public QObject
{
    Q_OBJECT

private:
    QTemporaryDir m_dir;
    QString m_db;

    QStringList learnArgs(int seed) const
    {
        return {QStringLiteral("learn"),   QStringLiteral("--assemblies"), QString::number(kBatch),
                QStringLiteral("--seed"),  QString::number(seed),          QStringLiteral("--strategy"),
                QStringLiteral("learned"), QStringLiteral("--db"),         m_db,
                QStringLiteral("--json")};
    }

    /// Reopens the database and checks it (a failed check fails the test); sets @p assemblies.
    void reopenAndCheck(qint64 &assemblies)
    {
        assemblies = -1;
        Database::Options options;
        options.create = false;
        options.integrity = Database::Integrity::Full;
        auto db = Database::open(m_db, options);
        QVERIFY2(db.hasValue(), db ? "" : qPrintable(db.error().toString()));
        auto info = (*db)->info(Database::Integrity::Full);
        QVERIFY(info.hasValue());
        QVERIFY2(info->integrityOk, qPrintable(info->integrityMessage));

        QSqlQuery q((*db)->connection());
        QVERIFY(q.exec(QStringLiteral("SELECT COUNT(*), COALESCE(MIN(id), 1), COALESCE(MAX(id), 0) FROM "
                                      "assemblies"))
                && q.next());
        const qint64 count = q.value(0).toLongLong();
        // Ids 1…n: no gap left by a lost assembly.
        QCOMPARE(q.value(1).toLongLong(), 1);
        QCOMPARE(q.value(2).toLongLong(), count);

        // Every assembly has all its moves, numbered 0…move_count-1.
        QVERIFY(q.exec(QStringLiteral("SELECT a.id, a.move_count, COUNT(m.move_index), "
                                      "COALESCE(MIN(m.move_index), 0), "
                                      "COALESCE(MAX(m.move_index), -1) FROM assemblies a LEFT "
                                      "JOIN assembly_moves m ON "
                                      "m.assembly_id = a.id GROUP BY a.id, a.move_count")));
        while (q.next()) {
            const qint64 id = q.value(0).toLongLong();
            const int expected = q.value(1).toInt();
            QVERIFY2(q.value(2).toInt() == expected,
                     qPrintable(QStringLiteral("assembly %1 has %2 of its %3 moves")
                                    .arg(id)
                                    .arg(q.value(2).toInt())
                                    .arg(expected)));
            QCOMPARE(q.value(3).toInt(), 0);
            QCOMPARE(q.value(4).toInt(), expected - 1);
        }
        // No move, example or step without its owner.
        QVERIFY(q.exec(QStringLiteral("SELECT COUNT(*) FROM assembly_moves WHERE assembly_id NOT IN "
                                      "(SELECT id FROM assemblies)"))
                && q.next());
        QCOMPARE(q.value(0).toLongLong(), 0);
        QVERIFY(q.exec(QStringLiteral("SELECT COUNT(*) FROM experience_sequences WHERE assembly_id "
                                      "IS NOT NULL "
                                      "AND assembly_id NOT IN (SELECT id FROM assemblies)"))
                && q.next());
        QCOMPARE(q.value(0).toLongLong(), 0);
        QVERIFY(q.exec(QStringLiteral("SELECT COUNT(*) FROM experience_steps WHERE sequence_id NOT IN "
                                      "(SELECT id FROM experience_sequences)"))
                && q.next());
        QCOMPARE(q.value(0).toLongLong(), 0);
        // Every example has all its steps.
        QVERIFY(q.exec(QStringLiteral("SELECT s.id, s.step_count, COUNT(t.step_index) FROM "
                                      "experience_sequences s "
                                      "LEFT JOIN experience_steps t ON t.sequence_id = s.id GROUP BY s.id, "
                                      "s.step_count")));
        qint64 sequences = 0;
        while (q.next()) {
            QVERIFY2(q.value(1).toInt() == q.value(2).toInt(),
                     qPrintable(QStringLiteral("example %1 has %2 of its %3 steps")
                                    .arg(q.value(0).toLongLong())
                                    .arg(q.value(2).toInt())
                                    .arg(q.value(1).toInt())));
            ++sequences;
        }

        // The experience loads as the learner loads it on start; the last assembly reads back.
        ExperienceStore store(**db);
        ExperienceBase base;
        std::unordered_set<StateKey> visited;
        auto loaded = store.load(base, &visited);
        QVERIFY2(loaded.hasValue(), loaded ? "" : qPrintable(loaded.error().toString()));
        QCOMPARE(static_cast<qint64>(base.sequenceCount()), sequences);
        auto stored = store.assemblyCount();
        QVERIFY(stored.hasValue());
        QCOMPARE(*stored, count);
        if (count > 0) {
            auto last = store.assembly(count);
            QVERIFY2(last.hasValue(), last ? "" : qPrintable(last.error().toString()));
        }

        // The audit chain (whatever the batch recorded) still verifies.
        // AuditReader is what the Audit log panel uses: its own connection, AuditLog::verify().
        sc::core::access::AuditReader reader;
        QSignalSpy verified(&reader, &sc::core::access::AuditReader::loaded);
        QSignalSpy failed(&reader, &sc::core::access::AuditReader::failed);
        reader.load(m_db, -1);
        QVERIFY2(failed.isEmpty(), failed.isEmpty() ? "" : qPrintable(failed.first().at(0).toString()));
        QCOMPARE(verified.count(), 1);
        const auto verification = verified.first().at(1).value<sc::core::access::AuditVerification>();
        QVERIFY2(verification.ok, qPrintable(verification.problem));
        assemblies = count;
    }

private Q_SLOTS:
    void initTestCase()
    {
        QStandardPaths::setTestModeEnabled(true);
        QVERIFY(m_dir.isValid());
        m_db = m_dir.filePath(QStringLiteral("learn.db"));
        // Create and migrate the file first, so the watch connection can read it from the start.
        const KillOutcome created
            = runAndKill({QStringLiteral("db"), QStringLiteral("check"), QStringLiteral("--db"), m_db},
                         QProcessEnvironment::systemEnvironment(), m_db + "-wal", {});
        QVERIFY2(created.finished && created.exitCode == 0, created.err.constData());
    }

    void killedBatchesLoseAtMostTheAssemblyInProgress()
    {
        qint64 before = 0;
        reopenAndCheck(before);
        if (QTest::currentTestFailed())
            return;
        int killedMidBatch = 0;
        int killedInWrite = 0; // at a -wal change, the assembly being written not stored
        int killedAfterWrite = 0; // at a -wal change, the assembly being written already committed
        for (int i = 0; i < kKillPoints; ++i) {
            const qint64 k = 1 + (i * 7) % 9;
            const bool onWrite = i % 2 == 1; // odd kill points: at the next change of the -wal file
            const int extraPolls = onWrite ? 0 : (i * 29) % 97;
            const QString wal = m_db + QStringLiteral("-wal");
            qint64 seen = -1;
            bool walChanged = false;
            KillOutcome o;
            {
                AssemblyWatch watch(m_db);
                QVERIFY(watch.ok());
                const qint64 start = before;
                std::pair<qint64, QDateTime> last {-2, {}};
                o = runAndKill(
                    learnArgs(100 + i), QProcessEnvironment::systemEnvironment(), wal,
                    [&, start, k, onWrite] {
                        const QFileInfo info(wal);
                        const std::pair<qint64, QDateTime> now {info.exists() ? info.size() : -1,
                                                                info.exists() ? info.lastModified()
                                                                              : QDateTime()};
                        const bool changed = last.first != -2 && now != last;
                        last = now;
                        if (seen < 0) {
                            const qint64 n = watch.count();
                            if (n >= 0 && n - start >= k)
                                seen = n - start;
                        }
                        if (seen < 0)
                            return false;
                        walChanged = changed;
                        return !onWrite || changed;
                    },
                    extraPolls);
            }
            QVERIFY(o.started);
            QVERIFY2(!o.timedOut, "the batch neither stored enough assemblies nor finished");
            QVERIFY2(o.killed,
                     o.finished ? qPrintable(QStringLiteral("learn ended by itself (%1): %2")
                                                 .arg(o.exitCode)
                                                 .arg(QString::fromLocal8Bit(o.err)))
                                : "not killed");
            qint64 after = 0;
            reopenAndCheck(after);
            if (QTest::currentTestFailed())
                return;
            const qint64 stored = after - before;
            qInfo("kill point %d: %lld assemblies seen, then %s -> %lld assemblies of this batch stored", i,
                  static_cast<long long>(seen),
                  onWrite ? "the next -wal change" : qPrintable(QStringLiteral("%1 looks").arg(extraPolls)),
                  static_cast<long long>(stored));
            // Nothing committed is lost: at most the assembly in progress, never committed.
            QVERIFY(stored >= seen);
            QVERIFY(stored < kBatch);
            if (stored >= 1)
                ++killedMidBatch;
            if (onWrite && walChanged)
                ++(stored == seen ? killedInWrite : killedAfterWrite);
            before = after;
        }
        qInfo(
            "%d kill points; %d at a change of the -wal file: %d rolled back the assembly being written, %d "
            "came after its commit",
            kKillPoints, killedInWrite + killedAfterWrite, killedInWrite, killedAfterWrite);
        QVERIFY(killedMidBatch >= 1);
    }
};

QTEST_GUILESS_MAIN(TestKillLearn)
#include "tst_killlearn.moc"
