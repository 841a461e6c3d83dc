#include "core/cli/ProfileDiffCommand.h"

#include "core/cli/DatabaseOption.h"
#include "core/cli/ExitCode.h"
#include "core/profiles/ProfileDiff.h"
#include "core/profiles/ProfileReference.h"
#include "core/profiles/ProfileStore.h"

#include <memory>

namespace sc::core::cli {

void ProfileDiffCommand::configure(QCommandLineParser &parser) const
{
    parser.addPositionalArgument(QStringLiteral("A"),
                                 QStringLiteral("Stored NAME[@VERSION] or profile FILE."));
    parser.addPositionalArgument(QStringLiteral("B"),
                                 QStringLiteral("Stored NAME[@VERSION] or profile FILE."));
    DatabaseOption::add(parser);
}

int ProfileDiffCommand::run(const QCommandLineParser &parser, const QStringList &positional, CliOutput &out)
{
    if (positional.size() != 2) {
        out.error(QStringLiteral("profile diff: expected A and B"));
        return kExitUsage;
    }
    // Two files need no database: do not create one for them.
    std::unique_ptr<storage::Database> db;
    std::unique_ptr<profiles::ProfileStore> store;
    if (!profiles::ProfileReference::isFile(positional[0])
        || !profiles::ProfileReference::isFile(positional[1])) {
        db = DatabaseOption::open(parser, out, DatabaseOption::Use::Inspects,
                                  DatabaseOption::needing(profiles::ProfileStore::migration().version,
                                                          QStringLiteral("stored tuning profiles")));
        if (!db)
            return kExitFailure;
        store = std::make_unique<profiles::ProfileStore>(*db);
    }
    auto a = profiles::ProfileReference::resolve(positional[0], store.get());
    if (!a) {
        out.error(a.error());
        return kExitFailure;
    }
    auto b = profiles::ProfileReference::resolve(positional[1], store.get());
    if (!b) {
        out.error(b.error());
        return kExitFailure;
    }
    const auto changes = profiles::ProfileDiff::compute(*a, *b);
    if (out.json()) {
        out.document({{QStringLiteral("a"), positional[0]},
                      {QStringLiteral("b"), positional[1]},
                      {QStringLiteral("identical"), changes.empty()},
                      {QStringLiteral("changes"), profiles::ProfileDiff::toJson(changes)}});
        return kExitOk;
    }
    if (changes.empty())
        out.text(QStringLiteral("no differences"));
    for (const auto &c : changes)
        out.text(
            QStringLiteral("%1: %2 -> %3")
                .arg(c.field, profiles::FieldChange::text(c.before), profiles::FieldChange::text(c.after)));
    return kExitOk;
}

} // namespace sc::core::cli
