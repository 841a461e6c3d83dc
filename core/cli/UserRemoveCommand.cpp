#include "core/cli/UserRemoveCommand.h"

#include "core/cli/ExitCode.h"

namespace sc::core::cli {

int UserRemoveCommand::runWith(access::AccountStore &accounts, const access::Session &session,
                               const QStringList &positional, const QCommandLineParser &, CliOutput &out)
{
    if (auto ok = accounts.remove(session, positional[0]); !ok) {
        out.error(ok.error());
        return kExitFailure;
    }
    if (out.json())
        out.document({{QStringLiteral("removed"), positional[0]}});
    else
        out.text(QStringLiteral("removed %1").arg(positional[0]));
    return kExitOk;
}

} // namespace sc::core::cli
