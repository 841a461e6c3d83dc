#include "core/cli/ProfileSaveCommand.h"

#include "core/cli/CliCredentials.h"
#include "core/cli/DatabaseOption.h"
#include "core/cli/ExitCode.h"
#include "core/learning/TuningProfileJson.h"
#include "core/profiles/ProfileStore.h"

namespace sc::core::cli {

void ProfileSaveCommand::configure(QCommandLineParser &parser) const
{
    parser.addPositionalArgument(QStringLiteral("FILE"),
                                 QStringLiteral("Tuning profile JSON file to store."));
    DatabaseOption::add(parser);
    CliCredentials::add(parser);
}

int ProfileSaveCommand::run(const QCommandLineParser &parser, const QStringList &positional, CliOutput &out)
{
    if (positional.size() != 1) {
        out.error(QStringLiteral("profile save: expected one FILE"));
        return kExitUsage;
    }
    auto profile = learning::TuningProfileJson::read(positional.first());
    if (!profile) {
        out.error(profile.error());
        return kExitFailure;
    }
    auto signedIn = CliCredentials::openAndSignIn(parser, out);
    if (!signedIn)
        return kExitFailure;
    const auto &[db, session] = *signedIn;
    profiles::ProfileStore store(*db);
    auto info = store.save(*profile, session);
    if (!info) {
        out.error(info.error());
        return kExitFailure;
    }
    if (out.json()) {
        QJsonObject o = info->toJson();
        o.insert(QStringLiteral("database"), db->path());
        out.document(o);
    } else {
        out.text(QStringLiteral("stored profile %1 version %2 (by %3)")
                     .arg(info->name)
                     .arg(info->version)
                     .arg(info->createdBy));
    }
    return kExitOk;
}

} // namespace sc::core::cli
