#pragma once

#include "core/assembly/AssemblyResult.h"

#include <optional>
#include <span>

namespace sc::core::assembly {

/**
 * @brief The `summary` object of `learn` (issue 5) over a list of assembly results.
 */
struct CampaignSummary
{
    int assemblies = 0;
    int successes = 0;
    double successRate = 0.0;
    std::optional<double> giS; ///< Σ task moves / Σ moves, first 15 excluded (§7.3.2)
    std::optional<double> giL; ///< Σ new states / Σ visited states
    double meanMovesFirst10 = 0.0;
    double meanMovesLast20 = 0.0;
    double meanCycleTimeS = 0.0;

    /// @brief Summarises @p results (GI_S skips the first @p excludeFirst, §7.3.2).
    static CampaignSummary of(std::span<const AssemblyResult> results, int excludeFirst = 15);
};

} // namespace sc::core::assembly
