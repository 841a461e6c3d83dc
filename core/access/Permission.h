#pragma once

#include "core/access/AccessLevel.h"

#include <QString>

namespace sc::core::access {

/**
 * @brief The changes that need a level (DESIGN.md "Access"; issue 8). Enforced in core by
 * AccessControl::require(), so the GUI, the CLI and the core API all refuse alike.
 */
enum class Permission {
    RunProduction, ///< start/stop batches, tare, jog: operator
    AcceptCalibration, ///< store or activate a sensor calibration: technician
    EditProfile, ///< save a tuning profile version: engineer
    ActivateProfile, ///< make a profile the active one: engineer
    ManageExperience, ///< import, export, reset the experience database: engineer
    EditPayload, ///< change the modelled payload (gripper, shaft mass and centre of mass): engineer
    ManageAccounts, ///< add, remove, change accounts: admin
};

/// The lowest level that holds @p permission.
AccessLevel requiredLevel(Permission permission);
/// A short human name, e.g. "accept a calibration".
QString describe(Permission permission);

} // namespace sc::core::access
