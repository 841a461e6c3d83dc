#include "core/storage/Database.h"

#include "core/storage/Migrator.h"
#include "core/storage/Schema.h"

#include "splinecell/Version.h"

#include <QDateTime>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QSqlError>
#include <QSqlQuery>
#include <QStandardPaths>
#include <QThread>

#include <atomic>

namespace sc::core::storage {

using calibration::makeError;

namespace {

constexpr char kSqliteMagic[] = "SQLite format 3"; // followed by a NUL: 16 bytes in all
constexpr int kSqliteNotADb = 26;
constexpr int kSqliteCorrupt = 11;
constexpr int kSqliteBusy = 5;
constexpr int kSqliteLocked = 6;

QString uniqueConnectionName()
{
    static std::atomic<quint64> counter {0};
    return QStringLiteral("splinecell-%1-%2")
        .arg(reinterpret_cast<quintptr>(QThread::currentThreadId()))
        .arg(++counter);
}

/// A message for a driver error that says what it means for the file.
QString explain(const QSqlError &error)
{
    bool ok = false;
    const int code = error.nativeErrorCode().toInt(&ok);
    if (ok && (code == kSqliteBusy || code == kSqliteLocked))
        return QStringLiteral("is locked by another program (%1); close it and try again").arg(error.text());
    if (ok && code == kSqliteNotADb)
        return QStringLiteral("is not an SQLite database (%1)").arg(error.text());
    if (ok && code == kSqliteCorrupt)
        return QStringLiteral("is corrupt (%1)").arg(error.text());
    return error.text();
}

/// "ok", or the first problem the integrity check reports; an error when the check cannot run.
Expected<QString> runIntegrityCheck(QSqlDatabase &db, Database::Integrity integrity)
{
    QSqlQuery q(db);
    const QString sql = integrity == Database::Integrity::Full ? QStringLiteral("PRAGMA integrity_check")
                                                               : QStringLiteral("PRAGMA quick_check");
    if (!q.exec(sql))
        return makeError(explain(q.lastError()), db.databaseName());
    if (!q.next())
        return makeError(QStringLiteral("integrity check returned nothing"), db.databaseName());
    const QString result = q.value(0).toString();
    q.finish();
    return result;
}

/// Removes a connection once every QSqlDatabase handle to it is gone.
void dropConnection(const QString &name)
{
    {
        QSqlDatabase db = QSqlDatabase::database(name, false);
        if (db.isOpen())
            db.close();
    }
    QSqlDatabase::removeDatabase(name);
}

/// Opens @p path read-only and checks everything that must hold before anything is written.
Expected<void> preflight(const QString &path, const Database::Options &options, int latest)
{
    const QString name = uniqueConnectionName();
    Expected<void> result;
    {
        QSqlDatabase db = QSqlDatabase::addDatabase(QStringLiteral("QSQLITE"), name);
        db.setDatabaseName(path);
        db.setConnectOptions(
            QStringLiteral("QSQLITE_OPEN_READONLY;QSQLITE_BUSY_TIMEOUT=%1").arg(options.busyTimeoutMs));
        if (!db.open()) {
            result = makeError(QStringLiteral("cannot open: ") + explain(db.lastError()), path);
        } else if (auto check = runIntegrityCheck(db, options.integrity); !check) {
            result = makeError(check.error().message, path);
        } else if (*check != QLatin1String("ok")) {
            result = makeError(QStringLiteral("is corrupt (integrity check: %1); refusing to use it — "
                                              "restore a backup")
                                   .arg(*check),
                               path);
        } else {
            const QStringList tables = db.tables(QSql::Tables);
            if (!tables.isEmpty() && !tables.contains(QStringLiteral("schema_version"))) {
                result = makeError(QStringLiteral("is an SQLite database but not a SplineCell one "
                                                  "(no schema_version table); refusing to change it"),
                                   path);
            } else if (auto version = Migrator::currentVersion(db); !version) {
                result = makeError(version.error().message, path);
            } else if (*version > latest) {
                result = makeError(QStringLiteral("was written by a newer SplineCell (schema version %1; "
                                                  "this build knows up to %2); refusing to open it")
                                       .arg(*version)
                                       .arg(latest),
                                   path);
            }
        }
    }
    dropConnection(name);
    return result;
}

Expected<void> exec(QSqlDatabase &db, const QString &sql)
{
    QSqlQuery q(db);
    if (!q.exec(sql))
        return makeError(explain(q.lastError()), db.databaseName());
    return {};
}

} // namespace

QString Database::defaultPath()
{
    return QDir(QStandardPaths::writableLocation(QStandardPaths::AppDataLocation))
        .filePath(QStringLiteral("splinecell.db"));
}

Database::Database(QString path, QString connectionName)
    : m_path(std::move(path))
    , m_connectionName(std::move(connectionName))
{ }

Database::~Database()
{
    dropConnection(m_connectionName);
}

QSqlDatabase Database::connection() const
{
    return QSqlDatabase::database(m_connectionName, false);
}

Expected<std::unique_ptr<Database>> Database::open(const QString &requestedPath, const Options &options)
{
    if (requestedPath.trimmed().isEmpty())
        return makeError(QStringLiteral("no database file given"));
    const QFileInfo fi(requestedPath);
    const QString path = fi.absoluteFilePath();
    const std::vector<Migration> &migrations
        = options.migrations ? *options.migrations : Schema::migrations();
    const int latest = migrations.empty() ? 0 : migrations.back().version;

    if (fi.exists()) {
        if (!fi.isFile())
            return makeError(QStringLiteral("is not a regular file"), path);
        QFile file(path);
        if (!file.open(QIODevice::ReadOnly))
            return makeError(QStringLiteral("cannot be read: ") + file.errorString(), path);
        const QByteArray header = file.read(16);
        file.close();
        if (fi.size() > 0) {
            if (header != QByteArray(kSqliteMagic, 16))
                return makeError(QStringLiteral("is not an SQLite database (its first bytes are not the "
                                                "SQLite header); refusing to open or overwrite it"),
                                 path);
            if (auto ok = preflight(path, options, latest); !ok)
                return ok.error();
        }
        if (!fi.isWritable())
            return makeError(QStringLiteral("is read-only; SplineCell needs to write to its database"), path);
    } else {
        if (!options.create)
            return makeError(QStringLiteral("does not exist"), path);
        if (!QDir().mkpath(fi.absolutePath()))
            return makeError(QStringLiteral("cannot create the folder %1").arg(fi.absolutePath()), path);
    }

    std::unique_ptr<Database> database(new Database(path, uniqueConnectionName()));
    {
        QSqlDatabase db = QSqlDatabase::addDatabase(QStringLiteral("QSQLITE"), database->m_connectionName);
        db.setDatabaseName(path);
        db.setConnectOptions(QStringLiteral("QSQLITE_BUSY_TIMEOUT=%1").arg(options.busyTimeoutMs));
        if (!db.open())
            return makeError(QStringLiteral("cannot open: ") + explain(db.lastError()), path);

        // A writer elsewhere would make every later write fail; find out now, before changing
        // anything.
        if (auto ok = exec(db, QStringLiteral("BEGIN IMMEDIATE")); !ok)
            return makeError(ok.error().message, path);
        if (auto ok = exec(db, QStringLiteral("ROLLBACK")); !ok)
            return makeError(ok.error().message, path);

        // WAL: readers (the GUI) never block the worker's writes. synchronous=NORMAL in WAL mode
        // keeps every committed transaction across a process crash; only power loss can drop
        // the last commits.
        QSqlQuery q(db);
        if (!q.exec(QStringLiteral("PRAGMA journal_mode = WAL")) || !q.next())
            return makeError(QStringLiteral("cannot switch to WAL: ") + explain(q.lastError()), path);
        q.finish();
        for (const char *pragma : {"PRAGMA foreign_keys = ON", "PRAGMA synchronous = NORMAL"}) {
            if (auto ok = exec(db, QString::fromLatin1(pragma)); !ok)
                return makeError(ok.error().message, path);
        }

        auto applied = Migrator::migrate(db, migrations);
        if (!applied)
            return makeError(applied.error().message, path);
        database->m_migrationsApplied = *applied;
        auto version = Migrator::currentVersion(db);
        if (!version)
            return makeError(version.error().message, path);
        database->m_schemaVersion = *version;

        if (db.tables().contains(QStringLiteral("meta"))) {
            q.prepare(
                QStringLiteral("INSERT INTO meta (key, value) VALUES (?, ?) ON CONFLICT (key) DO NOTHING"));
            q.addBindValue(QStringLiteral("created_at"));
            q.addBindValue(QDateTime::currentDateTimeUtc().toString(Qt::ISODate));
            q.exec();
            q.prepare(
                QStringLiteral("INSERT INTO meta (key, value) VALUES (?, ?) ON CONFLICT (key) DO NOTHING"));
            q.addBindValue(QStringLiteral("created_by"));
            q.addBindValue(QStringLiteral("SplineCell ") + QString::fromLatin1(sc::kVersion));
            q.exec();
            q.finish();
        }
    }
    return database;
}

Expected<DatabaseInfo> Database::info(Integrity integrity) const
{
    QSqlDatabase db = connection();
    DatabaseInfo out;
    out.path = m_path;
    out.schemaVersion = m_schemaVersion;
    out.latestSchemaVersion = Schema::latestVersion();
    out.fileSizeBytes = QFileInfo(m_path).size();
    if (const QFileInfo wal(m_path + QStringLiteral("-wal")); wal.exists())
        out.walSizeBytes = wal.size();

    QSqlQuery q(db);
    if (q.exec(QStringLiteral("PRAGMA journal_mode")) && q.next())
        out.journalMode = q.value(0).toString();
    auto check = runIntegrityCheck(db, integrity);
    if (!check)
        return makeError(check.error().message, m_path);
    out.integrityMessage = *check;
    out.integrityOk = *check == QLatin1String("ok");

    QStringList tables = db.tables(QSql::Tables);
    tables.sort();
    for (const QString &table : tables) {
        if (table.startsWith(QLatin1String("sqlite_")))
            continue;
        if (!q.exec(QStringLiteral("SELECT COUNT(*) FROM \"%1\"").arg(table)) || !q.next())
            return makeError(QStringLiteral("cannot count rows of %1: %2").arg(table, q.lastError().text()),
                             m_path);
        out.tableCounts.append({table, q.value(0).toLongLong()});
    }
    return out;
}

Expected<void> Database::transaction(const std::function<Expected<void>(QSqlDatabase &)> &work)
{
    QSqlDatabase db = connection();
    if (!db.transaction())
        return makeError(QStringLiteral("cannot begin a transaction: ") + explain(db.lastError()), m_path);
    Expected<void> result = work(db);
    if (!result) {
        db.rollback();
        return result;
    }
    if (!db.commit()) {
        const QString why = explain(db.lastError());
        db.rollback();
        return makeError(QStringLiteral("cannot commit: ") + why, m_path);
    }
    return {};
}

} // namespace sc::core::storage
