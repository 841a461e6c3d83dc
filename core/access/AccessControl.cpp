#include "core/access/AccessControl.h"

#include "core/access/AccountWorker.h"

namespace sc::core::access {

namespace {
constexpr int kThreadWaitMs = 5000;
constexpr int kIdleCheckMs = 5000;
} // namespace

AccessControl::AccessControl(const QString &databasePath, int iterations, QObject *parent)
    : QObject(parent)
{
    qRegisterMetaType<Session>();
    qRegisterMetaType<Account>();
    qRegisterMetaType<QList<Account>>();

    m_worker = new AccountWorker(databasePath, iterations);
    m_worker->moveToThread(&m_thread);
    connect(&m_thread, &QThread::finished, m_worker, &QObject::deleteLater);
    connect(this, &AccessControl::loginRequested, m_worker, &AccountWorker::login);
    connect(this, &AccessControl::listRequested, m_worker, &AccountWorker::list);
    connect(this, &AccessControl::startupRequested, m_worker, &AccountWorker::startup);
    connect(this, &AccessControl::addRequested, m_worker, &AccountWorker::add);
    connect(this, &AccessControl::removeRequested, m_worker, &AccountWorker::remove);
    connect(this, &AccessControl::setLevelRequested, m_worker, &AccountWorker::setLevel);
    connect(this, &AccessControl::setPasswordRequested, m_worker, &AccountWorker::setPassword);
    connect(m_worker, &AccountWorker::loggedIn, this, [this](const Session &s) {
        noteActivity();
        setSession(s);
    });
    connect(m_worker, &AccountWorker::loginFailed, this, &AccessControl::loginFailed);
    connect(m_worker, &AccountWorker::startupSessionReady, this, &AccessControl::setSession);
    connect(m_worker, &AccountWorker::listed, this, [this](const QList<Account> &accounts, bool off) {
        // The first account switches access control on; the last one removed switches it off.
        if (off != m_session.accessControlOff)
            setSession(off ? Session::accessControlDisabled() : Session::anonymousOperator());
        Q_EMIT accountsListed(accounts, off);
    });
    connect(m_worker, &AccountWorker::operationFinished, this, &AccessControl::operationFinished);
    m_thread.setObjectName(QStringLiteral("accounts"));
    m_thread.start();

    connect(&m_idleTimer, &QTimer::timeout, this, [this] { checkIdle(); });
    m_idleTimer.start(kIdleCheckMs);
    Q_EMIT startupRequested();
}

AccessControl::~AccessControl()
{
    m_thread.quit();
    m_thread.wait(kThreadWaitMs);
}

void AccessControl::setIdleLogoutSeconds(int seconds)
{
    m_idleSeconds = seconds;
}

void AccessControl::noteActivity(const QDateTime &now)
{
    m_lastActivity = now;
}

void AccessControl::checkIdle(const QDateTime &now)
{
    if (m_session.accessControlOff || m_session.user.isEmpty() || !m_lastActivity.isValid())
        return;
    if (m_lastActivity.secsTo(now) >= m_idleSeconds)
        logout();
}

void AccessControl::login(const QString &name, const QString &password)
{
    Q_EMIT loginRequested(name, password);
}

void AccessControl::logout()
{
    if (m_session.accessControlOff)
        return;
    setSession(Session::anonymousOperator());
}

void AccessControl::refreshAccounts()
{
    Q_EMIT listRequested();
}

void AccessControl::addAccount(const QString &name, AccessLevel level, const QString &password)
{
    Q_EMIT addRequested(m_session, name, int(level), password);
}

void AccessControl::removeAccount(const QString &name)
{
    Q_EMIT removeRequested(m_session, name);
}

void AccessControl::setAccountLevel(const QString &name, AccessLevel level)
{
    Q_EMIT setLevelRequested(m_session, name, int(level));
}

void AccessControl::setAccountPassword(const QString &name, const QString &password)
{
    Q_EMIT setPasswordRequested(m_session, name, password);
}

void AccessControl::setSession(const Session &session)
{
    m_session = session;
    Q_EMIT sessionChanged(m_session);
}

} // namespace sc::core::access
