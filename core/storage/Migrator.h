#pragma once

#include "calibration/Expected.h"
#include "core/storage/Migration.h"

#include <QSqlDatabase>

#include <vector>

namespace sc::core::storage {

using calibration::Expected;

/**
 * @brief Applies migrations in order, each in its own transaction, recording each in the
 * `schema_version` table. Running it again applies nothing (idempotent).
 */
class Migrator
{
public:
    /// Version recorded in @p db's schema_version table (0 when the table is absent or empty).
    static Expected<int> currentVersion(QSqlDatabase &db);

    /// Brings @p db to the last of @p migrations; returns the number of migrations applied.
    /// The list must be strictly increasing in version; a database newer than the list is
    /// refused.
    static Expected<int> migrate(QSqlDatabase &db, const std::vector<Migration> &migrations);
};

} // namespace sc::core::storage
