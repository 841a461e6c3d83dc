#pragma once

#include "core/assembly/AssemblyStrategy.h"
#include "core/assembly/SpiralPath.h"
#include "core/learning/ExperienceBase.h"
#include "core/learning/InductionSearch.h"
#include "core/learning/TuningProfile.h"

#include <unordered_map>
#include <unordered_set>

namespace sc::core::assembly {

/**
 * @brief The learning strategy (§6.4–6.7; DESIGN.md "the reading we build").
 *
 * Before the state-by-state learning, these rules of the cell's physics (tested one observation
 * at a time in tst_learnedstrategy, against the simulated physics in tst_assemblycontroller):
 * - insertion below every threshold is one free insertion (§5.7), whatever the side load;
 * - held up in fine motion with no threshold crossed, a push (the free insertion) comes first;
 * - a contact with a moment and no lateral force is on the hole's face: up to two steps towards
 *   the hole, the way the moment says, before anything else;
 * - a spline's teeth resting on teeth (no Mz, little side load) are probed at both ends of the
 *   rotation range, then back at the nominal phase; the probes run again once a lateral
 *   correction brings the shaft over the hole;
 * - pressed hard in fine motion (20 N or more), ease off before a lateral or rotation move; a
 *   push that did not ride down is not repeated before the shaft has moved otherwise;
 * - after six failed corrective moves in fine motion the spiral search takes over (Fig. 5.9),
 *   easing off to about 10 N before each probe; for a spline a fruitless spiral is searched
 *   again at each end of the rotation range.
 *
 * In each state:
 * 1. learning by examples — when the experience base holds the state, the next move of the
 *    stored sequence with the lowest remaining total E (§6.7.1), unless that move already
 *    failed in this state during this assembly;
 * 2. while the base is empty, a random start move (§6.5), once per assembly;
 * 3. learning by induction — the corrective-move search tree of Fig. 6.4 (InductionSearch),
 *    skipping the moves that failed in this state during this assembly.
 * A corrective move that makes things worse (E rises) is undone at once and the next leaf of
 * the same state's tree is tried from where it started, so the tree of Fig. 6.4 is searched
 * from one place rather than walked away from it. A rotation that leaves the state unchanged (teeth resting
 * on teeth: no force says which way) is neither success nor failure: the rotation search of §5.6 goes on the
 * same way up to the profile's rotation limit, then jumps to the other side. When a state's tree is spent,
 * the spiral search of §5.6. The experience itself is updated by the caller after the assembly
 * (ExperienceStore::persistAssembly, or ExperienceBase::addSequence without a database).
 *
 * With Examples::Ignore it is the same strategy by induction alone (`learn --strategy
 * induction`): it never consults the experience and makes no random start moves, so that an
 * engineer can measure what learning by examples adds on the same parts.
 */
class LearnedStrategy : public AssemblyStrategy
{
public:
    enum class Examples { Follow, Ignore };

    LearnedStrategy(const learning::TuningProfile &profile, const learning::ExperienceBase &experience,
                    std::uint64_t seed, Examples examples = Examples::Follow);

    QString name() const override
    {
        return m_examples == Examples::Follow ? QStringLiteral("learned") : QStringLiteral("induction");
    }
    void beginAssembly(int ordinal) override;
    void restarted() override;
    std::optional<learning::Move> nextMove(const Observation &now, learning::TaskPhase phase) override;
    void moveDone(const Observation &before, const learning::Move &move, const Observation &after,
                  learning::MoveOutcome outcome) override;

private:
    bool failedIn(learning::StateKey state, const learning::Move &move) const;
    /// The shaft's rotation from the nominal phase, in rotation increments.
    int stepsFromNominal(const Observation &now) const;
    /// The rotation from @p from to @p to increments (to != from), capped at Move::kMaxSteps.
    static learning::Move turn(int from, int to);
    std::optional<learning::Move> rotationSearch(const Observation &now, const learning::Move &move);
    /// @p move, or first a retract that eases the contact when fine motion presses hard.
    learning::Move easedFirst(const Observation &now, const learning::Move &move);
    /// The next move of the spiral search; for a spline, passes again at both ends of the rotation range.
    std::optional<learning::Move> spiralMove(const Observation &now);

    learning::TuningProfile m_profile;
    const learning::ExperienceBase &m_experience;
    Examples m_examples;
    /// The stored continuation for @p key, unless examples are ignored.
    std::optional<learning::ExperienceBase::Continuation> example(learning::StateKey key) const;
    learning::InductionSearch m_induction;
    SpiralPath m_spiral;
    std::unordered_map<learning::StateKey, std::unordered_set<std::uint8_t>> m_failed;
    bool m_randomDone = false;
    int m_limitSteps = 10; ///< rotation limit in θ increments
    int m_largestSearchSize = 1; ///< the largest of the profile's search sizes, in increments
    int m_exhaustedSigns = 0; ///< bit 0: + side searched to the limit, bit 1: − side
    std::optional<learning::Move> m_rotating; ///< the rotation search in progress
    std::optional<int> m_meshSteps; ///< phase (increments from nominal) where a probe felt the teeth bite
    int m_probes = 0; ///< phase probes made on teeth-on-teeth (2: both ends; 3: probing over)
    int m_probeSign = 0; ///< the way of the last probe
    int m_probeRounds = 0; ///< probe pairs started again after a lateral correction
    bool m_probing = false; ///< the move in progress is a probe
    bool m_spiralling = false; ///< the spiral search is under way
    int m_spiralPass = 0; ///< 0 at the nominal phase, then 1 and 2 at the ends of the rotation range
    int m_spiralX = 0; ///< where the spiral has taken the shaft from its start, X/Y increments
    int m_spiralY = 0;
    int m_fineFailures = 0; ///< failed corrective moves in fine motion this assembly
    int m_faceSteps = 0; ///< steps made towards a moment-only contact's side this assembly
    bool m_faceStepping = false; ///< the move in progress is such a step
    bool m_faceContinue = false; ///< the last step left the same moment: step on
    int m_faceAxis = 3; ///< the moment (3: Mx, 4: My) the steps follow
    int m_faceSign = 0; ///< its sign when the steps began
    std::optional<learning::Move> m_afterEase; ///< the move to make once eased off
    bool m_easing = false; ///< the move in progress eases off the contact
    bool m_pushSpent = false; ///< a push in fine motion did not ride down, and nothing has moved since
    bool m_chamferTurned = false; ///< turned once against the Mz of teeth part way down the tooth chamfers
    bool m_pushAfterTurn = false; ///< that turn was the last move: the push comes next

    struct Search
    {
        bool active = false;
        learning::StateKey origin = learning::kNoStateKey;
        std::vector<learning::Move> candidates;
    };
    Search m_search; ///< the tree being searched (continues after an undo or a neutral move)
    std::optional<learning::Move> m_pendingUndo;
    bool m_undoing = false;
    learning::TaskPhase m_lastPhase = learning::TaskPhase::Approach;
};

} // namespace sc::core::assembly
