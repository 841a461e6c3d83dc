#include "core/access/Permission.h"

namespace sc::core::access {

AccessLevel requiredLevel(Permission permission)
{
    switch (permission) {
    case Permission::RunProduction:
        return AccessLevel::Operator;
    case Permission::AcceptCalibration:
        return AccessLevel::Technician;
    case Permission::EditProfile:
    case Permission::ActivateProfile:
    case Permission::ManageExperience:
    case Permission::EditPayload:
        return AccessLevel::Engineer;
    case Permission::ManageAccounts:
        return AccessLevel::Admin;
    }
    return AccessLevel::Admin;
}

QString describe(Permission permission)
{
    switch (permission) {
    case Permission::RunProduction:
        return QStringLiteral("run production");
    case Permission::AcceptCalibration:
        return QStringLiteral("accept a calibration");
    case Permission::EditProfile:
        return QStringLiteral("change a tuning profile");
    case Permission::ActivateProfile:
        return QStringLiteral("activate a tuning profile");
    case Permission::ManageExperience:
        return QStringLiteral("change the experience database");
    case Permission::EditPayload:
        return QStringLiteral("change the payload");
    case Permission::ManageAccounts:
        return QStringLiteral("manage accounts");
    }
    return QStringLiteral("do this");
}

} // namespace sc::core::access
