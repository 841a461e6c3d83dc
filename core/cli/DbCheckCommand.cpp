#include "core/cli/DbCheckCommand.h"

#include "core/cli/DatabaseOption.h"
#include "core/cli/ExitCode.h"

#include <QJsonArray>

namespace sc::core::cli {

void DbCheckCommand::configure(QCommandLineParser &parser) const
{
    DatabaseOption::add(parser);
}

int DbCheckCommand::run(const QCommandLineParser &parser, const QStringList &positional, CliOutput &out)
{
    if (!positional.isEmpty()) {
        out.error(QStringLiteral("db check: unexpected argument '%1'").arg(positional.first()));
        return kExitUsage;
    }
    storage::Database::Options options;
    options.integrity = storage::Database::Integrity::Full;
    auto db = DatabaseOption::open(parser, out, DatabaseOption::Use::Writes, options);
    if (!db)
        return kExitFailure;
    auto info = db->info(storage::Database::Integrity::Full);
    if (!info) {
        out.error(info.error());
        return kExitFailure;
    }

    if (out.json()) {
        QJsonObject tables;
        for (const auto &[name, count] : info->tableCounts)
            tables.insert(name, count);
        out.document(QJsonObject {{QStringLiteral("path"), info->path},
                                  {QStringLiteral("schema_version"), info->schemaVersion},
                                  {QStringLiteral("latest_schema_version"), info->latestSchemaVersion},
                                  {QStringLiteral("migrations_applied"), db->migrationsApplied()},
                                  {QStringLiteral("journal_mode"), info->journalMode},
                                  {QStringLiteral("integrity"), info->integrityMessage},
                                  {QStringLiteral("integrity_ok"), info->integrityOk},
                                  {QStringLiteral("file_size_bytes"), info->fileSizeBytes},
                                  {QStringLiteral("wal_size_bytes"), info->walSizeBytes},
                                  {QStringLiteral("tables"), tables}});
    } else {
        out.text(QStringLiteral("database:        %1").arg(info->path));
        out.text(QStringLiteral("schema version:  %1 (this build: %2; %3 migration(s) applied now)")
                     .arg(info->schemaVersion)
                     .arg(info->latestSchemaVersion)
                     .arg(db->migrationsApplied()));
        out.text(QStringLiteral("journal mode:    %1").arg(info->journalMode));
        out.text(QStringLiteral("integrity:       %1").arg(info->integrityMessage));
        out.text(QStringLiteral("size:            %1 bytes (+ %2 bytes of write-ahead log)")
                     .arg(info->fileSizeBytes)
                     .arg(info->walSizeBytes));
        out.text(QStringLiteral("tables:"));
        for (const auto &[name, count] : info->tableCounts)
            out.text(QStringLiteral("  %1 %2").arg(name, -24).arg(count));
    }
    return info->integrityOk ? kExitOk : kExitFailure;
}

} // namespace sc::core::cli
