#pragma once

#include "calibration/Units.h"
#include "core/cell/Pose.h"
#include "core/sim/SimulatedCell.h"

namespace sc::core::assembly {

/**
 * @brief What the controller knows about the cell from its drawings (not from the part's
 * errors): where the hole nominally is, how deep it is, where the approach starts and ends.
 */
struct AssemblyGeometry
{
    cell::Pose hole {0.400, 0.0, 0.0, 0.0}; ///< nominal hole axis at its top face; θ = nominal spline phase
    double approachHeightM = 5.0e-3; ///< start of the approach above the face (ALGO1 lowers 5 mm, App. G)
    double approachDepthM = 2.0e-3; ///< the approach ends this deep: past the entry chamfers and tooth ends
    double holeDepthM = 25.0e-3; ///< tip depth at the bottom of the hole
    double overtravelM = 1.5e-3; ///< the insertion may command this far past the bottom (PCD axial float)
    double guardStepM = 0.2e-3; ///< step of the guarded approach (the sensor is read after each)
    /// Step of a guarded insertion: half the Z increment (§7.3.1), so that a tooth chamfer cannot
    /// wind the PCD's torsion spring past its range between two readings.
    double insertGuardStepM = 0.2e-3;
    /// PCD axial stiffness, N/m: 84 lb/in (Table IV). Tells depth gained from compression taken.
    double pcdAxialStiffness = 84.0 * calibration::units::kNewtonPerLbf / calibration::units::kMetrePerInch;
    /// A splined pair: the phase has to be found (a plain shaft turns for nothing).
    bool splined = true;
    /// Tip depth of the hole's tooth ends: the bottom of its entry chamfer (0.5 mm × 45°, our
    /// assumption in PartProfile), where a shaft at the wrong phase rests on them.
    double toothEndsDepthM = 0.5e-3;
    /// Depth of the tooth-end chamfers (0.4 mm × 45°, PartProfile), down which the teeth slide
    /// into mesh when the phase is within their reach.
    double toothChamferDepthM = 0.4e-3;

    /// @brief The geometry of the simulated cell @p config (nominal values only).
    static AssemblyGeometry of(const sim::SimulatedCellConfig &config);
    /// @brief The pose at commanded depth @p depthM below the face, offset from the hole.
    cell::Pose at(double dx, double dy, double depthM, double dTheta) const
    {
        return {hole.x + dx, hole.y + dy, hole.z - depthM, hole.theta + dTheta};
    }
};

} // namespace sc::core::assembly
