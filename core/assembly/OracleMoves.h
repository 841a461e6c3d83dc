#pragma once

#include "core/learning/TuningProfile.h"
#include "core/sim/PartErrors.h"
#include "core/sim/PartProfile.h"

namespace sc::core::assembly {

/**
 * @brief The least number of robot commands a part's true initial errors require (issue 5's
 * `oracle_moves`): the physical limit a controller that knew the errors could reach.
 *
 * Counted like the controller counts (a move is one command; approach and free insertion are
 * one guarded command each, §5.7), with the profile's increments and its largest search size:
 * 1 approach + the fewest lateral moves that bring the shaft axis inside the chamfers' capture
 * radius + the fewest rotations that bring the spline phase inside the tooth chamfers' capture
 * angle + 1 insertion. The capture regions are the geometric ones (Eq. 5.2's W = the sum of
 * the chamfer widths plus half the clearance; the tooth-chamfer width over the mean tooth
 * radius), which are at least what the simulated physics captures, so the count is a lower
 * bound: an assembly that uses fewer moves would mean the counting is wrong.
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
        int total() const { return approach + lateral + rotation + insertion; }
    };

    static Breakdown count(const sim::PartErrors &errors, const sim::PartProfile &part,
                           const learning::TuningProfile &profile);
    /// Capture radius of the lateral error, m.
    static double captureRadiusM(const sim::PartProfile &part);
    /// Capture angle of the spline phase, rad.
    static double captureAngleRad(const sim::PartProfile &part);
};

} // namespace sc::core::assembly
