#include "core/sim/MeshingSimulation.h"

#include "core/sim/SimRandom.h"

#include <cmath>

namespace sc::core::sim {

Expected<MeshingSimulation> MeshingSimulation::create(const Settings &settings)
{
    if (!(settings.pNotMeshFirst >= 0.0 && settings.pNotMeshFirst <= 1.0))
        return calibration::makeError(QStringLiteral("must be a probability in [0, 1]"), {}, 0,
                                      QStringLiteral("p-first"));
    if (!(settings.pNotMeshSecond >= 0.0 && settings.pNotMeshSecond <= 1.0))
        return calibration::makeError(QStringLiteral("must be a probability in [0, 1]"), {}, 0,
                                      QStringLiteral("p-second"));
    if (settings.attempts < 1 || settings.attempts > 100000000)
        return calibration::makeError(QStringLiteral("must be between 1 and 100000000"), {}, 0,
                                      QStringLiteral("attempts"));
    return MeshingSimulation(settings);
}

int MeshingSimulation::threshold(double pNotMesh)
{
    return static_cast<int>(std::lround(100.0 * (1.0 - pNotMesh)));
}

double MeshingSimulation::effectiveNotMesh(double pNotMesh)
{
    const int t = threshold(pNotMesh);
    return t >= 99 ? 0.0 : (99.0 - t) / 100.0;
}

double MeshingSimulation::probability(int k, double pNotMeshFirst, double pNotMeshSecond)
{
    const double q1 = effectiveNotMesh(pNotMeshFirst);
    const double q2 = effectiveNotMesh(pNotMeshSecond);
    if (k < 0)
        return 0.0;
    if (k == 0)
        return 1.0 - q1;
    return q1 * std::pow(q2, k - 1) * (1.0 - q2);
}

MeshingSimulation::Result MeshingSimulation::run() const
{
    SimRandom rng(m_settings.seed);
    const int t1 = threshold(m_settings.pNotMeshFirst);
    const int t2 = threshold(m_settings.pNotMeshSecond);
    Result r;
    double sum = 0.0;
    for (std::int64_t a = 0; a < m_settings.attempts; ++a) {
        // step2 of App. G2.
        (void)rng.uniformInt(60); // L1 = 0.05*random(60) - 1.5 + 30.0: distance between the gears
        bool notMeshed = static_cast<int>(rng.uniformInt(100)) > t1;
        int theta = 0;
        while (notMeshed) {
            // Contact made: back off (x += 0.1 ... ), turn one degree, try again.
            ++theta;
            notMeshed = static_cast<int>(rng.uniformInt(100)) > t2;
        }
        if (static_cast<std::size_t>(theta) >= r.histogram.size())
            r.histogram.resize(static_cast<std::size_t>(theta) + 1, 0);
        ++r.histogram[static_cast<std::size_t>(theta)];
        if (theta >= 23)
            ++r.beyondThesisCounter;
        sum += theta;
    }
    r.meanDeg = sum / static_cast<double>(m_settings.attempts);
    return r;
}

} // namespace sc::core::sim
