#include "core/cli/UserPasswdCommand.h"

#include "core/cli/CliCredentials.h"
#include "core/cli/ExitCode.h"

namespace sc::core::cli {

int UserPasswdCommand::runWith(access::AccountStore &accounts, const access::Session &session,
                               const QStringList &positional, const QCommandLineParser &, CliOutput &out)
{
    const QString password
        = CliCredentials::readSecret(QStringLiteral("New password for %1: ").arg(positional[0]));
    if (auto ok = accounts.setPassword(session, positional[0], password); !ok) {
        out.error(ok.error());
        return kExitFailure;
    }
    if (out.json())
        out.document({{QStringLiteral("password_changed"), positional[0]}});
    else
        out.text(QStringLiteral("password of %1 changed").arg(positional[0]));
    return kExitOk;
}

} // namespace sc::core::cli
