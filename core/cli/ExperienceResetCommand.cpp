#include "core/cli/ExperienceResetCommand.h"

#include "core/cli/CliCredentials.h"
#include "core/cli/ExitCode.h"
#include "core/cli/RunningBatchCheck.h"
#include "core/learning/ExperienceBase.h"
#include "core/storage/ExperienceStore.h"

namespace sc::core::cli {

void ExperienceResetCommand::configure(QCommandLineParser &parser) const
{
    DatabaseOption::add(parser);
    CliCredentials::add(parser);
}

int ExperienceResetCommand::run(const QCommandLineParser &parser, const QStringList &positional,
                                CliOutput &out)
{
    if (!positional.isEmpty()) {
        out.error(QStringLiteral("experience reset: unexpected argument '%1'").arg(positional.first()));
        return kExitUsage;
    }
    auto signedIn = CliCredentials::openAndSignIn(parser, out, DatabaseOption::Use::Reads);
    if (!signedIn)
        return kExitFailure;
    const auto &[db, session] = *signedIn;
    if (auto idle = RunningBatchCheck::refuse(*db, QStringLiteral("reset the experience")); !idle) {
        out.error(idle.error());
        return kExitFailure;
    }
    storage::ExperienceStore store(*db);
    learning::ExperienceBase before;
    if (auto ok = store.load(before); !ok) {
        out.error(ok.error());
        return kExitFailure;
    }
    if (auto ok = store.reset(session, nullptr); !ok) {
        out.error(ok.error());
        return kExitFailure;
    }
    if (out.json())
        out.document({{QStringLiteral("database"), db->path()},
                      {QStringLiteral("forgotten_examples"), static_cast<qint64>(before.sequenceCount())}});
    else
        out.text(QStringLiteral("experience of %1 reset: %2 examples forgotten; the assembly history stays")
                     .arg(db->path())
                     .arg(before.sequenceCount()));
    return kExitOk;
}

} // namespace sc::core::cli
