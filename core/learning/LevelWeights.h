#pragma once

#include "core/learning/State.h"
#include "core/learning/TuningProfile.h"

#include <array>

namespace sc::core::learning {

/**
 * @brief The weights w(level) and the evaluation function of §6.7:
 * E = sqrt(Σ_axes w(l)·l²) with l = |level| 0…5, and the success rule E(after) < E(before).
 */
class LevelWeights
{
public:
    explicit LevelWeights(const std::array<double, kMaxLevel + 1> &weights);
    explicit LevelWeights(const TuningProfile &profile)
        : LevelWeights(profile.weights)
    { }

    /// w(|level|); a level beyond ±5 counts as 5.
    double weight(int level) const;
    /// w(|level|)·level²: one axis' share of E² — what "the dominant weighted component" compares.
    double weightedComponent(int level) const { return m_share[static_cast<std::size_t>(clampLevel(level))]; }
    /// E of @p state (§6.7).
    double evaluate(const State &state) const;

    /// "The executed function is a Success, if E(after) < E(before); Failure, if otherwise" (§6.7).
    static bool succeeded(double eBefore, double eAfter) { return eAfter < eBefore; }

private:
    static int clampLevel(int level);

    std::array<double, kMaxLevel + 1> m_weights;
    std::array<double, kMaxLevel + 1> m_share; ///< w(l)·l², precomputed
};

} // namespace sc::core::learning
