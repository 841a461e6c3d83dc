#pragma once

#include "calibration/Expected.h"
#include "core/learning/AssemblyRecord.h"
#include "core/learning/TuningProfile.h"
#include "core/profiles/ReplayResult.h"
#include "core/storage/Database.h"

#include <cstdint>
#include <vector>

namespace sc::core::profiles {

/**
 * @brief Re-discretises recorded assemblies with a candidate profile, without moving anything
 * (issue 7 "Replay").
 *
 * Each recorded move keeps its measured wrench; the candidate's region edges give its state
 * (in the phase recorded for it). The state before move i is the candidate's state of move
 * i−1's wrench in the phase recorded before move i. The wrench before an assembly's first move
 * is not recorded: the shaft is then free above the hole and tared, so it is taken as zero
 * (level 0 on every axis, whatever the edges). GI_L follows GradingIndices over the assemblies
 * in the given order; thresholds are the candidate's Fx, Fy, Fz thresholds (§7.3.1), a reading
 * beyond one (strictly below lower or above upper) counts as a crossing.
 */
class Replay
{
public:
    /// @brief Replays @p assemblies in the order given (the order GI_L's "new" states depend on).
    static ReplayResult run(const std::vector<learning::AssemblyRecord> &assemblies,
                            const learning::TuningProfile &candidate);
    /// @brief Loads the assemblies with @p ids (all when empty) from @p database and replays them.
    static calibration::Expected<ReplayResult> run(const storage::Database &database,
                                                   const learning::TuningProfile &candidate,
                                                   const std::vector<std::int64_t> &ids = {});
};

} // namespace sc::core::profiles
