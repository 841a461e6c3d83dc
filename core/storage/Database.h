#pragma once

#include "calibration/Expected.h"
#include "core/storage/DatabaseInfo.h"
#include "core/storage/Migration.h"

#include <QByteArray>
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
 * keys and run the migrations. With Options::readOnly it does neither: the file, and what lies
 * beside it, stay byte for byte as they were (see Options::readOnly). Each thread that needs the
 * database opens its own Database; the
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
        /// Only read: SQLite opens the file read-only, no journal mode is set, no migration runs,
        /// nothing is recorded in `meta`, and a missing file is an error (create is ignored). A
        /// file in WAL mode with no `-wal` beside it is opened as immutable, because even a
        /// read-only SQLite connection would otherwise create `-wal` and `-shm` files next to it;
        /// with a `-wal` present (a writer is running, or crashed) its recent commits are read
        /// through SQLite's shared-memory index as usual. A file from an older schema opens as it
        /// is (schemaVersion() says which); see requiredSchemaVersion.
        bool readOnly = false;
        /// readOnly: the oldest schema version that has what the caller reads (0: any). An older
        /// file cannot be migrated by a read-only open, so it is refused with its version and the
        /// command that upgrades it.
        int requiredSchemaVersion = 0;
        /// readOnly: what the caller reads, for that refusal, e.g. "the audit log's head".
        QString requiredFor;
    };

    /// The command that upgrades an older file, named by read-only refusals.
    static QString upgradeHint(const QString &path);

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
    /// The schema version after open()'s migrations (read-only: the file's own, perhaps older).
    int schemaVersion() const { return m_schemaVersion; }
    /// Whether open() was asked for Options::readOnly: transaction() refuses to run.
    bool isReadOnly() const { return m_readOnly; }
    /// Number of migrations open() applied (0 for a database that was already current).
    int migrationsApplied() const { return m_migrationsApplied; }

    /// Path, versions, journal mode, integrity and row counts of every table.
    Expected<DatabaseInfo> info(Integrity integrity) const;

    /// Runs @p work inside one transaction: committed when it succeeds, rolled back otherwise.
    /// Refused, naming the file, on a read-only Database.
    Expected<void> transaction(const std::function<Expected<void>(QSqlDatabase &)> &work);

private:
    Database(QString path, QString connectionName);
    /// open() with Options::readOnly, once the file is known to exist and start as SQLite's do.
    static Expected<std::unique_ptr<Database>> openReadOnly(const QString &path, const Options &options,
                                                            int latest, const QByteArray &header);

    QString m_path;
    QString m_connectionName;
    int m_schemaVersion = 0;
    int m_migrationsApplied = 0;
    bool m_readOnly = false;
    /// readOnly: the journal mode the file's header records ("wal" or "delete"); an immutable
    /// connection's PRAGMA journal_mode would not say.
    QString m_fileJournalMode;
};

} // namespace sc::core::storage
