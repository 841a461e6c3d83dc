#pragma once

#include "core/cli/AccountCommand.h"

namespace sc::core::cli {

/**
 * @brief `splinecell-cli user remove NAME`: Remove an account (admin).
 */
class UserRemoveCommand : public AccountCommand
{
public:
    QStringList words() const override { return {QStringLiteral("user"), QStringLiteral("remove")}; }
    QString summary() const override { return QStringLiteral("Remove an account (admin)."); }

protected:
    QStringList arguments() const override { return {QStringLiteral("NAME")}; }
    int runWith(access::AccountStore &accounts, const access::Session &session, const QStringList &positional,
                const QCommandLineParser &parser, CliOutput &out) override;
};

} // namespace sc::core::cli
