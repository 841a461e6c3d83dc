#include "core/cli/ExperienceImportCommand.h"

#include "core/cli/CliCredentials.h"
#include "core/cli/ExitCode.h"
#include "core/cli/RunningBatchCheck.h"
#include "core/learning/ExperienceBase.h"
#include "core/storage/ExperienceStore.h"

namespace sc::core::cli {

void ExperienceImportCommand::configure(QCommandLineParser &parser) const
{
    parser.addPositionalArgument(QStringLiteral("FILE.csv"),
                                 QStringLiteral("An experience file (from `experience export`)."));
    parser.addOption(
        {QStringLiteral("append"), QStringLiteral("Keep the stored examples and add the file's.")});
    DatabaseOption::add(parser);
    CliCredentials::add(parser);
}

int ExperienceImportCommand::run(const QCommandLineParser &parser, const QStringList &positional,
                                 CliOutput &out)
{
    if (positional.size() != 1) {
        out.error(positional.isEmpty()
                      ? QStringLiteral("experience import: name the file to read")
                      : QStringLiteral("experience import: unexpected argument '%1'").arg(positional.at(1)));
        return kExitUsage;
    }
    // Use::Reads: a mistyped --db is an error, not a new empty database to import into.
    auto signedIn = CliCredentials::openAndSignIn(parser, out, DatabaseOption::Use::Reads);
    if (!signedIn)
        return kExitFailure;
    const auto &[db, session] = *signedIn;
    if (auto idle = RunningBatchCheck::refuse(*db, QStringLiteral("import experience")); !idle) {
        out.error(idle.error());
        return kExitFailure;
    }
    const bool append = parser.isSet(QStringLiteral("append"));
    const QString &file = positional.first();
    learning::ExperienceBase base;
    auto read = storage::ExperienceStore(*db).importCsv(
        file,
        append ? storage::ExperienceStore::ImportMode::Append : storage::ExperienceStore::ImportMode::Replace,
        session, &base);
    if (!read) {
        out.error(read.error());
        return kExitFailure;
    }
    if (out.json())
        out.document({{QStringLiteral("database"), db->path()},
                      {QStringLiteral("file"), file},
                      {QStringLiteral("mode"), append ? QStringLiteral("append") : QStringLiteral("replace")},
                      {QStringLiteral("imported_examples"), static_cast<qint64>(*read)},
                      {QStringLiteral("examples"), static_cast<qint64>(base.sequenceCount())},
                      {QStringLiteral("example_states"), static_cast<qint64>(base.stateCount())}});
    else
        out.text(QStringLiteral("%1 examples imported from %2 (%3); the database now holds %4 examples "
                                "covering %5 states")
                     .arg(*read)
                     .arg(file,
                          append ? QStringLiteral("kept the stored ones")
                                 : QStringLiteral("replaced the stored ones"))
                     .arg(base.sequenceCount())
                     .arg(base.stateCount()));
    return kExitOk;
}

} // namespace sc::core::cli
