#pragma once

#include "calibration/Expected.h"
#include "ui/LearningCurveRun.h"

#include <vector>

namespace sc::core::storage {
class Database;
}

namespace sc::ui {

/**
 * @brief Reads the learning curves of every stored run from the assembly history
 * (ExperienceStore's `assemblies`, `experience_sequences` and `experience_steps` tables): a
 * short read on the GUI's connection.
 *
 * The history has no run table, so runs are found as the persisting order leaves them:
 * consecutive assemblies (by id) with the same strategy and part whose ordinals count up by
 * one; an ordinal that does not follow starts a new run. Per assembly: GI_S = task moves / moves
 * (none below @p excludeFirst, §7.3.2), GI_L = new states / visited states, and the size of the
 * experience base after it = the distinct states of the example sequences stored by this or an
 * earlier assembly (imported examples count from the start; a reset of the experience removes
 * the examples and so the earlier sizes with them).
 */
class LearningCurveHistory
{
public:
    /// @brief The stored runs, oldest first. Fails with the SQL error and the file.
    static calibration::Expected<std::vector<LearningCurveRun>> load(core::storage::Database &database,
                                                                     int excludeFirst);
};

} // namespace sc::ui
