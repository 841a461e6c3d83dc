#pragma once

#include "core/access/AccountStore.h"
#include "core/cli/Command.h"

namespace sc::core::cli {

/**
 * @brief Base of the `user …` commands: opens the database (--db), works out who is acting
 * (--user), and hands both to runWith().
 */
class AccountCommand : public Command
{
public:
    void configure(QCommandLineParser &parser) const override;
    int run(const QCommandLineParser &parser, const QStringList &positional, CliOutput &out) final;

protected:
    /// Number of positional arguments after the command words, and their names for messages.
    virtual QStringList arguments() const = 0;
    /// True for a command that only reads the accounts (a missing --db file is then an error).
    virtual bool onlyReads() const { return false; }
    virtual int runWith(access::AccountStore &accounts, const access::Session &session,
                        const QStringList &positional, const QCommandLineParser &parser, CliOutput &out)
        = 0;
};

} // namespace sc::core::cli
