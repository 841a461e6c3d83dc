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
#include <QUrl>

#include <atomic>

namespace sc::core::storage {

using calibration::makeError;

namespace {

constexpr char kSqliteMagic[] = "SQLite format 3"; // followed by a NUL: 16 bytes in all
constexpr int kSqliteMagicBytes = 16;
// The header's write and read format versions (offsets 18 and 19) are 2 in WAL mode, 1 otherwise.
constexpr int kHeaderBytes = 20;
constexpr int kWriteFormatOffset = 18;
constexpr char kWalFormat = 2;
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

/// Checks an open connection to @p path for everything that must hold before it is used:
/// intact, SplineCell's, not from a newer schema. Returns the file's schema version.
Expected<int> checkOpened(QSqlDatabase &db, const QString &path, Database::Integrity integrity, int latest)
{
    auto check = runIntegrityCheck(db, integrity);
    if (!check)
        return makeError(check.error().message, path);
    if (*check != QLatin1String("ok"))
        return makeError(QStringLiteral("is corrupt (integrity check: %1); refusing to use it — "
                                        "restore a backup")
                             .arg(*check),
                         path);
    const QStringList tables = db.tables(QSql::Tables);
    if (!tables.isEmpty() && !tables.contains(QStringLiteral("schema_version")))
        return makeError(QStringLiteral("is an SQLite database but not a SplineCell one "
                                        "(no schema_version table); refusing to change it"),
                         path);
    auto version = Migrator::currentVersion(db);
    if (!version)
        return makeError(version.error().message, path);
    if (*version > latest)
        return makeError(QStringLiteral("was written by a newer SplineCell (schema version %1; "
                                        "this build knows up to %2); refusing to open it")
                             .arg(*version)
                             .arg(latest),
                         path);
    return *version;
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
        } else if (auto version = checkOpened(db, path, options.integrity, latest); !version) {
            result = version.error();
        }
    }
    dropConnection(name);
    return result;
}

/// Opens @p db on @p path so that nothing is written to the file or created beside it. A file
/// with no -wal or -journal beside it holds every committed transaction itself, and immutable=1
/// keeps SQLite from creating -wal and -shm files to read it in WAL mode (a plain read-only
/// connection would, and leave them behind). With one beside it, its content is part of the
/// data: SQLite reads it as usual, through the writer's -shm index.
bool openReadOnlyConnection(QSqlDatabase &db, const QString &path, int busyTimeoutMs)
{
    const bool beside = QFileInfo::exists(path + QStringLiteral("-wal"))
        || QFileInfo::exists(path + QStringLiteral("-journal"));
    QUrl uri = QUrl::fromLocalFile(path);
    uri.setQuery(beside ? QStringLiteral("mode=ro") : QStringLiteral("mode=ro&immutable=1"));
    db.setDatabaseName(uri.toString(QUrl::FullyEncoded));
    db.setConnectOptions(
        QStringLiteral("QSQLITE_OPEN_READONLY;QSQLITE_OPEN_URI;QSQLITE_BUSY_TIMEOUT=%1").arg(busyTimeoutMs));
    return db.open();
}

Expected<void> exec(QSqlDatabase &db, const QString &sql)
{
    QSqlQuery q(db);
    if (!q.exec(sql))
        return makeError(explain(q.lastError()), db.databaseName());
    return {};
}

} // namespace

QString Database::upgradeHint(const QString &path)
{
    return QStringLiteral("`splinecell-cli db migrate --db %1` upgrades it (this changes the file: work on a "
                          "copy if it must stay as it is)")
        .arg(path);
}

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

    QByteArray header;
    if (fi.exists()) {
        if (!fi.isFile())
            return makeError(QStringLiteral("is not a regular file"), path);
        QFile file(path);
        if (!file.open(QIODevice::ReadOnly))
            return makeError(QStringLiteral("cannot be read: ") + file.errorString(), path);
        header = file.read(kHeaderBytes);
        file.close();
        if (fi.size() > 0) {
            if (header.left(kSqliteMagicBytes) != QByteArray(kSqliteMagic, kSqliteMagicBytes))
                return makeError(QStringLiteral("is not an SQLite database (its first bytes are not the "
                                                "SQLite header); refusing to open or overwrite it"),
                                 path);
            // A read-only open makes the same checks on its own connection.
            if (auto ok = options.readOnly ? Expected<void> {} : preflight(path, options, latest); !ok)
                return ok.error();
        }
        if (options.readOnly)
            return openReadOnly(path, options, latest, header);
        if (!fi.isWritable())
            return makeError(QStringLiteral("is read-only; SplineCell needs to write to its database"), path);
    } else {
        if (options.readOnly)
            return makeError(QStringLiteral("does not exist (opened read-only, so nothing was created: check "
                                            "the path)"),
                             path);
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

Expected<std::unique_ptr<Database>> Database::openReadOnly(const QString &path, const Options &options,
                                                           int latest, const QByteArray &header)
{
    std::unique_ptr<Database> database(new Database(path, uniqueConnectionName()));
    database->m_readOnly = true;
    database->m_fileJournalMode
        = header.size() > kWriteFormatOffset && header.at(kWriteFormatOffset) == kWalFormat
        ? QStringLiteral("wal")
        : QStringLiteral("delete");
    QSqlDatabase db = QSqlDatabase::addDatabase(QStringLiteral("QSQLITE"), database->m_connectionName);
    if (!openReadOnlyConnection(db, path, options.busyTimeoutMs))
        return makeError(QStringLiteral("cannot open read-only: ") + explain(db.lastError()), path);
    auto version = checkOpened(db, path, options.integrity, latest);
    if (!version)
        return version.error();
    if (*version < options.requiredSchemaVersion)
        return makeError(
            QStringLiteral("has schema version %1, older than this SplineCell's %2: it has no %3 yet "
                           "(added in schema version %4). It was opened read-only and left as it "
                           "was; %5, then try again")
                .arg(*version)
                .arg(latest)
                .arg(options.requiredFor.isEmpty() ? QStringLiteral("tables for this") : options.requiredFor)
                .arg(options.requiredSchemaVersion)
                .arg(upgradeHint(path)),
            path);
    database->m_schemaVersion = *version;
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
    if (m_readOnly)
        out.journalMode = m_fileJournalMode;
    else if (q.exec(QStringLiteral("PRAGMA journal_mode")) && q.next())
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
    if (m_readOnly)
        return makeError(QStringLiteral("is open read-only here: nothing can be written to it"), m_path);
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
