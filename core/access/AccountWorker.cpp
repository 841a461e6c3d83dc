#include "core/access/AccountWorker.h"

#include "core/access/AccountStore.h"
#include "core/storage/Database.h"

namespace sc::core::access {

AccountWorker::AccountWorker(QString databasePath, int iterations, QObject *parent)
    : QObject(parent)
    , m_path(std::move(databasePath))
    , m_iterations(iterations)
{ }

AccountWorker::~AccountWorker() = default;

AccountStore *AccountWorker::store(QString &error)
{
    if (!m_store) {
        auto db = storage::Database::open(m_path);
        if (!db) {
            error = db.error().toString();
            return nullptr;
        }
        m_db = std::move(db).value();
        m_store = std::make_unique<AccountStore>(*m_db, AccountStore::Clock {}, m_iterations);
    }
    return m_store.get();
}

void AccountWorker::startup()
{
    QString error;
    AccountStore *s = store(error);
    if (!s) {
        // Without a readable account table nothing may be unlocked: stay at operator level.
        Q_EMIT startupSessionReady(Session::anonymousOperator());
        Q_EMIT operationFinished(false, error);
        return;
    }
    auto session = s->startupSession();
    Q_EMIT startupSessionReady(session ? *session : Session::anonymousOperator());
}

void AccountWorker::login(const QString &name, const QString &password)
{
    QString error;
    AccountStore *s = store(error);
    if (!s) {
        Q_EMIT loginFailed(error);
        return;
    }
    auto session = s->login(name, password);
    if (!session) {
        Q_EMIT loginFailed(session.error().toString());
        return;
    }
    Q_EMIT loggedIn(*session);
}

void AccountWorker::list()
{
    QString error;
    AccountStore *s = store(error);
    if (!s) {
        Q_EMIT operationFinished(false, error);
        return;
    }
    auto accounts = s->list();
    if (!accounts) {
        Q_EMIT operationFinished(false, accounts.error().toString());
        return;
    }
    Q_EMIT listed(*accounts, accounts->isEmpty());
}

void AccountWorker::add(const Session &by, const QString &name, int level, const QString &password)
{
    QString error;
    AccountStore *s = store(error);
    auto r = s ? s->add(by, name, AccessLevel(level), password)
               : calibration::Expected<void>(calibration::makeError(error));
    Q_EMIT operationFinished(bool(r), r ? QStringLiteral("added %1").arg(name) : r.error().toString());
    list();
}

void AccountWorker::remove(const Session &by, const QString &name)
{
    QString error;
    AccountStore *s = store(error);
    auto r = s ? s->remove(by, name) : calibration::Expected<void>(calibration::makeError(error));
    Q_EMIT operationFinished(bool(r), r ? QStringLiteral("removed %1").arg(name) : r.error().toString());
    list();
}

void AccountWorker::setLevel(const Session &by, const QString &name, int level)
{
    QString error;
    AccountStore *s = store(error);
    auto r = s ? s->setLevel(by, name, AccessLevel(level))
               : calibration::Expected<void>(calibration::makeError(error));
    Q_EMIT operationFinished(bool(r),
                             r ? QStringLiteral("%1 is now %2").arg(name, toString(AccessLevel(level)))
                               : r.error().toString());
    list();
}

void AccountWorker::setPassword(const Session &by, const QString &name, const QString &password)
{
    QString error;
    AccountStore *s = store(error);
    auto r
        = s ? s->setPassword(by, name, password) : calibration::Expected<void>(calibration::makeError(error));
    Q_EMIT operationFinished(bool(r),
                             r ? QStringLiteral("password of %1 changed").arg(name) : r.error().toString());
}

} // namespace sc::core::access
