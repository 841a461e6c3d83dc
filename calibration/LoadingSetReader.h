#pragma once

#include "calibration/ElementCsvReader.h"
#include "calibration/Expected.h"
#include "calibration/LoadingSet.h"

#include <QString>

namespace sc::calibration {

/**
 * @brief Reads an assembled-sensor loading set from CSV (format in calibration/data/README.md).
 *
 * Header (any order): `load_<unit>` (kgf, N, lbf), `dir_x`, `dir_y`, `dir_z` (any non-zero
 * vector, normalised on reading), `point_x_<len>`, `point_y_<len>`, `point_z_<len>` (len m, mm
 * or in; the same unit for the three), `element_1_V` … `element_6_V`. `#` comments, blank lines
 * ignored. Errors name file, line and field, with the same rules as ElementCsvReader.
 *
 * Values beyond the k… bounds below (after conversion to SI) are refused: they are typing
 * errors, and the check's least-squares fit squares products of loads, lever arms and voltages,
 * which must stay finite. Any finite non-zero direction is accepted (it is scaled before it is
 * normalised, so 1e200 does not overflow).
 */
class LoadingSetReader
{
public:
    /// Largest |load| a case may state, N (the element CSV's bound).
    static constexpr double kMaxLoadN = ElementCsvReader::kMaxLoadN;
    /// Largest |coordinate| of a load point, m.
    static constexpr double kMaxPointM = 1e3;
    /// Largest |element voltage|, V (the element CSV's bound).
    static constexpr double kMaxVolts = ElementCsvReader::kMaxVolts;

    static Expected<LoadingSet> readFile(const QString &path);
    static Expected<LoadingSet> parse(const QString &text, const QString &sourceName);
    /// Writes @p set as CSV (loads in N, points in mm), the format readFile reads.
    static QString toCsv(const LoadingSet &set, const QString &headerComment = {});
};

} // namespace sc::calibration
