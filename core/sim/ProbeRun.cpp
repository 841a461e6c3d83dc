#include "core/sim/ProbeRun.h"

#include <algorithm>
#include <cmath>

namespace sc::core::sim {

calibration::Wrench ProbeRun::tare(SimulatedCell &cell, int samples)
{
    calibration::Wrench sum;
    const int n = std::max(1, samples);
    for (int i = 0; i < n; ++i)
        sum = sum + cell.chain().wrenchFromCounts(cell.sample().counts);
    for (double &v : sum.v)
        v /= n;
    return sum;
}

Expected<ProbeRun::Result> ProbeRun::run(SimulatedCell &cell, const Pose &pose, int tareSamples)
{
    constexpr double kStart = -5.0e-3; // 5 mm above the face: free space
    constexpr double kStep = 0.1e-3;
    const RobotProfile &robot = cell.config().robot;
    const double px = robot.holeX + pose.xM;
    const double py = robot.holeY + pose.yM;
    const double start = std::min(kStart, pose.depthM);
    if (auto m = cell.moveTo({px, py, -start, pose.thetaRad}); !m)
        return m.error();
    const calibration::Wrench bias = tare(cell, tareSamples);
    const int steps = static_cast<int>(std::ceil((pose.depthM - start) / kStep - 1e-9));
    for (int k = 1; k <= steps; ++k) {
        const double depth = k == steps ? pose.depthM : start + kStep * k;
        if (auto m = cell.moveTo({px, py, -depth, pose.thetaRad}); !m)
            return m.error();
    }
    Result r;
    r.wrench = cell.chain().wrenchFromCounts(cell.sample().counts) - bias;
    r.solution = cell.solution();
    r.dislocated = cell.dislocated();
    r.wedged = cell.wedged();
    return r;
}

} // namespace sc::core::sim
