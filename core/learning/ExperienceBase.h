#pragma once

#include "core/learning/ExampleSequence.h"
#include "core/learning/Move.h"
#include "core/learning/State.h"

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

namespace sc::core::learning {

/**
 * @brief The experience base: example sequences of successful assemblies (§6.7.1) and, for
 * every state they contain, the continuation with the lowest remaining total E.
 *
 * "the algorithm compares the total value of both evaluation functions for the remaining
 * portion of assembly, and the one with a lower value over rides the other" (§6.7.1). The
 * remaining total E of step p of a sequence is Σ E over steps p…end. Ties go to the shorter
 * remainder, then to the older sequence.
 *
 * The best continuation per state is kept up to date as sequences are added, in an
 * open-addressing hash table keyed by StateKey, so a lookup is one probe sequence in a flat
 * array (about 24 bytes a state). Not thread-safe: the worker owns it.
 */
class ExperienceBase
{
public:
    /// What to do in a state: the next move of the best stored sequence through it.
    struct Continuation
    {
        Move move;
        double remainingE = 0.0;
        std::uint32_t sequenceId = 0;
        std::uint32_t position = 0; ///< index of the step in its sequence
        std::uint32_t remainingSteps = 0; ///< steps from this one to the end, this one included
    };

    ExperienceBase();

    /// Stores an example; returns its id (@p id when non-zero and unused, else the next free one).
    /// An empty sequence is not stored (returns 0).
    std::uint32_t addSequence(std::vector<SequenceStep> steps, std::int64_t assemblyId = 0,
                              std::uint32_t id = 0);

    /// The best continuation through @p state, nullopt for a state no example contains.
    std::optional<Continuation> lookup(StateKey state) const
    {
        const Slot *s = find(state);
        if (!s)
            return std::nullopt;
        // The code was made by Move::code(): decode it without re-validating (hot path).
        return Continuation {Move(static_cast<MoveKind>(s->move >> 4), s->move & 0x0F), s->remainingE,
                             s->sequenceId, s->position, s->remainingSteps};
    }
    /// True when some example passes through @p state (lookup() would answer).
    bool contains(StateKey state) const { return find(state) != nullptr; }

    /// Step @p position of sequence @p sequenceId as a continuation (to follow a sequence).
    std::optional<Continuation> stepOf(std::uint32_t sequenceId, std::uint32_t position) const;

    /// In the order added; pointers to its elements do not survive addSequence() or reset().
    const std::vector<ExampleSequence> &sequences() const { return m_sequences; }
    /// The sequence with @p id, or nullptr; valid until the next addSequence() or reset().
    const ExampleSequence *sequence(std::uint32_t id) const;
    /// Distinct states that have a continuation.
    std::size_t stateCount() const { return m_size; }
    /// Stored example sequences (one per successful learned assembly, or imported).
    std::size_t sequenceCount() const { return m_sequences.size(); }
    /// Steps over all sequences (a state in several sequences counts each time).
    std::size_t stepCount() const { return m_steps; }
    /// No example stored yet: LearnedStrategy then makes a random start move (§6.5).
    bool isEmpty() const { return m_sequences.empty(); }
    /// The id addSequence() gives when it is not given one: one above the largest id so far.
    std::uint32_t nextSequenceId() const { return m_nextId; }

    /// Forgets everything.
    void reset();

private:
    struct Slot
    {
        StateKey key = kNoStateKey;
        std::uint32_t sequenceId = 0;
        std::uint32_t position = 0;
        std::uint16_t remainingSteps = 0;
        std::uint8_t move = 0;
        double remainingE = 0.0;
    };

    static std::size_t hash(StateKey key, int bits)
    {
        return static_cast<std::size_t>((static_cast<std::uint64_t>(key) * 0x9E3779B97F4A7C15ull)
                                        >> (64 - bits));
    }
    const Slot *find(StateKey key) const
    {
        const std::size_t mask = m_slots.size() - 1;
        for (std::size_t i = hash(key, m_bits);; i = (i + 1) & mask) {
            const Slot &s = m_slots[i];
            if (s.key == key)
                return &s;
            if (s.key == kNoStateKey)
                return nullptr;
        }
    }
    void offer(const Slot &candidate);
    void grow();

    std::vector<ExampleSequence> m_sequences;
    std::vector<std::size_t> m_indexById; ///< sequence id → index in m_sequences + 1 (0: none)
    std::vector<Slot> m_slots;
    int m_bits = 0;
    std::size_t m_size = 0;
    std::size_t m_steps = 0;
    std::uint32_t m_nextId = 1;
};

} // namespace sc::core::learning
