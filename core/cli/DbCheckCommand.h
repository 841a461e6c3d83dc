#pragma once

#include "core/cli/Command.h"

namespace sc::core::cli {

/**
 * @brief `splinecell-cli db check`: fully integrity-checks a database and reports path, schema
 * version, journal mode and row counts. An existing file is opened read-only and left exactly as
 * it was (an older one is not migrated: `db migrate` does that); a missing one is created.
 */
class DbCheckCommand : public Command
{
public:
    QStringList words() const override { return {QStringLiteral("db"), QStringLiteral("check")}; }
    QString summary() const override
    {
        return QStringLiteral("Integrity-check a database read-only; report its schema and tables.");
    }
    void configure(QCommandLineParser &parser) const override;
    int run(const QCommandLineParser &parser, const QStringList &positional, CliOutput &out) override;
};

} // namespace sc::core::cli
