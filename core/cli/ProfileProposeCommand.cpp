#include "core/cli/ProfileProposeCommand.h"

#include "core/cli/DatabaseOption.h"
#include "core/cli/ExitCode.h"
#include "core/learning/TuningProfileJson.h"
#include "core/learning/TuningProfileValidator.h"
#include "core/profiles/EdgeProposer.h"
#include "core/profiles/ProfileReference.h"
#include "core/profiles/ProfileStore.h"
#include "core/profiles/Replay.h"

namespace sc::core::cli {

void ProfileProposeCommand::configure(QCommandLineParser &parser) const
{
    parser.addOption(
        {QStringLiteral("base"),
         QStringLiteral("Profile whose other settings the proposal keeps: stored NAME[@VERSION] or "
                        "FILE (default: the active profile)."),
         QStringLiteral("SPEC")});
    parser.addOption({QStringLiteral("k"), QStringLiteral("Minimum edge spacing in noise σ (default 3)."),
                      QStringLiteral("K"), QStringLiteral("3")});
    parser.addOption({QStringLiteral("out"), QStringLiteral("Write the proposed profile to FILE."),
                      QStringLiteral("FILE")});
    parser.addOption(
        {QStringLiteral("name"),
         QStringLiteral("Name of the proposed profile (default: the base's name + \"-proposed\")."),
         QStringLiteral("NAME")});
    DatabaseOption::add(parser);
}

int ProfileProposeCommand::run(const QCommandLineParser &parser, const QStringList &positional,
                               CliOutput &out)
{
    if (!positional.isEmpty()) {
        out.error(QStringLiteral("profile propose: unexpected argument '%1'").arg(positional.first()));
        return kExitUsage;
    }
    bool kOk = false;
    profiles::EdgeProposer::Options options;
    options.k = parser.value(QStringLiteral("k")).toDouble(&kOk);
    if (!kOk || !(options.k > 0.0)) {
        out.error(QStringLiteral("profile propose: --k must be a number greater than 0"));
        return kExitUsage;
    }
    auto db = DatabaseOption::open(parser, out, DatabaseOption::Use::Inspects,
                                   DatabaseOption::needing(profiles::ProfileStore::migration().version,
                                                           QStringLiteral("stored tuning profiles")));
    if (!db)
        return kExitFailure;
    profiles::ProfileStore store(*db);
    learning::TuningProfile base;
    if (parser.isSet(QStringLiteral("base"))) {
        auto b = profiles::ProfileReference::resolve(parser.value(QStringLiteral("base")), &store);
        if (!b) {
            out.error(b.error());
            return kExitFailure;
        }
        base = std::move(b).value();
    } else {
        auto active = store.active();
        if (!active) {
            out.error(active.error());
            return kExitFailure;
        }
        base = active->profile;
    }
    // The readings are the replay's: every recorded move's wrench.
    auto recorded = profiles::Replay::run(*db, base);
    if (!recorded) {
        out.error(recorded.error());
        return kExitFailure;
    }
    if (recorded->moves == 0) {
        out.error(calibration::makeError(
            QStringLiteral("has no recorded moves to propose edges from; record assemblies first (learn)"),
            db->path()));
        return kExitFailure;
    }
    auto sigma = profiles::NoiseFloor::thesisSensor();
    if (!sigma) {
        out.error(sigma.error());
        return kExitFailure;
    }
    auto proposal = profiles::EdgeProposer::propose(recorded->readings, *sigma, base, options);
    if (!proposal) {
        out.error(proposal.error());
        return kExitFailure;
    }
    // A proposal is a new profile: it must not be saved over its base's name by accident.
    proposal->profile.name = parser.isSet(QStringLiteral("name")) ? parser.value(QStringLiteral("name"))
                                                                  : base.name + QStringLiteral("-proposed");
    proposal->profile.version = 1;
    if (const auto problems = learning::TuningProfileValidator::validate(proposal->profile);
        !problems.empty()) {
        out.error(problems.front());
        return kExitUsage;
    }
    if (parser.isSet(QStringLiteral("out"))) {
        if (auto ok
            = learning::TuningProfileJson::write(parser.value(QStringLiteral("out")), proposal->profile);
            !ok) {
            out.error(ok.error());
            return kExitFailure;
        }
    }
    if (out.json()) {
        QJsonObject o = proposal->toJson();
        o.insert(QStringLiteral("database"), db->path());
        o.insert(QStringLiteral("assemblies"), recorded->assemblies);
        o.insert(QStringLiteral("moves"), recorded->moves);
        o.insert(QStringLiteral("profile"), learning::TuningProfileJson::toJson(proposal->profile));
        if (parser.isSet(QStringLiteral("out")))
            o.insert(QStringLiteral("written"), parser.value(QStringLiteral("out")));
        out.document(o);
        return kExitOk;
    }
    out.text(QStringLiteral("edges proposed from %1 moves of %2 assemblies (k = %3 σ):")
                 .arg(recorded->moves)
                 .arg(recorded->assemblies)
                 .arg(options.k));
    for (const QStringList &axis : proposal->reasoning)
        for (const QString &line : axis)
            out.text(QStringLiteral("  ") + line);
    if (parser.isSet(QStringLiteral("out")))
        out.text(QStringLiteral("written to %1").arg(parser.value(QStringLiteral("out"))));
    return kExitOk;
}

} // namespace sc::core::cli
