#pragma once

#include "core/learning/State.h"

#include <QJsonObject>

#include <array>
#include <optional>
#include <vector>

namespace sc::core::profiles {

/**
 * @brief What recorded assemblies look like through a candidate profile (Replay).
 */
struct ReplayResult
{
    static constexpr int kLevelBins = 2 * learning::kMaxLevel + 1; ///< signed levels −5…+5

    int assemblies = 0;
    int moves = 0;
    int distinctStates = 0; ///< distinct states visited under the candidate (all assemblies)
    int recordedDistinctStates = 0; ///< distinct states as recorded (under the profile of the day)
    int statesChanged = 0; ///< moves whose state under the candidate differs from the recorded one
    std::optional<double> giL; ///< Σ new / Σ visited under the candidate (GradingIndices, §7.3.2)
    std::optional<double> recordedGiL; ///< the same over the recorded states
    /// Per axis (Fx…Mz), per signed level (index level + 5): moves whose state after had that level.
    std::array<std::array<int, kLevelBins>, learning::kAxes> levelHistogram {};
    /// Per axis: every recorded reading after a move (N, N·m), for histograms of the readings.
    std::array<std::vector<double>, learning::kAxes> readings;
    int thresholdCrossings = 0; ///< moves whose Fx, Fy or Fz lies beyond a candidate threshold
    std::array<int, 3> thresholdCrossingsPerAxis {}; ///< Fx, Fy, Fz

    /// @brief The figures as JSON (readings are left out: they are the database's).
    QJsonObject toJson() const;
};

} // namespace sc::core::profiles
