#pragma once

#include "calibration/Expected.h"
#include "core/access/Session.h"
#include "core/cli/CliOutput.h"

#include <QCommandLineParser>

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
    static void add(QCommandLineParser &parser);
    static calibration::Expected<access::Session> session(const QCommandLineParser &parser,
                                                          access::AccountStore &accounts);
    /// A password read from the terminal without echo, or one line of standard input.
    static QString readSecret(const QString &prompt);
};

} // namespace sc::core::cli
