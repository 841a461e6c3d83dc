#pragma once

#include "calibration/Expected.h"
#include "calibration/Wrench.h"
#include "core/sim/SimulatedCell.h"

namespace sc::core::sim {

/**
 * @brief The cell at one commanded pose relative to the hole, as `simulate probe` shows it:
 * tare in free space, then a vertical descent in 0.1 mm steps to the pose (so that wedging
 * and dislocation happen as they would), then one sample through the forward chain.
 */
class ProbeRun
{
public:
    struct Pose
    {
        double xM = 0.0; ///< shaft-axis offset from the nominal hole axis, base frame
        double yM = 0.0;
        double thetaRad = 0.0; ///< robot θ (the spline phase when the hole has no phase error)
        double depthM = 0.0; ///< tip depth below the top face (negative: above)
    };

    struct Result
    {
        calibration::Wrench wrench; ///< tared, through the forward chain (sensor on tool, S frame)
        PoseSolution solution;
        bool dislocated = false;
        bool wedged = false;
    };

    /// @brief Runs the probe on @p cell (its part errors as set); fails when a pose is out of reach.
    static Expected<Result> run(SimulatedCell &cell, const Pose &pose, int tareSamples = 64);

    /// @brief The tare: mean wrench of @p samples samples at the cell's current pose.
    static calibration::Wrench tare(SimulatedCell &cell, int samples);
};

} // namespace sc::core::sim
