#pragma once

#include "calibration/Expected.h"
#include "core/storage/Database.h"

#include <QString>

namespace sc::core::storage {

/**
 * @brief A consistent copy of a database while it is in use (SQLite's `VACUUM INTO`: one read
 * transaction, so a batch that commits meanwhile is in the copy whole or not at all), for a
 * backup before an upgrade or to take a cell's history elsewhere.
 *
 * The copy is written beside the target under a temporary name, checked (quick_check) and only
 * then renamed to the target, so a failure never leaves a half-written file under the target's
 * name; an existing target is refused, never overwritten.
 */
class DatabaseBackup
{
public:
    struct Written
    {
        QString path; ///< the copy, absolute
        qint64 sizeBytes = 0; ///< the copy's size (compacted: no free pages, no write-ahead log)
        int schemaVersion = 0; ///< the copy's schema version (the source's)
    };

    /// @brief Copies @p source to @p target; the error names the file it is about.
    static calibration::Expected<Written> write(Database &source, const QString &target);
};

} // namespace sc::core::storage
