#pragma once

#include "calibration/Expected.h"
#include "core/learning/AssemblyRecord.h"
#include "core/storage/Database.h"

#include <cstdint>
#include <vector>

namespace sc::core::profiles {

/**
 * @brief Reads recorded assemblies and their moves (ExperienceStore's `assemblies` and
 * `assembly_moves` tables, migration 3) in two queries, for replay and edge proposals.
 * Read-only; use on the thread that owns the Database.
 */
class RecordedAssemblies
{
public:
    /// @brief The assemblies with the ids in @p ids (all when empty), in id order, with their moves.
    static calibration::Expected<std::vector<learning::AssemblyRecord>>
    load(const storage::Database &database, const std::vector<std::int64_t> &ids = {});
    /// @brief How many assemblies are recorded.
    static calibration::Expected<std::int64_t> count(const storage::Database &database);
};

} // namespace sc::core::profiles
