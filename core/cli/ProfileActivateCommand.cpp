#include "core/cli/ProfileActivateCommand.h"

#include "core/cli/CliCredentials.h"
#include "core/cli/DatabaseOption.h"
#include "core/cli/ExitCode.h"
#include "core/profiles/ProfileReference.h"
#include "core/profiles/ProfileStore.h"

namespace sc::core::cli {

void ProfileActivateCommand::configure(QCommandLineParser &parser) const
{
    parser.addPositionalArgument(QStringLiteral("NAME"),
                                 QStringLiteral("Stored profile to activate (NAME or NAME@VERSION)."));
    parser.addOption({QStringLiteral("version"), QStringLiteral("Version to activate (default: the latest)."),
                      QStringLiteral("V")});
    DatabaseOption::add(parser);
    CliCredentials::add(parser);
}

int ProfileActivateCommand::run(const QCommandLineParser &parser, const QStringList &positional,
                                CliOutput &out)
{
    if (positional.size() != 1) {
        out.error(QStringLiteral("profile activate: expected one NAME"));
        return kExitUsage;
    }
    auto name = profiles::ProfileReference::parseName(positional.first());
    if (!name) {
        out.error(name.error());
        return kExitUsage;
    }
    std::optional<int> version = name->second;
    if (parser.isSet(QStringLiteral("version"))) {
        bool ok = false;
        version = parser.value(QStringLiteral("version")).toInt(&ok);
        if (!ok || *version < 1) {
            out.error(QStringLiteral("profile activate: --version must be a whole number 1 or more"));
            return kExitUsage;
        }
    }
    auto signedIn = CliCredentials::openAndSignIn(parser, out);
    if (!signedIn)
        return kExitFailure;
    const auto &[db, session] = *signedIn;
    profiles::ProfileStore store(*db);
    auto info = store.activate(name->first, version, session);
    if (!info) {
        out.error(info.error());
        return kExitFailure;
    }
    if (out.json()) {
        QJsonObject o = info->toJson();
        o.insert(QStringLiteral("database"), db->path());
        o.insert(QStringLiteral("cell"), store.cell());
        out.document(o);
    } else {
        out.text(QStringLiteral("active profile of cell '%1': %2 version %3")
                     .arg(store.cell(), info->name)
                     .arg(info->version));
    }
    return kExitOk;
}

} // namespace sc::core::cli
