#pragma once

#include "core/live/TareStore.h"

#include <QJsonObject>

namespace sc::core::cli {

/**
 * @brief The JSON of a stored payload for `payload show` and `payload set`: mass in kg, centre
 * of mass in mm (the units the engineer typed), when and by whom.
 */
class PayloadJson
{
public:
    /// @brief {"id", "mass_kg", "com_mm": [x, y, z], "saved_at", "saved_by"}.
    static QJsonObject toJson(const live::PayloadRecord &record);
};

} // namespace sc::core::cli
