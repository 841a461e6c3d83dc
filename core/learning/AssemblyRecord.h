#pragma once

#include "core/learning/MoveRecord.h"

#include <QString>

#include <cstdint>
#include <vector>

namespace sc::core::learning {

/**
 * @brief One assembly attempt: what was assembled with which strategy and profile, how it
 * ended, and every move (persisted in one transaction by storage::ExperienceStore).
 */
struct AssemblyRecord
{
    std::int64_t id = 0; ///< database id, 0 until persisted
    int ordinal = 0; ///< 0-based number of the assembly in its campaign (GI_S skips the first 15)
    QString strategy = QStringLiteral("learned"); ///< "learned" or "fixed"
    QString part = QStringLiteral("spline"); ///< "spline" or "plain"
    std::uint64_t seed = 0; ///< seed of the part's initial errors
    bool success = false;
    QString abortReason; ///< empty when successful
    double cycleTimeS = 0.0;
    int visitedStates = 0; ///< distinct states visited (GI_L's denominator)
    int newStates = 0; ///< of those, never visited before (GI_L's numerator)
    QString profileName;
    int profileVersion = 0;
    std::vector<MoveRecord> moves;
};

} // namespace sc::core::learning
