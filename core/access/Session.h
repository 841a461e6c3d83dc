#pragma once

#include "calibration/Expected.h"
#include "core/access/AccessLevel.h"
#include "core/access/Permission.h"

#include <QDateTime>
#include <QMetaType>
#include <QString>

namespace sc::core::access {

/**
 * @brief Who is acting: a plain value passed with every change into core (and with commands to
 * the worker), so that core checks the level itself and the audit log names the actor.
 */
struct Session
{
    QString user; ///< account name; empty when nobody is logged in
    AccessLevel level = AccessLevel::Operator;
    bool accessControlOff = false; ///< no accounts exist: everything is allowed
    QDateTime loginTime;

    /// No accounts exist yet (a fresh install): every change is allowed, and says so.
    static Session accessControlDisabled();
    /// Accounts exist but nobody is logged in: operator level.
    static Session anonymousOperator();
    /// @p user logged in at @p at (UTC) with @p level.
    static Session loggedIn(const QString &user, AccessLevel level, const QDateTime &at);

    /// The name the audit log records.
    QString actor() const;
    /// A status-bar description, e.g. "Engineer: alice" or "Access control off (no accounts)".
    QString describe() const;

    /// True at or above the permission's required level, and always while access control is off.
    bool allows(Permission permission) const;
    /// Success, or an Error that says what is needed and who is logged in.
    calibration::Expected<void> require(Permission permission) const;
};

} // namespace sc::core::access

Q_DECLARE_METATYPE(sc::core::access::Session)
