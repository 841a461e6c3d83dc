#pragma once

#include "calibration/ElementSeries.h"

#include <QString>

#include <vector>

namespace sc::calibration {

/**
 * @brief The element series read from one (or several) calibration CSV files, with the load
 * unit the file declared. Loads inside are already converted to newtons.
 */
struct CalibrationSet
{
    QString sourceFile; ///< the file (or "a, b, c" for several)
    QString declaredLoadUnit; ///< unit the file declared: "kgf", "N" or "lbf"
    std::vector<ElementSeries> elements; ///< in ascending element order, one per element

    /// The series of element @p element (1..6), or nullptr.
    const ElementSeries *find(int element) const
    {
        for (const auto &s : elements)
            if (s.element == element)
                return &s;
        return nullptr;
    }
};

} // namespace sc::calibration
