#include "core/cli/UserListCommand.h"

#include "core/cli/ExitCode.h"

#include <QJsonArray>

namespace sc::core::cli {

int UserListCommand::runWith(access::AccountStore &accounts, const access::Session &session,
                             const QStringList &, const QCommandLineParser &, CliOutput &out)
{
    auto list = accounts.list();
    if (!list) {
        out.error(list.error());
        return kExitFailure;
    }
    if (out.json()) {
        QJsonArray array;
        for (const auto &a : *list)
            array.append(
                QJsonObject {{QStringLiteral("name"), a.name},
                             {QStringLiteral("level"), access::toString(a.level)},
                             {QStringLiteral("failed_attempts"), a.failedAttempts},
                             {QStringLiteral("locked_until"),
                              a.lockedUntil.isValid() ? a.lockedUntil.toString(Qt::ISODate) : QString()},
                             {QStringLiteral("created_at"), a.createdAt}});
        out.document({{QStringLiteral("access_control"),
                       session.accessControlOff ? QStringLiteral("off") : QStringLiteral("on")},
                      {QStringLiteral("accounts"), array}});
        return kExitOk;
    }
    if (session.accessControlOff)
        out.text(QStringLiteral("Access control is OFF: there are no accounts, so every change is allowed.\n"
                                "Add the first (admin) account with: splinecell-cli user add NAME admin"));
    for (const auto &a : *list)
        out.text(QStringLiteral("%1 %2%3")
                     .arg(a.name, -24)
                     .arg(access::toString(a.level), -12)
                     .arg(a.lockedUntil.isValid()
                              ? QStringLiteral(" locked until ") + a.lockedUntil.toString(Qt::ISODate)
                              : QString()));
    return kExitOk;
}

} // namespace sc::core::cli
