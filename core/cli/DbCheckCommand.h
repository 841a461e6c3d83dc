#pragma once

#include "core/cli/Command.h"

namespace sc::core::cli {

/**
 * @brief `splinecell-cli db check`: opens (creating if needed), migrates and fully
 * integrity-checks a database; reports path, schema version and row counts.
 */
class DbCheckCommand : public Command
{
public:
    QStringList words() const override { return {QStringLiteral("db"), QStringLiteral("check")}; }
    QString summary() const override
    {
        return QStringLiteral("Open, migrate and integrity-check a database; report its schema and tables.");
    }
    void configure(QCommandLineParser &parser) const override;
    int run(const QCommandLineParser &parser, const QStringList &positional, CliOutput &out) override;
};

} // namespace sc::core::cli
