#include "core/sim/ThesisSensor.h"

#include "calibration/CouplingMatrix.h"
#include "calibration/ElementFitter.h"
#include "calibration/SensorGeometry.h"
#include "calibration/Units.h"

namespace sc::core::sim {

namespace {

// Thesis App. E, Tables VII, IX and XI (sensor version 2): load (kgf) and the output of
// elements 1..6 (V), as printed (also in calibration/data/table_*_v2_*.csv).
constexpr double kLoadKgf[11]
    = {1.147, 2.300, 3.447, 4.574, 5.720, 6.874, 8.020, 8.958, 11.258, 15.902, 18.150};
constexpr double kVolts[6][11] = {
    {0.1169, 0.2416, 0.3699, 0.4716, 0.5963, 0.7312, 0.8471, 0.9410, 1.1828, 1.4285, 1.6630},
    {0.1133, 0.2423, 0.3723, 0.4874, 0.5959, 0.6953, 0.7984, 0.8735, 1.0741, 1.2867, 1.5033},
    {0.1165, 0.2277, 0.3188, 0.4347, 0.5287, 0.6422, 0.7633, 0.8372, 0.9998, 1.2420, 1.4317},
    {0.1012, 0.2048, 0.2985, 0.4520, 0.5148, 0.6499, 0.7881, 0.9067, 1.1375, 1.3010, 1.4715},
    {0.1208, 0.2332, 0.3271, 0.4486, 0.6226, 0.7703, 0.8496, 1.0083, 1.2915, 1.5771, 1.7480},
    {0.1189, 0.2438, 0.3899, 0.4590, 0.6061, 0.7068, 0.8051, 0.9094, 1.1420, 1.4400, 1.63333},
};

} // namespace

calibration::Expected<calibration::SensorChain> ThesisSensor::chain(calibration::SensorChain::Adc adc)
{
    using namespace calibration;
    ThesisGeometryParameters p;
    p.radiusM = units::mm(38.0);
    p.heightM = units::mm(34.6);
    p.offsetM = units::mm(9.0);
    p.rodLengthM = units::mm(40.0);
    p.rodAngleRad = units::deg(60.0);
    const SensorGeometry geometry = SensorGeometry::fromParameters(p);
    const CouplingMatrix m = CouplingMatrix::fromGeometry(geometry);

    std::array<ElementFit, 6> fits;
    for (int e = 0; e < 6; ++e) {
        ElementSeries s;
        s.element = e + 1;
        for (int i = 0; i < 11; ++i) {
            s.loadsN.push_back(kLoadKgf[i] * units::kNewtonPerKgf);
            s.volts.push_back(kVolts[e][i]);
            s.lines.push_back(0);
        }
        auto fit = ElementFitter::fit(s);
        if (!fit)
            return fit.error();
        fits[static_cast<std::size_t>(e)] = *fit;
    }
    return SensorChain::create(fits, m.matrix(), adc);
}

} // namespace sc::core::sim
