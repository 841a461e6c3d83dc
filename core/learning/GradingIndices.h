#pragma once

#include "core/learning/MoveRecord.h"
#include "core/learning/State.h"

#include <optional>
#include <span>
#include <unordered_set>

namespace sc::core::learning {

/// One assembly's counts for the grading indices.
struct AssemblyTally
{
    int ordinal = 0; ///< 0-based number of the assembly in its campaign
    int moves = 0; ///< all moves made
    int taskMoves = 0; ///< moves that carried out the task (carriedTask())
    int visitedStates = 0; ///< distinct states visited
    int newStates = 0; ///< of those, never visited by an earlier assembly
};

/**
 * @brief The grading indices of §7.3.2.
 *
 * The thesis: "GI_S = Ratio of the number of moves carried out for task execution to the total
 * number of moves actually made. … The best possible value of GI_S is 1.0. The initial 15
 * assembly runs were not used to evaluate the GI_S as it was felt that the system needed to
 * reach a settle down." and "GI_L = Ratio of the number of new visited locations to the total
 * number of visited locations. … Smallest value of GI_L is 0."
 *
 * Our reading: a location is a State; the states of an assembly are the state before its first
 * move and the state after each move; "new" means not visited by any earlier assembly
 * (successful or not). Over several assemblies, each index is the ratio of the sums, not the
 * mean of the ratios.
 */
class GradingIndices
{
public:
    /// Counts @p moves of assembly @p ordinal, and adds its states to @p everVisited.
    static AssemblyTally tally(int ordinal, std::span<const MoveRecord> moves,
                               std::unordered_set<StateKey> &everVisited);

    /// GI_S of one assembly; nullopt for the first @p excludeFirst assemblies and for none moved.
    static std::optional<double> giS(const AssemblyTally &t, int excludeFirst);
    /// GI_L of one assembly; nullopt when it visited nothing.
    static std::optional<double> giL(const AssemblyTally &t);

    struct Summary
    {
        std::optional<double> giS; ///< Σ task moves / Σ moves over the assemblies not excluded
        std::optional<double> giL; ///< Σ new states / Σ visited states
        int gradedForGiS = 0; ///< assemblies that entered GI_S
    };
    /// GI_S over the tallies with ordinal ≥ @p excludeFirst, GI_L over all of them (ratios of sums).
    static Summary summarise(std::span<const AssemblyTally> tallies, int excludeFirst);
};

} // namespace sc::core::learning
