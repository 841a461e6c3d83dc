#include "core/learning/MoveRecord.h"

#include <array>

namespace sc::core::learning {

namespace {
constexpr std::array<const char *, 5> kNames {"succeeded", "failed", "progressed", "stalled", "retracted"};
}

QString moveOutcomeName(MoveOutcome outcome)
{
    const auto i = static_cast<std::size_t>(outcome);
    return i < kNames.size() ? QString::fromLatin1(kNames[i]) : QStringLiteral("unknown");
}

std::optional<MoveOutcome> moveOutcomeFromName(const QString &name)
{
    for (std::size_t i = 0; i < kNames.size(); ++i) {
        if (name == QLatin1String(kNames[i]))
            return static_cast<MoveOutcome>(i);
    }
    return std::nullopt;
}

} // namespace sc::core::learning
