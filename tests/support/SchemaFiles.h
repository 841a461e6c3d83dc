#pragma once

// Database files as older SplineCells left them, for the tests of commands that only read: a
// real file at any schema version, its digest, and what lies beside it.

#include "core/storage/Database.h"
#include "core/storage/Schema.h"

#include <QCryptographicHash>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QSqlDatabase>
#include <QSqlQuery>
#include <QStringList>

#include <vector>

namespace sc::tests {

/// @brief Makes @p path at schema version @p version the way that SplineCell made it: the first
/// @p version migrations of Schema::migrations(), in WAL mode, closed cleanly (no -wal left).
/// With @p wal false the file is then switched to a rollback journal, as a file copied by a tool
/// that does so, or made before WAL. Returns false when it could not be made.
inline bool makeSchemaFile(const QString &path, int version, bool wal = true)
{
    const auto &all = core::storage::Schema::migrations();
    const std::vector<core::storage::Migration> prefix(all.begin(), all.begin() + version);
    core::storage::Database::Options options;
    options.migrations = &prefix;
    {
        auto db = core::storage::Database::open(path, options);
        if (!db)
            return false;
        if (!wal) {
            QSqlQuery q((*db)->connection());
            if (!q.exec(QStringLiteral("PRAGMA journal_mode = DELETE")))
                return false;
        }
    }
    return QFileInfo::exists(path) && !QFileInfo::exists(path + QStringLiteral("-wal"));
}

/// @brief A valid SplineCell file whose schema_version says @p version (newer than any build).
inline bool makeFutureSchemaFile(const QString &path, int version)
{
    const QString name = QStringLiteral("future-schema-maker");
    bool ok = false;
    {
        QSqlDatabase db = QSqlDatabase::addDatabase(QStringLiteral("QSQLITE"), name);
        db.setDatabaseName(path);
        QSqlQuery q(db);
        ok = db.open()
            && q.exec(QStringLiteral(
                "CREATE TABLE schema_version (version INTEGER PRIMARY KEY, name TEXT, applied_at TEXT)"))
            && q.exec(QStringLiteral("INSERT INTO schema_version VALUES (%1, 'future', 'x')").arg(version));
        q.finish();
        db.close();
    }
    QSqlDatabase::removeDatabase(name);
    return ok;
}

/// @brief SHA-256 of the file's bytes (empty when it cannot be read).
inline QByteArray fileDigest(const QString &path)
{
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        return {};
    return QCryptographicHash::hash(f.readAll(), QCryptographicHash::Sha256).toHex();
}

/// @brief Every file in @p path's folder, sorted: a -wal, -shm or -journal that appeared shows.
inline QStringList folderEntries(const QString &path)
{
    return QFileInfo(path).absoluteDir().entryList(QDir::Files | QDir::Hidden, QDir::Name);
}

} // namespace sc::tests
