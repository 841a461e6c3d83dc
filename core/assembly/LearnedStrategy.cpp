#include "core/assembly/LearnedStrategy.h"

#include <algorithm>
#include <cmath>

namespace sc::core::assembly {

using learning::Move;
using learning::MoveKind;
using learning::MoveOutcome;

namespace {
/// Lateral level (Fx, Fy, Mx, My) from which a side load counts as a missed hole in fine motion:
/// no phase probe, no step towards a moment-only contact. Over seeds 1-16 (200 assemblies each,
/// with the other rules here but before the ease-off of pressed contacts) level 3 and level 2 are
/// within the noise (1.40 and 1.41 moves per oracle
/// move); 3 leaves the probes to more of the teeth-on-teeth contacts that a small tilt disturbs.
constexpr int kMissedHoleLevel = 3;
/// Lateral level below which a shaft held up after a lateral correction is on the teeth at the
/// wrong phase, and the phase is probed again.
constexpr int kOnTheTeethBelowLevel = 2;
/// Failed corrective moves in fine motion after which the spiral search takes over. Our choice:
/// the two sizes of both signs of one axis and the rotation pair.
constexpr int kFineFailureBudget = 6;
/// Fz level (compression) from which fine motion eases off before a lateral or rotation move:
/// 20 N and more (5 N regions, TuningProfile).
constexpr int kEaseOffFromFzLevel = -4;
/// Growth of the side load along a face step, per metre of the step, from which the tip counts as
/// held rather than sliding (tipHeld). Sliding over the face, friction caps the load (μ·Fz, about
/// 2 N at the contact level): over seeds 1-16 (assemblies 20-199) a second face step on the face
/// changed it by 0.4 N at most, 0.8 N/mm. Held in the hole's entry, the PCD's lateral spring
/// (42 lb/in = 7.4 N/mm, Table IV) and its cocking take the step: 2.0-2.5 N a step, 4-5 N/mm.
/// Our choice is between, 2 N/mm; 1 and 3 N/mm gave identical campaigns.
constexpr double kHeldTipNPerM = 2000.0;
/// Lateral steps towards the side a moment-only contact points to, before the phase probes. Over
/// seeds 1-16 (before the ease-off): none 1.72, one 1.45, two 1.40, three 1.46, four 1.60 moves per oracle
/// move (spline).
constexpr int kFaceSteps = 2;
/// Rotation increments of the turn made when the approach leaves the teeth part way down the tooth
/// chamfers with the torsion spring wound: a push from there meshes up to 3.5° (OracleMoves'
/// push angle), the chamfers reach 4.6°, so two 1° increments (§7.3.1) leave 2.6° at most.
constexpr int kChamferTurnSteps = 2;
/// Mz level from which a push has wound the PCD's torsion spring well into its range: 0.14 N·m, 2.1°
/// of its 5° (34 lb·in/rad, Table IV); the guard stops a push at 70 %. The approach leaves teeth on
/// the chamfers at levels 1-2.
constexpr int kWoundLevel = 4;

learning::TaskPhase phase(const Observation &o)
{
    return o.state.phase;
}

/// The tip stayed where it was during the lateral @p move (@p stepM: one increment, m): the side
/// load along the move grew by at least kHeldTipNPerM times the move's length.
bool tipHeld(const Observation &before, const learning::Move &move, const Observation &after, double stepM)
{
    const bool alongX = move.kind == MoveKind::PlusX || move.kind == MoveKind::MinusX;
    const bool alongY = move.kind == MoveKind::PlusY || move.kind == MoveKind::MinusY;
    if (!alongX && !alongY)
        return false;
    const double sign = move.kind == MoveKind::PlusX || move.kind == MoveKind::PlusY ? 1.0 : -1.0;
    const double grew
        = alongX ? after.wrench.fx() - before.wrench.fx() : after.wrench.fy() - before.wrench.fy();
    return sign * grew >= kHeldTipNPerM * stepM * move.steps;
}

bool lateralQuiet(const learning::State &s)
{
    return s.level(0) == 0 && s.level(1) == 0 && s.level(3) == 0 && s.level(4) == 0;
}
} // namespace

LearnedStrategy::LearnedStrategy(const learning::TuningProfile &profile,
                                 const learning::ExperienceBase &experience, std::uint64_t seed,
                                 Examples examples)
    : m_profile(profile)
    , m_experience(experience)
    , m_examples(examples)
    , m_induction(profile, seed)
    , m_spiral(profile)
    , m_limitSteps(
          std::max(1, static_cast<int>(std::lround(profile.rotation.limit / profile.increments.theta))))
    , m_largestSearchSize(profile.searchSizes.empty()
                              ? 1
                              : *std::max_element(profile.searchSizes.begin(), profile.searchSizes.end()))
{ }

std::optional<learning::ExperienceBase::Continuation> LearnedStrategy::example(learning::StateKey key) const
{
    if (m_examples == Examples::Ignore)
        return std::nullopt;
    return m_experience.lookup(key);
}

void LearnedStrategy::beginAssembly(int)
{
    m_failed.clear();
    m_search = {};
    m_pendingUndo.reset();
    m_undoing = false;
    m_lastPhase = learning::TaskPhase::Approach;
    m_randomDone = false;
    m_exhaustedSigns = 0;
    m_rotating.reset();
    m_spiral.reset();
    m_probes = 0;
    m_probeRounds = 0;
    m_probeSign = 0;
    m_probing = false;
    m_meshSteps.reset();
    m_spiralling = false;
    m_spiralPass = 0;
    m_spiralX = 0;
    m_spiralY = 0;
    m_fineFailures = 0;
    m_faceSteps = 0;
    m_faceStepping = false;
    m_faceContinue = false;
    m_afterEase.reset();
    m_easing = false;
    m_pushSpent = false;
    m_chamferTurned = false;
    m_pushAfterTurn = false;
}

void LearnedStrategy::restarted()
{
    m_failed.clear();
    m_rotating.reset();
    m_afterEase.reset(); // chosen for a contact the restart has left
    m_faceContinue = false;
    m_pushSpent = false;
    m_pushAfterTurn = false;
}

bool LearnedStrategy::failedIn(learning::StateKey state, const Move &move) const
{
    const auto it = m_failed.find(state);
    return it != m_failed.end() && it->second.contains(move.code());
}

int LearnedStrategy::stepsFromNominal(const Observation &now) const
{
    return static_cast<int>(std::lround(now.rotationRad / m_profile.increments.theta));
}

Move LearnedStrategy::turn(int from, int to)
{
    return Move(to > from ? MoveKind::PlusTheta : MoveKind::MinusTheta,
                std::clamp(std::abs(to - from), 1, Move::kMaxSteps));
}

std::optional<Move> LearnedStrategy::rotationSearch(const Observation &now, const Move &move)
{
    // Keep within ±limit of the nominal phase (§6.6: "allowed to rotate 10 degrees in clockwise
    // direction and then in counter clockwise direction"); at the limit, jump to the other side.
    const int at = stepsFromNominal(now);
    const int sign = move.kind == MoveKind::PlusTheta ? 1 : -1;
    if (std::abs(at + sign * move.steps) <= m_limitSteps)
        return move;
    m_exhaustedSigns |= sign > 0 ? 1 : 2;
    if (m_exhaustedSigns == 3)
        return std::nullopt;
    const int target = -sign * move.steps; // the first probe on the other side
    const int jump = std::clamp(std::abs(target - at), 1, Move::kMaxSteps);
    m_rotating = Move(sign > 0 ? MoveKind::MinusTheta : MoveKind::PlusTheta, move.steps);
    return Move(sign > 0 ? MoveKind::MinusTheta : MoveKind::PlusTheta, jump);
}

std::optional<Move> LearnedStrategy::nextMove(const Observation &now, learning::TaskPhase phase)
{
    if (m_pendingUndo) {
        const Move undo = *m_pendingUndo;
        m_pendingUndo.reset();
        m_undoing = true;
        return undo;
    }
    if (m_afterEase) {
        const Move m = *m_afterEase;
        m_afterEase.reset();
        if (phase == learning::TaskPhase::FineMotion)
            return m; // else easing off let the shaft in (or out): the move no longer applies
    }
    if (m_rotating) {
        if (auto m = rotationSearch(now, *m_rotating))
            return m;
        m_rotating.reset();
    }
    const learning::StateKey key = now.state.key();
    if (phase != m_lastPhase) {
        // A new phase is a new situation: the search of the last one does not carry over.
        m_search = {};
        m_rotating.reset();
        m_lastPhase = phase;
    }
    const auto lateralLevel = [&] {
        return std::max(
            {now.state.magnitude(0), now.state.magnitude(1), now.state.magnitude(3), now.state.magnitude(4)});
    };
    if (phase == learning::TaskPhase::FineMotion && (m_spiralling || m_fineFailures >= kFineFailureBudget)) {
        // The corrective moves keep failing (or the spiral has begun): the hole was missed, and a
        // systematic search finds it where state-by-state corrections wander (§5.6, Fig. 5.9).
        // It searches at the phase where a probe felt the teeth bite, or else at the nominal one.
        const int at = stepsFromNominal(now);
        const int meshAt = m_meshSteps.value_or(0);
        if (!m_spiralling && at != meshAt) {
            m_spiralling = true;
            return turn(at, meshAt);
        }
        return spiralMove(now);
    }
    if (phase == learning::TaskPhase::Insertion && !now.thresholdCrossed) {
        // Below every threshold the insertion goes on (§6.5), whatever the side load: the
        // chamfers and the PCD's lateral compliance take it up, and the guarded insertion stops
        // at the thresholds itself, where the corrective moves take over. (Correcting a splined
        // shaft's side loads first, as we did before, cost moves and bought no success: over
        // seeds 1-16 success was 100 % either way, and 1.56 moves per oracle move correcting from
        // level 3, 1.42 from level 4, 1.40 never, before the ease-off of pressed contacts.)
        // The free insertion is one guarded command; steps only where it has already stalled in
        // this state during this assembly.
        m_search = {};
        if (!failedIn(key, Move(MoveKind::GuardedInsert)))
            return Move(MoveKind::GuardedInsert);
        return Move(MoveKind::InsertZ);
    }
    if (m_faceContinue) {
        m_faceContinue = false;
        if (phase == learning::TaskPhase::FineMotion && m_faceSteps < kFaceSteps) {
            ++m_faceSteps;
            m_faceStepping = true;
            return m_profile.corrective.forReading(m_faceAxis, m_faceSign);
        }
    }
    using TipRest = Observation::TipRest;
    if (m_pushAfterTurn) {
        // The turn brought the phase within a push's reach: push, rather than read the teeth's
        // quiet state as teeth on teeth and probe away from it.
        m_pushAfterTurn = false;
        if (phase == learning::TaskPhase::FineMotion && !now.thresholdCrossed)
            return Move(MoveKind::GuardedInsert);
    }
    // The teeth part way down the tooth chamfers, the torsion spring wound (the approach stopped
    // there, 0.03-0.07 N·m), or a push that wound it towards the guard's stop: the phase is nearly
    // right and Mz says which way. A push from there winds the spring to its stop and no further
    // (3.5-4.6° of phase error; seeds 1-48: approach, push, turn, push); turning first gives approach,
    // turn, push. Once an assembly.
    const bool chamfersWound = now.tipRest == TipRest::ToothChamfers && now.state.level(5) != 0
        && m_probes == 0 && m_faceSteps == 0;
    const bool woundToTheStop = (now.tipRest == TipRest::ToothChamfers || now.tipRest == TipRest::Deeper)
        && now.state.magnitude(5) >= kWoundLevel;
    if (now.splined && phase == learning::TaskPhase::FineMotion && now.compressed && !m_chamferTurned
        && (chamfersWound || woundToTheStop)) {
        m_chamferTurned = true;
        m_pushAfterTurn = true;
        return Move(m_profile.corrective.forReading(5, now.state.level(5)).kind,
                    std::min(kChamferTurnSteps, Move::kMaxSteps));
    }
    // Resting on the tooth ends (the entry chamfer's depth): over the hole, the teeth on the teeth.
    // Whatever moment the offset in the entry gives, no step sideways helps; the phase does. (Read
    // at the approach's end only, three 39,000-assembly campaigns had 13 aborts and 1.22 moves per
    // oracle move, against 9 and 1.20 read at every move.)
    const bool onToothEnds = now.splined && now.tipRest == TipRest::ToothEnds;
    const bool momentOnly = now.state.level(0) == 0 && now.state.level(1) == 0
        && (now.state.level(3) != 0 || now.state.level(4) != 0);
    if (phase == learning::TaskPhase::FineMotion && now.compressed && now.state.level(5) == 0 && momentOnly
        && !onToothEnds && lateralLevel() < kMissedHoleLevel && m_probes == 0 && m_faceSteps < kFaceSteps) {
        // Held up by a moment with no lateral force: one contact off the shaft's axis, on the
        // hole's face beside the chamfer. Over the last 50 of seeds 1-16, two in three such
        // contacts of a splined shaft were a hole missed sideways, not teeth on teeth; the phase
        // probes that used to come first then all failed. The moment says which side the contact
        // is on (the profile's corrective moves for Mx and My, read on the face); step towards
        // the hole, and again while the same moment stays.
        const bool alongX = now.state.magnitude(4) > now.state.magnitude(3)
            || (now.state.magnitude(4) == now.state.magnitude(3)
                && std::abs(now.wrench.my()) >= std::abs(now.wrench.mx()));
        m_faceAxis = alongX ? 4 : 3;
        m_faceSign = now.state.level(m_faceAxis) > 0 ? 1 : -1;
        ++m_faceSteps;
        m_faceStepping = true;
        return m_profile.corrective.forReading(m_faceAxis, m_faceSign);
    }
    if (now.splined && phase == learning::TaskPhase::FineMotion && now.compressed && now.state.level(5) == 0
        && (lateralLevel() < kMissedHoleLevel || onToothEnds) && m_probes < 2) {
        // Teeth resting on teeth: no force says which way to turn (no Mz), and the side loads are
        // too small to mean a missed hole. Probe near both ends of the permitted rotation first:
        // with the tooth-chamfer capture (±4.6° for the default spline) the two probes and the
        // nominal phase cover the whole ±10° (§6.6) in at most two commands; the finer rotation
        // search of §5.6 follows only when they do not.
        int sign = m_profile.rotation.positiveFirst ? 1 : -1;
        if (const auto c = example(key); c && c->move.isRotation())
            sign = c->move.kind == MoveKind::PlusTheta ? 1 : -1; // the way that worked here before
        if (m_probes == 1)
            sign = -m_probeSign;
        // Pressed hard (a free insertion that stopped on the tooth ends), the probe turns under
        // the load: the teeth slide on the tooth ends and drop into mesh where the phase comes right,
        // so easing off first (as we did) only costs its move. Over seeds 1-16 that move was 1.29
        // -> 1.26 moves per oracle move (spline), success 100 % either way; over three
        // 39,000-assembly campaigns (seeds 1-3) 22 aborts with the ease, 15 without.
        // The friction of the tooth ends at the 30 N threshold (μ 0.2 at the 10.3 mm mean tooth
        // radius: 0.06 N·m) winds the PCD's torsion spring about 1° of its 5° range before they slide.
        const int at = stepsFromNominal(now);
        const int target = sign * std::max(1, m_limitSteps - 2);
        m_probeSign = sign;
        if (++m_probes == 2)
            m_exhaustedSigns = 3; // both ends probed: the finer search would turn over the same range
        if (target != at) {
            m_probing = true;
            m_rotating.reset();
            return turn(at, target);
        }
    }
    if (m_probes == 2 && phase == learning::TaskPhase::FineMotion) {
        // Neither end meshed: the hole was missed sideways as well. Back to the nominal phase,
        // where a shaft brought over the hole meshes when the phase error is within the capture.
        m_probes = 3;
        const int at = stepsFromNominal(now);
        if (at != 0) {
            m_probing = true;
            return turn(at, 0);
        }
    }
    if (!m_search.active) {
        if (const auto c = example(key);
            c && !failedIn(key, c->move) && !(m_pushSpent && c->move.kind == MoveKind::GuardedInsert)) {
            m_search = {true, key, {}};
            if (!c->move.isRotation())
                return easedFirst(now, c->move);
            if (m_exhaustedSigns != 3) {
                if (auto m = rotationSearch(now, c->move))
                    return easedFirst(now, *m);
            }
        }
        if (m_examples == Examples::Follow && m_experience.isEmpty() && !m_randomDone && !now.state.isQuiet()
            && phase != learning::TaskPhase::Insertion) {
            m_randomDone = true;
            m_search = {true, key, {}};
            return m_induction.randomStartMove();
        }
        m_search = {true, key, {}};
    }
    if (m_search.candidates.empty()) {
        // The tree of the state the search started in (after an undo we are back there).
        const auto origin = learning::State::fromKey(m_search.origin);
        const learning::State &s = origin ? *origin : now.state;
        m_search.candidates = m_induction.searchTree(s);
        // Held up in fine motion: the shaft may be on a chamfer that a firmer push (the guarded
        // insertion, up to the Fz threshold) rides down; try that first, whatever the side load
        // (the oracle's capture: most side-loaded contacts are within the chamfers' reach). Not
        // when a threshold is already crossed: the push would stop at once.
        if (phase == learning::TaskPhase::FineMotion && !now.thresholdCrossed) {
            m_search.candidates.push_back(Move(MoveKind::GuardedInsert));
            std::rotate(m_search.candidates.begin(), m_search.candidates.end() - 1,
                        m_search.candidates.end());
        }
    }
    for (const Move &m : m_search.candidates) {
        if (failedIn(m_search.origin, m))
            continue;
        if (m_pushSpent && m.kind == MoveKind::GuardedInsert && phase == learning::TaskPhase::FineMotion)
            continue;
        if (m.isRotation()) {
            if (m_exhaustedSigns == 3)
                continue; // both sides searched to the limit: rotation is not the answer here
            if (auto r = rotationSearch(now, m))
                return easedFirst(now, *r);
            m_failed[m_search.origin].insert(m.code());
            continue;
        }
        return easedFirst(now, m);
    }
    // The tree is spent in this state: the spiral search (§5.6).
    if (phase != learning::TaskPhase::Insertion)
        return spiralMove(now);
    return std::nullopt;
}

Move LearnedStrategy::easedFirst(const Observation &now, const Move &move)
{
    if (now.state.phase != learning::TaskPhase::FineMotion || now.state.level(2) > kEaseOffFromFzLevel
        || !(move.isTranslation() || move.isRotation()))
        return move;
    if (move.isRotation() && move.steps <= m_largestSearchSize && now.state.level(5) != 0
        && move.kind == m_profile.corrective.forReading(5, now.state.level(5)).kind) {
        // Pressed on a tooth chamfer that wound the PCD's torsion spring (a push that stopped at
        // the threshold beyond the push capture): turning the way Mz says, by no more than a search
        // step, unwinds the spring and drags nothing sideways, and the teeth slide into mesh with
        // the load still on (a longer turn could carry them onto the other flank). Over seeds
        // 1-16 it saves the ease-off's move: 1.39 -> 1.30 moves per oracle move (spline).
        return move;
    }
    // Pressed hard (a free insertion that stalled on the teeth, say): ease off first, keeping the
    // contact, so that the move does not drag the shaft across a chamfer into the PCD's lateral
    // capacity (the spiral and the probes do the same). Each Z increment takes about one Fz
    // region off (0.4 mm at 14.7 N/mm, 5 N regions). Without it, tst_assemblycontroller's "missed,
    // +X, +8°" dragged the shaft into the force limit; it costs 1.40 -> 1.46 moves per oracle move
    // over seeds 1-16.
    m_afterEase = move;
    m_easing = true;
    return Move(MoveKind::RetractZ, std::clamp(-now.state.level(2) - 2, 1, Move::kMaxSteps));
}

std::optional<Move> LearnedStrategy::spiralMove(const Observation &now)
{
    m_spiralling = true;
    if (const int fz = now.state.level(2); fz <= -3) {
        // Pressed hard (15 N or more): ease off first, keeping the contact, so that the lateral
        // probe does not drag the shaft across a chamfer into the PCD's lateral capacity. Each Z
        // increment takes about one Fz region off (0.4 mm at 14.7 N/mm, 5 N regions).
        return Move(MoveKind::RetractZ, -fz - 2);
    }
    if (auto m = m_spiral.next()) {
        const int s = m->steps;
        m_spiralX += m->kind == MoveKind::PlusX ? s : m->kind == MoveKind::MinusX ? -s : 0;
        m_spiralY += m->kind == MoveKind::PlusY ? s : m->kind == MoveKind::MinusY ? -s : 0;
        return m;
    }
    if (!now.splined || m_spiralPass >= 2)
        return std::nullopt;
    // The spiral passed over the hole without meshing: the phase is off as well. Back to where
    // the spiral began, and search it again at each end of the rotation range in turn.
    if (m_spiralX != 0) {
        const Move back(m_spiralX > 0 ? MoveKind::MinusX : MoveKind::PlusX,
                        std::min(std::abs(m_spiralX), Move::kMaxSteps));
        m_spiralX += m_spiralX > 0 ? -back.steps : back.steps;
        return back;
    }
    if (m_spiralY != 0) {
        const Move back(m_spiralY > 0 ? MoveKind::MinusY : MoveKind::PlusY,
                        std::min(std::abs(m_spiralY), Move::kMaxSteps));
        m_spiralY += m_spiralY > 0 ? -back.steps : back.steps;
        return back;
    }
    ++m_spiralPass;
    m_spiral.reset();
    const int first = m_profile.rotation.positiveFirst ? 1 : -1;
    const int target = (m_spiralPass == 1 ? first : -first) * std::max(1, m_limitSteps - 2);
    const int at = stepsFromNominal(now);
    if (target == at)
        return spiralMove(now);
    return turn(at, target);
}

void LearnedStrategy::moveDone(const Observation &before, const Move &move, const Observation &after,
                               MoveOutcome outcome)
{
    if (move.kind == MoveKind::GuardedInsert && phase(after) == learning::TaskPhase::FineMotion)
        m_pushSpent = true; // did not ride down: no push again before the shaft has moved otherwise
    else if (move.isTranslation() || move.isRotation())
        m_pushSpent = false;
    if (m_easing) {
        m_easing = false; // not a corrective move: the one it prepares is judged
        return;
    }
    if (m_undoing) {
        m_undoing = false; // back where the search started: go on with its tree
        return;
    }
    if (m_spiralling) {
        // A probe point of the spiral: not a corrective move to judge or undo; the path goes on
        // until the shaft drops in (the phase changes) or the spiral ends.
        if (phase(after) != learning::TaskPhase::FineMotion || !after.compressed) {
            m_spiralling = false;
        } else if (after.splined && move.isTranslation() && lateralQuiet(after.state)) {
            // Held up with no side load after a spiral step: on the teeth over the hole, perhaps
            // at the wrong phase. Probe the phase again before going on with the spiral.
            m_spiralling = false;
            m_probes = 0;
            m_fineFailures = kFineFailureBudget - 2;
        }
        return;
    }
    if (m_faceStepping) {
        // Off the face onto the chamfer raises E (lateral forces appear) and is progress all the
        // same: not undone; the new state decides.
        m_faceStepping = false;
        m_search = {};
        if (m_faceSteps >= 2 && phase(after) == learning::TaskPhase::FineMotion && after.compressed
            && tipHeld(before, move, after, m_profile.increments.xy)) {
            // The side load grew with the step as a spring does: the tip did not slide over the
            // face, it is held in the hole's entry, and the steps went away from the hole. The
            // shaft was over the hole with its teeth on the teeth: go back, and probe the phase.
            m_faceContinue = false;
            // Every face step is the same move (the profile's corrective move for the moment).
            const int back = m_faceSteps * move.steps;
            m_faceSteps = kFaceSteps;
            m_pendingUndo = Move(move.opposite().kind, std::clamp(back, 1, Move::kMaxSteps));
            return;
        }
        // Still pressed the same way about the same axis: the rim is still under the tip.
        const int level = after.state.level(m_faceAxis);
        m_faceContinue
            = phase(after) == learning::TaskPhase::FineMotion && after.compressed && level * m_faceSign > 0;
        return;
    }
    if (outcome == MoveOutcome::Failed && phase(before) == learning::TaskPhase::FineMotion)
        ++m_fineFailures;
    if (m_probing) {
        m_probing = false; // the next probe, or what the new state says, is decided in nextMove
        if (after.state == before.state)
            return;
        if (before.heldUpM - after.heldUpM >= 0.5 * m_profile.increments.z) {
            // This phase let the tip down by half a Z increment or more (2.9 N off the PCD's axial
            // spring, as AssemblyController::wentDown): the teeth are biting. Stay and go on from
            // here (a side load that comes with it is corrected next); a spiral later searches at
            // this phase. E alone is no evidence: a side level flickering down lowers it too. Nor
            // is the Fz level: where the approach stopped near a region edge, the robot's
            // repeatability moves Fz across it with no bite (56 probes over seeds 1-16 eased Fz by
            // a level and 0-1.5 N, and the push after them stalled). Over seeds 1-48: 1.269 ->
            // 1.262 moves per oracle move (assemblies 20-199).
            m_probes = 3;
            m_meshSteps = stepsFromNominal(after);
        }
        m_search = {};
        return;
    }
    const bool overTheHole = (outcome == MoveOutcome::Succeeded && move.isTranslation())
        || (move.kind == MoveKind::GuardedInsert && outcome == MoveOutcome::Stalled
            && phase(after) == learning::TaskPhase::FineMotion);
    if (overTheHole && after.splined && after.compressed && after.state.level(5) == 0 && m_probes >= 2
        && m_probeRounds < 2
        && std::max({after.state.magnitude(0), after.state.magnitude(1), after.state.magnitude(3),
                     after.state.magnitude(4)})
            < kOnTheTeethBelowLevel) {
        // A lateral correction brought the shaft over the hole (or a push found it there), and it
        // is still held up: on the teeth at the wrong phase. Probe the phase again here (once
        // more at most).
        m_probes = 0;
        ++m_probeRounds;
        m_search = {};
        return;
    }
    const learning::StateKey origin = m_search.active ? m_search.origin : before.state.key();
    if (move.isRotation() && after.state == before.state && before.compressed) {
        // Teeth on teeth: nothing says which way; go on the same way (rotation search), in steps
        // of the largest search size (a jump to the other side keeps that step too).
        if (!m_rotating || m_rotating->kind != move.kind) {
            m_rotating = Move(move.kind, std::clamp(m_largestSearchSize, 1, Move::kMaxSteps));
        }
        return;
    }
    m_rotating.reset();
    if (learning::carriedTask(outcome)) {
        m_search = {};
        if (!move.isRotation())
            m_exhaustedSigns = 0; // somewhere else now: the rotation search may be needed again
        return;
    }
    m_failed[origin].insert(move.code());
    m_failed[before.state.key()].insert(move.code());
    if (outcome == MoveOutcome::Failed && after.e > before.e && move.isTranslation()) {
        m_pendingUndo = move.opposite(); // worse: undo, then the next leaf from the same place
        return;
    }
    if (move.isRotation()) {
        // A rotation that changed the state found something (a tooth chamfer biting): decide
        // afresh from the new state rather than turning back.
        m_search = {};
        return;
    }
    if (outcome == MoveOutcome::Stalled && move.kind == MoveKind::GuardedInsert
        && phase(before) == learning::TaskPhase::FineMotion) {
        // The push did not ride down: come back up to where the search started.
        const int steps
            = static_cast<int>(std::lround((after.depthM - before.depthM) / m_profile.increments.z));
        if (steps > 0)
            m_pendingUndo = Move(MoveKind::RetractZ, std::min(steps, Move::kMaxSteps));
        return;
    }
    if (outcome == MoveOutcome::Stalled)
        m_search = {};
}

} // namespace sc::core::assembly
