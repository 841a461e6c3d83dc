#pragma once

#include "calibration/Error.h"
#include "calibration/Wrench.h"
#include "core/learning/TuningProfile.h"

#include <optional>
#include <vector>

namespace sc::core::learning {

/**
 * @brief Checks a TuningProfile field by field (issue 7). Every problem is one Error whose
 * `field` is the JSON path of the value ("edges.Fz.negative[2]", "increments.z_mm", …) and
 * whose message says what is wrong in the units of the file (mm, deg, N, N·m).
 */
class TuningProfileValidator
{
public:
    /// All problems of @p profile; empty when it is usable. With @p sensorRange (full scale per
    /// axis, N and N·m), the last edge of each axis must lie inside it.
    static std::vector<calibration::Error>
    validate(const TuningProfile &profile, const std::optional<calibration::Wrench> &sensorRange = {});
};

} // namespace sc::core::learning
