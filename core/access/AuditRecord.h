#pragma once

#include <QMetaType>
#include <QString>

namespace sc::core::access {

/**
 * @brief One row of the append-only audit log: who did what, when, with before/after summaries,
 * chained to the previous row by a SHA-256 hash.
 */
struct AuditRecord
{
    qint64 id = 0;
    QString at; ///< ISO 8601 UTC
    QString actor;
    QString actorLevel;
    QString action; ///< e.g. "calibration.accept", "profile.activate", "user.add"
    QString target; ///< what was changed, e.g. "calibration 3" or "user alice"
    QString before; ///< short summary of the state before
    QString after; ///< short summary of the state after
    QString previousHash;
    QString hash;
};

} // namespace sc::core::access

Q_DECLARE_METATYPE(sc::core::access::AuditRecord)
