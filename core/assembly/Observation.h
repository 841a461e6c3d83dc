#pragma once

#include "calibration/Wrench.h"
#include "core/cell/Pose.h"
#include "core/learning/State.h"

namespace sc::core::assembly {

/**
 * @brief What a strategy knows when it chooses a move: the discretised state and its E, the
 * reading behind it, where the robot was commanded, and how deep that is.
 */
struct Observation
{
    /// Where the shaft's tip rests, from the commanded depth less the PCD's axial compression
    /// (AssemblyGeometry's tooth ends and tooth chamfers); Unknown when nothing holds it up, or
    /// for a plain shaft.
    enum class TipRest {
        Unknown,
        Face, ///< on the hole's top face: the hole was missed sideways
        ToothEnds, ///< at the bottom of the entry chamfer, the teeth on the tooth ends
        ToothChamfers, ///< part way down the tooth chamfers: the phase is nearly right
        Deeper, ///< further in
    };

    learning::State state;
    double e = 0.0; ///< E = sqrt(Σ w(l)·l²), §6.7
    calibration::Wrench wrench; ///< tared, base axes (N, N·m)
    cell::Pose commanded; ///< last commanded pose (m, rad)
    double depthM = 0.0; ///< commanded tip depth below the hole's top face (negative: above)
    double rotationRad = 0.0; ///< commanded θ minus the nominal θ of the hole
    bool compressed = false; ///< Fz at or beyond the contact level: the shaft is held up
    /// How far the PCD's axial spring is compressed (−Fz / its stiffness), m: the tip rides this far
    /// above where it would be unloaded. A move that lowers it let the tip down.
    double heldUpM = 0.0;
    bool thresholdCrossed = false; ///< a force threshold of the profile is crossed (§7.3.1)
    bool splined = true; ///< the part has a spline phase to find (AssemblyGeometry::splined)
    TipRest tipRest = TipRest::Unknown;
};

} // namespace sc::core::assembly
