#pragma once

#include "core/assembly/AssemblyGeometry.h"
#include "core/learning/AssemblyRecord.h"
#include "core/learning/TuningProfile.h"

#include <QString>

namespace sc::core::cell {
class RobotLink;
}
namespace sc::core::device {
class CancelToken;
}
namespace sc::core::assembly {
class ForceReader;
}

namespace sc::core::session {

/**
 * @brief Makes the cell safe after an assembly ended on a link failure whose own retract could
 * not reach the robot: the robot stalled past its answer timeout, or dropped an answer, and
 * comes back a moment later with the shaft still in the hole.
 *
 * The controller retracts once, at the moment of the fault, when the robot may still be
 * silent; this waits, bounded, for the robot to answer again and then retracts straight up to
 * the approach height (as AssemblyController's retract does), recording that move in the
 * assembly so that the database says where the shaft was left.
 */
class SafeRetract
{
public:
    static constexpr int kWaitMs = 10000; ///< a controller silent for 10 s is dead: leave it to the operator
    /// Pause after a try that failed at once (a closed port); a wait on the e-stop token, which
    /// ends it at once.
    static constexpr int kRetryMs = 100;

    /// @brief What afterLinkFailure() appends to the abort reason when the shaft could not be
    /// retracted.
    static QString notRetractedNote()
    {
        return QStringLiteral(" (not retracted — make the cell safe by hand)");
    }

    /// @brief Whether @p record ended on a link failure without its shaft known to be retracted.
    static bool needed(const learning::AssemblyRecord &record);
    /// @brief When @p record ended on a link failure and its last move is not a retract, waits
    /// up to @p waitMs for the robot to answer, retracts and appends the move to @p record
    /// (with the reading after it, when the sensor answers). Returns whether the shaft is known
    /// to be retracted; when not, appends notRetractedNote() to the abort reason. @p cancel
    /// (optional) ends the wait at once (e-stop).
    static bool afterLinkFailure(learning::AssemblyRecord &record, cell::RobotLink &robot,
                                 assembly::ForceReader &forces, const learning::TuningProfile &profile,
                                 const assembly::AssemblyGeometry &geometry, int waitMs = kWaitMs,
                                 const device::CancelToken *cancel = nullptr);
};

} // namespace sc::core::session
