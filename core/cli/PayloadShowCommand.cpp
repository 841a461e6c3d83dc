#include "core/cli/PayloadShowCommand.h"

#include "core/cli/DatabaseOption.h"
#include "core/cli/ExitCode.h"
#include "core/cli/PayloadJson.h"
#include "core/live/TareStore.h"

#include <QJsonValue>

namespace sc::core::cli {

void PayloadShowCommand::configure(QCommandLineParser &parser) const
{
    DatabaseOption::add(parser);
}

int PayloadShowCommand::run(const QCommandLineParser &parser, const QStringList &positional, CliOutput &out)
{
    if (!positional.isEmpty()) {
        out.error(QStringLiteral("payload show: unexpected argument '%1'").arg(positional.first()));
        return kExitUsage;
    }
    auto db = DatabaseOption::open(
        parser, out, DatabaseOption::Use::Inspects,
        DatabaseOption::needing(live::TareStore::migration().version, QStringLiteral("saved payloads")));
    if (!db)
        return kExitFailure;
    auto latest = live::TareStore(*db).latestPayload();
    if (!latest) {
        out.error(latest.error());
        return kExitFailure;
    }
    if (out.json()) {
        QJsonObject o;
        o.insert(QStringLiteral("database"), db->path());
        o.insert(QStringLiteral("payload"),
                 *latest ? QJsonValue(PayloadJson::toJson(**latest)) : QJsonValue(QJsonValue::Null));
        out.document(o);
    } else if (!*latest) {
        out.text(QStringLiteral("no payload saved: readings are not compensated for the tool's weight"));
    } else {
        const live::PayloadRecord &r = **latest;
        out.text(QStringLiteral("payload: %1, saved %2 by %3")
                     .arg(live::TareStore::describePayload(r.payload), r.savedAt.toString(Qt::ISODate),
                          r.savedBy));
    }
    return kExitOk;
}

} // namespace sc::core::cli
