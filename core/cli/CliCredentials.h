#pragma once

#include "calibration/Expected.h"
#include "core/access/Session.h"
#include "core/cli/CliOutput.h"
#include "core/cli/DatabaseOption.h"
#include "core/storage/Database.h"

#include <QCommandLineParser>

#include <memory>
#include <optional>

namespace sc::core::access {
class AccountStore;
}

namespace sc::core::cli {

/**
 * @brief Who runs a changing CLI command: `--user NAME`, with the password from the
 * SPLINECELL_PASSWORD environment variable or asked for on the terminal. With no accounts in
 * the database, access control is off; without --user, the session is operator level.
 */
class CliCredentials
{
public:
    /// The database a changing command works on, and who is signed in to it.
    struct SignedIn
    {
        std::unique_ptr<storage::Database> db;
        access::Session session;
    };

    /// @brief Adds `--user NAME` to @p parser.
    static void add(QCommandLineParser &parser);
    /// @brief Without --user, the startup session (access control off, or operator); with it, a
    /// login. An empty password is refused without counting as a failed attempt (no lockout).
    static calibration::Expected<access::Session> session(const QCommandLineParser &parser,
                                                          access::AccountStore &accounts);
    /// @brief Opens the database of --db and signs in to it (--user); prints the error (which
    /// names the file or the account) and returns nothing when either is refused.
    static std::optional<SignedIn> openAndSignIn(const QCommandLineParser &parser, CliOutput &out,
                                                 DatabaseOption::Use use = DatabaseOption::Use::Writes);
    /// A password read from the terminal without echo, or one line of standard input.
    static QString readSecret(const QString &prompt);
};

} // namespace sc::core::cli
