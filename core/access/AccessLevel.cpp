#include "core/access/AccessLevel.h"

namespace sc::core::access {

QString toString(AccessLevel level)
{
    switch (level) {
    case AccessLevel::Operator:
        return QStringLiteral("operator");
    case AccessLevel::Technician:
        return QStringLiteral("technician");
    case AccessLevel::Engineer:
        return QStringLiteral("engineer");
    case AccessLevel::Admin:
        return QStringLiteral("admin");
    }
    return QStringLiteral("operator");
}

std::optional<AccessLevel> accessLevelFromString(const QString &name)
{
    const QString n = name.trimmed().toLower();
    for (AccessLevel l :
         {AccessLevel::Operator, AccessLevel::Technician, AccessLevel::Engineer, AccessLevel::Admin})
        if (toString(l) == n)
            return l;
    return std::nullopt;
}

} // namespace sc::core::access
