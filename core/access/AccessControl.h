#pragma once

#include "core/access/Account.h"
#include "core/access/PasswordHash.h"
#include "core/access/Session.h"

#include <QDateTime>
#include <QObject>
#include <QThread>
#include <QTimer>

namespace sc::core::access {

class AccountWorker;

/**
 * @brief The GUI's current session: who is logged in, at which level; logs out after an idle
 * time. Logins and account changes run on a thread of their own (AccountWorker); results come
 * back as signals. Everything that changes something takes session() and core checks it.
 */
class AccessControl : public QObject
{
    Q_OBJECT
public:
    static constexpr int kDefaultIdleLogoutSeconds = 10 * 60;

    explicit AccessControl(const QString &databasePath, int iterations = PasswordHash::kDefaultIterations,
                           QObject *parent = nullptr);
    ~AccessControl() override;

    /// Who is acting now: pass it with every change into core. GUI thread, like the whole class.
    const Session &session() const { return m_session; }
    /// Idle time after which checkIdle() logs out, in s (default kDefaultIdleLogoutSeconds).
    void setIdleLogoutSeconds(int seconds);
    /// The idle time after which checkIdle() logs out, in s.
    int idleLogoutSeconds() const { return m_idleSeconds; }

    /// Something the user did: restarts the idle clock.
    void noteActivity(const QDateTime &now = QDateTime::currentDateTimeUtc());
    /// Logs out when idle longer than the idle time (called by a timer; public for tests).
    void checkIdle(const QDateTime &now = QDateTime::currentDateTimeUtc());

public Q_SLOTS:
    /// Checks the password on the account thread; the answer is sessionChanged() or loginFailed().
    void login(const QString &name, const QString &password);
    /// Back to the anonymous operator (emits sessionChanged()); does nothing while access control is off.
    void logout();
    /// Asks the account thread for the list; it comes back as accountsListed(), and switches access
    /// control on or off when the first account was added or the last one removed.
    void refreshAccounts();
    /// Queued to the account thread as the current session (which needs the admin level); the result
    /// comes as operationFinished(), then accountsListed().
    void addAccount(const QString &name, sc::core::access::AccessLevel level, const QString &password);
    /// Queued like addAccount(); the last admin cannot be removed unless it is the last account.
    void removeAccount(const QString &name);
    /// Queued like addAccount(); the last admin cannot be demoted.
    void setAccountLevel(const QString &name, sc::core::access::AccessLevel level);
    /// Queued to the account thread: an admin may set anyone's, a logged-in user their own; the result
    /// comes as operationFinished() only (the list does not change).
    void setAccountPassword(const QString &name, const QString &password);

Q_SIGNALS:
    /// After a login, logout, idle logout, startup, or access control switching on or off.
    void sessionChanged(const sc::core::access::Session &session);
    /// The same message for an unknown name and a wrong password; a locked account says until when.
    void loginFailed(const QString &message);
    /// The answer to refreshAccounts() and to every account change but a password change.
    void accountsListed(const QList<sc::core::access::Account> &accounts, bool accessControlOff);
    /// The result of an account change, or why the accounts could not be read.
    void operationFinished(bool ok, const QString &message);

    // To the worker (queued).
    void loginRequested(const QString &name, const QString &password);
    void listRequested();
    void startupRequested();
    void addRequested(const sc::core::access::Session &by, const QString &name, int level,
                      const QString &password);
    void removeRequested(const sc::core::access::Session &by, const QString &name);
    void setLevelRequested(const sc::core::access::Session &by, const QString &name, int level);
    void setPasswordRequested(const sc::core::access::Session &by, const QString &name,
                              const QString &password);

private:
    void setSession(const Session &session);

    QThread m_thread;
    AccountWorker *m_worker = nullptr;
    Session m_session = Session::anonymousOperator();
    int m_idleSeconds = kDefaultIdleLogoutSeconds;
    QDateTime m_lastActivity;
    QTimer m_idleTimer;
};

} // namespace sc::core::access
