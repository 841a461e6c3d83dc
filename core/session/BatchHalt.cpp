#include "core/session/BatchHalt.h"

#include "core/assembly/AssemblyController.h"

namespace sc::core::session {

std::optional<BatchHalt> BatchHalt::after(int index, const learning::AssemblyRecord &record,
                                          const std::optional<calibration::Error> &unloadFailure,
                                          bool springsReseatThemselves)
{
    using assembly::AssemblyController;
    if (record.abortReason.startsWith(AssemblyController::abortLink()))
        return BatchHalt {Cause::LinkLost,
                          QStringLiteral("%1 (assembly %2); no further part is started")
                              .arg(record.abortReason)
                              .arg(index)};
    if (!springsReseatThemselves && record.abortReason.startsWith(AssemblyController::abortDislocated()))
        return BatchHalt {Cause::Dislocated,
                          QStringLiteral("%1 (assembly %2): re-seat the PCD's springs and check that the "
                                         "gripper holds a shaft, then reset; no further part is started")
                              .arg(record.abortReason)
                              .arg(index)};
    if (unloadFailure)
        return BatchHalt {Cause::UnloadFailed,
                          QStringLiteral("%1: assembly %2 went in, but unloading it failed (%3); no further "
                                         "part is started: check the gripper and make the cell safe by hand")
                              .arg(AssemblyController::abortLink())
                              .arg(index)
                              .arg(unloadFailure->message)};
    return std::nullopt;
}

BatchHalt BatchHalt::notSaved(int index, const calibration::Error &error)
{
    return BatchHalt {Cause::NotSaved,
                      QStringLiteral("assembly %1 could not be saved (%2); no further part is started")
                          .arg(index)
                          .arg(error.toString())};
}

} // namespace sc::core::session
