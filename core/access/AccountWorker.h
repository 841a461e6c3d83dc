#pragma once

#include "core/access/Account.h"
#include "core/access/Session.h"

#include <QList>
#include <QObject>
#include <QString>

#include <memory>

namespace sc::core::storage {
class Database;
}

namespace sc::core::access {

class AccountStore;

/**
 * @brief Account operations off the GUI thread: PBKDF2 at 600,000 iterations takes a visible
 * fraction of a second, so logins and password changes run here. Move it to a QThread; its
 * database connection is opened there, on first use.
 */
class AccountWorker : public QObject
{
    Q_OBJECT
public:
    explicit AccountWorker(QString databasePath, int iterations, QObject *parent = nullptr);
    ~AccountWorker() override;

public Q_SLOTS:
    /// Answers loggedIn() or loginFailed() (also when the database cannot be opened).
    void login(const QString &name, const QString &password);
    /// Answers listed(); accessControlOff is true when there are no accounts.
    void list();
    /// @p level is an AccessLevel as int. Answers operationFinished(), then listed().
    void add(const sc::core::access::Session &by, const QString &name, int level, const QString &password);
    /// Answers operationFinished(), then listed().
    void remove(const sc::core::access::Session &by, const QString &name);
    /// @p level is an AccessLevel as int. Answers operationFinished(), then listed().
    void setLevel(const sc::core::access::Session &by, const QString &name, int level);
    /// Answers operationFinished() only.
    void setPassword(const sc::core::access::Session &by, const QString &name, const QString &password);
    /// Works out the startup session (access control off, or operator).
    void startup();

Q_SIGNALS:
    void loggedIn(const sc::core::access::Session &session);
    void loginFailed(const QString &message);
    void listed(const QList<sc::core::access::Account> &accounts, bool accessControlOff);
    void operationFinished(bool ok, const QString &message);
    void startupSessionReady(const sc::core::access::Session &session);

private:
    AccountStore *store(QString &error);

    QString m_path;
    int m_iterations;
    std::unique_ptr<storage::Database> m_db;
    std::unique_ptr<AccountStore> m_store;
};

} // namespace sc::core::access
