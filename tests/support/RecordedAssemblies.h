#pragma once

// Recorded assemblies made up for the tests that read runs back (StoredRunReader, the learning
// curves): a few moves each, with known task moves and visited states.

#include "core/learning/AssemblyRecord.h"
#include "core/learning/LevelWeights.h"
#include "core/learning/Move.h"
#include "core/learning/MoveRecord.h"
#include "core/learning/State.h"
#include "core/learning/TuningProfile.h"

#include <QString>

#include <initializer_list>

namespace sc::tests::recorded {

using namespace sc::core::learning;

inline State st(TaskPhase phase, std::initializer_list<int> levels)
{
    State s;
    s.phase = phase;
    std::size_t i = 0;
    for (int l : levels)
        s.levels[i++] = static_cast<std::int8_t>(l);
    return s;
}

inline MoveRecord rec(int index, State before, Move move, MoveOutcome outcome, State after)
{
    MoveRecord r;
    r.index = index;
    r.phase = after.phase;
    r.move = move;
    r.stateBefore = before;
    r.state = after;
    const LevelWeights w {TuningProfile {}};
    r.eBefore = w.evaluate(before);
    r.e = w.evaluate(after);
    r.outcome = outcome;
    return r;
}

/// An assembly: approach onto a face whose My level is @p face, @p failed failed tries, one
/// correction, insertion: 3 + failed moves, of which 3 carry the task (2 when the insertion stalls).
inline AssemblyRecord assembly(int ordinal, const QString &strategy, bool success, int failed, int face,
                               const QString &part = QStringLiteral("spline"))
{
    using P = TaskPhase;
    using K = MoveKind;
    using O = MoveOutcome;
    const State free = st(P::Approach, {0, 0, 0, 0, 0, 0});
    const State onFace = st(P::FineMotion, {0, 0, -2, 0, face, 0});
    const State worse = st(P::FineMotion, {0, 0, -3, 0, face + 1, 0});
    const State in = st(P::Insertion, {0, 0, 0, 0, 0, 0});
    AssemblyRecord a;
    a.ordinal = ordinal;
    a.strategy = strategy;
    a.part = part;
    a.seed = 7;
    a.success = success;
    a.abortReason = success ? QString() : QStringLiteral("second jam");
    a.cycleTimeS = 5.0 + 0.5 * failed;
    a.profileName = QStringLiteral("thesis-default");
    a.profileVersion = 1;
    int i = 0;
    a.moves.push_back(rec(i++, free, Move(K::GuardedApproach), O::Progressed, onFace));
    for (int k = 0; k < failed; ++k)
        a.moves.push_back(rec(i++, onFace, Move(K::PlusX), O::Failed, worse));
    a.moves.push_back(rec(i++, failed > 0 ? worse : onFace, Move(K::MinusX), O::Succeeded, in));
    a.moves.push_back(rec(i++, in, Move(K::InsertZ), success ? O::Progressed : O::Stalled, in));
    a.visitedStates = failed > 0 ? 4 : 3;
    a.newStates = ordinal == 0 ? a.visitedStates : 1;
    return a;
}

} // namespace sc::tests::recorded
