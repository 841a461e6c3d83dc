#include "ui/TuningSampleRecorder.h"

#include "calibration/Units.h"
#include "core/learning/Discretiser.h"
#include "core/learning/LevelWeights.h"
#include "core/learning/TuningProfile.h"
#include "core/profiles/NoiseFloor.h"
#include "core/storage/ExperienceStore.h"

#include <algorithm>
#include <cmath>
#include <random>

namespace sc::ui {

using namespace sc::core::learning;

std::vector<AssemblyRecord> TuningSampleRecorder::generate(int count, std::uint64_t seed)
{
    const TuningProfile profile;
    const Discretiser discretiser(profile);
    const LevelWeights weights(profile);
    core::profiles::NoiseFloor::Sigma sigma {0.1, 0.1, 0.1, 0.003, 0.003, 0.003};
    if (auto s = core::profiles::NoiseFloor::thesisSensor())
        sigma = *s;
    std::mt19937_64 rng(seed);
    std::normal_distribution<double> unit(0.0, 1.0);
    std::uniform_real_distribution<double> u01(0.0, 1.0);
    const auto noise = [&](std::size_t axis) { return sigma[axis] * unit(rng); };

    std::vector<AssemblyRecord> out;
    for (int n = 0; n < count; ++n) {
        AssemblyRecord a;
        a.ordinal = n;
        a.seed = seed + static_cast<std::uint64_t>(n);
        a.profileName = profile.name;
        a.profileVersion = profile.version;
        a.success = true;
        // Initial lateral error (mm) and its direction; learning shortens the search over the batch.
        const double offset = 0.5 + 2.5 * u01(rng);
        const double dir = 2.0 * calibration::units::kPi * u01(rng);
        const int searchMoves = std::max(2, static_cast<int>(14.0 * std::exp(-n / 8.0) + 3.0 * u01(rng)));
        const int insertMoves = 6 + static_cast<int>(6.0 * u01(rng));
        State before;
        before.phase = TaskPhase::Approach;
        double eBefore = 0.0;
        core::cell::Pose pose {0.0, 0.0, 0.05, 0.0};
        int index = 0;
        const auto push = [&](TaskPhase phase, Move move, const calibration::Wrench &w, bool progress) {
            MoveRecord m;
            m.index = index++;
            m.phase = phase;
            m.move = move;
            pose.z -= move.kind == MoveKind::InsertZ ? profile.increments.z : 0.0;
            m.commanded = pose;
            m.wrench = w;
            m.stateBefore = before;
            m.eBefore = eBefore;
            m.state = discretiser.discretise(w, phase);
            m.e = weights.evaluate(m.state);
            m.outcome = progress
                ? MoveOutcome::Progressed
                : (LevelWeights::succeeded(m.eBefore, m.e) ? MoveOutcome::Succeeded : MoveOutcome::Failed);
            before = m.state;
            eBefore = m.e;
            a.moves.push_back(m);
        };
        calibration::Wrench w;
        // Approach: free air, then the guarded move lands on the face.
        for (std::size_t i = 0; i < 6; ++i)
            w[i] = noise(i);
        push(TaskPhase::Approach, Move(MoveKind::GuardedApproach), w, true);
        double fz = -(10.0 + 10.0 * u01(rng));
        double lateral = offset;
        for (int s = 0; s < searchMoves; ++s) {
            // Moments point toward the offset (§5.1): lever of the offset (mm → m) times Fz.
            w[0] = 0.6 * lateral * std::cos(dir) + noise(0);
            w[1] = 0.6 * lateral * std::sin(dir) + noise(1);
            w[2] = fz + noise(2);
            w[3] = std::fabs(fz) * lateral * 1e-3 * 6.0 * std::sin(dir) + noise(3);
            w[4] = -std::fabs(fz) * lateral * 1e-3 * 6.0 * std::cos(dir) + noise(4);
            w[5] = 0.12 * (u01(rng) - 0.5) * (lateral / 3.0) + noise(5);
            const bool xMove = std::fabs(std::cos(dir)) > std::fabs(std::sin(dir));
            push(TaskPhase::FineMotion,
                 Move(xMove ? (std::cos(dir) > 0 ? MoveKind::MinusX : MoveKind::PlusX)
                            : (std::sin(dir) > 0 ? MoveKind::MinusY : MoveKind::PlusY)),
                 w, false);
            lateral *= 0.55 + 0.35 * u01(rng);
            fz *= 0.85 + 0.1 * u01(rng);
        }
        // Insertion steps: light sliding friction, then the bottom.
        for (int s = 0; s < insertMoves; ++s) {
            const bool bottom = s == insertMoves - 1;
            w[0] = 0.8 * unit(rng) + noise(0);
            w[1] = 0.8 * unit(rng) + noise(1);
            w[2] = bottom ? -(31.0 + 6.0 * u01(rng)) : -(2.0 + 6.0 * u01(rng)) + noise(2);
            w[3] = 0.02 * unit(rng) + noise(3);
            w[4] = 0.02 * unit(rng) + noise(4);
            w[5] = 0.01 * unit(rng) + noise(5);
            push(TaskPhase::Insertion, Move(MoveKind::InsertZ), w, !bottom);
        }
        a.cycleTimeS = static_cast<double>(a.moves.size());
        out.push_back(std::move(a));
    }
    return out;
}

calibration::Expected<int> TuningSampleRecorder::record(core::storage::Database &database, int count,
                                                        std::uint64_t seed)
{
    core::storage::ExperienceStore store(database);
    int stored = 0;
    for (AssemblyRecord &a : generate(count, seed)) {
        auto ok = store.persistAssembly(a, nullptr);
        if (!ok)
            return ok.error();
        ++stored;
    }
    return stored;
}

} // namespace sc::ui
