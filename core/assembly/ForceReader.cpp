#include "core/assembly/ForceReader.h"

#include "core/live/WrenchBuffer.h"

#include <algorithm>
#include <cmath>

namespace sc::core::assembly {

ForceReader::ForceReader(cell::SensorLink &link, calibration::SensorChain chain, live::WrenchBuffer *buffer,
                         double sampleClockS)
    : m_link(link)
    , m_chain(std::move(chain))
    , m_buffer(buffer)
    , m_sampleClockS(sampleClockS)
{ }

calibration::Expected<calibration::Wrench> ForceReader::tare(int samples, double thetaRad)
{
    const int n = std::max(1, samples);
    calibration::Wrench sum;
    for (int i = 0; i < n; ++i) {
        auto s = m_link.read();
        if (!s)
            return s.error();
        m_last = *s;
        // The residual: what is left of the unloaded reading once the payload is modelled.
        const Rotation &r = rotationAt(thetaRad);
        const calibration::Wrench w
            = m_payload.compensate(m_chain.wrenchFromCounts(s->counts), r.sensorToBase);
        sum = sum + w;
        publish(*s, toBase(w - m_bias, r));
    }
    for (double &v : sum.v)
        v /= n;
    m_bias = sum;
    return m_bias;
}

const ForceReader::Rotation &ForceReader::rotationAt(double thetaRad)
{
    if (thetaRad != m_rotation.thetaRad) {
        m_rotation.thetaRad = thetaRad;
        m_rotation.cos = std::cos(thetaRad);
        m_rotation.sin = std::sin(thetaRad);
        m_rotation.sensorToBase = live::PayloadCompensation::scaraOrientation(thetaRad);
    }
    return m_rotation;
}

calibration::Wrench ForceReader::toBase(const calibration::Wrench &s, double thetaRad)
{
    Rotation r;
    r.cos = std::cos(thetaRad);
    r.sin = std::sin(thetaRad);
    return toBase(s, r);
}

calibration::Wrench ForceReader::toBase(const calibration::Wrench &s, const Rotation &r)
{
    const double c = r.cos;
    const double sn = r.sin;
    calibration::Wrench b = s;
    b[0] = c * s[0] - sn * s[1];
    b[1] = sn * s[0] + c * s[1];
    b[3] = c * s[3] - sn * s[4];
    b[4] = sn * s[3] + c * s[4];
    return b;
}

calibration::Expected<calibration::Wrench> ForceReader::read(double thetaRad)
{
    auto s = m_link.read();
    if (!s)
        return s.error();
    m_last = *s;
    const Rotation &r = rotationAt(thetaRad);
    const calibration::Wrench w
        = toBase(m_payload.compensate(m_chain.wrenchFromCounts(s->counts), r.sensorToBase) - m_bias, r);
    publish(*s, w);
    return w;
}

void ForceReader::publish(const cell::RawSample &s, const calibration::Wrench &w)
{
    if (m_buffer) {
        // The link's clock when it has one (host time of reception), else a nominal sample clock.
        if (s.hostTimeNs != 0) {
            if (m_firstNs == 0)
                m_firstNs = s.hostTimeNs;
            m_clockS = 1e-9 * static_cast<double>(s.hostTimeNs - m_firstNs);
        }
        live::WrenchSample sample;
        sample.timeS = m_clockS;
        sample.sequence = s.sequence;
        sample.counts = s.counts;
        sample.wrench = w;
        m_buffer->push(sample);
    }
    if (s.hostTimeNs == 0)
        m_clockS += m_sampleClockS;
}

} // namespace sc::core::assembly
