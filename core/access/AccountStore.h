#pragma once

#include "calibration/Expected.h"
#include "core/access/Account.h"
#include "core/access/PasswordHash.h"
#include "core/access/Session.h"

#include <QDateTime>
#include <QList>

#include <functional>

namespace sc::core::storage {
class Database;
}

namespace sc::core::access {

/**
 * @brief Accounts in the database: add, remove, change level or password, log in.
 *
 * Every change needs the admin level (Permission::ManageAccounts), except the very first account
 * on a fresh install, which must itself be an admin. Each change is written to the audit log in
 * the same transaction. Five wrong passwords in a row lock an account for 15 minutes.
 */
class AccountStore
{
public:
    using Clock = std::function<QDateTime()>;
    static constexpr int kMaxFailedAttempts = 5;
    static constexpr int kLockoutSeconds = 15 * 60;
    static constexpr int kMinPasswordLength = 8;

    explicit AccountStore(storage::Database &db, Clock clock = {},
                          int iterations = PasswordHash::kDefaultIterations);

    /// False on a fresh install (access control off); an error only when the table cannot be read.
    calibration::Expected<bool> hasAccounts() const;
    /// The session a program starts with: access control off when there are no accounts,
    /// operator (not logged in) otherwise.
    calibration::Expected<Session> startupSession() const;
    /// Every account, sorted by name (no password digests).
    calibration::Expected<QList<Account>> list() const;

    /// Needs the admin level (the first account must itself be an admin); names are 1–64 of
    /// `[A-Za-z0-9_.-]`, passwords at least kMinPasswordLength. Audited in the same transaction.
    calibration::Expected<void> add(const Session &by, const QString &name, AccessLevel level,
                                    const QString &password);
    /// Refuses to remove the last admin unless it is the last account (access control is then off
    /// again). Needs the admin level; audited in the same transaction.
    calibration::Expected<void> remove(const Session &by, const QString &name);
    /// Refuses to demote the last admin. Needs the admin level; audited in the same transaction.
    calibration::Expected<void> setLevel(const Session &by, const QString &name, AccessLevel level);
    /// Admins may set anyone's password; a logged-in user may set their own.
    calibration::Expected<void> setPassword(const Session &by, const QString &name, const QString &password);

    /// A session at the account's level, or an error (unknown name and wrong password give the
    /// same message; a locked account says until when).
    calibration::Expected<Session> login(const QString &name, const QString &password);

private:
    enum class AdminAfter { No, Yes };
    enum class Removal { No, Yes };

    QDateTime now() const;
    /// The account @p name, or an error when it does not exist or when the change would leave
    /// accounts without an admin.
    calibration::Expected<Account> accountForChange(const QString &name, AdminAfter adminAfter,
                                                    Removal removal) const;

    storage::Database &m_db;
    Clock m_clock;
    int m_iterations;
};

} // namespace sc::core::access
