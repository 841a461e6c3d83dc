#include "core/storage/DatabaseInspector.h"

namespace sc::core::storage {

void DatabaseInspector::inspect(const QString &path, bool fullIntegrityCheck)
{
    const auto integrity = fullIntegrityCheck ? Database::Integrity::Full : Database::Integrity::Quick;
    // Only looks: read-only, so that an inspection neither migrates an older file nor changes
    // its journal mode (and any schema version can be shown as it is).
    Database::Options options;
    options.readOnly = true;
    options.integrity = integrity;
    auto db = Database::open(path, options);
    if (!db) {
        Q_EMIT failed(db.error().toString());
        return;
    }
    auto info = (*db)->info(integrity);
    if (!info) {
        Q_EMIT failed(info.error().toString());
        return;
    }
    Q_EMIT inspected(*info);
}

} // namespace sc::core::storage
