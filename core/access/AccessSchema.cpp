#include "core/access/AccessSchema.h"

namespace sc::core::access {

storage::Migration AccessSchema::migration()
{
    return {4,
            QStringLiteral("access"),
            {
                QStringLiteral("CREATE TABLE users ("
                               " id INTEGER PRIMARY KEY,"
                               " name VARCHAR(64) NOT NULL UNIQUE,"
                               " level VARCHAR(16) NOT NULL,"
                               " password_hash TEXT NOT NULL,"
                               " failed_attempts INTEGER NOT NULL DEFAULT 0,"
                               " locked_until VARCHAR(32),"
                               " created_at VARCHAR(32) NOT NULL)"),
                QStringLiteral("CREATE TABLE audit_log ("
                               " id INTEGER PRIMARY KEY,"
                               " at VARCHAR(32) NOT NULL,"
                               " actor VARCHAR(64) NOT NULL,"
                               " actor_level VARCHAR(16) NOT NULL,"
                               " action VARCHAR(64) NOT NULL,"
                               " target TEXT NOT NULL,"
                               " before_summary TEXT NOT NULL,"
                               " after_summary TEXT NOT NULL,"
                               " prev_hash VARCHAR(64) NOT NULL,"
                               " hash VARCHAR(64) NOT NULL)"),
                // SQLite's way of making the table append-only; the hash chain detects edits made
                // around it (and is what a PostgreSQL deployment relies on, with a REVOKE).
                QStringLiteral("CREATE TRIGGER audit_log_no_update BEFORE UPDATE ON audit_log "
                               "BEGIN SELECT RAISE(ABORT, 'the audit log is append-only'); END"),
                QStringLiteral("CREATE TRIGGER audit_log_no_delete BEFORE DELETE ON audit_log "
                               "BEGIN SELECT RAISE(ABORT, 'the audit log is append-only'); END"),
            }};
}

storage::Migration AccessSchema::headMigration()
{
    return {7,
            QStringLiteral("audit head"),
            {
                QStringLiteral("CREATE TABLE audit_head ("
                               " id INTEGER PRIMARY KEY CHECK (id = 1),"
                               " last_id INTEGER NOT NULL,"
                               " last_hash VARCHAR(64) NOT NULL)"),
                QStringLiteral("INSERT INTO audit_head (id, last_id, last_hash) "
                               "SELECT 1, id, hash FROM audit_log ORDER BY id DESC LIMIT 1"),
                QStringLiteral("CREATE TRIGGER audit_head_no_delete BEFORE DELETE ON audit_head "
                               "BEGIN SELECT RAISE(ABORT, 'the audit log is append-only'); END"),
            }};
}

} // namespace sc::core::access
