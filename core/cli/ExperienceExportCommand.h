#pragma once

#include "core/cli/Command.h"

namespace sc::core::cli {

/**
 * @brief `splinecell-cli experience export FILE.csv`: writes the stored examples as an
 * experience CSV (ExperienceCsv), for another cell or a backup (engineer level). The file is
 * replaced whole or not at all.
 */
class ExperienceExportCommand : public Command
{
public:
    QStringList words() const override { return {QStringLiteral("experience"), QStringLiteral("export")}; }
    QString summary() const override
    {
        return QStringLiteral("Write the stored examples to an experience CSV file (engineer).");
    }
    void configure(QCommandLineParser &parser) const override;
    int run(const QCommandLineParser &parser, const QStringList &positional, CliOutput &out) override;
};

} // namespace sc::core::cli
