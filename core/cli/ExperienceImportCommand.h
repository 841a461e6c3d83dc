#pragma once

#include "core/cli/Command.h"

namespace sc::core::cli {

/**
 * @brief `splinecell-cli experience import FILE.csv [--append]`: stores an experience CSV's
 * examples instead of the stored ones (or beside them with --append), in one transaction
 * (engineer level; audited; refused while a batch runs). A bad file changes nothing and its
 * error names the line.
 */
class ExperienceImportCommand : public Command
{
public:
    QStringList words() const override { return {QStringLiteral("experience"), QStringLiteral("import")}; }
    QString summary() const override
    {
        return QStringLiteral(
            "Store an experience CSV file's examples, replacing (or with --append, keeping) the "
            "stored ones (engineer).");
    }
    void configure(QCommandLineParser &parser) const override;
    int run(const QCommandLineParser &parser, const QStringList &positional, CliOutput &out) override;
};

} // namespace sc::core::cli
