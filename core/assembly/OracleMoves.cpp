#include "core/assembly/OracleMoves.h"
#include "calibration/Units.h"

#include "core/assembly/AssemblyGeometry.h"
#include "core/learning/Move.h"
#include "core/sim/SimulatedCell.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace sc::core::assembly {

OracleMoves::Capture OracleMoves::geometricCapture(const sim::PartProfile &part)
{
    Capture c;
    c.radiusM = part.chamferSumM() + 0.5 * part.diametralClearanceM; // Eq. 5.2's W
    c.angleRad = part.isSpline()
        ? (2.0 * part.toothChamferWidthM + 0.5 * part.diametralClearanceM) / part.toothMeanRadiusM()
        : std::numeric_limits<double>::infinity();
    c.pushAngleRad = c.angleRad; // the chamfers bound any push
    return c;
}

OracleMoves::Capture OracleMoves::measureCapture(const sim::SimulatedCellConfig &config, double pushLimitN)
{
    Capture c = geometricCapture(config.part);
    c.pushAngleRad = pushPhaseCapture(config, pushLimitN);
    sim::SimulatedCellConfig ideal = config;
    ideal.robot.errorsEnabled = false;
    ideal.sensorNoise = false;
    auto created = sim::SimulatedCell::create(ideal);
    if (!created)
        return c; // the cell refuses this config anyway; the geometric regions stay
    sim::SimulatedCell &cell = **created;
    cell.setPartErrors(sim::PartErrors {});
    // The descent the controller makes: the approach's guarded steps from the approach height,
    // on to 2 mm below the face (below the entry chamfers: a shaft still on the face there did
    // not enter). Where the first contact falls on the chamfer edge depends on where the steps
    // fall relative to the face, which the robot's Z offset shifts; the widest of five step
    // phases is taken, so that the count stays a lower bound.
    const AssemblyGeometry geometry = AssemblyGeometry::of(config);
    const double stepM = std::max(geometry.guardStepM, 1e-5);
    constexpr double kDepthM = 2e-3;
    constexpr int kPhases = 5;
    const sim::RobotProfile &robot = cell.config().robot;
    const auto entersFrom = [&](double x, double startDepthM) {
        cell.resetPcd();
        for (double depth = startDepthM; depth < kDepthM + 0.5 * stepM; depth += stepM)
            if (!cell.moveTo({robot.holeX + x, robot.holeY, -std::min(depth, kDepthM), 0.0}))
                return false;
        return !cell.dislocated() && cell.solution().kind != sim::ContactKind::Face;
    };
    const auto enters = [&](double x) {
        for (int k = 0; k < kPhases; ++k)
            if (entersFrom(x, -geometry.approachHeightM - stepM * k / kPhases))
                return true;
        return false;
    };
    // Bisection to 1 µm between a radius that enters (inside the chamfers) and one 0.5 mm
    // further out that lands on the face; any other shape keeps the geometric radius.
    double in = 0.9 * c.radiusM;
    double out = in + 0.5e-3;
    if (!enters(in) || enters(out))
        return c;
    while (out - in > 1e-6) {
        const double mid = 0.5 * (in + out);
        (enters(mid) ? in : out) = mid;
    }
    c.radiusM = in;
    return c;
}

double OracleMoves::pushPhaseCapture(const sim::SimulatedCellConfig &config, double pushLimitN)
{
    const double geometricAngle = geometricCapture(config.part).angleRad;
    if (!config.part.isSpline())
        return geometricAngle;
    sim::SimulatedCellConfig ideal = config;
    ideal.robot.errorsEnabled = false;
    ideal.sensorNoise = false;
    auto created = sim::SimulatedCell::create(ideal);
    if (!created)
        return geometricAngle;
    return measurePhaseCapture(**created, AssemblyGeometry::of(config), geometricAngle, pushLimitN);
}

double OracleMoves::measurePhaseCapture(sim::SimulatedCell &cell, const AssemblyGeometry &geometry,
                                        double geometricAngleRad, double pushLimitN)
{
    // A push straight down at the hole's axis, from the approach height in the insertion's
    // guarded steps, stopped at the compressive Fz threshold (less a margin of ten times the
    // sensor's noise, for a push that noise lets go a little further) or when the PCD dislocates. The
    // tooth chamfers turn the shaft only as far as the PCD's torsion spring gives under the
    // push, so the phase error a push meshes is narrower than the chamfers (3.53° against 4.60°
    // for the default spline and PCD). Widest of five step phases and of both signs.
    constexpr double kNoiseMarginN = 1.0;
    constexpr double kPushDepthM = 4e-3; // past the entry and tooth chamfers: a meshed shaft runs on
    constexpr int kPhases = 5;
    const double stepM = std::max(geometry.insertGuardStepM, 1e-5);
    const sim::RobotProfile &robot = cell.config().robot;
    const auto meshesFrom = [&](double phase, double startDepthM) {
        sim::PartErrors e;
        e.phase = phase;
        cell.setPartErrors(e);
        cell.resetPcd();
        for (double depth = startDepthM; depth < kPushDepthM + 0.5 * stepM; depth += stepM) {
            if (!cell.moveTo({robot.holeX, robot.holeY, -std::min(depth, kPushDepthM), 0.0}))
                return false;
            if (cell.dislocated() || cell.solution().wrench.fz() <= pushLimitN - kNoiseMarginN)
                return false;
        }
        return cell.solution().meshed;
    };
    const auto meshes = [&](double phase) {
        for (int k = 0; k < kPhases; ++k)
            if (meshesFrom(phase, -geometry.approachHeightM - stepM * k / kPhases))
                return true;
        return false;
    };
    const double halfPitch = 0.5 * cell.config().part.splinePitchRad();
    if (!meshes(0.0)) { // not even at the nominal phase: some other shape, keep the chamfers' angle
        cell.setPartErrors(sim::PartErrors {});
        return geometricAngleRad;
    }
    double widest = 0.0;
    for (const double sign : {1.0, -1.0}) {
        // Bisection to 0.001° between a phase error that meshes (none) and one that does not,
        // looked for from the chamfers' angle and a half outwards: a softer torsion spring than
        // the chamfers assume must widen the count's region, never narrow it.
        double in = 0.0;
        double out = std::min(1.5 * geometricAngleRad, halfPitch);
        while (meshes(sign * out)) {
            if (out >= halfPitch) {
                cell.setPartErrors(sim::PartErrors {});
                return halfPitch; // every phase meshes
            }
            in = out;
            out = std::min(1.5 * out, halfPitch);
        }
        while (out - in > calibration::units::deg(1e-3)) {
            const double mid = 0.5 * (in + out);
            (meshes(sign * mid) ? in : out) = mid;
        }
        widest = std::max(widest, in);
    }
    cell.setPartErrors(sim::PartErrors {});
    return widest;
}

OracleMoves::Breakdown OracleMoves::count(const sim::SimulatedCell &cell,
                                          const learning::TuningProfile &profile, const Capture &capture)
{
    const sim::RobotProfile &r = cell.config().robot;
    Robot robot;
    robot.biasX = cell.robotBiasX();
    robot.biasY = cell.robotBiasY();
    if (r.errorsEnabled) {
        robot.repeatabilityM = r.repeatabilityM;
        robot.thetaRepeatabilityRad = r.thetaRepeatabilityRad;
    }
    return count(cell.partErrors(), cell.config().part, profile, robot, capture);
}

OracleMoves::Breakdown OracleMoves::count(const sim::PartErrors &errors, const sim::PartProfile &part,
                                          const learning::TuningProfile &profile, const Robot &robot,
                                          const Capture &capture)
{
    Breakdown b;
    const int largest = profile.searchSizes.empty()
        ? 1
        : std::max(1, *std::max_element(profile.searchSizes.begin(), profile.searchSizes.end()));
    // Lateral: the fewest axis moves (each up to `largest` increments) to a lattice point inside
    // the capture circle.
    const double inc = profile.increments.xy;
    // Where the hole is relative to the shaft at the nominal pose (the robot's offset moves the shaft).
    const double ex = errors.dx - robot.biasX;
    const double ey = errors.dy - robot.biasY;
    const double radius = capture.radiusM + std::hypot(robot.repeatabilityM, robot.repeatabilityM);
    // Only a shaft inside the measured radius is pushed from the approach's own state.
    const bool pushedFromTheApproach = std::hypot(ex, ey) <= capture.radiusM;
    if (std::hypot(ex, ey) > radius) {
        const int reach = static_cast<int>(std::ceil((std::hypot(ex, ey) + radius) / inc)) + 1;
        int best = std::numeric_limits<int>::max();
        for (int a = -reach; a <= reach; ++a) {
            for (int c = -reach; c <= reach; ++c) {
                if (std::hypot(ex - a * inc, ey - c * inc) > radius)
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
        const double captureAngle = (pushedFromTheApproach ? capture.pushAngleRad
                                                           : std::max(capture.angleRad, capture.pushAngleRad))
            + robot.thetaRepeatabilityRad;
        if (std::abs(p) > captureAngle) {
            // One command turns up to Move::kMaxSteps increments: the rotation searches jump
            // that far (to the other side of the limit), so the oracle may too.
            const double step = profile.increments.theta * learning::Move::kMaxSteps;
            b.rotation = static_cast<int>(std::ceil((std::abs(p) - captureAngle) / step - 1e-9));
        }
    }
    return b;
}

} // namespace sc::core::assembly
