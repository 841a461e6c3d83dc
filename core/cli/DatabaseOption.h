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
    enum class Use { Reads, Writes };

    /// Adds `--db FILE`; its help text shows the default path.
    static void add(QCommandLineParser &parser);
    /// The file --db names, or Database::defaultPath().
    static QString path(const QCommandLineParser &parser);
    /// Opens the database, printing the error (which names the file) when it is refused.
    static std::unique_ptr<storage::Database> open(const QCommandLineParser &parser, CliOutput &out, Use use,
                                                   storage::Database::Options options = {});
};

} // namespace sc::core::cli
