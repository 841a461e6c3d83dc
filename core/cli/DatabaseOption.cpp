#include "core/cli/DatabaseOption.h"

#include <QDir>
#include <QFileInfo>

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
                                                        Use use, storage::Database::Options options)
{
    const QString file = path(parser);
    // The default file is made on first use, folders and all; a named one must be meant.
    if (parser.isSet(kDbOption) && !QFileInfo::exists(file)) {
        const QFileInfo fi(file);
        if (use == Use::Reads) {
            out.error(calibration::makeError(
                QStringLiteral("no such database (a command that only reads does not create one: check the "
                               "path)"),
                fi.absoluteFilePath()));
            return nullptr;
        }
        if (!fi.absoluteDir().exists()) {
            out.error(calibration::makeError(
                QStringLiteral(
                    "no such database, and its folder %1 does not exist (check the path, or create "
                    "the folder first)")
                    .arg(fi.absolutePath()),
                fi.absoluteFilePath()));
            return nullptr;
        }
    }
    auto db = storage::Database::open(file, options);
    if (!db) {
        out.error(db.error());
        return nullptr;
    }
    return std::move(db).value();
}

} // namespace sc::core::cli
