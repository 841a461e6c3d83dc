#pragma once

#include "core/assembly/Observation.h"
#include "core/learning/AssemblyRecord.h"
#include "core/learning/Move.h"
#include "core/learning/MoveRecord.h"

#include <QString>

#include <optional>

namespace sc::core::assembly {

/**
 * @brief How an assembly chooses its fine-motion and insertion moves; everything else (the
 * guarded approach, the termination conditions, jams, aborts, recording) is the controller's,
 * so that `learned` and `fixed` are compared through the same controller on the same parts.
 */
class AssemblyStrategy
{
public:
    virtual ~AssemblyStrategy() = default;

    /// "learned", "induction" (LearnedStrategy without examples) or "fixed".
    virtual QString name() const = 0;
    /// @brief A new assembly (part @p ordinal of the campaign) begins.
    virtual void beginAssembly(int ordinal) = 0;
    /// @brief The approach is about to be made again after a jam retract (§5.6).
    virtual void restarted() { }
    /// @brief The next move; nullopt when the strategy has nothing left to try (the controller aborts).
    virtual std::optional<learning::Move> nextMove(const Observation &now, learning::TaskPhase phase) = 0;
    /// @brief How the move nextMove() returned went.
    virtual void moveDone(const Observation &before, const learning::Move &move, const Observation &after,
                          learning::MoveOutcome outcome)
        = 0;
    /// @brief The assembly is over (recorded, not yet persisted).
    virtual void endAssembly(const learning::AssemblyRecord &record) { Q_UNUSED(record) }
};

} // namespace sc::core::assembly
