#pragma once

#include "core/cli/CliOutput.h"
#include "core/storage/Database.h"

#include <QCommandLineParser>

#include <memory>

namespace sc::core::cli {

/**
 * @brief The `--db FILE` option every database-using command shares, and opening that file
 * (the default under the user's data location when absent).
 */
class DatabaseOption
{
public:
    /// What the command does with the file. A file named by --db that does not exist is a
    /// mistyped path to a command that only reads (it would report on an empty database made
    /// up on the spot); one that writes creates it, but only in a folder that exists.
    /// Inspects: only reads, and opens the file read-only (Database::Options::readOnly), so that
    /// the file and its folder are left byte for byte as they were — no WAL switch, no
    /// migration of an older file. Reads: writes nothing of its own, but the open migrates an
    /// older file, and signing in (--user) records failed attempts.
    enum class Use { Inspects, Reads, Writes };

    /// Adds `--db FILE`; its help text shows the default path.
    static void add(QCommandLineParser &parser);
    /// The file --db names, or Database::defaultPath().
    static QString path(const QCommandLineParser &parser);
    /// @brief Options for Use::Inspects: a file with a schema older than @p version has no
    /// @p what, which the command reads, and is refused naming its version and the upgrade.
    static storage::Database::Options needing(int version, const QString &what);
    /// Opens the database, printing the error (which names the file) when it is refused. For
    /// Use::Inspects, Options::readOnly is set, and @p options' requiredSchemaVersion says
    /// which older files still have what the command reads.
    static std::unique_ptr<storage::Database> open(const QCommandLineParser &parser, CliOutput &out, Use use,
                                                   storage::Database::Options options = {});
};

} // namespace sc::core::cli
