#pragma once

#include "calibration/LoadCase.h"

#include <QString>

#include <vector>

namespace sc::calibration {

/// @brief The load cases of one assembled-sensor check (read from CSV or built in code).
struct LoadingSet
{
    QString sourceFile;
    std::vector<LoadCase> cases;
};

} // namespace sc::calibration
