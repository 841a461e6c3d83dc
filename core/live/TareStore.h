#pragma once

#include "calibration/Expected.h"
#include "calibration/Wrench.h"
#include "core/access/Session.h"
#include "core/live/PayloadCompensation.h"
#include "core/storage/Migration.h"

#include <QDateTime>
#include <QMetaType>
#include <QString>

#include <optional>

namespace sc::core::storage {
class Database;
}

namespace sc::core::live {

/// @brief One stored tare: the bias wrench (sensor frame, N and N·m), when and by whom.
struct TareRecord
{
    qint64 id = 0;
    calibration::Wrench bias;
    QDateTime takenAt; ///< UTC, millisecond resolution
    QString takenBy; ///< Session::actor() of who took it
};

/// @brief One stored payload (gripper, shaft) for PayloadCompensation.
struct PayloadRecord
{
    qint64 id = 0;
    Payload payload;
    QDateTime savedAt; ///< UTC
    QString savedBy;
};

/**
 * @brief The sensor's bias (tare) and payload, kept in the database (schema migration 6,
 * "live") so that they survive a restart — the complaint users of comparable tools make most.
 *
 * Every save is a new row (the history stays, for the audit of a drifting sensor); latest() is
 * the row saved last. Plain reads and writes: the caller (the worker at a tare, the panel at
 * start-up) decides when.
 */
class TareStore
{
public:
    explicit TareStore(storage::Database &database)
        : m_db(database)
    { }

    /// @brief Stores @p bias taken at @p when by @p actor; refuses a non-finite component
    /// (field "Fx".."Mz"), an invalid date (field "when") and an empty actor (field "actor").
    calibration::Expected<TareRecord> save(const calibration::Wrench &bias, const QDateTime &when,
                                           const QString &actor);
    /// @brief The tare saved last, or nullopt when none was ever taken.
    calibration::Expected<std::optional<TareRecord>> latest() const;

    /// @brief Stores @p payload (validated as PayloadCompensation::create does) saved at
    /// @p when by @p by: needs the engineer level (Permission::EditPayload), and is written to
    /// the audit log in the same transaction.
    calibration::Expected<PayloadRecord> savePayload(const Payload &payload, const access::Session &by,
                                                     const QDateTime &when = QDateTime::currentDateTimeUtc());
    /// @brief The payload saved last, or nullopt.
    calibration::Expected<std::optional<PayloadRecord>> latestPayload() const;

    /// @brief A one-line human summary of @p payload for the UI, the CLI and the audit log (kg, mm).
    static QString describePayload(const Payload &payload);

    /// @brief Schema migration 6, "live" (registered in Schema.cpp).
    static storage::Migration migration();

private:
    storage::Database &m_db;
};

} // namespace sc::core::live

Q_DECLARE_METATYPE(sc::core::live::PayloadRecord)
