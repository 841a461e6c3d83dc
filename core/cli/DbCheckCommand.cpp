#include "core/cli/DbCheckCommand.h"

#include "core/cli/DatabaseOption.h"
#include "core/cli/ExitCode.h"

#include <QFileInfo>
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
    // A file that exists is only looked at: opened read-only, so that checking a file from
    // another plant or an auditor's copy leaves it byte for byte as it was, older schema and
    // all. A missing one is made (a new, current database), as before: there is nothing to keep.
    const bool exists = QFileInfo::exists(DatabaseOption::path(parser));
    auto db = DatabaseOption::open(
        parser, out, exists ? DatabaseOption::Use::Inspects : DatabaseOption::Use::Writes, options);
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
                                  {QStringLiteral("read_only"), db->isReadOnly()},
                                  {QStringLiteral("journal_mode"), info->journalMode},
                                  {QStringLiteral("integrity"), info->integrityMessage},
                                  {QStringLiteral("integrity_ok"), info->integrityOk},
                                  {QStringLiteral("file_size_bytes"), info->fileSizeBytes},
                                  {QStringLiteral("wal_size_bytes"), info->walSizeBytes},
                                  {QStringLiteral("tables"), tables}});
    } else {
        out.text(QStringLiteral("database:        %1").arg(info->path));
        if (!db->isReadOnly())
            out.text(QStringLiteral("schema version:  %1 (this build: %2; new file, %3 migration(s) applied)")
                         .arg(info->schemaVersion)
                         .arg(info->latestSchemaVersion)
                         .arg(db->migrationsApplied()));
        else if (info->schemaVersion < info->latestSchemaVersion)
            out.text(QStringLiteral("schema version:  %1 (this build: %2; older, left as it is: %3)")
                         .arg(info->schemaVersion)
                         .arg(info->latestSchemaVersion)
                         .arg(storage::Database::upgradeHint(info->path)));
        else
            out.text(QStringLiteral("schema version:  %1 (this build: %2; opened read-only, nothing changed)")
                         .arg(info->schemaVersion)
                         .arg(info->latestSchemaVersion));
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
