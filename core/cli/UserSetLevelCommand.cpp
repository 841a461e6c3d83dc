#include "core/cli/UserSetLevelCommand.h"

#include "core/cli/ExitCode.h"

namespace sc::core::cli {

int UserSetLevelCommand::runWith(access::AccountStore &accounts, const access::Session &session,
                                 const QStringList &positional, const QCommandLineParser &, CliOutput &out)
{
    const auto level = access::accessLevelFromString(positional[1]);
    if (!level) {
        out.error(QStringLiteral("user set-level: unknown level '%1' (operator, technician, engineer, admin)")
                      .arg(positional[1]));
        return kExitUsage;
    }
    if (auto ok = accounts.setLevel(session, positional[0], *level); !ok) {
        out.error(ok.error());
        return kExitFailure;
    }
    if (out.json())
        out.document(
            {{QStringLiteral("user"), positional[0]}, {QStringLiteral("level"), access::toString(*level)}});
    else
        out.text(QStringLiteral("%1 is now %2").arg(positional[0], access::toString(*level)));
    return kExitOk;
}

} // namespace sc::core::cli
