#include "core/cli/DbMigrateCommand.h"

#include "core/cli/DatabaseOption.h"
#include "core/cli/ExitCode.h"
#include "core/storage/Schema.h"

namespace sc::core::cli {

void DbMigrateCommand::configure(QCommandLineParser &parser) const
{
    DatabaseOption::add(parser);
}

int DbMigrateCommand::run(const QCommandLineParser &parser, const QStringList &positional, CliOutput &out)
{
    if (!positional.isEmpty()) {
        out.error(QStringLiteral("db migrate: unexpected argument '%1'").arg(positional.first()));
        return kExitUsage;
    }
    // Read-only first: the version before, and every refusal (newer, corrupt, not ours), without
    // touching the file.
    int before = 0;
    {
        auto inspected = DatabaseOption::open(parser, out, DatabaseOption::Use::Inspects);
        if (!inspected)
            return kExitFailure;
        before = inspected->schemaVersion();
    }
    storage::Database::Options options;
    options.create = false; // upgrading, not making: a missing file was refused above
    auto db = DatabaseOption::open(parser, out, DatabaseOption::Use::Reads, options);
    if (!db)
        return kExitFailure;
    if (out.json()) {
        out.document({{QStringLiteral("path"), db->path()},
                      {QStringLiteral("schema_version_before"), before},
                      {QStringLiteral("schema_version"), db->schemaVersion()},
                      {QStringLiteral("migrations_applied"), db->migrationsApplied()}});
    } else if (db->migrationsApplied() == 0) {
        out.text(QStringLiteral("%1: schema version %2 is current; nothing to do")
                     .arg(db->path())
                     .arg(db->schemaVersion()));
    } else {
        out.text(QStringLiteral("%1: schema version %2 → %3 (%4 migration(s) applied)")
                     .arg(db->path())
                     .arg(before)
                     .arg(db->schemaVersion())
                     .arg(db->migrationsApplied()));
    }
    return kExitOk;
}

} // namespace sc::core::cli
