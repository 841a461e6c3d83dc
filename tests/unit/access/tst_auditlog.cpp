#include "core/access/AuditLog.h"
#include "core/storage/Database.h"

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
