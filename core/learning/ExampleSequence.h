#pragma once

#include "core/learning/Move.h"
#include "core/learning/MoveRecord.h"
#include "core/learning/State.h"

#include <cstdint>
#include <span>
#include <vector>

namespace sc::core::learning {

/// One (state, move, E) step of a stored example (§6.7.1).
struct SequenceStep
{
    StateKey state = kNoStateKey;
    Move move;
    double e = 0.0; ///< E of the state, when the move was made

    friend bool operator==(const SequenceStep &, const SequenceStep &) = default;
};

/**
 * @brief An example sequence kept from one successful assembly (§6.7.1).
 */
struct ExampleSequence
{
    std::uint32_t id = 0;
    std::int64_t assemblyId = 0; ///< 0 when imported or not persisted
    std::vector<SequenceStep> steps;

    /// Σ E over the steps: what the experience base compares between sequences (§6.7.1).
    double totalE() const;

    /**
     * @brief The example an assembly leaves: its path through the lowest E.
     *
     * §6.7.1: of the locations L1…L20 visited, the assembly "could have taken place in a
     * sequence L1-L4-L7-L12-L16-L19, which is decided based on the lowest value of the
     * evaluation functions"; the others "have higher values as such their contribution is not
     * considered". Our reading, in two passes over the moves (state before, move, E before):
     * 1. loop erasure — when a state recurs, the steps since its earlier visit are dropped and
     *    the move made at the later visit is kept (it is the one that led on);
     * 2. only moves that carried the task are kept (succeeded corrections, E fell; progressing
     *    approach and insertion moves); failed tries are where E was higher.
     * A loop made only of progressing insertion steps (InsertZ) through one state is a free
     * run: that state is stored with the guarded free insertion (§5.7) instead, the one command
     * that makes the whole run; so is an insertion step from a quiet insertion state. The
     * result visits each state at most once.
     */
    static std::vector<SequenceStep> extract(std::span<const MoveRecord> moves);
};

} // namespace sc::core::learning
