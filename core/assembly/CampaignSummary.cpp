#include "core/assembly/CampaignSummary.h"

#include <algorithm>

namespace sc::core::assembly {

CampaignSummary CampaignSummary::of(std::span<const AssemblyResult> results, int excludeFirst)
{
    CampaignSummary s;
    s.assemblies = static_cast<int>(results.size());
    long long moves = 0, taskMoves = 0, visited = 0, fresh = 0;
    double cycle = 0.0;
    for (const AssemblyResult &r : results) {
        if (r.success)
            ++s.successes;
        if (r.index >= excludeFirst) {
            moves += r.moves;
            taskMoves += r.taskMoves;
        }
        visited += r.visitedStates;
        fresh += r.newStates;
        cycle += r.cycleTimeS;
    }
    if (s.assemblies > 0) {
        s.successRate = static_cast<double>(s.successes) / s.assemblies;
        s.meanCycleTimeS = cycle / s.assemblies;
    }
    if (moves > 0)
        s.giS = static_cast<double>(taskMoves) / static_cast<double>(moves);
    if (visited > 0)
        s.giL = static_cast<double>(fresh) / static_cast<double>(visited);
    const auto mean = [](std::span<const AssemblyResult> part) {
        if (part.empty())
            return 0.0;
        double sum = 0.0;
        for (const AssemblyResult &r : part)
            sum += r.moves;
        return sum / static_cast<double>(part.size());
    };
    s.meanMovesFirst10 = mean(results.first(std::min<std::size_t>(10, results.size())));
    s.meanMovesLast20 = mean(results.last(std::min<std::size_t>(20, results.size())));
    return s;
}

} // namespace sc::core::assembly
