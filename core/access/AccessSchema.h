#pragma once

#include "core/storage/Migration.h"

namespace sc::core::access {

/**
 * @brief The schema step for accounts and the audit log (migration 4).
 */
class AccessSchema
{
public:
    /// Migration 4: tables `users` and `audit_log`, and the triggers that refuse UPDATE and DELETE
    /// on the log.
    static storage::Migration migration();
    /// @brief Migration 7: the audit log's head (its newest row's id and hash), so that rows cut
    /// off the end are found as well; seeded from the log as it stands.
    static storage::Migration headMigration();
};

} // namespace sc::core::access
