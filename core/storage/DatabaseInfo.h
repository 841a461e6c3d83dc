#pragma once

#include <QList>
#include <QMetaType>
#include <QPair>
#include <QString>

namespace sc::core::storage {

/**
 * @brief What `db check` and the Database panel report about a database file.
 */
struct DatabaseInfo
{
    QString path;
    int schemaVersion = 0;
    int latestSchemaVersion = 0;
    QString journalMode;
    bool integrityOk = false;
    QString integrityMessage; ///< "ok" or the first problem SQLite reports
    QList<QPair<QString, qint64>> tableCounts; ///< table name → row count, sorted by name
    qint64 fileSizeBytes = 0; ///< the database file itself
    /// The write-ahead log beside it (`-wal`, WAL mode): recent transactions not yet checkpointed
    /// into the file, part of the data all the same.
    qint64 walSizeBytes = 0;
};

} // namespace sc::core::storage

Q_DECLARE_METATYPE(sc::core::storage::DatabaseInfo)
