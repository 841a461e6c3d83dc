// DatabaseBackup on real SQLite files: the copy holds what was committed when it was taken —
// not a transaction still open on another connection — and passes quick_check; an existing
// target, a missing folder and the database itself are refused, and nothing is left behind
// under the target's name or beside it.
#include "core/storage/Database.h"
#include "core/storage/DatabaseBackup.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QSqlDatabase>
#include <QSqlError>
#include <QSqlQuery>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

using namespace sc::core::storage;

namespace {

int rowsOf(const QString &path, const QString &table)
{
    int n = -1;
    {
        QSqlDatabase db = QSqlDatabase::addDatabase(QStringLiteral("QSQLITE"), QStringLiteral("count"));
        db.setDatabaseName(path);
        db.setConnectOptions(QStringLiteral("QSQLITE_OPEN_READONLY"));
        if (db.open()) {
            QSqlQuery q(db);
            if (q.exec(QStringLiteral("SELECT COUNT(*) FROM ") + table) && q.next())
                n = q.value(0).toInt();
        }
    }
    QSqlDatabase::removeDatabase(QStringLiteral("count"));
    return n;
}

bool insertMeta(Database &db, const QString &key)
{
    auto ok = db.transaction([&](QSqlDatabase &c) -> sc::calibration::Expected<void> {
        QSqlQuery q(c);
        q.prepare(QStringLiteral("INSERT INTO meta(key, value) VALUES (?, 'x')"));
        q.addBindValue(key);
        if (!q.exec())
            return sc::calibration::makeError(q.lastError().text());
        return {};
    });
    return static_cast<bool>(ok);
}

} // namespace

class TstDatabaseBackup : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void copiesWhatIsCommitted()
    {
        QTemporaryDir dir;
        auto db = Database::open(dir.filePath(QStringLiteral("cell.db")));
        QVERIFY(db);
        const int before = rowsOf((*db)->path(), QStringLiteral("meta"));
        QVERIFY(before >= 0);
        QVERIFY(insertMeta(**db, QStringLiteral("committed")));

        // Another connection holds a write transaction open: its row is not in the copy.
        auto writer = Database::open((*db)->path());
        QVERIFY(writer);
        QSqlDatabase w = (*writer)->connection();
        QVERIFY(w.transaction());
        QSqlQuery q(w);
        QVERIFY(q.exec(QStringLiteral("INSERT INTO meta(key, value) VALUES ('uncommitted', 'x')")));

        const QString target = dir.filePath(QStringLiteral("backup.db"));
        const auto written = DatabaseBackup::write(**db, target);
        QVERIFY2(written, qPrintable(written ? QString() : written.error().toString()));
        QVERIFY(w.rollback());
        QCOMPARE(written->path, QFileInfo(target).absoluteFilePath());
        QCOMPARE(written->sizeBytes, QFileInfo(target).size());
        QVERIFY(written->schemaVersion > 0);
        QCOMPARE(rowsOf(target, QStringLiteral("meta")), before + 1);
        QCOMPARE(QDir(dir.path()).entryList({QStringLiteral("backup.db*")}, QDir::Files),
                 QStringList {QStringLiteral("backup.db")});
    }

    void refuses_data()
    {
        QTest::addColumn<QString>("target"); // relative to the scratch folder; "@" = the database
        QTest::addColumn<QString>("says");
        QTest::newRow("existing file") << "taken.db"
                                       << "already exists";
        QTest::newRow("missing folder") << "no/such/folder/b.db"
                                        << "folder does not exist";
        QTest::newRow("the database itself") << "@"
                                             << "already exists";
    }
    void refuses()
    {
        QFETCH(QString, target);
        QFETCH(QString, says);
        QTemporaryDir dir;
        auto db = Database::open(dir.filePath(QStringLiteral("cell.db")));
        QVERIFY(db);
        QFile taken(dir.filePath(QStringLiteral("taken.db")));
        QVERIFY(taken.open(QIODevice::WriteOnly));
        taken.write("not a database, and not to be overwritten");
        taken.close();
        const QString path = target == QLatin1String("@") ? (*db)->path() : dir.filePath(target);
        const QStringList filesBefore = QDir(dir.path()).entryList(QDir::Files);
        const auto written = DatabaseBackup::write(**db, path);
        QVERIFY(!written);
        QCOMPARE(written.error().file, QFileInfo(path).absoluteFilePath());
        QVERIFY2(written.error().message.contains(says), qPrintable(written.error().toString()));
        QVERIFY(taken.open(QIODevice::ReadOnly));
        QCOMPARE(taken.readAll(), QByteArray("not a database, and not to be overwritten"));
        const QStringList filesAfter = QDir(dir.path()).entryList(QDir::Files);
        for (const QString &f : filesAfter)
            QVERIFY2(!f.contains(QStringLiteral(".partial-")), qPrintable(f));
    }
};

QTEST_GUILESS_MAIN(TstDatabaseBackup)
#include "tst_databasebackup.moc"
