#pragma once

#include "core/cli/AccountCommand.h"

namespace sc::core::cli {

/**
 * @brief `splinecell-cli user add NAME LEVEL`: Add an account (admin; the first account must be an admin).
 * Password from stdin or asked for.
 */
class UserAddCommand : public AccountCommand
{
public:
    QStringList words() const override { return {QStringLiteral("user"), QStringLiteral("add")}; }
    QString summary() const override
    {
        return QStringLiteral(
            "Add an account (admin; the first account must be an admin). Password from stdin or asked for.");
    }

protected:
    QStringList arguments() const override { return {QStringLiteral("NAME"), QStringLiteral("LEVEL")}; }
    int runWith(access::AccountStore &accounts, const access::Session &session, const QStringList &positional,
                const QCommandLineParser &parser, CliOutput &out) override;
};

} // namespace sc::core::cli
