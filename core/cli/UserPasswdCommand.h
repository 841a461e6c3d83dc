#pragma once

#include "core/cli/AccountCommand.h"

namespace sc::core::cli {

/**
 * @brief `splinecell-cli user passwd NAME`: Set an account's password (admin, or the account itself). New
 * password from stdin or asked for.
 */
class UserPasswdCommand : public AccountCommand
{
public:
    QStringList words() const override { return {QStringLiteral("user"), QStringLiteral("passwd")}; }
    QString summary() const override
    {
        return QStringLiteral("Set an account's password (admin, or the account itself). New password from "
                              "stdin or asked for.");
    }

protected:
    QStringList arguments() const override { return {QStringLiteral("NAME")}; }
    int runWith(access::AccountStore &accounts, const access::Session &session, const QStringList &positional,
                const QCommandLineParser &parser, CliOutput &out) override;
};

} // namespace sc::core::cli
