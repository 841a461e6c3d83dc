#include "core/access/AuditReader.h"

#include "core/access/AccessSchema.h"
#include "core/storage/Database.h"

namespace sc::core::access {

void AuditReader::load(const QString &databasePath, int limit)
{
    // Verifying must not change what it verifies: read-only, no migration. A file older than the
    // log's head cannot be verified completely, and says so.
    storage::Database::Options options;
    options.readOnly = true;
    options.requiredSchemaVersion = AccessSchema::headMigration().version;
    options.requiredFor = QStringLiteral("audit log head");
    auto db = storage::Database::open(databasePath, options);
    if (!db) {
        Q_EMIT failed(db.error().toString());
        return;
    }
    QSqlDatabase c = (*db)->connection();
    auto records = AuditLog::list(c, limit);
    if (!records) {
        Q_EMIT failed(records.error().toString());
        return;
    }
    auto verification = AuditLog::verify(c);
    if (!verification) {
        Q_EMIT failed(verification.error().toString());
        return;
    }
    Q_EMIT loaded(*records, *verification);
}

} // namespace sc::core::access
