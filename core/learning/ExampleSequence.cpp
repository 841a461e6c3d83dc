#include "core/learning/ExampleSequence.h"

#include <algorithm>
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
        Move move = r.move;
        if (auto it = at.find(key); it != at.end()) {
            // A loop back to an earlier state: drop the steps since then. Copy the index first,
            // because the loop below erases the entry `it` points to.
            const std::size_t loopStart = it->second;
            // A run of insertion steps that all progressed and kept returning to this state is a
            // free insertion: remembered as the one guarded command of §5.7 that makes it.
            const bool freeRun = r.move.kind == MoveKind::InsertZ && carriedTask(r.outcome)
                && std::all_of(path.begin() + static_cast<std::ptrdiff_t>(loopStart), path.end(),
                               [](const Candidate &c) {
                                   return c.carried
                                       && (c.step.move.kind == MoveKind::InsertZ
                                           || c.step.move.kind == MoveKind::GuardedInsert);
                               });
            if (freeRun)
                move = Move(MoveKind::GuardedInsert);
            for (std::size_t i = loopStart; i < path.size(); ++i)
                at.erase(path[i].step.state);
            path.resize(loopStart);
        }
        // In a quiet insertion state nothing needs correcting: the step the example keeps is the
        // free insertion, which makes in one command what the steps would.
        if (move.kind == MoveKind::InsertZ && carriedTask(r.outcome) && r.stateBefore.isQuiet()
            && r.stateBefore.phase == TaskPhase::Insertion)
            move = Move(MoveKind::GuardedInsert);
        at.emplace(key, path.size());
        path.push_back({SequenceStep {key, move, r.eBefore}, carriedTask(r.outcome)});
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
