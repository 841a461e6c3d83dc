#pragma once

#include "calibration/CalibrationDocument.h"
#include "calibration/CouplingMatrix.h"
#include "calibration/Expected.h"
#include "calibration/LoadingSet.h"
#include "calibration/Wrench.h"

#include <QString>

#include <array>
#include <optional>
#include <vector>

namespace sc::calibration {

/// @brief The result of one load case of the check.
struct CaseCheck
{
    int line = 0;
    Wrench applied;
    Wrench measured; ///< wrench the calibration computes from the voltages
    AxisValues errorPctFs {}; ///< (measured - applied) / axis full scale · 100
    int dominantAxis = -1; ///< axis with the largest |applied| / full scale
};

/// @brief Least-squares 6×6 voltage → wrench matrix from a loading set (commercial F/T practice).
struct FittedMatrix
{
    bool possible = false;
    QString reason; ///< why not, or the caveats (rank, conditioning)
    int rank = 0; ///< rank of the [V 1] design matrix
    double conditionNumber = 0.0; ///< of the [V 1] design matrix (volts)
    Matrix6 matrix = Matrix6::Zero(); ///< C: W = C · V + c0
    Vector6 offset = Vector6::Zero();
    Matrix6 geometric = Matrix6::Zero(); ///< the calibration's own effective C (M · diag(1/s))
    double relativeDifference = 0.0; ///< ‖C - C_geo‖_F / ‖C_geo‖_F
    AxisValues maxErrorPctFs {}; ///< of the fitted matrix on the same set
};

/// @brief Per-axis summary and the cross-talk table.
struct CheckResult
{
    AxisValues fullScale {}; ///< axis full scale used for the percentages (N, N·m)
    QString fullScaleSource; ///< "geometry element limit" or "largest applied load"
    AxisValues maxErrorPctFs {}; ///< max |error| over all cases
    AxisValues rmsErrorPctFs {};
    /// crossTalkPctFs[a][b]: largest |error on axis b| (% FS of b) over the cases whose
    /// dominant axis is a; b == a holds the axis' own error. NaN when no case loads axis a.
    std::array<AxisValues, 6> crossTalkPctFs {};
    std::vector<CaseCheck> cases;
    FittedMatrix fitted;
};

/**
 * @brief The assembled-sensor check (thesis App. E "power testing"; issue 3): known wrenches
 * against the wrench the calibration computes from the measured voltages.
 */
class AssembledCheck
{
public:
    /// The fit needs at least this many cases beyond the 7 unknowns per axis.
    static constexpr int kMinCasesForFit = 12;
    /// Above this condition number of the design matrix the fit is refused as ill-conditioned.
    static constexpr double kMaxDesignCondition = 1e6;

    static Expected<CheckResult> run(const LoadingSet &set, const CalibrationDocument &calibration);
};

} // namespace sc::calibration
