#pragma once

#include "core/assembly/AssemblyResult.h"
#include "core/learning/MoveRecord.h"

#include <QMap>
#include <QString>

#include <optional>

namespace sc::core::assembly {

/**
 * @brief The production counters an operator watches (issue 5, Production panel): cycles,
 * successes, aborts by reason, last / mean / mean + 3σ cycle time and the first-time-through
 * rate, accumulated assembly by assembly.
 *
 * First time through: a success with no jam restart. AssemblyResult carries no retract count,
 * so the moves of the assembly in progress are watched (noteMove()): a move with outcome
 * MoveOutcome::Retracted in an assembly that then succeeds was a jam restart (§5.6). An assembly
 * counts as first-time-through when success && abortReason is empty && it had no retract.
 *
 * Cycle-time figures cover every finished cycle, aborted ones too (they occupy the cell as
 * long); σ is the sample standard deviation (n − 1), computed with Welford's update so that a
 * long shift does not lose precision.
 */
class ProductionStatistics
{
public:
    /// @brief Watches one move of the assembly in progress (counts its retracts).
    void noteMove(const learning::MoveRecord &record);
    /// @brief Counts a finished assembly; @p result closes the moves noted since the last one.
    void add(const AssemblyResult &result);
    /// @brief Counts a finished assembly whose retracts are known (@p retracts ≥ 0).
    void add(const AssemblyResult &result, int retracts);
    /// @brief Forgets the moves noted for an assembly that will not finish (stop, e-stop).
    void discardCurrent() { m_currentRetracts = 0; }
    /// @brief Starts from zero.
    void clear();

    /// @brief Finished assemblies, aborted ones included.
    int cycles() const { return m_cycles; }
    /// @brief Assemblies that ended inserted.
    int successes() const { return m_successes; }
    /// @brief cycles() − successes().
    int aborts() const { return m_cycles - m_successes; }
    /// @brief Successes without a jam restart.
    int firstTimeThrough() const { return m_firstTimeThrough; }
    /// @brief Retracts noted in the assembly in progress.
    int currentRetracts() const { return m_currentRetracts; }
    /// @brief Aborts per reason ("(no reason given)" when a failure had none), sorted by reason.
    const QMap<QString, int> &abortReasons() const { return m_abortReasons; }

    /// @brief None before the first cycle.
    std::optional<double> lastCycleTimeS() const;
    /// @brief Over every finished cycle, aborted ones too, s; none before the first cycle.
    std::optional<double> meanCycleTimeS() const;
    /// @brief Sample standard deviation; none below two cycles.
    std::optional<double> cycleTimeSigmaS() const;
    /// @brief mean + 3σ (an upper bound of the cycle time for planning); none below two cycles.
    std::optional<double> meanPlus3SigmaS() const;
    /// @brief successes / cycles; none before the first cycle.
    std::optional<double> successRate() const;
    /// @brief first-time-through / cycles; none before the first cycle.
    std::optional<double> firstTimeThroughRate() const;

    /// @brief The text counted for a failure without a reason.
    static QString unknownReason();

private:
    int m_cycles = 0;
    int m_successes = 0;
    int m_firstTimeThrough = 0;
    int m_currentRetracts = 0;
    QMap<QString, int> m_abortReasons;
    double m_lastCycleS = 0.0;
    double m_meanS = 0.0; ///< Welford running mean
    double m_m2 = 0.0; ///< Welford sum of squared deviations
};

} // namespace sc::core::assembly
