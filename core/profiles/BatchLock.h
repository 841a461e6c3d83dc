#pragma once

#include "calibration/Expected.h"
#include "core/storage/Database.h"

#include <QDateTime>
#include <QString>

#include <optional>
#include <vector>

namespace sc::core::profiles {

/// @brief One row of `batch_locks`: a batch that says it is running.
struct BatchLease
{
    qint64 id = 0;
    QString cell;
    qint64 pid = 0;
    QString host;
    QString what; ///< e.g. "batch of 200 learned assemblies"
    QDateTime startedAt; ///< UTC

    /// "batch of 200 … (pid 1234 on host cell-pc since 2026-12-12T08:00:00Z)".
    QString describe() const;
};

/**
 * @brief An RAII lease that a running batch holds on its cell (table `batch_locks`, migration
 * 5): while it lives, ProfileStore::activate() is refused, so the profile in use cannot change
 * under the batch. The row is removed by the destructor.
 *
 * A process that dies without releasing leaves its row behind; such a lease is stale when its
 * host is this host and its pid no longer exists (kill(pid, 0) fails with ESRCH). Stale leases
 * are ignored and deleted by liveLeases() and acquire(). A lease from another host cannot be
 * checked and counts as live (its message names the host).
 *
 * Use, move and destroy it on the thread that owns the Database, and destroy it before the
 * Database.
 */
class BatchLock
{
public:
    /// @brief Takes the lease of @p cell for @p what; refused while another live lease holds it.
    static calibration::Expected<BatchLock> acquire(storage::Database &database, const QString &what,
                                                    const QString &cell = QStringLiteral("default"));
    /// @brief Live leases of @p cell (stale ones are deleted on the way).
    static calibration::Expected<std::vector<BatchLease>>
    liveLeases(storage::Database &database, const QString &cell = QStringLiteral("default"));
    /// @brief True when @p lease's process is known to be gone (this host, pid does not exist).
    static bool isStale(const BatchLease &lease);

    BatchLock(BatchLock &&other) noexcept;
    BatchLock &operator=(BatchLock &&other) noexcept;
    BatchLock(const BatchLock &) = delete;
    BatchLock &operator=(const BatchLock &) = delete;
    ~BatchLock();

    /// @brief The row this lock holds (its id, pid, host and start time).
    const BatchLease &lease() const { return m_lease; }
    /// @brief Releases the lease now (the destructor then does nothing).
    calibration::Expected<void> release();

private:
    BatchLock(storage::Database &database, BatchLease lease)
        : m_db(&database)
        , m_lease(std::move(lease))
    { }

    storage::Database *m_db = nullptr; ///< null once released or moved from
    BatchLease m_lease;
};

} // namespace sc::core::profiles
