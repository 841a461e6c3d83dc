#pragma once

#include "core/cli/Command.h"

namespace sc::core::cli {

/**
 * @brief `splinecell-cli db backup FILE`: a consistent, compacted copy of the database, taken
 * while the cell may be running (storage::DatabaseBackup); an existing FILE is refused.
 */
class DbBackupCommand : public Command
{
public:
    QStringList words() const override { return {QStringLiteral("db"), QStringLiteral("backup")}; }
    QString summary() const override
    {
        return QStringLiteral(
            "Write a consistent copy of the database (also while a batch runs) to a new file.");
    }
    void configure(QCommandLineParser &parser) const override;
    int run(const QCommandLineParser &parser, const QStringList &positional, CliOutput &out) override;
};

} // namespace sc::core::cli
