#include "core/learning/State.h"

#include "calibration/Wrench.h"

namespace sc::core::learning {

bool State::isQuiet() const
{
    for (const auto l : levels) {
        if (l != 0)
            return false;
    }
    return true;
}

std::optional<State> State::fromKey(StateKey key)
{
    const StateKey phase = key >> 24;
    if (phase >= static_cast<StateKey>(kTaskPhaseCount))
        return std::nullopt;
    State s;
    s.phase = static_cast<TaskPhase>(phase);
    for (std::size_t i = 0; i < kAxes; ++i) {
        const int l = static_cast<int>((key >> (4 * i)) & 0xFu) - 8;
        if (l < -kMaxLevel || l > kMaxLevel)
            return std::nullopt;
        s.levels[i] = static_cast<std::int8_t>(l);
    }
    return s;
}

QString State::toString() const
{
    QString out = taskPhaseName(phase);
    for (std::size_t i = 0; i < kAxes; ++i) {
        const int l = levels[i];
        out += QLatin1Char(' ') + QLatin1String(calibration::Wrench::kAxisNames[i])
            + (l > 0 ? QStringLiteral("+%1").arg(l) : QString::number(l));
    }
    return out;
}

} // namespace sc::core::learning
