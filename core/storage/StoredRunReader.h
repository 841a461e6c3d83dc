#pragma once

#include "calibration/Expected.h"
#include "core/storage/StoredRun.h"

#include <vector>

namespace sc::core::storage {

class Database;

/**
 * @brief Reads the per-assembly learning curves of every stored run from the assembly history
 * (ExperienceStore's `assemblies`, `experience_sequences` and `experience_steps` tables) in two
 * queries. Read-only; use on the thread that owns the Database.
 *
 * The history has no run table, so runs are found as the persisting order leaves them:
 * consecutive assemblies (by id) with the same strategy and part whose ordinals count up by
 * one; an ordinal that does not follow starts a new run. Per assembly: GI_S = task moves / moves
 * (none below @p excludeFirst, §7.3.2), GI_L = new states / visited states, and the size of the
 * experience base after it = the distinct states of the example sequences stored by this or an
 * earlier assembly (imported examples count from the start; a reset of the experience removes
 * the examples and so the earlier sizes with them).
 */
class StoredRunReader
{
public:
    /// @brief The stored runs, oldest first. Fails with the SQL error and the file.
    static calibration::Expected<std::vector<StoredRun>> load(const Database &database, int excludeFirst);
};

} // namespace sc::core::storage
