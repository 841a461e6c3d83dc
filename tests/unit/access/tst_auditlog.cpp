#include "core/access/AuditLog.h"
#include "core/storage/Database.h"
#include "core/storage/Schema.h"

#include <QSqlError>
#include <QSqlQuery>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

using namespace sc::core::access;
using sc::core::storage::Database;

/// @brief The audit log: append-only, and any edit, insertion or removal is detected.
class TestAuditLog : public QObject
{
    Q_OBJECT

private:
    static void fill(QSqlDatabase &c, int n)
    {
        const Session s = Session::loggedIn(QStringLiteral("eng"), AccessLevel::Engineer,
                                            QDateTime::currentDateTimeUtc());
        for (int i = 0; i < n; ++i)
            QVERIFY(AuditLog::append(c, s, QStringLiteral("profile.activate"),
                                     QStringLiteral("profile p%1").arg(i), QStringLiteral("v%1").arg(i),
                                     QStringLiteral("v%1").arg(i + 1)));
    }

    /// What someone with the sqlite3 tool could do: drop the guard triggers, then edit.
    static void tamper(QSqlDatabase &c, const QString &sql)
    {
        QSqlQuery q(c);
        QVERIFY(q.exec(QStringLiteral("DROP TRIGGER audit_log_no_update")));
        QVERIFY(q.exec(QStringLiteral("DROP TRIGGER audit_log_no_delete")));
        QVERIFY2(q.exec(sql), qPrintable(q.lastError().text()));
    }

private Q_SLOTS:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void intactChainVerifies()
    {
        QTemporaryDir dir;
        auto db = Database::open(dir.filePath(QStringLiteral("a.db")));
        QVERIFY(db);
        QSqlDatabase c = (*db)->connection();
        auto empty = AuditLog::verify(c);
        QVERIFY2(empty, qPrintable(empty ? QString() : empty.error().toString()));
        QVERIFY(empty->ok); // empty log
        fill(c, 5);
        const auto v = *AuditLog::verify(c);
        QVERIFY(v.ok);
        QCOMPARE(v.records, 5);
        QCOMPARE(v.headHash, AuditLog::list(c)->first().hash);
    }

    void aForgedEndIsFoundByTheHead()
    {
        // Cut the last row and re-hash nothing: the chain of rows 1-4 is intact, the head is not.
        // Forge a new row 5 with a valid hash of its own: the head's hash differs from it.
        QTemporaryDir dir;
        auto db = Database::open(dir.filePath(QStringLiteral("e.db")));
        QVERIFY(db);
        QSqlDatabase c = (*db)->connection();
        fill(c, 5);
        AuditRecord forged = AuditLog::list(c)->first(); // id 5
        forged.actor = QStringLiteral("intern");
        forged.hash = AuditLog::computeHash(forged);
        tamper(c,
               QStringLiteral("UPDATE audit_log SET actor = 'intern', hash = '%1' WHERE id = 5")
                   .arg(forged.hash));
        const auto v = *AuditLog::verify(c);
        QVERIFY(!v.ok);
        QCOMPARE(v.firstBadId, 5);
        QVERIFY2(v.problem.contains(QStringLiteral("head")), qPrintable(v.problem));
    }

    void theHeadIsSeededFromAnOlderLog()
    {
        // A database from before migration 7: its log's newest row becomes the head.
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("f.db"));
        {
            std::vector<sc::core::storage::Migration> upTo6;
            for (const auto &m : sc::core::storage::Schema::migrations())
                if (m.version <= 6)
                    upTo6.push_back(m);
            sc::core::storage::Database::Options o;
            o.migrations = &upTo6;
            auto old = Database::open(path, o);
            QVERIFY(old);
            QSqlDatabase c = (*old)->connection();
            // Version 6 has no head: write the rows as the old code did.
            for (qint64 id = 1, n = 3; id <= n; ++id) {
                AuditRecord r;
                r.id = id;
                r.previousHash = id == 1 ? QString(64, QLatin1Char('0')) : AuditLog::list(c)->first().hash;
                r.at = QStringLiteral("2026-01-01T00:00:00.000Z");
                r.actor = QStringLiteral("eng");
                r.actorLevel = QStringLiteral("engineer");
                r.action = QStringLiteral("profile.activate");
                r.target = QStringLiteral("p");
                r.before = QStringLiteral("v%1").arg(id);
                r.after = QStringLiteral("v%1").arg(id + 1);
                r.hash = AuditLog::computeHash(r);
                QSqlQuery q(c);
                q.prepare(QStringLiteral("INSERT INTO audit_log (id, at, actor, actor_level, action, target, "
                                         "before_summary, after_summary, prev_hash, hash) "
                                         "VALUES (?,?,?,?,?,?,?,?,?,?)"));
                for (const QVariant &v :
                     {QVariant(r.id), QVariant(r.at), QVariant(r.actor), QVariant(r.actorLevel),
                      QVariant(r.action), QVariant(r.target), QVariant(r.before), QVariant(r.after),
                      QVariant(r.previousHash), QVariant(r.hash)})
                    q.addBindValue(v);
                QVERIFY2(q.exec(), qPrintable(q.lastError().text()));
            }
        }
        auto db = Database::open(path);
        QVERIFY(db);
        QSqlDatabase c = (*db)->connection();
        const auto v = *AuditLog::verify(c);
        QVERIFY2(v.ok, qPrintable(v.problem));
        QCOMPARE(v.records, 3);
        fill(c, 1); // and it moves on from there
        QVERIFY(AuditLog::verify(c)->ok);
        QCOMPARE(AuditLog::verify(c)->records, 4);
    }

    void updatesAndDeletesAreRefused()
    {
        QTemporaryDir dir;
        auto db = Database::open(dir.filePath(QStringLiteral("b.db")));
        QVERIFY(db);
        QSqlDatabase c = (*db)->connection();
        fill(c, 2);
        QSqlQuery q(c);
        QVERIFY(!q.exec(QStringLiteral("UPDATE audit_log SET actor = 'someone else'")));
        QVERIFY(q.lastError().text().contains(QStringLiteral("append-only")));
        QVERIFY(!q.exec(QStringLiteral("DELETE FROM audit_log")));
        QCOMPARE(AuditLog::verify(c)->records, 2);
    }

    void tamperingIsDetected_data()
    {
        QTest::addColumn<QString>("sql");
        QTest::addColumn<qint64>("badId");
        QTest::addColumn<QString>("problem");
        QTest::newRow("edited actor")
            << "UPDATE audit_log SET actor = 'intern' WHERE id = 3" << qint64(3) << "edited";
        QTest::newRow("edited summary")
            << "UPDATE audit_log SET after_summary = 'v9' WHERE id = 1" << qint64(1) << "edited";
        QTest::newRow("row removed") << "DELETE FROM audit_log WHERE id = 2" << qint64(3) << "removed";
        QTest::newRow("hash recomputed without chain")
            << "UPDATE audit_log SET hash = '00' WHERE id = 4" << qint64(4) << "edited";
        QTest::newRow("newest rows cut off")
            << "DELETE FROM audit_log WHERE id >= 4" << qint64(4) << "the newest 2 row(s) were removed";
        QTest::newRow("every row removed") << "DELETE FROM audit_log" << qint64(1) << "the newest 5 row(s)";
        QTest::newRow("newest row edited, its hash too")
            << "UPDATE audit_log SET actor = 'x', hash = 'ab' WHERE id = 5" << qint64(5) << "edited";
    }

    void tamperingIsDetected()
    {
        QFETCH(QString, sql);
        QFETCH(qint64, badId);
        QFETCH(QString, problem);
        QTemporaryDir dir;
        auto db = Database::open(dir.filePath(QStringLiteral("c.db")));
        QVERIFY(db);
        QSqlDatabase c = (*db)->connection();
        fill(c, 5);
        tamper(c, sql);
        const auto v = *AuditLog::verify(c);
        QVERIFY(!v.ok);
        QCOMPARE(v.firstBadId, badId);
        QVERIFY2(v.problem.contains(problem), qPrintable(v.problem));
    }

    void forgedRowWithValidOwnHashBreaksTheNextLink()
    {
        QTemporaryDir dir;
        auto db = Database::open(dir.filePath(QStringLiteral("d.db")));
        QVERIFY(db);
        QSqlDatabase c = (*db)->connection();
        fill(c, 3);
        auto records = *AuditLog::list(c);
        AuditRecord forged = records.last(); // id 1
        forged.actor = QStringLiteral("intern");
        forged.hash = AuditLog::computeHash(forged);
        tamper(c,
               QStringLiteral("UPDATE audit_log SET actor = 'intern', hash = '%1' WHERE id = 1")
                   .arg(forged.hash));
        const auto v = *AuditLog::verify(c);
        QVERIFY(!v.ok);
        QCOMPARE(v.firstBadId, 2); // row 1 is self-consistent; row 2 no longer chains to it
    }
};

QTEST_GUILESS_MAIN(TestAuditLog)
#include "tst_auditlog.moc"
