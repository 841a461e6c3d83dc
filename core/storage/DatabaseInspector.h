#pragma once

#include "core/storage/Database.h"
#include "core/storage/DatabaseInfo.h"

#include <QObject>
#include <QString>

namespace sc::core::storage {

/**
 * @brief Reads DatabaseInfo off the caller's thread: move it to a QThread, call inspect() by a
 * queued call; it opens its own connection on that thread and answers with a queued signal.
 */
class DatabaseInspector : public QObject
{
    Q_OBJECT
public:
    using QObject::QObject;

public Q_SLOTS:
    /// Opens @p path read-only (Database::Options::readOnly: nothing is created, migrated or
    /// written), then answers inspected() or failed(). A full integrity check reads the whole file.
    void inspect(const QString &path, bool fullIntegrityCheck);

Q_SIGNALS:
    void inspected(const sc::core::storage::DatabaseInfo &info);
    void failed(const QString &message);
};

} // namespace sc::core::storage
