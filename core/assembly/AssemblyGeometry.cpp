#include "core/assembly/AssemblyGeometry.h"

namespace sc::core::assembly {

AssemblyGeometry AssemblyGeometry::of(const sim::SimulatedCellConfig &config)
{
    AssemblyGeometry g;
    g.hole = {config.robot.holeX, config.robot.holeY, 0.0, 0.0};
    g.holeDepthM = config.part.holeDepthM;
    g.splined = config.part.isSpline();
    return g;
}

} // namespace sc::core::assembly
