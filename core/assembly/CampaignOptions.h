#pragma once

#include "core/access/Session.h"
#include "core/learning/TuningProfile.h"
#include "core/sim/SimulatedCell.h"

#include <QString>

#include <cstdint>

namespace sc::core::assembly {

/**
 * @brief A run of N simulated assemblies (the `learn` command, what-if learning, benchmarks).
 */
struct CampaignOptions
{
    int assemblies = 200;
    std::uint64_t seed = 1; ///< seed of the parts' initial errors (same seed = same parts)
    QString strategy = QStringLiteral("learned"); ///< "learned", "fixed" or "induction"
    QString part = QStringLiteral("spline"); ///< "spline" or "plain"
    bool fresh = false; ///< start from an empty experience database (needs the engineer level)
    /// Who runs it: a fresh start resets the stored experience, which core refuses below engineer.
    access::Session session = access::Session::anonymousOperator();
    learning::TuningProfile profile;
    sim::SimulatedCellConfig cell; ///< part and seed are set from the fields above
};

} // namespace sc::core::assembly
