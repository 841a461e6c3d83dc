#include "core/assembly/AssemblyController.h"

#include "calibration/Units.h"
#include "core/device/CancelToken.h"
#include "core/learning/PcdCapacity.h"

#include <algorithm>
#include <cmath>

namespace sc::core::assembly {

using learning::Move;
using learning::MoveKind;
using learning::MoveOutcome;
using learning::MoveRecord;
using learning::TaskPhase;

namespace {

// PCD load capacities (Table IV): beyond these the springs dislocate (§4.3 item 7), so the
// controller aborts before.
constexpr double kCompressionCapacityN = learning::PcdCapacity::kCompressionN;
constexpr double kTensionCapacityN = learning::PcdCapacity::kTensionN;
constexpr double kLateralCapacityN = learning::PcdCapacity::kLateralN;
constexpr double kCockingCapacityNm = learning::PcdCapacity::kCockingNm;
// Torsion: the PCD's 5° range (Table IV) on its torsion spring (PcdProfile's estimate,
// 34 lb·in/rad): 0.335 N·m. The approach stops at 60 % of it, and a move down from a wound
// spring counts as dislocating it when the load then drops (kTorsionLimitNm).
constexpr double kTorsionRangeNm = 0.9 * 34.0 * calibration::units::kNewtonPerLbf
    * calibration::units::kMetrePerInch * calibration::units::deg(5.0);
constexpr double kTorsionLimitNm = 0.6 * 34.0 * calibration::units::kNewtonPerLbf
    * calibration::units::kMetrePerInch * calibration::units::deg(5.0);
// A shaft whose tip is less than this past the approach's end depth has not entered the hole.
constexpr double kEntryMarginM = 0.5e-3;
// A guarded insertion that winds the spring stops at 70 % of its range (3.5°): a guard step
// (0.2 mm down a 45° tooth chamfer, 1.1° at the 10.3 mm mean tooth radius) cannot then carry it
// past the 5° range. At 60 % most pushes on the chamfers stopped before they meshed: over seeds
// 1-48 (assemblies 20-199) 3.43 moves an assembly at 60 %, 3.37 at 70 % and at 80 % alike,
// with as many aborts in three 39,000-assembly campaigns (14 and 14).
constexpr double kWindingStopNm = 0.7 * 34.0 * calibration::units::kNewtonPerLbf
    * calibration::units::kMetrePerInch * calibration::units::deg(5.0);
// A rise of a tenth of the range during one guarded insertion is the teeth winding the spring.
constexpr double kTorsionRiseNm = 0.1 * 34.0 * calibration::units::kNewtonPerLbf
    * calibration::units::kMetrePerInch * calibration::units::deg(5.0);

} // namespace

AssemblyController::AssemblyController(cell::RobotLink &robot, ForceReader &forces,
                                       const learning::TuningProfile &profile,
                                       const AssemblyGeometry &geometry)
    : m_robot(robot)
    , m_forces(forces)
    , m_profile(profile)
    , m_geometry(geometry)
    , m_discretiser(profile)
    , m_weights(profile)
{ }

void AssemblyController::setCancelTokens(const device::CancelToken *stop, const device::CancelToken *eStop)
{
    m_stop = stop;
    m_eStop = eStop;
}

bool AssemblyController::cancelled() const
{
    return (m_stop && m_stop->isCancelled()) || (m_eStop && m_eStop->isCancelled());
}

Observation AssemblyController::observationOf(const calibration::Wrench &w, const cell::Pose &commanded) const
{
    Observation o;
    o.wrench = w;
    o.commanded = commanded;
    o.depthM = m_geometry.hole.z - commanded.z;
    o.rotationRad = commanded.theta - m_geometry.hole.theta;
    o.state = m_discretiser.discretise(w, m_phase);
    o.e = m_weights.evaluate(o.state);
    o.compressed = w.fz() <= -0.5 * m_profile.termination.pointContactForce;
    o.heldUpM = std::max(0.0, -w.fz()) / m_geometry.pcdAxialStiffness;
    o.thresholdCrossed = thresholdCrossed(w);
    o.splined = m_geometry.splined;
    if (m_geometry.splined && o.compressed) {
        // Where the tip is: commanded depth less what the axial spring gives. The bands sit in the
        // gaps of what the approach ends at (seeds 1-48, assemblies 20-199): on the face within
        // ±0.12 mm of it, on the tooth ends 0.37-0.60 mm down (0.5 mm), on the tooth chamfers
        // 0.60-0.80 mm, meshing 0.8 mm and more.
        const double tip = o.depthM - o.heldUpM;
        const double ends = m_geometry.toothEndsDepthM;
        const double chamfer = m_geometry.toothChamferDepthM;
        o.tipRest = tip < ends - 0.5 * chamfer ? Observation::TipRest::Face
            : tip < ends + 0.25 * chamfer      ? Observation::TipRest::ToothEnds
            : tip < ends + 0.75 * chamfer      ? Observation::TipRest::ToothChamfers
                                               : Observation::TipRest::Deeper;
    }
    return o;
}

calibration::Expected<Observation> AssemblyController::observe(const cell::Pose &commanded)
{
    auto w = m_forces.read(commanded.theta);
    if (!w)
        return w.error();
    return observationOf(*w, commanded);
}

bool AssemblyController::thresholdCrossed(const calibration::Wrench &w) const
{
    return w.fx() <= m_profile.fx.lower || w.fx() >= m_profile.fx.upper || w.fy() <= m_profile.fy.lower
        || w.fy() >= m_profile.fy.upper || w.fz() <= m_profile.fz.lower || w.fz() >= m_profile.fz.upper;
}

bool AssemblyController::beyondCapacity(const calibration::Wrench &w) const
{
    return -w.fz() > kCompressionCapacityN || w.fz() > kTensionCapacityN
        || std::hypot(w.fx(), w.fy()) > kLateralCapacityN || std::hypot(w.mx(), w.my()) > kCockingCapacityNm;
}

bool AssemblyController::atBottom(const Observation &o) const
{
    // §6.5: "a limit was defined within the maximum Z error value in the vicinity of the bottom of
    // the hole", together with Fz at 3× the one/two-point contact force or the slope dFz/dz.
    const auto &t = m_profile.termination;
    if (o.depthM < m_geometry.holeDepthM - t.bottomTolerance)
        return false;
    // The slope alone is not enough: a dislocated PCD (2 % of its stiffness) lets the robot reach
    // the depth with the shaft still on the teeth, so the compression must be a real contact.
    return o.wrench.fz() <= -t.contactForceFactor * t.pointContactForce
        || (m_slope >= t.bottomSlope && o.wrench.fz() <= -t.pointContactForce);
}

bool AssemblyController::wentDown(const Observation &before, const Observation &after) const
{
    // A move at one height that takes compression off the PCD's axial spring lets the tip down by
    // ΔFz / k_axial: the teeth bit or a chamfer took the shaft, progress along the assembly path
    // even when the loads of the new contact raise E. Half a Z increment of travel (2.9 N for the
    // default PCD) is fifteen times the sensor's noise: a move that changes nothing never counts.
    if (!before.compressed || std::abs(after.depthM - before.depthM) > 1e-9)
        return false;
    const double descentM = (after.wrench.fz() - before.wrench.fz()) / m_geometry.pcdAxialStiffness;
    return descentM >= 0.5 * m_profile.increments.z;
}

void AssemblyController::setPhase(TaskPhase phase)
{
    if (phase == m_phase)
        return;
    m_phase = phase;
    if (m_observer.phase)
        m_observer.phase(phase);
}

void AssemblyController::record(MoveRecord r)
{
    r.index = static_cast<int>(m_record->moves.size());
    if (m_observer.move)
        m_observer.move(r);
    m_record->moves.push_back(std::move(r));
}

bool AssemblyController::retract()
{
    // Straight up to the approach height: out of the hole whatever the depth (§5.6 "retract the
    // shaft"); x, y and θ stay, so nothing is dragged against a wall.
    auto where = m_robot.where();
    if (!where)
        return false;
    cell::Pose up = *where;
    up.z = std::max(up.z, m_geometry.hole.z + m_geometry.approachHeightM);
    auto moved = m_robot.moveTo(up);
    if (!moved)
        return false;
    MoveRecord r;
    r.phase = m_phase;
    r.move = Move(MoveKind::RetractZ);
    r.commanded = up;
    r.outcome = MoveOutcome::Retracted;
    if (auto o = observe(up)) {
        r.wrench = o->wrench;
        r.state = o->state;
        r.e = o->e;
    }
    if (!m_record->moves.empty()) {
        r.stateBefore = m_record->moves.back().state;
        r.eBefore = m_record->moves.back().e;
    }
    record(r);
    return true;
}

void AssemblyController::abort(const QString &reason, const QString &detail)
{
    m_record->success = false;
    m_record->abortReason = detail.isEmpty() ? reason : reason + QStringLiteral(": ") + detail;
    // An e-stop commands nothing more; every other abort leaves the shaft retracted.
    if (!(m_eStop && m_eStop->isCancelled()) && !retract() && reason != abortLink())
        m_record->abortReason += QStringLiteral(" (retract failed)");
}

calibration::Expected<Observation> AssemblyController::execute(const Move &move, const Observation &before,
                                                               bool &advanced)
{
    advanced = false;
    const cell::Pose from = before.commanded;
    if ((move.kind == MoveKind::GuardedInsert || move.kind == MoveKind::InsertZ)
        && before.wrench.fz() <= m_profile.fz.lower) {
        // Already pressing at the Fz threshold: the PCD may be at the end of its axial float, where
        // one more step down meets the hard stop and dislocates the springs (§4.3 item 7) before
        // any guard can look. Refused, not made: the strategy has to relieve the load first.
        return before;
    }
    if (move.kind == MoveKind::GuardedInsert || move.kind == MoveKind::GuardedApproach) {
        const bool approach = move.kind == MoveKind::GuardedApproach;
        cell::Pose target = from;
        target.z = m_geometry.hole.z
            - (approach ? m_geometry.approachDepthM : m_geometry.holeDepthM + m_geometry.overtravelM);
        const double step = approach ? m_geometry.guardStepM : m_geometry.insertGuardStepM;
        std::optional<calibration::Error> readError;
        Observation last = before;
        double prevDepth = before.depthM;
        double prevFz = before.wrench.fz();
        double prevMz = before.wrench.mz();
        const double contact = m_profile.termination.pointContactForce;
        auto guard = [&](const cell::Pose &reached) {
            if (cancelled())
                return true;
            auto o = observe(reached);
            if (!o) {
                readError = o.error();
                return true;
            }
            last = *o;
            const double dz = o->depthM - prevDepth;
            m_slope = dz > 1e-9 ? -(o->wrench.fz() - prevFz) / dz : 0.0;
            // A sudden loss of most of a high compression or torsion load while going down is
            // the PCD's springs dislocating (§4.3 item 7).
            if (prevFz <= -contact && o->wrench.fz() > 0.4 * prevFz
                && (std::abs(prevMz) >= kTorsionRangeNm || -prevFz >= 0.5 * kCompressionCapacityN))
                m_dislocated = true;
            prevDepth = o->depthM;
            prevFz = o->wrench.fz();
            prevMz = o->wrench.mz();
            if (approach)
                return o->wrench.fz() <= -contact || thresholdCrossed(o->wrench)
                    || std::abs(o->wrench.mz()) >= kTorsionLimitNm;
            // Torsion stops the insertion when it is being wound up, not when it already was: a
            // shaft that meshed keeps the spring's wound torque all the way down (§6.6).
            const double mz = std::abs(o->wrench.mz());
            const bool winding = mz >= kTorsionRangeNm
                || (mz >= kWindingStopNm && mz >= std::abs(before.wrench.mz()) + kTorsionRiseNm);
            return thresholdCrossed(o->wrench) || winding || atBottom(*o) || m_dislocated;
        };
        auto result = m_robot.guardedMoveTo(target, step, m_profile.increments.theta, guard);
        if (!result)
            return result.error();
        if (readError)
            return *readError;
        last.commanded = result->reached;
        last.depthM = m_geometry.hole.z - result->reached.z;
        // Progress is depth the PCD's compression does not explain: pressing harder on the teeth
        // moves the robot down by ΔFz / k_axial without the shaft going anywhere.
        const double compression
            = std::max(0.0, before.wrench.fz() - last.wrench.fz()) / m_geometry.pcdAxialStiffness;
        advanced = last.depthM - before.depthM - compression > step;
        return last;
    }
    cell::Pose target = from;
    const cell::Pose d = move.delta(m_profile.increments);
    if (std::abs(target.theta + d.theta - m_geometry.hole.theta)
        > m_profile.rotation.limit + 2.0 * m_profile.increments.theta + 1e-9) {
        // Never turn past the rotation limit (§6.6), whatever a strategy asks: refused, not made.
        return before;
    }
    if (m_geometry.hole.z - (target.z + d.z) > m_geometry.holeDepthM + m_geometry.overtravelM) {
        // Past the bottom and the PCD's float without the bottom's force: never command deeper.
        m_bottomMissing = true;
        return before;
    }
    target.x += d.x;
    target.y += d.y;
    target.z += d.z;
    target.theta += d.theta;
    auto reached = m_robot.moveTo(target);
    if (!reached)
        return reached.error();
    auto o = observe(target);
    if (!o)
        return o.error();
    if (move.kind == MoveKind::InsertZ) {
        const double dz = o->depthM - before.depthM;
        m_slope = dz > 1e-9 ? -(o->wrench.fz() - before.wrench.fz()) / dz : 0.0;
        if (before.wrench.fz() <= -m_profile.termination.pointContactForce
            && o->wrench.fz() > 0.4 * before.wrench.fz() && std::abs(before.wrench.mz()) >= kTorsionLimitNm)
            m_dislocated = true;
        advanced = !thresholdCrossed(o->wrench);
    } else {
        m_slope = 0.0;
    }
    return o;
}

learning::AssemblyRecord AssemblyController::run(AssemblyStrategy &strategy, int ordinal)
{
    m_startClockS = -1.0;
    m_unloadFailure.reset();
    learning::AssemblyRecord rec = runPhases(strategy, ordinal);
    // The cycle time of every assembly, aborted ones included (the operator's figures).
    if (m_startClockS >= 0.0)
        rec.cycleTimeS = m_robot.elapsedSeconds() - m_startClockS;
    if (rec.success) {
        // Unload: release the shaft and lift the gripper straight out, so that nothing is left
        // in the hole when the next part comes (the next part's transfer, not an assembly move).
        // A failure leaves the cell in a state the next part must not meet (a gripper in the
        // hole, or no shaft in it): the caller stops on unloadFailure().
        auto where = m_robot.where();
        if (!where) {
            m_unloadFailure = where.error();
        } else {
            cell::Pose up = *where;
            up.z = m_geometry.hole.z + m_geometry.approachHeightM;
            auto opened = m_robot.setGripperClosed(false);
            // Lifting is safe whether the gripper opened or not (it then pulls the shaft out).
            auto lifted = m_robot.moveTo(up);
            if (!opened)
                m_unloadFailure = opened.error();
            else if (!lifted)
                m_unloadFailure = lifted.error();
            else if (auto regripped = m_robot.setGripperClosed(true); !regripped) // the next shaft
                m_unloadFailure = regripped.error();
        }
    }
    m_record = nullptr;
    return rec;
}

learning::AssemblyRecord AssemblyController::runPhases(AssemblyStrategy &strategy, int ordinal)
{
    learning::AssemblyRecord rec;
    rec.ordinal = ordinal;
    rec.strategy = strategy.name();
    rec.profileName = m_profile.name;
    rec.profileVersion = m_profile.version;
    m_record = &rec;
    m_phase = TaskPhase::Approach;
    m_dislocated = false;
    m_bottomMissing = false;
    m_slope = 0.0;
    strategy.beginAssembly(ordinal);
    if (m_observer.phase)
        m_observer.phase(m_phase);

    const auto linkFailed = [&](const calibration::Error &e) {
        abort(abortLink(), e.message);
        return rec;
    };
    if (cancelled()) {
        rec.abortReason = (m_eStop && m_eStop->isCancelled()) ? abortEmergencyStop() : abortStopped();
        return rec;
    }
    // Transfer to the start pose and tare in free space (not counted as assembly moves).
    const cell::Pose start = m_geometry.at(0.0, 0.0, -m_geometry.approachHeightM, 0.0);
    if (auto moved = m_robot.moveTo(start); !moved)
        return linkFailed(moved.error());
    if (m_tareEach) {
        if (auto t = m_forces.tare(); !t)
            return linkFailed(t.error());
    }
    m_startClockS = m_robot.elapsedSeconds();

    cell::Pose approachFrom = start;
    int jams = 0;
    const int maxMoves = m_profile.termination.maxMoves;
    for (;;) {
        // Approach (§5.7): one guarded command.
        setPhase(TaskPhase::Approach);
        auto initial = observe(approachFrom);
        if (!initial)
            return linkFailed(initial.error());
        bool advanced = false;
        auto approached = execute(Move(MoveKind::GuardedApproach), *initial, advanced);
        if (!approached)
            return linkFailed(approached.error());
        {
            MoveRecord r;
            r.phase = TaskPhase::Approach;
            r.move = Move(MoveKind::GuardedApproach);
            r.commanded = approached->commanded;
            r.wrench = approached->wrench;
            r.stateBefore = initial->state;
            r.eBefore = initial->e;
            r.state = approached->state;
            r.e = approached->e;
            r.outcome = advanced ? MoveOutcome::Progressed : MoveOutcome::Stalled;
            record(r);
        }
        Observation now = *approached;
        setPhase(now.compressed || thresholdCrossed(now.wrench) ? TaskPhase::FineMotion
                                                                : TaskPhase::Insertion);
        now = observationOf(now.wrench, now.commanded);
        bool jamPending = false;
        bool restart = false;
        for (;;) {
            if (m_eStop && m_eStop->isCancelled()) {
                abort(abortEmergencyStop());
                return rec;
            }
            if (m_stop && m_stop->isCancelled()) {
                abort(abortStopped());
                return rec;
            }
            if (m_dislocated) {
                abort(abortDislocated());
                return rec;
            }
            if (m_bottomMissing) {
                // The shaft cannot go deeper than the bottom: reaching past it without the
                // bottom's force means the PCD's springs gave way (§4.3 item 7).
                abort(abortDislocated(), QStringLiteral("bottom passed without its force"));
                return rec;
            }
            if (beyondCapacity(now.wrench) && m_phase != TaskPhase::Insertion) {
                abort(abortForceLimit());
                return rec;
            }
            if (atBottom(now)) {
                rec.success = true;
                break;
            }
            if (static_cast<int>(rec.moves.size()) >= maxMoves) {
                abort(abortMoveLimit());
                return rec;
            }
            if (m_phase == TaskPhase::FineMotion && !now.compressed && !thresholdCrossed(now.wrench)) {
                setPhase(TaskPhase::Insertion);
                now = observationOf(now.wrench, now.commanded);
            }
            if (m_phase == TaskPhase::Insertion && thresholdCrossed(now.wrench) && now.compressed
                && now.depthM - std::max(0.0, -now.wrench.fz()) / m_geometry.pcdAxialStiffness
                    < m_geometry.approachDepthM + kEntryMarginM) {
                // Held up where the approach ends: the shaft slid off a chamfer but never entered
                // (the depth is the PCD's compression), so this is the entry, not a jam (§5.6).
                setPhase(TaskPhase::FineMotion);
                now = observationOf(now.wrench, now.commanded);
                jamPending = false;
            }
            if (m_phase == TaskPhase::Insertion && thresholdCrossed(now.wrench)) {
                // A threshold crossed short of the bottom: one corrective move may clear it; if
                // it does not, the shaft is jammed (§5.6).
                // Beyond the PCD's capacity there is no second try: retract at once.
                if (jamPending || beyondCapacity(now.wrench)) {
                    ++jams;
                    if (jams > m_profile.termination.maxJamRestarts) {
                        abort(abortJammedTwice());
                        return rec;
                    }
                    restart = true;
                    break;
                }
                jamPending = true;
            } else {
                jamPending = false;
            }
            const auto move = strategy.nextMove(now, m_phase);
            if (!move) {
                abort(abortSearchExhausted());
                return rec;
            }
            auto after = execute(*move, now, advanced);
            if (!after)
                return linkFailed(after.error());
            MoveRecord r;
            r.phase = m_phase;
            r.move = *move;
            r.commanded = after->commanded;
            r.wrench = after->wrench;
            r.stateBefore = now.state;
            r.eBefore = now.e;
            r.state = after->state;
            r.e = after->e;
            if (move->kind == MoveKind::InsertZ || move->kind == MoveKind::GuardedInsert)
                r.outcome = advanced ? MoveOutcome::Progressed : MoveOutcome::Stalled;
            else if (move->kind == MoveKind::RetractZ)
                r.outcome = learning::LevelWeights::succeeded(now.e, after->e) ? MoveOutcome::Succeeded
                                                                               : MoveOutcome::Failed;
            else if (m_phase == TaskPhase::FineMotion && !after->compressed && !after->thresholdCrossed)
                r.outcome = MoveOutcome::Succeeded; // the shaft is no longer held up: it found the hole
            else if (m_phase == TaskPhase::FineMotion && wentDown(now, *after))
                r.outcome = MoveOutcome::Succeeded; // the teeth or a chamfer let the shaft further in
            else
                r.outcome = learning::LevelWeights::succeeded(now.e, after->e) ? MoveOutcome::Succeeded
                                                                               : MoveOutcome::Failed;
            record(r);
            strategy.moveDone(now, *move, *after, r.outcome);
            now = *after;
        }
        if (!restart)
            break;
        if (!retract()) {
            rec.abortReason = abortLink() + QStringLiteral(": retract failed");
            return rec;
        }
        strategy.restarted();
        approachFrom = rec.moves.back().commanded;
    }
    return rec;
}

} // namespace sc::core::assembly
