#pragma once

#include "core/access/AuditLog.h"

#include <QList>
#include <QObject>

namespace sc::core::access {

/**
 * @brief Reads and verifies the audit log off the GUI thread (its own connection, opened on the
 * thread it was moved to).
 */
class AuditReader : public QObject
{
    Q_OBJECT
public:
    using QObject::QObject;

public Q_SLOTS:
    /// Opens its own read-only connection (never creates, migrates or writes the file; an older
    /// file without the log's head fails naming its version), then answers loaded() or failed().
    /// @p limit as in AuditLog::list(); the verification covers the whole log.
    void load(const QString &databasePath, int limit);

Q_SIGNALS:
    void loaded(const QList<sc::core::access::AuditRecord> &records,
                const sc::core::access::AuditVerification &verification);
    void failed(const QString &message);
};

} // namespace sc::core::access

Q_DECLARE_METATYPE(sc::core::access::AuditVerification)
