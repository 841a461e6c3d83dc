#include "core/cli/DbBackupCommand.h"

#include "core/cli/DatabaseOption.h"
#include "core/cli/ExitCode.h"
#include "core/storage/DatabaseBackup.h"

namespace sc::core::cli {

void DbBackupCommand::configure(QCommandLineParser &parser) const
{
    parser.addPositionalArgument(QStringLiteral("FILE"),
                                 QStringLiteral("The copy to write (must not exist)."));
    DatabaseOption::add(parser);
}

int DbBackupCommand::run(const QCommandLineParser &parser, const QStringList &positional, CliOutput &out)
{
    if (positional.size() != 1) {
        out.error(positional.isEmpty()
                      ? QStringLiteral("db backup: name the file to write")
                      : QStringLiteral("db backup: unexpected argument '%1'").arg(positional.at(1)));
        return kExitUsage;
    }
    // Read-only: a backup taken before an upgrade must not upgrade the file it copies.
    auto db = DatabaseOption::open(parser, out, DatabaseOption::Use::Inspects);
    if (!db)
        return kExitFailure;
    auto written = storage::DatabaseBackup::write(*db, positional.first());
    if (!written) {
        out.error(written.error());
        return kExitFailure;
    }
    if (out.json())
        out.document({{QStringLiteral("database"), db->path()},
                      {QStringLiteral("backup"), written->path},
                      {QStringLiteral("size_bytes"), written->sizeBytes},
                      {QStringLiteral("schema_version"), written->schemaVersion}});
    else
        out.text(QStringLiteral("%1 copied to %2 (%3 bytes, schema version %4, checked)")
                     .arg(db->path(), written->path)
                     .arg(written->sizeBytes)
                     .arg(written->schemaVersion));
    return kExitOk;
}

} // namespace sc::core::cli
