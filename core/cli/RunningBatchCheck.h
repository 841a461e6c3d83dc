#pragma once

#include "calibration/Expected.h"
#include "core/storage/Database.h"

#include <QString>

namespace sc::core::cli {

/**
 * @brief Refuses a change to the experience while a batch runs on the database's cell: the
 * running batch learns from its own copy, loaded when it started, and would go on from the old
 * experience (and store examples on top of a reset one).
 */
class RunningBatchCheck
{
public:
    /// @brief Success when no live batch lease is held on @p db; else an error naming @p action,
    /// the batch (process, host, start) and the file.
    static calibration::Expected<void> refuse(storage::Database &db, const QString &action);
};

} // namespace sc::core::cli
