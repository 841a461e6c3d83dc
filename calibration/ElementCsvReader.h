#pragma once

#include "calibration/CalibrationSet.h"
#include "calibration/Expected.h"

#include <QString>
#include <QStringList>

namespace sc::calibration {

/**
 * @brief Reads element calibration points from CSV (format in calibration/data/README.md).
 *
 * The first non-comment line is the header: one load column `load_<unit>` (unit kgf, N or
 * lbf), one or more voltage columns `element_<n>_V` (n = 1..6), and optionally a `series`
 * column whose cells are `loading` or `unloading` (absent: every row is loading). Lines starting
 * with `#` and blank lines are ignored. Every refusal names the file, the line and the field:
 * non-numbers, NaN/inf, missing columns or cells, fewer than 3 points, all loads equal,
 * duplicate rows, unknown units, unknown columns, and a load or voltage beyond the bounds below
 * (in N after the unit conversion): the fit squares the loads, and 1e300 kgf made it NaN.
 */
class ElementCsvReader
{
public:
    /// Largest |load| a calibration point may state, N (10⁹ N: beyond any test rig).
    static constexpr double kMaxLoadN = 1e9;
    /// Largest |element voltage|, V.
    static constexpr double kMaxVolts = 1e3;

    /// Reads @p path.
    static Expected<CalibrationSet> readFile(const QString &path);
    /// Reads several files (e.g. Tables VII, IX, XI) into one set; an element may appear once.
    static Expected<CalibrationSet> readFiles(const QStringList &paths);
    /// Parses @p text; @p sourceName is used in error messages (a file name or "pasted data").
    static Expected<CalibrationSet> parse(const QString &text, const QString &sourceName);
    /// Checks one series typed in or edited in the GUI (same rules as for a file).
    static Expected<void> validate(const ElementSeries &series);
};

} // namespace sc::calibration
