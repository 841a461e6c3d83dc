#pragma once

#include "core/storage/Migration.h"

namespace sc::core::access {

/**
 * @brief The schema step for accounts and the audit log (migration 4).
 */
class AccessSchema
{
public:
    static storage::Migration migration();
};

} // namespace sc::core::access
