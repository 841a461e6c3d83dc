#include "core/cli/RunningBatchCheck.h"

#include "core/profiles/BatchLock.h"

namespace sc::core::cli {

calibration::Expected<void> RunningBatchCheck::refuse(storage::Database &db, const QString &action)
{
    auto leases = profiles::BatchLock::liveLeases(db);
    if (!leases)
        return leases.error();
    if (!leases->empty())
        return calibration::makeError(QStringLiteral("cannot %1 while a batch runs: %2; stop the batch first")
                                          .arg(action, leases->front().describe()),
                                      db.path());
    return {};
}

} // namespace sc::core::cli
