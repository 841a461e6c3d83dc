#pragma once

#include <QString>

#include <cstdint>
#include <optional>
#include <vector>

namespace sc::core::storage {

/**
 * @brief One run of assemblies as the assembly history stores it (StoredRunReader): plain
 * values, so that it can cross threads and layers.
 */
struct StoredRun
{
    /// @brief One stored assembly of the run.
    struct Point
    {
        int index = 0; ///< 0-based number of the assembly in its run
        bool success = false;
        QString abortReason;
        int moves = 0;
        int taskMoves = 0;
        int visitedStates = 0;
        int newStates = 0;
        double cycleTimeS = 0.0;
        std::optional<double> giS; ///< none for the first assemblies (§7.3.2)
        std::optional<double> giL;
        std::int64_t experienceStates = 0; ///< states in the experience base after the assembly
    };

    QString strategy; ///< "learned" or "fixed"
    QString part; ///< "spline" or "plain"
    std::optional<std::uint64_t> seed; ///< seed stored with the first assembly; none when unreadable
    QString startedAt; ///< finished_at of the first assembly
    std::int64_t firstAssemblyId = 0;
    std::vector<Point> points;
};

} // namespace sc::core::storage
