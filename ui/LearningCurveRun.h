#pragma once

#include "core/assembly/AssemblyResult.h"
#include "core/storage/StoredRun.h"

#include <QString>

#include <cstdint>
#include <optional>
#include <vector>

namespace sc::ui {

/**
 * @brief One run of assemblies as the learning curves draw it: a batch read back from the
 * database, the batch in progress (live), or a run read from a CSV file exported earlier.
 */
struct LearningCurveRun
{
    enum class Source { Database, Live, Csv };

    /// @brief One assembly of the run: what the curves plot (the stored assembly's values).
    using Point = core::storage::StoredRun::Point;
    /// @brief The point of a live assembly result.
    static Point pointOf(const core::assembly::AssemblyResult &result);

    Source source = Source::Database;
    QString strategy; ///< "learned" or "fixed"
    QString part; ///< "spline" or "plain"
    std::optional<std::uint64_t> seed; ///< of the run's simulated parts (stored with its first assembly, or
                                       ///< the live batch's); none when unknown (the real cell)
    QString startedAt; ///< finished_at of the first assembly (database runs)
    std::int64_t firstAssemblyId = 0; ///< database id of the first assembly (database runs)
    int number = 0; ///< 1, 2, … in the order the runs were stored (database runs; 0: not numbered)
    QString origin; ///< file name (CSV runs)
    std::vector<Point> points;

    /// @brief What the run selectors and the legends show, e.g. "learned · spline · seed 1 · 200 assemblies".
    QString label() const;
    /// @brief A short legend name, e.g. "run 3: learned/spline".
    QString shortName() const;
    /// @brief The shortest name that tells the run apart, e.g. "run 3" (a database run) or the
    /// short name (live and CSV runs): for legends that name several curves of each run.
    QString tag() const;
    /// @brief successes / assemblies over the first i + 1 points, for every i.
    std::vector<double> cumulativeSuccessRate() const;
    /// @brief Run totals over its points: what the summary line shows.
    struct Totals
    {
        int assemblies = 0;
        int successes = 0;
        std::optional<double> successRate;
        std::optional<double> giS; ///< Σ task moves / Σ moves over the points that have a GI_S (§7.3.2)
        std::optional<double> giL; ///< Σ new states / Σ visited states
        std::optional<double> meanMovesFirst10;
        std::optional<double> meanMovesLast20;
        std::optional<double> meanCycleTimeS;
        std::int64_t experienceStates = 0; ///< after the last point
    };
    Totals totals() const;
    /// @brief Whether a result continues this run (same strategy and part, next index).
    bool continuedBy(const core::assembly::AssemblyResult &result) const;
};

} // namespace sc::ui
