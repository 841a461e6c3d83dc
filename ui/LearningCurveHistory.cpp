#include "ui/LearningCurveHistory.h"

#include "core/storage/StoredRunReader.h"

namespace sc::ui {

calibration::Expected<std::vector<LearningCurveRun>>
LearningCurveHistory::load(const core::storage::Database &database, int excludeFirst)
{
    auto stored = core::storage::StoredRunReader::load(database, excludeFirst);
    if (!stored)
        return stored.error();
    return fromStored(*stored);
}

std::vector<LearningCurveRun>
LearningCurveHistory::fromStored(const std::vector<core::storage::StoredRun> &stored)
{
    std::vector<LearningCurveRun> runs;
    runs.reserve(stored.size());
    for (const auto &s : stored) {
        LearningCurveRun run;
        run.source = LearningCurveRun::Source::Database;
        run.strategy = s.strategy;
        run.part = s.part;
        run.seed = s.seed;
        run.startedAt = s.startedAt;
        run.firstAssemblyId = s.firstAssemblyId;
        run.points = s.points;
        runs.push_back(std::move(run));
    }
    return runs;
}

} // namespace sc::ui
