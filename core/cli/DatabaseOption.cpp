#include "core/cli/DatabaseOption.h"

namespace sc::core::cli {

namespace {
const QString kDbOption = QStringLiteral("db");
}

void DatabaseOption::add(QCommandLineParser &parser)
{
    parser.addOption(QCommandLineOption(
        kDbOption,
        QStringLiteral("SQLite database file (default: %1).").arg(storage::Database::defaultPath()),
        QStringLiteral("FILE")));
}

QString DatabaseOption::path(const QCommandLineParser &parser)
{
    return parser.isSet(kDbOption) ? parser.value(kDbOption) : storage::Database::defaultPath();
}

std::unique_ptr<storage::Database> DatabaseOption::open(const QCommandLineParser &parser, CliOutput &out,
                                                        storage::Database::Options options)
{
    auto db = storage::Database::open(path(parser), options);
    if (!db) {
        out.error(db.error());
        return nullptr;
    }
    return std::move(db).value();
}

} // namespace sc::core::cli
