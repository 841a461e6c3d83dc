#pragma once

#include "calibration/Expected.h"
#include "core/storage/StoredRun.h"
#include "ui/LearningCurveRun.h"

#include <vector>

namespace sc::core::storage {
class Database;
}

namespace sc::ui {

/**
 * @brief The learning curves of every stored run, as the panel draws them: core's
 * StoredRunReader does the reading (see there how runs are found), this turns its plain values
 * into LearningCurveRun.
 */
class LearningCurveHistory
{
public:
    /// @brief The stored runs, oldest first. Fails with the SQL error and the file.
    static calibration::Expected<std::vector<LearningCurveRun>> load(const core::storage::Database &database,
                                                                     int excludeFirst);
    /// @brief Core's stored runs as database runs of the learning curves.
    static std::vector<LearningCurveRun> fromStored(const std::vector<core::storage::StoredRun> &stored);
};

} // namespace sc::ui
