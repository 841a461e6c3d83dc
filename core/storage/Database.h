#pragma once

#include "calibration/Expected.h"
#include "core/storage/DatabaseInfo.h"
#include "core/storage/Migration.h"

#include <QSqlDatabase>
#include <QString>

#include <functional>
#include <memory>
#include <vector>

namespace sc::core::storage {

using calibration::Expected;

/**
 * @brief One thread's connection to SplineCell's SQLite database file.
 *
 * open() refuses — with a message naming the file, and without writing to it — a file that is
 * not readable, not an SQLite file, corrupt (integrity check), locked by another program, from
 * a newer schema, or somebody else's database. Only then does it switch on WAL and foreign
 * keys and run the migrations. Each thread that needs the database opens its own Database; the
 * connection name is unique and the connection is removed when the object dies. A Database must
 * be used and destroyed on the thread that opened it.
 */
class Database
{
public:
    enum class Integrity { Quick, Full };

    struct Options
    {
        bool create = true; ///< create the file (and folders) when missing
        Integrity integrity = Integrity::Quick;
        int busyTimeoutMs = 2000; ///< how long to wait for another writer
        const std::vector<Migration> *migrations = nullptr; ///< nullptr: Schema::migrations()
    };

    /// The default file: `<AppDataLocation>/splinecell.db`.
    static QString defaultPath();

    /// Opens @p path (creating it when Options::create allows), checks it and migrates it to the
    /// last of its migrations; every refusal above is an error naming the file. Call it on the
    /// thread that will use the Database.
    static Expected<std::unique_ptr<Database>> open(const QString &path, const Options &options);
    /// open() with the default Options: create when missing, quick integrity check.
    static Expected<std::unique_ptr<Database>> open(const QString &path) { return open(path, Options {}); }

    ~Database();
    Database(const Database &) = delete;
    Database &operator=(const Database &) = delete;

    /// The absolute path of the file.
    QString path() const { return m_path; }
    /// Unique to this object: the name QSqlDatabase::database() knows its connection by.
    QString connectionName() const { return m_connectionName; }
    /// This object's own connection; use it only on the thread that opened the Database.
    QSqlDatabase connection() const;
    /// The schema version after open()'s migrations.
    int schemaVersion() const { return m_schemaVersion; }
    /// Number of migrations open() applied (0 for a database that was already current).
    int migrationsApplied() const { return m_migrationsApplied; }

    /// Path, versions, journal mode, integrity and row counts of every table.
    Expected<DatabaseInfo> info(Integrity integrity) const;

    /// Runs @p work inside one transaction: committed when it succeeds, rolled back otherwise.
    Expected<void> transaction(const std::function<Expected<void>(QSqlDatabase &)> &work);

private:
    Database(QString path, QString connectionName);

    QString m_path;
    QString m_connectionName;
    int m_schemaVersion = 0;
    int m_migrationsApplied = 0;
};

} // namespace sc::core::storage
