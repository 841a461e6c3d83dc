#include "core/cli/ReplayCommand.h"

#include "core/cli/DatabaseOption.h"
#include "core/cli/ExitCode.h"
#include "core/profiles/ProfileReference.h"
#include "core/profiles/ProfileStore.h"
#include "core/profiles/Replay.h"

namespace sc::core::cli {

namespace {

QString optional(const std::optional<double> &v)
{
    return v ? QString::number(*v, 'f', 3) : QStringLiteral("—");
}

} // namespace

void ReplayCommand::configure(QCommandLineParser &parser) const
{
    parser.addOption({QStringLiteral("profile"),
                      QStringLiteral("Candidate profile: FILE or stored NAME[@VERSION]."),
                      QStringLiteral("FILE")});
    parser.addOption({QStringLiteral("assemblies"),
                      QStringLiteral("Replay only these assembly ids (comma-separated; default: all)."),
                      QStringLiteral("IDS")});
    DatabaseOption::add(parser);
}

int ReplayCommand::run(const QCommandLineParser &parser, const QStringList &positional, CliOutput &out)
{
    if (!positional.isEmpty()) {
        out.error(QStringLiteral("replay: unexpected argument '%1'").arg(positional.first()));
        return kExitUsage;
    }
    if (!parser.isSet(QStringLiteral("profile"))) {
        out.error(QStringLiteral("replay: --profile FILE is required"));
        return kExitUsage;
    }
    std::vector<std::int64_t> ids;
    if (parser.isSet(QStringLiteral("assemblies"))) {
        for (const QString &part : parser.value(QStringLiteral("assemblies")).split(QLatin1Char(','))) {
            bool ok = false;
            const qint64 id = part.trimmed().toLongLong(&ok);
            if (!ok || id < 1) {
                out.error(QStringLiteral("replay: '%1' in --assemblies is not an assembly id").arg(part));
                return kExitUsage;
            }
            ids.push_back(id);
        }
    }
    auto db = DatabaseOption::open(parser, out, DatabaseOption::Use::Inspects,
                                   DatabaseOption::needing(profiles::ProfileStore::migration().version,
                                                           QStringLiteral("stored tuning profiles")));
    if (!db)
        return kExitFailure;
    profiles::ProfileStore store(*db);
    auto candidate = profiles::ProfileReference::resolve(parser.value(QStringLiteral("profile")), &store);
    if (!candidate) {
        out.error(candidate.error());
        return kExitFailure;
    }
    auto active = store.active();
    if (!active) {
        out.error(active.error());
        return kExitFailure;
    }
    auto result = profiles::Replay::run(*db, *candidate, ids);
    if (!result) {
        out.error(result.error());
        return kExitFailure;
    }
    auto baseline = profiles::Replay::run(*db, active->profile, ids);
    if (!baseline) {
        out.error(baseline.error());
        return kExitFailure;
    }
    if (out.json()) {
        out.document({{QStringLiteral("database"), db->path()},
                      {QStringLiteral("profile"),
                       QJsonObject {{QStringLiteral("name"), candidate->name},
                                    {QStringLiteral("version"), candidate->version}}},
                      {QStringLiteral("candidate"), result->toJson()},
                      {QStringLiteral("active_profile"), active->info.toJson()},
                      {QStringLiteral("active"), baseline->toJson()}});
        return kExitOk;
    }
    out.text(QStringLiteral("replayed %1 moves of %2 assemblies; nothing was moved")
                 .arg(result->moves)
                 .arg(result->assemblies));
    out.text(QStringLiteral("%1 %2 %3")
                 .arg(QString(), -28)
                 .arg(QStringLiteral("candidate"), 10)
                 .arg(QStringLiteral("active"), 10));
    const auto row = [&](const QString &what, const QString &c, const QString &a) {
        out.text(QStringLiteral("%1 %2 %3").arg(what, -28).arg(c, 10).arg(a, 10));
    };
    row(QStringLiteral("distinct states"), QString::number(result->distinctStates),
        QString::number(baseline->distinctStates));
    row(QStringLiteral("GI_L"), optional(result->giL), optional(baseline->giL));
    row(QStringLiteral("threshold crossings (moves)"), QString::number(result->thresholdCrossings),
        QString::number(baseline->thresholdCrossings));
    row(QStringLiteral("states differing from record"), QString::number(result->statesChanged),
        QString::number(baseline->statesChanged));
    out.text(QStringLiteral("moves per level -5 … +5 under the candidate:"));
    for (std::size_t axis = 0; axis < learning::kAxes; ++axis) {
        QStringList counts;
        for (int c : result->levelHistogram[axis])
            counts << QString::number(c);
        out.text(QStringLiteral("  %1: %2")
                     .arg(QString::fromLatin1(calibration::Wrench::kAxisNames[axis]),
                          counts.join(QLatin1Char(' '))));
    }
    out.text(QStringLiteral("recorded: %1 distinct states, GI_L %2")
                 .arg(result->recordedDistinctStates)
                 .arg(optional(result->recordedGiL)));
    return kExitOk;
}

} // namespace sc::core::cli
