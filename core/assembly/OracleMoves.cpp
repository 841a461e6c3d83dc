#include "core/assembly/OracleMoves.h"

#include "core/learning/Move.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sc::core::assembly {

double OracleMoves::captureRadiusM(const sim::PartProfile &part)
{
    return part.chamferSumM() + 0.5 * part.diametralClearanceM;
}

double OracleMoves::captureAngleRad(const sim::PartProfile &part)
{
    if (!part.isSpline())
        return std::numeric_limits<double>::infinity();
    return (2.0 * part.toothChamferWidthM + 0.5 * part.diametralClearanceM) / part.toothMeanRadiusM();
}

OracleMoves::Breakdown OracleMoves::count(const sim::PartErrors &errors, const sim::PartProfile &part,
                                          const learning::TuningProfile &profile)
{
    Breakdown b;
    const int largest = profile.searchSizes.empty()
        ? 1
        : std::max(1, *std::max_element(profile.searchSizes.begin(), profile.searchSizes.end()));
    // Lateral: the fewest axis moves (each up to `largest` increments) to a lattice point inside
    // the capture circle.
    const double inc = profile.increments.xy;
    const double radius = captureRadiusM(part);
    if (std::hypot(errors.dx, errors.dy) > radius) {
        const int reach = static_cast<int>(std::ceil((std::hypot(errors.dx, errors.dy) + radius) / inc)) + 1;
        int best = std::numeric_limits<int>::max();
        for (int a = -reach; a <= reach; ++a) {
            for (int c = -reach; c <= reach; ++c) {
                if (std::hypot(errors.dx - a * inc, errors.dy - c * inc) > radius)
                    continue;
                const int moves
                    = (std::abs(a) + largest - 1) / largest + (std::abs(c) + largest - 1) / largest;
                best = std::min(best, moves);
            }
        }
        b.lateral = best == std::numeric_limits<int>::max() ? 0 : best;
    }
    if (part.isSpline()) {
        const double pitch = part.splinePitchRad();
        double p = std::remainder(errors.phase, pitch); // −pitch/2 … pitch/2
        const double capture = captureAngleRad(part);
        if (std::abs(p) > capture) {
            // One command turns up to Move::kMaxSteps increments: the rotation searches jump
            // that far (to the other side of the limit), so the oracle may too.
            const double step = profile.increments.theta * learning::Move::kMaxSteps;
            b.rotation = static_cast<int>(std::ceil((std::abs(p) - capture) / step - 1e-9));
        }
    }
    return b;
}

} // namespace sc::core::assembly
