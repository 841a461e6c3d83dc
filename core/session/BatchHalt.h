#pragma once

#include "calibration/Error.h"
#include "core/learning/AssemblyRecord.h"

#include <QString>

#include <optional>

namespace sc::core::session {

/**
 * @brief Why a batch must not start another part after an assembly: the one rule of every batch
 * runner (the GUI's CellWorker and `splinecell-cli run`), so that both stop on the same events
 * and tell the operator the same thing.
 *
 * A lost link, a PCD dislocated on a cell that cannot re-seat its own springs (the real cell:
 * only a person can; a lost close-gripper byte, which the controller does not confirm, ends the
 * same way, PROTOCOLS.md) and an unload that failed leave a cell that needs the operator: the
 * batch ends faulted. An assembly that could not be saved ends the batch too, since the next
 * ones would not be recorded either (one transaction per assembly: nothing is half-written).
 */
struct BatchHalt
{
    enum class Cause {
        LinkLost, ///< the assembly itself ended on a link failure
        Dislocated, ///< the springs are out of their seats, or no shaft was gripped
        UnloadFailed, ///< the part went in; the release, lift or regrip after it failed
        NotSaved, ///< the database refused the assembly's record
    };

    Cause cause = Cause::LinkLost;
    /// What happened, to which assembly, and what the operator does next; a link failure's (and a
    /// failed unload's) starts with AssemblyController::abortLink().
    QString message;

    /// @brief Whether the cell needs the operator (and a reset) before the next batch; a batch
    /// that could not be saved leaves the cell safe and idle.
    bool faultsTheCell() const { return cause != Cause::NotSaved; }

    /// @brief The halt, if any, after assembly @p record (number @p index) whose unload reported
    /// @p unloadFailure; @p springsReseatThemselves is true on the simulated cell, which re-seats
    /// its PCD before the next part.
    static std::optional<BatchHalt> after(int index, const learning::AssemblyRecord &record,
                                          const std::optional<calibration::Error> &unloadFailure,
                                          bool springsReseatThemselves);
    /// @brief The halt after assembly @p index, run but refused by the database with @p error.
    static BatchHalt notSaved(int index, const calibration::Error &error);
};

} // namespace sc::core::session
