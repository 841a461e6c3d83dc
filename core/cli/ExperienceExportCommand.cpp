#include "core/cli/ExperienceExportCommand.h"

#include "core/cli/CliCredentials.h"
#include "core/cli/ExitCode.h"
#include "core/storage/ExperienceStore.h"

namespace sc::core::cli {

void ExperienceExportCommand::configure(QCommandLineParser &parser) const
{
    parser.addPositionalArgument(QStringLiteral("FILE.csv"), QStringLiteral("The experience file to write."));
    DatabaseOption::add(parser);
    CliCredentials::add(parser);
}

int ExperienceExportCommand::run(const QCommandLineParser &parser, const QStringList &positional,
                                 CliOutput &out)
{
    if (positional.size() != 1) {
        out.error(positional.isEmpty()
                      ? QStringLiteral("experience export: name the file to write")
                      : QStringLiteral("experience export: unexpected argument '%1'").arg(positional.at(1)));
        return kExitUsage;
    }
    auto signedIn = CliCredentials::openAndSignIn(parser, out, DatabaseOption::Use::Reads);
    if (!signedIn)
        return kExitFailure;
    const auto &[db, session] = *signedIn;
    const QString &file = positional.first();
    auto written = storage::ExperienceStore(*db).exportCsv(file, session);
    if (!written) {
        out.error(written.error());
        return kExitFailure;
    }
    if (out.json())
        out.document({{QStringLiteral("database"), db->path()},
                      {QStringLiteral("file"), file},
                      {QStringLiteral("examples"), static_cast<qint64>(*written)}});
    else
        out.text(QStringLiteral("%1 examples written to %2").arg(*written).arg(file));
    return kExitOk;
}

} // namespace sc::core::cli
