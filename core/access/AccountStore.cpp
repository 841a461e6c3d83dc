#include "core/access/AccountStore.h"

#include "core/access/AuditLog.h"
#include "core/storage/Database.h"

#include <QRegularExpression>
#include <QSqlError>
#include <QSqlQuery>

namespace sc::core::access {

using calibration::Error;
using calibration::Expected;
using calibration::makeError;

namespace {

Expected<void> validateName(const QString &name)
{
    static const QRegularExpression kName(QStringLiteral("^[A-Za-z0-9_.-]{1,64}$"));
    if (!kName.match(name).hasMatch())
        return makeError(QStringLiteral("an account name is 1 to 64 letters, digits, '.', '_' or '-'"), {}, 0,
                         QStringLiteral("name"));
    return {};
}

Expected<void> validatePassword(const QString &password)
{
    if (password.size() < AccountStore::kMinPasswordLength)
        return makeError(
            QStringLiteral("a password needs at least %1 characters").arg(AccountStore::kMinPasswordLength),
            {}, 0, QStringLiteral("password"));
    return {};
}

Error sqlError(const QString &what, const QSqlQuery &q, const QSqlDatabase &db)
{
    return makeError(what + QStringLiteral(": ") + q.lastError().text(), db.databaseName());
}

} // namespace

AccountStore::AccountStore(storage::Database &db, Clock clock, int iterations)
    : m_db(db)
    , m_clock(std::move(clock))
    , m_iterations(iterations)
{ }

QDateTime AccountStore::now() const
{
    return m_clock ? m_clock() : QDateTime::currentDateTimeUtc();
}

Expected<bool> AccountStore::hasAccounts() const
{
    QSqlDatabase db = m_db.connection();
    QSqlQuery q(db);
    if (!q.exec(QStringLiteral("SELECT COUNT(*) FROM users")) || !q.next())
        return sqlError(QStringLiteral("cannot read accounts"), q, db);
    return q.value(0).toInt() > 0;
}

Expected<Session> AccountStore::startupSession() const
{
    auto any = hasAccounts();
    if (!any)
        return any.error();
    return *any ? Session::anonymousOperator() : Session::accessControlDisabled();
}

Expected<Account> AccountStore::accountForChange(const QString &name, AdminAfter adminAfter,
                                                 Removal removal) const
{
    auto accounts = list();
    if (!accounts)
        return accounts.error();
    const auto it
        = std::find_if(accounts->begin(), accounts->end(), [&](const Account &a) { return a.name == name; });
    if (it == accounts->end())
        return makeError(QStringLiteral("no account named '%1'").arg(name), {}, 0, QStringLiteral("name"));
    if (it->level == AccessLevel::Admin && adminAfter == AdminAfter::No) {
        const auto admins = std::count_if(accounts->begin(), accounts->end(),
                                          [](const Account &a) { return a.level == AccessLevel::Admin; });
        // Removing the very last account is allowed: access control is then off again.
        const bool lastAccount = removal == Removal::Yes && accounts->size() == 1;
        if (admins <= 1 && !lastAccount)
            return makeError(QStringLiteral("'%1' is the last admin; make another admin first").arg(name));
    }
    return *it;
}

Expected<QList<Account>> AccountStore::list() const
{
    QSqlDatabase db = m_db.connection();
    QSqlQuery q(db);
    if (!q.exec(QStringLiteral(
            "SELECT name, level, failed_attempts, locked_until, created_at FROM users ORDER BY name")))
        return sqlError(QStringLiteral("cannot read accounts"), q, db);
    QList<Account> out;
    while (q.next()) {
        Account a;
        a.name = q.value(0).toString();
        a.level = accessLevelFromString(q.value(1).toString()).value_or(AccessLevel::Operator);
        a.failedAttempts = q.value(2).toInt();
        a.lockedUntil = QDateTime::fromString(q.value(3).toString(), Qt::ISODate);
        a.createdAt = q.value(4).toString();
        out.append(a);
    }
    return out;
}

Expected<void> AccountStore::add(const Session &by, const QString &name, AccessLevel level,
                                 const QString &password)
{
    if (auto ok = by.require(Permission::ManageAccounts); !ok)
        return ok;
    if (auto ok = validateName(name); !ok)
        return ok;
    if (auto ok = validatePassword(password); !ok)
        return ok;
    auto any = hasAccounts();
    if (!any)
        return any.error();
    if (!*any && level != AccessLevel::Admin)
        return makeError(
            QStringLiteral("the first account must be an admin, or nobody could manage accounts"), {}, 0,
            QStringLiteral("level"));

    const QString digest = PasswordHash::make(password, m_iterations);
    return m_db.transaction([&](QSqlDatabase &db) -> Expected<void> {
        QSqlQuery q(db);
        q.prepare(QStringLiteral("SELECT COUNT(*) FROM users WHERE name = ?"));
        q.addBindValue(name);
        if (!q.exec() || !q.next())
            return sqlError(QStringLiteral("cannot read accounts"), q, db);
        if (q.value(0).toInt() > 0)
            return makeError(QStringLiteral("an account named '%1' exists already").arg(name), {}, 0,
                             QStringLiteral("name"));
        q.prepare(QStringLiteral("INSERT INTO users (name, level, password_hash, failed_attempts, "
                                 "created_at) VALUES (?, ?, ?, 0, ?)"));
        q.addBindValue(name);
        q.addBindValue(toString(level));
        q.addBindValue(digest);
        q.addBindValue(now().toString(Qt::ISODate));
        if (!q.exec())
            return sqlError(QStringLiteral("cannot add the account"), q, db);
        auto logged = AuditLog::append(db, by, QStringLiteral("user.add"), QStringLiteral("user ") + name,
                                       QStringLiteral("(none)"), QStringLiteral("level ") + toString(level));
        if (!logged)
            return logged.error();
        return {};
    });
}

Expected<void> AccountStore::remove(const Session &by, const QString &name)
{
    if (auto ok = by.require(Permission::ManageAccounts); !ok)
        return ok;
    auto account = accountForChange(name, AdminAfter::No, Removal::Yes);
    if (!account)
        return account.error();
    const AccessLevel level = account->level;
    return m_db.transaction([&](QSqlDatabase &db) -> Expected<void> {
        QSqlQuery q(db);
        q.prepare(QStringLiteral("DELETE FROM users WHERE name = ?"));
        q.addBindValue(name);
        if (!q.exec())
            return sqlError(QStringLiteral("cannot remove the account"), q, db);
        auto logged
            = AuditLog::append(db, by, QStringLiteral("user.remove"), QStringLiteral("user ") + name,
                               QStringLiteral("level ") + toString(level), QStringLiteral("(removed)"));
        if (!logged)
            return logged.error();
        return {};
    });
}

Expected<void> AccountStore::setLevel(const Session &by, const QString &name, AccessLevel level)
{
    if (auto ok = by.require(Permission::ManageAccounts); !ok)
        return ok;
    auto account
        = accountForChange(name, level == AccessLevel::Admin ? AdminAfter::Yes : AdminAfter::No, Removal::No);
    if (!account)
        return account.error();
    const AccessLevel before = account->level;
    return m_db.transaction([&](QSqlDatabase &db) -> Expected<void> {
        QSqlQuery q(db);
        q.prepare(QStringLiteral("UPDATE users SET level = ? WHERE name = ?"));
        q.addBindValue(toString(level));
        q.addBindValue(name);
        if (!q.exec())
            return sqlError(QStringLiteral("cannot change the level"), q, db);
        auto logged = AuditLog::append(db, by, QStringLiteral("user.level"), QStringLiteral("user ") + name,
                                       QStringLiteral("level ") + toString(before),
                                       QStringLiteral("level ") + toString(level));
        if (!logged)
            return logged.error();
        return {};
    });
}

Expected<void> AccountStore::setPassword(const Session &by, const QString &name, const QString &password)
{
    const bool self = !by.accessControlOff && !by.user.isEmpty() && by.user == name;
    if (!self) {
        if (auto ok = by.require(Permission::ManageAccounts); !ok)
            return ok;
    }
    if (auto ok = validatePassword(password); !ok)
        return ok;
    const QString digest = PasswordHash::make(password, m_iterations);
    return m_db.transaction([&](QSqlDatabase &db) -> Expected<void> {
        QSqlQuery q(db);
        q.prepare(QStringLiteral(
            "UPDATE users SET password_hash = ?, failed_attempts = 0, locked_until = NULL WHERE name = ?"));
        q.addBindValue(digest);
        q.addBindValue(name);
        if (!q.exec())
            return sqlError(QStringLiteral("cannot change the password"), q, db);
        if (q.numRowsAffected() != 1)
            return makeError(QStringLiteral("no account named '%1'").arg(name), {}, 0,
                             QStringLiteral("name"));
        auto logged
            = AuditLog::append(db, by, QStringLiteral("user.password"), QStringLiteral("user ") + name,
                               QStringLiteral("(digest)"), QStringLiteral("(new digest)"));
        if (!logged)
            return logged.error();
        return {};
    });
}

Expected<Session> AccountStore::login(const QString &name, const QString &password)
{
    QSqlDatabase db = m_db.connection();
    QSqlQuery q(db);
    q.prepare(QStringLiteral(
        "SELECT level, password_hash, failed_attempts, locked_until FROM users WHERE name = ?"));
    q.addBindValue(name);
    if (!q.exec())
        return sqlError(QStringLiteral("cannot read accounts"), q, db);
    const QString refused = QStringLiteral("unknown account or wrong password");
    if (!q.next()) {
        // Spend the same time as a real check, so that timing does not reveal which names exist.
        PasswordHash::verify(password, PasswordHash::make(QStringLiteral("timing-equaliser"), m_iterations));
        return makeError(refused);
    }
    const auto level = accessLevelFromString(q.value(0).toString());
    const QString digest = q.value(1).toString();
    const int failed = q.value(2).toInt();
    const QDateTime lockedUntil = QDateTime::fromString(q.value(3).toString(), Qt::ISODate);
    q.finish();
    const QDateTime t = now();
    if (lockedUntil.isValid() && t < lockedUntil)
        return makeError(QStringLiteral("account '%1' is locked after %2 wrong passwords until %3 UTC")
                             .arg(name)
                             .arg(kMaxFailedAttempts)
                             .arg(lockedUntil.toString(Qt::ISODate)));

    if (!level || !PasswordHash::verify(password, digest)) {
        const int attempts = failed + 1;
        const bool lock = attempts >= kMaxFailedAttempts;
        auto recorded = m_db.transaction([&](QSqlDatabase &tx) -> Expected<void> {
            QSqlQuery u(tx);
            u.prepare(
                QStringLiteral("UPDATE users SET failed_attempts = ?, locked_until = ? WHERE name = ?"));
            u.addBindValue(lock ? 0 : attempts);
            u.addBindValue(lock ? QVariant(t.addSecs(kLockoutSeconds).toString(Qt::ISODate))
                                : QVariant(QString()));
            u.addBindValue(name);
            if (!u.exec())
                return sqlError(QStringLiteral("cannot record the failed login"), u, tx);
            if (lock) {
                auto logged
                    = AuditLog::append(tx, Session::anonymousOperator(), QStringLiteral("user.locked"),
                                       QStringLiteral("user ") + name, QStringLiteral("unlocked"),
                                       QStringLiteral("locked for %1 s after %2 wrong passwords")
                                           .arg(kLockoutSeconds)
                                           .arg(kMaxFailedAttempts));
                if (!logged)
                    return logged.error();
            }
            return {};
        });
        if (!recorded)
            return recorded.error();
        return makeError(lock ? QStringLiteral("wrong password; account '%1' is now locked for %2 minutes")
                                    .arg(name)
                                    .arg(kLockoutSeconds / 60)
                              : refused);
    }

    if (failed > 0 || lockedUntil.isValid()) {
        QSqlQuery u(db);
        u.prepare(QStringLiteral("UPDATE users SET failed_attempts = 0, locked_until = NULL WHERE name = ?"));
        u.addBindValue(name);
        if (!u.exec())
            return sqlError(QStringLiteral("cannot reset the failed-login count"), u, db);
    }
    return Session::loggedIn(name, *level, t);
}

} // namespace sc::core::access
