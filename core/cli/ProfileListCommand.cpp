#include "core/cli/ProfileListCommand.h"

#include "core/cli/DatabaseOption.h"
#include "core/cli/ExitCode.h"
#include "core/profiles/ProfileStore.h"

#include <QJsonArray>

namespace sc::core::cli {

void ProfileListCommand::configure(QCommandLineParser &parser) const
{
    DatabaseOption::add(parser);
}

int ProfileListCommand::run(const QCommandLineParser &parser, const QStringList &positional, CliOutput &out)
{
    if (!positional.isEmpty()) {
        out.error(QStringLiteral("profile list: unexpected argument '%1'").arg(positional.first()));
        return kExitUsage;
    }
    auto db = DatabaseOption::open(parser, out, DatabaseOption::Use::Inspects,
                                   DatabaseOption::needing(profiles::ProfileStore::migration().version,
                                                           QStringLiteral("stored tuning profiles")));
    if (!db)
        return kExitFailure;
    profiles::ProfileStore store(*db);
    auto list = store.list();
    auto active = store.active();
    if (!list || !active) {
        out.error(!list ? list.error() : active.error());
        return kExitFailure;
    }
    if (out.json()) {
        QJsonArray rows;
        for (const auto &i : *list)
            rows.append(i.toJson());
        out.document({{QStringLiteral("database"), db->path()},
                      {QStringLiteral("cell"), store.cell()},
                      {QStringLiteral("profiles"), rows},
                      {QStringLiteral("active"), active->info.toJson()}});
        return kExitOk;
    }
    if (list->empty())
        out.text(QStringLiteral("no stored profiles"));
    for (const auto &i : *list)
        out.text(QStringLiteral("%1 %2 v%3  %4  by %5  %6")
                     .arg(i.active ? QStringLiteral("*") : QStringLiteral(" "))
                     .arg(i.name, -24)
                     .arg(i.version, -3)
                     .arg(i.createdAt.toString(Qt::ISODate), i.createdBy, i.description));
    out.text(active->info.builtIn
                 ? QStringLiteral("active: %1 (built in: no stored profile is active)").arg(active->info.name)
                 : QStringLiteral("active: %1 version %2").arg(active->info.name).arg(active->info.version));
    return kExitOk;
}

} // namespace sc::core::cli
