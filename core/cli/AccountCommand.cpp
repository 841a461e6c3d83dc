#include "core/cli/AccountCommand.h"

#include "core/cli/CliCredentials.h"
#include "core/cli/DatabaseOption.h"
#include "core/cli/ExitCode.h"

namespace sc::core::cli {

void AccountCommand::configure(QCommandLineParser &parser) const
{
    DatabaseOption::add(parser);
    CliCredentials::add(parser);
    for (const QString &a : arguments())
        parser.addPositionalArgument(a, a);
}

int AccountCommand::run(const QCommandLineParser &parser, const QStringList &positional, CliOutput &out)
{
    const QString name = words().join(QLatin1Char(' '));
    if (positional.size() != arguments().size()) {
        out.error(QStringLiteral("%1: expected %2")
                      .arg(name,
                           arguments().isEmpty() ? QStringLiteral("no arguments")
                                                 : arguments().join(QLatin1Char(' '))));
        return kExitUsage;
    }
    auto signedIn = CliCredentials::openAndSignIn(
        parser, out, onlyReads() ? DatabaseOption::Use::Reads : DatabaseOption::Use::Writes);
    if (!signedIn)
        return kExitFailure;
    access::AccountStore accounts(*signedIn->db);
    return runWith(accounts, signedIn->session, positional, parser, out);
}

} // namespace sc::core::cli
