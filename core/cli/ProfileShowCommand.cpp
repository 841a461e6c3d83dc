#include "core/cli/ProfileShowCommand.h"

#include "core/cli/DatabaseOption.h"
#include "core/cli/ExitCode.h"
#include "core/learning/TuningProfileJson.h"
#include "core/profiles/ProfileReference.h"
#include "core/profiles/ProfileStore.h"

#include <QJsonDocument>

namespace sc::core::cli {

void ProfileShowCommand::configure(QCommandLineParser &parser) const
{
    parser.addPositionalArgument(
        QStringLiteral("NAME"),
        QStringLiteral("Stored profile (NAME or NAME@VERSION), or the built-in thesis-default."));
    parser.addOption({QStringLiteral("version"), QStringLiteral("Version to show (default: the latest)."),
                      QStringLiteral("V")});
    DatabaseOption::add(parser);
}

int ProfileShowCommand::run(const QCommandLineParser &parser, const QStringList &positional, CliOutput &out)
{
    if (positional.size() != 1) {
        out.error(QStringLiteral("profile show: expected one NAME"));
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
            out.error(QStringLiteral("profile show: --version must be a whole number 1 or more"));
            return kExitUsage;
        }
    }
    auto db = DatabaseOption::open(parser, out, DatabaseOption::Use::Inspects,
                                   DatabaseOption::needing(profiles::ProfileStore::migration().version,
                                                           QStringLiteral("stored tuning profiles")));
    if (!db)
        return kExitFailure;
    profiles::ProfileStore store(*db);
    auto stored = store.getOrBuiltIn(name->first, version);
    if (!stored) {
        out.error(stored.error());
        return kExitFailure;
    }
    const QJsonObject profile = learning::TuningProfileJson::toJson(stored->profile);
    if (out.json()) {
        out.document({{QStringLiteral("info"), stored->info.toJson()}, {QStringLiteral("profile"), profile}});
    } else {
        if (stored->info.builtIn)
            out.text(QStringLiteral("# %1 version %2%3, built in (the thesis' settings; never stored)")
                         .arg(stored->info.name)
                         .arg(stored->info.version)
                         .arg(stored->info.active ? QStringLiteral(" (active)") : QString()));
        else
            out.text(QStringLiteral("# %1 version %2%3, saved %4 by %5")
                         .arg(stored->info.name)
                         .arg(stored->info.version)
                         .arg(stored->info.active ? QStringLiteral(" (active)") : QString())
                         .arg(stored->info.createdAt.toString(Qt::ISODate), stored->info.createdBy));
        out.text(QString::fromUtf8(QJsonDocument(profile).toJson(QJsonDocument::Indented)).trimmed());
    }
    return kExitOk;
}

} // namespace sc::core::cli
