#include "core/storage/Database.h"
#include "core/storage/Schema.h"

#include "tests/support/SchemaFiles.h"

#include <QFile>
#include <QFileInfo>
#include <QSqlQuery>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

using sc::core::storage::Database;
using sc::core::storage::Schema;

/// @brief Database::Options::readOnly: the file and its folder are left as they were, whatever
/// the file's schema and journal; what a writer has not checkpointed yet is still read.
class TestReadOnlyDatabase : public QObject
{
    Q_OBJECT

private:
    static Database::Options readOnly(int required = 0)
    {
        Database::Options o;
        o.readOnly = true;
        o.requiredSchemaVersion = required;
        o.requiredFor = QStringLiteral("widgets table");
        return o;
    }

private Q_SLOTS:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void opensAsTheFileIs_data()
    {
        QTest::addColumn<int>("version");
        QTest::addColumn<bool>("wal");
        QTest::newRow("current, WAL") << Schema::latestVersion() << true;
        QTest::newRow("current, rollback journal") << Schema::latestVersion() << false;
        QTest::newRow("schema 2, WAL") << 2 << true;
        QTest::newRow("schema 4, rollback journal") << 4 << false;
    }

    void opensAsTheFileIs()
    {
        QFETCH(int, version);
        QFETCH(bool, wal);
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("r.db"));
        QVERIFY(sc::tests::makeSchemaFile(path, version, wal));
        const QByteArray before = sc::tests::fileDigest(path);
        const QStringList entries = sc::tests::folderEntries(path);
        {
            auto db = Database::open(path, readOnly());
            QVERIFY2(db, qPrintable(db ? QString() : db.error().toString()));
            QVERIFY((*db)->isReadOnly());
            QCOMPARE((*db)->schemaVersion(), version);
            QCOMPARE((*db)->migrationsApplied(), 0);
            auto info = (*db)->info(Database::Integrity::Full);
            QVERIFY(info && info->integrityOk);
            QCOMPARE(info->journalMode, wal ? QStringLiteral("wal") : QStringLiteral("delete"));
            QSqlQuery q((*db)->connection());
            QVERIFY(q.exec(QStringLiteral("SELECT COUNT(*) FROM schema_version")) && q.next());
            QCOMPARE(q.value(0).toInt(), version);
            // Writing is refused by the store layer's one way in, and by SQLite underneath.
            auto t = (*db)->transaction([](QSqlDatabase &) -> sc::calibration::Expected<void> { return {}; });
            QVERIFY(!t);
            QVERIFY2(t.error().toString().contains(QFileInfo(path).absoluteFilePath()),
                     qPrintable(t.error().toString()));
            QVERIFY(!q.exec(QStringLiteral("INSERT INTO meta (key, value) VALUES ('x', 'y')")));
            QCOMPARE(sc::tests::folderEntries(path), entries); // nothing beside it while open
        }
        QCOMPARE(sc::tests::fileDigest(path), before);
        QCOMPARE(sc::tests::folderEntries(path), entries);
    }

    void readsWhatAWriterHasNotCheckpointed()
    {
        // The app has the file open and has committed a row still in its -wal: an inspection
        // must see it (an immutable open would not), and must not change the file.
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("live.db"));
        auto writer = Database::open(path);
        QVERIFY(writer);
        QSqlQuery w((*writer)->connection());
        QVERIFY(w.exec(QStringLiteral("PRAGMA wal_autocheckpoint = 0")));
        QVERIFY(w.exec(QStringLiteral("INSERT INTO meta (key, value) VALUES ('seen', 'yes')")));
        QVERIFY(QFileInfo::exists(path + QStringLiteral("-wal")));
        const QByteArray before = sc::tests::fileDigest(path);
        {
            auto reader = Database::open(path, readOnly());
            QVERIFY2(reader, qPrintable(reader ? QString() : reader.error().toString()));
            QSqlQuery q((*reader)->connection());
            QVERIFY(q.exec(QStringLiteral("SELECT value FROM meta WHERE key = 'seen'")));
            QVERIFY(q.next());
            QCOMPARE(q.value(0).toString(), QStringLiteral("yes"));
        }
        QCOMPARE(sc::tests::fileDigest(path), before);
    }

    void opensAFileItMayNotWrite()
    {
        // An auditor's copy, or a file on read-only media: reading needs no write permission.
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("copy.db"));
        QVERIFY(sc::tests::makeSchemaFile(path, Schema::latestVersion()));
        QVERIFY(QFile::setPermissions(path, QFileDevice::ReadOwner | QFileDevice::ReadGroup));
        auto db = Database::open(path, readOnly());
        QVERIFY2(db, qPrintable(db ? QString() : db.error().toString()));
        QCOMPARE((*db)->schemaVersion(), Schema::latestVersion());
    }

    void refusalsNameTheFile_data()
    {
        QTest::addColumn<int>("version"); ///< -1: no file; 0: an empty file
        QTest::addColumn<int>("required");
        QTest::addColumn<QStringList>("message");
        QTest::newRow("missing") << -1 << 0 << QStringList {QStringLiteral("does not exist")};
        QTest::newRow("older than needed")
            << 3 << 5
            << QStringList {QStringLiteral("schema version 3"), QStringLiteral("no widgets table"),
                            QStringLiteral("added in schema version 5"), QStringLiteral("db migrate --db")};
        QTest::newRow("empty file, something needed")
            << 0 << 1 << QStringList {QStringLiteral("schema version 0"), QStringLiteral("db migrate")};
        QTest::newRow("newer") << Schema::latestVersion() + 3 << 0
                               << QStringList {
                                      QStringLiteral("newer SplineCell"),
                                      QStringLiteral("schema version %1").arg(Schema::latestVersion() + 3)};
    }

    void refusalsNameTheFile()
    {
        QFETCH(int, version);
        QFETCH(int, required);
        QFETCH(QStringList, message);
        QTemporaryDir dir;
        const QString path = QFileInfo(dir.filePath(QStringLiteral("r.db"))).absoluteFilePath();
        if (version == 0)
            QVERIFY(QFile(path).open(QIODevice::WriteOnly));
        else if (version > Schema::latestVersion())
            QVERIFY(sc::tests::makeFutureSchemaFile(path, version));
        else if (version > 0)
            QVERIFY(sc::tests::makeSchemaFile(path, version));
        const QByteArray before = sc::tests::fileDigest(path);
        const QStringList entries = sc::tests::folderEntries(path);
        auto db = Database::open(path, readOnly(required));
        QVERIFY(!db);
        const QString text = db.error().toString();
        QVERIFY2(text.startsWith(path + QStringLiteral(": ")), qPrintable(text));
        for (const QString &part : message)
            QVERIFY2(text.contains(part), qPrintable(text));
        QCOMPARE(sc::tests::fileDigest(path), before);
        QCOMPARE(sc::tests::folderEntries(path), entries);
    }
};

QTEST_GUILESS_MAIN(TestReadOnlyDatabase)
#include "tst_readonlydatabase.moc"
