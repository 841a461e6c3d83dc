#pragma once

#include "core/access/AccessLevel.h"

#include <QDateTime>
#include <QMetaType>
#include <QString>

namespace sc::core::access {

/**
 * @brief An account as listed (never with its password digest).
 */
struct Account
{
    QString name;
    AccessLevel level = AccessLevel::Operator;
    int failedAttempts = 0;
    QDateTime lockedUntil; ///< invalid when not locked
    QString createdAt;
};

} // namespace sc::core::access
Q_DECLARE_METATYPE(sc::core::access::Account)
