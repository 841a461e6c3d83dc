#pragma once

#include "core/learning/TuningProfile.h"
#include "core/profiles/NoiseFloor.h"

#include <QJsonObject>
#include <QStringList>

#include <array>

namespace sc::core::profiles {

/// @brief Region edges proposed by EdgeProposer, and why.
struct EdgeProposal
{
    learning::TuningProfile profile; ///< the base profile with the proposed edges
    std::array<QStringList, learning::kAxes> reasoning; ///< per axis, human-readable, in order
    NoiseFloor::Sigma sigma {}; ///< noise σ per axis used
    double k = 3.0; ///< minimum edge spacing in σ
    std::array<int, learning::kAxes> readings {}; ///< readings used per axis

    /// @brief Edges, σ, k·σ, reading counts and reasoning as JSON (per axis, in JSON field names).
    QJsonObject toJson() const;
};

} // namespace sc::core::profiles
