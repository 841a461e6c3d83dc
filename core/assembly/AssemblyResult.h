#pragma once

#include <QMetaType>
#include <QString>

#include <cstdint>
#include <optional>

namespace sc::core::learning {
struct AssemblyRecord;
struct AssemblyTally;
} // namespace sc::core::learning

namespace sc::core::assembly {

/**
 * @brief What one finished assembly reports to the CLI, the panels and the learning curves
 * (issue 5's `learn` JSON), as a plain value for queued signals.
 */
struct AssemblyResult
{
    int index = 0; ///< 0-based number of the assembly in its batch
    QString strategy; ///< "learned", "fixed" or "induction" (learned without its examples)
    QString part; ///< "spline" or "plain"
    std::optional<std::uint64_t> seed; ///< of the simulated parts' errors; none on the real cell
    bool success = false;
    QString abortReason; ///< empty when successful
    int moves = 0; ///< robot commands (guarded moves count once, §5.7)
    int taskMoves = 0; ///< moves that carried the task (GI_S numerator, §7.3.2)
    int visitedStates = 0;
    int newStates = 0;
    double cycleTimeS = 0.0; ///< move-time model (simulated) or wall time (serial cell)
    int oracleMoves = 0; ///< least moves the part's true errors require (0 when unknown: real cell)
    std::optional<double> giS; ///< this assembly's GI_S (none for the first 15, §7.3.2)
    std::optional<double> giL;
    std::int64_t experienceStates = 0; ///< states in the experience base after this assembly
    std::int64_t assemblyId = 0; ///< row in the database, 0 when not persisted

    /// @brief The result of @p record, the @p index-th assembly of its batch, counted by
    /// @p tally; the grading indices leave out the first @p gradingExcludeFirst (§7.3.2).
    /// oracleMoves stays 0: only the simulated cell knows the part's errors.
    static AssemblyResult of(int index, const learning::AssemblyRecord &record,
                             const learning::AssemblyTally &tally, int gradingExcludeFirst,
                             std::int64_t experienceStates);
};

} // namespace sc::core::assembly

Q_DECLARE_METATYPE(sc::core::assembly::AssemblyResult)
