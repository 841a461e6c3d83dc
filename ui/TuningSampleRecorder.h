#pragma once

#include "calibration/Expected.h"
#include "core/learning/AssemblyRecord.h"

#include <cstdint>
#include <vector>

namespace sc::core::storage {
class Database;
}

namespace sc::ui {

/**
 * @brief Synthetic but plausible recorded assemblies for the tuning panel's screenshot when the
 * database holds none (issue 7): an approach landing on the hole face (Fz compression with
 * moments toward the offset, §5.1), a fine-motion search whose lateral forces and moments
 * shrink as corrections succeed, and insertion steps ending at the bottom, with sensor noise of
 * the thesis' sensor (NoiseFloor). States and E follow the thesis-default profile. Seeded, so
 * the picture is the same each time.
 */
class TuningSampleRecorder
{
public:
    /// @brief @p count assemblies, seeded by @p seed.
    static std::vector<core::learning::AssemblyRecord> generate(int count, std::uint64_t seed);
    /// @brief Generates and persists @p count assemblies (ExperienceStore, one transaction each).
    static calibration::Expected<int> record(core::storage::Database &database, int count,
                                             std::uint64_t seed);
};

} // namespace sc::ui
