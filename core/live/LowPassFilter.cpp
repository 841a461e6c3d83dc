#include "core/live/LowPassFilter.h"

#include <cmath>
#include <numbers>

namespace sc::core::live {

using calibration::makeError;
using calibration::Wrench;

calibration::Expected<LowPassFilter> LowPassFilter::create(const Settings &settings)
{
    LowPassFilter f;
    f.m_settings = settings;
    if (settings.kind == Kind::None)
        return f;
    if (!(std::isfinite(settings.sampleRateHz) && settings.sampleRateHz > 0.0))
        return makeError(QStringLiteral("must be a positive number of hertz"), {}, 0,
                         QStringLiteral("sampleRateHz"));
    if (!(std::isfinite(settings.cutoffHz) && settings.cutoffHz > 0.0))
        return makeError(QStringLiteral("must be a positive number of hertz"), {}, 0,
                         QStringLiteral("cutoffHz"));
    if (settings.cutoffHz >= 0.5 * settings.sampleRateHz)
        return makeError(QStringLiteral("%1 Hz is not below the Nyquist frequency %2 Hz of a %3 Hz stream")
                             .arg(settings.cutoffHz)
                             .arg(0.5 * settings.sampleRateHz)
                             .arg(settings.sampleRateHz),
                         {}, 0, QStringLiteral("cutoffHz"));
    const double ratio = settings.cutoffHz / settings.sampleRateHz;
    if (settings.kind == Kind::FirstOrder) {
        f.m_a = 1.0 - std::exp(-2.0 * std::numbers::pi * ratio);
    } else {
        const double k = std::tan(std::numbers::pi * ratio); // pre-warped analogue cutoff
        const double k2 = k * k;
        const double norm = 1.0 / (1.0 + std::numbers::sqrt2 * k + k2);
        f.m_b0 = k2 * norm;
        f.m_b1 = 2.0 * f.m_b0;
        f.m_b2 = f.m_b0;
        f.m_a1 = 2.0 * (k2 - 1.0) * norm;
        f.m_a2 = (1.0 - std::numbers::sqrt2 * k + k2) * norm;
    }
    return f;
}

void LowPassFilter::prime(const Wrench &in)
{
    for (std::size_t i = 0; i < Wrench::kAxes; ++i) {
        const double x = in.v[i];
        m_y[i] = x;
        // Steady state of the transposed direct form for a constant input x (DC gain 1).
        m_z2[i] = (m_b2 - m_a2) * x;
        m_z1[i] = (m_b1 - m_a1) * x + m_z2[i];
    }
    m_primed = true;
}

Wrench LowPassFilter::apply(const Wrench &in)
{
    if (m_settings.kind == Kind::None)
        return in;
    if (!m_primed) {
        prime(in);
        return in;
    }
    Wrench out;
    if (m_settings.kind == Kind::FirstOrder) {
        for (std::size_t i = 0; i < Wrench::kAxes; ++i) {
            m_y[i] += m_a * (in.v[i] - m_y[i]);
            out.v[i] = m_y[i];
        }
        return out;
    }
    for (std::size_t i = 0; i < Wrench::kAxes; ++i) {
        const double x = in.v[i];
        const double y = m_b0 * x + m_z1[i];
        m_z1[i] = m_b1 * x - m_a1 * y + m_z2[i];
        m_z2[i] = m_b2 * x - m_a2 * y;
        out.v[i] = y;
    }
    return out;
}

QString LowPassFilter::describe() const
{
    switch (m_settings.kind) {
    case Kind::None:
        return QStringLiteral("none");
    case Kind::FirstOrder:
        return QStringLiteral("1st order %1 Hz").arg(m_settings.cutoffHz);
    case Kind::Butterworth2:
        return QStringLiteral("Butterworth 2nd order %1 Hz").arg(m_settings.cutoffHz);
    }
    return {};
}

QString LowPassFilter::kindName(Kind kind)
{
    switch (kind) {
    case Kind::None:
        return QStringLiteral("none");
    case Kind::FirstOrder:
        return QStringLiteral("first-order");
    case Kind::Butterworth2:
        return QStringLiteral("butterworth2");
    }
    return {};
}

} // namespace sc::core::live
