#include "core/learning/ExperienceBase.h"

#include <algorithm>
#include <limits>

namespace sc::core::learning {

namespace {
constexpr int kInitialBits = 10;
}

ExperienceBase::ExperienceBase()
{
    reset();
}

void ExperienceBase::reset()
{
    m_sequences.clear();
    m_indexById.clear();
    m_bits = kInitialBits;
    m_slots.assign(std::size_t {1} << m_bits, Slot {});
    m_size = 0;
    m_steps = 0;
    m_nextId = 1;
}

const ExampleSequence *ExperienceBase::sequence(std::uint32_t id) const
{
    if (id >= m_indexById.size() || m_indexById[id] == 0)
        return nullptr;
    return &m_sequences[m_indexById[id] - 1];
}

std::optional<ExperienceBase::Continuation> ExperienceBase::stepOf(std::uint32_t sequenceId,
                                                                   std::uint32_t position) const
{
    const ExampleSequence *seq = sequence(sequenceId);
    if (!seq || position >= seq->steps.size())
        return std::nullopt;
    double remaining = 0.0;
    for (std::size_t i = position; i < seq->steps.size(); ++i)
        remaining += seq->steps[i].e;
    return Continuation {seq->steps[position].move, remaining, sequenceId, position,
                         static_cast<std::uint32_t>(seq->steps.size() - position)};
}

std::uint32_t ExperienceBase::addSequence(std::vector<SequenceStep> steps, std::int64_t assemblyId,
                                          std::uint32_t id)
{
    if (steps.empty())
        return 0;
    if (id == 0 || sequence(id) != nullptr)
        id = m_nextId;
    m_nextId = std::max(m_nextId, id + 1);

    ExampleSequence seq;
    seq.id = id;
    seq.assemblyId = assemblyId;
    seq.steps = std::move(steps);

    // Remaining totals from the end backwards; each step is offered to its state's slot.
    double remaining = 0.0;
    for (std::size_t p = seq.steps.size(); p-- > 0;) {
        const SequenceStep &st = seq.steps[p];
        remaining += st.e;
        Slot c;
        c.key = st.state;
        c.sequenceId = id;
        c.position = static_cast<std::uint32_t>(p);
        c.remainingSteps = static_cast<std::uint16_t>(
            std::min<std::size_t>(seq.steps.size() - p, std::numeric_limits<std::uint16_t>::max()));
        c.move = st.move.code();
        c.remainingE = remaining;
        offer(c);
    }
    m_steps += seq.steps.size();
    if (m_indexById.size() <= id)
        m_indexById.resize(static_cast<std::size_t>(id) + 1, 0);
    m_sequences.push_back(std::move(seq));
    m_indexById[id] = m_sequences.size();
    return id;
}

void ExperienceBase::offer(const Slot &c)
{
    if ((m_size + 1) * 2 > m_slots.size())
        grow();
    const std::size_t mask = m_slots.size() - 1;
    for (std::size_t i = hash(c.key, m_bits);; i = (i + 1) & mask) {
        Slot &s = m_slots[i];
        if (s.key == kNoStateKey) {
            s = c;
            ++m_size;
            return;
        }
        if (s.key == c.key) {
            const bool better = c.remainingE < s.remainingE
                || (c.remainingE == s.remainingE && c.remainingSteps < s.remainingSteps);
            if (better)
                s = c;
            return;
        }
    }
}

void ExperienceBase::grow()
{
    std::vector<Slot> old = std::move(m_slots);
    ++m_bits;
    m_slots.assign(std::size_t {1} << m_bits, Slot {});
    const std::size_t mask = m_slots.size() - 1;
    for (const Slot &s : old) {
        if (s.key == kNoStateKey)
            continue;
        std::size_t i = hash(s.key, m_bits);
        while (m_slots[i].key != kNoStateKey)
            i = (i + 1) & mask;
        m_slots[i] = s;
    }
}

} // namespace sc::core::learning
