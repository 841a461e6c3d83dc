#include "core/assembly/AssemblyGeometry.h"

#include <cmath>

namespace sc::core::assembly {

AssemblyGeometry AssemblyGeometry::of(const sim::SimulatedCellConfig &config)
{
    AssemblyGeometry g;
    g.hole = {config.robot.holeX, config.robot.holeY, 0.0, 0.0};
    g.holeDepthM = config.part.holeDepthM;
    g.splined = config.part.isSpline();
    const sim::PartProfile &part = config.part;
    // The chamfer angles are measured from the axis: a width w at angle a is w / tan(a) deep.
    g.toothEndsDepthM = part.holeChamferWidthM / std::tan(part.holeChamferAngleRad);
    g.toothChamferDepthM = part.toothChamferWidthM / std::tan(part.toothChamferAngleRad);
    return g;
}

} // namespace sc::core::assembly
