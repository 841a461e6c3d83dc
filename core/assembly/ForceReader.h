#pragma once

#include "calibration/Expected.h"
#include "calibration/SensorChain.h"
#include "calibration/Wrench.h"
#include "core/cell/SensorLink.h"
#include "core/live/PayloadCompensation.h"

#include <Eigen/Core>

#include <cstdint>
#include <limits>

namespace sc::core::live {
class WrenchBuffer;
}

namespace sc::core::assembly {

/**
 * @brief Reads the wrist sensor for the controller: link → counts → the active calibration
 * (per-element fits and M) → minus the payload's weight at the current θ → minus tare, and
 * turns the result into the robot's base axes.
 *
 * Tare and payload: the bias kept is the residual, reading − payload wrench, averaged at the
 * θ of the tare. It is then the sensor's own zero offset, which does not depend on the pose,
 * while the payload wrench is recomputed for every reading's θ. Storing the plain average
 * instead would freeze the payload's wrench at the tare's θ into the bias: right on a SCARA
 * (the weight in S does not change with θ), wrong on a tilted mount, and counted twice once a
 * payload is modelled. A tare taken before a payload was modelled holds the tool's weight:
 * tare again after saving a payload.
 *
 * The sensor turns with joint 4 (core/sim/FRAMES.md), so a reading taken at θ is rotated by
 * +θ about Z before it is discretised: the corrective moves of the profile are base-frame
 * moves (±X, ±Y), and at θ = 10° an unrotated Fx would leak 17 % into the wrong axis.
 * Every reading also goes to the live buffer (when given), so the display sees what the
 * controller sees.
 */
class ForceReader
{
public:
    ForceReader(cell::SensorLink &link, calibration::SensorChain chain, live::WrenchBuffer *buffer = nullptr,
                double sampleClockS = 0.001);

    /// @brief Averages @p samples readings in free space at tool rotation @p thetaRad and keeps
    /// them, less the payload wrench at that θ, as the bias (sensor frame).
    calibration::Expected<calibration::Wrench> tare(int samples = 16, double thetaRad = 0.0);
    /// @brief Sets the bias (sensor frame; the residual a tare keeps, as stored by TareStore).
    void setBias(const calibration::Wrench &bias) { m_bias = bias; }
    /// @brief The bias in use (sensor frame, N and N·m).
    const calibration::Wrench &bias() const { return m_bias; }
    /// @brief The payload whose weight is taken off every reading from now on.
    void setPayload(const live::PayloadCompensation &payload) { m_payload = payload; }
    /// @brief The payload taken off every reading (no payload until setPayload()).
    const live::PayloadCompensation &payload() const { return m_payload; }

    /// @brief One reading less payload and tare, base axes, at tool rotation @p thetaRad.
    calibration::Expected<calibration::Wrench> read(double thetaRad);

    /// @brief The raw sample behind the last read().
    const cell::RawSample &lastSample() const { return m_last; }
    /// @brief The calibration the counts go through (a copy taken at construction).
    const calibration::SensorChain &chain() const { return m_chain; }
    /// @brief Rotates the sensor-frame wrench @p s by @p thetaRad about Z (sensor → base axes).
    static calibration::Wrench toBase(const calibration::Wrench &s, double thetaRad);

private:
    /// The sensor's rotation at @p thetaRad, kept while θ stays: a guarded move reads at one θ
    /// for every step, and the sines were 3 % of a campaign.
    struct Rotation
    {
        double thetaRad = std::numeric_limits<double>::quiet_NaN();
        double cos = 1.0;
        double sin = 0.0;
        Eigen::Matrix3d sensorToBase = Eigen::Matrix3d::Identity();
    };
    const Rotation &rotationAt(double thetaRad);
    static calibration::Wrench toBase(const calibration::Wrench &s, const Rotation &r);
    void publish(const cell::RawSample &s, const calibration::Wrench &w);

    cell::SensorLink &m_link;
    calibration::SensorChain m_chain;
    live::WrenchBuffer *m_buffer;
    calibration::Wrench m_bias;
    live::PayloadCompensation m_payload;
    cell::RawSample m_last;
    double m_clockS = 0.0;
    std::int64_t m_firstNs = 0;
    double m_sampleClockS;
    Rotation m_rotation;
};

} // namespace sc::core::assembly
