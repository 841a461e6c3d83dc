// Learning library benchmarks (issue 5 targets): experience lookup ≤ 1 µs median with 10⁶ stored
// states; persisting one assembly ≤ 1 ms on a real SQLite file.
//   cmake --build build --target bench_learning && build/tests/bench/bench_learning
#include "core/learning/ExperienceBase.h"
#include "core/learning/LevelWeights.h"
#include "core/learning/TuningProfile.h"
#include "core/storage/Database.h"
#include "core/storage/ExperienceStore.h"

#include <QCoreApplication>
#include <QStandardPaths>
#include <QTemporaryDir>

#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>
#include <vector>

using namespace sc::core::learning;
using namespace sc::core::storage;

namespace {

constexpr std::uint32_t kStateSpace = 11u * 11u * 11u * 11u * 11u * 11u * 3u; // every valid State

/// The n-th valid state key, scattered over the state space (1000003 is prime and does not divide it).
StateKey scatteredKey(std::uint32_t n)
{
    std::uint32_t x = static_cast<std::uint32_t>((static_cast<std::uint64_t>(n) * 1000003u) % kStateSpace);
    State s;
    for (std::size_t a = 0; a < kAxes; ++a, x /= 11)
        s.levels[a] = static_cast<std::int8_t>(static_cast<int>(x % 11) - 5);
    s.phase = static_cast<TaskPhase>(x % 3);
    return s.key();
}

/// 50,000 examples of 20 distinct steps each: 10⁶ stored states.
const ExperienceBase &millionStateBase()
{
    static const ExperienceBase base = [] {
        ExperienceBase b;
        constexpr std::uint32_t kSequences = 50000, kSteps = 20;
        for (std::uint32_t q = 0; q < kSequences; ++q) {
            std::vector<SequenceStep> steps;
            steps.reserve(kSteps);
            for (std::uint32_t i = 0; i < kSteps; ++i)
                steps.push_back({scatteredKey(q * kSteps + i),
                                 Move(MoveKind::PlusX, 1 + static_cast<int>(i % 2)),
                                 static_cast<double>(kSteps - i)});
            b.addSequence(std::move(steps), q + 1);
        }
        return b;
    }();
    return base;
}

/// Random probe keys: present ones (hit) or absent ones (miss).
std::vector<StateKey> probes(bool hit)
{
    std::vector<StateKey> keys;
    std::uint64_t r = 88172645463325252ull;
    for (int i = 0; i < 1 << 16; ++i) {
        r ^= r << 13;
        r ^= r >> 7;
        r ^= r << 17;
        const auto n = static_cast<std::uint32_t>(r % 1000000u);
        keys.push_back(scatteredKey(hit ? n : 1000000u + n));
    }
    return keys;
}

void BM_ExperienceLookup(benchmark::State &state)
{
    const ExperienceBase &base = millionStateBase();
    if (base.stateCount() != 1000000u) {
        state.SkipWithError("the base does not hold 10^6 states");
        return;
    }
    const bool hit = state.range(0) != 0;
    const std::vector<StateKey> keys = probes(hit);
    std::size_t i = 0, found = 0;
    for (auto _ : state) {
        const auto c = base.lookup(keys[i]);
        found += c.has_value() ? 1 : 0;
        benchmark::DoNotOptimize(c);
        i = (i + 1) & (keys.size() - 1);
    }
    if (hit && found != static_cast<std::size_t>(state.iterations()))
        state.SkipWithError("a stored state was not found");
    state.counters["states"] = static_cast<double>(base.stateCount());
}
BENCHMARK(BM_ExperienceLookup)->Arg(1)->Arg(0)->ArgName("hit")->Repetitions(9)->ReportAggregatesOnly(true);

AssemblyRecord syntheticAssembly(int moves, bool success)
{
    AssemblyRecord a;
    a.success = success;
    a.strategy = QStringLiteral("learned");
    a.profileName = QStringLiteral("thesis-default");
    a.profileVersion = 1;
    a.cycleTimeS = moves;
    const LevelWeights w {TuningProfile {}};
    State before;
    before.phase = TaskPhase::Approach;
    for (int i = 0; i < moves; ++i) {
        MoveRecord m;
        m.index = i;
        m.phase = i < moves / 2 ? TaskPhase::FineMotion : TaskPhase::Insertion;
        m.move = Move(static_cast<MoveKind>(1 + i % 8));
        m.commanded = {0.1 + 1e-4 * i, 0.2, 0.05 - 4e-4 * i, 0.0};
        m.wrench.v = {0.1 * (i % 7), -0.2 * (i % 5), -3.0 * (i % 9), 0.01, -0.02, 0.003};
        m.stateBefore = before;
        m.eBefore = w.evaluate(before);
        m.state.phase = m.phase;
        m.state.levels = {static_cast<std::int8_t>(i % 3 - 1),
                          static_cast<std::int8_t>(i % 2),
                          static_cast<std::int8_t>(-(i % 5)),
                          0,
                          0,
                          0};
        m.e = w.evaluate(m.state);
        m.outcome = i % 3 == 0 ? MoveOutcome::Failed : MoveOutcome::Succeeded;
        before = m.state;
        a.moves.push_back(m);
    }
    return a;
}

/// One complete assembly (row, moves, visited states, example) in one transaction, WAL file on disk.
void BM_PersistAssembly(benchmark::State &state)
{
    QTemporaryDir dir;
    auto db = Database::open(dir.filePath(QStringLiteral("bench.db")));
    if (!db) {
        state.SkipWithError(qPrintable(db.error().toString()));
        return;
    }
    {
        ExperienceStore store(**db);
        ExperienceBase base;
        AssemblyRecord a = syntheticAssembly(static_cast<int>(state.range(0)), state.range(1) != 0);
        for (auto _ : state) {
            ++a.ordinal;
            auto r = store.persistAssembly(a, &base);
            if (!r) {
                state.SkipWithError(qPrintable(r.error().toString()));
                break;
            }
        }
        state.counters["moves"] = static_cast<double>(a.moves.size());
        state.counters["examples"] = static_cast<double>(base.sequenceCount());
    }
}
// 14 moves ≈ a learned assembly (14 s, §7.3.10); 110 ≈ an early one (107 s); a failed one stores no example.
BENCHMARK(BM_PersistAssembly)
    ->Args({14, 1})
    ->Args({40, 1})
    ->Args({110, 1})
    ->Args({110, 0})
    ->ArgNames({"moves", "success"})
    ->Unit(benchmark::kMicrosecond)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true);

} // namespace

int main(int argc, char **argv)
{
    QCoreApplication app(argc, argv); // Qt Sql needs an application object
    QStandardPaths::setTestModeEnabled(true);
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv))
        return 1;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
