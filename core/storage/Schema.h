#pragma once

#include "core/storage/Migration.h"

#include <vector>

namespace sc::core::storage {

/**
 * @brief SplineCell's ordered list of migrations. Each capability appends its own; a shipped
 * migration is never edited, only followed by a new one.
 */
class Schema
{
public:
    /// Every migration, in version order; built once, lives for the program.
    static const std::vector<Migration> &migrations();
    /// The version of the last migration: what Database::open() migrates to by default.
    static int latestVersion();
};

} // namespace sc::core::storage
