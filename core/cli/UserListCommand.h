#pragma once

#include "core/cli/AccountCommand.h"

namespace sc::core::cli {

/**
 * @brief `splinecell-cli user list`: List the accounts and whether access control is on.
 */
class UserListCommand : public AccountCommand
{
public:
    QStringList words() const override { return {QStringLiteral("user"), QStringLiteral("list")}; }
    QString summary() const override
    {
        return QStringLiteral("List the accounts and whether access control is on.");
    }

protected:
    QStringList arguments() const override { return {}; }
    bool onlyReads() const override { return true; }
    int runWith(access::AccountStore &accounts, const access::Session &session, const QStringList &positional,
                const QCommandLineParser &parser, CliOutput &out) override;
};

} // namespace sc::core::cli
