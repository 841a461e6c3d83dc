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

storage::Database::Options DatabaseOption::needing(int version, const QString &what)
{
    storage::Database::Options options;
    options.requiredSchemaVersion = version;
    options.requiredFor = what;
    return options;
}

std::unique_ptr<storage::Database> DatabaseOption::open(const QCommandLineParser &parser, CliOutput &out,
                                                        Use use, storage::Database::Options options)
{
    const QString file = path(parser);
    // The default file is made on first use, folders and all; a named one must be meant.
    if (parser.isSet(kDbOption) && !QFileInfo::exists(file)) {
        const QFileInfo fi(file);
        if (use != Use::Writes) {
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
    if (use == Use::Inspects) {
        // Nothing to look at yet, and a read-only command does not make a file to look at.
        if (!QFileInfo::exists(file)) {
            out.error(calibration::makeError(
                QStringLiteral("no database here yet (the app, or a command that writes, creates it; a "
                               "command that only reads does not: name another with --db)"),
                QFileInfo(file).absoluteFilePath()));
            return nullptr;
        }
        options.readOnly = true;
        options.create = false;
    }
    auto db = storage::Database::open(file, options);
    if (!db) {
        out.error(db.error());
        return nullptr;
    }
    return std::move(db).value();
}

} // namespace sc::core::cli
