#include "core/session/SafeRetract.h"

#include "core/assembly/AssemblyController.h"
#include "core/assembly/ForceReader.h"
#include "core/cell/RobotLink.h"
#include "core/device/CancelToken.h"
#include "core/learning/Discretiser.h"
#include "core/learning/LevelWeights.h"

#include <QElapsedTimer>

#include <algorithm>
#include <optional>

namespace sc::core::session {

bool SafeRetract::needed(const learning::AssemblyRecord &record)
{
    // Any other ending went through the controller's own abort, which reached the robot.
    if (!record.abortReason.startsWith(assembly::AssemblyController::abortLink()))
        return false;
    return record.moves.empty() || record.moves.back().outcome != learning::MoveOutcome::Retracted;
}

bool SafeRetract::afterLinkFailure(learning::AssemblyRecord &record, cell::RobotLink &robot,
                                   assembly::ForceReader &forces, const learning::TuningProfile &profile,
                                   const assembly::AssemblyGeometry &geometry, int waitMs,
                                   const device::CancelToken *cancel)
{
    if (!needed(record))
        return true;
    // Each try blocks for at most the link's answer timeout, so the wait stays bounded. A robot
    // that comes back may first answer polls it owes, and a move can fail on the rest of that
    // burst: every step is tried again until the wait is over (moves are absolute, so repeating
    // one is harmless).
    // Without a token of the caller's, the pause between tries waits on one nobody cancels.
    const device::CancelToken never;
    const device::CancelToken &eStop = cancel ? *cancel : never;
    QElapsedTimer clock;
    clock.start();
    std::optional<cell::Pose> up;
    while (!up && clock.elapsed() < waitMs) {
        if (eStop.isCancelled()) {
            record.abortReason += notRetractedNote();
            return false;
        }
        const qint64 tried = clock.elapsed();
        // The first answer after a silence may be owed to an earlier poll: the second is current.
        auto alive = robot.where();
        auto where = alive ? robot.where() : alive;
        if (where) {
            cell::Pose target = *where;
            target.z = std::max(target.z, geometry.hole.z + geometry.approachHeightM);
            if (robot.moveTo(target))
                up = target;
        }
        // An unplugged port fails at once: do not spin on it. The pause is a wait on the e-stop
        // token, not a sleep, so an e-stop raised during it ends the retract at once rather
        // than after the rest of the pause.
        if (!up && clock.elapsed() - tried < kRetryMs && eStop.waitFor(kRetryMs)) {
            record.abortReason += notRetractedNote();
            return false;
        }
    }
    if (!up) {
        // The record (JSON, database, panels) must not read like the endings that were retracted.
        record.abortReason += notRetractedNote();
        return false;
    }
    learning::MoveRecord r;
    r.index = static_cast<int>(record.moves.size());
    r.move = learning::Move(learning::MoveKind::RetractZ);
    r.commanded = *up;
    r.outcome = learning::MoveOutcome::Retracted;
    if (!record.moves.empty()) {
        const learning::MoveRecord &last = record.moves.back();
        r.phase = last.phase;
        r.stateBefore = last.state;
        r.eBefore = last.e;
    }
    // The sensor may be what failed: a retract without a reading is still a retract.
    if (auto w = forces.read(up->theta)) {
        r.wrench = *w;
        r.state = learning::Discretiser(profile).discretise(*w, r.phase);
        r.e = learning::LevelWeights(profile).evaluate(r.state);
    }
    record.moves.push_back(r);
    record.abortReason += QStringLiteral(" (retracted once the robot answered again)");
    return true;
}

} // namespace sc::core::session
