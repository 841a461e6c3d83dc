#include "core/learning/GradingIndices.h"

namespace sc::core::learning {

AssemblyTally GradingIndices::tally(int ordinal, std::span<const MoveRecord> moves,
                                    std::unordered_set<StateKey> &everVisited)
{
    AssemblyTally t;
    t.ordinal = ordinal;
    t.moves = static_cast<int>(moves.size());
    std::unordered_set<StateKey> mine;
    const auto visit = [&](const State &s) { mine.insert(s.key()); };
    if (!moves.empty())
        visit(moves.front().stateBefore);
    for (const MoveRecord &r : moves) {
        if (carriedTask(r.outcome))
            ++t.taskMoves;
        visit(r.state);
    }
    t.visitedStates = static_cast<int>(mine.size());
    for (const StateKey k : mine) {
        if (everVisited.insert(k).second)
            ++t.newStates;
    }
    return t;
}

std::optional<double> GradingIndices::giS(const AssemblyTally &t, int excludeFirst)
{
    if (t.ordinal < excludeFirst || t.moves == 0)
        return std::nullopt;
    return static_cast<double>(t.taskMoves) / t.moves;
}

std::optional<double> GradingIndices::giL(const AssemblyTally &t)
{
    if (t.visitedStates == 0)
        return std::nullopt;
    return static_cast<double>(t.newStates) / t.visitedStates;
}

GradingIndices::Summary GradingIndices::summarise(std::span<const AssemblyTally> tallies, int excludeFirst)
{
    Summary s;
    long long task = 0, moves = 0, fresh = 0, visited = 0;
    for (const AssemblyTally &t : tallies) {
        if (t.ordinal >= excludeFirst) {
            task += t.taskMoves;
            moves += t.moves;
            ++s.gradedForGiS;
        }
        fresh += t.newStates;
        visited += t.visitedStates;
    }
    if (moves > 0)
        s.giS = static_cast<double>(task) / static_cast<double>(moves);
    if (visited > 0)
        s.giL = static_cast<double>(fresh) / static_cast<double>(visited);
    return s;
}

} // namespace sc::core::learning
