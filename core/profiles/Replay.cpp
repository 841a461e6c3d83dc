#include "core/profiles/Replay.h"

#include "core/learning/Discretiser.h"
#include "core/learning/GradingIndices.h"
#include "core/profiles/RecordedAssemblies.h"

#include <unordered_set>

namespace sc::core::profiles {

using namespace sc::core::learning;

ReplayResult Replay::run(const std::vector<AssemblyRecord> &assemblies, const TuningProfile &candidate)
{
    const Discretiser discretiser(candidate);
    ReplayResult r;
    std::unordered_set<StateKey> visited, recordedVisited, all, recordedAll;
    std::vector<AssemblyTally> tallies, recordedTallies;
    std::vector<MoveRecord> moves;
    for (std::size_t a = 0; a < assemblies.size(); ++a) {
        const AssemblyRecord &rec = assemblies[a];
        const int ordinal = static_cast<int>(a);
        moves = rec.moves;
        for (std::size_t i = 0; i < moves.size(); ++i) {
            MoveRecord &m = moves[i];
            const calibration::Wrench before = i == 0 ? calibration::Wrench {} : rec.moves[i - 1].wrench;
            m.stateBefore = discretiser.discretise(before, rec.moves[i].stateBefore.phase);
            m.state = discretiser.discretise(m.wrench, rec.moves[i].state.phase);
            if (!(m.state == rec.moves[i].state))
                ++r.statesChanged;
            for (std::size_t axis = 0; axis < kAxes; ++axis) {
                ++r.levelHistogram[axis][static_cast<std::size_t>(m.state.levels[axis] + kMaxLevel)];
                r.readings[axis].push_back(m.wrench[axis]);
            }
            bool crossed = false;
            for (int f = 0; f < 3; ++f) {
                const ForceThreshold &t = candidate.threshold(f);
                const double v = m.wrench[static_cast<std::size_t>(f)];
                if (v < t.lower || v > t.upper) {
                    ++r.thresholdCrossingsPerAxis[static_cast<std::size_t>(f)];
                    crossed = true;
                }
            }
            if (crossed)
                ++r.thresholdCrossings;
            all.insert(m.state.key());
            recordedAll.insert(rec.moves[i].state.key());
        }
        if (!moves.empty()) {
            all.insert(moves.front().stateBefore.key());
            recordedAll.insert(rec.moves.front().stateBefore.key());
        }
        tallies.push_back(GradingIndices::tally(ordinal, moves, visited));
        recordedTallies.push_back(GradingIndices::tally(ordinal, rec.moves, recordedVisited));
        r.moves += static_cast<int>(moves.size());
    }
    r.assemblies = static_cast<int>(assemblies.size());
    r.distinctStates = static_cast<int>(all.size());
    r.recordedDistinctStates = static_cast<int>(recordedAll.size());
    r.giL = GradingIndices::summarise(tallies, candidate.gradingExcludeFirst).giL;
    r.recordedGiL = GradingIndices::summarise(recordedTallies, candidate.gradingExcludeFirst).giL;
    return r;
}

calibration::Expected<ReplayResult> Replay::run(const storage::Database &database,
                                                const TuningProfile &candidate,
                                                const std::vector<std::int64_t> &ids)
{
    auto assemblies = RecordedAssemblies::load(database, ids);
    if (!assemblies)
        return assemblies.error();
    return run(*assemblies, candidate);
}

} // namespace sc::core::profiles
