// Speed targets of issue 5: complete simulated assemblies per second with the fixed strategy,
// and the thesis' 39,000-assembly campaign (§7.2) with learning and persistence (real SQLite
// file, one transaction per assembly). Run a Release build:
//   cmake --build build/bench --target bench_assembly && build/bench/tests/bench/bench_assembly
// SPLINECELL_BENCH_CAMPAIGN=39000 runs the whole campaign in the campaign benchmark.
#include "core/assembly/Campaign.h"
#include "core/storage/Database.h"

#include <QTemporaryDir>

#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdlib>

using namespace sc::core;

namespace {

assembly::CampaignOptions options(const char *strategy, const char *part, int n)
{
    assembly::CampaignOptions o;
    o.assemblies = n;
    o.seed = 1;
    o.strategy = QString::fromLatin1(strategy);
    o.part = QString::fromLatin1(part);
    return o;
}

} // namespace

/// Fixed strategy, no database: complete assemblies per second (target ≥ 2,000/s).
static void BM_FixedAssemblies(benchmark::State &state)
{
    const char *part = state.range(0) ? "spline" : "plain";
    const int n = 200;
    std::int64_t assemblies = 0;
    for (auto _ : state) {
        auto report = assembly::Campaign::run(options("fixed", part, n), nullptr);
        if (!report) {
            state.SkipWithError(qPrintable(report.error().toString()));
            return;
        }
        assemblies += n;
        benchmark::DoNotOptimize(report->summary.successRate);
    }
    state.counters["assemblies/s"] = benchmark::Counter(double(assemblies), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_FixedAssemblies)
    ->Arg(1)
    ->Arg(0)
    ->ArgName("spline")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

/// Learned strategy with persistence: the campaign (target: 39,000 in ≤ 30 s on one core).
static void BM_LearnedCampaignPersisted(benchmark::State &state)
{
    const char *env = std::getenv("SPLINECELL_BENCH_CAMPAIGN");
    const int n = env ? std::max(1, std::atoi(env)) : 2000;
    for (auto _ : state) {
        state.PauseTiming();
        QTemporaryDir dir;
        auto db = storage::Database::open(dir.filePath(QStringLiteral("campaign.db")));
        if (!db) {
            state.SkipWithError(qPrintable(db.error().toString()));
            return;
        }
        state.ResumeTiming();
        const auto t0 = std::chrono::steady_clock::now();
        auto report = assembly::Campaign::run(options("learned", "spline", n), db->get());
        const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        state.counters["s_for_39000"] = seconds * 39000.0 / n;
        if (!report) {
            state.SkipWithError(qPrintable(report.error().toString()));
            return;
        }
        state.counters["success_rate"] = report->summary.successRate;
        state.PauseTiming();
        db->reset();
        state.ResumeTiming();
    }
    state.counters["assemblies"] = n;
    state.counters["assemblies/s"]
        = benchmark::Counter(double(n) * double(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_LearnedCampaignPersisted)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();

BENCHMARK_MAIN();
