#include "core/cli/AuditListCommand.h"

#include "core/access/AccessSchema.h"
#include "core/access/AuditLog.h"
#include "core/cli/DatabaseOption.h"
#include "core/cli/ExitCode.h"

#include <QJsonArray>

namespace sc::core::cli {

void AuditListCommand::configure(QCommandLineParser &parser) const
{
    DatabaseOption::add(parser);
    parser.addOption(QCommandLineOption(QStringLiteral("limit"),
                                        QStringLiteral("Show at most N records (default 50)."),
                                        QStringLiteral("N"), QStringLiteral("50")));
}

int AuditListCommand::run(const QCommandLineParser &parser, const QStringList &positional, CliOutput &out)
{
    if (!positional.isEmpty()) {
        out.error(QStringLiteral("audit list: unexpected argument '%1'").arg(positional.first()));
        return kExitUsage;
    }
    bool ok = false;
    const int limit = parser.value(QStringLiteral("limit")).toInt(&ok);
    if (!ok || limit < 1) {
        out.error(QStringLiteral("audit list: --limit needs a positive whole number, not '%1'")
                      .arg(parser.value(QStringLiteral("limit"))));
        return kExitUsage;
    }
    auto db = DatabaseOption::open(
        parser, out, DatabaseOption::Use::Inspects,
        DatabaseOption::needing(access::AccessSchema::migration().version, QStringLiteral("audit log")));
    if (!db)
        return kExitFailure;
    QSqlDatabase c = db->connection();
    auto records = access::AuditLog::list(c, limit);
    if (!records) {
        out.error(records.error());
        return kExitFailure;
    }
    if (out.json()) {
        QJsonArray array;
        for (const auto &r : *records)
            array.append(QJsonObject {{QStringLiteral("id"), r.id},
                                      {QStringLiteral("at"), r.at},
                                      {QStringLiteral("actor"), r.actor},
                                      {QStringLiteral("actor_level"), r.actorLevel},
                                      {QStringLiteral("action"), r.action},
                                      {QStringLiteral("target"), r.target},
                                      {QStringLiteral("before"), r.before},
                                      {QStringLiteral("after"), r.after},
                                      {QStringLiteral("hash"), r.hash}});
        out.document({{QStringLiteral("records"), array}});
        return kExitOk;
    }
    for (const auto &r : *records)
        out.text(QStringLiteral("%1  %2  %3 (%4)  %5  %6: %7 → %8")
                     .arg(r.id)
                     .arg(r.at, r.actor, r.actorLevel, r.action, r.target, r.before, r.after));
    return kExitOk;
}

} // namespace sc::core::cli
