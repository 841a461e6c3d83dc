#pragma once

#include "calibration/Expected.h"
#include "core/access/AuditRecord.h"
#include "core/access/Session.h"

#include <QList>
#include <QSqlDatabase>

namespace sc::core::access {

/**
 * @brief Result of walking the audit chain.
 */
struct AuditVerification
{
    bool ok = true;
    qint64 records = 0;
    qint64 firstBadId = 0; ///< 0 when ok
    QString problem; ///< what is wrong with that row
    QString headHash; ///< the newest row's hash (all zeros for an empty log): note it to compare later
};

/**
 * @brief The append-only audit log (table `audit_log`).
 *
 * Each row's hash covers its fields and the previous row's hash, so editing, inserting or
 * deleting a row breaks the chain and verify() names the row; the head (table `audit_head`,
 * the newest row's id and hash, written with every row) finds rows cut off the end. The SQLite
 * triggers of the schema refuse UPDATE and DELETE as a second line. append() is meant to run
 * inside the same transaction as the change it records.
 *
 * The chain has no key: it finds changes made by anyone who does not also recompute the hashes
 * and the head. Against someone who can write the file and does, compare the head hash that
 * verify() reports with one noted earlier (`audit verify` prints it).
 */
class AuditLog
{
public:
    /// Appends a row chained to the newest one and moves the head; stamps the time (UTC) and the
    /// session's actor. Opens no transaction: call it inside the change's own.
    static calibration::Expected<AuditRecord> append(QSqlDatabase &db, const Session &session,
                                                     const QString &action, const QString &target,
                                                     const QString &before, const QString &after);
    /// Newest first; @p limit ≤ 0 for all rows.
    static calibration::Expected<QList<AuditRecord>> list(QSqlDatabase &db, int limit = -1);
    /// Walks the chain from the first row and checks the head; an error only when the log cannot be
    /// read (a broken chain is a result with ok = false).
    static calibration::Expected<AuditVerification> verify(QSqlDatabase &db);

    /// SHA-256 (hex) over the record's fields and the previous hash, length-prefixed.
    static QString computeHash(const AuditRecord &record);
};

} // namespace sc::core::access
