#include "core/assembly/ProductionStatistics.h"

#include <algorithm>
#include <cmath>

namespace sc::core::assembly {

void ProductionStatistics::noteMove(const learning::MoveRecord &record)
{
    if (record.outcome == learning::MoveOutcome::Retracted)
        ++m_currentRetracts;
}

void ProductionStatistics::add(const AssemblyResult &result)
{
    add(result, m_currentRetracts);
}

void ProductionStatistics::add(const AssemblyResult &result, int retracts)
{
    m_currentRetracts = 0;
    ++m_cycles;
    if (result.success) {
        ++m_successes;
        if (result.abortReason.isEmpty() && retracts <= 0)
            ++m_firstTimeThrough;
    } else {
        const QString reason = result.abortReason.trimmed();
        ++m_abortReasons[reason.isEmpty() ? unknownReason() : reason];
    }
    m_lastCycleS = result.cycleTimeS;
    // Welford: numerically stable running mean and variance.
    const double delta = result.cycleTimeS - m_meanS;
    m_meanS += delta / m_cycles;
    m_m2 += delta * (result.cycleTimeS - m_meanS);
}

void ProductionStatistics::clear()
{
    *this = ProductionStatistics {};
}

std::optional<double> ProductionStatistics::lastCycleTimeS() const
{
    if (m_cycles == 0)
        return std::nullopt;
    return m_lastCycleS;
}

std::optional<double> ProductionStatistics::meanCycleTimeS() const
{
    if (m_cycles == 0)
        return std::nullopt;
    return m_meanS;
}

std::optional<double> ProductionStatistics::cycleTimeSigmaS() const
{
    if (m_cycles < 2)
        return std::nullopt;
    return std::sqrt(std::max(0.0, m_m2 / (m_cycles - 1)));
}

std::optional<double> ProductionStatistics::meanPlus3SigmaS() const
{
    const auto sigma = cycleTimeSigmaS();
    if (!sigma)
        return std::nullopt;
    return m_meanS + 3.0 * *sigma;
}

std::optional<double> ProductionStatistics::successRate() const
{
    if (m_cycles == 0)
        return std::nullopt;
    return static_cast<double>(m_successes) / m_cycles;
}

std::optional<double> ProductionStatistics::firstTimeThroughRate() const
{
    if (m_cycles == 0)
        return std::nullopt;
    return static_cast<double>(m_firstTimeThrough) / m_cycles;
}

QString ProductionStatistics::unknownReason()
{
    return QStringLiteral("(no reason given)");
}

} // namespace sc::core::assembly
