#include "core/access/Session.h"

namespace sc::core::access {

Session Session::accessControlDisabled()
{
    Session s;
    s.level = AccessLevel::Admin;
    s.accessControlOff = true;
    return s;
}

Session Session::anonymousOperator()
{
    return Session {};
}

Session Session::loggedIn(const QString &user, AccessLevel level, const QDateTime &at)
{
    Session s;
    s.user = user;
    s.level = level;
    s.loginTime = at;
    return s;
}

QString Session::actor() const
{
    if (accessControlOff)
        return QStringLiteral("(access control off)");
    if (user.isEmpty())
        return QStringLiteral("(operator, not logged in)");
    return user;
}

QString Session::describe() const
{
    if (accessControlOff)
        return QStringLiteral("Access control off (no accounts)");
    QString levelName = toString(level);
    levelName[0] = levelName[0].toUpper();
    if (user.isEmpty())
        return levelName + QStringLiteral(" (not logged in)");
    return levelName + QStringLiteral(": ") + user;
}

bool Session::allows(Permission permission) const
{
    return accessControlOff || int(level) >= int(requiredLevel(permission));
}

calibration::Expected<void> Session::require(Permission permission) const
{
    if (allows(permission))
        return {};
    return calibration::makeError(
        QStringLiteral("permission denied: to %1 you need %2 level; %3 is %4 level")
            .arg(access::describe(permission), toString(requiredLevel(permission)),
                 user.isEmpty() ? QStringLiteral("this session (not logged in)") : user, toString(level)));
}

} // namespace sc::core::access
