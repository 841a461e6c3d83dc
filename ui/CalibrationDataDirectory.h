#pragma once

#include <QString>

namespace sc::ui {

/**
 * @brief Where the shipped reference data (thesis tables, geometries, loading set;
 * calibration/data/ in the source tree) is found at run time.
 */
class CalibrationDataDirectory
{
public:
    /**
     * @brief The first folder that exists of: $SPLINECELL_CALIBRATION_DATA; the installed
     * `<prefix>/share/splinecell/calibration` next to the executable; the generic data
     * locations' `splinecell/calibration`; `$SPLINECELL_SOURCE_DIR/calibration/data`; and the
     * source tree this library was built from (running from a build folder). Empty if none.
     */
    static QString path();
    /// @brief path() + "/" + @p fileName, or empty when the folder or the file is missing.
    static QString file(const QString &fileName);
};

} // namespace sc::ui
