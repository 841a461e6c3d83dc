#pragma once

#include "core/learning/TuningProfile.h"
#include "core/sim/PartErrors.h"
#include "core/sim/PartProfile.h"

namespace sc::core::sim {
class SimulatedCell;
struct SimulatedCellConfig;
} // namespace sc::core::sim

namespace sc::core::assembly {

struct AssemblyGeometry;

/**
 * @brief The least number of robot commands a part's true initial errors require (issue 5's
 * `oracle_moves`): the physical limit a controller that knew the errors could reach.
 *
 * Counted like the controller counts (a move is one command; approach and free insertion are
 * one guarded command each, §5.7), with the profile's increments and its largest search size:
 * 1 approach + the fewest lateral moves that bring the shaft axis inside the capture radius +
 * the fewest rotations that bring the spline phase inside the capture angle + 1 insertion.
 *
 * The lateral capture radius is measured on the simulated physics (measureCapture): the largest
 * offset from which the approach's descent still enters the hole instead of landing on its face.
 * It is wider than the geometric one (Eq. 5.2's W = the sum of the chamfer widths plus half the
 * clearance) because the PCD tilts under the entry-chamfer load and carries the tip further in;
 * counting with W let plain shafts succeed in fewer moves than the "limit". The phase capture
 * angle depends on what comes before the insertion:
 * - After a lateral move, the tooth chamfers' angle (their width over the mean tooth radius,
 *   plus half the clearance: 4.60° for the default spline). That is the contact model's own
 *   bound: beyond it the tooth ends rest on the tooth ends whatever the load. A lateral step can
 *   leave the PCD in a state from which a push meshes nearly that much: seed 1's part 29,122
 *   (1.29 mm off, 4.598°) went in with approach, one step and one push.
 * - With no lateral move, what a push straight down from the approach meshes before the
 *   compressive Fz threshold (pushPhaseCapture: 3.53° at −30 N), because the chamfers turn the
 *   shaft only as far as the PCD's torsion spring gives. Off the axis a push meshes less (3.48° at
 *   0.9-1.1 mm); over three 39,000-assembly campaigns the widest phase error that approach and
 *   one push meshed was 3.47°. A controller that knew a 4° error on the axis would turn first.
 * - A shaft outside the measured radius that a lucky move lands inside (below) counts with the
 *   chamfers' angle: its push starts from whatever state the landing left.
 *
 * The shaft's offset from the hole is the part's error less the robot's constant accuracy
 * offset (the tool is really where the robot puts it, Table XII), and the capture regions are
 * widened by the robot's repeatability (3σ of the per-move error): a lucky move can land a
 * shaft that far beyond them, and the count has to stay a lower bound for it too. An assembly
 * that uses fewer moves would mean the counting is wrong.
 */
class OracleMoves
{
public:
    struct Breakdown
    {
        int approach = 1;
        int lateral = 0;
        int rotation = 0;
        int insertion = 1;
        /// The whole count, compared with an assembly's number of moves.
        int total() const { return approach + lateral + rotation + insertion; }
    };

    /// The robot's errors that move the shaft relative to where it is commanded.
    struct Robot
    {
        double biasX = 0.0; ///< constant accuracy offset, m
        double biasY = 0.0;
        double repeatabilityM = 0.0; ///< 3σ of the per-move lateral error
        double thetaRepeatabilityRad = 0.0; ///< 3σ of the per-move rotation error
    };

    /// Where a vertical descent still enters the hole.
    struct Capture
    {
        double radiusM = 0.0; ///< lateral offset of the shaft axis from the hole axis
        double angleRad = 0.0; ///< spline phase error after a lateral move (infinite for a plain shaft)
        double pushAngleRad = 0.0; ///< spline phase error a push meshes with no lateral move before it
    };

    /// @brief The capture regions of @p config's parts and PCD: the radius measured with an ideal
    /// robot (no errors, no noise) by the approach's guarded descents to 2 mm below the top face,
    /// bisected to 1 µm; the phase angle the tooth chamfers' (geometricCapture); the push angle
    /// pushPhaseCapture() at @p pushLimitN (the profile's compressive Fz threshold, N, negative).
    static Capture measureCapture(const sim::SimulatedCellConfig &config, double pushLimitN);
    /// @brief The largest phase error that a push straight down at the hole's axis, from the
    /// approach height, meshes before it reaches @p pushLimitN (the profile's compressive Fz
    /// threshold, N, negative), with an ideal robot; bisected to 0.001°. The count's angle when
    /// no lateral move comes before the insertion (a push from another PCD state can mesh more).
    /// Infinite for a plain shaft.
    static double pushPhaseCapture(const sim::SimulatedCellConfig &config, double pushLimitN);
    /// @brief The geometric capture regions (the chamfers alone), a lower bound of the measured ones.
    static Capture geometricCapture(const sim::PartProfile &part);

    /// @brief The count for parts with @p errors: lateral moves on the lattice of the profile's X/Y
    /// increments (up to its largest search size each) into the capture radius widened by the robot's
    /// repeatability, and rotations of up to Move::kMaxSteps increments into the capture angle.
    static Breakdown count(const sim::PartErrors &errors, const sim::PartProfile &part,
                           const learning::TuningProfile &profile, const Robot &robot,
                           const Capture &capture);
    /// @brief The count for the parts in @p cell, with its robot's errors.
    static Breakdown count(const sim::SimulatedCell &cell, const learning::TuningProfile &profile,
                           const Capture &capture);

private:
    static double measurePhaseCapture(sim::SimulatedCell &cell, const AssemblyGeometry &geometry,
                                      double geometricAngleRad, double pushLimitN);
};

} // namespace sc::core::assembly
