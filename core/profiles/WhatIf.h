#pragma once

#include "calibration/Expected.h"
#include "core/assembly/CampaignSummary.h"
#include "core/learning/TuningProfile.h"

#include <QJsonObject>
#include <QString>

#include <cstdint>
#include <functional>
#include <vector>

namespace sc::core::device {
class CancelToken;
}

namespace sc::core::profiles {

/// @brief One profile's learning curve in a what-if comparison.
struct WhatIfCurve
{
    QString profileName;
    int profileVersion = 0;
    std::vector<int> moves; ///< moves per assembly, in order (the learning curve, §7.3.10)
    std::vector<bool> success;
    assembly::CampaignSummary summary;

    /// @brief Profile, moves and success per assembly, and the summary figures.
    QJsonObject toJson() const;
};

/// @brief The candidate's and the active profile's curves on the same seeded parts.
struct WhatIfResult
{
    int assemblies = 0;
    std::uint64_t seed = 0;
    WhatIfCurve candidate;
    WhatIfCurve active;

    /// @brief Both curves; the seed as a string (a JSON number, a double, cannot hold every 64-bit seed).
    QJsonObject toJson() const;
};

/**
 * @brief What-if learning (issue 7): N simulated assemblies with a candidate profile and with
 * the active one, each from an empty experience base, on the same seeded parts
 * (assembly::Campaign with no database: nothing is stored), compared as learning curves.
 * Synchronous: call it on a worker thread from a GUI, with a cancel token the GUI can set.
 */
class WhatIf
{
public:
    /// Called after each assembly: (assemblies done, of how many in all), both runs counted.
    using Progress = std::function<void(int done, int total)>;

    /// @brief Runs both curves. @p cancel (may be null) is looked at before each assembly:
    /// once set, the run fails with assembly::Campaign::kCancelledMessage.
    static calibration::Expected<WhatIfResult> run(const learning::TuningProfile &candidate,
                                                   const learning::TuningProfile &active, int assemblies,
                                                   std::uint64_t seed, const Progress &progress = {},
                                                   const device::CancelToken *cancel = nullptr);
};

} // namespace sc::core::profiles
