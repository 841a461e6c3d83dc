#include "core/learning/TaskPhase.h"

namespace sc::core::learning {

QString taskPhaseName(TaskPhase phase)
{
    switch (phase) {
    case TaskPhase::Approach:
        return QStringLiteral("approach");
    case TaskPhase::FineMotion:
        return QStringLiteral("fine-motion");
    case TaskPhase::Insertion:
        return QStringLiteral("insertion");
    }
    return QStringLiteral("unknown");
}

std::optional<TaskPhase> taskPhaseFromName(const QString &name)
{
    for (int i = 0; i < kTaskPhaseCount; ++i) {
        const auto phase = static_cast<TaskPhase>(i);
        if (name == taskPhaseName(phase))
            return phase;
    }
    return std::nullopt;
}

} // namespace sc::core::learning
