#include "core/assembly/AssemblyGeometry.h"

namespace sc::core::assembly {

AssemblyGeometry AssemblyGeometry::of(const sim::SimulatedCellConfig &config)
{
    AssemblyGeometry g;
    g.hole = {config.robot.holeX, config.robot.holeY, 0.0, 0.0};
    g.holeDepthM = config.part.holeDepthM;
    return g;
}

} // namespace sc::core::assembly
