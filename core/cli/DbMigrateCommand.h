#pragma once

#include "core/cli/Command.h"

namespace sc::core::cli {

/**
 * @brief `splinecell-cli db migrate`: upgrades an existing database to this build's schema (WAL
 * mode, every missing migration, each in its own transaction); reports the version before and
 * after. The one command whose purpose is to change an older file; it never creates one.
 */
class DbMigrateCommand : public Command
{
public:
    QStringList words() const override { return {QStringLiteral("db"), QStringLiteral("migrate")}; }
    QString summary() const override
    {
        return QStringLiteral("Upgrade an existing database to this build's schema.");
    }
    void configure(QCommandLineParser &parser) const override;
    int run(const QCommandLineParser &parser, const QStringList &positional, CliOutput &out) override;
};

} // namespace sc::core::cli
