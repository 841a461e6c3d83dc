#include "calibration/SensorChain.h"

#include <Eigen/LU>

#include <algorithm>
#include <cmath>

namespace sc::calibration {

namespace {

constexpr double kCountsPerFullScale = 32768.0; // 2^15: 16-bit bipolar, two's complement

} // namespace

Expected<SensorChain> SensorChain::create(const std::array<ElementFit, kElements> &fits,
                                          const Matrix6 &coupling, Adc adc)
{
    SensorChain c;
    for (std::size_t i = 0; i < kElements; ++i) {
        const QString field = QStringLiteral("element %1").arg(i + 1);
        if (!std::isfinite(fits[i].slopeVPerN) || std::abs(fits[i].slopeVPerN) < 1e-12)
            return makeError(QStringLiteral("the fit's slope must be a finite, non-zero number of V/N"), {},
                             0, field + QStringLiteral(" slope"));
        if (!std::isfinite(fits[i].interceptV))
            return makeError(QStringLiteral("the fit's intercept must be a finite number of volts"), {}, 0,
                             field + QStringLiteral(" intercept"));
        c.m_slope[i] = fits[i].slopeVPerN;
        c.m_intercept[i] = fits[i].interceptV;
    }
    if (!coupling.allFinite())
        return makeError(QStringLiteral("the coupling matrix has an entry that is not a finite number"), {},
                         0, QStringLiteral("coupling"));
    Eigen::FullPivLU<Matrix6> lu(coupling);
    if (lu.rank() < kElements)
        return makeError(QStringLiteral("the coupling matrix is singular (rank %1 < 6)").arg(lu.rank()), {},
                         0, QStringLiteral("coupling"));
    if (!(std::isfinite(adc.fullScaleV) && adc.fullScaleV > 0.0 && adc.fullScaleV <= 100.0))
        return makeError(QStringLiteral("the ADC full scale must be a positive number of volts up to 100"),
                         {}, 0, QStringLiteral("adc_full_scale"));
    c.m_m = coupling;
    c.m_inv = lu.inverse();
    c.m_adc = adc;
    return c;
}

double SensorChain::voltsFromCount(std::int16_t count) const
{
    return static_cast<double>(count) * m_adc.fullScaleV / kCountsPerFullScale;
}

std::int16_t SensorChain::countFromVolts(double volts) const
{
    const double c = std::nearbyint(volts / m_adc.fullScaleV * kCountsPerFullScale);
    if (!(c > -32768.0))
        return -32768;
    if (c > 32767.0)
        return 32767;
    return static_cast<std::int16_t>(c);
}

SensorChain::ElementValues SensorChain::elementForcesFromVolts(const ElementValues &volts) const
{
    ElementValues f {};
    for (std::size_t i = 0; i < kElements; ++i)
        f[i] = (volts[i] - m_intercept[i]) / m_slope[i];
    return f;
}

Wrench SensorChain::wrenchFromElementForces(const ElementValues &forcesN) const
{
    Wrench w;
    for (int r = 0; r < kElements; ++r) {
        double s = 0.0;
        for (int k = 0; k < kElements; ++k)
            s += m_m(r, k) * forcesN[static_cast<std::size_t>(k)];
        w.v[static_cast<std::size_t>(r)] = s;
    }
    return w;
}

Wrench SensorChain::wrenchFromCounts(const Counts &counts) const
{
    ElementValues v {};
    for (std::size_t i = 0; i < kElements; ++i)
        v[i] = voltsFromCount(counts[i]);
    return wrenchFromElementForces(elementForcesFromVolts(v));
}

SensorChain::ElementValues SensorChain::elementForcesFromWrench(const Wrench &w) const
{
    ElementValues f {};
    for (int r = 0; r < kElements; ++r) {
        double s = 0.0;
        for (int k = 0; k < kElements; ++k)
            s += m_inv(r, k) * w.v[static_cast<std::size_t>(k)];
        f[static_cast<std::size_t>(r)] = s;
    }
    return f;
}

SensorChain::Counts SensorChain::countsFromElementForces(const ElementValues &forcesN) const
{
    Counts c {};
    for (std::size_t i = 0; i < kElements; ++i)
        c[i] = countFromVolts(m_slope[i] * forcesN[i] + m_intercept[i]);
    return c;
}

SensorChain::Counts SensorChain::countsFromWrench(const Wrench &w, const ElementValues *elementNoiseN) const
{
    ElementValues f = elementForcesFromWrench(w);
    if (elementNoiseN)
        for (std::size_t i = 0; i < kElements; ++i)
            f[i] += (*elementNoiseN)[i];
    return countsFromElementForces(f);
}

bool SensorChain::saturated(const Counts &counts)
{
    return std::any_of(counts.begin(), counts.end(),
                       [](std::int16_t c) { return c == -32768 || c == 32767; });
}

SensorChain::ElementValues SensorChain::elementForcePerCountN() const
{
    ElementValues f {};
    for (std::size_t i = 0; i < kElements; ++i)
        f[i] = m_adc.fullScaleV / kCountsPerFullScale / std::abs(m_slope[i]);
    return f;
}

} // namespace sc::calibration
