#include "core/storage/Database.h"
#include "core/storage/Migrator.h"
#include "core/storage/Schema.h"

#include <QCryptographicHash>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QRandomGenerator>
#include <QSqlError>
#include <QSqlQuery>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>
#include <QThread>

#include <unistd.h>

using sc::core::storage::Database;
using sc::core::storage::Migration;
using sc::core::storage::Migrator;
using sc::core::storage::Schema;

namespace {

QByteArray digest(const QString &path)
{
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        return {};
    return QCryptographicHash::hash(f.readAll(), QCryptographicHash::Sha256);
}

void writeBytes(const QString &path, const QByteArray &bytes)
{
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly));
    QCOMPARE(f.write(bytes), bytes.size());
}

std::vector<Migration> testMigrations(int count)
{
    std::vector<Migration> m;
    for (int v = 1; v <= count; ++v)
        m.push_back({v,
                     QStringLiteral("step%1").arg(v),
                     {QStringLiteral("CREATE TABLE t%1 (id INTEGER PRIMARY KEY, created_in INTEGER)").arg(v),
                      QStringLiteral("INSERT INTO t%1 (created_in) VALUES (%1)").arg(v)}});
    return m;
}

/// Makes a valid SplineCell database with schema version @p version by hand.
void makeDatabaseWithVersion(const QString &path, int version)
{
    const QString name = QStringLiteral("maker");
    {
        QSqlDatabase db = QSqlDatabase::addDatabase(QStringLiteral("QSQLITE"), name);
        db.setDatabaseName(path);
        QVERIFY(db.open());
        QSqlQuery q(db);
        QVERIFY(q.exec(QStringLiteral(
            "CREATE TABLE schema_version (version INTEGER PRIMARY KEY, name TEXT, applied_at TEXT)")));
        QVERIFY(q.exec(QStringLiteral("INSERT INTO schema_version VALUES (%1, 'future', 'x')").arg(version)));
        db.close();
    }
    QSqlDatabase::removeDatabase(name);
}

} // namespace

/// @brief Database: creation, migrations, and refusal of files that must not be touched.
class TestDatabase : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void createsAndMigrates()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("sub/folder/cell.db"));
        auto db = Database::open(path);
        QVERIFY2(db, qPrintable(db ? QString() : db.error().toString()));
        QCOMPARE((*db)->schemaVersion(), Schema::latestVersion());
        QCOMPARE((*db)->migrationsApplied(), int(Schema::migrations().size()));
        QVERIFY(QFile::exists(path));

        auto info = (*db)->info(Database::Integrity::Full);
        QVERIFY(info);
        QCOMPARE(info->journalMode, QStringLiteral("wal"));
        QVERIFY(info->integrityOk);

        QSqlQuery q((*db)->connection());
        QVERIFY(q.exec(QStringLiteral("PRAGMA foreign_keys")) && q.next());
        QCOMPARE(q.value(0).toInt(), 1);
    }

    void migrationsRunInOrderAndAreIdempotent()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("m.db"));
        const auto two = testMigrations(2);
        const auto four = testMigrations(4);
        Database::Options options;
        options.migrations = &two;
        {
            auto db = Database::open(path, options);
            QVERIFY(db);
            QCOMPARE((*db)->migrationsApplied(), 2);
            QCOMPARE((*db)->schemaVersion(), 2);
        }
        {
            auto again = Database::open(path, options);
            QVERIFY(again);
            QCOMPARE((*again)->migrationsApplied(), 0); // idempotent
        }
        options.migrations = &four;
        auto db = Database::open(path, options);
        QVERIFY(db);
        QCOMPARE((*db)->migrationsApplied(), 2); // only 3 and 4
        QSqlQuery q((*db)->connection());
        QVERIFY(q.exec(QStringLiteral("SELECT version FROM schema_version ORDER BY applied_at, version")));
        QList<int> versions;
        while (q.next())
            versions << q.value(0).toInt();
        QCOMPARE(versions, (QList<int> {1, 2, 3, 4}));
        for (int v = 1; v <= 4; ++v) {
            QVERIFY(q.exec(QStringLiteral("SELECT COUNT(*) FROM t%1").arg(v)) && q.next());
            QCOMPARE(q.value(0).toInt(), 1); // each migration's statements ran exactly once
        }
    }

    void outOfOrderMigrationListIsRefused()
    {
        QTemporaryDir dir;
        std::vector<Migration> bad = testMigrations(3);
        std::swap(bad[1], bad[2]);
        Database::Options options;
        options.migrations = &bad;
        auto db = Database::open(dir.filePath(QStringLiteral("o.db")), options);
        QVERIFY(!db);
        QVERIFY2(db.error().message.contains(QStringLiteral("out of order")), qPrintable(db.error().message));
    }

    void failingMigrationRollsBack()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("f.db"));
        std::vector<Migration> m = testMigrations(1);
        m.push_back({2,
                     QStringLiteral("broken"),
                     {QStringLiteral("CREATE TABLE half (id INTEGER)"), QStringLiteral("THIS IS NOT SQL")}});
        Database::Options options;
        options.migrations = &m;
        auto db = Database::open(path, options);
        QVERIFY(!db);
        QVERIFY(db.error().message.contains(QStringLiteral("migration 2")));
        QVERIFY(db.error().toString().contains(path));

        const auto good = testMigrations(1);
        options.migrations = &good;
        auto reopened = Database::open(path, options);
        QVERIFY(reopened);
        QCOMPARE((*reopened)->schemaVersion(), 1);
        QVERIFY(!(*reopened)->connection().tables().contains(QStringLiteral("half")));
    }

    void badFilesAreRefusedAndLeftUnchanged_data()
    {
        QTest::addColumn<QString>("kind");
        QTest::addColumn<QString>("expected");
        QTest::newRow("random bytes") << "random"
                                      << "not an SQLite database";
        QTest::newRow("text file") << "text"
                                   << "not an SQLite database";
        QTest::newRow("corrupt pages") << "corrupt"
                                       << "corrupt";
        QTest::newRow("newer schema") << "newer"
                                      << "newer SplineCell";
        QTest::newRow("foreign sqlite") << "foreign"
                                        << "not a SplineCell one";
        QTest::newRow("directory") << "directory"
                                   << "not a regular file";
    }

    void badFilesAreRefusedAndLeftUnchanged()
    {
        QFETCH(QString, kind);
        QFETCH(QString, expected);
        QTemporaryDir dir;
        QString path = dir.filePath(QStringLiteral("bad.db"));

        if (kind == QLatin1String("random")) {
            QByteArray bytes(64 * 1024, '\0');
            QRandomGenerator gen(1234);
            for (char &c : bytes)
                c = char(gen.bounded(256));
            writeBytes(path, bytes);
        } else if (kind == QLatin1String("text")) {
            writeBytes(path, "this is a shopping list, not a database\n");
        } else if (kind == QLatin1String("corrupt")) {
            {
                auto db = Database::open(path);
                QVERIFY(db);
                QSqlQuery q((*db)->connection());
                QVERIFY(q.exec(QStringLiteral("CREATE TABLE filler (id INTEGER PRIMARY KEY, payload TEXT)")));
                for (int i = 0; i < 400; ++i)
                    QVERIFY(q.exec(QStringLiteral("INSERT INTO filler (payload) VALUES ('%1')")
                                       .arg(QString(200, QLatin1Char('x')))));
                QVERIFY(q.exec(QStringLiteral("CREATE INDEX filler_payload ON filler(payload)")));
                QVERIFY(q.exec(QStringLiteral("PRAGMA wal_checkpoint(TRUNCATE)")));
            }
            QFile f(path);
            QVERIFY(f.open(QIODevice::ReadWrite));
            const qint64 size = f.size();
            QVERIFY(size > 20 * 4096);
            // Scribble over pages in the middle of the file (keeps the header intact).
            for (qint64 page = 3; page < size / 4096 - 1; page += 4) {
                f.seek(page * 4096 + 17);
                f.write(QByteArray(1500, '\x5a'));
            }
            f.close();
        } else if (kind == QLatin1String("newer")) {
            makeDatabaseWithVersion(path, Schema::latestVersion() + 7);
        } else if (kind == QLatin1String("foreign")) {
            const QString name = QStringLiteral("foreign");
            {
                QSqlDatabase db = QSqlDatabase::addDatabase(QStringLiteral("QSQLITE"), name);
                db.setDatabaseName(path);
                QVERIFY(db.open());
                QSqlQuery q(db);
                QVERIFY(q.exec(QStringLiteral("CREATE TABLE recipes (name TEXT)")));
                db.close();
            }
            QSqlDatabase::removeDatabase(name);
        } else if (kind == QLatin1String("directory")) {
            QVERIFY(QDir(dir.path()).mkdir(QStringLiteral("bad.db")));
        }

        const QByteArray before = digest(path);
        const QStringList filesBefore = QDir(dir.path()).entryList(QDir::Files);
        auto db = Database::open(path);
        QVERIFY(!db);
        const QString message = db.error().toString();
        QVERIFY2(message.contains(expected), qPrintable(message));
        QVERIFY2(message.contains(QFileInfo(path).absoluteFilePath()), qPrintable(message));
        QCOMPARE(digest(path), before);
        for (const QString &f : filesBefore)
            QVERIFY(QFile::exists(dir.filePath(f)));
    }

    void lockedDatabaseIsRefused()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("locked.db"));
        {
            auto db = Database::open(path);
            QVERIFY(db);
        }
        const QString name = QStringLiteral("other-program");
        {
            QSqlDatabase other = QSqlDatabase::addDatabase(QStringLiteral("QSQLITE"), name);
            other.setDatabaseName(path);
            QVERIFY(other.open());
            QSqlQuery q(other);
            QVERIFY2(q.exec(QStringLiteral("BEGIN EXCLUSIVE")), qPrintable(q.lastError().text()));

            Database::Options options;
            options.busyTimeoutMs = 50;
            auto db = Database::open(path, options);
            QVERIFY(!db);
            QVERIFY2(db.error().toString().contains(QStringLiteral("locked")),
                     qPrintable(db.error().toString()));
            QVERIFY(db.error().toString().contains(path));
            QVERIFY(q.exec(QStringLiteral("ROLLBACK")));
            other.close();
        }
        QSqlDatabase::removeDatabase(name);
        auto db = Database::open(path);
        QVERIFY(db); // usable again once the other program lets go
    }

    void missingFileWithoutCreateIsRefused()
    {
        QTemporaryDir dir;
        Database::Options options;
        options.create = false;
        const QString path = dir.filePath(QStringLiteral("absent.db"));
        auto db = Database::open(path, options);
        QVERIFY(!db);
        QVERIFY(db.error().toString().contains(QStringLiteral("does not exist")));
        QVERIFY(!QFile::exists(path));
    }

    void unreadableFileIsRefused()
    {
        if (::geteuid() == 0)
            QSKIP("running as root: file permissions do not stop root from reading");
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("secret.db"));
        {
            auto db = Database::open(path);
            QVERIFY(db);
        }
        QFile::setPermissions(path, QFileDevice::Permissions());
        auto db = Database::open(path);
        QVERIFY(!db);
        QVERIFY(db.error().toString().contains(QStringLiteral("cannot be read")));
    }

    void oneConnectionPerThread()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("threads.db"));
        auto main = Database::open(path);
        QVERIFY(main);
        QString otherName;
        int otherVersion = -1;
        QThread *thread = QThread::create([&] {
            auto db = Database::open(path);
            if (db) {
                otherName = (*db)->connectionName();
                otherVersion = (*db)->schemaVersion();
            }
        });
        thread->start();
        QVERIFY(thread->wait(10000));
        delete thread;
        QCOMPARE(otherVersion, Schema::latestVersion());
        QVERIFY(!otherName.isEmpty());
        QVERIFY(otherName != (*main)->connectionName());
        QVERIFY(!QSqlDatabase::contains(otherName)); // removed with its Database
    }

    void transactionCommitsOrRollsBack()
    {
        QTemporaryDir dir;
        auto db = Database::open(dir.filePath(QStringLiteral("tx.db")));
        QVERIFY(db);
        QSqlQuery q((*db)->connection());
        QVERIFY(q.exec(QStringLiteral("CREATE TABLE items (v INTEGER)")));
        auto ok = (*db)->transaction([](QSqlDatabase &c) -> sc::calibration::Expected<void> {
            QSqlQuery i(c);
            i.exec(QStringLiteral("INSERT INTO items VALUES (1)"));
            return {};
        });
        QVERIFY(ok);
        auto failed = (*db)->transaction([](QSqlDatabase &c) -> sc::calibration::Expected<void> {
            QSqlQuery i(c);
            i.exec(QStringLiteral("INSERT INTO items VALUES (2)"));
            return sc::calibration::makeError(QStringLiteral("changed my mind"));
        });
        QVERIFY(!failed);
        QVERIFY(q.exec(QStringLiteral("SELECT SUM(v), COUNT(*) FROM items")) && q.next());
        QCOMPARE(q.value(0).toInt(), 1);
        QCOMPARE(q.value(1).toInt(), 1);
    }

    void sizeCountsTheWriteAheadLog()
    {
        // Committed transactions sit in the -wal file until a checkpoint: the reported size
        // must include them, or a busy database reads as a few KiB.
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("wal.db"));
        auto db = Database::open(path);
        QVERIFY(db);
        QSqlQuery q((*db)->connection());
        QVERIFY(q.exec(QStringLiteral("CREATE TABLE blobs (b BLOB)")));
        QVERIFY(q.exec(QStringLiteral("INSERT INTO blobs VALUES (zeroblob(200000))")));
        auto info = (*db)->info(Database::Integrity::Quick);
        QVERIFY(info);
        QCOMPARE(info->fileSizeBytes, QFileInfo(path).size());
        QCOMPARE(info->walSizeBytes, QFileInfo(path + QStringLiteral("-wal")).size());
        QVERIFY(info->walSizeBytes > 200000);
    }
};

QTEST_GUILESS_MAIN(TestDatabase)
#include "tst_database.moc"
