#include "core/learning/ExampleSequence.h"

#include <unordered_map>

namespace sc::core::learning {

double ExampleSequence::totalE() const
{
    double sum = 0.0;
    for (const auto &s : steps)
        sum += s.e;
    return sum;
}

std::vector<SequenceStep> ExampleSequence::extract(std::span<const MoveRecord> moves)
{
    struct Candidate
    {
        SequenceStep step;
        bool carried;
    };
    std::vector<Candidate> path;
    path.reserve(moves.size());
    std::unordered_map<StateKey, std::size_t> at; // state → its index in path
    for (const MoveRecord &r : moves) {
        const StateKey key = r.stateBefore.key();
        if (auto it = at.find(key); it != at.end()) {
            // A loop back to an earlier state: drop the steps since then. Copy the index first,
            // because the loop below erases the entry `it` points to.
            const std::size_t loopStart = it->second;
            for (std::size_t i = loopStart; i < path.size(); ++i)
                at.erase(path[i].step.state);
            path.resize(loopStart);
        }
        at.emplace(key, path.size());
        path.push_back({SequenceStep {key, r.move, r.eBefore}, carriedTask(r.outcome)});
    }
    std::vector<SequenceStep> out;
    out.reserve(path.size());
    for (const Candidate &c : path) {
        if (c.carried)
            out.push_back(c.step);
    }
    return out;
}

} // namespace sc::core::learning
