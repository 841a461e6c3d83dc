#include "core/profiles/BatchLock.h"

#include <QSqlError>
#include <QSqlQuery>
#include <QSysInfo>
#include <QVariant>

#include <cerrno>
#include <csignal>
#include <sys/types.h>
#include <unistd.h>

namespace sc::core::profiles {

using calibration::Expected;
using calibration::makeError;

namespace {

QString thisHost()
{
    return QSysInfo::machineHostName();
}

Expected<std::vector<BatchLease>> readLeases(QSqlDatabase db, const QString &cell, const QString &path)
{
    QSqlQuery q(db);
    q.prepare(QStringLiteral(
        "SELECT id, cell, pid, host, what, started_at FROM batch_locks WHERE cell = ? ORDER BY id"));
    q.addBindValue(cell);
    if (!q.exec())
        return makeError(QStringLiteral("cannot read the batch locks: ") + q.lastError().text(), path);
    std::vector<BatchLease> out;
    while (q.next()) {
        BatchLease l;
        l.id = q.value(0).toLongLong();
        l.cell = q.value(1).toString();
        l.pid = q.value(2).toLongLong();
        l.host = q.value(3).toString();
        l.what = q.value(4).toString();
        l.startedAt = QDateTime::fromString(q.value(5).toString(), Qt::ISODateWithMs);
        out.push_back(l);
    }
    return out;
}

/// Deletes the stale leases of @p cell and returns the live ones (inside the caller's transaction).
Expected<std::vector<BatchLease>> pruneAndRead(QSqlDatabase db, const QString &cell, const QString &path)
{
    auto all = readLeases(db, cell, path);
    if (!all)
        return all;
    std::vector<BatchLease> live;
    QSqlQuery del(db);
    del.prepare(QStringLiteral("DELETE FROM batch_locks WHERE id = ?"));
    for (const BatchLease &l : *all) {
        if (!BatchLock::isStale(l)) {
            live.push_back(l);
            continue;
        }
        del.addBindValue(l.id);
        if (!del.exec())
            return makeError(QStringLiteral("cannot remove the stale batch lock %1: %2")
                                 .arg(l.id)
                                 .arg(del.lastError().text()),
                             path);
    }
    return live;
}

} // namespace

QString BatchLease::describe() const
{
    return QStringLiteral("%1 (pid %2 on host %3 since %4)")
        .arg(what)
        .arg(pid)
        .arg(host, startedAt.toString(Qt::ISODate));
}

bool BatchLock::isStale(const BatchLease &lease)
{
    if (lease.host != thisHost())
        return false; // another machine's process cannot be checked from here
    if (lease.pid <= 0)
        return true;
    // kill(pid, 0) checks existence without sending anything; EPERM means it exists (not ours).
    return ::kill(static_cast<pid_t>(lease.pid), 0) != 0 && errno == ESRCH;
}

Expected<std::vector<BatchLease>> BatchLock::liveLeases(storage::Database &database, const QString &cell)
{
    std::vector<BatchLease> live;
    auto ok = database.transaction([&](QSqlDatabase &db) -> Expected<void> {
        auto l = pruneAndRead(db, cell, database.path());
        if (!l)
            return l.error();
        live = std::move(l).value();
        return {};
    });
    if (!ok)
        return ok.error();
    return live;
}

Expected<BatchLock> BatchLock::acquire(storage::Database &database, const QString &what, const QString &cell)
{
    BatchLease lease;
    lease.cell = cell;
    lease.pid = static_cast<qint64>(::getpid());
    lease.host = thisHost();
    lease.what = what;
    lease.startedAt = QDateTime::currentDateTimeUtc();
    auto ok = database.transaction([&](QSqlDatabase &db) -> Expected<void> {
        auto live = pruneAndRead(db, cell, database.path());
        if (!live)
            return live.error();
        if (!live->empty())
            return makeError(
                QStringLiteral("cell '%1' is already held by %2").arg(cell, live->front().describe()),
                database.path());
        QSqlQuery q(db);
        if (!q.exec(QStringLiteral("SELECT COALESCE(MAX(id), 0) + 1 FROM batch_locks")) || !q.next())
            return makeError(QStringLiteral("cannot choose a batch lock id: ") + q.lastError().text(),
                             database.path());
        lease.id = q.value(0).toLongLong();
        q.finish();
        q.prepare(QStringLiteral(
            "INSERT INTO batch_locks (id, cell, pid, host, what, started_at) VALUES (?, ?, ?, ?, ?, ?)"));
        q.addBindValue(lease.id);
        q.addBindValue(lease.cell);
        q.addBindValue(lease.pid);
        q.addBindValue(lease.host);
        q.addBindValue(lease.what);
        q.addBindValue(lease.startedAt.toString(Qt::ISODateWithMs));
        // The unique index on cell refuses a second lease taken by a racing process.
        if (!q.exec())
            return makeError(QStringLiteral("cannot take the batch lock: ") + q.lastError().text(),
                             database.path());
        return {};
    });
    if (!ok)
        return ok.error();
    return BatchLock(database, lease);
}

BatchLock::BatchLock(BatchLock &&other) noexcept
    : m_db(other.m_db)
    , m_lease(std::move(other.m_lease))
{
    other.m_db = nullptr;
}

BatchLock &BatchLock::operator=(BatchLock &&other) noexcept
{
    if (this != &other) {
        release();
        m_db = other.m_db;
        m_lease = std::move(other.m_lease);
        other.m_db = nullptr;
    }
    return *this;
}

BatchLock::~BatchLock()
{
    release();
}

Expected<void> BatchLock::release()
{
    if (!m_db)
        return {};
    storage::Database *db = m_db;
    m_db = nullptr;
    QSqlQuery q(db->connection());
    q.prepare(QStringLiteral("DELETE FROM batch_locks WHERE id = ? AND pid = ?"));
    q.addBindValue(m_lease.id);
    q.addBindValue(m_lease.pid);
    if (!q.exec())
        return makeError(QStringLiteral("cannot release the batch lock: ") + q.lastError().text(),
                         db->path());
    return {};
}

} // namespace sc::core::profiles
