// Simulated cell throughput. Issue 4 asks for at least 200,000 quasi-static pose solves per
// second on one core (Release build). items_per_second is the figure.
#include "core/sim/ContactSolver.h"
#include "core/sim/MeshingSimulation.h"
#include "core/sim/SimRandom.h"
#include "core/sim/SimulatedCell.h"

#include <benchmark/benchmark.h>

#include <vector>

using namespace sc::core::sim;

namespace {

ContactSolver makeSolver(bool spline)
{
    auto s = ContactSolver::create(spline ? PartProfile::spline() : PartProfile::plain(), PcdProfile {});
    if (!s)
        std::abort();
    return *s;
}

/// Poses an assembly meets: 80 % around first contact with the errors of §6.5/§3.3 (σ 0.5 mm,
/// ±10°), from 1 mm above the face to 3 mm in; 20 % inserting deeper with a meshed shaft.
std::vector<PoseQuery> assemblyPoses(int n)
{
    SimRandom rng(123);
    std::vector<PoseQuery> v(static_cast<std::size_t>(n));
    for (auto &q : v) {
        if (rng.uniform01() < 0.8) {
            // Approach, search and first contact: the full part errors.
            q.offsetX = 0.5e-3 * rng.gaussian();
            q.offsetY = 0.5e-3 * rng.gaussian();
            q.phase = rng.uniform(-0.1745, 0.1745);
            q.depth = rng.uniform(-1e-3, 3e-3);
        } else {
            // Insertion: only a meshed, nearly centred shaft gets deep (robot errors of Table XII).
            q.offsetX = 0.05e-3 * rng.gaussian();
            q.offsetY = 0.05e-3 * rng.gaussian();
            q.phase = rng.uniform(-0.002, 0.002);
            q.depth = rng.uniform(3e-3, 25.4e-3);
        }
        q.sensorYaw = q.phase;
    }
    return v;
}

void BM_PoseSolveCold(benchmark::State &state)
{
    const ContactSolver solver = makeSolver(state.range(0) != 0);
    const auto poses = assemblyPoses(4096);
    PoseSolution out;
    std::size_t i = 0;
    for (auto _ : state) {
        solver.solve(poses[i], out);
        benchmark::DoNotOptimize(out.wrench.v[2]);
        i = (i + 1) & 4095;
    }
    state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_PoseSolveCold)->Arg(1)->Arg(0)->ArgName("spline");

/// An insertion as the cell runs it: 0.1 mm steps from 2 mm above to the bottom, laterally off
/// by 0.4 mm (chamfer crossing, then one-point contact), each solve warm-started from the last.
void BM_PoseSolveWarmInsertion(benchmark::State &state)
{
    const ContactSolver solver = makeSolver(true);
    std::vector<PoseQuery> path;
    for (double d = -2e-3; d <= 25.4e-3; d += 0.1e-3) {
        PoseQuery q;
        q.offsetX = 0.4e-3;
        q.offsetY = -0.1e-3;
        q.depth = d;
        path.push_back(q);
    }
    PoseSolution out;
    std::size_t i = 0;
    for (auto _ : state) {
        PoseQuery q = path[i];
        q.warm = i == 0 ? nullptr : &out;
        solver.solve(q, out);
        benchmark::DoNotOptimize(out.wrench.v[2]);
        i = i + 1 == path.size() ? 0 : i + 1;
    }
    state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_PoseSolveWarmInsertion);

/// The whole cell: a robot move (quantisation, Table XII errors, solve, latches) and one DAQ sample
/// (inverse chain, noise, 16-bit quantisation).
void BM_CellMoveAndSample(benchmark::State &state)
{
    auto cell = SimulatedCell::create(SimulatedCellConfig {});
    if (!cell)
        std::abort();
    SimulatedCell &c = **cell;
    const double hx = c.config().robot.holeX;
    int k = 0;
    for (auto _ : state) {
        const double depth = -2e-3 + 0.1e-3 * (k % 60);
        (void)c.moveTo({hx + 0.3e-3, 0.0, -depth, 0.0});
        benchmark::DoNotOptimize(c.sample().counts[2]);
        ++k;
    }
    state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_CellMoveAndSample);

void BM_MeshingSimulation(benchmark::State &state)
{
    MeshingSimulation::Settings s;
    s.attempts = 39000;
    auto sim = MeshingSimulation::create(s);
    for (auto _ : state)
        benchmark::DoNotOptimize(sim->run().meanDeg);
    state.SetItemsProcessed(state.iterations() * s.attempts);
}
BENCHMARK(BM_MeshingSimulation);

} // namespace

BENCHMARK_MAIN();
