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
    static void add(QCommandLineParser &parser);
    /// The file --db names, or Database::defaultPath().
    static QString path(const QCommandLineParser &parser);
    /// Opens the database, printing the error (which names the file) when it is refused.
    static std::unique_ptr<storage::Database> open(const QCommandLineParser &parser, CliOutput &out,
                                                   storage::Database::Options options = {});
};

} // namespace sc::core::cli
