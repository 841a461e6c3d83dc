#pragma once

#include "calibration/AssembledCheck.h"
#include "calibration/AtiCalibration.h"
#include "calibration/CouplingMatrix.h"
#include "calibration/ElementFit.h"
#include "calibration/SensorGeometry.h"

#include <QJsonArray>
#include <QJsonObject>
#include <QStringList>

#include <vector>

namespace sc::calibration {

/**
 * @brief The JSON reports of the `calibrate …` commands (shapes fixed by issue 3), shared by the
 * CLI, the GUI's exports and the tests, and their human-readable text.
 */
class CalibrationReport
{
public:
    /// {"elements":[{element, slope_V_per_N, intercept_V, r2, max_deviation_pct_fs, outliers,
    /// within_tolerance, …}], …}
    static QJsonObject elements(const std::vector<ElementFit> &fits, bool withPoints = false);
    static QStringList elementsText(const std::vector<ElementFit> &fits);

    /// {"matrix":[[…]], "condition_number":…, "axis_range":{…}, "axis_resolution":{…}, …}
    static QJsonObject coupling(const SensorGeometry &geometry);
    static QStringList couplingText(const SensorGeometry &geometry);

    static QJsonObject check(const CheckResult &result);
    static QStringList checkText(const CheckResult &result);

    static QJsonObject ati(const AtiCalibration &cal);
    static QStringList atiText(const AtiCalibration &cal);

    /// Helpers: a 6×6 matrix as rows, per-axis values as {"Fx":…}.
    static QJsonArray matrix(const Matrix6 &m);
    static QJsonObject axes(const AxisValues &v);
};

} // namespace sc::calibration
