#include "calibration/LoadingSetGenerator.h"

#include <cmath>
#include <random>

namespace sc::calibration {

namespace {

/// Standard normal deviates by Box–Muller from mt19937_64 bits (std::normal_distribution is not
/// specified bit for bit, so it would not give the same file everywhere).
class Gaussian
{
public:
    explicit Gaussian(std::uint64_t seed)
        : m_engine(seed)
    { }
    double next()
    {
        if (m_hasSpare) {
            m_hasSpare = false;
            return m_spare;
        }
        constexpr double kScale = 1.0 / 9007199254740992.0; // 2^-53
        double u1 = 0.0;
        do {
            u1 = static_cast<double>(m_engine() >> 11) * kScale;
        } while (u1 <= 0.0);
        const double u2 = static_cast<double>(m_engine() >> 11) * kScale;
        const double r = std::sqrt(-2.0 * std::log(u1));
        const double theta = 2.0 * 3.14159265358979323846 * u2;
        m_spare = r * std::sin(theta);
        m_hasSpare = true;
        return r * std::cos(theta);
    }

private:
    std::mt19937_64 m_engine;
    double m_spare = 0.0;
    bool m_hasSpare = false;
};

} // namespace

Expected<LoadingSet> LoadingSetGenerator::generate(const CalibrationDocument &cal, const Options &o)
{
    if (!cal.couplingMatrix)
        return makeError(QStringLiteral("the calibration has no coupling matrix to generate loads from"));
    for (int e = 1; e <= 6; ++e)
        if (!cal.fit(e))
            return makeError(QStringLiteral("the calibration has no fit for element %1").arg(e));
    if (o.levels < 1 || !(o.forceFraction > 0.0) || o.leverM < 0.0 || o.noiseV < 0.0)
        return makeError(QStringLiteral("generator options out of range"));
    const CouplingMatrix m(*cal.couplingMatrix);
    auto inv = m.inverse();
    if (!inv)
        return inv.error();

    // Largest force: a fraction of the smallest force-axis range (so no element is overloaded
    // even with the lever), or 100 N without an element limit.
    double fmax = 100.0;
    if (cal.geometry && cal.geometry->elementLimitN() > 0.0) {
        auto range = m.axisRange(cal.geometry->elementLimitN());
        if (range)
            fmax = o.forceFraction * std::min({(*range)[0], (*range)[1], (*range)[2]});
    }
    struct Spec
    {
        Eigen::Vector3d dir;
        Eigen::Vector3d point;
    };
    std::vector<Spec> specs;
    const double l = o.leverM;
    for (int axis = 0; axis < 3; ++axis) {
        for (double sign : {1.0, -1.0}) {
            Eigen::Vector3d d = Eigen::Vector3d::Zero();
            d(axis) = sign;
            specs.push_back({d, Eigen::Vector3d::Zero()});
            // The same force at points off its line of action loads the two other moment axes.
            for (int other = 0; other < 3; ++other) {
                if (other == axis)
                    continue;
                Eigen::Vector3d p = Eigen::Vector3d::Zero();
                p(other) = l;
                specs.push_back({d, p});
            }
        }
    }
    // Torsion: a tangential force on a lever of twice the arm loads Mz more than Fy.
    for (double sign : {1.0, -1.0})
        specs.push_back({Eigen::Vector3d(0.0, sign, 0.0), Eigen::Vector3d(2.0 * l, 0.0, 0.0)});

    const double limit = cal.geometry ? cal.geometry->elementLimitN() : 0.0;
    LoadingSet set;
    set.sourceFile = QStringLiteral("generated");
    Gaussian g(o.seed);
    for (const Spec &s : specs) {
        // No element beyond 90 % of its limit: scale this direction's loads down when needed.
        double top = fmax;
        if (limit > 0.0) {
            LoadCase probe;
            probe.magnitudeN = fmax;
            probe.direction = s.dir;
            probe.pointM = s.point;
            const double worst = (*inv * probe.applied().toEigen()).cwiseAbs().maxCoeff();
            if (worst > 0.9 * limit)
                top = fmax * 0.9 * limit / worst;
        }
        for (int k = 1; k <= o.levels; ++k) {
            LoadCase c;
            c.magnitudeN = top * k / o.levels;
            c.direction = s.dir;
            c.pointM = s.point;
            const Vector6 f = *inv * c.applied().toEigen();
            for (int e = 0; e < 6; ++e)
                c.volts[static_cast<std::size_t>(e)]
                    = cal.fit(e + 1)->voltsFromForce(f(e)) + o.noiseV * g.next();
            set.cases.push_back(c);
        }
    }
    return set;
}

} // namespace sc::calibration
