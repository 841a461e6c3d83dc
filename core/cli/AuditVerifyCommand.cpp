#include "core/cli/AuditVerifyCommand.h"

#include "core/access/AccessSchema.h"
#include "core/access/AuditLog.h"
#include "core/cli/DatabaseOption.h"
#include "core/cli/ExitCode.h"

namespace sc::core::cli {

void AuditVerifyCommand::configure(QCommandLineParser &parser) const
{
    DatabaseOption::add(parser);
}

int AuditVerifyCommand::run(const QCommandLineParser &parser, const QStringList &positional, CliOutput &out)
{
    if (!positional.isEmpty()) {
        out.error(QStringLiteral("audit verify: unexpected argument '%1'").arg(positional.first()));
        return kExitUsage;
    }
    auto db = DatabaseOption::open(parser, out, DatabaseOption::Use::Inspects,
                                   DatabaseOption::needing(access::AccessSchema::headMigration().version,
                                                           QStringLiteral("audit log head")));
    if (!db)
        return kExitFailure;
    QSqlDatabase c = db->connection();
    auto v = access::AuditLog::verify(c);
    if (!v) {
        out.error(v.error());
        return kExitFailure;
    }
    if (out.json()) {
        out.document({{QStringLiteral("ok"), v->ok},
                      {QStringLiteral("records"), v->records},
                      {QStringLiteral("first_bad_id"), v->ok ? QJsonValue() : QJsonValue(v->firstBadId)},
                      {QStringLiteral("problem"), v->ok ? QJsonValue() : QJsonValue(v->problem)},
                      {QStringLiteral("head_hash"), v->headHash}});
    } else if (v->ok) {
        out.text(QStringLiteral("audit log intact: %1 record(s), hash chain verified").arg(v->records));
        out.text(
            QStringLiteral("head hash %1 (note it: a later verify that shows another one after no change "
                           "means the log was rewritten)")
                .arg(v->headHash));
    }
    if (!v->ok)
        out.error(QStringLiteral("%1: audit log row %2 fails verification: %3")
                      .arg(db->path())
                      .arg(v->firstBadId)
                      .arg(v->problem));
    return v->ok ? kExitOk : kExitFailure;
}

} // namespace sc::core::cli
