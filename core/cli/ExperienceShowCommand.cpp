#include "core/cli/ExperienceShowCommand.h"

#include "core/cli/DatabaseOption.h"
#include "core/cli/ExitCode.h"
#include "core/learning/ExperienceBase.h"
#include "core/storage/ExperienceStore.h"

#include <unordered_set>

namespace sc::core::cli {

void ExperienceShowCommand::configure(QCommandLineParser &parser) const
{
    DatabaseOption::add(parser);
}

int ExperienceShowCommand::run(const QCommandLineParser &parser, const QStringList &positional,
                               CliOutput &out)
{
    if (!positional.isEmpty()) {
        out.error(QStringLiteral("experience show: unexpected argument '%1'").arg(positional.first()));
        return kExitUsage;
    }
    auto db = DatabaseOption::open(parser, out, DatabaseOption::Use::Inspects,
                                   DatabaseOption::needing(storage::ExperienceStore::migration().version,
                                                           QStringLiteral("experience tables")));
    if (!db)
        return kExitFailure;
    storage::ExperienceStore store(*db);
    learning::ExperienceBase base;
    std::unordered_set<learning::StateKey> visited;
    if (auto ok = store.load(base, &visited); !ok) {
        out.error(ok.error());
        return kExitFailure;
    }
    auto assemblies = store.assemblyCount();
    if (!assemblies) {
        out.error(assemblies.error());
        return kExitFailure;
    }
    std::size_t imported = 0;
    for (const learning::ExampleSequence &s : base.sequences())
        imported += s.assemblyId == 0 ? 1 : 0;
    const auto examples = static_cast<qint64>(base.sequenceCount());
    if (out.json()) {
        out.document({{QStringLiteral("database"), db->path()},
                      {QStringLiteral("examples"), examples},
                      {QStringLiteral("imported_examples"), static_cast<qint64>(imported)},
                      {QStringLiteral("example_states"), static_cast<qint64>(base.stateCount())},
                      {QStringLiteral("visited_states"), static_cast<qint64>(visited.size())},
                      {QStringLiteral("assemblies"), static_cast<qint64>(*assemblies)}});
    } else {
        out.text(QStringLiteral("experience of %1:").arg(db->path()));
        out.text(QStringLiteral("  %1 stored examples (%2 imported), covering %3 states")
                     .arg(examples)
                     .arg(imported)
                     .arg(base.stateCount()));
        out.text(QStringLiteral("  %1 states visited by %2 recorded assemblies")
                     .arg(visited.size())
                     .arg(*assemblies));
    }
    return kExitOk;
}

} // namespace sc::core::cli
