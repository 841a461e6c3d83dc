#pragma once

#include "core/learning/LevelWeights.h"
#include "core/learning/Move.h"
#include "core/learning/SeededRandom.h"
#include "core/learning/State.h"
#include "core/learning/TuningProfile.h"

#include <cstddef>
#include <optional>
#include <vector>

namespace sc::core::learning {

/**
 * @brief Learning by induction (§6.4–6.7): in a state no example contains, the move opposite
 * the dominant weighted component, then the corrective-move search tree of Fig. 6.4 until a
 * move succeeds; while the experience base is empty, a random start move first (§6.5).
 *
 * Pure: it never moves the robot. The caller asks for current(), makes the move, and reports
 * whether it succeeded (E(after) < E(before), §6.7); a failure advances to the next leaf of the
 * tree. Whether a failed move is undone before the next try is the controller's decision.
 *
 * The tree (our reading of Fig. 6.4, "translate or rotate, which sign, which size"), walked
 * depth-first:
 * 1. translate or rotate — first the kind the dominant component's corrective move has
 *    (CorrectiveMoves in the profile), then the other kind;
 * 2. which sign — the corrective sign first, then the opposite;
 * 3. which size — the profile's searchSizes in order (default 1, then 2 increments).
 * The translate branch uses the lateral axis (X or Y) with the larger weighted evidence
 * (Fx and My for X, Fy and Mx for Y) and its corrective sign, the force's whenever the force
 * is not at level 0 (a moment about X or Y has opposite senses on the hole's face and inside
 * the hole, a lateral force does not); likewise a dominant Mx or My whose force is present
 * takes the force's corrective move; after both kinds, the other lateral
 * axis is tried the same way (sign, then size). A quiet state (all levels 0) has nothing to
 * correct: its only candidate is one insertion step.
 *
 * Dominant component: the axis with the largest w(|l|)·l² (§6.7: "weights are assigned and the
 * force direction that has the highest weight is selected"); ties go to the earlier axis in
 * the order Fx, Fy, Mx, My, Mz, Fz — lateral evidence first, Fz last because it tells no
 * direction.
 */
class InductionSearch
{
public:
    explicit InductionSearch(const TuningProfile &profile);
    InductionSearch(const TuningProfile &profile, std::uint64_t seed);

    struct Dominant
    {
        int axis = -1; ///< 0…5, −1 for a quiet state
        int sign = 0; ///< sign of the reading on that axis
        double weighted = 0.0;
    };
    /// The axis with the largest w(|l|)·l², ties to the earlier axis in Fx, Fy, Mx, My, Mz, Fz (see above).
    static Dominant dominantComponent(const State &state, const LevelWeights &weights);

    /// The induced move: the first leaf of the tree.
    Move inducedMove(const State &state) const;
    /// The whole tree for @p state, in the order it is walked.
    std::vector<Move> searchTree(const State &state) const;

    /// A random start move (§6.5): (dx, dy, dθ) drawn from the profile's distribution; the
    /// component largest in increments gives the move, its size rounds to whole increments
    /// (at least 1, at most the largest search size).
    Move randomStartMove();

    /// Starts a search in @p state; with @p randomStart (experience base empty) a random start
    /// move is tried first, then the tree (without repeating that move). A quiet state gets no
    /// random move: nothing is in contact, so the insertion step is the move.
    void begin(const State &state, bool randomStart);
    /// The move to make now; nullopt when the search is over (succeeded or exhausted).
    std::optional<Move> current() const;
    /// Reports the outcome of current(): success ends the search, failure moves to the next leaf.
    void report(bool succeeded);
    /// True once report(true) ended the search.
    bool succeeded() const { return m_succeeded; }
    /// True when every candidate failed (or begin() found none).
    bool exhausted() const { return !m_succeeded && m_next >= m_candidates.size(); }
    /// Moves reported so far (the successful one included).
    std::size_t tried() const { return m_next + (m_succeeded ? 1 : 0); }
    /// The moves of this search in the order tried (the random start move first, when there is one).
    const std::vector<Move> &candidates() const { return m_candidates; }

private:
    TuningProfile m_profile;
    LevelWeights m_weights;
    SeededRandom m_random;
    std::vector<Move> m_candidates;
    std::size_t m_next = 0;
    bool m_succeeded = false;
};

} // namespace sc::core::learning
