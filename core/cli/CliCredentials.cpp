#include "core/cli/CliCredentials.h"

#include "core/access/AccountStore.h"
#include "core/cli/DatabaseOption.h"

#include <QTextStream>

#include <cstdio>
#include <termios.h>
#include <unistd.h>

namespace sc::core::cli {

namespace {
const QString kUserOption = QStringLiteral("user");
}

void CliCredentials::add(QCommandLineParser &parser)
{
    parser.addOption(QCommandLineOption(
        kUserOption, QStringLiteral("Act as account NAME (password from $SPLINECELL_PASSWORD or asked for)."),
        QStringLiteral("NAME")));
}

QString CliCredentials::readSecret(const QString &prompt)
{
    const bool terminal = ::isatty(STDIN_FILENO) == 1;
    termios saved {};
    if (terminal) {
        std::fprintf(stderr, "%s", qPrintable(prompt));
        std::fflush(stderr);
        ::tcgetattr(STDIN_FILENO, &saved);
        termios silent = saved;
        silent.c_lflag &= ~tcflag_t(ECHO);
        ::tcsetattr(STDIN_FILENO, TCSANOW, &silent);
    }
    QTextStream in(stdin);
    const QString line = in.readLine();
    if (terminal) {
        ::tcsetattr(STDIN_FILENO, TCSANOW, &saved);
        std::fprintf(stderr, "\n");
    }
    return line;
}

calibration::Expected<access::Session> CliCredentials::session(const QCommandLineParser &parser,
                                                               access::AccountStore &accounts)
{
    auto start = accounts.startupSession();
    if (!start)
        return start.error();
    if (!parser.isSet(kUserOption))
        return *start;
    const QString user = parser.value(kUserOption);
    QString password = qEnvironmentVariable("SPLINECELL_PASSWORD");
    if (password.isEmpty())
        password = readSecret(QStringLiteral("Password for %1: ").arg(user));
    // No password at all (a script without SPLINECELL_PASSWORD, standard input closed) is not a
    // wrong guess: counting it would lock the account, perhaps the only admin, for nothing.
    if (password.isEmpty())
        return calibration::makeError(QStringLiteral("no password given for '%1': set SPLINECELL_PASSWORD or "
                                                     "type it when asked on a terminal")
                                          .arg(user),
                                      QString(), 0, QStringLiteral("--user"));
    return accounts.login(user, password);
}

std::optional<CliCredentials::SignedIn> CliCredentials::openAndSignIn(const QCommandLineParser &parser,
                                                                      CliOutput &out, DatabaseOption::Use use)
{
    auto db = DatabaseOption::open(parser, out, use);
    if (!db)
        return std::nullopt;
    access::AccountStore accounts(*db);
    auto signedIn = session(parser, accounts);
    if (!signedIn) {
        out.error(signedIn.error());
        return std::nullopt;
    }
    return SignedIn {std::move(db), *signedIn};
}

} // namespace sc::core::cli
