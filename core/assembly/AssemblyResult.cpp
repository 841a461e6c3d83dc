#include "core/assembly/AssemblyResult.h"

#include "core/learning/AssemblyRecord.h"
#include "core/learning/GradingIndices.h"

namespace sc::core::assembly {

AssemblyResult AssemblyResult::of(int index, const learning::AssemblyRecord &record,
                                  const learning::AssemblyTally &tally, int gradingExcludeFirst,
                                  std::int64_t experienceStates)
{
    AssemblyResult r;
    r.index = index;
    r.strategy = record.strategy;
    r.part = record.part;
    r.success = record.success;
    r.abortReason = record.abortReason;
    r.moves = tally.moves;
    r.taskMoves = tally.taskMoves;
    r.visitedStates = tally.visitedStates;
    r.newStates = tally.newStates;
    r.cycleTimeS = record.cycleTimeS;
    r.giS = learning::GradingIndices::giS(tally, gradingExcludeFirst);
    r.giL = learning::GradingIndices::giL(tally);
    r.experienceStates = experienceStates;
    r.assemblyId = record.id;
    return r;
}

} // namespace sc::core::assembly
