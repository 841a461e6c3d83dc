#include "core/sim/SimulatedSensorLink.h"

namespace sc::core::sim {

SimulatedSensorLink::SimulatedSensorLink(std::shared_ptr<SimulatedCell> cell)
    : m_cell(std::move(cell))
{ }

Expected<void> SimulatedSensorLink::open()
{
    m_open = true;
    return {};
}

Expected<cell::RawSample> SimulatedSensorLink::read()
{
    if (!m_open)
        return calibration::makeError(QStringLiteral("simulated sensor link is not open"));
    ++m_stats.samples;
    return m_cell->sample();
}

} // namespace sc::core::sim
