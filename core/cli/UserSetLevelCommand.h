#pragma once

#include "core/cli/AccountCommand.h"

namespace sc::core::cli {

/**
 * @brief `splinecell-cli user set-level NAME LEVEL`: Change an account's level (admin).
 */
class UserSetLevelCommand : public AccountCommand
{
public:
    QStringList words() const override { return {QStringLiteral("user"), QStringLiteral("set-level")}; }
    QString summary() const override { return QStringLiteral("Change an account's level (admin)."); }

protected:
    QStringList arguments() const override { return {QStringLiteral("NAME"), QStringLiteral("LEVEL")}; }
    int runWith(access::AccountStore &accounts, const access::Session &session, const QStringList &positional,
                const QCommandLineParser &parser, CliOutput &out) override;
};

} // namespace sc::core::cli
