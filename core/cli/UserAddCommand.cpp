#include "core/cli/UserAddCommand.h"

#include "core/cli/CliCredentials.h"
#include "core/cli/ExitCode.h"

namespace sc::core::cli {

int UserAddCommand::runWith(access::AccountStore &accounts, const access::Session &session,
                            const QStringList &positional, const QCommandLineParser &, CliOutput &out)
{
    const auto level = access::accessLevelFromString(positional[1]);
    if (!level) {
        out.error(QStringLiteral("user add: unknown level '%1' (operator, technician, engineer, admin)")
                      .arg(positional[1]));
        return kExitUsage;
    }
    const QString password
        = CliCredentials::readSecret(QStringLiteral("New password for %1: ").arg(positional[0]));
    if (auto ok = accounts.add(session, positional[0], *level, password); !ok) {
        out.error(ok.error());
        return kExitFailure;
    }
    if (out.json())
        out.document(
            {{QStringLiteral("added"), positional[0]}, {QStringLiteral("level"), access::toString(*level)}});
    else
        out.text(QStringLiteral("added %1 (%2)").arg(positional[0], access::toString(*level)));
    return kExitOk;
}

} // namespace sc::core::cli
