#pragma once

#include <QString>

#include <optional>

namespace sc::core::access {

/**
 * @brief Who may do what in the cell, lowest first: operators run production, technicians also
 * accept calibrations, engineers also change profiles and the experience database, admins also
 * manage accounts (DESIGN.md "Access").
 */
enum class AccessLevel : int {
    Operator = 0,
    Technician = 1,
    Engineer = 2,
    Admin = 3,
};

/// "operator", "technician", "engineer", "admin".
QString toString(AccessLevel level);
/// Parses the names above (case-insensitive); nullopt for anything else.
std::optional<AccessLevel> accessLevelFromString(const QString &name);

} // namespace sc::core::access
