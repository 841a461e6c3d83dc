#pragma once

#include "calibration/Expected.h"
#include "core/assembly/AssemblyResult.h"
#include "core/assembly/CampaignOptions.h"
#include "core/assembly/CampaignSummary.h"

#include <functional>
#include <vector>

namespace sc::core::device {
class CancelToken;
}

namespace sc::core::storage {
class Database;
}

namespace sc::core::assembly {

/**
 * @brief Runs N assemblies on the simulated cell synchronously on the calling thread: loads
 * each seeded part, runs the controller with the chosen strategy, persists the assembly (one
 * transaction) when a database is given, and reports each result.
 *
 * Without a database the experience lives in memory only (what-if learning, benchmarks).
 */
class Campaign
{
public:
    struct Report
    {
        std::vector<AssemblyResult> assemblies;
        CampaignSummary summary;
    };
    using Progress = std::function<void(const AssemblyResult &)>;

    /// @brief Runs @p options; @p database may be null. Fails (naming the field) on a bad
    /// profile or cell configuration, or when the database refuses a write. @p cancel (may be
    /// null) is looked at before each assembly: once set, the run stops and fails with
    /// kCancelledMessage; the assemblies it stored before stay stored.
    static calibration::Expected<Report> run(const CampaignOptions &options, storage::Database *database,
                                             const Progress &progress = {},
                                             const device::CancelToken *cancel = nullptr);

    /// The message of the error a cancelled run fails with.
    static constexpr const char *kCancelledMessage = "cancelled";
};

} // namespace sc::core::assembly
