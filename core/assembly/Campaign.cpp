#include "core/assembly/Campaign.h"

#include "core/assembly/AssemblyController.h"
#include "core/assembly/FixedStrategy.h"
#include "core/assembly/ForceReader.h"
#include "core/assembly/LearnedStrategy.h"
#include "core/assembly/OracleMoves.h"
#include "core/device/CancelToken.h"
#include "core/learning/ExampleSequence.h"
#include "core/learning/ExperienceBase.h"
#include "core/learning/GradingIndices.h"
#include "core/learning/TuningProfileValidator.h"
#include "core/profiles/BatchLock.h"
#include "core/sim/SimulatedRobotLink.h"
#include "core/sim/SimulatedSensorLink.h"
#include "core/storage/ExperienceStore.h"

#include <memory>
#include <optional>
#include <unordered_set>

namespace sc::core::assembly {

using calibration::makeError;

calibration::Expected<Campaign::Report> Campaign::run(const CampaignOptions &options,
                                                      storage::Database *database, const Progress &progress,
                                                      const device::CancelToken *cancel)
{
    if (options.assemblies < 1)
        return makeError(QStringLiteral("must be at least 1"), {}, 0, QStringLiteral("assemblies"));
    if (options.strategy != QLatin1String("learned") && options.strategy != QLatin1String("fixed")
        && options.strategy != QLatin1String("induction"))
        return makeError(
            QStringLiteral("'%1' is not a strategy (learned, fixed or induction)").arg(options.strategy), {},
            0, QStringLiteral("strategy"));
    if (options.part != QLatin1String("spline") && options.part != QLatin1String("plain"))
        return makeError(QStringLiteral("'%1' is not a part (spline or plain)").arg(options.part), {}, 0,
                         QStringLiteral("part"));
    if (const auto problems = learning::TuningProfileValidator::validate(options.profile); !problems.empty())
        return problems.front();

    sim::SimulatedCellConfig config = options.cell;
    config.part
        = options.part == QLatin1String("plain") ? sim::PartProfile::plain() : sim::PartProfile::spline();
    config.errors.seed = options.seed;
    auto created = sim::SimulatedCell::create(config);
    if (!created)
        return created.error();
    std::shared_ptr<sim::SimulatedCell> cell = std::move(*created);
    sim::SimulatedRobotLink robot(cell);
    sim::SimulatedSensorLink sensor(cell);
    if (auto ok = robot.open(); !ok)
        return ok.error();
    if (auto ok = sensor.open(); !ok)
        return ok.error();
    ForceReader forces(sensor, cell->chain());
    AssemblyController controller(robot, forces, options.profile, AssemblyGeometry::of(config));
    const OracleMoves::Capture capture = OracleMoves::measureCapture(config, options.profile.fz.lower);

    learning::ExperienceBase base;
    std::unordered_set<learning::StateKey> visited;
    std::unique_ptr<storage::ExperienceStore> store;
    std::optional<profiles::BatchLock> lock;
    if (database) {
        // Held for the whole campaign: the active profile cannot change under it (issue 7).
        auto lease = profiles::BatchLock::acquire(
            *database,
            QStringLiteral("learn: %1 %2 × %3").arg(options.strategy, options.part).arg(options.assemblies));
        if (!lease)
            return lease.error();
        lock.emplace(std::move(*lease));
        store = std::make_unique<storage::ExperienceStore>(*database);
        if (options.fresh) {
            if (auto ok = store->reset(options.session, &base); !ok)
                return ok.error();
        } else if (auto ok = store->load(base, &visited); !ok) {
            return ok.error();
        }
    }
    const bool learned = options.strategy == QLatin1String("learned");
    std::unique_ptr<AssemblyStrategy> strategy;
    if (learned)
        strategy = std::make_unique<LearnedStrategy>(options.profile, base, options.profile.startMoves.seed);
    else if (options.strategy == QLatin1String("induction"))
        strategy = std::make_unique<LearnedStrategy>(options.profile, base, options.profile.startMoves.seed,
                                                     LearnedStrategy::Examples::Ignore);
    else
        strategy = std::make_unique<FixedStrategy>(options.profile);

    Report report;
    report.assemblies.reserve(static_cast<std::size_t>(options.assemblies));
    for (int i = 0; i < options.assemblies; ++i) {
        // Between assemblies: the controller has no stop of its own, and one simulated assembly
        // (and its one transaction) is short.
        if (cancel && cancel->isCancelled())
            return makeError(QString::fromLatin1(kCancelledMessage));
        cell->loadPart(static_cast<std::uint64_t>(i));
        if (cell->dislocated())
            cell->resetPcd(); // the operator re-seats the springs before the next part
        learning::AssemblyRecord rec = controller.run(*strategy, i);
        rec.part = options.part;
        rec.seed = options.seed;
        const learning::AssemblyTally tally = learning::GradingIndices::tally(i, rec.moves, visited);
        rec.visitedStates = tally.visitedStates;
        rec.newStates = tally.newStates;
        if (store) {
            auto persisted = store->persistAssembly(rec, learned ? &base : nullptr);
            if (!persisted)
                return persisted.error();
        } else if (learned && rec.success) {
            base.addSequence(learning::ExampleSequence::extract(rec.moves));
        }
        strategy->endAssembly(rec);

        AssemblyResult r = AssemblyResult::of(i, rec, tally, options.profile.gradingExcludeFirst,
                                              static_cast<std::int64_t>(base.stateCount()));
        r.oracleMoves = OracleMoves::count(*cell, options.profile, capture).total();
        if (progress)
            progress(r);
        report.assemblies.push_back(std::move(r));
    }
    report.summary = CampaignSummary::of(report.assemblies, options.profile.gradingExcludeFirst);
    return report;
}

} // namespace sc::core::assembly
