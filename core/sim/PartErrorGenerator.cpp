#include "core/sim/PartErrorGenerator.h"
#include "calibration/Units.h"

#include "core/sim/SimRandom.h"

#include <cmath>

namespace sc::core::sim {

namespace {

double draw(SimRandom &rng, PartErrorGenerator::Distribution d, double spread)
{
    switch (d) {
    case PartErrorGenerator::Distribution::Gaussian:
        return spread * rng.gaussian();
    case PartErrorGenerator::Distribution::Uniform:
        return rng.uniform(-spread, spread);
    case PartErrorGenerator::Distribution::None:
        break;
    }
    return 0.0;
}

} // namespace

Expected<PartErrorGenerator> PartErrorGenerator::create(const Profile &profile)
{
    const struct
    {
        const char *name;
        double value;
    } fields[] = {{"lateral_spread", profile.lateralM},
                  {"phase_spread", profile.phaseRad},
                  {"tilt_spread", profile.tiltRad}};
    for (const auto &f : fields)
        if (!(std::isfinite(f.value) && f.value >= 0.0))
            return calibration::makeError(QStringLiteral("must be a finite number, zero or more"), {}, 0,
                                          QString::fromLatin1(f.name));
    if (profile.lateralM > 0.02)
        return calibration::makeError(QStringLiteral("must be at most 20 mm"), {}, 0,
                                      QStringLiteral("lateral_spread"));
    if (profile.phaseRad > calibration::units::kPi)
        return calibration::makeError(QStringLiteral("must be at most 180°"), {}, 0,
                                      QStringLiteral("phase_spread"));
    if (profile.tiltRad > 0.1)
        return calibration::makeError(QStringLiteral("must be at most 0.1 rad"), {}, 0,
                                      QStringLiteral("tilt_spread"));
    return PartErrorGenerator(profile);
}

PartErrors PartErrorGenerator::errorsFor(std::uint64_t index) const
{
    SimRandom rng = SimRandom::derived(m_profile.seed, index);
    PartErrors e;
    e.index = index;
    e.dx = draw(rng, m_profile.lateral, m_profile.lateralM);
    e.dy = draw(rng, m_profile.lateral, m_profile.lateralM);
    e.phase = draw(rng, m_profile.phase, m_profile.phaseRad);
    e.tiltX = draw(rng, m_profile.tilt, m_profile.tiltRad);
    e.tiltY = draw(rng, m_profile.tilt, m_profile.tiltRad);
    return e;
}

QString PartErrorGenerator::distributionName(Distribution d)
{
    switch (d) {
    case Distribution::Gaussian:
        return QStringLiteral("gaussian");
    case Distribution::Uniform:
        return QStringLiteral("uniform");
    case Distribution::None:
        break;
    }
    return QStringLiteral("none");
}

Expected<PartErrorGenerator::Distribution> PartErrorGenerator::parseDistribution(const QString &name,
                                                                                 const QString &field)
{
    const QString n = name.trimmed().toLower();
    if (n == QLatin1String("gaussian") || n == QLatin1String("normal"))
        return Distribution::Gaussian;
    if (n == QLatin1String("uniform"))
        return Distribution::Uniform;
    if (n == QLatin1String("none"))
        return Distribution::None;
    return calibration::makeError(
        QStringLiteral("unknown distribution '%1' (gaussian, uniform or none)").arg(name), {}, 0, field);
}

} // namespace sc::core::sim
