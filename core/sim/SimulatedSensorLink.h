#pragma once

#include "core/cell/SensorLink.h"
#include "core/sim/SimulatedCell.h"

#include <memory>

namespace sc::core::sim {

/**
 * @brief The sensor link of the simulated cell: six int16 ADC counts per read, exactly what
 * the DAQ card sends (App. B4, F4), produced by the inverse sensor chain of the shared cell.
 */
class SimulatedSensorLink : public cell::SensorLink
{
public:
    explicit SimulatedSensorLink(std::shared_ptr<SimulatedCell> cell);

    QString description() const override { return QStringLiteral("simulated wrist sensor (16-bit DAQ)"); }
    Expected<void> open() override;
    void close() override { m_open = false; }
    bool isOpen() const override { return m_open; }
    Expected<cell::RawSample> read() override;
    cell::SensorLinkStats stats() const override { return m_stats; }

private:
    std::shared_ptr<SimulatedCell> m_cell;
    cell::SensorLinkStats m_stats;
    bool m_open = false;
};

} // namespace sc::core::sim
