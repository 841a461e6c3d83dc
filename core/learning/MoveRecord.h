#pragma once

#include "calibration/Wrench.h"
#include "core/cell/Pose.h"
#include "core/learning/Move.h"
#include "core/learning/State.h"

#include <QMetaType>
#include <QString>

#include <cstdint>
#include <optional>

namespace sc::core::learning {

/// What one move achieved, as the controller judged it.
enum class MoveOutcome : std::uint8_t {
    /// A corrective or search move with E(after) < E(before) (§6.7), or a fine-motion move
    /// that let the shaft further in whatever E did: no longer held up, or down by half a Z
    /// increment at the same height (the teeth bit; the new contact's side load raised E).
    Succeeded = 0,
    Failed = 1, ///< a corrective or search move that did not lower E
    Progressed = 2, ///< a task move (approach, insertion step) that advanced without crossing a threshold
    Stalled = 3, ///< a task move that crossed a threshold or did not advance
    Retracted = 4, ///< a retract for a jam restart or an abort (§5.6)
};

/// "succeeded", "failed", "progressed", "stalled" or "retracted"; "unknown" outside the enum.
QString moveOutcomeName(MoveOutcome outcome);
/// Inverse of moveOutcomeName(); nullopt for any other text.
std::optional<MoveOutcome> moveOutcomeFromName(const QString &name);

/// "moves carried out for task execution" (§7.3.2): succeeded corrections and progressing task moves.
inline bool carriedTask(MoveOutcome outcome)
{
    return outcome == MoveOutcome::Succeeded || outcome == MoveOutcome::Progressed;
}

/**
 * @brief One robot command of an assembly, as recorded (issue 5: commanded pose, measured
 * wrench, discretised state, E, phase, outcome). The state and E before the move are kept too,
 * so that a record stands on its own (example extraction, replay).
 */
struct MoveRecord
{
    int index = 0; ///< 0-based ordinal of the move in its assembly
    TaskPhase phase = TaskPhase::Approach;
    Move move;
    cell::Pose commanded; ///< pose commanded by this move (m, rad)
    calibration::Wrench wrench; ///< measured after the move (N, N·m)
    State stateBefore;
    double eBefore = 0.0;
    State state; ///< discretised from wrench
    double e = 0.0;
    MoveOutcome outcome = MoveOutcome::Failed;
};

} // namespace sc::core::learning

Q_DECLARE_METATYPE(sc::core::learning::MoveRecord)
