#include "core/access/AccessSchema.h"
#include "core/access/AuditLog.h"
#include "core/access/AuditReader.h"
#include "core/access/Session.h"
#include "core/storage/Database.h"
#include "core/storage/Schema.h"

#include "tests/support/SchemaFiles.h"

#include <QFileInfo>
#include <QSignalSpy>
#include <QSqlQuery>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

using namespace sc::core::access;
using sc::core::storage::Database;
using sc::core::storage::Schema;

/// @brief The Audit log panel's reading and verifying leaves the log's file exactly as it was, and
/// says plainly when the file is too old to verify, too new, or not there.
class TestAuditReader : public QObject
{
    Q_OBJECT

private:
    /// A current file holding @p records audit rows, closed; @p wal false: a rollback journal.
    static void makeLog(const QString &path, int records, bool wal)
    {
        QVERIFY(sc::tests::makeSchemaFile(path, Schema::latestVersion(), wal));
        auto db = Database::open(path);
        QVERIFY(db);
        QSqlDatabase c = (*db)->connection();
        const Session s = Session::loggedIn(QStringLiteral("tech"), AccessLevel::Technician,
                                            QDateTime::currentDateTimeUtc());
        for (int i = 0; i < records; ++i)
            QVERIFY(AuditLog::append(c, s, QStringLiteral("calibration.accept"),
                                     QStringLiteral("sensor %1").arg(i), QStringLiteral("v0"),
                                     QStringLiteral("v1")));
        if (!wal) {
            QSqlQuery q(c);
            QVERIFY(q.exec(QStringLiteral("PRAGMA journal_mode = DELETE")));
        }
    }

private Q_SLOTS:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void verifiesWithoutChangingTheFile_data()
    {
        QTest::addColumn<int>("records");
        QTest::addColumn<bool>("wal");
        QTest::newRow("empty log, WAL") << 0 << true;
        QTest::newRow("three records, WAL") << 3 << true;
        QTest::newRow("three records, rollback journal") << 3 << false;
    }

    void verifiesWithoutChangingTheFile()
    {
        QFETCH(int, records);
        QFETCH(bool, wal);
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("audit.db"));
        makeLog(path, records, wal);
        if (QTest::currentTestFailed())
            return;
        QVERIFY(!QFileInfo::exists(path + QStringLiteral("-wal")));
        const QByteArray before = sc::tests::fileDigest(path);
        const QStringList entries = sc::tests::folderEntries(path);

        AuditReader reader;
        QSignalSpy loaded(&reader, &AuditReader::loaded);
        QSignalSpy failed(&reader, &AuditReader::failed);
        reader.load(path, 100);
        QVERIFY2(failed.isEmpty(), failed.isEmpty() ? "" : qPrintable(failed.first().first().toString()));
        QCOMPARE(loaded.size(), 1);
        const auto v = loaded.first().at(1).value<AuditVerification>();
        QVERIFY(v.ok);
        QCOMPARE(v.records, records);
        QCOMPARE(sc::tests::fileDigest(path), before);
        QCOMPARE(sc::tests::folderEntries(path), entries);
    }

    void refusalsNameTheFile_data()
    {
        QTest::addColumn<int>("version"); ///< 0: no file; above the latest: from a newer build
        QTest::addColumn<QStringList>("message");
        const int head = AccessSchema::headMigration().version;
        const QString migrate = QStringLiteral("splinecell-cli db migrate");
        QTest::newRow("missing") << 0 << QStringList {QStringLiteral("does not exist")};
        QTest::newRow("schema before the head")
            << head - 1
            << QStringList {QStringLiteral("schema version %1").arg(head - 1),
                            QStringLiteral("audit log head"), migrate};
        QTest::newRow("schema before the log")
            << AccessSchema::migration().version - 1
            << QStringList {QStringLiteral("schema version %1").arg(AccessSchema::migration().version - 1),
                            migrate};
        QTest::newRow("newer schema")
            << Schema::latestVersion() + 1 << QStringList {QStringLiteral("newer SplineCell")};
    }

    void refusalsNameTheFile()
    {
        QFETCH(int, version);
        QFETCH(QStringList, message);
        QTemporaryDir dir;
        const QString path = QFileInfo(dir.filePath(QStringLiteral("audit.db"))).absoluteFilePath();
        if (version > Schema::latestVersion())
            QVERIFY(sc::tests::makeFutureSchemaFile(path, version));
        else if (version > 0)
            QVERIFY(sc::tests::makeSchemaFile(path, version));
        const QByteArray before = sc::tests::fileDigest(path);
        const QStringList entries = sc::tests::folderEntries(path);

        AuditReader reader;
        QSignalSpy loaded(&reader, &AuditReader::loaded);
        QSignalSpy failed(&reader, &AuditReader::failed);
        reader.load(path, 100);
        QCOMPARE(loaded.size(), 0);
        QCOMPARE(failed.size(), 1);
        const QString text = failed.first().first().toString();
        QVERIFY2(text.contains(path), qPrintable(text));
        for (const QString &part : message)
            QVERIFY2(text.contains(part), qPrintable(text));
        QCOMPARE(sc::tests::fileDigest(path), before);
        QCOMPARE(sc::tests::folderEntries(path), entries);
    }
};

QTEST_GUILESS_MAIN(TestAuditReader)
#include "tst_auditreader.moc"
